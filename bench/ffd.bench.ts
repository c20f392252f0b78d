/**
 * Deformation throughput on a 100k-vertex mesh (budget, DESIGN.md "Budgets": dragging one control
 * point of a 100k-vertex mesh keeps 60 updates per second on a 2-core machine without a GPU, so
 * the per-frame drag update must stay well under 16 ms).
 *
 *   npx vitest bench --run --project unit bench/ffd.bench.ts
 *
 * Vitest prints the mean time per call (ms). What each case is:
 * - deformPositions, perturbed 4×4×4 lattice: the full triple Bernstein sum per vertex (what runs
 *   when the lattice changes in a way the drag path cannot express: degree change, reset, load);
 * - deformPositions, rest lattice: the identity short cut (a copy);
 * - controlPointWeights: once per drag start;
 * - applyControlPointDelta: once per drag frame (THE budgeted path);
 * - deformNormals / deformPositionsAndNormals: the normals from the Jacobian, N = J̃ n normalised
 *   (alone, and in one pass with the positions);
 * - deformPositionsCylindrical: EFFD, an 8×3×4 cylindrical lattice with perturbed handles, and its
 *   normals (deformNormalsCylindrical, deformPositionsAndNormalsCylindrical);
 * - handleWeights: once per EFFD drag start (the EFFD drag frame is applyControlPointDelta again);
 * - controlPointNormalBasis / handleNormalBasis: once per drag start, for the normals; then
 *   applyControlPointDeltaNormals per drag frame;
 * - the FFD lesson's path, as its scene runs it (src/three/deformed-mesh.ts): the dense teapot
 *   (103,968 vertices) in the lesson's 4×4×4 lattice with the twist preset: a full update
 *   (positions and normals), a drag start (weights and normal basis of one point), and one drag
 *   frame (positions and normals by Δ).
 * - the drag start with a workspace (createFfdWorkspace, createEffdWorkspace: the caller's
 *   per-vertex tables, src/math/kernels/vertex-tables.ts), in the three states a scene meets:
 *   "after a drag" (the lattice differs from the one of the previous drag start by the node that
 *   drag moved: the case of every drag but the first), "after a preset" (every node moved: the
 *   partials made afresh from the tables) and "first drag" (a new workspace: tables and partials
 *   made). Each case alternates two lattices so that every call meets the state it names.
 *
 * Times are the CPU time of the process (process.cpuUsage, user + system, 1 µs resolution), not
 * wall time: on the shared 2-core machine the other agents' load preempts the benchmark and
 * inflates wall time 2–5×, but not this process's CPU time. (On an idle machine the two agree,
 * since the loops are single-threaded; GC and JIT threads, counted here, are idle in steady state.)
 */
import { bench, describe } from 'vitest';
import {
  applyControlPointDelta,
  applyControlPointDeltaNormals,
  controlPoint,
  controlPointNormalBasis,
  controlPointWeights,
  createFfdWorkspace,
  createLattice,
  deformNormals,
  deformPositions,
  deformPositionsAndNormals,
  setControlPoint,
  type FfdWorkspace,
  type Lattice,
} from '../src/math/ffd';
import {
  createCylindricalLattice,
  deformNormalsCylindrical,
  deformPositionsAndNormalsCylindrical,
  deformPositionsCylindrical,
  handleNormalBasis,
  createEffdWorkspace,
  handleOf,
  handleWeights,
  moveHandle,
  handlePosition,
  withHandles,
} from '../src/math/effd';
import { createDeformedMesh } from '../src/three/deformed-mesh';
import { teapotMesh } from '../src/three/teapot';
import { buildLattice, DEFAULT_FRAME, presetMoves, TEAPOT_SIZE } from '../lessons/ffd/lattice';
import { prng } from './prng';

const VERTICES = 100_000;

/** tinybench's clock, in ms: this process's CPU time (see the header). */
function cpuNow(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}
const cpuTime = { now: cpuNow };


const rnd = prng(20261213);
const mesh = new Float32Array(VERTICES * 3);
for (let q = 0; q < mesh.length; q++) mesh[q] = rnd(); // random points in the unit cube

const rest = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3);
let perturbed: Lattice = rest;
for (let i = 0; i <= 3; i++)
  for (let j = 0; j <= 3; j++)
    for (let k = 0; k <= 3; k++) {
      const p = controlPoint(rest, i, j, k);
      perturbed = setControlPoint(perturbed, i, j, k, [p[0] + 0.15 * (rnd() - 0.5), p[1] + 0.15 * (rnd() - 0.5), p[2] + 0.15 * (rnd() - 0.5)]);
    }

// unit normals in random directions (every vertex pays the same work whatever its normal)
const normals = new Float32Array(mesh.length);
for (let q = 0; q < normals.length; q += 3) {
  const x = rnd() - 0.5, y = rnd() - 0.5, z = rnd() - 0.5, len = Math.hypot(x, y, z) || 1;
  normals[q] = x / len;
  normals[q + 1] = y / len;
  normals[q + 2] = z / len;
}

const out = new Float32Array(mesh.length);
const outNormals = new Float32Array(mesh.length);
const base = new Float32Array(mesh.length);
deformPositions(perturbed, mesh, base);
const weights = new Float32Array(VERTICES);
controlPointWeights(perturbed, mesh, 1, 2, 1, weights);
let frame = 0;

const cylinderRest = createCylindricalLattice([0.5, 0.5, 0], 0.75, 1, 8, 2, 3);
const cylinder = withHandles(cylinderRest, cylinderRest.handles.map((x) => x + 0.1 * (rnd() - 0.5)));
const cylinderBase = new Float32Array(mesh.length);
deformPositionsCylindrical(cylinder, mesh, cylinderBase);
const rimWeights = new Float32Array(VERTICES);
handleWeights(cylinder, mesh, handleOf(cylinder, 3, 2, 1), rimWeights);
const normalBasis = new Float32Array(VERTICES * 6);

describe('FFD on 100k vertices, 4×4×4 lattice (l = m = n = 3)', () => {
  bench('deformPositions, perturbed lattice (full sum)', () => {
    deformPositions(perturbed, mesh, out);
  }, cpuTime);
  bench('deformNormals, perturbed lattice', () => {
    deformNormals(perturbed, mesh, normals, outNormals);
  }, cpuTime);
  bench('deformPositionsAndNormals, perturbed lattice (one pass)', () => {
    deformPositionsAndNormals(perturbed, mesh, normals, out, outNormals);
  }, cpuTime);
  bench('deformPositions, rest lattice (identity short cut)', () => {
    deformPositions(rest, mesh, out);
  }, cpuTime);
  bench('controlPointWeights (drag start)', () => {
    controlPointWeights(perturbed, mesh, 1, 2, 1, weights);
  }, cpuTime);
  bench('applyControlPointDelta (one drag frame)', () => {
    frame++;
    applyControlPointDelta(base, weights, [0.01 * Math.sin(frame), 0.02, -0.01], out);
  }, cpuTime);
  bench('controlPointNormalBasis (drag start, normals)', () => {
    controlPointNormalBasis(perturbed, mesh, normals, 1, 2, 1, normalBasis);
  }, cpuTime);
  bench('applyControlPointDeltaNormals (one drag frame, normals)', () => {
    frame++;
    applyControlPointDeltaNormals(normalBasis, [0.01 * Math.sin(frame), 0.02, -0.01], outNormals);
  }, cpuTime);
});

// Two lattices a drag apart (node (1, 2, 1) moved), and one with every node moved (a preset).
const dragged = setControlPoint(perturbed, 1, 2, 1, [0.4, 0.7, 0.35]);
const preset = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3);
for (let q = 0; q < preset.points.length; q++) preset.points[q] = perturbed.points[q]! + 0.01 * Math.sin(q);
const ffdWorkspace = createFfdWorkspace();
let flip = 0;
const ffdDragStart = (lattice: Lattice, ws: FfdWorkspace | undefined) => {
  controlPointWeights(lattice, mesh, 1, 2, 1, weights, ws);
  controlPointNormalBasis(lattice, mesh, normals, 1, 2, 1, normalBasis, ws);
};

describe('FFD drag start on 100k vertices, 4×4×4 lattice: weights and normal basis of one point', () => {
  bench('without a workspace (controlPointWeights + controlPointNormalBasis, from scratch)', () => {
    ffdDragStart(perturbed, undefined);
  }, cpuTime);
  bench('workspace, after a drag (one node moved since the last drag start)', () => {
    ffdDragStart(++flip % 2 === 0 ? perturbed : dragged, ffdWorkspace);
  }, cpuTime);
  bench('workspace, after a preset without a full pass in between (every node moved: partials afresh)', () => {
    ffdDragStart(++flip % 2 === 0 ? perturbed : preset, ffdWorkspace);
  }, cpuTime);
  bench('workspace: a full pass (deformPositionsAndNormals, keeping the partials) after a preset', () => {
    deformPositionsAndNormals(++flip % 2 === 0 ? perturbed : preset, mesh, normals, out, outNormals, ffdWorkspace);
  }, cpuTime);
  bench('workspace: that full pass, then the drag start (minus the line above: the drag start after a preset)', () => {
    const lattice = ++flip % 2 === 0 ? perturbed : preset;
    deformPositionsAndNormals(lattice, mesh, normals, out, outNormals, ffdWorkspace);
    ffdDragStart(lattice, ffdWorkspace);
  }, cpuTime);
  bench('workspace, first drag (a new workspace: tables and partials made)', () => {
    ffdDragStart(perturbed, createFfdWorkspace());
  }, cpuTime);
});

const effdWorkspace = createEffdWorkspace();
const rimHandle = handleOf(cylinder, 3, 2, 1), otherHandle = handleOf(cylinder, 5, 1, 2);
const cylinderDragged = moveHandle(cylinder, otherHandle, handlePosition(cylinder, otherHandle).map((x) => x + 0.03) as unknown as [number, number, number]);

describe('EFFD on 100k vertices, cylindrical lattice l = 8, m = 2, n = 3', () => {
  bench('deformPositionsCylindrical, perturbed handles', () => {
    deformPositionsCylindrical(cylinder, mesh, out);
  }, cpuTime);
  bench('deformNormalsCylindrical, perturbed handles', () => {
    deformNormalsCylindrical(cylinder, mesh, normals, outNormals);
  }, cpuTime);
  bench('deformPositionsAndNormalsCylindrical, perturbed handles (one pass)', () => {
    deformPositionsAndNormalsCylindrical(cylinder, mesh, normals, out, outNormals);
  }, cpuTime);
  bench('handleWeights of a rim handle (drag start)', () => {
    handleWeights(cylinder, mesh, handleOf(cylinder, 3, 2, 1), weights);
  }, cpuTime);
  bench('handleNormalBasis of a rim handle (drag start, normals)', () => {
    handleNormalBasis(cylinder, mesh, normals, handleOf(cylinder, 3, 2, 1), normalBasis);
  }, cpuTime);
  bench('drag start with a workspace, after a drag of another handle: handleWeights + handleNormalBasis', () => {
    const lattice = ++flip % 2 === 0 ? cylinder : cylinderDragged;
    handleWeights(lattice, mesh, rimHandle, weights, effdWorkspace);
    handleNormalBasis(lattice, mesh, normals, rimHandle, normalBasis, effdWorkspace);
  }, cpuTime);
  bench('applyControlPointDelta with the rim handle weights (one EFFD drag frame)', () => {
    frame++;
    applyControlPointDelta(cylinderBase, rimWeights, [0.01 * Math.sin(frame), 0.02, -0.01], out);
  }, cpuTime);
});

// The FFD lesson's own path: its dense teapot, its lattice, its DeformedMesh (what the worker runs).
const teapot = teapotMesh(TEAPOT_SIZE, 56);
const lessonLattice = buildLattice(DEFAULT_FRAME, presetMoves('twist', DEFAULT_FRAME));
const lessonMesh = createDeformedMesh(teapot);
const fullUpdate = (sp: Float32Array, sn: Float32Array, op: Float32Array, on: Float32Array) => void deformPositionsAndNormals(lessonLattice, sp, sn, op, on);
const prepareDrag = (sp: Float32Array, sn: Float32Array, w: Float32Array, b: Float32Array) => {
  controlPointWeights(lessonLattice, sp, 2, 1, 2, w);
  controlPointNormalBasis(lessonLattice, sp, sn, 2, 1, 2, b);
};
lessonMesh.full(fullUpdate);
lessonMesh.beginDrag(prepareDrag);

// The lesson's drag start with a workspace, after a drag of another point (2, 1, 1) (see above).
const lessonWorkspace = createFfdWorkspace();
const lessonDragged = setControlPoint(lessonLattice, 2, 1, 1, controlPoint(lessonLattice, 2, 1, 1).map((x) => x + 0.05) as unknown as [number, number, number]);
let lessonFlip = 0;
const prepareDragWorkspace = (sp: Float32Array, sn: Float32Array, w: Float32Array, b: Float32Array) => {
  const lattice = ++lessonFlip % 2 === 0 ? lessonLattice : lessonDragged;
  controlPointWeights(lattice, sp, 2, 1, 2, w, lessonWorkspace);
  controlPointNormalBasis(lattice, sp, sn, 2, 1, 2, b, lessonWorkspace);
};

describe(`FFD lesson: dense teapot (${teapot.positions.length / 3} vertices), 4×4×4 lattice, twist preset`, () => {
  bench('full update: positions and normals (a preset, a degree, a typed P)', () => {
    lessonMesh.full(fullUpdate);
  }, cpuTime);
  bench('drag start: the point\'s weights and normal basis', () => {
    lessonMesh.beginDrag(prepareDrag);
  }, cpuTime);
  bench('drag start with a workspace, after a drag of another point', () => {
    lessonMesh.beginDrag(prepareDragWorkspace);
  }, cpuTime);
  // (tinybench runs the cases in order: the drag started by the case above is still going)
  bench('one drag frame: positions and normals by Δ', () => {
    frame++;
    lessonMesh.drag([0.01 * Math.sin(frame), 0.02, -0.01]);
  }, cpuTime);
});
