// Pixel checks on screenshots, decoded and counted by the browser itself (no image library, and
// only the counts travel back to the test).
import type { Locator, Page } from 'playwright';

export interface PixelStats {
  /** Distinct colours (quantised to 5 bits a channel). */
  colours: number;
  /** Fraction of pixels that differ from the most common colour. */
  nonBackground: number;
}

export async function pixelStats(page: Page, png: Buffer): Promise<PixelStats> {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    const counts = new Map<number, number>();
    for (let k = 0; k < px.length; k += 4) {
      const key = ((px[k]! >> 3) << 10) | ((px[k + 1]! >> 3) << 5) | (px[k + 2]! >> 3);
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    let most = 0;
    for (const n of counts.values()) most = Math.max(most, n);
    return { colours: counts.size, nonBackground: 1 - most / (px.length / 4) };
  }, png.toString('base64'));
}

/** Fraction of pixels whose colour differs (by more than a small threshold) between two same-size screenshots. */
export async function pixelDifference(page: Page, a: Buffer, b: Buffer): Promise<number> {
  return page.evaluate(
    async ([ba, bb]) => {
      const read = async (b64: string) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const ctx = c.getContext('2d')!;
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      const [pa, pb] = [await read(ba!), await read(bb!)];
      let diff = 0;
      for (let k = 0; k < pa.length; k += 4) {
        if (Math.abs(pa[k]! - pb[k]!) + Math.abs(pa[k + 1]! - pb[k + 1]!) + Math.abs(pa[k + 2]! - pb[k + 2]!) > 24) diff++;
      }
      return diff / (pa.length / 4);
    },
    [a.toString('base64'), b.toString('base64')],
  );
}

/**
 * Where a colour is drawn the most densely in a locator's screenshot (a point marker, an arrow's
 * tip handle), in page CSS pixels: the pixel of that colour (within `tolerance`, summed over the
 * channels) with the most such pixels in the square of side 2·radius around it.
 */
export async function densestColour(
  page: Page,
  target: Locator,
  rgb: readonly [number, number, number],
  { tolerance = 40, radius = 6 }: { tolerance?: number; radius?: number } = {},
): Promise<{ x: number; y: number; hits: number }> {
  const box = (await target.boundingBox())!;
  const png = (await target.screenshot()).toString('base64');
  const found = await page.evaluate(
    async ([b64, [r0, g0, b0], tol, rad]) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(img, 0, 0);
      const { data, width, height } = ctx.getImageData(0, 0, c.width, c.height);
      const hit = new Uint8Array(width * height);
      for (let k = 0; k < width * height; k++) hit[k] = Math.abs(data[4 * k]! - r0) + Math.abs(data[4 * k + 1]! - g0) + Math.abs(data[4 * k + 2]! - b0) < tol ? 1 : 0;
      let best = { x: -1, y: -1, n: 0 };
      for (let y = rad; y < height - rad; y++)
        for (let x = rad; x < width - rad; x++) {
          if (!hit[y * width + x]) continue;
          let n = 0;
          for (let dy = -rad; dy <= rad; dy += 2) for (let dx = -rad; dx <= rad; dx += 2) n += hit[(y + dy) * width + x + dx]!;
          if (n > best.n) best = { x, y, n };
        }
      return { ...best, width };
    },
    [png, rgb, tolerance, radius] as const,
  );
  const scale = box.width / found.width; // screenshot pixels to CSS pixels
  return { x: box.x + found.x * scale, y: box.y + found.y * scale, hits: found.n };
}
