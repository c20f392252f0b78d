// The conversion slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// M is written in the slide's GENERAL form (M44 = q0² + q1² + q2² + q3²), entry by entry as the
// slide "Conversion Quaternion/Matrice de rotation" prints it; the cases as on "Conversion
// Matrice de rotation/Quaternion". No imports: this file is evaluated by the build.
export default {
  q: { tex: '\\mathbf q = [q_0,\\ q_1,\\ q_2,\\ q_3] = [q_0, \\vec q\\,]' },
  M: {
    prefix: '[M] = ',
    matrix: [
      ['q_0^2 + q_1^2 - q_2^2 - q_3^2', '2q_1q_2 - 2q_0q_3', '2q_1q_3 + 2q_0q_2', '0'],
      ['2q_1q_2 + 2q_0q_3', 'q_0^2 - q_1^2 + q_2^2 - q_3^2', '2q_2q_3 - 2q_0q_1', '0'],
      ['2q_1q_3 - 2q_0q_2', '2q_2q_3 + 2q_0q_1', 'q_0^2 - q_1^2 - q_2^2 + q_3^2', '0'],
      ['0', '0', '0', 'q_0^2 + q_1^2 + q_2^2 + q_3^2'],
    ],
  },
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
