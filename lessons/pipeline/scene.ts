/**
 * The pipeline lesson's 3D view, two pictures side by side (stacked on a tall screen):
 * - the world (z-up, as the course draws it): the house placed by its chain, the point P on it,
 *   the lesson camera with its viewing pyramid from near to far, the course's window on the plane
 *   z_c = d, and the ray from P to the camera's centre through P_d on that window;
 * - the camera's picture, W × H pixels kept in shape: drawn by three.js with OUR matrices, the
 *   view S·C (convert.ts) and the projection perspectiveGL(f_y, W/H, n, f) of src/math/pipeline.ts,
 *   with P's pixel marked by a small square facing the camera (a square parallel to the picture's
 *   plane projects to a square centred on its centre's projection exactly, so a test reads it back
 *   within a pixel). Only classes of three.js the other lessons already use: three.js is one chunk
 *   every lesson page loads. The depth range differs by convention but not the
 *   picture: WebGL takes OpenGL's [−1, 1].
 * A click or a tap on the house (in either picture) picks P there (ctx.setParams).
 */
import {
  BufferAttribute, BufferGeometry, DoubleSide, LineBasicMaterial, LineDashedMaterial, LineSegments, Matrix4, Mesh, MeshBasicMaterial,
  MeshStandardMaterial, PerspectiveCamera, PlaneGeometry, Raycaster, Vector2,
} from 'three';
import { defineScene } from '../../src/runtime/scene';
import { createAxes, createFrameGizmo, createFrustum } from '../../src/three/helpers';
import { createGroundGrid, createLights, createPointMarker } from '../../src/three/markers';
import { createSegments } from '../../src/three/segments';
import { createLabel } from '../../src/three/label';
import { setCameraFromViewMatrix, toMatrix4 } from '../../src/three/convert';
import type { ViewRect } from '../../src/three/viewport';
import { perspectiveGL } from '../../src/math/pipeline';
import type { Vec3 } from '../../src/math/types';
import type { PipelineModel } from './model';

const POINT = '#c2185b';
const RAY = '#6a1b9a';
const ACCENT = '#e65100'; // the view volume, at the steps of the clip test
const PIXEL_SPRITE = 9; // CSS px: the marker's side in the picture
const GAP = 6;

// The house, in its own frame (OCS): a unit cube with a roof whose ridge runs along y at x = ½, z = 1.5.
const HOUSE_VERTICES: Vec3[] = [
  [0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1], [0.5, 0, 1.5], [0.5, 1, 1.5],
];
const HOUSE_TRIANGLES = [
  [0, 2, 1], [0, 3, 2], // floor
  [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7], // walls
  [4, 5, 8], [6, 7, 9], // gables
  [5, 6, 9], [5, 9, 8], [7, 4, 8], [7, 8, 9], // roof
];

const HOUSE_EDGES = [
  [0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7], // the cube
  [4, 8], [5, 8], [6, 9], [7, 9], [8, 9], // the roof
] as const;

function houseGeometry(): BufferGeometry {
  const positions = new Float32Array(HOUSE_TRIANGLES.length * 9);
  HOUSE_TRIANGLES.forEach((t, k) => t.forEach((v, j) => positions.set(HOUSE_VERTICES[v]!, k * 9 + j * 3)));
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(positions, 3));
  g.computeVertexNormals();
  return g;
}

/** The largest rectangle of aspect `aspect` centred in `r` (the picture keeps W:H). */
function fitted(r: ViewRect, aspect: number): ViewRect {
  if (r.w <= 0 || r.h <= 0) return r;
  const w = Math.min(r.w, r.h * aspect), h = w / aspect;
  return { x: Math.round(r.x + (r.w - w) / 2), y: Math.round(r.y + (r.h - h) / 2), w: Math.round(w), h: Math.round(h) };
}

export const createScene = defineScene<PipelineModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  // From the side of the default camera (θ = 50°, φ = 65°), far enough to frame it with the house up
  // to ρ = 3.5; farther, the pose is scaled about O with ρ, so the camera stays in the picture.
  const HOME: Vec3 = [3.2, -8, 5.5], HOME_TARGET: Vec3 = [1.3, 0.9, 1.1], FRAMED_RHO = 3.5;
  let framing = 0;
  const frameFor = (rho: number) => {
    const k = Math.max(1, rho / FRAMED_RHO);
    if (k === framing) return;
    framing = k;
    viewport.setHome([HOME[0] * k, HOME[1] * k, HOME[2] * k], [HOME_TARGET[0] * k, HOME_TARGET[1] * k, HOME_TARGET[2] * k]);
  };
  frameFor(FRAMED_RHO);

  const axes = createAxes({ length: 2.5 });
  const grid = createGroundGrid({ size: 12, divisions: 12 });
  const lights = createLights();
  const geometry = houseGeometry();
  const house = new Mesh(geometry, new MeshStandardMaterial({ color: '#f2d7a6', roughness: 0.85, side: DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
  const edgeGeometry = new BufferGeometry();
  edgeGeometry.setAttribute('position', new BufferAttribute(Float32Array.from(HOUSE_EDGES.flatMap(([a, b]) => [...HOUSE_VERTICES[a]!, ...HOUSE_VERTICES[b]!])), 3));
  const outline = new LineSegments(edgeGeometry, new LineBasicMaterial({ color: '#6d4c41' }));
  house.add(outline);
  house.matrixAutoUpdate = false;
  const point = createPointMarker({ color: POINT, radius: 0.07 });
  const onPlane = createPointMarker({ color: RAY, radius: 0.045 });
  const frustum = createFrustum();
  const ray = createSegments(1, new LineDashedMaterial({ color: RAY, dashSize: 0.15, gapSize: 0.08 }));
  const windowLines = createSegments(4, new LineBasicMaterial({ color: RAY }));
  const labelP = createLabel('P', { color: POINT, height: 0.32 });
  // each stage's frame, drawn at its step: the house's own (OCS) and the camera's (U, V, N)
  const houseFrame = createFrameGizmo({ labels: ['x', 'y', 'z'], length: 0.9 });
  const cameraFrame = createFrameGizmo({ length: 1.1 });
  const volume = createFrustum({ color: ACCENT, bodySize: 0 });
  for (const o of [axes.object, grid.object, lights.object, house, point.object, onPlane.object, frustum.object, ray.object, windowLines.object, labelP.object, houseFrame.object, cameraFrame.object, volume.object]) scene.add(o);

  // the pixel marker: a square facing the camera, PIXEL_SPRITE CSS px wide, drawn over everything, in the picture only
  const spriteGeometry = new PlaneGeometry(1, 1);
  const sprite = new Mesh(spriteGeometry, new MeshBasicMaterial({ color: POINT, depthTest: false, depthWrite: false }));
  sprite.renderOrder = 10;
  sprite.frustumCulled = false;
  scene.add(sprite);
  // its side in world units at its depth: PIXEL_SPRITE px of a picture `rectHeight` px high (the camera's f_y)
  let depthOfP = 1, fovy = Math.PI / 2;
  const sizeSprite = (rectHeight: number) => {
    const side = rectHeight > 0 ? (PIXEL_SPRITE * 2 * depthOfP * Math.tan(fovy / 2)) / rectHeight : 0;
    sprite.scale.set(side, side, 1);
    sprite.visible = depthOfP > 0 && side > 0;
  };

  // the camera's picture: three.js draws with our view and projection matrices
  const lens = new PerspectiveCamera();
  lens.up.set(0, 0, 1);
  scene.add(lens);
  let aspect = 4 / 3;
  // Two layouts: side by side (the world on the left, 55 %), or stacked (the picture on top, half the
  // height: the kit's touch hint then sits over the world, in the bottom-left corner). Whichever gives
  // the picture (W:H kept, a margin and room for its caption) more area is used, for each canvas size.
  interface Layout { readonly world: ViewRect; readonly picture: ViewRect }
  const layouts = (width: number, height: number): Layout[] => {
    const split = Math.round(width * 0.55), half = Math.round(height * 0.5);
    const inArea = (a: ViewRect) => fitted({ x: a.x + 8, y: a.y + 8, w: a.w - 16, h: a.h - 40 }, aspect);
    return [
      { world: { x: 0, y: 0, w: split - GAP / 2, h: height }, picture: inArea({ x: split + GAP / 2, y: 0, w: width - split - GAP / 2, h: height }) },
      { world: { x: 0, y: 0, w: width, h: half - GAP / 2 }, picture: inArea({ x: 0, y: half + GAP / 2, w: width, h: height - half - GAP / 2 }) },
    ];
  };
  let layoutKey = '';
  let layout: Layout = { world: { x: 0, y: 0, w: 0, h: 0 }, picture: { x: 0, y: 0, w: 0, h: 0 } };
  const layoutFor = (width: number, height: number): Layout => {
    const key = `${width} ${height} ${aspect}`;
    if (key !== layoutKey) {
      layoutKey = key;
      const area = (l: Layout) => Math.max(0, l.picture.w) * Math.max(0, l.picture.h);
      const [side, stacked] = layouts(width, height) as [Layout, Layout];
      layout = area(stacked) > area(side) ? stacked : side;
    }
    return layout;
  };
  const worldRect = (width: number, height: number): ViewRect => layoutFor(width, height).world;
  const pictureRect = (width: number, height: number): ViewRect => layoutFor(width, height).picture;
  const hideInPicture = [frustum.object, ray.object, windowLines.object, onPlane.object, labelP.object, point.object, houseFrame.object, cameraFrame.object, volume.object];
  const hideInWorld = [sprite];
  let lastRect = '';
  let lang = ctx.lang;
  const caption = () => {
    const { width, height } = viewport.size();
    const r = pictureRect(width, height);
    lastRect = `${r.x},${r.y},${r.w},${r.h}`;
    ctx.caption('picture', { text: lang === 'fr' ? 'L’image de la caméra' : 'The camera’s picture', rect: r });
  };
  const pictureView = {
    camera: lens,
    fitAspect: false,
    background: '#ffffff',
    border: '#14213d',
    hide: hideInPicture,
    rect(width: number, height: number) {
      const r = pictureRect(width, height);
      sizeSprite(r.h);
      // the caption follows the rectangle (a resize, a new W:H)
      if (`${r.x},${r.y},${r.w},${r.h}` !== lastRect) queueMicrotask(caption);
      return r;
    },
  };
  viewport.setViews([{ camera: viewport.camera, rect: worldRect, hide: hideInWorld }, pictureView]);

  // picking: a click or tap (a press that barely moves) on the house sets P, in the house's own frame
  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const inverse = new Matrix4();
  let down: { x: number; y: number } | null = null;
  const element = viewport.element;
  const onDown = (e: PointerEvent) => void (down = { x: e.clientX, y: e.clientY });
  const onUp = (e: PointerEvent) => {
    const start = down;
    down = null;
    if (!start || Math.hypot(e.clientX - start.x, e.clientY - start.y) > 6) return;
    const box = element.getBoundingClientRect();
    const { width, height } = viewport.size();
    const x = e.clientX - box.left, yUp = height - (e.clientY - box.top);
    const inRect = (r: ViewRect) => x >= r.x && x <= r.x + r.w && yUp >= r.y && yUp <= r.y + r.h;
    const picture = pictureRect(width, height);
    const r = inRect(picture) ? picture : worldRect(width, height);
    if (!inRect(r)) return;
    ndc.set(((x - r.x) / r.w) * 2 - 1, ((yUp - r.y) / r.h) * 2 - 1);
    raycaster.setFromCamera(ndc, r === picture ? lens : viewport.camera);
    const hit = raycaster.intersectObject(house, false)[0];
    if (!hit) return;
    const local = hit.point.clone().applyMatrix4(inverse.copy(house.matrixWorld).invert());
    const round = (v: number) => Math.round(v * 100) / 100 || 0;
    ctx.setParams({ P: [round(local.x), round(local.y), round(local.z)] });
  };
  element.addEventListener('pointerdown', onDown);
  element.addEventListener('pointerup', onUp);

  return {
    update(model, step) {
      toMatrix4(model.object, house.matrix);
      const o = model.object;
      houseFrame.setFrame([o[0]!, o[1]!, o[2]!], [o[4]!, o[5]!, o[6]!], [o[8]!, o[9]!, o[10]!], [o[12]!, o[13]!, o[14]!]);
      houseFrame.setVisible(step <= 1);
      house.matrixWorldNeedsUpdate = true;
      const P = model.pointWorld;
      point.setPosition(P);
      labelP.setPosition([P[0], P[1], P[2] + 0.25]);
      sprite.position.set(P[0], P[1], P[2]);

      const C = model.camera;
      const U: Vec3 = [C[0]!, C[4]!, C[8]!], V: Vec3 = [C[1]!, C[5]!, C[9]!], N: Vec3 = [C[2]!, C[6]!, C[10]!];
      const f = model.frustum;
      const rho = Math.hypot(...model.cameraPosition);
      frameFor(rho);
      // the pyramid drawn from near to a little beyond O (or to far, if nearer): its far end would fill the view
      const drawnFar = Math.max(f.near + 0.01, Math.min(f.far, rho * 1.25));
      frustum.setFromCamera(model.cameraPosition, U, V, N, f.fovy, f.aspect, f.near, drawnFar);
      cameraFrame.setFrame(U, V, N, model.cameraPosition);
      cameraFrame.setVisible(step === 2 || step === 6);
      // the view volume in colour while the clip test is the step's
      volume.setFromCamera(model.cameraPosition, U, V, N, f.fovy, f.aspect, f.near, drawnFar);
      volume.setVisible(step === 3 || step === 4);
      frustum.setVisible(!(step === 3 || step === 4));
      // the course's window on z_c = d: half-height h = d·tan(f_y/2), half-width aspect·h
      const h = model.d * Math.tan(f.fovy / 2), a = f.aspect * h;
      const c = model.cameraPosition;
      const at = (s: number, t: number): Vec3 => [0, 1, 2].map((i) => c[i]! + model.d * N[i]! + s * a * U[i]! + t * h * V[i]!) as unknown as Vec3;
      const corners = [at(-1, -1), at(1, -1), at(1, 1), at(-1, 1)];
      windowLines.set(corners.map((c, k) => [c, corners[(k + 1) % 4]!] as [Vec3, Vec3]));
      ray.set([[P, model.cameraPosition]]);
      onPlane.setVisible(model.onImagePlane !== null);
      if (model.onImagePlane) onPlane.setPosition(model.onImagePlane);

      // the picture: view S·C, projection perspectiveGL (pipeline.ts), as the opengl stages
      setCameraFromViewMatrix(lens, C);
      aspect = f.aspect;
      toMatrix4(perspectiveGL(f), lens.projectionMatrix);
      lens.projectionMatrixInverse.copy(lens.projectionMatrix).invert();
      // the marker faces the lens (parallel to the picture), at P's depth along N
      lens.getWorldQuaternion(sprite.quaternion);
      depthOfP = (P[0] - model.cameraPosition[0]) * N[0] + (P[1] - model.cameraPosition[1]) * N[1] + (P[2] - model.cameraPosition[2]) * N[2];
      fovy = f.fovy;
      sizeSprite(pictureRect(viewport.size().width, viewport.size().height).h);
      caption();
    },
    setLang(next) {
      lang = next;
      caption();
    },
    dispose() {
      element.removeEventListener('pointerdown', onDown);
      element.removeEventListener('pointerup', onUp);
      ctx.caption('picture', null);
      geometry.dispose();
      edgeGeometry.dispose();
      spriteGeometry.dispose();
      for (const h of [houseFrame, cameraFrame, volume, frustum, point, onPlane, labelP, ray, windowLines]) h.dispose();
    },
  };
});
