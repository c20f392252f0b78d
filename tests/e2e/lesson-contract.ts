// What the lesson pages' browser tests share: waiting for a page to settle (its panels, its 3D
// view), reading its panels, and `lessonValues`, a lesson's own check that its control and its URL
// give the values src/math computes. The contract every lesson page keeps (console, 3D view, URL
// restore, no WebGL, axe, screenshots) is lessons-contract.test.ts, run on every lesson found.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { open } from './support';
import { pixelDifference } from './pixels';

/** A lesson's own values: one control and the panel it moves, one URL and what it must restore. */
export interface LessonValues {
  slug: string;
  /** Move this control (`name=`) to this value... */
  control: { name: string; value: string };
  /** ...and this panel's data-values must change (to `expected` rows, when given). */
  changes: { matrix: string; expected?: unknown };
  /** Open this query: the named inputs must show these values and the panel these data-values. */
  restore: { query: string; inputs: Readonly<Record<string, string>>; matrix?: { name: string; expected: unknown } };
  /**
   * The step the control check opens on, when the first step does not draw what the control
   * moves (a lesson opens on its first step).
   */
  step?: number;
}

// How long a state may take to come on a loaded CI machine (a test's own limit is 120 s).
const STATE_TIMEOUT = 60_000;

/** Wait until no update is queued: the panels show the latest state (body[data-rev], no data-pending). */
export async function updated(page: Page): Promise<void> {
  await page.waitForFunction(() => document.body.dataset.rev !== undefined && !('pending' in document.body.dataset), undefined, { timeout: STATE_TIMEOUT });
}

/**
 * Wait until the boxes that fit their content (src/kit/dom/scrollable.ts) have been checked at
 * the page's present size: two frames for the observer to report the laid-out ones, then none
 * waits for the idle check that the ones in skipped content (content-visibility: auto) get
 * (body[data-fitting]) and, presenting, for the search of the side column's width to end.
 */
export async function fitted(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForFunction(() => !document.body.hasAttribute('data-fitting'), undefined, { timeout: STATE_TIMEOUT });
  // presenting, the side column's width is searched one level a frame (src/kit/dom/present-fit.ts)
  await page.waitForFunction(() => !document.querySelector('main[data-present-fitting]'), undefined, { timeout: STATE_TIMEOUT });
}

/**
 * Wait until the 3D view has drawn the revision the panels show (#viewport[data-rev] equals
 * body[data-rev], nothing queued) and it stays so for three frames: what a drag in the view sets
 * comes back from its worker a few messages after the last pointer event.
 */
export async function drawn(page: Page): Promise<void> {
  await page.waitForFunction(() => {
    const b = document.body.dataset;
    const w = window as unknown as { stableRev?: string; stableFrames?: number };
    const ok = b.rev !== undefined && !('pending' in b) && document.getElementById('viewport')?.dataset.rev === b.rev;
    if (!ok || w.stableRev !== b.rev) {
      w.stableRev = ok ? b.rev : undefined;
      w.stableFrames = 0;
      return false;
    }
    w.stableFrames = (w.stableFrames ?? 0) + 1;
    return w.stableFrames >= 3;
  }, undefined, { timeout: STATE_TIMEOUT, polling: 'raf' });
}

/** The revision the panels show (body[data-rev]). */
export const shownRev = async (page: Page): Promise<number> => Number(await page.getAttribute('body', 'data-rev'));

export const dataValues = async (page: Page, name: string): Promise<unknown> => {
  await updated(page);
  return JSON.parse((await page.getAttribute(`[data-matrix="${name}"]`, 'data-values'))!);
};

export const mainCanvas = (page: Page) => page.locator('canvas[data-viewport="main"]');

/**
 * The value `read` gives once the page is quiet (the view has drawn the latest update, see
 * `drawn`) and, with `differsFrom`, differs from it; each read that does not yet differ waits for
 * the next revision.
 */
export async function settled<T>(page: Page, read: () => Promise<T>, differsFrom?: T): Promise<T> {
  const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);
  for (;;) {
    await drawn(page);
    const rev = await shownRev(page);
    const now = await read();
    if (differsFrom === undefined || !same(now, differsFrom)) return now;
    await page.waitForFunction((r) => Number(document.body.dataset.rev) > r, rev, { timeout: STATE_TIMEOUT });
  }
}

/** Wait until the 3D view (a lazily loaded chunk) is ready and has drawn the page's latest update. */
export async function sceneReady(page: Page): Promise<void> {
  await page.locator('#viewport[data-scene="ready"]').waitFor({ timeout: 30_000 });
  await drawn(page);
}

/**
 * A lesson's own values, checked in the browser: moving `control` gives `changes.matrix` the
 * values src/math computes and changes the picture; opening `restore.query` shows its inputs and
 * values. (What every lesson page must do is lessons-contract.test.ts.)
 */
export function lessonValues(c: LessonValues): void {
  const path = `/lessons/${c.slug}/`;
  describe(`${c.slug}: its control and its URL give src/math's values`, () => {
    const atStep = c.step ? `&step=${c.step}` : '';
    it(`moving ${c.control.name} changes ${c.changes.matrix}’s data-values and the picture`, async () => {
      const { page, problems, close } = await open(`${path}?lang=en${atStep}`);
      await sceneReady(page);
      // at the last step (End), where a lesson's view draws all it has: the first may show only the frame it starts from
      await page.keyboard.press('End');
      await drawn(page);
      const before = await mainCanvas(page).screenshot();
      const valuesBefore = await dataValues(page, c.changes.matrix);
      await page.locator(`input[name="${c.control.name}"]`).first().fill(c.control.value);
      await drawn(page);
      const valuesAfter = await dataValues(page, c.changes.matrix);
      expect(valuesAfter).not.toEqual(valuesBefore);
      if (c.changes.expected !== undefined) expect(valuesAfter).toBeCloseToArray(c.changes.expected as number[], 1e-12);
      const after = await mainCanvas(page).screenshot();
      expect(await pixelDifference(page, before, after), 'share of pixels changed').toBeGreaterThan(0.005);
      expect(problems).toEqual([]);
      await close();
    });

    it('a URL with parameters restores them', async () => {
      const { page, close } = await open(`${path}?${c.restore.query}`);
      for (const [name, value] of Object.entries(c.restore.inputs)) expect(await page.inputValue(`:is(input, textarea)[name="${name}"]`), name).toBe(value);
      if (c.restore.matrix) expect(await dataValues(page, c.restore.matrix.name)).toBeCloseToArray(c.restore.matrix.expected as number[], 1e-12);
      await page.waitForFunction(() => location.search.includes('lang='));
      await close();
    });
  });
}
