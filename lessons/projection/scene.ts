/**
 * The projection lesson's view, one canvas in two parts.
 * - Left (top on a phone): space. The centre O, the plane z = d (z = 0 in parallel), the probe
 *   Pₒ, its image Pd, the feet P and Q, the two similar triangles OQPd and OPPₒ (Thalès); the
 *   grid of cubes, its image through the picture matrix and the vanishing points Fx, Fy, Fz.
 * - Right (bottom): the picture plane seen face on, in the picture coordinates the model
 *   computes (plane z = d: (x_d, y_d)), with every grid line and its convergence towards the
 *   vanishing points. Each family of lines has its axis's colour.
 * Everything drawn comes from the model (src/math through compute); nothing is re-derived here.
 */
import {
  BufferAttribute, BufferGeometry, CircleGeometry, Color, DoubleSide, Group, LineBasicMaterial, Mesh,
  MeshBasicMaterial, OrthographicCamera, PlaneGeometry, Scene, type ColorRepresentation,
} from 'three';
import { defineScene } from '../../src/runtime/scene';
import { AXIS_COLORS, createAxes, createLabel, createPointMarker, type Label } from '../../src/three/helpers';
import { createSegments, type RGB } from '../../src/three/segments';
import type { View, ViewRect } from '../../src/three/viewport';
import type { Vec3 } from '../../src/math/types';
import { PLANE_HALF, type ProjectionModel } from './model';
import { GRID } from './grid';
import { SPACE_SHARE, STACK_BELOW } from './layout';

const GAP = 2;
/** The first of the three-axes steps (steps: types, thales, axis, matrix, divide, three, vanishing): the grid of cubes shows at the first step and from there. */
const STEP_THREE = 5;

function spaceRect(width: number, height: number): ViewRect {
  if (width < STACK_BELOW) {
    const h = Math.round(height * SPACE_SHARE);
    return { x: 0, y: height - h + GAP / 2, w: width, h: h - GAP / 2 };
  }
  return { x: 0, y: 0, w: Math.round(width * SPACE_SHARE) - GAP / 2, h: height };
}

function pictureRect(width: number, height: number): ViewRect {
  if (width < STACK_BELOW) {
    const h = Math.round(height * SPACE_SHARE);
    return { x: 0, y: 0, w: width, h: height - h - GAP / 2 };
  }
  const w0 = Math.round(width * SPACE_SHARE);
  return { x: w0 + GAP / 2, y: 0, w: width - w0 - GAP / 2, h: height };
}

/** Each axis's colour as vertex colours take it (one per segment of that axis's family). */
const AXIS_RGB: readonly RGB[] = AXIS_COLORS.map((c) => new Color(c).toArray() as [number, number, number]);
const colorsOf = (list: readonly { readonly axis: number }[]) => list.map((s) => AXIS_RGB[s.axis]!);

function triangle(color: ColorRepresentation, opacity: number) {
  const geometry = new BufferGeometry();
  const positions = new BufferAttribute(new Float32Array(9), 3);
  geometry.setAttribute('position', positions);
  const mesh = new Mesh(geometry, new MeshBasicMaterial({ color, transparent: true, opacity, side: DoubleSide, depthWrite: false }));
  mesh.frustumCulled = false;
  return {
    object: mesh,
    set(a: Vec3, b: Vec3, c: Vec3) {
      positions.array.set([...a, ...b, ...c]);
      positions.needsUpdate = true;
    },
  };
}

const INK = '#14213d';
const PROBE = '#c1121f';
const IMAGE = '#0b6e4f';
const VANISH = '#e85d04';

export const createScene = defineScene<ProjectionModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  viewport.setHome([11.5, -7.5, 7.3], [2, 2, 2.4]);

  // ---- space ------------------------------------------------------------------------------
  const axes = createAxes({ length: 6, labels: ['x', 'y', 'z'], labelHeight: 0.45 });
  scene.add(axes.object);
  const label = (text: string, color = INK, height = 0.5, anchor: readonly [number, number] = [0, 0]) => {
    const l = createLabel(text, { color, height, anchor });
    scene.add(l.object);
    return l;
  };
  const originLabel = label('O', INK, 0.5, [1, 1]);
  originLabel.setPosition([-0.1, 0, -0.1]);

  const plane = new Mesh(new PlaneGeometry(2 * PLANE_HALF, 2 * PLANE_HALF), new MeshBasicMaterial({ color: '#5fa8d3', transparent: true, opacity: 0.22, side: DoubleSide, depthWrite: false }));
  scene.add(plane);
  const planeLabel = label('z = d', '#1b4965', 0.38);

  const probe = createPointMarker({ color: PROBE, radius: 0.1 });
  const image = createPointMarker({ color: IMAGE, radius: 0.1 });
  const footP = createPointMarker({ color: INK, radius: 0.06 });
  const footQ = createPointMarker({ color: INK, radius: 0.06 });
  for (const m of [probe, image, footP, footQ]) scene.add(m.object);
  const probeLabel = label('Pₒ', PROBE);
  const imageLabel = label('Pd', IMAGE);
  const pLabel = label('P', INK, 0.5, [1, 0.5]);
  const qLabel = label('Q', INK, 0.5, [1, 0.5]);

  const construction = createSegments(4, new LineBasicMaterial({ color: INK }));
  scene.add(construction.object);
  const big = triangle('#f4a261', 0.28);
  const small = triangle(IMAGE, 0.35);
  scene.add(big.object, small.object);

  const cube = createSegments(GRID.length, new LineBasicMaterial({ color: '#8d99ae' }));
  cube.set(GRID.map((s) => [s.from, s.to]));
  const imageGrid = createSegments(GRID.length, new LineBasicMaterial({ vertexColors: true }));
  const cubeGroup = new Group();
  cubeGroup.add(cube.object, imageGrid.object);
  scene.add(cubeGroup);
  const vanishing = [0, 1, 2].map(() => createPointMarker({ color: VANISH, radius: 0.11 }));
  const vanishingLabels: Label[] = ['Fx', 'Fy', 'Fz'].map((t) => label(t, VANISH));
  vanishing.forEach((v) => cubeGroup.add(v.object));
  vanishingLabels.forEach((l) => cubeGroup.add(l.object));

  // ---- the picture plane, face on -------------------------------------------------------------
  const pictureScene = new Scene();
  const pictureCamera = new OrthographicCamera(-1, 1, 1, -1, -10, 10);
  pictureCamera.position.set(0, 0, 5);
  const pictureLines = createSegments(GRID.length, new LineBasicMaterial({ vertexColors: true }));
  const convergence = createSegments(GRID.length, new LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.3 }));
  pictureScene.add(convergence.object, pictureLines.object);
  const pictureMarks = [0, 1, 2].map(() => {
    const m = new Mesh(new CircleGeometry(0.035, 24), new MeshBasicMaterial({ color: VANISH }));
    pictureScene.add(m);
    return m;
  });
  const pictureLabels = ['Fx', 'Fy', 'Fz'].map((t) => {
    const l = createLabel(t, { color: VANISH, height: 0.16, anchor: [0, 0] });
    pictureScene.add(l.object);
    return l;
  });
  const noVanishing = createLabel('', { color: INK, height: 0.15, anchor: [0.5, 0] });
  pictureScene.add(noVanishing.object);

  // The picture is normalised into [−1, 1]² by update(); the camera keeps it whole in any rectangle.
  let half: [number, number] = [1, 1];
  const fit = (aspect: number) => {
    // a band at the top (16 % of the height) is left for the caption
    // (the content spans [−h, h], 84 % of the height; the frustum keeps the rectangle's aspect)
    const h = Math.max(half[1] * 1.3, (half[0] * 1.3 * 0.84) / aspect);
    const w = (h * aspect) / 0.84;
    const top = h + (2 * h * 0.16) / 0.84;
    if (pictureCamera.top !== top || pictureCamera.right !== w) {
      Object.assign(pictureCamera, { left: -w, right: w, top, bottom: -h });
      pictureCamera.updateProjectionMatrix();
    }
  };
  const pictureView: View = {
    camera: pictureCamera,
    scene: pictureScene,
    background: '#ffffff',
    fitAspect: false,
    rect(width, height) {
      const r = pictureRect(width, height);
      if (r.w > 0 && r.h > 0) fit(r.w / r.h);
      return r;
    },
  };
  viewport.setViews([{ camera: viewport.camera, rect: spaceRect }, pictureView]);

  // Until the first valid model arrives (a URL may open on a degenerate case), only the axes show.
  const waiting = scene.children.filter((o) => o !== axes.object);
  for (const o of waiting) o.visible = false;
  pictureScene.visible = false;
  let started = false;

  let lang = ctx.lang;
  let lastModel: ProjectionModel | null = null;
  const setCaption = () => {
    const parallel = lastModel?.mode === 'parallel';
    // the caption of the picture part, at its top-right corner (page.ts's CSS; fit() leaves room for it)
    ctx.caption('picture', lastModel === null ? null : {
      className: 'projection-caption',
      text: lang === 'fr'
        ? parallel ? 'Image sur le plan z = 0' : 'Image sur le plan de projection'
        : parallel ? 'Picture on the plane z = 0' : 'Picture on the projection plane',
    });
    noVanishing.setText(lastModel && lastModel.picture && lastModel.picture.vanishing.length === 0 ? (lang === 'fr' ? 'aucun point de fuite' : 'no vanishing point') : '');
  };

  return {
    update(model, step) {
      if (!started) {
        started = true;
        for (const o of waiting) o.visible = true;
        pictureScene.visible = true;
      }
      lastModel = model;
      const persp = model.mode === 'perspective';
      const [x0, y0, z] = model.Po;
      const Po: Vec3 = [x0, y0, z];
      const Pd = model.Pd ?? Po; // a degenerate model never reaches the scene
      const { foot, Q } = model;

      // the plane z = d (z = 0 in parallel), centred on the axis
      plane.position.set(0, 0, Q[2]);
      planeLabel.setText(persp ? 'z = d' : 'z = 0');
      planeLabel.setPosition([-PLANE_HALF, -PLANE_HALF, Q[2] + 0.05]);

      probe.setPosition(Po);
      image.setPosition(Pd);
      footP.setPosition(foot);
      footQ.setPosition(Q);
      probeLabel.setPosition([Po[0] + 0.12, Po[1], Po[2] + 0.12]);
      imageLabel.setPosition([Pd[0] + 0.12, Pd[1], Pd[2] + 0.12]);
      pLabel.setPosition([foot[0] - 0.12, foot[1], foot[2]]);
      qLabel.setPosition([Q[0] - 0.12, Q[1], Q[2]]);
      for (const o of [footP, footQ, pLabel, qLabel]) o.setVisible(persp);
      big.object.visible = small.object.visible = persp;
      if (persp) {
        // Thalès: O, P, Pₒ and O, Q, Pd; the ray from O through Pd and Pₒ
        construction.set([[[0, 0, 0], Po], [[0, 0, 0], Pd], [foot, Po], [Q, Pd]]);
        big.set([0, 0, 0], foot, Po);
        small.set([0, 0, 0], Q, Pd);
      } else {
        // the ray through Pₒ parallel to k
        construction.set([[Po, Pd]]);
      }

      // the grid of cubes and its image in space; the vanishing points on the axes
      cubeGroup.visible = step === 0 || step >= STEP_THREE;
      const picture = model.picture!;
      imageGrid.set(picture.segments.map((s) => [s.from, s.to]), colorsOf(picture.segments));
      vanishing.forEach((v, k) => {
        const f = picture.vanishing.find((x) => x.axis === k);
        v.setVisible(f !== undefined);
        vanishingLabels[k]!.setVisible(f !== undefined);
        if (f) {
          v.setPosition(f.point);
          vanishingLabels[k]!.setPosition([f.point[0] + 0.15, f.point[1] + 0.15, f.point[2] + 0.15]);
        }
      });

      // the picture, normalised: centre of the bounding box at 0, its larger half-extent 1
      const us: number[] = [];
      const vs: number[] = [];
      for (const s of picture.segments) {
        us.push(s.uv[0], s.uv[2]);
        vs.push(s.uv[1], s.uv[3]);
      }
      for (const f of picture.vanishing) {
        us.push(f.uv[0]);
        vs.push(f.uv[1]);
      }
      const [u0, u1, v0, v1] = [Math.min(...us), Math.max(...us), Math.min(...vs), Math.max(...vs)];
      const scale = 1 / Math.max((u1 - u0) / 2, (v1 - v0) / 2, 1e-9);
      const cu = (u0 + u1) / 2, cv = (v0 + v1) / 2;
      const at = (u: number, v: number): Vec3 => [(u - cu) * scale, (v - cv) * scale, 0];
      half = [((u1 - u0) / 2) * scale, ((v1 - v0) / 2) * scale];
      pictureLines.set(picture.segments.map((s) => [at(s.uv[0], s.uv[1]), at(s.uv[2], s.uv[3])]), colorsOf(picture.segments));
      const towards = picture.segments.flatMap((s) => {
        const f = picture.vanishing.find((x) => x.axis === s.axis);
        if (!f) return [];
        const a = at(s.uv[0], s.uv[1]), b = at(s.uv[2], s.uv[3]), F = at(f.uv[0], f.uv[1]);
        const nearer = Math.hypot(a[0] - F[0], a[1] - F[1]) < Math.hypot(b[0] - F[0], b[1] - F[1]) ? a : b;
        return [{ a: nearer, b: F, axis: s.axis }];
      });
      convergence.set(towards.map((t) => [t.a, t.b]), colorsOf(towards));
      pictureMarks.forEach((m, k) => {
        const f = picture.vanishing.find((x) => x.axis === k);
        m.visible = f !== undefined;
        pictureLabels[k]!.setVisible(f !== undefined);
        if (f) {
          const p = at(f.uv[0], f.uv[1]);
          m.position.set(p[0], p[1], 0.01);
          // the name on the side of the point towards the middle of the picture, so it stays in view
          const [ax, ay] = [p[0] > 0 ? 1 : 0, p[1] > 0 ? 1 : 0];
          pictureLabels[k]!.object.center.set(ax, ay);
          pictureLabels[k]!.setPosition([p[0] + (ax ? -0.05 : 0.05), p[1] + (ay ? -0.05 : 0.05), 0.02]);
        }
      });
      noVanishing.setPosition([0, half[1] + 0.03, 0.02]);
      setCaption();
      ctx.requestRender();
    },
    setLang(l) {
      lang = l;
      setCaption();
      ctx.requestRender();
    },
    dispose() {
      ctx.caption('picture', null);
    },
  };
});
