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

describe('vec3Kind, a direction', () => {
  const direction = vec3Spec('axis', { fr: 'axe', en: 'axis' }, { min: -2, max: 2, step: 0.01, default: [0, -1, 1], direction: true });
  const unit = (v: readonly number[]) => {
    const l = Math.hypot(...v);
    return v.map((x) => x / l);
  };

  it('scales a vector outside the box as a whole, keeping its direction, silently', () => {
    expect(vec3Kind.fit(direction, [1, 6, 6])).toEqual({ value: [0.33, 2, 2], status: 'ok' });
    expect(vec3Kind.fit(direction, [-8, 0, 4])).toEqual({ value: [-2, 0, 1], status: 'ok' });
    expect(vec3Kind.fit(direction, [1, 2, 2])).toEqual({ value: [1, 2, 2], status: 'ok' });
    expect(vec3Kind.fit(direction, [0, 0, 0])).toEqual({ value: [0, 0, 0], status: 'ok' });
    expect(vec3Kind.fit(direction, [0, Infinity, 1]).status).toBe('invalid');
    expect(vec3Kind.fit(direction, 'x').status).toBe('invalid');
  });

  it('keeps the direction of any vector to within the step grid’s rounding', () => {
    const big = fc.double({ min: -1e6, max: 1e6, noNaN: true });
    fc.assert(fc.property(big, big, big, (x, y, z) => {
      const v = [x, y, z];
      // a vector the grid rounds away (all components under half a step after scaling) has no direction left to keep
      fc.pre(Math.max(...v.map(Math.abs)) > 0.5);
      const { value } = vec3Kind.fit(direction, v);
      value.forEach((c) => expect(Math.abs(c)).toBeLessThanOrEqual(2));
      const a = unit(v), b = unit(value);
      const cos = a.reduce((s, ak, k) => s + ak * b[k]!, 0);
      expect(cos).toBeGreaterThan(Math.cos(0.01));
    }));
  });

  it('refuses a direction whose range does not hold 0 inside', () => {
    expect(vec3Kind.check(vec3Spec('a', { fr: 'a', en: 'a' }, { min: 0, max: 2, step: 0.1, default: [1, 1, 1], direction: true }))).toMatch(/0 strictly inside/);
    expect(vec3Kind.check(direction)).toBeNull();
  });
});
