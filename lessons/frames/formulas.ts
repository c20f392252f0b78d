// The frames slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// The axes are written as the slide writes them: U = c11 i + c12 j + c13 k, and so on.
export default {
  U: { tex: '\\vec U = c_{11}\\,\\vec i + c_{12}\\,\\vec j + c_{13}\\,\\vec k' },
  V: { tex: '\\vec V = c_{21}\\,\\vec i + c_{22}\\,\\vec j + c_{23}\\,\\vec k' },
  N: { tex: '\\vec N = c_{31}\\,\\vec i + c_{32}\\,\\vec j + c_{33}\\,\\vec k' },
  origin: { tex: 'O = (x_O,\\ y_O,\\ z_O)' },
  C: {
    prefix: '[C] = ',
    matrix: [
      ['c_{11}', 'c_{12}', 'c_{13}', '-\\vec U\\cdot O'],
      ['c_{21}', 'c_{22}', 'c_{23}', '-\\vec V\\cdot O'],
      ['c_{31}', 'c_{32}', 'c_{33}', '-\\vec N\\cdot O'],
      ['0', '0', '0', '1'],
    ],
  },
  pWorld: { tex: 'P_{WCS} = (x,\\ y,\\ z)' },
  pObject: { tex: 'P_{OCS} = [C]\\,P_{WCS}' },
  pCamera: { tex: 'P_{CCS} = [C_{cam}]\\,P_{WCS}' },
  RRt: {
    prefix: 'R\\,R^{T} = ',
    matrix: [
      ['\\vec U\\cdot\\vec U', '\\vec U\\cdot\\vec V', '\\vec U\\cdot\\vec N'],
      ['\\vec V\\cdot\\vec U', '\\vec V\\cdot\\vec V', '\\vec V\\cdot\\vec N'],
      ['\\vec N\\cdot\\vec U', '\\vec N\\cdot\\vec V', '\\vec N\\cdot\\vec N'],
    ],
  },
  det: { tex: '\\det R = (\\vec U \\wedge \\vec V)\\cdot\\vec N' },
  Cinv: { tex: '[C]^{-1} = \\begin{bmatrix} R^{-1} & O \\\\ 0\\ \\,0\\ \\,0 & 1 \\end{bmatrix}' },
  pBack: { tex: 'O + u\\,\\vec U + v\\,\\vec V + n\\,\\vec N' },
};
