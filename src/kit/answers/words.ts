/**
 * The words of typed answers' feedback (issue 21), in both languages, the same keys in each (the
 * types keep them in step): why a field is not read, the verdict, and each diagnosed mistake in
 * words, saying what the student did and why it differs, never the right value. Loaded with the
 * judging code, at the first check; the form's own words are in ./form-words.ts. French as printed: U+202F
 * before ; : ! ? and inside « », ’ (these strings are not passed through the build's typography).
 */
import type { Lang } from '../i18n';
import type { ExpressionError } from './expression';
import type { MistakeName } from './mistakes';

export interface AnswerWords {
  readonly right: string;
  readonly wrong: string;
  /** `{n}` is the number of entries off. */
  readonly entriesOff: (n: number) => string;
  /** `n` fields (n ≥ 1) left empty. */
  readonly emptyFields: (n: number) => string;
  readonly mistakes: Readonly<Record<MistakeName, string>>;
  readonly fieldErrors: Readonly<Record<ExpressionError['error'], string>>;
}

const NNBSP = '\u202f';

export const answerWords: Readonly<Record<Lang, AnswerWords>> = {
  fr: {
    right: `Juste${NNBSP}!`,
    wrong: 'Pas encore.',
    entriesOff: (n) => (n === 1 ? 'Un coefficient est faux (marqué).' : `${n} coefficients sont faux (marqués).`),
    emptyFields: (n) => (n === 1 ? 'Une case est vide.' : `${n} cases sont vides.`),
    mistakes: {
      transposed: `Vous avez écrit la transposée${NNBSP}: lignes et colonnes échangées. Sur la diapositive, chaque colonne est l’image d’un vecteur de base.`,
      inverse: `Vous avez écrit l’inverse${NNBSP}: la transformation qui défait celle demandée (le changement de repère pris dans l’autre sens).`,
      order: `Le produit est pris dans l’autre ordre${NNBSP}: avec des vecteurs colonnes, la matrice appliquée en premier est la plus à droite.`,
      sign: `Le signe d’un sinus est inversé${NNBSP}: revoyez dans quel sens tourne la rotation (sens direct autour de l’axe).`,
      'half-angle': `L’angle n’est pas le bon${NNBSP}: un quaternion de rotation porte le demi-angle, cos(θ/2) et sin(θ/2), pas θ.`,
      degrees: `Des degrés ont été lus comme des radians${NNBSP}: convertissez l’angle (× π/180) avant le sinus et le cosinus.`,
      storage: `Le tableau en mémoire a été lu ligne par ligne${NNBSP}: il range la matrice colonne par colonne.`,
      negated: `Tous les signes sont inversés${NNBSP}: vous avez écrit l’opposé.`,
    },
    fieldErrors: {
      empty: 'Champ vide.',
      syntax: `Illisible${NNBSP}: un nombre ou une expression comme 0,5, √3/2, pi/6, cos(30°).`,
      unknown: `Nom inconnu${NNBSP}: seuls π (pi), √ (sqrt), sin, cos, tan et leurs réciproques sont connus.`,
      arguments: `Une fonction prend un seul argument${NNBSP}: cos(x).`,
      'not-finite': `Pas un nombre fini (une division par zéro${NNBSP}?).`,
    },
  },
  en: {
    right: 'Right!',
    wrong: 'Not yet.',
    entriesOff: (n) => (n === 1 ? 'One entry is off (marked).' : `${n} entries are off (marked).`),
    emptyFields: (n) => (n === 1 ? 'One box is empty.' : `${n} boxes are empty.`),
    mistakes: {
      transposed: 'You wrote the transpose: rows and columns swapped. On the slide, each column is the image of a basis vector.',
      inverse: 'You wrote the inverse: the transformation that undoes the one asked for (the change of frame taken the other way).',
      order: 'The product is taken in the other order: with column vectors, the matrix applied first is the rightmost.',
      sign: 'One sine has the wrong sign: check which way the rotation turns (counter-clockwise about its axis).',
      'half-angle': 'The angle is not the right one: a rotation quaternion carries the half angle, cos(θ/2) and sin(θ/2), not θ.',
      degrees: 'Degrees were read as radians: convert the angle (× π/180) before taking its sine and cosine.',
      storage: 'The array in memory was read row by row: it stores the matrix column by column.',
      negated: 'Every sign is flipped: you wrote the opposite.',
    },
    fieldErrors: {
      empty: 'Empty field.',
      syntax: 'Cannot read this: a number or an expression such as 0.5, √3/2, pi/6, cos(30°).',
      unknown: 'Unknown name: only π (pi), √ (sqrt), sin, cos, tan and their inverses are known.',
      arguments: 'A function takes one argument: cos(x).',
      'not-finite': 'Not a finite number (a division by zero?).',
    },
  },
};
