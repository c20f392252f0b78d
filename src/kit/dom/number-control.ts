/**
 * The control of a number or of a vector of numbers (angle, length, integer, vec3, quaternion):
 * one labelled range (name = the parameter, or `<param>-<component>`) beside a number field a
 * component. A typed value that is not valid is shown as an error next to the field while the
 * last valid value stays in use; a typed value out of range waits until the learner finishes.
 */
import type { Lang } from '../i18n';
import { formatForInput } from '../format';
import type { ControlContext, Label, ParamControl } from '../params/kind';
import { h } from './html';

/** What a numeric kind tells its control. */
export interface NumberControlShape<V> {
  readonly name: string;
  readonly label: Label;
  /** The components' names (`x`, `q0`…), or [null] for a single number. */
  readonly components: readonly (string | null)[];
  /** What the learner reads beside a component (a quaternion's own letter: p₀ … p₃). */
  readonly shown: (k: number) => string | null;
  readonly range: (k: number) => { min: number; max: number; step: number };
  /** Printed after the field ('°', 'u' or ''). */
  readonly unit: string;
  /** The valid value nearest to a candidate (the kind's fit). */
  readonly fit: (value: V) => V;
}

/** Build the control of a numeric parameter. */
export function buildNumberControl<V extends number | readonly number[]>(shape: NumberControlShape<V>, ctx: ControlContext<V>): ParamControl<V> {
  const id = `param-${shape.name}`;
  const vector = shape.components.length > 1;
  const wrapper = vector
    ? h('fieldset', { class: 'control control--vector', 'data-param': shape.name })
    : h('div', { class: 'control', 'data-param': shape.name });
  const title = vector ? h('legend', { class: 'control__label' }) : h('label', { class: 'control__label', for: id });
  wrapper.append(title);
  const labelSetters: ((lang: Lang) => void)[] = [(l) => (title.textContent = shape.label[l])];
  let current = ctx.initial;
  let currentLang = ctx.lang;
  const unit = shape.unit;

  const shows = shape.components.map((component, k) => {
    const shown = shape.shown(k);
    const r = shape.range(k);
    const rangeId = component ? `${id}-${component}` : id;
    const range = h('input', {
      type: 'range', id: rangeId, name: component ? `${shape.name}-${component}` : shape.name,
      min: r.min, max: r.max, step: r.step, class: 'control__range',
    });
    const number = h('input', {
      type: 'number', min: r.min, max: r.max, step: r.step, class: 'control__number', inputmode: 'decimal',
      'data-param-number': shape.name,
    });
    const error = h('span', { class: 'control__error', 'aria-live': 'polite' });
    const row = h('div', { class: 'control__inputs' });
    if (component) row.append(h('label', { class: 'control__component', for: rangeId }, shown!));
    row.append(range, number);
    if (unit) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, unit));
    row.append(error);
    wrapper.append(row);
    labelSetters.push((l) => {
      const base = shape.label[l] + (shown ? ` ${shown}` : '');
      number.setAttribute('aria-label', `${base}${unit ? ` (${unit})` : ''}`);
    });

    const commit = (x: number, from: 'range' | 'number', final: boolean) => {
      let next: V;
      if (component) {
        const arr = [...(current as readonly number[])];
        arr[k] = x;
        next = arr as unknown as V;
      } else next = x as V;
      const fitted = shape.fit(next);
      const outOfRange = JSON.stringify(fitted) !== JSON.stringify(next);
      if (from === 'number' && outOfRange && !final) return; // wait until the learner finishes typing
      error.textContent = '';
      number.removeAttribute('aria-invalid');
      current = fitted;
      ctx.onChange(fitted);
      if (final || from === 'range') show(fitted);
    };

    range.addEventListener('input', () => commit(Number(range.value), 'range', false));
    number.addEventListener('input', () => {
      const x = number.value.trim() === '' ? NaN : Number(number.value);
      if (Number.isFinite(x)) commit(x, 'number', false);
    });
    number.addEventListener('change', () => {
      const x = number.value.trim() === '' ? NaN : Number(number.value);
      if (Number.isFinite(x)) commit(x, 'number', true);
      else {
        // keep the last valid value, say why, and leave the text for the learner to fix
        error.textContent = ctx.invalidText(currentLang);
        number.setAttribute('aria-invalid', 'true');
      }
    });
    number.addEventListener('blur', () => {
      if (number.getAttribute('aria-invalid') !== 'true') show(current);
    });

    const show = (v: V) => {
      const x = component ? (v as readonly number[])[k]! : (v as number);
      // a field is written only when its text changes: each write costs the page a style pass
      const rangeText = String(x);
      if (range.value !== rangeText) range.value = rangeText;
      const numberText = formatForInput(x);
      if (number.value !== numberText && (document.activeElement !== number || number.getAttribute('aria-invalid') !== 'true')) number.value = numberText;
    };
    return show;
  });

  const control: ParamControl<V> = {
    element: wrapper,
    set(v) {
      current = v;
      shows.forEach((show) => show(v));
    },
    setLang(l) {
      currentLang = l;
      labelSetters.forEach((f) => f(l));
    },
  };
  control.setLang(ctx.lang);
  control.set(ctx.initial);
  return control;
}
