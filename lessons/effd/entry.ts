// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'deformations',
  order: 3,
  title: { fr: 'FFD étendues (EFFD)', en: 'Extended FFD (EFFD)' },
  summary: {
    fr: 'La grille cylindrique de Coquillart, ses points de contrôle confondus, et la même déformation essayée avec une boîte.',
    en: 'Coquillart’s cylindrical lattice, its merged control points, and the same deformation tried with a box.',
  },
  slides: ['Extended Free Form Deformation', 'EFFD : Extended Free Form Deformation', 'On fait coïncider les points de contrôle'],
} satisfies LessonEntry;
