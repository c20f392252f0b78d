// The lesson store: one update per scheduler tick, validation through the parameter kinds,
// derive, steps that follow a choice, subscribe/unsubscribe. A fake scheduler stands for
// requestAnimationFrame.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createStore, type Scheduler } from '../../../src/kit/store';
import { angle, checked, choice, defaults, vec3, type ParamSpec } from '../../../src/kit/params';
import type { ParamKind, SpecBase } from '../../../src/kit/params/kind';

const specs = [
  angle('theta', { fr: 'θ', en: 'θ' }, { min: -180, max: 180, step: 1, default: 30, wrap: true }),
  angle('phi', { fr: 'φ', en: 'φ' }, { min: 0, max: 180, step: 1, default: 60 }),
  choice('part', { fr: 'partie', en: 'part' }, { options: [{ value: 'a', label: { fr: 'a', en: 'a' } }, { value: 'b', label: { fr: 'b', en: 'b' } }, { value: 'c', label: { fr: 'c', en: 'c' } }], default: 'a' }),
  vec3('v', { fr: 'v', en: 'v' }, { min: -1, max: 1, step: 0.5, default: [0, 0, 1] }),
] as const;
type P = { theta: number; phi: number; part: 'a' | 'b' | 'c'; v: readonly [number, number, number] };

function fakeFrames() {
  const queue: (() => void)[] = [];
  const schedule: Scheduler = (fn) => queue.push(fn);
  const tick = () => queue.splice(0).forEach((fn) => fn());
  return { schedule, tick, pending: () => queue.length };
}

function make(extra: Partial<Parameters<typeof createStore<P, { sum: number }>>[0]> = {}) {
  const frames = fakeFrames();
  let computes = 0;
  const store = createStore<P, { sum: number }>({
    specs,
    compute: (p) => {
      computes++;
      return { sum: p.theta + p.phi };
    },
    params: defaults(specs) as P,
    step: null,
    steps: 3,
    lang: 'en',
    schedule: frames.schedule,
    ...extra,
  });
  return { store, frames, computes: () => computes };
}

describe('createStore', () => {
  it('starts at rev 0 with the model of its parameters and the first step', () => {
    const { store } = make();
    expect(store.get()).toMatchObject({ params: { theta: 30, phi: 60 }, model: { sum: 90 }, step: 0, lang: 'en', rev: 0 });
  });

  it('coalesces any number of setParams before a frame into one update, one compute, one rev', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -179, max: 179 }), { minLength: 1, maxLength: 50 }), (thetas) => {
        const { store, frames, computes } = make();
        const seen: number[] = [];
        store.subscribe((s) => seen.push(s.rev));
        const before = computes();
        for (const t of thetas) store.setParams({ theta: t });
        expect(frames.pending()).toBe(1);
        frames.tick();
        const changed = thetas.at(-1) !== 30;
        expect(seen).toEqual(changed ? [1] : []);
        expect(computes() - before).toBe(changed ? 1 : 0);
        expect(store.get().params.theta).toBe(thetas.at(-1));
      }),
    );
  });

  it('validates a patch through the parameter kinds: clamped, wrapped, snapped; unknown keys ignored', () => {
    const { store, frames } = make();
    store.setParams({ phi: 500, theta: 190, v: [0.4, -7, 1], nope: 3 });
    frames.tick();
    expect(store.get().params).toEqual({ theta: -170, phi: 180, part: 'a', v: [0.5, -1, 1] });
    expect('nope' in store.get().params).toBe(false);
  });

  it('tells subscribers what changed, and stops calling one that unsubscribed', () => {
    const { store, frames } = make();
    const changes: string[][] = [];
    const off = store.subscribe((_, c) => changes.push([...c.params].sort()));
    store.setParams({ theta: 10, phi: 60 });
    frames.tick();
    off();
    store.setParams({ theta: 11 });
    frames.tick();
    expect(changes).toEqual([['theta']]);
    expect(store.get().rev).toBe(2);
  });

  it('a patch that changes nothing runs no update', () => {
    const { store, frames } = make();
    let calls = 0;
    store.subscribe(() => calls++);
    store.setParams({ theta: 30 });
    frames.tick();
    expect(calls).toBe(0);
    expect(store.get().rev).toBe(0);
  });

  it('setStep clamps into the steps and is an update of its own (no compute)', () => {
    const { store, frames, computes } = make();
    const before = computes();
    store.setStep(99);
    frames.tick();
    expect(store.get()).toMatchObject({ step: 2, rev: 1 });
    store.setStep(-4);
    frames.tick();
    expect(store.get()).toMatchObject({ step: 0, rev: 2 });
    expect(computes()).toBe(before);
  });

  it('flush runs the pending update at once, and the scheduled one then does nothing', () => {
    const { store, frames } = make();
    store.setParams({ theta: 1 });
    store.flush();
    expect(store.get()).toMatchObject({ rev: 1, params: { theta: 1 } });
    frames.tick();
    expect(store.get().rev).toBe(1);
  });

  it('derive sets the parameters that follow others, in the same update', () => {
    // phi follows theta: phi = |theta|; a change of phi alone is kept
    const derive = (changed: ReadonlySet<string>, p: P) => (changed.has('theta') ? { phi: Math.abs(p.theta) } : null);
    const { store, frames } = make({ derive });
    const seen: string[][] = [];
    store.subscribe((_, c) => seen.push([...c.params].sort()));
    store.setParams({ theta: -40 });
    frames.tick();
    expect(store.get()).toMatchObject({ params: { theta: -40, phi: 40 }, model: { sum: 0 }, rev: 1 });
    expect(seen).toEqual([['phi', 'theta']]);
    store.setParams({ phi: 10 });
    frames.tick();
    expect(store.get().params).toMatchObject({ theta: -40, phi: 10 });
  });

  it('derive runs at creation on the parameters given (a URL naming a preset)', () => {
    const derive = (changed: ReadonlySet<string>, p: P) => (changed.has('part') && p.part === 'b' ? { theta: 90 } : null);
    const { store } = make({ derive, params: { ...(defaults(specs) as P), part: 'b' }, given: new Set(['part']) });
    expect(store.get()).toMatchObject({ params: { theta: 90, part: 'b' }, rev: 0 });
    const quiet = make({ derive, params: { ...(defaults(specs) as P), part: 'b' } });
    expect(quiet.store.get().params.theta).toBe(30);
  });

  it('stepsFollow: the choice moves the step, the step sets the choice', () => {
    const { store, frames } = make({ stepsFollow: 'part' });
    expect(store.get()).toMatchObject({ step: 0, params: { part: 'a' } }); // no step given: the choice's
    store.setParams({ part: 'c' });
    frames.tick();
    expect(store.get()).toMatchObject({ step: 2, params: { part: 'c' } });
    store.setStep(1);
    frames.tick();
    expect(store.get()).toMatchObject({ step: 1, params: { part: 'b' } });
  });

  it('stepsFollow at load: a given choice wins over a given step, else the step sets the choice', () => {
    const withPart = make({ stepsFollow: 'part', params: { ...(defaults(specs) as P), part: 'c' }, given: new Set(['part']), step: 0 });
    expect(withPart.store.get()).toMatchObject({ step: 2, params: { part: 'c' } });
    const stepOnly = make({ stepsFollow: 'part', step: 1 });
    expect(stepOnly.store.get()).toMatchObject({ step: 1, params: { part: 'b' } });
  });

  it('stepsFollow asks the kind for its values: a kind of this test’s own, with no options field, offers its levels', () => {
    interface LevelSpec extends SpecBase<'level'> {
      readonly kind: 'level';
      readonly levels: readonly number[];
      readonly default: number;
    }
    const levelKind: ParamKind<LevelSpec> = {
      check: (spec) => (spec.levels.length ? null : 'no levels'),
      read: (_spec, text) => Number(text),
      fit: (spec, v) => (spec.levels.includes(v as number) ? { value: v as number, status: 'ok' } : { value: spec.default, status: 'invalid' }),
      write: (_spec, v) => String(v),
      same: (a, b) => a === b,
      options: (spec) => spec.levels,
      control: () => {
        throw new Error('no control in Node');
      },
    };
    const level = checked(levelKind, { kind: 'level', name: 'level', label: { fr: 'niveau', en: 'level' }, levels: [10, 20, 30], default: 10 });
    const frames = fakeFrames();
    const store = createStore<{ level: number }, number>({
      specs: [level] as unknown as readonly ParamSpec[], compute: (p) => p.level, params: { level: 10 },
      step: 2, steps: 3, lang: 'en', stepsFollow: 'level', schedule: frames.schedule,
    });
    expect(store.get()).toMatchObject({ step: 2, params: { level: 30 } }); // a given step sets the level
    store.setParams({ level: 20 });
    frames.tick();
    expect(store.get()).toMatchObject({ step: 1, model: 20 });
    store.setParams({ level: 25 }); // not a level: the kind's default, the default's step
    frames.tick();
    expect(store.get()).toMatchObject({ step: 0, params: { level: 10 } });
  });

  it('setLang is an update that keeps params and model', () => {
    const { store, frames } = make();
    const model = store.get().model;
    store.setLang('fr');
    frames.tick();
    expect(store.get()).toMatchObject({ lang: 'fr', rev: 1 });
    expect(store.get().model).toBe(model);
  });
});

describe('moveStep', () => {
  it('moves from the last step asked for: two moves before a frame are two steps', () => {
    const { store, frames } = make();
    store.moveStep(1);
    store.moveStep(1);
    frames.tick();
    expect(store.get()).toMatchObject({ step: 2, rev: 1 });
    store.moveStep(-5);
    frames.tick();
    expect(store.get().step).toBe(0);
  });
});
