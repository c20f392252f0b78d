// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'deformations',
  order: 2,
  title: { fr: 'Déformations libres (FFD)', en: 'Free-form deformation (FFD)' },
  summary: {
    fr: 'Une grille de points de contrôle, les coordonnées r, s, t et les polynômes de Bernstein.',
    en: 'A lattice of control points, the r, s, t coordinates and Bernstein polynomials.',
  },
  slides: [
    'Modèles de Sedberg/Parry',
    'FFD : Free Form Deformation',
    'Calcul des paramètres 0 ≤ (r, s, t) ≤ 1',
    'Grille de points de contrôles',
    'Calcul de déformation',
  ],
} satisfies LessonEntry;
