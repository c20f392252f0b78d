// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'synthesis',
  order: 1,
  title: { fr: 'De l’objet au pixel', en: 'From the object to the pixel' },
  summary: {
    fr: 'Un point suivi d’un bout à l’autre : M<sub>obj</sub>, C, M<sub>P</sub>, la division par w, le pixel ; et les conventions du cours, d’OpenGL et de WebGPU côte à côte.',
    en: 'One point followed all the way: M<sub>obj</sub>, C, M<sub>P</sub>, the division by w, the pixel; and the course’s, OpenGL’s and WebGPU’s conventions side by side.',
  },
  slides: [
    'Matrices homogènes',
    'Matrice de Caméra',
    'Matrice de projection',
    'Quaternion : Application PyOpenGL',
  ],
} satisfies LessonEntry;
