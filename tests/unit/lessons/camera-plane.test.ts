// The slide "Calcul du plan de caméra (U, V)" in the two lessons that teach its cases: the camera
// lesson (case 1, N = CO/‖CO‖) shows U, V, N as panels, the look-at lesson (case 2, N chosen)
// compares its N with case 1's from the same eye.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import camera, { compute as cameraCompute } from '../../../lessons/camera/lesson';
import { compute as lookAtCompute } from '../../../lessons/look-at/lesson';
import { cameraMatrix } from '../../../src/math/camera';
import type { Vec3 } from '../../../src/math/types';

const rows = (m: Float64Array): Vec3[] => [0, 1, 2].map((i) => [m[i]!, m[4 + i]!, m[8 + i]!] as Vec3);
const panel = (name: string) => camera.panels.find((p) => p.name === name)!;

describe('camera lesson: case 1 of the camera plane', () => {
  it('the panels U, V, N are the rows of the closed form C, for every position off the poles', () => {
    fc.assert(
      fc.property(fc.integer({ min: 10, max: 200 }), fc.integer({ min: -180, max: 180 }), fc.integer({ min: 1, max: 179 }), (r, theta, phi) => {
        const rho = r / 10;
        const m = cameraCompute({ rho, theta, phi });
        const [U, V, N] = rows(cameraMatrix(rho, (theta * Math.PI) / 180, (phi * Math.PI) / 180));
        expect(panel('U').value(m) as Vec3).toBeCloseToArray(U!, 1e-12);
        expect(panel('V').value(m) as Vec3).toBeCloseToArray(V!, 1e-12);
        expect(panel('N').value(m) as Vec3).toBeCloseToArray(N!, 1e-12);
        expect(m.planeGap!).toBeLessThan(1e-12);
      }),
    );
  });

  it('at the poles N ∧ k = 0: no plane, the panels show nothing, the closed form still has U', () => {
    for (const phi of [0, 180]) {
      const m = cameraCompute({ rho: 8, theta: 30, phi });
      expect(m.plane).toBeNull();
      expect(m.planeGap).toBeNull();
      for (const name of ['U', 'V', 'N']) expect(panel(name).value(m)).toBeNull();
      expect(rows(m.C)[0]).toBeCloseToArray([-Math.sin(Math.PI / 6), Math.cos(Math.PI / 6), 0], 1e-15);
    }
  });
});

describe('look-at lesson: case 2 against case 1 from the same eye', () => {
  it('aiming at O gives the default direction: angle 0', () => {
    const m = lookAtCompute({ eye: [6, 3.5, 4], target: [0, 0, 0] });
    expect(m.defaultN!).toBeCloseToArray(m.N!, 1e-15);
    expect(m.angleToDefault!).toBeLessThan(1e-6);
  });

  it('the angle between the chosen N and CO/‖CO‖, by hand: eye (4, 0, 0), target (0, 4, 0) gives 45°', () => {
    // N = (−1, 1, 0)/√2, default N = (−1, 0, 0): cos = 1/√2
    const m = lookAtCompute({ eye: [4, 0, 0], target: [0, 4, 0] });
    expect(m.defaultN).toEqual([-1, 0, 0]);
    expect(m.angleToDefault!).toBeCloseTo(45, 12);
  });

  it('eye at O: case 1 has no direction', () => {
    const m = lookAtCompute({ eye: [0, 0, 0], target: [1, 1, 1] });
    expect(m.defaultN).toBeNull();
    expect(m.angleToDefault).toBeNull();
  });
});
