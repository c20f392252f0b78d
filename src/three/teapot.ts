/**
 * The Utah teapot: a lit scene object (`createTeapot`) and a plain TriangleMesh for the
 * deformation lessons (`teapotMesh`). Its own module so that TeapotGeometry (≈ 8 kB) is in the
 * chunks of the scenes that show a teapot only.
 */
import { BufferGeometry, Mesh, MeshStandardMaterial, type ColorRepresentation } from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import type { TriangleMesh } from './geometry';
import type { Helper } from './helper';

/** Options of `createTeapot`. */
export interface TeapotOptions {
  /** Surface colour; default a warm clay. */
  readonly color?: ColorRepresentation;
  /** Subdivisions of each Bézier patch edge; default 6 (1.5k vertices: quick even in software WebGL). */
  readonly segments?: number;
  /** Put its base on the ground z = 0 instead of centring it on the origin; default false. */
  readonly onGround?: boolean;
}

/**
 * The Utah teapot, z-up: lid along +z, spout along +x, handle along −x, `size` world units
 * tall (about 2·size from spout to handle), centred on the origin (or standing on z = 0 with
 * `onGround`). Lit (MeshStandardMaterial): add `createLights()` to the scene.
 * TeapotGeometry is y-up (lid along +y, height 2 × its size parameter), so the geometry is
 * turned by +90° about x.
 * @example scene.add(createTeapot(1.5).object, createLights().object)
 */
export function createTeapot(size = 1, options: TeapotOptions = {}): Helper<Mesh<BufferGeometry, MeshStandardMaterial>> {
  const geometry = new TeapotGeometry(size / 2, options.segments ?? 6);
  geometry.rotateX(Math.PI / 2);
  if (options.onGround) geometry.translate(0, 0, size / 2);
  geometry.computeBoundingSphere();
  const material = new MeshStandardMaterial({ color: options.color ?? '#cf8f52', roughness: 0.5, metalness: 0.05 });
  const mesh = new Mesh(geometry, material);
  mesh.name = 'teapot';
  return {
    object: mesh,
    setVisible: (v) => void (mesh.visible = v),
    dispose() {
      geometry.dispose();
      material.dispose();
    },
  };
}

/**
 * The Utah teapot as a TriangleMesh, z-up (lid along +z, spout along +x), `size` tall, standing
 * on z = 0, its spout-to-handle span centred on x = 0. 32·(segments + 1)² vertices: 8 gives 2,592
 * (light), 56 gives 103,968 (the dense mesh of the lattice lessons).
 */
export function teapotMesh(size: number, segments: number): TriangleMesh {
  const g = new TeapotGeometry(size / 2, segments);
  g.rotateX(Math.PI / 2);
  g.computeBoundingBox();
  const box = g.boundingBox!;
  g.translate(-(box.min.x + box.max.x) / 2, 0, -box.min.z);
  const mesh: TriangleMesh = {
    positions: new Float32Array(g.getAttribute('position').array),
    normals: new Float32Array(g.getAttribute('normal').array),
    indices: new Uint32Array(g.getIndex()!.array),
  };
  g.dispose();
  return mesh;
}
