/**
 * The quaternion ⇄ matrix lesson's 3D view in words (lesson.ts `describeView`,
 * src/kit/view-words.ts): the quaternion's axis and angle, the teapot and the frame M·i, M·j, M·k
 * once M is shown, the pivot's column lit at its step, and the quaternion found from M from the
 * step that finds it (steps: q, M, rotation, pivot, back, sign, precision, study).
 */
import type { Lang } from '../../src/kit/i18n';
import { formatDegrees, formatVector } from '../../src/kit/format';
import { degrees } from '../../src/kit/params';
import type { QuaternionMatrixModel } from './model';

const STEP = { M: 1, pivot: 3, back: 4 } as const;
const PIVOT = { trace: 'Trace(M)', M11: 'M₁₁', M22: 'M₂₂', M33: 'M₃₃' } as const;

const WORDS = {
  fr: {
    none: 'Pas de rotation à dessiner : la théière reste comme elle est.',
    identity: (turned: boolean) => `La théière${turned ? ', que M ne tourne pas' : ''} : q est l’identité, sans axe.`,
    waiting: (theta: string, axis: string) => `La théière, pas encore tournée, et l’axe q⃗ ${axis} avec l’angle θ = ${theta}.`,
    turned: (theta: string, axis: string, c1: string, c2: string, c3: string) =>
      `La théière tournée par M, une rotation de θ = ${theta} autour de l’axe ${axis} ; M·i = ${c1}, M·j = ${c2}, M·k = ${c3}.`,
    column: (pivot: string) => ` La colonne du pivot ${pivot} est en couleur, les autres estompées.`,
    trace: ' Le pivot est Trace(M) : aucune colonne n’est distinguée.',
    back: (name: string, v: string, along: boolean) => ` Le quaternion trouvé depuis M, ${name}, a pour partie vectorielle ${v}, ${along ? 'dans le sens de' : 'à l’opposé de'} q⃗.`,
  },
  en: {
    none: 'There is no rotation to draw: the teapot stands as it is.',
    identity: (turned: boolean) => `The teapot${turned ? ', which M does not turn' : ''}: q is the identity, with no axis.`,
    waiting: (theta: string, axis: string) => `The teapot, not turned yet, and the axis q⃗ ${axis} with the angle θ = ${theta}.`,
    turned: (theta: string, axis: string, c1: string, c2: string, c3: string) =>
      `The teapot turned by M, a rotation of θ = ${theta} about the axis ${axis}; M·i = ${c1}, M·j = ${c2}, M·k = ${c3}.`,
    column: (pivot: string) => ` The column of the pivot ${pivot} is in colour, the others dimmed.`,
    trace: ' The pivot is Trace(M): no column is singled out.',
    back: (name: string, v: string, along: boolean) => ` The quaternion found from M, ${name}, has the vector part ${v}, ${along ? 'along' : 'against'} q⃗.`,
  },
} as const;

export function describeView(m: QuaternionMatrixModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[] | null) => formatVector(x, 2, lang);
  if (m.problem || !m.rotation || !m.R || m.angle === null) return w.none;
  const R = m.R;
  const turned = step >= STEP.M;
  const theta = formatDegrees(degrees(m.angle), 2, lang);
  const hasAxis = m.axis !== null && m.angle > 1e-12 && Math.abs(m.angle - 2 * Math.PI) > 1e-12;
  let text: string;
  if (!hasAxis) text = w.identity(turned);
  else if (!turned) return w.waiting(theta, v(m.axis));
  else text = w.turned(theta, v(m.axis), ...([0, 4, 8].map((o) => v([R[o]!, R[o + 1]!, R[o + 2]!])) as [string, string, string]));
  if (step === STEP.pivot && m.pivot) text += m.pivot === 'trace' ? w.trace : w.column(PIVOT[m.pivot]);
  const b = m.backVector;
  if (step >= STEP.back && b && Math.hypot(...b) > 1e-12) text += w.back(m.sign === -1 ? '−q' : m.sign === 1 ? '+q' : 'q', v(b), m.sign !== -1);
  return text;
}
