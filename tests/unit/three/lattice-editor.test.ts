// Dragging a lattice's handles, in Node: the worker's own stand-in for the canvas (ElementProxy)
// receives the page's forwarded pointer events, a fake viewport runs the animation frames when the
// test says. Checked: a press picks the handle nearest on screen (wider for a finger), a drag
// along an axis moves only that coordinate, pointer moves are evaluated once per frame for the
// newest position only, the mesh follows incrementally (equal to a full deformation of the moved
// lattice), and models echoing the drag's own lattices (late, stale) are skipped.
import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it, vi } from 'vitest';
import { ElementProxy, type ForwardedEvent } from '../../../src/runtime/event-proxy';
import type { Viewport } from '../../../src/three/viewport';
import { createLatticeHandles } from '../../../src/three/lattice';
import { createLatticeEditor } from '../../../src/three/lattice-editor';
import { createDeformedMesh } from '../../../src/three/deformed-mesh';
import { subdividedBox, type DragConstraint } from '../../../src/three/geometry';
import {
  controlPoint, controlPointNormalBasis, controlPointWeights, createLattice, deformPositionsAndNormals, setControlPoint, type Lattice,
} from '../../../src/math/ffd';
import type { Vec3 } from '../../../src/math/types';

const W = 800, H = 600;

function fakeViewport() {
  const element = new ElementProxy(() => undefined);
  element.setSize(W, H);
  const camera = new PerspectiveCamera(40, W / H, 0.1, 100);
  camera.up.set(0, 0, 1);
  camera.position.set(3.5, -4, 3);
  camera.lookAt(0.5, 0.5, 0.5);
  camera.updateMatrixWorld();
  let steps: ((dt: number) => boolean)[] = [];
  const mainView = { camera, rect: () => ({ x: 0, y: 0, w: W, h: H }) };
  const viewport = {
    element, camera, mainView, views: [mainView], controls: { enabled: true },
    size: () => ({ width: W, height: H }),
    requestRender: vi.fn(),
    animate(step: (dt: number) => boolean) {
      steps.push(step);
      return () => undefined;
    },
  } as unknown as Viewport;
  /** Run one animation frame. */
  const frame = () => {
    const running = steps;
    steps = [];
    for (const s of running) if (s(0.016)) steps.push(s);
  };
  const screen = (p: Vec3) => {
    const v = new Vector3(...p).project(camera);
    return { x: ((v.x + 1) / 2) * W, y: ((1 - v.y) / 2) * H };
  };
  const pointer = (type: string, x: number, y: number, pointerType = 'mouse'): void =>
    element.deliver({ type, clientX: x, clientY: y, pointerId: 1, pointerType, isPrimary: true, button: 0, buttons: type === 'pointerup' ? 0 : 1, ctrlKey: false, shiftKey: false, altKey: false, metaKey: false } as ForwardedEvent);
  return { viewport, frame, screen, pointer, pendingFrames: () => steps.length };
}

const flatPoints = (lattice: Lattice) => lattice.points;
const edgesOf = () => [0, 1];
const pointAt = (lattice: Lattice, h: number): [number, number, number] => {
  const { m, n } = lattice;
  const k = h % (n + 1), ij = (h - k) / (n + 1), j = ij % (m + 1);
  return [(ij - j) / (m + 1), j, k];
};

function setup(constraint: DragConstraint) {
  const f = fakeViewport();
  let lattice = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 2, 2, 2);
  const handles = createLatticeHandles();
  const mesh = createDeformedMesh(subdividedBox([0.1, 0.1, 0.1], [0.9, 0.9, 0.9], 5));
  const drags: { h: number; position: Vec3; delta: Vec3 }[] = [];
  const times: number[] = [];
  const grabbed: number[] = [];
  const editor = createLatticeEditor({
    viewport: f.viewport, handles, mesh,
    constraint: () => constraint,
    prepare: (h) => {
      const [i, j, k] = pointAt(lattice, h);
      const at = lattice;
      return (sp, sn, w, b) => {
        controlPointWeights(at, sp, i, j, k, w);
        controlPointNormalBasis(at, sp, sn, i, j, k, b);
      };
    },
    onGrab: (h) => grabbed.push(h),
    onDrag: (h, position, delta) => {
      drags.push({ h, position, delta });
      return `key ${position.map((x) => x.toFixed(6)).join(',')}`;
    },
    reportTime: (ms) => times.push(ms),
  });
  const show = (key: string, l: Lattice) => editor.show(key, flatPoints(l), edgesOf(), (sp, sn, op, on) => void deformPositionsAndNormals(l, sp, sn, op, on));
  expect(show('rest', lattice)).toBe(true);
  return { ...f, handles, mesh, editor, drags, times, grabbed, show, lattice: () => lattice, setLattice: (l: Lattice) => (lattice = l) };
}

describe('createLatticeEditor', () => {
  it('a drag along x: picks the point under the pointer, moves only x, once per frame with the newest position', () => {
    const t = setup('x');
    const h = 26; // P_222, the far top corner (1, 1, 1)
    const s = t.screen([1, 1, 1]);
    t.pointer('pointerdown', s.x + 5, s.y - 4);
    expect(t.grabbed).toEqual([h]);
    expect(t.editor.dragging).toBe(true);
    t.pointer('pointermove', s.x - 20, s.y + 3);
    t.pointer('pointermove', s.x - 40, s.y + 10);
    t.pointer('pointermove', s.x - 60, s.y + 12);
    expect(t.drags).toEqual([]); // nothing evaluated before the frame
    expect(t.pendingFrames()).toBe(1); // and one frame queued, not three
    t.frame();
    expect(t.drags.length).toBe(1);
    const { position, delta } = t.drags[0]!;
    expect(delta[1]).toBe(0);
    expect(delta[2]).toBe(0);
    expect(delta[0]).toBeLessThan(-0.05);
    expect(position).toBeCloseToArray([1 + delta[0], 1, 1], 1e-12);
    expect(t.handles.position(h)).toBeCloseToArray(position, 1e-12);
    // the mesh followed incrementally: equal to a full deformation of the moved lattice
    const moved = setControlPoint(t.lattice(), 2, 2, 2, position);
    const refP = new Float32Array(t.mesh.rest.positions.length), refN = new Float32Array(refP.length);
    deformPositionsAndNormals(moved, t.mesh.rest.positions, t.mesh.rest.normals, refP, refN);
    expect(t.mesh.object.geometry.getAttribute('position').array).toBeCloseToArray(refP, 1e-5);
    expect(t.mesh.object.geometry.getAttribute('normal').array).toBeCloseToArray(refN, 1e-4);
    // the release counts its last position even before its frame
    t.pointer('pointermove', s.x - 80, s.y + 15);
    t.pointer('pointerup', s.x - 80, s.y + 15);
    expect(t.drags.length).toBe(2);
    expect(t.editor.dragging).toBe(false);
    expect(t.times.length).toBeGreaterThanOrEqual(4); // the first show, the grab, two drag frames
  });

  it('models echoing the drag (late) are skipped, a different lattice is drawn', () => {
    const t = setup('z');
    const s = t.screen([0, 0, 1]); // P_002
    t.pointer('pointerdown', s.x, s.y);
    expect(t.grabbed).toEqual([2]);
    t.pointer('pointermove', s.x, s.y - 20);
    t.frame();
    t.pointer('pointermove', s.x, s.y - 40);
    t.frame();
    const [first, last] = t.drags.map((d) => d.position);
    const key = (p: Vec3) => `key ${p.map((x) => x.toFixed(6)).join(',')}`;
    const moved = (p: Vec3) => setControlPoint(t.lattice(), 0, 0, 2, p);
    // while dragging, any model is skipped (the drag draws)
    expect(t.show(key(first!), moved(first!))).toBe(false);
    t.pointer('pointerup', s.x, s.y - 40);
    // after it: the stale echo of the first move, then the last one's, are skipped
    expect(t.show(key(first!), moved(first!))).toBe(false);
    expect(t.show(key(last!), moved(last!))).toBe(false);
    expect(t.handles.position(2)).toBeCloseToArray(last!, 1e-12);
    // a lattice the drag never drew (a key, a preset) is drawn
    const other = setControlPoint(t.lattice(), 1, 1, 1, [0.5, 0.5, 0.9]);
    expect(t.show('other', other)).toBe(true);
    expect(t.handles.position(13)).toEqual([0.5, 0.5, 0.9]);
    // and once past the echo, the first key is not stale any more
    expect(t.show(key(first!), moved(first!))).toBe(true);
  });

  it('a finger picks a point a mouse would miss; a press on empty space grabs nothing', () => {
    const t = setup('view');
    const s = t.screen(controlPoint(t.lattice(), 2, 0, 0)); // (1, 0, 0): a corner alone on the screen
    t.pointer('pointerdown', s.x + 14, s.y + 14, 'mouse'); // 19.8 px away
    expect(t.grabbed).toEqual([]);
    t.pointer('pointerdown', s.x + 14, s.y + 14, 'touch');
    expect(t.grabbed).toEqual([18]);
    t.pointer('pointerup', s.x + 14, s.y + 14, 'touch');
    t.pointer('pointerdown', 5, 5);
    expect(t.grabbed).toEqual([18]);
  });
});
