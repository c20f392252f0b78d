// Tests of src/three/helpers.ts (and label.ts) in Node: no WebGL is needed to build three.js
// objects and read their world matrices and buffers; a tiny stand-in for `document` gives the
// labels a canvas (its 2D context measures text as 50 px a character and draws nothing).
// References: geometry.ts (tested against three.js itself in geometry.test.ts) and the
// positions each helper promises in its documentation.
import { Box3, Group, Mesh, PerspectiveCamera, Scene, Vector3, Vector4, type BufferGeometry, type MeshBasicMaterial, type Object3D } from 'three';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Vec3 } from '../../../src/math/types';
import { add, scale } from '../../../src/math/vec3';
import { arcPoints, flatten, frustumCorners, frustumSegments } from '../../../src/three/geometry';
import {
  AXIS_COLORS, createArc, createArrow, createAxes, createFrameGizmo, createFrustum, createGroundGrid, createLabel,
  createLights, createPointMarker,
} from '../../../src/three/helpers';
import { createTeapot } from '../../../src/three/teapot';
import { anchorInside } from '../../../src/three/label';

function fakeCanvas() {
  const context = {
    font: '', textAlign: '', textBaseline: '', fillStyle: '', strokeStyle: '', lineWidth: 0, lineJoin: '',
    measureText: (t: string) => ({ width: 50 * t.length }),
    fillText: () => {}, strokeText: () => {}, beginPath: () => {}, roundRect: () => {}, fill: () => {},
  };
  return { width: 300, height: 150, getContext: () => context };
}
beforeAll(() => {
  vi.stubGlobal('document', { createElement: () => fakeCanvas() });
});
afterAll(() => {
  vi.unstubAllGlobals();
});

/** World position of a local point of an object. */
function world(o: Object3D, local: Vec3 = [0, 0, 0]): number[] {
  o.updateWorldMatrix(true, false);
  return new Vector3(...local).applyMatrix4(o.matrixWorld).toArray();
}
const positionsOf = (g: BufferGeometry): number[] => Array.from(g.getAttribute('position').array as Float32Array);

describe('createArrow', () => {
  it('runs from `from` (shaft base) to `to` (tip of the head)', () => {
    const from: Vec3 = [1, -2, 0.5], to: Vec3 = [-1, 3, 2];
    const arrow = createArrow(from, to, '#b8323f');
    const [shaft, head] = arrow.object.children as [Mesh, Mesh];
    arrow.object.updateMatrixWorld(true);
    expect(world(shaft, [0, 0, 0])).toBeCloseToArray(from, 1e-6);
    expect(world(head, [0, 1, 0])).toBeCloseToArray(to, 1e-6); // cone apex at local y = 1
    expect(world(shaft, [0, 1, 0])).toBeCloseToArray(world(head, [0, 0, 0]), 1e-6); // head sits on the shaft
    arrow.update([0, 0, 0], [0, 0, -2]); // straight down: the antiparallel case of setFromUnitVectors
    expect(world(head, [0, 1, 0])).toBeCloseToArray([0, 0, -2], 1e-6);
    arrow.dispose();
  });

  it('hides a zero vector, and stays hidden when asked even once it is non-zero', () => {
    const arrow = createArrow([0, 0, 0], [0, 0, 0]);
    expect(arrow.object.visible).toBe(false);
    arrow.setVisible(true);
    expect(arrow.object.visible).toBe(false);
    arrow.update([0, 0, 0], [1, 0, 0]);
    expect(arrow.object.visible).toBe(true);
    arrow.setVisible(false);
    arrow.update([0, 0, 0], [2, 0, 0]);
    expect(arrow.object.visible).toBe(false);
  });
});

describe('createAxes', () => {
  it('draws i, j, k along x, y, z with labels beyond the tips, in the page colours', () => {
    const axes = createAxes({ length: 2 });
    axes.object.updateMatrixWorld(true);
    const unit: Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    axes.arrows.forEach((a, k) => {
      const head = a.object.children[1]!;
      expect(world(head, [0, 1, 0])).toBeCloseToArray(scale(unit[k]!, 2), 1e-6);
      expect((a.object.children[0] as Mesh<BufferGeometry, MeshBasicMaterial>).material.color.getHexString()).toBe(AXIS_COLORS[k]!.slice(1));
    });
    expect(axes.labels.map((l) => l.text)).toEqual(['i', 'j', 'k']);
    axes.labels.forEach((l, k) => {
      const p = l.object.position.toArray();
      expect(p[k]).toBeGreaterThan(2);
      expect(p.filter((_, c) => c !== k)).toEqual([0, 0]);
    });
    axes.dispose();
  });

  it('can go without labels', () => {
    expect(createAxes({ labels: null }).labels).toHaveLength(0);
  });
});

describe('createFrameGizmo', () => {
  it('draws the given vectors as they are, even a left-handed, non-unit frame', () => {
    const g = createFrameGizmo({ length: 1.5 });
    // U ∧ V = 2i and N = −i: left-handed, V of length 2, as given, nothing normalised.
    const U: Vec3 = [0, 1, 0], V: Vec3 = [0, 0, 2], N: Vec3 = [-1, 0, 0];
    const origin: Vec3 = [3, 1, 2];
    g.setFrame(U, V, N, origin);
    g.object.updateMatrixWorld(true);
    const tips = g.arrows.map((a) => world(a.object.children[1]!, [0, 1, 0]));
    expect(tips[0]).toBeCloseToArray(add(origin, scale(U, 1.5)), 1e-6);
    expect(tips[1]).toBeCloseToArray(add(origin, scale(V, 1.5)), 1e-6);
    expect(tips[2]).toBeCloseToArray(add(origin, [-1.5, 0, 0]), 1e-6);
    expect(g.labels.map((l) => l.text)).toEqual(['U', 'V', 'N']);
    expect(g.labels[1]!.object.position.z).toBeGreaterThan(2 + 3); // beyond V's tip
  });

  it('hides the arrow and label of a zero vector', () => {
    const g = createFrameGizmo();
    g.setFrame([1, 0, 0], [0, 0, 0], [0, 0, 1], [0, 0, 0]);
    expect(g.arrows[1]!.object.visible).toBe(false);
    expect(g.labels[1]!.object.visible).toBe(false);
    expect(g.arrows[0]!.object.visible).toBe(true);
  });
});

describe('createFrustum', () => {
  const U: Vec3 = [0, 1, 0], V: Vec3 = [0, 0, 1], N: Vec3 = [-1, 0, 0]; // at +x looking back at O, left-handed
  const eye: Vec3 = [5, 0, 0];

  it("fills its line buffer with frustumSegments' points and puts the body behind the eye", () => {
    const f = createFrustum({ bodySize: 0.4 });
    expect(f.object.visible).toBe(false); // nothing to show before the first setFromCamera
    expect(f.setFromCamera(eye, U, V, N, 0.9, 1.5, 0.5, 5)).toBe(true);
    expect(f.object.visible).toBe(true);
    const lines = f.object.children[0] as Mesh;
    const expected = Array.from(flatten(frustumSegments(frustumCorners(eye, U, V, N, 0.9, 1.5, 0.5, 5)!)));
    expect(positionsOf(lines.geometry)).toBeCloseToArray(expected, 1e-6);
    expect(lines.geometry.boundingSphere!.center.x).toBeLessThan(5); // recomputed, not stale
    const body = f.object.children[1] as Mesh;
    expect(body.position.toArray()).toBeCloseToArray([5.2, 0, 0], 1e-12);
    f.dispose();
  });

  it('hides itself for an impossible camera', () => {
    const f = createFrustum();
    f.setFromCamera(eye, U, V, N, 0.9, 1.5, 0.5, 5);
    expect(f.setFromCamera(eye, U, V, N, 0.9, 1.5, 5, 5)).toBe(false);
    expect(f.object.visible).toBe(false);
  });
});

describe('createGroundGrid', () => {
  it('lies in the plane Oxy (z = 0), not in three.js\'s xz', () => {
    const grid = createGroundGrid({ size: 8, divisions: 4 });
    grid.object.updateMatrixWorld(true);
    const box = new Box3().setFromObject(grid.object);
    expect([box.min.z, box.max.z]).toBeCloseToArray([0, 0], 1e-12);
    expect([box.min.x, box.max.x, box.min.y, box.max.y]).toBeCloseToArray([-4, 4, -4, 4], 1e-12);
  });
});

describe('createTeapot', () => {
  it('stands z-up: `size` tall, lid up (+z), spout along +x', () => {
    const t = createTeapot(2);
    const box = new Box3().setFromObject(t.object);
    expect([box.min.z, box.max.z]).toBeCloseToArray([-1, 1], 1e-6);
    expect(box.max.x).toBeGreaterThan(-box.min.x); // the spout reaches further than the handle
    // The lid's knob is the highest point, on the vertical axis.
    const pos = t.object.geometry.getAttribute('position');
    let top = 0;
    for (let k = 1; k < pos.count; k++) if (pos.getZ(k) > pos.getZ(top)) top = k;
    expect(Math.hypot(pos.getX(top), pos.getY(top))).toBeLessThan(0.05);
    expect(new Box3().setFromObject(createTeapot(2, { onGround: true }).object).min.z).toBeCloseTo(0, 6);
  });
});

describe('createLights', () => {
  it('has a hemisphere light whose sky is +z', () => {
    const lights = createLights();
    const hemi = lights.object.children.find((o) => (o as { isHemisphereLight?: boolean }).isHemisphereLight)!;
    expect(hemi.position.toArray()).toEqual([0, 0, 1]);
  });
});

describe('createPointMarker / createLabel', () => {
  it('moves to the point given', () => {
    const p = createPointMarker();
    p.setPosition([1, 2, 3]);
    expect(p.object.position.toArray()).toEqual([1, 2, 3]);
  });

  it('sizes a label in world units, its width following the text', () => {
    const l = createLabel('P', { height: 0.5 });
    const narrow = l.object.scale.x;
    expect(l.object.scale.y).toBe(0.5);
    l.setText("P' = (1, 2, 3)");
    expect(l.text).toBe("P' = (1, 2, 3)");
    expect(l.object.scale.x).toBeGreaterThan(narrow * 3);
    expect(l.object.scale.y).toBe(0.5);
  });
});

describe('a label stays inside its view', () => {
  it('keeps the anchor where the label fits, and slides it off an edge it would cross', () => {
    expect(anchorInside([100, 100], [40, 20], [0.5, 0.5], [400, 300], 3)).toEqual([0.5, 0.5]);
    // 10 px past the right edge (its right side at 390 + 20 = 410, the limit 397): 13 px back
    expect(anchorInside([390, 100], [40, 20], [0.5, 0.5], [400, 300], 3)[0]).toBeCloseTo(0.5 + 13 / 40, 12);
    // past the top, and past the left edge
    expect(anchorInside([100, 295], [40, 20], [0, 0], [400, 300], 3)[1]).toBeCloseTo(18 / 20, 12);
    expect(anchorInside([5, 100], [40, 20], [0.5, 0.5], [400, 300], 3)[0]).toBeCloseTo(0.5 - 18 / 40, 12);
    // wider than the view: its left edge stays in
    expect(anchorInside([200, 100], [500, 20], [0.5, 0.5], [400, 300], 3)[0]).toBeCloseTo((200 - 3) / 500, 12);
    // a point far out of the view is not pulled in by more than the label's size
    expect(anchorInside([1000, 100], [40, 20], [0.5, 0.5], [400, 300], 3)[0]).toBeCloseTo(1.5 + 3 / 40, 12);
  });

  it('draws each label of a view inside it, from its position projected (as the renderer calls it)', () => {
    const [w, h] = [390, 300];
    const camera = new PerspectiveCamera(45, w / h, 0.1, 100);
    camera.position.set(0, 0, 10);
    camera.updateMatrixWorld();
    const renderer = { getCurrentViewport: (v: Vector4) => v.set(0, 0, w * 2, h * 2), getPixelRatio: () => 2 };
    const halfHeight = Math.tan((45 * Math.PI) / 360) * 10; // world units from the centre to the top edge at the labels' depth
    const positions: Vec3[] = [[halfHeight * (w / h) - 0.1, 0, 0], [0, halfHeight - 0.05, 0], [-halfHeight * (w / h), -halfHeight, 0], [0.3, 0.2, 0]];
    for (const [k, p] of positions.entries()) {
      const l = createLabel(k === 3 ? 'P' : 'j', { height: 0.6, anchor: k === 1 ? [0, 0] : [0.5, 0.5] });
      l.setPosition(p);
      l.object.updateMatrixWorld();
      l.object.onBeforeRender(renderer as never, new Scene(), camera, null as never, null as never, null as never);
      // the label's rectangle on screen, CSS px from the bottom-left corner
      const pxPerUnit = (camera.projectionMatrix.elements[5]! * h) / 2 / 10;
      const ndc = new Vector3(...p).project(camera);
      const [sx, sy] = [((ndc.x + 1) / 2) * w, ((ndc.y + 1) / 2) * h];
      const [lw, lh] = [l.object.scale.x * pxPerUnit, l.object.scale.y * pxPerUnit];
      const left = sx - l.object.center.x * lw, bottom = sy - l.object.center.y * lh;
      expect(left, `label ${k} left`).toBeGreaterThanOrEqual(2.99);
      expect(bottom, `label ${k} bottom`).toBeGreaterThanOrEqual(2.99);
      expect(left + lw, `label ${k} right`).toBeLessThanOrEqual(w - 2.99);
      expect(bottom + lh, `label ${k} top`).toBeLessThanOrEqual(h - 2.99);
      // one well inside keeps the anchor it was given
      if (k === 3) expect(l.object.center.toArray()).toEqual([0.5, 0.5]);
    }
  });
});

describe('createArc', () => {
  it("fills its line with arcPoints' points and puts the head's tip on `to`, pointing along the turn", () => {
    const to: Vec3 = [0, 2, 1];
    const arc = createArc([0, 0, 1], [2, 0, 1], to, [0, 0, 1]);
    const [line, head] = arc.object.children as [Mesh, Mesh];
    const points = arcPoints([0, 0, 1], [2, 0, 1], to, [0, 0, 1])!;
    expect(positionsOf(line.geometry).slice(0, points.length * 3)).toBeCloseToArray(Array.from(flatten(points)), 1e-6);
    expect(line.geometry.drawRange.count).toBe(points.length);
    expect(world(head, [0, 0, 0])).toBeCloseToArray(to, 1e-6);
    const behind = world(head, [0, -1, 0]); // back along its axis: the arc came from +x
    expect(behind[0]).toBeGreaterThan(0);
  });

  it('grows its buffer for a long sweep and hides when degenerate', () => {
    const arc = createArc([0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 0, 1], undefined, { sweep: 6 * Math.PI });
    expect((arc.object.children[0] as Mesh).geometry.drawRange.count).toBe(193);
    arc.update([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0]);
    expect(arc.object.visible).toBe(false);
  });

  it('is a Group that can be added anywhere', () => {
    expect(createArc([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]).object).toBeInstanceOf(Group);
  });
});
