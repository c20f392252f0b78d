/**
 * The EFFD lesson's 3D view: one canvas, two views side by side seen by the same orbiting camera
 * (src/three/viewport.ts splitRect), as in the barr lesson:
 * - left, the object deformed by EFFD inside its cylindrical lattice (rings, spokes and uprights
 *   through the moved control points; the selected point and its twins highlighted);
 * - right, the same object deformed by the 4 × 4 × 4 box lattice given the same moves
 *   (model.ts `boxMoves`), with that lattice.
 * The meshes live here (in the worker): the model carries only the handles' moves. One handle
 * moved since the last update (a drag) takes the fast path: its weights once, then a
 * multiply-add per vertex (src/math/effd.ts handleWeights, ffd.ts applyControlPointDelta); any
 * other change evaluates the whole sum again.
 */
import {
  BufferAttribute, BufferGeometry, DirectionalLight, FrontSide, LineBasicMaterial, LineSegments, Mesh, MeshStandardMaterial, type Object3D,
} from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import { createGroundGrid, createLights, createPointMarker } from '../../src/three/helpers';
import { splitRect, type View } from '../../src/three/viewport';
import {
  deformPositionsAndNormalsCylindrical, deformPositionsAndNormalsCylindricalMoves, handleNormalBasis, handleNormalBasisMoves, handleOf,
  handleWeights, type CylindricalLattice,
} from '../../src/math/effd';
import { applyControlPointDelta, applyControlPointDeltaNormals, deformPositionsAndNormals, NORMAL_BASIS_STRIDE } from '../../src/math/ffd';
import type { Vec3 } from '../../src/math/types';
import { BOX_DEGREE, BOX_REST, L, lattices, M, movedBox, N, REST } from './model';
import { restObject, type MeshDensity, type ObjectKind } from './mesh';
import type { EffdModel } from './lesson';

const EFFD_COLOR = '#1d4ed8';
const BOX_COLOR = '#9a3412';
const OBJECT_COLOR = '#e9dcc0';
const STEP = { seam: 1, axis: 2 } as const;

const CAPTIONS: Record<Lang, { effd: string; box: string }> = {
  fr: { effd: 'EFFD : grille cylindrique', box: 'FFD : grille en boîte 4 × 4 × 4' },
  en: { effd: 'EFFD: cylindrical lattice', box: 'FFD: 4 × 4 × 4 box lattice' },
};

/** A deformable copy of a rest object: its buffers, its geometry, and what it was last deformed by. */
interface Deformable {
  readonly rest: { positions: Float32Array; normals: Float32Array };
  readonly position: BufferAttribute;
  readonly normal: BufferAttribute;
  readonly geometry: BufferGeometry;
}

function deformable(rest: { positions: Float32Array; normals: Float32Array; indices: Uint32Array }): Deformable {
  const position = new BufferAttribute(Float32Array.from(rest.positions), 3);
  const normal = new BufferAttribute(Float32Array.from(rest.normals), 3);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', position);
  geometry.setAttribute('normal', normal);
  geometry.setIndex(new BufferAttribute(rest.indices, 1));
  return { rest, position, normal, geometry };
}

// The cylindrical lattice's lines: rings (j ≥ 1, each level), spokes (each angle and level) and
// uprights (each angle and distance), as pairs of node indices (i, j, k) → flat (i(m+1)+j)(n+1)+k.
function cylindricalEdges(): number[] {
  const node = (i: number, j: number, k: number) => (i * (M + 1) + j) * (N + 1) + k;
  const e: number[] = [];
  for (let k = 0; k <= N; k++) for (let j = 1; j <= M; j++) for (let i = 0; i < L; i++) e.push(node(i, j, k), node(i + 1, j, k));
  for (let k = 0; k <= N; k++) for (let i = 0; i < L; i++) for (let j = 0; j < M; j++) e.push(node(i, j, k), node(i, j + 1, k));
  for (let i = 0; i < L; i++) for (let j = 0; j <= M; j++) for (let k = 0; k < N; k++) e.push(node(i, j, k), node(i, j, k + 1));
  return e;
}

function boxEdges(): number[] {
  const d = BOX_DEGREE;
  const node = (i: number, j: number, k: number) => (i * (d + 1) + j) * (d + 1) + k;
  const e: number[] = [];
  for (let i = 0; i <= d; i++) for (let j = 0; j <= d; j++) for (let k = 0; k <= d; k++) {
    if (i < d) e.push(node(i, j, k), node(i + 1, j, k));
    if (j < d) e.push(node(i, j, k), node(i, j + 1, k));
    if (k < d) e.push(node(i, j, k), node(i, j, k + 1));
  }
  return e;
}

/** Lines between the points of a flat x, y, z array, rewritten when the points move. */
function latticeLines(pointCount: number, edges: number[], color: string) {
  const position = new BufferAttribute(new Float32Array(pointCount * 3), 3);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', position);
  geometry.setIndex(edges);
  const lines = new LineSegments(geometry, new LineBasicMaterial({ color, transparent: true, opacity: 0.7 }));
  return {
    object: lines,
    set(points: ArrayLike<number>) {
      (position.array as Float32Array).set(points);
      position.needsUpdate = true;
      geometry.computeBoundingSphere();
    },
  };
}

export const createScene = defineScene<EffdModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  viewport.setHome([3.9, -4.6, 3.6], [0, 0, 0.9]);

  const material = new MeshStandardMaterial({
    color: OBJECT_COLOR, side: FrontSide, roughness: 0.5, metalness: 0.05, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  });
  const effdMesh = new Mesh(new BufferGeometry(), material);
  const boxMesh = new Mesh(new BufferGeometry(), material);
  const grid = createGroundGrid({ size: 6, divisions: 12 });
  const lights = createLights();
  const side = new DirectionalLight('#ffffff', 0.9);
  side.position.set(-3, -5, 2);
  lights.object.add(side);
  const cylLines = latticeLines(REST.points.length / 3, cylindricalEdges(), EFFD_COLOR);
  const boxLines = latticeLines(BOX_REST.points.length / 3, boxEdges(), BOX_COLOR);
  const probeEffd = createPointMarker({ color: '#14213d', radius: 0.05 });
  const probeBox = createPointMarker({ color: '#14213d', radius: 0.05 });
  scene.add(effdMesh, boxMesh, cylLines.object, boxLines.object);
  for (const o of [grid, lights, probeEffd, probeBox]) scene.add(o.object);

  const effdOnly: Object3D[] = [effdMesh, cylLines.object, probeEffd.object];
  const boxOnly: Object3D[] = [boxMesh, boxLines.object, probeBox.object];
  const views: View[] = [
    { camera: viewport.camera, rect: splitRect(0), hide: boxOnly },
    { camera: viewport.camera, rect: splitRect(1), hide: effdOnly },
  ];
  viewport.setViews(views);

  const setLang = (lang: Lang) => {
    ctx.caption('effd', { text: CAPTIONS[lang].effd, className: 'effd-caption effd-caption--effd' });
    ctx.caption('box', { text: CAPTIONS[lang].box, className: 'effd-caption effd-caption--box' });
  };
  setLang(ctx.lang);

  // ---- the meshes and what they were last deformed by
  let shape: { object: ObjectKind; mesh: MeshDensity; sum: EffdModel['sum'] } | null = null;
  let effd: Deformable | null = null;
  let box: Deformable | null = null;
  let shown: Float64Array | null = null; // the handle moves the EFFD mesh shows
  let drag: { h: number; from: Float64Array; weights: Float32Array; base: Float32Array; basis: Float32Array } | null = null;

  const full = (model: EffdModel, l: { moves: CylindricalLattice; moved: CylindricalLattice }) => {
    const d = effd!;
    const pos = d.position.array as Float32Array, nrm = d.normal.array as Float32Array;
    if (model.sum === 'moves') deformPositionsAndNormalsCylindricalMoves(l.moves, d.rest.positions, d.rest.normals, pos, nrm);
    else deformPositionsAndNormalsCylindrical(l.moved, d.rest.positions, d.rest.normals, pos, nrm);
    drag = null;
  };

  // One handle moved since the last update: the drag path (weights and normal basis once per handle).
  const incremental = (model: EffdModel, l: { moves: CylindricalLattice; moved: CylindricalLattice }, h: number, now: Float64Array) => {
    const d = effd!;
    const pos = d.position.array as Float32Array, nrm = d.normal.array as Float32Array;
    if (drag === null || drag.h !== h) {
      const count = d.rest.positions.length / 3;
      const weights = drag?.weights.length === count ? drag.weights : new Float32Array(count);
      const basis = drag?.basis.length === count * NORMAL_BASIS_STRIDE ? drag.basis : new Float32Array(count * NORMAL_BASIS_STRIDE);
      // the lattice the mesh shows now (before this update's move of h) is where the drag starts
      const before = lattices(shown!);
      handleWeights(REST, d.rest.positions, h, weights);
      if (model.sum === 'moves') handleNormalBasisMoves(before.moves, d.rest.positions, d.rest.normals, h, basis);
      else handleNormalBasis(before.moved, d.rest.positions, d.rest.normals, h, basis);
      drag = { h, from: Float64Array.from(shown!.subarray(3 * h, 3 * h + 3)), weights, base: Float32Array.from(pos), basis };
    }
    const delta: Vec3 = [now[3 * h]! - drag.from[0]!, now[3 * h + 1]! - drag.from[1]!, now[3 * h + 2]! - drag.from[2]!];
    applyControlPointDelta(drag.base, drag.weights, delta, pos);
    applyControlPointDeltaNormals(drag.basis, delta, nrm);
    void l;
  };

  const updateEffdMesh = (model: EffdModel): number => {
    const now = Float64Array.from(model.handleMoves);
    const l = lattices(now);
    if (shape === null || shape.object !== model.object || shape.mesh !== model.mesh || shape.sum !== model.sum) {
      const rebuilt = shape === null || shape.object !== model.object || shape.mesh !== model.mesh;
      if (rebuilt) {
        effd?.geometry.dispose();
        effd = deformable(restObject(model.object, model.mesh));
        effdMesh.geometry = effd.geometry;
      }
      if (shape === null || shape.object !== model.object) {
        box?.geometry.dispose();
        box = deformable(restObject(model.object, 'default'));
        boxMesh.geometry = box.geometry;
      }
      shape = { object: model.object, mesh: model.mesh, sum: model.sum };
      full(model, l);
    } else {
      const changed: number[] = [];
      for (let h = 0; h < now.length / 3; h++) {
        if (now[3 * h] !== shown![3 * h] || now[3 * h + 1] !== shown![3 * h + 1] || now[3 * h + 2] !== shown![3 * h + 2]) changed.push(h);
      }
      if (changed.length === 0) return -1;
      if (changed.length === 1) incremental(model, l, changed[0]!, now);
      else full(model, l);
    }
    shown = now;
    effd!.position.needsUpdate = true;
    effd!.normal.needsUpdate = true;
    effd!.geometry.computeBoundingSphere();
    cylLines.set(l.moved.points);
    return effd!.rest.positions.length / 3;
  };

  const updateBoxMesh = (model: EffdModel) => {
    const lattice = movedBox(model.boxMoves);
    const b = box!;
    deformPositionsAndNormals(lattice, b.rest.positions, b.rest.normals, b.position.array as Float32Array, b.normal.array as Float32Array);
    b.position.needsUpdate = true;
    b.normal.needsUpdate = true;
    b.geometry.computeBoundingSphere();
    boxLines.set(lattice.points);
  };

  let lastBox: readonly number[] | null = null;
  let lastObject: ObjectKind | null = null;

  return {
    update(model, step) {
      const t0 = performance.now();
      const vertices = updateEffdMesh(model);
      const ms = performance.now() - t0;
      if (vertices > 0) ctx.caption('timing', { text: `${ms.toFixed(1)} ms · ${vertices}`, className: 'effd-caption effd-caption--timing' });
      if (lastBox === null || lastObject !== model.object || lastBox.some((x, q) => x !== model.boxMoves[q])) {
        updateBoxMesh(model);
        lastBox = model.boxMoves;
        lastObject = model.object;
      }
      probeEffd.setPosition(model.Xdef);
      probeBox.setPosition(model.Xbox);
      void step;
      void STEP;
      void handleOf;
      viewport.requestRender();
    },
    setLang,
    dispose() {
      for (const id of ['effd', 'box', 'timing']) ctx.caption(id, null);
    },
  };
});
