/**
 * Pure geometry behind the scene helpers: point lists for arcs, frustums and arrows,
 * computed from src/math values. No three.js and no DOM here, so every function runs (and is
 * tested) in Node; `helpers.ts` only copies these points into GPU buffers.
 *
 * Conventions: the world is z-up; vectors are `Vec3` tuples; angles are radians. A case with
 * no answer (a zero normal, a point on the arc's axis, an empty frustum) returns `null`, as in
 * src/math, and the helpers hide the object instead of drawing garbage.
 */
import type { Vec3 } from '../math/types';
import { add, cross, dot, length, normalize, scale, sub } from '../math/vec3';
import type { DragConstraint } from './drag-constraints';

/** Where the parts of an arrow go: a shaft then a conical head, from `from` along `direction`. */
export interface ArrowLayout {
  /** Unit vector from `from` towards `to`. */
  readonly direction: Vec3;
  /** ‖to − from‖, the whole arrow. */
  readonly length: number;
  /** Length of the cylinder, `length − headLength`. */
  readonly shaftLength: number;
  /** Length of the cone at the tip. */
  readonly headLength: number;
}

/**
 * How to draw an arrow from `from` to `to`: the head keeps its preferred length
 * (`headLength`, world units) but never takes more than `maxHeadFraction` of a short arrow.
 * @returns null when from = to (a zero vector has no direction: the arrow is hidden).
 */
export function arrowLayout(from: Vec3, to: Vec3, headLength: number, maxHeadFraction = 0.35): ArrowLayout | null {
  const d = sub(to, from);
  const l = length(d);
  const direction = normalize(d);
  if (direction === null || !(l > 0)) return null;
  const head = Math.min(Math.max(headLength, 0), l * maxHeadFraction);
  return { direction, length: l, shaftLength: l - head, headLength: head };
}

/** r mod 2π in [0, 2π). */
function wrapTurn(r: number): number {
  const t = 2 * Math.PI;
  const w = r % t;
  return w < 0 ? w + t : w;
}

/**
 * The angle that turns vector a onto vector b counterclockwise about `normal` (right-hand
 * rule: thumb along normal), measured between their projections on the plane ⊥ normal.
 * @returns an angle in [0, 2π), or null when normal is zero or a or b is parallel to it.
 */
export function angleAbout(a: Vec3, b: Vec3, normal: Vec3): number | null {
  const n = normalize(normal);
  if (n === null) return null;
  const ap = sub(a, scale(n, dot(a, n)));
  const bp = sub(b, scale(n, dot(b, n)));
  if (!(length(ap) > 0) || !(length(bp) > 0)) return null;
  return wrapTurn(Math.atan2(dot(cross(ap, bp), n), dot(ap, bp)));
}

/** Options of `arcPoints`. */
export interface ArcOptions {
  /**
   * Signed angle to sweep about `normal`, radians (negative: clockwise). Default: the
   * counterclockwise angle from `from` to `to`, in [0, 2π), so the arc ends exactly at `to`.
   * Given explicitly (a full turn 2π, or −θ for the short way round the other side) the arc
   * ends at that angle with `to`'s radius and height.
   */
  readonly sweep?: number;
  /** Number of segments (points − 1). Default: 64 per full turn, at least 1. */
  readonly segments?: number;
}

/**
 * Points along an arc about the axis through `center` with direction `normal`, from the point
 * `from` counterclockwise (right-hand rule about normal) to the point `to`: the path of a
 * point turned about an axis (p to p' = q p q⁻¹ in the quaternion lessons, with center the
 * foot of p on the axis), or an angle mark (θ from i in the Oxy plane: center O, normal k).
 *
 * When `from` and `to` lie at different distances from the axis or at different heights along
 * it, radius and height are interpolated linearly with the angle (a piece of a helix-spiral),
 * so the first point is always `from` and, with the default sweep, the last is `to`.
 * @returns segments + 1 points, or null when normal is zero, `from` lies on the axis, or (with
 *   the default sweep) `to` lies on the axis.
 */
export function arcPoints(center: Vec3, from: Vec3, to: Vec3, normal: Vec3, options: ArcOptions = {}): Vec3[] | null {
  const n = normalize(normal);
  if (n === null) return null;
  const a = sub(from, center);
  const b = sub(to, center);
  const h0 = dot(a, n);
  const h1 = dot(b, n);
  const ap = sub(a, scale(n, h0));
  const bp = sub(b, scale(n, h1));
  const r0 = length(ap);
  const r1raw = length(bp);
  if (!(r0 > 0)) return null;
  const e1 = scale(ap, 1 / r0);
  const e2 = cross(n, e1);
  let sweep = options.sweep;
  if (sweep === undefined) {
    if (!(r1raw > 0)) return null;
    sweep = wrapTurn(Math.atan2(dot(bp, e2), dot(bp, e1)));
  }
  if (!Number.isFinite(sweep)) return null;
  const r1 = r1raw > 0 ? r1raw : r0;
  const segments = Math.max(1, Math.floor(options.segments ?? Math.ceil((Math.abs(sweep) / (2 * Math.PI)) * 64)));
  const points: Vec3[] = [];
  for (let k = 0; k <= segments; k++) {
    const t = k / segments;
    const phi = t * sweep;
    const r = r0 + t * (r1 - r0);
    const h = h0 + t * (h1 - h0);
    const radial = add(scale(e1, r * Math.cos(phi)), scale(e2, r * Math.sin(phi)));
    points.push(add(center, add(radial, scale(n, h))));
  }
  // Land exactly on the given points (no rounding drift at the ends).
  points[0] = [from[0], from[1], from[2]];
  if (options.sweep === undefined) points[segments] = [to[0], to[1], to[2]];
  return points;
}

/** Four corners of a rectangle, in the camera's view: bottom-left, bottom-right, top-right, top-left. */
export type Quad = readonly [Vec3, Vec3, Vec3, Vec3];

/** The two rectangles that bound what a camera sees, and its apex (the eye). */
export interface FrustumCorners {
  readonly eye: Vec3;
  /** Near rectangle at distance `near` along N: corners eye + near·N ± w·U ± h·V. */
  readonly near: Quad;
  /** Far rectangle at distance `far` along N. */
  readonly far: Quad;
}

/**
 * The frustum of a perspective camera at `eye` with view frame (U right, V up, N forward, the
 * slides' convention: N is the viewing direction; the frame may be left-handed, nothing here
 * assumes a handedness). U, V, N are normalised; the rectangle at distance d has half-height
 * d·tan(fovY/2) and half-width aspect times that.
 * @param fovY vertical field of view, radians, in (0, π)
 * @param aspect width / height, > 0
 * @param near distance of the near rectangle, ≥ 0 (0 collapses it onto the eye)
 * @param far distance of the far rectangle, > near
 * @returns null when U, V or N is zero or a parameter is out of range.
 */
export function frustumCorners(
  eye: Vec3, U: Vec3, V: Vec3, N: Vec3, fovY: number, aspect: number, near: number, far: number,
): FrustumCorners | null {
  const u = normalize(U), v = normalize(V), n = normalize(N);
  if (u === null || v === null || n === null) return null;
  if (!(fovY > 0 && fovY < Math.PI) || !(aspect > 0) || !(near >= 0) || !(far > near) || !Number.isFinite(far)) return null;
  const rect = (d: number): Quad => {
    const c = add(eye, scale(n, d));
    const hh = d * Math.tan(fovY / 2);
    const hw = hh * aspect;
    const x = scale(u, hw), y = scale(v, hh);
    return [sub(sub(c, x), y), sub(add(c, x), y), add(add(c, x), y), add(sub(c, x), y)];
  };
  return { eye: [eye[0], eye[1], eye[2]], near: rect(near), far: rect(far) };
}

/**
 * Line segments drawing a frustum, as pairs of points [a0, b0, a1, b1, …]: the four edges
 * from the eye to the far corners, the near and far rectangles, and a small triangle above the
 * far rectangle pointing along V, which shows which way is "up" for this camera
 * (15 segments, 30 points, always the same count so a GPU buffer can be reused).
 */
export function frustumSegments(corners: FrustumCorners): Vec3[] {
  const { eye, near, far } = corners;
  const out: Vec3[] = [];
  for (const c of far) out.push(eye, c);
  for (const q of [near, far]) for (let k = 0; k < 4; k++) out.push(q[k]!, q[(k + 1) % 4]!);
  // Up triangle: on the far top edge (top-left q[3] to top-right q[2]).
  const tl = far[3], tr = far[2], bl = far[0];
  const top = scale(add(tl, tr), 0.5);
  const halfWidth = scale(sub(tr, tl), 0.5);
  const up = sub(tl, bl); // full height, along V
  const left = sub(top, scale(halfWidth, 0.3));
  const right = add(top, scale(halfWidth, 0.3));
  const tip = add(top, scale(up, 0.2));
  out.push(left, right, right, tip, tip, left);
  return out;
}

/** Copy points into a flat array x0, y0, z0, x1, … (a position attribute's layout). */
export function flatten(points: readonly Vec3[], out: Float32Array = new Float32Array(points.length * 3)): Float32Array {
  for (let k = 0; k < points.length; k++) {
    const p = points[k]!;
    out[3 * k] = p[0];
    out[3 * k + 1] = p[1];
    out[3 * k + 2] = p[2];
  }
  return out;
}

// ---------------------------------------------------------------- dragging under a constraint

// (the constraints' names are in drag-constraints.ts, which the lessons' pages import alone)
export { DRAG_CONSTRAINTS, type DragConstraint } from './drag-constraints';

const WORLD_AXES: Readonly<Record<'x' | 'y' | 'z', Vec3>> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const PLANE_NORMALS: Readonly<Record<'xy' | 'yz' | 'zx', Vec3>> = { xy: [0, 0, 1], yz: [1, 0, 0], zx: [0, 1, 0] };

/** The world axis a constraint allows (unit), or null for a plane constraint. */
export function constraintAxis(c: DragConstraint): Vec3 | null {
  return c === 'x' || c === 'y' || c === 'z' ? WORLD_AXES[c] : null;
}

/**
 * The normal of the plane a constraint allows: the world plane's, or the view direction for
 * `view` (a zero view direction gives null); null for an axis constraint.
 */
export function constraintNormal(c: DragConstraint, viewDirection: Vec3): Vec3 | null {
  if (c === 'xy' || c === 'yz' || c === 'zx') return PLANE_NORMALS[c];
  if (c === 'view') return normalize(viewDirection);
  return null;
}

// A ray this close to parallel to the drag's line (sin of the angle) or plane (cos) gives no
// usable point: the point would fly off to infinity.
const GRAZING = 1e-3;

/**
 * Where the ray origin + u·direction meets the plane through `point` with normal `normal`, or
 * null when the ray is (nearly) parallel to the plane or the plane is behind the ray.
 */
export function rayPlaneHit(origin: Vec3, direction: Vec3, point: Vec3, normal: Vec3): Vec3 | null {
  const d = normalize(direction), n = normalize(normal);
  if (d === null || n === null) return null;
  const denom = dot(d, n);
  if (Math.abs(denom) < GRAZING) return null;
  const u = dot(sub(point, origin), n) / denom;
  if (!(u >= 0)) return null;
  return add(origin, scale(d, u));
}

/**
 * The point of the line point + v·axis nearest to the ray origin + u·direction (the closest pair
 * of two lines), or null when the ray is (nearly) parallel to the line.
 */
export function lineNearestToRay(point: Vec3, axis: Vec3, origin: Vec3, direction: Vec3): Vec3 | null {
  const a = normalize(axis), d = normalize(direction);
  if (a === null || d === null) return null;
  const b = dot(a, d);
  const denom = 1 - b * b; // sin² of the angle between them
  if (denom < GRAZING * GRAZING) return null;
  const w = sub(point, origin);
  const v = (b * dot(w, d) - dot(w, a)) / denom;
  return add(point, scale(a, v));
}

/**
 * Where the pointer's ray meets what the constraint allows through `through` (the dragged point
 * when the drag started): a point of that axis line or of that plane. A drag moves the point by
 * the difference of two such hits (at the pointer now and when the drag started), so it stays on
 * the line or plane. null where the ray grazes it (the caller keeps the last position).
 */
export function constrainedHit(c: DragConstraint, through: Vec3, origin: Vec3, direction: Vec3, viewDirection: Vec3): Vec3 | null {
  const axis = constraintAxis(c);
  if (axis) return lineNearestToRay(through, axis, origin, direction);
  const normal = constraintNormal(c, viewDirection);
  return normal ? rayPlaneHit(origin, direction, through, normal) : null;
}

// ---------------------------------------------------------------- meshes for deformations

/** A triangle mesh as flat arrays: x, y, z per vertex, a unit normal per vertex, triangles counterclockwise seen from outside. */
export interface TriangleMesh {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly indices: Uint32Array;
}

/**
 * A box subdivided into a grid on each face (faces do not share vertices: each keeps its flat
 * normal), from corner `min` to corner `max`: 6·(divisions + 1)² vertices; divisions = 129 gives
 * 101,400, the dense mesh of the lattice lessons; a dozen, a light one.
 * @throws RangeError when divisions is not an integer ≥ 1.
 */
export function subdividedBox(min: Vec3, max: Vec3, divisions: number): TriangleMesh {
  if (!Number.isInteger(divisions) || divisions < 1) throw new RangeError(`subdividedBox: divisions must be an integer ≥ 1, got ${divisions}`);
  const side = divisions + 1;
  const count = 6 * side * side;
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const indices = new Uint32Array(6 * divisions * divisions * 6);
  let v = 0, t = 0;
  // each face: the axis of its normal, its sign, and two in-face axes (u, w) with u × w = normal
  const faces: [number, 1 | -1, number, number][] = [
    [0, 1, 1, 2], [0, -1, 2, 1], [1, 1, 2, 0], [1, -1, 0, 2], [2, 1, 0, 1], [2, -1, 1, 0],
  ];
  for (const [axis, sign, ua, wa] of faces) {
    const start = v;
    for (let b = 0; b < side; b++) {
      for (let a = 0; a < side; a++) {
        const p = [0, 0, 0];
        p[axis] = sign > 0 ? max[axis]! : min[axis]!;
        p[ua] = min[ua]! + ((max[ua]! - min[ua]!) * a) / divisions;
        p[wa] = min[wa]! + ((max[wa]! - min[wa]!) * b) / divisions;
        positions.set(p, v * 3);
        normals[v * 3 + axis] = sign;
        v++;
      }
    }
    for (let b = 0; b < divisions; b++) {
      for (let a = 0; a < divisions; a++) {
        const q = start + b * side + a;
        indices.set([q, q + 1, q + side + 1, q, q + side + 1, q + side], t);
        t += 6;
      }
    }
  }
  return { positions, normals, indices };
}

/**
 * A closed cylinder about the z axis, from z = z0 to z0 + height: `around` × `up` quads on the
 * side (the seam's vertices doubled, so each has one normal) and `rings` concentric rings on each
 * cap. Vertices: (around + 1)(up + 1) + 2(1 + rings·around); around = 360, up = 270, rings = 8
 * gives about 103k.
 * @throws RangeError when a count is not an integer ≥ 1 (around ≥ 3).
 */
export function subdividedCylinder(radius: number, z0: number, height: number, around: number, up: number, rings: number): TriangleMesh {
  for (const [name, x, lo] of [['around', around, 3], ['up', up, 1], ['rings', rings, 1]] as const) {
    if (!Number.isInteger(x) || x < lo) throw new RangeError(`subdividedCylinder: ${name} must be an integer ≥ ${lo}, got ${x}`);
  }
  const sideCount = (around + 1) * (up + 1);
  const capCount = 1 + rings * around;
  const count = sideCount + 2 * capCount;
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const indices: number[] = [];
  let v = 0;
  const put = (x: number, y: number, z: number, nx: number, ny: number, nz: number) => {
    positions[v * 3] = x; positions[v * 3 + 1] = y; positions[v * 3 + 2] = z;
    normals[v * 3] = nx; normals[v * 3 + 1] = ny; normals[v * 3 + 2] = nz;
    return v++;
  };
  for (let b = 0; b <= up; b++) {
    for (let a = 0; a <= around; a++) {
      const angle = (2 * Math.PI * a) / around, c = Math.cos(angle), s = Math.sin(angle);
      put(radius * c, radius * s, z0 + (height * b) / up, c, s, 0);
    }
  }
  for (let b = 0; b < up; b++) {
    for (let a = 0; a < around; a++) {
      const q = b * (around + 1) + a;
      indices.push(q, q + 1, q + around + 2, q, q + around + 2, q + around + 1);
    }
  }
  for (const top of [true, false]) {
    const z = top ? z0 + height : z0, nz = top ? 1 : -1;
    const centre = put(0, 0, z, 0, 0, nz);
    const ringStart = (j: number) => centre + 1 + j * around;
    for (let j = 0; j < rings; j++) {
      const r = (radius * (j + 1)) / rings;
      for (let a = 0; a < around; a++) {
        const angle = (2 * Math.PI * a) / around;
        put(r * Math.cos(angle), r * Math.sin(angle), z, 0, 0, nz);
      }
    }
    const tri = (p: number, q: number, w: number) => (top ? indices.push(p, q, w) : indices.push(p, w, q));
    for (let a = 0; a < around; a++) {
      const a1 = (a + 1) % around;
      tri(centre, ringStart(0) + a, ringStart(0) + a1);
      for (let j = 0; j + 1 < rings; j++) {
        tri(ringStart(j) + a, ringStart(j + 1) + a, ringStart(j + 1) + a1);
        tri(ringStart(j) + a, ringStart(j + 1) + a1, ringStart(j) + a1);
      }
    }
  }
  return { positions, normals, indices: new Uint32Array(indices) };
}
