// Pixel checks on screenshots, decoded by the browser itself (no image library needed).
import type { Page } from 'playwright';

export interface PixelStats {
  /** Distinct colours (quantised to 5 bits a channel). */
  colours: number;
  /** Fraction of pixels that differ from the most common colour. */
  nonBackground: number;
}

async function decode(page: Page, pngs: Buffer[]): Promise<{ w: number; h: number; data: number[][] }> {
  return page.evaluate(async (b64s) => {
    const out: number[][] = [];
    let w = 0, h = 0;
    for (const b64 of b64s) {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      w = img.width; h = img.height;
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(img, 0, 0);
      out.push(Array.from(ctx.getImageData(0, 0, w, h).data));
    }
    return { w, h, data: out };
  }, pngs.map((p) => p.toString('base64')));
}

export async function pixelStats(page: Page, png: Buffer): Promise<PixelStats> {
  const { data } = await decode(page, [png]);
  const px = data[0]!;
  const counts = new Map<number, number>();
  for (let k = 0; k < px.length; k += 4) {
    const key = ((px[k]! >> 3) << 10) | ((px[k + 1]! >> 3) << 5) | (px[k + 2]! >> 3);
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const most = Math.max(...counts.values());
  const total = px.length / 4;
  return { colours: counts.size, nonBackground: 1 - most / total };
}

/** Fraction of pixels whose colour differs (by more than a small threshold) between two same-size screenshots. */
export async function pixelDifference(page: Page, a: Buffer, b: Buffer): Promise<number> {
  const { data } = await decode(page, [a, b]);
  const [pa, pb] = data as [number[], number[]];
  let diff = 0;
  for (let k = 0; k < pa.length; k += 4) {
    if (Math.abs(pa[k]! - pb[k]!) + Math.abs(pa[k + 1]! - pb[k + 1]!) + Math.abs(pa[k + 2]! - pb[k + 2]!) > 24) diff++;
  }
  return diff / (pa.length / 4);
}
