/** The cube grid of the projection lesson (shared by lesson.ts and scene.ts). */
import type { Vec3 } from '../../src/math/types';

/** The grid of cubes of the three-axis slide: 2 × 2 × 2 unit cubes filling [2, 4]³. */
export const GRID_LINES = [2, 3, 4] as const;

/** A segment of the cube grid along one axis (0: x, 1: y, 2: z). */
export interface GridSegment {
  readonly axis: 0 | 1 | 2;
  readonly from: Vec3;
  readonly to: Vec3;
}

/** The 27 edges of the grid: for each axis, the 3 × 3 lines along it. */
export const GRID: readonly GridSegment[] = (() => {
  const lo = GRID_LINES[0];
  const hi = GRID_LINES[GRID_LINES.length - 1]!;
  const out: GridSegment[] = [];
  for (const axis of [0, 1, 2] as const) {
    for (const a of GRID_LINES) {
      for (const b of GRID_LINES) {
        const from = [0, 0, 0] as [number, number, number];
        const to = [0, 0, 0] as [number, number, number];
        const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
        from[axis] = lo;
        to[axis] = hi;
        from[u] = to[u] = a;
        from[v] = to[v] = b;
        out.push({ axis, from, to });
      }
    }
  }
  return out;
})();

