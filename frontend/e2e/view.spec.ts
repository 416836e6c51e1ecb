// The 3D view as a CAD viewer user expects it .
import { Page, expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { rendered } from './view';
import { camera, canvasStats } from './pixels';
import { SCHUNK, addBox, annotate, boxFaces, deletePart, setNoGrasp } from './store';

const base = () => process.env['E2E_BASE_URL']!;
const annotator = (iri: string) => `${base()}/parts/${encodeURIComponent(iri)}/annotate`;
const planner = (iri: string, query = '') => `${base()}/parts/${encodeURIComponent(iri)}/plan${query}`;
const hoverName = (page: Page) => page.locator('app-part-viewer .hover-name');
const chips = (page: Page) => page.locator('[data-testid=nograsp-list] button');

async function canvasBox(page: Page) {
  return (await page.locator('app-part-viewer canvas').boundingBox())!;
}

/** A point over the part: the centre of the view is (the fit centres the part). */
async function overPart(page: Page) {
  const b = await canvasBox(page);
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

test('1 · highlights never move the camera: zoomed in, the view stays while faces are hovered, clicked and named', async ({ page }) => {
  const b = await addBox('E2EView1', 'E2E view one');
  await page.goto(annotator(b.iri));
  await rendered(page);
  const fitted = (await canvasStats(page)).area;
  const c = await overPart(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.wheel(0, -400);
  await page.waitForTimeout(500);
  const zoomedArea = (await canvasStats(page)).area;
  expect(zoomedArea).toBeGreaterThan(fitted * 1.2);
  const zoomed = await camera(page);
  // another face under the cursor, a click that marks it, a chip hovered: the same view (the part as large as zoomed)
  await page.mouse.move(c.x + 40, c.y - 30);
  await page.waitForTimeout(300);
  expect((await canvasStats(page)).area).toBeGreaterThan(zoomedArea * 0.97);
  await page.mouse.click(c.x, c.y);
  await expect(chips(page)).toHaveCount(1);
  await page.waitForTimeout(300);
  expect((await canvasStats(page)).area).toBeGreaterThan(zoomedArea * 0.97);
  expect(await camera(page)).toEqual(zoomed);
  await chips(page).first().hover();
  await page.waitForTimeout(300);
  expect(await camera(page)).toEqual(zoomed);
  // step 2: hovering and selecting conditions
  await page.getByRole('button', { name: 'Save noGrasp faces, find the conditions' }).click();
  const pair = page.locator('section.category[data-class=TwoParallelPlanarFacesOutwards] button.condition').first();
  await expect(pair).toBeVisible({ timeout: 60_000 });
  await pair.hover();
  await pair.click();
  await page.waitForTimeout(300);
  expect(await camera(page)).toEqual(zoomed);
  // only "Fit to view" reframes
  await page.getByRole('button', { name: 'Fit to view' }).click();
  await expect.poll(async () => (await camera(page)).eye).not.toEqual(zoomed.eye);
  await deletePart(b.iri);
});

test('2 · picking feedback: the click shows at once, the cursor and hover follow the view, chips single out their face', async ({ page }) => {
  const b = await addBox('E2EView2', 'E2E view two');
  await page.goto(annotator(b.iri));
  await rendered(page);
  const canvas = page.locator('app-part-viewer canvas');
  const c = await overPart(page);
  await page.mouse.move(c.x, c.y);
  await expect(hoverName(page).locator('strong')).toHaveText(/^Face ?\d$/);
  expect(await canvas.evaluate((e) => getComputedStyle(e).cursor)).toBe('pointer');
  // the next frame shows the hover (polled: a loaded machine renders it a little later)
  await expect.poll(async () => (await canvasStats(page)).yellow).toBeGreaterThan(200);
  // the click paints the face noGrasp while the cursor is still on it
  await page.mouse.click(c.x, c.y);
  await expect(chips(page)).toHaveCount(1);
  await expect.poll(async () => (await canvasStats(page)).red).toBeGreaterThan(300);
  // off the part: no pointer cursor
  const box = await canvasBox(page);
  await page.mouse.move(box.x + 4, box.y + box.height / 2);
  await expect(hoverName(page)).toContainText('Hover a face');
  expect(await canvas.evaluate((e) => getComputedStyle(e).cursor)).not.toBe('pointer');
  // a point near the part's silhouette, then zoom out: the hover follows what is under the cursor now
  let edge = c;
  for (let x = box.x + box.width - 10; x > c.x; x -= 8) {
    await page.mouse.move(x, c.y);
    if ((await hoverName(page).locator('strong').count()) > 0) {
      edge = { x, y: c.y };
      break;
    }
  }
  await expect(hoverName(page).locator('strong')).toHaveCount(1);
  await page.mouse.wheel(0, 800);
  await page.waitForTimeout(500);
  const afterZoom = await hoverName(page).textContent();
  await page.mouse.move(edge.x + 1, edge.y);
  await page.waitForTimeout(200);
  expect(afterZoom).toBe(await hoverName(page).textContent());
  await expect(hoverName(page)).toContainText('Hover a face');
  // the legend names the hover colour; a chip under the pointer singles out its face in 3D and names it
  await expect(page.locator('app-part-viewer .legend')).toContainText('under the cursor');
  const chipFace = (await chips(page).first().textContent())!.replace('×', '').trim();
  await chips(page).first().hover();
  await expect(hoverName(page).locator('strong')).toHaveText(chipFace);
  await expect.poll(async () => (await canvasStats(page)).yellow).toBeGreaterThan(200);
  await page.getByRole('button', { name: 'Save noGrasp faces, find the conditions' }).click();
  await expect(page.locator('[data-testid=categories]')).toBeVisible({ timeout: 60_000 });
  await expect(page.locator('app-part-viewer .legend')).toContainText('under the cursor');
  await deletePart(b.iri);
});

test('3 · fit to view frames the bounding sphere in tall and wide views, the gripper included', async ({ page }) => {
  const b = await addBox('E2EView3', 'E2E view three', [120, 20, 10]);
  await annotate(b.iri);
  for (const size of [{ width: 800, height: 900 }, { width: 1024, height: 700 }]) {
    await page.setViewportSize(size);
    await page.goto(annotator(b.iri));
    await rendered(page);
    const s = await canvasStats(page);
    expect(s.edge, `part pixels on the view's border at ${size.width}x${size.height}`).toBe(0);
  }
  await page.goto(planner(b.iri, '?gripper=' + encodeURIComponent(SCHUNK)));
  await expect(page.getByTestId('status')).toContainText('valid match', { timeout: 60_000 });
  await rendered(page);
  await page.waitForFunction(() => !document.querySelector('.progress'));
  await page.waitForTimeout(800);
  // the arm reaches in from its base half a metre away: the view frames the part and the gripper
  // (the arm's pixels may cross the border), so it is hidden for the count; "Show the whole arm" frames it all
  await page.getByTestId('show-arm').uncheck();
  await page.waitForTimeout(800);
  expect((await canvasStats(page)).edge, 'part or gripper pixels on the border at 1024x700').toBe(0);
  await page.getByTestId('show-arm').check();
  await page.getByTestId('whole-arm').click();
  await page.waitForTimeout(800);
  expect((await canvasStats(page)).edge, 'the whole arm, part and gripper in view at 1024x700').toBe(0);
  await deletePart(b.iri);
});

test('4 · standard views, labelled axes, x-ray, and "Show selected" for a condition out of sight', async ({ page }) => {
  const b = await addBox('E2EView4', 'E2E view four');
  await setNoGrasp(boxFaces(b), [b.face(1)]); // the bottom face, hidden in the default view
  await annotate(b.iri);
  await page.goto(annotator(b.iri));
  await rendered(page);
  const near = (a: number, c: number) => Math.abs(a - c) < 0.5;
  // (the view reports its camera when it draws: poll)
  await page.getByRole('button', { name: 'Top', exact: true }).click();
  await expect.poll(async () => { const v = await camera(page); return near(v.eye[0], v.target[0]) && near(v.eye[1], v.target[1]) && v.eye[2] > v.target[2]; }).toBe(true);
  await page.getByRole('button', { name: 'Front', exact: true }).click();
  await expect.poll(async () => { const v = await camera(page); return near(v.eye[0], v.target[0]) && near(v.eye[2], v.target[2]) && v.eye[1] < v.target[1]; }).toBe(true);
  await page.getByRole('button', { name: 'Side', exact: true }).click();
  await expect.poll(async () => { const v = await camera(page); return near(v.eye[1], v.target[1]) && near(v.eye[2], v.target[2]) && v.eye[0] > v.target[0]; }).toBe(true);
  await page.getByRole('button', { name: 'Iso', exact: true }).click();
  // the axis gizmo is labelled
  const labels = page.locator('app-part-viewer .axis-labels span');
  await expect(labels).toHaveText(['X', 'Y', 'Z']);
  const canvasRect = await canvasBox(page);
  for (const l of await labels.all()) {
    const r = (await l.boundingBox())!;
    expect(r.x - canvasRect.x).toBeLessThan(120);
    expect(canvasRect.y + canvasRect.height - r.y).toBeLessThan(120);
  }
  // x-ray: the hidden noGrasp bottom face shows through
  await expect(page.locator('[data-testid=categories]')).toBeVisible();
  await page.waitForTimeout(300);
  const opaque = (await canvasStats(page)).reddish; // (a few anti-aliased pixels)
  const xray = page.getByRole('button', { name: 'X-ray' });
  await xray.click();
  await expect(xray).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await canvasStats(page)).reddish).toBeGreaterThan(opaque + 2000);
  await expectAccessible(page, 'the Annotator, step 2, x-ray, noGrasp conditions');
  await xray.click();
  // a selected condition on a hidden face (Face6, y = max, faces away from the default view)
  await page.locator('section.category[data-class=PlanarFaceOutwards] .category-head').click();
  const entry = page.locator('section.category[data-class=PlanarFaceOutwards] button.condition', { hasText: /^\s*Face 6/ });
  await entry.click();
  await page.mouse.move(0, 0);
  await page.waitForTimeout(300);
  expect((await canvasStats(page)).orange).toBeLessThan(50);
  const show = page.getByTestId('show-selected');
  await expect(show).toBeVisible();
  await show.click();
  await expect.poll(async () => (await canvasStats(page)).orange).toBeGreaterThan(300);
  await expect(show).toHaveCount(0);
  await deletePart(b.iri);
});

test('5 · an invalid match keeps its noGrasp face in the noGrasp colour, outlined', async ({ page }) => {
  const b = await addBox('E2EView5', 'E2E view five');
  await setNoGrasp(boxFaces(b), [b.face(4)]); // x = max, seen in the default view
  await annotate(b.iri);
  await page.goto(planner(b.iri, '?gripper=' + encodeURIComponent(SCHUNK) + '&invalid=1'));
  await expect(page.getByTestId('status')).toHaveText('2 valid matches (1 invalid)', { timeout: 60_000 });
  await rendered(page);
  await page.waitForFunction(() => !document.querySelector('.progress'));
  const invalid = page.locator('[data-testid=match].invalid');
  await expect(invalid).toHaveCount(1);
  await page.waitForTimeout(500);
  const unselected = (await canvasStats(page)).red; // the noGrasp face while a valid match is selected
  expect(unselected).toBeGreaterThan(100);
  await invalid.click();
  await expect(invalid).toHaveAttribute('aria-pressed', 'true');
  await page.waitForTimeout(500);
  expect((await canvasStats(page)).red).toBeGreaterThan(unselected * 0.8);
  await expect(page.locator('app-part-viewer .legend')).toContainText('noGrasp face of the selected match');
  await expectAccessible(page, 'the Grasp Planner with an invalid match selected');
  await deletePart(b.iri);
});

test('9 · keyboard only: face list, keys that turn and zoom the view, focus on the heading after a route change', async ({ page }) => {
  const b = await addBox('E2EView9', 'E2E view nine');
  await page.goto(base() + '/parts');
  await page.getByRole('searchbox', { name: 'Search parts by name' }).fill('view nine');
  const link = page.locator(`tr[data-part="${b.iri}"]`).getByRole('link', { name: 'Annotate' });
  await link.focus();
  await page.keyboard.press('Enter');
  await expect(page).toHaveURL(/annotate/);
  await expect.poll(() => page.evaluate(() => document.activeElement?.textContent?.trim())).toBe('Annotator');
  await rendered(page);
  const activeName = () => page.evaluate(() => (document.activeElement as HTMLInputElement | null)?.closest('label')?.textContent?.trim() ?? '');
  for (let i = 0; i < 40 && !/^Face 2\b/.test(await activeName()); i++) await page.keyboard.press('Tab');
  expect(await activeName()).toMatch(/^Face 2 · plane/);
  await page.keyboard.press('Space');
  await expect(chips(page)).toHaveText([/Face 2/]);
  // the view takes the focus visibly, and its keys turn and zoom it
  const isCanvas = () => page.evaluate(() => document.activeElement?.tagName === 'CANVAS');
  for (let i = 0; i < 60 && !(await isCanvas()); i++) await page.keyboard.press('Tab');
  expect(await isCanvas()).toBe(true);
  expect(await page.locator('app-part-viewer canvas').evaluate((e) => getComputedStyle(e).outlineStyle)).not.toBe('none');
  const before = await camera(page);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await camera(page)).eye).not.toEqual(before.eye);
  const turned = await camera(page);
  const dist = (v: { eye: number[]; target: number[] }) => Math.hypot(...v.eye.map((e, i) => e - v.target[i]));
  await page.keyboard.press('+');
  await expect.poll(async () => dist(await camera(page))).toBeLessThan(dist(turned) * 0.9);
  await page.keyboard.press('0');
  await expect.poll(async () => Math.abs(dist(await camera(page)) - dist(before))).toBeLessThan(0.5);
  await expectAccessible(page, 'the Annotator with the view focused');
  await deletePart(b.iri);
});

test('18 · noGrasp marks undo and redo (keys and buttons), Escape clears them, a skip link leads into the 3D view', async ({ page }) => {
  // undo and redo of noGrasp marks, Escape, the skip link
  const b = await addBox('E2EView18', 'E2E view eighteen');
  await page.goto(annotator(b.iri));
  await rendered(page);
  const boxes = page.getByTestId('face-list').getByRole('checkbox');
  await boxes.nth(0).check();
  await boxes.nth(1).check();
  await expect(chips(page)).toHaveText([/Face 1/, /Face 2/]);
  // the keys, with the focus on a checkbox (its own Space toggles it; Ctrl+Z is the page's)
  await page.keyboard.press('Control+z');
  await expect(chips(page)).toHaveText([/Face 1/]);
  await expect(boxes.nth(1)).not.toBeChecked();
  await page.keyboard.press('Control+Shift+z');
  await expect(chips(page)).toHaveText([/Face 1/, /Face 2/]);
  // the buttons
  await page.getByTestId('undo').click();
  await page.getByTestId('undo').click();
  await expect(page.getByTestId('nograsp-list')).toHaveText('No face selected.');
  await expect(page.getByTestId('undo')).toBeDisabled();
  await page.getByTestId('redo').click();
  await expect(chips(page)).toHaveText([/Face 1/]);
  // a new mark after an undo: nothing left to redo
  await boxes.nth(2).check();
  await expect(page.getByTestId('redo')).toBeDisabled();
  await expect(chips(page)).toHaveText([/Face 1/, /Face 3/]);
  // Escape clears the marks, and Ctrl+Z brings them back
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('nograsp-list')).toHaveText('No face selected.');
  await page.keyboard.press('Control+z');
  await expect(chips(page)).toHaveText([/Face 1/, /Face 3/]);
  // from the heading, one Tab to the skip link, Enter: the keyboard is in the 3D view (not 30 Tabs away)
  await page.locator('h1').focus();
  await page.keyboard.press('Tab');
  await expect(page.getByTestId('skip-to-view')).toBeFocused();
  await expect(page.getByTestId('skip-to-view')).toBeVisible();
  await page.keyboard.press('Enter');
  await expect(page.locator('app-part-viewer canvas')).toBeFocused();
  await expectAccessible(page, 'the Annotator after undo and the skip link');
  await deletePart(b.iri);
});

test('19 · on a touch screen a tap names the face it marks', async ({ browser }) => {
  // the finger's pointerleave after the tap cleared the name (or left another face's)
  const b = await addBox('E2EView19', 'E2E view nineteen', [60, 40, 30]);
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true });
  const page = await context.newPage();
  await page.goto(annotator(b.iri));
  await rendered(page);
  const view = (await page.locator('app-part-viewer canvas').boundingBox())!;
  const marked: string[] = [];
  for (const [fx, fy] of [[0.5, 0.35], [0.4, 0.6]]) {
    await page.touchscreen.tap(view.x + view.width * fx, view.y + view.height * fy);
    // the chip the tap added, and the name the view gives: the same face
    await expect(chips(page)).toHaveCount(marked.length + 1);
    const chip = (await chips(page).allTextContents()).map((t) => t.replace('×', '').trim()).find((t) => !marked.includes(t))!;
    marked.push(chip);
    await expect(hoverName(page).locator('strong')).toHaveText(chip);
  }
  expect(new Set(marked).size).toBe(2);
  await context.close();
  await deletePart(b.iri);
});

test('17 · narrow screens: panels stack under 900 px with the view at least half the screen; the parts table becomes cards', async ({ page }) => {
  const b = await addBox('E2EView17', 'E2E view seventeen');
  await annotate(b.iri);
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(base() + '/parts');
  await expect(page.locator('tr[data-part]').first()).toBeVisible();
  expect(await page.evaluate(() => document.querySelector('main')!.scrollWidth)).toBeLessThanOrEqual(390);
  expect((await page.locator('[data-testid=parts-table]').boundingBox())!.width).toBeLessThanOrEqual(390);
  // a card: the part's picture on the left of what the columns say
  expect(await page.locator('tr[data-part]').first().evaluate((e) => getComputedStyle(e).display)).toBe('grid');
  await expectAccessible(page, 'the part list at 390 px');
  for (const url of [annotator(b.iri), planner(b.iri, '?gripper=' + encodeURIComponent(SCHUNK))]) {
    await page.goto(url);
    await rendered(page);
    const v = (await page.locator('app-part-viewer').boundingBox())!;
    expect(v.width).toBeGreaterThanOrEqual(340);
    expect(v.height).toBeGreaterThanOrEqual(844 / 2);
    expect(await page.evaluate(() => document.querySelector('main')!.scrollWidth)).toBeLessThanOrEqual(390);
    await expectAccessible(page, `${url} at 390 px`);
  }
  await page.setViewportSize({ width: 800, height: 900 });
  await page.goto(annotator(b.iri));
  await rendered(page);
  expect((await page.locator('app-part-viewer').boundingBox())!.height).toBeGreaterThanOrEqual(450);
  await deletePart(b.iri);
});
