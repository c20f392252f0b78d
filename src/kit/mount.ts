/**
 * Runs a lesson in the page: the wiring of the kit's parts. One direction of data:
 *   URL query ⇄ store (params, step, lang) → compute (pure) → model → { panels, parts, scene }
 * Every input goes through the store (store.ts), which runs one update per animation frame; its
 * subscriber below draws that update. The pieces: url-sync.ts (the URL), dom/layout.ts (the
 * page's regions), dom/steps.ts and steps.ts (the step bar, the keys), dom/exercises.ts,
 * dom/status.ts (notices, the model's status), dom/controls.ts, dom/panels.ts, dom/groups.ts.
 * A degenerate model is announced in role="status" and the scene keeps its last valid picture.
 * Without WebGL, everything but the 3D view still works. The body's `data-rev` is the revision
 * the panels show (`data-pending` while an update waits for its frame); the viewport's, the one
 * the scene has drawn.
 */
// the font-display: swap variant: text shows at once, the maths fonts swap in when they arrive
import 'katex/dist/katex-swap.min.css';
import '../styles/base.css';
import '../styles/lesson.css';
import { chooseLang, ui, type Lang, type UiStrings } from './i18n';
import type { Decimals } from './format';
import { defaults, type Notice, type ParamSpec, type ParamValue, type ParamValues } from './params';
import { missingSlots, type LessonSpec, type PagePart, type PagePartHandle, type PartPlace, type PlaceOptions } from './lesson';
import { createStore, type LessonStore, type StoreChange, type StoreState } from './store';
import { createUrlWriter, readUrl, urlQuery } from './url-sync';
import { lessonTitle } from './dom/lesson-title';
import { buildControls } from './dom/controls';
import { buildPanels, type MatrixView } from './dom/panels';
import { buildLayout } from './dom/layout';
import { buildStepBar } from './dom/steps';
import { buildExercises } from './dom/exercises';
import { renderStatus } from './dom/status';
import { showGroups } from './dom/groups';
import { focusableWhileOverflowing } from './dom/scrollable';
import { loadMathFontsUsedIn } from './dom/math-fonts';
import { buildPresenting } from './dom/present';
import { frenchTypography } from './typography';
import { listenForKeys } from './dom/keys';
import { attachHistory } from './dom/history';
import { h } from './dom/html';
import type { SceneClient, StartSceneClient } from './scene-port';

function storedLang(): string | null {
  try {
    return localStorage.getItem('lang');
  } catch {
    return null;
  }
}

// A slot's HTML as the text it shows (a template parses without running or loading anything).
// Only the source's line breaks and spaces collapse: French's no-break spaces (U+202F, U+00A0) stay.
function plainText(html: string): string {
  const t = document.createElement('template');
  t.innerHTML = html;
  return (t.content.textContent ?? '').replace(/[ \t\n\r\f]+/g, ' ').trim();
}

// A slot's plain text, parsed once per language: page parts ask for their words on every update.
const plainTexts = new WeakMap<Readonly<Record<string, string>>, Map<string, string>>();
function wordsOf(text: Readonly<Record<string, string>>, slot: string): string {
  let known = plainTexts.get(text);
  if (!known) plainTexts.set(text, (known = new Map()));
  let words = known.get(slot);
  if (words === undefined) known.set(slot, (words = plainText(text[slot] ?? '')));
  return words;
}

/** Run one update (compute and draw; `ran` says whether there was one) as the `lesson-update` performance measure scripts/budgets.mjs reads. */
function measured(update: () => void, ran: () => boolean = () => true): void {
  const t0 = performance.now();
  update();
  if (ran()) performance.measure('lesson-update', { start: t0, end: performance.now() });
}

// the preference, followed by its change event (a new matchMedia per update cost more than the rest of it,
// and reading `matches` on each update still costs a call into the browser)
let motionReduced: boolean | null = null;
const reducedMotion = () => {
  if (motionReduced === null) {
    const query = matchMedia('(prefers-reduced-motion: reduce)');
    motionReduced = query.matches;
    query.addEventListener('change', () => (motionReduced = query.matches));
  }
  return motionReduced;
};

export interface MountOptions<M, P> {
  /** Where the page goes; default document.body. */
  readonly root?: HTMLElement;
  /** The lesson's own page parts (main-thread DOM), in order. */
  readonly parts?: readonly PagePart<M, P>[];
  /** Starts the 3D view (src/runtime/viewport-client.ts, handed in by the page's entry); without it the page has no 3D view. */
  readonly scene?: StartSceneClient;
}

/** Build the lesson's page and run it; resolves once the first update is on screen. */
export async function mountLesson<const S extends readonly ParamSpec[], M, V = M>(spec: LessonSpec<S, M, V>, options: MountOptions<M, ParamValues<S>> = {}): Promise<LessonStore<ParamValues<S>, M>> {
  type P = ParamValues<S>;
  const root = options.root ?? document.body;
  const opened = readUrl(spec.params, location.search, spec.steps.length);
  let notices: readonly Notice[] = opened.notices;
  let present = opened.present;
  let decimals: Decimals = 4;
  let view: MatrixView = 'written';

  // Only the language shown is loaded; the other one when the learner switches.
  const texts: Partial<Record<Lang, Readonly<Record<string, string>>>> = {};
  const loadText = async (lang: Lang) => {
    if (!texts[lang]) {
      const loaded = (await spec.text[lang]()).default;
      const missing = missingSlots(spec as unknown as LessonSpec<readonly ParamSpec[], unknown, unknown>, lang, loaded);
      if (missing.length) throw new Error(`lesson ${spec.slug}: ${missing.join('; ')}`);
      texts[lang] = loaded.slots;
    }
    return texts[lang]!;
  };
  const firstLang = opened.lang ?? chooseLang(null, storedLang(), navigator.languages);
  let text = await loadText(firstLang);
  let strings: UiStrings = ui[firstLang];

  const store = createStore<P, M>({
    specs: spec.params,
    compute: spec.compute,
    params: opened.params,
    given: opened.given,
    step: opened.step,
    steps: spec.steps.length,
    lang: firstLang,
    derive: spec.derive,
    stepsFollow: spec.stepsFollow,
    // body[data-pending] while an update waits for its frame: tests wait for state, not for time
    schedule: (fn) => {
      document.body.dataset.pending = '';
      requestAnimationFrame(() => {
        delete document.body.dataset.pending;
        const rev = store.get().rev;
        measured(fn, () => store.get().rev !== rev);
      });
    },
  });
  const now = () => store.get();

  // ---- layout, controls, panels, steps, exercises ---------------------------------------------
  // the memory reading (16 floats) only where a 4×4 matrix is shown; no reading at all without a matrix
  const firstValues = spec.panels.filter((p) => p.kind === 'matrix').map((p) => p.value(now().model));
  const views: MatrixView[] = !firstValues.length ? [] : firstValues.some((v) => v instanceof Float64Array && v.length === 16) ? ['written', 'transposed', 'memory'] : ['written', 'transposed'];
  const L = buildLayout(root, decimals, view, views);
  // what each control last reported: the update does not write a value back into the field being typed in
  const fromControls = new Map<string, ParamValue>();
  const controls = buildControls(spec.params, now().params as Record<string, ParamValue>, firstLang, (name, value) => {
    fromControls.set(name, value);
    store.setParams({ [name]: value });
  });
  L.controlsSection.append(controls.element, L.controlsTools, L.viewField);

  const panels = buildPanels(spec.panels, spec.formulas, async (code) => {
    try {
      await navigator.clipboard.writeText(code);
      return true;
    } catch {
      return false;
    }
  });
  L.panelsSection.append(panels.element);
  // presenting: the view large, the step and its panels beside it, the tools in a drawer
  const presenting = buildPresenting(L, () => panels.unwiden());
  presenting.addTool(L.controlsSection);
  const stepBar = buildStepBar(L.steps, spec.steps.length, (k) => store.setStep(k), (delta) => store.moveStep(delta));
  // counts the kit's writes of a slot's HTML, which may hold {{live}} spans and links (found again after one)
  let slotVersion = 0;
  const exercises = buildExercises(spec.exercises, now(), () => {
    slotVersion++; // its feedback may hold {{live}} values
  });
  const exercisesHeading = h('h2', { id: 'exercises-heading' });
  L.exercisesSection.append(exercisesHeading, ...exercises.boxes);
  if (!spec.exercises.length) L.exercisesSection.hidden = true;

  // ---- what an update draws ---------------------------------------------------------------------
  let lastValid: M | null = null;
  // A page opened on a degenerate state has no last valid picture: the view shows the defaults' and says so.
  let shownDefaults = false;
  if (spec.status?.(now().model, now().params)?.kind === 'degenerate') {
    const fallback = defaults(spec.params) as P;
    const model = spec.compute(fallback);
    if (spec.status(model, fallback)?.kind !== 'degenerate') {
      lastValid = model;
      shownDefaults = true;
    }
  }
  let client: SceneClient | null = null;
  let sceneReady = false;
  let partHandles: PagePartHandle<M, P>[] = [];
  let viewportProblem: 'noWebGL' | 'contextLost' | 'sceneFailed' | 'sceneLoading' | null = null;
  const links = new Map<string, string>();
  const urlWriter = createUrlWriter(
    // history.state keeps undo's marker (dom/history.ts)
    (q) => history.replaceState(history.state, '', `${location.pathname}?${q}${location.hash}`),
    120,
    { set: (fn, ms) => window.setTimeout(fn, ms), now: () => performance.now() },
  );
  // the query is made when the debounced write fires, not on every update
  const writeUrl = () => urlWriter.write(() => urlQuery(spec.params, { ...now(), present }, spec.steps.length));
  // Ctrl+Z / Ctrl+Shift+Z and the browser's Back and Forward walk through the settled states
  attachHistory(store, { specs: spec.params, query: (params) => urlQuery(spec.params, { ...now(), params, present }, spec.steps.length) });

  // The {{live}} spans and the links are found again only after the kit wrote a slot's HTML (prose,
  // status, step, exercise, caption: `slotVersion`); a query of the whole page per update cost more than the rest.
  // Each span with its key and the text the kit last wrote in it: an update reads no DOM.
  let liveSpans: { el: HTMLElement; key: string; shown: string | null }[] = [];
  let liveFound = -1;
  const renderLive = () => {
    if (!spec.live) return;
    if (liveFound !== slotVersion) {
      liveSpans = [...root.querySelectorAll<HTMLElement>('[data-live]')].map((el) => ({ el, key: el.dataset.live!, shown: null }));
      liveFound = slotVersion;
    }
    const s = now();
    const values = spec.live(s.model, s.params, s.lang);
    for (const span of liveSpans) {
      const v = values[span.key];
      if (v !== undefined && span.shown !== v) span.el.textContent = span.shown = v;
    }
  };
  const anchors = new Map<string, { found: number; list: HTMLAnchorElement[] }>();
  const applyLinks = () => {
    for (const [prefix, href] of links) {
      let known = anchors.get(prefix);
      if (!known || known.found !== slotVersion) {
        known = { found: slotVersion, list: [...L.main.querySelectorAll<HTMLAnchorElement>(`a[href^="${CSS.escape(prefix)}"]`)] };
        anchors.set(prefix, known);
      }
      for (const a of known.list) {
        if (a.getAttribute('href') !== href) a.setAttribute('href', href);
      }
    }
  };
  const groups = () => {
    if (spec.groups) showGroups(L.main, spec.groups, String((now().params as Record<string, ParamValue>)[spec.groups.param]));
  };
  const renderStatusBox = () => {
    const note = shownDefaults && spec.degenerateScene !== 'current' ? strings.noPictureYet : null;
    if (renderStatus(L.status, notices, spec.status?.(now().model, now().params), spec.params, now().lang, strings, text, note)) slotVersion++;
  };
  const renderSteps = () => {
    const s = now();
    stepBar.render(s.step, text[`step-${spec.steps[s.step]!.id}`] ?? '');
    slotVersion++;
    panels.setStep(s.step);
    presenting.setStep(s.step, new Set(spec.panels.filter((p) => p.steps?.includes(s.step)).map((p) => p.name)));
  };
  const renderPanels = () => panels.update(now().model, decimals, view);

  // The scene may be in a worker: it gets a copy of the model (plain data), the step and the revision.
  const updateScene = () => {
    const s = now();
    const shown = spec.degenerateScene === 'current' ? s.model : lastValid;
    if (!client || shown === null) return;
    client.send({ type: 'update', model: spec.sceneModel ? spec.sceneModel(shown) : shown, step: s.step, animate: sceneReady && !reducedMotion(), rev: s.rev });
  };

  function draw(s: StoreState<P, M>, change: StoreChange): void {
    if (change.lang) applyLang();
    if (change.params.size) {
      const shown: Record<string, ParamValue> = {};
      for (const name of change.params) {
        const v = (s.params as Record<string, ParamValue>)[name]!;
        if (fromControls.get(name) !== v) shown[name] = v;
      }
      controls.set(shown);
      if (spec.status?.(s.model, s.params)?.kind !== 'degenerate') {
        lastValid = s.model;
        shownDefaults = false;
      }
      renderPanels();
      exercises.refresh(s.params, s.model);
      renderStatusBox();
      if (spec.groups && change.params.has(spec.groups.param)) groups(); // a query of the page: only when its choice moves
    } else if (change.lang) renderPanels(); // the numbers' decimal mark and the entries' titles follow the language
    if (change.step || change.lang) renderSteps();
    renderLive(); // after the status and the step text: they may hold {{live}} values too
    applyLinks();
    for (const part of partHandles) part.update?.(s.model, s.params, s.step);
    if (change.lang) presenting.refit();
    updateScene();
    fromControls.clear();
    document.body.dataset.rev = String(s.rev);
    writeUrl();
  }
  store.subscribe(draw);

  // ---- language -------------------------------------------------------------------------------
  function applyLang(): void {
    const lang = now().lang;
    strings = ui[lang];
    text = texts[lang]!;
    document.documentElement.lang = lang;
    document.title = `${lessonTitle(lang)} — ${strings.siteTitle}`;
    L.homeLink.textContent = strings.siteTitle;
    L.homeLink.setAttribute('href', `../../?lang=${lang}`);
    L.title.textContent = lessonTitle(lang);
    L.langButton.textContent = strings.switchTo;
    L.langButton.setAttribute('lang', lang === 'fr' ? 'en' : 'fr');
    L.presentButton.textContent = present ? strings.presentOff : strings.presentOn;
    L.helpButton.setAttribute('aria-label', strings.shortcutsTitle);
    L.helpButton.title = strings.shortcutsTitle;
    stepBar.setLang(strings);
    L.controlsHeading.textContent = strings.controlsHeading;
    L.resetButton.textContent = strings.reset;
    L.precisionLabel.textContent = strings.precision;
    L.viewLegend.textContent = strings.viewMode;
    const viewNames = { written: strings.viewWritten, transposed: strings.viewTransposed, memory: strings.viewMemory };
    L.viewRadios.forEach((r) => (r.label.lastElementChild!.textContent = viewNames[r.v]));
    renderViewHelp();
    L.formulasHeading.textContent = strings.formulasHeading;
    exercisesHeading.textContent = strings.exercisesHeading;
    renderProse();
    L.dialogTitle.textContent = strings.shortcutsTitle;
    const kitKeys = [strings.shortcutNext, strings.shortcutPrevious, strings.shortcutFirstLast, strings.shortcutPresent, strings.shortcutDrawer, strings.shortcutBlank, strings.shortcutFullscreen, strings.shortcutUndo, strings.shortcutHelp, strings.shortcutEscape];
    L.dialogList.replaceChildren(...kitKeys.map((x) => h('li', {}, x)));
    L.dialogNote.textContent = strings.shortcutClicker;
    // the lesson's editors' own keys (they act only while the editor has the focus)
    L.dialogLessonTitle.textContent = strings.shortcutLesson;
    const lessonKeys = spec.shortcuts?.[lang] ?? [];
    L.dialogLessonTitle.hidden = L.dialogLesson.hidden = !lessonKeys.length;
    L.dialogLesson.replaceChildren(...lessonKeys.map((line) => h('li', {}, lang === 'fr' ? frenchTypography(line) : line)));
    L.drawerButton.textContent = strings.drawerButton;
    L.scrollToggle.textContent = strings.swipeScrolls;
    L.scrollToggle.title = strings.swipeScrollsHelp;
    L.drawerTitle.textContent = strings.drawerTitle;
    L.drawerClose.textContent = strings.close;
    L.dialogClose.textContent = strings.close;
    L.viewportBox.setAttribute('aria-label', spec.viewLabel[lang]);
    controls.setLang(lang);
    panels.setLang(lang, strings, text);
    exercises.setText(text, strings);
    client?.send({ type: 'lang', lang });
    client?.setLabel(spec.viewLabel[lang]);
    for (const part of partHandles) part.setLang?.(lang);
    renderStatusBox();
    renderViewportMessage();
    renderTiming();
    slotVersion++; // captions, exercises, prose: every slot was written again
    // every face the formulas use, asked for now (on the first draw too: one arrival, before the
    // panels are laid out); the other language's may use other faces
    loadMathFontsUsedIn(root);
  }

  // The prose is the page's largest HTML: it is parsed when its column is first shown (below).
  let proseShown = false;
  function renderProse(): void {
    if (!proseShown) return;
    slotVersion++;
    L.prose.innerHTML = ['intro', ...spec.prose].map((slot) => `<section class="prose__section" data-slot="${slot}">${text[slot]}</section>`).join('');
    focusableWhileOverflowing(L.prose.querySelectorAll<HTMLElement>('div.formula'), () => strings.formulaScrolls, { minFont: () => 14 / 1.21 }); // KaTeX's text ≥ 14 px, then it scrolls
    loadMathFontsUsedIn(L.prose); // off screen, its faces would be fetched only once laid out
    groups();
  }

  function renderViewportMessage(): void {
    L.viewportMessage.hidden = viewportProblem === null;
    L.viewportMessage.textContent = viewportProblem ? strings[viewportProblem] : '';
    L.viewportBox.classList.toggle('viewport--problem', viewportProblem !== null && viewportProblem !== 'sceneLoading');
  }
  // The scene's last mesh update time, when it reports one (a deformed mesh updated in the worker).
  let updateMs: number | null = null;
  const timing = h('p', { class: 'viewport__timing', hidden: true });
  L.viewportBox.append(timing);
  function renderTiming(): void {
    timing.hidden = updateMs === null;
    if (updateMs === null) return;
    timing.dataset.updateMs = String(updateMs);
    const shown = updateMs.toFixed(1);
    timing.textContent = strings.meshUpdateTime.replace('{ms}', now().lang === 'fr' ? shown.replace('.', ',') : shown);
  }
  function renderViewHelp(): void {
    L.viewHelp.textContent = { written: strings.viewWrittenHelp, transposed: strings.viewTransposedHelp, memory: strings.viewMemoryHelp }[view];
  }

  // ---- presentation, language, reset, precision, view, keys -----------------------------------
  const setPresent = (on: boolean) => {
    present = on;
    presenting.set(on);
    L.presentButton.setAttribute('aria-pressed', String(on));
    L.presentButton.textContent = on ? strings.presentOff : strings.presentOn;
    writeUrl();
  };
  L.presentButton.addEventListener('click', () => setPresent(!present));
  L.langButton.addEventListener('click', async () => {
    const next: Lang = now().lang === 'fr' ? 'en' : 'fr';
    await loadText(next);
    try {
      localStorage.setItem('lang', next);
    } catch {
      /* the URL keeps the choice */
    }
    store.setLang(next);
  });
  L.resetButton.addEventListener('click', () => {
    notices = [];
    renderStatusBox();
    store.setParams(defaults(spec.params) as Record<string, unknown>);
    client?.resetView(); // and the view's own orbit
  });
  L.precision.addEventListener('change', () => {
    decimals = Number(L.precision.value) as Decimals;
    renderPanels();
  });
  L.viewRadios.forEach((r) =>
    r.input.addEventListener('change', () => {
      if (!r.input.checked) return;
      view = r.v;
      renderViewHelp();
      renderPanels();
    }),
  );
  L.scrollToggle.addEventListener('click', () => {
    const on = L.scrollToggle.getAttribute('aria-pressed') !== 'true';
    L.scrollToggle.setAttribute('aria-pressed', String(on));
    L.viewportBox.classList.toggle('viewport--scrolls', on);
  });
  L.helpButton.addEventListener('click', () => L.dialog.showModal());
  L.dialogClose.addEventListener('click', () => L.dialog.close());

  listenForKeys(window, {
    steps: spec.steps.length,
    dialogOpen: () => L.dialog.open,
    blanked: () => presenting.blanked,
    presenting: () => presenting.on,
    drawerOpen: () => presenting.drawerOpen,
    act: (action) => {
      if (action === 'present') setPresent(!present);
      else if (action === 'next' || action === 'previous') store.moveStep(action === 'next' ? 1 : -1);
      else if (action === 'first' || action === 'last') store.setStep(action === 'first' ? 0 : spec.steps.length - 1);
      else if (action === 'blank') presenting.blank(!presenting.blanked);
      else if (action === 'drawer') presenting.drawer(!presenting.drawerOpen);
      else if (action === 'fullscreen') {
        if (document.fullscreenElement) void document.exitFullscreen();
        else void document.documentElement.requestFullscreen?.().catch(() => undefined);
      } else L.dialog.showModal();
    },
  });

  // ---- the 3D view (after the formulas are on screen; in a worker where the browser can) -----
  const startScene = () => {
    if (!options.scene) return;
    // 'scene:*' performance marks let scripts/budgets.mjs say where the start-up time goes
    performance.mark('scene:start');
    viewportProblem = 'sceneLoading';
    renderViewportMessage();
    client = options.scene({
      box: L.viewportBox,
      slug: spec.slug,
      lang: now().lang,
      label: spec.viewLabel[now().lang],
      loadScene: spec.scene,
      onSetParams: (values) => store.setParams(values),
      onDrawn: (rev) => {
        L.viewportBox.dataset.rev = String(rev);
      },
      onUpdateTime: (ms) => {
        updateMs = ms;
        renderTiming();
      },
      onStatus: (status) => {
        performance.mark(`scene:${status}`);
        if (status === 'ready') {
          sceneReady = true;
          viewportProblem = null;
          L.viewportBox.dataset.scene = 'ready';
          L.viewportBox.dataset.sceneThread = client?.mode ?? '';
        } else if (status === 'contextRestored') viewportProblem = null;
        else viewportProblem = status === 'noWebGL' ? 'noWebGL' : status === 'contextLost' ? 'contextLost' : 'sceneFailed';
        if (status === 'noWebGL') L.viewportBox.querySelector('canvas')?.remove();
        renderViewportMessage();
      },
    });
    updateScene();
    // Simulate a lost GPU (the browser tests check the page's recovery; no user can reach this).
    L.viewportBox.addEventListener('simulate-context', (e) => {
      const action = (e as CustomEvent<string>).detail === 'restore' ? 'restore-context' : 'lose-context';
      client?.send({ type: 'simulate', action });
    });
  };

  // ---- page parts: the store, the first model, their own words, a place ------------------------
  const placed = new Map<string, Element>();
  const place = (element: HTMLElement, where: PartPlace, placeOptions: PlaceOptions = {}) => {
    const key = typeof where === 'string' ? where : `panel:${where.afterPanel}`;
    const anchor =
      placed.get(key) ??
      (where === 'below-viewport' ? L.viewportBox
        : where === 'after-controls' ? L.controlsSection
          : where === 'after-panels' ? L.panelsSection
            : panels.element.querySelector(`[data-panel="${CSS.escape(where.afterPanel)}"]`));
    slotVersion++; // a part's element may hold a slot's HTML
    if (anchor) anchor.after(element);
    else panels.element.append(element);
    placed.set(key, element);
    // presenting: a step's figure beside the view at its steps, a panel's part with its panel, the rest in the drawer
    if (placeOptions.steps) presenting.addFigure(element, placeOptions.steps);
    else if (typeof where !== 'string') presenting.addPanelPart(element, where.afterPanel);
    else if (where !== 'after-panels') presenting.addTool(element);
  };
  const markEntries = (panel: string, entries: readonly number[], className: string) => panels.mark(panel, entries, className);
  partHandles = (options.parts ?? []).map((part) =>
    part({
      store,
      model: now().model,
      lang: now().lang,
      text: (slot) => text[slot] ?? '',
      words: (slot) => wordsOf(text, slot),
      place,
      markEntries,
      setLinks: (prefix, href) => {
        links.set(prefix, href);
        applyLinks();
      },
    }),
  );

  // The panels, the prose and the exercises are laid out one per frame after the first paint,
  // so that no single task lays out the whole page (a slow phone stays responsive meanwhile).
  // They are appended below what is already on screen: nothing moves.
  // (The prose and the exercises come last, all at once: until then nothing is below the panels.)
  const later = [...panels.element.children, L.proseColumn] as HTMLElement[];
  for (const el of later) el.classList.add('is-pending');
  const revealLater = async () => {
    for (const el of later) {
      await new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
      if (el === L.proseColumn) {
        proseShown = true;
        renderProse();
        renderLive(); // its {{live}} values, and the links parts point, catch up
        applyLinks();
        const s = now();
        for (const part of partHandles) part.update?.(s.model, s.params, s.step);
      }
      el.classList.remove('is-pending');
    }
    root.dataset.laidOut = 'true';
  };

  // The first update, at once: the state the page opened on, drawn whole (rev 0).
  setPresent(present);
  measured(() => draw(now(), { params: new Set(spec.params.map((p) => p.name)), step: true, lang: true }));
  // The 3D view starts once the page is laid out: measuring its box earlier would force a layout
  // of the page being built, and on a phone its worker would compete with that work for the CPU.
  void revealLater().then(startScene);
  if (notices.length) L.status.focus?.();
  return store;
}
