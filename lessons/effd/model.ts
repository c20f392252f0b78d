/**
 * The EFFD lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): what
 * `compute` reads and returns, what the scene reads of it, and `compute` itself, pure (it runs
 * in Node, and in the browser tests without the build's text plugin), from src/math and
 * lattice.ts only. lesson.ts declares the page around it.
 */
import { handleOf, handlePosition } from '../../src/math/effd';
import type { Vec3 } from '../../src/math/types';
import type { DragConstraint } from '../../src/three/drag-constraints';
import {
  boxImage, boxMoves, canonicalMoves, cylindricalParams, effdImage, handleMoves, lattices, M, movedBox, nodesOf, presetMoves, REST,
  type MeshDensity, type Move, type ObjectKind, type Preset, type Sum,
} from './lattice';

/** The default amount and preset: the page opens on a bulge. */
export const DEFAULT_PRESET: Preset = 'bulge';
export const DEFAULT_AMOUNT = 0.3;

export interface EffdModel {
  readonly object: ObjectKind;
  readonly mesh: MeshDensity;
  /** How a drag in the view moves a point (an axis, a plane, or facing the view). */
  readonly constraint: DragConstraint;
  readonly sum: Sum;
  /** The moves, canonical (each handle once, under its smallest (i, j, k)), sorted. */
  readonly moves: readonly Move[];
  /** Every handle's displacement, x, y, z per handle (src/math/effd.ts's handle order). */
  readonly handleMoves: Float64Array;
  /** The box lattice's node displacements, x, y, z per node (src/math/ffd.ts's order). */
  readonly boxMoves: Float64Array;
  /** The selected node (i, j, k), its handle, and every node bound to that handle (itself included). */
  readonly select: Vec3;
  readonly selectedHandle: number;
  readonly twins: readonly (readonly [number, number, number])[];
  /** The selected control point P_ijk (its handle's position) and its move ΔP. */
  readonly Psel: Vec3;
  readonly dPsel: Vec3;
  /** The probe X, its cylindrical parameters (r, s, t), and its images by EFFD and by the box lattice. */
  readonly probe: Vec3;
  readonly rst: Vec3;
  readonly inside: boolean;
  readonly Xdef: Vec3;
  readonly Xbox: Vec3;
  /** Draw the object at rest beside the deformed ones (a faint wireframe in each half). */
  readonly undeformed: boolean;
}

export type EffdParams = {
  object: ObjectKind; preset: Preset | 'custom'; amount: number; P: readonly Move[]; select: Vec3; constraint: DragConstraint; probe: Vec3; sum: Sum; mesh: MeshDensity;
  undeformed: 'hide' | 'show';
};

export function compute(p: EffdParams): EffdModel {
  const moves = canonicalMoves(p.P);
  // typed arrays: the model is copied to the worker on every update, and a Float64Array copies at once
  const d = Float64Array.from(handleMoves(moves));
  const l = lattices(d);
  const select: Vec3 = [p.select[0], p.select[1], p.select[2]];
  const h = handleOf(REST, select[0], select[1], select[2]);
  const box = Float64Array.from(boxMoves(l.moves));
  const X: Vec3 = [p.probe[0], p.probe[1], p.probe[2]];
  const rst = cylindricalParams(X);
  // the moved lattice's handle h, P⁰ + ΔP, without making that lattice
  const rest = handlePosition(REST, h);
  const Psel: Vec3 = [rest[0] + d[3 * h]!, rest[1] + d[3 * h + 1]!, rest[2] + d[3 * h + 2]!];
  return {
    object: p.object, mesh: p.mesh, constraint: p.constraint, sum: p.sum, moves, handleMoves: d, boxMoves: box,
    select, selectedHandle: h, twins: nodesOf(h),
    Psel, dPsel: [d[3 * h]!, d[3 * h + 1]!, d[3 * h + 2]!],
    probe: X, rst, inside: rst[1] <= 1 && rst[2] >= 0 && rst[2] <= 1,
    Xdef: effdImage(p.sum, l, X), Xbox: boxImage(movedBox(box), X),
    undeformed: p.undeformed === 'show',
  };
}


/** The parameters the page opens with (lesson.ts declares them with these defaults). */
export const DEFAULTS: EffdParams = {
  object: 'vase', preset: DEFAULT_PRESET, amount: DEFAULT_AMOUNT, P: presetMoves(DEFAULT_PRESET, DEFAULT_AMOUNT),
  // the probe outside the vase (whose radius at mid-height is 0.8), where its dot is seen
  select: [0, M, 2], constraint: 'view', probe: [1, 0, 1], sum: 'moves', mesh: 'default', undeformed: 'hide',
};

/** The move of handle (canonical node) i, j, k in the model, or [0, 0, 0]. */
export function moveOf(m: EffdModel, i: number, j: number, k: number): Vec3 {
  const h = handleOf(REST, i, j, k);
  return [m.handleMoves[3 * h]!, m.handleMoves[3 * h + 1]!, m.handleMoves[3 * h + 2]!];
}

/** What the scene reads (the probe's parameters, the selected point's panels and its twins stay on the page). */
export type EffdSceneModel = Pick<EffdModel, 'object' | 'mesh' | 'constraint' | 'sum' | 'moves' | 'handleMoves' | 'boxMoves' | 'select' | 'Xdef' | 'Xbox' | 'undeformed'>;

export const sceneModel = (m: EffdModel): EffdSceneModel => ({
  object: m.object, mesh: m.mesh, constraint: m.constraint, sum: m.sum, moves: m.moves,
  handleMoves: m.handleMoves, boxMoves: m.boxMoves, select: m.select, Xdef: m.Xdef, Xbox: m.Xbox, undeformed: m.undeformed,
});
