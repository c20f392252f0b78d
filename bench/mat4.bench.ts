// The mat4 hot operations against gl-matrix 3.4.4 and three.js 0.187 (budget: within 1.25× of
// gl-matrix's time). Run alone with: npx vitest bench --run --project unit bench/mat4.bench.ts
//
// Every bench call walks the whole pool of fixed pseudo-random matrices (a seeded generator, made
// once, outside the timed loop): POOL = 256 operations per call, so the harness's own cost per
// call (a timer read, ~100 ns) does not swamp a 20 ns product; hz × 256 is operations per
// second. No input is a constant the JIT could fold, and one entry of each result is added to
// `sink`, so no product can be optimised away.
//
// Note: `new Float64Array(16)` (128 bytes) is above V8's 64-byte limit for typed arrays stored
// on the JS heap, so each allocation also allocates an off-heap backing store: the allocating
// `multiply` and `invert` pay that, gl-matrix's (out, …) forms do not.
import { mat4 as glMat4 } from 'gl-matrix';
import { Matrix4 } from 'three';
import { bench, describe } from 'vitest';
import { invert, multiply, multiplyInto } from '../src/math/mat4';
import { prng } from './prng';

const POOL = 256; // operations per bench call

const random = prng(20261213);
// entries in [−1, 1] plus 4 on the diagonal: products stay bounded and every matrix is invertible
function randomMatrix(): Float64Array {
  const m = new Float64Array(16);
  for (let k = 0; k < 16; k++) m[k] = 2 * random() - 1 + (k % 5 === 0 ? 4 : 0);
  return m;
}

const a64 = Array.from({ length: POOL }, randomMatrix);
const b64 = Array.from({ length: POOL }, randomMatrix);
const a32 = a64.map((m) => Float32Array.from(m));
const b32 = b64.map((m) => Float32Array.from(m));
const aThree = a64.map((m) => new Matrix4().fromArray(Array.from(m)));
const bThree = b64.map((m) => new Matrix4().fromArray(Array.from(m)));

const out64 = new Float64Array(16);
const out32 = new Float32Array(16);
const outThree = new Matrix4();
let sink = 0;

describe('mat4 product A·B', () => {
  bench('ours multiplyInto(out, a, b), Float64Array', () => {
    for (let i = 0; i < POOL; i++) {
      multiplyInto(out64, a64[i]!, b64[i]!);
      sink += out64[i & 15]!;
    }
  });
  bench('ours multiply(a, b) (allocates), Float64Array', () => {
    for (let i = 0; i < POOL; i++) {
      sink += multiply(a64[i]!, b64[i]!)[i & 15]!;
    }
  });
  bench('gl-matrix mat4.multiply(out, a, b), Float64Array', () => {
    for (let i = 0; i < POOL; i++) {
      glMat4.multiply(out64, a64[i]!, b64[i]!);
      sink += out64[i & 15]!;
    }
  });
  bench('gl-matrix mat4.multiply(new Float64Array(16), a, b) (allocates, like multiply)', () => {
    for (let i = 0; i < POOL; i++) {
      sink += glMat4.multiply(new Float64Array(16), a64[i]!, b64[i]!)[i & 15]!;
    }
  });
  bench('gl-matrix mat4.multiply(out, a, b), Float32Array', () => {
    for (let i = 0; i < POOL; i++) {
      glMat4.multiply(out32, a32[i]!, b32[i]!);
      sink += out32[i & 15]!;
    }
  });
  bench('three.js Matrix4.multiplyMatrices(a, b)', () => {
    for (let i = 0; i < POOL; i++) {
      outThree.multiplyMatrices(aThree[i]!, bThree[i]!);
      sink += outThree.elements[i & 15]!;
    }
  });
});

describe('mat4 invert', () => {
  bench('ours invert(m) (allocates), Float64Array', () => {
    for (let i = 0; i < POOL; i++) {
      sink += invert(a64[i]!)![i & 15]!;
    }
  });
  bench('gl-matrix mat4.invert(new Float64Array(16), m) (allocates, like invert)', () => {
    for (let i = 0; i < POOL; i++) {
      sink += glMat4.invert(new Float64Array(16), a64[i]!)![i & 15]!;
    }
  });
  bench('gl-matrix mat4.invert(out, m), Float64Array', () => {
    for (let i = 0; i < POOL; i++) {
      glMat4.invert(out64, a64[i]!);
      sink += out64[i & 15]!;
    }
  });
});

// Read the sink once at the end, so the engine must keep every result computed above.
process.on('exit', () => {
  if (Number.isNaN(sink)) console.log('mat4.bench: NaN in results');
});
