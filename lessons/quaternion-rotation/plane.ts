/**
 * A small aeroplane for the orientation sections: nose along +x (i), left wing along +y (j),
 * fin up along +z (k), so roll turns about its length, pitch about its wings and yaw about its
 * fin. Built from boxes and a cone (three.js only: no DOM, safe in a worker). `ghost` gives a
 * see-through copy for the orientations compared with it.
 */
import { BoxGeometry, ConeGeometry, Group, Mesh, MeshStandardMaterial, type BufferGeometry } from 'three';
import { toThreeQuaternion } from '../../src/three/convert';
import type { Quat, Vec3 } from '../../src/math/types';

export interface Plane {
  readonly object: Group;
  /** Orient the plane by a unit quaternion (scalar first) and place its centre. */
  set(q: Quat, at: Vec3): void;
  setVisible(visible: boolean): void;
  dispose(): void;
}

/** Colours: the body in the page's ink, wings in orange, fin in teal (none of them an axis colour). */
export function createPlane(options: { ghost?: boolean; scale?: number; wingColor?: string; bodyColor?: string } = {}): Plane {
  const s = options.scale ?? 1;
  const ghost = options.ghost ?? false;
  const material = (color: string) =>
    new MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05, transparent: ghost, opacity: ghost ? 0.28 : 1, depthWrite: !ghost });
  const body = material(options.bodyColor ?? '#dfe4ec');
  const wing = material(options.wingColor ?? '#e65100');
  const fin = material('#00838f');
  const geometries: BufferGeometry[] = [];
  const part = (g: BufferGeometry, m: MeshStandardMaterial, x: number, y: number, z: number): Mesh => {
    geometries.push(g);
    const mesh = new Mesh(g, m);
    mesh.position.set(x * s, y * s, z * s);
    if (ghost) mesh.renderOrder = 5;
    return mesh;
  };
  const group = new Group();
  // fuselage from x = −1.1 to 1.1, then a nose cone to x = 1.6 (BODY_NOSE in lesson.ts)
  group.add(part(new BoxGeometry(2.2 * s, 0.32 * s, 0.32 * s), body, 0, 0, 0));
  group.add(part(new ConeGeometry(0.2 * s, 0.5 * s, 16).rotateZ(-Math.PI / 2), body, 1.35, 0, 0));
  // wings to y = ±1.1 (BODY_WING), a little forward of the middle
  group.add(part(new BoxGeometry(0.55 * s, 2.2 * s, 0.06 * s), wing, 0.15, 0, 0));
  // tail plane and fin at the back
  group.add(part(new BoxGeometry(0.3 * s, 0.9 * s, 0.05 * s), wing, -0.95, 0, 0));
  group.add(part(new BoxGeometry(0.35 * s, 0.05 * s, 0.55 * s), fin, -0.95, 0, 0.42));
  return {
    object: group,
    set(q, at) {
      toThreeQuaternion(q, group.quaternion);
      group.position.set(at[0], at[1], at[2]);
    },
    setVisible: (v) => void (group.visible = v),
    dispose() {
      geometries.forEach((g) => g.dispose());
      [body, wing, fin].forEach((m) => m.dispose());
    },
  };
}
