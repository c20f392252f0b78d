// The pipeline lesson's model (lessons/pipeline/model.ts) against src/math/pipeline.ts and against
// two routes that do not go through it, for random states over the lesson's parameter ranges:
// - the course's chain by hand: the object's chain as three.js matrices, cameraMatrix, perspective(d),
//   the division by w, the window h = d·tan(f_y/2) brought to [−1, 1], the viewport (y down);
// - three.js for opengl/webgpu: a PerspectiveCamera at the annex's y-up image of the camera
//   (xyz_to_zxy), up the y axis, looking at O, and Vector3.project.
// Then its statuses (n ≥ f; each side of the view volume reached and named in both texts), its
// exercises (none answered at the defaults; the choices' answers among their options), the view
// in words in both languages, and the course's P_d in the world (on the ray, at d along N).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { Matrix4, PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import lesson, { compute, CONVENTIONS, OUTSIDE, params, type PipelineParams } from '../../../lessons/pipeline/lesson';
import { describeView } from '../../../lessons/pipeline/view-words';
import { cameraMatrix, cameraPosition } from '../../../src/math/camera';
import { fromRows, multiply, transformHomogeneous } from '../../../src/math/mat4';
import { perspective } from '../../../src/math/projection';
import { pipeline } from '../../../src/math/pipeline';
import { defaults } from '../../../src/kit/params';
import { formatNumber } from '../../../src/kit/format';
import type { ChainStep } from '../../../src/kit/params/chain-spec';
import type { Mat4, Vec3 } from '../../../src/math/types';

const rad = Math.PI / 180;
const base = defaults(params) as unknown as PipelineParams;
const at = (over: Partial<PipelineParams>) => compute({ ...base, ...over });
const text = (lang: 'fr' | 'en') => readFileSync(resolve(import.meta.dirname, `../../../lessons/pipeline/text.${lang}.md`), 'utf8');

/** `a` and `b` entry by entry within tol·(1 + |b|). */
const near = (a: ArrayLike<number> | null | undefined, b: ArrayLike<number>, tol: number, what = '') => {
  expect(a, what).not.toBeNull();
  expect(a!.length, what).toBe(b.length);
  for (let i = 0; i < b.length; i++) expect(Math.abs(a![i]! - b[i]!), `${what}[${i}]: ${a![i]} vs ${b[i]}`).toBeLessThanOrEqual(tol * (1 + Math.abs(b[i]!)));
};

// the lesson's ranges (lesson.ts params), on their grids
const grid = (min: number, max: number, step: number) => fc.integer({ min: Math.round(min / step), max: Math.round(max / step) }).map((k) => Number((k * step).toFixed(6)));
const stepArb: fc.Arbitrary<ChainStep> = fc.oneof(
  fc.tuple(grid(-4, 4, 0.1), grid(-4, 4, 0.1), grid(-4, 4, 0.1)).map((args) => ({ op: 'T', args })),
  fc.tuple(fc.constantFrom('Rx', 'Ry', 'Rz'), grid(-180, 180, 1)).map(([op, a]) => ({ op, args: [a] })),
  // a scaling by 0 flattens the house but is a valid state
  fc.tuple(grid(-3, 3, 0.1), grid(-3, 3, 0.1), grid(-3, 3, 0.1)).map((args) => ({ op: 'S', args })),
);
const paramsArb: fc.Arbitrary<PipelineParams> = fc.record({
  conv: fc.constantFrom(...CONVENTIONS),
  P: fc.tuple(grid(-2, 2, 0.01), grid(-2, 2, 0.01), grid(-2, 2, 0.01)),
  chain: fc.array(stepArb, { maxLength: 4 }),
  rho: grid(2, 20, 0.1),
  theta: grid(-180, 180, 1),
  phi: grid(1, 179, 1),
  d: grid(0.2, 5, 0.1),
  fovy: grid(10, 150, 1),
  near: grid(0.1, 20, 0.1),
  far: grid(0.5, 100, 0.5),
  W: fc.integer({ min: 16, max: 3840 }),
  H: fc.integer({ min: 16, max: 2160 }),
});

/** The chain Mn…M1 (M1 first) with three.js's own matrices, as a column-major Mat4. */
function chainByThree(chain: readonly ChainStep[]): Mat4 {
  const m = new Matrix4();
  for (const s of chain) {
    const [a = 0, b = 0, c = 0] = s.args;
    const f = new Matrix4();
    if (s.op === 'T') f.makeTranslation(a, b, c);
    else if (s.op === 'S') f.makeScale(a, b, c);
    else if (s.op === 'Rx') f.makeRotationX(a * rad);
    else if (s.op === 'Ry') f.makeRotationY(a * rad);
    else f.makeRotationZ(a * rad);
    m.premultiply(f);
  }
  return Float64Array.from(m.elements);
}

/** The course's route by hand: P_ccs = C·M_obj·P, P_d = M_P(d)·P_ccs / w, the window to [−1, 1], the viewport. */
function courseByHand(p: PipelineParams) {
  const Pccs = transformHomogeneous(cameraMatrix(p.rho, p.theta * rad, p.phi * rad), transformHomogeneous(chainByThree(p.chain), [...p.P, 1]));
  const clip = transformHomogeneous(perspective(p.d)!, Pccs);
  const Pd = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
  const h = p.d * Math.tan((p.fovy * rad) / 2), a = p.W / p.H;
  const px = [((Pd[0]! / (a * h) + 1) / 2) * p.W, ((1 - Pd[1]! / h) / 2) * p.H];
  return { Pccs, clip, Pd, px };
}

/** three.js's route: the camera at the y-up image of the course's, looking at O, up y; Vector3.project; the viewport. */
function threeRoute(p: PipelineParams) {
  const Y = (v: readonly number[]) => [v[1]!, v[2]!, v[0]!] as const;
  const camera = new PerspectiveCamera(p.fovy, p.W / p.H, p.near, p.far);
  camera.position.set(...Y(cameraPosition(p.rho, p.theta * rad, p.phi * rad)));
  camera.up.set(0, 1, 0);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const world = new Vector3(...p.P).applyMatrix4(new Matrix4().fromArray(chainByThree(p.chain)));
  const gl = new Vector3(...Y([world.x, world.y, world.z]));
  const depth = -gl.clone().applyMatrix4(camera.matrixWorldInverse).z;
  const ndc = gl.project(camera);
  return { depth, ndc: [ndc.x, ndc.y, ndc.z], px: [((ndc.x + 1) / 2) * p.W, ((1 - ndc.y) / 2) * p.H] };
}

describe('pipeline lesson: the model', () => {
  it('is src/math/pipeline.ts under each convention, with its objects and camera the course’s', () => {
    fc.assert(fc.property(paramsArb, (p) => {
      const m = compute(p);
      const object = chainByThree(p.chain);
      near(m.object, object, 1e-12, 'object');
      near(m.camera, cameraMatrix(p.rho, p.theta * rad, p.phi * rad), 1e-12, 'camera');
      near(m.cameraPosition, cameraPosition(p.rho, p.theta * rad, p.phi * rad), 1e-12, 'camera position');
      if (p.near >= p.far) {
        expect(m.problem).toBe('near-far');
        expect([m.stages, m.byConvention, m.clip, m.pixelGap]).toEqual([null, null, null, null]);
        return;
      }
      expect(m.problem).toBeNull();
      const input = { point: p.P, object, camera: m.camera, d: p.d, frustum: { fovy: p.fovy * rad, aspect: p.W / p.H, near: p.near, far: p.far }, width: p.W, height: p.H };
      for (const c of CONVENTIONS) {
        const want = pipeline(input, c), got = m.byConvention![c];
        for (const k of ['Mobj', 'C', 'MP', 'viewport', 'P_ocs', 'P_wcs', 'P_ccs', 'P_clip'] as const) near(got[k], want[k], 1e-9, `${c} ${k}`);
        expect(got.clip, c).toBe(want.clip);
      }
      expect(m.stages).toBe(m.byConvention![p.conv]);
      expect(m.clip).toBe(m.stages!.clip);
      // the clip test does not depend on the convention (the same view volume)
      expect(new Set(CONVENTIONS.map((c) => m.byConvention![c].clip)).size).toBe(1);
    }), { numRuns: 300 });
  });

  it('the panels [W_d] and [V] multiply to the stage’s viewport: [V]·[W_d] for the course, [V] alone for opengl and webgpu', () => {
    fc.assert(fc.property(paramsArb.filter((p) => p.near < p.far), (p) => {
      const m = compute(p);
      const V = fromRows([[p.W / 2, 0, 0, p.W / 2], [0, -p.H / 2, 0, p.H / 2], [0, 0, 1, 0], [0, 0, 0, 1]]);
      near(m.V, V, 1e-12, 'V');
      if (p.conv === 'course') {
        const h = p.d * Math.tan((p.fovy * rad) / 2);
        near(m.Wd!, fromRows([[p.H / (p.W * h), 0, 0, 0], [0, 1 / h, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]), 1e-12, 'Wd');
        near(multiply(m.V, m.Wd!), m.stages!.viewport, 1e-9, 'V·Wd');
      } else {
        expect(m.Wd).toBeNull();
        near(m.V, m.stages!.viewport, 1e-12, 'V alone');
      }
    }));
  });

  it('the course’s stages are the chain by hand: C·M_obj·P, M_P(d), the division by w, the window, the viewport', () => {
    fc.assert(fc.property(paramsArb.filter((p) => p.near < p.far), (p) => {
      const s = compute(p).byConvention!.course;
      const hand = courseByHand(p);
      near(s.P_ccs, hand.Pccs, 1e-9, 'P_ccs');
      near(s.P_clip, hand.clip, 1e-9, 'P_clip');
      // away from the plane of the camera's centre, where the division blows up
      if (Math.abs(hand.Pccs[2]) < 1e-3) return;
      const scale = Math.max(1, 1 / Math.abs(hand.Pccs[2]));
      near(s.P_ndc, hand.Pd, 1e-9 * scale, 'P_d');
      near(s.P_px, hand.px, 1e-9 * scale, 'pixel');
    }), { numRuns: 300 });
  });

  it('opengl’s and webgpu’s NDC and every convention’s pixel are three.js’s Vector3.project through a PerspectiveCamera at the same pose', () => {
    fc.assert(fc.property(paramsArb.filter((p) => p.near < p.far), (p) => {
      const m = compute(p);
      const three = threeRoute(p);
      // in front of the camera, away from its centre's plane (three.js keeps the sign of w through the division too)
      if (!(three.depth > 1e-2)) return;
      const scale = Math.max(1, 1 / three.depth) * (1 + p.far / p.near);
      near(m.byConvention!.opengl.P_ndc, three.ndc, 1e-8 * scale, 'opengl NDC');
      near(m.byConvention!.webgpu.P_ndc, [three.ndc[0]!, three.ndc[1]!, (three.ndc[2]! + 1) / 2], 1e-8 * scale, 'webgpu NDC');
      for (const c of CONVENTIONS) near(m.byConvention![c].P_px, three.px, 1e-8 * scale, `${c} pixel`);
      expect(m.pixelGap).toBeLessThanOrEqual(1e-6 * (1 + Math.max(...three.px.map(Math.abs))));
      // inside the view volume exactly when three.js's NDC are in the cube (off its faces by rounding only)
      const inCube = three.ndc.every((x) => Math.abs(x) <= 1 - 1e-9);
      const outCube = three.ndc.some((x) => Math.abs(x) >= 1 + 1e-9);
      if (inCube) expect(m.byConvention!.opengl.clip).toBe('inside');
      if (outCube) expect(m.byConvention!.opengl.clip).not.toBe('inside');
    }), { numRuns: 300 });
  });

  it('the course’s P_d in the world lies on the ray from P to the camera’s centre, at distance d along N; none when P is not in front', () => {
    fc.assert(fc.property(paramsArb.filter((p) => p.near < p.far), (p) => {
      const m = compute(p);
      const zc = m.byConvention!.course.P_ccs[2];
      if (!(zc > 1e-3)) {
        if (!(zc > 0)) expect(m.onImagePlane).toBeNull();
        return;
      }
      const q = m.onImagePlane!;
      const e = m.cameraPosition, P = m.pointWorld;
      const N: Vec3 = [m.camera[2]!, m.camera[6]!, m.camera[10]!];
      const eq: Vec3 = [q[0] - e[0], q[1] - e[1], q[2] - e[2]], eP: Vec3 = [P[0] - e[0], P[1] - e[1], P[2] - e[2]];
      const along = eq[0] * N[0] + eq[1] * N[1] + eq[2] * N[2];
      expect(along).toBeCloseTo(p.d, 9);
      // q = e + (d / z_c)·(P − e): on the segment's line, on P's side
      const k = p.d / zc;
      near(q, [e[0] + k * eP[0], e[1] + k * eP[1], e[2] + k * eP[2]], 1e-9 * (1 + k), 'P_d in the world');
    }), { numRuns: 300 });
  });
});

describe('pipeline lesson: statuses', () => {
  // the camera on the x axis (θ = 0, φ = 90°) at ρ, looking at O along −x, f_y = 50° (pinned: the sides below are placed for it): z_c = ρ − x, the picture's right is +y, its top +z
  const side = (P: [number, number, number], over: Partial<PipelineParams> = {}) => at({ theta: 0, phi: 90, rho: 6, fovy: 50, chain: [], P, ...over });
  const cases = [
    ['behind', side([1.5, 0, 0], { rho: 3, chain: [{ op: 'T', args: [2, 0, 0] }] })],
    ['left', side([0, -2, 0], { chain: [{ op: 'T', args: [0, -3, 0] }] })],
    ['right', side([0, 2, 0], { chain: [{ op: 'T', args: [0, 3, 0] }] })],
    ['below', side([0, 0, -2], { chain: [{ op: 'T', args: [0, 0, -2] }] })],
    ['above', side([0, 0, 2], { chain: [{ op: 'T', args: [0, 0, 2] }] })],
    ['near', side([2, 0, 0], { near: 5 })],
    ['far', side([-2, 0, 0], { far: 7.5 })],
  ] as const;

  it('a state inside: no status; n ≥ f: the degenerate status, no stages', () => {
    const inside = side([0, 0.5, 0.5]);
    expect(inside.clip).toBe('inside');
    expect(lesson.status!(inside, { ...base } as never)).toBeNull();
    for (const [n, f] of [[5, 5], [8, 5]]) {
      const m = at({ near: n, far: f });
      expect(m.problem).toBe('near-far');
      expect(m.stages).toBeNull();
      expect(lesson.status!(m, { ...base } as never)).toEqual({ kind: 'degenerate', slot: 'near-far' });
    }
  });

  it('each side of the view volume is reached, the same under the three conventions, and named by a status slot written in both languages', () => {
    expect(cases.map(([s]) => s)).toEqual([...OUTSIDE]);
    for (const [name, m] of cases) {
      expect(m.clip, name).toBe(name);
      for (const c of CONVENTIONS) expect(m.byConvention![c].clip, `${name} ${c}`).toBe(name);
      const status = lesson.status!(m, { ...base } as never);
      expect(status, name).toEqual({ kind: 'info', slot: `outside-${name}` });
      expect(lesson.statusSlots).toContain(status!.slot);
      for (const lang of ['fr', 'en'] as const) expect(text(lang), `${lang}: slot outside-${name}`).toContain(`<!-- slot: outside-${name} -->`);
    }
    expect(text('fr')).toContain('<!-- slot: near-far -->');
    expect(text('en')).toContain('<!-- slot: near-far -->');
    // behind the camera: w < 0 under every convention, and no point on the course's image plane
    const behind = cases[0][1];
    for (const c of CONVENTIONS) expect(behind.byConvention![c].P_clip[3], c).toBeLessThan(0);
    expect(behind.onImagePlane).toBeNull();
    // off the left side: the pixel is off the picture to the left, under every convention
    for (const c of CONVENTIONS) expect(cases[1][1].byConvention![c].P_px![0], c).toBeLessThan(0);
  });
});

describe('pipeline lesson: exercises', () => {
  const spec = lesson;
  it('the state exercise is not answered at the defaults, and is by a state off the left side', () => {
    const leave = spec.exercises!.find((e) => e.id === 'leave-left')!;
    expect(leave.kind).toBe('state');
    const check = (leave as { check: (p: unknown, m: unknown) => boolean }).check;
    expect(compute(base).clip).toBe('inside');
    expect(check(base, compute(base))).toBe(false);
    const left = at({ theta: 0, phi: 90, rho: 6, fovy: 50, chain: [{ op: 'T', args: [0, -3, 0] }], P: [0, -2, 0] });
    expect(check(base, left)).toBe(true);
  });

  it('each choice has its right answer among its options, each option with its text in both languages', () => {
    const choices = spec.exercises!.filter((e) => e.kind === 'choice') as { id: string; options: readonly string[]; answer: string }[];
    expect(choices.map((c) => c.id).sort()).toEqual(['clip-where', 'which-factor']);
    expect(Object.fromEntries(choices.map((c) => [c.id, c.answer]))).toEqual({ 'clip-where': 'clip', 'which-factor': 'Mu' });
    for (const c of choices) {
      expect(c.options).toContain(c.answer);
      for (const lang of ['fr', 'en'] as const) {
        for (const o of c.options) expect(text(lang), `${lang} ${c.id}-${o}`).toContain(`<!-- slot: exercise-${c.id}-${o} -->`);
        expect(text(lang)).toContain(`<!-- slot: exercise-${c.id}-right -->`);
      }
    }
  });
});

describe('pipeline lesson: the view in words', () => {
  it('inside: where P is in the world and its pixel, numbers as each language writes them', () => {
    const m = at({ W: 800, H: 600, P: [0.25, 0.5, 0.75] });
    expect(m.clip).toBe('inside');
    const [x, y] = m.stages!.P_px!;
    const fr = describeView(m, 'fr'), en = describeView(m, 'en');
    expect(fr).toContain(`pixel (${formatNumber(x, 2, 'fr')} ; ${formatNumber(y, 2, 'fr')})`);
    expect(fr).toContain('800 × 600 pixels');
    expect(fr).toMatch(/\d,\d/);
    expect(fr).not.toMatch(/\d\.\d/);
    expect(en).toContain(`pixel (${formatNumber(x, 2, 'en')}, ${formatNumber(y, 2, 'en')})`);
    expect(en).not.toMatch(/\d,\d/);
    for (const t of [fr, en]) expect(t).not.toMatch(/NaN|undefined|Infinity|hors du volume|outside the view/);
  });

  it('outside: the side in words; behind: no pixel; n ≥ f: the world alone', () => {
    const left = at({ theta: 0, phi: 90, rho: 6, fovy: 50, chain: [{ op: 'T', args: [0, -3, 0] }], P: [0, -2, 0] });
    expect(describeView(left, 'en')).toMatch(/falls on pixel \(−\d.*outside the view volume, on the left/);
    expect(describeView(left, 'fr')).toMatch(/tombe sur le pixel .*hors du volume de vision, à gauche/);
    const behind = at({ theta: 0, phi: 90, rho: 3, chain: [{ op: 'T', args: [2, 0, 0] }], P: [1.5, 0, 0] });
    expect(behind.clip).toBe('behind');
    expect(describeView(behind, 'en')).toMatch(/behind the camera: it has no pixel\.$/);
    expect(describeView(behind, 'en')).not.toMatch(/falls on pixel/);
    expect(describeView(behind, 'fr')).toMatch(/derrière la caméra : il n’a pas de pixel\.$/);
    const degenerate = at({ near: 9, far: 3 });
    expect(describeView(degenerate, 'en')).toMatch(/^The house's point P is at .* looks at it through its viewing pyramid\.$/);
    expect(describeView(degenerate, 'fr')).not.toMatch(/pixel/);
  });
});
