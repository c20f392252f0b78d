// The Barr lesson in a real browser: its own checks (the page contract is lessons-contract.test.ts): its control and URL against src/math; the
// deformation choice changes J, a URL restores the state, a taper with r(z) = 0 is announced and
// the picture stays, both halves of the view are drawn (and differ: J n against N), what the first
// two steps name is in sight (the rest bar over the deformed one, the columns of J), each
// deformation’s own amount slider (dragged and keyed to 0.5), presenting (each step’s own panels,
// each caption on its half, the halves stacked on a 4:3 screen).
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import lesson from '../../lessons/barr/lesson';
import { deformer } from '../../lessons/barr/deformation';
import { toRows3 } from '../../src/math/mat3';
import type { Vec3 } from '../../src/math/types';
import { LABEL_INK } from '../../src/three/colors';
import { addTestStyle, closeBrowser, open, screenshot } from './support';
import { pixelDifference, pixelStats } from './pixels';
import { dataValues, drawn, lessonValues, mainCanvas as canvas, sceneReady, settled } from './lesson-contract';

afterAll(closeBrowser);

const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[][];
/** A scalar panel's one number (its data-values is a one-element array). */
const scalar = async (page: Page, name: string) => ((await dataValues(page, name)) as number[])[0]!;
const J = (kind: 'scale' | 'taper' | 'twist' | 'bend', profile: 'linear' | 'quadratic' | 'sine', amount: number, P: Vec3) =>
  toRows3(deformer({ kind, profile, amount }).jacobian(P));
const PROBE: Vec3 = [0.15, -0.5, 1];

lessonValues({
  slug: 'barr',
  control: { name: 'amountTwist', value: '120' },
  changes: { matrix: 'J', expected: J('twist', 'linear', 120, PROBE) },
  restore: {
    query: 'deformation=bend&profile=sine&amount=30&probe=0,0.5,1&lang=fr&step=4',
    inputs: { amountBend: '30', 'probe-x': '0', 'probe-y': '0.5', 'probe-z': '1' },
    matrix: { name: 'J', expected: J('bend', 'sine', 30, [0, 0.5, 1]) },
  },
});

/** Show step k (from 0) and wait until the view has drawn it. */
async function goToStep(page: Page, k: number): Promise<void> {
  await page.locator(`.steps__dot[data-step="${k}"]`).click();
  await expect.poll(() => page.locator(`.steps__dot[data-step="${k}"]`).getAttribute('aria-current')).toBe('step');
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await drawn(page);
  // a step changes the scene, not the revision: give the view a few frames to draw it
  await page.evaluate(() => new Promise((r) => { let n = 0; const f = () => (++n >= 6 ? r(null) : requestAnimationFrame(f)); requestAnimationFrame(f); }));
}

const hex = (c: string): [number, number, number] => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16)) as [number, number, number];

/**
 * Two screenshots of the canvas compared away from the probe: the share of pixels that differ
 * (by more than 40 over the channels) farther than `radius` px from every pixel of the probe's
 * colour in either picture, and the number of green pixels in each (green above red and blue by
 * more than 25: J j's arrow, solid or drawn faintly over the bar; the view has no other green).
 */
async function compareAwayFromProbe(page: Page, a: Buffer, b: Buffer, radius: number): Promise<{ share: number; greenA: number; greenB: number }> {
  return page.evaluate(async ([ba, bb, r, ink]) => {
    const read = async (b64: string) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(img, 0, 0);
      return ctx.getImageData(0, 0, c.width, c.height);
    };
    const [A, B] = [await read(ba), await read(bb)];
    const { width, height } = A;
    const near = (d: Uint8ClampedArray, k: number, [r0, g0, b0]: readonly number[], tol: number) =>
      Math.abs(d[4 * k]! - r0!) + Math.abs(d[4 * k + 1]! - g0!) + Math.abs(d[4 * k + 2]! - b0!) < tol;
    const probe: [number, number][] = [];
    for (let k = 0; k < width * height; k++) if (near(A.data, k, ink, 40) || near(B.data, k, ink, 40)) probe.push([k % width, Math.floor(k / width)]);
    const masked = new Uint8Array(width * height);
    for (const [x0, y0] of probe) {
      for (let y = Math.max(0, y0 - r); y < Math.min(height, y0 + r); y++) for (let x = Math.max(0, x0 - r); x < Math.min(width, x0 + r); x++) masked[y * width + x] = 1;
    }
    const green = (d: Uint8ClampedArray, k: number) => d[4 * k + 1]! - Math.max(d[4 * k]!, d[4 * k + 2]!) > 25;
    let kept = 0, differ = 0, greenA = 0, greenB = 0;
    for (let k = 0; k < width * height; k++) {
      if (green(A.data, k)) greenA++;
      if (green(B.data, k)) greenB++;
      if (masked[k]) continue;
      kept++;
      const d = Math.abs(A.data[4 * k]! - B.data[4 * k]!) + Math.abs(A.data[4 * k + 1]! - B.data[4 * k + 1]!) + Math.abs(A.data[4 * k + 2]! - B.data[4 * k + 2]!);
      if (d > 40) differ++;
    }
    return { share: differ / kept, greenA, greenB };
  }, [a.toString('base64'), b.toString('base64'), radius, hex(LABEL_INK)] as const);
}

/** The two halves of the canvas as screenshots (a margin keeps the split line out). */
async function halves(page: Page): Promise<[Buffer, Buffer]> {
  const box = (await canvas(page).boundingBox())!;
  const w = Math.floor(box.width / 2) - 4;
  const shot = (x: number) => page.screenshot({ clip: { x, y: box.y + 2, width: w, height: Math.floor(box.height) - 4 } });
  return [await shot(box.x + 2), await shot(box.x + box.width - w - 2)];
}

describe('barr lesson: what is its own', () => {
  it('changing the deformation changes J’s data-values to that deformation’s Jacobian, with that deformation’s own amount', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en');
    expect(await values(page, 'J')).toBeCloseToArray(J('twist', 'linear', 90, PROBE), 1e-12);
    expect(await scalar(page, 'detJ')).toBeCloseTo(1, 12);
    await page.locator('label[for="param-deformation-taper"]').click();
    await expect.poll(async () => (await values(page, 'J'))[0]![2]).not.toBe(J('twist', 'linear', 90, PROBE)[0]![2]);
    // the taper's slider, at its own default 0.3, is the one shown
    expect(await values(page, 'J')).toBeCloseToArray(J('taper', 'linear', 0.3, PROBE), 1e-12);
    expect(await page.locator('input[name="amountTaper"]').isVisible()).toBe(true);
    expect(await page.locator('input[name="amountTwist"]').isVisible()).toBe(false);
    expect(await page.locator('input[name="amount"]').isVisible()).toBe(false);
    await page.locator('label[for="param-deformation-scale"]').click();
    await expect.poll(async () => (await values(page, 'J'))[0]![0]).toBe(1.5);
    expect(await values(page, 'Jcof')).toBeCloseToArray([[1, 0, 0], [0, 1.5, 0], [0, 0, 1.5]], 1e-12);
    await page.waitForFunction(() => location.search.includes('deformation=scale') && location.search.includes('amount=0.5&'));
    expect(problems).toEqual([]);
    await close();
  });

  it('a URL restores the deformation, the profile and the probe', async () => {
    const { page, close } = await open('/lessons/barr/?deformation=taper&profile=quadratic&amount=-0.25&probe=0.5,0,2&lang=en');
    expect(await page.isChecked('#param-deformation-taper')).toBe(true);
    expect(await page.isChecked('#param-profile-quadratic')).toBe(true);
    expect(await values(page, 'J')).toBeCloseToArray(J('taper', 'quadratic', -0.25, [0.5, 0, 2]), 1e-12);
    // r(2) = 1 − 0.25·2 = 0.5: det J = r² on the top
    expect(await scalar(page, 'detJ')).toBeCloseTo(0.25, 12);
    // and exercise 1 is met by this state: its feedback says why
    await expect.poll(() => page.locator('[data-exercise="half-top"] .exercise__feedback').textContent()).toMatch(/^Yes/);
    expect(await page.locator('[data-exercise="naive-right"] .exercise__feedback').textContent()).not.toMatch(/^Right/);
    await close();
  });

  it('a taper with r(z) = 0 on the bar is announced in role="status" and the picture keeps its last valid state', async () => {
    const { page, problems, close } = await open('/lessons/barr/?deformation=taper&amount=0.3&lang=en');
    await sceneReady(page);
    const before = await canvas(page).screenshot();
    await page.locator('[data-param="amountTaper"] input.control__number').fill('-0.6');
    await page.locator('[data-param="amountTaper"] input.control__number').press('Enter');
    const status = page.locator('[role="status"] [data-status="degenerate"]');
    await expect.poll(() => status.textContent()).toMatch(/zero at z = 1\.67/);
    expect(await status.textContent()).toMatch(/squeezed to a point/);
    // the panels follow the current state (det J = r² at the probe's height, r(1) = 0.4)
    expect(await scalar(page, 'detJ')).toBeCloseTo((1 - 0.6 * 1) ** 2, 12);
    await drawn(page);
    const during = await canvas(page).screenshot();
    expect(await pixelDifference(page, before, during), 'the picture did not move').toBeLessThan(0.002);
    // back to a valid taper: the picture follows again and the message goes
    await page.locator('[data-param="amountTaper"] input.control__number').fill('-0.3');
    await page.locator('[data-param="amountTaper"] input.control__number').press('Enter');
    await expect.poll(() => status.count()).toBe(0);
    const after = await settled(page, () => canvas(page).screenshot().then((b) => b.toString('base64')));
    expect(await pixelDifference(page, before, Buffer.from(after, 'base64'))).toBeGreaterThan(0.005);
    expect(problems).toEqual([]);
    await close();
  });

  it('draws both halves of the view, the wrong shading (J n) and the right one (N), and they differ', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en');
    await sceneReady(page);
    await goToStep(page, 3);
    expect(await page.locator('.barr-caption--naive').textContent()).toMatch(/Wrong: J n/);
    expect(await page.locator('.barr-caption--right').textContent()).toMatch(/Right: N = J̃ n/);
    // the captions (HTML over the canvas) would differ anyway: out of the comparison
    await addTestStyle(page, '.barr-caption { visibility: hidden; }');
    const [left, right] = await halves(page);
    for (const [name, png] of [['left', left], ['right', right]] as const) {
      const stats = await pixelStats(page, png);
      expect(stats.colours, `${name}: distinct colours`).toBeGreaterThan(20);
      expect(stats.nonBackground, `${name}: share that is not background`).toBeGreaterThan(0.05);
    }
    expect(await pixelDifference(page, left, right), 'left (J n) against right (N)').toBeGreaterThan(0.005);
    expect(problems).toEqual([]);
    await close();
  });

  it('with no deformation the two halves are the same picture but for their arrows’ colours', async () => {
    const { page, close } = await open('/lessons/barr/?amount=0&lang=en');
    await sceneReady(page);
    await goToStep(page, 1);
    // the captions (HTML over the canvas) say which is which, and the view's buttons sit over one
    // half: out of the comparison
    await addTestStyle(page, '.barr-caption, .viewport__image, .viewport__recentre { visibility: hidden; }');
    const [left, right] = await halves(page);
    expect(await pixelDifference(page, left, right)).toBeLessThan(0.01);
    await close();
  });

  it('step 1 shows the rest bar over the deformed one; step 2 shows the three columns of J, the green one too', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en');
    await sceneReady(page);
    await addTestStyle(page, '.barr-caption { visibility: hidden; }');
    await goToStep(page, 0);
    const first = await canvas(page).screenshot();
    await goToStep(page, 1);
    const second = await canvas(page).screenshot();
    // away from the probe (where step 2 adds its arrows), the two steps differ only by the rest
    // bar's dashes: over the twisted bar at step 1, hidden by it at step 2
    const { share, greenA, greenB } = await compareAwayFromProbe(page, first, second, 90);
    console.log(`barr steps 1–2: ${(100 * share).toFixed(2)} % of pixels away from the probe differ; green pixels ${greenA} → ${greenB}`);
    expect(share, 'the rest bar drawn over the deformed one at step 1').toBeGreaterThan(0.004);
    // J j points into the bar at the default probe (face 6, n = −j): it is drawn over it, in both halves
    expect(greenA, 'no green arrow at step 1').toBeLessThan(10);
    expect(greenB, 'the green column J j at step 2').toBeGreaterThan(150);
    expect(problems).toEqual([]);
    await close();
  });

  it('the taper’s slider is dragged to 0.5, one hundredth a pixel or finer, and keyed by hundredths', async () => {
    const { page, problems, close } = await open('/lessons/barr/?deformation=taper&lang=en');
    await sceneReady(page);
    const range = page.locator('input[type="range"][name="amountTaper"]');
    const box = (await range.boundingBox())!;
    expect(box.width, 'a slider of 300 px or more on this page').toBeGreaterThanOrEqual(300);
    // sweep the pointer over the slider, a pixel at a time, around where 0.5 lies (3/4 of −2…1 is 0.25)
    const y = box.y + box.height / 2;
    const x0 = box.x + box.width * 0.75;
    await page.mouse.move(x0, y);
    await page.mouse.down();
    const seen: { x: number; value: number }[] = [];
    for (let x = Math.round(x0); x <= Math.round(box.x + box.width * 0.9); x++) {
      await page.mouse.move(x, y);
      seen.push({ x, value: Number(await range.inputValue()) });
    }
    const steps = seen.slice(1).map((s, k) => Math.abs(s.value - seen[k]!.value));
    expect(Math.max(...steps), 'change for one pixel of drag').toBeLessThanOrEqual(0.01 + 1e-9);
    const half = seen.find((s) => s.value === 0.5);
    expect(half, `0.5 among ${seen.map((s) => s.value).join(' ')}`).toBeDefined();
    await page.mouse.move(half!.x, y);
    await page.mouse.up();
    await expect.poll(async () => (await values(page, 'J'))[0]![0]).toBeCloseTo(1 + 0.5 * PROBE[2], 12); // r(1) = 1 + 0.5
    await page.waitForFunction(() => new URLSearchParams(location.search).get('amount') === '0.5');
    // and from the keyboard: ← ten times is −0.1
    await range.focus();
    for (let k = 0; k < 10; k++) await range.press('ArrowLeft');
    await expect.poll(() => page.locator('[data-param="amountTaper"] input.control__number').inputValue()).toBe('0.4');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('amount') === '0.4');
    // the twist keeps its tens of degrees
    await page.locator('label[for="param-deformation-twist"]').click();
    await expect.poll(() => page.locator('[data-param="amountTwist"] input.control__number').inputValue()).toBe('90');
    expect(await page.locator('input[type="range"][name="amountTwist"]').getAttribute('max')).toBe('180');
    expect(problems).toEqual([]);
    await close();
  });

  it('an amount beyond its slider’s range from the URL is used as given and said in role="status"', async () => {
    const { page, problems, close } = await open('/lessons/barr/?deformation=taper&amount=3&lang=fr');
    const status = page.locator('[role="status"] [data-status="info"]');
    await expect.poll(() => status.textContent()).toMatch(/a\s*=\s*3, hors de la plage du curseur de cette déformation \(\u22122 à 1\)/);
    expect(await values(page, 'J')).toBeCloseToArray(J('taper', 'linear', 3, PROBE), 1e-12);
    expect(await page.locator('[data-param="amountTaper"] input.control__number').inputValue()).toBe('1');
    await page.locator('[data-param="amountTaper"] input.control__number').fill('0.5');
    await page.locator('[data-param="amountTaper"] input.control__number').press('Enter');
    await expect.poll(() => status.count()).toBe(0);
    expect(await values(page, 'J')).toBeCloseToArray(J('taper', 'linear', 0.5, PROBE), 1e-12);
    expect(problems).toEqual([]);
    await close();
  });

  it('presents at 1920×1080, 1280×720 and 1024×768: at each step its own panels in the window, each caption on its own half', async () => {
    // the panels each step explains (lesson.ts), stepped as a clicker does
    const stepPanels = [['Pdef'], ['J'], ['n', 'Jn'], ['Jcof', 'N'], ['detJ'], ['J', 'Jcof']];
    expect(stepPanels.length).toBe(lesson.steps.length);
    for (const size of [{ width: 1920, height: 1080 }, { width: 1280, height: 720 }, { width: 1024, height: 768 }]) {
      const { page, problems, close } = await open('/lessons/barr/?present=1&lang=fr&step=0', size);
      await sceneReady(page);
      expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
      for (const [k, names] of stepPanels.entries()) {
        if (k > 0) await page.keyboard.press('PageDown');
        await expect.poll(() => page.getAttribute('.steps__dot[aria-current="step"]', 'data-step')).toBe(String(k));
        const shown = await page.locator('.panels .panel').evaluateAll((ps) => ps.filter((p) => getComputedStyle(p).display !== 'none').map((p) => (p as HTMLElement).dataset.panel));
        expect(shown, `step ${k + 1}'s panels`).toEqual(names);
        for (const name of names) {
          const box = (await page.locator(`[data-matrix="${name}"]`).boundingBox())!;
          expect(box.x + box.width, `${name} inside the window`).toBeLessThanOrEqual(size.width);
          expect(box.y + box.height, `${name} above the window's bottom`).toBeLessThanOrEqual(size.height);
          const scroll = await page.locator(`#panel-${name}`).evaluate((el) => el.scrollWidth - el.clientWidth);
          expect(scroll, `${name} does not scroll sideways`).toBeLessThanOrEqual(0);
        }
      }
      // the halves side by side, or stacked in a view taller than wide: each caption on its own half
      const view = (await canvas(page).boundingBox())!;
      const stacked = view.height > view.width;
      if (size.width === 1024) expect(stacked, 'on a 4:3 screen the view is taller than wide: the halves are stacked').toBe(true);
      const naive = (await page.locator('[data-caption="naive"]').boundingBox())!;
      const right = (await page.locator('[data-caption="right"]').boundingBox())!;
      if (stacked) {
        expect(naive.y + naive.height, 'the “Wrong” caption on the upper half').toBeLessThanOrEqual(view.y + view.height / 2);
        expect(right.y, 'the “Right” caption on the lower half').toBeGreaterThanOrEqual(view.y + view.height / 2);
      } else {
        expect(naive.x + naive.width, 'the “Wrong” caption on the left half').toBeLessThanOrEqual(view.x + view.width / 2);
        expect(right.x, 'the “Right” caption on the right half').toBeGreaterThanOrEqual(view.x + view.width / 2);
      }
      await screenshot(page, `barr-fr-present-${size.width}x${size.height}`);
      expect(problems).toEqual([]);
      await close();
    }
  }, 120_000);

  it('writes review screenshots of each deformation and profile', async () => {
    for (const q of ['deformation=scale&amount=1', 'deformation=taper&amount=0.4', 'deformation=taper&profile=sine&amount=-1.2', 'deformation=bend&amount=45', 'deformation=twist&profile=sine&amount=150']) {
      const { page, close } = await open(`/lessons/barr/?${q}&lang=en`, { width: 1920, height: 1080 });
      await sceneReady(page);
      await screenshot(page, `barr-${q.replace(/deformation=|profile=|amount=/g, '').replace(/&/g, '-')}`);
      await close();
    }
  }, 300_000); // five pages, each with its 3D view: longer than one page's test

  it('without WebGL the formulas, the controls and a clear message still show', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en', { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    await page.locator('label[for="param-deformation-bend"]').click();
    // det J = 1 − kx at the probe (x = 0.15), k = 45° per unit (the bend's own slider)
    await expect.poll(() => scalar(page, 'detJ')).toBeCloseTo(1 - ((45 * Math.PI) / 180) * 0.15, 12);
    expect(problems).toEqual([]);
    await close();
  });
});
