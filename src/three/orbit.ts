/**
 * The view's orbit control: what the lessons used of three.js's OrbitControls, in a quarter of
 * its size (the budget of a page's JavaScript, DESIGN.md). The camera turns about `target` on a
 * sphere whose pole is the camera's up (+z in every lesson):
 * - left button or one finger: orbit (2π for a drag the element's height, as OrbitControls);
 * - wheel, middle button or two fingers apart / together: dolly, within [minDistance, maxDistance];
 * - right button, ctrl/shift/⌘ + left button or two fingers moving together: pan in the picture's plane.
 * Same speeds and directions as OrbitControls' defaults (rotateSpeed, zoomSpeed and panSpeed 1,
 * screen-space panning, no damping). `change` fires whenever the camera moved.
 *
 * Listens on the element in the bubbling phase, so a handle's capture-phase `pointerdown` that
 * calls stopImmediatePropagation (drag.ts, lattice.ts) keeps a press from orbiting; `enabled =
 * false` pauses it while a handle is dragged; `reset` puts the camera back at a given pose. Works on a canvas or on the worker's ElementProxy
 * (the events it forwards are the ones listened to here).
 */
import { EventDispatcher, Matrix4, Quaternion, Spherical, Vector3, type PerspectiveCamera, type Vector3Like } from 'three';

/** Events of the orbit control. */
export interface OrbitEvents {
  change: object;
}

// OrbitControls' makeSafe: the polar angle stays off the poles, where the view would flip.
const POLE = 1e-6;
// OrbitControls' pixel step of a wheel line or page (deltaMode 1 and 2), and its trackpad-pinch factor.
const LINE = 16;
const PAGE = 100;
const PINCH = 10;

type Gesture = 'rotate' | 'dolly' | 'pan' | 'touch' | null;

export class OrbitControl extends EventDispatcher<OrbitEvents> {
  enabled = true;
  readonly target = new Vector3();
  minDistance = 0;
  maxDistance = Infinity;

  private readonly camera: PerspectiveCamera;
  private readonly element: HTMLElement;
  private gesture: Gesture = null;
  /** The pointers down (touch: one or two fingers), by id, at their last position. */
  private readonly pointers = new Map<number, { x: number; y: number }>();
  private readonly offset = new Vector3();
  private readonly spherical = new Spherical();
  private readonly toYUp = new Quaternion();
  private readonly fromYUp = new Quaternion();
  private readonly lastPosition = new Vector3();
  private readonly lastQuaternion = new Quaternion();
  private readonly listeners: [string, (e: Event) => void][];

  constructor(camera: PerspectiveCamera, element: HTMLElement) {
    super();
    this.camera = camera;
    this.element = element;
    // three's Spherical has its pole on +y: turn the camera's up onto it (as OrbitControls does)
    this.toYUp.setFromUnitVectors(camera.up, new Vector3(0, 1, 0));
    this.fromYUp.copy(this.toYUp).invert();
    element.style.touchAction = 'none';
    this.listeners = [
      ['pointerdown', (e) => this.down(e as PointerEvent)],
      ['pointermove', (e) => this.move(e as PointerEvent)],
      ['pointerup', (e) => this.up(e as PointerEvent)],
      ['pointercancel', (e) => this.up(e as PointerEvent)],
      ['wheel', (e) => this.wheel(e as WheelEvent)],
      ['contextmenu', (e) => this.enabled && e.preventDefault()],
    ];
    for (const [type, listener] of this.listeners) element.addEventListener(type, listener, { passive: false });
  }

  /** Keep the camera's distance within bounds and turn it towards the target; `change` if it moved. */
  update(): boolean {
    return this.apply(0, 0, 1);
  }

  /**
   * Put the camera back at `position`, looking at `target` (the view's starting pose: what
   * OrbitControls' `reset` does with its saved state), within the distance bounds, and end any
   * gesture in progress, so a finger or button still down does not carry on from the old pose.
   * `change` if the camera moved.
   */
  reset(position: Readonly<Vector3Like>, target: Readonly<Vector3Like>): boolean {
    this.pointers.clear();
    this.gesture = null;
    this.target.set(target.x, target.y, target.z);
    this.camera.position.set(position.x, position.y, position.z);
    return this.update();
  }

  dispose(): void {
    for (const [type, listener] of this.listeners) this.element.removeEventListener(type, listener);
    this.pointers.clear();
  }

  private down(e: PointerEvent): void {
    if (!this.enabled) return;
    this.element.setPointerCapture(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (e.pointerType === 'touch') this.gesture = 'touch';
    else if (e.button === 1) this.gesture = 'dolly';
    else if (e.button === 2 || (e.button === 0 && (e.ctrlKey || e.metaKey || e.shiftKey))) this.gesture = 'pan';
    else if (e.button === 0) this.gesture = 'rotate';
  }

  private move(e: PointerEvent): void {
    const last = this.pointers.get(e.pointerId);
    if (!this.enabled || !last || this.gesture === null) return;
    const h = this.element.clientHeight || 1;
    if (this.gesture === 'touch' && this.pointers.size === 2) {
      // two fingers: the change of their distance dollies, the move of their middle pans
      const [a, b] = [...this.pointers.values()] as [{ x: number; y: number }, { x: number; y: number }];
      const before = Math.hypot(a.x - b.x, a.y - b.y);
      const mid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
      last.x = e.clientX;
      last.y = e.clientY;
      const after = Math.hypot(a.x - b.x, a.y - b.y);
      this.pan(((a.x + b.x) / 2 - mid.x) / h, ((a.y + b.y) / 2 - mid.y) / h);
      this.apply(0, 0, after > 0 && before > 0 ? before / after : 1);
      return;
    }
    const dx = e.clientX - last.x, dy = e.clientY - last.y;
    last.x = e.clientX;
    last.y = e.clientY;
    if (this.gesture === 'rotate' || this.gesture === 'touch') this.apply((2 * Math.PI * dx) / h, (2 * Math.PI * dy) / h, 1);
    else if (this.gesture === 'dolly') this.apply(0, 0, dollyScale(dy));
    else {
      this.pan(dx / h, dy / h);
      this.apply(0, 0, 1);
    }
  }

  private up(e: PointerEvent): void {
    this.pointers.delete(e.pointerId);
    if (this.element.hasPointerCapture?.(e.pointerId)) this.element.releasePointerCapture(e.pointerId);
    if (this.pointers.size === 0) this.gesture = null;
    // a finger lifted off two: the other one orbits on from where it is
  }

  private wheel(e: WheelEvent): void {
    if (!this.enabled || this.gesture !== null) return;
    e.preventDefault();
    let dy = e.deltaY;
    if (e.deltaMode === 1) dy *= LINE;
    else if (e.deltaMode === 2) dy *= PAGE;
    if (e.ctrlKey) dy *= PINCH; // a trackpad's pinch
    this.apply(0, 0, dollyScale(dy));
  }

  /** Move the target and the camera in the picture's plane by (dx, dy) element heights. */
  private pan(dx: number, dy: number): void {
    const distance = this.offset.subVectors(this.camera.position, this.target).length() * Math.tan(((this.camera.fov / 2) * Math.PI) / 180);
    const m = new Matrix4().extractRotation(this.camera.matrix);
    const move = new Vector3().setFromMatrixColumn(m, 0).multiplyScalar(-2 * dx * distance);
    move.add(new Vector3().setFromMatrixColumn(m, 1).multiplyScalar(2 * dy * distance));
    this.target.add(move);
    this.camera.position.add(move);
  }

  /**
   * Orbit by (left, up) radians, then scale the distance by `scale` (clamped into bounds), look
   * at the target and fire `change` if the camera moved.
   */
  private apply(left: number, up: number, scale: number): boolean {
    const camera = this.camera;
    this.offset.subVectors(camera.position, this.target).applyQuaternion(this.toYUp);
    this.spherical.setFromVector3(this.offset);
    this.spherical.theta -= left;
    this.spherical.phi = Math.max(POLE, Math.min(Math.PI - POLE, this.spherical.phi - up));
    this.spherical.radius = Math.max(this.minDistance, Math.min(this.maxDistance, this.spherical.radius * scale));
    this.offset.setFromSpherical(this.spherical).applyQuaternion(this.fromYUp);
    camera.position.copy(this.target).add(this.offset);
    camera.lookAt(this.target);
    const moved = this.lastPosition.distanceToSquared(camera.position) > 1e-12 || 8 * (1 - this.lastQuaternion.dot(camera.quaternion)) > 1e-12;
    if (moved) {
      this.lastPosition.copy(camera.position);
      this.lastQuaternion.copy(camera.quaternion);
      this.dispatchEvent({ type: 'change' });
    }
    return moved;
  }
}

/** OrbitControls' dolly for a wheel or drag of `delta` pixels: 0.95 per 100 px, out for a positive delta. */
function dollyScale(delta: number): number {
  const step = Math.pow(0.95, Math.abs(delta) * 0.01);
  return delta > 0 ? 1 / step : delta < 0 ? step : 1;
}
