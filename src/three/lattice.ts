/**
 * A lattice of control points in the 3D view, shared by the FFD and EFFD lessons:
 * - `createLatticeHandles`: the handles (one dot each) and the lattice's edges, drawn from plain
 *   arrays (x, y, z per handle; pairs of handle indices), a selected handle and its "twins"
 *   (other handles that move with it, EFFD's merged points) highlighted, and a guide through the
 *   selected handle showing the drag constraint (an axis line or a plane's outline);
 * - `enableLatticeDragging`: picking a handle with a mouse, a pen or a finger (nearest on screen
 *   within a radius, wider for a finger), and dragging it along an axis or in a plane
 *   (`DragConstraint` of geometry.ts, as three.js's TransformControls or Blender offer).
 * What a handle is (one control point, or several merged ones) is the lesson's business: these
 * only know indices into the arrays they were given.
 *
 * No stale work: pointer moves only record where the pointer is; the drag is evaluated once per
 * frame, for the newest pointer position (`onDrag` is never called for a position already
 * superseded).
 */
import {
  BufferAttribute, BufferGeometry, Color, Group, InstancedMesh, LineBasicMaterial, LineSegments, Matrix4, MeshBasicMaterial, SphereGeometry, Vector2,
  Vector3, type ColorRepresentation,
} from 'three';
import type { Vec3 } from '../math/types';
import type { Helper } from './helper';
import { AXIS_COLORS } from './colors';
import { listenToDrags, overOtherView, toNdc, type Dragging } from './drag';
import { constrainedHit, type DragConstraint } from './geometry';
import type { Viewport } from './viewport';

export interface LatticeHandlesOptions {
  /** Radius of a handle's dot, world units; default 0.06. */
  readonly radius?: number;
  readonly color?: ColorRepresentation;
  readonly selectedColor?: ColorRepresentation;
  readonly twinColor?: ColorRepresentation;
  readonly edgeColor?: ColorRepresentation;
  /** Half the length of the axis guide, and half the side of the plane guide; default 1.5. */
  readonly guideSize?: number;
}

export interface LatticeHandles extends Helper<Group> {
  /**
   * Draw these handles and edges: `points` holds x, y, z per handle (handle h at 3h), `edges`
   * pairs of handle indices. The selection is kept when the count stays.
   */
  set(points: ArrayLike<number>, edges: ArrayLike<number>): void;
  /** Move one handle (a drag in progress), its edges following. */
  move(index: number, p: Vec3): void;
  /** How many handles are drawn. */
  readonly count: number;
  /** Handle h's position. */
  position(index: number): Vec3;
  /** Highlight the selected handle (null: none) and its twins (drawn with it, in their own colour). */
  select(selected: number | null, twins?: readonly number[]): void;
  readonly selected: number | null;
  /** Show how the selected handle may be dragged (null: no guide). */
  showConstraint(constraint: DragConstraint | null): void;
}

const UNIT_SCALE = 1, SELECTED_SCALE = 1.6, TWIN_SCALE = 1.35;

/**
 * The handles and edges of a lattice.
 * @example const h = createLatticeHandles(); scene.add(h.object); h.set(points, edges); h.select(5, [12]);
 */
export function createLatticeHandles(options: LatticeHandlesOptions = {}): LatticeHandles {
  const group = new Group();
  group.name = 'lattice';
  const radius = options.radius ?? 0.06;
  const guideSize = options.guideSize ?? 1.5;
  const colors = {
    rest: new Color(options.color ?? '#1e3a5f'),
    selected: new Color(options.selectedColor ?? '#f59e0b'),
    twin: new Color(options.twinColor ?? '#db2777'),
  };
  const sphere = new SphereGeometry(radius, 16, 12);
  // drawn over the mesh (a handle inside the object can still be seen and grabbed)
  const dotMaterial = new MeshBasicMaterial({ depthTest: false, transparent: true });
  let dots: InstancedMesh | null = null;
  let capacity = 0;
  let points = new Float64Array(0);
  let edgeList: Uint32Array = new Uint32Array(0);
  let selected: number | null = null;
  let twins: readonly number[] = [];
  let constraint: DragConstraint | null = null;

  const edgeGeometry = new BufferGeometry();
  const edgeLines = new LineSegments(edgeGeometry, new LineBasicMaterial({ color: options.edgeColor ?? '#5b6b82', transparent: true, opacity: 0.55, depthTest: false }));
  edgeLines.renderOrder = 1;
  edgeLines.frustumCulled = false;
  const guideGeometry = new BufferGeometry();
  guideGeometry.setAttribute('position', new BufferAttribute(new Float32Array(8 * 3), 3));
  const guideMaterial = new LineBasicMaterial({ color: AXIS_COLORS[0], depthTest: false, transparent: true });
  const guide = new LineSegments(guideGeometry, guideMaterial);
  guide.frustumCulled = false;
  guide.renderOrder = 1;
  guide.visible = false;
  group.add(edgeLines, guide);

  const matrix = new Matrix4();
  const writeDot = (h: number) => {
    if (!dots) return;
    const s = h === selected ? SELECTED_SCALE : twins.includes(h) ? TWIN_SCALE : UNIT_SCALE;
    matrix.makeScale(s, s, s).setPosition(points[3 * h]!, points[3 * h + 1]!, points[3 * h + 2]!);
    dots.setMatrixAt(h, matrix);
    dots.setColorAt(h, h === selected ? colors.selected : twins.includes(h) ? colors.twin : colors.rest);
  };
  const writeAllDots = () => {
    if (!dots) return;
    const count = points.length / 3;
    dots.count = count;
    for (let h = 0; h < count; h++) writeDot(h);
    dots.instanceMatrix.needsUpdate = true;
    if (dots.instanceColor) dots.instanceColor.needsUpdate = true;
    dots.computeBoundingSphere();
  };
  const writeEdges = () => {
    let attr = edgeGeometry.getAttribute('position') as BufferAttribute | undefined;
    if (!attr || attr.count < edgeList.length) {
      attr = new BufferAttribute(new Float32Array(Math.max(edgeList.length, 2) * 3), 3);
      edgeGeometry.setAttribute('position', attr);
    }
    const a = attr.array as Float32Array;
    for (let e = 0; e < edgeList.length; e++) {
      const h = edgeList[e]!;
      a[3 * e] = points[3 * h]!;
      a[3 * e + 1] = points[3 * h + 1]!;
      a[3 * e + 2] = points[3 * h + 2]!;
    }
    attr.needsUpdate = true;
    edgeGeometry.setDrawRange(0, edgeList.length);
  };
  const writeGuide = () => {
    const show = constraint !== null && selected !== null && selected < points.length / 3;
    guide.visible = show;
    if (!show) return;
    const c: Vec3 = [points[3 * selected!]!, points[3 * selected! + 1]!, points[3 * selected! + 2]!];
    const a = guideGeometry.getAttribute('position').array as Float32Array;
    const g = guideSize;
    let n = 0;
    const put = (p: Vec3) => void a.set(p, 3 * n++);
    const axisIndex = { x: 0, y: 1, z: 2 } as const;
    if (constraint === 'x' || constraint === 'y' || constraint === 'z') {
      const k = axisIndex[constraint];
      const from: [number, number, number] = [c[0], c[1], c[2]], to: [number, number, number] = [c[0], c[1], c[2]];
      from[k] -= g;
      to[k] += g;
      put(from);
      put(to);
      guideMaterial.color.set(AXIS_COLORS[k]);
    } else {
      // a square in the plane (for `view`, the square is not drawn: the plane faces the camera)
      const planes = { xy: [0, 1, 2], yz: [1, 2, 0], zx: [2, 0, 1] } as const;
      if (constraint !== 'view') {
        const [u, w, normal] = planes[constraint!];
        const corner = (su: number, sw: number): Vec3 => {
          const p: [number, number, number] = [c[0], c[1], c[2]];
          p[u] += su * g;
          p[w] += sw * g;
          return p;
        };
        const square = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
        for (let q = 0; q < 4; q++) {
          put(square[q]!);
          put(square[(q + 1) % 4]!);
        }
        guideMaterial.color.set(AXIS_COLORS[normal]);
      }
    }
    guideGeometry.setDrawRange(0, n);
    guideGeometry.getAttribute('position').needsUpdate = true;
  };

  return {
    object: group,
    get count() {
      return points.length / 3;
    },
    get selected() {
      return selected;
    },
    set(next, edges) {
      const count = Math.floor(next.length / 3);
      if (count > capacity) {
        if (dots) {
          group.remove(dots);
          dots.dispose();
        }
        capacity = Math.max(count, 8);
        dots = new InstancedMesh(sphere, dotMaterial, capacity);
        dots.name = 'lattice-handles';
        dots.renderOrder = 2;
        group.add(dots);
      }
      if (count !== points.length / 3) {
        points = new Float64Array(count * 3);
        if (selected !== null && selected >= count) selected = null;
        twins = twins.filter((t) => t < count);
      }
      for (let q = 0; q < count * 3; q++) points[q] = next[q]!;
      edgeList = Uint32Array.from(edges as ArrayLike<number>);
      writeAllDots();
      writeEdges();
      writeGuide();
    },
    move(index, p) {
      if (index < 0 || index >= points.length / 3) return;
      points[3 * index] = p[0];
      points[3 * index + 1] = p[1];
      points[3 * index + 2] = p[2];
      writeAllDots();
      writeEdges();
      writeGuide();
    },
    position: (h) => [points[3 * h]!, points[3 * h + 1]!, points[3 * h + 2]!],
    select(next, nextTwins = []) {
      selected = next;
      twins = nextTwins.filter((t) => t !== next);
      writeAllDots();
      writeGuide();
    },
    showConstraint(next) {
      constraint = next;
      writeGuide();
    },
    setVisible: (v) => void (group.visible = v),
    dispose() {
      dots?.dispose();
      sphere.dispose();
      dotMaterial.dispose();
      edgeGeometry.dispose();
      (edgeLines.material as LineBasicMaterial).dispose();
      guideGeometry.dispose();
      guideMaterial.dispose();
    },
  };
}

/** How far from a handle's dot on screen a press still picks it, CSS px: a mouse or a pen, and a finger. */
export const PICK_RADIUS = { precise: 14, touch: 28 } as const;

/**
 * The handle nearest to the pointer on screen, within `radiusPx` CSS px of its centre; among
 * handles equally near (within 2 px), the one nearest the camera. null when none is.
 * @param ndc the pointer in normalised device coordinates of the main view.
 */
export function pickHandle(viewport: Viewport, handles: LatticeHandles, ndc: Vector2, radiusPx: number): number | null {
  const { width, height } = viewport.size();
  const camera = viewport.camera;
  const v = new Vector3();
  let best: number | null = null, bestPx = Infinity, bestDepth = Infinity;
  for (let h = 0; h < handles.count; h++) {
    const p = handles.position(h);
    v.set(p[0], p[1], p[2]).project(camera);
    if (v.z < -1 || v.z > 1) continue; // behind the camera or beyond the far plane
    const px = Math.hypot(((v.x - ndc.x) * width) / 2, ((v.y - ndc.y) * height) / 2);
    if (px > radiusPx) continue;
    if (px < bestPx - 2 || (px <= bestPx + 2 && v.z < bestDepth)) {
      best = h;
      bestPx = px;
      bestDepth = v.z;
    }
  }
  return best;
}

export interface LatticeDragOptions {
  readonly handles: LatticeHandles;
  /** How a drag moves the handle; read when the drag starts. */
  readonly constraint: () => DragConstraint;
  /** A press on handle h (before any move): select it, prepare the incremental update. */
  onGrab(h: number): void;
  /**
   * The handle's new position, and its displacement since the grab (on the constraint's line or
   * plane). At most once per frame, for the newest pointer position only.
   */
  onDrag(h: number, position: Vec3, delta: Vec3): void;
  /** The pointer is released (or lost); `moved`: whether onDrag was called. */
  onRelease(h: number, moved: boolean): void;
}

/**
 * Let the learner pick and drag the lattice's handles in the main view. A press on a handle
 * stops the orbit controls from starting (the listener runs in the capture phase); a press
 * elsewhere orbits as usual.
 */
export function enableLatticeDragging(viewport: Viewport, options: LatticeDragOptions): Dragging {
  const { element: canvas, camera } = viewport;
  const { handles } = options;
  const ndc = new Vector2();
  const ray = { origin: new Vector3(), direction: new Vector3() };
  const view = new Vector3();
  let active: { h: number; pointerId: number; start: Vec3; grab: Vec3; constraint: DragConstraint; moved: boolean } | null = null;
  /** The newest pointer position not yet evaluated (NDC), or null. */
  let pending: { x: number; y: number } | null = null;
  let frameQueued = false;

  const rayAt = (x: number, y: number) => {
    camera.updateMatrixWorld();
    ray.origin.setFromMatrixPosition(camera.matrixWorld);
    ray.direction.set(x, y, 0.5).unproject(camera).sub(ray.origin).normalize();
    camera.getWorldDirection(view);
  };
  const hitAt = (x: number, y: number, c: DragConstraint, through: Vec3): Vec3 | null => {
    rayAt(x, y);
    return constrainedHit(c, through, [ray.origin.x, ray.origin.y, ray.origin.z], [ray.direction.x, ray.direction.y, ray.direction.z], [view.x, view.y, view.z]);
  };

  const evaluate = () => {
    frameQueued = false;
    if (!active || !pending) return false;
    const { x, y } = pending;
    pending = null;
    const hit = hitAt(x, y, active.constraint, active.start);
    if (!hit) return false;
    const delta: Vec3 = [hit[0] - active.grab[0], hit[1] - active.grab[1], hit[2] - active.grab[2]];
    active.moved = true;
    options.onDrag(active.h, [active.start[0] + delta[0], active.start[1] + delta[1], active.start[2] + delta[2]], delta);
    return false;
  };

  const onDown = (e: PointerEvent) => {
    if (active || e.button > 0 || overOtherView(viewport, e)) return;
    toNdc(canvas, e, ndc);
    const h = pickHandle(viewport, handles, ndc, e.pointerType === 'touch' ? PICK_RADIUS.touch : PICK_RADIUS.precise);
    if (h === null) return;
    e.preventDefault();
    e.stopImmediatePropagation(); // keep the orbit control from starting an orbit
    const start = handles.position(h);
    const constraint = options.constraint();
    // where the grabbing ray meets the line or plane: the handle moves by the pointer's displacement from there
    const grab = hitAt(ndc.x, ndc.y, constraint, start) ?? start;
    active = { h, pointerId: e.pointerId, start, grab, constraint, moved: false };
    canvas.setPointerCapture(e.pointerId);
    if (viewport.controls) viewport.controls.enabled = false;
    canvas.style.cursor = 'grabbing';
    options.onGrab(h);
  };

  const onMove = (e: PointerEvent) => {
    if (!active) {
      if (e.pointerType === 'mouse') canvas.style.cursor = pickHandle(viewport, handles, toNdc(canvas, e, ndc), PICK_RADIUS.precise) !== null ? 'grab' : '';
      return;
    }
    if (e.pointerId !== active.pointerId) return;
    toNdc(canvas, e, ndc);
    pending = { x: ndc.x, y: ndc.y }; // the newest position replaces any not yet evaluated
    if (!frameQueued) {
      frameQueued = true;
      viewport.animate(evaluate);
    }
  };

  const onUp = (e: PointerEvent) => {
    if (!active || e.pointerId !== active.pointerId) return;
    if (pending) evaluate(); // the last position counts even if its frame has not come yet
    const done = active;
    active = null;
    pending = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    if (viewport.controls) viewport.controls.enabled = true;
    canvas.style.cursor = '';
    options.onRelease(done.h, done.moved);
  };
  const onLeave = () => {
    if (!active) canvas.style.cursor = '';
  };

  return { dispose: listenToDrags(canvas, { down: onDown, move: onMove, up: onUp, leave: onLeave }) };
}
