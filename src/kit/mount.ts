/**
 * Runs a lesson in the page: the wiring of the kit's parts. One direction of data:
 *   URL query ⇄ store (params, step, lang) → compute (pure) → model → { panels, parts, scene }
 * Every input goes through the store (store.ts), which runs one update per animation frame; its
 * subscriber below draws that update. The pieces: page/page-store.ts (the store, the URL),
 * dom/layout.ts (the page's regions), page/lang-text.ts (the words), page/views.ts (controls, panels, steps, status,
 * exercises, prose), page/slot-renderer.ts (live values and links in the text),
 * page/scene-controller.ts (the 3D view), page/chrome.ts (buttons, keys, dialog; dom/present.ts),
 * page/parts-host.ts (the lesson's page parts), page/staged-reveal.ts (the layout after the first
 * paint). A degenerate model is announced in role="status" and the scene keeps its last valid
 * picture. Without WebGL, everything but the 3D view still works. The body's `data-rev` is the
 * revision the panels show (`data-pending` while an update waits for its frame); the viewport's,
 * the one the scene has drawn.
 */
// the font-display: swap variant: text shows at once, the maths fonts swap in when they arrive
import 'katex/dist/katex-swap.min.css';
import '../styles/base.css';
import '../styles/lesson.css';
import '../styles/print.css';
import type { Lang } from './i18n';
import { loadUi, uiWords } from './ui-load';
import { defaults, type ParamSpec, type ParamValues } from './params';
import { missingSlots, type LessonSpec, type PagePart } from './lesson';
import type { LessonStore, StoreChange, StoreState } from './store';
import { readUrl } from './url-sync';
import { buildLayout, embedLayout } from './dom/layout';
import { buildPresenting } from './dom/present';
import { loadMathFontsUsedIn } from './dom/math-fonts';
import type { StartSceneClient } from './scene-port';
import { lessonTexts, openingLang, storeLang, writePageWords } from './page/lang-text';
import { createSlotRenderer } from './page/slot-renderer';
import { lastValid } from './page/last-valid';
import { reducedMotion, sceneController } from './page/scene-controller';
import { buildChrome } from './page/chrome';
import { hostParts, layoutAnchor } from './page/parts-host';
import { buildViews, matrixViews } from './page/views';
import { viewImage } from './page/view-image';
import { printing } from './page/print';
import { stageReveal } from './page/staged-reveal';
import { measured, pageQuery, pageStore, syncUrl } from './page/page-store';
import { viewText, viewWords } from './view-words';
import { setText } from './dom/html';
import { offlineWhenIdle } from './offline-later';
import { reportToLms } from './scorm-find';

export interface MountOptions<M, P> {
  /** Where the page goes; default document.body. */
  readonly root?: HTMLElement;
  /** The lesson's own page parts (main-thread DOM), in order. */
  readonly parts?: readonly PagePart<M, P>[];
  /** Starts the 3D view (src/runtime/viewport-client.ts, handed in by the page's entry); without it the page has no 3D view. */
  readonly scene?: StartSceneClient;
  /** Aborted: the page is torn down (no more updates are drawn; the parts are disposed of). Leaving the page for good does the same. */
  readonly signal?: AbortSignal;
}

/** Build the lesson's page and run it; resolves once the first update is on screen. */
export async function mountLesson<const S extends readonly ParamSpec[], M, V = M>(spec: LessonSpec<S, M, V>, options: MountOptions<M, ParamValues<S>> = {}): Promise<LessonStore<ParamValues<S>, M>> {
  type P = ParamValues<S>;
  reportToLms(); // inside an LMS (SCORM 2004), the outcomes are reported to it; outside, nothing happens
  const root = options.root ?? document.body;
  const opened = readUrl(spec.params, location.search, spec.steps.length);
  // only the language shown is loaded; the other one when the learner switches
  const texts = lessonTexts(spec.slug, spec.text, (lang, t) => missingSlots(spec as unknown as LessonSpec<readonly ParamSpec[], unknown, unknown>, lang, t));
  const firstLang = openingLang(opened.lang);
  await Promise.all([texts.load(firstLang), loadUi(firstLang)]);
  const store = pageStore(spec, opened, firstLang);
  const now = () => store.get();
  let shownLang = firstLang; // the language the page's words are in (the store's, once drawn)

  const L = buildLayout(root, 4, 'written', matrixViews(spec.panels, now().model));
  if (opened.embed) embedLayout(L);
  const slots = createSlotRenderer<M, P>({
    findLive: () => root.querySelectorAll<HTMLElement>('[data-live]'),
    findLinks: (prefix) => L.main.querySelectorAll<HTMLAnchorElement>(`a[href^="${CSS.escape(prefix)}"]`),
    live: spec.live,
  });
  const valid = lastValid<M, P>({ degenerate: (m, p) => spec.status?.(m, p)?.kind === 'degenerate', compute: spec.compute, defaults: () => defaults(spec.params) as P }, now().model, now().params);
  const views = buildViews(spec, {
    layout: L, store, slots, lastValid: valid, strings: uiWords(firstLang), text: texts.get(firstLang), notices: opened.notices,
    decimals: () => chrome.decimals, view: () => chrome.view, onStep: (step, current) => presenting.setStep(step, current),
    onTarget: (target) => scene.target(target),
  });
  // presenting: the view large, the step and its panels beside it, the tools in a drawer
  const presenting = buildPresenting(L, () => views.panels.unwiden());
  presenting.addTool(L.controlsSection);
  // the view printed and saved as a PNG (a still from the scene's host)
  const image = viewImage({
    button: L.imageButton, message: L.viewportMessage, strings: uiWords(firstLang),
    fileName: () => `${spec.slug}-${now().step + 1}.png`, snapshot: () => scene.snapshot(),
  });
  const paper = printing({ box: L.viewportBox, root, label: () => spec.viewLabel[shownLang], printFrame: () => scene.printFrame() });
  const scene = sceneController<M, V>({
    box: L.viewportBox, message: L.viewportMessage, start: options.scene, slug: spec.slug, loadScene: spec.scene, viewLabel: spec.viewLabel, describedBy: L.viewDescription.id,
    sceneModel: spec.sceneModel, degenerateScene: spec.degenerateScene, lastValid: valid, onSetParams: (values) => store.setParams(values), reducedMotion,
    onStill: (still) => paper.keep(still), onAvailable: (on) => image.available(on),
  });
  L.imageButton.hidden = !options.scene; // (a page without a 3D view)
  // embed=1 stays in every URL the page writes
  const query = pageQuery(spec, store, () => chrome.present, opened.embed, new URLSearchParams(location.search).get('seed'));
  const writeUrl = syncUrl(spec, store, query);
  // the view in words, of the model the scene draws (none yet: nothing drawn, nothing said); the
  // string is made only when written, at most once a second while the parameters move
  const words = viewWords({
    text: () => {
      const s = now(), shown = spec.degenerateScene === 'current' ? s.model : valid.model;
      return shown === null ? '' : viewText(spec.describeView, shown, s.lang, s.step);
    },
    describe: (t) => setText(L.viewDescription, t),
    announce: (t) => setText(L.viewAnnouncer, t),
    now: () => performance.now(),
    later: (fn, ms) => setTimeout(fn, ms),
  });

  function draw(s: StoreState<P, M>, change: StoreChange): void {
    if (change.lang) {
      const lang = (shownLang = s.lang), strings = uiWords(lang), text = texts.get(lang);
      writePageWords(L, views.exercisesHeading, { lang, strings, lessonShortcuts: spec.shortcuts?.[lang] ?? [], viewLabel: spec.viewLabel[lang] });
      chrome.setLang(strings);
      views.setLang(lang, strings, text);
      scene.setLang(lang, strings);
      image.setLang(strings);
      parts.setLang(lang);
      views.renderStatus();
      slots.wrote('text', [text]); // captions, exercises' questions, the parts' words
      // every face the formulas use, asked for now (on the first draw too: one arrival, before the
      // panels are laid out); the other language's may use other faces
      loadMathFontsUsedIn(root);
    }
    views.update(s, change);
    slots.render(s.model, s.params, s.lang); // after the status and the step text: they may hold {{live}} values too
    parts.update(s.model, s.params, s.step);
    if (change.lang) presenting.refit();
    scene.send(s);
    words.changed(change.params.size > 0 && !change.lang); // said only after the parameters move
    document.body.dataset.rev = String(s.rev);
    writeUrl();
  }
  const unsubscribe = store.subscribe(draw);

  const chrome = buildChrome({
    layout: L, presenting, steps: spec.steps.length, present: opened.present, decimals: 4, view: 'written', strings: uiWords(firstLang),
    setStep: (k) => store.setStep(k),
    moveStep: (delta) => store.moveStep(delta),
    switchLang: async () => {
      const next: Lang = now().lang === 'fr' ? 'en' : 'fr';
      await Promise.all([texts.load(next), loadUi(next)]);
      storeLang(next);
      store.setLang(next);
    },
    reset: () => {
      views.clearNotices();
      store.setParams(defaults(spec.params) as Record<string, unknown>);
      scene.resetView(); // and the view's own orbit
    },
    redraw: () => views.renderPanels(),
    presented: writeUrl,
    link: () => new URL(`${location.pathname}?${query()}${location.hash}`, location.href).href,
  });

  // page parts: the store, the first model, their own words, a place
  const parts = hostParts<M, P>(options.parts ?? [], {
    store, model: now().model, lang: now().lang,
    text: (slot) => texts.get(shownLang)[slot] ?? '',
    words: (slot) => texts.words(shownLang, slot),
    anchor: layoutAnchor(L, views.panels.element),
    append: (element) => views.panels.element.append(element),
    presenting,
    placed: (key, element) => slots.wrote(`part:${key}`, [element]),
    markEntries: (panel, entries, className) => views.panels.mark(panel, entries, className),
    setLinks: (prefix, href) => slots.setLink(prefix, href),
  });
  const unmount = () => {
    unsubscribe();
    parts.dispose();
    paper.dispose();
  };
  options.signal?.addEventListener('abort', unmount, { once: true });
  addEventListener('pagehide', (e) => {
    if (!e.persisted) unmount();
  });

  // the panels, then the prose and the exercises, one per frame after the first paint (staged-reveal.ts)
  const staged = stageReveal([...views.panels.element.children, L.proseColumn] as HTMLElement[]);
  // the first update, at once: the state the page opened on, drawn whole (rev 0)
  chrome.setPresent(chrome.present);
  measured(() => draw(now(), { params: new Set(spec.params.map((p) => p.name)), step: true, lang: true }));
  const revealed = staged.reveal((el) => {
    if (el !== L.proseColumn) return;
    views.showProse();
    const s = now();
    slots.render(s.model, s.params, s.lang); // the prose's {{live}} values, and the links parts point
    parts.update(s.model, s.params, s.step);
  });
  // the 3D view starts once the page is laid out (docs/benchmarks.md, "Notes moved from src/kit/mount.ts")
  void revealed.then(() => {
    root.dataset.laidOut = 'true';
    scene.start(now);
    offlineWhenIdle(); // the service worker, once the page is up (offline-later.ts)
  });
  views.focusNotices();
  return store;
}
