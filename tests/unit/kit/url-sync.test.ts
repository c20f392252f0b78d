// URL sync: what a query opens on, the query a state writes, and the debounced writer.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createUrlWriter, readUrl, urlQuery } from '../../../src/kit/url-sync';
import { angle, length, vec3 } from '../../../src/kit/params';

const specs = [
  length('rho', { fr: 'ρ', en: 'ρ' }, { min: 1, max: 20, step: 0.1, default: 6 }),
  angle('theta', { fr: 'θ', en: 'θ' }, { min: -180, max: 180, step: 1, default: 30, wrap: true }),
  vec3('axis', { fr: 'axe', en: 'axis' }, { min: -1, max: 1, step: 0.01, default: [0, -1, 1] }),
] as const;

describe('readUrl', () => {
  it('reads the parameters, the given keys, step, lang and present', () => {
    const s = readUrl(specs, '?rho=8&axis=1,0,0&step=1&lang=en&present=1', 4);
    expect(s.params).toEqual({ rho: 8, theta: 30, axis: [1, 0, 0] });
    expect([...s.given].sort()).toEqual(['axis', 'rho']);
    expect(s).toMatchObject({ step: 1, lang: 'en', present: true, embed: false, notices: [] });
  });

  it('reads embed=1, the lesson alone in an iframe', () => {
    expect(readUrl(specs, '?embed=1&lang=fr', 4)).toMatchObject({ embed: true, present: false, notices: [] });
    expect(readUrl(specs, '?embed=0', 4).embed).toBe(false);
    expect(readUrl(specs, '?embed=oui', 4).notices.map((n) => `${n.param}:${n.kind}`)).toEqual(['embed:invalid']);
  });

  it('a step out of range or not an integer is no step; bad values give notices', () => {
    for (const step of ['9', '-1', '1.5', '', 'x']) expect(readUrl(specs, `?step=${step}`, 4).step, step).toBeNull();
    const s = readUrl(specs, '?rho=99&lang=de', 4);
    expect(s.notices.map((n) => `${n.param}:${n.kind}`)).toEqual(['rho:clamped', 'lang:invalid']);
  });
});

describe('urlQuery', () => {
  it('writes step only when it is not the first step (a lesson opens at its beginning), then reads back the same state', () => {
    expect(urlQuery(specs, { params: { rho: 6, theta: 30, axis: [0, -1, 1] }, lang: 'fr', present: false, step: 0 }, 4)).toBe('rho=6&theta=30&axis=0,-1,1&lang=fr');
    expect(urlQuery(specs, { params: { rho: 6, theta: 30, axis: [0, -1, 1] }, lang: 'fr', present: false, step: 3 }, 4)).toBe('rho=6&theta=30&axis=0,-1,1&lang=fr&step=3');
    expect(urlQuery(specs, { params: { rho: 6, theta: 30, axis: [0, -1, 1] }, lang: 'en', present: true, embed: true, step: 1 }, 4)).toBe('rho=6&theta=30&axis=0,-1,1&lang=en&present=1&embed=1&step=1');
    fc.assert(
      fc.property(fc.integer({ min: 10, max: 200 }), fc.integer({ min: -180, max: 179 }), fc.integer({ min: 0, max: 3 }), fc.boolean(), fc.boolean(), (r, t, step, present, embed) => {
        const params = { rho: r / 10, theta: t, axis: [0, -1, 1] as const };
        const q = urlQuery(specs, { params, lang: 'en', present, embed, step }, 4);
        const back = readUrl(specs, `?${q}`, 4);
        expect(back.params).toEqual(params);
        expect(back.step ?? 0).toBe(step);
        expect(back.present).toBe(present);
        expect(back.embed).toBe(embed);
        expect(back.notices).toEqual([]);
      }),
    );
  });
});

describe('createUrlWriter', () => {
  // a fake clock and timer list: `advance` runs what falls due, in order
  function fakeTimers() {
    let clock = 0;
    let id = 0;
    const due = new Map<number, { at: number; fn: () => void }>();
    return {
      pending: () => due.size,
      timers: { set: (fn: () => void, ms: number) => (due.set(++id, { at: clock + ms, fn }), id), now: () => clock },
      advance(ms: number) {
        const end = clock + ms;
        for (;;) {
          const next = [...due.entries()].filter(([, t]) => t.at <= end).sort((a, b) => a[1].at - b[1].at)[0];
          if (!next) break;
          due.delete(next[0]);
          clock = next[1].at;
          next[1].fn();
        }
        clock = end;
      },
    };
  }
  it('writes the last query once after the quiet delay', () => {
    const t = fakeTimers();
    const written: string[] = [];
    const w = createUrlWriter((q) => written.push(q), 120, t.timers);
    w.write('a=1');
    w.write('a=2');
    w.write('a=3');
    expect(t.pending()).toBe(1);
    t.advance(119);
    expect(written).toEqual([]);
    t.advance(1);
    expect(written).toEqual(['a=3']);
    expect(t.pending()).toBe(0);
  });
  it('a write during the wait moves the deadline: quiet means 120 ms after the last write', () => {
    const t = fakeTimers();
    const written: string[] = [];
    const w = createUrlWriter((q) => written.push(q), 120, t.timers);
    for (let k = 0; k < 10; k++) {
      w.write(`a=${k}`);
      t.advance(50); // a drag: one write every 50 ms, never 120 ms of quiet
    }
    expect(written).toEqual([]);
    expect(t.pending()).toBe(1);
    t.advance(69);
    expect(written).toEqual([]);
    t.advance(1);
    expect(written).toEqual(['a=9']);
    w.write('b=1');
    t.advance(120);
    expect(written).toEqual(['a=9', 'b=1']);
  });
  it('makes a lazy query only when it writes, from the state at that time', () => {
    const t = fakeTimers();
    const written: string[] = [];
    let made = 0;
    let state = 1;
    const w = createUrlWriter((q) => written.push(q), 120, t.timers);
    const query = () => (made++, `a=${state}`);
    w.write(query);
    state = 2;
    t.advance(60);
    w.write(query);
    state = 3;
    t.advance(119);
    expect(made).toBe(0);
    t.advance(1);
    expect(made).toBe(1);
    expect(written).toEqual(['a=3']);
  });
});
