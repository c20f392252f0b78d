/**
 * The homogeneous-matrices lesson's model, shared by the page (lesson.ts) and the worker
 * (scene.ts): what `compute` reads and returns, the elementary matrices, and `compute` itself,
 * pure (it runs in Node), on the house of house.ts.
 */
import { determinant, identity, product, transformHomogeneous, transpose } from '../../src/math/mat4';
import { fromBlocks } from '../../src/math/projection';
import type { Mat3, Mat4, Vec3, Vec4 } from '../../src/math/types';
import { chainProduct, chainStepMatrix } from '../../src/kit/chain-matrix';
import type { ChainStep } from '../../src/kit/params';
import { oneSign, W_EPSILON, wOver } from './house';

export interface HomogeneousParams {
  readonly chain: readonly ChainStep[];
  readonly swap: 'none' | '1' | '2' | '3' | '4';
  readonly P: Vec3;
  readonly proj: Vec3;
  readonly E: number;
}

export interface Factor {
  readonly step: ChainStep;
  /** The elementary matrix, from src/math. */
  readonly matrix: Mat4;
}

/** The blocks of the slide "Matrice Homogène et transformations affines". */
export interface Blocks {
  /** R11 … R33: rotations, scalings (the linear part). */
  readonly R: Mat3;
  /** T14, T24, T34: the translation. */
  readonly T: Vec3;
  /** P41, P42, P43: the projective part. */
  readonly P: Vec3;
  /** E44. */
  readonly E: number;
}

/** The ghost: the same chain with Mk and Mk+1 swapped. */
export interface Ghost {
  readonly k: number;
  readonly M: Mat4;
  readonly Pprime: Vec4;
  /** The two orders give the same matrix (the two factors commute). */
  readonly same: boolean;
  /** w' keeps one strict sign over the house: it can be drawn. */
  readonly drawable: boolean;
}

export type Problem = 'point-infinity' | 'object-infinity' | 'singular';

export interface HomogeneousModel {
  readonly factors: readonly Factor[];
  /** Mn … M1, multiplied out (an affine matrix: last row 0 0 0 1). */
  readonly product: Mat4;
  /** The matrix applied: the product's R and T with the learner's last row, [R T; P E]. */
  readonly M: Mat4;
  readonly blocks: Blocks;
  /** The last row is 0 0 0 1: M is the product, an affine transformation. */
  readonly affine: boolean;
  /** M1, M2·M1, … Mn…M1 with the same last row: the house after each factor. */
  readonly stages: readonly Mat4[];
  /** The probe point (x, y, z, 1). */
  readonly P: Vec4;
  /** M·P = (x', y', z', w'). */
  readonly Pprime: Vec4;
  /** M1ᵀ M2ᵀ … Mnᵀ, with the projective part in its last column: Mᵀ. */
  readonly MT: Mat4;
  /** Pᵀ·Mᵀ = Pᵀ M1ᵀ … Mnᵀ, a row: the same four numbers as M·P. */
  readonly PprimeT: Vec4;
  /** P' in Cartesian coordinates (divided by w'), or null when w' = 0. */
  readonly point: Vec3 | null;
  readonly ghost: Ghost | null;
  /** The smallest and largest w' over the house's corners. */
  readonly wRange: readonly [number, number];
  readonly determinant: number;
  readonly problem: Problem | null;
}

/** The elementary matrix of one step (angles in degrees in the step, radians in src/math): the kit's, shared with the pipeline lesson. */
export const factorMatrix = chainStepMatrix;

/** The product's R and T under the learner's last row: fromBlocks(R, T, P, E) (slide's [R T; P E]). */
function withLastRow(affine: Mat4, proj: Vec3, E: number): { M: Mat4; blocks: Blocks } {
  const R = new Float64Array([affine[0]!, affine[1]!, affine[2]!, affine[4]!, affine[5]!, affine[6]!, affine[8]!, affine[9]!, affine[10]!]);
  const T: Vec3 = [affine[12]!, affine[13]!, affine[14]!];
  return { M: fromBlocks(R, T, proj, E), blocks: { R, T, P: proj, E } };
}


/** a and b equal to rounding (relative 1e-12). */
export const sameMatrix = (a: Mat4, b: Mat4) => a.every((x, k) => Math.abs(x - b[k]!) <= 1e-12 * Math.max(1, Math.abs(x)));

export function compute(p: HomogeneousParams): HomogeneousModel {
  const factors = p.chain.map((step) => ({ step, matrix: factorMatrix(step) }));
  const ms = factors.map((f) => f.matrix);
  const prod = chainProduct(ms);
  const { M, blocks } = withLastRow(prod, p.proj, p.E);
  const stages = ms.map((_, k) => withLastRow(chainProduct(ms.slice(0, k + 1)), p.proj, p.E).M);
  const P: Vec4 = [p.P[0], p.P[1], p.P[2], 1];
  const Pprime = transformHomogeneous(M, P);

  // The row-vector form as the slide writes it: Mᵀ = M1ᵀ M2ᵀ … Mnᵀ; the last row of M is the
  // last column of Mᵀ, where the projective part goes. Then Pᵀ·Mᵀ, a row times a matrix.
  const MT = ms.length ? product(...ms.map(transpose)) : identity();
  for (let j = 0; j < 3; j++) MT[12 + j] = p.proj[j]!;
  MT[15] = p.E;
  const PprimeT = transformHomogeneous(transpose(MT), P);

  const w = Pprime[3];
  const point: Vec3 | null = Math.abs(w) > W_EPSILON ? [Pprime[0] / w, Pprime[1] / w, Pprime[2] / w] : null;
  const wRange = wOver(M);

  let ghost: Ghost | null = null;
  const k = p.swap === 'none' ? 0 : Number(p.swap);
  if (k >= 1 && k + 1 <= ms.length) {
    const swapped = ms.map((m, j) => (j === k - 1 ? ms[k]! : j === k ? ms[k - 1]! : m));
    const g = withLastRow(chainProduct(swapped), p.proj, p.E).M;
    ghost = { k, M: g, Pprime: transformHomogeneous(g, P), same: sameMatrix(g, M), drawable: oneSign(wOver(g)) };
  }

  const det = determinant(M);
  const problem: Problem | null = point === null ? 'point-infinity' : !oneSign(wRange) ? 'object-infinity' : Math.abs(det) < 1e-12 ? 'singular' : null;
  return {
    factors, product: prod, M, blocks,
    affine: p.proj.every((x) => x === 0) && p.E === 1,
    stages, P, Pprime, MT, PprimeT, point, ghost, wRange, determinant: det, problem,
  };
}
