// The model the 3D view keeps while the current one is degenerate (src/kit/page/last-valid.ts).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { lastValid } from '../../../../src/kit/page/last-valid';

type P = { readonly x: number };
type M = { readonly x: number; readonly from: string };
const compute = (p: P): M => ({ x: p.x, from: 'compute' });
const degenerate = (m: M) => m.x === 0;

describe('last valid model', () => {
  it('a page opened on a degenerate state shows the defaults’ model, and says so until a valid one comes', () => {
    const v = lastValid<M, P>({ degenerate, compute, defaults: () => ({ x: 1 }) }, { x: 0, from: 'opened' }, { x: 0 });
    expect([v.model, v.showsDefaults]).toEqual([{ x: 1, from: 'compute' }, true]);
    v.observe({ x: 0, from: 'update' }, { x: 0 });
    expect(v.showsDefaults).toBe(true);
    v.observe({ x: 2, from: 'update' }, { x: 2 });
    expect([v.model, v.showsDefaults]).toEqual([{ x: 2, from: 'update' }, false]);
  });

  it('has none when the defaults are degenerate too, and nothing to show on a valid opening either', () => {
    expect(lastValid<M, P>({ degenerate, compute, defaults: () => ({ x: 0 }) }, { x: 0, from: 'o' }, { x: 0 }).model).toBeNull();
    const v = lastValid<M, P>({ degenerate, compute, defaults: () => ({ x: 1 }) }, { x: 5, from: 'o' }, { x: 5 });
    expect([v.model, v.showsDefaults]).toEqual([null, false]); // the first update observes it
  });

  it('is always the last valid model observed', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 3 })), (xs) => {
        const v = lastValid<M, P>({ degenerate, compute, defaults: () => ({ x: 1 }) }, { x: 1, from: 'o' }, { x: 1 });
        for (const x of xs) v.observe({ x, from: 'u' }, { x });
        const valid = xs.filter((x) => x !== 0);
        expect(v.model?.x ?? null).toBe(valid.length ? valid[valid.length - 1] : null);
      }),
    );
  });
});
