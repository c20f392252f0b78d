// The pipeline's formulas as LaTeX, typeset at build time (imported with `?tex`). Each stage's
// matrix depends on the convention: the cases say which, in the order course, opengl, webgpu.
// The convention's names as the URL writes them (conv=), the same in both languages.
const cases = (course: string, gl: string, gpu?: string) =>
  `\\begin{cases} ${course} & \\textsf{course} \\\\ ${gl} & \\textsf{opengl}${gpu ? '' : ', \\textsf{webgpu}'}${gpu ? ` \\\\ ${gpu} & \\textsf{webgpu}` : ''} \\end{cases}`;

export default {
  Mobj: { tex: `[M_{obj}] = ${cases('[M_n]\\cdots[M_1]', '[Y]\\,[M_n]\\cdots[M_1]')}` },
  C: { tex: `[C'] = ${cases('[C] = [M_u][R_u][R_z][T]', '[S]\\,[C]\\,[Y]^{-1}')}` },
  MP: { tex: `[M_P'] = ${cases('[M_P](d)', '[P_{GL}](f_y, a, n, f)', '[D]\\,[P_{GL}]')}` },
  Wd: { tex: '[W_d] = \\operatorname{diag}\\bigl(\\tfrac{1}{a\\,h}, \\tfrac{1}{h}, 1, 1\\bigr),\\ h = d\\tan\\tfrac{f_y}{2}' },
  Vp: { prefix: '[V] = ', matrix: [['\\frac W2', '0', '0', '\\frac W2'], ['0', '-\\frac H2', '0', '\\frac H2'], ['0', '0', '1', '0'], ['0', '0', '0', '1']] },
  P_ocs: { tex: 'P_{ocs} = (x, y, z, 1)' },
  P_wcs: { tex: 'P_{wcs} = [M_{obj}]\\,P_{ocs}' },
  P_ccs: { tex: "P_{ccs} = [C']\\,P_{wcs}" },
  P_clip: { tex: "P_{clip} = [M_P']\\,P_{ccs} = (x_h, y_h, z_h, w)" },
  P_ndc: { tex: 'P_{ndc} = \\left(\\frac{x_h}{w}, \\frac{y_h}{w}, \\frac{z_h}{w}\\right)' },
  // one line: [W_d] is the identity under opengl and webgpu (their NDC are already in [−1, 1]²)
  P_px: { tex: '(p_x, p_y) = [V]\\,[W_d]\\,P_{ndc}' },
  Mu: { tex: '[M_u] = \\operatorname{diag}(-1, 1, 1, 1)' },
  S: { tex: '[S] = \\operatorname{diag}(1, 1, -1, 1)' },
  Y: { tex: '[Y]:\\ (x, y, z) \\mapsto (y, z, x)' },
  D: { tex: "[D]:\\ z' = \\tfrac{z + w}{2}" },
  pixelGap: { tex: '\\max\\,\\bigl(\\|p_{course} - p_{opengl}\\|,\\ \\|p_{course} - p_{webgpu}\\|\\bigr)' },
};
