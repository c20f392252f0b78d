/**
 * The lattice editor's rules, pure (src/kit/dom/lattice-editor.ts draws it): which key does what,
 * which point comes before or after the selected one, how a move or a reset changes the lattice
 * parameter, how a selection is brought within the lattice's degrees, and the editor's words in
 * both languages (its keys written so the kit's `?` dialog can list them).
 *
 * The keys act only while the editor's key surface has focus, and they leave alone what the kit
 * keeps for itself: Page Up, Page Down and Space (a presentation clicker's keys: the step), and
 * B, P, F, ? (the kit's shortcuts). With Ctrl, Meta or Alt held a key is the browser's or the
 * system's, never the editor's.
 */
import type { Vec3 } from '../math/types';
import type { Lang } from './i18n';
import { withLatticeMove, type LatticeMoves } from './params/lattice-spec';

/** One control point's indices (i, j, k). */
export type LatticeNode = readonly [number, number, number];

/** What the editor does: choose the previous or next point, move the point by one step along an axis, put it back at rest. */
export type EditorAction = 'previous' | 'next' | 'x-' | 'x+' | 'y-' | 'y+' | 'z-' | 'z+' | 'reset';

/** The buttons' order in the editor. */
export const EDITOR_ACTIONS: readonly EditorAction[] = ['previous', 'next', 'x-', 'x+', 'y-', 'y+', 'z-', 'z+', 'reset'];

/** How far one press moves the point, world units (the same in every lattice lesson). */
export const EDITOR_STEP = 0.05;

/** What the editor knows of a key press. */
export interface EditorKey {
  readonly key: string;
  readonly shiftKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
}

/** Keys the editor never takes, whatever its map: the kit's step keys (a clicker's) and shortcuts. */
export const KIT_KEYS: readonly string[] = ['PageUp', 'PageDown', ' ', 'Spacebar', 'b', 'B', 'p', 'P', 'f', 'F', '?'];

/**
 * The action of a key pressed on the editor's key surface, or null (the key is left to the page).
 * ← → move along x; ↓ ↑ along y; Shift+↓ Shift+↑ along z; [ ] the previous, next point;
 * Delete, Backspace or 0 put the point back at rest.
 */
export function editorKeyAction(e: EditorKey): EditorAction | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  switch (e.key) {
    case 'ArrowLeft':
      return e.shiftKey ? null : 'x-';
    case 'ArrowRight':
      return e.shiftKey ? null : 'x+';
    case 'ArrowDown':
      return e.shiftKey ? 'z-' : 'y-';
    case 'ArrowUp':
      return e.shiftKey ? 'z+' : 'y+';
    case '[':
      return 'previous';
    case ']':
      return 'next';
    case 'Delete':
    case 'Backspace':
    case '0':
      return 'reset';
    default:
      return null;
  }
}

const sameNode = (a: LatticeNode, b: LatticeNode): boolean => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
const before = (a: LatticeNode, b: LatticeNode): boolean => a[0] - b[0] < 0 || (a[0] === b[0] && (a[1] - b[1] < 0 || (a[1] === b[1] && a[2] < b[2])));

/**
 * The point before or after `current` in `order` (wrapping around). A point not in the list (a
 * merged twin named under another of its names) steps from where it would stand in (i, j, k) order.
 * @param order the points [ ] walk, in (i, j, k) order, each once
 * @param current the selected point
 * @param by +1 the next point, −1 the previous one
 */
export function stepNode(order: readonly LatticeNode[], current: LatticeNode, by: 1 | -1): LatticeNode {
  if (order.length === 0) return current;
  const at = order.findIndex((p) => sameNode(p, current));
  if (at >= 0) return order[(at + by + order.length) % order.length]!;
  // not listed: the first listed point after it, or the last one before it
  const after = order.findIndex((p) => before(current, p));
  if (by > 0) return order[after >= 0 ? after : 0]!;
  return order[((after >= 0 ? after : order.length) - 1 + order.length) % order.length]!;
}

/** Every node of a box lattice of degrees l, m, n, in (i, j, k) order, k fastest (the order of src/math/ffd.ts). */
export function boxNodes(l: number, m: number, n: number): LatticeNode[] {
  const out: LatticeNode[] = [];
  for (let i = 0; i <= l; i++) for (let j = 0; j <= m; j++) for (let k = 0; k <= n; k++) out.push([i, j, k]);
  return out;
}

/**
 * A selection brought within the lattice: each index rounded, at least 0 and at most its degree
 * (`select=5,5,5` on a lattice of degrees 3, 3, 3 is P333, and says so).
 */
export function boundSelection(select: readonly number[], max: readonly [number, number, number]): [number, number, number] {
  const fit = (x: number | undefined, top: number) => Math.min(top, Math.max(0, Math.round(Number.isFinite(x) ? x! : 0)));
  return [fit(select[0], max[0]), fit(select[1], max[1]), fit(select[2], max[2])];
}

/** Whether a selection is within the lattice (boundSelection would leave it as it is). */
export function withinDegrees(select: readonly number[], max: readonly [number, number, number]): boolean {
  const b = boundSelection(select, max);
  return b[0] === select[0] && b[1] === select[1] && b[2] === select[2];
}

// Sums of steps are written to the parameter's own grid by the store; here only the float noise of
// 0.1 + 0.05 goes (so that two presses within one frame add up to a clean 0.15).
const clean = (x: number): number => Math.round(x * 1e9) / 1e9 + 0;

/**
 * The lattice after an action on point `node` (the node its moves are stored under: a merged
 * point's canonical name): its displacement from rest changed by ±step along one axis, or
 * removed (back at rest). Other points are untouched.
 * @param moves the lattice parameter's value
 * @param node the point moved
 * @param action a move or 'reset' (previous / next change the selection, not the lattice: moves come back as they were)
 * @param step the length of one move, world units
 */
export function applyToMoves(moves: LatticeMoves, node: LatticeNode, action: EditorAction, step = EDITOR_STEP): LatticeMoves {
  const [i, j, k] = node;
  if (action === 'reset') return withLatticeMove(moves, i, j, k, [0, 0, 0]);
  if (action === 'previous' || action === 'next') return moves;
  const axis = 'xyz'.indexOf(action[0]!);
  const at = moves.find((mv) => mv.i === i && mv.j === j && mv.k === k)?.d ?? ([0, 0, 0] as Vec3);
  const d: [number, number, number] = [at[0], at[1], at[2]];
  d[axis] = clean(d[axis]! + (action[1] === '+' ? step : -step));
  return withLatticeMove(moves, i, j, k, d);
}

/** The editor's words. */
export interface EditorWords {
  readonly title: string;
  /** The key surface's label (what a screen reader announces as it takes the focus). */
  readonly surface: string;
  /** Shown in the key surface, with the keys: what to do first. */
  readonly surfaceHint: string;
  readonly selected: string;
  readonly previous: string;
  readonly next: string;
  readonly reset: string;
  /** Accessible names of the move buttons: `{axis}` and `{step}` (signed) are filled in. */
  readonly move: string;
  /** The keys in one sentence, under the editor. */
  readonly help: string;
  /** Where the displacement is shown, after the point's name. */
  readonly displacement: string;
}

const N = '\u202f'; // French puts a narrow no-break space before : ; ! ? (typography.ts)

export const EDITOR_WORDS: Readonly<Record<Lang, EditorWords>> = {
  fr: {
    title: 'Déplacer le point choisi au clavier',
    surface: 'Zone des touches de l’éditeur de points',
    surfaceHint: 'Cliquez ici ou venez-y par Tab, puis utilisez les touches.',
    selected: `Point choisi${N}:`,
    previous: '◀ point précédent',
    next: 'point suivant ▶',
    reset: 'Remettre ce point au repos',
    move: 'Déplacer le point de {step} selon {axis}',
    help: `Quand la zone des touches a le focus${N}: ← → selon x, ↓ ↑ selon y, Maj+↓ Maj+↑ selon z, [ ] point précédent, suivant, Suppr, Retour arrière ou 0 remet le point au repos. Ailleurs, ← → changent d’étape.`,
    displacement: 'déplacement d',
  },
  en: {
    title: 'Move the selected point from the keyboard',
    surface: 'Key area of the point editor',
    surfaceHint: 'Click here or Tab to it, then use the keys.',
    selected: 'Selected point:',
    previous: '◀ previous point',
    next: 'next point ▶',
    reset: 'Put this point back at rest',
    move: 'Move the point by {step} along {axis}',
    help: 'While the key area has focus: ← → along x, ↓ ↑ along y, Shift+↓ Shift+↑ along z, [ ] previous, next point, Delete, Backspace or 0 puts the point back at rest. Elsewhere, ← → change the step.',
    displacement: 'displacement d',
  },
};

/** The editor's keys, for the kit's `?` dialog: the keys as printed and what they do, in each language. */
export const EDITOR_KEYS: Readonly<Record<Lang, readonly { readonly keys: string; readonly does: string }[]>> = {
  fr: [
    { keys: '← →', does: 'déplacer le point choisi selon x' },
    { keys: '↓ ↑', does: 'le déplacer selon y' },
    { keys: 'Maj+↓ Maj+↑', does: 'le déplacer selon z' },
    { keys: '[ ]', does: 'point précédent, point suivant' },
    { keys: 'Suppr, Retour arrière, 0', does: 'remettre le point au repos' },
  ],
  en: [
    { keys: '← →', does: 'move the selected point along x' },
    { keys: '↓ ↑', does: 'move it along y' },
    { keys: 'Shift+↓ Shift+↑', does: 'move it along z' },
    { keys: '[ ]', does: 'previous point, next point' },
    { keys: 'Delete, Backspace, 0', does: 'put the point back at rest' },
  ],
};

/** The editor's keys as lines of a lesson's `?` dialog (LessonSpec.shortcuts): what they do, and while what has the focus. */
export const EDITOR_SHORTCUTS: Readonly<Record<Lang, readonly string[]>> = {
  fr: [EDITOR_WORDS.fr.title + ', quand la zone des touches de l’éditeur a le focus :', ...EDITOR_KEYS.fr.map((k) => `${k.keys} : ${k.does}`)],
  en: [EDITOR_WORDS.en.title + ', while the editor’s key area has the focus:', ...EDITOR_KEYS.en.map((k) => `${k.keys}: ${k.does}`)],
};
