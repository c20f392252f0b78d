/**
 * Quaternion hot paths against gl-matrix 3.4.4 and three.js 0.187 (budget: within 1.25× of
 * gl-matrix's time, DESIGN.md "Budgets"). Run alone with
 *   npx vitest bench --run --project unit bench/quaternion.bench.ts
 *
 * Each task runs the operation over the same N fixed pseudo-random inputs (made once, outside
 * the measured loop, from a seeded generator) and adds EVERY component of every result into a
 * sink, so no part of the work can be optimised away (the 2026-12-13 run read one component only,
 * which let V8 drop the rest of a `mul` whose result never escaped). Every library gets its own
 * idiom: ours returns new tuples (`mul`, `rotatePointUnit`) or writes into a caller-given array
 * (`mulInto`, `rotatePointUnitInto`, the fair match of three.js and gl-matrix, which write into
 * an existing Quaternion / Vector3 / Float64Array; three.js's Vector3 is copied from the input first).
 *
 * Our functions are called through module-level constants (`const mulFn = mul`). Under Vitest,
 * src/ is loaded by its module runner, which compiles `mul(p, q)` to a property read on an import
 * namespace object (a getter) per call, while three.js and gl-matrix, in node_modules, are plain
 * Node modules called directly. That getter alone made our functions look 2× slower than
 * three.js in the 2026-12-13 run; a bundle (what the site ships) calls them directly, as the
 * constants do. The 'through the import' tasks keep the old measurement for comparison.
 *
 * gl-matrix is measured twice: `import 'gl-matrix'` resolves in Node to its CommonJS build
 * (package "main"), which runs about 2× slower here than its ES-module build (package "module",
 * what Vite bundles for the browser). The budget is checked against the FASTER, ESM build.
 */
import { quat as glQuatCjs, vec3 as glVec3Cjs } from 'gl-matrix';
// @ts-expect-error the ESM build ships no .d.ts of its own; it has exactly the API of 'gl-matrix'
import * as glMatrixEsmUntyped from 'gl-matrix/esm/index.js';
import { Quaternion, Vector3 } from 'three';
import { afterAll, bench, describe } from 'vitest';
import { mul, mulInto, normalize, rotatePoint, rotatePointUnit, rotatePointUnitInto, toXYZW } from '../src/math/quaternion';
import type { Quat, Vec3 } from '../src/math/types';
import { prng } from './prng';

const glMatrixEsm = glMatrixEsmUntyped as typeof import('gl-matrix');
const glQuat = glMatrixEsm.quat;
const glVec3 = glMatrixEsm.vec3;

const N = 1024;

// Direct references, as a bundle has them (see the header).
const mulFn = mul, mulIntoFn = mulInto, rotatePointFn = rotatePoint, rotatePointUnitFn = rotatePointUnit;
const rotatePointUnitIntoFn = rotatePointUnitInto;

const rand = prng(20261213);
const signed = () => 2 * rand() - 1;

const ours: Quat[] = [];
const oursB: Quat[] = [];
const points: Vec3[] = [];
while (ours.length < N) {
  const a = normalize([signed(), signed(), signed(), signed()]);
  const b = normalize([signed(), signed(), signed(), signed()]);
  if (a === null || b === null) continue;
  ours.push(a);
  oursB.push(b);
  points.push([10 * signed(), 10 * signed(), 10 * signed()]);
}
const gl = ours.map((q) => Float64Array.from(toXYZW(q)));
const glB = oursB.map((q) => Float64Array.from(toXYZW(q)));
const glPoints = points.map((p) => Float64Array.from(p));
const three = ours.map((q) => new Quaternion(...toXYZW(q)));
const threeB = oursB.map((q) => new Quaternion(...toXYZW(q)));
const threePoints = points.map((p) => new Vector3(...p));

let sink = 0;
afterAll(() => {
  // Consume the sink so no engine can prove the loops dead.
  if (!Number.isFinite(sink)) console.log('sink', sink);
});

describe(`quaternion product, ${N} per iteration`, () => {
  bench('ours mul (new tuple)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = mulFn(ours[n]!, oursB[n]!);
      s += r[0] + r[1] + r[2] + r[3];
    }
    sink += s;
  });
  const out = new Float64Array(4);
  bench('ours mulInto (Float64Array out)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = mulIntoFn(out, ours[n]!, oursB[n]!);
      s += r[0]! + r[1]! + r[2]! + r[3]!;
    }
    sink += s;
  });
  bench('ours mul, called through the import (the 2026-12-13 measurement)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = mul(ours[n]!, oursB[n]!);
      s += r[0] + r[1] + r[2] + r[3];
    }
    sink += s;
  });
  const glOut = new Float64Array(4);
  bench('gl-matrix quat.multiply (ESM build)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = glQuat.multiply(glOut, gl[n]!, glB[n]!);
      s += r[0]! + r[1]! + r[2]! + r[3]!;
    }
    sink += s;
  });
  const glOutCjs = new Float64Array(4);
  bench('gl-matrix quat.multiply (CJS build)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = glQuatCjs.multiply(glOutCjs, gl[n]!, glB[n]!);
      s += r[0]! + r[1]! + r[2]! + r[3]!;
    }
    sink += s;
  });
  const threeOut = new Quaternion();
  bench('three Quaternion.multiplyQuaternions', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = threeOut.multiplyQuaternions(three[n]!, threeB[n]!);
      s += r.x + r.y + r.z + r.w;
    }
    sink += s;
  });
});

describe(`rotate a point, ${N} per iteration`, () => {
  bench('ours rotatePoint (q p q⁻¹, any q)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = rotatePointFn(ours[n]!, points[n]!)!;
      s += r[0] + r[1] + r[2];
    }
    sink += s;
  });
  bench('ours rotatePointUnit (unit q, new tuple)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = rotatePointUnitFn(ours[n]!, points[n]!);
      s += r[0] + r[1] + r[2];
    }
    sink += s;
  });
  const out = new Float64Array(3);
  bench('ours rotatePointUnitInto (Float64Array out)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = rotatePointUnitIntoFn(out, ours[n]!, points[n]!);
      s += r[0]! + r[1]! + r[2]!;
    }
    sink += s;
  });
  bench('ours rotatePointUnit, called through the import (the 2026-12-13 measurement)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = rotatePointUnit(ours[n]!, points[n]!);
      s += r[0] + r[1] + r[2];
    }
    sink += s;
  });
  const glOut = new Float64Array(3);
  bench('gl-matrix vec3.transformQuat (ESM build)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = glVec3.transformQuat(glOut, glPoints[n]!, gl[n]!);
      s += r[0]! + r[1]! + r[2]!;
    }
    sink += s;
  });
  const glOutCjs = new Float64Array(3);
  bench('gl-matrix vec3.transformQuat (CJS build)', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = glVec3Cjs.transformQuat(glOutCjs, glPoints[n]!, gl[n]!);
      s += r[0]! + r[1]! + r[2]!;
    }
    sink += s;
  });
  const v = new Vector3();
  bench('three Vector3.applyQuaternion', () => {
    let s = 0;
    for (let n = 0; n < N; n++) {
      const r = v.copy(threePoints[n]!).applyQuaternion(three[n]!);
      s += r.x + r.y + r.z;
    }
    sink += s;
  });
});
