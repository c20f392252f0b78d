// The vec3 kind: `x,y,z`, each component clamped into its own range and snapped.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { vec3Kind, vec3Spec } from '../../../../src/kit/params/vec3';

const axis = vec3Spec('axis', { fr: 'axe', en: 'axis' }, { min: [-1, -2, 0], max: [1, 2, 3], step: 0.01, default: [0, 0, 1] });

describe('vec3Kind', () => {
  it('reads three numbers, fits each component into its range', () => {
    expect(vec3Kind.read(axis, '0,-1,1')).toEqual([0, -1, 1]);
    expect(vec3Kind.read(axis, '0,1')).toBeUndefined();
    expect(vec3Kind.read(axis, '0,a,1')).toBeUndefined();
    expect(vec3Kind.fit(axis, [5, -5, 0.123])).toEqual({ value: [1, -2, 0.12], status: 'clamped' });
    expect(vec3Kind.fit(axis, [0, 0])).toEqual({ value: [0, 0, 1], status: 'invalid' });
  });

  it('round-trips every valid vector, and `same` compares by component', () => {
    const comp = (lo: number, hi: number) => fc.integer({ min: lo * 100, max: hi * 100 }).map((k) => k / 100);
    fc.assert(fc.property(comp(-1, 1), comp(-2, 2), comp(0, 3), (x, y, z) => {
      const v = [x, y, z] as const;
      const back = vec3Kind.fit(axis, vec3Kind.read(axis, vec3Kind.write(axis, v)));
      expect(back.status).toBe('ok');
      expect(vec3Kind.same(back.value, v)).toBe(true);
    }));
  });
});
