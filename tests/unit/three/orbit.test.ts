// The view's orbit control (src/three/orbit.ts) against three.js's OrbitControls, which it
// replaces: the same events, replayed on the worker's ElementProxy, move both cameras alike.
import { PerspectiveCamera, Vector3 } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import fc from 'fast-check';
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

describe('OrbitControl.reset: back to the view’s starting pose, as OrbitControls’ reset', () => {
  const gesture = fc.record({
    kind: fc.constantFrom('rotate', 'pan', 'shift-pan', 'dolly', 'wheel'),
    from: fc.tuple(fc.integer({ min: 0, max: W }), fc.integer({ min: 0, max: H })),
    to: fc.tuple(fc.integer({ min: -W, max: 2 * W }), fc.integer({ min: -H, max: 2 * H })),
    wheel: fc.integer({ min: -800, max: 800 }),
  });

  it('after any orbits, pans and dollies, the camera, its target and its turn are the starting ones', () => {
    fc.assert(
      fc.property(fc.array(gesture, { minLength: 1, maxLength: 6 }), (gestures) => {
        const p = pair();
        p.theirs.controls.saveState(); // their starting pose: the one ours is reset to
        const home = { position: p.ours.cam.position.clone(), target: p.ours.controls.target.clone(), turn: p.ours.cam.quaternion.clone() };
        for (const g of gestures) {
          if (g.kind === 'wheel') p.send({ type: 'wheel', clientX: g.from[0], clientY: g.from[1], deltaX: 0, deltaY: g.wheel, deltaZ: 0, deltaMode: 0 });
          else if (g.kind === 'pan') p.drag(g.from, g.to, { button: 2, buttons: 2 });
          else if (g.kind === 'shift-pan') p.drag(g.from, g.to, { shiftKey: true });
          else if (g.kind === 'dolly') p.drag(g.from, g.to, { button: 1, buttons: 4 });
          else p.drag(g.from, g.to);
        }
        let changes = 0;
        p.ours.controls.addEventListener('change', () => changes++);
        const moved = p.ours.cam.position.distanceTo(home.position) > 1e-9 || p.ours.cam.quaternion.angleTo(home.turn) > 1e-9;
        expect(p.ours.controls.reset(home.position, home.target)).toBe(moved);
        expect(changes).toBe(moved ? 1 : 0);
        p.theirs.controls.reset();
        for (const side of [p.theirs, p.ours]) side.cam.updateMatrixWorld();
        p.same();
        for (const k of [0, 1, 2] as const) {
          expect(p.ours.cam.position.getComponent(k)).toBeCloseTo(home.position.getComponent(k), 12);
          expect(p.ours.controls.target.getComponent(k)).toBeCloseTo(home.target.getComponent(k), 12);
        }
        expect(p.ours.cam.quaternion.angleTo(home.turn)).toBeLessThan(1e-7);
        // and from there it orbits as a fresh control does
        p.drag([400, 300], [470, 250]);
        p.same();
      }),
      { numRuns: 60 },
    );
  });

  it('ends a gesture in progress: the button or finger still down moves nothing until pressed again', () => {
    const p = pair();
    const home = { position: p.ours.cam.position.clone(), target: p.ours.controls.target.clone() };
    const mouse = { button: 0, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, pointerId: 1, pointerType: 'mouse' };
    p.ours.element.deliver({ type: 'pointerdown', clientX: 400, clientY: 300, buttons: 1, ...mouse });
    p.ours.element.deliver({ type: 'pointermove', clientX: 480, clientY: 260, buttons: 1, ...mouse });
    expect(p.ours.cam.position.distanceTo(home.position)).toBeGreaterThan(0.5);
    p.ours.controls.reset(home.position, home.target);
    p.ours.element.deliver({ type: 'pointermove', clientX: 560, clientY: 220, buttons: 1, ...mouse });
    p.ours.element.deliver({ type: 'pointerup', clientX: 560, clientY: 220, buttons: 0, ...mouse });
    expect(p.ours.cam.position.distanceTo(home.position)).toBeLessThan(1e-12);
    // the next press orbits again
    p.ours.element.deliver({ type: 'pointerdown', clientX: 400, clientY: 300, buttons: 1, ...mouse });
    p.ours.element.deliver({ type: 'pointermove', clientX: 480, clientY: 300, buttons: 1, ...mouse });
    expect(p.ours.cam.position.distanceTo(home.position)).toBeGreaterThan(0.5);
  });

  it('keeps a starting pose outside the distance bounds within them, as update does', () => {
    const p = pair({ minDistance: 2, maxDistance: 20 });
    p.ours.controls.reset(new Vector3(100, 0, 0), new Vector3(0, 0, 0));
    expect(p.ours.cam.position.length()).toBeCloseTo(20, 9);
  });
});
