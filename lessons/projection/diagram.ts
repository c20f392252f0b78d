/**
 * The slide's figure "Calcul de projections sur un axe" as a live SVG: the section of the scene
 * by the plane xOz, with the centre O, the axis Oz, the projection plane (a vertical line at
 * z = d), the point Pₒ (x₀, z), its foot P, the image P_d and its foot Q, and the two similar
 * triangles OQP_d and OPPₒ. Under it, x_d = d·x₀/z with the current numbers. Drawn to scale
 * (one unit is the same length along both axes), from the model only.
 */
import { fill, type Lang } from '../../src/kit/i18n';
import { formatNumber } from '../../src/kit/format';
import type { ProjectionModel } from './model';
import { setAttr, setText } from '../../src/kit/dom/html';

const W = 420;
const H = 170;
const PAD = 26;
const NS = 'http://www.w3.org/2000/svg';

type Pt = readonly [number, number];

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number>, parent?: Element): SVGElementTagNameMap[K] {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

export interface Diagram {
  readonly element: HTMLElement;
  update(model: ProjectionModel): void;
  setLang(lang: Lang): void;
}

/**
 * Build the figure; `words(slot)` reads a slot of the lesson's text in the language shown (the
 * page part's context: `diagram-…`, listed in lesson.ts's `partSlots`), `lang` is the page's
 * language at first, for the numbers of the caption.
 */
export function createDiagram(words: (slot: string) => string, lang: Lang): Diagram {
  const figure = document.createElement('figure');
  figure.className = 'projection-diagram';
  const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', width: '100%' });
  const title = el('title', {}, svg);
  const caption = document.createElement('figcaption');
  figure.append(svg, caption);
  figure.hidden = true; // until the first valid model

  const big = el('polygon', { fill: '#f4a261', 'fill-opacity': 0.3, stroke: 'none' }, svg);
  const small = el('polygon', { fill: '#0b6e4f', 'fill-opacity': 0.3, stroke: 'none' }, svg);
  const axis = el('line', { stroke: '#1565c0', 'stroke-width': 2 }, svg);
  const plane = el('line', { stroke: '#1b4965', 'stroke-width': 2, 'stroke-dasharray': '5 4' }, svg);
  const ray = el('line', { stroke: '#14213d', 'stroke-width': 1.5 }, svg);
  const rayImage = el('line', { stroke: '#14213d', 'stroke-width': 1.5 }, svg);
  const heightP = el('line', { stroke: '#14213d', 'stroke-width': 1.5 }, svg);
  const heightQ = el('line', { stroke: '#14213d', 'stroke-width': 1.5 }, svg);
  const dots = ['#14213d', '#14213d', '#14213d', '#c1121f', '#0b6e4f'].map((fill) => el('circle', { r: 4, fill }, svg));
  const names = ['O', 'Q', 'P', 'Pₒ', 'P_d'].map((t, k) => {
    const text = el('text', { 'font-size': 14, 'font-weight': 700, fill: k === 3 ? '#c1121f' : k === 4 ? '#0b6e4f' : '#14213d' }, svg);
    text.textContent = t === 'P_d' ? '' : t;
    if (t === 'P_d') {
      // left of its dot, ending a clear gap before it at any font size (presenting draws it larger)
      text.setAttribute('text-anchor', 'end');
      text.append('P');
      const sub = el('tspan', { 'baseline-shift': 'sub', 'font-size': 10 }, text);
      sub.textContent = 'd';
    }
    return text;
  });
  // hung from the top edge, so that a larger font (presenting) grows downwards, inside the figure
  const planeName = el('text', { 'font-size': 12, fill: '#1b4965', 'dominant-baseline': 'hanging' }, svg);
  const axisName = el('text', { 'font-size': 12, fill: '#1565c0' }, svg);
  axisName.textContent = 'z';

  let current = lang;
  let last: ProjectionModel | null = null;

  // every attribute and text goes through setAttr / setText: an update writes only what moved
  let shownCaption: string | null = null;
  const render = () => {
    const m = last;
    if (!m) return;
    const persp = m.mode === 'perspective';
    const [x0, , z] = m.Po;
    const d = m.Q[2];
    const xd = m.Pd ? m.Pd[0] : x0;
    // section coordinates (z to the right, x up), fitted to the box at one scale
    const zs = [0, z, d], xs = [0, x0, xd];
    const [z0, z1] = [Math.min(...zs), Math.max(...zs)];
    const [xa, xb] = [Math.min(...xs), Math.max(...xs)];
    const s = Math.min((W - 2 * PAD) / Math.max(z1 - z0, 1e-6), (H - 2 * PAD) / Math.max(xb - xa, 1e-6), 120);
    const oz = PAD + ((W - 2 * PAD) - s * (z1 - z0)) / 2 - s * z0;
    const ox = H - PAD - ((H - 2 * PAD) - s * (xb - xa)) / 2 + s * xa;
    const at = (zz: number, xx: number): Pt => [oz + s * zz, ox - s * xx];
    const O = at(0, 0), Q = at(d, 0), P = at(z, 0), Po = at(z, x0), Pd = at(d, xd);
    const line = (e: SVGLineElement, a: Pt, b: Pt) => {
      setAttr(e, 'x1', a[0].toFixed(1)); setAttr(e, 'y1', a[1].toFixed(1));
      setAttr(e, 'x2', b[0].toFixed(1)); setAttr(e, 'y2', b[1].toFixed(1));
    };
    const poly = (e: SVGPolygonElement, pts: Pt[]) => setAttr(e, 'points', pts.map((p) => `${p[0].toFixed(1)},${p[1].toFixed(1)}`).join(' '));
    line(axis, [4, O[1]], [W - 4, O[1]]);
    line(plane, [Q[0], 4], [Q[0], H - 4]);
    if (persp) {
      line(ray, O, Po);
      line(rayImage, O, Pd);
      line(heightP, P, Po);
      line(heightQ, Q, Pd);
      poly(big, [O, P, Po]);
      poly(small, [O, Q, Pd]);
    } else {
      line(ray, Po, Pd);
      line(rayImage, Po, Po);
      line(heightP, P, Po);
      line(heightQ, Q, Pd);
      poly(big, []);
      poly(small, []);
    }
    const pts = [O, Q, P, Po, Pd];
    const below = [true, true, true, x0 < 0, xd < 0];
    pts.forEach((p, k) => {
      setAttr(dots[k]!, 'cx', p[0].toFixed(1));
      setAttr(dots[k]!, 'cy', p[1].toFixed(1));
      setAttr(names[k]!, 'x', (p[0] + (k === 4 ? -8 : 5)).toFixed(1));
      // P_d's subscript hangs below its baseline: above its dot, it is raised by that much more
      setAttr(names[k]!, 'y', (p[1] + (below[k] ? 16 : k === 4 ? -10 : -7)).toFixed(1));
    });
    // Q and P, or O and Q, can coincide: hide the second name then
    setAttr(names[1]!, 'display', Math.abs(Q[0] - O[0]) < 14 || Math.abs(Q[0] - P[0]) < 14 ? 'none' : 'inline');
    setAttr(names[2]!, 'display', Math.abs(P[0] - O[0]) < 14 ? 'none' : 'inline');
    setAttr(planeName, 'x', (Q[0] + 4).toFixed(1));
    setAttr(planeName, 'y', '3');
    setText(planeName, persp ? 'z = d' : 'z = 0');
    setAttr(axisName, 'x', String(W - 14));
    setAttr(axisName, 'y', (O[1] - 6).toFixed(1));

    const n = (x: number) => formatNumber(x, 2, current);
    const text = persp
      ? fill(words('diagram-perspective'), { d: n(d), x0: n(x0), z: n(z), xd: n(xd) })
      : fill(words('diagram-parallel'), { xd: n(xd) });
    // the caption's nodes are made again only when its words change (not on every update)
    if (text !== shownCaption) {
      shownCaption = text;
      caption.replaceChildren(...withSubscripts(text));
    }
    setText(title, fill(words('diagram-title'), { caption: text.replace(SUBSCRIPTED, '$1$2') }));
  };

  return {
    element: figure,
    update(model) {
      last = model;
      figure.hidden = false;
      render();
    },
    setLang(l) {
      current = l;
      render();
    },
  };
}

// The slot writes a subscript as the slides' TeX does, `x_d`: on the page it is a real one.
const SUBSCRIPTED = /\b([A-Za-z])_([A-Za-z0-9])/g;

/** The caption's text as nodes, each `x_d` a letter and its <sub>. */
function withSubscripts(text: string): Node[] {
  const nodes: Node[] = [];
  let at = 0;
  for (const m of text.matchAll(SUBSCRIPTED)) {
    nodes.push(document.createTextNode(text.slice(at, m.index) + m[1]!));
    const sub = document.createElement('sub');
    sub.textContent = m[2]!;
    nodes.push(sub);
    at = m.index + m[0].length;
  }
  nodes.push(document.createTextNode(text.slice(at)));
  return nodes;
}
