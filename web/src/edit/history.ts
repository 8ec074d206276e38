// Undo and redo over scenes: every accepted edit pushes the scene it replaced.
import type { Scene } from '../engine/schema';

/** How many edits can be undone. */
const DEPTH = 100;

export class History {
  private past: Scene[] = [];
  private future: Scene[] = [];

  /** `before` was replaced by an edit. */
  push(before: Scene): void {
    this.past.push(before);
    if (this.past.length > DEPTH) this.past.shift();
    this.future = [];
  }

  /** The scene to go back to from `current`, or null. */
  undo(current: Scene): Scene | null {
    const previous = this.past.pop();
    if (previous === undefined) return null;
    this.future.push(current);
    return previous;
  }

  redo(current: Scene): Scene | null {
    const next = this.future.pop();
    if (next === undefined) return null;
    this.past.push(current);
    return next;
  }

  /** Puts back a step that could not be applied. */
  revertUndo(scene: Scene): void {
    this.future.pop();
    this.past.push(scene);
  }

  revertRedo(scene: Scene): void {
    this.past.pop();
    this.future.push(scene);
  }

  /** Every scene undo or redo can return to. */
  scenes(): Scene[] {
    return [...this.past, ...this.future];
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }
}
