/**
 * The spherical (ρ, θ, φ) and cylindrical (r, θ, z) editors of the coordinates lesson.
 *
 * They hold NO state of their own: the lesson's one parameter is p = (x, y, z). What they show
 * is read from the model (the spherical and cylindrical forms src/math derives from p); what
 * the learner types is turned back into a point with src/math (sphericalToCartesian,
 * cylindricalToCartesian) and written to p. The kit then validates p like any input (clamped
 * to its box, snapped to its 0.01 grid), so the three forms can never disagree; a typed angle
 * may come back a hair different (36.9° for 37°), which is the point's true angle on that grid.
 *
 * Writing p goes through the lesson's store: main.ts builds the editors as a page part of the kit,
 * at once (no layout shift), and connects them; they work with or without the 3D view.
 */
import { cylindricalToCartesian, sphericalToCartesian } from '../../src/math/coordinates';
import type { Vec3 } from '../../src/math/types';
import { degrees, radians } from '../../src/kit/params';
import { h } from '../../src/kit/dom/html';
import { buildNumberField } from '../../src/kit/dom/number-field';
import type { Lang } from '../../src/kit/i18n';
import type { CoordinatesModel } from './model';

export interface Editors {
  readonly element: HTMLElement;
  /** Show the model's spherical and cylindrical forms (a field being edited is left alone). */
  show(model: CoordinatesModel): void;
  /** Redraw the words (a language switch): `words(slot)` is a slot of the lesson's text, as plain text. */
  setWords(words: (slot: string) => string, lang: Lang): void;
  /** Enable the fields: from now on an edit sets p through `setP`. */
  connect(setP: (p: Vec3) => void): void;
}

type Form = 'spherical' | 'cylindrical';

interface FieldSpec {
  readonly form: Form;
  /** Component index in (ρ, θ, φ) or (r, θ, z). */
  readonly index: 0 | 1 | 2;
  readonly name: string;
  readonly symbol: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly angle: boolean;
}

const FIELDS: readonly FieldSpec[] = [
  { form: 'spherical', index: 0, name: 'sph-rho', symbol: 'ρ', min: 0, max: 5, step: 0.01, angle: false },
  { form: 'spherical', index: 1, name: 'sph-theta', symbol: 'θ', min: -180, max: 180, step: 1, angle: true },
  { form: 'spherical', index: 2, name: 'sph-phi', symbol: 'φ', min: 0, max: 180, step: 1, angle: true },
  { form: 'cylindrical', index: 0, name: 'cyl-r', symbol: 'r', min: 0, max: 5, step: 0.01, angle: false },
  { form: 'cylindrical', index: 1, name: 'cyl-theta', symbol: 'θ', min: -180, max: 180, step: 1, angle: true },
  { form: 'cylindrical', index: 2, name: 'cyl-z', symbol: 'z', min: -5, max: 5, step: 0.01, angle: false },
];

// Their words are slots of the lesson's text (`editors-…`, listed in lesson.ts's `partSlots`).

/** The values a form's fields show, in interface units (degrees for θ and φ). */
function shownValues(m: CoordinatesModel, form: Form): Vec3 {
  return form === 'spherical'
    ? [m.spherical.rho, degrees(m.spherical.theta), degrees(m.spherical.phi)]
    : [m.cylindrical.r, degrees(m.cylindrical.theta), m.cylindrical.z];
}

/** The point whose `form` coordinates are `model`'s with component `index` replaced by `value`. */
export function pointFromEdit(model: CoordinatesModel, form: Form, index: 0 | 1 | 2, value: number): Vec3 {
  const v = [...shownValues(model, form)] as [number, number, number];
  v[index] = value;
  return form === 'spherical' ? sphericalToCartesian(v[0], radians(v[1]), radians(v[2])) : cylindricalToCartesian(v[0], radians(v[1]), v[2]);
}

/** A field's value: lengths to 0.01, angles to 0.1°, never −0. */
const fieldValue = (x: number, angle: boolean) => Number(x.toFixed(angle ? 1 : 2)) + 0;


/** Build the editors (main.ts places them after the kit's controls). */
export function createEditors(initial: CoordinatesModel, words: (slot: string) => string, lang: Lang): Editors {
  let model = initial;
  let setP: ((p: Vec3) => void) | null = null;
  let editing: HTMLInputElement | null = null;
  const heading = h('h2', { class: 'section-title', id: 'coord-editors-heading' });
  const note = h('p', { class: 'coord-editors__note' });
  const element = h('section', { class: 'controls coord-editors', id: 'coord-editors', 'aria-labelledby': heading.id }, heading);
  const labelSetters: ((w: (slot: string) => string) => void)[] = [];

  const rows = (['spherical', 'cylindrical'] as const).map((form) => {
    const legend = h('legend', { class: 'control__label' });
    const fieldset = h('fieldset', { class: 'control control--vector', 'data-form': form }, legend);
    labelSetters.push((w) => (legend.textContent = w(`editors-${form}`)));
    const fields = FIELDS.filter((f) => f.form === form).map((f) => {
      const id = `edit-${f.name}`;
      const range = h('input', { type: 'range', id, name: f.name, min: f.min, max: f.max, step: f.step, class: 'control__range', disabled: true });
      // the kit's number field: either decimal mark, a text it cannot read refused with a message
      const field = buildNumberField({
        attrs: { disabled: true, 'data-edit-number': f.name },
        range: { min: f.min, max: f.max, step: f.angle ? 0.1 : 0.01 },
        lang,
        unit: f.angle ? '°' : '',
        fit: (x) => Math.min(f.max, Math.max(f.min, x)),
        current: () => fieldValue(shownValues(model, f.form)[f.index], f.angle),
        commit: (x) => {
          editing = number;
          commit(x);
        },
      });
      const number = field.input;
      const label = h('label', { class: 'control__component', for: id }, f.symbol);
      const row = h('div', { class: 'control__inputs' }, label, range, number);
      if (f.angle) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, '°'));
      row.append(field.message);
      fieldset.append(row);
      labelSetters.push((w) => {
        range.setAttribute('aria-label', w(`editors-${f.name}`) + (f.angle ? ' (°)' : ''));
        number.setAttribute('aria-label', w(`editors-${f.name}`) + (f.angle ? ' (°)' : ''));
      });
      const commit = (x: number) => {
        if (!setP || !Number.isFinite(x)) return;
        setP(pointFromEdit(model, f.form, f.index, Math.min(f.max, Math.max(f.min, x))));
      };
      // While the learner drags a slider or types in a field, that element keeps their value;
      // once they let go (change, blur) it shows the point's true coordinate again.
      const release = (el: HTMLInputElement) => {
        if (editing === el) editing = null;
        show(f, range, number);
      };
      range.addEventListener('input', () => {
        editing = range;
        commit(Number(range.value));
      });
      range.addEventListener('change', () => release(range));
      range.addEventListener('blur', () => release(range));
      number.addEventListener('change', () => release(number));
      number.addEventListener('blur', () => release(number));
      return { f, range, number, field };
    });
    element.append(fieldset);
    return fields;
  });
  element.append(note);
  labelSetters.push((w) => {
    heading.textContent = w('editors-heading');
    note.textContent = w('editors-note');
  });

  function show(f: FieldSpec, range: HTMLInputElement, number: HTMLInputElement): void {
    const x = shownValues(model, f.form)[f.index];
    if (editing !== range) range.value = String(x);
    if (editing !== number) fieldOf.get(number)?.show(fieldValue(x, f.angle));
  }

  const all = rows.flat();
  const fieldOf = new Map(all.map((e) => [e.number, e.field]));
  const editors: Editors = {
    element,
    show(m) {
      model = m;
      for (const { f, range, number } of all) show(f, range, number);
    },
    setWords(w, l) {
      labelSetters.forEach((s) => s(w));
      for (const { field } of all) field.setLang(l);
    },
    connect(fn) {
      setP = fn;
      for (const { range, number } of all) {
        range.disabled = false;
        number.disabled = false;
      }
    },
  };
  editors.setWords(words, lang);
  editors.show(initial);
  return editors;
}
