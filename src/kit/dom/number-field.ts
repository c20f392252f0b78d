/**
 * A number field as a learner types in it (decimal.ts): a text field (`inputmode="decimal"`, so
 * phones show their number pad) that reads either decimal mark and shows the page's; ↑ ↓ step it
 * (Shift: ten steps). While the learner types, each readable value in range is used at once; a
 * value out of range waits until they finish (Enter or leaving the field), is then brought into
 * range and said so beside the field; a text that is not a number is refused with a message and
 * the last valid value stays in use. Nothing is changed silently. Shared by the numeric controls
 * (number-control.ts), the chain's fields (chain-control.ts) and lessons' own editors.
 */
import { fill, type Lang } from '../i18n';
import { uiWords } from '../ui-load';
import { formatDecimalField, parseDecimal } from '../decimal';
import { h } from './html';

export interface NumberFieldOptions {
  readonly attrs?: Readonly<Record<string, string | number | boolean | undefined>>;
  readonly range: { readonly min: number; readonly max: number; readonly step: number };
  readonly lang: Lang;
  /** The value the learner typed, brought to a valid one (range, wrap, integer). */
  readonly fit: (x: number) => number;
  /** Use this (valid) value. */
  readonly commit: (x: number) => void;
  /** The value in use (for the message when a text is refused, and for ↑ ↓). */
  readonly current: () => number;
  /** Printed after a value in a message ('°' or ''). */
  readonly unit?: string;
}

export interface NumberField {
  readonly input: HTMLInputElement;
  /** Where the field says what it refused or changed (polite live region). */
  readonly message: HTMLElement;
  /** Show this value (unless the learner is fixing a refused text in the field). */
  show(x: number): void;
  setLang(lang: Lang): void;
}

export function buildNumberField(o: NumberFieldOptions): NumberField {
  let lang = o.lang;
  const input = h('input', { type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', class: 'control__number', ...o.attrs });
  const message = h('span', { class: 'control__error', 'aria-live': 'polite' });
  const shown = (x: number) => `${formatDecimalField(x, lang).replace('-', '\u2212')}${o.unit ?? ''}`;
  const clear = () => {
    message.textContent = '';
    input.removeAttribute('aria-invalid');
  };
  // the text the field last wrote itself: reading it again is no new input (Enter, then change)
  let written = '';
  const write = (x: number) => {
    const text = formatDecimalField(x, lang);
    written = text;
    if (input.value !== text) input.value = text;
  };
  /** Read the field; `final`: the learner finished (Enter, change, blur). */
  const read = (final: boolean) => {
    const given = input.value.trim();
    if (given === written && input.getAttribute('aria-invalid') !== 'true') return;
    const x = parseDecimal(given);
    if (x === null) {
      if (!final) return;
      message.textContent = fill(given === '' ? uiWords(lang).numberEmpty : uiWords(lang).numberInvalid, { given, used: shown(o.current()) });
      input.setAttribute('aria-invalid', 'true');
      return;
    }
    const fitted = o.fit(x);
    if (fitted !== x) {
      if (!final) return; // out of range while typing: wait until the learner finishes
      o.commit(fitted);
      write(fitted);
      const inRange = x >= o.range.min && x <= o.range.max;
      message.textContent = fill(inRange ? uiWords(lang).numberRounded : uiWords(lang).numberFitted, { given: shown(x), used: shown(fitted), min: shown(o.range.min), max: shown(o.range.max), step: shown(o.range.step) });
      input.removeAttribute('aria-invalid');
      return;
    }
    clear();
    o.commit(x);
    if (final) write(x);
  };
  input.addEventListener('input', () => read(false));
  input.addEventListener('change', () => read(true));
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') read(true);
    else if ((e.key === 'ArrowUp' || e.key === 'ArrowDown') && !e.altKey && !e.ctrlKey && !e.metaKey) {
      e.preventDefault();
      const by = (e.key === 'ArrowUp' ? 1 : -1) * o.range.step * (e.shiftKey ? 10 : 1);
      // on the step grid, as a range input steps (no 0.30000000000000004)
      const decimals = Math.max(0, -Math.floor(Math.log10(o.range.step)) + 1);
      const next = o.fit(Number((o.current() + by).toFixed(decimals)));
      clear();
      o.commit(next);
      write(next);
    }
  });
  input.addEventListener('blur', () => {
    if (input.getAttribute('aria-invalid') !== 'true') write(o.current());
  });
  return {
    input,
    message,
    show(x) {
      // a field is written only when its text changes (each write costs the page a style pass), and
      // never while the learner is fixing a text it refused
      if (document.activeElement === input && input.getAttribute('aria-invalid') === 'true') return;
      write(x);
    },
    setLang(next) {
      lang = next;
      if (input.getAttribute('aria-invalid') !== 'true') write(o.current());
      message.textContent = '';
    },
  };
}
