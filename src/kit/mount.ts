/**
 * Runs a lesson in the page. One direction of data:
 *   URL query ⇄ params → compute (pure) → model → { panels, scene }
 * The URL follows the state with replaceState (debounced: no history entry per slider tick and
 * no browser throttling warning). A degenerate model is announced in role="status" and the scene
 * keeps its last valid picture. Without WebGL, everything but the 3D view still works.
 */
// the font-display: swap variant: text shows at once, the maths fonts swap in when they arrive
import 'katex/dist/katex-swap.min.css';
import '../styles/base.css';
import '../styles/lesson.css';
import { chooseLang, fill, ui, type Lang, type UiStrings } from './i18n';
import type { Decimals } from './format';
import { clampValue, defaults, parseKitOptions, parseParams, serializeParams, type Notice, type ParamSpec, type ParamValue, type ParamValues } from './params';
import { missingSlots, type LessonSpec, type PagePart, type PagePartHandle } from './lesson';
import { buildControls } from './dom/controls';
import { buildPanels, type MatrixView } from './dom/panels';
import { focusableWhileOverflowing } from './dom/scrollable';
import { h, trustedHtml } from './dom/html';
import type { SceneClient, StartSceneClient } from './scene-port';

interface State<S extends readonly ParamSpec[]> {
  params: ParamValues<S>;
  step: number;
  decimals: Decimals;
  view: MatrixView;
  lang: Lang;
  present: boolean;
}

function storedLang(): string | null {
  try {
    return localStorage.getItem('lang');
  } catch {
    return null;
  }
}

const reducedMotion = () => matchMedia('(prefers-reduced-motion: reduce)').matches;

export interface MountOptions<M, P> {
  /** Where the page goes; default document.body. */
  readonly root?: HTMLElement;
  /** The lesson's own page parts (main-thread DOM), in order. */
  readonly parts?: readonly PagePart<M, P>[];
  /** Starts the 3D view (src/runtime/viewport-client.ts, handed in by the page's entry); without it the page has no 3D view. */
  readonly scene?: StartSceneClient;
}

export async function mountLesson<const S extends readonly ParamSpec[], M>(spec: LessonSpec<S, M>, options: MountOptions<M, ParamValues<S>> = {}): Promise<void> {
  const root = options.root ?? document.body;
  const query = location.search;
  const parsed = parseParams(spec.params, query);
  const kit = parseKitOptions(query);
  const stepQuery = new URLSearchParams(query).get('step');
  const stepParam = stepQuery === null || stepQuery.trim() === '' ? NaN : Number(stepQuery);
  const state: State<S> = {
    params: parsed.values,
    step: Number.isInteger(stepParam) && stepParam >= 0 && stepParam < spec.steps.length ? stepParam : spec.steps.length - 1,
    decimals: 4,
    view: 'written',
    lang: kit.lang ?? chooseLang(null, storedLang(), navigator.languages),
    present: kit.present,
  };
  let notices: readonly Notice[] = [...parsed.notices, ...kit.notices];
  let strings: UiStrings = ui[state.lang];
  // Only the language shown is loaded; the other one when the learner switches.
  const texts: Partial<Record<Lang, Readonly<Record<string, string>>>> = {};
  const loadText = async (lang: Lang) => {
    if (!texts[lang]) {
      const loaded = (await spec.text[lang]()).default;
      const missing = missingSlots(spec as unknown as LessonSpec<readonly ParamSpec[], unknown>, lang, loaded);
      if (missing.length) throw new Error(`lesson ${spec.slug}: ${missing.join('; ')}`);
      texts[lang] = loaded.slots;
    }
    return texts[lang]!;
  };
  let text = await loadText(state.lang);

  // ---- layout -------------------------------------------------------------------------------
  const homeLink = h('a', { class: 'lesson-header__home', href: '../../' });
  const title = h('h1', { class: 'lesson-header__title' });
  const langButton = h('button', { type: 'button', class: 'button', id: 'lang-switch' });
  const presentButton = h('button', { type: 'button', class: 'button', id: 'present-toggle', 'aria-pressed': 'false' });
  const helpButton = h('button', { type: 'button', class: 'button button--icon', id: 'help-toggle', 'aria-haspopup': 'dialog' }, '?');
  const header = h(
    'header',
    { class: 'site-header lesson-header' },
    h('div', { class: 'site-header__inner' }, h('div', {}, homeLink, title), h('div', { class: 'lesson-header__tools' }, presentButton, langButton, helpButton)),
  );

  const status = h('div', { class: 'status', role: 'status', 'aria-live': 'polite' });
  const viewportBox = h('div', { class: 'viewport', id: 'viewport' });
  const viewportMessage = h('p', { class: 'viewport__message', hidden: true });
  viewportBox.append(viewportMessage);

  const stepPrev = h('button', { type: 'button', class: 'button button--step', id: 'step-prev' }, '←');
  const stepNext = h('button', { type: 'button', class: 'button button--step', id: 'step-next' }, '→');
  const stepLabel = h('p', { class: 'steps__label', 'aria-live': 'polite' });
  const stepText = h('div', { class: 'steps__text' });
  const stepDots = h('ol', { class: 'steps__dots' });
  const stepsHeading = h('h2', { class: 'visually-hidden' });
  const steps = h('section', { class: 'steps', 'aria-labelledby': 'steps-heading' }, stepsHeading, h('div', { class: 'steps__bar' }, stepPrev, stepDots, stepNext), stepLabel, stepText);
  stepsHeading.id = 'steps-heading';

  const controlsHeading = h('h2', { class: 'section-title', id: 'controls-heading' });
  const resetButton = h('button', { type: 'button', class: 'button button--quiet', id: 'reset' });
  const precisionLabel = h('label', { for: 'precision' });
  const precision = h('select', { id: 'precision', name: 'precision' }, ...[2, 4, 6].map((d) => h('option', { value: d, selected: d === state.decimals }, String(d))));
  const viewLegend = h('legend');
  const viewHelp = h('p', { class: 'view-help' });
  const viewRadios = (['written', 'transposed', 'memory'] as const).map((v) => {
    const input = h('input', { type: 'radio', name: 'matrix-view', value: v, id: `view-${v}`, checked: v === state.view });
    const label = h('label', { for: input.id, class: 'chip chip--radio' }, input, h('span'));
    return { v, input, label };
  });
  const viewField = h('fieldset', { class: 'view-switch' }, viewLegend, ...viewRadios.map((r) => r.label), viewHelp);

  const formulasHeading = h('h2', { class: 'section-title', id: 'formulas-heading' });
  const panelsSection = h('section', { class: 'panels', 'aria-labelledby': 'formulas-heading' }, formulasHeading);
  const controlsSection = h('section', { class: 'controls', 'aria-labelledby': 'controls-heading' }, controlsHeading);
  const prose = h('article', { class: 'prose' });
  const exercisesSection = h('section', { class: 'exercises prose', 'aria-labelledby': 'exercises-heading' });

  const dialogTitle = h('h2', { id: 'help-title' });
  const dialogList = h('ul');
  const dialogClose = h('button', { type: 'button', class: 'button' });
  const dialog = h('dialog', { class: 'help', 'aria-labelledby': 'help-title' }, dialogTitle, dialogList, dialogClose);

  const proseColumn = h('div', { class: 'lesson__prose' }, prose, exercisesSection);
  const main = h(
    'main',
    { class: 'lesson', id: 'main' },
    // the stage sticks while the side column scrolls, and only then: its wrapper spans the first row
    h('div', { class: 'lesson__stage' }, h('div', { class: 'lesson__stage-sticky' }, viewportBox, steps)),
    h('div', { class: 'lesson__side' }, status, controlsSection, panelsSection),
    proseColumn,
  );
  root.replaceChildren(header, main, dialog);

  // ---- controls and panels --------------------------------------------------------------------
  const controls = buildControls(spec.params, state.params as Record<string, ParamValue>, state.lang, (name, value) => {
    state.params = { ...state.params, [name]: value };
    update();
  }, (l) => ui[l].numberInvalid);
  controlsSection.append(controls.element, h('div', { class: 'controls__tools' }, resetButton, h('span', { class: 'precision' }, precisionLabel, precision)), viewField);

  const panels = buildPanels(spec.panels, spec.formulas, async (code) => {
    try {
      await navigator.clipboard.writeText(code);
      return true;
    } catch {
      return false;
    }
  });
  panelsSection.append(panels.element);

  // ---- exercises ------------------------------------------------------------------------------
  const exerciseViews = spec.exercises.map((ex) => {
    const question = h('div', { class: 'exercise__question' });
    const feedback = h('div', { class: 'exercise__feedback', 'aria-live': 'polite' });
    const box = h('section', { class: 'exercise', 'data-exercise': ex.id }, question);
    let answered: string | null = null;
    const options = ex.kind === 'choice'
      ? ex.options.map((o) => {
          const input = h('input', { type: 'radio', name: `exercise-${ex.id}`, value: o, id: `exercise-${ex.id}-${o}` });
          const label = h('label', { for: input.id, class: 'exercise__option' }, input, h('span'));
          input.addEventListener('change', () => {
            answered = o;
            refresh();
          });
          return { o, label };
        })
      : [];
    if (options.length) box.append(h('div', { class: 'exercise__options', role: 'radiogroup' }, ...options.map((x) => x.label)));
    box.append(feedback);
    const refresh = () => {
      if (ex.kind === 'state') {
        const done = ex.check(state.params, model);
        box.classList.toggle('is-done', done);
        feedback.innerHTML = done ? text[`exercise-${ex.id}-done`]! : `<p>${strings.exerciseWaiting}</p>`;
      } else {
        box.classList.toggle('is-done', answered === ex.answer);
        box.classList.toggle('is-wrong', answered !== null && answered !== ex.answer);
        feedback.innerHTML = answered === null ? '' : text[`exercise-${ex.id}-${answered === ex.answer ? 'right' : 'wrong'}`]!;
      }
    };
    const setLang = () => {
      question.innerHTML = text[`exercise-${ex.id}`]!;
      options.forEach(({ o, label }) => {
        const span = label.lastElementChild!;
        span.innerHTML = text[`exercise-${ex.id}-${o}`]!;
        // A typeset option's name for assistive technology: its visible glyphs, not the LaTeX source.
        const visible = [...span.querySelectorAll('.katex-html')].map((e) => e.textContent).join(' ');
        label.firstElementChild!.setAttribute('aria-label', (visible || span.textContent || o).replace(/[\u200b\s]+/g, ' ').trim());
      });
      refresh();
    };
    return { box, refresh, setLang };
  });
  const exercisesHeading = h('h2', { id: 'exercises-heading' });
  exercisesSection.append(exercisesHeading, ...exerciseViews.map((e) => e.box));
  if (!spec.exercises.length) exercisesSection.hidden = true;

  // ---- model ----------------------------------------------------------------------------------
  let model: M = spec.compute(state.params);
  let lastValid: M | null = null;
  let client: SceneClient | null = null;
  let sceneReady = false;
  let partHandles: PagePartHandle<M, ParamValues<S>>[] = [];
  let viewportProblem: 'noWebGL' | 'contextLost' | 'sceneFailed' | 'sceneLoading' | null = null;

  const renderStatus = () => {
    status.replaceChildren();
    for (const n of notices) {
      const name = spec.params.find((p) => p.name === n.param)?.label[state.lang] ?? (n.param === 'present' ? strings.presentParam : n.param);
      const template = n.param === 'lang' ? strings.noticeLang : n.kind === 'clamped' ? strings.noticeClamped : strings.noticeInvalid;
      // given is the raw URL text: inserted as text, never as HTML
      status.append(h('p', { class: 'status__notice' }, fill(template, { param: name, given: n.given, used: n.used ?? '' })));
    }
    const s = spec.status?.(model, state.params);
    if (s) status.append(trustedHtml('div', { class: `status__model status__model--${s.kind}`, 'data-status': s.kind }, text[s.slot] ?? s.slot));
    status.hidden = status.childElementCount === 0;
  };

  const renderLive = () => {
    if (!spec.live) return;
    const values = spec.live(model, state.params, state.lang);
    for (const el of document.querySelectorAll<HTMLElement>('[data-live]')) {
      const v = values[el.dataset.live!];
      if (v !== undefined && el.textContent !== v) el.textContent = v;
    }
  };

  const renderSteps = () => {
    const n = spec.steps.length;
    stepPrev.disabled = state.step <= 0;
    stepNext.disabled = state.step >= n - 1;
    stepLabel.textContent = fill(strings.stepOf, { n: state.step + 1, total: n });
    stepText.innerHTML = text[`step-${spec.steps[state.step]!.id}`] ?? '';
    [...stepDots.children].forEach((li, k) => li.firstElementChild!.setAttribute('aria-current', k === state.step ? 'step' : 'false'));
    panels.setStep(state.step);
  };

  // The scene may be in a worker: it gets a copy of the model (plain data) and the step.
  const updateScene = () => {
    const shown = spec.degenerateScene === 'current' ? model : lastValid;
    if (!client || shown === null) return;
    client.send({ type: 'update', model: shown, step: state.step, animate: sceneReady && !reducedMotion(), rev: 0 }); // rev: the store's revision (the kit issue)
  };

  let urlTimer: number | undefined;
  const writeUrl = () => {
    clearTimeout(urlTimer);
    urlTimer = window.setTimeout(() => {
      const q = serializeParams(spec.params, state.params, { lang: state.lang, present: state.present });
      const stepQ = state.step === spec.steps.length - 1 ? '' : `&step=${state.step}`;
      history.replaceState(null, '', `${location.pathname}?${q}${stepQ}${location.hash}`);
    }, 120);
  };

  function update(): void {
    const t0 = performance.now();
    model = spec.compute(state.params);
    const s = spec.status?.(model, state.params);
    if (s?.kind !== 'degenerate') lastValid = model;
    panels.update(model, state.decimals, state.view);
    exerciseViews.forEach((e) => e.refresh());
    renderStatus();
    renderLive(); // after the status: its text may hold {{live}} values too
    for (const part of partHandles) part.update?.(model, state.params, state.step);
    updateScene();
    performance.measure('lesson-update', { start: t0, end: performance.now() });
    writeUrl();
  }

  // ---- language -------------------------------------------------------------------------------
  const applyLang = () => {
    strings = ui[state.lang];
    text = texts[state.lang]!;
    document.documentElement.lang = state.lang;
    document.title = `${spec.title[state.lang]} — ${strings.siteTitle}`;
    homeLink.textContent = strings.siteTitle;
    homeLink.setAttribute('href', `../../?lang=${state.lang}`);
    title.textContent = spec.title[state.lang];
    langButton.textContent = strings.switchTo;
    langButton.setAttribute('lang', state.lang === 'fr' ? 'en' : 'fr');
    presentButton.textContent = state.present ? strings.presentOff : strings.presentOn;
    helpButton.setAttribute('aria-label', strings.shortcutsTitle);
    helpButton.title = strings.shortcutsTitle;
    stepsHeading.textContent = strings.stepsHeading;
    stepPrev.setAttribute('aria-label', strings.stepPrevious);
    stepNext.setAttribute('aria-label', strings.stepNext);
    stepDots.replaceChildren(
      ...spec.steps.map((s, k) => {
        const b = h('button', { type: 'button', class: 'steps__dot', 'data-step': k, 'aria-label': fill(strings.stepOf, { n: k + 1, total: spec.steps.length }) }, String(k + 1));
        b.addEventListener('click', () => goToStep(k));
        return h('li', {}, b);
      }),
    );
    controlsHeading.textContent = strings.controlsHeading;
    resetButton.textContent = strings.reset;
    precisionLabel.textContent = strings.precision;
    viewLegend.textContent = strings.viewMode;
    const viewNames = { written: strings.viewWritten, transposed: strings.viewTransposed, memory: strings.viewMemory };
    viewRadios.forEach((r) => (r.label.lastElementChild!.textContent = viewNames[r.v]));
    renderViewHelp();
    formulasHeading.textContent = strings.formulasHeading;
    exercisesHeading.textContent = strings.exercisesHeading;
    renderProse();
    dialogTitle.textContent = strings.shortcutsTitle;
    dialogList.replaceChildren(...[strings.shortcutPresent, strings.shortcutSteps, strings.shortcutFullscreen, strings.shortcutHelp, strings.shortcutEscape].map((s) => h('li', {}, s)));
    dialogClose.textContent = strings.close;
    viewportBox.setAttribute('aria-label', spec.viewLabel[state.lang]);
    controls.setLang(state.lang);
    panels.setLang(state.lang, strings, text);
    exerciseViews.forEach((e) => e.setLang());
    client?.send({ type: 'lang', lang: state.lang });
    client?.setLabel(spec.viewLabel[state.lang]);
    for (const part of partHandles) part.setLang?.(state.lang);
    renderViewportMessage();
    renderSteps();
  };

  // The prose is the page's largest HTML: it is parsed when its column is first shown (below).
  let proseShown = false;
  function renderProse(): void {
    if (!proseShown) return;
    prose.innerHTML = ['intro', ...spec.prose].map((slot) => `<section class="prose__section" data-slot="${slot}">${text[slot]}</section>`).join('');
    focusableWhileOverflowing(prose.querySelectorAll<HTMLElement>('div.formula'), () => strings.formulaScrolls, { minFont: () => 14 / 1.21 }); // KaTeX's text ≥ 14 px, then it scrolls
  }

  const renderViewportMessage = () => {
    viewportMessage.hidden = viewportProblem === null;
    viewportMessage.textContent = viewportProblem ? strings[viewportProblem] : '';
    viewportBox.classList.toggle('viewport--problem', viewportProblem !== null && viewportProblem !== 'sceneLoading');
  };

  // ---- steps and presentation -----------------------------------------------------------------
  function goToStep(k: number): void {
    const next = Math.max(0, Math.min(spec.steps.length - 1, k));
    if (next === state.step) return;
    state.step = next;
    renderSteps();
    renderLive(); // the step's text was rewritten: fill its {{live}} values
    for (const part of partHandles) part.update?.(model, state.params, state.step);
    updateScene();
    writeUrl();
  }
  stepPrev.addEventListener('click', () => goToStep(state.step - 1));
  stepNext.addEventListener('click', () => goToStep(state.step + 1));

  const setPresent = (on: boolean) => {
    state.present = on;
    document.body.classList.toggle('present', on);
    presentButton.setAttribute('aria-pressed', String(on));
    presentButton.textContent = on ? strings.presentOff : strings.presentOn;
    writeUrl();
  };
  presentButton.addEventListener('click', () => setPresent(!state.present));
  langButton.addEventListener('click', async () => {
    const next: Lang = state.lang === 'fr' ? 'en' : 'fr';
    await loadText(next);
    state.lang = next;
    try {
      localStorage.setItem('lang', state.lang);
    } catch {
      /* the URL keeps the choice */
    }
    applyLang();
    update();
  });
  resetButton.addEventListener('click', () => {
    state.params = defaults(spec.params);
    controls.set(state.params as Record<string, ParamValue>);
    notices = [];
    update();
  });
  precision.addEventListener('change', () => {
    state.decimals = Number(precision.value) as Decimals;
    update();
  });
  viewRadios.forEach((r) =>
    r.input.addEventListener('change', () => {
      if (!r.input.checked) return;
      state.view = r.v;
      renderViewHelp();
      update();
    }),
  );
  function renderViewHelp(): void {
    viewHelp.textContent = { written: strings.viewWrittenHelp, transposed: strings.viewTransposedHelp, memory: strings.viewMemoryHelp }[state.view];
  }
  helpButton.addEventListener('click', () => dialog.showModal());
  dialogClose.addEventListener('click', () => dialog.close());

  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.defaultPrevented) return; // a widget (a grid, a lesson's table) used the key already
    const target = e.target as HTMLElement;
    const typing = target.closest('input, select, textarea, [contenteditable="true"]') !== null;
    if (typing || dialog.open) return;
    if (e.key === 'p' || e.key === 'P') setPresent(!state.present);
    else if (e.key === 'ArrowRight' && spec.steps.length > 1) goToStep(state.step + 1);
    else if (e.key === 'ArrowLeft' && spec.steps.length > 1) goToStep(state.step - 1);
    else if (e.key === 'f' || e.key === 'F') {
      if (document.fullscreenElement) void document.exitFullscreen();
      else void document.documentElement.requestFullscreen?.().catch(() => undefined);
    } else if (e.key === '?') dialog.showModal();
    else return;
    e.preventDefault();
  });

  /** Parameters changed from the scene (a drag): validated like any input, then one update. */
  function setParams(values: Readonly<Record<string, unknown>>): void {
    const next: Record<string, ParamValue> = { ...(state.params as Record<string, ParamValue>) };
    for (const p of spec.params as readonly ParamSpec[]) {
      if (p.name in values) next[p.name] = clampValue(p, values[p.name] as never) as ParamValue;
    }
    state.params = next as ParamValues<S>;
    controls.set(next);
    update();
  }

  // ---- the 3D view (after the formulas are on screen; in a worker where the browser can) -----
  const startScene = () => {
    if (!options.scene) return;
    // 'scene:*' performance marks let scripts/budgets.mjs say where the start-up time goes
    performance.mark('scene:start');
    viewportProblem = 'sceneLoading';
    renderViewportMessage();
    client = options.scene({
      box: viewportBox,
      slug: spec.slug,
      lang: state.lang,
      label: spec.viewLabel[state.lang],
      loadScene: spec.scene,
      onSetParams: setParams,
      onStatus: (status) => {
        performance.mark(`scene:${status}`);
        if (status === 'ready') {
          sceneReady = true;
          viewportProblem = null;
          viewportBox.dataset.scene = 'ready';
          viewportBox.dataset.sceneThread = client?.mode ?? '';
        } else if (status === 'contextRestored') viewportProblem = null;
        else viewportProblem = status === 'noWebGL' ? 'noWebGL' : status === 'contextLost' ? 'contextLost' : 'sceneFailed';
        if (status === 'noWebGL') viewportBox.querySelector('canvas')?.remove();
        renderViewportMessage();
      },
    });
    updateScene();
    // Simulate a lost GPU (the browser tests check the page's recovery; no user can reach this).
    viewportBox.addEventListener('simulate-context', (e) => {
      const action = (e as CustomEvent<string>).detail === 'restore' ? 'restore-context' : 'lose-context';
      client?.send({ type: 'simulate', action });
    });
  };

  partHandles = (options.parts ?? []).map((part) =>
    part({ lang: state.lang, setParams, regions: { viewport: viewportBox, controls: controlsSection, panels: panelsSection, prose } }),
  );
  // The panels, the prose and the exercises are laid out one per frame after the first paint,
  // so that no single task lays out the whole page (a slow phone stays responsive meanwhile).
  // They are appended below what is already on screen: nothing moves.
  // (The prose and the exercises come last, all at once: until then nothing is below the panels.)
  const later = [...panels.element.children, proseColumn] as HTMLElement[];
  for (const el of later) el.classList.add('is-pending');
  const revealLater = async () => {
    for (const el of later) {
      await new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
      if (el === proseColumn) {
        proseShown = true;
        renderProse();
        renderLive(); // its {{live}} values, and the parts that reach into it (links), catch up
        for (const part of partHandles) part.update?.(model, state.params, state.step);
      }
      el.classList.remove('is-pending');
    }
    root.dataset.laidOut = 'true';
  };

  setPresent(state.present);
  applyLang();
  update();
  // The 3D view starts once the page is laid out: measuring its box earlier would force a layout
  // of the page being built, and on a phone its worker would compete with that work for the CPU.
  void revealLater().then(startScene);
  if (notices.length) status.focus?.();
}
