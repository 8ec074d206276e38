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
/** A parameter of the address as a message writes it: `?name=value`, or `?name` with no value. */
function param(name: string, value?: string): string {
  return `?${shown(name)}${value === undefined || value === '' ? '' : `=${shown(value)}`}`;
}

const TAKES = `embed.html takes ${param('autoplay', '0')}, ${param('overlay', '1')} and ${param('scene')}= (a scene link), or ${param('s')}= as the app does`;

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
    problems.push(`${param(name, value)} is not read: ${name} is 1 or 0.`);
    return otherwise;
  };
  const known = ['autoplay', 'overlay', 'scene', 's'];
  const unknown = [...new Set(params.keys())].filter((k) => !known.includes(k));
  if (unknown.length > 0)
    problems.push(`${unknown.map((k) => param(k)).join(', ')} ${unknown.length === 1 ? 'is' : 'are'} not known: ${TAKES}.`);
  // Given twice, one of them is read without a word (autoplay played as ?autoplay&autoplay=0).
  for (const name of known) {
    const given = params.getAll(name);
    if (given.length > 1) problems.push(`${param(name)} is given ${given.length} times: the first, ${param(name, given[0])}, is read.`);
  }
  // A scene put in the query by hand (?s=…), as the app takes it: the part after #s= as written.
  const typed = search
    .slice(1)
    .split('&')
    .find((part) => part.startsWith('s='));
  const scene = params.get('scene') ?? (typed === undefined ? null : `#${typed}`);
  const hashed = hash !== '' && hash !== '#';
  // An empty ?scene= beside a #s= is no second scene: the #s= one is shown without a word.
  if (scene !== null && scene !== '' && hashed)
    problems.push(`The address has a scene in its #s= and in ${param('scene')}=: it shows the #s= one.`);
  else if (scene === '' && !hashed)
    problems.push(`${param('scene')}= is empty: this is the cloud demo. Give it a scene link, or its #s=… part.`);
  const link = hashed ? hash : (scene ?? '');
  return { autoplay: flag('autoplay', true), overlay: flag('overlay', false), link, problems };
}
