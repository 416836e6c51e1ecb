import { Locator, Page } from '@playwright/test';

export interface PixelStats {
  /** variance of the luminance: ~0 for a blank canvas */
  variance: number;
  /** pixels in the selected-match orange (#f97316, lit or shaded) */
  orange: number;
  /** pixels in the noGrasp red (#d62828) */
  red: number;
  total: number;
}

/** Screenshots the element and samples its pixels (decoded by the browser itself). */
export async function pixelStats(page: Page, element: Locator, path?: string): Promise<PixelStats> {
  const png = await element.screenshot({ path });
  return page.evaluate(async (base64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${base64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sum2 = 0, orange = 0, red = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      const r = d[i], g = d[i + 1], b = d[i + 2];
      const l = 0.299 * r + 0.587 * g + 0.114 * b;
      sum += l;
      sum2 += l * l;
      if (r > 120 && r - b > 90 && g > r * 0.3 && g < r * 0.72) orange++;
      if (r > 110 && g < r * 0.28 && b < r * 0.28) red++;
    }
    const mean = sum / n;
    return { variance: sum2 / n - mean * mean, orange, red, total: n };
  }, png.toString('base64'));
}

/** Pixels of the view's own drawing (no overlays), read back from the WebGL canvas (preserveDrawingBuffer). */
export async function canvasStats(page: Page): Promise<{ edge: number; yellow: number; red: number; orange: number; reddish: number; area: number }> {
  return page.evaluate(() => {
    const c = document.querySelector('app-part-viewer canvas') as HTMLCanvasElement;
    const t = document.createElement('canvas');
    t.width = c.width;
    t.height = c.height;
    const ctx = t.getContext('2d')!;
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, t.width, t.height).data;
    const ratio = c.width / c.clientWidth;
    const strip = Math.ceil(3 * ratio), gizmo = Math.ceil(112 * ratio);
    let edge = 0, yellow = 0, red = 0, orange = 0, reddish = 0, area = 0;
    for (let y = 0; y < t.height; y++) {
      for (let x = 0; x < t.width; x++) {
        const i = (y * t.width + x) * 4;
        const r = d[i], g = d[i + 1], b = d[i + 2];
        const background = Math.abs(r - 244) + Math.abs(g - 246) + Math.abs(b - 249) < 24;
        const onEdge = x < strip || y < strip || x >= t.width - strip || y >= t.height - strip;
        const inGizmo = x < gizmo && y >= t.height - gizmo;
        if (onEdge && !inGizmo && !background) edge++;
        if (!inGizmo && !background) area++; // the part's silhouette: grows when zoomed in
        if (r > 150 && g > r * 0.68 && g < r * 0.95 && b < r * 0.55) yellow++;
        if (r > 110 && g < r * 0.28 && b < r * 0.28) red++;
        if (r > 120 && r - b > 90 && g > r * 0.3 && g < r * 0.62) orange++;
        if (!inGizmo && r - g > 20 && r - b > 15) reddish++; // red seen through other faces (x-ray)
      }
    }
    return { edge, yellow, red, orange, reddish, area };
  });
}

/** The camera position and orbit target the view reports (mm). */
export async function camera(page: Page): Promise<{ eye: number[]; target: number[] }> {
  const v = page.locator('app-part-viewer .viewer');
  const parse = (s: string | null) => (s ?? '').split(' ').map(Number);
  return { eye: parse(await v.getAttribute('data-camera')), target: parse(await v.getAttribute('data-target')) };
}
