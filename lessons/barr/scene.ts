/**
 * The Barr lesson's 3D view: one canvas, two views side by side of the same deformed bar (stacked
 * when the canvas is taller than wide), seen by the same orbiting camera (src/three/viewport.ts splitRect):
 * - left (top), the bar shaded with its normals carried like tangent vectors, J n (wrong), with
 *   arrows of J n at a few vertices;
 * - right (bottom), the same positions shaded with N = det(J)·ᵗ[J⁻¹]·n = J̃ n (right), with arrows of N.
 * Both show the undeformed bar's edges in grey dashes, the probe P_def, and there the normal of each
 * view; at the Jacobian step, the columns of J at P_def (the images of i, j, k).
 * What the first two steps name would often be inside the deformed bar (the rest bar's edges lie
 * within a twisted bar; a column of J may point into it): at the first step the dashes are drawn
 * over the bar, and the columns are drawn twice, solid where they are in sight and faint over
 * the bar where it hides them.
 * The mesh lives here (in the worker): the model carries only the deformation as data, and
 * deformation.ts turns it into the same point map and Jacobian that compute used.
 */
import {
  BufferAttribute, BufferGeometry, Color, DirectionalLight, FrontSide, LineBasicMaterial, LineDashedMaterial, LineSegments, Mesh, MeshBasicMaterial,
  MeshStandardMaterial, type Object3D,
} from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import { AXIS_COLORS, createArrow, createGroundGrid, createLights, createPointMarker, type Arrow } from '../../src/three/helpers';
import { splitRect, type View } from '../../src/three/viewport';
import { transformVec3 } from '../../src/math/mat3';
import { add, normalize, scale } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import { APOTHEM, deformer, HEIGHT, SIDES, sideNormal } from './deformation';
import type { BarrModel } from './model';

const ACROSS = 6; // segments across each side face
const UP = 40; // segments up the height
const RINGS = 6; // rings of each cap
const PERIMETER = SIDES * ACROSS;
const NAIVE_COLOR = '#c2410c';
const RIGHT_COLOR = '#1d4ed8';
const FACE_COLORS = ['#f3e6c9', '#dcc59b'];
const CAP_COLOR = '#ece3cf';
const ARROW_LENGTH = 0.38;
const PROBE_ARROW = 0.75;
const STEP = { deform: 0, jacobian: 1, naive: 2, cofactor: 3 } as const;
// drawn after the bar, over it (depth test off)
const OVER = 10;

const CAPTIONS: Record<Lang, { naive: string; right: string }> = {
  fr: { naive: 'Faux : J n', right: 'Juste : N = J̃ n' },
  en: { naive: 'Wrong: J n', right: 'Right: N = J̃ n' },
};

/** The bar at rest: positions and normals per vertex (faces do not share vertices), colours, triangles, edge segments. */
function restBar() {
  const positions: number[] = [];
  const normals: number[] = [];
  const colors: number[] = [];
  const triangles: number[] = [];
  const edges: number[] = [];
  const circumradius = APOTHEM / Math.cos(Math.PI / SIDES);
  const corner = (k: number): Vec3 => {
    const a = ((k - 0.5) * 2 * Math.PI) / SIDES;
    return [circumradius * Math.cos(a), circumradius * Math.sin(a), 0];
  };
  // the point m of the octagon's perimeter, counterclockwise from the start of side 0
  const perimeter = (m: number): Vec3 => {
    const k = Math.floor(m / ACROSS) % SIDES, t = (m % ACROSS) / ACROSS;
    const a = corner(k), b = corner(k + 1);
    return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, 0];
  };
  const vertex = (p: Vec3, n: Vec3, c: Color): number => {
    positions.push(...p);
    normals.push(...n);
    colors.push(c.r, c.g, c.b);
    return positions.length / 3 - 1;
  };
  // sides: a grid per face, (u across counterclockwise, v up), so u × v points outwards
  const sideStart: number[] = [];
  for (let k = 0; k < SIDES; k++) {
    const n = sideNormal(k), c = new Color(FACE_COLORS[k % 2]!);
    sideStart.push(positions.length / 3);
    for (let v = 0; v <= UP; v++) {
      for (let u = 0; u <= ACROSS; u++) {
        const q = perimeter(k * ACROSS + u);
        vertex([q[0], q[1], (v / UP) * HEIGHT], n, c);
      }
    }
    const at = (u: number, v: number) => sideStart[k]! + v * (ACROSS + 1) + u;
    for (let v = 0; v < UP; v++) {
      for (let u = 0; u < ACROSS; u++) triangles.push(at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v), at(u + 1, v + 1), at(u, v + 1));
    }
    // the face's left edge, its rims, and a ring every quarter of the height
    for (let v = 0; v < UP; v++) edges.push(at(0, v), at(0, v + 1));
    for (const v of [0, UP / 4, UP / 2, (3 * UP) / 4, UP]) for (let u = 0; u < ACROSS; u++) edges.push(at(u, v), at(u + 1, v));
  }
  // caps: concentric octagons around the centre; counterclockwise seen from outside
  const capColor = new Color(CAP_COLOR);
  const topRings: number[] = [];
  for (const top of [true, false]) {
    const z = top ? HEIGHT : 0;
    const n: Vec3 = [0, 0, top ? 1 : -1];
    const centre = vertex([0, 0, z], n, capColor);
    const rings: number[] = [];
    for (let j = 1; j <= RINGS; j++) {
      rings.push(positions.length / 3);
      if (top) topRings.push(positions.length / 3);
      for (let m = 0; m < PERIMETER; m++) {
        const q = perimeter(m);
        vertex([(q[0] * j) / RINGS, (q[1] * j) / RINGS, z], n, capColor);
      }
    }
    const tri = (a: number, b: number, c: number) => (top ? triangles.push(a, b, c) : triangles.push(a, c, b));
    for (let m = 0; m < PERIMETER; m++) {
      const m1 = (m + 1) % PERIMETER;
      tri(centre, rings[0]! + m, rings[0]! + m1);
      for (let j = 0; j + 1 < RINGS; j++) {
        const a = rings[j]!, b = rings[j + 1]!;
        tri(a + m, b + m, b + m1);
        tri(a + m, b + m1, a + m1);
      }
    }
  }
  // a few vertices that carry normal arrows: on the sides facing the home camera (faces 7, 0, 6), near their
  // edges (where a twist tilts the true normal most) and on the middle line, at three heights; and on the top
  const arrowAt: number[] = [];
  for (const k of [7, 0, 6]) for (const u of [1, ACROSS / 2, ACROSS - 1]) for (const v of [8, 22, 34]) if (u !== ACROSS / 2 || v === 22) arrowAt.push(sideStart[k]! + v * (ACROSS + 1) + u);
  // on the top: the middles of faces 6, 7, 0 on the ring at two thirds of the way out, and one nearer the centre
  for (const m of [6 * ACROSS + ACROSS / 2, 7 * ACROSS + ACROSS / 2, ACROSS / 2]) arrowAt.push(topRings[RINGS - 3]! + m);
  arrowAt.push(topRings[1]! + 7 * ACROSS + ACROSS / 2);
  return {
    positions: new Float32Array(positions), normals: new Float32Array(normals), colors: new Float32Array(colors),
    triangles, edges, arrowAt,
  };
}

export const createScene = defineScene<BarrModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  viewport.setHome([3.55, -3.75, 2.85], [0.2, 0, 0.95]);

  const rest = restBar();
  const count = rest.positions.length / 3;
  const position = new BufferAttribute(new Float32Array(rest.positions), 3);
  const color = new BufferAttribute(rest.colors, 3);
  const naiveNormal = new BufferAttribute(new Float32Array(rest.normals), 3);
  const rightNormal = new BufferAttribute(new Float32Array(rest.normals), 3);
  // two geometries share the deformed positions; each has its own normals
  const geometryWith = (normal: BufferAttribute) => {
    const g = new BufferGeometry();
    g.setAttribute('position', position);
    g.setAttribute('normal', normal);
    g.setAttribute('color', color);
    g.setIndex(rest.triangles);
    return g;
  };
  const naiveGeometry = geometryWith(naiveNormal);
  const rightGeometry = geometryWith(rightNormal);
  const material = new MeshStandardMaterial({
    vertexColors: true, side: FrontSide, roughness: 0.42, metalness: 0.05, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  });
  const naiveMesh = new Mesh(naiveGeometry, material);
  const rightMesh = new Mesh(rightGeometry, material);
  const edgeGeometry = new BufferGeometry();
  edgeGeometry.setAttribute('position', position);
  edgeGeometry.setIndex(rest.edges);
  const edgeLines = new LineSegments(edgeGeometry, new LineBasicMaterial({ color: '#4a5568' }));
  // the rest bar's edges, dashed (a dashed line needs its segments' own vertices: no index)
  const ghostGeometry = new BufferGeometry();
  const ghostPositions = new Float32Array(rest.edges.length * 3);
  rest.edges.forEach((v, k) => ghostPositions.set(rest.positions.subarray(3 * v, 3 * v + 3), 3 * k));
  ghostGeometry.setAttribute('position', new BufferAttribute(ghostPositions, 3));
  const ghostMaterial = new LineDashedMaterial({ color: '#5f6b7d', dashSize: 0.07, gapSize: 0.045, transparent: true, opacity: 0.85 });
  const ghost = new LineSegments(ghostGeometry, ghostMaterial);
  ghost.computeLineDistances();
  ghost.renderOrder = OVER;

  const grid = createGroundGrid({ size: 6, divisions: 12 });
  const lights = createLights();
  // a low light from the camera's left: the side faces' shading then follows their normals closely
  const side = new DirectionalLight('#ffffff', 1.1);
  side.position.set(-2, -6, 1.5);
  lights.object.add(side);
  const probe = createPointMarker({ color: '#14213d', radius: 0.065 });
  const naiveArrows: Arrow[] = rest.arrowAt.map(() => createArrow([0, 0, 0], [0, 0, 1], NAIVE_COLOR, { radius: 0.012 }));
  const rightArrows: Arrow[] = rest.arrowAt.map(() => createArrow([0, 0, 0], [0, 0, 1], RIGHT_COLOR, { radius: 0.012 }));
  const probeNaive = createArrow([0, 0, 0], [0, 0, 1], NAIVE_COLOR, { radius: 0.022 });
  const probeRight = createArrow([0, 0, 0], [0, 0, 1], RIGHT_COLOR, { radius: 0.022 });
  const columns = AXIS_COLORS.map((c) => createArrow([0, 0, 0], [0, 0, 1], c, { radius: 0.014 }));
  // the same columns, faint and over the bar: what the bar hides of them stays in sight
  const columnsThrough = AXIS_COLORS.map((c) => {
    const arrow = createArrow([0, 0, 0], [0, 0, 1], c, { radius: 0.014 });
    arrow.object.traverse((o) => {
      if (o instanceof Mesh && o.material instanceof MeshBasicMaterial) {
        o.material.transparent = true;
        o.material.opacity = 0.55;
        o.material.depthTest = false;
        o.material.depthWrite = false;
        o.renderOrder = OVER;
      }
    });
    return arrow;
  });

  scene.add(naiveMesh, rightMesh, edgeLines, ghost);
  for (const o of [grid, lights, probe, probeNaive, probeRight, ...naiveArrows, ...rightArrows, ...columns, ...columnsThrough]) scene.add(o.object);

  const naiveOnly: Object3D[] = [naiveMesh, probeNaive.object, ...naiveArrows.map((a) => a.object)];
  const rightOnly: Object3D[] = [rightMesh, probeRight.object, ...rightArrows.map((a) => a.object)];
  // the halves side by side, or stacked when the canvas is taller than wide (splitRect; presenting
  // on a 4:3 screen): each caption on its half's top-left corner
  let lang = ctx.lang;
  let stacked = false;
  const showCaptions = () => {
    const more = stacked ? ' barr-caption--stacked' : '';
    ctx.caption('naive', { text: CAPTIONS[lang].naive, className: `barr-caption barr-caption--naive${more}` });
    ctx.caption('right', { text: CAPTIONS[lang].right, className: `barr-caption barr-caption--right${more}` });
  };
  const setLang = (next: Lang) => {
    lang = next;
    showCaptions();
  };
  setLang(ctx.lang);
  const [first, second] = [splitRect(0), splitRect(1)];
  const views: View[] = [
    {
      camera: viewport.camera,
      rect: (width, height) => {
        if (height > width !== stacked) {
          stacked = height > width;
          showCaptions();
        }
        return first(width, height);
      },
      hide: rightOnly,
    },
    { camera: viewport.camera, rect: second, hide: naiveOnly },
  ];
  viewport.setViews(views);

  const unit = (v: Vec3): Vec3 => normalize(v) ?? [0, 0, 0];
  const arrowIndex = new Map(rest.arrowAt.map((v, k) => [v, k]));

  return {
    update(model, step) {
      const d = deformer(model.deformation);
      const pos = position.array as Float32Array;
      const nn = naiveNormal.array as Float32Array;
      const rn = rightNormal.array as Float32Array;
      for (let i = 0; i < count; i++) {
        const p: Vec3 = [rest.positions[3 * i]!, rest.positions[3 * i + 1]!, rest.positions[3 * i + 2]!];
        const n: Vec3 = [rest.normals[3 * i]!, rest.normals[3 * i + 1]!, rest.normals[3 * i + 2]!];
        const q = d.point(p);
        const naive = unit(transformVec3(d.jacobian(p), n));
        const right = unit(transformVec3(d.cofactor(p), n));
        pos.set(q, 3 * i);
        nn.set(naive, 3 * i);
        rn.set(right, 3 * i);
        const k = arrowIndex.get(i);
        if (k !== undefined) {
          naiveArrows[k]!.update(q, add(q, scale(naive, ARROW_LENGTH)));
          rightArrows[k]!.update(q, add(q, scale(right, ARROW_LENGTH)));
        }
      }
      position.needsUpdate = true;
      naiveNormal.needsUpdate = true;
      rightNormal.needsUpdate = true;
      naiveGeometry.computeBoundingSphere();
      rightGeometry.computeBoundingSphere();
      edgeGeometry.computeBoundingSphere();

      probe.setPosition(model.Pdef);
      probeNaive.update(model.Pdef, add(model.Pdef, scale(unit(model.Jn), PROBE_ARROW)));
      probeRight.update(model.Pdef, add(model.Pdef, scale(unit(model.N), PROBE_ARROW)));
      // the columns of J: where the unit steps along i, j, k from P go (shortened to stay readable)
      columns.forEach((arrow, j) => {
        const c: Vec3 = [model.J[3 * j]!, model.J[3 * j + 1]!, model.J[3 * j + 2]!];
        const tip = add(model.Pdef, scale(c, 0.45));
        for (const a of [arrow, columnsThrough[j]!]) {
          a.update(model.Pdef, tip);
          a.setVisible(step === STEP.jacobian);
        }
      });
      // at the first step the rest bar is seen whole, over the deformed one; later only where it is in sight
      ghostMaterial.depthTest = step !== STEP.deform;
      ghostMaterial.opacity = step === STEP.deform ? 0.85 : 0.5;
      for (const a of naiveArrows) a.setVisible(step >= STEP.naive);
      for (const a of rightArrows) a.setVisible(step >= STEP.cofactor);
      probeNaive.setVisible(step >= STEP.naive);
      probeRight.setVisible(step >= STEP.cofactor);
      viewport.requestRender();
    },
    setLang,
    dispose() {
      ctx.caption('naive', null);
      ctx.caption('right', null);
    },
  };
});
