// The seed rule (src/kit/seed-rule.ts) and the page's seed (dom/entry-exercise.ts pageSeed):
// the URL's seed= when it is one, else the learner's kept seed, else a fresh one kept; nothing
// that is not a seed is ever used, from the URL or from storage.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { isSeed } from '../../../src/kit/seed-rule';
import { pageSeed, SEED_KEY } from '../../../src/kit/dom/entry-exercise';
import { freshSeed } from '../../../src/kit/answers/seed';

const memory = (init: Record<string, string> = {}) => {
  const data = new Map(Object.entries(init));
  return { data, getItem: (k: string) => data.get(k) ?? null, setItem: (k: string, v: string) => void data.set(k, v) };
};

describe('isSeed', () => {
  it('takes letters, digits, - and _, 1 to 32 of them', () => {
    for (const s of ['a', 'td3-2027', 'A_b-9', 'x'.repeat(32)]) expect(isSeed(s), s).toBe(true);
    for (const s of ['', 'x'.repeat(33), 'a b', 'é', '<b>', 'a&b=c', null, undefined]) expect(isSeed(s as string), String(s)).toBe(false);
  });
  it('a fresh seed is a seed', () => fc.assert(fc.property(fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true }), (x) => isSeed(freshSeed(() => x)))));
});

describe('pageSeed', () => {
  it("the URL's seed= wins and is not stored", () => {
    const s = memory({ [SEED_KEY]: 'mine' });
    expect(pageSeed('?seed=td3&theta=1', s, () => 'fresh')).toBe('td3');
    expect(s.data.get(SEED_KEY)).toBe('mine');
  });
  it('a seed= that is no seed is ignored: the kept one, else a fresh one, kept', () => {
    expect(pageSeed('?seed=%3Cb%3E', memory({ [SEED_KEY]: 'mine' }), () => 'fresh')).toBe('mine');
    const s = memory();
    expect(pageSeed('?seed=', s, () => 'fresh1')).toBe('fresh1');
    expect(s.data.get(SEED_KEY)).toBe('fresh1');
    expect(pageSeed('', s, () => 'other')).toBe('fresh1');
  });
  it('a broken kept seed is replaced; refused storage gives a fresh seed without a throw', () => {
    const s = memory({ [SEED_KEY]: 'not a seed!' });
    expect(pageSeed('', s, () => 'fresh2')).toBe('fresh2');
    expect(s.data.get(SEED_KEY)).toBe('fresh2');
    const refusing = { getItem: () => { throw new Error('SecurityError'); }, setItem: () => { throw new Error('SecurityError'); } };
    expect(pageSeed('', refusing, () => 'fresh3')).toBe('fresh3');
    expect(pageSeed('', null, () => 'fresh4')).toBe('fresh4');
  });
});
