// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'camera',
  order: 2,
  title: { fr: 'Choisir la direction de visée', en: 'Choosing where to look' },
  summary: {
    fr: 'N, U, V à partir d’une position et d’un point visé ; l’orientation du repère et le cas dégénéré.',
    en: 'N, U, V from a position and an aimed point; the handedness of the frame and the degenerate case.',
  },
  slides: ['Calcul du plan de caméra (U, V)', 'Choix de direction de visée', 'Matrice de Caméra'],
} satisfies LessonEntry;
