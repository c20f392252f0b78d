/**
 * The lessons in the order of the slides (DESIGN.md, "Lessons"): the one place a lesson's slug,
 * part, title, summary and slides are written. The home page lists them, each lesson's page
 * (its generated HTML head, its heading) reads its own entry by slug, and a lesson's
 * declaration (lesson.ts) carries the rest. Text in French and English; pure data.
 */
import type { Lang } from './i18n';
import { frenchTypography } from './typography.ts';

export interface CatalogueEntry {
  slug: string;
  /** The slide titles the lesson covers, as the lecture writes them (in French). */
  slides: readonly string[];
  /** The lesson's heading, and its page's <title> before the site's name. */
  title: Record<Lang, string>;
  /** One sentence: the home page's card and the page's <meta name="description">. */
  summary: Record<Lang, string>;
  /** The lecture's part: shown as a small heading above its lessons on the home page. */
  part: 'coordinates' | 'matrices' | 'camera' | 'projection' | 'quaternions' | 'deformations';
}

const entries: readonly CatalogueEntry[] = [
  {
    slug: 'coordinates',
    part: 'coordinates',
    slides: ['Systèmes de coordonnées', 'Trièdres directs/indirects', 'Coordonnées cartésiennes, sphériques, cylindriques'],
    title: { fr: 'Systèmes de coordonnées', en: 'Coordinate systems' },
    summary: {
      fr: 'Un point en coordonnées cartésiennes, sphériques et cylindriques ; trièdres directs et indirects.',
      en: 'One point in Cartesian, spherical and cylindrical coordinates; direct and indirect triads.',
    },
  },
  {
    slug: 'homogeneous',
    part: 'matrices',
    slides: ['Matrices homogènes', 'Coordonnées homogènes', 'Transposés de vecteurs et produit matriciel', 'Matrice Homogène et transformations affines'],
    title: { fr: 'Matrices homogènes', en: 'Homogeneous matrices' },
    summary: {
      fr: 'Enchaîner translations, rotations et changements d’échelle : l’ordre du produit compte.',
      en: 'Chain translations, rotations and scalings: the order of the product matters.',
    },
  },
  {
    slug: 'frames',
    part: 'matrices',
    slides: ['Transformation de repères', 'Repères usuels : WCS, OCS, CCS', 'Repère orthonormé'],
    title: { fr: 'Changements de repère', en: 'Changes of frame' },
    summary: {
      fr: 'Les repères du monde, de l’objet et de la caméra, et la matrice qui passe de l’un à l’autre.',
      en: 'World, object and camera frames, and the matrix that takes one to another.',
    },
  },
  {
    slug: 'camera',
    part: 'camera',
    slides: ['Calcul du plan de caméra (U, V)', 'Matrice de caméra : direction de visée par défaut', 'Translation au point d’observation', 'Rotation autour de l’axe k de WCS', 'Rotation autour de l’axe U de CCS', 'Inversion de l’axe U de CCS', 'Matrice de Caméra'],
    title: { fr: 'Matrice de caméra', en: 'The camera matrix' },
    summary: {
      fr: 'ρ, θ, φ : la caméra construite facteur par facteur, T, R<sub>z</sub>, R<sub>u</sub> puis M<sub>u</sub>.',
      en: 'ρ, θ, φ: the camera built one factor at a time, T, R<sub>z</sub>, R<sub>u</sub> then M<sub>u</sub>.',
    },
  },
  {
    slug: 'look-at',
    part: 'camera',
    slides: ['Calcul du plan de caméra (U, V)', 'Choix de direction de visée', 'Matrice de Caméra'],
    title: { fr: 'Choisir la direction de visée', en: 'Choosing where to look' },
    summary: {
      fr: 'N, U, V à partir d’une position et d’un point visé ; l’orientation du repère et le cas dégénéré.',
      en: 'N, U, V from a position and an aimed point; the handedness of the frame and the degenerate case.',
    },
  },
  {
    slug: 'projection',
    part: 'projection',
    slides: ['Projections', 'Calcul de projections sur un axe', 'Projection sur un axe', 'Matrice de projection', 'Projections sur trois axes'],
    title: { fr: 'Projections', en: 'Projections' },
    summary: {
      fr: 'Thalès, la matrice M<sub>P</sub>, la division par w et un à trois points de fuite.',
      en: 'Thales, the matrix M<sub>P</sub>, the divide by w and one to three vanishing points.',
    },
  },
  {
    slug: 'quaternion-algebra',
    part: 'quaternions',
    slides: ['Quaternions : Définition', 'Groupe algébrique', 'Lois de compositions', 'Quaternions : Classe', 'Quaternions : Tests', 'Quaternions : Affichage'],
    title: { fr: 'Algèbre des quaternions', en: 'Quaternion algebra' },
    summary: {
      fr: 'Les règles de Hamilton, conjugué, module, inverse, et pq ≠ qp.',
      en: 'Hamilton’s rules, conjugate, norm, inverse, and pq ≠ qp.',
    },
  },
  {
    slug: 'quaternion-rotation',
    part: 'quaternions',
    slides: ['Quaternions et rotations', 'Rotation autour d’un vecteur', 'Enchaînement de rotations', 'Annexes : Quaternion : Application PyOpenGL', 'Annexes : Quaternions : Tests'],
    title: { fr: 'Quaternions et rotations', en: 'Quaternions and rotations' },
    summary: {
      fr: 'p′ = q p q⁻¹ autour d’un axe, l’enchaînement des rotations, le blocage de cardan et slerp.',
      en: 'p′ = q p q⁻¹ about an axis, composing rotations, gimbal lock and slerp.',
    },
  },
  {
    slug: 'quaternion-matrix',
    part: 'quaternions',
    slides: ['Conversion Quaternion/Matrice de rotation', 'Conversion Matrice de rotation/Quaternion'],
    title: { fr: 'Quaternion et matrice', en: 'Quaternion and matrix' },
    summary: {
      fr: 'Du quaternion à la matrice et retour : les quatre cas du pivot, q et −q.',
      en: 'From quaternion to matrix and back: the four pivot cases, q and −q.',
    },
  },
  {
    slug: 'barr',
    part: 'deformations',
    slides: [
      'Déformations', 'Modèles de Barr', 'Transformation d’échelle', 'Déformation d’échelle (tapering) sur un axe',
      'Déformation, torsion autour d’un axe', 'Problème : calcul de normales après déformation', 'Solution : Jacobien de la déformation',
      'Calcul de la normale au point déformé', 'Calcul de normales après torsion autour de l’axe O_z', 'Matrice des cofacteurs',
      'Modèles de Barr et Sedeberg',
    ],
    title: { fr: 'Déformations de Barr', en: 'Barr deformations' },
    summary: {
      fr: 'Effilement et torsion, leur matrice jacobienne, et des normales justes grâce à J⁻ᵀ.',
      en: 'Taper and twist, their Jacobian matrix, and correct normals thanks to J⁻ᵀ.',
    },
  },
  {
    slug: 'ffd',
    part: 'deformations',
    slides: [
      'Modèles de Sedberg/Parry', 'FFD : Free Form Deformation', 'Calcul des paramètres 0 ≤ (r, s, t) ≤ 1', 'Grille de points de contrôles',
      'Calcul de déformation',
    ],
    title: { fr: 'Déformations libres (FFD)', en: 'Free-form deformation (FFD)' },
    summary: {
      fr: 'Une grille de points de contrôle, les coordonnées r, s, t et les polynômes de Bernstein.',
      en: 'A lattice of control points, the r, s, t coordinates and Bernstein polynomials.',
    },
  },
  {
    slug: 'effd',
    part: 'deformations',
    slides: ['Extended Free Form Deformation', 'EFFD : Extended Free Form Deformation', 'On fait coïncider les points de contrôle'],
    title: { fr: 'FFD étendues (EFFD)', en: 'Extended FFD (EFFD)' },
    summary: {
      fr: 'La grille cylindrique de Coquillart, ses points de contrôle confondus, et la même déformation essayée avec une boîte.',
      en: 'Coquillart’s cylindrical lattice, its merged control points, and the same deformation tried with a box.',
    },
  },
];

/** A French string of the catalogue as printed (typography.ts); its <sub> marks hold none of ; : ! ? ' « ». */
const printed = (fr: string) => frenchTypography(fr);

/** The entries as pages print them: French titles, summaries and slide titles with their typography. */
export const catalogue: readonly CatalogueEntry[] = entries.map((e) => ({
  ...e,
  slides: e.slides.map(printed),
  title: { ...e.title, fr: printed(e.title.fr) },
  summary: { ...e.summary, fr: printed(e.summary.fr) },
}));

/**
 * The catalogue's entry of a lesson.
 * @param slug the lesson's folder name under lessons/
 * @returns its entry
 * @throws Error when the catalogue has no such lesson (a lesson folder must be listed here)
 */
export function catalogueEntry(slug: string): CatalogueEntry {
  const entry = catalogue.find((e) => e.slug === slug);
  if (!entry) throw new Error(`lesson ${slug}: no entry in src/kit/catalogue.ts (slug, part, title, summary, slides)`);
  return entry;
}
