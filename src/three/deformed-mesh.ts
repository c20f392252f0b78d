/**
 * A mesh deformed by a lattice (FFD, EFFD), kept in the scene (the worker): its rest positions
 * and normals stay as they were built, and each update writes the deformed ones into the GPU
 * buffers in place. Two ways to update:
 * - `full(deform)`: the whole deformation again (a new lattice, a new degree, a preset);
 * - `beginDrag(prepare)`, then `drag(Δ)` per frame: one control point (or one merged handle)
 *   moves by Δ. The deformation is linear in the control points, so the mesh is the drag-start
 *   mesh plus each vertex's weight times Δ (ffd.ts `applyControlPointDelta`), and the normals are
 *   N₀ + U∧Δ from a basis computed once (`applyControlPointDeltaNormals`): the point's weights
 *   and basis are computed once, when the drag starts.
 * Each returns the time it took (ms, performance.now), for the page's status line
 * (SceneContext.reportUpdateTime).
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Mesh, MeshStandardMaterial, type Material } from 'three';
import { applyControlPointDelta, applyControlPointDeltaNormals, NORMAL_BASIS_STRIDE } from '../math/ffd';
import type { Vec3 } from '../math/types';
import type { TriangleMesh } from './geometry';
import type { Helper } from './helper';

/** Writes the deformed positions and unit normals of the rest mesh (srcP, srcN) into outP, outN. */
export type DeformMesh = (srcP: Float32Array, srcN: Float32Array, outP: Float32Array, outN: Float32Array) => void;
/** Fills one control point's weight per vertex (weights) and its normal basis, 6 floats per vertex (basis), for the rest mesh. */
export type PrepareDrag = (srcP: Float32Array, srcN: Float32Array, weights: Float32Array, basis: Float32Array) => void;

export interface DeformedMesh extends Helper<Mesh<BufferGeometry, Material>> {
  /** The rest mesh (do not change it). */
  readonly rest: TriangleMesh;
  readonly vertexCount: number;
  /** Deform the whole mesh again; returns the time taken (ms). Ends a drag in progress. */
  full(deform: DeformMesh): number;
  /** Start dragging one point: its weights and normal basis, from the mesh as it is now; returns the time taken (ms). */
  beginDrag(prepare: PrepareDrag): number;
  /** The dragged point is Δ from where it was at beginDrag; returns the time taken (ms). */
  drag(delta: Vec3): number;
  /** The drag is over (the mesh stays as the last `drag` left it). */
  endDrag(): void;
  readonly dragging: boolean;
}

const now = () => performance.now();

/**
 * The deformable mesh of a lattice lesson, shaded with the normals its deformation gives.
 * @param rest the undeformed mesh (geometry.ts's `subdividedBox`, `subdividedCylinder`, or any).
 * @param material default a lit, double-sided clay.
 */
export function createDeformedMesh(rest: TriangleMesh, material: Material = new MeshStandardMaterial({ color: '#d9a066', roughness: 0.55, metalness: 0.05, side: DoubleSide })): DeformedMesh {
  const count = rest.positions.length / 3;
  const positions = new Float32Array(rest.positions);
  const normals = new Float32Array(rest.normals);
  const geometry = new BufferGeometry();
  const position = new BufferAttribute(positions, 3);
  const normal = new BufferAttribute(normals, 3);
  geometry.setAttribute('position', position);
  geometry.setAttribute('normal', normal);
  geometry.setIndex(new BufferAttribute(rest.indices, 1));
  const mesh = new Mesh(geometry, material);
  // the deformed mesh moves every frame of a drag: no bounding sphere to recompute over 100k vertices
  mesh.frustumCulled = false;
  // the drag's state: the positions at drag start, the point's weights and normal basis (made once, reused)
  let base: Float32Array | null = null;
  let weights: Float32Array | null = null;
  let basis: Float32Array | null = null;
  let dragging = false;

  const uploaded = () => {
    position.needsUpdate = true;
    normal.needsUpdate = true;
  };

  return {
    object: mesh,
    rest,
    vertexCount: count,
    get dragging() {
      return dragging;
    },
    full(deform) {
      dragging = false;
      const t0 = now();
      deform(rest.positions, rest.normals, positions, normals);
      uploaded();
      return now() - t0;
    },
    beginDrag(prepare) {
      const t0 = now();
      base ??= new Float32Array(count * 3);
      weights ??= new Float32Array(count);
      basis ??= new Float32Array(count * NORMAL_BASIS_STRIDE);
      base.set(positions);
      prepare(rest.positions, rest.normals, weights, basis);
      dragging = true;
      return now() - t0;
    },
    drag(delta) {
      if (!dragging || !base || !weights || !basis) return 0;
      const t0 = now();
      applyControlPointDelta(base, weights, delta, positions);
      applyControlPointDeltaNormals(basis, delta, normals);
      uploaded();
      return now() - t0;
    },
    endDrag() {
      dragging = false;
    },
    setVisible: (v) => void (mesh.visible = v),
    dispose() {
      geometry.dispose();
      material.dispose();
    },
  };
}
