/**
 * The control of a number or of a vector of numbers (angle, length, integer, vec3, quaternion):
 * one labelled range (name = the parameter, or `<param>-<component>`) beside a number field a
 * component. The field reads either decimal mark (number-field.ts): a text that is not a number
 * is refused with a message while the last valid value stays in use; a value out of range waits
 * until the learner finishes, and is then brought into range with a message.
 */
import type { Lang } from '../i18n';
import type { ControlContext, Label, ParamControl } from '../params/kind';
import { h } from './html';
import { buildNumberField } from './number-field';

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
  const unit = shape.unit;

  const shows = shape.components.map((component, k) => {
    const shown = shape.shown(k);
    const r = shape.range(k);
    const rangeId = component ? `${id}-${component}` : id;
    const range = h('input', {
      type: 'range', id: rangeId, name: component ? `${shape.name}-${component}` : shape.name,
      min: r.min, max: r.max, step: r.step, class: 'control__range',
    });
    const valueAt = (v: V) => (component ? (v as readonly number[])[k]! : (v as number));
    const withComponent = (x: number): V => {
      if (!component) return x as V;
      const arr = [...(current as readonly number[])];
      arr[k] = x;
      return arr as unknown as V;
    };
    const field = buildNumberField({
      attrs: { 'data-param-number': shape.name },
      range: r,
      lang: ctx.lang,
      unit: unit === '°' ? '°' : '',
      fit: (x) => valueAt(shape.fit(withComponent(x))),
      current: () => valueAt(current),
      commit: (x) => {
        current = shape.fit(withComponent(x));
        ctx.onChange(current);
        const text = String(valueAt(current));
        if (range.value !== text) range.value = text;
      },
    });
    const number = field.input;
    const row = h('div', { class: 'control__inputs' });
    if (component) row.append(h('label', { class: 'control__component', for: rangeId }, shown!));
    row.append(range, number);
    if (unit) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, unit));
    row.append(field.message);
    wrapper.append(row);
    labelSetters.push((l) => {
      const base = shape.label[l] + (shown ? ` ${shown}` : '');
      number.setAttribute('aria-label', `${base}${unit ? ` (${unit})` : ''}`);
      field.setLang(l);
    });

    range.addEventListener('input', () => {
      current = shape.fit(withComponent(Number(range.value)));
      ctx.onChange(current);
      show(current);
    });

    const show = (v: V) => {
      // a field is written only when its text changes: each write costs the page a style pass
      const rangeText = String(valueAt(v));
      if (range.value !== rangeText) range.value = rangeText;
      field.show(valueAt(v));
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
      labelSetters.forEach((f) => f(l));
    },
  };
  control.setLang(ctx.lang);
  control.set(ctx.initial);
  return control;
}
