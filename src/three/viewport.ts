/**
 * The page's one 3D viewport: one WebGLRenderer, one z-up scene, an orbiting main camera, and
 * any number of views (cameras drawn into rectangles of the same canvas, for a split view:
 * the world from outside beside, or inset in, the picture seen through a lesson's camera).
 *
 * Rendering is ON DEMAND: nothing draws continuously. Call `requestRender()` after changing
 * the scene (it schedules one animation frame; many calls in a frame cost one render), or
 * `animate(step)` for a short animation. Orbiting with the mouse or a finger re-renders by
 * itself.
 *
 * Traps:
 * - z-up: `Object3D.DEFAULT_UP` is y and global, so it is left alone; every camera made here
 *   (and by `createCamera`) sets `camera.up = (0, 0, 1)` instead. The orbit control reads `up`
 *   when it is constructed, so the up vector is set first.
 * - View rectangles are in CSS pixels measured from the BOTTOM-left corner (WebGL's
 *   convention, that of `renderer.setViewport`), not from the top-left like the DOM.
 * - The viewport draws on a `ViewportTarget`: the page's canvas (main thread, `canvasTarget`) or
 *   an OffscreenCanvas in a Web Worker whose events and size the page forwards (worker.ts).
 *   Nothing here touches the DOM, so the same code runs in both places.
 */
import {
  Color, PerspectiveCamera, Scene, SRGBColorSpace, WebGLRenderer,
  type ColorRepresentation, type Material, type Mesh, type Object3D, type OrthographicCamera, type Texture,
} from 'three';
import { OrbitControl } from './orbit';
import type { Vec3 } from '../math/types';

/** Clear colour of the 3D views: a cool light grey that frames the scene on the light page. */
export const VIEWPORT_BACKGROUND = '#eef1f5';
/** Default position of the main camera: the textbook view, x towards the viewer, y right, z up. */
export const DEFAULT_CAMERA_POSITION: Vec3 = [9, 5.5, 6];

/** A rectangle of the canvas in CSS pixels, (x, y) its bottom-left corner, from the canvas's bottom-left. */
export interface ViewRect {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

/** One camera drawn into one rectangle of the canvas. */
export interface View {
  readonly camera: PerspectiveCamera | OrthographicCamera;
  /** The rectangle for a canvas of `width` × `height` CSS pixels (called every frame). */
  rect(width: number, height: number): ViewRect;
  /** Clear colour of this rectangle; default the viewport's background. */
  readonly background?: ColorRepresentation;
  /** Colour of a frame drawn just outside the rectangle (an inset's border); none by default. */
  readonly border?: ColorRepresentation;
  /** Width of that frame in CSS pixels; default 2. */
  readonly borderWidth?: number;
  /**
   * Keep the camera's aspect ratio equal to the rectangle's (default true): a perspective
   * camera's `aspect` is set, an orthographic camera's left/right are widened or narrowed
   * about their centre keeping top/bottom.
   */
  readonly fitAspect?: boolean;
  /** Objects hidden while this view is drawn (the lesson camera's own frustum, in the view through it). */
  readonly hide?: readonly Object3D[];
  /** The scene to draw; default the viewport's scene. */
  readonly scene?: Scene;
}

/** Options of `createViewport`. */
export interface ViewportOptions {
  /** Clear colour; default `VIEWPORT_BACKGROUND`. */
  readonly background?: ColorRepresentation;
  /** Main camera position; default `DEFAULT_CAMERA_POSITION`. */
  readonly position?: Vec3;
  /** Point the main camera orbits about and looks at; default the origin. */
  readonly target?: Vec3;
  /** Vertical field of view of the main camera, DEGREES (three.js's unit); default 40. */
  readonly fov?: number;
  /** Near and far planes of the main camera; default 0.1 and 500. */
  readonly near?: number;
  readonly far?: number;
  /** Orbit distance limits; default 1 and 200. */
  readonly minDistance?: number;
  readonly maxDistance?: number;
  /** Orbit controls on the main camera (mouse, touch, wheel); default true. */
  readonly controls?: boolean;
  /** Called once the WebGL context is lost (rendering stops until it is restored). */
  readonly onContextLost?: () => void;
  /** Called when the context is back (the viewport re-renders by itself). */
  readonly onContextRestored?: () => void;
  /** Called after each frame actually drawn (not while the context is lost or the canvas has no size). */
  readonly onRender?: () => void;
}

/** What `createViewport` returns. */
/**
 * Where a viewport draws and listens: a canvas (the page's, or an OffscreenCanvas in a worker),
 * the element that receives pointer and wheel events and has a size (the canvas itself on the
 * main thread; an event proxy in a worker), and its size in CSS pixels with the pixel ratio.
 */
export interface ViewportTarget {
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  /** Pointer/wheel events, `getBoundingClientRect`, pointer capture and `style.cursor` (the orbit control, orbit.ts, and drag.ts use these). */
  readonly element: HTMLElement;
  size(): { width: number; height: number; pixelRatio: number };
  /** Call `listener` whenever the size or the pixel ratio changes; returns a function that stops. */
  onResize(listener: () => void): () => void;
}

/**
 * The target for a canvas on the page (main thread): it fills `container` (CSS 100%), which needs
 * a definite size, and follows it with a ResizeObserver and the window's resize (browser zoom
 * changes devicePixelRatio without resizing anything else).
 */
export function canvasTarget(canvas: HTMLCanvasElement, container: HTMLElement): ViewportTarget {
  return {
    canvas,
    element: canvas,
    size: () => ({ width: container.clientWidth, height: container.clientHeight, pixelRatio: Math.min(globalThis.devicePixelRatio || 1, 2) }),
    onResize(listener) {
      const observer = typeof ResizeObserver === 'function' ? new ResizeObserver(listener) : null;
      observer?.observe(container);
      const win = container.ownerDocument.defaultView;
      win?.addEventListener('resize', listener);
      return () => {
        observer?.disconnect();
        win?.removeEventListener('resize', listener);
      };
    },
  };
}

export interface Viewport {
  /** The canvas drawn on (an OffscreenCanvas when the viewport runs in a worker). */
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  /** The element that receives the pointer events (the canvas, or its proxy in a worker). */
  readonly element: HTMLElement;
  readonly renderer: WebGLRenderer;
  /** The one scene, z-up. Add the lesson's objects here. */
  readonly scene: Scene;
  /** The main perspective camera, orbited by `controls`. */
  readonly camera: PerspectiveCamera;
  /** The orbit control on `camera` (orbit.ts), or null with `controls: false`. */
  readonly controls: OrbitControl | null;
  /** The main camera over the whole canvas: the default (and first) view. */
  readonly mainView: View;
  /** The views drawn each frame, in order (later ones over earlier ones). */
  readonly views: readonly View[];
  /** True between a context loss and its restoration. */
  readonly contextLost: boolean;
  /** Size of the canvas in CSS pixels. */
  size(): { width: number; height: number };
  /** Replace the list of views (and render). */
  setViews(views: readonly View[]): void;
  /** Draw once at the next animation frame (calls within a frame coalesce). */
  requestRender(): void;
  /** Draw now, synchronously (tests, or right after a resize). */
  renderNow(): void;
  /**
   * Compile the shaders of everything in the scene(s) before the first frame: in parallel,
   * without blocking the page, where the browser has KHR_parallel_shader_compile (three.js's
   * compileAsync); elsewhere (software WebGL) in a task of its own, so that the first frame is
   * not one long freeze. Await it before the first `requestRender()`.
   */
  compile(): Promise<void>;
  /**
   * Run `step(dt)` every frame (dt: seconds since its previous frame, 0 the first time, at
   * most 0.1) and render, for as long as it returns true.
   * @returns a function that stops it.
   */
  animate(step: (dt: number) => boolean): () => void;
  /** Move the main camera (and the orbit target), and make that the pose `resetView` returns to. */
  setHome(position: Vec3, target?: Vec3): void;
  /** Put the main camera back at its home pose (ending an orbit in progress). */
  resetView(): void;
  /** Free the renderer, the controls, the observers, everything in the scene. */
  dispose(): void;
}

/** Options of `createCamera`. */
export interface CameraOptions {
  /** Vertical field of view, DEGREES; default 40. */
  readonly fov?: number;
  readonly aspect?: number;
  readonly near?: number;
  readonly far?: number;
  readonly position?: Vec3;
  /** Point to look at (with up = +z); default the origin. */
  readonly target?: Vec3;
}

/**
 * A perspective camera for the z-up world: `up` is (0, 0, 1) (never the global DEFAULT_UP),
 * looking at `target`. For a lesson camera placed by a slide's frame, see
 * `setCameraFromFrame` / `setCameraFromViewMatrix` in convert.ts.
 * @example const lessonCamera = createCamera({ fov: 50, near: 0.1, far: 50 })
 */
export function createCamera(options: CameraOptions = {}): PerspectiveCamera {
  const camera = new PerspectiveCamera(options.fov ?? 40, options.aspect ?? 1, options.near ?? 0.1, options.far ?? 500);
  camera.up.set(0, 0, 1);
  const p = options.position ?? DEFAULT_CAMERA_POSITION;
  const t = options.target ?? [0, 0, 0];
  camera.position.set(p[0], p[1], p[2]);
  camera.lookAt(t[0], t[1], t[2]);
  camera.updateMatrixWorld();
  return camera;
}

/** The whole canvas. @example { camera, rect: fullRect } */
export function fullRect(width: number, height: number): ViewRect {
  return { x: 0, y: 0, w: width, h: height };
}

/** Where an inset goes. */
export type Corner = 'bottom-left' | 'bottom-right' | 'top-left' | 'top-right';

/**
 * A rectangle function for an inset in a corner, `margin` CSS px from the edges.
 * Without `aspect` it is `fraction` of the canvas's width and height (the canvas's aspect).
 * With `aspect` (width / height, e.g. the lesson camera's 4 / 3) it is `fraction` of the
 * canvas's height tall and keeps that aspect (at most 60% of the canvas's width), so a frustum
 * drawn with the same aspect matches the inset exactly. On a narrow canvas (< 480 px) the
 * inset grows to at least 45% so it stays readable on a phone.
 * @example vp.setViews([vp.mainView, { camera: lessonCamera, rect: insetRect(0.34, 'bottom-right', 12, 4 / 3), border: '#14213d' }])
 */
export function insetRect(fraction = 0.34, corner: Corner = 'bottom-right', margin = 12, aspect?: number): (width: number, height: number) => ViewRect {
  return (width, height) => {
    const f = width < 480 ? Math.max(fraction, 0.45) : fraction;
    let w = Math.round(width * f), h = Math.round(height * f);
    if (aspect !== undefined && aspect > 0) {
      w = Math.round(h * aspect);
      const maxW = Math.round(width * Math.max(0.6, f));
      if (w > maxW) {
        w = maxW;
        h = Math.round(w / aspect);
      }
    }
    const x = corner.endsWith('left') ? margin : width - w - margin;
    const y = corner.startsWith('bottom') ? margin : height - h - margin;
    return { x, y, w, h };
  };
}

/**
 * A rectangle function for one part of a two-way split: side by side when the canvas is at
 * least as wide as it is tall (part 0 on the left), stacked otherwise (part 0 on top), so a
 * phone held upright still gets two usable pictures. `ratio` is part 0's share.
 * @example vp.setViews([{ camera: vp.camera, rect: splitRect(0) }, { camera: lessonCamera, rect: splitRect(1) }])
 */
export function splitRect(part: 0 | 1, ratio = 0.5, gap = 2): (width: number, height: number) => ViewRect {
  return (width, height) => {
    if (width >= height) {
      const w0 = Math.round(width * ratio);
      return part === 0 ? { x: 0, y: 0, w: w0 - gap / 2, h: height } : { x: w0 + gap / 2, y: 0, w: width - w0 - gap / 2, h: height };
    }
    const h0 = Math.round(height * ratio);
    // part 0 on top: its bottom edge is at height − h0 (rectangles are measured from the bottom).
    return part === 0 ? { x: 0, y: height - h0 + gap / 2, w: width, h: h0 - gap / 2 } : { x: 0, y: 0, w: width, h: height - h0 - gap / 2 };
  };
}

/** Whether the user asked for less motion (animations should jump to their end). */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/** The textures a material holds (map, normalMap, …). */
function texturesOf(material: Material): Texture[] {
  return Object.values(material).filter((v): v is Texture => v !== null && typeof v === 'object' && (v as Texture).isTexture === true);
}

/**
 * Drop the 'dispose' listeners that a lost context's renderer state left on the geometries,
 * materials and textures under `root`.
 *
 * Why: three.js (0.187) registers, on each geometry, material and texture it uploads, a
 * 'dispose' listener bound to its internal state of that context. After a context restore it
 * builds new state (which registers new listeners on first use) but leaves the old listeners
 * in place, so disposing an object later (a label changing its text frees its texture) makes
 * the stale listener delete a GPU object of the lost context: "WebGL: INVALID_OPERATION:
 * delete: object does not belong to this context" warnings. Only three.js's renderer listens
 * to 'dispose' on these objects in this project, so clearing them at restore time is safe.
 */
function dropStaleDisposeListeners(root: Object3D): void {
  type WithListeners = { _listeners?: Record<string, unknown[]> };
  const clear = (o: object): void => {
    const listeners = (o as WithListeners)._listeners;
    if (listeners?.dispose) listeners.dispose = [];
  };
  root.traverse((o) => {
    const { geometry, material } = o as Partial<Mesh>;
    if (geometry) clear(geometry);
    const materials = Array.isArray(material) ? material : material ? [material] : [];
    for (const m of materials) {
      clear(m);
      texturesOf(m).forEach(clear);
    }
    clear(o); // InstancedMesh
  });
}

/** Free a material and the textures it holds. */
function disposeMaterial(material: Material): void {
  texturesOf(material).forEach((t) => t.dispose());
  material.dispose();
}

/** Free every geometry, material and texture under `root` (shared ones are freed once). */
export function disposeObject(root: Object3D): void {
  root.traverse((o) => {
    const withGeometry = o as Partial<Mesh>;
    withGeometry.geometry?.dispose();
    const material = withGeometry.material;
    if (Array.isArray(material)) material.forEach(disposeMaterial);
    else if (material) disposeMaterial(material);
  });
}

/**
 * Create the page's 3D viewport on `target` (its canvas is made, labelled and placed by the
 * page: src/runtime/viewport-client.ts).
 * @returns the viewport, or null when WebGL 2 is not available (nothing is logged), so the page
 *   can show its formulas and a message instead.
 * @example
 *   const vp = createViewport(canvasTarget(canvas, box), {});
 *   if (vp) { vp.scene.add(createAxes({ length: 2 }).object); vp.requestRender(); }
 */
export function createViewport(target: ViewportTarget, options: ViewportOptions = {}): Viewport | null {
  const { canvas, element } = target;

  let lost = false;
  let disposed = false;
  let rafId = 0;
  // Listeners go on before the context exists (a context may be lost early; three.js does the same).
  const onLost = (event: Event): void => {
    event.preventDefault(); // tells the browser we want the context back
    lost = true;
    if (rafId) cancelAnimationFrame(rafId);
    rafId = 0;
    options.onContextLost?.();
  };
  const onRestored = (): void => {
    lost = false;
    const scenes = new Set<Scene>([scene]);
    for (const v of views) if (v.scene) scenes.add(v.scene);
    scenes.forEach(dropStaleDisposeListeners);
    options.onContextRestored?.();
    // three.js's own 'webglcontextrestored' listener (registered after ours) re-initialises
    // its state; render at the next frame, after it has run.
    requestRender();
  };
  canvas.addEventListener('webglcontextlost', onLost, false);
  canvas.addEventListener('webglcontextrestored', onRestored, false);
  const removeContextListeners = (): void => {
    canvas.removeEventListener('webglcontextlost', onLost, false);
    canvas.removeEventListener('webglcontextrestored', onRestored, false);
  };

  // Ask for the context ourselves first: when it is missing, three.js would log an error.
  const attributes: WebGLContextAttributes = {
    alpha: false, antialias: true, depth: true, stencil: false,
    premultipliedAlpha: true, preserveDrawingBuffer: false, powerPreference: 'default',
  };
  let gl: WebGL2RenderingContext | null = null;
  try {
    gl = canvas.getContext('webgl2', attributes) as WebGL2RenderingContext | null;
  } catch {
    gl = null;
  }
  if (gl === null) {
    removeContextListeners();
    return null;
  }
  let renderer: WebGLRenderer;
  try {
    renderer = new WebGLRenderer({ canvas, context: gl, antialias: true, alpha: false, stencil: false });
  } catch {
    removeContextListeners();
    return null;
  }
  renderer.outputColorSpace = SRGBColorSpace;
  renderer.autoClear = false;
  const background = new Color(options.background ?? VIEWPORT_BACKGROUND);
  renderer.setClearColor(background, 1);

  const scene = new Scene();
  const camera = createCamera({
    fov: options.fov ?? 40,
    near: options.near ?? 0.1,
    far: options.far ?? 500,
    position: options.position ?? DEFAULT_CAMERA_POSITION,
    target: options.target ?? [0, 0, 0],
  });
  let homePosition: Vec3 = options.position ?? DEFAULT_CAMERA_POSITION;
  let homeTarget: Vec3 = options.target ?? [0, 0, 0];

  let controls: OrbitControl | null = null;
  if (options.controls !== false) {
    controls = new OrbitControl(camera, element); // after camera.up = +z: it reads up now
    controls.minDistance = options.minDistance ?? 1;
    controls.maxDistance = options.maxDistance ?? 200;
    controls.target.set(homeTarget[0], homeTarget[1], homeTarget[2]);
    controls.update();
    controls.addEventListener('change', () => requestRender());
  }

  const mainView: View = { camera, rect: fullRect };
  let views: readonly View[] = [mainView];
  let width = 0;
  let height = 0;

  const scratch = new Color();
  const renderNow = (): void => {
    if (disposed || lost || width === 0 || height === 0) return;
    draw();
    options.onRender?.();
  };
  const draw = (): void => {
    renderer.setScissorTest(true);
    renderer.setViewport(0, 0, width, height);
    renderer.setScissor(0, 0, width, height);
    renderer.setClearColor(background, 1);
    renderer.clear(true, true, false);
    for (const view of views) {
      const r = view.rect(width, height);
      if (!(r.w > 0 && r.h > 0)) continue;
      if (view.border !== undefined) {
        const b = view.borderWidth ?? 2;
        renderer.setScissor(r.x - b, r.y - b, r.w + 2 * b, r.h + 2 * b);
        renderer.setClearColor(scratch.set(view.border), 1);
        renderer.clear(true, false, false);
      }
      renderer.setViewport(r.x, r.y, r.w, r.h);
      renderer.setScissor(r.x, r.y, r.w, r.h);
      renderer.setClearColor(view.background === undefined ? background : scratch.set(view.background), 1);
      renderer.clear(true, true, false);
      if (view.fitAspect !== false) fitAspect(view.camera, r.w / r.h);
      const hidden = view.hide ?? [];
      const wasVisible = hidden.map((o) => o.visible);
      for (const o of hidden) o.visible = false;
      try {
        renderer.render(view.scene ?? scene, view.camera);
      } finally {
        hidden.forEach((o, k) => (o.visible = wasVisible[k]!));
      }
    }
    renderer.setScissorTest(false);
  };

  interface Running { step: (dt: number) => boolean; last: number }
  const running = new Set<Running>();
  // True while a frame runs its steps: a requestRender then needs no frame of its own (this one draws).
  let stepping = false;
  const frame = (now: number): void => {
    rafId = 0;
    if (disposed || lost) return;
    stepping = true;
    try {
      runSteps(now);
    } finally {
      stepping = false;
    }
    renderNow();
    if (running.size > 0) schedule();
  };
  const runSteps = (now: number): void => {
    for (const a of Array.from(running)) {
      const dt = a.last < 0 ? 0 : Math.min((now - a.last) / 1000, 0.1);
      a.last = now;
      let more = false;
      try {
        more = a.step(dt);
      } catch (e) {
        running.delete(a);
        throw e;
      }
      if (!more) running.delete(a);
    }
  };
  const schedule = (): void => {
    if (!rafId && !stepping && !disposed && !lost) rafId = requestAnimationFrame(frame);
  };
  function requestRender(): void {
    schedule();
  }

  const resize = (): void => {
    if (disposed) return;
    const { width: w, height: h, pixelRatio: ratio } = target.size();
    if (w === width && h === height && ratio === renderer.getPixelRatio()) return;
    // a view not laid out (display: none, as on paper where a still stands in for it) keeps its
    // size and its picture: there is nothing to draw at 0 × 0
    if (w <= 0 || h <= 0) return;
    width = w;
    height = h;
    renderer.setPixelRatio(ratio);
    renderer.setSize(w, h, false); // false: CSS keeps sizing the canvas
    // Resizing clears the drawing buffer; draw now (ResizeObserver runs before paint) so no
    // blank frame flashes while the window is resized.
    renderNow();
  };
  const stopResizing = target.onResize(resize);
  resize();

  const viewport: Viewport = {
    canvas,
    element,
    renderer,
    scene,
    camera,
    controls,
    mainView,
    get views() {
      return views;
    },
    get contextLost() {
      return lost;
    },
    size: () => ({ width, height }),
    setViews(next) {
      views = [...next];
      requestRender();
    },
    requestRender,
    renderNow,
    async compile() {
      const pairs = new Map<Scene, View['camera']>([[scene, camera]]);
      for (const v of views) if (!pairs.has(v.scene ?? scene)) pairs.set(v.scene ?? scene, v.camera);
      const parallel = renderer.extensions.has('KHR_parallel_shader_compile');
      for (const [s, c] of pairs) {
        if (parallel) await renderer.compileAsync(s, c);
        else renderer.compile(s, c); // compileAsync would only warn and do this anyway
      }
    },
    animate(step) {
      const a: Running = { step, last: -1 };
      running.add(a);
      schedule();
      return () => {
        running.delete(a);
      };
    },
    setHome(position, target = homeTarget) {
      homePosition = position;
      homeTarget = target;
      viewport.resetView();
    },
    resetView() {
      const [px, py, pz] = homePosition;
      const [tx, ty, tz] = homeTarget;
      if (controls) {
        controls.reset({ x: px, y: py, z: pz }, { x: tx, y: ty, z: tz }); // also turns the camera towards the target
      } else {
        camera.position.set(px, py, pz);
        camera.lookAt(tx, ty, tz);
      }
      camera.updateMatrixWorld();
      requestRender();
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      if (rafId) cancelAnimationFrame(rafId);
      rafId = 0;
      running.clear();
      stopResizing();
      controls?.dispose();
      removeContextListeners();
      const scenes = new Set<Scene>([scene]);
      for (const v of views) if (v.scene) scenes.add(v.scene);
      scenes.forEach(disposeObject);
      renderer.dispose();
      try {
        renderer.forceContextLoss(); // give the context back now, not at garbage collection
      } catch {
        // no WEBGL_lose_context: the browser frees it later
      }
    },
  };
  return viewport;
}

/** Match a camera's aspect ratio to its rectangle's (see `View.fitAspect`). */
function fitAspect(camera: PerspectiveCamera | OrthographicCamera, aspect: number): void {
  if ((camera as PerspectiveCamera).isPerspectiveCamera) {
    const c = camera as PerspectiveCamera;
    if (c.aspect !== aspect) {
      c.aspect = aspect;
      c.updateProjectionMatrix();
    }
  } else {
    const c = camera as OrthographicCamera;
    const half = ((c.top - c.bottom) / 2) * aspect;
    const mid = (c.left + c.right) / 2;
    if (Math.abs(c.right - c.left - 2 * half) > 1e-12) {
      c.left = mid - half;
      c.right = mid + half;
      c.updateProjectionMatrix();
    }
  }
}
