// The look-at lesson's compute against src/math, for random eyes and targets; the slide's frame,
// the fix, the mirror that turns one picture into the other, the degenerate cases, the link to
// the camera lesson, the exercises and the URL.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
// the camera lesson's declared parameters, so the link is checked against what that page accepts
import cameraLesson from '../../../lessons/camera/lesson';
import lesson, { cameraHref, cameraLink, compute, type LookAtModel } from '../../../lessons/look-at/lesson';
import { cameraMatrix, cameraPosition, lookAtFrame, lookAtFrameFixed, lookAtMatrix } from '../../../src/math/camera';
import { multiply, transformPoint } from '../../../src/math/mat4';
import { mat4 as glMat4 } from 'gl-matrix';
import { PerspectiveCamera } from 'three';
import { cross, dot, normalize, sub } from '../../../src/math/vec3';
import { defaults, parseParams, radians, serializeParams } from '../../../src/kit/params';
import type { Mat4, Vec3 } from '../../../src/math/types';
import { CONVENTIONS } from '../../../src/math/pipeline';

// Points on the controls' grid (step 0.1): eye in [−8, 8]³, target in [−3, 3]³.
const gridPoint = (max: number) =>
  fc.tuple(...[0, 1, 2].map(() => fc.integer({ min: -max * 10, max: max * 10 }).map((k) => k / 10)) as [fc.Arbitrary<number>, fc.Arbitrary<number>, fc.Arbitrary<number>]);
const paramsArb = fc.record({ eye: gridPoint(8), target: gridPoint(3), conv: fc.constantFrom(...CONVENTIONS) });
// Away from the vertical: the horizontal distance is at least 0.1 (one grid step).
const generic = paramsArb.filter((p) => Math.hypot(p.eye[0] - p.target[0], p.eye[1] - p.target[1]) >= 0.1);

const cameraParams = cameraLesson.params;
const rowsOf = (m: Mat4) => [0, 1, 2].map((i) => [m[i]!, m[4 + i]!, m[8 + i]!]);
const D = new Float64Array([1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]); // diag(1, −1, 1, 1)
const I = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

describe('look-at lesson compute', () => {
  it('N, U, V are the slide’s lookAtFrame of target − eye; V′ and C are lookAtFrameFixed and lookAtMatrix', () => {
    fc.assert(
      fc.property(generic, (p) => {
        const m = compute(p);
        const slide = lookAtFrame(sub(p.target, p.eye))!;
        const fixed = lookAtFrameFixed(sub(p.target, p.eye))!;
        expect(m.N).toBeCloseToArray(slide.N, 0);
        expect(m.U).toBeCloseToArray(slide.U, 0);
        expect(m.V).toBeCloseToArray(slide.V, 0);
        expect(m.Vfix).toBeCloseToArray(fixed.V, 0);
        expect(m.C).toBeCloseToArray(lookAtMatrix(p.eye, p.target)!, 0);
        expect(m.degenerate).toBeNull();
        expect(lesson.status!(m, p)).toBeNull();
      }),
    );
  });

  it('the slide’s frame is right-handed with V down; the fix is left-handed with V′ = −V up', () => {
    fc.assert(
      fc.property(generic, (p) => {
        const m = compute(p);
        const [U, V, N, Vfix] = [m.U!, m.V!, m.N!, m.Vfix!];
        expect(m.handedness).toBeCloseTo(1, 12);
        expect(m.handednessFix).toBeCloseTo(-1, 12);
        expect(Vfix).toBeCloseToArray(V.map((x) => -x), 1e-15);
        // V·k = −‖N∧k‖ < 0 and V′·k = +‖N∧k‖, whatever the direction (the text says so)
        const nk = Math.hypot(N[0], N[1]);
        expect(V[2]).toBeCloseTo(-nk, 12);
        expect(Vfix[2]).toBeCloseTo(nk, 12);
        // U is horizontal and orthonormal with N, V
        expect(Math.abs(U[2])).toBe(0);
        expect([dot(U, V), dot(U, N), dot(V, N), dot(U, U), dot(V, V), dot(N, N)]).toBeCloseToArray([0, 0, 0, 1, 1, 1], 1e-14);
      }),
    );
  });

  it('Cslide = diag(1,−1,1,1)·C = C·W with W a mirror that fixes C, U and N and reverses V′', () => {
    fc.assert(
      fc.property(generic, (p) => {
        const m = compute(p);
        const scaleOf = 1 + Math.hypot(...p.eye);
        expect(m.Cslide).toBeCloseToArray(multiply(D, m.C!), 1e-14 * scaleOf);
        expect(multiply(m.C!, m.mirror!)).toBeCloseToArray(m.Cslide!, 1e-13 * scaleOf);
        expect(multiply(m.mirror!, m.mirror!)).toBeCloseToArray(I, 1e-13 * scaleOf);
        expect(transformPoint(m.mirror!, p.eye)).toBeCloseToArray(p.eye, 1e-13 * scaleOf);
        const along = (v: Vec3) => transformPoint(m.mirror!, [p.eye[0] + v[0], p.eye[1] + v[1], p.eye[2] + v[2]])!;
        expect(sub(along(m.U!), p.eye)).toBeCloseToArray(m.U!, 1e-13 * scaleOf);
        expect(sub(along(m.N!), p.eye)).toBeCloseToArray(m.N!, 1e-13 * scaleOf);
        expect(sub(along(m.Vfix!), p.eye)).toBeCloseToArray(m.Vfix!.map((x) => -x), 1e-13 * scaleOf);
        // the slide's picture: the same x and depth as the fixed camera's, the opposite height
        const P: Vec3 = [0.3, -0.7, 0.9];
        const fixed = transformPoint(m.C!, P)!, slide = transformPoint(m.Cslide!, P)!;
        expect(slide).toBeCloseToArray([fixed[0], -fixed[1], fixed[2]], 1e-13 * scaleOf);
        // and C maps the eye to the origin, the target to depth ‖target − eye‖ on the axis
        expect(transformPoint(m.C!, p.target)).toBeCloseToArray([0, 0, Math.hypot(...sub(p.target, p.eye))], 1e-13 * scaleOf);
      }),
    );
  });

  it('with the eye on the sphere and O′ = O, C is the camera lesson’s closed form', () => {
    fc.assert(
      fc.property(fc.integer({ min: 10, max: 200 }), fc.integer({ min: -180, max: 180 }), fc.integer({ min: 1, max: 179 }), (r, theta, phi) => {
        const eye = cameraPosition(r / 10, radians(theta), radians(phi));
        const m = compute({ eye, target: [0, 0, 0] });
        expect(m.C).toBeCloseToArray(cameraMatrix(r / 10, radians(theta), radians(phi)), 1e-12 * r);
        expect(rowsOf(m.C!)[1]).toBeCloseToArray(m.Vfix!, 1e-15);
      }),
    );
  });

  it('N ∥ k is degenerate: N defined, no U, V, V′, matrix or mirror, never NaN; eye = target has no N', () => {
    const down = compute({ eye: [1, 2, 5], target: [1, 2, -1] });
    expect(down.degenerate).toBe('down');
    expect(down.N).toEqual([0, 0, -1]);
    for (const k of ['U', 'V', 'Vfix', 'C', 'Cslide', 'mirror', 'handedness', 'handednessFix'] as const) expect(down[k], k).toBeNull();
    expect(lesson.status!(down, { eye: [1, 2, 5], target: [1, 2, -1], conv: 'course' })).toEqual({ kind: 'degenerate', slot: 'degenerate-down' });
    const up = compute({ eye: [0, 0, -4], target: [0, 0, 2] });
    expect(up.degenerate).toBe('up');
    expect(up.N).toEqual([0, 0, 1]);
    const same = compute({ eye: [1, 1, 1], target: [1, 1, 1] });
    expect(same.degenerate).toBe('same-point');
    expect(same.N).toBeNull();
    expect(lesson.status!(same, { eye: [1, 1, 1], target: [1, 1, 1], conv: 'course' })).toEqual({ kind: 'degenerate', slot: 'degenerate-same-point' });
    // one grid step off the vertical is not degenerate
    expect(compute({ eye: [0.1, 0, 5], target: [0, 0, 0] }).degenerate).toBeNull();
    for (const m of [down, up, same]) {
      const live = lesson.live!(m, { eye: m.eye, target: m.target, conv: m.conv }, 'en');
      for (const v of Object.values(live)) expect(v).not.toMatch(/NaN|undefined|Infinity/);
      for (const v of Object.values(m)) if (Array.isArray(v) || v instanceof Float64Array) for (const x of Array.from(v as ArrayLike<number>)) expect(Number.isFinite(x)).toBe(true);
    }
  });

  it('the camera link gives ρ, θ, φ of eye − target on the camera lesson’s grid', () => {
    const at = cameraLink([0, 6, 0], [0, 0, 0]);
    expect(at).toEqual({ rho: 6, theta: 90, phi: 90, clamped: false, relative: false, query: 'rho=6&theta=90&phi=90' });
    const m = compute({ eye: [0, 6, 0], target: [0, 0, 0] });
    expect(cameraHref(m, 'fr')).toBe('../camera/?rho=6&theta=90&phi=90&lang=fr');
    // the camera lesson's C at that position is this page's C
    expect(cameraMatrix(6, radians(90), radians(90))).toBeCloseToArray(m.C!, 1e-15);
    // relative to the target; ρ rounded to 0.1, angles to 1°
    const rel = cameraLink([2, 2, 2], [1, 1, 1]);
    expect(rel).toMatchObject({ rho: 1.7, theta: 45, phi: 55, relative: true, clamped: false });
    // too close: ρ brought into [1, 20]; straight above: θ = 0, φ = 0 (the camera lesson's pole)
    expect(cameraLink([0.2, 0, 0], [0, 0, 0])).toMatchObject({ rho: 1, clamped: true });
    expect(cameraLink([0, 0, 4], [0, 0, 0])).toMatchObject({ rho: 4, theta: 0, phi: 0 });
    expect(cameraLink([-8, 0, 0], [0, 0, 0])).toMatchObject({ theta: 180, phi: 90 });
    fc.assert(
      fc.property(paramsArb, (p) => {
        const link = cameraLink(p.eye, p.target);
        const back = parseParams([...cameraParams], link.query);
        expect(back.notices.filter((n) => n.param !== 'rho' || !link.clamped)).toEqual([]);
        expect(back.values).toEqual({ rho: link.rho, theta: link.theta, phi: link.phi, conv: 'course' });
        expect(link.rho).toBeLessThanOrEqual(20); // the boxes keep ‖eye − target‖ ≤ 11√3
      }),
    );
  });

  it('the exercises are met by their intended answers and not by others', () => {
    const byId = (id: string) => lesson.exercises.find((e) => e.id === id)!;
    const state = (id: string, eye: Vec3, target: Vec3 = [0, 0, 0]) => {
      const e = byId(id);
      if (e.kind !== 'state') throw new Error('state exercise expected');
      return e.check({ eye, target, conv: 'course' }, compute({ eye, target }));
    };
    expect(state('right-is-j', [5, 0, 2])).toBe(true);
    expect(state('right-is-j', [5, 0, -3], [0, 0, 1])).toBe(true);
    expect(state('right-is-j', [-5, 0, 2])).toBe(false); // looking along +i: U = −j
    expect(state('right-is-j', [5, 1, 2])).toBe(false);
    expect(state('right-is-j', [0, 0, 5])).toBe(false); // no U at all
    expect(state('break-it', [1, 1, 5], [1, 1, 0])).toBe(true);
    expect(state('break-it', [1, 1, -3], [1, 1, 0])).toBe(false); // below: N = +k, also degenerate, but not what was asked
    expect(state('break-it', [1.1, 1, 5], [1, 1, 0])).toBe(false);
    const hand = byId('slide-hand');
    const picture = byId('picture');
    if (hand.kind !== 'choice' || picture.kind !== 'choice') throw new Error('choice exercises expected');
    // the intended answers are what compute says: (U∧V)·N = +1 (direct), and only the height flips
    expect(hand.answer).toBe(compute({ eye: [6, 3.5, 4], target: [0, 0, 0] }).handedness! > 0 ? 'direct' : 'indirect');
    expect(picture.answer).toBe('flipped');
    expect(hand.options).toContain(hand.answer);
    expect(picture.options).toContain(picture.answer);
  });

  it('its parameters round-trip through the URL; the defaults are the first state', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.values).toEqual(p);
        expect(back.notices).toEqual([]);
      }),
    );
    expect(defaults(lesson.params)).toEqual({ eye: [6, 3.5, 4], target: [0, 0, 0], conv: 'course' });
    expect(parseParams(lesson.params, 'eye=0,0,9&target=1,2').notices.map((n) => [n.param, n.kind])).toEqual([['eye', 'clamped'], ['target', 'invalid']]);
  });
});

// U from the slide's formula written out, as a cross-check of src/math on one example:
// eye (5, 0, 0), target O: N = −i, U = N∧k = j, V = N∧U = −k, V′ = U∧N = k.
describe('look-at lesson: one example by hand', () => {
  it('looking along −i', () => {
    const m: LookAtModel = compute({ eye: [5, 0, 0], target: [0, 0, 0] });
    expect([m.N, m.U, m.V, m.Vfix]).toBeCloseToArray([[-1, 0, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]], 1e-15);
    expect(normalize(cross(m.N!, [0, 0, 1]))).toBeCloseToArray(m.U!, 0);
    expect(rowsOf(m.C!)).toBeCloseToArray([[0, 1, 0], [0, 0, 1], [-1, 0, 0]], 1e-15);
    expect(rowsOf(m.Cslide!)).toBeCloseToArray([[0, 1, 0], [0, 0, -1], [-1, 0, 0]], 1e-15);
  });
});

describe('the note on the camera lesson’s link', () => {
  it('is printed as French is in French (decimal commas, « ; » between values, no-break spaces), plainly in English', () => {
    const base = defaults(lesson.params);
    // the eye placed relative to a moved aimed point (ρ a decimal), then so close that the camera lesson's ρ is clamped
    for (const eye of [[7.5, 0.3, 6.1], [1.3, 0, 0]] as const) {
      const p = { ...base, eye, target: [1, 0, 0] as const };
      const m = compute(p);
      const fr = lesson.live!(m, p, 'fr').cameraNote!;
      const en = lesson.live!(m, p, 'en').cameraNote!;
      expect(fr, fr).not.toMatch(/\d\.\d/);
      expect(fr, fr).not.toMatch(/ [;:]/);
      expect(fr, fr).toMatch(/^ρ = \d+(,\d+)?\u202f; θ = −?\d+(,\d+)?°\u202f; φ = \d+(,\d+)?°\u202f; la leçon sur la caméra vise toujours O\u202f: /);
      expect(en, en).toMatch(/^ρ = \d+(\.\d+)?, θ = −?\d+(\.\d+)?°, φ = \d+(\.\d+)?°; the camera lesson always aims at O: /);
    }
    const close = compute({ ...base, eye: [1.3, 0, 0], target: [1, 0, 0] });
    expect(lesson.live!(close, { ...base, eye: [1.3, 0, 0], target: [1, 0, 0] }, 'fr').cameraNote).toMatch(/ρ est ramené dans \[1\u202f; 20\]/);
  });
});

describe('look-at lesson: the conventions (conv)', () => {
  const Yp = (p: readonly number[]) => [p[1]!, p[2]!, p[0]!] as [number, number, number];

  it('View equals gl-matrix’s mat4.lookAt(Y·eye, Y·target, (0, 1, 0)) and three.js’s camera.matrixWorldInverse under opengl and webgpu, and C under the course', () => {
    fc.assert(
      fc.property(generic, (p) => {
        const m = compute(p);
        expect(m.eyeGL).toEqual(Yp(p.eye));
        expect(m.targetGL).toEqual(Yp(p.target));
        if (p.conv === 'course') {
          expect(m.View).toBeCloseToArray(m.C!, 0);
          return;
        }
        const scale = 1 + Math.hypot(...p.eye);
        const gl = glMat4.lookAt(new Float64Array(16), m.eyeGL, m.targetGL, [0, 1, 0]);
        expect(m.View).toBeCloseToArray(gl, 1e-12 * scale);
        const cam = new PerspectiveCamera();
        cam.position.set(...m.eyeGL);
        cam.lookAt(...m.targetGL);
        cam.updateMatrixWorld(true);
        expect(m.View).toBeCloseToArray(Array.from(cam.matrixWorldInverse.elements), 1e-9 * scale);
        // only the depth row changes sign against C, once the world is y-up
        expect(rowsOf(multiply(m.View!, m.Y))).toBeCloseToArray([...rowsOf(m.C!).slice(0, 2), rowsOf(m.C!)[2]!.map((x) => -x)], 1e-15);
      }),
    );
  });

  it('where C is undefined so is View, and gl-matrix’s lookAt gives no camera (zero rows, or the identity when eye = target), as the text says', () => {
    for (const conv of CONVENTIONS) {
      const down = compute({ eye: [1, 2, 5], target: [1, 2, -1], conv });
      expect(down.View).toBeNull();
      const gl = glMat4.lookAt(new Float64Array(16), down.eyeGL, down.targetGL, [0, 1, 0]);
      // rows 1 and 2 (U, V) are zero: the entries 0, 4, 8 and 1, 5, 9 of the column-major array
      for (const k of [0, 4, 8, 1, 5, 9]) expect(gl[k]).toBe(0);
      const same = compute({ eye: [1, 1, 1], target: [1, 1, 1], conv });
      expect(same.View).toBeNull();
      expect(Array.from(glMat4.lookAt(new Float64Array(16), same.eyeGL, same.targetGL, [0, 1, 0]))).toEqual(Array.from(I));
    }
  });

  it('the link to the camera lesson carries the convention, except the default one', () => {
    expect(cameraHref(compute({ eye: [0, 6, 0], target: [0, 0, 0], conv: 'opengl' }), 'en')).toBe('../camera/?rho=6&theta=90&phi=90&lang=en&conv=opengl');
    expect(cameraHref(compute({ eye: [0, 6, 0], target: [0, 0, 0], conv: 'course' }), 'en')).toBe('../camera/?rho=6&theta=90&phi=90&lang=en');
    const back = parseParams([...cameraParams], 'rho=6&theta=90&phi=90&conv=webgpu');
    expect(back.values).toMatchObject({ conv: 'webgpu' });
    expect(back.notices).toEqual([]);
  });

  it('conv changes no panel of the slides', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const course = compute({ ...p, conv: 'course' });
        const other = compute(p);
        for (const panel of lesson.panels.filter((x) => x.name !== 'View')) expect(panel.value(other), panel.name).toEqual(panel.value(course));
      }),
    );
  });
});
