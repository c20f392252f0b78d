/**
 * A chain parameter's steps (params/chain.ts) as matrices, for the lessons whose chains use the
 * homogeneous lesson's operations: `T` (x, y, z), `Rx`, `Ry`, `Rz` (an angle in DEGREES, as the
 * control shows it; src/math takes radians), `S` (x, y, z). The first step acts first, so the
 * product is written the other way: M = Mn … M1 (slide "Matrices homogènes").
 */
import { identity, product, rotationX, rotationY, rotationZ, scaling, translation } from '../math/mat4';
import type { Mat4 } from '../math/types';
import { radians } from './params/angle';
import type { ChainStep } from './params/chain-spec';

/** The elementary matrix of one step (angles in degrees in the step, radians in src/math). @throws RangeError for an unknown op */
export function chainStepMatrix(step: ChainStep): Mat4 {
  const [a = 0, b = 0, c = 0] = step.args;
  switch (step.op) {
    case 'T':
      return translation(a, b, c);
    case 'Rx':
      return rotationX(radians(a));
    case 'Ry':
      return rotationY(radians(a));
    case 'Rz':
      return rotationZ(radians(a));
    case 'S':
      return scaling(a, b, c);
    default:
      throw new RangeError(`unknown step ${step.op}`);
  }
}

/** Mn … M1 of matrices given in the chain's order (the first acts first); the identity for none. */
export function chainProduct(ms: readonly Mat4[]): Mat4 {
  return ms.length ? product(...[...ms].reverse()) : identity();
}

/** The chain's product M = Mn … M1 of its steps. */
export function chainMatrix(steps: readonly ChainStep[]): Mat4 {
  return chainProduct(steps.map(chainStepMatrix));
}
