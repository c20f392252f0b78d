// No exercise is solved in the state a lesson opens in, nor one click away from it. For every
// lesson folder (lessons/*/lesson.ts, found by the glob, so a new lesson is covered when it
// lands), each 'state' exercise's check must be false on:
// - the defaults, made whole by the lesson's store (its derive, its steps that follow a choice);
// - each option of each choice parameter picked alone (a preset, a mode, a section);
// - each number control moved by one step either way (one arrow key), each vector component too;
// - for a chain: two neighbouring factors swapped, or one factor removed (one button);
// - each example a page's button applies (a lesson's `examples` export: the patches it sets).
// A 'choice' exercise is answered only by picking its option, so it has nothing to check here.
// An 'entry' exercise (typed answers) is answered by its fields: for 300 seeds, its right answer
// must not be what a panel shows in any of those states (the page would answer it above it).
// A 'target' task (reach a target with the controls): for 100 seeds, its target must not be met in
// any of those states, nor with one control point of a lattice moved by one step of its editor.
import { describe, expect, it } from 'vitest';
import type { LessonEntries, LessonSpec } from '../../../src/kit/lesson';
import { defaults, type ParamSpec } from '../../../src/kit/params';
import { createStore } from '../../../src/kit/store';
import { checkAnswer } from '../../../src/kit/answers/check';
import { seededGivens } from '../../../src/kit/answers/seed';
import type { LessonTargets } from '../../../src/kit/exercises';
import { EDITOR_STEP } from '../../../src/kit/lattice-keys';

/** A panel's value as a flat list (a Mat4/Mat3 as stored, a vector, a quaternion, a scalar), or null. */
function flat(v: unknown): number[] | null {
  if (typeof v === 'number') return [v];
  if (v instanceof Float64Array || v instanceof Float32Array || Array.isArray(v)) return Array.from(v as ArrayLike<number>).every((x) => typeof x === 'number') ? Array.from(v as ArrayLike<number>) : null;
  return null;
}
/** A 4×4's 3×3 block (column-major), to compare with a 3×3 answer. */
const block3 = (m: number[]) => [m[0]!, m[1]!, m[2]!, m[4]!, m[5]!, m[6]!, m[8]!, m[9]!, m[10]!];

interface LessonModule {
  readonly default: LessonSpec<readonly ParamSpec[], unknown>;
  /** Parameter patches a page part's buttons apply in one click (quaternion-algebra's examples). */
  readonly examples?: readonly { readonly id: string; readonly patch: Readonly<Record<string, unknown>> }[];
}

const lessons = import.meta.glob<LessonModule>('../../../lessons/*/lesson.ts', { eager: true });
const entryModules = import.meta.glob<LessonEntries>('../../../lessons/*/entries.ts', { eager: true });
const targetModules = import.meta.glob<LessonTargets>('../../../lessons/*/targets.ts', { eager: true });

type Params = Readonly<Record<string, unknown>>;

/** The one-click changes from the defaults: a name for the report and the patch a control sends. */
export function oneClickPatches(specs: readonly ParamSpec[], start: Params): { what: string; patch: Params }[] {
  const out: { what: string; patch: Params }[] = [];
  for (const s of specs) {
    const value = start[s.name];
    switch (s.kind) {
      case 'choice':
        for (const o of s.options) if (o.value !== value) out.push({ what: `${s.name}=${o.value}`, patch: { [s.name]: o.value } });
        break;
      case 'angle':
      case 'length':
      case 'integer': {
        const step = s.kind === 'integer' ? 1 : s.step;
        for (const d of [-step, step]) out.push({ what: `${s.name}${d > 0 ? '+' : ''}${d}`, patch: { [s.name]: (value as number) + d } });
        break;
      }
      case 'vec3':
      case 'quaternion': {
        const v = value as readonly number[];
        v.forEach((_, k) => {
          for (const d of [-s.step, s.step]) {
            const moved = v.map((x, j) => (j === k ? x + d : x));
            out.push({ what: `${s.name}[${k}]${d > 0 ? '+' : ''}${d}`, patch: { [s.name]: moved } });
          }
        });
        break;
      }
      case 'chain': {
        const c = value as readonly unknown[];
        for (let k = 0; k + 1 < c.length; k++) {
          const swapped = [...c];
          [swapped[k], swapped[k + 1]] = [swapped[k + 1], swapped[k]];
          out.push({ what: `${s.name}: M${k + 1}↔M${k + 2}`, patch: { [s.name]: swapped } });
        }
        for (let k = 0; c.length > s.min && k < c.length; k++) {
          out.push({ what: `${s.name}: without M${k + 1}`, patch: { [s.name]: c.filter((_, j) => j !== k) } });
        }
        break;
      }
    }
  }
  return out;
}

/**
 * One step of a lattice editor from the opening moves: each control point of the opening lattice
 * (up to the largest index the parameter allows, the degrees' defaults) moved by ±EDITOR_STEP along each axis.
 */
function latticeOneClicks(specs: readonly ParamSpec[], start: Params): { what: string; patch: Params }[] {
  const out: { what: string; patch: Params }[] = [];
  for (const s of specs) {
    if (s.kind !== 'lattice') continue;
    type Move = { i: number; j: number; k: number; d: readonly [number, number, number] };
    const moves = start[s.name] as readonly Move[];
    const [l, m, n] = ['l', 'm', 'n'].map((d) => (typeof start[d] === 'number' ? (start[d] as number) : 3));
    for (let i = 0; i <= l!; i++) for (let j = 0; j <= m!; j++) for (let k = 0; k <= n!; k++) {
      for (let axis = 0; axis < 3; axis++) for (const step of [-EDITOR_STEP, EDITOR_STEP]) {
        const at = moves.find((mv) => mv.i === i && mv.j === j && mv.k === k);
        const d = (at?.d ?? [0, 0, 0]).map((x, c) => (c === axis ? x + step : x)) as [number, number, number];
        const moved = [...moves.filter((mv) => mv !== at), { i, j, k, d }];
        out.push({ what: `${s.name}: P${i}${j}${k}[${axis}]${step > 0 ? '+' : ''}${step}`, patch: { [s.name]: moved } });
      }
    }
  }
  return out;
}

/** The lesson's state after `patch` from the defaults, as its store settles it (derive, stepsFollow). */
function stateAfter(spec: LessonSpec<readonly ParamSpec[], unknown>, patch: Params | null): { params: Params; model: unknown } {
  const frames: (() => void)[] = [];
  const store = createStore({
    specs: spec.params, compute: spec.compute, params: defaults(spec.params), step: null, steps: spec.steps.length,
    lang: 'en', derive: spec.derive, stepsFollow: spec.stepsFollow, schedule: (fn) => frames.push(fn),
  });
  if (patch) {
    store.setParams(patch);
    frames.splice(0).forEach((fn) => fn());
  }
  const { params, model } = store.get();
  return { params: params as Params, model };
}

describe('no exercise is solved by default, or by one click', () => {
  it('finds the lessons', () => expect(Object.keys(lessons).length).toBeGreaterThanOrEqual(9));

  for (const [path, mod] of Object.entries(lessons)) {
    const spec = mod.default;
    const stateExercises = spec.exercises.filter((e) => e.kind === 'state');
    const entryExercises = entryModules[path.replace('/lesson.ts', '/entries.ts')]?.entries ?? [];
    const start = stateAfter(spec, null);
    const trials = [
      { what: 'the defaults', patch: null as Params | null },
      ...oneClickPatches(spec.params, start.params),
      ...(mod.examples ?? []).map((e) => ({ what: `example ${e.id}`, patch: e.patch })),
    ];
    if (entryExercises.length) {
      it(`${spec.slug}: ${entryExercises.length} entry exercise(s) not answered by a panel in ${trials.length} states, for 300 seeds`, () => {
        const shown: string[] = [];
        const states = trials.map((t) => stateAfter(spec, t.patch));
        for (const e of entryExercises) {
          for (let k = 0; k < 300; k++) {
            const right = e.right(seededGivens(`seed-${k}`, e.id, e.given));
            expect(right.every(Number.isFinite), `${e.id}, seed-${k}`).toBe(true);
            states.forEach(({ model }, i) => {
              for (const p of spec.panels) {
                let v = flat(p.value(model as never));
                if (v && v.length === 16 && right.length === 9) v = block3(v);
                if (v && v.length === right.length && checkAnswer(e.answer, right, v).right) shown.push(`${e.id} (seed-${k}) in panel ${p.name} at ${trials[i]!.what}`);
              }
            });
          }
        }
        expect([...new Set(shown)].slice(0, 10), path).toEqual([]);
      });
    }
    // Predict, then reveal: in the state an exercise's predict mode sets (its givens on the
    // controls), no panel left visible shows its right answer, and the controls do show the givens
    for (const e of entryExercises.filter((x) => x.predict)) {
      it(`${spec.slug}: ${e.id}'s predict mode, for 300 seeds, sets the givens and hides every panel that answers`, () => {
        const { panels: hidden, params } = e.predict!;
        for (const name of hidden) expect(spec.panels.map((p) => p.name), `${e.id} hides ${name}`).toContain(name);
        const shown: string[] = [];
        let answeredByHidden = 0;
        for (let k = 0; k < 300; k++) {
          const given = seededGivens(`seed-${k}`, e.id, e.given);
          const right = e.right(given);
          const patch = params(given);
          const { params: set, model } = stateAfter(spec, patch);
          // the store keeps the patch as given (nothing clamped nor derived away): the view shows the exercise's situation
          for (const [name, v] of Object.entries(patch)) expect(set[name], `${e.id} seed-${k}: ${name}`).toEqual(v);
          for (const p of spec.panels) {
            let v = flat(p.value(model as never));
            if (v && v.length === 16 && right.length === 9) v = block3(v);
            const answers = v !== null && v.length === right.length && checkAnswer(e.answer, right, v).right;
            if (answers && hidden.includes(p.name)) answeredByHidden++;
            else if (answers) shown.push(`${e.id} (seed-${k}) in panel ${p.name}`);
          }
        }
        expect([...new Set(shown)].slice(0, 10), path).toEqual([]);
        // what it hides is what answers (a list naming a panel that never shows the answer hides nothing useful)
        expect(answeredByHidden, `${e.id}: the hidden panels show the answer in that state`).toBeGreaterThanOrEqual(300);
      });
    }
    const targetTasks = targetModules[path.replace('/lesson.ts', '/targets.ts')]?.targets ?? [];
    if (targetTasks.length) {
      const targetTrials = [...trials, ...latticeOneClicks(spec.params, start.params)];
      it(`${spec.slug}: ${targetTasks.length} target task(s) not met in ${targetTrials.length} states, for 100 seeds`, () => {
        const met: string[] = [];
        const states = targetTrials.map((t) => stateAfter(spec, t.patch));
        for (const task of targetTasks) {
          for (let k = 0; k < 100; k++) {
            const target = seededGivens(`seed-${k}`, task.id, task.target);
            states.forEach(({ params, model }, i) => {
              if (task.met(target, params as never, model as never)) met.push(`${task.id} (seed-${k}: ${JSON.stringify(target)}) at ${targetTrials[i]!.what}`);
            });
          }
        }
        expect(met.slice(0, 10), path).toEqual([]);
      });
    }
    if (!stateExercises.length) continue;
    it(`${spec.slug}: ${stateExercises.length} exercise(s) unsolved in ${trials.length} states`, () => {
      const solved: string[] = [];
      for (const t of trials) {
        const { params, model } = stateAfter(spec, t.patch);
        for (const e of stateExercises) if (e.check(params as never, model)) solved.push(`${e.id} by ${t.what}`);
      }
      expect(solved, path).toEqual([]);
    });
  }

  it('the one-click changes include every option, one step of every number and the chain buttons', () => {
    const specs = [
      { kind: 'choice', name: 'mode', options: [{ value: 'a' }, { value: 'b' }, { value: 'c' }] },
      { kind: 'angle', name: 'theta', step: 5 },
      { kind: 'vec3', name: 'axis', step: 0.5 },
      { kind: 'chain', name: 'chain', min: 0 },
    ] as unknown as ParamSpec[];
    const whats = oneClickPatches(specs, { mode: 'a', theta: 30, axis: [0, 0, 1], chain: ['A', 'B'] }).map((p) => p.what);
    expect(whats).toEqual([
      'mode=b', 'mode=c', 'theta-5', 'theta+5',
      'axis[0]-0.5', 'axis[0]+0.5', 'axis[1]-0.5', 'axis[1]+0.5', 'axis[2]-0.5', 'axis[2]+0.5',
      'chain: M1↔M2', 'chain: without M1', 'chain: without M2',
    ]);
  });
});
