// What went wrong, in words, whatever was thrown: an Error's message, else the value as text.
// Every message that quotes a failure says it this way.
export function reasonOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** Characters that reorder or hide the text around them (controls, bidirectional marks,
 * overrides and isolates, zero-width and other invisible format characters, tags, the line and
 * paragraph separators): the core's own list (`json::hides`), for text of outside's that a
 * message quotes from elsewhere (a file's name). Mongolian's variation selectors, which combine,
 * apart from the class. */
const HIDING =
  /[\p{Cc}\u00AD\u061C\u180E\u200B-\u200F\u2028-\u202E\u2060-\u206F\uFEFF\uFFF9-\uFFFB\u{E0000}-\u{E007F}]|\u180B|\u180C|\u180D/gu;

/** A message as it may be shown: a character that would reorder its words or hide in it written
 * as `\u{…}`, as the core writes it, so that no file or link can make a message say otherwise. */
export function readable(message: string): string {
  return message.replace(HIDING, (c) => (c === '\n' || c === '\t' ? c : `\\u{${c.codePointAt(0)!.toString(16)}}`));
}

/** `n` things in words: "1 triangle", "130,050 triangles". */
export function counted(n: number, one: string, many = `${one}s`): string {
  return `${n.toLocaleString('en')} ${n === 1 ? one : many}`;
}

/** A part of an address (a file's name, a parameter's) with its percent-escapes decoded where
 * they can be, else as it is. */
export function safeDecode(part: string): string {
  try {
    return decodeURIComponent(part);
  } catch {
    return part;
  }
}
