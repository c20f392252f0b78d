// The projection lesson's compute against src/math, for random parameters; its picture plane,
// vanishing points, degenerate cases, exercises and URL round trip.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute, DISTANCES, distanceValue, FAR, GRID, picturePlane, PLANE_HALF, type Distance } from '../../../lessons/projection/lesson';
import { mat4 as glMat4 } from 'gl-matrix';
import { Matrix4, Vector3, Vector4, WebGPUCoordinateSystem } from 'three';
import { parallel, perspective, perspective3, project, projectSteps } from '../../../src/math/projection';
import { fromRows, multiply, toRows } from '../../../src/math/mat4';
import { cross, dot, length } from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/types';
import { SPACE_SHARE, STACK_BELOW } from '../../../lessons/projection/layout';
import { defaults, parseParams, serializeParams, type ParamValues } from '../../../src/kit/params';
import { CONVENTIONS } from '../../../src/math/pipeline';

type Params = ParamValues<typeof lesson.params>;

const tenth = (min: number, max: number) => fc.integer({ min: min * 10, max: max * 10 }).map((x) => x / 10);
const distanceArb = fc.constantFrom(...DISTANCES);
const paramsArb: fc.Arbitrary<Params> = fc.record({
  mode: fc.constantFrom('perspective' as const, 'parallel' as const),
  d: tenth(0.5, 6),
  p: fc.tuple(tenth(-4, 4), tenth(-4, 4), tenth(-3, 8)) as unknown as fc.Arbitrary<Vec3>,
  dx: distanceArb,
  dy: distanceArb,
  dz: distanceArb,
  conv: fc.constantFrom(...CONVENTIONS),
});
const base: Params = { mode: 'perspective', d: 3, p: [2, 1.5, 5], dx: 'inf', dy: 'inf', dz: '2', conv: 'course' };
const at = (over: Partial<Params>) => {
  const p = { ...base, ...over };
  return [p, compute(p)] as const;
};

describe('projection lesson compute', () => {
  it('M_P, the homogeneous product and the divide are src/math’s; in perspective P_d = (d·x₀/z, d·y₀/z, d) (Thalès)', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        expect(m.MP).toBeCloseToArray(perspective(p.d)!, 0);
        expect(m.Mpar).toBeCloseToArray(parallel(), 0);
        const M = p.mode === 'perspective' ? perspective(p.d)! : parallel();
        const steps = projectSteps(M, p.p);
        expect(m.Po).toEqual([...p.p, 1]);
        expect(m.Ph).toBeCloseToArray(steps.homogeneous, 0);
        expect(m.w).toBe(steps.homogeneous[3]);
        if (p.mode === 'parallel') {
          expect(m.w).toBe(1);
          expect(m.Pd).toBeCloseToArray([p.p[0], p.p[1], 0], 0);
        } else if (p.p[2] === 0) {
          expect(m.Pd).toBeNull();
        } else {
          expect(m.w).toBeCloseTo(p.p[2] / p.d, 14);
          expect(m.Pd).toBeCloseToArray([(p.d * p.p[0]) / p.p[2], (p.d * p.p[1]) / p.p[2], p.d], 1e-12 * (1 + Math.abs(p.d / p.p[2]) * 4));
          expect(m.Pd).toBeCloseToArray(project(M, p.p)!, 0);
        }
      }),
    );
  });

  it('the three-axis matrix is perspective3 with ∞ for `inf`, and the vanishing points are (d_x,0,0), (0,d_y,0), (0,0,d_z)', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const ds = [p.dx, p.dy, p.dz].map(distanceValue) as [number, number, number];
        expect(m.MP3).toBeCloseToArray(perspective3(...ds)!, 0);
        expect(toRows(m.MP3)[3]).toEqual(ds.map((d) => (Number.isFinite(d) ? 1 / d : 0)).concat(0));
        m.F.forEach((f, k) => {
          if (p.mode === 'parallel' || !Number.isFinite(ds[k]!)) expect(f).toBeNull();
          else expect(f).toBeCloseToArray([0, 1, 2].map((j) => (j === k ? ds[k]! : 0)), 1e-15);
        });
      }),
    );
  });

  it('the projected grid lies on the picture plane and points of a line along a finite axis converge to its vanishing point', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        if (m.picture === null) {
          expect(p.mode === 'perspective' && [p.dx, p.dy, p.dz].every((d) => d === 'inf')).toBe(true);
          return;
        }
        const { plane, segments, vanishing } = m.picture;
        expect(segments).toHaveLength(GRID.length);
        // (e1, e2, n) orthonormal and direct
        expect([length(plane.e1), length(plane.e2), length(plane.normal)]).toBeCloseToArray([1, 1, 1], 1e-14);
        expect([dot(plane.e1, plane.e2), dot(plane.e1, plane.normal), dot(plane.e2, plane.normal)]).toBeCloseToArray([0, 0, 0], 1e-14);
        expect(dot(cross(plane.e1, plane.e2), plane.normal)).toBeCloseTo(1, 14);
        for (const s of segments) {
          for (const [X, uv] of [[s.from, s.uv.slice(0, 2)], [s.to, s.uv.slice(2)]] as const) {
            expect(dot(X, plane.normal)).toBeCloseTo(dot(plane.centre, plane.normal), 12);
            const r = [X[0] - plane.centre[0], X[1] - plane.centre[1], X[2] - plane.centre[2]] as const;
            expect([dot(r, plane.e1), dot(r, plane.e2)]).toBeCloseToArray(uv, 1e-12);
          }
          expect(s.from).toBeCloseToArray(project(m.pictureMatrix, GRID[segments.indexOf(s)]!.from)!, 0);
        }
        expect(vanishing.map((v) => v.axis)).toEqual(m.F.flatMap((f, k) => (f ? [k] : [])));
        for (const v of vanishing) {
          // far along the grid's first line of this axis, the image approaches the vanishing point
          const start = GRID.find((s) => s.axis === v.axis)!.from;
          const far = start.map((x, k) => (k === v.axis ? x + 1e7 : x)) as unknown as Vec3;
          expect(project(m.pictureMatrix, far)).toBeCloseToArray(v.point, 1e-5 * (1 + length(v.point)));
        }
      }),
    );
  });

  it('the plane z = d has the slide’s picture coordinates (x_d, y_d): e1 = i, e2 = j', () => {
    const plane = picturePlane(perspective(2.5)!, 'perspective')!;
    expect([plane.e1, plane.e2, plane.normal, plane.centre]).toBeCloseToArray([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 2.5]], 1e-15);
    // two-point perspective: the picture's up is k, so vertical edges stay vertical
    const two = picturePlane(perspective3(2, 4, Infinity)!, 'perspective')!;
    expect(two.e2).toBeCloseToArray([0, 0, 1], 1e-15);
    expect(picturePlane(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0]]), 'perspective')).toBeNull();
  });

  it('one, two and three vanishing points as the distances become finite', () => {
    const count = (over: Partial<Params>) => at(over)[1].F.filter((f) => f !== null).length;
    expect(count({ dx: 'inf', dy: 'inf', dz: '4' })).toBe(1);
    expect(count({ dx: '2', dy: '4', dz: 'inf' })).toBe(2);
    expect(count({ dx: '1', dy: '2', dz: '4' })).toBe(3);
    expect(count({ mode: 'parallel', dx: '1', dy: '2', dz: '4' })).toBe(0);
  });
});

describe('projection lesson: degenerate cases and status', () => {
  const status = (over: Partial<Params>) => {
    const [p, m] = at(over);
    return lesson.status!(m, p);
  };

  it('a probe at z = 0 (w = 0) is degenerate in perspective, with no image and no NaN anywhere', () => {
    const [, m] = at({ p: [1, 2, 0] });
    expect(m.w).toBe(0);
    expect(m.Pd).toBeNull();
    expect(m.degenerate).toBe('w-zero');
    expect(status({ p: [1, 2, 0] })).toEqual({ kind: 'degenerate', slot: 'w-zero' });
    for (const v of Object.values(m)) if (v instanceof Float64Array) for (const x of v) expect(Number.isFinite(x)).toBe(true);
    expect(m.Ph.every(Number.isFinite)).toBe(true);
    // in parallel the same point projects (w = 1)
    expect(status({ mode: 'parallel', p: [1, 2, 0] })).toBeNull();
    expect(at({ mode: 'parallel', p: [1, 2, 0] })[1].Pd).toEqual([1, 2, 0]);
  });

  it('d_x = d_y = d_z = ∞ in perspective leaves the grid without an image and says so; parallel does not', () => {
    const all = { dx: 'inf', dy: 'inf', dz: 'inf' } as const;
    const [, m] = at(all);
    expect(m.picture).toBeNull();
    expect(toRows(m.MP3)[3]).toEqual([0, 0, 0, 0]);
    expect(status(all)).toEqual({ kind: 'degenerate', slot: 'all-infinite' });
    expect(status({ ...all, mode: 'parallel' })).toBeNull();
    expect(at({ ...all, mode: 'parallel' })[1].picture).not.toBeNull();
  });

  it('a probe behind the centre is announced as information; its image is turned over through O', () => {
    expect(status({ p: [1, 1, -2] })).toEqual({ kind: 'info', slot: 'behind' });
    const [, m] = at({ p: [1, 1, -2] });
    expect(m.w).toBeLessThan(0);
    expect(m.Pd).toBeCloseToArray([-1.5, -1.5, 3], 1e-15);
    expect(status({})).toBeNull();
  });

  it('every slot the status may name exists in both languages', async () => {
    const [fr, en] = [(await lesson.text.fr()).default, (await lesson.text.en()).default];
    for (const slot of lesson.statusSlots!) {
      expect(fr.slots[slot], slot).toBeTruthy();
      expect(en.slots[slot], slot).toBeTruthy();
    }
  });
});

describe('projection lesson: exercises and URL', () => {
  const state = (id: string) => {
    const e = lesson.exercises.find((x) => x.id === id)!;
    if (e.kind !== 'state') throw new Error(`${id}: a state exercise expected`);
    return (over: Partial<Params>) => e.check(...at(over));
  };

  it('exercise "image": x₀ = 2, y₀ = −1 at z = 4 with d = 2, and nothing else', () => {
    const check = state('image');
    expect(check({ d: 2, p: [2, -1, 4] })).toBe(true);
    expect(check({ d: 2, p: [-1, 2, 4] })).toBe(false);
    expect(check({ d: 3, p: [2, -1, 4] })).toBe(false);
    expect(check({ d: 1, p: [4, -2, 4] })).toBe(false); // image (1, −0.5) but on z = 1, not with d = 2
    expect(check({ d: 2, p: [1, -0.5, 2] })).toBe(false); // same image, other depth
    expect(check({ d: 2, p: [2, -1, 4], mode: 'parallel' })).toBe(false);
  });

  it('exercise "w": the answer is z/d', () => {
    const e = lesson.exercises.find((x) => x.id === 'w')!;
    if (e.kind !== 'choice') throw new Error('choice expected');
    expect(e.answer).toBe('z-over-d');
    expect(e.options).toContain('d-over-z');
    // and it is what the model computes
    expect(at({ d: 2.5, p: [1, 1, 5] })[1].w).toBeCloseTo(5 / 2.5, 15);
  });

  it('exercise "two-points": d_x, d_y finite and d_z = ∞ in perspective only', () => {
    const check = state('two-points');
    expect(check({ dx: '2', dy: '4', dz: 'inf' })).toBe(true);
    expect(check({ dx: '1', dy: '1', dz: 'inf' })).toBe(true);
    expect(check({ dx: '2', dy: '4', dz: '4' })).toBe(false);
    expect(check({ dx: '2', dy: 'inf', dz: '4' })).toBe(false);
    expect(check({ dx: '2', dy: '4', dz: 'inf', mode: 'parallel' })).toBe(false);
    expect(check({})).toBe(false); // not met by the defaults
  });

  it('exercise "same-matrix": d_x = d_y = ∞ and d_z = d', () => {
    const check = state('same-matrix');
    expect(check({ d: 4, dx: 'inf', dy: 'inf', dz: '4' })).toBe(true);
    expect(check({ d: 2, dx: 'inf', dy: 'inf', dz: '2' })).toBe(true);
    expect(check({})).toBe(false); // d = 3, d_z = 2
    expect(check({ d: 4, dx: '4', dy: 'inf', dz: '4' })).toBe(false);
    expect(check({ d: 4, dx: 'inf', dy: 'inf', dz: '2' })).toBe(false);
  });

  it('its parameters round-trip through the URL, ∞ written `inf`; the defaults are the page’s first state', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const query = serializeParams(lesson.params, p);
        const back = parseParams(lesson.params, query);
        expect(back.values).toEqual(p);
        expect(back.notices).toEqual([]);
      }),
    );
    const q = serializeParams(lesson.params, { ...base, dx: 'inf' as Distance });
    expect(q).toBe('mode=perspective&d=3&p=2,1.5,5&dx=inf&dy=inf&dz=2&conv=course');
    expect(defaults(lesson.params)).toEqual(base);
    // a value that is not offered gets the default and a notice
    const bad = parseParams(lesson.params, 'dx=Infinity&dz=0');
    expect(bad.values).toMatchObject({ dx: 'inf', dz: '2' });
    expect(bad.notices.map((n) => n.param)).toEqual(['dx', 'dz']);
  });
});

describe('projection lesson: its CSS follows the view’s layout', () => {
  it('projection.css stacks the caption at the numbers of layout.ts (STACK_BELOW, SPACE_SHARE)', () => {
    const css = readFileSync(resolve(import.meta.dirname, '../../../lessons/projection/projection.css'), 'utf8');
    expect(css).toContain(`@container (max-width: ${STACK_BELOW - 1}px)`);
    expect(css).toContain(`top: calc(${Math.round(SPACE_SHARE * 100)}% + 8px)`);
    expect(Math.round(SPACE_SHARE * 100)).toBeCloseTo(SPACE_SHARE * 100, 9);
  });
});

describe('projection lesson: the conventions (conv)', () => {
  // the half-side of the square drawn on z = d, where the near plane is: three.js's top = near·tan(fovy/2)
  const t = 3;

  it('MPgl and MPzo are gl-matrix’s perspective and perspectiveZO and three.js’s makePerspective (WebGL, WebGPU) for the frustum through the square on z = d', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const { fovy, aspect, near, far } = m.frustum;
        expect([aspect, near, far]).toEqual([1, p.d, FAR]);
        expect(near * Math.tan(fovy / 2)).toBeCloseTo(PLANE_HALF, 12);
        expect(m.MPgl).toBeCloseToArray(glMat4.perspective(new Float64Array(16), fovy, 1, p.d, FAR), 1e-12 * FAR);
        expect(m.MPzo).toBeCloseToArray(glMat4.perspectiveZO(new Float64Array(16), fovy, 1, p.d, FAR), 1e-12 * FAR);
        expect(m.MPgl).toBeCloseToArray(Array.from(new Matrix4().makePerspective(-t, t, t, -t, p.d, FAR).elements), 1e-9 * FAR);
        expect(m.MPzo).toBeCloseToArray(Array.from(new Matrix4().makePerspective(-t, t, t, -t, p.d, FAR, WebGPUCoordinateSystem).elements), 1e-9 * FAR);
        expect(multiply(m.D, m.MPgl)).toBeCloseToArray(m.MPzo, 1e-15 * FAR);
      }),
    );
  });

  it('the probe’s NDC is where three.js’s projection puts S·Pₒ; its x, y are P_d’s over the half-side 3 (in both types of projection, against M_P)', () => {
    fc.assert(
      fc.property(paramsArb.filter((p) => p.p[2] !== 0), (p) => {
        const m = compute(p);
        const system = p.conv === 'webgpu' ? WebGPUCoordinateSystem : undefined;
        const projection = new Matrix4().makePerspective(-t, t, t, -t, p.d, FAR, system);
        const eye = new Vector3(p.p[0], p.p[1], -p.p[2]);
        expect(m.Pclip).toBeCloseToArray(Array.from(new Vector4(eye.x, eye.y, eye.z, 1).applyMatrix4(projection).toArray()), 1e-9 * 10);
        const ndc = eye.clone().applyMatrix4(projection);
        const scale = 1 + Math.abs(p.d / p.p[2]) * 10;
        expect(m.Pndc).toBeCloseToArray([ndc.x, ndc.y, ndc.z], 1e-9 * scale);
        const Pd = project(perspective(p.d)!, p.p)!;
        expect([m.Pndc![0], m.Pndc![1]]).toBeCloseToArray([Pd[0] / 3, Pd[1] / 3], 1e-12 * scale);
      }),
    );
  });

  it('the depth range: the plane z = d goes to NDC z = −1 (opengl) or 0 (webgpu), z = far to 1; no NDC when z = 0', () => {
    for (const d of [0.5, 3, 6]) {
      const z = (conv: 'opengl' | 'webgpu', depth: number) => compute({ ...base, d, p: [1, -1, depth], conv }).Pndc![2];
      expect(z('opengl', d)).toBeCloseTo(-1, 12);
      expect(z('opengl', FAR)).toBeCloseTo(1, 12);
      expect(z('webgpu', d)).toBeCloseTo(0, 12);
      expect(z('webgpu', FAR)).toBeCloseTo(1, 12);
    }
    expect(compute({ ...base, p: [1, 1, 0], conv: 'opengl' }).Pndc).toBeNull();
  });

  it('conv changes no panel of the slides, and the course’s page opens as before', () => {
    expect(defaults(lesson.params).conv).toBe('course');
    fc.assert(
      fc.property(paramsArb, (p) => {
        const course = compute({ ...p, conv: 'course' });
        const other = compute(p);
        for (const panel of lesson.panels.filter((x) => !['Pclip', 'Pndc'].includes(x.name))) expect(panel.value(other), panel.name).toEqual(panel.value(course));
      }),
    );
  });
});
