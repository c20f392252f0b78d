// The `chain` parameter kind (src/kit/params.ts): a list of steps `T(1,0,0);Rz(30)` in the URL,
// validated step by step, with a maximum length; unreadable steps are dropped with a notice.
import fc from 'fast-check';
import { describe, expect, expectTypeOf, it } from 'vitest';
import { chain } from '../../../src/kit/params/chain';
import {
  chainOp, clampValue, defaults, isDefault, parseParam, parseParams, paramToString, serializeParams,
  type ChainStep, type ParamValues,
} from '../../../src/kit/params';

const L = { fr: 'étiquette', en: 'label' };
const f = (name: string, min: number, max: number, step: number, dflt: number, wrap = false) => ({ name, label: L, min, max, step, default: dflt, wrap });
const ops = [
  { id: 'T', label: L, fields: [f('x', -5, 5, 0.1, 0), f('y', -5, 5, 0.1, 0), f('z', -5, 5, 0.1, 0)] },
  { id: 'Rz', label: L, fields: [f('a', -180, 180, 1, 0, true)] },
  { id: 'S', label: L, fields: [f('x', -3, 3, 0.1, 1), f('y', -3, 3, 0.1, 1), f('z', -3, 3, 0.1, 1)] },
];
const spec = chain('chain', L, { ops, maxLength: 4, default: [{ op: 'T', args: [1, 0, 0] }, { op: 'Rz', args: [30] }] });
const specs = [spec] as const;
const parse = (text: string) => parseParam(spec, text);

describe('chain: declaration', () => {
  it('types its value as a list of steps and holds frozen data', () => {
    expectTypeOf<ParamValues<typeof specs>>().toEqualTypeOf<{ readonly chain: readonly ChainStep[] }>();
    expect(Object.isFrozen(spec)).toBe(true);
    expect(Object.isFrozen(spec.default)).toBe(true);
    expect(Object.isFrozen(spec.default[0]!.args)).toBe(true);
    expect(spec).toMatchObject({ kind: 'chain', min: 0, max: 4, prefix: 'M' });
    expect(chainOp(spec, 'Rz')?.fields.map((x) => x.name)).toEqual(['a']);
    expect(chainOp(spec, 'rz')).toBeUndefined();
    expect(defaults(specs)).toEqual({ chain: [{ op: 'T', args: [1, 0, 0] }, { op: 'Rz', args: [30] }] });
  });

  it('throws on a declaration the page could not use', () => {
    const bad = (o: Partial<Parameters<typeof chain>[2]>) => () => chain('c', L, { ops, maxLength: 3, default: [], ...o });
    expect(bad({ ops: [] })).toThrow(/needs operations/);
    expect(bad({ maxLength: 0 })).toThrow(/lengths/);
    expect(bad({ maxLength: 2.5 })).toThrow(/lengths/);
    expect(bad({ minLength: 4 })).toThrow(/lengths/);
    expect(bad({ ops: [ops[0]!, ops[0]!] })).toThrow(/distinct/);
    expect(bad({ ops: [{ id: 'R-z', label: L, fields: [] }] })).toThrow(/letter/);
    expect(bad({ ops: [{ id: 'R', label: L, fields: [f('a', 0, 1, 0, 0)] }] })).toThrow(/step/);
    expect(bad({ ops: [{ id: 'R', label: L, fields: [f('a', 0, 1, 0.5, 2)] }] })).toThrow(/default/);
    expect(bad({ ops: [{ id: 'T', label: L, fields: [f('x', 0, 1, 0.5, 0), f('x', 0, 1, 0.5, 0)] }] })).toThrow(/field names/);
    expect(bad({ default: [{ op: 'Q', args: [] }] })).toThrow(/default/);
    expect(bad({ default: [{ op: 'Rz', args: [400] }] })).toThrow(/default/);
    expect(() => chain('lang', L, { ops, maxLength: 3, default: [] })).toThrow(/reserved/);
  });
});

describe('chain: URL text', () => {
  it('reads steps, fits each number to its field, and writes them back readably', () => {
    expect(parse('T(1,2,3);Rz(45);S(2,1,1)')).toEqual({
      value: [{ op: 'T', args: [1, 2, 3] }, { op: 'Rz', args: [45] }, { op: 'S', args: [2, 1, 1] }], notice: null,
    });
    expect(parse(' T( 1 , 0.04 , -0 ) ; ').value).toEqual([{ op: 'T', args: [1, 0, 0] }]);
    expect(parse('Rz(200)')).toEqual({ value: [{ op: 'Rz', args: [-160] }], notice: null }); // wraps silently
    expect(serializeParams(specs, { chain: [{ op: 'T', args: [1, 0, 0] }, { op: 'Rz', args: [-30] }] })).toBe('chain=T(1,0,0);Rz(-30)');
  });

  it('the empty text is the empty chain; a missing key the default', () => {
    expect(parse('')).toEqual({ value: [], notice: null });
    expect(parseParam(spec, null).value).toBe(spec.default);
    expect(serializeParams(specs, { chain: [] })).toBe('chain=');
    expect(parseParams(specs, 'chain=').values.chain).toEqual([]);
  });

  it('clamps a number out of range with a clamped notice', () => {
    expect(parse('T(9,0,0)')).toEqual({
      value: [{ op: 'T', args: [5, 0, 0] }], notice: { param: 'chain', kind: 'clamped', given: 'T(9,0,0)', used: 'T(5,0,0)' },
    });
  });

  it('drops unreadable steps and steps beyond the maximum, with an invalid notice naming what is kept', () => {
    for (const text of ['T(1,0,0);Q(1);Rz(30)', 'T(1,0,0);Rz(1,2);Rz(30)', 'T(1,0,0);Rz(x);Rz(30)', 'T(1,0,0);Rz(NaN);Rz(30)', 'T(1,0,0);Rz30;Rz(30)', 'T(1,0,0);Rz(Infinity);Rz(30)']) {
      const r = parse(text);
      expect(r.value, text).toEqual([{ op: 'T', args: [1, 0, 0] }, { op: 'Rz', args: [30] }]);
      expect(r.notice, text).toMatchObject({ param: 'chain', kind: 'invalid', used: 'T(1,0,0);Rz(30)' });
    }
    const long = parse('Rz(1);Rz(2);Rz(3);Rz(4);Rz(5);Rz(6)');
    expect(long.value.map((s) => s.args[0])).toEqual([1, 2, 3, 4]);
    expect(long.notice?.kind).toBe('invalid');
  });

  it('a text with no readable step, or a huge one, gives the default with a notice; hostile text is cut', () => {
    for (const text of ['garbage', '<script>alert(1)</script>', ';;Q();', 'T(1,0,0)'.repeat(1000)]) {
      const r = parse(text);
      expect(r.value, text.slice(0, 20)).toBe(spec.default);
      expect(r.notice?.kind).toBe('invalid');
      expect(r.notice!.given.length).toBeLessThanOrEqual(41);
    }
  });

  it('respects a minimum length', () => {
    const one = chain('c', L, { ops, minLength: 1, maxLength: 3, default: [{ op: 'Rz', args: [0] }] });
    expect(parseParam(one, '').value).toBe(one.default);
    expect(parseParam(one, '').notice?.kind).toBe('invalid');
  });
});

describe('chain: values from the controls and the scene', () => {
  it('clampValue fits numbers, drops what is not a step, and cuts to the maximum', () => {
    expect(clampValue(spec, [{ op: 'T', args: [1.04, 7, -9] }])).toEqual([{ op: 'T', args: [1, 5, -5] }]);
    expect(clampValue(spec, [{ op: 'Rz', args: [30] }, { op: 'X', args: [] } as ChainStep, null as unknown as ChainStep])).toEqual([{ op: 'Rz', args: [30] }]);
    expect(clampValue(spec, 'T(1,0,0)' as unknown as ChainStep[])).toBe(spec.default);
    expect(clampValue(spec, Array(9).fill({ op: 'Rz', args: [5] })).length).toBe(4);
    expect(isDefault(spec, [{ op: 'T', args: [1, 0, 0] }, { op: 'Rz', args: [30] }])).toBe(true);
    expect(isDefault(spec, [{ op: 'Rz', args: [30] }, { op: 'T', args: [1, 0, 0] }])).toBe(false);
    expect(paramToString(spec, [{ op: 'S', args: [0.5, 1, -1] }])).toBe('S(0.5,1,-1)');
  });

  const stepArb = fc.oneof(
    fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })).map(([x, y, z]) => ({ op: 'T', args: [x / 10, y / 10, z / 10] })),
    fc.integer({ min: -179, max: 180 }).map((a) => ({ op: 'Rz', args: [a] })),
    fc.tuple(fc.integer({ min: -30, max: 30 }), fc.integer({ min: -30, max: 30 }), fc.integer({ min: -30, max: 30 })).map(([x, y, z]) => ({ op: 'S', args: [x / 10, y / 10, z / 10] })),
  );

  it('every valid chain round-trips through the URL with no notice, in order', () => {
    fc.assert(
      fc.property(fc.array(stepArb, { maxLength: 4 }), (steps) => {
        const back = parseParams(specs, serializeParams(specs, { chain: steps }));
        expect(back.notices).toEqual([]);
        expect(back.values.chain).toEqual(steps);
      }),
    );
  });

  it('clampValue is idempotent and its result is always a valid chain', () => {
    fc.assert(
      fc.property(fc.array(fc.oneof(stepArb, fc.record({ op: fc.constantFrom('T', 'Rz', 'S', 'Q'), args: fc.array(fc.double(), { maxLength: 4 }) })), { maxLength: 8 }), (steps) => {
        const once = clampValue(spec, steps as ChainStep[]);
        expect(clampValue(spec, once)).toEqual(once);
        expect(once.length).toBeLessThanOrEqual(4);
        expect(parse(paramToString(spec, once)).notice).toBeNull();
      }),
    );
  });
});
