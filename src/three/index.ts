/**
 * The shared three.js layer of the lessons, in one import:
 *   import { createViewport, createAxes, createTeapot, toMatrix4 } from '../../src/three';
 * (Re-exports only; bundlers keep just what a page uses.)
 * - convert.ts: src/math values <-> three.js math objects, cameras from the slides' frames;
 * - viewport.ts: the page's one renderer, scene, orbiting camera (orbit.ts) and split views;
 * - helpers.ts / label.ts: axes, frames, frustum, grid, lights, arrows, points, arcs, labels;
 * - teapot.ts: the Utah teapot, lit or as a plain mesh (its own chunk: only the scenes that show it);
 * - segments.ts: lines whose points change (point pairs, polylines);
 * - geometry.ts: the pure point lists behind the helpers, drag constraints, dense meshes;
 * - lattice.ts / deformed-mesh.ts: a lattice's handles dragged under a constraint, a mesh it deforms.
 */
export * from './convert';
export * from './viewport';
export * from './orbit';
export * from './helpers';
export * from './teapot';
export * from './segments';
export * from './geometry';
export * from './lattice';
export * from './deformed-mesh';
export * from './lattice-editor';
