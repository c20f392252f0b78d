// The Barr lesson's compute against src/math, central finite differences of the deformation
// itself, the cofactor identities, the slide's twist matrices entry for entry, and the exercises.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute, type BarrParams } from '../../../lessons/barr/lesson';
import {
  APOTHEM, deformer, HEIGHT, nearestFace, profileShape, sideNormal, singularPlace, taperProfile, twistProfile,
  type DeformationKind, type DeformationSpec, type ProfileKind,
} from '../../../lessons/barr/deformation';
import { deformNormal, linearProfile, taperJacobian, twistCofactor, twistJacobian } from '../../../src/math/barr';
import { cofactor3, determinant3, identity3, multiply3, toRows3, transformVec3, transpose3 } from '../../../src/math/mat3';
import { cross, dot, length } from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/types';
import { defaults, parseParams, serializeParams } from '../../../src/kit/params';
import { jacobianFD } from '../../support/finite-differences';

const rad = Math.PI / 180;
const KINDS: readonly DeformationKind[] = ['scale', 'taper', 'twist', 'bend'];
const PROFILES: readonly ProfileKind[] = ['linear', 'quadratic', 'sine'];

// Numbers on a 1e-2 grid, as the controls give them (amount and probe have step 0.01).
const grid = (min: number, max: number) => fc.integer({ min: Math.round(min * 100), max: Math.round(max * 100) }).map((k) => k / 100);
const probeArb: fc.Arbitrary<Vec3> = fc.tuple(grid(-1, 1), grid(-1, 1), grid(0, HEIGHT));
/** Amounts where det J > 0 on the whole bar, per kind (the drawable ones). */
const amountArb = (kind: DeformationKind) =>
  kind === 'taper' ? grid(-0.45, 1.5) : kind === 'scale' ? grid(-0.9, 2) : kind === 'bend' ? grid(-110, 110) : grid(-180, 180);
const paramsArb: fc.Arbitrary<BarrParams> = fc
  .record({ deformation: fc.constantFrom(...KINDS), profile: fc.constantFrom(...PROFILES), probe: probeArb })
  .chain((p) => amountArb(p.deformation).map((amount) => ({ ...p, amount })));

const spec = (p: BarrParams): DeformationSpec => ({ kind: p.deformation, profile: p.profile, amount: p.amount });
// The bend's derivative in z jumps at the ends of the bent region (z = 0, z = H) unless x = 0: keep FD away from them.
const awayFromKinks = (p: BarrParams) => p.deformation !== 'bend' || (p.probe[2] > 0.01 && p.probe[2] < HEIGHT - 0.01);

describe('barr lesson compute', () => {
  it('J is the central finite difference of the deformation, for every kind and profile', () => {
    fc.assert(
      fc.property(paramsArb.filter(awayFromKinks), (p) => {
        const m = compute(p);
        const fd = jacobianFD(deformer(spec(p)).point, m.P, 1e-5);
        const size = Math.max(1, ...Array.from(m.J, Math.abs));
        expect(m.J).toBeCloseToArray(fd, 1e-7 * size);
      }),
    );
  });

  it('the taper and the twist are src/math’s, with r(z) = 1 + a·z and θ(z) = a·z (a in degrees per unit) for the linear profile', () => {
    fc.assert(
      fc.property(probeArb, grid(-0.45, 1.5), grid(-180, 180), (P, a, deg) => {
        const taper = compute({ deformation: 'taper', profile: 'linear', amount: a, probe: P });
        expect(taper.J).toBeCloseToArray(taperJacobian(P, linearProfile(1, a)), 1e-15);
        expect(taper.profileAtP).toBeCloseTo(1 + a * P[2], 14);
        const twist = compute({ deformation: 'twist', profile: 'linear', amount: deg, probe: P });
        // (deg/180)·π here and deg·(π/180) there differ in the last bit: θ′ up to π per unit, θ up to 2π
        expect(twist.J).toBeCloseToArray(twistJacobian(P, linearProfile(0, deg * rad)), 1e-14);
        expect(twist.Jcof).toBeCloseToArray(twistCofactor(P, linearProfile(0, deg * rad)), 1e-14);
        expect(twist.profileAtP).toBeCloseTo(deg * P[2], 10);
      }),
    );
  });

  it('the twist’s J and J̃ are the slide’s matrices entry for entry', () => {
    fc.assert(
      fc.property(probeArb, grid(-180, 180), fc.constantFrom(...PROFILES), ([x, y, z], deg, profile) => {
        const m = compute({ deformation: 'twist', profile, amount: deg, probe: [x, y, z] });
        const g = profileShape(profile);
        const theta = deg * rad * g.g(z), dtheta = deg * rad * g.dg(z);
        const c = Math.cos(theta), s = Math.sin(theta);
        // slide "Calcul de normales après torsion autour de l'axe O_z"
        expect(toRows3(m.J)).toBeCloseToArray([
          [c, -s, -dtheta * (x * s + y * c)],
          [s, c, dtheta * (x * c - y * s)],
          [0, 0, 1],
        ], 1e-14);
        // slide "Matrice des cofacteurs", with x, y the coordinates before the twist
        expect(toRows3(m.Jcof)).toBeCloseToArray([
          [c, -s, 0],
          [s, c, 0],
          [dtheta * y, -dtheta * x, 1],
        ], 1e-14);
        // its "on en déduit": the third column is (−θ′Y, θ′X, 1) with the deformed X, Y
        const [X, Y] = m.Pdef;
        expect([m.J[6], m.J[7], m.J[8]]).toBeCloseToArray([-dtheta * Y, dtheta * X, 1], 1e-14);
        expect(m.detJ).toBeCloseTo(1, 14);
      }),
    );
  });

  it('J̃ is the cofactor matrix: ᵗJ̃·J = det(J)·I, J̃ = cofactor3(J), det J = det of src/math, N = deformNormal(J, n)', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const size = Math.max(1, ...Array.from(m.J, Math.abs)) ** 2;
        expect(m.Jcof).toBeCloseToArray(cofactor3(m.J), 1e-13 * size);
        const I = identity3().map((v) => v * m.detJ);
        expect(multiply3(transpose3(m.Jcof), m.J)).toBeCloseToArray(I, 1e-13 * size);
        expect(m.detJ).toBe(determinant3(m.J));
        expect(m.N).toBeCloseToArray(deformNormal(m.J, m.n), 1e-13 * size);
        expect(m.Jn).toBeCloseToArray(transformVec3(m.J, m.n), 0);
      }),
    );
  });

  it('N is perpendicular to the deformed face (finite differences along the face), J n in general is not', () => {
    fc.assert(
      fc.property(paramsArb.filter(awayFromKinks), (p) => {
        const m = compute(p);
        const F = deformer(spec(p)).point;
        // two tangents of the face through P: k and n ∧ k for a side, i and j for a cap
        const tangents: Vec3[] = m.n[2] === 0 ? [[0, 0, 1], cross(m.n, [0, 0, 1])] : [[1, 0, 0], [0, 1, 0]];
        const h = 1e-5;
        for (const t of tangents) {
          const a = F([m.P[0] + h * t[0], m.P[1] + h * t[1], m.P[2] + h * t[2]]);
          const b = F([m.P[0] - h * t[0], m.P[1] - h * t[1], m.P[2] - h * t[2]]);
          const image: Vec3 = [(a[0] - b[0]) / (2 * h), (a[1] - b[1]) / (2 * h), (a[2] - b[2]) / (2 * h)];
          expect(Math.abs(dot(m.N, image)) / (length(m.N) * length(image))).toBeLessThan(1e-6);
        }
      }),
    );
    // the twist off a face's middle line: J n leans by atan(θ′·y) from N
    const m = compute({ deformation: 'twist', profile: 'linear', amount: 45, probe: [0.5, 0.15, 1.2] });
    expect(m.naiveError!).toBeCloseTo(Math.atan(45 * rad * 0.15) / rad, 10);
  });

  it('the scale, the taper and the bend have the Jacobians and determinants the text gives', () => {
    const P: Vec3 = [0.3, -0.2, 1.1];
    const s = compute({ deformation: 'scale', profile: 'linear', amount: 0.5, probe: P });
    expect(toRows3(s.J)).toEqual([[1.5, 0, 0], [0, 1, 0], [0, 0, 1]]);
    expect(toRows3(s.Jcof)).toEqual([[1, 0, 0], [0, 1.5, 0], [0, 0, 1.5]]);
    const t = compute({ deformation: 'taper', profile: 'linear', amount: 0.4, probe: P });
    expect(t.detJ).toBeCloseTo((1 + 0.4 * 1.1) ** 2, 14);
    // Barr's bend, the bar along z bending towards +x: θ = kz, X = 1/k − (1/k − x) cos θ, Z = (1/k − x) sin θ
    const deg = 30, k = deg * rad, theta = k * P[2];
    const b = compute({ deformation: 'bend', profile: 'linear', amount: deg, probe: P });
    expect(b.Pdef).toBeCloseToArray([1 / k - (1 / k - P[0]) * Math.cos(theta), P[1], (1 / k - P[0]) * Math.sin(theta)], 1e-14);
    const stretch = 1 - k * P[0];
    expect(toRows3(b.J)).toBeCloseToArray([
      [Math.cos(theta), 0, stretch * Math.sin(theta)],
      [0, 1, 0],
      [-Math.sin(theta), 0, stretch * Math.cos(theta)],
    ], 1e-15);
    expect(b.detJ).toBeCloseTo(stretch, 15);
    expect(b.top).toBe(60);
  });

  it('the profiles: g(0) = 0 (the base stays), g′ is the derivative of g, linear and quadratic agree at the top', () => {
    for (const kind of PROFILES) {
      const g = profileShape(kind);
      expect(g.g(0)).toBe(0);
      for (let z = 0.05; z < HEIGHT; z += 0.1) expect(g.dg(z)).toBeCloseTo((g.g(z + 1e-6) - g.g(z - 1e-6)) / 2e-6, 8);
      for (const amount of [-0.3, 0.7]) {
        const r = taperProfile({ kind: 'taper', profile: kind, amount });
        const theta = twistProfile({ kind: 'twist', profile: kind, amount: amount * 100 });
        for (const z of [0, 0.4, 1.3, 2]) {
          expect(r.f(z)).toBeCloseTo(1 + amount * g.g(z), 14);
          expect(r.df(z)).toBeCloseTo(amount * g.dg(z), 14);
          expect(theta.f(z)).toBeCloseTo(amount * 100 * rad * g.g(z), 14);
        }
      }
    }
    expect(profileShape('quadratic').g(HEIGHT)).toBe(profileShape('linear').g(HEIGHT));
    expect(profileShape('sine').g(HEIGHT)).toBeCloseTo(0, 15);
  });

  it('det J ≤ 0 on the bar is found and announced as degenerate: a taper with r(z) = 0, a flat or mirrored scale, a pinched bend', () => {
    const at = (kind: DeformationKind, profile: ProfileKind, amount: number) => {
      const p: BarrParams = { deformation: kind, profile, amount, probe: [0.5, 0, 1] };
      const m = compute(p);
      return { m, status: lesson.status!(m, p) };
    };
    // linear taper: r(z) = 1 + az vanishes at z = −1/a, inside [0, 2] from a = −0.5 on
    const cone = at('taper', 'linear', -0.5);
    expect(cone.m.singular).toEqual({ axis: 'z', at: 2 });
    expect(cone.status).toEqual({ kind: 'degenerate', slot: 'singular-taper' });
    expect(at('taper', 'linear', -0.49).m.singular).toBeNull();
    for (const profile of PROFILES) {
      for (const a of [-0.6, -0.9, -1.7, -3, -40]) {
        const place = singularPlace({ kind: 'taper', profile, amount: a });
        if (place) expect(taperProfile({ kind: 'taper', profile, amount: a }).f(place.at)).toBeCloseTo(0, 12);
        // and where none is found, r stays positive on the whole height
        else for (let z = 0; z <= HEIGHT; z += 0.01) expect(taperProfile({ kind: 'taper', profile, amount: a }).f(z)).toBeGreaterThan(0);
      }
    }
    expect(at('scale', 'linear', -1).status).toEqual({ kind: 'degenerate', slot: 'singular-scale' });
    expect(at('scale', 'linear', -1.5).status?.kind).toBe('degenerate');
    expect(at('scale', 'linear', -0.99).status).toBeNull();
    // the bend: det J = 1 − kx vanishes inside the bar (|x| ≤ 0.5) once |k| ≥ 2 rad per unit
    expect(at('bend', 'linear', 114.59).m.singular).toBeNull();
    const pinched = at('bend', 'linear', 114.6);
    expect(pinched.status).toEqual({ kind: 'degenerate', slot: 'singular-bend' });
    expect(1 - 114.6 * rad * pinched.m.singular!.at).toBeCloseTo(0, 14);
    expect(at('twist', 'linear', -180).m.singular).toBeNull();
    // too wide to see; a profile the deformation ignores
    expect(at('taper', 'linear', 90).status).toEqual({ kind: 'info', slot: 'large' });
    expect(at('bend', 'sine', 30).status).toEqual({ kind: 'info', slot: 'profile-unused' });
    expect(at('twist', 'sine', 30).status).toBeNull();
  });

  it('n is the outward normal of the face whose plane passes nearest to P; on the surface, the bar’s own normal', () => {
    expect(nearestFace([0.5, 0.15, 1.2])).toEqual({ face: 'side-0', n: [1, 0, 0], distance: 0 });
    expect(nearestFace([0, 0.5, 1]).face).toBe('side-2');
    expect(nearestFace([0.1, 0, 1.95])).toMatchObject({ face: 'top', n: [0, 0, 1] });
    expect(nearestFace([0, 0, 0.02])).toMatchObject({ face: 'bottom', n: [0, 0, -1] });
    expect(nearestFace([0.4, 0.4, 1]).n).toBeCloseToArray([Math.SQRT1_2, Math.SQRT1_2, 0], 1e-16);
    for (let k = 0; k < 8; k++) {
      const n = sideNormal(k);
      expect(n).toBeCloseToArray([Math.cos((k * Math.PI) / 4), Math.sin((k * Math.PI) / 4), 0], 1e-15);
      const onFace: Vec3 = [APOTHEM * n[0], APOTHEM * n[1], 0.7];
      expect(nearestFace(onFace).face).toBe(`side-${k}`);
    }
    const m = compute({ deformation: 'taper', profile: 'linear', amount: 0.2, probe: [0.5, 0.15, 1.2] });
    expect(m.onSurface).toBe(true);
    expect(compute({ deformation: 'taper', profile: 'linear', amount: 0.2, probe: [0.2, 0.1, 1] }).onSurface).toBe(false);
  });
});

describe('barr lesson: exercises and URL', () => {
  const state = lesson.exercises.filter((e) => e.kind === 'state');
  const check = (id: string, p: BarrParams) => {
    const e = state.find((x) => x.id === id);
    if (!e || e.kind !== 'state') throw new Error(`no state exercise ${id}`);
    return e.check(p, compute(p));
  };
  const start = defaults(lesson.params) as BarrParams;

  it('has at least three exercises with instant feedback (state checks)', () => expect(state.length).toBeGreaterThanOrEqual(3));

  it('no exercise is met in the default state, nor after one click on any choice', () => {
    const oneClick: BarrParams[] = [start];
    for (const deformation of KINDS) oneClick.push({ ...start, deformation });
    for (const profile of PROFILES) oneClick.push({ ...start, profile });
    for (const e of state) {
      if (e.kind !== 'state') continue;
      for (const p of oneClick) expect(e.check(p, compute(p)), `${e.id} at ${JSON.stringify(p)}`).toBe(false);
    }
  });

  it('each exercise is met by its intended answer and not by a near miss', () => {
    expect(check('half-top', { ...start, deformation: 'taper', amount: -0.25 })).toBe(true);
    expect(check('half-top', { ...start, deformation: 'taper', profile: 'quadratic', amount: -0.25 })).toBe(true);
    expect(check('half-top', { ...start, deformation: 'taper', amount: -0.24 })).toBe(false);
    expect(check('half-top', { ...start, deformation: 'scale', amount: -0.5 })).toBe(false);
    expect(check('naive-right', { ...start, probe: [0.5, 0, 1.2] })).toBe(true);
    expect(check('naive-right', { ...start, probe: [0, 0, 2] })).toBe(true); // the top's centre
    expect(check('naive-right', { ...start, probe: [0.5, 0.01, 1.2] })).toBe(false);
    expect(check('naive-right', { ...start, probe: [0.3, 0, 1.2] })).toBe(false); // inside the bar
    expect(check('naive-right', { ...start, amount: 0, probe: [0.5, 0, 1.2] })).toBe(false); // no twist at all
    expect(check('neutral', { ...start, deformation: 'bend', probe: [0, 0.5, 1] })).toBe(true);
    expect(check('neutral', { ...start, deformation: 'bend', probe: [0.01, 0.5, 1] })).toBe(false);
    expect(check('neutral', { ...start, deformation: 'twist', probe: [0, 0.5, 1] })).toBe(false);
  });

  it('its parameters round-trip through the URL, and the default is the twist of the slides', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.values).toEqual(p);
        expect(back.notices).toEqual([]);
      }),
    );
    expect(start).toEqual({ deformation: 'twist', profile: 'linear', amount: 90, probe: [0.15, -0.5, 1] });
  });

  it('the default model is finite everywhere', () => {
    const m = compute(start);
    for (const v of [m.J, m.Jcof, m.n, m.N, m.Jn, m.Pdef]) for (const x of v) expect(Number.isFinite(x)).toBe(true);
  });
});
