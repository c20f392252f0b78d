// The pure parts of dragging a lattice's handles (src/three/geometry.ts): where a pointer's ray
// meets the line or plane a drag constraint allows, checked against three.js's own Ray
// (Line3.closestPointToPoint, Ray.intersectPlane); and the dense meshes of the
// lattice lessons: their counts, unit normals, and triangles facing outwards.
import fc from 'fast-check';
import { Line3, Plane, Ray, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../../src/math/types';
import { cross, dot, length, normalize, sub } from '../../../src/math/vec3';
import {
  constrainedHit, constraintAxis, constraintNormal, DRAG_CONSTRAINTS, lineNearestToRay, rayPlaneHit, subdividedBox, subdividedCylinder, type TriangleMesh,
} from '../../../src/three/geometry';

const coord = fc.double({ min: -5, max: 5, noNaN: true });
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const dir: fc.Arbitrary<Vec3> = vec.filter((v) => length(v) > 0.2);

describe('drag constraints', () => {
  it('name an axis or a plane, each unit, the plane of `view` facing the camera', () => {
    expect(DRAG_CONSTRAINTS.map((c) => constraintAxis(c))).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, 1], null, null, null, null]);
    expect(DRAG_CONSTRAINTS.map((c) => constraintNormal(c, [0, 0, -2]))).toEqual([null, null, null, [0, 0, 1], [1, 0, 0], [0, 1, 0], [0, 0, -1]]);
    expect(constraintNormal('view', [0, 0, 0])).toBeNull();
  });

  it('rayPlaneHit is three.js Ray.intersectPlane (null when parallel or behind)', () => {
    fc.assert(
      fc.property(vec, dir, vec, dir, (o, d, p, n) => {
        const ours = rayPlaneHit(o, d, p, n);
        const nn = normalize(n)!, dd = normalize(d)!;
        if (Math.abs(dot(nn, dd)) < 1e-2) return; // grazing rays: ours refuses below 1e-3, three.js does not
        const ref = new Ray(new Vector3(...o), new Vector3(...dd)).intersectPlane(new Plane().setFromNormalAndCoplanarPoint(new Vector3(...nn), new Vector3(...p)), new Vector3());
        if (ref === null) expect(ours).toBeNull();
        else expect(ours).toBeCloseToArray(ref.toArray(), { rel: 1e-9 });
      }),
    );
    expect(rayPlaneHit([0, 0, 1], [1, 0, 0], [0, 0, 0], [0, 0, 1])).toBeNull();
  });

  it('lineNearestToRay: the line point whose segment to the ray is perpendicular to both', () => {
    fc.assert(
      fc.property(vec, dir, vec, dir, (p, a, o, d) => {
        const s = length(cross(normalize(a)!, normalize(d)!));
        if (s < 1e-2) return;
        const q = lineNearestToRay(p, a, o, d)!;
        expect(length(cross(sub(q, p), a))).toBeLessThan(1e-9 * (1 + length(sub(q, p)))); // on the line
        // the ray's line's nearest point to q, by three.js; the segment between them is perpendicular to the line
        const onRay = new Line3(new Vector3(...o), new Vector3(...o).add(new Vector3(...d))).closestPointToPoint(new Vector3(...q), false, new Vector3());
        const gap = sub(onRay.toArray() as unknown as Vec3, q);
        expect(Math.abs(dot(gap, normalize(a)!))).toBeLessThan(1e-7 * (1 + length(sub(q, o))));
      }),
    );
    expect(lineNearestToRay([0, 0, 0], [1, 0, 0], [0, 5, 0], [2, 0, 0])).toBeNull();
  });

  it('a drag moves the point only along its axis or in its plane', () => {
    fc.assert(
      fc.property(fc.constantFrom(...DRAG_CONSTRAINTS), vec, vec, dir, dir, (c, through, o, d1, d2) => {
        const view: Vec3 = [0.3, -1, -0.4];
        const a = constrainedHit(c, through, o, d1, view), b = constrainedHit(c, through, o, d2, view);
        if (!a || !b) return;
        const move = sub(b, a);
        const axis = constraintAxis(c);
        if (axis) expect(length(cross(move, axis))).toBeLessThan(1e-9 * (1 + length(move)));
        else expect(Math.abs(dot(move, constraintNormal(c, view)!))).toBeLessThan(1e-9 * (1 + length(move)));
      }),
    );
  });
});

/** Every triangle's geometric normal (by the winding) agrees with its vertices' normals, and the normals are unit. */
function checkMesh(mesh: TriangleMesh): void {
  const { positions: P, normals: N, indices: I } = mesh;
  const at = (a: Float32Array, v: number): Vec3 => [a[3 * v]!, a[3 * v + 1]!, a[3 * v + 2]!];
  for (let v = 0; v < P.length / 3; v++) expect(Math.abs(length(at(N, v)) - 1)).toBeLessThan(1e-6);
  let wrong = 0;
  for (let t = 0; t < I.length; t += 3) {
    const a = at(P, I[t]!), b = at(P, I[t + 1]!), c = at(P, I[t + 2]!);
    const face = cross(sub(b, a), sub(c, a));
    if (!(length(face) > 0)) wrong++;
    else if (dot(face, at(N, I[t]!)) <= 0) wrong++;
  }
  expect(wrong).toBe(0);
  expect(Math.max(...I)).toBeLessThan(P.length / 3);
}

describe('dense meshes', () => {
  it('subdividedBox: 6(d + 1)² vertices on the box, triangles facing out; d = 129 passes 100k', () => {
    const box = subdividedBox([-1, -2, 0], [1, 2, 3], 4);
    expect(box.positions.length / 3).toBe(6 * 25);
    expect(box.indices.length).toBe(6 * 16 * 6);
    checkMesh(box);
    for (let q = 0; q < box.positions.length; q += 3) {
      const [x, y, z] = [box.positions[q]!, box.positions[q + 1]!, box.positions[q + 2]!];
      expect(Math.abs(x) === 1 || Math.abs(y) === 2 || z === 0 || z === 3).toBe(true);
    }
    expect(subdividedBox([0, 0, 0], [1, 1, 1], 129).positions.length / 3).toBeGreaterThanOrEqual(100_000);
    expect(() => subdividedBox([0, 0, 0], [1, 1, 1], 0)).toThrow(RangeError);
  });

  it('subdividedCylinder: its vertex count, on the cylinder, triangles facing out', () => {
    const c = subdividedCylinder(0.5, -1, 2, 12, 5, 3);
    expect(c.positions.length / 3).toBe(13 * 6 + 2 * (1 + 3 * 12));
    checkMesh(c);
    for (let q = 0; q < c.positions.length; q += 3) {
      const r = Math.hypot(c.positions[q]!, c.positions[q + 1]!), z = c.positions[q + 2]!;
      expect(Math.abs(r - 0.5) < 1e-6 || Math.abs(z + 1) < 1e-6 || Math.abs(z - 1) < 1e-6).toBe(true);
    }
    expect(() => subdividedCylinder(1, 0, 1, 2, 1, 1)).toThrow(RangeError);
  });
});
