/**
 * Dragging points in the 3D view with a mouse, a pen or a finger. A handle is an Object3D
 * (a point marker, an arrow tip); grabbing it moves it on a plane through its current position
 * — facing the camera by default, or a fixed plane such as the ground Oxy — and reports the new
 * position. The orbit controls pause while a handle is held, so the two never fight.
 * Keyboard users edit the same values with the form controls; dragging is a shortcut, not the
 * only way.
 *
 * Details (changed when the look-at lesson first used it; the API is unchanged):
 * - Only the main view is draggable: a pointer over a view drawn on top of it (an inset through a
 *   lesson camera) grabs nothing, since the handle under it is hidden by that view.
 * - The handle keeps the offset between where it was grabbed and its position, so it does not
 *   jump by its radius when the drag starts.
 * - A drag also ends when the pointer capture is lost (the browser or a dialog took the pointer).
 */
import { Plane, Raycaster, Vector2, Vector3, type Object3D } from 'three';
import type { Vec3 } from '../math/types';
import type { Viewport } from './viewport';

export interface DragHandle {
  /** The object that can be grabbed (its descendants count). */
  readonly object: Object3D;
  /** The plane to drag in: 'view' (facing the main camera, the default) or a fixed normal. */
  readonly plane?: 'view' | Vec3;
  /** The handle's current position in the world (where the drag starts). */
  position(): Vec3;
  /** Called with each new position while dragging (the lesson updates its parameters). */
  onDrag(p: Vec3): void;
  /** Called once when the drag ends. */
  onEnd?(): void;
}

export interface Dragging {
  /** Stop listening (the handles stay in the scene). */
  dispose(): void;
}

/** Pointer position in normalised device coordinates of the main view (the whole canvas). */
export function toNdc(element: HTMLElement, e: PointerEvent, out: Vector2): Vector2 {
  const r = element.getBoundingClientRect();
  return out.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
}

/** Whether the pointer is over a view drawn after (on top of) the main view, such as an inset. */
export function overOtherView(viewport: Viewport, e: PointerEvent): boolean {
  const r = viewport.element.getBoundingClientRect();
  const { width, height } = viewport.size();
  // view rectangles are in CSS px from the canvas's BOTTOM-left corner
  const x = e.clientX - r.left;
  const y = r.height - (e.clientY - r.top);
  return viewport.views.some((v) => {
    if (v === viewport.mainView) return false;
    const rect = v.rect(width, height);
    return x >= rect.x && x <= rect.x + rect.w && y >= rect.y && y <= rect.y + rect.h;
  });
}

/**
 * Let the learner drag these handles in the viewport's main view.
 * @example enableDragging(vp, [{ object: eyeMarker.object, position: () => eye, onDrag: (p) => ctx.setParams({ eye: p }) }])
 */
export function enableDragging(viewport: Viewport, handles: readonly DragHandle[]): Dragging {
  // the canvas on the main thread, its event proxy in a worker (worker.ts): the same calls work on both
  const { element: canvas, camera } = viewport;
  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const plane = new Plane();
  const hit = new Vector3();
  const normal = new Vector3();
  let active: DragHandle | null = null;
  let pointerId = -1;

  const offset = new Vector3();
  const pick = (e: PointerEvent): DragHandle | null => {
    if (overOtherView(viewport, e)) return null;
    raycaster.setFromCamera(toNdc(canvas, e, ndc), camera);
    let best: { handle: DragHandle; distance: number } | null = null;
    for (const handle of handles) {
      if (!handle.object.visible) continue;
      const hits = raycaster.intersectObject(handle.object, true);
      if (hits.length && (!best || hits[0]!.distance < best.distance)) best = { handle, distance: hits[0]!.distance };
    }
    return best?.handle ?? null;
  };

  const onDown = (e: PointerEvent) => {
    if (active || e.button > 0) return;
    const handle = pick(e);
    if (!handle) return;
    e.preventDefault();
    e.stopImmediatePropagation(); // keep the orbit control from starting an orbit
    active = handle;
    pointerId = e.pointerId;
    canvas.setPointerCapture(e.pointerId);
    const p = handle.position();
    if (handle.plane === undefined || handle.plane === 'view') camera.getWorldDirection(normal);
    else normal.set(handle.plane[0], handle.plane[1], handle.plane[2]).normalize();
    const start = new Vector3(p[0], p[1], p[2]);
    plane.setFromNormalAndCoplanarPoint(normal, start);
    // where the grabbing ray meets the plane; the handle then moves by the pointer's displacement
    if (raycaster.ray.intersectPlane(plane, hit)) offset.subVectors(start, hit);
    else offset.set(0, 0, 0);
    if (viewport.controls) viewport.controls.enabled = false;
    canvas.style.cursor = 'grabbing';
  };

  const onMove = (e: PointerEvent) => {
    if (!active) {
      if (e.pointerType === 'mouse') canvas.style.cursor = pick(e) ? 'grab' : '';
      return;
    }
    if (e.pointerId !== pointerId) return;
    raycaster.setFromCamera(toNdc(canvas, e, ndc), camera);
    if (raycaster.ray.intersectPlane(plane, hit)) {
      hit.add(offset);
      active.onDrag([hit.x, hit.y, hit.z]);
    }
  };

  const onLeave = () => {
    if (!active) canvas.style.cursor = '';
  };

  const onUp = (e: PointerEvent) => {
    if (!active || e.pointerId !== pointerId) return;
    const done = active;
    active = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    if (viewport.controls) viewport.controls.enabled = true;
    canvas.style.cursor = '';
    done.onEnd?.();
  };

  return { dispose: listenToDrags(canvas, { down: onDown, move: onMove, up: onUp, leave: onLeave }) };
}

/** What a drag on a canvas listens to: a press, moves, the end (up, cancel or lost capture), the pointer leaving. */
export interface DragListeners {
  readonly down: (e: PointerEvent) => void;
  readonly move: (e: PointerEvent) => void;
  readonly up: (e: PointerEvent) => void;
  readonly leave: (e: PointerEvent) => void;
}

/**
 * Listen to a drag's pointer events on a canvas (or its event proxy in the worker); returns the
 * function that stops listening. The press is heard in the capture phase, so a handle is tested
 * before the orbit control's own pointerdown listener.
 */
export function listenToDrags(canvas: HTMLElement, on: DragListeners): () => void {
  const ends = ['pointerup', 'pointercancel', 'lostpointercapture'] as const;
  canvas.addEventListener('pointerdown', on.down, { capture: true });
  canvas.addEventListener('pointermove', on.move);
  for (const type of ends) canvas.addEventListener(type, on.up);
  canvas.addEventListener('pointerleave', on.leave);
  return () => {
    canvas.removeEventListener('pointerdown', on.down, { capture: true });
    canvas.removeEventListener('pointermove', on.move);
    for (const type of ends) canvas.removeEventListener(type, on.up);
    canvas.removeEventListener('pointerleave', on.leave);
  };
}
