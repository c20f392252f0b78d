/**
 * Text labels in the 3D scene: a sprite (always facing the camera) showing text drawn on a
 * canvas texture.
 *
 * Size: WORLD units (`sizeAttenuation` on), chosen over a fixed screen size because a label
 * belongs to the object it names: it shrinks with distance like the arrow it sits on, and it
 * has the same size relative to the scene in every view (the main view and a small inset
 * through a lesson camera alike), where a fixed pixel size would swamp an inset. The default
 * height (0.35 world units; an axis of length 2 gets 0.44) is about 30 CSS px at the viewport's
 * default camera distance on a laptop screen, readable from the back of a lecture hall.
 *
 * A floor in CSS px: on a small canvas (a phone) or far away, world units alone make a label a
 * few pixels tall. Just before it is drawn, a label that would be smaller on screen than
 * `minPixels` (default 26 CSS px tall, capitals about 13 px; at most 12% of the view's height,
 * so an inset is not swamped) is scaled up to that size, in every view it is drawn in.
 *
 * Inside the view: a label whose rectangle would cross an edge of the view it is drawn in (an
 * axis name beyond a tip near the border) is moved inside it, by as little as needed, just before
 * it is drawn (`anchorInside`); its point stays where it is, the text slides along.
 *
 * Crispness: the text is drawn at 96 CSS px on the canvas (sharp down to large on-screen
 * sizes), mipmapped for small sizes, with a light halo so it stays readable over lines and
 * the teapot, and premultiplied alpha so the edges have no dark fringe.
 */
import { CanvasTexture, Sprite, SpriteMaterial, SRGBColorSpace, Vector3, Vector4, type Camera, type WebGLRenderer } from 'three';
import type { Vec3 } from '../math/types';
import { LABEL_INK } from './colors';

// the site's text colour (`--ink` in src/styles/base.css), in colors.ts
export { LABEL_INK };
/** The default font stack, that of the page (`--font`). */
export const LABEL_FONT = "system-ui, -apple-system, 'Segoe UI', Roboto, 'Noto Sans', 'DejaVu Sans', sans-serif";

/** Options of `createLabel`. */
export interface LabelOptions {
  /** Text colour, a CSS colour; default `LABEL_INK`. */
  readonly color?: string;
  /**
   * Height of the label (its line of text plus a small margin; capitals fill about half of it)
   * in world units; default 0.35.
   */
  readonly height?: number;
  /** CSS font family; default `LABEL_FONT`. */
  readonly font?: string;
  /** CSS font weight; default 700. */
  readonly weight?: number | string;
  /** Italic, as mathematics writes vector names; default false. */
  readonly italic?: boolean;
  /** Colour of the outline around the glyphs, or null for none; default a white halo. */
  readonly halo?: string | null;
  /** Fill of a rounded box behind the text, or null (default) for none. */
  readonly background?: string | null;
  /**
   * Which point of the label sits at its position, (0, 0) bottom-left … (1, 1) top-right;
   * default [0.5, 0.5], centred. [0, 0] writes the text above-right of a point.
   */
  readonly anchor?: readonly [number, number];
  /** Draw over everything (no depth test); default false: the teapot may hide a label. */
  readonly onTop?: boolean;
  /** Smallest on-screen height in CSS px (see the header); default 26. */
  readonly minPixels?: number;
}

/** A text sprite. */
export interface Label {
  readonly object: Sprite;
  /** The text shown now. */
  readonly text: string;
  /** Change the text (redraws the texture only when it differs). */
  setText(text: string): void;
  setPosition(p: Vec3): void;
  setVisible(visible: boolean): void;
  dispose(): void;
}

/** Default smallest on-screen height of a label, CSS px, and its largest share of the view's height. */
const MIN_PIXELS = 26;
const MAX_VIEW_SHARE = 0.12;

/** Gap kept between a label and the edge of its view, CSS px. */
const EDGE_MARGIN = 3;

/**
 * The anchor that keeps a label's rectangle inside its view, moving it as little as possible: the
 * anchor it was given where the label fits, else shifted by the overflow (a label larger than the
 * view keeps its left or bottom edge in), by at most the label's own size (and the margin).
 * @param point the label's position on screen, CSS px from the view's bottom-left corner
 * @param size the label's width and height on screen, CSS px
 * @param anchor which point of the label sits at `point`, (0, 0) bottom-left … (1, 1) top-right
 * @param view the view's width and height, CSS px
 * @param margin the gap to keep from each edge, CSS px
 * @returns the anchor to draw it with
 */
export function anchorInside(point: readonly [number, number], size: readonly [number, number], anchor: readonly [number, number], view: readonly [number, number], margin = EDGE_MARGIN): [number, number] {
  const out: [number, number] = [anchor[0], anchor[1]];
  for (const k of [0, 1] as const) {
    if (!(size[k] > 0)) continue;
    const low = point[k] - anchor[k] * size[k];
    const high = low + size[k];
    // past the far edge: slide back (a larger anchor moves the label towards the near edge); then the near edge wins
    let shift = Math.max(0, high - (view[k] - margin));
    shift = Math.min(shift, low - margin);
    if (low < margin) shift = low - margin;
    // at most its own size and the margin: a label whose point is far out of the view is not pulled into it
    const most = size[k] + margin;
    out[k] = anchor[k] + Math.max(-most, Math.min(most, shift)) / size[k];
  }
  return out;
}

/** Pixel size the glyphs are drawn at on the texture's canvas. */
const FONT_PX = 96;

/** The resolved drawing style of a label. */
interface TextStyle {
  readonly color: string;
  readonly font: string;
  readonly weight: number | string;
  readonly italic: boolean;
  readonly halo: string | null;
  readonly background: string | null;
}

/** Draw `text` on a new canvas sized to it, plus a margin that holds the halo. */
function drawText(text: string, o: TextStyle): HTMLCanvasElement | OffscreenCanvas {
  // a worker has no document: an OffscreenCanvas draws the same text there (CanvasTexture takes both)
  const canvas = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(1, 1) : document.createElement('canvas');
  const font = `${o.italic ? 'italic ' : ''}${o.weight} ${FONT_PX}px ${o.font}`;
  let ctx = canvas.getContext('2d');
  if (ctx === null) return canvas;
  ctx.font = font;
  const pad = Math.round(FONT_PX * 0.12); // room for the halo (half its width) and a little air
  const textWidth = Math.ceil(ctx.measureText(text).width);
  canvas.width = Math.max(1, textWidth + 2 * pad);
  canvas.height = Math.round(FONT_PX * 1.15) + 2 * pad;
  ctx = canvas.getContext('2d')!; // resizing reset its state
  ctx.font = font;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  if (o.background) {
    ctx.fillStyle = o.background;
    const r = pad * 1.5;
    ctx.beginPath();
    ctx.roundRect(0, 0, canvas.width, canvas.height, r);
    ctx.fill();
  }
  const x = canvas.width / 2, y = canvas.height / 2 + FONT_PX * 0.04;
  if (o.halo) {
    ctx.lineJoin = 'round';
    ctx.lineWidth = FONT_PX * 0.16;
    ctx.strokeStyle = o.halo;
    ctx.strokeText(text, x, y);
  }
  ctx.fillStyle = o.color;
  ctx.fillText(text, x, y);
  return canvas;
}

/**
 * A text label (a camera-facing sprite) sized in world units (see the header: attenuated with
 * distance, so it scales with the scene).
 * @example const P = createLabel('P', { anchor: [0, 0] }); P.setPosition([1, 2, 0.5]); scene.add(P.object)
 */
export function createLabel(text: string, options: LabelOptions = {}): Label {
  const style: TextStyle = {
    color: options.color ?? LABEL_INK,
    font: options.font ?? LABEL_FONT,
    weight: options.weight ?? 700,
    italic: options.italic ?? false,
    halo: options.halo === undefined ? 'rgba(255, 255, 255, 0.92)' : options.halo,
    background: options.background ?? null,
  };
  const height = options.height ?? 0.35;
  const material = new SpriteMaterial({
    transparent: true,
    depthWrite: false,
    depthTest: !options.onTop,
    sizeAttenuation: true,
    premultipliedAlpha: true,
  });
  const sprite = new Sprite(material);
  sprite.renderOrder = options.onTop ? 20 : 10; // after the opaque objects it is drawn over
  const [ax, ay] = options.anchor ?? [0.5, 0.5];
  sprite.center.set(ax, ay);

  let current = '';
  const setText = (next: string): void => {
    if (next === current && material.map) return;
    current = next;
    const canvas = drawText(next, style);
    const texture = new CanvasTexture(canvas);
    texture.colorSpace = SRGBColorSpace;
    texture.premultiplyAlpha = true;
    // A texture's size cannot change once on the GPU (immutable storage): a new text of
    // another width gets a new texture, and the old one is freed.
    material.map?.dispose();
    material.map = texture;
    material.needsUpdate = true;
    aspect = canvas.height > 0 ? canvas.width / canvas.height : 1;
    sprite.scale.set(height * aspect, height, 1);
  };
  let aspect = 1;
  setText(text);

  // the floor in CSS px, checked in each view just before the sprite is drawn there
  const minPixels = options.minPixels ?? MIN_PIXELS;
  const viewport = new Vector4();
  const inView = new Vector3();
  const onScreen = new Vector3();
  sprite.onBeforeRender = (renderer: WebGLRenderer, _scene, camera: Camera) => {
    renderer.getCurrentViewport(viewport);
    const viewWidth = viewport.z / renderer.getPixelRatio();
    const viewHeight = viewport.w / renderer.getPixelRatio();
    inView.setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
    // CSS px per world unit at the sprite: the projection's vertical scale over the depth (1 for an orthographic camera)
    let depth = 1;
    if ((camera as { isPerspectiveCamera?: boolean }).isPerspectiveCamera) {
      if (inView.z >= 0) return; // behind the camera: not drawn
      depth = -inView.z;
    }
    const pxPerUnit = (camera.projectionMatrix.elements[5]! * viewHeight) / 2 / depth;
    if (!(pxPerUnit > 0)) return;
    const floor = Math.min(minPixels, viewHeight * MAX_VIEW_SHARE) / pxPerUnit;
    const wanted = Math.max(height, floor);
    if (Math.abs(sprite.scale.y - wanted) > 1e-9) {
      sprite.scale.set(wanted * aspect, wanted, 1);
      sprite.updateMatrixWorld(); // the sprite shader reads its size from the world matrix
    }
    // inside the view: the anchor slides the label off an edge it would cross
    onScreen.copy(inView).applyMatrix4(camera.projectionMatrix);
    const point: [number, number] = [((onScreen.x + 1) / 2) * viewWidth, ((onScreen.y + 1) / 2) * viewHeight];
    const [cx, cy] = anchorInside(point, [wanted * aspect * pxPerUnit, wanted * pxPerUnit], [ax, ay], [viewWidth, viewHeight]);
    sprite.center.set(cx, cy);
  };

  return {
    object: sprite,
    get text() {
      return current;
    },
    setText,
    setPosition(p) {
      sprite.position.set(p[0], p[1], p[2]);
    },
    setVisible(visible) {
      sprite.visible = visible;
    },
    dispose() {
      material.map?.dispose();
      material.dispose();
    },
  };
}
