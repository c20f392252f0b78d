// The homogeneous-matrices slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// The blocks of [M] carry the colours the live cells are tinted with (homogeneous.css).
const R = (i: number, j: number) => `\\textcolor{#1d4ed8}{R_{${i}${j}}}`;
const T = (i: number) => `\\textcolor{#15803d}{T_{${i}4}}`;
const P = (j: number) => `\\textcolor{#c2410c}{P_{4${j}}}`;

export default {
  M: {
    prefix: '[M] = ',
    matrix: [
      [R(1, 1), R(1, 2), R(1, 3), T(1)],
      [R(2, 1), R(2, 2), R(2, 3), T(2)],
      [R(3, 1), R(3, 2), R(3, 3), T(3)],
      [P(1), P(2), P(3), '\\textcolor{#7e22ce}{E_{44}}'],
    ],
  },
  P: { tex: '[P] = \\begin{bmatrix} x & y & z & 1 \\end{bmatrix}^T' },
  Pprime: { tex: "[P'] = [M]\\,[P] = [M_n]\\cdots[M_1]\\,[P]" },
  PprimeT: { tex: "[P']^T = [P]^T\\,[M_1]^T \\cdots [M_n]^T" },
};
