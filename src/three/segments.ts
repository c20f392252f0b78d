/**
 * Lines whose points change with the model: `createSegments` (separate segments, given as point
 * pairs: a construction, a wire grid, the paths along a frame's axes) and `createPolyline` (one
 * line through points in order: a sampled path).
 *
 * Both rewrite their buffers in place (an update allocates nothing), draw only what they were
 * last given (the draw range), grow when given more than they hold, and keep their bounding
 * sphere to the drawn points. With a LineDashedMaterial they keep its line distances too (in
 * place: three.js's `computeLineDistances` makes a new attribute, and a new GPU buffer, each time).
 */
import { BufferAttribute, BufferGeometry, Line, LineSegments, Sphere, Vector3, type LineBasicMaterial, type LineDashedMaterial } from 'three';
import type { Vec3 } from '../math/types';
import type { Helper } from './helper';

/** One segment: its two ends. */
export type Segment = readonly [Vec3, Vec3];
/** A colour as three numbers in [0, 1], in three.js's working (linear) colour space: `new Color(c).toArray()`. */
export type RGB = readonly [number, number, number];

export interface Segments extends Helper<LineSegments> {
  /**
   * Draw these segments (and no others). `colors`, one per segment, is for a material with
   * `vertexColors: true`.
   */
  set(segments: readonly Segment[], colors?: readonly RGB[]): void;
  /** How many segments the buffers hold now (they grow as needed). */
  readonly capacity: number;
}

export interface Polyline extends Helper<Line> {
  /** Draw the line through these points, in order (fewer than two: nothing). */
  set(points: readonly Vec3[]): void;
  /** How many points the buffer holds now (it grows as needed). */
  readonly capacity: number;
}

type LineMaterial = LineBasicMaterial | LineDashedMaterial;

const isDashed = (m: LineMaterial): m is LineDashedMaterial => (m as LineDashedMaterial).isLineDashedMaterial === true;

/** The buffers of one line object: positions, and colours and line distances when its material uses them. */
function lineBuffers(material: LineMaterial, vertices: number) {
  const geometry = new BufferGeometry();
  const dashed = isDashed(material);
  const coloured = material.vertexColors;
  let capacity = 0;
  let positions!: Float32Array;
  let colors: Float32Array | null = null;
  let distances: Float32Array | null = null;
  const attach = (n: number) => {
    capacity = n;
    positions = new Float32Array(n * 3);
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    if (coloured) geometry.setAttribute('color', new BufferAttribute((colors = new Float32Array(n * 3)), 3));
    if (dashed) geometry.setAttribute('lineDistance', new BufferAttribute((distances = new Float32Array(n)), 1));
  };
  attach(Math.max(1, vertices));
  const center = new Vector3();
  return {
    geometry,
    dashed,
    get capacity() {
      return capacity;
    },
    get positions() {
      return positions;
    },
    get colors() {
      return colors;
    },
    get distances() {
      return distances;
    },
    /** Room for `n` vertices (growing frees the old GPU buffers: the geometry is disposed, then re-uploaded). */
    reserve(n: number) {
      if (n <= capacity) return;
      geometry.dispose();
      attach(Math.max(n, 2 * capacity));
    },
    /** The first `n` vertices were written: draw them, and bound them. */
    written(n: number) {
      for (const name of ['position', 'color', 'lineDistance']) {
        const a = geometry.getAttribute(name);
        if (a) a.needsUpdate = true;
      }
      geometry.setDrawRange(0, n);
      // the sphere of the drawn points only (three.js's would include the stale ones after them)
      let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
      for (let k = 0; k < 3 * n; k += 3) {
        const x = positions[k]!, y = positions[k + 1]!, z = positions[k + 2]!;
        if (x < minX) minX = x;
        if (x > maxX) maxX = x;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
        if (z < minZ) minZ = z;
        if (z > maxZ) maxZ = z;
      }
      const sphere = (geometry.boundingSphere ??= new Sphere());
      if (n === 0) {
        sphere.makeEmpty();
        return;
      }
      center.set((minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2);
      let r2 = 0;
      for (let k = 0; k < 3 * n; k += 3) {
        const dx = positions[k]! - center.x, dy = positions[k + 1]! - center.y, dz = positions[k + 2]! - center.z;
        r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
      }
      sphere.set(center, Math.sqrt(r2));
    },
  };
}

const writePoint = (out: Float32Array, k: number, p: Vec3 | RGB) => {
  out[3 * k] = p[0];
  out[3 * k + 1] = p[1];
  out[3 * k + 2] = p[2];
};

const distance = (a: Vec3, b: Vec3) => Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);

/**
 * Separate segments redrawn from point pairs, `capacity` of them to begin with. The material
 * becomes the helper's (its `dispose` frees it).
 * @example const dashes = createSegments(4, new LineDashedMaterial({ color, dashSize: 0.14, gapSize: 0.1 })); dashes.set([[P, H], [H, O]])
 */
export function createSegments(capacity: number, material: LineMaterial): Segments {
  const buffers = lineBuffers(material, 2 * capacity);
  const object = new LineSegments(buffers.geometry, material);
  buffers.written(0);
  return {
    object,
    get capacity() {
      return buffers.capacity / 2;
    },
    set(segments, colors) {
      const n = segments.length;
      buffers.reserve(2 * n);
      const { positions, distances } = buffers;
      const out = buffers.colors;
      let along = 0;
      for (let k = 0; k < n; k++) {
        const [a, b] = segments[k]!;
        writePoint(positions, 2 * k, a);
        writePoint(positions, 2 * k + 1, b);
        const c = colors?.[k];
        if (out && c) {
          writePoint(out, 2 * k, c);
          writePoint(out, 2 * k + 1, c);
        }
        if (distances) {
          // running on from one segment to the next, as three.js's computeLineDistances does
          distances[2 * k] = along;
          along += distance(a, b);
          distances[2 * k + 1] = along;
        }
      }
      buffers.written(2 * n);
    },
    setVisible: (visible) => void (object.visible = visible),
    dispose() {
      buffers.geometry.dispose();
      material.dispose();
    },
  };
}

/**
 * A line through points in order, room for `capacity` points to begin with. The material
 * becomes the helper's (its `dispose` frees it).
 * @example const path = createPolyline(65, new LineBasicMaterial({ color })); path.set(samples)
 */
export function createPolyline(capacity: number, material: LineMaterial): Polyline {
  const buffers = lineBuffers(material, capacity);
  const object = new Line(buffers.geometry, material);
  buffers.written(0);
  return {
    object,
    get capacity() {
      return buffers.capacity;
    },
    set(points) {
      const n = points.length < 2 ? 0 : points.length;
      buffers.reserve(n);
      const { positions, distances } = buffers;
      let along = 0;
      for (let k = 0; k < n; k++) {
        writePoint(positions, k, points[k]!);
        if (distances) {
          if (k > 0) along += distance(points[k - 1]!, points[k]!);
          distances[k] = along;
        }
      }
      buffers.written(n);
    },
    setVisible: (visible) => void (object.visible = visible),
    dispose() {
      buffers.geometry.dispose();
      material.dispose();
    },
  };
}
