// The scene being edited, kept in localStorage after every change, so that a reload or a
// crashed tab loses nothing. What is stored is only ever handed to the core to validate.
const KEY = 'octofield.scene';

export function saveScene(json: string): void {
  try {
    localStorage.setItem(KEY, json);
  } catch {
    // Storage full or disabled (a private window): the scene still runs, only not kept.
  }
}

export function savedScene(): string | null {
  try {
    return localStorage.getItem(KEY);
  } catch {
    return null;
  }
}

export function forgetScene(): void {
  try {
    localStorage.removeItem(KEY);
  } catch {
    // Nothing to forget.
  }
}
