// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'projection',
  order: 1,
  title: { fr: 'Projections', en: 'Projections' },
  summary: {
    fr: 'Thalès, la matrice M<sub>P</sub>, la division par w et un à trois points de fuite.',
    en: 'Thales, the matrix M<sub>P</sub>, the divide by w and one to three vanishing points.',
  },
  slides: [
    'Projections',
    'Calcul de projections sur un axe',
    'Projection sur un axe',
    'Matrice de projection',
    'Projections sur trois axes',
  ],
} satisfies LessonEntry;
