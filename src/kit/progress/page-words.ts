/**
 * The words of progress on a lesson page (page.ts), apart from the home page's (words.ts) so
 * that the lesson page's chunk carries only these (French typography written out).
 */
import type { Lang } from '../i18n';

const NB = '\u202f';

export const pageWords: Readonly<Record<Lang, { readonly setAside: string; readonly setAsideStays: string; readonly notKept: string; readonly doneBefore: string }>> = {
  fr: {
    setAside: `La progression gardée dans ce navigateur était illisible (abîmée, ou d’une autre version du site)${NB}: elle est mise de côté, intacte, sous la clé «${NB}{key}${NB}», et une nouvelle progression commence.`,
    setAsideStays: `La progression gardée dans ce navigateur était illisible (abîmée, ou d’une autre version du site)${NB}: elle est laissée intacte, mais le stockage est plein et rien de nouveau n’est gardé.`,
    notKept: `Ce navigateur refuse de garder des données (navigation privée, ou stockage plein)${NB}: la page marche, mais votre progression ne sera pas gardée.`,
    doneBefore: '✓ Déjà réussi (gardé dans ce navigateur)',
  },
  en: {
    setAside: 'The progress kept in this browser could not be read (damaged, or from another version of the site): it is set aside, untouched, under the key “{key}”, and a new record starts.',
    setAsideStays: 'The progress kept in this browser could not be read (damaged, or from another version of the site): it is left untouched, but storage is full and nothing new is kept.',
    notKept: 'This browser refuses to keep data (private browsing, or storage full): the page works, but your progress will not be kept.',
    doneBefore: '✓ Done before (kept in this browser)',
  },
};
