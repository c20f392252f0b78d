/**
 * Labelled scene objects every lesson reuses: axes, a frame gizmo, a camera frustum, the
 * ground grid, lights, arrows, points, arcs (and text labels, from label.ts). The teapot is in
 * teapot.ts, its own chunk: TeapotGeometry is loaded only by the scenes that show it.
 *
 * Conventions: the world is z-up (the ground is the plane Oxy); positions and vectors are
 * src/math `Vec3` tuples; angles are radians. Each helper returns a small object
 * `{ object, …update methods, setVisible, dispose }`: add `object` to the scene, call the
 * update methods from the lesson's `update(model)`, then `requestRender()`. The geometry
 * (where the points go) is computed by the pure functions of geometry.ts, tested in Node.
 *
 * Arrows, points and arcs use unlit materials (MeshBasicMaterial, LineBasicMaterial): their
 * colours are exactly those of the formula panels, with or without lights. Only the teapot is
 * lit (add `createLights()`). Lines are 1 CSS px wide (WebGL draws no wider lines); arrows are
 * meshes, thick enough for a projector.
 *
 * No module-level mutable state: every helper owns its geometries and materials, and its
 * `dispose()` frees them (a viewport's `dispose()` also frees whatever is still in its scene).
 */
import {
  BufferAttribute, BufferGeometry, ConeGeometry, CylinderGeometry, Group,
  LineBasicMaterial, LineSegments, Matrix4, Mesh,
  MeshBasicMaterial, SphereGeometry, BoxGeometry, Vector3,
  type ColorRepresentation,
} from 'three';
import type { Vec3 } from '../math/types';
import { add, cross, length as norm, normalize, scale, sub } from '../math/vec3';
import { arcPoints, arrowLayout, flatten, frustumCorners, frustumSegments, type ArcOptions } from './geometry';
import { createLabel, type Label } from './label';
import { AXIS_COLORS, FRAME_COLORS, LABEL_INK } from './colors';
import { createPolyline } from './segments';

export { createLabel, type Label, type LabelOptions } from './label';

export { AXIS_COLORS, FRAME_COLORS } from './colors';
// the ground grid, the lights and the point marker, which the deformation scenes use alone
export * from './markers';

/** What every helper returns. */
import type { Helper } from './helper';
export type { Helper };

// ---------------------------------------------------------------- arrows

/** Thickness of an arrow, world units. */
export interface ArrowStyle {
  /** Radius of the shaft; default 0.025. */
  readonly radius?: number;
  /** Preferred length of the head (never more than 35% of the arrow); default 8 × radius. */
  readonly headLength?: number;
  /** Radius of the head's base; default 3 × radius. */
  readonly headRadius?: number;
}

/** An arrow from one point to another (a vector drawn at a point). */
export interface Arrow extends Helper<Group> {
  /** Redraw from `from` to `to`; a zero vector hides the arrow until it is non-zero again. */
  update(from: Vec3, to: Vec3): void;
  setColor(color: ColorRepresentation): void;
}

/**
 * An arrow (cylinder and cone, unlit) from `from` to `to`.
 * @example const w = createArrow([0, 0, 0], [1, 2, 0], '#b8323f'); scene.add(w.object); w.update(O, p)
 */
export function createArrow(from: Vec3, to: Vec3, color: ColorRepresentation = LABEL_INK, style: ArrowStyle = {}): Arrow {
  const radius = style.radius ?? 0.025;
  const headLength = style.headLength ?? 8 * radius;
  const headRadius = style.headRadius ?? 3 * radius;
  // Unit-length parts along +y from 0 to 1, stretched by scale.y.
  const shaftGeometry = new CylinderGeometry(radius, radius, 1, 12, 1).translate(0, 0.5, 0);
  const headGeometry = new ConeGeometry(headRadius, 1, 16, 1).translate(0, 0.5, 0);
  const material = new MeshBasicMaterial({ color });
  const shaft = new Mesh(shaftGeometry, material);
  const head = new Mesh(headGeometry, material);
  const group = new Group();
  group.add(shaft, head);
  const yAxis = new Vector3(0, 1, 0);
  const direction = new Vector3();
  let wanted = true;
  let degenerate = false;
  const update = (a: Vec3, b: Vec3): void => {
    const layout = arrowLayout(a, b, headLength);
    degenerate = layout === null;
    group.visible = wanted && !degenerate;
    if (layout === null) return;
    group.position.set(a[0], a[1], a[2]);
    group.quaternion.setFromUnitVectors(yAxis, direction.set(...layout.direction));
    shaft.scale.set(1, Math.max(layout.shaftLength, 1e-9), 1);
    head.position.set(0, layout.shaftLength, 0);
    head.scale.set(1, layout.headLength, 1);
  };
  update(from, to);
  return {
    object: group,
    update,
    setColor: (c) => void material.color.set(c),
    setVisible(visible) {
      wanted = visible;
      group.visible = wanted && !degenerate;
    },
    dispose() {
      shaftGeometry.dispose();
      headGeometry.dispose();
      material.dispose();
    },
  };
}

// ---------------------------------------------------------------- axes and frames

/** Options of `createAxes`. */
export interface AxesOptions {
  /** Length of each axis, world units; default 1. */
  readonly length?: number;
  /** Names written at the tips, or null for none; default the slides' i, j, k. */
  readonly labels?: readonly [string, string, string] | null;
  /** Colours of the x, y, z arrows; default `AXIS_COLORS`. */
  readonly colors?: readonly [ColorRepresentation, ColorRepresentation, ColorRepresentation];
  /** Shaft radius; default 1.4% of the length. */
  readonly radius?: number;
  /** Label height; default 22% of the length (at least 0.3). */
  readonly labelHeight?: number;
  /** A small dark sphere at the origin; default true. */
  readonly originDot?: boolean;
  /** Draw the names over everything (an object in front, a house or a teapot, never hides them); default false. */
  readonly labelsOnTop?: boolean;
}

/** The world axes. */
export interface Axes extends Helper<Group> {
  readonly arrows: readonly [Arrow, Arrow, Arrow];
  readonly labels: readonly Label[];
}

/** A colour for the canvas of a label (which needs a CSS string). */
function cssColor(c: ColorRepresentation): string {
  return typeof c === 'string' ? c : typeof c === 'number' ? `#${c.toString(16).padStart(6, '0')}` : `#${c.getHexString()}`;
}

/** Where a label goes beyond the tip of an arrow: `gap` further along its direction. */
function beyondTip(origin: Vec3, vector: Vec3, gap: number): Vec3 {
  const d = normalize(vector);
  const tip = add(origin, vector);
  return d === null ? tip : add(tip, scale(d, gap));
}

/**
 * The axes x, y, z of the world (z up) as arrows of length `length` from the origin, labelled
 * at their tips (i, j, k by default), with a dot at the origin.
 * @example scene.add(createAxes({ length: 2 }).object)
 */
export function createAxes(options: AxesOptions = {}): Axes {
  const length = options.length ?? 1;
  const colors = options.colors ?? AXIS_COLORS;
  const radius = options.radius ?? 0.014 * length;
  const labelHeight = options.labelHeight ?? Math.max(0.22 * length, 0.3);
  const group = new Group();
  group.name = 'axes';
  const unit: readonly Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const arrows = unit.map((e, k) => createArrow([0, 0, 0], scale(e, length), colors[k]!, { radius })) as [Arrow, Arrow, Arrow];
  for (const a of arrows) group.add(a.object);
  const labels: Label[] = [];
  if (options.labels !== null) {
    const names = options.labels ?? ['i', 'j', 'k'];
    unit.forEach((e, k) => {
      const label = createLabel(names[k]!, { color: cssColor(colors[k]!), height: labelHeight, onTop: options.labelsOnTop ?? false });
      label.setPosition(beyondTip([0, 0, 0], scale(e, length), labelHeight * 0.55));
      labels.push(label);
      group.add(label.object);
    });
  }
  let dot: Mesh<SphereGeometry, MeshBasicMaterial> | null = null;
  if (options.originDot !== false) {
    dot = new Mesh(new SphereGeometry(radius * 2.6, 16, 12), new MeshBasicMaterial({ color: LABEL_INK }));
    group.add(dot);
  }
  return {
    object: group,
    arrows,
    labels,
    setVisible: (v) => void (group.visible = v),
    dispose() {
      arrows.forEach((a) => a.dispose());
      labels.forEach((l) => l.dispose());
      dot?.geometry.dispose();
      dot?.material.dispose();
    },
  };
}

/** Options of `createFrameGizmo`. */
export interface FrameGizmoOptions {
  /** Names at the tips; default U, V, N (the slides' camera frame); null for none. */
  readonly labels?: readonly [string, string, string] | null;
  /** Each vector is drawn `length` times its own length; default 1. */
  readonly length?: number;
  /** Colours of the three arrows; default `FRAME_COLORS`. */
  readonly colors?: readonly [ColorRepresentation, ColorRepresentation, ColorRepresentation];
  /** Shaft radius; default 1.4% of the length. */
  readonly radius?: number;
  /** Label height; default 22% of the length (at least 0.3). */
  readonly labelHeight?: number;
}

/** Three labelled vectors at a point: a frame as given, whatever its shape. */
export interface FrameGizmo extends Helper<Group> {
  readonly arrows: readonly [Arrow, Arrow, Arrow];
  readonly labels: readonly Label[];
  /**
   * Draw U, V, N at `origin`: arrows from origin to origin + length·U (and V, N), labels just
   * beyond the tips. Nothing is normalised or assumed: a left-handed frame (the closed-form
   * camera's), a right-handed one (the look-at slide's as written) or a skewed one is drawn as
   * it is; a zero vector hides its arrow and label.
   */
  setFrame(U: Vec3, V: Vec3, N: Vec3, origin: Vec3): void;
}

/**
 * A frame gizmo: three labelled arrows placed by `setFrame` (initially the world axes at O).
 * @example const f = createFrameGizmo({ length: 1.2 }); scene.add(f.object); f.setFrame(U, V, N, eye)
 */
export function createFrameGizmo(options: FrameGizmoOptions = {}): FrameGizmo {
  const length = options.length ?? 1;
  const colors = options.colors ?? FRAME_COLORS;
  const radius = options.radius ?? 0.014 * length;
  const labelHeight = options.labelHeight ?? Math.max(0.22 * length, 0.3);
  const group = new Group();
  group.name = 'frame';
  const arrows = colors.map((c) => createArrow([0, 0, 0], [0, 0, 1], c, { radius })) as [Arrow, Arrow, Arrow];
  for (const a of arrows) group.add(a.object);
  const labels: Label[] = [];
  if (options.labels !== null) {
    const names = options.labels ?? ['U', 'V', 'N'];
    names.forEach((name, k) => {
      const label = createLabel(name, { color: cssColor(colors[k]!), height: labelHeight });
      labels.push(label);
      group.add(label.object);
    });
  }
  const setFrame = (U: Vec3, V: Vec3, N: Vec3, origin: Vec3): void => {
    [U, V, N].forEach((w, k) => {
      const v = scale(w, length);
      arrows[k]!.update(origin, add(origin, v));
      const label = labels[k];
      if (label) {
        label.setPosition(beyondTip(origin, v, labelHeight * 0.55));
        label.object.visible = normalize(v) !== null;
      }
    });
  };
  setFrame([1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]);
  return {
    object: group,
    arrows,
    labels,
    setFrame,
    setVisible: (v) => void (group.visible = v),
    dispose() {
      arrows.forEach((a) => a.dispose());
      labels.forEach((l) => l.dispose());
    },
  };
}

// ---------------------------------------------------------------- camera frustum

/** Options of `createFrustum`. */
export interface FrustumOptions {
  /** Colour of the lines and of the camera body; default the page's ink. */
  readonly color?: ColorRepresentation;
  /** Depth of the camera body (a box behind the eye), world units; default 0.3; 0 for none. */
  readonly bodySize?: number;
}

/** The pyramid a camera sees, and the camera. */
export interface Frustum extends Helper<Group> {
  /**
   * Draw the frustum of a camera at `position` looking along N, U to the right and V up
   * (the slides' frame, left-handed or not), vertical field of view `fovY` (RADIANS),
   * `aspect` = width / height, between the distances `near` and `far`.
   * @returns false (and hides the frustum) when that is no frustum: a zero U, V or N,
   *   fovY outside (0, π), aspect ≤ 0, near < 0 or far ≤ near.
   */
  setFromCamera(position: Vec3, U: Vec3, V: Vec3, N: Vec3, fovY: number, aspect: number, near: number, far: number): boolean;
}

/**
 * A camera drawn in the scene: its frustum as lines (eye to far corners, near and far
 * rectangles, an "up" triangle on the far edge along V) and a small box for its body.
 * @example const fr = createFrustum(); scene.add(fr.object); fr.setFromCamera(eye, U, V, N, rad(50), 4 / 3, 0.5, rho)
 */
export function createFrustum(options: FrustumOptions = {}): Frustum {
  const color = options.color ?? LABEL_INK;
  const bodySize = options.bodySize ?? 0.3;
  const group = new Group();
  group.name = 'frustum';
  const positions = new Float32Array(30 * 3);
  const geometry = new BufferGeometry();
  const attribute = new BufferAttribute(positions, 3);
  geometry.setAttribute('position', attribute);
  const lineMaterial = new LineBasicMaterial({ color });
  const lines = new LineSegments(geometry, lineMaterial);
  group.add(lines);

  let body: Mesh<BoxGeometry, MeshBasicMaterial> | null = null;
  if (bodySize > 0) {
    // Box centred on its own origin, moved behind the eye by setFromCamera.
    body = new Mesh(new BoxGeometry(bodySize * 1.3, bodySize, bodySize), new MeshBasicMaterial({ color, transparent: true, opacity: 0.85 }));
    group.add(body);
  }
  const basis = new Matrix4();
  let wanted = true;
  let degenerate = true;
  group.visible = false;

  const setFromCamera: Frustum['setFromCamera'] = (position, U, V, N, fovY, aspect, near, far) => {
    const corners = frustumCorners(position, U, V, N, fovY, aspect, near, far);
    degenerate = corners === null;
    group.visible = wanted && !degenerate;
    if (corners === null) return false;
    flatten(frustumSegments(corners), positions);
    attribute.needsUpdate = true;
    geometry.computeBoundingSphere(); // or the frustum would be culled by its first position
    if (body) {
      // A box is symmetric, so its orientation only needs x ∥ U, y ∥ V (made ⊥ U), z = x ∧ y
      // (± N): a rotation whatever the frame's handedness.
      const x = normalize(U)!;
      const n = normalize(N)!;
      const y = normalize(sub(V, scale(x, x[0] * V[0] + x[1] * V[1] + x[2] * V[2]))) ?? normalize(cross(n, x)) ?? [0, 0, 1];
      const z = cross(x, y);
      basis.makeBasis(new Vector3(...x), new Vector3(...y), new Vector3(...z));
      body.quaternion.setFromRotationMatrix(basis);
      const centre = sub(position, scale(n, bodySize / 2));
      body.position.set(centre[0], centre[1], centre[2]);
    }
    return true;
  };
  return {
    object: group,
    setFromCamera,
    setVisible(visible) {
      wanted = visible;
      group.visible = wanted && !degenerate;
    },
    dispose() {
      geometry.dispose();
      lineMaterial.dispose();
      body?.geometry.dispose();
      body?.material.dispose();
    },
  };
}

// ---------------------------------------------------------------- points and arcs

/** Options of `createArc`. */
export interface ArcStyle {
  /** A cone at the end showing the direction of turn; default true. */
  readonly arrowHead?: boolean;
  /** Length of that cone, world units; default 0.16 (radius 0.055). */
  readonly headLength?: number;
  /** Signed sweep angle (radians), overriding the angle from `from` to `to` (see `arcPoints`). */
  readonly sweep?: number;
}

/** An arc of a circle about an axis. */
export interface Arc extends Helper<Group> {
  /** Redraw (see `arcPoints`); a degenerate arc (zero normal, a point on the axis) is hidden. */
  update(center: Vec3, from: Vec3, to: Vec3, normal: Vec3, sweep?: number): void;
  setColor(color: ColorRepresentation): void;
}

/**
 * An arc about the axis through `center` along `normal`, from the point `from` turning
 * counterclockwise about `normal` (right-hand rule) to the point `to`, as a line with an
 * arrow head: an angle mark or the path of a rotated point.
 * @example createArc([0, 0, 0], [1, 0, 0], [Math.cos(t), Math.sin(t), 0], [0, 0, 1], '#b8323f')  // θ in Oxy
 */
export function createArc(center: Vec3, from: Vec3, to: Vec3, normal: Vec3, color: ColorRepresentation = LABEL_INK, style: ArcStyle = {}): Arc {
  const group = new Group();
  group.name = 'arc';
  const material = new LineBasicMaterial({ color });
  const line = createPolyline(65, material);
  group.add(line.object);
  const headLength = style.headLength ?? 0.16;
  const headMaterial = new MeshBasicMaterial({ color });
  const head = style.arrowHead === false ? null : new Mesh(new ConeGeometry(headLength * 0.34, headLength, 14, 1).translate(0, -headLength / 2, 0), headMaterial);
  if (head) group.add(head);
  const yAxis = new Vector3(0, 1, 0);
  const tangent = new Vector3();
  let wanted = true;
  let degenerate = false;

  const update: Arc['update'] = (c, a, b, n, sweep = style.sweep) => {
    const options: ArcOptions = sweep === undefined ? {} : { sweep };
    const points = arcPoints(c, a, b, n, options);
    degenerate = points === null || points.length < 2;
    group.visible = wanted && !degenerate;
    if (points === null || points.length < 2) return;
    line.set(points);
    if (head) {
      // Tip at the last point, pointing along the last segment (the direction of turn).
      const end = points[points.length - 1]!;
      const before = points[points.length - 2]!;
      const d = normalize(sub(end, before));
      head.visible = d !== null;
      if (d !== null) {
        head.position.set(end[0], end[1], end[2]);
        head.quaternion.setFromUnitVectors(yAxis, tangent.set(d[0], d[1], d[2]));
        // On a short arc the head shrinks to at most 40% of the arc's length.
        let arcLength = 0;
        for (let k = 1; k < points.length; k++) arcLength += norm(sub(points[k]!, points[k - 1]!));
        head.scale.setScalar(Math.min(1, (0.4 * arcLength) / headLength));
      }
    }
  };
  update(center, from, to, normal);
  return {
    object: group,
    update,
    setColor(c) {
      material.color.set(c);
      headMaterial.color.set(c);
    },
    setVisible(visible) {
      wanted = visible;
      group.visible = wanted && !degenerate;
    },
    dispose() {
      line.dispose();
      head?.geometry.dispose();
      headMaterial.dispose();
    },
  };
}
