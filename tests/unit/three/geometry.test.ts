// Tests of src/three/geometry.ts, the pure point lists behind the helpers. References: three.js
// 0.187's Quaternion.setFromAxisAngle (rotating a point about an axis, independently of our
// arc code) and PerspectiveCamera.project (a frustum's corners land on the corners of
// normalised device coordinates, (±1, ±1, −1) near and (±1, ±1, 1) far).
import fc from 'fast-check';
import { PerspectiveCamera, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../../src/math/types';
import { add, cross, dot, length, normalize, scale, sub } from '../../../src/math/vec3';
import { setCameraFromFrame } from '../../../src/three/convert';
import { angleAbout, arcPoints, arrowLayout, flatten, frustumCorners, frustumSegments } from '../../../src/three/geometry';

const coord = fc.double({ min: -5, max: 5, noNaN: true });
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const axis: fc.Arbitrary<Vec3> = vec.filter((v) => length(v) > 0.1);

/** p turned by θ about the axis through c along n, by three.js (the independent reference). */
function turned(p: Vec3, c: Vec3, n: Vec3, theta: number): Vec3 {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...n).normalize(), theta);
  const v = new Vector3(...sub(p, c)).applyQuaternion(q);
  return add(c, v.toArray() as [number, number, number]);
}

describe('arrowLayout', () => {
  it('splits the arrow into shaft and head, the head at most 35% of it', () => {
    const long = arrowLayout([1, 1, 1], [1, 1, 4], 0.2)!;
    expect(long.direction).toEqual([0, 0, 1]);
    expect([long.length, long.shaftLength, long.headLength]).toBeCloseToArray([3, 2.8, 0.2], 1e-15);
    const short = arrowLayout([0, 0, 0], [0.1, 0, 0], 0.2)!;
    expect(short.headLength).toBeCloseTo(0.035, 15);
    expect(short.shaftLength + short.headLength).toBeCloseTo(0.1, 15);
  });

  it('is null for a zero vector (nothing to draw)', () => {
    expect(arrowLayout([1, 2, 3], [1, 2, 3], 0.2)).toBeNull();
  });
});

describe('angleAbout', () => {
  it('measures counterclockwise about the normal, in [0, 2π)', () => {
    expect(angleAbout([1, 0, 0], [0, 1, 0], [0, 0, 1])).toBeCloseTo(Math.PI / 2, 15);
    expect(angleAbout([1, 0, 0], [0, 1, 0], [0, 0, -1])).toBeCloseTo((3 * Math.PI) / 2, 15);
    expect(angleAbout([1, 0, 0], [1, 0, 0], [0, 0, 1])).toBe(0);
    expect(angleAbout([1, 0, 5], [-1, 0, -2], [0, 0, 3])).toBeCloseTo(Math.PI, 15); // heights do not count
  });

  it('is null for a zero normal or a vector along it', () => {
    expect(angleAbout([1, 0, 0], [0, 1, 0], [0, 0, 0])).toBeNull();
    expect(angleAbout([0, 0, 2], [0, 1, 0], [0, 0, 1])).toBeNull();
  });
});

describe('arcPoints', () => {
  it('traces the path of a point turned about an axis (three.js rotation as reference)', () => {
    fc.assert(
      fc.property(vec, axis, vec, fc.double({ min: 0.05, max: 2 * Math.PI - 0.05, noNaN: true }), (c, n, p, theta) => {
        const a = sub(p, c);
        const perp = sub(a, scale(normalize(n)!, dot(a, normalize(n)!)));
        fc.pre(length(perp) > 0.1);
        const to = turned(p, c, n, theta);
        const points = arcPoints(c, p, to, n)!;
        expect(points).not.toBeNull();
        expect(points[0]).toEqual(p);
        expect(points[points.length - 1]).toEqual(to);
        // Every point is p turned by its share of θ (same radius and height).
        const k = Math.floor(points.length / 3);
        const t = k / (points.length - 1);
        expect(points[k]).toBeCloseToArray(turned(p, c, n, t * theta), 1e-9);
        for (const q of points) {
          const d = sub(q, c);
          const h = dot(d, normalize(n)!);
          expect(length(sub(d, scale(normalize(n)!, h)))).toBeCloseTo(length(perp), 9);
        }
      }),
    );
  });

  it('marks the angle θ in the plane Oxy from i (the slide\'s azimuth)', () => {
    const theta = 2.2;
    const points = arcPoints([0, 0, 0], [1, 0, 0], [Math.cos(theta), Math.sin(theta), 0], [0, 0, 1], { segments: 8 })!;
    expect(points).toHaveLength(9);
    points.forEach((q, k) => expect(q).toBeCloseToArray([Math.cos((k / 8) * theta), Math.sin((k / 8) * theta), 0], 1e-15));
  });

  it('takes the long way counterclockwise when that is the sense of the normal', () => {
    const points = arcPoints([0, 0, 0], [1, 0, 0], [0, -1, 0], [0, 0, 1])!; // 270°
    expect(points.length - 1).toBe(48); // 64 segments a turn
    expect(points[16]).toBeCloseToArray([0, 1, 0], 1e-12); // passes through +y
  });

  it('honours an explicit signed sweep (a full turn, clockwise)', () => {
    const full = arcPoints([0, 0, 0], [2, 0, 0], [2, 0, 0], [0, 0, 1], { sweep: 2 * Math.PI })!;
    expect(full[full.length - 1]).toBeCloseToArray([2, 0, 0], 1e-12);
    expect(full[16]).toBeCloseToArray([0, 2, 0], 1e-12);
    const cw = arcPoints([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], { sweep: -Math.PI / 2, segments: 4 })!;
    expect(cw[4]).toBeCloseToArray([0, -1, 0], 1e-15);
  });

  it('interpolates radius and height when the ends differ (a spiral from `from` to `to`)', () => {
    const points = arcPoints([0, 0, 0], [1, 0, 0], [0, 3, 2], [0, 0, 1], { segments: 2 })!;
    expect(points[1]).toBeCloseToArray([2 * Math.SQRT1_2, 2 * Math.SQRT1_2, 1], 1e-15);
    expect(points[2]).toEqual([0, 3, 2]);
  });

  it('is null with no axis or a point on it', () => {
    expect(arcPoints([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0])).toBeNull();
    expect(arcPoints([0, 0, 0], [0, 0, 1], [0, 1, 0], [0, 0, 1])).toBeNull();
    expect(arcPoints([0, 0, 0], [1, 0, 0], [0, 0, 1], [0, 0, 1])).toBeNull();
    expect(arcPoints([0, 0, 0], [1, 0, 0], [0, 0, 1], [0, 0, 1], { sweep: 1 })).not.toBeNull(); // the sweep says how far
  });
});

describe('frustumCorners / frustumSegments', () => {
  // A left-handed camera frame as the closed form gives it (θ = 0.4, φ = 1.0): U ∧ V = −N.
  const theta = 0.4, phi = 1.0;
  const U: Vec3 = [-Math.sin(theta), Math.cos(theta), 0];
  const V: Vec3 = [-Math.cos(phi) * Math.cos(theta), -Math.cos(phi) * Math.sin(theta), Math.sin(phi)];
  const N: Vec3 = [-Math.sin(phi) * Math.cos(theta), -Math.sin(phi) * Math.sin(theta), -Math.cos(phi)];
  const eye = scale(N, -6);

  it('is left-handed, as the slide frame is', () => {
    expect(cross(U, V)).toBeCloseToArray(scale(N, -1), 1e-15);
  });

  it("has its corners on the corners of three.js's NDC cube (same fov, aspect, near, far)", () => {
    const fovY = (50 * Math.PI) / 180, aspect = 1.6, near = 0.5, far = 9;
    const corners = frustumCorners(eye, U, V, N, fovY, aspect, near, far)!;
    const camera = new PerspectiveCamera(50, aspect, near, far);
    expect(setCameraFromFrame(camera, eye, U, V, N)).toBe(true);
    const ndc = (p: Vec3): number[] => new Vector3(...p).project(camera).toArray();
    const square = [[-1, -1], [1, -1], [1, 1], [-1, 1]]; // bottom-left, bottom-right, top-right, top-left
    corners.near.forEach((p, k) => expect(ndc(p)).toBeCloseToArray([...square[k]!, -1], 1e-9));
    corners.far.forEach((p, k) => expect(ndc(p)).toBeCloseToArray([...square[k]!, 1], 1e-9));
  });

  it('draws 15 segments: 4 edges from the eye, two rectangles, an up triangle above the far top edge', () => {
    const corners = frustumCorners(eye, U, V, N, 0.8, 1, 1, 4)!;
    const s = frustumSegments(corners);
    expect(s).toHaveLength(30);
    for (let k = 0; k < 4; k++) {
      expect(s[2 * k]).toEqual(eye);
      expect(s[2 * k + 1]).toEqual(corners.far[k]);
    }
    const tip = s[27]!; // right -> tip
    const topMid = scale(add(corners.far[2], corners.far[3]), 0.5);
    expect(dot(sub(tip, topMid), V)).toBeGreaterThan(0); // points up, along V
  });

  it('is null when there is no frustum', () => {
    expect(frustumCorners(eye, U, V, [0, 0, 0], 0.8, 1, 1, 4)).toBeNull();
    expect(frustumCorners(eye, U, V, N, 0, 1, 1, 4)).toBeNull();
    expect(frustumCorners(eye, U, V, N, Math.PI, 1, 1, 4)).toBeNull();
    expect(frustumCorners(eye, U, V, N, 0.8, 0, 1, 4)).toBeNull();
    expect(frustumCorners(eye, U, V, N, 0.8, 1, 4, 4)).toBeNull();
    expect(frustumCorners(eye, U, V, N, 0.8, 1, -1, 4)).toBeNull();
    expect(frustumCorners(eye, U, V, N, 0.8, 1, 0, 4)?.near[0]).toEqual(eye); // near 0: collapsed on the eye
  });
});

describe('flatten', () => {
  it('lays points out as x0, y0, z0, x1, … into a given buffer', () => {
    const out = new Float32Array(9).fill(7);
    expect(flatten([[1, 2, 3], [4, 5, 6]], out)).toBe(out);
    expect(Array.from(out)).toEqual([1, 2, 3, 4, 5, 6, 7, 7, 7]);
  });
});
