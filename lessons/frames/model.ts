/**
 * The frames lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): the type
 * of what `compute` returns, the shape of the triad, and `compute` itself, pure (it runs in Node).
 */
import { cameraMatrix, cameraPosition } from '../../src/math/camera';
import { frameMatrix, frameToWorld, orthonormality, type Orthonormality } from '../../src/math/frames';
import { invert, transformPoint } from '../../src/math/mat4';
import { fromRows3 } from '../../src/math/mat3';
import { cross, dot, length as norm, sub } from '../../src/math/vec3';
import type { Mat3, Mat4, Vec3 } from '../../src/math/types';
import { CAMERA } from './presets';

/** How the triad (U, V, N) departs from an orthonormal one. */
export type Shape = 'orthonormal' | 'scaled' | 'skewed' | 'flat';

export interface FramesModel {
  U: Vec3;
  V: Vec3;
  N: Vec3;
  origin: Vec3;
  /** World → object (OCS): rows U, V, N, last column −R·O (`frameMatrix`). */
  C: Mat4;
  /** The true inverse of C (object → world), null when U, V, N are coplanar. */
  Cinv: Mat4 | null;
  /** Columns U, V, N, O (`frameToWorld`): the inverse one would write by transposing R; the object's model matrix. */
  F: Mat4;
  /** R·Rᵀ: the dot products of U, V, N (the identity exactly when the frame is orthonormal). */
  RRt: Mat3;
  /** det R = (U ∧ V)·N: +1 for an orthonormal direct frame, −1 for an indirect one, 0 when flat. */
  det: number;
  ortho: Orthonormality;
  shape: Shape;
  pWorld: Vec3;
  /** C·P = (U·(P−O), V·(P−O), N·(P−O)). */
  pObject: Vec3;
  /** The camera's matrix (the camera lesson's closed form at CAMERA) applied to P. */
  pCamera: Vec3;
  /** F·pObject = O + u U + v V + n N: P again only when the frame is orthonormal. */
  pBack: Vec3;
  /** ‖pBack − P‖. */
  backError: number;
  /** ‖P − O‖ measured in the world, and the length of pObject: equal in an orthonormal frame. */
  distWorld: number;
  distObject: number;
  camera: { C: Mat4; position: Vec3; U: Vec3; V: Vec3; N: Vec3 };
}

// Far below a slider step (0.01), far above rounding: the tolerance of `orthonormality` itself.
const TOL = 1e-9;

/** Which of the slide's conditions fail, from the measures of `orthonormality`. */
export function shapeOf(o: Orthonormality, Cinv: Mat4 | null): Shape {
  if (o.handedness === null || Cinv === null) return 'flat';
  if (o.isOrthonormal) return 'orthonormal';
  const [nu, nv, nn] = o.norms;
  // orthogonal: each cosine is 0 (dots relative to the lengths, so a long axis is not "less orthogonal")
  const orthogonal = Math.abs(o.dots.UV) <= TOL * nu * nv && Math.abs(o.dots.UN) <= TOL * nu * nn && Math.abs(o.dots.VN) <= TOL * nv * nn;
  return orthogonal ? 'scaled' : 'skewed';
}

const point = (m: Mat4, p: Vec3): Vec3 => transformPoint(m, p)!; // w stays 1: these matrices are affine
const rowsOf = (m: Mat4): Vec3[] => [0, 1, 2].map((i) => [m[i]!, m[4 + i]!, m[8 + i]!] as Vec3);

export function compute(p: { U: Vec3; V: Vec3; N: Vec3; origin: Vec3; p: Vec3 }): FramesModel {
  const { U, V, N, origin } = p;
  const C = frameMatrix(U, V, N, origin);
  const F = frameToWorld(U, V, N, origin);
  const Cinv = invert(C);
  const ortho = orthonormality(U, V, N);
  const RRt = fromRows3([U, V, N].map((a) => [dot(a, U), dot(a, V), dot(a, N)]));
  const pObject = point(C, p.p);
  const pBack = point(F, pObject);
  const Ccam = cameraMatrix(CAMERA.rho, CAMERA.theta, CAMERA.phi);
  const [Uc, Vc, Nc] = rowsOf(Ccam) as [Vec3, Vec3, Vec3];
  return {
    U, V, N, origin, C, Cinv, F, RRt,
    det: dot(cross(U, V), N),
    ortho,
    shape: shapeOf(ortho, Cinv),
    pWorld: p.p,
    pObject,
    pCamera: point(Ccam, p.p),
    pBack,
    backError: norm(sub(pBack, p.p)),
    distWorld: norm(sub(p.p, origin)),
    distObject: norm(pObject),
    camera: { C: Ccam, position: cameraPosition(CAMERA.rho, CAMERA.theta, CAMERA.phi), U: Uc, V: Vc, N: Nc },
  };
}
