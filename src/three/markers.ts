/**
 * The ground grid, the lights of lit objects and the dot that marks a point: the helpers every
 * scene uses, apart from helpers.ts (axes, frames, frustum, arrows, arcs, labels), so that a scene
 * that needs only these (ffd, effd) loads only them. helpers.ts re-exports them.
 */
import { DirectionalLight, GridHelper, Group, HemisphereLight, Mesh, MeshBasicMaterial, SphereGeometry, type ColorRepresentation } from 'three';
import type { Vec3 } from '../math/types';
import { LABEL_INK } from './colors';
import type { Helper } from './helper';

/** Options of `createGroundGrid`. */
export interface GroundGridOptions {
  /** Side of the square grid, world units; default 10. */
  readonly size?: number;
  /** Number of cells along a side; default 10 (unit cells for size 10). */
  readonly divisions?: number;
  /** Colour of the two lines through the origin (along x and y); default a soft grey-blue. */
  readonly centerColor?: ColorRepresentation;
  /** Colour of the other lines; default a lighter grey. */
  readonly color?: ColorRepresentation;
}

/**
 * A grid in the ground plane Oxy (z = 0), centred on the origin. three.js's GridHelper lies in
 * the plane xz (its world is y-up), so it is turned by +90° about x: its y becomes our z.
 * @example scene.add(createGroundGrid({ size: 12, divisions: 12 }).object)
 */
export function createGroundGrid(options: GroundGridOptions = {}): Helper<GridHelper> {
  const grid = new GridHelper(options.size ?? 10, options.divisions ?? 10, options.centerColor ?? '#a9b3c1', options.color ?? '#d3d9e1');
  grid.rotation.x = Math.PI / 2;
  grid.name = 'ground-grid';
  return {
    object: grid,
    setVisible: (v) => void (grid.visible = v),
    dispose: () => grid.dispose(),
  };
}

/**
 * Lights for the lit objects (the teapot): a hemisphere light whose sky is +z (its "up" is its
 * position, set to (0, 0, 1), not three.js's default +y) and a white directional key light
 * from above, in front and to the left of the default camera.
 * @example scene.add(createLights().object)
 */
export function createLights(): Helper<Group> {
  const group = new Group();
  group.name = 'lights';
  const hemisphere = new HemisphereLight('#ffffff', '#7d8494', 1.8);
  hemisphere.position.set(0, 0, 1);
  const key = new DirectionalLight('#ffffff', 2.2);
  key.position.set(6, -2, 10);
  key.target.position.set(0, 0, 0);
  group.add(hemisphere, key, key.target);
  return {
    object: group,
    setVisible: (v) => void (group.visible = v),
    dispose() {
      hemisphere.dispose();
      key.dispose();
    },
  };
}

/** Options of `createPointMarker`. */
export interface PointMarkerOptions {
  readonly color?: ColorRepresentation;
  /** Radius of the dot, world units; default 0.07. */
  readonly radius?: number;
}

/** A dot marking a point. */
export interface PointMarker extends Helper<Mesh<SphereGeometry, MeshBasicMaterial>> {
  setPosition(p: Vec3): void;
  setColor(color: ColorRepresentation): void;
}

/**
 * A point drawn as a small unlit sphere.
 * @example const P = createPointMarker({ color: '#b8323f' }); P.setPosition(p); scene.add(P.object)
 */
export function createPointMarker(options: PointMarkerOptions = {}): PointMarker {
  const mesh = new Mesh(new SphereGeometry(options.radius ?? 0.07, 20, 14), new MeshBasicMaterial({ color: options.color ?? LABEL_INK }));
  return {
    object: mesh,
    setPosition: (p) => void mesh.position.set(p[0], p[1], p[2]),
    setColor: (c) => void mesh.material.color.set(c),
    setVisible: (v) => void (mesh.visible = v),
    dispose() {
      mesh.geometry.dispose();
      mesh.material.dispose();
    },
  };
}
