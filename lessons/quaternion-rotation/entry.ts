// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'quaternions',
  order: 2,
  title: { fr: 'Quaternions et rotations', en: 'Quaternions and rotations' },
  summary: {
    fr: 'p′ = q p q⁻¹ autour d’un axe, l’enchaînement des rotations, le blocage de cardan et slerp.',
    en: 'p′ = q p q⁻¹ about an axis, composing rotations, gimbal lock and slerp.',
  },
  slides: [
    'Quaternions et rotations',
    'Rotation autour d’un vecteur',
    'Enchaînement de rotations',
    'Annexes : Quaternion : Application PyOpenGL',
    'Annexes : Quaternions : Tests',
  ],
} satisfies LessonEntry;
