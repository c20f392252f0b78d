/**
 * The frames lesson's 3D view: the three frames drawn together — the world's i, j, k at the
 * origin, the object's U, V, N at O with a teapot placed by the matrix of columns U, V, N, O
 * (so a skewed or scaled frame distorts it, a left-handed one mirrors it), and the camera's
 * frame with its viewing pyramid — and the point P with its coordinates read as paths: along
 * i, j, k (grey), along U, V, N from O (the frame's colours), along the camera's axes from the
 * camera. Where the frame is not orthonormal the U, V, N path ends at a ghost P′ ≠ P.
 * P can be dragged (in the plane facing the view); the sliders do the same from the keyboard.
 */
import { DoubleSide, LineBasicMaterial, MeshBasicMaterial } from 'three';
import { defineScene } from '../../src/runtime/scene';
import {
  FRAME_COLORS, createArrow, createAxes, createFrameGizmo, createFrustum, createGroundGrid, createLabel, createLights,
  createPointMarker,
} from '../../src/three/helpers';
import { createTeapot } from '../../src/three/teapot';
import { setObjectMatrix } from '../../src/three/convert';
import { createPolyline, createSegments } from '../../src/three/segments';
import { enableDragging } from '../../src/three/drag';
import { add, scale } from '../../src/math/vec3';
import type { FramesModel } from './model';
import { homePose } from './view';

/** Colours of the camera's axes: other hues than the world's and the object's. */
const CAMERA_COLORS = ['#ad1457', '#558b2f', '#283593'] as const;
const POINT_COLOR = '#b8323f';
const PATH_GREY = '#5b6472';
/** First step at which each group appears (steps: wcs, ocs, matrix, coordinates, ccs, orthonormal, inverse, transpose). */
const FROM_STEP = { object: 1, objectPath: 3, camera: 4 } as const;
/** Below this distance P′ and P are one point (rounding only). */
const GHOST_MIN = 1e-6;

export const createScene = defineScene<FramesModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  const { width, height } = viewport.size();
  const home = homePose(height > 0 ? width / height : 1);
  viewport.setHome(home.position, home.target);

  const grid = createGroundGrid({ size: 7, divisions: 7 });
  const lights = createLights();
  const axes = createAxes({ length: 1.5 });
  const wcsLabel = createLabel('WCS', { height: 0.3, anchor: [1, 1] });
  wcsLabel.setPosition([-0.1, -0.1, -0.05]);

  // small and see-through, so that the frame's arrows stay visible through it
  const teapot = createTeapot(0.55, { onGround: true, segments: 5 });
  teapot.object.material.side = DoubleSide; // a mirrored frame turns the faces inside out
  teapot.object.material.transparent = true;
  teapot.object.material.opacity = 0.7;
  teapot.object.material.depthWrite = false;
  const objectFrame = createFrameGizmo({ length: 1, radius: 0.022, labelHeight: 0.32 });
  const ocsLabel = createLabel('OCS', { height: 0.3, anchor: [1, 1] });

  const cameraFrame = createFrameGizmo({ labels: ['Uc', 'Vc', 'Nc'], colors: CAMERA_COLORS, radius: 0.018, labelHeight: 0.28 });
  const frustum = createFrustum({ bodySize: 0.25 });
  const ccsLabel = createLabel('CCS', { height: 0.3, anchor: [0, 0] });

  const pMarker = createPointMarker({ color: POINT_COLOR, radius: 0.1 });
  const pLabel = createLabel('P', { color: POINT_COLOR, height: 0.34, anchor: [0, 0] });
  const worldPath = createPolyline(4, new LineBasicMaterial({ color: PATH_GREY, transparent: true, opacity: 0.8 }));
  const objectPath = FRAME_COLORS.map((c) => createArrow([0, 0, 0], [1, 0, 0], c, { radius: 0.014, headLength: 0.12 }));
  const cameraPath = createPolyline(4, new LineBasicMaterial({ color: CAMERA_COLORS[2], transparent: true, opacity: 0.55 }));

  const ghost = createPointMarker({ color: POINT_COLOR, radius: 0.09 });
  const ghostMaterial = ghost.object.material as MeshBasicMaterial;
  ghostMaterial.transparent = true;
  ghostMaterial.opacity = 0.45;
  const ghostLabel = createLabel('P′', { color: POINT_COLOR, height: 0.32, anchor: [0, 1] });
  const ghostGap = createSegments(1, new LineBasicMaterial({ color: POINT_COLOR, transparent: true, opacity: 0.7 }));

  const objectGroup = [teapot.object, objectFrame.object, ocsLabel.object];
  const objectPathGroup = [...objectPath.map((a) => a.object)];
  const ghostGroup = [ghost.object, ghostLabel.object, ghostGap.object];
  const cameraGroup = [cameraFrame.object, frustum.object, ccsLabel.object, cameraPath.object];
  for (const o of [grid, lights, axes, wcsLabel, pMarker, pLabel, worldPath]) scene.add(o.object);
  for (const o of [...objectGroup, ...objectPathGroup, ...ghostGroup, ...cameraGroup]) scene.add(o);

  let current: FramesModel | null = null;
  const dragging = enableDragging(viewport, [
    {
      object: pMarker.object,
      position: () => current?.pWorld ?? [0, 0, 0],
      onDrag: (p) => ctx.setParams({ p }),
    },
  ]);

  return {
    update(m, step) {
      current = m;
      const P = m.pWorld;
      pMarker.setPosition(P);
      pLabel.setPosition(add(P, [0.08, 0.08, 0.1]));
      worldPath.set([[0, 0, 0], [P[0], 0, 0], [P[0], P[1], 0], P]);

      setObjectMatrix(teapot.object, m.F);
      objectFrame.setFrame(m.U, m.V, m.N, m.origin);
      ocsLabel.setPosition(add(m.origin, [-0.1, -0.1, -0.05]));
      const [u, v] = m.pObject;
      const A = add(m.origin, scale(m.U, u));
      const B = add(A, scale(m.V, v));
      objectPath[0]!.update(m.origin, A);
      objectPath[1]!.update(A, B);
      objectPath[2]!.update(B, m.pBack);

      const showGhost = step >= FROM_STEP.objectPath && m.backError > GHOST_MIN;
      ghost.setPosition(m.pBack);
      ghostLabel.setPosition(add(m.pBack, [0.08, 0.08, -0.1]));
      ghostGap.set([[m.pBack, P]]);

      const cam = m.camera;
      cameraFrame.setFrame(cam.U, cam.V, cam.N, cam.position);
      frustum.setFromCamera(cam.position, cam.U, cam.V, cam.N, (40 * Math.PI) / 180, 4 / 3, 0.3, 1.1);
      ccsLabel.setPosition(add(cam.position, [0.15, 0.15, 0.2]));
      const [uc, vc] = m.pCamera;
      const Ac = add(cam.position, scale(cam.U, uc));
      const Bc = add(Ac, scale(cam.V, vc));
      cameraPath.set([cam.position, Ac, Bc, P]);

      for (const o of objectGroup) o.visible = step >= FROM_STEP.object;
      for (const o of objectPathGroup) o.visible = step >= FROM_STEP.objectPath;
      for (const o of ghostGroup) o.visible = showGhost;
      for (const o of cameraGroup) o.visible = step >= FROM_STEP.camera;
      // setFrame / update hide a zero vector's arrow themselves; a group hidden by the step stays hidden
      objectPath.forEach((a) => a.setVisible(step >= FROM_STEP.objectPath));
      frustum.setVisible(step >= FROM_STEP.camera);
    },
    dispose() {
      dragging.dispose();
      for (const h of [worldPath, cameraPath, ghostGap]) h.dispose();
    },
  };
});
