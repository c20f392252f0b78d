/**
 * The 3D view of a lesson page: starts the scene client (src/runtime/viewport-client.ts, handed in
 * by the page's entry), sends it each update, says where it stands (loading, no WebGL, a lost
 * context, a failed scene) in the view's message, shows the scene's mesh update time when it
 * reports one, and keeps the model it shows while the current one is degenerate (last-valid.ts).
 * The view's box carries `data-rev` (the revision drawn), `data-scene="ready"` and
 * `data-scene-thread` (worker or page).
 */
import type { Lang, UiStrings } from '../i18n';
import type { SceneClient, StartSceneClient, Still } from '../scene-port';
import { h } from '../dom/html';
import type { LastValid } from './last-valid';

/** What the view's message says; null: nothing. */
export type ViewportProblem = 'noWebGL' | 'contextLost' | 'sceneFailed' | 'sceneLoading';

export interface SceneControllerInputs<M, V> {
  /** The view's box (the canvas fills it) and its message. */
  readonly box: HTMLElement;
  readonly message: HTMLElement;
  /** Starts the client; absent: the page has no 3D view. */
  readonly start?: StartSceneClient;
  readonly slug: string;
  readonly loadScene: () => Promise<unknown>;
  readonly viewLabel: Readonly<Record<Lang, string>>;
  /** The id of the element holding the view in words (the canvas's aria-describedby). */
  readonly describedBy?: string;
  /** What of the model the scene reads (lesson.ts, `sceneModel`); absent: the model. */
  readonly sceneModel?: (model: M) => V;
  /** 'current': the scene is sent the degenerate model too (lesson.ts, `degenerateScene`). */
  readonly degenerateScene?: 'last-valid' | 'current';
  /** The model shown while the current one is degenerate (last-valid.ts). */
  readonly lastValid: Pick<LastValid<M, unknown>, 'model'>;
  /** The scene sets parameters (a drag in the view). */
  readonly onSetParams: (values: Readonly<Record<string, unknown>>) => void;
  /** Whether the learner asked for reduced motion: the scene then jumps instead of animating. */
  readonly reducedMotion: () => boolean;
  /** A recent still of the view, kept for printing (view-image.ts). */
  readonly onStill?: (still: Still) => void;
  /** Whether the view has a picture to give (ready, and not lost or failed since). */
  readonly onAvailable?: (available: boolean) => void;
}

export interface SceneState<M> {
  readonly model: M;
  readonly step: number;
  readonly rev: number;
  readonly lang: Lang;
}

export interface SceneController<M> {
  /** Start the client, then send it `state()`; the view's test hook `simulate-context` starts listening. */
  start(state: () => SceneState<M>): void;
  /** Send this state to the scene (its model, or the last valid one). */
  send(state: SceneState<M>): void;
  /** Draw a target task's target in the view (null: none); kept for a view that starts later. */
  target(target: Readonly<Record<string, number>> | null): void;
  /** The view's words in this language. */
  setLang(lang: Lang, strings: UiStrings): void;
  /** Put the view's camera back at its home. */
  resetView(): void;
  /** A still of the view as it is now; null without a picture. */
  snapshot(): Promise<Still | null>;
  /** The page is printed: a view on this thread gives a copy of a frame drawn now (SceneClient.printFrame). */
  printFrame(): HTMLCanvasElement | null;
}

export function sceneController<M, V>(inputs: SceneControllerInputs<M, V>): SceneController<M> {
  const { box } = inputs;
  let client: SceneClient | null = null;
  let ready = false;
  let problem: ViewportProblem | null = null;
  let lang: Lang | null = null;
  let strings: UiStrings | null = null;
  // the scene's last mesh update time, when it reports one
  let updateMs: number | null = null;
  let target: Readonly<Record<string, number>> | null = null;
  const timing = h('p', { class: 'viewport__timing', hidden: true });
  box.append(timing);

  const renderMessage = () => {
    inputs.message.hidden = problem === null;
    inputs.message.textContent = problem && strings ? strings[problem] : '';
    box.classList.toggle('viewport--problem', problem !== null && problem !== 'sceneLoading');
  };
  const renderTiming = () => {
    timing.hidden = updateMs === null;
    if (updateMs === null || !strings) return;
    timing.dataset.updateMs = String(updateMs);
    const shown = updateMs.toFixed(1);
    timing.textContent = strings.meshUpdateTime.replace('{ms}', lang === 'fr' ? shown.replace('.', ',') : shown);
  };

  const send = (s: SceneState<M>) => {
    const shown = inputs.degenerateScene === 'current' ? s.model : inputs.lastValid.model;
    if (!client || shown === null) return;
    const model = inputs.sceneModel ? inputs.sceneModel(shown) : shown;
    client.send({ type: 'update', model, step: s.step, animate: ready && !inputs.reducedMotion(), rev: s.rev });
  };

  return {
    start(state) {
      if (!inputs.start) return;
      // 'scene:*' performance marks let scripts/budgets.mjs say where the start-up time goes
      performance.mark('scene:start');
      problem = 'sceneLoading';
      renderMessage();
      const opening = state();
      client = inputs.start({
        box,
        slug: inputs.slug,
        lang: opening.lang,
        label: inputs.viewLabel[opening.lang],
        describedBy: inputs.describedBy,
        loadScene: inputs.loadScene,
        onSetParams: inputs.onSetParams,
        onDrawn: (rev) => {
          box.dataset.rev = String(rev);
        },
        onStill: inputs.onStill,
        onUpdateTime: (ms) => {
          updateMs = ms;
          renderTiming();
        },
        onStatus: (status) => {
          performance.mark(`scene:${status}`);
          if (status === 'ready') {
            ready = true;
            problem = null;
            box.dataset.scene = 'ready';
            box.dataset.sceneThread = client?.mode ?? '';
          } else if (status === 'contextRestored') problem = null;
          else problem = status === 'noWebGL' ? 'noWebGL' : status === 'contextLost' ? 'contextLost' : 'sceneFailed';
          if (status === 'noWebGL') box.querySelector('canvas')?.remove();
          renderMessage();
          inputs.onAvailable?.(ready && problem === null);
        },
      });
      send(state());
      if (target) client.send({ type: 'target', target });
      // a lost GPU on demand: the browser tests check the page's recovery (no user can reach this)
      box.addEventListener('simulate-context', (e) => {
        const action = (e as CustomEvent<string>).detail === 'restore' ? 'restore-context' : 'lose-context';
        client?.send({ type: 'simulate', action });
      });
    },
    send,
    target(t) {
      target = t;
      client?.send({ type: 'target', target: t });
    },
    setLang(l, s) {
      lang = l;
      strings = s;
      client?.send({ type: 'lang', lang: l });
      client?.setLabel(inputs.viewLabel[l]);
      renderMessage();
      renderTiming();
    },
    resetView: () => client?.resetView(),
    snapshot: () => client?.snapshot() ?? Promise.resolve(null),
    printFrame: () => client?.printFrame() ?? null,
  };
}

// the preference, followed by its change event (read once, not on every update)
let motionReduced: boolean | null = null;
/** Whether the learner prefers reduced motion. */
export function reducedMotion(): boolean {
  if (motionReduced === null) {
    const query = matchMedia('(prefers-reduced-motion: reduce)');
    motionReduced = query.matches;
    query.addEventListener('change', () => (motionReduced = query.matches));
  }
  return motionReduced;
}
