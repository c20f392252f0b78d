/**
 * Languages of the interface. The French dictionary defines the keys; the English one is typed
 * against it, so a key missing in either language fails the type check.
 */
import { frenchTypography } from './typography.ts';

export type Lang = 'fr' | 'en';
export const languages: readonly Lang[] = ['fr', 'en'];

const fr = {
  siteTitle: 'Transformations 3D',
  siteSubtitle: 'Univers virtuels — le cours de transformations de l’ENIB, à manipuler',
  homeIntro:
    'Chaque leçon reprend une partie du cours : changez un angle, un axe ou un point de contrôle et regardez les matrices se mettre à jour à côté de la vue 3D.',
  conventionsTitle: 'Conventions',
  conventionsText:
    'Monde z vers le haut comme sur les diapositives, vecteurs colonnes (P′ = M P), matrices stockées par colonnes comme WebGL, quaternions [q₀, q₁, q₂, q₃] partie scalaire en tête.',
  lessonsHeading: 'Les leçons',
  lessonSoon: 'en préparation',
  lessonOpen: 'Ouvrir la leçon',
  languageSwitch: 'Langue',
  switchTo: 'English',
  slidesLabel: 'Diapositives',
  home: 'Accueil',
  skipToContent: 'Aller au contenu',
  controlsHeading: 'Paramètres',
  reset: 'Valeurs par défaut',
  precision: 'Décimales',
  viewMode: 'Lecture des matrices',
  viewWritten: 'Telle qu’écrite (P′ = M P)',
  viewTransposed: 'Transposée (P′ᵀ = Pᵀ Mᵀ)',
  viewMemory: 'Mémoire (16 flottants WebGL)',
  viewWrittenHelp: 'Vecteurs colonnes, la matrice telle que la diapositive l’écrit.',
  viewTransposedHelp: 'Convention des vecteurs lignes : la même transformation s’écrit avec Mᵀ, à droite du point.',
  viewMemoryHelp: 'L’ordre des 16 nombres en mémoire, colonne par colonne, tel que WebGL, gl-matrix et three.js les reçoivent.',
  copyAsCode: 'Copier en code',
  copied: 'Copié',
  copyFailed: 'Copie impossible ici : sélectionnez le code ci-dessus.',
  formulasHeading: 'Matrices',
  stepsHeading: 'Étapes',
  stepPrevious: 'Étape précédente',
  stepNext: 'Étape suivante',
  stepOf: 'Étape {n} sur {total}',
  presentOn: 'Mode présentation',
  presentOff: 'Quitter la présentation',
  presentParam: 'le mode présentation (present)',
  shortcutsTitle: 'Raccourcis clavier',
  shortcutPresent: 'P : mode présentation',
  shortcutNext: 'Page suivante, → ou Espace : étape suivante',
  shortcutPrevious: 'Page précédente, ← ou Maj + Espace : étape précédente',
  shortcutFirstLast: 'Début, Fin : première, dernière étape',
  shortcutClicker: 'Une télécommande de présentation envoie Page suivante et Page précédente : elles changent d’étape partout, même dans un champ ou un curseur. Un champ, un curseur ou un éditeur qui a le focus garde ses propres touches (← →, Espace).',
  shortcutBlank: 'B ou . : écran noir (B de nouveau, ou un clic, pour revenir)',
  shortcutDrawer: 'C : en présentation, ouvrir ou fermer les réglages et éditeurs',
  shortcutFullscreen: 'F : plein écran',
  shortcutUndo: 'Ctrl + Z : annuler un changement ; Ctrl + Maj + Z ou Ctrl + Y : le refaire (comme Précédent et Suivant du navigateur)',
  shortcutHelp: '? : cette aide',
  shortcutEscape: 'Échap : fermer',
  shortcutLesson: 'Dans cette leçon',
  drawerButton: 'Réglages',
  swipeScrolls: 'Glisser fait défiler',
  swipeScrollsHelp: 'Enfoncé : un glissement sur la vue fait défiler la page au lieu de tourner la vue.',
  saveImage: 'Enregistrer la vue en image (PNG)',
  saveImageUnavailable: 'Pas d’image à enregistrer : la vue 3D n’est pas affichée',
  saveImageFailed: 'L’image n’a pas pu être faite : réessayez',
  drawerTitle: 'Réglages et éditeurs',
  noPictureYet: 'Ces valeurs n’ont pas d’image : la vue 3D montre la leçon à ses valeurs par défaut, jusqu’à ce que les paramètres en donnent une.',
  close: 'Fermer',
  formulaScrolls: 'Formule (défile horizontalement)',
  noWebGL: 'WebGL n’est pas disponible dans ce navigateur : la vue 3D ne peut pas s’afficher. Les paramètres, les matrices et le texte fonctionnent normalement.',
  contextLost: 'Le contexte WebGL a été perdu (pilote graphique ou onglet en arrière-plan). La vue reviendra dès que le navigateur le rétablit.',
  sceneLoading: 'Chargement de la vue 3D…',
  sceneFailed: 'La vue 3D n’a pas pu se charger. Les matrices restent à jour.',
  noticeInvalid: 'La valeur « {given} » donnée pour {param} n’est pas valable : {used} est utilisé.',
  noticeClamped: '{param} = {given} est hors de l’intervalle permis : {used} est utilisé.',
  noticeLang: 'La langue « {given} » n’est pas proposée.',
  exercisesHeading: 'À vous',
  exerciseCheck: 'Vérifier',
  exerciseWaiting: 'Pas encore : changez les paramètres.',
  exerciseDone: 'Réussi !',
  valueUndefined: 'non défini',
  meshUpdateTime: 'mise à jour du maillage : {ms} ms',
  entryFrom: 'coefficient {entry}',
  unitDegrees: '°',
  numberInvalid: '« {given} » n’est pas un nombre : la dernière valeur valable, {used}, est gardée. Écrivez par exemple 0,5 (ou 0.5).',
  numberEmpty: 'Le champ est vide : la dernière valeur valable, {used}, est gardée.',
  numberFitted: '{given} est hors de l’intervalle permis, de {min} à {max} : {used} est utilisé.',
  numberRounded: '{given} n’est pas une valeur permise ici (pas de {step}) : {used} est utilisé.',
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
  slidesLabel: 'Slides',
  home: 'Home',
  skipToContent: 'Skip to content',
  controlsHeading: 'Parameters',
  reset: 'Reset to defaults',
  precision: 'Decimals',
  viewMode: 'Reading the matrices',
  viewWritten: 'As written (P′ = M P)',
  viewTransposed: 'Transposed (P′ᵀ = Pᵀ Mᵀ)',
  viewMemory: 'Memory (16 WebGL floats)',
  viewWrittenHelp: 'Column vectors: the matrix as the slide writes it.',
  viewTransposedHelp: 'Row-vector convention: the same transformation is written with Mᵀ, to the right of the point.',
  viewMemoryHelp: 'The order of the 16 numbers in memory, column by column, as WebGL, gl-matrix and three.js receive them.',
  copyAsCode: 'Copy as code',
  copied: 'Copied',
  copyFailed: 'Copying is not allowed here: select the code above.',
  formulasHeading: 'Matrices',
  stepsHeading: 'Steps',
  stepPrevious: 'Previous step',
  stepNext: 'Next step',
  stepOf: 'Step {n} of {total}',
  presentOn: 'Presentation mode',
  presentOff: 'Leave presentation',
  presentParam: 'presentation mode (present)',
  shortcutsTitle: 'Keyboard shortcuts',
  shortcutPresent: 'P: presentation mode',
  shortcutNext: 'Page Down, → or Space: next step',
  shortcutPrevious: 'Page Up, ← or Shift + Space: previous step',
  shortcutFirstLast: 'Home, End: first, last step',
  shortcutClicker: 'A presentation clicker sends Page Down and Page Up: they change the step everywhere, even in a field or on a slider. A field, a slider or an editor that has the focus keeps its own keys (← →, Space).',
  shortcutBlank: 'B or .: blank screen (B again, or a click, to come back)',
  shortcutDrawer: 'C: while presenting, open or close the controls and editors',
  shortcutFullscreen: 'F: full screen',
  shortcutUndo: 'Ctrl + Z: undo a change; Ctrl + Shift + Z or Ctrl + Y: redo it (as the browser’s Back and Forward)',
  shortcutHelp: '?: this help',
  shortcutEscape: 'Esc: close',
  shortcutLesson: 'In this lesson',
  drawerButton: 'Controls',
  swipeScrolls: 'Swipe scrolls',
  swipeScrollsHelp: 'Pressed: a swipe on the view scrolls the page instead of turning the view.',
  saveImage: 'Save the view as an image (PNG)',
  saveImageUnavailable: 'No image to save: the 3D view is not shown',
  saveImageFailed: 'The image could not be made: try again',
  drawerTitle: 'Controls and editors',
  noPictureYet: 'These values have no picture: the 3D view shows the lesson at its default values until the parameters give one.',
  close: 'Close',
  formulaScrolls: 'Formula (scrolls sideways)',
  noWebGL: 'WebGL is not available in this browser, so the 3D view cannot be shown. The parameters, the matrices and the text work as usual.',
  contextLost: 'The WebGL context was lost (graphics driver, or a background tab). The view comes back as soon as the browser restores it.',
  sceneLoading: 'Loading the 3D view…',
  sceneFailed: 'The 3D view could not be loaded. The matrices stay up to date.',
  noticeInvalid: 'The value “{given}” given for {param} is not valid: {used} is used instead.',
  noticeClamped: '{param} = {given} is outside the allowed range: {used} is used instead.',
  noticeLang: 'The language “{given}” is not offered.',
  exercisesHeading: 'Your turn',
  exerciseCheck: 'Check',
  exerciseWaiting: 'Not yet: change the parameters.',
  exerciseDone: 'Well done!',
  valueUndefined: 'undefined',
  meshUpdateTime: 'mesh update: {ms} ms',
  entryFrom: 'entry {entry}',
  unitDegrees: '°',
  numberInvalid: '“{given}” is not a number: the last valid value, {used}, is kept. Write for instance 0.5 (or 0,5).',
  numberEmpty: 'The field is empty: the last valid value, {used}, is kept.',
  numberFitted: '{given} is outside the allowed range, {min} to {max}: {used} is used.',
  numberRounded: '{given} is not a value allowed here (steps of {step}): {used} is used.',
  footer: 'After “Univers Virtuels — Transformations”, A. Nédélec, ENIB (CERV).',
};

/** The French strings as printed: typed with plain spaces and ', given their French typography here (typography.ts). */
const frPrinted = Object.fromEntries(Object.entries(fr).map(([k, v]) => [k, frenchTypography(v)])) as UiStrings;

export const ui: Record<Lang, UiStrings> = { fr: frPrinted, en };

export function isLang(x: unknown): x is Lang {
  return x === 'fr' || x === 'en';
}

/** The language to show: ?lang= first, then the last choice, then the browser's, then French (the course's). */
export function chooseLang(query: string | null, stored: string | null, browser: readonly string[]): Lang {
  return langRule(query, stored, browser) as Lang;
}

/**
 * The rule itself, written as self-contained plain JavaScript (no imports, no TypeScript-only
 * syntax inside) so the very same function text can run inline in a page's <head>, before the
 * first paint (`langBootScript`): a page that has both languages in its HTML shows the right one
 * at once, and nothing moves when the rest of the scripts arrive.
 */
function langRule(query: string | null, stored: string | null, browser: readonly string[]): string {
  const ok = function (x: unknown) {
    return x === 'fr' || x === 'en';
  };
  const fromQuery = query === null ? null : new URLSearchParams(query).get('lang');
  if (ok(fromQuery)) return fromQuery as string;
  if (ok(stored)) return stored as string;
  for (let k = 0; k < browser.length; k++) {
    const base = String(browser[k]).toLowerCase().slice(0, 2);
    if (ok(base)) return base;
  }
  return 'fr';
}

/** A page's <title> and <meta name="description"> in one language. */
export interface PageHead {
  readonly title: string;
  readonly description: string;
}

/**
 * An inline <head> script: sets <html lang> and data-lang from the same rule before the body is
 * painted, and, given the page's head in each language, its title and description (the page is
 * served with the French ones). It must come after the <title> and <meta name="description">.
 * (The function's source is compiled JavaScript by the time this runs, at build time.)
 * @param heads the page's title and description per language; none leaves them as served
 */
export function langBootScript(heads?: Readonly<Record<Lang, PageHead>>): string {
  const setHead = heads
    ? `var h=${scriptJson(heads)}[l];document.title=h.title;` +
      `var d=document.querySelector('meta[name="description"]');if(d)d.setAttribute('content',h.description);`
    : '';
  return `(function(){var rule=${langRule.toString()};var stored=null;try{stored=localStorage.getItem('lang')}catch(e){}` +
    `var l=rule(location.search,stored,navigator.languages||[navigator.language||'']);` +
    `document.documentElement.lang=l;document.documentElement.setAttribute('data-lang',l);${setHead}})()`;
}

/** JSON that is safe inside an inline <script>: no `</script>` or `<!--` can appear in it. */
function scriptJson(value: unknown): string {
  return JSON.stringify(value).replace(/</g, '\\u003c');
}

/** A UI string with `{name}` placeholders filled in (values are inserted as text by the caller). */
export function fill(template: string, values: Record<string, string | number>): string {
  return template.replace(/\{(\w+)\}/g, (m, k: string) => (k in values ? String(values[k]) : m));
}
