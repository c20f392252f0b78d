/**
 * The slide's triple sum Σᵢ B_l,i(r) [Σⱼ B_m,j(s) (Σₖ B_n,k(t) P_ijk)] (slide "Calcul de
 * déformation") contracted for speed, given weights already evaluated: the plain nested loops
 * (`contractInto`), the sum with its three partials in one pass (`contractWithPartials`, with the
 * sum over k unrolled for 4 nodes), and the power-basis form along k for cubic nets
 * (`cubicPowerBasis`, `contractWithPartialsCubicPower`). The readable forms are ../ffd.ts's
 * `weightedVolume` (the sum) and `deformJacobian` (its partials); each kernel here is tested equal
 * to them (tests/unit/math/kernels/contract.test.ts).
 *
 * Trap: nothing here checks its arguments (lengths, degrees): the callers, the mesh functions of
 * ffd.ts / effd.ts, check once per mesh; `res` and `out` are overwritten. No module-level state,
 * nothing allocated.
 */

/**
 * The slide's triple sum for weights already evaluated (wr, ws, wt), contracted as the slide nests
 * it (over k, then j, then i; k is contiguous in P), written into out[v], out[v+1], out[v+2].
 */
export function contractInto(
  out: Float32Array, v: number, P: Float64Array,
  wr: Float64Array, ws: Float64Array, wt: Float64Array, l: number, m: number, n: number,
): void {
  let X = 0, Y = 0, Z = 0;
  let p = 0;
  for (let i = 0; i <= l; i++) {
    let Xi = 0, Yi = 0, Zi = 0;
    for (let j = 0; j <= m; j++) {
      let Xj = 0, Yj = 0, Zj = 0;
      for (let k = 0; k <= n; k++, p += 3) {
        const w = wt[k]!;
        Xj += w * P[p]!;
        Yj += w * P[p + 1]!;
        Zj += w * P[p + 2]!;
      }
      const w = ws[j]!;
      Xi += w * Xj;
      Yi += w * Yj;
      Zi += w * Zj;
    }
    const w = wr[i]!;
    X += w * Xi;
    Y += w * Yi;
    Z += w * Zi;
  }
  out[v] = X;
  out[v + 1] = Y;
  out[v + 2] = Z;
}

/**
 * The slide's triple sum and its three partial derivatives in one pass, for a net laid out as
 * F[((a·nb + b)·nk + k)·3 + c] (a slowest, k fastest) and the weights wa, wb, wk of its three
 * indices (dwa, dwb, dwk their derivatives): writes into res
 *   res[0..2] = Σ wa wb wk F,  res[3..5] = Σ dwa wb wk F,  res[6..8] = Σ wa dwb wk F,  res[9..11] = Σ wa wb dwk F,
 * summing a from a0 to na − 1 over F from its start. FFD passes (i, j, k) = (a, b, k) on
 * lattice.points; EFFD its folded net. The contraction goes k, then b, then a, so the partials
 * cost (na·nb·nk)·2 + (na·nb)·3 + na·4 multiply-adds per coordinate. Allocation-free.
 */
export function contractWithPartials(
  res: Float64Array, F: Float64Array,
  wa: Float64Array, dwa: Float64Array, a0: number, na: number,
  wb: Float64Array, dwb: Float64Array, nb: number,
  wk: Float64Array, dwk: Float64Array, nk: number,
): void {
  if (nk === 4) {
    contractWithPartialsCubicK(res, F, wa, dwa, a0, na, wb, dwb, nb, wk, dwk);
    return;
  }
  let X = 0, Y = 0, Z = 0, Xa = 0, Ya = 0, Za = 0, Xb = 0, Yb = 0, Zb = 0, Xk = 0, Yk = 0, Zk = 0;
  let p = 0;
  for (let a = a0; a < na; a++) {
    let X1 = 0, Y1 = 0, Z1 = 0, X1b = 0, Y1b = 0, Z1b = 0, X1k = 0, Y1k = 0, Z1k = 0;
    for (let b = 0; b < nb; b++) {
      let X2 = 0, Y2 = 0, Z2 = 0, X2k = 0, Y2k = 0, Z2k = 0;
      for (let k = 0; k < nk; k++, p += 3) {
        const w = wk[k]!, dw = dwk[k]!;
        const Px = F[p]!, Py = F[p + 1]!, Pz = F[p + 2]!;
        X2 += w * Px;
        Y2 += w * Py;
        Z2 += w * Pz;
        X2k += dw * Px;
        Y2k += dw * Py;
        Z2k += dw * Pz;
      }
      const w = wb[b]!, dw = dwb[b]!;
      X1 += w * X2;
      Y1 += w * Y2;
      Z1 += w * Z2;
      X1b += dw * X2;
      Y1b += dw * Y2;
      Z1b += dw * Z2;
      X1k += w * X2k;
      Y1k += w * Y2k;
      Z1k += w * Z2k;
    }
    const w = wa[a]!, dw = dwa[a]!;
    X += w * X1;
    Y += w * Y1;
    Z += w * Z1;
    Xa += dw * X1;
    Ya += dw * Y1;
    Za += dw * Z1;
    Xb += w * X1b;
    Yb += w * Y1b;
    Zb += w * Z1b;
    Xk += w * X1k;
    Yk += w * Y1k;
    Zk += w * Z1k;
  }
  res[0] = X;
  res[1] = Y;
  res[2] = Z;
  res[3] = Xa;
  res[4] = Ya;
  res[5] = Za;
  res[6] = Xb;
  res[7] = Yb;
  res[8] = Zb;
  res[9] = Xk;
  res[10] = Yk;
  res[11] = Zk;
}

// contractWithPartials with the sum over k written out for 4 nodes (cubic in the fastest index,
// the usual 4×4×4 lattice and the lesson's EFFD lattice): the weights stay in registers.
function contractWithPartialsCubicK(
  res: Float64Array, F: Float64Array,
  wa: Float64Array, dwa: Float64Array, a0: number, na: number,
  wb: Float64Array, dwb: Float64Array, nb: number,
  wk: Float64Array, dwk: Float64Array,
): void {
  const w0 = wk[0]!, w1 = wk[1]!, w2 = wk[2]!, w3 = wk[3]!;
  const e0 = dwk[0]!, e1 = dwk[1]!, e2 = dwk[2]!, e3 = dwk[3]!;
  let X = 0, Y = 0, Z = 0, Xa = 0, Ya = 0, Za = 0, Xb = 0, Yb = 0, Zb = 0, Xk = 0, Yk = 0, Zk = 0;
  let p = 0;
  for (let a = a0; a < na; a++) {
    let X1 = 0, Y1 = 0, Z1 = 0, X1b = 0, Y1b = 0, Z1b = 0, X1k = 0, Y1k = 0, Z1k = 0;
    for (let b = 0; b < nb; b++, p += 12) {
      const Ax = F[p]!, Ay = F[p + 1]!, Az = F[p + 2]!, Bx = F[p + 3]!, By = F[p + 4]!, Bz = F[p + 5]!;
      const Cx = F[p + 6]!, Cy = F[p + 7]!, Cz = F[p + 8]!, Dx = F[p + 9]!, Dy = F[p + 10]!, Dz = F[p + 11]!;
      const X2 = w0 * Ax + w1 * Bx + w2 * Cx + w3 * Dx;
      const Y2 = w0 * Ay + w1 * By + w2 * Cy + w3 * Dy;
      const Z2 = w0 * Az + w1 * Bz + w2 * Cz + w3 * Dz;
      const w = wb[b]!, dw = dwb[b]!;
      X1 += w * X2;
      Y1 += w * Y2;
      Z1 += w * Z2;
      X1b += dw * X2;
      Y1b += dw * Y2;
      Z1b += dw * Z2;
      X1k += w * (e0 * Ax + e1 * Bx + e2 * Cx + e3 * Dx);
      Y1k += w * (e0 * Ay + e1 * By + e2 * Cy + e3 * Dy);
      Z1k += w * (e0 * Az + e1 * Bz + e2 * Cz + e3 * Dz);
    }
    const w = wa[a]!, dw = dwa[a]!;
    X += w * X1;
    Y += w * Y1;
    Z += w * Z1;
    Xa += dw * X1;
    Ya += dw * Y1;
    Za += dw * Z1;
    Xb += w * X1b;
    Yb += w * Y1b;
    Zb += w * Z1b;
    Xk += w * X1k;
    Yk += w * Y1k;
    Zk += w * Z1k;
  }
  res[0] = X;
  res[1] = Y;
  res[2] = Z;
  res[3] = Xa;
  res[4] = Ya;
  res[5] = Za;
  res[6] = Xb;
  res[7] = Yb;
  res[8] = Zb;
  res[9] = Xk;
  res[10] = Yk;
  res[11] = Zk;
}

/**
 * For a net cubic in its fastest index (nk = 4), the power-basis form of every column: the cubic
 * Σₖ B_{3,k}(t) Pₖ = c₀ + c₁t + c₂t² + c₃t³ with c₀ = P₀, c₁ = 3(P₁ − P₀), c₂ = 3(P₂ − 2P₁ + P₀),
 * c₃ = P₃ − 3P₂ + 3P₁ − P₀, so that `contractWithPartialsCubicPower` evaluates the value and the
 * t-derivative by Horner's rule (5 multiply-adds per coordinate instead of 8). The differences are
 * of neighbouring control points, so the rounding stays at a few ulps of the net's size.
 * Writes `count` nodes (a multiple of 4) of F into C, same layout.
 */
export function cubicPowerBasis(C: Float64Array, F: Float64Array, count: number): void {
  for (let p = 0; p < count * 3; p += 12) {
    for (let c = 0; c < 3; c++) {
      const P0 = F[p + c]!, P1 = F[p + 3 + c]!, P2 = F[p + 6 + c]!, P3 = F[p + 9 + c]!;
      C[p + c] = P0;
      C[p + 3 + c] = 3 * (P1 - P0);
      C[p + 6 + c] = 3 * (P2 - 2 * P1 + P0);
      C[p + 9 + c] = P3 - 3 * P2 + 3 * P1 - P0;
    }
  }
}

/**
 * contractWithPartials for a net in the power basis of `cubicPowerBasis` (cubic in k): each
 * column's value c₀ + t(c₁ + t(c₂ + t c₃)) and t-derivative c₁ + t(2c₂ + 3t c₃) by Horner's rule,
 * then the same sums over b and a. Same outputs (res[0..11]) up to rounding. Allocation-free.
 */
export function contractWithPartialsCubicPower(
  res: Float64Array, C: Float64Array,
  wa: Float64Array, dwa: Float64Array, a0: number, na: number,
  wb: Float64Array, dwb: Float64Array, nb: number,
  t: number,
): void {
  const t3 = 3 * t;
  let X = 0, Y = 0, Z = 0, Xa = 0, Ya = 0, Za = 0, Xb = 0, Yb = 0, Zb = 0, Xk = 0, Yk = 0, Zk = 0;
  let p = 0;
  for (let a = a0; a < na; a++) {
    let X1 = 0, Y1 = 0, Z1 = 0, X1b = 0, Y1b = 0, Z1b = 0, X1k = 0, Y1k = 0, Z1k = 0;
    for (let b = 0; b < nb; b++, p += 12) {
      const c1x = C[p + 3]!, c1y = C[p + 4]!, c1z = C[p + 5]!;
      const c2x = C[p + 6]!, c2y = C[p + 7]!, c2z = C[p + 8]!;
      const c3x = C[p + 9]!, c3y = C[p + 10]!, c3z = C[p + 11]!;
      const X2 = C[p]! + t * (c1x + t * (c2x + t * c3x));
      const Y2 = C[p + 1]! + t * (c1y + t * (c2y + t * c3y));
      const Z2 = C[p + 2]! + t * (c1z + t * (c2z + t * c3z));
      const w = wb[b]!, dw = dwb[b]!;
      X1 += w * X2;
      Y1 += w * Y2;
      Z1 += w * Z2;
      X1b += dw * X2;
      Y1b += dw * Y2;
      Z1b += dw * Z2;
      X1k += w * (c1x + t * (2 * c2x + t3 * c3x));
      Y1k += w * (c1y + t * (2 * c2y + t3 * c3y));
      Z1k += w * (c1z + t * (2 * c2z + t3 * c3z));
    }
    const w = wa[a]!, dw = dwa[a]!;
    X += w * X1;
    Y += w * Y1;
    Z += w * Z1;
    Xa += dw * X1;
    Ya += dw * Y1;
    Za += dw * Z1;
    Xb += w * X1b;
    Yb += w * Y1b;
    Zb += w * Z1b;
    Xk += w * X1k;
    Yk += w * Y1k;
    Zk += w * Z1k;
  }
  res[0] = X;
  res[1] = Y;
  res[2] = Z;
  res[3] = Xa;
  res[4] = Ya;
  res[5] = Za;
  res[6] = Xb;
  res[7] = Yb;
  res[8] = Zb;
  res[9] = Xk;
  res[10] = Yk;
  res[11] = Zk;
}

