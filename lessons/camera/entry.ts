// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'camera',
  order: 1,
  title: { fr: 'Matrice de caméra', en: 'The camera matrix' },
  summary: {
    fr: 'ρ, θ, φ : la caméra construite facteur par facteur, T, R<sub>z</sub>, R<sub>u</sub> puis M<sub>u</sub>.',
    en: 'ρ, θ, φ: the camera built one factor at a time, T, R<sub>z</sub>, R<sub>u</sub> then M<sub>u</sub>.',
  },
  slides: [
    'Calcul du plan de caméra (U, V)',
    'Matrice de caméra : direction de visée par défaut',
    'Translation au point d’observation',
    'Rotation autour de l’axe k de WCS',
    'Rotation autour de l’axe U de CCS',
    'Inversion de l’axe U de CCS',
    'Matrice de Caméra',
  ],
} satisfies LessonEntry;
