// The EFFD slides' formulas as LaTeX, typeset at build time (imported with `?tex`). No imports:
// this file is evaluated by the build.
export default {
  rst: { tex: '(r, s, t) = \\left(\\tfrac{\\theta}{2\\pi},\\ \\tfrac{\\rho}{\\rho_{\\max}},\\ \\tfrac{z - z_0}{H}\\right)' },
  Psel: { tex: '\\overrightarrow{P_{ijk}}' },
  dPsel: { tex: '\\Delta\\overrightarrow{P_{ijk}} = \\overrightarrow{P_{ijk}} - \\overrightarrow{P^0_{ijk}}' },
  // on two lines, so that it fits a phone and the side column beside the view while presenting
  Xdef: { tex: '\\begin{aligned}\\overrightarrow{X_{def}} &= \\vec X + \\sum_{i=0}^{l} B_{l,i}(r) \\Big[\\sum_{j=0}^{m} B_{m,j}(s) \\\\ &\\qquad \\Big(\\sum_{k=0}^{n} B_{n,k}(t)\\, \\Delta\\overrightarrow{P_{ijk}}\\Big)\\Big]\\end{aligned}' },
  Xbox: { tex: '\\overrightarrow{X_{box}}\\ \\text{(FFD, } 4\\times4\\times4)' },
};
