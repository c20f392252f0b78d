// The projection slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// Matrix entries are written as the slides print them.
export default {
  Mpar: { prefix: '[M_{\\parallel}] = ', matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '0', '0'], ['0', '0', '0', '1']] },
  MP: { prefix: '[M_P] = ', matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '\\frac{1}{d}', '0']] },
  Po: { tex: 'P_o = \\begin{bmatrix} x_0 & y_0 & z & 1 \\end{bmatrix}^{T}' },
  Ph: { tex: '[M]\\,P_o = \\begin{bmatrix} x\' & y\' & z\' & w \\end{bmatrix}^{T}' },
  w: { tex: 'w = \\frac{z}{d}' },
  Pd: { tex: 'P_d = \\Bigl(\\frac{x\'}{w},\\ \\frac{y\'}{w},\\ \\frac{z\'}{w}\\Bigr) = \\Bigl(d\\,\\frac{x_0}{z},\\ d\\,\\frac{y_0}{z},\\ d\\Bigr)' },
  MP3: {
    prefix: '[M_P] = ',
    matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '1', '0'], ['\\frac{1}{d_x}', '\\frac{1}{d_y}', '\\frac{1}{d_z}', '0']],
  },
  Fx: { tex: 'F_x = [M_P]\\,(1, 0, 0, 0)^{T} \\to (d_x, 0, 0)' },
  Fy: { tex: 'F_y = [M_P]\\,(0, 1, 0, 0)^{T} \\to (0, d_y, 0)' },
  Fz: { tex: 'F_z = [M_P]\\,(0, 0, 1, 0)^{T} \\to (0, 0, d_z)' },
};
