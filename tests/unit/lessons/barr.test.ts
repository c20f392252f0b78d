// The Barr lesson's compute against src/math, central finite differences of the deformation
// itself, the cofactor identities, the slide's twist matrices entry for entry, the exercises,
// each deformation's amount slider (its range, and `amount` kept equal to it by the store), the
// live values the text shows, and what the text must not give away before an exercise.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { AMOUNT_RANGES, AMOUNT_STEP, compute, type BarrParams, type BarrState } from '../../../lessons/barr/lesson';
import {
  APOTHEM, deformer, HEIGHT, nearestFace, profileShape, sideNormal, singularPlace, taperProfile, twistProfile,
  type DeformationKind, type DeformationSpec, type ProfileKind,
} from '../../../lessons/barr/deformation';
import { deformNormal, linearProfile, taperJacobian, twistCofactor, twistJacobian } from '../../../src/math/barr';
import { cofactor3, determinant3, identity3, multiply3, toRows3, transformVec3, transpose3 } from '../../../src/math/mat3';
import { cross, dot, length } from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/types';
import { formatNumber } from '../../../src/kit/format';
import { defaults, parseParams, serializeParams, type LengthSpec } from '../../../src/kit/params';
import { createStore } from '../../../src/kit/store';
import { readUrl } from '../../../src/kit/url-sync';
import { parseLessonText } from '../../../src/kit/build/markdown';
import { jacobianFD } from '../../support/finite-differences';

const rad = Math.PI / 180;
const KINDS: readonly DeformationKind[] = ['scale', 'taper', 'twist', 'bend'];
const PROFILES: readonly ProfileKind[] = ['linear', 'quadratic', 'sine'];

// Numbers on a 1e-2 grid, as the controls give them (amount and probe have step 0.01).
const grid = (min: number, max: number) => fc.integer({ min: Math.round(min * 100), max: Math.round(max * 100) }).map((k) => k / 100);
const probeArb: fc.Arbitrary<Vec3> = fc.tuple(grid(-1, 1), grid(-1, 1), grid(0, HEIGHT));
/** Amounts where det J > 0 on the whole bar, per kind (the drawable ones), within each slider's range. */
const amountArb = (kind: DeformationKind) =>
  kind === 'taper' ? grid(-0.45, 1) : kind === 'scale' ? grid(-0.9, 1.5) : kind === 'bend' ? grid(-110, 110) : grid(-180, 180);
const paramsArb: fc.Arbitrary<BarrState> = fc
  .record({ deformation: fc.constantFrom(...KINDS), profile: fc.constantFrom(...PROFILES), probe: probeArb })
  .chain((p) => amountArb(p.deformation).map((amount) => ({ ...p, amount })));

const start = defaults(lesson.params) as BarrParams;
/** Every parameter: a state, the chosen deformation's slider at its amount, the other sliders anywhere on theirs. */
const sliderArb = (kind: DeformationKind) => grid(AMOUNT_RANGES[kind].min, AMOUNT_RANGES[kind].max);
const fullArb: fc.Arbitrary<BarrParams> = fc
  .tuple(paramsArb, sliderArb('scale'), sliderArb('taper'), sliderArb('twist'), sliderArb('bend'))
  .map(([p, amountScale, amountTaper, amountTwist, amountBend]) => ({
    ...p, amountScale, amountTaper, amountTwist, amountBend, [AMOUNT_RANGES[p.deformation].name]: p.amount,
  }));

/** The lesson's store as a page opens it on this query (its derive run on what the query names), with a tick to flush changes. */
function store(query: string) {
  const url = readUrl(lesson.params, query, lesson.steps.length);
  const frames: (() => void)[] = [];
  const s = createStore({
    specs: lesson.params, compute: lesson.compute, params: url.params, given: url.given, step: null,
    steps: lesson.steps.length, lang: 'en', derive: lesson.derive, schedule: (fn) => frames.push(fn),
  });
  return { store: s, set: (patch: Partial<BarrParams>) => { s.setParams(patch); frames.splice(0).forEach((fn) => fn()); } };
}
const opened = (query: string) => store(query).store.get();
const spec = (p: BarrState): DeformationSpec => ({ kind: p.deformation, profile: p.profile, amount: p.amount });
// The bend's derivative in z jumps at the ends of the bent region (z = 0, z = H) unless x = 0: keep FD away from them.
const awayFromKinks = (p: BarrState) => p.deformation !== 'bend' || (p.probe[2] > 0.01 && p.probe[2] < HEIGHT - 0.01);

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
      fc.property(probeArb, grid(-0.45, 1), grid(-180, 180), (P, a, deg) => {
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
      const p: BarrParams = { ...start, deformation: kind, profile, amount, probe: [0.5, 0, 1] };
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
    // an amount beyond its deformation's slider (only a URL can give one); a profile the deformation ignores
    expect(at('taper', 'linear', 90).status).toEqual({ kind: 'info', slot: 'amount-outside' });
    expect(at('scale', 'linear', 1.51).status).toEqual({ kind: 'info', slot: 'amount-outside' });
    expect(at('scale', 'linear', 1.5).status).toBeNull();
    expect(at('taper', 'linear', -2.5).status?.kind).toBe('degenerate'); // the degenerate case first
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
      fc.property(fullArb, (p) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.values).toEqual(p);
        expect(back.notices).toEqual([]);
        // and the page's store opens on that very state (derive has nothing to change)
        expect(opened(serializeParams(lesson.params, p)).params).toEqual(p);
      }),
    );
    expect(start).toEqual({
      deformation: 'twist', profile: 'linear', amount: 90, probe: [0.15, -0.5, 1],
      amountScale: 0.5, amountTaper: 0.3, amountTwist: 90, amountBend: 45,
    });
  });

  it('the choice exercises’ answers are the maths’: det J = 1 on x = 0 only for the bend, and a twisted edge gets longer', () => {
    const choice = (id: string) => {
      const e = lesson.exercises.find((x) => x.id === id);
      if (!e || e.kind !== 'choice') throw new Error(`no choice exercise ${id}`);
      return e;
    };
    expect(choice('neutral-predict').answer).toBe('middle');
    // bending towards +x (a > 0): det J < 1 on the inner side x = 0.5, 1 on x = 0, > 1 on the outer side x = −0.5
    const det = (x: number) => compute({ deformation: 'bend', profile: 'linear', amount: 45, probe: [x, 0.5, 1] }).detJ;
    expect(det(0.5)).toBeLessThan(1);
    expect(det(0)).toBe(1);
    expect(det(-0.5)).toBeGreaterThan(1);
    expect(choice('lengths').answer).toBe('longer');
    // the edge at a corner of the octagon, under the starting twist, summed as a polyline of 4000 pieces:
    // the helix of the text, 2·√(1 + θ′²ρ²) with θ′ = π/2 and ρ the circumradius, ≈ 2.63
    const rho = APOTHEM / Math.cos(Math.PI / 8);
    const corner: Vec3 = [rho * Math.cos(Math.PI / 8), rho * Math.sin(Math.PI / 8), 0];
    const F = deformer({ kind: 'twist', profile: 'linear', amount: start.amount }).point;
    let edge = 0;
    let prev = F(corner);
    for (let k = 1; k <= 4000; k++) {
      const q = F([corner[0], corner[1], (k / 4000) * HEIGHT]);
      edge += length([q[0] - prev[0], q[1] - prev[1], q[2] - prev[2]]);
      prev = q;
    }
    const helix = 2 * Math.sqrt(1 + (Math.PI / 2) ** 2 * rho ** 2);
    expect(edge).toBeCloseTo(helix, 6);
    expect(helix.toFixed(2)).toBe('2.63');
  });

  it('the default model is finite everywhere', () => {
    const m = compute(start);
    for (const v of [m.J, m.Jcof, m.n, m.N, m.Jn, m.Pdef]) for (const x of v) expect(Number.isFinite(x)).toBe(true);
  });
});

describe('barr lesson: each deformation’s amount slider', () => {
  const specOf = (name: string) => lesson.params.find((p) => p.name === name) as LengthSpec;
  const sliders = (Object.keys(AMOUNT_RANGES) as DeformationKind[]).map((kind) => ({ kind, spec: specOf(AMOUNT_RANGES[kind].name) }));
  // a slider of 300 px, its thumb included: one pixel of drag moves it by (max − min)/300
  const perPixel = (s: LengthSpec) => (s.max - s.min) / 300;

  it('the scale and the taper move by at most one step (0.01) a pixel on a 300 px slider, so 0.5 is reached by dragging', () => {
    for (const { kind, spec: s } of sliders.filter((x) => x.kind === 'scale' || x.kind === 'taper')) {
      expect(s.step, kind).toBe(AMOUNT_STEP);
      expect(perPixel(s), kind).toBeLessThanOrEqual(s.step + 1e-12);
      expect(s.min, kind).toBeLessThan(0.5);
      expect(s.max, kind).toBeGreaterThanOrEqual(0.5);
    }
    // the old single slider, −180 to 180, moved 1.2 a pixel at 300 px (0.84 at the 430 px of the report)
    expect((180 - -180) / 300).toBeGreaterThan(1);
  });

  it('each range holds what its deformation shows: tens of degrees for the twist, the bend’s pinch beyond 360/π, the degenerate taper and scale', () => {
    const range = (kind: DeformationKind) => specOf(AMOUNT_RANGES[kind].name);
    expect([range('twist').min, range('twist').max]).toEqual([-180, 180]);
    expect(range('bend').max).toBeGreaterThan(360 / Math.PI);
    expect(singularPlace({ kind: 'bend', profile: 'linear', amount: range('bend').max })).not.toBeNull();
    expect(singularPlace({ kind: 'taper', profile: 'linear', amount: range('taper').min })).not.toBeNull();
    expect(singularPlace({ kind: 'taper', profile: 'sine', amount: range('taper').min })).not.toBeNull(); // the sine waist pinches from −π/2
    expect(singularPlace({ kind: 'scale', profile: 'linear', amount: range('scale').min })).not.toBeNull();
    // every slider lies within the range of `amount` itself, on the same grid
    const amount = specOf('amount');
    for (const { spec: s } of sliders) {
      expect(s.min).toBeGreaterThanOrEqual(amount.min);
      expect(s.max).toBeLessThanOrEqual(amount.max);
      expect(s.step).toBe(amount.step);
      expect(s.default).toBeGreaterThanOrEqual(s.min);
      expect(s.default).toBeLessThanOrEqual(s.max);
    }
  });

  it('only the chosen deformation’s slider is shown, and never the `amount` control itself', () => {
    const shown = lesson.groups!.params!;
    expect(shown.amount).toEqual([]);
    for (const { kind, spec: s } of sliders) expect(shown[s.name]).toEqual([kind]);
  });

  it('moving the shown slider sets `amount`; another deformation brings back its own slider’s value; the others stay', () => {
    const { store: s, set } = store('');
    set({ deformation: 'taper' });
    expect(s.get().params).toMatchObject({ amount: 0.3, amountTaper: 0.3, amountTwist: 90 });
    set({ amountTaper: 0.5 });
    expect(s.get().params.amount).toBe(0.5);
    expect(s.get().model.top).toBeCloseTo(2, 14); // r(2) = 1 + 0.5·2
    set({ deformation: 'twist' });
    expect(s.get().params).toMatchObject({ amount: 90, amountTaper: 0.5 });
    set({ amountBend: 30 }); // a hidden slider moved: nothing shown changes
    expect(s.get().params).toMatchObject({ deformation: 'twist', amount: 90, amountBend: 30 });
    set({ deformation: 'bend' });
    expect(s.get().params.amount).toBe(30);
  });

  it('`amount` from the URL means what it always meant: the shown slider takes it, whatever the other sliders say', () => {
    expect(opened('?deformation=taper&amount=-0.25').params).toMatchObject({ amount: -0.25, amountTaper: -0.25 });
    expect(opened('?deformation=taper&amount=-0.25&amountTaper=0.7').params).toMatchObject({ amount: -0.25, amountTaper: -0.25 });
    expect(opened('?deformation=bend&amount=30').params).toMatchObject({ amount: 30, amountBend: 30, amountTwist: 90 });
    // no amount in the URL: the slider's value is the amount
    expect(opened('?deformation=taper&amountTaper=0.7').params.amount).toBe(0.7);
    expect(opened('?deformation=scale').params.amount).toBe(0.5);
    expect(opened('?amount=12.5').params).toMatchObject({ deformation: 'twist', amountTwist: 12.5 });
  });

  it('an `amount` beyond the slider’s range is used as given and said, the slider at its end; moving it brings a back', () => {
    const { store: s, set } = store('?deformation=taper&amount=90');
    expect(s.get().params).toMatchObject({ amount: 90, amountTaper: 1 });
    expect(s.get().model.outsideSlider).toBe(true);
    expect(lesson.status!(s.get().model, s.get().params)).toEqual({ kind: 'info', slot: 'amount-outside' });
    expect(lesson.live!(s.get().model, s.get().params, 'fr').range).toBe('\u22122 à 1');
    expect(lesson.live!(s.get().model, s.get().params, 'en').range).toBe('\u22122 to 1');
    // the page writes that state back, and it opens the same
    expect(opened(serializeParams(lesson.params, s.get().params)).params).toEqual(s.get().params);
    set({ amountTaper: 0.99 });
    expect(s.get().params.amount).toBe(0.99);
    expect(lesson.status!(s.get().model, s.get().params)).toBeNull();
  });
});

describe('barr lesson: the live values of the text', () => {
  it('θ′ in radians per unit is f′·π/180, the number J uses: J₁₃ = −θ′Y', () => {
    fc.assert(
      fc.property(probeArb, grid(-180, 180), fc.constantFrom(...PROFILES), (P, deg, profile) => {
        const p: BarrParams = { ...start, deformation: 'twist', profile, amount: deg, amountTwist: deg, probe: P };
        const m = compute(p);
        const thetaPrime = m.slopeAtP! * rad;
        expect(m.J[6]!).toBeCloseTo(-thetaPrime * m.Pdef[1], 12);
        expect(lesson.live!(m, p, 'en').thetaPrime).toBe(`${formatNumber(thetaPrime, 4, 'en')} rad per unit`);
      }),
    );
    const m = compute(start);
    expect(lesson.live!(m, start, 'fr').thetaPrime).toBe('1,5708 rad par unité'); // π/2: 90° per unit
  });

  it('the bend’s k = a·π/180 and radius 1/k; the bound 114,59 is 360/π, where 1/k reaches the face x = 0.5', () => {
    const p: BarrParams = { ...start, deformation: 'bend', amount: 45, amountBend: 45 };
    const live = lesson.live!(compute(p), p, 'fr');
    expect(live.k).toBe('0,7854 rad par unité');
    expect(live.radius).toBe('1,27');
    expect(lesson.live!(compute({ ...p, amount: 0 }), { ...p, amount: 0 }, 'en').radius).toBe('∞');
    expect(lesson.live!(compute(start), start, 'en').k).toBe('—');
    expect(1 / ((360 / Math.PI) * rad)).toBeCloseTo(APOTHEM, 14);
    expect((360 / Math.PI).toFixed(2)).toBe('114.59');
  });

  it('French numbers in the live values: decimal comma, U+2212 minus', () => {
    const p: BarrParams = { ...start, deformation: 'taper', amount: -0.25, amountTaper: -0.25 };
    const live = lesson.live!(compute(p), p, 'fr');
    expect(live.amount).toBe('\u22120,25');
    expect(live.top).toBe('0,50');
  });
});

describe('barr lesson: the text gives no exercise away before it is asked', () => {
  const dir = resolve(import.meta.dirname, '../../../lessons/barr');
  for (const lang of ['fr', 'en'] as const) {
    it(`${lang}: the prose, the steps and the panels do not say where det J = 1 for the bend, nor that a twisted edge gets longer`, () => {
      // the Markdown source of each slot (as written, before the build typesets it)
      const source = readFileSync(resolve(dir, `text.${lang}.md`), 'utf8');
      const slots = Object.fromEntries([...source.matchAll(/<!-- slot: ([\w-]+) -->\n([\s\S]*?)(?=\n<!-- slot: |$)/g)].map((m) => [m[1]!, m[2]!]));
      expect(Object.keys(slots)).toEqual(Object.keys(parseLessonText(source, `barr/text.${lang}.md`)));
      const shownFirst = Object.entries(slots).filter(([id]) => !id.startsWith('exercise-'));
      expect(shownFirst.length).toBeGreaterThan(20);
      // det J = 1 − kx (the bend's J may show its entries (1 − kx) sin θ, not its determinant)
      const detOfBend = [/= 1 - kx/, /\\det J = \(1 - kx\)/];
      const giveaways = [...detOfBend, ...(lang === 'fr' ? [/fibre neutre/, /allong/, /hélice/] : [/neutral fibre/, /(?<!no )longer/, /helix/])];
      for (const [id, text] of shownFirst) for (const g of giveaways) expect(text, `${id} says ${g}`).not.toMatch(g);
      // the answers are in the exercises' feedback
      expect(slots['exercise-neutral-predict-right']).toMatch(detOfBend[0]!);
      expect(slots['exercise-lengths-right']).toMatch(lang === 'fr' ? /hélice/ : /helix/);
    });
  }
});
