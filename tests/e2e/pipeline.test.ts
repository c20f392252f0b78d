// The pipeline lesson in a real browser, what is its own (the page contract is lessons-contract.test.ts),
// in two page loads:
// - the pixel read back: the square marker three.js draws in the camera's picture sits where P_px
//   says (within a pixel), under conv=course and conv=opengl switched on the page, and P_px is the
//   same under the three conventions; a click on the house in the world view picks P there (a
//   point of the house), a drag orbits and does not;
// - conv= in the URL: conv=webgpu opens with M_P = perspectiveZO of the URL's frustum, a point
//   behind the camera is named by the status, and the typed pixel exercise, with decimal commas in
//   French, is right.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { cameraMatrix } from '../../src/math/camera';
import { toRows, translation } from '../../src/math/mat4';
import { perspectiveZO, pipeline } from '../../src/math/pipeline';
import { closeBrowser, entryForm, open } from './support';
import { dataValues, drawn, mainCanvas, sceneReady, settled } from './lesson-contract';
import { pixelDifference } from './pixels';

afterAll(closeBrowser);

const rad = Math.PI / 180;
const MARKER: readonly [number, number, number] = [0xc2, 0x18, 0x5b]; // scene.ts POINT
type Rect = { x: number; y: number; w: number; h: number };

/**
 * The canvas's pixels of the marker's colour (within 30, summed over the channels) and those of the
 * house (its lit walls and roof, #f2d7a6 shaded: light and warm), in canvas CSS px from its top-left
 * (pixel centres), decoded in the browser.
 */
async function canvasPixels(page: Page): Promise<{ marker: [number, number][]; house: [number, number][]; width: number; height: number }> {
  const canvas = mainCanvas(page);
  const box = (await canvas.boundingBox())!;
  const png = (await canvas.screenshot()).toString('base64');
  const found = await page.evaluate(async ([b64, [r0, g0, b0]]) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const { data, width } = ctx.getImageData(0, 0, c.width, c.height);
    const marker: [number, number][] = [], house: [number, number][] = [];
    for (let k = 0; k < data.length / 4; k++) {
      const [r, g, b] = [data[4 * k]!, data[4 * k + 1]!, data[4 * k + 2]!];
      const at: [number, number] = [(k % width) + 0.5, Math.floor(k / width) + 0.5];
      if (Math.abs(r - r0) + Math.abs(g - g0) + Math.abs(b - b0) < 30) marker.push(at);
      else if (r > 150 && g > 110 && r - b > 35 && r - g < 70) house.push(at);
    }
    return { marker, house, width };
  }, [png, MARKER] as const);
  const scale = box.width / found.width; // screenshot pixels to CSS pixels (1 at deviceScaleFactor 1)
  const css = (pts: [number, number][]) => pts.map(([x, y]) => [x * scale, y * scale] as [number, number]);
  return { marker: css(found.marker), house: css(found.house), width: box.width, height: box.height };
}

const centroid = (pts: readonly [number, number][]) => pts.reduce(([sx, sy], [x, y]) => [sx + x / pts.length, sy + y / pts.length], [0, 0]);

/** The picture's rectangle, from its caption (CSS px from the canvas's bottom-left, scene.ts). */
async function pictureRect(page: Page): Promise<Rect> {
  const [x, y, w, h] = (await page.getAttribute('[data-caption="picture"]', 'data-rect'))!.split(',').map(Number);
  return { x: x!, y: y!, w: w!, h: h! };
}

/** Where P_px says the marker is on the canvas (CSS px from its top-left), where it is drawn, and the house's pixels outside the picture (the world view's). */
async function markerAndPixel(page: Page, W: number, H: number) {
  await drawn(page);
  const px = (await dataValues(page, 'P_px')) as [number, number];
  const rect = await pictureRect(page);
  const { marker, house, height } = await canvasPixels(page);
  const top = height - rect.y - rect.h; // the picture's top edge, from the canvas's top
  const inPicture = ([x, y]: [number, number], margin = 0) => x >= rect.x - margin && x <= rect.x + rect.w + margin && y >= top - margin && y <= top + rect.h + margin;
  const drawnMarker = marker.filter((p) => inPicture(p));
  return {
    px, hits: drawnMarker.length,
    found: centroid(drawnMarker),
    expected: [rect.x + (px[0] * rect.w) / W, top + (px[1] * rect.h) / H] as const,
    // the world view's house: away from the picture and its caption
    worldHouse: house.filter((p) => !inPicture(p, 40)),
  };
}

/**
 * How far a point of the house's frame is from its surface, for a point in it or just off it: the
 * house is the convex solid 0 ≤ x, y ≤ 1, z ≥ 0 under the roof z ≤ 1.5 − |x − ½| (scene.ts), and the
 * distance to its boundary is the least distance to those planes.
 */
const offSurface = ([x, y, z]: readonly number[]): number => Math.abs(Math.min(x!, 1 - x!, y!, 1 - y!, z!, (1.5 - Math.abs(x! - 0.5) - z!) / Math.SQRT2));

describe('pipeline lesson: what is its own', () => {
  it('800×600: the marker three.js draws is on P_px within a pixel (course, then opengl switched on the page), P_px the same under the three conventions; a click on the house picks P there, a drag does not', async () => {
    const W = 640, H = 480;
    const { page, problems, close } = await open(`/lessons/pipeline/?lang=en&P=0.5,0.5,0.5&W=${W}&H=${H}`, { width: 800, height: 600 });
    await sceneReady(page);
    const pixels: [number, number][] = [];
    let last: Awaited<ReturnType<typeof markerAndPixel>> | null = null;
    for (const conv of ['course', 'opengl', 'webgpu'] as const) {
      if (conv !== 'course') {
        const before = await dataValues(page, 'MP');
        await page.locator(`input[name="conv"][value="${conv}"]`).check();
        await settled(page, () => dataValues(page, 'MP'), before);
      }
      expect(await page.inputValue('input[name="conv"]:checked')).toBe(conv);
      if (conv === 'webgpu') {
        pixels.push((await dataValues(page, 'P_px')) as [number, number]);
        continue;
      }
      const m = await markerAndPixel(page, W, H);
      // the marker: a 9 px square (scene.ts PIXEL_SPRITE), inside the picture
      expect(m.hits, `${conv}: marker pixels in the picture`).toBeGreaterThanOrEqual(49);
      expect(m.px[0] > 0 && m.px[0] < W && m.px[1] > 0 && m.px[1] < H, `${conv}: P inside the picture`).toBe(true);
      expect(Math.abs(m.found[0] - m.expected[0]), `${conv}: x, found ${m.found[0]}, P_px says ${m.expected[0]}`).toBeLessThanOrEqual(1);
      expect(Math.abs(m.found[1] - m.expected[1]), `${conv}: y, found ${m.found[1]}, P_px says ${m.expected[1]}`).toBeLessThanOrEqual(1);
      pixels.push(m.px);
      last = m;
    }
    for (const p of pixels.slice(1)) expect(p).toBeCloseToArray(pixels[0]!, 1e-9);

    // the world view: P is inside the house (its sphere hidden there); its pixels' centroid is on the house (a convex solid)
    const house = last!.worldHouse;
    expect(house.length, 'the house’s pixels in the world view').toBeGreaterThan(100);
    const [hx, hy] = centroid(house);
    const box = (await mainCanvas(page).boundingBox())!;
    const pOcs = async () => ((await dataValues(page, 'P_ocs')) as number[]).slice(0, 3);
    const before = await pOcs();
    expect(before).toEqual([0.5, 0.5, 0.5]);
    await page.mouse.click(box.x + hx, box.y + hy);
    const picked = await settled(page, pOcs, before);
    const [x, y, z] = picked as [number, number, number];
    expect(x >= 0 && x <= 1 && y >= 0 && y <= 1 && z >= 0 && z <= 1.5, `picked ${picked}: in the house’s box`).toBe(true);
    expect(offSurface(picked), `picked ${picked}: on the house’s surface`).toBeLessThanOrEqual(0.02);
    await page.waitForFunction((p) => new URLSearchParams(location.search).get('P') === p, picked.join(','));

    // a drag in the world view orbits it and picks nothing
    const still = await mainCanvas(page).screenshot();
    await page.mouse.move(box.x + hx, box.y + hy);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + hx + 6 * k, box.y + hy + 2 * k);
    await page.mouse.up();
    await drawn(page);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(await pixelDifference(page, still, await mainCanvas(page).screenshot()), 'the drag orbited the world view').toBeGreaterThan(0.005);
    expect(await pOcs()).toEqual(picked);
    expect(new URLSearchParams(new URL(page.url()).search).get('P')).toBe(picked.join(','));
    expect(problems).toEqual([]);
    await close();
  });

  it('French, conv=webgpu in the URL: M_P is perspectiveZO of the URL’s frustum; a point behind the camera is named and still has its pixel; the pixel typed with decimal commas is right', async () => {
    // the camera at ρ = 6, θ = 30°, φ = 60°, (4.5, 2.6, 3); the house moved past it: P at (5, 3, 4) in the world
    const s = { rho: 6, theta: 30, phi: 60, fovy: 70, near: 0.5, far: 30, W: 800, H: 600 };
    const query = `lang=fr&conv=webgpu&rho=${s.rho}&theta=${s.theta}&phi=${s.phi}&fovy=${s.fovy}&near=${s.near}&far=${s.far}&W=${s.W}&H=${s.H}&chain=T(4,2,3)&P=1,1,1`;
    const { page, problems, close } = await open(`/lessons/pipeline/?${query}`);
    expect(await page.inputValue('input[name="conv"]:checked')).toBe('webgpu');
    const frustum = { fovy: s.fovy * rad, aspect: s.W / s.H, near: s.near, far: s.far };
    expect(await dataValues(page, 'MP')).toBeCloseToArray(toRows(perspectiveZO(frustum)), 1e-12);
    const want = pipeline({ point: [1, 1, 1], object: translation(4, 2, 3), camera: cameraMatrix(s.rho, s.theta * rad, s.phi * rad), d: 1, frustum, width: s.W, height: s.H }, 'webgpu');
    expect(want.clip).toBe('behind');
    await expect.poll(() => page.locator('.status[role="status"]').textContent()).toMatch(/derrière la caméra/);
    // w < 0, and the division made all the same: the pixel the model gives (off the picture, flipped)
    expect(((await dataValues(page, 'P_clip')) as number[])[3]).toBeLessThan(0);
    expect(await dataValues(page, 'P_px')).toBeCloseToArray([...want.P_px!], 1e-9);

    // Exercise 4: the course's pixel of a camera-frame point, f_y = 90° (h = d), y down
    const form = await entryForm(page, 'pixel-by-hand');
    expect(await form.getAttribute('data-quantity')).toBe('P_px');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { d: number; x: number; y: number; z: number; W: number; H: number };
    expect(Object.keys(g).sort()).toEqual(['H', 'W', 'd', 'x', 'y', 'z']);
    // P_d = (d·x/z, d·y/z), the window of half-height d and half-width (W/H)·d to [−1, 1], then the viewport
    const nx = (g.d * g.x) / g.z / ((g.W / g.H) * g.d), ny = (g.d * g.y) / g.z / g.d;
    const answer = [((nx + 1) / 2) * g.W, ((1 - ny) / 2) * g.H];
    for (const [k, v] of answer.entries()) await form.locator(`input[name="e${k + 1}"]`).fill(v.toFixed(2).replace('.', ','));
    await form.locator('button[type="submit"]').click();
    await expect.poll(() => form.getAttribute('data-verdict')).toBe('right');
    expect(await form.locator('.exercise__feedback').textContent()).toMatch(/^Juste\u202f!/);
    expect(problems).toEqual([]);
    await close();
  });
});
