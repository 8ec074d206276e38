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

/** Where a kept scene that no longer opens is set aside, rather than lost, when the demo takes
 * its place (a later version may refuse what an earlier one built). */
export const REFUSED_KEY = 'octofield.scene.refused';

export function setSceneAside(): void {
  try {
    const kept = localStorage.getItem(KEY);
    if (kept !== null) localStorage.setItem(REFUSED_KEY, kept);
    localStorage.removeItem(KEY);
  } catch {
    // Nothing to set aside.
  }
}

/** Set once the reader has turned the view (`ViewHint`): the hint of how to is not shown again. */
const TURNED_KEY = 'octofield.viewTurned';

export function hasTurnedView(): boolean {
  try {
    return localStorage.getItem(TURNED_KEY) !== null;
  } catch {
    return false;
  }
}

export function rememberTurnedView(): void {
  try {
    localStorage.setItem(TURNED_KEY, '1');
  } catch {
    // Not kept: the hint comes back on the next visit.
  }
}
