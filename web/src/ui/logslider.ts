// A number on a logarithmic slider, as a row of a lil-gui folder: for counts that run over
// orders of magnitude (particles, from a hundred to the core's limit), where a linear slider
// would put the default at the very start of its track. Typing a number works as well; the
// value is committed when the slider is let go or the number is entered.
import type GUI from 'lil-gui';
import { sayIfRefused, typedIn, typedNumber } from './refused';

/** Slider positions across the track. */
const TRACK = 1000;

let next = 0;

/** The nearest number with two significant digits (an integer, for `integer` sliders): the
 * slider's values read as round numbers. */
function round2(x: number, integer: boolean): number {
  const exponent = Math.floor(Math.log10(x)) - 1;
  const p = 10 ** (integer ? Math.max(0, exponent) : exponent);
  return Number((Math.round(x / p) * p).toPrecision(2));
}

export class LogSlider {
  readonly row: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly text: HTMLInputElement;
  private value = 0;

  /** Values from `lo` to `hi` (both above 0), whole numbers unless `integer` is false. */
  constructor(
    folder: GUI,
    label: string,
    private readonly lo: number,
    private readonly hi: number,
    commit: (value: number) => void,
    private readonly integer = true,
  ) {
    this.row = document.createElement('div');
    this.row.className = 'lil-controller lil-number lil-has-slider log-slider';
    const name = document.createElement('div');
    name.className = 'lil-name';
    name.id = `log-slider-${++next}`;
    name.textContent = label;
    const widget = document.createElement('div');
    widget.className = 'lil-widget';
    this.range = document.createElement('input');
    this.range.type = 'range';
    this.range.min = '0';
    this.range.max = String(TRACK);
    this.range.setAttribute('aria-labelledby', name.id);
    this.text = document.createElement('input');
    this.text.type = 'text';
    this.text.inputMode = 'numeric';
    this.text.setAttribute('aria-labelledby', name.id);
    widget.append(this.range, this.text);
    this.row.append(name, widget);
    folder.$children.appendChild(this.row);
    this.range.addEventListener('input', () => {
      this.value = this.at(Number(this.range.value));
      this.range.setAttribute('aria-valuetext', this.value.toLocaleString('en'));
      this.text.value = String(this.value);
    });
    this.range.addEventListener('change', () => commit(this.value));
    this.text.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.text.blur();
    });
    this.text.addEventListener('change', () => {
      const text = typedIn(this.text);
      // Its counts run to hundreds of thousands: a thousands separator is read as one.
      const typed = typedNumber((text ?? '').replace(/[,_\s]/g, ''));
      if (Number.isFinite(typed)) {
        const clamped = Math.min(Math.max(typed, this.lo), this.hi);
        this.set(this.integer ? Math.round(clamped) : clamped);
      } else {
        this.set(this.value);
      }
      sayIfRefused(this.row, label, text, typed, this.lo, this.hi, this.value, this.integer ? 1 : undefined);
      if (Number.isFinite(typed)) commit(this.value);
    });
  }

  /** The value at slider position `t`. */
  private at(t: number): number {
    return Math.min(this.hi, Math.max(this.lo, round2(this.lo * (this.hi / this.lo) ** (t / TRACK), this.integer)));
  }

  /** Shows `value` (from the running scene). */
  set(value: number): void {
    this.value = value;
    this.text.value = String(value);
    const t = Math.log(Math.max(value, this.lo) / this.lo) / Math.log(this.hi / this.lo);
    this.range.value = String(Math.round(t * TRACK));
    this.range.setAttribute('aria-valuetext', value.toLocaleString('en'));
  }
}
