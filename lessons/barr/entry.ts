// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'deformations',
  order: 1,
  title: { fr: 'Déformations de Barr', en: 'Barr deformations' },
  summary: {
    fr: 'Effilement et torsion, leur matrice jacobienne, et des normales justes grâce à J⁻ᵀ.',
    en: 'Taper and twist, their Jacobian matrix, and correct normals thanks to J⁻ᵀ.',
  },
  slides: [
    'Déformations',
    'Modèles de Barr',
    'Transformation d’échelle',
    'Déformation d’échelle (tapering) sur un axe',
    'Déformation, torsion autour d’un axe',
    'Problème : calcul de normales après déformation',
    'Solution : Jacobien de la déformation',
    'Calcul de la normale au point déformé',
    'Calcul de normales après torsion autour de l’axe O_z',
    'Matrice des cofacteurs',
    'Modèles de Barr et Sedeberg',
  ],
} satisfies LessonEntry;
