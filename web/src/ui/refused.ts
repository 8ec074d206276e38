// What a number field says when it did not take what was typed as typed: not a number (the
// field keeps its value), or out of its range (the field took the nearest end). The panel's
// fields (lil-gui's and the log sliders) all say it this way, through the messages, instead of
// changing the number without a word.

/** The event a field sends (bubbling) when it was left after typing: `detail` has its name and
 * why it did not take the number as typed, or null when it did. */
export const REFUSED = 'octofield-refused';

export interface Refusal {
  name: string;
  text: string | null;
}

function range(lo: number | undefined, hi: number | undefined): string {
  if (lo !== undefined && hi !== undefined) return `from ${lo} to ${hi}`;
  if (lo !== undefined) return `of at least ${lo}`;
  return hi !== undefined ? `of at most ${hi}` : '';
}

/** A decimal number, all of what was typed (`typedNumber`). */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** What was typed, as a number only if all of it is one, written in decimals (an exponent if
 * any): `parseFloat`, which lil-gui's fields read by, takes "12abc" as 12, "1,5" as 1 and "0x10"
 * as 0, and `Number` takes "0x10" as 16. */
export function typedNumber(typed: string): number {
  const text = typed.trim();
  return DECIMAL.test(text) ? Number(text) : Number.NaN;
}

/** What was typed in `input`; null when the browser kept it back, as a number field on a phone
 * does with what it cannot read as a number ("1e", "--3"), its value then empty. */
export function typedIn(input: HTMLInputElement): string | null {
  return input.validity.badInput ? null : input.value;
}

/** The message for `typed` (read as `parsed`; null when the browser kept it back, `typedIn`) in
 * the field `name` of range `lo..hi` and steps of `step` (if any), which now holds `now`; null
 * when it was taken as typed. */
export function refusedNumber(
  name: string,
  typed: string | null,
  parsed: number,
  lo: number | undefined,
  hi: number | undefined,
  now: number,
  step?: number,
): string | null {
  const text = typed?.trim() ?? '';
  if (!Number.isFinite(parsed)) {
    const what =
      typed === null ? 'What was typed is not a number' : text === '' ? 'Nothing was typed' : `“${text.slice(0, 24)}” is not a number`;
    // A decimal comma, as much of Europe writes one and a half.
    const comma = /^[+-]?\d+,\d+$/.test(text) ? ` (with a point for its decimals: ${text.replace(',', '.')})` : '';
    return `${what} for ${name}, which takes a number ${range(lo, hi)}${comma}: it stays at ${now}.`.replace(' :', ':');
  }
  if ((lo !== undefined && parsed < lo) || (hi !== undefined && parsed > hi)) {
    return `${name} takes a number ${range(lo, hi)}: ${text} became ${now}.`;
  }
  if (step !== undefined && now !== parsed) {
    return `${name} takes ${step === 1 ? 'a whole number' : `steps of ${step}`}: ${text} became ${now}.`;
  }
  return null;
}

/** Sends `REFUSED` from `field`, with what `refusedNumber` has to say. */
export function sayIfRefused(field: Element, ...args: Parameters<typeof refusedNumber>): void {
  const detail: Refusal = { name: args[0], text: refusedNumber(...args) };
  field.dispatchEvent(new CustomEvent<Refusal>(REFUSED, { detail, bubbles: true }));
}
