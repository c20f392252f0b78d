/**
 * The EFFD lesson's page parts:
 * - `pointEditor`: the kit's lattice editor (src/kit/dom/lattice-editor.ts, the same as FFD's) on
 *   this lattice: [ ] walk the 68 control points, each once under its canonical node (a merged
 *   point is one point), and a move of the selected node, whichever of its twins it is, is stored
 *   under its canonical node;
 * - `twinsPart`: the `twins` panel (data-matrix="twins", data-values the JSON list of the selected
 *   point's nodes [i, j, k], itself included).
 * They act only through the store: `select` and `P`.
 */
import type { PageContext, PagePart, PagePartHandle } from '../../src/kit/lesson';
import { latticeEditor } from '../../src/kit/dom/lattice-editor';
import type { LatticeNode } from '../../src/kit/lattice-keys';
import { handleOf } from '../../src/math/effd';
import { setText } from '../../src/kit/dom/html';
import { canonicalNode, HANDLES, REST } from './lattice';
import type { EffdModel, EffdParams } from './model';

/** Every control point once, under its canonical node, in (i, j, k) order: what [ ] walk. */
export const HANDLE_NODES: readonly LatticeNode[] = Array.from({ length: HANDLES }, (_, h) => canonicalNode(h))
  .sort((a, b) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2]);

/** The node a move of (i, j, k) is stored under: its handle's canonical node ((0, j, k) for the seam twin (8, j, k), (0, 0, k) on the axis). */
export const canonicalOf = (node: LatticeNode): LatticeNode => canonicalNode(handleOf(REST, node[0], node[1], node[2]));

/** A node's name as the page writes it: P8,2,1. */
export const nodeName = (n: readonly number[]): string => `P${n[0]},${n[1]},${n[2]}`;

export const pointEditor: PagePart<EffdModel, EffdParams> = latticeEditor<EffdModel, EffdParams>({
  selected: (m) => m.select,
  displacement: (m) => m.dPsel,
  order: () => HANDLE_NODES,
  canonical: canonicalOf,
  name: nodeName,
});

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export function twinsPart(ctx: PageContext<EffdModel, EffdParams>): PagePartHandle<EffdModel, EffdParams> {
  const twins = el('section', { class: 'effd-twins', 'aria-labelledby': 'effd-twins-title' });
  const title = el('h2', { id: 'effd-twins-title', class: 'effd-twins__title' });
  const list = el('ul', { class: 'effd-twins__list', 'data-matrix': 'twins' });
  twins.append(title, list);
  const setWords = () => setText(title, ctx.words('twins-title'));
  // written when the selection changes (not on every update: each write invalidates the page's style)
  let shown: readonly (readonly [number, number, number])[] | null = null;
  const show = (model: EffdModel) => {
    if (model.twins === shown) return; // nodesOf gives the same list for the same handle
    shown = model.twins;
    const values = JSON.stringify(model.twins);
    if (list.dataset.values !== values) {
      list.dataset.values = values;
      list.replaceChildren(...model.twins.map((n) => el('li', {}, nodeName(n))));
    }
  };
  setWords();
  show(ctx.model);
  ctx.place(twins, { afterPanel: 'dPsel' });
  return { update: (model) => show(model), setLang: () => setWords() };
}
