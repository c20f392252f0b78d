// The lesson's entry in the catalogue (src/kit/catalogue.ts); its slug is this folder's name.
import type { LessonEntry } from '../../src/kit/catalogue.ts';

export default {
  part: 'coordinates',
  order: 1,
  title: { fr: 'Systèmes de coordonnées', en: 'Coordinate systems' },
  summary: {
    fr: 'Un point en coordonnées cartésiennes, sphériques et cylindriques ; trièdres directs et indirects.',
    en: 'One point in Cartesian, spherical and cylindrical coordinates; direct and indirect triads.',
  },
  slides: ['Systèmes de coordonnées', 'Trièdres directs/indirects', 'Coordonnées cartésiennes, sphériques, cylindriques'],
} satisfies LessonEntry;
