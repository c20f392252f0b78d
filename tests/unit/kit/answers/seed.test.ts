// Seeded givens: one seed, one set for the whole class; each exercise its own stream.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { freshSeed, hashSeed, seededGivens } from '../../../../src/kit/answers/seed';

const camera = (d: { int: (a: number, b: number) => number; pick: <T>(v: readonly T[]) => T }) => ({
  rho: d.int(2, 9),
  theta: d.pick([0, 30, 45, 60, 90, 120]),
  phi: d.pick([30, 45, 60]),
});

describe('seededGivens', () => {
  it('gives the same givens for the same seed and exercise, on every call', () => {
    fc.assert(
      fc.property(fc.string(), fc.string({ minLength: 1 }), (seed, id) => {
        expect(seededGivens(seed, id, camera)).toEqual(seededGivens(seed, id, camera));
      }),
    );
  });

  it('draws within the ranges, and different seeds give different sets (not always the same values)', () => {
    const sets = new Set<string>();
    for (let k = 0; k < 200; k++) {
      const g = seededGivens(`class-${k}`, 'C', camera);
      expect(g.rho).toBeGreaterThanOrEqual(2);
      expect(g.rho).toBeLessThanOrEqual(9);
      expect([0, 30, 45, 60, 90, 120]).toContain(g.theta);
      sets.add(JSON.stringify(g));
    }
    // 8 × 6 × 3 = 144 sets possible: 200 seeds reach many of them
    expect(sets.size).toBeGreaterThan(60);
    // every ρ value is reached
    const rhos = new Set([...sets].map((s) => (JSON.parse(s) as { rho: number }).rho));
    expect([...rhos].sort()).toEqual([2, 3, 4, 5, 6, 7, 8, 9]);
  });

  it('gives each exercise its own stream: one exercise’s draws do not depend on the others’', () => {
    const a1 = seededGivens('td3', 'a', (d) => [d.int(0, 1e6), d.int(0, 1e6)]);
    const b = seededGivens('td3', 'b', (d) => [d.int(0, 1e6), d.int(0, 1e6)]);
    expect(a1).not.toEqual(b);
    expect(seededGivens('td3', 'a', (d) => [d.int(0, 1e6), d.int(0, 1e6)])).toEqual(a1);
  });

  it('refuses an empty pick and a reversed range', () => {
    expect(() => seededGivens('s', 'x', (d) => d.pick([]))).toThrow(/empty/);
    expect(() => seededGivens('s', 'x', (d) => d.int(3, 2))).toThrow(/from ≤ to/);
    expect(() => seededGivens('s', 'x', (d) => d.int(0.5, 2))).toThrow(/integers/);
  });
});

describe('hashSeed and freshSeed', () => {
  it('hash as FNV-1a 32 (its published test values)', () => {
    expect(hashSeed('') >>> 0).toBe(0x811c9dc5);
    expect(hashSeed('a') >>> 0).toBe(0xe40c292c);
    expect(hashSeed('foobar') >>> 0).toBe(0xbf9cf968);
  });
  it('make 8-character seeds from an unambiguous alphabet', () => {
    fc.assert(fc.property(fc.infiniteStream(fc.double({ min: 0, max: 0.9999999, noNaN: true })), (s) => {
      const it = s[Symbol.iterator]();
      const seed = freshSeed(() => it.next().value as number);
      expect(seed).toMatch(/^[a-km-np-z2-9]{8}$/);
    }));
  });
});
