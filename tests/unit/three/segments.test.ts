// Tests of src/three/segments.ts in Node (three.js objects and buffers need no WebGL): what is
// drawn is exactly what was last given, in place, growing when needed, with the bounding sphere
// of the drawn points, per-segment colours and in-place dash distances.
import { BufferAttribute, BufferGeometry, Color, Line, LineBasicMaterial, LineDashedMaterial, LineSegments, Vector3 } from 'three';
import { describe, expect, it, vi } from 'vitest';
import type { Vec3 } from '../../../src/math/types';
import { createPolyline, createSegments, type Segment } from '../../../src/three/segments';

const drawn = (geometry: BufferGeometry) => {
  const a = geometry.getAttribute('position');
  const n = geometry.drawRange.count;
  return Array.from({ length: n }, (_, k) => [a.getX(k), a.getY(k), a.getZ(k)]);
};

describe('createSegments', () => {
  it('draws exactly the segments it was last given, in the same buffer', () => {
    const s = createSegments(3, new LineBasicMaterial({ color: '#123456' }));
    expect(s.object).toBeInstanceOf(LineSegments);
    expect(s.object.geometry.drawRange.count).toBe(0);
    const buffer = s.object.geometry.getAttribute('position') as BufferAttribute;
    s.set([[[0, 0, 0], [1, 0, 0]], [[1, 0, 0], [1, 2, 0]], [[1, 2, 0], [1, 2, 3]]]);
    expect(drawn(s.object.geometry)).toEqual([[0, 0, 0], [1, 0, 0], [1, 0, 0], [1, 2, 0], [1, 2, 0], [1, 2, 3]]);
    const version = buffer.version;
    s.set([[[5, 5, 5], [6, 5, 5]]]);
    expect(drawn(s.object.geometry)).toEqual([[5, 5, 5], [6, 5, 5]]);
    expect(s.object.geometry.getAttribute('position')).toBe(buffer); // rewritten in place
    expect(buffer.version).toBeGreaterThan(version); // and uploaded again
    s.set([]);
    expect(s.object.geometry.drawRange.count).toBe(0);
  });

  it('bounds only the drawn points', () => {
    const s = createSegments(2, new LineBasicMaterial());
    s.set([[[-10, 0, 0], [10, 0, 0]], [[0, 0, 0], [0, 0, 40]]]);
    s.set([[[1, 1, 1], [3, 1, 1]]]);
    const sphere = s.object.geometry.boundingSphere!;
    expect(sphere.center.toArray()).toEqual([2, 1, 1]);
    expect(sphere.radius).toBeCloseTo(1, 12);
    // the same as three.js computes for those two points alone
    const reference = new BufferGeometry().setFromPoints([new Vector3(1, 1, 1), new Vector3(3, 1, 1)]);
    reference.computeBoundingSphere();
    expect(sphere.radius).toBeCloseTo(reference.boundingSphere!.radius, 12);
  });

  it('grows when given more than it holds, freeing the old GPU buffers once', () => {
    const s = createSegments(1, new LineBasicMaterial());
    const freed = vi.fn();
    s.object.geometry.addEventListener('dispose', freed);
    const many: Segment[] = Array.from({ length: 5 }, (_, k) => [[k, 0, 0], [k, 1, 0]]);
    s.set(many);
    expect(s.capacity).toBeGreaterThanOrEqual(5);
    expect(freed).toHaveBeenCalledTimes(1);
    expect(drawn(s.object.geometry)).toEqual(many.flatMap(([a, b]) => [a, b]));
    s.set(many.slice(0, 2));
    expect(freed).toHaveBeenCalledTimes(1);
  });

  it('gives each segment its colour with a vertex-coloured material', () => {
    const s = createSegments(2, new LineBasicMaterial({ vertexColors: true }));
    const red = new Color('#c62828').toArray() as [number, number, number];
    const blue = new Color('#1565c0').toArray() as [number, number, number];
    s.set([[[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 0, 1]]], [red, blue]);
    const c = s.object.geometry.getAttribute('color');
    const colour = (k: number) => [c.getX(k), c.getY(k), c.getZ(k)];
    for (const [k, want] of [[0, red], [1, red], [2, blue], [3, blue]] as const) expect(colour(k)).toBeCloseToArray(want, 1e-6);
    expect(createSegments(1, new LineBasicMaterial()).object.geometry.getAttribute('color')).toBeUndefined();
  });

  it('keeps a dashed material’s line distances in place, as three.js computes them', () => {
    const s = createSegments(2, new LineDashedMaterial({ dashSize: 0.1, gapSize: 0.1 }));
    const distances = s.object.geometry.getAttribute('lineDistance');
    s.set([[[0, 0, 0], [3, 4, 0]], [[1, 1, 1], [1, 1, 3]]]);
    expect(s.object.geometry.getAttribute('lineDistance')).toBe(distances);
    expect(Array.from(distances.array).slice(0, 4)).toEqual([0, 5, 5, 7]);
    // what three.js's own computeLineDistances gives
    const reference = new LineSegments(new BufferGeometry().setFromPoints([[0, 0, 0], [3, 4, 0], [1, 1, 1], [1, 1, 3]].map((p) => new Vector3(...p))));
    reference.computeLineDistances();
    expect(Array.from(reference.geometry.getAttribute('lineDistance').array)).toEqual([0, 5, 5, 7]);
  });

  it('dispose frees its geometry and its material; setVisible shows and hides', () => {
    const material = new LineBasicMaterial();
    const s = createSegments(1, material);
    const freed = vi.fn();
    s.object.geometry.addEventListener('dispose', freed);
    material.addEventListener('dispose', freed);
    s.setVisible(false);
    expect(s.object.visible).toBe(false);
    s.setVisible(true);
    expect(s.object.visible).toBe(true);
    s.dispose();
    expect(freed).toHaveBeenCalledTimes(2);
  });
});

describe('createPolyline', () => {
  it('draws the line through its points in order, growing as needed', () => {
    const p = createPolyline(2, new LineBasicMaterial());
    expect(p.object).toBeInstanceOf(Line);
    const points: Vec3[] = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 1]];
    p.set(points);
    expect(drawn(p.object.geometry)).toEqual(points);
    expect(p.capacity).toBeGreaterThanOrEqual(4);
    p.set(points.slice(0, 2));
    expect(drawn(p.object.geometry)).toEqual(points.slice(0, 2));
    p.set([[9, 9, 9]]); // one point is no line
    expect(p.object.geometry.drawRange.count).toBe(0);
  });

  it('with a dashed material the distances run along the line', () => {
    const p = createPolyline(3, new LineDashedMaterial());
    p.set([[0, 0, 0], [3, 4, 0], [3, 4, 2]]);
    expect(Array.from(p.object.geometry.getAttribute('lineDistance').array)).toEqual([0, 5, 7]);
  });
});
