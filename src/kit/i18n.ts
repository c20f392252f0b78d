/**
 * Languages of the interface. The French dictionary defines the keys; the English one is typed
 * against it, so a key missing in either language fails the type check.
 */
export type Lang = 'fr' | 'en';
export const languages: readonly Lang[] = ['fr', 'en'];

const fr = {
  siteTitle: 'Transformations 3D',
  siteSubtitle: 'Univers virtuels — le cours de transformations de l’ENIB, à manipuler',
  homeIntro:
    'Chaque leçon reprend une partie du cours : changez un angle, un axe ou un point de contrôle et regardez les matrices se mettre à jour à côté de la vue 3D.',
  conventionsTitle: 'Conventions',
  conventionsText:
    'Monde z vers le haut comme sur les diapositives, vecteurs colonnes (P′ = M P), matrices stockées par colonnes comme WebGL, quaternions [q₀, q₁, q₂, q₃] partie réelle en tête.',
  lessonsHeading: 'Les leçons',
  lessonSoon: 'en préparation',
  lessonOpen: 'Ouvrir la leçon',
  languageSwitch: 'Langue',
  switchTo: 'English',
  partCoordinates: 'Systèmes de coordonnées',
  partMatrices: 'Matrices homogènes et repères',
  partCamera: 'Repères de caméra',
  partProjection: 'Projections',
  partQuaternions: 'Quaternions',
  partDeformations: 'Déformations',
  slidesLabel: 'Diapositives',
  footer: 'D’après « Univers Virtuels — Transformations », A. Nédélec, ENIB (CERV).',
} as const;

export type UiKey = keyof typeof fr;
export type UiStrings = Record<UiKey, string>;

const en: UiStrings = {
  siteTitle: '3D Transformations',
  siteSubtitle: 'Virtual worlds — ENIB’s transformations course, hands on',
  homeIntro:
    'Each lesson takes one part of the course: change an angle, an axis or a control point and watch the matrices update beside the 3D view.',
  conventionsTitle: 'Conventions',
  conventionsText:
    'World z-up as on the slides, column vectors (P′ = M P), matrices stored column by column as WebGL does, quaternions [q₀, q₁, q₂, q₃] scalar first.',
  lessonsHeading: 'Lessons',
  lessonSoon: 'in preparation',
  lessonOpen: 'Open the lesson',
  languageSwitch: 'Language',
  switchTo: 'Français',
  partCoordinates: 'Coordinate systems',
  partMatrices: 'Homogeneous matrices and frames',
  partCamera: 'Camera frames',
  partProjection: 'Projections',
  partQuaternions: 'Quaternions',
  partDeformations: 'Deformations',
  slidesLabel: 'Slides',
  footer: 'After “Univers Virtuels — Transformations”, A. Nédélec, ENIB (CERV).',
};

export const ui: Record<Lang, UiStrings> = { fr, en };

export function isLang(x: unknown): x is Lang {
  return x === 'fr' || x === 'en';
}

/** The language to show: ?lang= first, then the last choice, then the browser's, then French (the course's). */
export function chooseLang(query: string | null, stored: string | null, browser: readonly string[]): Lang {
  const fromQuery = query === null ? null : new URLSearchParams(query).get('lang');
  if (isLang(fromQuery)) return fromQuery;
  if (isLang(stored)) return stored;
  for (const tag of browser) {
    const base = tag.toLowerCase().slice(0, 2);
    if (isLang(base)) return base;
  }
  return 'fr';
}
