/**
 * The words of progress, in both languages: the lesson cards' count and the home page's tools
 * (written at build time, src/home/render.ts), the notices and marks written at run time (French
 * typography written out: U+202F before ; : ! ?, the apostrophe ’).
 */
import type { Lang } from '../i18n';
import type { Unreadable } from './progress';
import type { ImportRefusal } from './merge';

const NB = '\u202f';

export interface ProgressWords {
  /** A card's count, `{done}` and `{total}` filled in. */
  readonly count: string;
  /** A card's count once all are done. */
  readonly countAll: string;
  readonly heading: string;
  readonly intro: string;
  readonly exportButton: string;
  readonly importLabel: string;
  readonly forgetButton: string;
  readonly forgetQuestion: string;
  readonly forgetYes: string;
  readonly forgetNo: string;
  readonly forgotten: string;
  readonly imported: string;
  readonly importRefused: Readonly<Record<ImportRefusal | 'read', string>>;
  /** Kept text set aside: why, and where. */
  readonly setAside: Readonly<Record<Unreadable, string>>;
  readonly setAsideWhere: string;
  readonly setAsideStays: string;
  readonly notKept: string;
}

export const progressWords: Readonly<Record<Lang, ProgressWords>> = {
  fr: {
    count: `Exercices réussis${NB}: {done} sur {total}`,
    countAll: `Exercices réussis${NB}: {done} sur {total}, tous`,
    heading: 'Votre progression',
    intro: `Les exercices réussis et vos dernières réponses sont gardés dans ce navigateur seulement (son stockage local)${NB}: rien n’est envoyé. Pour les emporter sur un autre appareil, exportez-les dans un fichier puis importez-le là-bas. Un import s’ajoute à ce qui est déjà gardé ici, sans rien en effacer.`,
    exportButton: 'Exporter (fichier JSON)',
    importLabel: 'Importer un fichier',
    forgetButton: 'Oublier ma progression',
    forgetQuestion: `Oublier toute la progression gardée dans ce navigateur${NB}? Cela ne peut pas être annulé (exportez-la d’abord pour la garder).`,
    forgetYes: 'Oui, tout oublier',
    forgetNo: 'Annuler',
    forgotten: 'Progression oubliée.',
    imported: `Fichier importé${NB}: {done} exercices réussis dans {lessons} leçons, ajoutés à ce que ce navigateur gardait.`,
    importRefused: {
      read: `Ce fichier n’a pas pu être lu. Rien n’a changé.`,
      size: `Ce fichier est trop gros pour être une progression (plus de 1${NB}Mo). Rien n’a changé.`,
      json: `Ce fichier n’est pas du JSON${NB}: ce n’est pas une progression exportée par ce site. Rien n’a changé.`,
      schema: `Ce fichier n’est pas une progression exportée par ce site. Rien n’a changé.`,
      version: `Ce fichier vient d’une autre version du site, qui ne se lit pas ici. Rien n’a changé.`,
      shape: `Ce fichier ressemble à une progression de ce site mais il est abîmé (un champ manque ou est faux). Rien n’a changé.`,
    },
    setAside: {
      json: 'La progression gardée dans ce navigateur était illisible (abîmée)',
      schema: 'La progression gardée dans ce navigateur n’était pas dans le format de ce site',
      version: 'La progression gardée dans ce navigateur vient d’une autre version du site',
      shape: 'La progression gardée dans ce navigateur était abîmée (un champ manque ou est faux)',
    },
    setAsideWhere: `${NB}; elle est mise de côté, intacte, sous la clé «${NB}{key}${NB}», et une nouvelle progression commence.`,
    setAsideStays: `${NB}; elle est laissée intacte, mais le stockage est plein et rien de nouveau n’est gardé.`,
    notKept: `Ce navigateur refuse de garder des données (navigation privée, ou stockage plein)${NB}: la page marche, mais votre progression ne sera pas gardée.`,
  },
  en: {
    count: 'Exercises done: {done} of {total}',
    countAll: 'Exercises done: {done} of {total}, all',
    heading: 'Your progress',
    intro: 'The exercises you have done and your last answers are kept in this browser only (its local storage): nothing is sent anywhere. To take them to another device, export them to a file and import it there. An import is added to what is already kept here, and erases none of it.',
    exportButton: 'Export (JSON file)',
    importLabel: 'Import a file',
    forgetButton: 'Forget my progress',
    forgetQuestion: 'Forget all the progress kept in this browser? This cannot be undone (export it first to keep it).',
    forgetYes: 'Yes, forget it all',
    forgetNo: 'Cancel',
    forgotten: 'Progress forgotten.',
    imported: 'File imported: {done} exercises done in {lessons} lessons, added to what this browser kept.',
    importRefused: {
      read: 'This file could not be read. Nothing was changed.',
      size: 'This file is too large to be a progress file (over 1 MB). Nothing was changed.',
      json: 'This file is not JSON: it is not a progress file exported by this site. Nothing was changed.',
      schema: 'This file is not a progress file exported by this site. Nothing was changed.',
      version: 'This file comes from another version of the site, which cannot be read here. Nothing was changed.',
      shape: 'This file looks like a progress file of this site but is damaged (a field is missing or wrong). Nothing was changed.',
    },
    setAside: {
      json: 'The progress kept in this browser could not be read (it is damaged)',
      schema: 'The progress kept in this browser was not in this site’s format',
      version: 'The progress kept in this browser comes from another version of the site',
      shape: 'The progress kept in this browser was damaged (a field is missing or wrong)',
    },
    setAsideWhere: '; it is set aside, untouched, under the key “{key}”, and a new record starts.',
    setAsideStays: '; it is left untouched, but storage is full and nothing new is kept.',
    notKept: 'This browser refuses to keep data (private browsing, or storage full): the page works, but your progress will not be kept.',
  },
};

export const fillWords = (template: string, values: Readonly<Record<string, string | number>>): string =>
  template.replace(/\{(\w+)\}/g, (m, k: string) => (k in values ? String(values[k]) : m));

/** The notice for a kept text set aside. */
export function setAsideNotice(lang: Lang, why: Unreadable, key: string | null): string {
  const w = progressWords[lang];
  return w.setAside[why] + (key === null ? w.setAsideStays : fillWords(w.setAsideWhere, { key }));
}

/** A card's count in words. */
export function countWords(lang: Lang, done: number, total: number): string {
  const w = progressWords[lang];
  return fillWords(done === total && total > 0 ? w.countAll : w.count, { done, total });
}

