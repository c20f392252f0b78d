// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'matrices',
  order: 2,
  title: { fr: 'Changements de repère', en: 'Changes of frame' },
  summary: {
    fr: 'Les repères du monde, de l’objet et de la caméra, et la matrice qui passe de l’un à l’autre.',
    en: 'World, object and camera frames, and the matrix that takes one to another.',
  },
  slides: ['Transformation de repères', 'Repères usuels : WCS, OCS, CCS', 'Repère orthonormé'],
} satisfies LessonEntry;
