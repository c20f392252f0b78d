// The chain kind at the module level (tests/unit/kit/chain-param.test.ts checks it through the facade).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { chain, chainKind, chainSpec, type ChainStep } from '../../../../src/kit/params/chain';

const label = { fr: 'x', en: 'x' };
const spec = chainSpec('chain', label, {
  ops: [
    { id: 'T', label, fields: ['x', 'y', 'z'].map((name) => ({ name, label, min: -5, max: 5, step: 0.1, default: 0 })) },
    { id: 'Rz', label, fields: [{ name: 'a', label, min: -180, max: 180, step: 1, default: 0, wrap: true }] },
  ],
  maxLength: 4,
  default: [{ op: 'T', args: [1, 0, 0] }],
});

describe('chainKind', () => {
  it('reads steps, drops the unreadable ones with a status, keeps commas and semicolons in the query', () => {
    expect(chainKind.fit(spec, chainKind.read(spec, 'T(1,0,0);Rz(390);X(1)'))).toEqual({ value: [{ op: 'T', args: [1, 0, 0] }, { op: 'Rz', args: [30] }], status: 'invalid' });
    expect(chainKind.fit(spec, chainKind.read(spec, ''))).toEqual({ value: [], status: 'ok' });
    expect(chainKind.encode!('T(1,0,0);Rz(30)')).toBe('T(1,0,0);Rz(30)');
  });

  it('round-trips every valid chain', () => {
    const step = fc.oneof(
      fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })).map(([a, b, c]): ChainStep => ({ op: 'T', args: [a / 10, b / 10, c / 10] })),
      fc.integer({ min: -179, max: 180 }).map((a): ChainStep => ({ op: 'Rz', args: [a] })),
    );
    fc.assert(fc.property(fc.array(step, { maxLength: 4 }), (steps) => {
      const back = chainKind.fit(spec, chainKind.read(spec, chainKind.write(spec, steps)));
      expect(back.status).toBe('ok');
      expect(chainKind.same(back.value, steps)).toBe(true);
    }));
  });

  it('prints its operations’ and fields’ French labels (the builder)', () => {
    const fr = (text: string) => ({ fr: text, en: 'x' });
    const c = chain('c', fr('chaîne :'), {
      ops: [{ id: 'R', label: fr("rotation d'axe z !"), fields: [{ name: 'a', label: fr('angle ?'), min: 0, max: 1, step: 1, default: 0 }] }],
      maxLength: 2, default: [],
    });
    expect([c.label.fr, c.ops[0]!.label.fr, c.ops[0]!.fields[0]!.label.fr]).toEqual(['chaîne :', 'rotation d’axe z !', 'angle ?']);
    expect(c.ops[0]!.fields[0]).toMatchObject({ name: 'a', min: 0, max: 1, step: 1 });
  });

  it('refuses a declaration without ops or with a bad length', () => {
    expect(chainKind.check({ ...spec, ops: [] })).toMatch(/operations/);
    expect(chainKind.check({ ...spec, max: 0 })).toMatch(/lengths/);
    expect(chainKind.check(spec)).toBeNull();
  });
});
