/**
 * The coordinates lesson's 3D view (z up, as on the slides): the world axes i, j, k; the point P
 * (draggable) with its Cartesian construction (dashed lines to its foot H on Oxy and to the
 * axes), its spherical one (the segment OP = ρ, the angle θ in Oxy from i, the angle φ from k,
 * both as arcs) and its cylindrical one (r = OH, z = HP, the same θ); and beside them a triad
 * (i′, j′, k′) — the world's with one axis possibly flipped — with the right-hand rule drawn:
 * the curl from i′ to j′ and the thumb i′ ∧ j′, along k′ for a direct triad, against it otherwise.
 * Steps add the constructions one by one: triads, then Cartesian, spherical, cylindrical.
 */
import { LineDashedMaterial } from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import { createArc, createArrow, createAxes, createFrameGizmo, createGroundGrid, createLabel, createPointMarker } from '../../src/three/helpers';
import { createSegments } from '../../src/three/segments';
import { enableDragging } from '../../src/three/drag';
import { add, cross, length, normalize, scale } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import type { CoordinatesModel } from './model';

const COLORS = {
  point: '#b8323f',
  rho: '#6a1b9a', // ρ and φ (spherical)
  theta: '#e65100', // θ (both forms)
  cyl: '#00838f', // r and z (cylindrical)
  dashed: '#3d4657',
  thumb: '#14213d',
  direct: '#2f855a',
  indirect: '#b8323f',
};

/** Where the triad stands: beside the point's figure, on the ground. */
const TRIAD_ORIGIN: Vec3 = [0.8, -3.9, 0];
const TRIAD_LENGTH = 1.5;
const CURL_RADIUS = 0.95;

const handText = (h: 'direct' | 'indirect', lang: Lang) => (lang === 'fr' ? (h === 'direct' ? 'trièdre direct' : 'trièdre indirect') : h === 'direct' ? 'direct triad' : 'indirect triad');

export const createScene = defineScene<CoordinatesModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  // Seen from the front right (i towards the viewer, j to the right); further back on a narrow
  // (phone) canvas, whose horizontal field of view is smaller, so the triad stays in the picture.
  const { width, height } = viewport.size();
  const back = width > 0 && height > 0 && width / height < 1.2 ? 1.15 : 1;
  const target: Vec3 = [0.4, -1.35, 1.1];
  viewport.setHome(add(target, scale([9.2, 0.9, 4.5], back)), target);

  const axes = createAxes({ length: 3.2 });
  const grid = createGroundGrid({ size: 10, divisions: 10 });
  const marker = createPointMarker({ color: COLORS.point, radius: 0.14 });
  const footMarker = createPointMarker({ color: COLORS.dashed, radius: 0.06 });
  const pLabel = createLabel('P', { color: COLORS.point, anchor: [0, 0], italic: true, height: 0.45 });
  const hLabel = createLabel('H', { color: COLORS.dashed, anchor: [0, 1], italic: true, height: 0.36 });

  const dashes = createSegments(4, new LineDashedMaterial({ color: COLORS.dashed, dashSize: 0.14, gapSize: 0.1 }));
  // where the dashed lines meet the axes: the coordinates x, y, z
  const ticks = (['x', 'y', 'z'] as const).map((name) => createLabel(name, { color: COLORS.dashed, italic: true, height: 0.36 }));
  const rhoArrow = createArrow([0, 0, 0], [1, 0, 0], COLORS.rho, { radius: 0.022 });
  const rArrow = createArrow([0, 0, 0], [1, 0, 0], COLORS.cyl, { radius: 0.022 });
  const zArrow = createArrow([0, 0, 0], [0, 0, 1], COLORS.cyl, { radius: 0.022 });
  const thetaArc = createArc([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], COLORS.theta);
  const phiArc = createArc([0, 0, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0], COLORS.rho);
  const thetaLabel = createLabel('θ', { color: COLORS.theta, italic: true, height: 0.42 });
  const phiLabel = createLabel('φ', { color: COLORS.rho, italic: true, height: 0.42 });
  const rhoLabel = createLabel('ρ', { color: COLORS.rho, italic: true, height: 0.42 });
  const rLabel = createLabel('r', { color: COLORS.cyl, italic: true, height: 0.42 });
  const zLabel = createLabel('z', { color: COLORS.cyl, italic: true, height: 0.42 });

  const triad = createFrameGizmo({ labels: ['i′', 'j′', 'k′'], length: TRIAD_LENGTH, colors: ['#c62828', '#2e7d32', '#1565c0'], radius: 0.03 });
  const curl = createArc(TRIAD_ORIGIN, add(TRIAD_ORIGIN, [CURL_RADIUS, 0, 0]), add(TRIAD_ORIGIN, [0, CURL_RADIUS, 0]), [0, 0, 1], COLORS.thumb, { headLength: 0.3 });
  const thumb = createArrow(TRIAD_ORIGIN, add(TRIAD_ORIGIN, [0, 0, 2]), COLORS.thumb, { radius: 0.014 });
  const thumbLabel = createLabel('i′∧j′', { color: COLORS.thumb, height: 0.34, anchor: [0, 0.5] });
  // "direct" on green, "indirect" on red: the box colour is part of a label's texture, so one label each
  const handLabels = {
    direct: createLabel(handText('direct', ctx.lang), { color: '#ffffff', background: COLORS.direct, halo: null, height: 0.36 }),
    indirect: createLabel(handText('indirect', ctx.lang), { color: '#ffffff', background: COLORS.indirect, halo: null, height: 0.36 }),
  };

  const spherical = [rhoArrow, phiArc, rhoLabel, phiLabel];
  const cylindrical = [rArrow, zArrow, rLabel, zLabel];
  const thetaParts = [thetaArc, thetaLabel];
  for (const o of [axes, grid, marker, footMarker, pLabel, hLabel, dashes, ...ticks, ...spherical, ...cylindrical, ...thetaParts, triad, curl, thumb, thumbLabel, handLabels.direct, handLabels.indirect]) scene.add(o.object);

  let current: CoordinatesModel | null = null;

  // Dragging P: on the plane facing the camera through P; the kit clamps it to the box and snaps it.
  const dragging = enableDragging(viewport, [
    { object: marker.object, position: () => current?.p ?? [0, 0, 0], onDrag: (p) => ctx.setParams({ p }) },
  ]);

  const drawPoint = (m: CoordinatesModel, step: number) => {
    const { p, foot } = m;
    const { rho, theta, phi } = m.spherical;
    const r = m.cylindrical.r;
    marker.setPosition(p);
    pLabel.setPosition(add(p, [0.12, 0.12, 0.12]));
    footMarker.setPosition(foot);
    hLabel.setPosition(add(foot, [0.1, 0.1, -0.05]));
    const showFoot = step >= 1 && r > 0 && p[2] !== 0;
    footMarker.setVisible(showFoot || (step >= 3 && r > 0));
    hLabel.setVisible(showFoot || (step >= 3 && r > 0));

    // Cartesian: P to H, H to the x and y axes, P to the z axis.
    dashes.set([
      [p, foot],
      [foot, [p[0], 0, 0]],
      [foot, [0, p[1], 0]],
      [p, [0, 0, p[2]]],
    ]);
    dashes.setVisible(step >= 1);
    const tickAt: Vec3[] = [[p[0], -0.3, 0], [0.3, p[1], -0.2], [0, -0.3, p[2]]];
    ticks.forEach((t, k) => {
      t.setPosition(tickAt[k]!);
      t.setVisible(step >= 1 && p[k] !== 0);
    });

    // Spherical: OP and φ from k to OP, in the plane of k and OP (undefined on the z axis).
    rhoArrow.update([0, 0, 0], p);
    const phiRadius = Math.min(1.1, 0.45 * rho);
    const dir = normalize(p);
    const phiNormal = cross([0, 0, 1], p);
    if (dir && length(phiNormal) > 0) phiArc.update([0, 0, 0], [0, 0, phiRadius], scale(dir, phiRadius), phiNormal, phi);
    else phiArc.update([0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]); // hidden: no arc from k to itself
    const halfPhi = phi / 2;
    const horizontal: Vec3 = r > 0 ? [Math.cos(theta), Math.sin(theta), 0] : [1, 0, 0];
    phiLabel.setPosition(scale(add(scale(horizontal, Math.sin(halfPhi)), [0, 0, Math.cos(halfPhi)]), phiRadius + 0.3));
    rhoLabel.setPosition(add(scale(p, 0.55), [0, 0, 0.25]));
    const showSpherical = step >= 2 && rho > 0;
    rhoArrow.setVisible(showSpherical);
    rhoLabel.setVisible(showSpherical);
    phiArc.setVisible(showSpherical && r > 0);
    phiLabel.setVisible(showSpherical && r > 0);

    // θ: in Oxy, from i to OH (undefined on the z axis), signed the short way.
    const thetaRadius = Math.min(1.3, Math.max(0.5, 0.5 * r));
    thetaArc.update([0, 0, 0], [thetaRadius, 0, 0], [thetaRadius * Math.cos(theta), thetaRadius * Math.sin(theta), 0], [0, 0, 1], theta);
    thetaLabel.setPosition([(thetaRadius + 0.3) * Math.cos(theta / 2), (thetaRadius + 0.3) * Math.sin(theta / 2), 0.05]);
    const showTheta = step >= 2 && r > 0 && Math.abs(theta) > 1e-9;
    thetaArc.setVisible(showTheta);
    thetaLabel.setVisible(showTheta);

    // Cylindrical: r = OH in Oxy, z = HP along k.
    rArrow.update([0, 0, 0], foot);
    zArrow.update(foot, p);
    rLabel.setPosition(add(scale(foot, 0.72), [0, 0, -0.22]));
    zLabel.setPosition(add(foot, [0.2, 0.2, p[2] / 2]));
    const showCyl = step >= 3;
    rArrow.setVisible(showCyl && r > 0);
    rLabel.setVisible(showCyl && r > 0);
    zArrow.setVisible(showCyl && p[2] !== 0);
    zLabel.setVisible(showCyl && p[2] !== 0);
  };

  const drawTriad = (m: CoordinatesModel) => {
    const { i, j, k } = m.triad;
    triad.setFrame(i, j, k, TRIAD_ORIGIN);
    // The right-hand rule: fingers curl from i′ to j′; the thumb gives i′ ∧ j′.
    const n = cross(i, j);
    curl.update(TRIAD_ORIGIN, add(TRIAD_ORIGIN, scale(i, CURL_RADIUS)), add(TRIAD_ORIGIN, scale(j, CURL_RADIUS)), n, Math.PI / 2);
    // the thumb rises from inside the curl, beside k′ (not through its label)
    const base = add(TRIAD_ORIGIN, scale(add(i, j), 0.25));
    const tip = add(base, scale(n, TRIAD_LENGTH * 1.3));
    thumb.update(base, tip);
    thumbLabel.setPosition(add(tip, [0, 0.2, 0]));
    for (const h of ['direct', 'indirect'] as const) {
      handLabels[h].setPosition(add(TRIAD_ORIGIN, [0, 0, TRIAD_LENGTH * 1.3 + 0.9]));
      handLabels[h].setVisible(m.handedness === h);
    }
  };

  return {
    update(model, step) {
      current = model;
      drawPoint(model, step);
      drawTriad(model);
    },
    setLang(l) {
      for (const h of ['direct', 'indirect'] as const) handLabels[h].setText(handText(h, l));
    },
    dispose() {
      dragging.dispose();
    },
  };
});
