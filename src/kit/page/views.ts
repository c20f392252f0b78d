/**
 * The kit's views of the lesson's state on its page: the controls, the live panels, the step bar
 * and the step's text, the status (the URL's notices and the lesson's word on the model), the
 * exercises and the prose. Each update redraws what it changed; each region of slot HTML written
 * is told to the slot renderer (slot-renderer.ts), which finds the live values and links in it.
 */
import type { Lang, UiStrings } from '../i18n';
import type { Decimals } from '../format';
import { serializeParams, type Notice, type ParamSpec, type ParamValue, type ParamValues } from '../params';
import type { LessonSpec, PanelSpec } from '../lesson';
import type { LessonStore, StoreChange, StoreState } from '../store';
import type { Layout } from '../dom/layout';
import { buildControls } from '../dom/controls';
import { buildPanels, type MatrixView, type PanelSet } from '../dom/panels';
import { buildStepBar } from '../dom/steps';
import { buildExercises } from '../dom/exercises';
import { OUTCOME_EVENT, type LessonTargets, type OutcomeDetail } from '../exercises';
import { renderStatus } from '../dom/status';
import { showGroups } from '../dom/groups';
import { focusableWhileOverflowing } from '../dom/scrollable';
import { loadMathFontsUsedIn } from '../dom/math-fonts';
import { h } from '../dom/html';
import { keepProgress } from '../progress/listen';
import type { Slots } from './lang-text';
import type { SlotRenderer } from './slot-renderer';

/** The readings of the matrices offered: the memory order (16 floats) only where a 4×4 matrix is shown; none without a matrix. */
export function matrixViews<M>(panels: readonly PanelSpec<M>[], model: M): MatrixView[] {
  const values = panels.filter((p) => p.kind === 'matrix').map((p) => p.value(model));
  if (!values.length) return [];
  return values.some((v) => v instanceof Float64Array && v.length === 16) ? ['written', 'transposed', 'memory'] : ['written', 'transposed'];
}

export interface ViewsInputs<M, P> {
  readonly layout: Layout;
  readonly store: LessonStore<P, M>;
  readonly slots: Pick<SlotRenderer<M, P>, 'wrote' | 'render'>;
  /** Whether the 3D view shows the defaults' model (last-valid.ts): the status then says so. */
  readonly lastValid: { readonly showsDefaults: boolean; observe(model: M, params: P): void };
  /** The words and text of the language the page opens in, and the URL's notices. */
  readonly strings: UiStrings;
  readonly text: Slots;
  readonly notices: readonly Notice[];
  /** The panels' decimals and reading of the matrices (chrome.ts). */
  readonly decimals: () => Decimals;
  readonly view: () => MatrixView;
  /** The step shown, and the panels current at it (presenting shows those: dom/present.ts). */
  readonly onStep: (step: number, currentPanels: ReadonlySet<string>) => void;
  /** A target task's target to draw in the 3D view, or none (null). */
  readonly onTarget?: (target: Readonly<Record<string, number>> | null) => void;
}

export function buildViews<const S extends readonly ParamSpec[], M, V>(spec: LessonSpec<S, M, V>, inputs: ViewsInputs<M, ParamValues<S>>) {
  const { layout: L, store, slots } = inputs;
  const now = () => store.get();
  let strings = inputs.strings;
  let text = inputs.text;
  let notices = inputs.notices;
  // what each control last reported: the update does not write a value back into the field being typed in
  const fromControls = new Map<string, ParamValue>();
  const controls = buildControls(spec.params, now().params as Record<string, ParamValue>, now().lang, (name, value) => {
    fromControls.set(name, value);
    store.setParams({ [name]: value });
  });
  L.controlsSection.append(controls.element, L.controlsTools, L.viewField);
  const panels: PanelSet<M> = buildPanels(spec.panels, spec.formulas, async (code) => {
    try {
      await navigator.clipboard.writeText(code);
      return true;
    } catch {
      return false;
    }
  });
  L.panelsSection.append(panels.element);
  const stepBar = buildStepBar(L.steps, spec.steps.length, (k) => store.setStep(k), (delta) => store.moveStep(delta));
  // an exercise's feedback may hold {{live}} values
  const exerciseIds = spec.exercises.map((e) => e.id);
  const exercises = buildExercises(spec.exercises, now(), {
    onWrite: (id, html) => slots.wrote(`exercise:${id}`, [html]),
    // told to the rest of the page (progress, an LMS) as an event: the exercises need not know who listens
    onOutcome: (o) => dispatchEvent(new CustomEvent<OutcomeDetail>(OUTCOME_EVENT, { detail: { ...o, lesson: spec.slug, exercises: exerciseIds } })),
    loadEntries: spec.entries,
    keptAnswer: (id, seed, given, fields) => import('../progress/kept').then((m) => m.keptAnswer(spec.slug, id, seed, given, fields)),
    predict: { params: () => now().params as Record<string, unknown>, setParams: (patch) => store.setParams(patch), conceal: (names, cover) => panels.conceal(names, cover) },
    loadTargets: spec.targets as (() => Promise<LessonTargets<never, never>>) | undefined,
    response: (names, values) => serializeParams(spec.params.filter((p) => names.includes(p.name)), values as never),
    onTarget: inputs.onTarget,
    onWroteAside: () => {
      const s = now();
      slots.render(s.model, s.params, s.lang);
    },
  });
  const exercisesHeading = h('h2', { id: 'exercises-heading' });
  L.exercisesSection.append(exercisesHeading, ...exercises.boxes);
  if (!spec.exercises.length) L.exercisesSection.hidden = true;
  // progress kept in the browser (src/kit/progress/): the recorder is loaded at the first outcome
  else keepProgress(spec.slug, L.exercisesSection);

  const groups = () => {
    if (spec.groups) showGroups(L.main, spec.groups, String((now().params as Record<string, ParamValue>)[spec.groups.param]));
  };
  const status = () => {
    const s = now();
    const note = inputs.lastValid.showsDefaults && spec.degenerateScene !== 'current' ? strings.noPictureYet : null;
    const word = spec.status?.(s.model, s.params);
    // written again only when one of these changed (dom/status.ts)
    renderStatus(L.status, notices, word, spec.params, s.lang, strings, text, note);
    slots.wrote('status', [notices, word?.kind, word?.slot, s.lang, strings, text, note]);
  };
  const renderPanels = () => panels.update(now().model, inputs.decimals(), inputs.view());
  const renderSteps = () => {
    const s = now();
    stepBar.render(s.step, text[`step-${spec.steps[s.step]!.id}`] ?? '');
    slots.wrote('step', [text, s.step]);
    panels.setStep(s.step);
    inputs.onStep(s.step, new Set(spec.panels.filter((p) => p.steps?.includes(s.step)).map((p) => p.name)));
  };
  // the prose, the page's largest HTML, is parsed when its column is first shown (showProse)
  let proseShown = false;
  const renderProse = () => {
    if (!proseShown) return;
    L.prose.innerHTML = ['intro', ...spec.prose].map((slot) => `<section class="prose__section" data-slot="${slot}">${text[slot]}</section>`).join('');
    slots.wrote('prose', [text]);
    focusableWhileOverflowing(L.prose.querySelectorAll<HTMLElement>('div.formula'), () => strings.formulaScrolls, { minFont: () => 14 / 1.21 }); // KaTeX's text ≥ 14 px, then it scrolls
    loadMathFontsUsedIn(L.prose); // off screen, its faces would be fetched only once laid out
    groups();
  };

  return {
    panels,
    exercisesHeading,
    renderPanels,
    renderStatus: status,
    /** The words and the lesson's text of a new language. */
    setLang(lang: Lang, s: UiStrings, t: Slots) {
      strings = s;
      text = t;
      stepBar.setLang(s);
      renderProse();
      controls.setLang(lang);
      panels.setLang(lang, s, t);
      exercises.setText(t, s, lang);
    },
    /** Draw what the update changed. */
    update(s: StoreState<ParamValues<S>, M>, change: StoreChange) {
      if (change.params.size) {
        const shown: Record<string, ParamValue> = {};
        for (const name of change.params) {
          const v = (s.params as Record<string, ParamValue>)[name]!;
          if (fromControls.get(name) !== v) shown[name] = v;
        }
        controls.set(shown);
        inputs.lastValid.observe(s.model, s.params);
        renderPanels();
        exercises.refresh(s.params, s.model);
        status();
        if (spec.groups && change.params.has(spec.groups.param)) groups(); // only when its choice moves
      } else if (change.lang) renderPanels(); // the numbers' decimal mark and the entries' titles follow the language
      if (change.step || change.lang) renderSteps();
      fromControls.clear();
    },
    showProse() {
      proseShown = true;
      renderProse();
    },
    /** The reset button: the URL's notices are dropped. */
    clearNotices() {
      notices = [];
      status();
    },
    /** The URL's notices, when there are some, get the focus. */
    focusNotices() {
      if (notices.length) L.status.focus?.();
    },
  };
}
