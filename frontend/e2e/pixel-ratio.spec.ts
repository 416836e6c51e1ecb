// The 3D view fills its box at every device pixel ratio (a laptop at 1.25 or 2, a
// phone at 3), the whole part in view, the axis gizmo drawn. Before, the canvas (made by three.js
// in code, out of reach of the viewer's scoped styles) showed its drawing buffer at device pixels:
// at ratio 2 the part twice too large, cropped to its top-left quarter, the gizmo cut off.
import { Browser, Page, expect, test } from '@playwright/test';
import { canvasStats, gizmoRed, pixelStats } from './pixels';
import { SCHUNK, addBox, annotate, deletePart } from './store';
import { rendered } from './view';

const base = () => process.env['E2E_BASE_URL']!;
const annotator = (iri: string) => `${base()}/parts/${encodeURIComponent(iri)}/annotate`;
const planner = (iri: string) => `${base()}/parts/${encodeURIComponent(iri)}/plan?gripper=${encodeURIComponent(SCHUNK)}`;
const shots = 'test-results/screenshots';

const SCREENS = [
  { name: 'desktop at ratio 1', width: 1280, height: 800, ratio: 1 },
  { name: 'laptop at 125 %', width: 1280, height: 720, ratio: 1.25 },
  { name: 'laptop at ratio 2', width: 1440, height: 900, ratio: 2 },
  { name: 'phone at ratio 3', width: 390, height: 844, ratio: 3, mobile: true },
];

async function open(browser: Browser, screen: (typeof SCREENS)[number]): Promise<Page> {
  const context = await browser.newContext({
    viewport: { width: screen.width, height: screen.height }, deviceScaleFactor: screen.ratio,
    isMobile: !!screen.mobile, hasTouch: !!screen.mobile,
  });
  return context.newPage();
}

/** Where the canvas shows, against the view's box inside its 1 px border, and its drawing buffer. */
async function layout(page: Page) {
  return page.evaluate(() => {
    const viewer = document.querySelector('app-part-viewer .viewer') as HTMLElement;
    const canvas = viewer.querySelector('canvas') as HTMLCanvasElement;
    const v = viewer.getBoundingClientRect(), c = canvas.getBoundingClientRect();
    return {
      dx: Math.abs(c.left - (v.left + viewer.clientLeft)), dy: Math.abs(c.top - (v.top + viewer.clientTop)),
      dw: Math.abs(c.width - viewer.clientWidth), dh: Math.abs(c.height - viewer.clientHeight),
      cssWidth: c.width, bufferWidth: canvas.width, bufferHeight: canvas.height, cssHeight: c.height,
      devicePixelRatio: window.devicePixelRatio,
    };
  });
}

test('the 3D view fills its box with the whole part at ratios 1, 1.25, 2 and 3', async ({ browser }) => {
  // 120 × 20 × 10 mm: long, so a view drawn too large crops it at once
  const b = await addBox('E2ERatioBar', 'E2E ratio bar', [120, 20, 10]);
  await annotate(b.iri);
  for (const screen of SCREENS) {
    const page = await open(browser, screen);
    await page.goto(annotator(b.iri));
    await rendered(page);
    const l = await layout(page);
    expect(l.devicePixelRatio).toBe(screen.ratio);
    // the canvas lies exactly in the view's box (to a CSS pixel's rounding)…
    for (const gap of [l.dx, l.dy, l.dw, l.dh]) expect(gap, `${screen.name}: canvas against its box ${JSON.stringify(l)}`).toBeLessThan(1.01);
    // …and its buffer has the screen's pixels, at most 2 per CSS pixel
    const drawn = Math.min(screen.ratio, 2);
    expect(Math.abs(l.bufferWidth - l.cssWidth * drawn), `${screen.name}: buffer width`).toBeLessThanOrEqual(drawn);
    expect(Math.abs(l.bufferHeight - l.cssHeight * drawn), `${screen.name}: buffer height`).toBeLessThanOrEqual(drawn);
    // so what the buffer holds is what shows: the whole part, off every border, and the gizmo
    const s = await canvasStats(page);
    expect(s.edge, `${screen.name}: part pixels on the view's border`).toBe(0);
    expect(s.area / (l.bufferWidth * l.bufferHeight), `${screen.name}: the part fills a good part of the view`).toBeGreaterThan(0.03);
    expect(await gizmoRed(page), `${screen.name}: the gizmo's x axis`).toBeGreaterThan(5);
    await page.screenshot({ path: `${shots}/50-ratio-${screen.ratio}.png` });
    await page.context().close();
  }
  await deletePart(b.iri);
});

test('on a phone at ratio 3 the Grasp Planner shows the part with the grasp, not a corner of the gripper', async ({ browser }) => {
  const cube = await addBox('E2ERatioCube', 'E2E ratio cube', [50, 50, 50]);
  await annotate(cube.iri);
  const page = await open(browser, SCREENS[3]);
  await page.goto(planner(cube.iri));
  await expect(page.getByTestId('plan-status')).toContainText('executable', { timeout: 120_000 });
  await page.waitForFunction(() => !document.querySelector('.progress'), null, { timeout: 120_000 });
  await rendered(page);
  await page.waitForTimeout(800);
  const l = await layout(page);
  for (const gap of [l.dx, l.dy, l.dw, l.dh]) expect(gap, `canvas against its box ${JSON.stringify(l)}`).toBeLessThan(1.01);
  // the selected match's faces (orange) in the buffer and on the screen as the operator sees it
  expect((await canvasStats(page)).orange).toBeGreaterThan(200);
  const seen = await pixelStats(page, page.locator('app-part-viewer canvas'), `${shots}/51-phone-planner-view.png`);
  expect(seen.orange).toBeGreaterThan(200);
  // the legend (it covered about 30 % of the view) is folded away until asked for, then covers less than a third
  const legend = page.getByTestId('legend');
  await expect(legend).toBeHidden();
  await page.getByTestId('legend-toggle').click();
  await expect(legend).toBeVisible();
  const [box, view] = [await legend.boundingBox(), await page.locator('app-part-viewer canvas').boundingBox()];
  expect((box!.width * box!.height) / (view!.width * view!.height)).toBeLessThan(1 / 3);
  await page.getByTestId('legend-toggle').click();
  await expect(legend).toBeHidden();
  await page.context().close();
  await deletePart(cube.iri);
});
