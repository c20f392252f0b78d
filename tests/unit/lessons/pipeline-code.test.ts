// The pipeline lesson's whole chain as code (lessons/pipeline/code.ts), checked by what each
// snippet DOES on random states of the lesson (fast-check over its parameters, through its
// compute): the gl-matrix and three.js snippets are run against the real libraries, the GLSL and
// NumPy ones are parsed back and evaluated, and the NumPy one is also run by python3 with NumPy
// where the machine has them (one batch for many states). Each must give the model's matrices,
// stages and pixel, under each of the three conventions. One exact text per target shows what a
// learner copies.
import { spawnSync } from 'node:child_process';
import fc from 'fast-check';
import { glMatrix, mat4, vec3, vec4 } from 'gl-matrix';
import * as THREE from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { multiply, transformHomogeneous } from '../../../src/math/mat4';
import { CODE_TARGETS } from '../../../src/kit/code-targets';
import type { Vec4 } from '../../../src/math/types';
import { pipelineCode } from '../../../lessons/pipeline/code';
import { WORDS } from '../../../lessons/pipeline/code-words';
import { frenchTypographyFaults } from '../../../src/kit/typography';
import { compute, CONVENTIONS, type Convention, type PipelineModel, type PipelineParams } from '../../../lessons/pipeline/model';

// ---- states ----

const coord = fc.double({ min: -5, max: 5, noNaN: true });
const degrees = fc.oneof(fc.integer({ min: -180, max: 180 }), fc.double({ min: -180, max: 180, noNaN: true }));
const stepArb = fc.oneof(
  fc.record({ op: fc.constant('T'), args: fc.tuple(coord, coord, coord) }),
  fc.record({ op: fc.constantFrom('Rx', 'Ry', 'Rz'), args: fc.tuple(degrees) }),
  fc.record({ op: fc.constant('S'), args: fc.tuple(...[0, 1, 2].map(() => fc.oneof(fc.double({ min: 0.2, max: 3, noNaN: true }), fc.double({ min: -3, max: -0.2, noNaN: true })))) }),
);
const paramsArb = (conv: fc.Arbitrary<Convention>) => fc.record({
  P: fc.tuple(coord, coord, coord),
  chain: fc.array(stepArb, { maxLength: 3 }),
  rho: fc.double({ min: 1, max: 20, noNaN: true }),
  theta: degrees,
  // the poles too: there lookAt has no answer and the snippets write the view matrix itself
  phi: fc.oneof(fc.constantFrom(0, 180), fc.integer({ min: 0, max: 180 }), fc.double({ min: 0, max: 180, noNaN: true })),
  d: fc.double({ min: 0.1, max: 5, noNaN: true }),
  // whole degrees (written (deg / 180)·π) and any double (written in radians)
  fovy: fc.oneof(fc.integer({ min: 10, max: 150 }), fc.double({ min: 10, max: 150, noNaN: true })),
  near: fc.double({ min: 0.05, max: 5, noNaN: true }),
  farGap: fc.double({ min: 0.5, max: 200, noNaN: true }),
  W: fc.integer({ min: 1, max: 3840 }),
  H: fc.integer({ min: 1, max: 2160 }),
  conv,
}).map(({ farGap, ...p }): PipelineParams => ({ ...p, far: p.near + farGap }));

/** A state's model, with its stages, and w away from 0 (the division by a tiny w makes any rounding huge). */
const modelArb = (conv: fc.Arbitrary<Convention> = fc.constantFrom(...CONVENTIONS)) =>
  paramsArb(conv).map(compute).filter((m) => m.stages !== null && Math.abs(m.stages.P_clip[3]) > 0.05);

/** The lesson's opening state as far as the code is concerned (the default of the lesson's parameters). */
const DEFAULT: PipelineParams = {
  P: [1, -0.5, 0.5], chain: [{ op: 'Rz', args: [30] }, { op: 'T', args: [1, 0, 0] }],
  rho: 6, theta: 30, phi: 60, d: 1, fovy: 60, near: 0.5, far: 50, W: 640, H: 480, conv: 'course',
};

// ---- comparing ----

const TOL = 1e-9;
/** a and b entry by entry, within TOL relative to the size of b's entry (plus TOL absolute). */
function near(a: ArrayLike<number>, b: ArrayLike<number>, what: string) {
  expect(a.length, what).toBe(b.length);
  for (let k = 0; k < b.length; k++) {
    expect(Math.abs(a[k]! - b[k]!), `${what}[${k}]: ${a[k]} vs ${b[k]}`).toBeLessThanOrEqual(TOL * (1 + Math.abs(b[k]!)));
  }
}
/** The same numbers, −0 and 0 counted equal (the snippets write −0 as 0). */
const plain = (xs: ArrayLike<number>) => Array.from(xs, (x) => (x === 0 ? 0 : x));

const code = (m: PipelineModel, target: (typeof CODE_TARGETS)[number]['id']) => {
  const c = pipelineCode(m, target);
  if (c === null) throw new Error('no code for a model with stages');
  return c;
};

/** The camera's viewing direction N (C's third row) is at least 0.01 away from the up axis k. */
const awayFromPoles = (m: PipelineModel) => Math.hypot(m.camera[2]!, m.camera[6]!) > 0.01;

/** The division's stage as the snippet names it: P_d for the course (the plane z = d), else P_ndc. */
const ndcName = (conv: Convention) => (conv === 'course' ? 'P_d' : 'P_ndc');

/** What a run of a JavaScript snippet leaves: its stages and what it printed. */
interface Run {
  readonly values: Record<string, unknown>;
  readonly printed: unknown[];
}

/** A JavaScript snippet without its import line, run as a function of the libraries it imports. */
function runJs(text: string, conv: Convention, libraries: Record<string, unknown>): Run {
  const body = text.replace(/^import .*$/m, '');
  const printed: unknown[] = [];
  const names = ['Mobj', 'C', 'MP', 'P_wcs', 'P_ccs', 'P_clip', ndcName(conv), 'P_px'];
  const run = new Function(...Object.keys(libraries), 'console', `${body}\nreturn { ${names.join(', ')} };`) as (...args: unknown[]) => Record<string, unknown>;
  const values = run(...Object.values(libraries), { log: (x: unknown) => printed.push(x) });
  return { values, printed };
}

/** The model's stages, as the snippets name them. */
function expected(m: PipelineModel) {
  const s = m.stages!;
  return { Mobj: s.Mobj, C: s.C, MP: s.MP, P_wcs: s.P_wcs, P_ccs: s.P_ccs, P_clip: s.P_clip, ndc: s.P_ndc!, P_px: s.P_px! };
}

/** Every stage a snippet computed against the model's (matrices as their column-major arrays, vectors as lists). */
function checkStages(m: PipelineModel, got: (name: string) => ArrayLike<number>) {
  const e = expected(m);
  for (const name of ['Mobj', 'C', 'MP'] as const) near(got(name), e[name], name);
  for (const name of ['P_wcs', 'P_ccs', 'P_clip'] as const) near(got(name), e[name], name);
  near(got(ndcName(m.conv)), e.ndc, ndcName(m.conv));
  near(got('P_px'), e.P_px, 'P_px');
}

// ---- gl-matrix ----

describe('gl-matrix', () => {
  beforeAll(() => glMatrix.setMatrixArrayType(Array)); // doubles, as the snippet's comment says
  afterAll(() => glMatrix.setMatrixArrayType(Float32Array));

  it('runs in gl-matrix and gives the model’s matrices, stages and pixel, under each convention', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const { values, printed } = runJs(code(m, 'gl-matrix'), m.conv, { mat4, vec3, vec4 });
      checkStages(m, (name) => values[name] as number[]);
      expect(printed).toEqual([values.P_px]);
    }), { numRuns: 150 });
  });

  it('uses mat4.lookAt and mat4.perspective / perspectiveZO where they give the lesson’s matrices, fromValues elsewhere', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const text = code(m, 'gl-matrix');
      if (m.conv === 'course') {
        expect(text).not.toMatch(/lookAt\(|perspective/);
        expect(text).toContain('const C = mat4.fromValues(');
      } else {
        // lookAt wherever the camera is well off the up axis (and, either way, the run above holds)
        const lookAt = text.includes('mat4.lookAt(');
        if (awayFromPoles(m)) expect(lookAt).toBe(true);
        expect(text.includes('const C = mat4.fromValues(')).toBe(!lookAt);
        expect(text).toContain(m.conv === 'webgpu' ? 'mat4.perspectiveZO(' : 'mat4.perspective(');
      }
    }));
    // the poles: the camera looks along k, lookAt has no answer
    for (const phi of [0, 180]) {
      const text = code(compute({ ...DEFAULT, phi, conv: 'opengl' }), 'gl-matrix');
      expect(text).not.toContain('lookAt(mat4');
      expect(text).toContain('where lookAt has no answer');
    }
  });

  it('writes the default state so (the course’s convention)', () => {
    expect(code(compute(DEFAULT), 'gl-matrix')).toBe(String.raw`import { mat4, vec3, vec4 } from 'gl-matrix';

// One point from the object to its pixel, the course's convention (the slides): z-up world,
// C = Mu Ru Rz T looks along +z (a left-handed frame), M_P for d sends P to the plane z = d.
// mat4.fromValues takes COLUMN-major arguments: each line below is one column (M11, M21, M31, M41
// first). gl-matrix stores float32 by default (~7 digits): glMatrix.setMatrixArrayType(Array) keeps doubles.

// the point as the object stores it (OCS), and the picture
const P_ocs = vec4.fromValues(1, -0.5, 0.5, 1);
const W = 640, H = 480;
const aspect = W / H;

// OCS -> WCS: the object's placement (the chain's product)
const Mobj = mat4.fromValues(
  0.8660254037844387, 0.49999999999999994, 0, 0,
  -0.49999999999999994, 0.8660254037844387, 0, 0,
  0, 0, 1, 0,
  1, 0, 0, 1
);
// WCS -> CCS: the slide's camera matrix for rho, theta, phi (not mat4.lookAt, which is
// right-handed and looks down -z)
const C = mat4.fromValues(
  -0.49999999999999994, -0.43301270189221946, -0.75, 0,
  0.8660254037844387, -0.25, -0.43301270189221924, 0,
  0, 0.8660254037844386, -0.5000000000000001, 0,
  0, 0, 6, 1
);
// CCS -> the plane z = d: the slide's M_P, last row (0, 0, 1/d, 0)
const d = 1;
const MP = mat4.fromValues(
  1, 0, 0, 0,
  0, 1, 0, 0,
  0, 0, 1, 1,
  0, 0, 0, 0
);

// stage by stage, column vectors: P' = M P
const P_wcs = vec4.transformMat4(vec4.create(), P_ocs, Mobj);
const P_ccs = vec4.transformMat4(vec4.create(), P_wcs, C);
const P_clip = vec4.transformMat4(vec4.create(), P_ccs, MP);
// the division by w = z/d: P_d = (d x/z, d y/z, d), on the plane z = d
const P_d = vec3.fromValues(P_clip[0] / P_clip[3], P_clip[1] / P_clip[3], P_clip[2] / P_clip[3]);
// the window on that plane: half-height h = d tan(fovy/2), half-width aspect h; to pixels, y DOWN
const fovy = (60 / 180) * Math.PI;
const h = d * Math.tan(fovy / 2);
const P_px = [(P_d[0] / (aspect * h) + 1) / 2 * W, (1 - P_d[1] / h) / 2 * H];
console.log(P_px);`);
  });

  it('writes the default state so under WebGPU’s convention (lookAt, perspectiveZO)', () => {
    expect(code(compute({ ...DEFAULT, conv: 'webgpu' }), 'gl-matrix')).toBe(String.raw`import { mat4, vec3, vec4 } from 'gl-matrix';

// One point from the object to its pixel, the WebGPU convention (also Vulkan, Direct3D, Metal):
// y-up world, the camera looks down -z, NDC z in [0, 1].
// mat4.fromValues takes COLUMN-major arguments: each line below is one column (M11, M21, M31, M41
// first). gl-matrix stores float32 by default (~7 digits): glMatrix.setMatrixArrayType(Array) keeps doubles.

// the point as the object stores it (OCS), and the picture
const P_ocs = vec4.fromValues(1, -0.5, 0.5, 1);
const W = 640, H = 480;
const aspect = W / H;

// OCS -> world: the object's placement in the course's z-up world (the chain's product),
const placement = mat4.fromValues(
  0.8660254037844387, 0.49999999999999994, 0, 0,
  -0.49999999999999994, 0.8660254037844387, 0, 0,
  0, 0, 1, 0,
  1, 0, 0, 1
);
// then the annex's swap to OpenGL's y-up world, (x, y, z) -> (y, z, x)
const Y = mat4.fromValues(
  0, 0, 1, 0,
  1, 0, 0, 0,
  0, 1, 0, 0,
  0, 0, 0, 1
);
const Mobj = mat4.multiply(mat4.create(), Y, placement);
// world -> camera: lookAt from the eye (written y-up too) towards O, up = +y; it looks down -z
// (the course's C looks along +z: this is S C Y^-1, S = diag(1, 1, -1, 1))
const eye = vec3.fromValues(2.5980762113533156, 3.000000000000001, 4.5);
const C = mat4.lookAt(mat4.create(), eye, vec3.fromValues(0, 0, 0), vec3.fromValues(0, 1, 0));
// camera -> clip: fovy (radians), aspect, near, far; NDC z in [0, 1] (perspectiveZO)
const fovy = (60 / 180) * Math.PI;
const MP = mat4.perspectiveZO(mat4.create(), fovy, aspect, 0.5, 50);

// stage by stage, column vectors: P' = M P
const P_wcs = vec4.transformMat4(vec4.create(), P_ocs, Mobj);
const P_ccs = vec4.transformMat4(vec4.create(), P_wcs, C);
const P_clip = vec4.transformMat4(vec4.create(), P_ccs, MP);
// the division by w (w <= 0: behind the camera; a GPU clips before it divides)
const P_ndc = vec3.fromValues(P_clip[0] / P_clip[3], P_clip[1] / P_clip[3], P_clip[2] / P_clip[3]);
// the viewport: x to the right, y DOWN as screens count (NDC y is up)
const P_px = [(P_ndc[0] + 1) / 2 * W, (1 - P_ndc[1]) / 2 * H];
console.log(P_px);`);
  });
});

// ---- three.js ----

const v4 = (v: THREE.Vector4) => [v.x, v.y, v.z, v.w];
const v3 = (v: THREE.Vector3) => [v.x, v.y, v.z];

describe('three.js', () => {
  it('runs in three.js and gives the model’s matrices, stages and pixel, under each convention', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const { values, printed } = runJs(code(m, 'three'), m.conv, { THREE });
      checkStages(m, (name) => {
        const v = values[name];
        if (v instanceof THREE.Matrix4) return v.elements;
        if (v instanceof THREE.Vector4) return v4(v);
        if (v instanceof THREE.Vector3) return v3(v);
        return v as number[];
      });
      expect(printed).toEqual([values.P_px]);
    }), { numRuns: 150 });
  });

  it('uses a PerspectiveCamera (WebGPU’s coordinate system for webgpu), aimed by lookAt off the poles, and Vector3.project', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const text = code(m, 'three');
      if (m.conv === 'course') {
        expect(text).not.toMatch(/PerspectiveCamera|lookAt\(|project\(/);
        return;
      }
      expect(text).toContain('new THREE.PerspectiveCamera(');
      const lookAt = text.includes('camera.lookAt(0, 0, 0);');
      if (awayFromPoles(m)) expect(lookAt).toBe(true);
      expect(text.includes('camera.matrixWorldInverse.copy(C);')).toBe(!lookAt);
      expect(text.includes('camera.coordinateSystem = THREE.WebGPUCoordinateSystem;')).toBe(m.conv === 'webgpu');
      expect(text).toContain('.project(camera)');
    }));
  });

  it('writes the default state so (the course’s convention)', () => {
    expect(code(compute(DEFAULT), 'three')).toBe(String.raw`import * as THREE from 'three';

// One point from the object to its pixel, the course's convention (the slides): z-up world,
// C = Mu Ru Rz T looks along +z (a left-handed frame), M_P for d sends P to the plane z = d.
// Matrix4.set() takes ROW-major arguments, rows as written on the slide (its .elements are
// stored column-major all the same).

// the point as the object stores it (OCS), and the picture
const P_ocs = new THREE.Vector4(1, -0.5, 0.5, 1);
const W = 640, H = 480;
const aspect = W / H;

// OCS -> WCS: the object's placement (the chain's product)
const Mobj = new THREE.Matrix4().set(
  0.8660254037844387, -0.49999999999999994, 0, 1,
  0.49999999999999994, 0.8660254037844387, 0, 0,
  0, 0, 1, 0,
  0, 0, 0, 1
);
// WCS -> CCS: the slide's camera matrix for rho, theta, phi (a three.js camera is right-handed
// and looks down -z: not this one)
const C = new THREE.Matrix4().set(
  -0.49999999999999994, 0.8660254037844387, 0, 0,
  -0.43301270189221946, -0.25, 0.8660254037844386, 0,
  -0.75, -0.43301270189221924, -0.5000000000000001, 6,
  0, 0, 0, 1
);
// CCS -> the plane z = d: the slide's M_P, last row (0, 0, 1/d, 0)
const d = 1;
const MP = new THREE.Matrix4().set(
  1, 0, 0, 0,
  0, 1, 0, 0,
  0, 0, 1, 0,
  0, 0, 1, 0
);

// stage by stage, column vectors: P' = M P
const P_wcs = P_ocs.clone().applyMatrix4(Mobj);
const P_ccs = P_wcs.clone().applyMatrix4(C);
const P_clip = P_ccs.clone().applyMatrix4(MP);
// the division by w = z/d: P_d = (d x/z, d y/z, d), on the plane z = d
const P_d = new THREE.Vector3(P_clip.x, P_clip.y, P_clip.z).divideScalar(P_clip.w);
// the window on that plane: half-height h = d tan(fovy/2), half-width aspect h; to pixels, y DOWN
const fovy = (60 / 180) * Math.PI;
const h = d * Math.tan(fovy / 2);
const P_px = [(P_d.x / (aspect * h) + 1) / 2 * W, (1 - P_d.y / h) / 2 * H];
console.log(P_px);`);
  });

  it('writes the default state so under OpenGL’s convention (PerspectiveCamera, lookAt, project)', () => {
    expect(code(compute({ ...DEFAULT, conv: 'opengl' }), 'three')).toBe(String.raw`import * as THREE from 'three';

// One point from the object to its pixel, the OpenGL / three.js convention: y-up world,
// the camera looks down -z, NDC z in [-1, 1].
// Matrix4.set() takes ROW-major arguments, rows as written on the slide (its .elements are
// stored column-major all the same).

// the point as the object stores it (OCS), and the picture
const P_ocs = new THREE.Vector4(1, -0.5, 0.5, 1);
const W = 640, H = 480;
const aspect = W / H;

// OCS -> world: the object's placement in the course's z-up world (the chain's product),
const placement = new THREE.Matrix4().set(
  0.8660254037844387, -0.49999999999999994, 0, 1,
  0.49999999999999994, 0.8660254037844387, 0, 0,
  0, 0, 1, 0,
  0, 0, 0, 1
);
// then the annex's swap to OpenGL's y-up world, (x, y, z) -> (y, z, x)
const Y = new THREE.Matrix4().set(
  0, 1, 0, 0,
  0, 0, 1, 0,
  1, 0, 0, 0,
  0, 0, 0, 1
);
const Mobj = new THREE.Matrix4().multiplyMatrices(Y, placement);

// the camera: fov in DEGREES (three.js), aspect, near, far
const camera = new THREE.PerspectiveCamera(60, aspect, 0.5, 50);
// placed at the eye written y-up too, aimed at O with up = +y (the default): it looks down -z
camera.position.set(2.5980762113533156, 3.000000000000001, 4.5);
camera.lookAt(0, 0, 0);
camera.updateMatrixWorld();
const C = camera.matrixWorldInverse; // world -> camera: S C Y^-1 of the course's C, S = diag(1, 1, -1, 1)
const MP = camera.projectionMatrix; // camera -> clip

// stage by stage, column vectors: P' = M P
const P_wcs = P_ocs.clone().applyMatrix4(Mobj);
const P_ccs = P_wcs.clone().applyMatrix4(C);
const P_clip = P_ccs.clone().applyMatrix4(MP);
// the division by w (w <= 0: behind the camera; a GPU clips before it divides):
// Vector3.project applies the view, the projection and the division at once
const P_ndc = new THREE.Vector3(P_wcs.x, P_wcs.y, P_wcs.z).project(camera);
// the viewport: x to the right, y DOWN as screens count (NDC y is up)
const P_px = [(P_ndc.x + 1) / 2 * W, (1 - P_ndc.y) / 2 * H];
console.log(P_px);`);
  });
});

// ---- GLSL, parsed back ----

/** The numbers of `mat4 NAME = mat4(…);` (column-major, as GLSL fills it) for every matrix the text declares. */
function glslMatrices(text: string): Record<string, number[]> {
  const out: Record<string, number[]> = {};
  for (const [, name, args] of text.matchAll(/^const mat4 (\w+) = mat4\(([^)]*)\);/gm)) {
    const xs = args!.split(',').map((s) => s.trim());
    for (const x of xs) expect(x).toMatch(/^-?(\d+\.\d*|\d+(\.\d*)?e[+-]?\d+)$/); // float literals
    out[name!] = xs.map(Number);
  }
  return out;
}

const numberIn = (text: string, pattern: RegExp): number => {
  const m = pattern.exec(text);
  if (!m) throw new Error(`${pattern} not in the snippet`);
  return Number(m[1]);
};

/** The snippet's angle as it writes it: `60 deg` or `1.0471975511965976 rad`. */
const fovyIn = (text: string): number => {
  const m = /fovy = (\S+) (deg|rad)/.exec(text);
  if (!m) throw new Error('no fovy in the snippet');
  return m[2] === 'deg' ? (Number(m[1]) / 180) * Math.PI : Number(m[1]);
};

describe('GLSL', () => {
  it('is a #version 300 es vertex shader in ASCII: the three matrices, P, gl_Position = MP * C * Mobj * vec4(P, 1.0)', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const text = code(m, 'glsl');
      expect(text.split('\n')[0]).toBe('#version 300 es');
      // WebGL 1 refuses any other character, even in a comment
      expect([...text].filter((c) => c !== '\n' && (c < ' ' || c > '~'))).toEqual([]);
      expect(text).toContain('in vec3 P;');
      expect(text).toContain('void main() {\n  gl_Position = MP * C * Mobj * vec4(P, 1.0);\n}');
      expect(Object.keys(glslMatrices(text))).toEqual(['Mobj', 'C', 'MP']);
    }));
  });

  it('parsed back and evaluated as the GPU does after it, gives the model’s matrices, clip point and pixel', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const text = code(m, 'glsl');
      const s = m.stages!;
      const ms = glslMatrices(text);
      expect(plain(ms.Mobj!)).toEqual(plain(s.Mobj));
      expect(plain(ms.C!)).toEqual(plain(s.C));
      expect(plain(ms.MP!)).toEqual(plain(s.MP));
      const P = /P = vec3\(([^)]*)\)/.exec(text)![1]!.split(',').map(Number);
      expect(plain(P)).toEqual(plain(s.P_ocs.slice(0, 3)));
      // gl_Position = MP * C * Mobj * vec4(P, 1.0): GLSL multiplies left to right
      const clip = transformHomogeneous(multiply(multiply(Float64Array.from(ms.MP!), Float64Array.from(ms.C!)), Float64Array.from(ms.Mobj!)), [P[0]!, P[1]!, P[2]!, 1]);
      near(clip, s.P_clip, 'gl_Position');
      const [x, y, , w] = clip;
      let px: [number, number];
      if (m.conv === 'course') {
        // the window on z = d as the comment gives it
        const [W, H] = /aspect = (\d+)\/(\d+)/.exec(text)!.slice(1).map(Number) as [number, number];
        const d = numberIn(text, /z = d = (\S+):/);
        const h = d * Math.tan(fovyIn(text) / 2);
        px = [((x / w / ((W / H) * h)) + 1) / 2 * W, (1 - y / w / h) / 2 * H];
      } else {
        // gl_FragCoord, y from the bottom; the pixel from the top-left corner is (x, H − y)
        const [W, H] = /the (\d+) x (\d+) viewport/.exec(text)!.slice(1).map(Number) as [number, number];
        const frag = [((x / w) + 1) / 2 * W, ((y / w) + 1) / 2 * H];
        px = [frag[0]!, H - frag[1]!];
      }
      near(px, s.P_px!, 'pixel');
      // and the pixel the comment states is that one
      const stated = /= \(([^)]*)\) for this point/.exec(text)![1]!.split(',').map(Number);
      near(stated, px, 'stated pixel');
    }), { numRuns: 150 });
  });

  it('writes the default state so (the course’s convention)', () => {
    expect(code(compute(DEFAULT), 'glsl')).toBe(String.raw`#version 300 es
// One point from the object to its pixel, the course's convention (the slides): z-up world,
// C = Mu Ru Rz T looks along +z (a left-handed frame), M_P for d sends P to the plane z = d.
// mat4(...) is filled COLUMN by column: each line below is one column (M11, M21, M31, M41 first).

// OCS -> WCS: the object's placement (the chain's product)
const mat4 Mobj = mat4(
  0.8660254037844387, 0.49999999999999994, 0.0, 0.0,
  -0.49999999999999994, 0.8660254037844387, 0.0, 0.0,
  0.0, 0.0, 1.0, 0.0,
  1.0, 0.0, 0.0, 1.0
);
// WCS -> CCS: the slide's camera matrix for rho, theta, phi
const mat4 C = mat4(
  -0.49999999999999994, -0.43301270189221946, -0.75, 0.0,
  0.8660254037844387, -0.25, -0.43301270189221924, 0.0,
  0.0, 0.8660254037844386, -0.5000000000000001, 0.0,
  0.0, 0.0, 6.0, 1.0
);
// CCS -> the plane z = d = 1: the slide's M_P, last row (0, 0, 1/d, 0)
const mat4 MP = mat4(
  1.0, 0.0, 0.0, 0.0,
  0.0, 1.0, 0.0, 0.0,
  0.0, 0.0, 1.0, 1.0,
  0.0, 0.0, 0.0, 0.0
);

in vec3 P; // the vertex as the object stores it (OCS); the lesson's point: P = vec3(1.0, -0.5, 0.5)

void main() {
  gl_Position = MP * C * Mobj * vec4(P, 1.0);
}

// The GPU would then divide by w = z/d: P_d = (d x/z, d y/z, d). But the course's screen is a window
// on the plane z = d, of half-height h = d tan(fovy/2) (fovy = 60 deg) and half-width aspect h
// (aspect = 640/480), not the GPU's [-1, 1] square, and z/w = d for every point (no depth; all
// clipped when d > 1): on a GPU, scale x by 1/(aspect h) and y by 1/h and use a depth projection.
// The pixel from the top-left corner, y down: ((x_d/(aspect h) + 1)/2 W, (1 - y_d/h)/2 H)
// = (219.44490849143705, 290.2775457542815) for this point.`);
  });
});

// ---- NumPy, parsed back and run ----

type Value = number | number[] | number[][];

/**
 * The snippet read as the little Python it is: `X = np.array([...], dtype=float)` (rows, or a
 * vector), `X = A @ B`, `W, H = a, b`, `d = x`; the division and the viewport are its last lines,
 * checked as text and evaluated here.
 */
function readNumpy(text: string): Record<string, Value> {
  const env: Record<string, Value> = {};
  for (const [, name, list] of text.matchAll(/^(\w+) = np\.array\((\[[-\d.e+,\s[\]]*\])(?:, dtype=float)?\)$/gm)) {
    env[name!] = JSON.parse(list!.replace(/,\s*\]/g, ']')) as number[] | number[][]; // Python's trailing commas
  }
  const matmul = (a: Value, b: Value): Value => {
    const A = a as number[][];
    if (typeof (b as number[])[0] === 'number') return A.map((row) => row.reduce((sum, x, k) => sum + x * (b as number[])[k]!, 0));
    const B = b as number[][];
    return A.map((row) => B[0]!.map((_, j) => row.reduce((sum, x, k) => sum + x * B[k]![j]!, 0)));
  };
  for (const [, name, a, b] of text.matchAll(/^(\w+) = (\w+) @ (\w+)$/gm)) env[name!] = matmul(env[a!]!, env[b!]!);
  const wh = /^W, H = (\S+), (\S+)$/m.exec(text)!;
  env.W = Number(wh[1]);
  env.H = Number(wh[2]);
  const d = /^d = (\S+)$/m.exec(text);
  if (d) env.d = Number(d[1]);
  return env;
}

const rowsToColumnMajor = (rows: number[][]) => Array.from({ length: 16 }, (_, k) => rows[k % 4]![Math.floor(k / 4)]!);

const numpyAvailable = spawnSync('python3', ['-c', 'import numpy'], { stdio: 'ignore' }).status === 0;

/** Runs many NumPy snippets in one python3, each in its own namespace; returns its stages and what it printed. */
function runPython(snippets: readonly string[]): { values: Record<string, Value>; printed: string }[] {
  const program = [
    'import contextlib, io, json, sys',
    'import numpy as np',
    "names = ['Mobj', 'C', 'MP', 'P_wcs', 'P_ccs', 'P_clip', 'P_ndc', 'P_d', 'P_px']",
    'out = []',
    'for src in json.load(sys.stdin):',
    '    ns = {}',
    '    buf = io.StringIO()',
    '    with contextlib.redirect_stdout(buf):',
    '        exec(src, ns)',
    "    out.append({'values': {k: np.asarray(ns[k]).tolist() for k in names if k in ns}, 'printed': buf.getvalue()})",
    'print(json.dumps(out))',
  ].join('\n');
  const r = spawnSync('python3', ['-c', program], { input: JSON.stringify(snippets), encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });
  if (r.status !== 0) throw new Error(`python3 failed: ${r.stderr}`);
  return JSON.parse(r.stdout) as { values: Record<string, Value>; printed: string }[];
}

describe('NumPy', () => {
  it('parsed back (np.array rows, @) and evaluated, gives the model’s matrices, stages and pixel', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const text = code(m, 'numpy');
      const s = m.stages!;
      const env = readNumpy(text);
      for (const name of ['Mobj', 'C', 'MP'] as const) expect(plain(rowsToColumnMajor(env[name] as number[][])), name).toEqual(plain(s[name]));
      expect(plain(env.P_ocs as number[])).toEqual(plain(s.P_ocs));
      for (const name of ['P_wcs', 'P_ccs', 'P_clip'] as const) near(env[name] as number[], s[name], name);
      const ndc = ndcName(m.conv);
      expect(text).toContain(`\n${ndc} = P_clip[:3] / P_clip[3]\n`);
      const [x, y, , w] = env.P_clip as number[] as unknown as Vec4;
      const W = env.W as number, H = env.H as number;
      let px: number[];
      if (m.conv === 'course') {
        expect(text).toContain('\nh = d * np.tan(fovy / 2)\nP_px = np.array([(P_d[0] / (aspect * h) + 1) / 2 * W, (1 - P_d[1] / h) / 2 * H])\n');
        const fovyText = /^fovy = (.+)$/m.exec(text)![1]!;
        const fovy = / \/ 180 \* np\.pi$/.test(fovyText) ? (Number(fovyText.split(' ')[0]) / 180) * Math.PI : Number(fovyText);
        const h = (env.d as number) * Math.tan(fovy / 2);
        px = [(x / w / ((W / H) * h) + 1) / 2 * W, (1 - y / w / h) / 2 * H];
      } else {
        expect(text).toContain('\nP_px = np.array([(P_ndc[0] + 1) / 2 * W, (1 - P_ndc[1]) / 2 * H])\nprint(P_px)');
        px = [(x / w + 1) / 2 * W, (1 - y / w) / 2 * H];
      }
      near(px, s.P_px!, 'P_px');
    }), { numRuns: 150 });
  });

  it.skipIf(!numpyAvailable)('run by python3 with NumPy, gives the model’s matrices, stages and pixel (one batch of states)', () => {
    const models = fc.sample(modelArb(), { numRuns: 90, seed: 22 });
    // every convention is in the batch
    expect(new Set(models.map((m) => m.conv)).size).toBe(3);
    const runs = runPython(models.map((m) => code(m, 'numpy')));
    expect(runs).toHaveLength(models.length);
    runs.forEach(({ values, printed }, k) => {
      const m = models[k]!;
      checkStages(m, (name) => {
        const v = values[name] as number[] | number[][];
        return Array.isArray(v[0]) ? rowsToColumnMajor(v as number[][]) : (v as number[]);
      });
      // print(P_px) shows NumPy's rounded form of the same two numbers
      const shown = printed.replace(/[[\]]/g, ' ').trim().split(/\s+/).map(Number);
      expect(shown.every((x, i) => Math.abs(x - (values.P_px as number[])[i]!) <= 1e-6 * (1 + Math.abs(x)))).toBe(true);
    });
  });

  it('writes the default state so (the course’s convention)', () => {
    expect(code(compute(DEFAULT), 'numpy')).toBe(String.raw`import numpy as np

# One point from the object to its pixel, the course's convention (the slides): z-up world,
# C = Mu Ru Rz T looks along +z (a left-handed frame), M_P for d sends P to the plane z = d.
# np.array takes the rows as written on the slide: M[i-1, j-1] = M_ij (NumPy is row-major).

# the point as the object stores it (OCS), and the picture
P_ocs = np.array([1, -0.5, 0.5, 1], dtype=float)
W, H = 640, 480
aspect = W / H

# OCS -> WCS: the object's placement (the chain's product)
Mobj = np.array([
    [0.8660254037844387, -0.49999999999999994, 0, 1],
    [0.49999999999999994, 0.8660254037844387, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
], dtype=float)
# WCS -> CCS: the slide's camera matrix for rho, theta, phi
C = np.array([
    [-0.49999999999999994, 0.8660254037844387, 0, 0],
    [-0.43301270189221946, -0.25, 0.8660254037844386, 0],
    [-0.75, -0.43301270189221924, -0.5000000000000001, 6],
    [0, 0, 0, 1],
], dtype=float)
# CCS -> the plane z = d: the slide's M_P, last row (0, 0, 1/d, 0)
d = 1
MP = np.array([
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 1, 0],
], dtype=float)

# stage by stage, column vectors: P' = M P
P_wcs = Mobj @ P_ocs
P_ccs = C @ P_wcs
P_clip = MP @ P_ccs
# the division by w = z/d: P_d = (d x/z, d y/z, d), on the plane z = d
P_d = P_clip[:3] / P_clip[3]
# the window on that plane: half-height h = d tan(fovy/2), half-width aspect h; to pixels, y DOWN
fovy = 60 / 180 * np.pi
h = d * np.tan(fovy / 2)
P_px = np.array([(P_d[0] / (aspect * h) + 1) / 2 * W, (1 - P_d[1] / h) / 2 * H])
print(P_px)`);
  });
});

// ---- every target ----

describe('every target', () => {
  it('gives no code when the model has no chain (near not in front of far)', () => {
    const m = compute({ ...DEFAULT, near: 5, far: 5 });
    expect(m.stages).toBeNull();
    for (const { id } of CODE_TARGETS) expect(pipelineCode(m, id)).toBeNull();
  });

  it('says the convention at the top, and never writes NaN or Infinity', () => {
    fc.assert(fc.property(modelArb(), (m) => {
      const first = { course: "the course's convention", opengl: 'the OpenGL / three.js convention', webgpu: 'the WebGPU convention' }[m.conv];
      for (const { id } of CODE_TARGETS) {
        const text = code(m, id);
        expect(text.split('\n').slice(0, 4).join('\n')).toContain(first);
        expect(text).not.toMatch(/NaN|Infinity/);
      }
    }));
  });

  it('gives the same pixel under the three conventions (the lesson’s point), whatever the library', () => {
    const pixel = (conv: Convention) => {
      glMatrix.setMatrixArrayType(Array);
      try {
        return runJs(code(compute({ ...DEFAULT, conv }), 'gl-matrix'), conv, { mat4, vec3, vec4 }).values.P_px as number[];
      } finally {
        glMatrix.setMatrixArrayType(Float32Array);
      }
    };
    const course = pixel('course');
    near(pixel('opengl'), course, 'opengl vs course');
    near(pixel('webgpu'), course, 'webgpu vs course');
    near(runJs(code(compute({ ...DEFAULT, conv: 'opengl' }), 'three'), 'opengl', { THREE }).values.P_px as number[], course, 'three.js vs course');
  });
});

// ---- the part's words ----

describe('the part’s words (code-words.ts)', () => {
  const strings = (w: object): string[] => Object.values(w).flatMap((v) => (typeof v === 'string' ? [v] : strings(v as object)));
  const keys = (w: object, at = ''): string[] => Object.entries(w).flatMap(([k, v]) => (typeof v === 'string' ? [at + k] : keys(v as object, `${at}${k}.`)));

  it('both languages have the same words, French as printed, and the intro names the convention', () => {
    expect(keys(WORDS.fr)).toEqual(keys(WORDS.en));
    for (const text of strings(WORDS.fr)) expect(frenchTypographyFaults(text), text).toEqual([]);
    for (const w of [WORDS.fr, WORDS.en]) {
      expect(w.intro).toContain('{conv}');
      expect(Object.keys(w.conventions).sort()).toEqual([...CONVENTIONS].sort());
    }
    // what goes beyond the slides says so
    expect(WORDS.fr.intro).toMatch(/Au-delà du cours/);
    expect(WORDS.en.intro).toMatch(/Beyond the slides/);
  });
});
