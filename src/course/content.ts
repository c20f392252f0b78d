/**
 * The course page's content, in French and English: the lecture's conclusion (three parts, each
 * with the catalogue parts its lessons belong to, and its points with the lessons that teach
 * them), its bibliography and its « Adresses au Net », as the last slides give them. Lessons are
 * named by slug and looked up in the catalogue when the page is rendered, so a lesson folder added
 * under lessons/ appears here by itself, and a slug the catalogue does not (yet) have is left out.
 * Pure data; French typography is written in (U+202F before ; : ! ? and inside « »).
 */
import type { CatalogueEntry } from '../kit/catalogue';
import type { Lang, PageHead } from '../kit/i18n';

type Text = Record<Lang, string>;

export interface ConclusionPoint {
  /** The slide's line. */
  text: Text;
  /** The lessons that teach it, by slug. */
  slugs: readonly string[];
  /** Where the line is not the slide's word for word: what the slide writes and why it is changed. */
  note?: Text;
}

export interface ConclusionPart {
  id: string;
  title: Text;
  /** The catalogue's parts whose lessons this part of the conclusion sums up. */
  parts: readonly CatalogueEntry['part'][];
  points: readonly ConclusionPoint[];
}

/** Slide « Conclusion ». The slide writes "Calculs matriciel" and "Sedeberg": corrected here; "Rigides (Barr)" is corrected with a note. */
export const conclusion: readonly ConclusionPart[] = [
  {
    id: 'matrices',
    title: { fr: 'Calcul matriciel', en: 'Matrix computations' },
    parts: ['coordinates', 'matrices', 'camera', 'projection', 'synthesis'],
    points: [
      { text: { fr: 'coordonnées homogènes', en: 'homogeneous coordinates' }, slugs: ['homogeneous'] },
      { text: { fr: 'matrices de rotation (angles d’Euler)', en: 'rotation matrices (Euler angles)' }, slugs: ['homogeneous'] },
      { text: { fr: 'changements de repère (caméra)', en: 'changes of frame (the camera)' }, slugs: ['frames', 'camera', 'look-at'] },
      {
        text: { fr: 'de l’objet au pixel\u202f: toute la chaîne', en: 'from the object to the pixel: the whole chain' },
        slugs: ['pipeline'],
        note: {
          fr: 'Cette ligne n’est pas sur la diapositive\u202f: c’est la synthèse du site, un point suivi de l’objet au pixel sous les conventions du cours, d’OpenGL et de WebGPU.',
          en: 'This line is not on the slide: it is the site’s synthesis, one point followed from the object to the pixel under the course’s, OpenGL’s and WebGPU’s conventions.',
        },
      },
    ],
  },
  {
    id: 'quaternions',
    title: { fr: 'Quaternions', en: 'Quaternions' },
    parts: ['quaternions'],
    points: [
      { text: { fr: 'calcul de rotations autour d’un axe', en: 'rotations about an axis' }, slugs: ['quaternion-rotation'] },
      { text: { fr: 'expression matricielle des quaternions', en: 'quaternions as matrices' }, slugs: ['quaternion-matrix'] },
      { text: { fr: 'conversion quaternions / rotations', en: 'converting between quaternions and rotations' }, slugs: ['quaternion-matrix'] },
    ],
  },
  {
    id: 'deformations',
    title: { fr: 'Déformations', en: 'Deformations' },
    parts: ['deformations'],
    points: [
      {
        text: { fr: 'globales (Barr), souples (Sederberg)', en: 'global (Barr), free-form (Sederberg)' },
        slugs: ['barr', 'ffd', 'effd'],
        // the conclusion's slide writes "Rigides (Barr)"; its slide « Déformations » says
        // « déformations globales linéaires ou non (modèles de Barr) »
        note: {
          fr: 'La diapositive écrit «\u202fRigides (Barr)\u202f», mais une torsion ou un effilement n’est pas rigide\u202f: il change les distances et les angles de l’objet. La diapositive «\u202fDéformations\u202f» les dit «\u202fglobales, linéaires ou non\u202f».',
          en: 'The slide writes “Rigides (Barr)” (rigid), but a twist or a taper is not rigid: it changes the object’s distances and angles. The slide “Déformations” calls them “global, linear or not”.',
        },
      },
      { text: { fr: 'calcul des normales après déformation', en: 'normals after a deformation' }, slugs: ['barr'] },
    ],
  },
];

export interface Reference {
  authors: string;
  /** The work's title, in its own language. */
  title: string;
  titleLang: Lang;
  /** Publisher or venue, and year. */
  where: string;
  /** Lessons that draw on it, by slug. */
  slugs: readonly string[];
}

/** Slides « Bibliographie » (books, then articles) and the annex's source of its Python class. */
export const books: readonly Reference[] = [
  { authors: 'B. Péroche, D. Bechmann', title: 'Informatique graphique et rendu', titleLang: 'fr', where: 'Hermès-Lavoisier, 2007', slugs: [] },
  // the slide spells the name "Malgouires"; the author (and malgouyres.org below) is Malgouyres
  { authors: 'R. Malgouyres', title: 'Algorithmes pour la synthèse d’images et l’animation 3D', titleLang: 'fr', where: 'Dunod, 2002', slugs: [] },
  { authors: 'Samuel R. Buss', title: '3D Computer Graphics: A Mathematical Introduction with OpenGL', titleLang: 'en', where: 'Cambridge University Press, 2003', slugs: [] },
];

export const articles: readonly Reference[] = [
  { authors: 'T. Sederberg, S. R. Parry', title: 'Free-Form Deformation of Solid Geometric Models', titleLang: 'en', where: 'SIGGRAPH ’86', slugs: ['ffd'] },
  { authors: 'S. Coquillart', title: 'Extended Free-Form Deformation: A Sculpturing Tool for 3D Geometric Modeling', titleLang: 'en', where: 'SIGGRAPH ’90', slugs: ['effd'] },
];

export const annexSource: Reference = {
  authors: 'Wikibooks', title: 'Mathématiques avec Python et Ruby', titleLang: 'fr', where: 'wikibooks.org', slugs: ['quaternion-algebra'],
};

export interface Address {
  href: string;
  /** The address as the slide prints it. */
  label: string;
  note: Text | null;
}

/** Slide « Adresses “au Net” », as printed (the addresses are the slide’s, from its year). */
export const addresses: readonly Address[] = [
  { href: 'http://paulbourke.net', label: 'paulbourke.net', note: { fr: 'la 3D en long et en large (et en hauteur)', en: '3D at length and in breadth (and in height)' } },
  { href: 'http://malgouyres.org', label: 'malgouyres.org', note: { fr: 'le site de R. Malgouyres', en: 'R. Malgouyres’s site' } },
  {
    href: 'http://culturemath.ens.fr/maths/pdf/logique/quaternions.pdf',
    label: 'culturemath.ens.fr/maths/pdf/logique/quaternions.pdf',
    note: { fr: 'les quaternions (CultureMATH, ENS)', en: 'quaternions (CultureMATH, ENS), in French' },
  },
  { href: 'http://www.developpez.com', label: 'www.developpez.com', note: { fr: 'entre autres, de la 2D et de la 3D', en: 'among other things, 2D and 3D' } },
];

/** The page's words. */
export const words = {
  fr: {
    heading: 'Le cours en entier',
    intro:
      'Les trois parties de la conclusion du cours, chacune avec ses leçons, puis la bibliographie et les adresses que donnent les dernières diapositives.',
    conclusionHeading: 'Ce que le cours a couvert',
    conclusionNote: 'D’après la diapositive « Conclusion ».',
    lessonsOfPart: 'Les leçons de cette partie',
    taughtIn: 'Leçons',
    soon: 'en préparation',
    bibliographyHeading: 'Bibliographie',
    booksHeading: 'Livres',
    articlesHeading: 'Articles',
    annexHeading: 'La classe Python de l’annexe',
    usedIn: 'dans',
    addressesHeading: 'Adresses « au Net »',
    addressesNote: 'Telles que les donne la diapositive : certaines ont pu changer depuis.',
    home: 'Toutes les leçons',
    homeLink: 'Le cours en entier : ses trois parties, la bibliographie, les adresses',
  },
  en: {
    heading: 'The course as a whole',
    intro: 'The three parts of the course’s conclusion, each with its lessons, then the bibliography and the addresses the last slides give.',
    conclusionHeading: 'What the course covered',
    conclusionNote: 'After the slide “Conclusion”.',
    lessonsOfPart: 'The lessons of this part',
    taughtIn: 'Lessons',
    soon: 'in preparation',
    bibliographyHeading: 'Bibliography',
    booksHeading: 'Books',
    articlesHeading: 'Articles',
    annexHeading: 'The annex’s Python class',
    usedIn: 'in',
    addressesHeading: 'On the Web (“Adresses au Net”)',
    addressesNote: 'As the slide gives them: some may have moved since.',
    home: 'All lessons',
    homeLink: 'The course as a whole: its three parts, the bibliography, the addresses',
  },
} as const satisfies Record<Lang, Record<string, string>>;

/** The page's <title> and description in each language. */
export const courseHeads: Record<Lang, PageHead> = {
  fr: { title: 'Le cours en entier — Transformations 3D', description: 'Les trois parties du cours de transformations 3D, leurs leçons, la bibliographie et les adresses des diapositives.' },
  en: { title: 'The course as a whole — 3D Transformations', description: 'The three parts of the 3D transformations course, their lessons, the bibliography and the slides’ addresses.' },
};
