// The number kind (src/kit/params/number.ts, the worked example of src/kit/params/README.md): a
// dimensionless number in [min, max] on its step grid, written with a point in the URL, typed in
// its field with either decimal mark; bad input refused with a message, nothing changed silently.
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, expectTypeOf, it } from 'vitest';
import { number, numberKind } from '../../../../src/kit/params/number';
import {
  clampValue, defaults, number as facadeNumber, parseParam, parseParams, serializeParams, type ParamValues,
} from '../../../../src/kit/params';
import { noticeText } from '../../../../src/kit/status';
import { ui } from '../../../../src/kit/ui';
import { loadUi } from '../../../../src/kit/ui-load';
import { buildControls } from '../../../../src/kit/dom/controls';
import { installFakeDocument, type, type FakeElement } from './fake-dom';

const t = number('t', { fr: 'paramètre t', en: 'parameter t' }, { min: 0, max: 1, step: 0.05, default: 0.5 });
const w = number('w', { fr: 'poids', en: 'weight' }, { min: -2.5, max: 4, step: 0.001, default: 1 });
const specs = [t, w] as const;
const L = { fr: 'x', en: 'x' };

describe('number(): the declaration', () => {
  it('is the facade’s builder; a frozen declaration of kind number whose value is a number', () => {
    expect(facadeNumber).toBe(number);
    expect(t).toMatchObject({ kind: 'number', name: 't', min: 0, max: 1, step: 0.05, default: 0.5 });
    expect(Object.isFrozen(t)).toBe(true);
    expect(defaults(specs)).toEqual({ t: 0.5, w: 1 });
    expectTypeOf<ParamValues<typeof specs>>().toEqualTypeOf<{ readonly t: number; readonly w: number }>();
  });

  it('refuses a bad declaration with a message naming the parameter and what is wrong', () => {
    const bad: [Parameters<typeof number>[2], RegExp][] = [
      [{ min: 0, max: 1, step: 0, default: 0 }, /^parameter 'x': step must be finite and > 0$/],
      [{ min: 0, max: 1, step: -0.1, default: 0 }, /step must be finite and > 0/],
      [{ min: 0, max: 1, step: NaN, default: 0 }, /step must be finite and > 0/],
      [{ min: 0, max: 1, step: Infinity, default: 0 }, /step must be finite and > 0/],
      [{ min: 2, max: 1, step: 0.1, default: 1 }, /min and max must be finite with min ≤ max/],
      [{ min: NaN, max: 1, step: 0.1, default: 1 }, /min and max must be finite/],
      [{ min: 0, max: Infinity, step: 0.1, default: 1 }, /min and max must be finite/],
      [{ min: 0, max: 1, step: 0.1, default: 2 }, /default 2 is not a valid value/],
      [{ min: 0, max: 1, step: 0.05, default: 0.33 }, /default 0.33 is not a valid value/],
    ];
    for (const [o, message] of bad) expect(() => number('x', L, o), JSON.stringify(o)).toThrow(message);
    expect(() => number('lang', L, { min: 0, max: 1, step: 0.1, default: 0 })).toThrow(/reserved/);
    expect(() => number('1t', L, { min: 0, max: 1, step: 0.1, default: 0 })).toThrow(/a name is a letter/);
    expect(() => number('x', L, { min: 0, max: 1, step: 0.1, default: 0 })).not.toThrow();
  });

  it('prints its French label as French is printed (the lesson types plain text)', () => {
    const k = number('k', { fr: "l'écart k : rapport", en: "k's gap: ratio" }, { min: 0, max: 1, step: 0.1, default: 0 });
    expect(k.label).toEqual({ fr: 'l’écart k\u202f: rapport', en: "k's gap: ratio" });
  });
});

describe('numberKind: bounds and step', () => {
  it('clamps what is out of range, says so, and never leaves [min, max]', () => {
    expect(numberKind.fit(t, 1.7)).toEqual({ value: 1, status: 'clamped' });
    expect(numberKind.fit(t, -3)).toEqual({ value: 0, status: 'clamped' });
    fc.assert(fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
      const { value, status } = numberKind.fit(w, x);
      expect(value).toBeGreaterThanOrEqual(w.min);
      expect(value).toBeLessThanOrEqual(w.max);
      expect(status).toBe(x < w.min || x > w.max ? 'clamped' : 'ok');
    }));
  });

  it('snaps onto the grid min + k·step, silently, without rounding noise or −0', () => {
    expect(numberKind.fit(t, 0.123)).toEqual({ value: 0.1, status: 'ok' });
    expect(numberKind.fit(t, 0.1 + 0.2)).toEqual({ value: 0.3, status: 'ok' });
    expect(numberKind.fit(w, -2.4996)).toEqual({ value: -2.5, status: 'ok' });
    const z = number('z', L, { min: -1, max: 1, step: 0.5, default: 0 });
    expect(Object.is(numberKind.fit(z, -0.1).value, 0)).toBe(true);
    fc.assert(fc.property(fc.double({ min: w.min, max: w.max, noNaN: true }), (x) => {
      const { value } = numberKind.fit(w, x);
      const k = (value - w.min) / w.step;
      expect(Math.abs(k - Math.round(k))).toBeLessThan(1e-6);
      expect(Math.abs(value - x)).toBeLessThanOrEqual(w.step / 2 + 1e-9);
      expect(String(value)).toMatch(/^-?\d+(\.\d{1,3})?$/);
    }));
  });

  it('takes the default, invalid, for a candidate that is no finite number', () => {
    for (const x of [NaN, Infinity, -Infinity, '0.5', null, undefined, [0.5]]) {
      expect(numberKind.fit(t, x), String(x)).toEqual({ value: 0.5, status: 'invalid' });
    }
  });
});

describe('number in the URL', () => {
  it('parse ∘ serialise is the identity on valid values', () => {
    fc.assert(fc.property(fc.integer({ min: 0, max: 20 }), fc.integer({ min: 0, max: 6500 }), (i, j) => {
      const values = { t: clampValue(t, i * 0.05), w: clampValue(w, -2.5 + j / 1000) };
      expect(parseParams(specs, serializeParams(specs, values))).toEqual({ values, notices: [] });
    }));
  });

  it('serialises any number as the valid value nearest to it, written shortest with a point', () => {
    expect(serializeParams(specs, { t: 0.25, w: -0.1 })).toBe('t=0.25&w=-0.1');
    expect(serializeParams(specs, { t: 7, w: 0.30000000000000004 }, { lang: 'fr' })).toBe('t=1&w=0.3&lang=fr');
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
      const parsed = parseParams(specs, serializeParams(specs, { t: x, w: x }));
      expect(parsed).toEqual({ values: { t: clampValue(t, x), w: clampValue(w, x) }, notices: [] });
    }));
  });

  it('reads a point, as the URL writes it; in the URL a comma is no number', () => {
    expect(parseParam(t, '0.25')).toEqual({ value: 0.25, notice: null });
    expect(parseParam(t, ' 0.25 ')).toEqual({ value: 0.25, notice: null });
    expect(parseParam(t, '25e-2')).toEqual({ value: 0.25, notice: null });
    expect(parseParam(t, null)).toEqual({ value: 0.5, notice: null });
    expect(parseParam(t, '0,25')).toEqual({ value: 0.5, notice: { param: 't', kind: 'invalid', given: '0,25', used: '0.5' } });
  });

  it('refuses bad input with a notice the page says in words, keeping the default', () => {
    for (const text of ['abc', '', 'NaN', 'Infinity', '0x10', '1e400', '1/2', '½', '0.5.1']) {
      expect(parseParam(t, text), JSON.stringify(text)).toEqual({ value: 0.5, notice: { param: 't', kind: 'invalid', given: text, used: '0.5' } });
    }
    const { notice } = parseParam(t, 'abc');
    expect(noticeText(notice!, specs, 'fr', ui.fr)).toBe('La valeur «\u202fabc\u202f» donnée pour paramètre t n’est pas valable\u202f: 0.5 est utilisé.');
    const out = parseParam(t, '7');
    expect(out).toEqual({ value: 1, notice: { param: 't', kind: 'clamped', given: '7', used: '1' } });
    expect(noticeText(out.notice!, specs, 'en', ui.en)).toBe('parameter t = 7 is outside the allowed range: 1 is used instead.');
  });
});

describe('number: its control, typed in as a learner would (a fake document)', () => {
  let remove = () => {};
  beforeAll(async () => {
    remove = installFakeDocument();
    // a page loads its language's words before it draws (mount.ts)
    await Promise.all([loadUi('fr'), loadUi('en')]);
  });
  afterAll(() => remove());

  const control = (lang: 'fr' | 'en', initial = 0.5) => {
    // the values reported, each once: a field reports a value as it is typed and again on Enter
    // (the store sees the second is no change)
    const changes: number[] = [];
    const controls = buildControls([t], { t: initial }, lang, (name, value) => {
      expect(name).toBe('t');
      if (changes.at(-1) !== value) changes.push(value as number);
    });
    const element = controls.element as unknown as FakeElement;
    return { controls, changes, element, field: element.byClass('control__number'), range: element.byClass('control__range'), message: element.byClass('control__error') };
  };

  it('on a French page reads 0,25 and 0.75 alike, and shows the comma', () => {
    const { changes, field, range } = control('fr');
    expect(field.value).toBe('0,5');
    type(field, '0,25');
    type(field, '0.75');
    expect(changes).toEqual([0.25, 0.75]);
    expect(field.value).toBe('0,75');
    expect(range.value).toBe('0.75');
    expect(range.getAttribute('step')).toBe('0.05');
  });

  it('on an English page reads 0,25 too, and shows the point', () => {
    const { changes, field } = control('en');
    expect(field.value).toBe('0.5');
    type(field, '0,25');
    expect(changes).toEqual([0.25]);
    expect(field.value).toBe('0.25');
  });

  it('refuses a text that is no number with a message, and keeps the last valid value', () => {
    const { changes, field, message } = control('fr');
    type(field, 'abc');
    expect(changes).toEqual([]);
    expect(field.getAttribute('aria-invalid')).toBe('true');
    expect(message.textContent).toMatch(/^«\u202fabc\u202f» n’est pas un nombre\u202f: la dernière valeur valable, 0,5, est gardée\./);
    type(field, '0,3');
    expect(changes).toEqual([0.3]);
    expect(field.getAttribute('aria-invalid')).toBeNull();
    expect(message.textContent).toBe('');
  });

  it('brings a value out of range or off the grid into it once the learner finishes, and says so', () => {
    const { changes, field, message } = control('fr');
    type(field, '3', false);
    expect(changes).toEqual([]); // still typing
    field.fire('keydown', { key: 'Enter' });
    expect(changes).toEqual([1]);
    expect(message.textContent).toBe('3 est hors de l’intervalle permis, de 0 à 1\u202f: 1 est utilisé.');
    type(field, '0,33');
    expect(changes).toEqual([1, 0.35]);
    expect(field.value).toBe('0,35');
    expect(message.textContent).toBe('0,33 n’est pas une valeur permise ici (pas de 0,05)\u202f: 0,35 est utilisé.');
  });

  it('↑ and ↓ step it on its grid (Shift: ten steps), within its range; the slider gives its nearest value', () => {
    const { changes, field, range } = control('en');
    field.fire('keydown', { key: 'ArrowUp' });
    field.fire('keydown', { key: 'ArrowUp', shiftKey: true });
    field.fire('keydown', { key: 'ArrowDown' });
    expect(changes).toEqual([0.55, 1, 0.95]);
    range.value = '0.63';
    range.fire('input');
    expect(changes.at(-1)).toBe(0.65);
    expect(field.value).toBe('0.65');
  });

  it('shows values it is given without reporting them, and changes language', () => {
    const { controls, changes, field, element } = control('fr');
    controls.set({ t: 0.15 });
    expect(field.value).toBe('0,15');
    controls.setLang('en');
    expect(field.value).toBe('0.15');
    expect(element.byClass('control__label').textContent).toBe('parameter t');
    expect(field.getAttribute('aria-label')).toBe('parameter t');
    expect(changes).toEqual([]);
  });
});
