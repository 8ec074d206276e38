// Where an embedded scene comes from: a link's fragment (or a whole link), else the cloud demo.
import type { Scene } from '../engine/schema';
import type { Runtime } from '../runtime/runtime';
import { decodeFragment } from '../share/link';

/** The fragment of a scene link, `#s=...`, given a link, a fragment, or nothing. */
export function fragmentOf(link: string | null): string {
  if (!link) return '';
  const hash = link.indexOf('#');
  return hash >= 0 ? link.slice(hash) : link.startsWith('s=') ? `#${link}` : '';
}

/** Loads the scene a link names into `runtime`; on a bad link says why, and loads the demo. */
export async function loadLinked(runtime: Runtime, link: string | null, report: (message: string) => void): Promise<void> {
  const demo = async () => runtime.load((await runtime.presets())[0][1], true);
  let json: string | null = null;
  try {
    json = decodeFragment(fragmentOf(link));
  } catch (error) {
    report(`The scene's link could not be read (${String(error instanceof Error ? error.message : error)}); showing the demo.`);
  }
  if (json === null) return demo();
  try {
    await runtime.load(JSON.parse(json) as Scene, true);
  } catch (error) {
    report(`The scene's link could not be opened (${String(error instanceof Error ? error.message : error)}); showing the demo.`);
    await demo();
  }
}
