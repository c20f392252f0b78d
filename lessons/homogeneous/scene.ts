/**
 * The homogeneous lesson's 3D view: the world axes and ground, the starting house (light grey
 * outline), the house under M (in colour), the ghost of the other order of two factors
 * (transparent orange), the probe point P and its image P′. At the first step the house is
 * also drawn after each factor (M1, M2·M1, …); at the blocks step the house turns see-through
 * and the images of O and of i, j, k are drawn (T and the columns of R).
 * Every vertex is moved on the CPU with src/math's transformPoint, the divide by w' included,
 * so what is drawn is exactly M·P for each corner, projective part and all.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Group, LineBasicMaterial, Mesh, MeshStandardMaterial, Color } from 'three';
import { defineScene } from '../../src/runtime/scene';
import { createArrow, createAxes, createFrameGizmo, createGroundGrid, createLabel, createLights, createPointMarker } from '../../src/three/helpers';
import { createSegments, type Segment } from '../../src/three/segments';
import { transformPoint } from '../../src/math/mat4';
import type { Mat4, Vec3 } from '../../src/math/types';
import { edges, faces, oneSign, RIDGE_END, wOver, type Face } from './house';
import type { HomogeneousModel } from './model';

const PART_COLORS: Record<Face['part'], string> = { wall: '#f4e3c1', roof: '#b8323f', door: '#5b3a1e', chimney: '#7a5c48', floor: '#c9b99b' };
const GHOST = '#e07b00';
const STAGE = '#5a6b85';
const STEP = { chain: 0, order: 3, blocks: 5 } as const;

interface HouseStyle {
  readonly faces: boolean;
  readonly edgeColor: string;
  readonly opacity?: number;
  readonly faceColor?: string;
}

interface House {
  readonly object: Group;
  /** Draw the house under M; false (and hidden) when M sends part of it through infinity. */
  set(M: Mat4): boolean;
  setOpacity(opacity: number): void;
}

/** The house as triangles (fans of its convex faces) and outline segments, moved by M on the CPU. */
function createHouse(style: HouseStyle): House {
  const triangles: Vec3[] = [];
  const colors: number[] = [];
  for (const f of faces) {
    const c = new Color(style.faceColor ?? PART_COLORS[f.part]);
    for (let k = 1; k + 1 < f.corners.length; k++) {
      for (const p of [f.corners[0]!, f.corners[k]!, f.corners[k + 1]!]) {
        triangles.push(p);
        colors.push(c.r, c.g, c.b);
      }
    }
  }
  const group = new Group();
  const facePositions = new Float32Array(triangles.length * 3);
  const faceGeometry = new BufferGeometry();
  faceGeometry.setAttribute('position', new BufferAttribute(facePositions, 3));
  faceGeometry.setAttribute('color', new BufferAttribute(new Float32Array(colors), 3));
  const transparent = (style.opacity ?? 1) < 1;
  const faceMaterial = new MeshStandardMaterial({
    vertexColors: true, side: DoubleSide, roughness: 0.8, metalness: 0, transparent, opacity: style.opacity ?? 1, depthWrite: !transparent,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  });
  const mesh = new Mesh(faceGeometry, faceMaterial);
  mesh.visible = style.faces;
  const edgeMaterial = new LineBasicMaterial({ color: style.edgeColor, transparent, opacity: transparent ? Math.min(1, (style.opacity ?? 1) * 2.5) : 1 });
  const outline = createSegments(edges.length, edgeMaterial);
  group.add(mesh, outline.object);

  const fill = (points: readonly Vec3[], out: Float32Array, M: Mat4): boolean => {
    for (let k = 0; k < points.length; k++) {
      const q = transformPoint(M, points[k]!);
      if (!q) return false;
      out[3 * k] = q[0];
      out[3 * k + 1] = q[1];
      out[3 * k + 2] = q[2];
    }
    return true;
  };
  /** The edges under M, or null when a corner has no image. */
  const movedEdges = (M: Mat4): Segment[] | null => {
    const out: Segment[] = [];
    for (const [a, b] of edges) {
      const p = transformPoint(M, a), q = transformPoint(M, b);
      if (!p || !q) return null;
      out.push([p, q]);
    }
    return out;
  };
  return {
    object: group,
    set(M) {
      const moved = oneSign(wOver(M)) && fill(triangles, facePositions, M) ? movedEdges(M) : null;
      group.visible = moved !== null;
      if (!moved) return false;
      faceGeometry.attributes.position!.needsUpdate = true;
      faceGeometry.computeVertexNormals();
      faceGeometry.computeBoundingSphere();
      outline.set(moved);
      return true;
    },
    setOpacity(opacity) {
      const see = opacity < 1;
      if (faceMaterial.transparent !== see) {
        faceMaterial.transparent = see;
        faceMaterial.depthWrite = !see;
        faceMaterial.needsUpdate = true;
      }
      faceMaterial.opacity = opacity;
      edgeMaterial.opacity = Math.min(1, opacity * 2.5);
    },
  };
}

export const createScene = defineScene<HomogeneousModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  viewport.setHome([4.6, -6.4, 4.4], [0.9, 0.6, 0.9]);

  // the house often stands in front of i's tip: the axis names are drawn over it
  const axes = createAxes({ length: 2, labelsOnTop: true });
  const grid = createGroundGrid({ size: 12, divisions: 12 });
  const lights = createLights();
  const original = createHouse({ faces: false, edgeColor: '#8d99ab' });
  original.set(new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]));
  const house = createHouse({ faces: true, edgeColor: '#14213d' });
  const ghost = createHouse({ faces: true, edgeColor: GHOST, faceColor: GHOST, opacity: 0.22 });
  const stages = Array.from({ length: 4 }, () => createHouse({ faces: false, edgeColor: STAGE }));
  const stageLabels = stages.map(() => createLabel('', { color: STAGE, height: 0.32 }));

  const pMarker = createPointMarker({ color: '#14213d', radius: 0.06 });
  const pLabel = createLabel('P', { color: '#14213d', height: 0.36, anchor: [0, 0] });
  const ppMarker = createPointMarker({ color: '#b8323f', radius: 0.08 });
  const ppLabel = createLabel('P′', { color: '#b8323f', height: 0.4, anchor: [0, 0] });
  const ghostMarker = createPointMarker({ color: GHOST, radius: 0.06 });

  // The images of O and of i, j, k: T and the columns of R (the blocks step).
  const tArrow = createArrow([0, 0, 0], [1, 0, 0], '#15803d', { radius: 0.03 });
  const tLabel = createLabel('T', { color: '#15803d', height: 0.4, anchor: [0, 0] });
  const rFrame = createFrameGizmo({ length: 1, labels: ['R·i', 'R·j', 'R·k'], colors: ['#1d4ed8', '#1d4ed8', '#1d4ed8'] });

  for (const o of [axes, grid, lights, pMarker, ppMarker, ghostMarker, tArrow, rFrame]) scene.add(o.object);
  for (const o of [original, house, ghost, ...stages]) scene.add(o.object);
  for (const l of [pLabel, ppLabel, tLabel, ...stageLabels]) scene.add(l.object);

  const lift = (p: Vec3, dz = 0.15): Vec3 => [p[0], p[1], p[2] + dz];

  return {
    update(model, step) {
      house.set(model.M);
      // the ghost: the other order of the chosen pair (not drawn when the two orders agree)
      const showGhost = model.ghost !== null && !model.ghost.same && model.ghost.drawable && ghost.set(model.ghost.M);
      ghost.object.visible = showGhost;
      ghost.setOpacity(step === STEP.order ? 0.4 : 0.22);
      const gp = model.ghost && !model.ghost.same ? transformPoint(model.ghost.M, [model.P[0], model.P[1], model.P[2]]) : null;
      ghostMarker.setVisible(showGhost && gp !== null);
      if (gp) ghostMarker.setPosition(gp);

      // after each factor, at the first step (the last stage is the house itself)
      stages.forEach((s, k) => {
        const M = model.stages[k];
        const on = step === STEP.chain && M !== undefined && k < model.stages.length - 1 && s.set(M);
        s.object.visible = on;
        const label = stageLabels[k]!;
        label.setVisible(on);
        if (on) {
          const at = transformPoint(M!, [RIDGE_END[0], RIDGE_END[1], RIDGE_END[2] + 0.45]);
          if (at) label.setPosition(at);
          label.setText(String(k + 1));
        }
      });

      const P: Vec3 = [model.P[0], model.P[1], model.P[2]];
      pMarker.setPosition(P);
      pLabel.setPosition(lift(P));
      const point = model.point;
      ppMarker.setVisible(point !== null);
      ppLabel.setVisible(point !== null);
      if (point) {
        ppMarker.setPosition(point);
        ppLabel.setPosition(lift(point));
      }

      const blocks = step === STEP.blocks && model.affine;
      // at the blocks step the house lets T and the columns of R show through
      house.setOpacity(blocks ? 0.55 : 1);
      const { R, T } = model.blocks;
      tArrow.setVisible(blocks);
      tLabel.setVisible(blocks);
      rFrame.setVisible(blocks);
      if (blocks) {
        tArrow.update([0, 0, 0], T);
        tLabel.setPosition([T[0] / 2, T[1] / 2, T[2] / 2 + 0.15]);
        rFrame.setFrame([R[0]!, R[1]!, R[2]!], [R[3]!, R[4]!, R[5]!], [R[6]!, R[7]!, R[8]!], T);
      }
    },
  };
});
