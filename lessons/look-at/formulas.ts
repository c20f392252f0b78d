// The look-at slide's formulas as LaTeX, typeset at build time (imported with `?tex`).
// U and V are written exactly as the slide "Choix de direction de visée" writes them; N is taken
// from the eye C towards the aimed point O′ (the slide writes O′C: the text says why we read it
// the other way). V′ is the fix V′ = U∧N (panel `Vfix`), the V of the camera lesson's [C].
export default {
  N: { tex: "\\vec N = \\dfrac{\\overrightarrow{CO'}}{\\|\\overrightarrow{CO'}\\|}" },
  U: { tex: '\\vec U = \\dfrac{\\vec N \\wedge \\vec k}{\\|\\vec N \\wedge \\vec k\\|}' },
  V: { tex: '\\vec V = \\dfrac{\\vec N \\wedge \\vec U}{\\|\\vec N \\wedge \\vec U\\|}' },
  UVN: { tex: '(\\vec U \\wedge \\vec V)\\cdot \\vec N' },
  Cslide: {
    prefix: '[C]_{\\vec N \\wedge \\vec U} = ',
    matrix: [
      ['U_x', 'U_y', 'U_z', '-\\vec U\\cdot\\overrightarrow{OC}'],
      ['V_x', 'V_y', 'V_z', '-\\vec V\\cdot\\overrightarrow{OC}'],
      ['N_x', 'N_y', 'N_z', '-\\vec N\\cdot\\overrightarrow{OC}'],
      ['0', '0', '0', '1'],
    ],
  },
  Vfix: { tex: "\\vec V' = \\vec U \\wedge \\vec N" },
  UVNfix: { tex: "(\\vec U \\wedge \\vec V')\\cdot \\vec N" },
  C: {
    prefix: '[C] = ',
    matrix: [
      ['U_x', 'U_y', 'U_z', '-\\vec U\\cdot\\overrightarrow{OC}'],
      ["V'_x", "V'_y", "V'_z", "-\\vec V'\\cdot\\overrightarrow{OC}"],
      ['N_x', 'N_y', 'N_z', '-\\vec N\\cdot\\overrightarrow{OC}'],
      ['0', '0', '0', '1'],
    ],
  },
  // conv=opengl|webgpu, beyond the slides: the depth flip, the annex's z-up → y-up swap, gl-matrix's lookAt
  S: { prefix: '[S] = ', matrix: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '-1', '0'], ['0', '0', '0', '1']] },
  Y: { prefix: '[Y] = ', matrix: [['0', '1', '0', '0'], ['0', '0', '1', '0'], ['1', '0', '0', '0'], ['0', '0', '0', '1']] },
  eyeGL: { tex: '[Y]\\,C' },
  targetGL: { tex: "[Y]\\,O'" },
  View: { tex: '[\\mathrm{View}] = [S]\\,[C]\\,[Y]^{-1}' },
};
