// The quaternion kind: `q0,q1,q2,q3` scalar first; the zero quaternion only where allowed.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { quaternionKind, quaternionSpec } from '../../../../src/kit/params/quaternion';

const q = quaternionSpec('q', { fr: 'q', en: 'q' }, { min: -2, max: 2, step: 0.001, default: [1, 0, 0, 0] });
const maybeZero = quaternionSpec('z', { fr: 'z', en: 'z' }, { min: -2, max: 2, step: 0.001, default: [1, 0, 0, 0], allowZero: true });

describe('quaternionKind', () => {
  it('refuses the zero quaternion unless allowed, and clamps components', () => {
    expect(quaternionKind.fit(q, [0, 0, 0, 0])).toEqual({ value: [1, 0, 0, 0], status: 'invalid' });
    expect(quaternionKind.fit(maybeZero, [0, 0, 0, 0])).toEqual({ value: [0, 0, 0, 0], status: 'ok' });
    expect(quaternionKind.fit(q, [3, 0, 0, 0])).toEqual({ value: [2, 0, 0, 0], status: 'clamped' });
    expect(quaternionKind.read(q, '1,0,0')).toBeUndefined();
  });

  it('round-trips every valid quaternion through its URL text', () => {
    const comp = fc.integer({ min: -2000, max: 2000 }).map((k) => k / 1000);
    fc.assert(fc.property(comp, comp, comp, comp, (a, b, c, d) => {
      fc.pre([a, b, c, d].some((x) => x !== 0));
      const v = [a, b, c, d];
      const back = quaternionKind.fit(q, quaternionKind.read(q, quaternionKind.write(q, v as never)));
      expect(back).toEqual({ value: v, status: 'ok' });
    }));
  });
});
