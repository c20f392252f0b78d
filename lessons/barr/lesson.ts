/**
 * The Barr lesson (slides "Déformations", "Modèles de Barr et Sedeberg" and "Modèles de Barr"): a bar (an octagonal prism) is
 * deformed by the slide's scale, taper r = f(z) and twist θ = f(z), or by Barr's bend (going
 * further); at the probe P the page shows the Jacobian J, its cofactor matrix J̃ = det(J)·ᵗ[J⁻¹],
 * det J, the normal n before, the naive J n and the right N = J̃ n after. The view shows the same
 * deformed bar twice: shaded with normals carried like tangents (J n, wrong) and with N (right).
 *
 * The deformations and what `amount` means for each are in deformation.ts, the model and `compute`
 * in model.ts (both shared with the scene).
 *
 * The intensity: `amount` (a) is what compute reads and what the URL has always held, the
 * intensity of the deformation chosen. Each deformation also has its own slider, with its own
 * range (AMOUNT_RANGES: hundredths for the scale and the taper, tens of degrees for the twist and
 * the bend), which keeps its value while another deformation is shown; `derive` keeps `amount`
 * and the shown slider equal, and `groups` shows only the chosen deformation's slider (the
 * `amount` control itself is never shown). An `amount` from the URL beyond the slider's range is
 * used as given and said in role="status" (the slider stays at its end), never silently changed.
 */
import { defineLesson } from '../../src/kit/lesson';
import { choice, length as lengthParam, vec3 } from '../../src/kit/params';
import { formatNumber, type Decimals } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import type { Derive } from '../../src/kit/store';
import { HEIGHT, type DeformationKind, type FaceId } from './deformation';
import { AMOUNT_RANGES, AMOUNT_STEP, compute, withinSlider, type BarrModel, type BarrParams } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';

export { HEIGHT, APOTHEM, SIDES, type DeformationKind, type DeformationSpec, type ProfileKind } from './deformation';
export { AMOUNT_RANGES, AMOUNT_STEP, compute, withinSlider, type BarrModel, type BarrParams, type BarrState } from './model';

const amountParam = <K extends DeformationKind>(kind: K) => {
  const r = AMOUNT_RANGES[kind];
  return lengthParam(r.name, r.label, { min: r.min, max: r.max, step: AMOUNT_STEP, default: r.default });
};

export const params = [
  choice('deformation', { fr: 'Déformation', en: 'Deformation' }, {
    options: [
      { value: 'scale', label: { fr: 'échelle', en: 'scale' } },
      { value: 'taper', label: { fr: 'effilement', en: 'taper' } },
      { value: 'twist', label: { fr: 'torsion', en: 'twist' } },
      { value: 'bend', label: { fr: 'flexion', en: 'bend' } },
    ],
    default: 'twist',
  }),
  choice('profile', { fr: 'Profil f(z)', en: 'Profile f(z)' }, {
    options: [
      { value: 'linear', label: { fr: 'linéaire', en: 'linear' } },
      { value: 'quadratic', label: { fr: 'quadratique', en: 'quadratic' } },
      { value: 'sine', label: { fr: 'sinus', en: 'sine' } },
    ],
    default: 'linear',
  }),
  // what compute reads and the URL holds; its control is never shown (the deformation's own slider is)
  lengthParam('amount', { fr: 'Intensité a', en: 'Amount a' }, { min: -180, max: 180, step: AMOUNT_STEP, default: AMOUNT_RANGES.twist.default }),
  amountParam('scale'),
  amountParam('taper'),
  amountParam('twist'),
  amountParam('bend'),
  vec3('probe', { fr: 'Point sondé P', en: 'Probe P' }, { min: [-1, -1, 0], max: [1, 1, HEIGHT], step: 0.01, default: [0.15, -0.5, 1] }),
] as const;

type AmountName = (typeof AMOUNT_RANGES)[DeformationKind]['name'];
const amountName = (kind: DeformationKind): AmountName => AMOUNT_RANGES[kind].name;
/**
 * `amount` and the chosen deformation's slider kept equal (the store fits every value it is given
 * into its parameter's range and grid):
 * - `amount` given (the URL, a page's query): the slider takes it, at its end when a is beyond its
 *   range; `amount` keeps what was given (the status says so);
 * - another deformation chosen: `amount` becomes that deformation's slider value;
 * - the slider moved: `amount` follows it (unless it is only the slider taking an `amount` beyond its range).
 */
export const derive: Derive<BarrParams> = (changed, p) => {
  const name = amountName(p.deformation);
  if (changed.has('amount')) return p[name] === p.amount ? null : { [name]: p.amount };
  if (changed.has('deformation')) return p[name] === p.amount ? null : { amount: p[name] };
  if (changed.has(name)) {
    const r = AMOUNT_RANGES[p.deformation];
    const atItsEnd = Math.min(r.max, Math.max(r.min, p.amount));
    return p[name] === p.amount || (!withinSlider(p.deformation, p.amount) && p[name] === atItsEnd) ? null : { amount: p[name] };
  }
  return null;
};

/** The page's status: det J = 0 somewhere (degenerate: the last valid picture stays), or what else to know. */
function status(m: BarrModel): { kind: 'degenerate' | 'info'; slot: string } | null {
  if (m.singular) return { kind: 'degenerate', slot: `singular-${m.deformation.kind}` };
  if (m.outsideSlider) return { kind: 'info', slot: 'amount-outside' };
  if ((m.deformation.kind === 'scale' || m.deformation.kind === 'bend') && m.deformation.profile !== 'linear') return { kind: 'info', slot: 'profile-unused' };
  return null;
}

const num = (x: number, lang: Lang, decimals: Decimals = 2): string => formatNumber(x, decimals, lang);
const RAD = Math.PI / 180;
/** The unit after θ′ and k (a symbol: the same for one or many). */
const RAD_PER_UNIT: Record<Lang, string> = { fr: 'rad par unité', en: 'rad per unit' };

const FACE_NAMES: Record<Lang, (face: FaceId) => string> = {
  fr: (f) => (f === 'top' ? 'le dessus (z = 2)' : f === 'bottom' ? 'le dessous (z = 0)' : `la face latérale ${f.slice(5)}`),
  en: (f) => (f === 'top' ? 'the top (z = 2)' : f === 'bottom' ? 'the bottom (z = 0)' : `side face ${f.slice(5)}`),
};

const near = (a: number, b: number, eps = 1e-9) => Math.abs(a - b) <= eps;

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'deform' }, { id: 'jacobian' }, { id: 'naive' }, { id: 'cofactor' }, { id: 'volume' }, { id: 'twist' }],
  compute,
  status,
  statusSlots: ['singular-scale', 'singular-taper', 'singular-bend', 'amount-outside', 'profile-unused'],
  derive,
  groups: {
    param: 'deformation',
    params: { amount: [], ...Object.fromEntries(Object.entries(AMOUNT_RANGES).map(([kind, r]) => [r.name, [kind]])) },
  },
  panels: [
    { name: 'Pdef', kind: 'vector', value: (m) => m.Pdef, formula: 'Pdef', steps: [0] },
    { name: 'J', kind: 'matrix', value: (m) => m.J, formula: 'J', steps: [1, 5], code: true },
    { name: 'n', kind: 'vector', value: (m) => m.n, formula: 'n', steps: [2] },
    { name: 'Jn', kind: 'vector', value: (m) => m.Jn, formula: 'Jn', steps: [2] },
    { name: 'Jcof', kind: 'matrix', value: (m) => m.Jcof, formula: 'Jcof', steps: [3, 5], code: true },
    { name: 'N', kind: 'vector', value: (m) => m.N, formula: 'N', steps: [3] },
    { name: 'detJ', kind: 'scalar', value: (m) => m.detJ, formula: 'detJ', steps: [4] },
  ],
  formulas,
  prose: ['barr', 'profiles', 'jacobians', 'normals', 'slip', 'bend', 'probe', 'merits'],
  exercises: [
    {
      id: 'half-top',
      kind: 'state',
      // r(H) = 1 + a·g(H) = 0.5: a = −0.25 with the linear or the quadratic profile (the sine one keeps r(H) = 1)
      check: (p, m) => p.deformation === 'taper' && m.top !== null && near(m.top, 0.5),
    },
    {
      id: 'naive-right',
      kind: 'state',
      // the twist with θ′ ≠ 0, P on a face where J n ∥ N: the middle line of a side face (or the axis on a cap)
      check: (p, m) => p.deformation === 'twist' && m.slopeAtP !== null && Math.abs(m.slopeAtP) >= 1 && m.onSurface && m.naiveError !== null && m.naiveError < 0.01,
    },
    // the prediction is committed here, before the bend is tried and the detJ panel read
    { id: 'neutral-predict', kind: 'choice', options: ['inner', 'middle', 'outer', 'everywhere'], answer: 'middle' },
    {
      id: 'neutral',
      kind: 'state',
      // det J = 1 − k·x for the bend: 1 on the plane x = 0 (the neutral fibre), P on the surface, a real bend
      check: (p, m) => p.deformation === 'bend' && Math.abs(p.amount) >= 5 && m.onSurface && m.singular === null && near(m.detJ, 1, 1e-12),
    },
    // det J = 1 keeps volumes, not lengths: a vertical edge at ρ becomes a helix of length 2·√(1 + θ′²ρ²)
    { id: 'lengths', kind: 'choice', options: ['same', 'longer', 'shorter'], answer: 'longer' },
    { id: 'j-by-hand', kind: 'entry' },
    { id: 'n-by-hand', kind: 'entry' },
  ],
  live: (m, p, lang) => {
    const kind = m.deformation.kind;
    const bendK = kind === 'bend' ? p.amount * RAD : null;
    const r = AMOUNT_RANGES[kind];
    return {
      face: FACE_NAMES[lang](m.face),
      profileAtP: m.profileAtP === null ? '—' : num(m.profileAtP, lang),
      slopeAtP: m.slopeAtP === null ? '—' : num(m.slopeAtP, lang),
      // the twist's θ′ in radians per unit, as J uses it: f′·π/180
      thetaPrime: kind === 'twist' && m.slopeAtP !== null ? `${num(m.slopeAtP * RAD, lang, 4)} ${RAD_PER_UNIT[lang]}` : '—',
      top: m.top === null ? '—' : num(m.top, lang),
      error: m.naiveError === null ? '—' : `${num(m.naiveError, lang, 2)}°`,
      det: num(m.detJ, lang, 4),
      at: m.singular ? `${m.singular.axis} = ${num(m.singular.at, lang)}` : '—',
      amount: num(p.amount, lang),
      // the bend's curvature k = a·π/180 (radians per unit) and its radius 1/k
      k: bendK === null ? '—' : `${num(bendK, lang, 4)} ${RAD_PER_UNIT[lang]}`,
      radius: bendK === null ? '—' : bendK === 0 ? '∞' : num(1 / bendK, lang),
      range: `${num(r.min, lang)} ${lang === 'fr' ? 'à' : 'to'} ${num(r.max, lang)}`,
    };
  },
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D en deux moitiés (côte à côte, ou l’une au-dessus de l’autre quand la vue est plus haute que large) montrant la même barre déformée : à gauche (en haut), ombrée avec les normales transportées comme des vecteurs tangents, J n (faux) ; à droite (en bas), avec N = det(J)·ᵗ[J⁻¹]·n (juste). Des flèches montrent ces normales en quelques sommets, et le point sondé est marqué.',
    en: '3D view in two halves (side by side, or one above the other when the view is taller than wide) showing the same deformed bar: on the left (top), shaded with the normals carried like tangent vectors, J n (wrong); on the right (bottom), with N = det(J)·J⁻ᵀ·n (right). Arrows show these normals at a few vertices, and the probe is marked.',
  },
  describeView,
});
