/**
 * What a lattice lesson's scene needs to let the learner drag its control points, in one piece:
 * the handles (lattice.ts), the deformed mesh (deformed-mesh.ts) and the rule that the newest
 * lattice wins.
 *
 * The round trip of a drag: the scene moves the handle and the mesh at once (incremental: the
 * point's weights and normal basis computed once at the grab), and reports the new lattice to the
 * page (`onDrag` → SceneContext.setParams), whose models come back a frame or more later. Those
 * models show lattices the scene has already drawn, or older ones still in flight: `show` skips
 * them (no stale work, no jump back) and redraws only a lattice it has not shown, whatever changed
 * it (a control, a key, the URL, a preset).
 *
 * A lattice is known by a key the lesson makes (its parameters as a string, e.g. the URL's P
 * text with the frame and degrees): `show(key, …)` and `onDrag`'s return value must agree.
 */
import type { Vec3 } from '../math/types';
import type { Dragging } from './drag';
import type { DeformedMesh, DeformMesh, PrepareDrag } from './deformed-mesh';
import type { DragConstraint } from './geometry';
import { enableLatticeDragging, type LatticeHandles } from './lattice';
import type { Viewport } from './viewport';

export interface LatticeEditorOptions {
  readonly viewport: Viewport;
  readonly handles: LatticeHandles;
  readonly mesh: DeformedMesh;
  /** How a drag moves a handle (read when it is grabbed). */
  constraint(): DragConstraint;
  /** Handle h is grabbed: what fills its weights and normal basis, from the lattice shown now. */
  prepare(h: number): PrepareDrag;
  /** Handle h is grabbed (before any move): e.g. make it the selection (setParams). */
  onGrab?(h: number): void;
  /**
   * Handle h has moved by `delta` since the grab, to `position` (at most once per frame): report
   * the new lattice to the page (setParams) and return its key (what `show` will be given for it).
   */
  onDrag(h: number, position: Vec3, delta: Vec3): string;
  /** The time the last mesh update took (ms): SceneContext.reportUpdateTime. */
  reportTime(ms: number): void;
}

export interface LatticeEditor extends Dragging {
  /**
   * The model's lattice: its key, its handles (x, y, z each), its edges (pairs of handle indices)
   * and how to deform the mesh for it. Redraws (a full deformation) unless this lattice is the
   * one shown or one a drag has already gone past; returns whether it redrew.
   */
  show(key: string, points: ArrayLike<number>, edges: ArrayLike<number>, deform: DeformMesh): boolean;
  /** Whether a handle is being dragged. */
  readonly dragging: boolean;
}

/** Let the learner drag the lattice's handles, the mesh following incrementally. */
export function createLatticeEditor(options: LatticeEditorOptions): LatticeEditor {
  const { viewport, handles, mesh } = options;
  let shownKey: string | null = null;
  /** Keys reported during the last drag: their models, coming back late, are stale. */
  const passed = new Set<string>();
  let dragging = false;

  const dragger = enableLatticeDragging(viewport, {
    handles,
    constraint: () => options.constraint(),
    onGrab(h) {
      dragging = true;
      passed.clear();
      options.reportTime(mesh.beginDrag(options.prepare(h)));
      options.onGrab?.(h);
    },
    onDrag(h, position, delta) {
      const ms = mesh.drag(delta);
      handles.move(h, position);
      options.reportTime(ms);
      const key = options.onDrag(h, position, delta);
      passed.add(key);
      shownKey = key;
      viewport.requestRender();
    },
    onRelease() {
      dragging = false;
      mesh.endDrag();
    },
  });

  return {
    get dragging() {
      return dragging;
    },
    show(key, points, edges, deform) {
      // during a drag the drag draws; after it, the echoes of its moves are stale, up to the
      // echo of its last move (models come back in order: after that one, none is stale)
      if (dragging) return false;
      if (key === shownKey) {
        passed.clear();
        return false;
      }
      if (passed.has(key)) return false;
      passed.clear();
      handles.set(points, edges);
      options.reportTime(mesh.full(deform));
      shownKey = key;
      viewport.requestRender();
      return true;
    },
    dispose: () => dragger.dispose(),
  };
}
