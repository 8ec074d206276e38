// Whether a field one types in holds typing not yet taken. Only then are an editor's keys the
// field's own (Ctrl+Z undoes the typing); once what it shows was taken (Enter, or the keyboard
// just came to it) they are the scene's, wherever the keyboard is, and Enter leaves the keyboard
// in the field, as lil-gui's fields did not (the next key went to the page).

import type { Controller } from 'lil-gui';

/** What each field showed when the keyboard came to it, or its value was last taken. */
const settled = new WeakMap<EventTarget, string>();

function isTextField(target: EventTarget | null): target is HTMLInputElement | HTMLTextAreaElement {
  if (target instanceof HTMLTextAreaElement) return true;
  return target instanceof HTMLInputElement && ['text', 'number', 'search', 'url', 'email'].includes(target.type);
}

/** A phone's: Enter (Go) there puts its on-screen keyboard away, which is what a reader wants. */
const touchOnly = () => window.matchMedia('(hover: none) and (pointer: coarse)').matches;

/** Notes what the fields in `root` show as the keyboard comes to them and as they are taken, and
 * gives the keyboard back to a field that Enter took it from (lil-gui blurs a field to take its
 * value). In the capture phase: lil-gui's controls stop their keys. */
export function watchTyping(root: HTMLElement | Document): void {
  const note = (e: Event) => {
    if (isTextField(e.target)) settled.set(e.target, e.target.value);
  };
  root.addEventListener('focus', note, true);
  root.addEventListener('change', note, true);
  root.addEventListener(
    'keydown',
    (e) => {
      const field = e.target;
      if ((e as KeyboardEvent).key !== 'Enter' || !(field instanceof HTMLInputElement) || !isTextField(field) || touchOnly()) return;
      // On the field itself, so after its own handler (lil-gui's, added first) has blurred it and
      // its value was taken, in the same keypress: a timer could come after the next key (Tab)
      // and take the keyboard back from where that key had put it.
      field.addEventListener(
        'keydown',
        () => {
          if (field.isConnected && !field.disabled && document.activeElement !== field) field.focus({ preventScroll: true });
        },
        { once: true },
      );
    },
    true,
  );
}

/** Whether `target` is a field one types in whose text is not what it showed when last taken
 * (or when the keyboard came to it; a field not watched counts as typed in). */
export function typedInto(target: EventTarget | null): boolean {
  return isTextField(target) && settled.get(target) !== target.value;
}

/** Runs `travel` (an undo or redo) asked from `target`: a field the keyboard is in lets go of it
 * meanwhile, so that it shows the scene's value (lil-gui leaves a focused field's text alone),
 * and has it back after. */
export async function fromField(target: EventTarget | null, travel: () => Promise<void>): Promise<void> {
  if (!isTextField(target) || document.activeElement !== target) return travel();
  target.blur();
  try {
    await travel();
  } finally {
    if (target.isConnected && !target.disabled) target.focus({ preventScroll: true });
  }
}

/** Shows `c`'s value, in a field the keyboard is in too, unless typing there is not yet taken
 * (lil-gui leaves the text of a field with the keyboard alone: after Enter, which now leaves it
 * there, it went on showing a number refused or undone). */
export function display(c: Controller): void {
  c.updateDisplay();
  const input = c.domElement.querySelector('input');
  if (input && document.activeElement === input && isTextField(input) && !typedInto(input)) showIn(input, String(c.getValue()));
}

/** Puts `text` in `input` as what the scene runs: not typing of the reader's. */
export function showIn(input: HTMLInputElement, text: string): void {
  input.value = text;
  settled.set(input, text);
}
