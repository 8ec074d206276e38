// A scene in a link: its JSON, deflated, base64url-encoded, in the URL fragment (`#s=...`).
// Decoding refuses early whatever is too long, not base64url, or inflates past a limit, so a
// hostile link cannot stall the page; what decodes is still only text, which the core parses
// and validates (schema, version, limits) before anything runs.
import { Inflate, deflateSync, strFromU8, strToU8 } from 'fflate';
import type { Scene } from '../engine/schema';
import { LinkError } from './link-error';

/** The longest fragment accepted, and the most text it may inflate to. */
export const MAX_LINK_CHARS = 64 * 1024;
export const MAX_SCENE_BYTES = 1024 * 1024;

export { LinkError };

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new LinkError('the link is garbled: it has characters a scene link never has');
  const base64 = text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4);
  let binary: string;
  try {
    binary = atob(base64);
  } catch {
    // Of base64url's own characters, only a length one past a multiple of 4 is none: the link
    // was cut there, or is no scene link at all (`#s=hello`).
    throw new LinkError('the link is cut short or garbled: no scene link ends where it does, so copy it again');
  }
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

/** The fragment for a scene: `#s=` and the deflated JSON. */
export function encodeScene(scene: Scene): string {
  return `#s=${toBase64Url(deflateSync(strToU8(JSON.stringify(scene)), { level: 9 }))}`;
}

/** The scene JSON text in a fragment, or `null` when there is no fragment. A fragment
 * that a mail client or chat percent-encoded (`#s%3D...`) is read as the link it was; any other
 * fragment is not a scene link, and says so rather than being dropped without a word. */
export function decodeFragment(fragment: string): string | null {
  let text = fragment.startsWith('#') ? fragment.slice(1) : fragment;
  if (/^s%3d/i.test(text)) {
    try {
      text = decodeURIComponent(text);
    } catch {
      throw new LinkError('the link is garbled: its percent-encoding is broken');
    }
  }
  if (text === '') return null;
  const match = /^s=(.*)$/s.exec(text);
  if (!match) {
    const shown = text.length > 40 ? `${text.slice(0, 40)}…` : text;
    throw new LinkError(`its part after # ("${shown}") is not a scene: a scene's link has #s= and the scene after it`);
  }
  const data = match[1];
  if (data.length > MAX_LINK_CHARS) throw new LinkError(`the link is too long for a scene (${data.length} characters)`);
  const deflated = fromBase64Url(data);
  const chunks: Uint8Array[] = [];
  let total = 0;
  const inflate = new Inflate((chunk) => {
    total += chunk.length;
    if (total > MAX_SCENE_BYTES) throw new LinkError('the link unpacks to more than a scene can be');
    chunks.push(chunk);
  });
  try {
    inflate.push(deflated, true);
  } catch (error) {
    if (error instanceof LinkError) throw error;
    throw new LinkError('the link is cut short or garbled: it does not unpack');
  }
  const bytes = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    bytes.set(c, at);
    at += c.length;
  }
  if (total === 0) throw new LinkError('the link is cut short: it holds no scene');
  return strFromU8(bytes);
}
