/**
 * The objects of the EFFD lesson, at rest: a cylinder and a vase (a surface of revolution), both
 * from the shared subdivided cylinder of src/three/geometry.ts, standing on the ground inside the
 * lattice's cylinder (z from 0 to HEIGHT). The vase is the cylinder with each horizontal slice
 * scaled to the vase's radius ρ(z), and its side normals those of the surface of revolution,
 * ∝ (cos a, sin a, −ρ′(z)).
 */
import { subdividedCylinder, type TriangleMesh } from '../../src/three/geometry';
import { HEIGHT, type MeshDensity, type ObjectKind } from './lattice';

const CYLINDER_RADIUS = 0.8;
/** Divisions (around, up, cap rings): light, dense (≥ 100,000 vertices), and the coarse one the rest object's wireframe shows. */
const DIVISIONS: Record<MeshDensity | 'ghost', readonly [number, number, number]> = { default: [64, 48, 8], dense: [360, 272, 8], ghost: [24, 12, 2] };

/** The vase's radius at height z: a foot, a belly low down, a neck, a flared lip. */
export function vaseRadius(z: number): number {
  const u = z / HEIGHT;
  return 0.6 + 0.25 * Math.sin(Math.PI * (1.6 * u - 0.1)) + 0.2 * u ** 6;
}
function vaseSlope(z: number): number {
  const u = z / HEIGHT;
  return (0.25 * Math.cos(Math.PI * (1.6 * u - 0.1)) * 1.6 * Math.PI + 1.2 * u ** 5) / HEIGHT;
}

/** The object at rest as flat arrays (positions, unit normals, triangles). */
export function restObject(object: ObjectKind, density: MeshDensity | 'ghost'): TriangleMesh {
  const [around, up, rings] = DIVISIONS[density];
  const mesh = subdividedCylinder(CYLINDER_RADIUS, 0, HEIGHT, around, up, rings);
  if (object === 'cylinder') return mesh;
  const { positions: P, normals: Nm } = mesh;
  for (let v = 0; v < P.length; v += 3) {
    const z = P[v + 2]!;
    const f = vaseRadius(z) / CYLINDER_RADIUS;
    P[v]! *= f;
    P[v + 1]! *= f;
    if (Nm[v + 2] === 0) {
      // a side vertex: the normal of the surface of revolution
      const nx = Nm[v]!, ny = Nm[v + 1]!, nz = -vaseSlope(z);
      const len = Math.hypot(nx, ny, nz);
      Nm[v] = nx / len;
      Nm[v + 1] = ny / len;
      Nm[v + 2] = nz / len;
    }
  }
  return mesh;
}
