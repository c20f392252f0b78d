// Target tasks (issue 21; src/kit/exercises.ts TargetTaskSpec, lessons/<slug>/targets.ts): each
// lesson that lists one has it in its targets module; its target is reproducible for a seed and
// varies across seeds; each task is met just inside its stated tolerance and not just outside it.
// (That no target is met by the opening state or one click from it: exercises-unsolved.test.ts.)
import { describe, expect, it } from 'vitest';
import type { LessonSpec, LessonTargets } from '../../../src/kit/lesson';
import { defaults, type ParamSpec } from '../../../src/kit/params';
import { exerciseFeedback, exerciseSlots } from '../../../src/kit/exercises';
import { seededGivens } from '../../../src/kit/answers/seed';
import { fromAxisAngle, mul } from '../../../src/math/quaternion';
import camera from '../../../lessons/camera/lesson';
import { targets as cameraTargets, ANGLE_TOLERANCE, RHO_TOLERANCE } from '../../../lessons/camera/targets';
import rotation from '../../../lessons/quaternion-rotation/lesson';
import { CANDIDATES as ROTATIONS, rotationGap, targets as rotationTargets, TOLERANCE_DEGREES } from '../../../lessons/quaternion-rotation/targets';
import ffd from '../../../lessons/ffd/lesson';
import { compute as ffdCompute } from '../../../lessons/ffd/model';
import { CANDIDATES as SHIFTS, targets as ffdTargets, TOLERANCE } from '../../../lessons/ffd/targets';

const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });
const targetModules = import.meta.glob<LessonTargets>('../../../lessons/*/targets.ts', { eager: true });
const rad = (deg: number) => (deg * Math.PI) / 180;

describe('target tasks', () => {
  it('every target task a lesson lists is in its targets module, with its loader, and every task there is listed', async () => {
    let listed = 0;
    for (const [path, { default: spec }] of Object.entries(lessons)) {
      const refs = spec.exercises.filter((e) => e.kind === 'target').map((e) => e.id);
      const module = targetModules[path.replace('/lesson.ts', '/targets.ts')];
      const inModule = module?.targets.map((t) => t.id) ?? [];
      expect(inModule, path).toEqual(refs);
      if (refs.length) {
        expect(spec.targets, `${path}: LessonSpec.targets`).toBeTypeOf('function');
        expect((await spec.targets!()).targets.map((t) => t.id)).toEqual(refs);
        for (const t of module!.targets) for (const name of t.params) expect(spec.params.map((p) => p.name), `${path} ${t.id}`).toContain(name);
      }
      listed += refs.length;
    }
    expect(listed).toBeGreaterThanOrEqual(3);
  });

  it('reads its question and its "met" slot, and is not judged by the list (its own module is)', () => {
    const ref = { id: 'x', kind: 'target' } as const;
    expect(exerciseSlots(ref)).toEqual(['exercise-x', 'exercise-x-done']);
    expect(exerciseFeedback(ref, {}, {}, null)).toEqual({ done: false, wrong: false, slot: null });
  });

  it('draws the same target for a seed, and different ones across seeds', () => {
    for (const t of [...cameraTargets, ...rotationTargets, ...ffdTargets]) {
      const a = seededGivens('td3-2027', t.id, t.target);
      expect(seededGivens('td3-2027', t.id, t.target), t.id).toEqual(a);
      const seen = new Set(Array.from({ length: 40 }, (_, k) => JSON.stringify(seededGivens(`s${k}`, t.id, t.target))));
      expect(seen.size, t.id).toBeGreaterThan(10);
    }
  });

  it('camera: met within 0.3 of ρ and 3° of θ and φ (θ across ±180°), not beyond', () => {
    const [task] = cameraTargets;
    const t = { rho: 5, theta: 180, phi: 45 };
    const at = (rho: number, theta: number, phi: number) => task!.met(t, { rho, theta, phi }, null);
    expect(at(5, 180, 45)).toBe(true);
    expect(at(5 + RHO_TOLERANCE, 180 - ANGLE_TOLERANCE, 45 - ANGLE_TOLERANCE)).toBe(true);
    expect(at(5, -177, 48)).toBe(true); // θ = −177° is 3° from 180°
    expect(at(5 + RHO_TOLERANCE + 0.01, 180, 45)).toBe(false);
    expect(at(5, 176, 45)).toBe(false);
    expect(at(5, -176, 45)).toBe(false);
    expect(at(5, 180, 48.5)).toBe(false);
    expect(camera.exercises.some((e) => e.id === task!.id)).toBe(true);
  });

  it('quaternion-rotation: met in part 1 when q is within 5° of B’s rotation (q or −q, any axis and angle giving it), not beyond', () => {
    const [task] = rotationTargets;
    const t = { ax: 0, ay: 0, az: 1, angle: 90 };
    const b = fromAxisAngle([0, 0, 1], rad(90))!;
    const off = (deg: number) => mul(fromAxisAngle([1, 0, 0], rad(deg))!, b);
    const model = (q: readonly number[] | null, part = 'rotate') => ({ part, q }) as never;
    expect(task!.met(t, {}, model(b))).toBe(true);
    expect(task!.met(t, {}, model(b.map((x) => -x)))).toBe(true);
    expect(task!.met(t, {}, model(fromAxisAngle([0, 0, -1], rad(-90))))).toBe(true);
    expect(task!.met(t, {}, model(fromAxisAngle([0, 0, 1], rad(90 + 360))))).toBe(true);
    expect(rotationGap(off(TOLERANCE_DEGREES - 0.01), b)).toBeCloseTo(TOLERANCE_DEGREES - 0.01, 9);
    expect(task!.met(t, {}, model(off(TOLERANCE_DEGREES - 0.01)))).toBe(true);
    expect(task!.met(t, {}, model(off(TOLERANCE_DEGREES + 0.01)))).toBe(false);
    expect(task!.met(t, {}, model(b, 'compose'))).toBe(false);
    expect(task!.met(t, {}, model(null))).toBe(false);
    expect(ROTATIONS.length).toBeGreaterThan(50);
    expect(rotation.exercises.some((e) => e.id === task!.id)).toBe(true);
  });

  it('ffd: met when X_def is within 0.05 of X + d with the probe inside the box, not beyond; reachable by moving one point', () => {
    const [task] = ffdTargets;
    const t = { dx: 0.1, dy: 0, dz: 0.2 };
    const model = (shift: readonly [number, number, number], inside = true) => ({ X: [1, 2, 3], Xdef: [1 + shift[0], 2 + shift[1], 3 + shift[2]], inside }) as never;
    expect(task!.met(t, {}, model([0.1, 0, 0.2]))).toBe(true);
    expect(task!.met(t, {}, model([0.1, 0, 0.2 + TOLERANCE - 1e-6]))).toBe(true);
    expect(task!.met(t, {}, model([0.1 + 0.03, 0, 0.2 + 0.04 - 1e-6]))).toBe(true); // 0.05 away, a 3-4-5 triangle
    expect(task!.met(t, {}, model([0.1, 0, 0.2 + TOLERANCE + 1e-6]))).toBe(false);
    expect(task!.met(t, {}, model([0.1, 0, 0.2], false))).toBe(false);
    expect(task!.met(t, {}, { X: [0, 0, 0], Xdef: null, inside: false } as never)).toBe(false);
    // at the opening probe, moving its heaviest point by d / w lands it exactly: every d offered can be reached
    const w = ffdCompute({ ...(defaults(ffd.params) as never as Parameters<typeof ffdCompute>[0]), select: [0, 0, 0] }).selectedWeight!;
    expect(w).toBeGreaterThan(0.1);
    for (const d of SHIFTS) expect(Math.hypot(d.dx, d.dy, d.dz) / w, JSON.stringify(d)).toBeLessThan(10); // the lattice's range
  });
});
