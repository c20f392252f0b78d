// The coordinates slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// Spherical: θ the azimuth in Oxy from i, φ the polar angle from k (DESIGN.md conventions).
// The panels show the forms computed FROM p, so their formulas are the conversions from (x, y, z);
// the way back (what the editors use) is in the text.
export default {
  p: { tex: '\\overrightarrow{OP} = x\\,\\vec\\imath + y\\,\\vec\\jmath + z\\,\\vec k' },
  spherical: {
    tex: '\\begin{aligned} \\rho &= \\sqrt{x^2+y^2+z^2} \\\\ \\theta &= \\operatorname{atan2}(y,\\,x) \\\\ \\varphi &= \\operatorname{atan2}\\bigl(\\sqrt{x^2+y^2},\\,z\\bigr) \\end{aligned}',
  },
  cylindrical: {
    tex: '\\begin{aligned} r &= \\sqrt{x^2+y^2} \\\\ \\theta &= \\operatorname{atan2}(y,\\,x) \\\\ z &= z \\end{aligned}',
  },
  triad: {
    prefix: "[\\,\\vec\\imath'\\ \\vec\\jmath'\\ \\vec k'\\,] = ",
    matrix: [["i'_x", "j'_x", "k'_x"], ["i'_y", "j'_y", "k'_y"], ["i'_z", "j'_z", "k'_z"]],
  },
  triple: { tex: "(\\vec\\imath' \\wedge \\vec\\jmath')\\cdot \\vec k' = \\det[\\,\\vec\\imath'\\ \\vec\\jmath'\\ \\vec k'\\,]" },
};
