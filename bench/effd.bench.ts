/**
 * EFFD throughput on a 100k-vertex mesh (budget, DESIGN.md "Budgets": 100k vertices, a 4×4×4
 * lattice, one core: a drag frame ≤ 2 ms, a full re-evaluation ≤ 20 ms, normals within twice
 * that), for the EFFD lesson's two lattices:
 * - "4×4×4": l = 4 (four distinct angles around: 4 × 4 × 4 distinct nodes off the axis), m = 3, n = 3;
 * - the lesson's: l = 8, m = 2, n = 3 (68 handles).
 * Each with every handle perturbed, on vertices inside the cylinder (random r, s, t).
 * What each case is:
 * - deformPositionsCylindrical: the slide's sum, Σ B P, a full re-evaluation;
 * - deformPositionsCylindricalMoves: X + Σ B ΔP (what the lesson draws), a full re-evaluation;
 * - …AndNormals…: the same with the normals N = J̃ n in one pass;
 * - handleWeights + handleNormalBasisMoves: once per drag start, without a workspace and with one
 *   (createEffdWorkspace) after a drag of another handle (the moves differ from those of the last
 *   drag start by that handle: every drag start but the first);
 * - applyControlPointDelta (+ applyControlPointDeltaNormals): once per drag frame.
 *
 *   npx vitest bench --run --project unit bench/effd.bench.ts
 *
 * Times are this process's CPU time (process.cpuUsage), as in ffd.bench.ts: the machine is shared.
 */
import { bench, describe } from 'vitest';
import { applyControlPointDelta, applyControlPointDeltaNormals, NORMAL_BASIS_STRIDE } from '../src/math/ffd';
import {
  createCylindricalLattice, createEffdWorkspace, deformPositionsAndNormalsCylindrical, handlePosition, moveHandle, deformPositionsAndNormalsCylindricalMoves, deformPositionsCylindrical,
  deformPositionsCylindricalMoves, displacementLattice, handleNormalBasisMoves, handleOf, handleWeights, withHandles, type CylindricalLattice,
} from '../src/math/effd';
import { prng } from './prng';

const VERTICES = 100_000;
const cpuTime = { now: () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; } };
const options = { now: cpuTime.now, time: 1500, warmupTime: 300 };

const rnd = prng(20261217);

function perturbed(l: number, m: number, n: number): CylindricalLattice {
  const rest = createCylindricalLattice([0, 0, 0], 1.2, 2, l, m, n);
  return withHandles(rest, rest.handles.map((x) => x + 0.15 * (rnd() - 0.5)));
}

// vertices inside the cylinder at random (r, s, t), and unit normals in random directions
const mesh = new Float32Array(VERTICES * 3);
const normals = new Float32Array(VERTICES * 3);
for (let v = 0; v < VERTICES; v++) {
  const a = 2 * Math.PI * rnd(), rho = 1.2 * Math.sqrt(rnd());
  mesh.set([rho * Math.cos(a), rho * Math.sin(a), 2 * rnd()], 3 * v);
  const x = rnd() - 0.5, y = rnd() - 0.5, z = rnd() - 0.5, len = Math.hypot(x, y, z) || 1;
  normals.set([x / len, y / len, z / len], 3 * v);
}
const out = new Float32Array(mesh.length);
const outN = new Float32Array(mesh.length);
const weights = new Float32Array(VERTICES);
const basis = new Float32Array(VERTICES * NORMAL_BASIS_STRIDE);
const base = new Float32Array(mesh.length);

for (const [name, l, m, n] of [['4×4×4 (l = 4, m = 3, n = 3)', 4, 3, 3], ['the lesson’s (l = 8, m = 2, n = 3)', 8, 2, 3]] as const) {
  const moved = perturbed(l, m, n);
  const moves = displacementLattice(moved);
  const rim = handleOf(moved, 1, m, 1);
  const other = handleOf(moved, 2, 1, 2);
  const movesDragged = moveHandle(moves, other, handlePosition(moves, other).map((x) => x + 0.03) as unknown as [number, number, number]);
  const workspace = createEffdWorkspace();
  let flip = 0;
  describe(`EFFD, ${name}, 100k vertices`, () => {
    bench('full: deformPositionsCylindrical (Σ B P)', () => void deformPositionsCylindrical(moved, mesh, out), options);
    bench('full: deformPositionsCylindricalMoves (X + Σ B ΔP)', () => void deformPositionsCylindricalMoves(moves, mesh, out), options);
    bench('full with normals: deformPositionsAndNormalsCylindrical', () => void deformPositionsAndNormalsCylindrical(moved, mesh, normals, out, outN), options);
    bench('full with normals: deformPositionsAndNormalsCylindricalMoves', () => void deformPositionsAndNormalsCylindricalMoves(moves, mesh, normals, out, outN), options);
    bench('drag start: handleWeights (a rim handle)', () => void handleWeights(moves, mesh, rim, weights), options);
    bench('drag start, normals: handleNormalBasisMoves', () => void handleNormalBasisMoves(moves, mesh, normals, rim, basis), options);
    bench('drag start with a workspace, after a drag of another handle: handleWeights + handleNormalBasisMoves', () => {
      const lattice = ++flip % 2 === 0 ? moves : movesDragged;
      handleWeights(lattice, mesh, rim, weights, workspace);
      handleNormalBasisMoves(lattice, mesh, normals, rim, basis, workspace);
    }, options);
    bench('drag frame: applyControlPointDelta', () => applyControlPointDelta(base, weights, [0.01, -0.02, 0.005], out), options);
    bench('drag frame, normals: applyControlPointDeltaNormals', () => applyControlPointDeltaNormals(basis, [0.01, -0.02, 0.005], outN), options);
  });
}
