/**
 * Per-vertex writers of the normals (slides "Calcul de la normale au point déformé", "Matrice des
 * cofacteurs": N = det(J)·ᵗ[J⁻¹]·n = J̃ n, normalised for shading) and of the drag's normal basis,
 * from the partials of the sum that kernels/contract.ts gives (res[3..11]).
 * The readable form is barr.ts's `deformNormal(deformJacobian(lattice, X), n)`; the mesh functions
 * built on these writers are tested equal to it.
 *
 * Trap: out-of-range offsets are not checked (the mesh functions check the arrays once). No
 * module-level state, nothing allocated.
 */

/**
 * The normal N = J̃ n for a Jacobian J = M·D, M = [Xa Xb Xk] the partials of the sum in its three
 * parameters (columns, res[3..11] of contractWithPartials) and D the parameters' gradients (rows):
 * since the cofactor matrix is multiplicative, J̃ = M̃·D̃, and M̃'s columns are Xb∧Xk, Xk∧Xa, Xa∧Xb,
 * so N = m₀ (Xb∧Xk) + m₁ (Xk∧Xa) + m₂ (Xa∧Xb) with (m₀, m₁, m₂) = D̃ n, which the caller computes
 * (one form per lattice kind). Writes N/‖N‖ at out[v..v+2] (0, 0, 0 where N = 0: a fold of the
 * lattice, where the deformed surface has no normal).
 */
export function writeCofactorNormal(out: Float32Array, v: number, res: Float64Array, m0: number, m1: number, m2: number): void {
  const ax = res[3]!, ay = res[4]!, az = res[5]!;
  const bx = res[6]!, by = res[7]!, bz = res[8]!;
  const kx = res[9]!, ky = res[10]!, kz = res[11]!;
  const Nx = m0 * (by * kz - bz * ky) + m1 * (ky * az - kz * ay) + m2 * (ay * bz - az * by);
  const Ny = m0 * (bz * kx - bx * kz) + m1 * (kz * ax - kx * az) + m2 * (az * bx - ax * bz);
  const Nz = m0 * (bx * ky - by * kx) + m1 * (kx * ay - ky * ax) + m2 * (ax * by - ay * bx);
  writeUnit(out, v, Nx, Ny, Nz);
}

/** Writes (x, y, z)/‖(x, y, z)‖ at out[v..v+2], or 0, 0, 0 for the zero (or non-finite) vector. */
export function writeUnit(out: Float32Array, v: number, x: number, y: number, z: number): void {
  const len = Math.sqrt(x * x + y * y + z * z);
  if (len > 0 && len < Infinity) {
    const inv = 1 / len; // one division, not three (the result is stored in Float32 anyway)
    out[v] = x * inv;
    out[v + 1] = y * inv;
    out[v + 2] = z * inv;
  } else {
    out[v] = 0;
    out[v + 1] = 0;
    out[v + 2] = 0;
  }
}


/** Floats per vertex in a normal basis (controlPointNormalBasis, handleNormalBasis of effd.ts). */
export const NORMAL_BASIS_STRIDE = 6;

/**
 * Writes one vertex's normal basis at out[o..o+5]: N₀ and U such that the normal after a move Δ
 * of the dragged point is N₀ + U∧Δ (see controlPointNormalBasis), from the partials a, b, c of the
 * sum at M[p..p+8] (p = 3 for res[3..11] of the contractions, 9v for the drag tables), m = D̃ n and
 * the gradient g of the dragged point's weight in the same parameters:
 * N₀ = m₀ b∧c + m₁ c∧a + m₂ a∧b,  U = m₀ (g₂b − g₁c) + m₁ (g₀c − g₂a) + m₂ (g₁a − g₀b).
 */
export function writeNormalBasisAt(
  out: Float32Array, o: number, M: Float64Array, p: number, m0: number, m1: number, m2: number, g0: number, g1: number, g2: number,
): void {
  const ax = M[p]!, ay = M[p + 1]!, az = M[p + 2]!;
  const bx = M[p + 3]!, by = M[p + 4]!, bz = M[p + 5]!;
  const cx = M[p + 6]!, cy = M[p + 7]!, cz = M[p + 8]!;
  out[o] = m0 * (by * cz - bz * cy) + m1 * (cy * az - cz * ay) + m2 * (ay * bz - az * by);
  out[o + 1] = m0 * (bz * cx - bx * cz) + m1 * (cz * ax - cx * az) + m2 * (az * bx - ax * bz);
  out[o + 2] = m0 * (bx * cy - by * cx) + m1 * (cx * ay - cy * ax) + m2 * (ax * by - ay * bx);
  out[o + 3] = m0 * (g2 * bx - g1 * cx) + m1 * (g0 * cx - g2 * ax) + m2 * (g1 * ax - g0 * bx);
  out[o + 4] = m0 * (g2 * by - g1 * cy) + m1 * (g0 * cy - g2 * ay) + m2 * (g1 * ay - g0 * by);
  out[o + 5] = m0 * (g2 * bz - g1 * cz) + m1 * (g0 * cz - g2 * az) + m2 * (g1 * az - g0 * bz);
}

/** The basis of a vertex where the map is the identity (outside the lattice): N₀ = n, U = 0. */
export function writeIdentityNormalBasis(out: Float32Array, o: number, nx: number, ny: number, nz: number): void {
  out[o] = nx;
  out[o + 1] = ny;
  out[o + 2] = nz;
  out[o + 3] = out[o + 4] = out[o + 5] = 0;
}

