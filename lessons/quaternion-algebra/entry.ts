// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'quaternions',
  order: 1,
  title: { fr: 'Algèbre des quaternions', en: 'Quaternion algebra' },
  summary: {
    fr: 'Les règles de Hamilton, conjugué, module, inverse, et pq ≠ qp.',
    en: 'Hamilton’s rules, conjugate, norm, inverse, and pq ≠ qp.',
  },
  slides: [
    'Quaternions : Définition',
    'Groupe algébrique',
    'Lois de compositions',
    'Quaternions : Classe',
    'Quaternions : Tests',
    'Quaternions : Affichage',
  ],
} satisfies LessonEntry;
