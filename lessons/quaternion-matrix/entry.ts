// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'quaternions',
  order: 3,
  title: { fr: 'Quaternion et matrice', en: 'Quaternion and matrix' },
  summary: {
    fr: 'Du quaternion à la matrice et retour : les quatre cas du pivot, q et −q.',
    en: 'From quaternion to matrix and back: the four pivot cases, q and −q.',
  },
  slides: ['Conversion Quaternion/Matrice de rotation', 'Conversion Matrice de rotation/Quaternion'],
} satisfies LessonEntry;
