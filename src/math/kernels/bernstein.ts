/**
 * Tuned evaluations of the Bernstein weights B_{n,i}(u) = C(n, i)·uⁱ(1 − u)ⁿ⁻ⁱ (slide "Calcul de
 * déformation"; the readable form is `bernstein` in ../ffd.ts), for the mesh kernels: all n + 1
 * weights of one parameter at once, into a caller-given array, allocating nothing.
 *
 * Trap: these write into `w` (and `dw`) without checking their length or the degree, for speed;
 * the public functions of ffd.ts / effd.ts check before calling them. Each is tested equal to the
 * factorial formula (tests/unit/math/kernels/bernstein.test.ts). No module-level state.
 */

/**
 * w[i] = B_{n,i}(u) for i = 0..n by the de Casteljau recurrence
 * B_{d,i} = (1 − u)·B_{d−1,i} + u·B_{d−1,i−1}.
 * @param w receives the weights (length ≥ n + 1; not checked, for speed).
 * @param n the degree (an integer ≥ 0; not checked).
 * @param u the parameter.
 */
export function fillBernsteinWeights(w: Float64Array, n: number, u: number): void {
  const v = 1 - u;
  w[0] = 1;
  for (let d = 1; d <= n; d++) {
    w[d] = u * w[d - 1]!;
    for (let i = d - 1; i >= 1; i--) w[i] = v * w[i]! + u * w[i - 1]!;
    w[0] = v * w[0]!;
  }
}

/**
 * The Bernstein weights and their derivatives at u, for the Jacobian (slide "Solution : Jacobien de
 * la déformation" applied to the slide's sum): w[i] = B_{n,i}(u) and
 * dw[i] = d/du B_{n,i}(u) = n·(B_{n−1,i−1}(u) − B_{n−1,i}(u)) (B_{n−1,−1} = B_{n−1,n} = 0), both
 * from one run of the de Casteljau recurrence (stopped at degree n − 1 for the derivative).
 * @param w receives B_{n,0..n}(u) (length ≥ n + 1; not checked); dw receives the derivatives.
 * @param n the degree, an integer ≥ 1 (not checked).
 * @param u the parameter.
 */
export function fillBernsteinWeightsAndDerivatives(w: Float64Array, dw: Float64Array, n: number, u: number): void {
  const v = 1 - u;
  w[0] = 1;
  for (let d = 1; d < n; d++) {
    w[d] = u * w[d - 1]!;
    for (let i = d - 1; i >= 1; i--) w[i] = v * w[i]! + u * w[i - 1]!;
    w[0] = v * w[0]!;
  }
  dw[0] = -n * w[0]!;
  for (let i = 1; i < n; i++) dw[i] = n * (w[i - 1]! - w[i]!);
  dw[n] = n * w[n - 1]!;
  w[n] = u * w[n - 1]!;
  for (let i = n - 1; i >= 1; i--) w[i] = v * w[i]! + u * w[i - 1]!;
  w[0] = v * w[0]!;
}

/**
 * fillBernsteinWeightsAndDerivatives writing into one table at an offset: T[o + i] = B_{n,i}(u)
 * and T[o + n + 1 + i] = d/du B_{n,i}(u), i = 0..n, by the same operations in the same order (the
 * same numbers, bit for bit; tested). For the drag tables of ./vertex-tables.ts, where a call of
 * TypedArray.set per row would cost more than the row.
 */
export function fillBernsteinWeightsAndDerivativesAt(T: Float64Array, o: number, n: number, u: number): void {
  const v = 1 - u, e = o + n + 1;
  T[o] = 1;
  for (let d = 1; d < n; d++) {
    T[o + d] = u * T[o + d - 1]!;
    for (let i = d - 1; i >= 1; i--) T[o + i] = v * T[o + i]! + u * T[o + i - 1]!;
    T[o] = v * T[o]!;
  }
  T[e] = -n * T[o]!;
  for (let i = 1; i < n; i++) T[e + i] = n * (T[o + i - 1]! - T[o + i]!);
  T[e + n] = n * T[o + n - 1]!;
  T[o + n] = u * T[o + n - 1]!;
  for (let i = n - 1; i >= 1; i--) T[o + i] = v * T[o + i]! + u * T[o + i - 1]!;
  T[o] = v * T[o]!;
}

/** C(n, i) for i = 0..n, by Pascal's rule (exact in doubles for any degree a lattice uses). */
export function binomialRow(n: number): Float64Array {
  const c = new Float64Array(n + 1);
  c[0] = 1;
  for (let d = 1; d <= n; d++) for (let i = d; i >= 1; i--) c[i] = c[i]! + c[i - 1]!;
  return c;
}

/**
 * w[i] = C(n, i)·uⁱ·(1 − u)ⁿ⁻ⁱ, the slide's formula with the powers built up incrementally: 3n
 * multiplications where the de Casteljau recurrence takes n(n + 1), which matters for l = 8 around
 * the axis of EFFD. The two agree to a few ulps (both are tested against the factorial formula).
 * @param w receives the weights (length ≥ n + 1; not checked).
 * @param binomials C(n, 0..n) (binomialRow(n)).
 */
export function fillBernsteinByPowers(w: Float64Array, binomials: Float64Array, n: number, u: number): void {
  const v = 1 - u;
  let p = 1;
  for (let i = 0; i <= n; i++, p *= u) w[i] = p;
  let q = 1;
  for (let i = n; i >= 0; i--, q *= v) w[i] = w[i]! * q * binomials[i]!;
}
