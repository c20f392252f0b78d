// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'matrices',
  order: 1,
  title: { fr: 'Matrices homogènes', en: 'Homogeneous matrices' },
  summary: {
    fr: 'Enchaîner translations, rotations et changements d’échelle : l’ordre du produit compte.',
    en: 'Chain translations, rotations and scalings: the order of the product matters.',
  },
  slides: [
    'Matrices homogènes',
    'Coordonnées homogènes',
    'Transposés de vecteurs et produit matriciel',
    'Matrice Homogène et transformations affines',
  ],
} satisfies LessonEntry;
