// The quaternion slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// Bold p, q are quaternions, arrows their vector parts; the product is the slide's
// "Lois de compositions" form; the pair form is the annex's Python class (__mul__).
export default {
  p: { tex: '\\mathbf p = [p_0, \\vec p\\,] = p_0 + p_1\\mathbf i + p_2\\mathbf j + p_3\\mathbf k' },
  q: { tex: '\\mathbf q = [q_0, \\vec q\\,] = q_0 + q_1\\mathbf i + q_2\\mathbf j + q_3\\mathbf k' },
  sum: { tex: '\\mathbf p + \\mathbf q = [p_0 + q_0,\\ \\vec p + \\vec q\\,]' },
  pq: { tex: '\\mathbf{pq} = [p_0q_0 - \\vec p\\cdot\\vec q,\\ q_0\\vec p + p_0\\vec q + \\vec p\\wedge\\vec q\\,]' },
  qp: { tex: '\\mathbf{qp} = [p_0q_0 - \\vec p\\cdot\\vec q,\\ q_0\\vec p + p_0\\vec q - \\vec p\\wedge\\vec q\\,]' },
  diff: { tex: '\\mathbf{pq} - \\mathbf{qp} = [0,\\ 2\\,\\vec p\\wedge\\vec q\\,]' },
  cross: { tex: '\\vec p\\wedge\\vec q = (p_2q_3 - p_3q_2,\\ p_3q_1 - p_1q_3,\\ p_1q_2 - p_2q_1)' },
  conj: { tex: '\\bar{\\mathbf q} = [q_0, -\\vec q\\,]' },
  norm: { tex: '\\|\\mathbf q\\| = \\sqrt{\\mathbf q\\bar{\\mathbf q}} = \\sqrt{q_0^2 + q_1^2 + q_2^2 + q_3^2}' },
  inv: { tex: '\\mathbf q^{-1} = \\dfrac{\\bar{\\mathbf q}}{\\|\\mathbf q\\|^2}' },
  qqInv: { tex: '\\mathbf q\\,\\mathbf q^{-1} = [1, (0, 0, 0)]' },
  // the annex's __div__: self*(1./abs(other)**2*other.conjugate()), the divisor on the right
  divide: { tex: '\\mathbf p / \\mathbf q = \\mathbf p\\,\\dfrac{\\bar{\\mathbf q}}{\\|\\mathbf q\\|^2} = \\mathbf p\\,\\mathbf q^{-1}' },
  qInvP: { tex: '\\mathbf q^{-1}\\,\\mathbf p' },
  pairs: {
    tex: "\\begin{gathered}\\mathbf p = a + b\\,\\mathbf j,\\quad a = p_0 + p_1\\mathbf i,\\ b = p_2 + p_3\\mathbf i\\\\ \\mathbf{pq} = c + d\\,\\mathbf j,\\quad c = a a' - b\\,\\overline{b'},\\ d = a b' + b\\,\\overline{a'}\\end{gathered}",
  },
  pairGap: { tex: '\\max_k\\,\\bigl|\\,(c, d)_k - (\\mathbf{pq})_k\\bigr|' },
  qpqInv: { tex: '\\mathbf q\\,\\mathbf p\\,\\mathbf q^{-1}' },
  annexQP: { tex: '\\mathbf Q\\mathbf P,\\quad \\mathbf P = [0, (1, 1, 1)],\\ \\mathbf Q = \\bigl[\\cos\\tfrac{\\pi}{2},\\ \\sin\\tfrac{\\pi}{2}\\,(0, -\\tfrac{\\sqrt2}{2}, \\tfrac{\\sqrt2}{2})\\bigr]' },
  annexResult: { tex: '\\mathbf Q\\mathbf P\\mathbf Q^{-1}' },
  annexPoint: { tex: "\\mathbf Q\\mathbf P\\mathbf Q^{-1} = [0, \\vec P\\,']" },
  annexGap: { tex: '\\max_k\\,\\bigl|\\,x_k - x_k^{\\text{Python}}\\bigr|' },
};
