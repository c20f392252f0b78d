// The Sederberg–Parry slides' formulas as LaTeX, typeset at build time (imported with `?tex`).
// Panel-sized forms; the slides' full formulas (r, s, t by cross products, the nested sum) are in
// the text. No imports: this file is evaluated by the build.
export default {
  rst: { tex: '\\vec X = \\vec X_0 + r\\vec R + s\\vec S + t\\vec T' },
  Pijk: { tex: '\\vec P_{ijk} = \\vec X_0 + \\tfrac{i}{l}\\vec R + \\tfrac{j}{m}\\vec S + \\tfrac{k}{n}\\vec T + \\vec d_{ijk}' },
  w: { tex: 'B_{l,i}(r)\\,B_{m,j}(s)\\,B_{n,k}(t)' },
  Xdef: { tex: '\\vec X_{def} = \\textstyle\\sum_{i,j,k} B_{l,i}(r)\\,B_{m,j}(s)\\,B_{n,k}(t)\\,\\vec P_{ijk}' },
};
