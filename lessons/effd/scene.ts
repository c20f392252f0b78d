/**
 * The EFFD lesson's 3D view: one canvas, the same object twice, side by side (as in the barr
 * lesson; stacked when the canvas is taller than wide, as presenting on a 4:3 screen), seen from
 * the same orbiting camera:
 * - left (top), the main view: the object deformed by EFFD inside its cylindrical lattice, whose
 *   control points can be dragged (src/three/lattice-editor.ts). Every NODE (i, j, k) is a dot, so
 *   that merged nodes (twins) are dots of their own that sit together, are highlighted together,
 *   and move together while one of them is dragged. The main camera's picture is shifted (a view
 *   offset) so that its target sits in the middle of its half;
 * - right (bottom), drawn over the main view's other half with its own scene and a camera that
 *   copies the main one: the same object deformed by the 4 × 4 × 4 box lattice given the same moves
 *   (lattice.ts `boxMoves`), always on the light mesh.
 * On request (`undeformed`), the object at rest as a faint wireframe in both halves, seen through
 * the deformed ones. The starting camera stands back far enough for both lattices to fit their
 * halves, on a phone's narrow canvas too.
 * The meshes live here (in the worker): the model carries only the moves. A drag updates the mesh
 * incrementally (the handle's weights once, then a multiply-add per vertex); anything else
 * evaluates the whole sum again; the time of the last update goes to the page.
 */
import {
  BufferAttribute, BufferGeometry, Color, DirectionalLight, DoubleSide, Mesh, MeshBasicMaterial, MeshStandardMaterial, PerspectiveCamera, Scene,
} from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import { createGroundGrid, createLights, createPointMarker } from '../../src/three/markers';
import { splitRect, VIEWPORT_BACKGROUND, type View } from '../../src/three/viewport';
import { createLatticeHandles } from '../../src/three/lattice';
import { createDeformedMesh, type DeformedMesh } from '../../src/three/deformed-mesh';
import { createLatticeEditor, type LatticeEditor } from '../../src/three/lattice-editor';
import {
  deformPositionsAndNormalsCylindrical, deformPositionsAndNormalsCylindricalMoves, handleNodes, handleNormalBasis, handleNormalBasisMoves,
  createEffdWorkspace, handleOf, handleWeights,
} from '../../src/math/effd';
import { deformPositionsAndNormals } from '../../src/math/ffd';
import type { Vec3 } from '../../src/math/types';
import { add, normalize, scale, sub } from '../../src/math/vec3';
import { BOX_DEGREE, framingDistance, HOME_CAMERA, L, lattices, M, movedBox, N, REST, type MeshDensity, type Move, type ObjectKind } from './lattice';
import { restObject } from './mesh';
import type { EffdSceneModel } from './model';

const OBJECT_COLOR = '#e3cfa4';
/** The P kind's step and range: a drag reports moves on its grid, so the model comes back equal. */
const P_STEP = 0.001, P_RANGE = 2;

const CAPTIONS: Record<Lang, { effd: string; box: string }> = {
  fr: { effd: 'EFFD : grille cylindrique', box: 'FFD : grille en boîte 4 × 4 × 4' },
  en: { effd: 'EFFD: cylindrical lattice', box: 'FFD: 4 × 4 × 4 box lattice' },
};

const nodeIndex = (i: number, j: number, k: number) => (i * (M + 1) + j) * (N + 1) + k;
const nodeOf = (q: number): [number, number, number] => [Math.floor(q / ((M + 1) * (N + 1))), Math.floor(q / (N + 1)) % (M + 1), q % (N + 1)];

/** The cylindrical lattice's lines as pairs of node indices: rings (j ≥ 1), spokes, uprights (j ≥ 1, and the axis once). */
function cylindricalEdges(): number[] {
  const e: number[] = [];
  for (let k = 0; k <= N; k++) for (let j = 1; j <= M; j++) for (let i = 0; i < L; i++) e.push(nodeIndex(i, j, k), nodeIndex(i + 1, j, k));
  for (let k = 0; k <= N; k++) for (let i = 0; i < L; i++) for (let j = 0; j < M; j++) e.push(nodeIndex(i, j, k), nodeIndex(i, j + 1, k));
  for (let i = 0; i < L; i++) for (let j = 1; j <= M; j++) for (let k = 0; k < N; k++) e.push(nodeIndex(i, j, k), nodeIndex(i, j, k + 1));
  for (let k = 0; k < N; k++) e.push(nodeIndex(0, 0, k), nodeIndex(0, 0, k + 1));
  return e;
}

function boxEdges(): number[] {
  const d = BOX_DEGREE;
  const node = (i: number, j: number, k: number) => (i * (d + 1) + j) * (d + 1) + k;
  const e: number[] = [];
  for (let i = 0; i <= d; i++) for (let j = 0; j <= d; j++) for (let k = 0; k <= d; k++) {
    if (i < d) e.push(node(i, j, k), node(i + 1, j, k));
    if (j < d) e.push(node(i, j, k), node(i, j + 1, k));
    if (k < d) e.push(node(i, j, k), node(i, j, k + 1));
  }
  return e;
}

/** The key of a lattice as the page will show it: what the mesh depends on, the moves as the URL writes them. */
const keyOf = (object: ObjectKind, mesh: MeshDensity, sum: string, moves: readonly Move[]) =>
  `${object}|${mesh}|${sum}|${moves.map((m) => [m.i, m.j, m.k, ...m.d].join(',')).join(';')}`;

const snap = (x: number) => Math.min(P_RANGE, Math.max(-P_RANGE, Math.round(x / P_STEP) * P_STEP)) + 0;
const roundMove = (x: number) => Math.round(snap(x) * 1000) / 1000 + 0;

/** The object at rest as a faint wireframe (drawn after the deformed object, without the depth test, so it shows through). */
function createGhost(geometry: BufferGeometry, material: MeshBasicMaterial): Mesh<BufferGeometry, MeshBasicMaterial> {
  const ghost = new Mesh(geometry, material);
  ghost.renderOrder = 2;
  ghost.visible = false;
  return ghost;
}

const material = () => new MeshStandardMaterial({ color: OBJECT_COLOR, roughness: 0.5, metalness: 0.05, side: DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });

export const createScene = defineScene<EffdSceneModel>((ctx) => {
  const { viewport } = ctx;
  const { scene, camera } = viewport;
  // ---- the two halves: side by side while the canvas is at least as wide as tall (splitRect's
  // rule), stacked, the EFFD one on top, when it is taller (presenting on a 4:3 screen). The main
  // picture's target sits in the middle of its half: its frustum is shifted by a quarter of the
  // canvas's width, or of its height when stacked (a view offset: picking still uses the whole
  // canvas). The box camera sees what one half of the main camera sees: its field, or half of it
  // when stacked (a half is then half as tall as the main frustum).
  let stacked: boolean | null = null;
  let lang = ctx.lang;
  const showCaptions = () => {
    const more = stacked ? ' effd-caption--stacked' : '';
    ctx.caption('effd', { text: CAPTIONS[lang].effd, className: `effd-caption effd-caption--effd${more}` });
    ctx.caption('box', { text: CAPTIONS[lang].box, className: `effd-caption effd-caption--box${more}` });
  };
  const setLang = (next: Lang) => {
    lang = next;
    showCaptions();
  };
  /** The vertical field (degrees) one half of the view shows. */
  const halfField = () => (stacked ? (2 * Math.atan(Math.tan((camera.fov * Math.PI) / 360) / 2) * 180) / Math.PI : camera.fov);

  const boxScene = new Scene();
  boxScene.background = new Color(VIEWPORT_BACKGROUND);
  const boxCamera = new PerspectiveCamera(camera.fov, 1, camera.near, camera.far);
  boxCamera.up.copy(camera.up);
  const followMain = () => {
    boxCamera.position.copy(camera.position);
    boxCamera.quaternion.copy(camera.quaternion);
    boxCamera.fov = halfField();
    boxCamera.zoom = camera.zoom;
    boxCamera.updateProjectionMatrix();
  };
  const arrange = (width: number, height: number) => {
    const next = height > width;
    if (next === stacked) return;
    stacked = next;
    camera.setViewOffset(1, 1, stacked ? 0 : 0.25, stacked ? 0.25 : 0, 1, 1);
    followMain();
    showCaptions();
  };

  // The starting pose, further back on a narrow canvas (a phone) so that each lattice fits its
  // half (the aspect and the field the framing uses are one half's). The canvas's size may change
  // after the scene starts (the layout settling, a phone turned, presenting): while the camera is
  // still at its home pose, the pose follows the new shape.
  const { position: from, target } = HOME_CAMERA;
  const back = normalize(sub(from, target))!;
  let framed: Vec3[] = [];
  for (const x of [-1, 1]) for (const y of [-1, 1]) for (const z of [0, 1]) framed.push([x * 1.2, y * 1.2, z * 2]);
  let home: { aspect: number; stacked: boolean; position: Vec3 } | null = null;
  const frameFor = (width: number, height: number, again = false) => {
    arrange(width, height);
    const aspect = width > 0 && height > 0 ? (stacked ? (2 * width) / height : width / 2 / height) : 2 / 3;
    if (!again && home && home.stacked === stacked && Math.abs(home.aspect - aspect) < 1e-3) return;
    const p = camera.position;
    // (the orbit control's own update may move it by a rounding: a thousandth of a unit is still home)
    const atHome = home === null || Math.hypot(p.x - home.position[0], p.y - home.position[1], p.z - home.position[2]) < 1e-3;
    const position = add(target, scale(back, framingDistance(framed, from, target, halfField(), aspect)));
    home = { aspect, stacked: stacked === true, position };
    if (atHome) viewport.setHome(position, target);
  };
  frameFor(viewport.size().width, viewport.size().height);

  viewport.controls?.addEventListener('change', followMain);
  followMain();
  const boxView: View = { camera: boxCamera, rect: splitRect(1), scene: boxScene };
  // first a view that draws nothing: its rectangle is asked for with the canvas's size before each frame
  const sizeWatch: View = { camera, rect: (w, h) => (frameFor(w, h), { x: 0, y: 0, w: 0, h: 0 }) };
  viewport.setViews([sizeWatch, viewport.mainView, boxView]);

  for (const [s, lights, grid] of [[scene, createLights(), createGroundGrid({ size: 6, divisions: 12 })], [boxScene, createLights(), createGroundGrid({ size: 6, divisions: 12 })]] as const) {
    const side = new DirectionalLight('#ffffff', 0.8);
    side.position.set(-3, -5, 2);
    lights.object.add(side);
    s.add(lights.object, grid.object);
  }

  const handles = createLatticeHandles({ radius: 0.045, color: '#1e40af', edgeColor: '#3b5fc0', guideSize: 1.2 });
  const boxHandles = createLatticeHandles({ radius: 0.04, color: '#9a3412', edgeColor: '#b45309' });
  const probeEffd = createPointMarker({ color: '#14213d', radius: 0.045 });
  const probeBox = createPointMarker({ color: '#14213d', radius: 0.045 });
  scene.add(handles.object, probeEffd.object);
  boxScene.add(boxHandles.object, probeBox.object);


  // ---- the meshes (rebuilt when the object or the density changes)
  let effdMesh: DeformedMesh | null = null;
  let boxMesh: DeformedMesh | null = null;
  let meshOf: { object: ObjectKind; mesh: MeshDensity } | null = null;
  let boxOf: ObjectKind | null = null;
  let boxKey: string | null = null;
  // the object at rest, once in each half (one geometry, one material)
  const ghostMaterial = new MeshBasicMaterial({ color: '#334155', wireframe: true, transparent: true, opacity: 0.18, depthTest: false, depthWrite: false });
  let ghostOf: ObjectKind | null = null;
  let ghosts: Mesh<BufferGeometry, MeshBasicMaterial>[] = [];
  const useGhosts = (object: ObjectKind) => {
    if (ghostOf === object) return;
    for (const [g, s] of ghosts.map((g, q) => [g, q === 0 ? scene : boxScene] as const)) s.remove(g);
    ghosts[0]?.geometry.dispose();
    // fewer lines than the light mesh: a wireframe of every edge would be a blur
    const rest = restObject(object, 'ghost');
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(rest.positions, 3));
    geometry.setIndex(new BufferAttribute(rest.indices, 1));
    ghosts = [createGhost(geometry, ghostMaterial), createGhost(geometry, ghostMaterial)];
    scene.add(ghosts[0]!);
    boxScene.add(ghosts[1]!);
    ghostOf = object;
  };
  let latest: EffdSceneModel | null = null;
  let editor: LatticeEditor | null = null;
  /** The handle moves the EFFD mesh shows now (a drag changes them before the model comes back). */
  let shown = new Float64Array(REST.handles.length);
  /** At the grab: the moves and the dragged handle's move. */
  let grab: { moves: Move[]; handle: number; from: Vec3 } | null = null;

  const edges = cylindricalEdges();
  const boxEdgeList = boxEdges();
  const nodePoints = (handleDisplacements: ArrayLike<number>) => {
    const { moved } = lattices(handleDisplacements);
    return moved.points;
  };

  /** The node indices of handle h (its twins, itself included). */
  function twinNodes(h: number): number[] {
    return handleNodes(REST, h).map(([i, j, k]) => nodeIndex(i, j, k));
  }

  // the EFFD mesh's per-vertex tables, kept between a deformation and the next drag's start
  // (checked against the mesh and the cylinder on every call, so a new mesh only rebuilds them)
  const workspace = createEffdWorkspace();
  const makeEditor = (mesh: DeformedMesh) => createLatticeEditor({
    viewport,
    handles,
    mesh,
    constraint: () => latest!.constraint,
    prepare: (q) => {
      const [i, j, k] = nodeOf(q);
      const h = handleOf(REST, i, j, k);
      const sum = latest!.sum;
      const l = lattices(shown);
      return (sp, sn, w, b) => {
        handleWeights(REST, sp, h, w, workspace);
        if (sum === 'moves') handleNormalBasisMoves(l.moves, sp, sn, h, b, workspace);
        else handleNormalBasis(l.moved, sp, sn, h, b, workspace);
      };
    },
    onGrab: (q) => {
      const [i, j, k] = nodeOf(q);
      const h = handleOf(REST, i, j, k);
      grab = { moves: [...latest!.moves], handle: h, from: [shown[3 * h]!, shown[3 * h + 1]!, shown[3 * h + 2]!] };
      handles.select(q, twinNodes(h));
      ctx.setParams({ select: [i, j, k] });
    },
    onDrag: (q, position, delta) => {
      const g = grab!;
      // the twins sit with the dragged node
      for (const t of twinNodes(g.handle)) if (t !== q) handles.move(t, position);
      const d: Vec3 = [roundMove(g.from[0] + delta[0]), roundMove(g.from[1] + delta[1]), roundMove(g.from[2] + delta[2])];
      shown[3 * g.handle] = g.from[0] + delta[0];
      shown[3 * g.handle + 1] = g.from[1] + delta[1];
      shown[3 * g.handle + 2] = g.from[2] + delta[2];
      const [ci, cj, ck] = handleNodes(REST, g.handle)[0]!;
      const moves = g.moves.filter((m) => !(m.i === ci && m.j === cj && m.k === ck));
      if (d.some((x) => x !== 0)) moves.push({ i: ci, j: cj, k: ck, d });
      moves.sort((a, b) => a.i - b.i || a.j - b.j || a.k - b.k);
      ctx.setParams({ P: moves });
      const m = latest!;
      return keyOf(m.object, m.mesh, m.sum, moves);
    },
    reportTime: (ms) => ctx.reportUpdateTime(ms),
  });

  const rebuild = (model: EffdSceneModel) => {
    if (meshOf === null || meshOf.object !== model.object || meshOf.mesh !== model.mesh) {
      if (effdMesh) {
        scene.remove(effdMesh.object);
        effdMesh.dispose();
      }
      effdMesh = createDeformedMesh(restObject(model.object, model.mesh), material());
      scene.add(effdMesh.object);
      editor?.dispose();
      editor = makeEditor(effdMesh);
      meshOf = { object: model.object, mesh: model.mesh };
    }
    if (boxOf !== model.object) {
      if (boxMesh) {
        boxScene.remove(boxMesh.object);
        boxMesh.dispose();
      }
      boxMesh = createDeformedMesh(restObject(model.object, 'default'), material());
      boxScene.add(boxMesh.object);
      boxOf = model.object;
      boxKey = null;
    }
  };

  return {
    update(model) {
      if (latest === null) {
        // the first lattices shown are the ones to frame
        const pts = [...nodePoints(model.handleMoves), ...movedBox(model.boxMoves).points];
        framed = [...framed];
        for (let q = 0; q < pts.length; q += 3) framed.push([pts[q]!, pts[q + 1]!, pts[q + 2]!]);
        frameFor(viewport.size().width, viewport.size().height, true);
      }
      latest = model;
      rebuild(model);
      useGhosts(model.object);
      for (const g of ghosts) g.visible = model.undeformed;
      const key = keyOf(model.object, model.mesh, model.sum, model.moves);
      const redrew = editor!.show(key, nodePoints(model.handleMoves), edges, (sp, sn, op, on) => {
        const l = lattices(model.handleMoves);
        if (model.sum === 'moves') deformPositionsAndNormalsCylindricalMoves(l.moves, sp, sn, op, on, workspace);
        else deformPositionsAndNormalsCylindrical(l.moved, sp, sn, op, on, workspace);
      });
      if (redrew) shown = Float64Array.from(model.handleMoves);
      if (!editor!.dragging) {
        const [i, j, k] = model.select;
        const h = handleOf(REST, i, j, k);
        handles.select(nodeIndex(i, j, k), twinNodes(h));
        handles.showConstraint(model.constraint === 'view' ? null : model.constraint);
      }
      const bKey = model.boxMoves.join(',');
      if (bKey !== boxKey) {
        const box = movedBox(model.boxMoves);
        boxMesh!.full((sp, sn, op, on) => void deformPositionsAndNormals(box, sp, sn, op, on));
        boxHandles.set(box.points, boxEdgeList);
        boxKey = bKey;
      }
      probeEffd.setPosition(model.Xdef);
      probeBox.setPosition(model.Xbox);
      followMain();
      viewport.requestRender();
    },
    setLang,
    dispose() {
      editor?.dispose();
      ghosts[0]?.geometry.dispose();
      ghostMaterial.dispose();
      viewport.controls?.removeEventListener('change', followMain);
      for (const id of ['effd', 'box']) ctx.caption(id, null);
    },
  };
});

