// Central finite differences: the independent reference for every Jacobian the tests check
// (src/math/barr.ts, the barr lesson's compute).
import type { Mat3, Vec3 } from '../../src/math/types';

/** Column j = (F(p + h eⱼ) − F(p − h eⱼ)) / 2h, column-major like a Mat3. */
export function jacobianFD(F: (p: Vec3) => Vec3, p: Vec3, h = 1e-6): Mat3 {
  const J = new Float64Array(9);
  for (let j = 0; j < 3; j++) {
    const plus = [...p] as [number, number, number];
    const minus = [...p] as [number, number, number];
    plus[j] += h;
    minus[j] -= h;
    const fp = F(plus), fm = F(minus);
    for (let i = 0; i < 3; i++) J[j * 3 + i] = (fp[i]! - fm[i]!) / (2 * h);
  }
  return J;
}
