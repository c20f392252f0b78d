/**
 * The lattice editor: ONE keyboard editor for every lesson with a lattice of control points (ffd,
 * effd), a page part placed under the 3D view. It shows the selected point and its displacement,
 * and offers the same buttons and keys everywhere:
 * - buttons: previous / next point, x−, x+, y−, y+, z−, z+ (one step, EDITOR_STEP), put this
 *   point back at rest;
 * - keys, only while its key surface (a focusable area of its own, not its buttons) has focus:
 *   ← → x, ↓ ↑ y, Shift+↓ Shift+↑ z, [ ] previous / next point, Delete, Backspace or 0 reset
 *   (src/kit/lattice-keys.ts). A key the editor takes is marked handled (preventDefault), so the
 *   kit's step keys leave it alone; every other key (Page Up, Page Down, Space, and ← → after a
 *   click on a button, whose focus is the button's) goes on to the page.
 * It writes only two parameters through the store: the selection (`select=i,j,k`) and the
 * lattice (`P=i,j,k,dx,dy,dz;…`). A lesson says which point the model uses, the order in which
 * [ ] walk the points, and, for merged points, the node a move is stored under.
 */
import type { Vec3 } from '../../math/types';
import { formatNumber, formatVector } from '../format';
import type { Lang } from '../i18n';
import type { PageContext, PagePart, PagePartHandle } from '../lesson';
import type { LatticeMoves } from '../params/lattice-spec';
import { applyToMoves, EDITOR_ACTIONS, EDITOR_STEP, EDITOR_WORDS, editorKeyAction, stepNode, type EditorAction, type LatticeNode } from '../lattice-keys';
import { h, setAttr, setText } from './html';
import './lattice-editor.css';

export interface LatticeEditorOptions<M> {
  /** The selection parameter, a vec3 of integers (default `select`). */
  readonly selectParam?: string;
  /** The lattice parameter (default `P`). */
  readonly latticeParam?: string;
  /** The point the model uses (its indices within the lattice). */
  readonly selected: (model: M) => LatticeNode;
  /** Its displacement from rest, as the model has it. */
  readonly displacement: (model: M) => Vec3;
  /** The points [ ] walk, in (i, j, k) order, each movable point once (a merged point under one of its names). */
  readonly order: (model: M) => readonly LatticeNode[];
  /** The node a move of this point is stored under (a merged point's canonical node); default the point itself. */
  readonly canonical?: (node: LatticeNode) => LatticeNode;
  /** The point's name as the page writes it; default P with the indices as subscripts (P₃₀₃). */
  readonly name?: (node: LatticeNode) => string;
  /** One move's length, world units; default EDITOR_STEP. */
  readonly step?: number;
}

const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';
/** P with its indices as subscript digits: P₃₀₃. */
export const subscriptName = (node: LatticeNode): string => `P${node.join('').replace(/\d/g, (d) => SUBSCRIPTS[Number(d)]!)}`;

// one editor per page: ids for its labels
let editors = 0;

/**
 * The editor as a page part.
 * @example await mountLesson(lesson, { parts: [latticeEditor({ selected: (m) => m.selected, displacement: (m) => m.d, order: (m) => boxNodes(3, 3, 3) })] })
 */
export function latticeEditor<M, P>(o: LatticeEditorOptions<M>): PagePart<M, P> {
  const selectParam = o.selectParam ?? 'select';
  const latticeParam = o.latticeParam ?? 'P';
  const canonical = o.canonical ?? ((node: LatticeNode) => node);
  const name = o.name ?? subscriptName;
  const step = o.step ?? EDITOR_STEP;

  return (ctx: PageContext<M, P>): PagePartHandle<M, P> => {
    const id = `lattice-editor-${++editors}`;
    const title = h('h2', { class: 'lattice-editor__title', id: `${id}-title` });
    // what is selected, in three runs: its name, the displacement's label, the displacement (kept on one line)
    const pointName = h('span', { class: 'lattice-editor__name' });
    const dLabel = h('span');
    const dValue = h('span', { class: 'lattice-editor__vector' });
    const current = h('p', { class: 'lattice-editor__current', id: `${id}-current`, 'aria-live': 'polite' }, pointName, dLabel, dValue);
    const hint = h('p', { class: 'lattice-editor__hint' });
    const help = h('p', { class: 'lattice-editor__help', id: `${id}-help` });
    // the key surface: focusable on its own, apart from the buttons (a click on a button leaves ← → to the page)
    const surface = h('div', {
      class: 'lattice-editor__surface', tabindex: 0, role: 'application', 'data-key-surface': '',
      'aria-describedby': `${id}-current ${id}-help`,
    }, current, hint);
    const buttons = EDITOR_ACTIONS.map((action) => h('button', { type: 'button', class: 'button lattice-editor__button', 'data-action': action }));
    const group = h('div', { class: 'lattice-editor__buttons', role: 'group', 'aria-labelledby': `${id}-title` }, ...buttons);
    const element = h('section', { class: 'lattice-editor', 'aria-labelledby': `${id}-title`, 'data-lattice-editor': '' }, title, surface, group, help);
    ctx.place(element, 'below-viewport');

    // What this part asked for and the page has not drawn yet: presses faster than the frames
    // build on it, not on the last drawn state (or a press would undo the one before it).
    let pending: { select?: LatticeNode; moves?: LatticeMoves } = {};
    const act = (action: EditorAction) => {
      const state = ctx.store.get();
      const params = state.params as Record<string, unknown>;
      const node = pending.select ?? o.selected(state.model);
      if (action === 'previous' || action === 'next') {
        pending.select = stepNode(o.order(state.model), node, action === 'next' ? 1 : -1);
        ctx.store.setParams({ [selectParam]: [...pending.select] });
        return;
      }
      pending.moves = applyToMoves(pending.moves ?? (params[latticeParam] as LatticeMoves), canonical(node), action, step);
      // the point moved is the one shown: a selection beyond the lattice is written as the one used
      pending.select = node;
      ctx.store.setParams({ [latticeParam]: pending.moves, [selectParam]: [...node] });
    };
    for (const b of buttons) b.addEventListener('click', () => act(b.dataset.action as EditorAction));
    surface.addEventListener('keydown', (e) => {
      if (e.target !== surface) return;
      const action = editorKeyAction(e);
      if (action === null) return;
      e.preventDefault(); // handled: the kit's step keys leave it alone, the page does not scroll
      act(action);
    });

    let lang: Lang = ctx.lang;
    const words = () => {
      const w = EDITOR_WORDS[lang];
      setText(title, w.title);
      setText(hint, w.surfaceHint);
      setText(help, w.help);
      setAttr(surface, 'aria-label', w.surface);
      const amount = formatNumber(step, 2, lang);
      for (const b of buttons) {
        const a = b.dataset.action as EditorAction;
        if (a === 'previous' || a === 'next' || a === 'reset') setText(b, w[a]);
        else setText(b, `${a[0]} ${a[1] === '+' ? '+' : '−'}${amount}`);
      }
    };
    const show = (m: M) => {
      const node = o.selected(m);
      const w = EDITOR_WORDS[lang];
      setAttr(current, 'data-selected', node.join(','));
      setText(pointName, `${w.selected} ${name(node)}`);
      setText(dLabel, `, ${w.displacement} = `);
      setText(dValue, formatVector(o.displacement(m), 2, lang));
    };
    words();
    show(ctx.model);
    return {
      update: (m) => {
        pending = {}; // drawn: the store's parameters hold it now
        show(m);
      },
      setLang: (next) => {
        lang = next;
        words();
        show(ctx.store.get().model);
      },
    };
  };
}
