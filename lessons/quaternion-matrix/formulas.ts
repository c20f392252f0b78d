// The conversion slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// M is written in the slide's GENERAL form (M44 = q0² + q1² + q2² + q3²), entry by entry as the
// slide "Conversion Quaternion/Matrice de rotation" prints it; the cases as on "Conversion
// Matrice de rotation/Quaternion". No imports: this file is evaluated by the build.

/**
 * The general form's entries, each on two lines (its two halves, the second going on with its
 * sign): the matrix is then half as wide, and is read whole at 18 px beside the view on a 1024×768
 * projector, and in a laptop's or a phone's column. Each entry is linked to its live cell (as the
 * kit's `matrix` form does), the rows a little apart so that the two lines of an entry read as one
 * (KaTeX takes a row's gap as its least depth below the baseline, hence 1.2em for two-line rows).
 */
const M_ENTRIES: readonly (readonly string[])[][] = [
  [['q_0^2 + q_1^2', '- q_2^2 - q_3^2'], ['2q_1q_2', '- 2q_0q_3'], ['2q_1q_3', '+ 2q_0q_2'], ['0']],
  [['2q_1q_2', '+ 2q_0q_3'], ['q_0^2 - q_1^2', '+ q_2^2 - q_3^2'], ['2q_2q_3', '- 2q_0q_1'], ['0']],
  [['2q_1q_3', '- 2q_0q_2'], ['2q_2q_3', '+ 2q_0q_1'], ['q_0^2 - q_1^2', '- q_2^2 + q_3^2'], ['0']],
  [['0'], ['0'], ['0'], ['q_0^2 + q_1^2', '+ q_2^2 + q_3^2']],
];
const entryTex = (lines: readonly string[]) => (lines.length > 1 ? `\\begin{gathered}${lines[0]} \\\\ {}${lines[1]}\\end{gathered}` : lines[0]!);
const generalForm = M_ENTRIES.map((row, i) => row.map((e, j) => `\\htmlData{entry=${i + 1}-${j + 1}}{${entryTex(e)}}`).join(' & ')).join(' \\\\[1.2em] ');

export default {
  q: { tex: '\\mathbf q = [q_0,\\ q_1,\\ q_2,\\ q_3] = [q_0, \\vec q\\,]' },
  // (the panel's caption names it [M]: without "[M] =" before it, it fits a 1024×768 projector's side column)
  M: { tex: `\\begin{bmatrix} ${generalForm} \\end{bmatrix}` },
  pivot: { tex: '\\begin{gathered}\\bigl(\\operatorname{Trace}(M),\\ M_{11},\\ M_{22},\\ M_{33}\\bigr) \\\\ \\operatorname{Trace}(M) = M_{11} + M_{22} + M_{33}\\end{gathered}' },
  qBack: { tex: '\\mathbf q \\leftarrow \\operatorname{arg\\,max}\\bigl(\\operatorname{Trace}(M), M_{11}, M_{22}, M_{33}\\bigr)' },
  qTrace: {
    tex: '\\begin{gathered}q_0 = \\tfrac12\\sqrt{\\operatorname{Trace}(M) + 1} \\\\ q_1 = \\frac{M_{32} - M_{23}}{4q_0},\\ q_2 = \\frac{M_{13} - M_{31}}{4q_0},\\ q_3 = \\frac{M_{21} - M_{12}}{4q_0}\\end{gathered}',
  },
  errTrace: { tex: '\\begin{gathered}\\min\\bigl(\\|\\mathbf q_{\\text{Trace}} - \\hat{\\mathbf q}\\|,\\ \\|\\mathbf q_{\\text{Trace}} + \\hat{\\mathbf q}\\|\\bigr) \\\\ \\hat{\\mathbf q} = \\mathbf q / \\|\\mathbf q\\|\\end{gathered}' },
  errPivot: { tex: '\\min\\bigl(\\|\\mathbf q_{\\text{pivot}} - \\hat{\\mathbf q}\\|,\\ \\|\\mathbf q_{\\text{pivot}} + \\hat{\\mathbf q}\\|\\bigr)' },
  det: { tex: '\\det R,\\quad R = M / M_{44}' },
  orthoError: { tex: '\\max_{i,j}\\,\\bigl|(R^{\\mathsf T} R - I)_{ij}\\bigr|' },
};
