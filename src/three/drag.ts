/**
 * Dragging points in the 3D view with a mouse, a pen or a finger. A handle is an Object3D
 * (a point marker, an arrow tip); grabbing it moves it on a plane through its current position
 * — facing the camera by default, or a fixed plane such as the ground Oxy — and reports the new
 * position. The orbit controls pause while a handle is held, so the two never fight.
 * Keyboard users edit the same values with the form controls; dragging is a shortcut, not the
 * only way.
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
function toNdc(canvas: HTMLCanvasElement, e: PointerEvent, out: Vector2): Vector2 {
  const r = canvas.getBoundingClientRect();
  return out.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
}

/**
 * Let the learner drag these handles in the viewport's main view.
 * @example enableDragging(vp, [{ object: eyeMarker.object, position: () => eye, onDrag: (p) => ctx.setParams({ eye: p }) }])
 */
export function enableDragging(viewport: Viewport, handles: readonly DragHandle[]): Dragging {
  const { canvas, camera } = viewport;
  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const plane = new Plane();
  const hit = new Vector3();
  const normal = new Vector3();
  let active: DragHandle | null = null;
  let pointerId = -1;

  const pick = (e: PointerEvent): DragHandle | null => {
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
    e.stopImmediatePropagation(); // keep OrbitControls from starting an orbit
    active = handle;
    pointerId = e.pointerId;
    canvas.setPointerCapture(e.pointerId);
    const p = handle.position();
    if (handle.plane === undefined || handle.plane === 'view') camera.getWorldDirection(normal);
    else normal.set(handle.plane[0], handle.plane[1], handle.plane[2]).normalize();
    plane.setFromNormalAndCoplanarPoint(normal, new Vector3(p[0], p[1], p[2]));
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
    if (raycaster.ray.intersectPlane(plane, hit)) active.onDrag([hit.x, hit.y, hit.z]);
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

  // capture phase: the handle is tested before OrbitControls' own pointerdown listener
  canvas.addEventListener('pointerdown', onDown, { capture: true });
  canvas.addEventListener('pointermove', onMove);
  canvas.addEventListener('pointerup', onUp);
  canvas.addEventListener('pointercancel', onUp);
  return {
    dispose() {
      canvas.removeEventListener('pointerdown', onDown, { capture: true });
      canvas.removeEventListener('pointermove', onMove);
      canvas.removeEventListener('pointerup', onUp);
      canvas.removeEventListener('pointercancel', onUp);
    },
  };
}
