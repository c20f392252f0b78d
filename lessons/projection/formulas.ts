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
  // conv=opengl|webgpu, beyond the slides: the frustum through the square on z = d (near n = d, far f), model.ts lessonFrustum
  S: { prefix: '[S] = ', matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '-1', '0'], ['0', '0', '0', '1']] },
  // one line each (the panel's values show the whole matrix): presenting, M_P and its neighbour fit the side together
  MPgl: { tex: '[P_{\\mathrm{GL}}]\\,(x, y, z, 1) = \\bigl(\\tfrac{d}{3}\\,x,\\ \\tfrac{d}{3}\\,y,\\ \\tfrac{n+f}{n-f}\\,z + \\tfrac{2nf}{n-f},\\ -z\\bigr)' },
  D: { prefix: '[D] = ', matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '\\frac12', '\\frac12'], ['0', '0', '0', '1']] },
  MPzo: { tex: '[D][P_{\\mathrm{GL}}]\\,(x, y, z, 1) = \\bigl(\\tfrac{d}{3}\\,x,\\ \\tfrac{d}{3}\\,y,\\ \\tfrac{f}{n-f}\\,z + \\tfrac{nf}{n-f},\\ -z\\bigr)' },
  Pclip: { tex: 'P_{\\mathrm{clip}} = [P]\\,[S]\\,P_o' },
  Pndc: { tex: 'P_{\\mathrm{ndc}} = \\frac{P_{\\mathrm{clip}}}{w} = \\Bigl(\\frac{x_d}{3},\\ \\frac{y_d}{3},\\ z_{\\mathrm{ndc}}\\Bigr)' },
};
