/**
 * The parameter controls: for a number, a labelled range (name = the parameter) beside a
 * number field; for a choice, a radio group; for a vector or quaternion, one pair a component.
 * A typed value that is not valid is shown as an error next to the field while the last valid
 * value stays in use.
 */
import type { Lang } from '../i18n';
import { formatForInput } from '../format';
import { clampValue, type ParamSpec, type ParamValue } from '../params';
import { h } from './html';

export interface Controls {
  readonly element: HTMLElement;
  /** Show these values (without reporting them back). */
  set(values: Readonly<Record<string, ParamValue>>): void;
  setLang(lang: Lang): void;
}

type Scalar = { min: number; max: number; step: number };

const unitOf = (spec: ParamSpec): string => (spec.kind === 'angle' ? '°' : spec.kind === 'length' ? spec.unit : '');

function scalarRange(spec: ParamSpec, k: number): Scalar {
  switch (spec.kind) {
    case 'angle':
    case 'length':
      return { min: spec.min, max: spec.max, step: spec.step };
    case 'integer':
      return { min: spec.min, max: spec.max, step: 1 };
    case 'vec3':
    case 'quaternion':
      return { min: spec.min[k]!, max: spec.max[k]!, step: spec.step };
    default:
      throw new Error('not a numeric parameter');
  }
}

const componentNames = { vec3: ['x', 'y', 'z'], quaternion: ['q0', 'q1', 'q2', 'q3'] } as const;

export function buildControls(
  specs: readonly ParamSpec[],
  initial: Readonly<Record<string, ParamValue>>,
  lang: Lang,
  onChange: (name: string, value: ParamValue) => void,
  invalidText: (lang: Lang) => string,
): Controls {
  const element = h('div', { class: 'controls__list' });
  const setters: ((v: ParamValue) => void)[] = [];
  const labelSetters: ((lang: Lang) => void)[] = [];
  let current = { ...initial };

  for (const spec of specs) {
    const id = `param-${spec.name}`;
    if (spec.kind === 'choice') {
      const legend = h('legend', { class: 'control__label' });
      const fieldset = h('fieldset', { class: 'control control--choice', 'data-param': spec.name }, legend);
      const radios = spec.options.map((opt) => {
        const input = h('input', { type: 'radio', name: spec.name, value: opt.value, id: `${id}-${opt.value}` });
        input.addEventListener('change', () => input.checked && onChange(spec.name, opt.value));
        const text = h('span');
        fieldset.append(h('label', { class: 'control__radio', for: input.id }, input, text));
        labelSetters.push((l) => (text.textContent = opt.label[l]));
        return input;
      });
      labelSetters.push((l) => (legend.textContent = spec.label[l]));
      setters.push((v) => radios.forEach((r) => (r.checked = r.value === v)));
      element.append(fieldset);
      continue;
    }

    const components = spec.kind === 'vec3' || spec.kind === 'quaternion' ? componentNames[spec.kind] : [null];
    const wrapper =
      components.length > 1
        ? h('fieldset', { class: 'control control--vector', 'data-param': spec.name })
        : h('div', { class: 'control', 'data-param': spec.name });
    const title = components.length > 1 ? h('legend', { class: 'control__label' }) : h('label', { class: 'control__label', for: id });
    wrapper.append(title);
    labelSetters.push((l) => (title.textContent = spec.label[l]));

    const pairs = components.map((component, k) => {
      const r = scalarRange(spec, k);
      const rangeId = component ? `${id}-${component}` : id;
      const range = h('input', {
        type: 'range', id: rangeId, name: component ? `${spec.name}-${component}` : spec.name,
        min: r.min, max: r.max, step: r.step, class: 'control__range',
      });
      const number = h('input', {
        type: 'number', min: r.min, max: r.max, step: r.step, class: 'control__number', inputmode: 'decimal',
        'data-param-number': spec.name,
      });
      const error = h('span', { class: 'control__error', 'aria-live': 'polite' });
      const row = h('div', { class: 'control__inputs' });
      if (component) {
        const compLabel = h('label', { class: 'control__component', for: rangeId }, component);
        row.append(compLabel);
      }
      row.append(range, number);
      if (unitOf(spec)) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, unitOf(spec)));
      row.append(error);
      wrapper.append(row);
      labelSetters.push((l) => {
        const base = spec.label[l] + (component ? ` ${component}` : '');
        number.setAttribute('aria-label', `${base}${unitOf(spec) ? ` (${unitOf(spec)})` : ''}`);
      });

      const commit = (x: number, from: 'range' | 'number', final: boolean) => {
        const cur = current[spec.name]!;
        let next: ParamValue;
        if (component) {
          const arr = [...(cur as readonly number[])];
          arr[k] = x;
          next = arr as unknown as ParamValue;
        } else next = x;
        const clamped = clampValue(spec, next as never) as ParamValue;
        const outOfRange = JSON.stringify(clamped) !== JSON.stringify(next);
        if (from === 'number' && outOfRange && !final) return; // wait until the learner finishes typing
        error.textContent = '';
        number.removeAttribute('aria-invalid');
        current = { ...current, [spec.name]: clamped };
        onChange(spec.name, clamped);
        if (final || from === 'range') show(clamped);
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
          error.textContent = invalidText(currentLang);
          number.setAttribute('aria-invalid', 'true');
        }
      });
      number.addEventListener('blur', () => {
        if (number.getAttribute('aria-invalid') !== 'true') show(current[spec.name]!);
      });

      const show = (v: ParamValue) => {
        const x = component ? (v as readonly number[])[k]! : (v as number);
        range.value = String(x);
        if (document.activeElement !== number || number.getAttribute('aria-invalid') !== 'true') number.value = formatForInput(x);
      };
      return show;
    });
    setters.push((v) => pairs.forEach((show) => show(v)));
    element.append(wrapper);
  }

  let currentLang = lang;
  const setLang = (l: Lang) => {
    currentLang = l;
    labelSetters.forEach((f) => f(l));
  };
  const set = (values: Readonly<Record<string, ParamValue>>) => {
    current = { ...values };
    specs.forEach((spec, k) => setters[k]!(values[spec.name]!));
  };
  setLang(lang);
  set(initial);
  return { element, set, setLang };
}
