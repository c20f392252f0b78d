import fc from 'fast-check';
import { describe, expect, expectTypeOf, it } from 'vitest';
import type { Quat, Vec3 } from '../../../src/math/types';
import {
  angle, choice, clampValue, defaults, degrees, integer, isDefault, length, paramToString, parseKitOptions,
  parseParam, parseParams, quaternion, radians, serializeParams, vec3,
  type ParamSpec, type ParamValue, type ParamValues,
} from '../../../src/kit/params';

const L = { fr: 'étiquette', en: 'label' };

// One parameter of every kind, as a lesson would declare them.
const specs = [
  length('rho', { fr: 'ρ (distance)', en: 'ρ (distance)' }, { min: 1, max: 20, step: 0.1, default: 6, unit: 'u' }),
  angle('theta', { fr: 'θ (azimut)', en: 'θ (azimuth)' }, { min: -180, max: 180, step: 1, default: 30, wrap: true }),
  angle('phi', { fr: 'φ', en: 'φ' }, { min: 0, max: 180, step: 0.5, default: 60 }),
  integer('l', L, { min: 1, max: 5, default: 2 }),
  choice('mode', L, { options: [{ value: 'parallel', label: L }, { value: 'perspective', label: L }], default: 'perspective' }),
  vec3('axis', L, { min: -1, max: 1, step: 0.01, default: [0, -1, 1] }),
  quaternion('q', L, { min: -1, max: 1, step: 0.001, default: [1, 0, 0, 0] }),
] as const;
type Values = ParamValues<typeof specs>;
const byName = Object.fromEntries(specs.map((s) => [s.name, s])) as Record<keyof Values, ParamSpec>;

function parseOne(name: keyof Values, text: string) {
  const { values, notices } = parseParams(specs, new URLSearchParams([[name, text]]));
  return { value: values[name] as ParamValue, notices };
}

describe('declarations', () => {
  it('infers the value types of a lesson from its specs', () => {
    expectTypeOf<Values>().toEqualTypeOf<{
      readonly rho: number; readonly theta: number; readonly phi: number; readonly l: number;
      readonly mode: 'parallel' | 'perspective'; readonly axis: Vec3; readonly q: Quat;
    }>();
  });

  it('holds the declaration as frozen data, with the defaults filled in', () => {
    const theta = byName.theta;
    expect(theta).toMatchObject({ kind: 'angle', name: 'theta', min: -180, max: 180, step: 1, wrap: true, default: 30 });
    expect(byName.phi).toMatchObject({ wrap: false });
    expect(byName.axis).toMatchObject({ min: [-1, -1, -1], max: [1, 1, 1] });
    expect(byName.q).toMatchObject({ allowZero: false });
    expect(Object.isFrozen(theta)).toBe(true);
    expect(Object.isFrozen(byName.axis.default)).toBe(true);
  });

  it('rejects a broken declaration at once', () => {
    const o = { min: 0, max: 10, step: 1, default: 5 };
    expect(() => angle('lang', L, o)).toThrow(/reserved/);
    expect(() => angle('present', L, o)).toThrow(/reserved/);
    expect(() => angle('a b', L, o)).toThrow(/name/);
    expect(() => angle('', L, o)).toThrow(/name/);
    expect(() => angle('x', L, { ...o, default: 11 })).toThrow(/default 11/);
    expect(() => angle('x', L, { ...o, default: 5.5 })).toThrow(/default 5.5/); // off the grid
    expect(() => angle('x', L, { ...o, step: 0 })).toThrow(/step/);
    expect(() => angle('x', L, { ...o, step: NaN })).toThrow(/step/);
    expect(() => length('x', L, { ...o, min: 20 })).toThrow(/min ≤ max/);
    expect(() => length('x', L, { ...o, max: Infinity })).toThrow(/finite/);
    expect(() => integer('x', L, { min: 0.5, max: 3, default: 1 })).toThrow(/integer/);
    expect(() => choice('x', L, { options: [], default: 'a' as never })).toThrow(/options/);
    expect(() => choice('x', L, { options: [{ value: 'a', label: L }, { value: 'a', label: L }], default: 'a' })).toThrow(/distinct/);
    // @ts-expect-error the default must be one of the options (checked by the type too)
    expect(() => choice('x', L, { options: [{ value: 'a', label: L }], default: 'b' })).toThrow(/default b/);
    expect(() => vec3('x', L, { min: -1, max: 1, step: 0.1, default: [0, 2, 0] })).toThrow(/default 0,2,0/);
    expect(() => vec3('x', L, { min: [0, 0, 0], max: [1, -1, 1], step: 0.1, default: [0, 0, 0] })).toThrow(/min ≤ max/);
    expect(() => quaternion('x', L, { min: -1, max: 1, step: 0.1, default: [0, 0, 0, 0] })).toThrow(/default 0,0,0,0/);
    expect(quaternion('x', L, { min: -1, max: 1, step: 0.1, default: [0, 0, 0, 0], allowZero: true }).default).toEqual([0, 0, 0, 0]);
  });

  it('refuses two parameters with one name', () => {
    expect(() => parseParams([specs[0], specs[0]], '')).toThrow(/declared twice/);
  });
});

describe('radians and degrees', () => {
  it('converts exactly where the slides need it', () => {
    expect(radians(180)).toBe(Math.PI);
    expect(radians(90)).toBe(Math.PI / 2);
    expect(radians(-360)).toBe(-2 * Math.PI);
    expect(degrees(Math.PI)).toBe(180);
    expect(degrees(Math.PI / 2)).toBe(90);
  });
  it('are inverse to each other', () => {
    fc.assert(fc.property(fc.double({ min: -720, max: 720, noNaN: true }), (d) => {
      expect(degrees(radians(d))).toBeCloseTo(d, 10);
    }));
  });
});

describe('parseParams', () => {
  it('takes the defaults silently when the query is empty or unrelated', () => {
    for (const q of ['', '?', 'foo=1&lang=fr&present=1', new URLSearchParams()]) {
      const r = parseParams(specs, q);
      expect(r.values).toEqual(defaults(specs));
      expect(r.notices).toEqual([]);
    }
  });

  it('reads valid values in interface units, from a string (with or without ?) or URLSearchParams', () => {
    const expected = { rho: 6.5, theta: -45, phi: 90, l: 3, mode: 'parallel', axis: [0, -1, 1], q: [0.5, 0.5, 0.5, 0.5] };
    const text = 'rho=6.5&theta=-45&phi=90&l=3&mode=parallel&axis=0,-1,1&q=0.5,0.5,0.5,0.5';
    for (const q of [text, `?${text}`, new URLSearchParams(text), text.replace('axis=0,-1,1', 'axis=0%2C-1%2C1')]) {
      const r = parseParams(specs, q);
      expect(r.values).toEqual(expected);
      expect(r.notices).toEqual([]);
    }
  });

  it('uses the first of a repeated key', () => {
    expect(parseParams(specs, 'theta=10&theta=20').values.theta).toBe(10);
  });

  it('snaps silently onto the step grid, with no floating-point noise', () => {
    expect(parseOne('theta', '29.999999999')).toEqual({ value: 30, notices: [] });
    expect(parseOne('theta', '30.4')).toEqual({ value: 30, notices: [] });
    expect(parseOne('rho', '0.30000000000000004e1')).toEqual({ value: 3, notices: [] });
    expect(parseOne('rho', '2.345')).toEqual({ value: 2.3, notices: [] });
    expect(parseOne('phi', '45.3')).toEqual({ value: 45.5, notices: [] });
    expect(parseOne('axis', '0.333333,0.1,-0.126')).toEqual({ value: [0.33, 0.1, -0.13], notices: [] });
    expect(parseOne('theta', '+12')).toEqual({ value: 12, notices: [] });
    expect(parseParams(specs, 'theta=+12').values.theta).toBe(12); // a query's '+' decodes to a space: trimmed
    expect(parseOne('theta', '1e1')).toEqual({ value: 10, notices: [] });
  });

  it('reads -0 as 0', () => {
    const { value, notices } = parseOne('theta', '-0');
    expect(Object.is(value, 0)).toBe(true);
    expect(notices).toEqual([]);
    const axis = parseOne('axis', '-0,-0.001,0').value as Vec3;
    expect(axis.every((x) => Object.is(x, 0) || x === -1 || x === 1)).toBe(true);
    expect(axis).toEqual([0, 0, 0]);
  });

  it('clamps an out-of-range number, with a notice saying what was used', () => {
    expect(parseOne('rho', '1e308')).toEqual({ value: 20, notices: [{ param: 'rho', kind: 'clamped', given: '1e308', used: '20' }] });
    expect(parseOne('rho', '-1e308')).toEqual({ value: 1, notices: [{ param: 'rho', kind: 'clamped', given: '-1e308', used: '1' }] });
    expect(parseOne('phi', '181')).toEqual({ value: 180, notices: [{ param: 'phi', kind: 'clamped', given: '181', used: '180' }] });
    expect(parseOne('l', '99')).toEqual({ value: 5, notices: [{ param: 'l', kind: 'clamped', given: '99', used: '5' }] });
    expect(parseOne('axis', '5,0,-7')).toEqual({
      value: [1, 0, -1], notices: [{ param: 'axis', kind: 'clamped', given: '5,0,-7', used: '1,0,-1' }],
    });
    expect(parseOne('q', '2,0,0,0')).toEqual({
      value: [1, 0, 0, 0], notices: [{ param: 'q', kind: 'clamped', given: '2,0,0,0', used: '1,0,0,0' }],
    });
  });

  it('wraps a wrapping angle into its range silently (the same angle)', () => {
    expect(parseOne('theta', '190')).toEqual({ value: -170, notices: [] });
    expect(parseOne('theta', '-190')).toEqual({ value: 170, notices: [] });
    expect(parseOne('theta', '720')).toEqual({ value: 0, notices: [] });
    expect(parseOne('theta', '180')).toEqual({ value: 180, notices: [] }); // the bounds themselves stay
    expect(parseOne('theta', '-180')).toEqual({ value: -180, notices: [] });
    const big = parseOne('theta', '1e308');
    expect(big.notices).toEqual([]);
    expect(big.value).toBeGreaterThanOrEqual(-180);
    expect(big.value).toBeLessThanOrEqual(180);
  });

  // [param, URL text, why it is not a value]
  const invalid: [keyof Values, string, string][] = [
    ['theta', 'abc', 'not a number'],
    ['theta', 'NaN', 'NaN'],
    ['theta', 'Infinity', 'Infinity'],
    ['theta', '-Infinity', '-Infinity'],
    ['theta', '1e400', 'overflows to Infinity'],
    ['theta', '', 'empty'],
    ['theta', '   ', 'blank'],
    ['theta', '0x10', 'hexadecimal'],
    ['theta', '1,5', 'decimal comma'],
    ['theta', '12abc', 'trailing garbage'],
    ['theta', '<script>alert(1)</script>', 'markup'],
    ['rho', '1'.repeat(10_000), 'a 10 kB string'],
    ['l', '2.5', 'not an integer'],
    ['l', 'two', 'not a number'],
    ['mode', 'Perspective', 'case differs'],
    ['mode', 'orthographic', 'not an option'],
    ['mode', '', 'empty'],
    ['axis', '1,2', 'two components'],
    ['axis', '1,0,0,0', 'four components'],
    ['axis', '1,,0', 'an empty component'],
    ['axis', '0,x,1', 'a bad component'],
    ['axis', 'NaN,0,0', 'a NaN component'],
    ['axis', '', 'empty'],
    ['axis', ','.repeat(10_000), 'a 10 kB string of commas'],
    ['q', '1,0,0', 'three components'],
    ['q', '0,0,0,0', 'the zero quaternion'],
    ['q', '0.0001,0,0,0', 'zero once on the step grid'],
  ];
  it.each(invalid)('%s=%j (%s) takes the default with an invalid notice', (name, text) => {
    const spec = byName[name];
    const { value, notices } = parseOne(name, text);
    expect(value).toEqual(spec.default);
    expect(notices).toHaveLength(1);
    expect(notices[0]).toMatchObject({ param: name, kind: 'invalid', used: paramToString(spec, spec.default as never) });
  });

  it('keeps the given text short and inert for display', () => {
    expect(parseOne('theta', '<script>alert(1)</script>').notices[0]!.given).toBe('<script>alert(1)</script>');
    const long = parseOne('rho', 'x'.repeat(10_000)).notices[0]!.given;
    expect(long).toBe('x'.repeat(40) + '…');
    const controls = parseOne('theta', 'a\u0000b\nc\u202ed').notices[0]!.given;
    expect(controls).toBe('a\ufffdb\ufffdc\ufffdd');
    const emoji = parseOne('theta', '😀'.repeat(50)).notices[0]!.given; // cut between characters, not surrogates
    expect(emoji).toBe('😀'.repeat(40) + '…');
  });

  it('accepts a zero quaternion where the declaration allows it', () => {
    const q0 = quaternion('q', L, { min: -1, max: 1, step: 0.01, default: [1, 0, 0, 0], allowZero: true });
    expect(parseParams([q0], 'q=0,0,0,0')).toEqual({ values: { q: [0, 0, 0, 0] }, notices: [] });
  });

  it('never throws and always returns valid values, whatever the query', () => {
    const text = fc.oneof(fc.string(), fc.string({ unit: 'grapheme' }), fc.double().map(String),
      fc.array(fc.double().map(String), { maxLength: 5 }).map((xs) => xs.join(',')));
    fc.assert(fc.property(fc.dictionary(fc.constantFrom(...specs.map((s) => s.name), 'lang', 'x'), text), (entries) => {
      const { values, notices } = parseParams(specs, new URLSearchParams(entries));
      for (const spec of specs) {
        const v = values[spec.name] as ParamValue;
        expect(clampValue(spec, v as never)).toEqual(v); // valid: a fixed point of clampValue
      }
      for (const n of notices) expect(Array.from(n.given).length).toBeLessThanOrEqual(41);
    }));
  });
});

describe('parseParam', () => {
  it('reads one value: absent is the default, silently', () => {
    expect(parseParam(byName.theta, null)).toEqual({ value: 30, notice: null });
    expect(parseParam(byName.theta, '45')).toEqual({ value: 45, notice: null });
    expect(parseParam(byName.theta, 'x')).toEqual({ value: 30, notice: { param: 'theta', kind: 'invalid', given: 'x', used: '30' } });
  });
});

describe('parseKitOptions', () => {
  const cases: [string, 'fr' | 'en' | null, boolean, string[]][] = [
    ['', null, false, []],
    ['lang=fr', 'fr', false, []],
    ['lang=EN', 'en', false, []],
    ['lang=de', null, false, ['lang']],
    ['lang=', null, false, ['lang']],
    ['lang=<script>', null, false, ['lang']],
    ['present=1', null, true, []],
    ['present', null, true, []],
    ['present=true', null, true, []],
    ['present=0', null, false, []],
    ['present=false', null, false, []],
    ['present=yes', null, false, ['present']],
    ['?lang=en&present=1&theta=4', 'en', true, []],
    ['embed=yes&present=maybe', null, false, ['present', 'embed']],
  ];
  it.each(cases)('%j → lang %s, present %s', (query, lang, present, noticeParams) => {
    const r = parseKitOptions(query);
    expect({ lang: r.lang, present: r.present }).toEqual({ lang, present });
    expect(r.notices.map((n) => n.param)).toEqual(noticeParams);
    expect(r.notices.every((n) => n.kind === 'invalid')).toBe(true);
  });
  it('reads embed=1 as present is read: 1, true or bare is on; 0, false or absent off', () => {
    const embed = (q: string) => parseKitOptions(q).embed;
    expect(['embed=1', 'embed', 'embed=TRUE', 'lang=fr&embed=1'].map(embed)).toEqual([true, true, true, true]);
    expect(['', 'embed=0', 'embed=false', 'embed=no', 'present=1'].map(embed)).toEqual([false, false, false, false, false]);
    expect(parseKitOptions('embed=no').notices).toEqual([{ param: 'embed', kind: 'invalid', given: 'no', used: '0' }]);
  });

  it('says the kit chooses the language when lang is bad', () => {
    expect(parseKitOptions('lang=de').notices).toEqual([{ param: 'lang', kind: 'invalid', given: 'de', used: null }]);
  });
});

describe('serializeParams', () => {
  it('writes every parameter in declaration order, shortest numbers, vectors as x,y,z', () => {
    expect(serializeParams(specs, defaults(specs))).toBe('rho=6&theta=30&phi=60&l=2&mode=perspective&axis=0,-1,1&q=1,0,0,0');
    const v: Values = { rho: 1.3, theta: -0, phi: 90.5, l: 5, mode: 'parallel', axis: [0.01, -0.5, 1], q: [0.001, 0, 0, -1] };
    expect(serializeParams(specs, v, { lang: 'fr', present: true }))
      .toBe('rho=1.3&theta=0&phi=90.5&l=5&mode=parallel&axis=0.01,-0.5,1&q=0.001,0,0,-1&lang=fr&present=1');
    expect(serializeParams(specs, v, { lang: null, present: false })).not.toMatch(/lang|present/);
    expect(serializeParams(specs, v, { lang: 'en', embed: true })).toBe('rho=1.3&theta=0&phi=90.5&l=5&mode=parallel&axis=0.01,-0.5,1&q=0.001,0,0,-1&lang=en&embed=1');
  });

  it('writes only valid values, even when given bad ones', () => {
    const bad = { ...defaults(specs), rho: NaN, phi: 1e308, axis: [1, 2] as unknown as Vec3 };
    expect(serializeParams(specs, bad)).toBe('rho=6&theta=30&phi=180&l=2&mode=perspective&axis=0,-1,1&q=1,0,0,0');
  });

  it('percent-encodes what must be, e.g. a choice value or an exponent sign', () => {
    const odd = choice('c', L, { options: [{ value: 'a&b=c d', label: L }], default: 'a&b=c d' });
    const huge = length('x', L, { min: 0, max: 1e22, step: 1, default: 1e21 });
    const text = serializeParams([odd, huge], { c: 'a&b=c d', x: 1e21 });
    expect(text).toBe('c=a%26b%3Dc%20d&x=1e%2B21');
    expect(parseParams([odd, huge], text)).toEqual({ values: { c: 'a&b=c d', x: 1e21 }, notices: [] });
  });

  // Any value a control could produce, made valid by clampValue.
  const anyValues: fc.Arbitrary<Values> = fc.record({
    rho: fc.double(), theta: fc.double(), phi: fc.double({ min: -10, max: 200 }), l: fc.integer({ min: -10, max: 10 }),
    mode: fc.constantFrom('parallel', 'perspective'),
    axis: fc.tuple(fc.double({ min: -1.5, max: 1.5 }), fc.double({ min: -1.5, max: 1.5 }), fc.double({ min: -1.5, max: 1.5 })),
    q: fc.tuple(fc.double({ min: -1, max: 1 }), fc.double({ min: -1, max: 1 }), fc.double({ min: -1, max: 1 }), fc.double({ min: -1, max: 1 })),
  }).map((raw) => Object.fromEntries(specs.map((s) => [s.name, clampValue(s, raw[s.name] as never)])) as Values);

  it('round-trips: parseParams(serializeParams(v)) = v, with no notice, for every valid v', () => {
    fc.assert(fc.property(anyValues, fc.constantFrom('fr', 'en', null), fc.boolean(), fc.boolean(), (v, lang, present, embed) => {
      const text = serializeParams(specs, v, { lang, present, embed });
      expect(parseParams(specs, text)).toEqual({ values: v, notices: [] });
      expect(parseKitOptions(text)).toEqual({ lang, present, embed, notices: [] });
      expect(text).not.toMatch(/e[+-]|%2B|-0[,&]|-0$/); // ordinary values: no exponent, no -0
    }));
  });

  it('round-trips on a fine grid too (step 1e-7: values near zero print with an exponent)', () => {
    const fine = length('x', L, { min: -1, max: 1, step: 1e-7, default: 0 });
    fc.assert(fc.property(fc.integer({ min: 0, max: 2e7 }), (k) => {
      const x = clampValue(fine, -1 + k * 1e-7);
      expect(parseParams([fine], serializeParams([fine], { x }))).toEqual({ values: { x }, notices: [] });
    }));
  });
});

describe('clampValue, isDefault', () => {
  it('brings any control value onto a valid one', () => {
    expect(clampValue(byName.rho, 25)).toBe(20);
    expect(clampValue(byName.rho, 6.04999)).toBe(6);
    expect(clampValue(byName.rho, NaN)).toBe(6);
    expect(clampValue(byName.theta, 200)).toBe(-160);
    expect(Object.is(clampValue(byName.theta, -0), 0)).toBe(true);
    expect(clampValue(byName.l, 3.7)).toBe(4);
    expect(clampValue(byName.axis, [2, 0.004, -0.006])).toEqual([1, 0, -0.01]);
    expect(clampValue(byName.axis, [1, 2] as unknown as Vec3)).toEqual([0, -1, 1]);
    expect(clampValue(byName.q, [0, 0, 0, 0])).toEqual([1, 0, 0, 0]);
    expect(clampValue(byName.mode, 'nope' as never)).toBe('perspective');
  });

  it('is idempotent and stays in range', () => {
    fc.assert(fc.property(fc.double(), (x) => {
      for (const spec of [byName.rho, byName.theta, byName.phi, byName.l]) {
        const once = clampValue(spec, x as never) as number;
        expect(clampValue(spec, once as never)).toBe(once);
        if (spec.kind !== 'choice' && spec.kind !== 'lattice' && typeof spec.min === 'number' && typeof spec.max === 'number') {
          expect(once).toBeGreaterThanOrEqual(spec.min);
          expect(once).toBeLessThanOrEqual(spec.max);
        }
      }
    }));
  });

  it('keeps the highest grid value when max is not on the grid', () => {
    const odd = length('x', L, { min: 0, max: 10, step: 4, default: 4 });
    expect(clampValue(odd, 10)).toBe(8);
    expect(parseParams([odd], 'x=11')).toEqual({ values: { x: 8 }, notices: [{ param: 'x', kind: 'clamped', given: '11', used: '8' }] });
  });

  it('tells a default from a changed value', () => {
    expect(isDefault(byName.theta, 30)).toBe(true);
    expect(isDefault(byName.theta, 31)).toBe(false);
    expect(isDefault(byName.axis, [0, -1, 1])).toBe(true);
    expect(isDefault(byName.axis, [0, 1, 1])).toBe(false);
    expect(isDefault(byName.mode, 'perspective')).toBe(true);
  });
});
