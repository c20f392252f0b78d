// One point through the pipeline (src/math/pipeline.ts) under the three conventions, against
// independent references: gl-matrix's lookAt / perspective / perspectiveZO, three.js's
// PerspectiveCamera, Matrix4.makePerspective and Vector3.project, the annex's xyz_to_zxy, and
// the property the lesson teaches: the same point lands on the same pixel, and is inside or out
// of the view volume, whatever the convention.
import fc from 'fast-check';
import { mat4 as glMat4 } from 'gl-matrix';
import { Matrix4, PerspectiveCamera, Vector3, WebGPUCoordinateSystem } from 'three';
import { describe, expect, it } from 'vitest';
import { cameraMatrix, cameraPosition } from '../../../src/math/camera';
import { determinant, multiply, product, rotationZ, scaling, translation } from '../../../src/math/mat4';
import {
  CONVENTIONS, depthRemap, perspectiveGL, perspectiveZO, pipeline, projectionMatrix, viewMatrix, viewportMatrix, zUpToYUp,
  type Frustum, type PipelineInput,
} from '../../../src/math/pipeline';
import { xyzToZxy } from '../../../lessons/quaternion-rotation/model';
import type { Mat4, Vec3 } from '../../../src/math/types';

const PI = Math.PI;
const close = (a: ArrayLike<number>, b: ArrayLike<number>, tol: number) => {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i]! - b[i]!), `entry ${i}: ${a[i]} vs ${b[i]}`).toBeLessThanOrEqual(tol);
};
const Y = (p: Vec3): [number, number, number] => [p[1], p[2], p[0]];

const frustumArb = fc.record({
  fovy: fc.double({ min: 0.2, max: 2.6, noNaN: true }),
  aspect: fc.double({ min: 0.4, max: 3, noNaN: true }),
  near: fc.double({ min: 0.05, max: 2, noNaN: true }),
  farGap: fc.double({ min: 1, max: 200, noNaN: true }),
}).map(({ farGap, ...f }) => ({ ...f, far: f.near + farGap }) as Frustum);
const cameraArb = fc.record({
  rho: fc.double({ min: 1, max: 30, noNaN: true }),
  theta: fc.double({ min: -PI, max: PI, noNaN: true }),
  phi: fc.double({ min: 0.05, max: PI - 0.05, noNaN: true }),
});
const coord = fc.double({ min: -4, max: 4, noNaN: true });
const pointArb = fc.tuple(coord, coord, coord);
const objectArb = fc.record({ t: pointArb, a: fc.double({ min: -PI, max: PI, noNaN: true }), s: fc.double({ min: 0.5, max: 2, noNaN: true }) })
  .map(({ t, a, s }) => product(translation(...t), rotationZ(a), scaling(s, s, s)));

describe('the annex’s y-up world and the view matrices', () => {
  it('zUpToYUp is the annex’s xyz_to_zxy, a rotation taking k to OpenGL’s up', () => {
    fc.assert(fc.property(pointArb, (p) => {
      const m = zUpToYUp();
      close([m[0]! * p[0] + m[4]! * p[1] + m[8]! * p[2], m[1]! * p[0] + m[5]! * p[1] + m[9]! * p[2], m[2]! * p[0] + m[6]! * p[1] + m[10]! * p[2]], xyzToZxy(p), 0);
    }));
    expect(determinant(zUpToYUp())).toBe(1);
  });

  it('the opengl view is gl-matrix lookAt(Y·eye, Y·O, y-up) and three.js’s camera.matrixWorldInverse', () => {
    fc.assert(fc.property(cameraArb, ({ rho, theta, phi }) => {
      const eye = Y(cameraPosition(rho, theta, phi));
      const gl = glMat4.lookAt(new Float64Array(16), eye, [0, 0, 0], [0, 1, 0]);
      const view = viewMatrix(cameraMatrix(rho, theta, phi), 'opengl');
      close(view, gl, 1e-12 * rho);
      const cam = new PerspectiveCamera();
      cam.position.set(...eye);
      cam.lookAt(0, 0, 0);
      cam.updateMatrixWorld(true);
      close(view, cam.matrixWorldInverse.elements, 1e-9 * rho);
      // webgpu shares opengl's view; course keeps C
      close(viewMatrix(cameraMatrix(rho, theta, phi), 'webgpu'), view, 0);
      close(viewMatrix(cameraMatrix(rho, theta, phi), 'course'), cameraMatrix(rho, theta, phi), 0);
    }));
  });
});

describe('the projections', () => {
  it('perspectiveGL is gl-matrix perspective, three.js makePerspective and PerspectiveCamera’s', () => {
    fc.assert(fc.property(frustumArb, (f) => {
      const m = perspectiveGL(f);
      const scale = Math.max(1, f.far);
      close(m, glMat4.perspective(new Float64Array(16), f.fovy, f.aspect, f.near, f.far), 1e-12 * scale);
      const top = f.near * Math.tan(f.fovy / 2);
      const three = new Matrix4().makePerspective(-top * f.aspect, top * f.aspect, top, -top, f.near, f.far);
      close(m, three.elements, 1e-9 * scale);
      const cam = new PerspectiveCamera((f.fovy * 180) / PI, f.aspect, f.near, f.far);
      close(m, cam.projectionMatrix.elements, 1e-9 * scale);
    }));
  });

  it('perspectiveZO is gl-matrix perspectiveZO, three.js’s WebGPU perspective, and D·perspectiveGL', () => {
    fc.assert(fc.property(frustumArb, (f) => {
      const m = perspectiveZO(f);
      const scale = Math.max(1, f.far);
      close(m, glMat4.perspectiveZO(new Float64Array(16), f.fovy, f.aspect, f.near, f.far), 1e-12 * scale);
      const top = f.near * Math.tan(f.fovy / 2);
      close(m, new Matrix4().makePerspective(-top * f.aspect, top * f.aspect, top, -top, f.near, f.far, WebGPUCoordinateSystem).elements, 1e-9 * scale);
      close(m, multiply(depthRemap(), perspectiveGL(f)), 0);
    }));
  });

  it('the near and far planes go to NDC z = −1 and 1 (opengl), 0 and 1 (webgpu)', () => {
    const f: Frustum = { fovy: PI / 3, aspect: 1.5, near: 0.5, far: 40 };
    const ndcZ = (m: Mat4, dist: number) => (m[10]! * -dist + m[14]!) / (m[11]! * -dist + m[15]!);
    expect(ndcZ(perspectiveGL(f), 0.5)).toBeCloseTo(-1, 12);
    expect(ndcZ(perspectiveGL(f), 40)).toBeCloseTo(1, 12);
    expect(ndcZ(perspectiveZO(f), 0.5)).toBeCloseTo(0, 12);
    expect(ndcZ(perspectiveZO(f), 40)).toBeCloseTo(1, 12);
  });

  it('refuses what is no frustum, and a course d that is no distance', () => {
    const f: Frustum = { fovy: 1, aspect: 1, near: 1, far: 10 };
    for (const bad of [{ ...f, fovy: 0 }, { ...f, fovy: PI }, { ...f, aspect: 0 }, { ...f, near: 0 }, { ...f, far: 1 }, { ...f, far: Number.POSITIVE_INFINITY }, { ...f, fovy: Number.NaN }]) {
      expect(() => perspectiveGL(bad), JSON.stringify(bad)).toThrow(/frustum/);
    }
    expect(() => projectionMatrix('course', 0, f)).toThrow(/d/);
    expect(() => viewportMatrix(0, 10)).toThrow(/viewport/);
    expect(() => viewportMatrix(10, 10, 'course', 1)).toThrow(/frustum/);
  });
});

describe('one point through the pipeline', () => {
  const stateArb = fc.record({ cam: cameraArb, f: frustumArb, point: pointArb, object: objectArb, d: fc.double({ min: 0.1, max: 20, noNaN: true }) });
  type State = { cam: { rho: number; theta: number; phi: number }; f: Frustum; point: [number, number, number]; object: Mat4; d: number };
  const inputOf = ({ cam, f, point, object, d }: State): PipelineInput =>
    ({ point, object, camera: cameraMatrix(cam.rho, cam.theta, cam.phi), d, frustum: f, width: 800, height: 600 });

  it('opengl’s NDC is three.js’s Vector3.project of the same point in its y-up world', () => {
    fc.assert(fc.property(stateArb, (s) => {
      const input = inputOf(s);
      const st = pipeline(input, 'opengl');
      fc.pre(st.P_clip[3] > 1e-3);
      const cam = new PerspectiveCamera((s.f.fovy * 180) / PI, s.f.aspect, s.f.near, s.f.far);
      cam.position.set(...Y(cameraPosition(s.cam.rho, s.cam.theta, s.cam.phi)));
      cam.lookAt(0, 0, 0);
      cam.updateMatrixWorld(true);
      const w = st.P_wcs;
      const ndc = new Vector3(w[0], w[1], w[2]).project(cam);
      const size = Math.max(1, ...st.P_ndc!.map(Math.abs));
      close([ndc.x, ndc.y, ndc.z], st.P_ndc!, 1e-7 * size);
    }));
  });

  it('the same point lands on the same pixel, and on the same side of the view volume, under every convention', () => {
    fc.assert(fc.property(stateArb, (s) => {
      const input = inputOf(s);
      const [course, opengl, webgpu] = CONVENTIONS.map((c) => pipeline(input, c));
      fc.pre(opengl!.P_clip[3] > 1e-3);
      const size = Math.max(1, ...opengl!.P_px!.map(Math.abs));
      close(course!.P_px!, opengl!.P_px!, 1e-8 * size);
      close(webgpu!.P_px!, opengl!.P_px!, 1e-8 * size);
      // away from the volume's faces (where rounding may tip either way) the three agree
      const ndc = opengl!.P_ndc!;
      const margin = Math.min(...[ndc[0], ndc[1], ndc[2]].map((x) => Math.abs(Math.abs(x) - 1)));
      if (margin > 1e-6) {
        expect(course!.clip).toBe(opengl!.clip);
        expect(webgpu!.clip).toBe(opengl!.clip);
      }
    }));
  });

  it('a point on the viewing axis lands in the picture’s centre; one at the top edge on row 0 (y down)', () => {
    const C = cameraMatrix(10, 0, PI / 2); // on x, looking at O
    const f: Frustum = { fovy: PI / 2, aspect: 2, near: 1, far: 100 };
    const base = { object: translation(0, 0, 0), camera: C, d: 3, frustum: f, width: 800, height: 400 };
    for (const conv of CONVENTIONS) {
      const centre = pipeline({ ...base, point: [0, 0, 0] }, conv);
      close(centre.P_px!, [400, 200], 1e-9);
      expect(centre.clip).toBe('inside');
      // 10 in front, tan(45°) = 1: the top edge is 10 above the axis, z-up
      const top = pipeline({ ...base, point: [0, 0, 10] }, conv);
      close(top.P_px!, [400, 0], 1e-9);
    }
    // the course's P_d lies on z = d
    expect(pipeline({ ...base, point: [0, 0, 0] }, 'course').P_ndc![2]).toBeCloseTo(3, 12);
  });

  it('a point behind the camera is behind, with no division by w = 0 at the camera’s plane', () => {
    const C = cameraMatrix(10, 0, PI / 2);
    const f: Frustum = { fovy: 1, aspect: 1, near: 1, far: 100 };
    const base = { object: translation(0, 0, 0), camera: C, d: 2, frustum: f, width: 100, height: 100 };
    for (const conv of CONVENTIONS) {
      expect(pipeline({ ...base, point: [20, 0, 0] }, conv).clip, conv).toBe('behind');
      const inPlane = pipeline({ ...base, point: [10, 3, 0] }, conv); // z_c = 0: w = 0
      expect(inPlane.P_ndc, conv).toBeNull();
      expect(inPlane.P_px, conv).toBeNull();
      expect(inPlane.clip, conv).toBe('behind');
      expect(pipeline({ ...base, point: [9.5, 0, 0] }, conv).clip, conv).toBe('near');
      expect(pipeline({ ...base, point: [-95, 0, 0] }, conv).clip, conv).toBe('far');
      expect(pipeline({ ...base, point: [0, 30, 0] }, conv).clip, conv).toBe('right');
    }
    expect(() => pipeline({ ...base, point: [0, 0, 0], d: 0 }, 'opengl')).toThrow(/d must be/);
  });
});
