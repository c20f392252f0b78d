// The view's orbit control (src/three/orbit.ts) against three.js's OrbitControls, which it
// replaces: the same events, replayed on the worker's ElementProxy, move both cameras alike.
import { PerspectiveCamera, Vector3 } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { describe, expect, it } from 'vitest';
import { ElementProxy, type ForwardedEvent } from '../../../src/runtime/event-proxy';
import { OrbitControl } from '../../../src/three/orbit';

const W = 800, H = 600;

function camera(): PerspectiveCamera {
  const c = new PerspectiveCamera(40, W / H, 0.1, 500);
  c.up.set(0, 0, 1);
  c.position.set(8, -6, 5);
  c.lookAt(0, 0, 0);
  c.updateMatrixWorld();
  return c;
}

/** Two cameras, one driven by OrbitControls and one by ours, fed the same events. */
function pair(o: { minDistance?: number; maxDistance?: number } = {}) {
  const make = <T extends OrbitControl | OrbitControls>(build: (c: PerspectiveCamera, e: ElementProxy) => T) => {
    const element = new ElementProxy(() => {});
    element.setSize(W, H);
    const cam = camera();
    const controls = build(cam, element);
    controls.minDistance = o.minDistance ?? 1;
    controls.maxDistance = o.maxDistance ?? 200;
    controls.target.set(0.5, 0.25, 0);
    controls.update();
    return { element, cam, controls };
  };
  const theirs = make((c, e) => {
    const t = new OrbitControls(c, e as unknown as HTMLElement);
    t.enableDamping = false;
    return t;
  });
  const ours = make((c, e) => new OrbitControl(c, e as unknown as HTMLElement));
  const send = (event: Partial<ForwardedEvent> & { type: string }) => {
    const full: ForwardedEvent = { clientX: 0, clientY: 0, button: 0, buttons: 0, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 1, pointerType: 'mouse', isPrimary: true, ...event };
    for (const side of [theirs, ours]) {
      side.element.deliver(full);
      side.cam.updateMatrixWorld(); // as the render after a change does (panning reads camera.matrix)
    }
  };
  const drag = (from: [number, number], to: [number, number], extra: Partial<ForwardedEvent> = {}, steps = 5) => {
    send({ type: 'pointerdown', clientX: from[0], clientY: from[1], buttons: 1, ...extra });
    for (let k = 1; k <= steps; k++) {
      send({ type: 'pointermove', clientX: from[0] + ((to[0] - from[0]) * k) / steps, clientY: from[1] + ((to[1] - from[1]) * k) / steps, buttons: 1, ...extra });
    }
    send({ type: 'pointerup', clientX: to[0], clientY: to[1], ...extra });
  };
  const same = () => {
    for (const k of [0, 1, 2] as const) {
      expect(ours.cam.position.getComponent(k)).toBeCloseTo(theirs.cam.position.getComponent(k), 9);
      expect(ours.controls.target.getComponent(k)).toBeCloseTo(theirs.controls.target.getComponent(k), 9);
    }
    expect(ours.cam.quaternion.angleTo(theirs.cam.quaternion)).toBeLessThan(1e-6);
  };
  return { theirs, ours, send, drag, same };
}

describe('OrbitControl moves the camera as OrbitControls does', () => {
  it('orbits with the left button, in both directions, and stays off the poles', () => {
    const p = pair();
    const before = p.ours.cam.position.clone();
    p.drag([400, 300], [520, 260]);
    expect(p.ours.cam.position.distanceTo(before)).toBeGreaterThan(1);
    p.same();
    p.drag([400, 300], [300, 900]); // far past the pole
    p.same();
    p.drag([400, 300], [380, -600]);
    p.same();
  });

  it('dollies with the wheel (pixels, lines, a trackpad pinch), within its distances', () => {
    const p = pair({ minDistance: 2, maxDistance: 40 });
    for (const e of [{ deltaY: 120 }, { deltaY: -300 }, { deltaY: 3, deltaMode: 1 }, { deltaY: -2, ctrlKey: true }, { deltaY: 1, deltaMode: 2 }]) {
      p.send({ type: 'wheel', clientX: 400, clientY: 300, deltaX: 0, deltaZ: 0, deltaMode: 0, ...e });
      p.same();
    }
    for (let k = 0; k < 60; k++) p.send({ type: 'wheel', clientX: 400, clientY: 300, deltaY: -500, deltaMode: 0 });
    expect(p.ours.cam.position.distanceTo(p.ours.controls.target)).toBeCloseTo(2, 9);
    p.same();
    for (let k = 0; k < 60; k++) p.send({ type: 'wheel', clientX: 400, clientY: 300, deltaY: 500, deltaMode: 0 });
    expect(p.ours.cam.position.distanceTo(p.ours.controls.target)).toBeCloseTo(40, 9);
    p.same();
  });

  it('pans with the right button and with shift + left, and dollies with the middle button', () => {
    const p = pair();
    p.drag([400, 300], [470, 340], { button: 2, buttons: 2 });
    expect(p.ours.controls.target.distanceTo(new Vector3(0.5, 0.25, 0))).toBeGreaterThan(0.1);
    p.same();
    p.drag([400, 300], [350, 250], { shiftKey: true });
    p.same();
    p.drag([400, 300], [400, 380], { button: 1, buttons: 4 });
    p.same();
  });

  it('one finger orbits; two fingers pinch (dolly) and move together (pan)', () => {
    const p = pair();
    const touch = (type: string, pointerId: number, x: number, y: number) => p.send({ type, pointerId, pointerType: 'touch', isPrimary: pointerId === 1, clientX: x, clientY: y, buttons: type === 'pointerup' ? 0 : 1 });
    touch('pointerdown', 1, 300, 300);
    for (let k = 1; k <= 4; k++) touch('pointermove', 1, 300 + 20 * k, 300 - 5 * k);
    p.same();
    touch('pointerdown', 2, 500, 300);
    for (let k = 1; k <= 4; k++) {
      touch('pointermove', 1, 380 - 15 * k, 280 + 3 * k); // apart, and down
      touch('pointermove', 2, 500 + 15 * k, 300 + 3 * k);
    }
    p.same();
    touch('pointerup', 2, 560, 312);
    touch('pointerup', 1, 320, 292);
    p.same();
  });

  it('fires change when the camera moves, and nothing when disabled or when a handle took the press', () => {
    const p = pair();
    let changes = 0;
    p.ours.controls.addEventListener('change', () => changes++);
    p.drag([400, 300], [450, 300]);
    expect(changes).toBeGreaterThan(0);
    const at = p.ours.cam.position.clone();
    p.ours.controls.enabled = false;
    changes = 0;
    p.ours.element.deliver({ type: 'pointerdown', clientX: 400, clientY: 300, button: 0, buttons: 1, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 1, pointerType: 'mouse' });
    p.ours.element.deliver({ type: 'pointermove', clientX: 500, clientY: 300, button: 0, buttons: 1, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 1, pointerType: 'mouse' });
    p.ours.element.deliver({ type: 'pointerup', clientX: 500, clientY: 300, button: 0, buttons: 0, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 1, pointerType: 'mouse' });
    expect(p.ours.cam.position.toArray()).toEqual(at.toArray());
    p.ours.controls.enabled = true;
    // a handle's capture-phase listener that stops the press (drag.ts, lattice.ts)
    p.ours.element.addEventListener('pointerdown', (e) => e.stopImmediatePropagation(), { capture: true });
    p.ours.element.deliver({ type: 'pointerdown', clientX: 400, clientY: 300, button: 0, buttons: 1, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 2, pointerType: 'mouse' });
    p.ours.element.deliver({ type: 'pointermove', clientX: 500, clientY: 300, button: 0, buttons: 1, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 2, pointerType: 'mouse' });
    expect(p.ours.cam.position.toArray()).toEqual(at.toArray());
    expect(changes).toBe(0);
    p.ours.controls.dispose();
  });
});
