// A label that follows the pointer over the 3D view.
export class Tooltip {
  private readonly box: HTMLElement;

  constructor(parent: HTMLElement) {
    this.box = document.createElement('div');
    this.box.className = 'tooltip';
    this.box.setAttribute('role', 'tooltip');
    this.box.hidden = true;
    parent.appendChild(this.box);
  }

  /** Shows `text` at (x, y), in the parent's coordinates. */
  show(text: string, x: number, y: number): void {
    this.box.textContent = text;
    this.box.style.left = `${x}px`;
    this.box.style.top = `${y}px`;
    this.box.hidden = false;
  }

  hide(): void {
    this.box.hidden = true;
  }
}
