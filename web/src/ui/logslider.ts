// A number on a logarithmic slider, as a row of a lil-gui folder: for counts that run over
// orders of magnitude (particles, from a hundred to the core's limit), where a linear slider
// would put the default at the very start of its track. Typing a number works as well; the
// value is committed when the slider is let go or the number is entered.
import type GUI from 'lil-gui';
import { REFUSED, type Refusal, refusedNumber, typedIn, typedNumber } from './refused';
import { showIn } from './typing';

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
  /** The most it takes now (`cap`), and why, if below `hi`. */
  private most: number;
  private why = '';

  /** Values from `lo` to `hi` (both above 0), whole numbers unless `integer` is false. */
  constructor(
    folder: GUI,
    label: string,
    private readonly lo: number,
    private readonly hi: number,
    commit: (value: number) => void,
    private readonly integer = true,
  ) {
    this.most = hi;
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
        const clamped = Math.min(Math.max(typed, this.lo), this.most);
        this.set(this.integer ? Math.round(clamped) : clamped);
      } else {
        this.set(this.value);
      }
      const said = refusedNumber(label, text, typed, this.lo, this.most, this.value, this.integer ? 1 : undefined);
      const capped = said !== null && typed > this.most && this.most < this.hi;
      const detail: Refusal = { name: label, text: capped ? `${said.slice(0, -1)} (${this.why}).` : said };
      this.row.dispatchEvent(new CustomEvent<Refusal>(REFUSED, { detail, bubbles: true }));
      if (Number.isFinite(typed)) commit(this.value);
    });
  }

  /** The value at slider position `t` (the track runs to `hi` whatever the cap). */
  private at(t: number): number {
    return Math.min(this.most, Math.max(this.lo, round2(this.lo * (this.hi / this.lo) ** (t / TRACK), this.integer)));
  }

  /** Takes no more than `most` (at least `lo`, at most `hi`), saying `why` when a number typed is
   * cut to it: what else in the scene counts against the same limit. */
  cap(most: number, why: string): void {
    this.most = Math.min(this.hi, Math.max(this.lo, most));
    this.why = why;
  }

  /** Shows `value` (from the running scene). */
  set(value: number): void {
    this.value = value;
    showIn(this.text, String(value));
    const t = Math.log(Math.max(value, this.lo) / this.lo) / Math.log(this.hi / this.lo);
    this.range.value = String(Math.round(t * TRACK));
    this.range.setAttribute('aria-valuetext', value.toLocaleString('en'));
  }
}
