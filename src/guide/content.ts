/**
 * The instructors' guide's words outside its text (text.fr.md, text.en.md): its heading, the
 * table of contents' name, the embedding tool's labels, the home page's link to it, its <head>.
 * Pure data; the French strings get their typography here (typography.ts), as i18n.ts does.
 */
import type { Lang, PageHead } from '../kit/i18n';
import { frenchTypography } from '../kit/typography.ts';

const fr = {
  heading: 'Guide des enseignants',
  contents: 'Sur cette page',
  home: 'Toutes les leçons',
  homeLink: 'Guide des enseignants : projeter, partager, intégrer dans Moodle, imprimer, héberger, accessibilité',
  toolHeading: 'Le code d’une leçon à intégrer',
  lessonLabel: 'Leçon',
  langLabel: 'Langue de la leçon',
  codeLabel: 'Code à coller dans la page du cours',
  copy: 'Copier le code',
  copied: 'Code copié.',
  copyFailed: 'Le navigateur refuse la copie ici : le code est sélectionné, copiez-le (Ctrl + C).',
  preview: 'Ouvrir la leçon ainsi',
  keyHeading: 'Le corrigé d’une graine',
  keySeedLabel: 'Graine (lettres, chiffres, - et _ ; 32 au plus)',
  keyShow: 'Afficher le corrigé',
  keyInvalid: 'Une graine s’écrit avec des lettres sans accent, des chiffres, - et _, 32 au plus.',
  keyLoading: 'Calcul du corrigé…',
  keyDone: 'Corrigé de la graine {seed} : {count} exercices, leçon par leçon.',
  keyAnswer: 'Réponse',
  keyLink: 'la leçon avec cette graine',
};

type Words = Record<keyof typeof fr, string>;

const en: Words = {
  heading: 'Instructors’ guide',
  contents: 'On this page',
  home: 'All lessons',
  homeLink: 'Instructors’ guide: projecting, sharing, embedding in Moodle, printing, hosting, accessibility',
  toolHeading: 'The code to embed a lesson',
  lessonLabel: 'Lesson',
  langLabel: 'The lesson’s language',
  codeLabel: 'Code to paste into the course’s page',
  copy: 'Copy the code',
  copied: 'Code copied.',
  copyFailed: 'The browser refuses to copy here: the code is selected; copy it (Ctrl + C).',
  preview: 'Open the lesson this way',
  keyHeading: 'The answer key of a seed',
  keySeedLabel: 'Seed (letters, digits, - and _; at most 32)',
  keyShow: 'Show the answer key',
  keyInvalid: 'A seed is written with unaccented letters, digits, - and _, at most 32.',
  keyLoading: 'Working out the answer key…',
  keyDone: 'Answer key of the seed {seed}: {count} exercises, lesson by lesson.',
  keyAnswer: 'Answer',
  keyLink: 'the lesson with this seed',
};

export const words: Record<Lang, Words> = {
  fr: Object.fromEntries(Object.entries(fr).map(([k, v]) => [k, frenchTypography(v)])) as Words,
  en,
};

/** The guide's sections, in order: each is a slot of the text files, opening on its own `## heading` (but the introduction). */
export const SECTIONS = ['project', 'share', 'seeds', 'embed', 'scorm', 'print', 'offline', 'deploy', 'accessibility'] as const;

/** The page's <title> and description in each language. */
export const guideHeads: Record<Lang, PageHead> = {
  fr: {
    title: 'Guide des enseignants — Transformations 3D',
    description: 'Projeter une leçon, partager un état par son adresse, l’intégrer dans Moodle, imprimer, héberger le site\u202f; la déclaration d’accessibilité.',
  },
  en: {
    title: 'Instructors’ guide — 3D Transformations',
    description: 'Projecting a lesson, sharing a state by its address, embedding it in Moodle, printing, hosting the site; the accessibility statement.',
  },
};
