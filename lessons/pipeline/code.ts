/**
 * The whole chain as code (issue 22): one point from the object (OCS) to its pixel under the
 * chosen convention, as a learner of each library would write it, with the model's numbers at
 * full precision (shortest round-trip, src/kit/format.ts) and each matrix in its library's
 * storage order (src/kit/code-export.ts `matrixArguments`):
 * - gl-matrix: `mat4.fromValues` (COLUMN-major arguments), `mat4.lookAt` from the eye written
 *   y-up by the annex's swap where it gives the lesson's view, `mat4.perspective` (NDC z in
 *   [−1, 1]) or `mat4.perspectiveZO` ([0, 1]), `vec4.transformMat4` stage by stage;
 * - GLSL: a `#version 300 es` vertex shader, the three matrices as `mat4(…)` constants (COLUMN
 *   by column), `gl_Position = MP * C * Mobj * vec4(P, 1.0)`, and in a comment the division and
 *   the viewport the GPU does after it (gl_FragCoord counts y from the bottom);
 * - three.js: `Matrix4.set` (ROW-major arguments), a `PerspectiveCamera` (fov in degrees) placed
 *   and aimed with `lookAt` where that gives the lesson's view, `Vector4.applyMatrix4` stage by
 *   stage and `Vector3.project`;
 * - NumPy: `np.array` of the rows as written, `@`, the division and the viewport by hand.
 * The course's convention writes the slides' matrices (C, M_P for d) and its window on the plane
 * z = d: no library function builds those. The snippets end by printing P_px (x right, y down).
 * Pure: no DOM. Loaded by the page part (code-part.ts) when the learner first opens it.
 */
import { glslFloat, matrixArguments, type CodeTarget } from '../../src/kit/code-export';
import { shortest } from '../../src/kit/format';
import { lookAtMatrix } from '../../src/math/camera';
import type { Convention } from '../../src/math/pipeline';
import type { Mat4, Vec3 } from '../../src/math/types';
import type { PipelineModel } from './model';

export type { CodeTarget } from '../../src/kit/code-export';

/** What every snippet says about one state, read once from the model. */
interface Facts {
  readonly conv: Convention;
  readonly P: Vec3;
  readonly placement: Mat4;
  readonly Y: Mat4;
  readonly Mobj: Mat4;
  readonly C: Mat4;
  readonly MP: Mat4;
  /** The camera's position written in the y-up world, (x, y, z) → (y, z, x). */
  readonly eyeYUp: Vec3;
  /** lookAt from eyeYUp towards O with up = +y gives the lesson's view matrix (not when the camera looks along the up axis). */
  readonly lookAt: boolean;
  readonly fovy: number;
  /** fovy in degrees when it is exactly (deg / 180)·π for a short deg (as the lesson's parameters give it), else null. */
  readonly fovyDegrees: number | null;
  readonly near: number;
  readonly far: number;
  readonly d: number;
  readonly W: number;
  readonly H: number;
  readonly pixel: readonly [number, number] | null;
}

/**
 * The snippet of the whole chain for one library under the model's convention: P from OCS to its
 * pixel, printed at the end.
 * @param model the lesson's model (model.ts `compute`)
 * @param target the library
 * @returns the code, or null when the model has no chain (near not in front of far)
 */
export function pipelineCode(model: PipelineModel, target: CodeTarget): string | null {
  const facts = factsOf(model);
  if (!facts) return null;
  switch (target) {
    case 'gl-matrix':
      return glMatrixChain(facts);
    case 'glsl':
      return glslChain(facts);
    case 'three':
      return threeChain(facts);
    case 'numpy':
      return numpyChain(facts);
  }
}

function factsOf(model: PipelineModel): Facts | null {
  const s = model.stages;
  if (!s) return null;
  const [x, y, z] = model.cameraPosition;
  // gl-matrix's and three.js's lookAt give S·C·Y⁻¹ (pipeline.ts viewMatrix) wherever the slide's
  // look-at gives the course's C; not where the camera looks along the up axis (φ = 0 or 180°),
  // nor so near it that their cross product with up loses digits (N's horizontal part < 1e-4)
  const slideLookAt = lookAtMatrix(model.cameraPosition, [0, 0, 0]);
  const horizontal = Math.hypot(model.camera[2]!, model.camera[6]!); // N = C's third row
  const lookAt = horizontal > 1e-4 && slideLookAt !== null && slideLookAt.every((v, k) => Math.abs(v - model.camera[k]!) <= 1e-12 * (1 + Math.abs(v)));
  const fovy = model.frustum.fovy;
  const deg = Number(((fovy / Math.PI) * 180).toPrecision(12));
  return {
    conv: model.conv,
    P: [s.P_ocs[0], s.P_ocs[1], s.P_ocs[2]],
    placement: model.object,
    Y: model.Y,
    Mobj: s.Mobj,
    C: s.C,
    MP: s.MP,
    eyeYUp: [y, z, x],
    lookAt,
    fovy,
    fovyDegrees: (deg / 180) * Math.PI === fovy ? deg : null,
    near: model.frustum.near,
    far: model.frustum.far,
    d: model.d,
    W: model.width,
    H: model.height,
    pixel: s.P_px,
  };
}

const n = shortest;
const list = (xs: readonly number[]) => xs.map(n).join(', ');

// The first lines of every snippet: which convention, in the comment syntax of the target.
const HEADERS: Readonly<Record<Convention, readonly string[]>> = {
  course: [
    "One point from the object to its pixel, the course's convention (the slides): z-up world,",
    'C = Mu Ru Rz T looks along +z (a left-handed frame), M_P for d sends P to the plane z = d.',
  ],
  opengl: [
    'One point from the object to its pixel, the OpenGL / three.js convention: y-up world,',
    'the camera looks down -z, NDC z in [-1, 1].',
  ],
  webgpu: [
    'One point from the object to its pixel, the WebGPU convention (also Vulkan, Direct3D, Metal):',
    'y-up world, the camera looks down -z, NDC z in [0, 1].',
  ],
};

const comment = (prefix: string, lines: readonly string[]) => lines.map((l) => `${prefix} ${l}`);

/** The viewport's comment, the same for every library: the y flip is here, not in the projection. */
const VIEWPORT_NOTE = 'the viewport: x to the right, y DOWN as screens count (NDC y is up)';
const DIVIDE_NOTE = 'the division by w (w <= 0: behind the camera; a GPU clips before it divides)';
const COURSE_DIVIDE_NOTE = 'the division by w = z/d: P_d = (d x/z, d y/z, d), on the plane z = d';
const WINDOW_NOTE = 'the window on that plane: half-height h = d tan(fovy/2), half-width aspect h; to pixels, y DOWN';
const SWAP_NOTE = "then the annex's swap to OpenGL's y-up world, (x, y, z) -> (y, z, x)";

function projectionNote(f: Facts): string {
  return f.conv === 'webgpu'
    ? 'camera -> clip: fovy (radians), aspect, near, far; NDC z in [0, 1] (perspectiveZO)'
    : 'camera -> clip: fovy (radians), aspect, near, far; NDC z in [-1, 1] (perspectiveNO)';
}

// ---- gl-matrix ----

function glMatrixChain(f: Facts): string {
  const decl = (name: string, m: Mat4) => [`const ${name} = mat4.fromValues(`, matrixArguments(m, 'gl-matrix'), ');'];
  const fovy = f.fovyDegrees === null ? n(f.fovy) : `(${n(f.fovyDegrees)} / 180) * Math.PI`;
  const lines = [
    "import { mat4, vec3, vec4 } from 'gl-matrix';",
    '',
    ...comment('//', HEADERS[f.conv]),
    '// mat4.fromValues takes COLUMN-major arguments: each line below is one column (M11, M21, M31, M41',
    '// first). gl-matrix stores float32 by default (~7 digits): glMatrix.setMatrixArrayType(Array) keeps doubles.',
    '',
    '// the point as the object stores it (OCS), and the picture',
    `const P_ocs = vec4.fromValues(${list(f.P)}, 1);`,
    `const W = ${n(f.W)}, H = ${n(f.H)};`,
    'const aspect = W / H;',
    '',
  ];
  if (f.conv === 'course') {
    lines.push(
      '// OCS -> WCS: the object\'s placement (the chain\'s product)',
      ...decl('Mobj', f.Mobj),
      "// WCS -> CCS: the slide's camera matrix for rho, theta, phi (not mat4.lookAt, which is",
      '// right-handed and looks down -z)',
      ...decl('C', f.C),
      "// CCS -> the plane z = d: the slide's M_P, last row (0, 0, 1/d, 0)",
      `const d = ${n(f.d)};`,
      ...decl('MP', f.MP),
    );
  } else {
    lines.push(
      "// OCS -> world: the object's placement in the course's z-up world (the chain's product),",
      ...decl('placement', f.placement),
      `// ${SWAP_NOTE}`,
      ...decl('Y', f.Y),
      'const Mobj = mat4.multiply(mat4.create(), Y, placement);',
      ...(f.lookAt
        ? [
            '// world -> camera: lookAt from the eye (written y-up too) towards O, up = +y; it looks down -z',
            "// (the course's C looks along +z: this is S C Y^-1, S = diag(1, 1, -1, 1))",
            `const eye = vec3.fromValues(${list(f.eyeYUp)});`,
            'const C = mat4.lookAt(mat4.create(), eye, vec3.fromValues(0, 0, 0), vec3.fromValues(0, 1, 0));',
          ]
        : [
            '// world -> camera: the camera looks along the up axis here, where lookAt has no answer (its up',
            "// is parallel to the view): the view matrix S C Y^-1 itself (the course's C, y-up, looking down -z)",
            ...decl('C', f.C),
          ]),
      `// ${projectionNote(f)}`,
      `const fovy = ${fovy};`,
      `const MP = mat4.${f.conv === 'webgpu' ? 'perspectiveZO' : 'perspective'}(mat4.create(), fovy, aspect, ${n(f.near)}, ${n(f.far)});`,
    );
  }
  lines.push(
    '',
    "// stage by stage, column vectors: P' = M P",
    'const P_wcs = vec4.transformMat4(vec4.create(), P_ocs, Mobj);',
    'const P_ccs = vec4.transformMat4(vec4.create(), P_wcs, C);',
    'const P_clip = vec4.transformMat4(vec4.create(), P_ccs, MP);',
  );
  if (f.conv === 'course') {
    lines.push(
      `// ${COURSE_DIVIDE_NOTE}`,
      'const P_d = vec3.fromValues(P_clip[0] / P_clip[3], P_clip[1] / P_clip[3], P_clip[2] / P_clip[3]);',
      `// ${WINDOW_NOTE}`,
      `const fovy = ${fovy};`,
      'const h = d * Math.tan(fovy / 2);',
      'const P_px = [(P_d[0] / (aspect * h) + 1) / 2 * W, (1 - P_d[1] / h) / 2 * H];',
    );
  } else {
    lines.push(
      `// ${DIVIDE_NOTE}`,
      'const P_ndc = vec3.fromValues(P_clip[0] / P_clip[3], P_clip[1] / P_clip[3], P_clip[2] / P_clip[3]);',
      `// ${VIEWPORT_NOTE}`,
      'const P_px = [(P_ndc[0] + 1) / 2 * W, (1 - P_ndc[1]) / 2 * H];',
    );
  }
  lines.push('console.log(P_px);');
  return lines.join('\n');
}

// ---- three.js ----

function threeChain(f: Facts): string {
  const decl = (name: string, m: Mat4) => [`const ${name} = new THREE.Matrix4().set(`, matrixArguments(m, 'three'), ');'];
  const lines = [
    "import * as THREE from 'three';",
    '',
    ...comment('//', HEADERS[f.conv]),
    '// Matrix4.set() takes ROW-major arguments, rows as written on the slide (its .elements are',
    '// stored column-major all the same).',
    '',
    '// the point as the object stores it (OCS), and the picture',
    `const P_ocs = new THREE.Vector4(${list(f.P)}, 1);`,
    `const W = ${n(f.W)}, H = ${n(f.H)};`,
    'const aspect = W / H;',
    '',
  ];
  if (f.conv === 'course') {
    lines.push(
      "// OCS -> WCS: the object's placement (the chain's product)",
      ...decl('Mobj', f.Mobj),
      "// WCS -> CCS: the slide's camera matrix for rho, theta, phi (a three.js camera is right-handed",
      '// and looks down -z: not this one)',
      ...decl('C', f.C),
      "// CCS -> the plane z = d: the slide's M_P, last row (0, 0, 1/d, 0)",
      `const d = ${n(f.d)};`,
      ...decl('MP', f.MP),
    );
  } else {
    const fov = f.fovyDegrees ?? (f.fovy / Math.PI) * 180;
    lines.push(
      "// OCS -> world: the object's placement in the course's z-up world (the chain's product),",
      ...decl('placement', f.placement),
      `// ${SWAP_NOTE}`,
      ...decl('Y', f.Y),
      'const Mobj = new THREE.Matrix4().multiplyMatrices(Y, placement);',
      '',
      '// the camera: fov in DEGREES (three.js), aspect, near, far',
      `const camera = new THREE.PerspectiveCamera(${n(fov)}, aspect, ${n(f.near)}, ${n(f.far)});`,
      ...(f.conv === 'webgpu'
        ? ['// NDC z in [0, 1]: the WebGPU depth range (WebGL\'s, the default, is [-1, 1])', 'camera.coordinateSystem = THREE.WebGPUCoordinateSystem;', 'camera.updateProjectionMatrix();']
        : []),
      ...(f.lookAt
        ? [
            '// placed at the eye written y-up too, aimed at O with up = +y (the default): it looks down -z',
            `camera.position.set(${list(f.eyeYUp)});`,
            'camera.lookAt(0, 0, 0);',
            'camera.updateMatrixWorld();',
            "const C = camera.matrixWorldInverse; // world -> camera: S C Y^-1 of the course's C, S = diag(1, 1, -1, 1)",
          ]
        : [
            '// the camera looks along the up axis here, where lookAt has no answer (its up is parallel to the',
            "// view): the view matrix S C Y^-1 itself (the course's C, y-up, looking down -z), and its inverse",
            ...decl('C', f.C),
            'camera.matrixWorldInverse.copy(C);',
            'camera.matrixWorld.copy(C).invert();',
          ]),
      'const MP = camera.projectionMatrix; // camera -> clip',
    );
  }
  lines.push(
    '',
    "// stage by stage, column vectors: P' = M P",
    'const P_wcs = P_ocs.clone().applyMatrix4(Mobj);',
    'const P_ccs = P_wcs.clone().applyMatrix4(C);',
    'const P_clip = P_ccs.clone().applyMatrix4(MP);',
  );
  if (f.conv === 'course') {
    lines.push(
      `// ${COURSE_DIVIDE_NOTE}`,
      'const P_d = new THREE.Vector3(P_clip.x, P_clip.y, P_clip.z).divideScalar(P_clip.w);',
      `// ${WINDOW_NOTE}`,
      `const fovy = ${f.fovyDegrees === null ? n(f.fovy) : `(${n(f.fovyDegrees)} / 180) * Math.PI`};`,
      'const h = d * Math.tan(fovy / 2);',
      'const P_px = [(P_d.x / (aspect * h) + 1) / 2 * W, (1 - P_d.y / h) / 2 * H];',
    );
  } else {
    lines.push(
      `// ${DIVIDE_NOTE}:`,
      '// Vector3.project applies the view, the projection and the division at once',
      'const P_ndc = new THREE.Vector3(P_wcs.x, P_wcs.y, P_wcs.z).project(camera);',
      `// ${VIEWPORT_NOTE}`,
      'const P_px = [(P_ndc.x + 1) / 2 * W, (1 - P_ndc.y) / 2 * H];',
    );
  }
  lines.push('console.log(P_px);');
  return lines.join('\n');
}

// ---- GLSL ----

function glslChain(f: Facts): string {
  const decl = (name: string, m: Mat4) => [`const mat4 ${name} = mat4(`, matrixArguments(m, 'glsl'), ');'];
  const fovy = f.fovyDegrees === null ? `${n(f.fovy)} rad` : `${n(f.fovyDegrees)} deg`;
  // ASCII only, even in the comments: WebGL 1 refuses any other character in a shader's source
  const lines = [
    '#version 300 es',
    ...comment('//', HEADERS[f.conv]),
    '// mat4(...) is filled COLUMN by column: each line below is one column (M11, M21, M31, M41 first).',
    '',
  ];
  if (f.conv === 'course') {
    lines.push(
      "// OCS -> WCS: the object's placement (the chain's product)",
      ...decl('Mobj', f.Mobj),
      "// WCS -> CCS: the slide's camera matrix for rho, theta, phi",
      ...decl('C', f.C),
      `// CCS -> the plane z = d = ${n(f.d)}: the slide's M_P, last row (0, 0, 1/d, 0)`,
      ...decl('MP', f.MP),
    );
  } else {
    lines.push(
      "// OCS -> world: the object's placement (z-up), then the annex's swap to y-up, (x, y, z) -> (y, z, x)",
      ...decl('Mobj', f.Mobj),
      f.lookAt
        ? `// world -> camera: lookAt(eye = (${list(f.eyeYUp)}) written y-up, O, up = +y); it looks down -z`
        : "// world -> camera: S C Y^-1 of the course's C (y-up, looking down -z; here along the up axis)",
      ...decl('C', f.C),
      `// camera -> clip: perspective(fovy = ${fovy}, aspect = ${n(f.W)}/${n(f.H)}, near = ${n(f.near)}, far = ${n(f.far)}), NDC z in ${f.conv === 'webgpu' ? '[0, 1]' : '[-1, 1]'}`,
      ...decl('MP', f.MP),
    );
  }
  lines.push(
    '',
    `in vec3 P; // the vertex as the object stores it (OCS); the lesson's point: P = vec3(${f.P.map(glslFloat).join(', ')})`,
    '',
    'void main() {',
    '  gl_Position = MP * C * Mobj * vec4(P, 1.0);',
    '}',
    '',
  );
  const px = f.pixel ? `(${list(f.pixel)})` : '(none: w = 0)';
  if (f.conv === 'course') {
    lines.push(
      '// The GPU would then divide by w = z/d: P_d = (d x/z, d y/z, d). But the course\'s screen is a window',
      `// on the plane z = d, of half-height h = d tan(fovy/2) (fovy = ${fovy}) and half-width aspect h`,
      `// (aspect = ${n(f.W)}/${n(f.H)}), not the GPU's [-1, 1] square, and z/w = d for every point (no depth; all`,
      '// clipped when d > 1): on a GPU, scale x by 1/(aspect h) and y by 1/h and use a depth projection.',
      '// The pixel from the top-left corner, y down: ((x_d/(aspect h) + 1)/2 W, (1 - y_d/h)/2 H)',
      `// = ${px} for this point.`,
    );
  } else {
    lines.push(
      `// After the shader the GPU clips (-w <= x, y <= w, ${f.conv === 'webgpu' ? '0 <= z <= w' : '-w <= z <= w'}), divides by w (NDC) and maps NDC`,
      `// to the ${n(f.W)} x ${n(f.H)} viewport: gl_FragCoord = ((x + 1)/2 W, (y + 1)/2 H), y counted from the BOTTOM`,
      '// in WebGL (WebGPU counts from the top): the pixel from the top-left corner is',
      `// (gl_FragCoord.x, H - gl_FragCoord.y) = ${px} for this point.`,
    );
    if (f.conv === 'webgpu') {
      lines.push("// (WebGL 2 itself clips -w <= z <= w: with this MP it leaves the near half of its depth range unused.)");
    }
  }
  return lines.join('\n');
}

// ---- NumPy ----

function numpyChain(f: Facts): string {
  const decl = (name: string, m: Mat4) => [`${name} = np.array([`, matrixArguments(m, 'numpy'), '], dtype=float)'];
  const fovy = f.fovyDegrees === null ? n(f.fovy) : `${n(f.fovyDegrees)} / 180 * np.pi`;
  const fovyWords = f.fovyDegrees === null ? `${n(f.fovy)} rad` : `${n(f.fovyDegrees)} deg`;
  const lines = [
    'import numpy as np',
    '',
    ...comment('#', HEADERS[f.conv]),
    '# np.array takes the rows as written on the slide: M[i-1, j-1] = M_ij (NumPy is row-major).',
    '',
    '# the point as the object stores it (OCS), and the picture',
    `P_ocs = np.array([${list(f.P)}, 1], dtype=float)`,
    `W, H = ${n(f.W)}, ${n(f.H)}`,
    'aspect = W / H',
    '',
  ];
  if (f.conv === 'course') {
    lines.push(
      "# OCS -> WCS: the object's placement (the chain's product)",
      ...decl('Mobj', f.Mobj),
      "# WCS -> CCS: the slide's camera matrix for rho, theta, phi",
      ...decl('C', f.C),
      "# CCS -> the plane z = d: the slide's M_P, last row (0, 0, 1/d, 0)",
      `d = ${n(f.d)}`,
      ...decl('MP', f.MP),
    );
  } else {
    const f1 = f.conv === 'webgpu' ? '[0, 1]' : '[-1, 1]';
    lines.push(
      "# OCS -> world: the object's placement in the course's z-up world (the chain's product),",
      ...decl('placement', f.placement),
      `# ${SWAP_NOTE}`,
      ...decl('Y', f.Y),
      'Mobj = Y @ placement',
      "# world -> camera: S C Y^-1 of the course's C, S = diag(1, 1, -1, 1): the camera looks down -z",
      f.lookAt ? `# (what lookAt(eye = (${list(f.eyeYUp)}), O, up = +y) gives)` : '# (here it looks along the up axis, where lookAt has no answer)',
      ...decl('C', f.C),
      `# camera -> clip: perspective(fovy = ${fovyWords}, aspect, near = ${n(f.near)}, far = ${n(f.far)}), NDC z in ${f1}`,
      ...decl('MP', f.MP),
    );
  }
  lines.push(
    '',
    "# stage by stage, column vectors: P' = M P",
    'P_wcs = Mobj @ P_ocs',
    'P_ccs = C @ P_wcs',
    'P_clip = MP @ P_ccs',
  );
  if (f.conv === 'course') {
    lines.push(
      `# ${COURSE_DIVIDE_NOTE}`,
      'P_d = P_clip[:3] / P_clip[3]',
      `# ${WINDOW_NOTE}`,
      `fovy = ${fovy}`,
      'h = d * np.tan(fovy / 2)',
      'P_px = np.array([(P_d[0] / (aspect * h) + 1) / 2 * W, (1 - P_d[1] / h) / 2 * H])',
    );
  } else {
    lines.push(
      `# ${DIVIDE_NOTE}`,
      'P_ndc = P_clip[:3] / P_clip[3]',
      `# ${VIEWPORT_NOTE}`,
      'P_px = np.array([(P_ndc[0] + 1) / 2 * W, (1 - P_ndc[1]) / 2 * H])',
    );
  }
  lines.push('print(P_px)');
  return lines.join('\n');
}
