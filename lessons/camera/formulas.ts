// The camera slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// Matrix entries are written exactly as the slides print them ("transformation inverse" forms).
export default {
  T: { prefix: '[T] = ', matrix: [['1', '0', '0', '-x_0'], ['0', '1', '0', '-y_0'], ['0', '0', '1', '-z_0'], ['0', '0', '0', '1']] },
  Rz: {
    prefix: '[R_z] = ',
    matrix: [['\\sin\\theta', '-\\cos\\theta', '0', '0'], ['\\cos\\theta', '\\sin\\theta', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '0', '1']],
  },
  Ru: {
    prefix: '[R_u] = ',
    matrix: [['1', '0', '0', '0'], ['0', '-\\cos\\varphi', '\\sin\\varphi', '0'], ['0', '-\\sin\\varphi', '-\\cos\\varphi', '0'], ['0', '0', '0', '1']],
  },
  Mu: { prefix: '[M_u] = ', matrix: [['-1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '0', '1']] },
  product: { tex: '[C] = [M_u]\\,[R_u]\\,[R_z]\\,[T]' },
  C: {
    prefix: '[C] = ',
    matrix: [
      ['-\\sin\\theta', '\\cos\\theta', '0', '0'],
      ['-\\cos\\varphi\\cos\\theta', '-\\cos\\varphi\\sin\\theta', '\\sin\\varphi', '0'],
      ['-\\sin\\varphi\\cos\\theta', '-\\sin\\varphi\\sin\\theta', '-\\cos\\varphi', '\\rho'],
      ['0', '0', '0', '1'],
    ],
  },
  maxDiff: { tex: '\\max_{i,j}\\,\\bigl|\\,([M_u][R_u][R_z][T])_{ij} - C_{ij}\\bigr|' },
  frame: { tex: '\\vec U = (-\\sin\\theta,\\ \\cos\\theta,\\ 0)' },
  // slide "Calcul du plan de caméra (U, V)", case 1: default viewing direction CO
  planeN: { tex: '\\vec N = \\dfrac{\\overrightarrow{CO}}{\\|\\overrightarrow{CO}\\|}' },
  planeU: { tex: '\\vec U = \\dfrac{\\vec N\\wedge\\vec k}{\\|\\vec N\\wedge\\vec k\\|}' },
  planeV: { tex: '\\vec V = \\vec U\\wedge\\vec N' },
  // conv=opengl|webgpu, beyond the slides: the depth flip, the annex's z-up → y-up swap, the view matrix
  S: { prefix: '[S] = ', matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '-1', '0'], ['0', '0', '0', '1']] },
  Y: { prefix: '[Y] = ', matrix: [['0', '1', '0', '0'], ['0', '0', '1', '0'], ['1', '0', '0', '0'], ['0', '0', '0', '1']] },
  View: { tex: '[\\mathrm{View}] = [S]\\,[C]\\,[Y]^{-1}' },
};
