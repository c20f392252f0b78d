// The frames lesson's compute against src/math, for random frames and points; its presets,
// status, exercises and URL round trip.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute, statusSlot } from '../../../lessons/frames/lesson';
import { CAMERA, matchingPreset, PRESET_NAMES, PRESETS } from '../../../lessons/frames/presets';
import { cameraFrame, cameraMatrix, cameraPosition } from '../../../src/math/camera';
import { frameMatrix, frameToWorld } from '../../../src/math/frames';
import { invert, multiply, toRows, transformPoint, identity } from '../../../src/math/mat4';
import { defaults, parseParams, serializeParams } from '../../../src/kit/params';
import type { Vec3 } from '../../../src/math/types';
import { createStore } from '../../../src/kit/store';
import { readUrl } from '../../../src/kit/url-sync';

// Values on the controls' grids: axes step 0.01 in [−2, 2], points step 0.1 in [−4, 4].
const axisComponent = fc.integer({ min: -200, max: 200 }).map((x) => x / 100);
const pointComponent = fc.integer({ min: -40, max: 40 }).map((x) => x / 10);
const axis: fc.Arbitrary<Vec3> = fc.tuple(axisComponent, axisComponent, axisComponent);
const pointArb: fc.Arbitrary<Vec3> = fc.tuple(pointComponent, pointComponent, pointComponent);
const frameArb = fc.record({ U: axis, V: axis, N: axis, origin: pointArb, p: pointArb });
const withPreset = (f: { U: Vec3; V: Vec3; N: Vec3; origin: Vec3; p: Vec3 }) => ({ preset: 'custom' as const, ...f });

// An orthonormal frame from a rotation (any orientation), optionally mirrored: not on the grid,
// which compute does not need.
const rotationArb = fc.record({
  a: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  b: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  c: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  mirror: fc.boolean(),
  origin: pointArb,
  p: pointArb,
});
function orthonormalFrame(r: { a: number; b: number; c: number; mirror: boolean; origin: Vec3; p: Vec3 }) {
  const { U, V } = cameraFrame(r.a, r.b); // orthonormal, left-handed
  const N0 = cameraFrame(r.a, r.b).N;
  const s = r.mirror ? 1 : -1; // −N makes it direct
  const spin = (x: Vec3, y: Vec3): [Vec3, Vec3] => {
    const co = Math.cos(r.c), si = Math.sin(r.c);
    return [[co * x[0] + si * y[0], co * x[1] + si * y[1], co * x[2] + si * y[2]], [-si * x[0] + co * y[0], -si * x[1] + co * y[1], -si * x[2] + co * y[2]]];
  };
  const [U1, V1] = spin(U, V);
  return { U: U1, V: V1, N: [s * N0[0], s * N0[1], s * N0[2]] as Vec3, origin: r.origin, p: r.p };
}

describe('frames lesson compute', () => {
  it('C is frameMatrix, F is frameToWorld, Cinv is invert(C), and the points follow from them', () => {
    fc.assert(
      fc.property(frameArb, (f) => {
        const m = compute(f);
        expect(m.C).toBeCloseToArray(frameMatrix(f.U, f.V, f.N, f.origin), 0);
        expect(m.F).toBeCloseToArray(frameToWorld(f.U, f.V, f.N, f.origin), 0);
        const inv = invert(m.C);
        if (inv === null) expect(m.Cinv).toBeNull();
        else expect(m.Cinv).toBeCloseToArray(inv, 0);
        expect(m.pWorld).toEqual(f.p);
        expect(m.pObject).toBeCloseToArray(transformPoint(frameMatrix(f.U, f.V, f.N, f.origin), f.p)!, 0);
        expect(m.pCamera).toBeCloseToArray(transformPoint(cameraMatrix(CAMERA.rho, CAMERA.theta, CAMERA.phi), f.p)!, 0);
        expect(m.pBack).toBeCloseToArray(transformPoint(frameToWorld(f.U, f.V, f.N, f.origin), m.pObject)!, 0);
        // R·Rᵀ holds the dot products; det is the triple product
        const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        const axes = [f.U, f.V, f.N];
        expect(Array.from(m.RRt)).toBeCloseToArray(axes.flatMap((a) => axes.map((b) => dot(a, b))), 1e-12);
        for (const x of [...m.C, ...m.F, ...m.pObject, ...m.pCamera, ...m.pBack, m.det]) expect(Number.isFinite(x)).toBe(true);
      }),
    );
  });

  it('an orthonormal frame: C·F = I, P comes back, lengths are kept, det = ±1', () => {
    fc.assert(
      fc.property(rotationArb, (r) => {
        const f = orthonormalFrame(r);
        const m = compute(f);
        expect(m.shape).toBe('orthonormal');
        expect(multiply(m.C, m.F)).toBeCloseToArray(identity(), 1e-12);
        expect(m.Cinv!).toBeCloseToArray(m.F, 1e-12);
        expect(m.backError).toBeLessThan(1e-12);
        expect(m.distObject).toBeCloseTo(m.distWorld, 12);
        expect(m.det).toBeCloseTo(r.mirror ? -1 : 1, 12);
        expect(statusSlot(m)).toBe(`status-orthonormal-${r.mirror ? 'indirect' : 'direct'}`);
      }),
    );
  });

  it('the camera preset is the camera lesson’s closed form: the object frame on the camera, P_OCS = P_CCS', () => {
    const { U, V, N } = cameraFrame(CAMERA.theta, CAMERA.phi);
    expect([PRESETS.camera.U, PRESETS.camera.V, PRESETS.camera.N]).toBeCloseToArray([U, V, N], 1e-15);
    expect(PRESETS.camera.origin).toBeCloseToArray(cameraPosition(CAMERA.rho, CAMERA.theta, CAMERA.phi), 1e-14);
    const m = compute({ ...PRESETS.camera, p: [1, -2, 0.5] });
    expect(toRows(m.C)).toBeCloseToArray(toRows(m.camera.C), 1e-14);
    expect(m.pObject).toBeCloseToArray(m.pCamera, 1e-14);
    expect(statusSlot(m)).toBe('status-orthonormal-indirect');
  });

  it('each preset is what its name says', () => {
    const at = (name: keyof typeof PRESETS) => compute({ ...PRESETS[name], p: [1, 1, 2] });
    expect(at('world').C).toBeCloseToArray(identity(), 0);
    expect(statusSlot(at('world'))).toBe('status-orthonormal-direct');
    expect(statusSlot(at('object'))).toBe('status-orthonormal-direct');
    expect(statusSlot(at('skewed'))).toBe('status-skewed-direct');
    expect(statusSlot(at('scaled'))).toBe('status-scaled-direct');
    // what breaks: P′ ≠ P and the lengths differ in the skewed and scaled frames
    for (const name of ['skewed', 'scaled'] as const) {
      const m = at(name);
      expect(m.backError).toBeGreaterThan(0.1);
      expect(Math.abs(m.distObject - m.distWorld)).toBeGreaterThan(0.05);
      expect(m.Cinv).not.toBeNull();
      expect(m.Cinv!).not.toBeCloseToArray(m.F, 1e-3);
    }
    // the presets are on the controls' grid, so the sliders and the URL reproduce them exactly
    for (const name of PRESET_NAMES) {
      const values = { preset: name, ...PRESETS[name], p: [1, 1, 2] as Vec3 };
      expect(parseParams(lesson.params, serializeParams(lesson.params, values)).values).toEqual(values);
      expect(matchingPreset(PRESETS[name])).toBe(name);
    }
    expect(matchingPreset({ ...PRESETS.object, N: [0, 0, 1] })).toBeNull();
  });

  it('a flat triad (coplanar axes, or a zero one) is degenerate: no inverse, never NaN', () => {
    for (const f of [
      { U: [1, 0, 0], V: [0, 1, 0], N: [1, 1, 0] },
      { U: [0.5, 0.5, 0], V: [1, 1, 0], N: [0, 0, 1] },
      { U: [0, 0, 0], V: [0, 1, 0], N: [0, 0, 1] },
    ] as const) {
      const params = { preset: 'custom' as const, ...f, origin: [1, 0, 0] as Vec3, p: [0.5, 2, 1] as Vec3 };
      const m = compute(params);
      expect(m.shape).toBe('flat');
      expect(m.Cinv).toBeNull();
      expect(m.det).toBe(0);
      expect(lesson.status!(m, params)).toEqual({ kind: 'degenerate', slot: 'status-flat' });
      for (const x of [...m.C, ...m.pObject, ...m.pBack, ...m.RRt]) expect(Number.isFinite(x)).toBe(true);
    }
    // a nearly flat but invertible triad is not flat
    expect(compute({ U: [1, 0, 0], V: [0, 1, 0], N: [1, 1, 0.01], origin: [0, 0, 0], p: [0, 0, 0] }).shape).toBe('skewed');
  });

  it('orthogonal axes with other lengths are “scaled”; a left-handed skew is “skewed-indirect”', () => {
    const scaled = compute({ U: [2, 0, 0], V: [0, 0.5, 0], N: [0, 0, -1], origin: [0, 0, 0], p: [1, 1, 1] });
    expect(statusSlot(scaled)).toBe('status-scaled-indirect');
    expect(scaled.pObject).toBeCloseToArray([2, 0.5, -1], 1e-15);
    expect(scaled.pBack).toBeCloseToArray([4, 0.25, 1], 1e-15); // each axis counted twice: ‖U‖² = 4, ‖V‖² = 0.25
    const skewed = compute({ U: [1, 0, 0], V: [1, 1, 0], N: [0, 0, -1], origin: [0, 0, 0], p: [1, 1, 1] });
    expect(statusSlot(skewed)).toBe('status-skewed-indirect');
    expect(lesson.status!(skewed, withPreset({ U: [1, 0, 0], V: [1, 1, 0], N: [0, 0, -1], origin: [0, 0, 0], p: [1, 1, 1] }))).toEqual({ kind: 'info', slot: 'status-skewed-indirect' });
  });

  it('the exercises are met by their intended answers and not by near misses', () => {
    const byId = (id: string) => lesson.exercises.find((e) => e.id === id)!;
    const unit = byId('unit-u');
    const left = byId('left-handed');
    const inverse = byId('inverse');
    if (unit.kind !== 'state' || left.kind !== 'state' || inverse.kind !== 'choice') throw new Error('exercise kinds');
    const at = (f: { U: Vec3; V: Vec3; N: Vec3; origin: Vec3; p: Vec3 }) => [withPreset(f), compute(f)] as const;
    const o = PRESETS.object;
    // P = O + U = (−1.2, −0.4, 0) in the object preset
    expect(unit.check(...at({ ...o, p: [-1.2, -0.4, 0] }))).toBe(true);
    expect(unit.check(...at({ ...o, p: [-1.2, -0.4, 0.1] }))).toBe(false);
    expect(unit.check(...at({ ...o, p: [-1, 0, 1] }))).toBe(false);
    // in the scaled preset U·OP = 1 is not "one step along U": the frame must be orthonormal
    const s = PRESETS.scaled; // ‖U‖² = 1.5625: P = O + U/1.5625 gives U·OP = 1
    const sp = [s.origin[0] + s.U[0] / 1.5625, s.origin[1] + s.U[1] / 1.5625, s.origin[2]] as Vec3;
    expect(compute({ ...s, p: sp }).pObject).toBeCloseToArray([1, 0, 0], 1e-12);
    expect(unit.check(...at({ ...s, p: sp }))).toBe(false);
    // flipping N (or any one axis) of the object frame
    expect(left.check(...at({ ...o, N: [-0.36, 0.48, -0.8], p: [1, 1, 2] }))).toBe(true);
    expect(left.check(...at({ ...o, U: [-0.8, -0.6, 0], p: [1, 1, 2] }))).toBe(true);
    expect(left.check(...at({ ...o, p: [1, 1, 2] }))).toBe(false);
    expect(left.check(...at({ ...PRESETS.camera, p: [1, 1, 2] }))).toBe(false); // indirect, but not the object frame with one vector changed
    expect(left.check(...at({ ...o, N: [-0.36, 0.48, -0.7], p: [1, 1, 2] }))).toBe(false); // indirect but not unit
    expect(inverse.answer).toBe('transpose');
    expect(inverse.options).toContain('same');
  });

  it('its parameters round-trip through the URL and the defaults are the orthonormal object frame', () => {
    fc.assert(
      fc.property(frameArb, fc.constantFrom('world', 'object', 'camera', 'skewed', 'scaled', 'custom'), (f, preset) => {
        const values = { preset, ...f };
        const back = parseParams(lesson.params, serializeParams(lesson.params, values));
        expect(back.values).toEqual(values);
        expect(back.notices).toEqual([]);
      }),
    );
    expect(defaults(lesson.params)).toEqual({ preset: 'object', ...PRESETS.object, p: [1, 1, 2] });
    expect(matchingPreset(defaults(lesson.params))).toBe('object');
  });
});

describe('frames: the preset and the vectors kept in step (derivePreset, through the store)', () => {
  const start = (query: string) => {
    const opened = readUrl(lesson.params, query, lesson.steps.length);
    const frames: (() => void)[] = [];
    const store = createStore({
      specs: lesson.params, compute: lesson.compute, params: opened.params, given: opened.given, step: null,
      steps: lesson.steps.length, lang: 'en', derive: lesson.derive, schedule: (fn) => frames.push(fn),
    });
    return { store, tick: () => frames.splice(0).forEach((fn) => fn()) };
  };

  it('picking a preset writes its vectors; editing a vector selects the preset it equals, or custom', () => {
    const { store, tick } = start('');
    store.setParams({ preset: 'skewed' });
    tick();
    expect(store.get().params).toMatchObject({ preset: 'skewed', ...PRESETS.skewed });
    store.setParams({ U: [1, 0, 0] });
    tick();
    expect(store.get().params.preset).toBe('custom');
    store.setParams({ ...PRESETS.world });
    tick();
    expect(store.get().params.preset).toBe('world');
  });

  it('at load: ?preset=skewed opens on that preset; vectors in the URL win over the preset', () => {
    expect(start('?preset=skewed').store.get().params).toMatchObject({ preset: 'skewed', ...PRESETS.skewed });
    expect(start('?preset=skewed&U=1,0,0&V=0,1,0&N=0,0,1&origin=0,0,0').store.get().params.preset).toBe('world');
  });
});
