// The Barr slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// J is the slide's general Jacobian ("Solution : Jacobien de la déformation"); the twist's own
// matrices are written entry by entry as "Calcul de normales après torsion" and "Matrice des
// cofacteurs" print them. No imports: this file is evaluated by the build.
export default {
  J: {
    prefix: '[J] = ',
    matrix: [
      ['\\dfrac{\\partial f}{\\partial x}', '\\dfrac{\\partial f}{\\partial y}', '\\dfrac{\\partial f}{\\partial z}'],
      ['\\dfrac{\\partial g}{\\partial x}', '\\dfrac{\\partial g}{\\partial y}', '\\dfrac{\\partial g}{\\partial z}'],
      ['\\dfrac{\\partial h}{\\partial x}', '\\dfrac{\\partial h}{\\partial y}', '\\dfrac{\\partial h}{\\partial z}'],
    ],
  },
  Jcof: { tex: '[\\tilde J] = \\det(J)\\;{}^t[J^{-1}]' },
  detJ: { tex: '\\det(J)' },
  n: { tex: '\\vec n \\text{ at } \\vec P(x, y, z)' },
  Jn: { tex: '[J]\\,\\vec n' },
  N: { tex: '\\vec N = \\det(J)\\;{}^t[J^{-1}]\\,\\vec n = [\\tilde J]\\,\\vec n' },
  Pdef: { tex: '\\vec P_{def} = (X, Y, Z) = (f, g, h)' },
};
