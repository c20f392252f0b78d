/**
 * The FFD lesson's 3D view: the object (a teapot, a subdivided box, or a dense teapot of 104k
 * vertices) deformed by the lattice, with normals from the FFD's Jacobian; the lattice's control
 * points and edges (the selected point in orange, with a guide for how a drag moves it); the
 * outline of the box at rest; the probe X (violet) and its image X_def (pink), colours of their
 * own, apart from the handles'; on request, the object at rest as a faint wireframe drawn
 * through the deformed one (a lighter mesh of the same shape: the dense teapot's would be a blur).
 *
 * The mesh lives here, in the worker: the model carries the frame, the degrees and the moves
 * (lattice.ts builds the same lattice as compute). Dragging a point (src/three/lattice-editor.ts)
 * updates the mesh incrementally (the point's weights and normal basis computed once when the
 * drag starts) and reports P to the page; the models that come back are the lattice already
 * drawn, or older ones, and are skipped.
 */
import { BufferAttribute, BufferGeometry, LineDashedMaterial, Mesh, MeshBasicMaterial, Vector3 } from 'three';
import { defineScene } from '../../src/runtime/scene';
import { createGroundGrid, createLights, createPointMarker } from '../../src/three/markers';
import { createSegments, type Segment } from '../../src/three/segments';
import { createDeformedMesh, type DeformedMesh } from '../../src/three/deformed-mesh';
import { teapotMesh } from '../../src/three/teapot';
import { subdividedBox, type TriangleMesh } from '../../src/three/geometry';
import { createLatticeHandles } from '../../src/three/lattice';
import { createLatticeEditor, type LatticeEditor } from '../../src/three/lattice-editor';
import { controlPointNormalBasis, controlPointWeights, createFfdWorkspace, deformPositionsAndNormals } from '../../src/math/ffd';
import { add, normalize, scale, sub } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import {
  boxCorners, buildLattice, DEFAULT_FRAME, framingDistance, HOME_CAMERA, latticeEdges, latticeKey, moveAt, onGrid, pointIndex, pointIndices,
  TEAPOT_SIZE, withMove, type Frame, type Move,
} from './lattice';
import type { FfdModel, MeshKind } from './model';
import type { TargetDraw } from './target-scene';

const MESHES: Record<MeshKind, () => TriangleMesh> = {
  teapot: () => teapotMesh(TEAPOT_SIZE, 8),
  box: () => subdividedBox([-1.2, -0.75, 0.1], [1.2, 0.75, 1.5], 16),
  dense: () => teapotMesh(TEAPOT_SIZE, 56),
};

/** The object at rest, as the wireframe shows it: the same shape, fewer lines. */
const GHOSTS: Record<MeshKind, () => TriangleMesh> = {
  teapot: () => teapotMesh(TEAPOT_SIZE, 4),
  box: () => subdividedBox([-1.2, -0.75, 0.1], [1.2, 0.75, 1.5], 6),
  dense: () => teapotMesh(TEAPOT_SIZE, 4),
};

/** The probe's colours: violet for X, pink for X_def (the handles are navy, the selected one orange). */
export const PROBE_COLOR = '#7c3aed', PROBE_DEF_COLOR = '#db2777';

/** The object at rest as a faint wireframe, seen through the deformed object (drawn after it, without the depth test). */
function createGhost(mesh: TriangleMesh): Mesh<BufferGeometry, MeshBasicMaterial> {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
  geometry.setIndex(new BufferAttribute(mesh.indices, 1));
  const ghost = new Mesh(geometry, new MeshBasicMaterial({ color: '#334155', wireframe: true, transparent: true, opacity: 0.22, depthTest: false, depthWrite: false }));
  ghost.renderOrder = 2;
  return ghost;
}

/** The 12 edges of the box X0 + rR + sS + tT, 0 ≤ r, s, t ≤ 1. */
function boxEdges(f: Frame): Segment[] {
  const corner = (r: number, s: number, t: number): Vec3 => {
    const p = [0, 1, 2].map((c) => f.X0[c]! + r * f.R[c]! + s * f.S[c]! + t * f.T[c]!);
    return [p[0]!, p[1]!, p[2]!];
  };
  const out: Segment[] = [];
  for (const a of [0, 1]) {
    for (const b of [0, 1]) {
      out.push([corner(0, a, b), corner(1, a, b)], [corner(a, 0, b), corner(a, 1, b)], [corner(a, b, 0), corner(a, b, 1)]);
    }
  }
  return out;
}

export const createScene = defineScene<FfdModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  // The starting pose, further back on a narrow canvas (a phone) so that the whole lattice (the
  // box and the control points the page opens with, a preset's pushed beyond it) is in the
  // picture. The canvas's size may change after the scene starts (the page's layout settling, a
  // phone turned): while the camera is still at its home pose, the pose follows the new shape.
  const { position: from, target } = HOME_CAMERA;
  const back = normalize(sub(from, target))!;
  let framed: Vec3[] = boxCorners(DEFAULT_FRAME);
  let home: { aspect: number; position: Vec3 } | null = null;
  const frameFor = (width: number, height: number, again = false) => {
    const aspect = width > 0 && height > 0 ? width / height : 4 / 3;
    if (!again && home && Math.abs(home.aspect - aspect) < 1e-3) return;
    const p = viewport.camera.position;
    // (the orbit control's own update may move it by a rounding: a thousandth of a unit is still home)
    const atHome = home === null || Math.hypot(p.x - home.position[0], p.y - home.position[1], p.z - home.position[2]) < 1e-3;
    const position = add(target, scale(back, framingDistance(framed, from, target, viewport.camera.fov, aspect)));
    home = { aspect, position };
    if (atHome) viewport.setHome(position, target);
  };
  const { width, height } = viewport.size();
  frameFor(width, height);
  // a view that draws nothing: its rectangle is asked for with the canvas's size before each frame
  viewport.setViews([{ camera: viewport.camera, rect: (w, h) => (frameFor(w, h), { x: 0, y: 0, w: 0, h: 0 }) }, viewport.mainView]);

  const grid = createGroundGrid({ size: 8, divisions: 16 });
  const lights = createLights();
  const outline = createSegments(12, new LineDashedMaterial({ color: '#7b8aa3', dashSize: 0.12, gapSize: 0.08 }));
  const handles = createLatticeHandles({ radius: 0.065, guideSize: 1.2 });
  const probe = createPointMarker({ color: PROBE_COLOR, radius: 0.06 });
  const probeDef = createPointMarker({ color: PROBE_DEF_COLOR, radius: 0.075 });
  const probeLink = createSegments(1, new LineDashedMaterial({ color: PROBE_DEF_COLOR, dashSize: 0.06, gapSize: 0.05 }));
  for (const o of [grid, lights, outline, handles, probe, probeDef, probeLink]) scene.add(o.object);

  /** What the mesh and the handles show now: the model's lattice, or the one a drag has reached. */
  let shown: { frame: Frame; moves: readonly Move[]; ignored: readonly Move[]; mesh: MeshKind } | null = null;
  let latest: FfdModel | null = null;
  let meshKind: MeshKind | null = null;
  let mesh: DeformedMesh | null = null;
  let editor: LatticeEditor | null = null;
  /** The moves when the drag started (the displacement reported is the grabbed point's at start plus the drag's). */
  let dragStart: readonly Move[] = [];

  let ghost: Mesh<BufferGeometry, MeshBasicMaterial> | null = null;

  // the mesh's per-vertex tables, kept between a deformation and the next drag's start (checked
  // against the mesh and the lattice's frame on every call, so a new mesh only rebuilds them)
  const workspace = createFfdWorkspace();
  const useMesh = (kind: MeshKind) => {
    if (kind === meshKind) return;
    editor?.dispose();
    if (mesh) {
      scene.remove(mesh.object);
      mesh.dispose();
    }
    if (ghost) {
      scene.remove(ghost);
      ghost.geometry.dispose();
      ghost.material.dispose();
    }
    ghost = createGhost(GHOSTS[kind]());
    scene.add(ghost);
    meshKind = kind;
    const made = createDeformedMesh(MESHES[kind]());
    mesh = made;
    scene.add(made.object);
    editor = createLatticeEditor({
      viewport,
      handles,
      mesh: made,
      constraint: () => latest?.constraint ?? 'view',
      prepare: (h) => {
        const s = shown!;
        const lattice = buildLattice(s.frame, s.moves);
        const [i, j, k] = pointIndices(s.frame, h);
        dragStart = s.moves;
        return (sp, sn, w, b) => {
          controlPointWeights(lattice, sp, i, j, k, w, workspace);
          controlPointNormalBasis(lattice, sp, sn, i, j, k, b, workspace);
        };
      },
      onGrab: (h) => ctx.setParams({ select: pointIndices(shown!.frame, h) }),
      onDrag: (h, _position, delta) => {
        const s = shown!;
        const [i, j, k] = pointIndices(s.frame, h);
        const moves = withMove(dragStart, i, j, k, onGrid(add(moveAt(dragStart, i, j, k), delta)));
        shown = { ...s, moves };
        ctx.setParams({ P: [...moves, ...s.ignored] });
        return latticeKey(s.frame, moves, s.mesh);
      },
      reportTime: (ms) => ctx.reportUpdateTime(ms),
    });
  };

  const v = new Vector3();
  // the target task's marker (target-scene.ts), loaded when first shown
  let targetDraw: Promise<TargetDraw> | null = null;
  return {
    target(t) {
      if (!t && !targetDraw) return;
      void (targetDraw ??= import('./target-scene').then((m) => m.createTargetDraw(scene))).then((draw) => {
        draw.set(t);
        if (latest) draw.update(latest.X);
        viewport.requestRender();
      });
    },
    update(model) {
      if (latest === null) {
        // the first lattice shown is the one to frame
        const points = buildLattice(model.frame, model.moves).points;
        for (let q = 0; q < points.length; q += 3) framed.push([points[q]!, points[q + 1]!, points[q + 2]!]);
        framed = [...boxCorners(model.frame), ...framed];
        const { width: w, height: hh } = viewport.size();
        frameFor(w, hh, true);
      }
      latest = model;
      useMesh(model.mesh);
      const f = model.frame;
      const lattice = buildLattice(f, model.moves);
      const key = latticeKey(f, model.moves, model.mesh);
      const redrawn = editor!.show(key, lattice.points, latticeEdges(f), (sp, sn, op, on) => {
        deformPositionsAndNormals(lattice, sp, sn, op, on, workspace);
      });
      if (redrawn) shown = { frame: f, moves: model.moves, ignored: model.ignored, mesh: model.mesh };
      else if (shown && !editor!.dragging && key === latticeKey(shown.frame, shown.moves, shown.mesh)) shown = { ...shown, ignored: model.ignored };
      ghost!.visible = model.undeformed;
      handles.select(pointIndex(f, ...model.selected));
      handles.showConstraint(model.constraint);
      outline.set(boxEdges(f));
      probe.setPosition(model.X);
      const def = model.Xdef ?? model.X;
      probeDef.setPosition(def);
      probeDef.setVisible(model.inside);
      probeLink.set(model.inside && v.set(def[0] - model.X[0], def[1] - model.X[1], def[2] - model.X[2]).length() > 1e-6 ? [[model.X, def]] : []);
      void targetDraw?.then((draw) => (draw.update(model.X), viewport.requestRender()));
      viewport.requestRender();
    },
    dispose() {
      editor?.dispose();
      ghost?.geometry.dispose();
      ghost?.material.dispose();
    },
  };
});
