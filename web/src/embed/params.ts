// What embed.html's address asks for: `?autoplay=0` (start paused), `?overlay=1` (draw the
// octree), and the scene, in the fragment as *Copy embed code* gives it (`#s=...`) or as
// `?scene=` with a link or its fragment, as the element's `scene` attribute takes. A writer who
// types a parameter the page does not know, or a value it does not read, is told, not ignored.

export interface EmbedParams {
  autoplay: boolean;
  overlay: boolean;
  /** The scene's link: the fragment, else `?scene=`; empty for the demo. */
  link: string;
  /** What the address asked that the page did not take, in words. */
  problems: string[];
}

const YES = ['1', 'true', 'yes', 'on', ''];
const NO = ['0', 'false', 'no', 'off'];

/** Whether a flag's value says no: `autoplay="false"` or `?autoplay=0` means off, where HTML's
 * own boolean attributes would take any value as on. */
export function saysNo(value: string): boolean {
  return NO.includes(value.trim().toLowerCase());
}
const TAKES = 'embed.html takes ?autoplay=0, ?overlay=1 and ?scene= (a scene link)';

function shown(text: string): string {
  return text.length > 40 ? `${text.slice(0, 40)}…` : text;
}

export function embedParams(search: string, hash: string): EmbedParams {
  const params = new URLSearchParams(search);
  const problems: string[] = [];
  const flag = (name: string, otherwise: boolean): boolean => {
    const value = params.get(name);
    if (value === null) return otherwise;
    if (saysNo(value)) return false;
    if (YES.includes(value.trim().toLowerCase())) return true;
    problems.push(`?${name}=${shown(value)} is not read: ${name} is 1 or 0.`);
    return otherwise;
  };
  const unknown = [...new Set(params.keys())].filter((k) => !['autoplay', 'overlay', 'scene'].includes(k));
  if (unknown.length > 0)
    problems.push(`${unknown.map((k) => `?${shown(k)}`).join(', ')} ${unknown.length === 1 ? 'is' : 'are'} not known: ${TAKES}.`);
  const scene = params.get('scene');
  if (scene !== null && hash !== '' && hash !== '#')
    problems.push('The address has a scene in its #s= and in ?scene=: it shows the #s= one.');
  const link = hash !== '' && hash !== '#' ? hash : (scene ?? '');
  return { autoplay: flag('autoplay', true), overlay: flag('overlay', false), link, problems };
}
