// The Barr slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// J is the slide's general Jacobian ("Solution : Jacobien de la déformation"), written ∂f/∂x so
// that it stays legible at panel size; each deformation's own J (the twist's as the slide prints
// it) is in the text. No imports: this file is evaluated by the build.
export default {
  J: {
    prefix: '[J] = ',
    matrix: [
      ['\\partial f/\\partial x', '\\partial f/\\partial y', '\\partial f/\\partial z'],
      ['\\partial g/\\partial x', '\\partial g/\\partial y', '\\partial g/\\partial z'],
      ['\\partial h/\\partial x', '\\partial h/\\partial y', '\\partial h/\\partial z'],
    ],
  },
  Jcof: { tex: '[\\tilde J] = \\det(J)\\;{}^t[J^{-1}]' },
  detJ: { tex: '\\det(J)' },
  n: { tex: '\\vec n' },
  Jn: { tex: '[J]\\,\\vec n' },
  N: { tex: '\\vec N = \\det(J)\\;{}^t[J^{-1}]\\,\\vec n = [\\tilde J]\\,\\vec n' },
  Pdef: { tex: '\\vec P_{def} = (X, Y, Z) = (f, g, h)' },
};
