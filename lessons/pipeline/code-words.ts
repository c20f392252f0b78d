/**
 * The words of the pipeline lesson's "whole chain as code" part (code-part.ts), in both
 * languages, typed alike. French as printed: a narrow no-break space (U+202F) before ; : ! ?,
 * the apostrophe ’. The code itself is the same in both languages (code.ts).
 */
import type { Lang } from '../../src/kit/i18n';
import type { Convention } from './model';

export interface CodeWords {
  /** The part's <summary>. */
  readonly summary: string;
  /** What the code does, `{conv}` standing for the convention's name (beyond the slides: said so). */
  readonly intro: string;
  /** Each convention's name as `intro` says it. */
  readonly conventions: Readonly<Record<Convention, string>>;
  /** The legend of the choice of library. */
  readonly library: string;
  /** The code block's accessible name. */
  readonly codeLabel: string;
  readonly copy: string;
  readonly copied: string;
  readonly copyFailed: string;
  /** While the code generator loads (the first opening). */
  readonly loading: string;
  readonly loadFailed: string;
  /** The model has no chain to write (near not in front of far). */
  readonly noChain: string;
}

export const WORDS: Readonly<Record<Lang, CodeWords>> = {
  fr: {
    summary: 'Toute la chaîne en code',
    intro: 'Le point P de l’objet jusqu’à son pixel, avec la convention choisie ({conv})\u202f: les trois matrices, la division par w, puis le viewport (y vers le bas). Au-delà du cours\u202f: le même calcul écrit pour une bibliothèque, à copier.',
    conventions: { course: 'celle du cours', opengl: 'OpenGL / three.js', webgpu: 'WebGPU' },
    library: 'Bibliothèque',
    codeLabel: 'Code de toute la chaîne',
    copy: 'Copier le code',
    copied: 'Code copié.',
    copyFailed: 'Le navigateur refuse la copie\u202f: le code est sélectionné, copiez-le à la main.',
    loading: 'Chargement du code…',
    loadFailed: 'Le code n’a pas pu être chargé\u202f: refermez puis rouvrez pour réessayer.',
    noChain: 'Pas de code\u202f: near doit être plus petit que far.',
  },
  en: {
    summary: 'The whole chain as code',
    intro: 'The point P from the object to its pixel, under the chosen convention ({conv}): the three matrices, the division by w, then the viewport (y down). Beyond the slides: the same computation written for a library, to copy.',
    conventions: { course: 'the course’s', opengl: 'OpenGL / three.js', webgpu: 'WebGPU' },
    library: 'Library',
    codeLabel: 'Code of the whole chain',
    copy: 'Copy the code',
    copied: 'Code copied.',
    copyFailed: 'The browser refuses to copy: the code is selected, copy it by hand.',
    loading: 'Loading the code…',
    loadFailed: 'The code could not be loaded: close and open again to retry.',
    noChain: 'No code: near must be less than far.',
  },
};
