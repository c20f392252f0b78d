/**
 * The words of an entry exercise's form (dom/entry-exercise.ts), in both languages, the same keys
 * in each: loaded with the form, apart from the feedback's (./words.ts, loaded at the first
 * check). French as printed: U+202F before ; : ! ? (not passed through the build's typography).
 */
import type { Lang } from '../i18n';

export interface FormWords {
  /** `{givens}`: the givens, written by the form. */
  readonly given: string;
  /** A matrix box's name, `{row}` and `{col}` from 1. */
  readonly cell: string;
  /** A vector's box, `{i}` from 1. */
  readonly component: string;
  /** A number's one box. */
  readonly number: string;
  /** Under the boxes: what may be typed. */
  readonly help: string;
  /** A box that cannot be read: `{field}`, `{error}`. */
  readonly fieldError: string;
}

const NNBSP = '\u202f';

export const formWords: Readonly<Record<Lang, FormWords>> = {
  fr: {
    given: `Données${NNBSP}: {givens}.`,
    cell: 'ligne {row}, colonne {col}',
    component: 'composante {i}',
    number: 'réponse',
    help: `Un nombre ou une expression par case${NNBSP}: 0,5${NNBSP}; −1/2${NNBSP}; √3/2${NNBSP}; pi/6${NNBSP}; cos(30°).`,
    fieldError: `{field}${NNBSP}: {error}`,
  },
  en: {
    given: 'Given: {givens}.',
    cell: 'row {row}, column {col}',
    component: 'component {i}',
    number: 'answer',
    help: 'One number or expression per box: 0.5, −1/2, √3/2, pi/6, cos(30°).',
    fieldError: '{field}: {error}',
  },
};
