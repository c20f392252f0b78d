// The deformed mesh of the lattice lessons (src/three/deformed-mesh.ts): the drag path (weights
// and normal basis once, then Δ per frame) gives what a full deformation of the moved lattice
// gives (ffd.ts deformPositionsAndNormals, the reference); and the lattice handles keep their
// selection and twins as they are redrawn.
import { describe, expect, it } from 'vitest';
import {
  controlPoint, controlPointNormalBasis, controlPointWeights, createLattice, deformPositionsAndNormals, setControlPoint,
} from '../../../src/math/ffd';
import { createDeformedMesh } from '../../../src/three/deformed-mesh';
import { subdividedBox } from '../../../src/three/geometry';
import { createLatticeHandles } from '../../../src/three/lattice';

describe('createDeformedMesh', () => {
  it('a drag of one control point ends where a full deformation of the moved lattice does', () => {
    const rest = subdividedBox([0.1, 0.1, 0.1], [0.9, 0.9, 0.9], 6);
    let lattice = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 2, 3);
    lattice = setControlPoint(lattice, 1, 1, 2, [0.4, 0.7, 0.5]); // a lattice already deformed before the drag
    const mesh = createDeformedMesh(rest);
    const full = (l: typeof lattice) => (sp: Float32Array, sn: Float32Array, op: Float32Array, on: Float32Array) => void deformPositionsAndNormals(l, sp, sn, op, on);
    expect(mesh.full(full(lattice))).toBeGreaterThanOrEqual(0);
    const [i, j, k] = [2, 1, 3];
    const start = controlPoint(lattice, i, j, k);
    mesh.beginDrag((sp, sn, w, b) => {
      controlPointWeights(lattice, sp, i, j, k, w);
      controlPointNormalBasis(lattice, sp, sn, i, j, k, b);
    });
    expect(mesh.dragging).toBe(true);
    mesh.drag([0.05, 0, 0]); // an intermediate frame: the last one counts
    const delta = [0.1, -0.2, 0.3] as const;
    mesh.drag(delta);
    const moved = setControlPoint(lattice, i, j, k, [start[0] + delta[0], start[1] + delta[1], start[2] + delta[2]]);
    const refP = new Float32Array(rest.positions.length), refN = new Float32Array(rest.normals.length);
    deformPositionsAndNormals(moved, rest.positions, rest.normals, refP, refN);
    const geometry = mesh.object.geometry;
    expect(geometry.getAttribute('position').array).toBeCloseToArray(refP, 1e-5);
    expect(geometry.getAttribute('normal').array).toBeCloseToArray(refN, 1e-4);
    expect(rest.positions).toEqual(subdividedBox([0.1, 0.1, 0.1], [0.9, 0.9, 0.9], 6).positions); // the rest mesh is untouched
    mesh.endDrag();
    expect(mesh.drag([1, 1, 1])).toBe(0); // no drag: nothing moves
    expect(geometry.getAttribute('position').array).toBeCloseToArray(refP, 1e-5);
  });
});

describe('createLatticeHandles', () => {
  it('draws the handles given, keeps the selection, moves one handle', () => {
    const h = createLatticeHandles();
    h.set([0, 0, 0, 1, 0, 0, 1, 1, 0], [0, 1, 1, 2]);
    expect(h.count).toBe(3);
    h.select(1, [2, 1]);
    h.set([0, 0, 0, 2, 0, 0, 2, 2, 0], [0, 1, 1, 2]);
    expect(h.selected).toBe(1);
    expect(h.position(1)).toEqual([2, 0, 0]);
    h.move(2, [3, 3, 3]);
    expect(h.position(2)).toEqual([3, 3, 3]);
    h.set([0, 0, 0], []);
    expect([h.count, h.selected]).toEqual([1, null]); // the selected handle is gone
    h.dispose();
  });
});
