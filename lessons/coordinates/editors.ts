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
import type { Lang } from '../../src/kit/i18n';
import { degrees, radians } from '../../src/kit/params';
import { h } from '../../src/kit/dom/html';
import type { CoordinatesModel } from './lesson';

export interface Editors {
  readonly element: HTMLElement;
  /** Show the model's spherical and cylindrical forms (a field being edited is left alone). */
  show(model: CoordinatesModel): void;
  setLang(lang: Lang): void;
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
  readonly label: { fr: string; en: string };
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly angle: boolean;
}

const FIELDS: readonly FieldSpec[] = [
  { form: 'spherical', index: 0, name: 'sph-rho', symbol: 'ρ', label: { fr: 'ρ (distance à O)', en: 'ρ (distance to O)' }, min: 0, max: 5, step: 0.01, angle: false },
  { form: 'spherical', index: 1, name: 'sph-theta', symbol: 'θ', label: { fr: 'θ (azimut)', en: 'θ (azimuth)' }, min: -180, max: 180, step: 1, angle: true },
  { form: 'spherical', index: 2, name: 'sph-phi', symbol: 'φ', label: { fr: 'φ (angle depuis k)', en: 'φ (angle from k)' }, min: 0, max: 180, step: 1, angle: true },
  { form: 'cylindrical', index: 0, name: 'cyl-r', symbol: 'r', label: { fr: 'r (distance à l’axe z)', en: 'r (distance to the z axis)' }, min: 0, max: 5, step: 0.01, angle: false },
  { form: 'cylindrical', index: 1, name: 'cyl-theta', symbol: 'θ', label: { fr: 'θ (azimut)', en: 'θ (azimuth)' }, min: -180, max: 180, step: 1, angle: true },
  { form: 'cylindrical', index: 2, name: 'cyl-z', symbol: 'z', label: { fr: 'z (hauteur)', en: 'z (height)' }, min: -5, max: 5, step: 0.01, angle: false },
];

const TITLES = {
  spherical: { fr: 'Modifier P en sphériques (ρ, θ, φ)', en: 'Edit P in spherical form (ρ, θ, φ)' },
  cylindrical: { fr: 'Modifier P en cylindriques (r, θ, z)', en: 'Edit P in cylindrical form (r, θ, z)' },
};
const HEADING = { fr: 'Les autres formes de P', en: 'The other forms of P' };
const NOTE = {
  fr: 'Ces champs réécrivent P = (x, y, z), qui reste la seule valeur de la leçon (dans l’URL aussi).',
  en: 'These fields rewrite P = (x, y, z), which stays the lesson’s one value (in the URL too).',
};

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

/** Text for a field: lengths to 0.01, angles to 0.1°, never "-0". */
const fieldText = (x: number, angle: boolean) => String(Number(x.toFixed(angle ? 1 : 2)) + 0);


/** Build the editors (main.ts places them after the kit's controls). */
export function createEditors(initial: CoordinatesModel, lang: Lang): Editors {
  let model = initial;
  let setP: ((p: Vec3) => void) | null = null;
  let editing: HTMLInputElement | null = null;
  const heading = h('h2', { class: 'section-title', id: 'coord-editors-heading' });
  const note = h('p', { class: 'coord-editors__note' });
  const element = h('section', { class: 'controls coord-editors', id: 'coord-editors', 'aria-labelledby': heading.id }, heading);
  const labelSetters: ((l: Lang) => void)[] = [];

  const rows = (['spherical', 'cylindrical'] as const).map((form) => {
    const legend = h('legend', { class: 'control__label' });
    const fieldset = h('fieldset', { class: 'control control--vector', 'data-form': form }, legend);
    labelSetters.push((l) => (legend.textContent = TITLES[form][l]));
    const fields = FIELDS.filter((f) => f.form === form).map((f) => {
      const id = `edit-${f.name}`;
      const range = h('input', { type: 'range', id, name: f.name, min: f.min, max: f.max, step: f.step, class: 'control__range', disabled: true });
      const number = h('input', { type: 'number', min: f.min, max: f.max, step: f.angle ? 0.1 : 0.01, class: 'control__number', inputmode: 'decimal', disabled: true, 'data-edit-number': f.name });
      const label = h('label', { class: 'control__component', for: id }, f.symbol);
      const row = h('div', { class: 'control__inputs' }, label, range, number);
      if (f.angle) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, '°'));
      fieldset.append(row);
      labelSetters.push((l) => {
        range.setAttribute('aria-label', f.label[l] + (f.angle ? ' (°)' : ''));
        number.setAttribute('aria-label', f.label[l] + (f.angle ? ' (°)' : ''));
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
      number.addEventListener('input', () => {
        const x = number.value.trim() === '' ? NaN : Number(number.value);
        if (Number.isFinite(x) && x >= f.min && x <= f.max) {
          editing = number;
          commit(x);
        }
      });
      number.addEventListener('change', () => {
        if (number.value.trim() !== '') commit(Number(number.value));
        release(number);
      });
      number.addEventListener('blur', () => release(number));
      return { f, range, number };
    });
    element.append(fieldset);
    return fields;
  });
  element.append(note);
  labelSetters.push((l) => {
    heading.textContent = HEADING[l];
    note.textContent = NOTE[l];
  });

  function show(f: FieldSpec, range: HTMLInputElement, number: HTMLInputElement): void {
    const x = shownValues(model, f.form)[f.index];
    if (editing !== range) range.value = String(x);
    if (editing !== number) number.value = fieldText(x, f.angle);
  }

  const all = rows.flat();
  const editors: Editors = {
    element,
    show(m) {
      model = m;
      for (const { f, range, number } of all) show(f, range, number);
    },
    setLang(l) {
      labelSetters.forEach((s) => s(l));
    },
    connect(fn) {
      setP = fn;
      for (const { range, number } of all) {
        range.disabled = false;
        number.disabled = false;
      }
    },
  };
  editors.setLang(lang);
  editors.show(initial);
  return editors;
}
