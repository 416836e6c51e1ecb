import { expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { boxTurtle } from './parts';
import { pixelStats } from './pixels';
import { SCHUNK, addBox, annotate, boxFaces, deletePart, select, setNoGrasp } from './store';
import { rendered } from './view';

const base = () => process.env['E2E_BASE_URL']!;
const shots = 'test-results/screenshots';


test('operator flow: pick a cube, mark a face noGrasp, annotate, plan with the Schunk gripper', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // its own 50 mm cube, fresh: the demo CubeBlock's geometry, no flags, no conditions
  const cube = await addBox('E2EFlowCube', 'E2E flow cube', [50, 50, 50]);

  await page.goto(base() + '/');
  const rows = page.locator('[data-testid=parts-table] tbody tr[data-part]');
  await expect(rows.first()).toBeVisible();
  await expectAccessible(page, 'the part list');
  await page.getByRole('searchbox', { name: 'Search parts by name' }).fill('flow cube');
  await expect(rows).toHaveCount(1);
  await expect(rows.first()).toContainText('E2E flow cube');
  await expect(rows.first()).toContainText('6');
  await page.screenshot({ path: `${shots}/1-parts.png` });
  await rows.first().getByRole('link', { name: 'Annotate' }).click();

  // step 1: noGrasp faces
  await rendered(page);
  const canvas = page.locator('app-part-viewer canvas');
  const annotatorPixels = await pixelStats(page, canvas, `${shots}/2-annotator-canvas.png`);
  expect(annotatorPixels.variance).toBeGreaterThan(50);
  await expect(page.getByRole('button', { name: 'Find the geometric conditions' })).toBeVisible();
  const box = (await canvas.boundingBox())!;
  // hovering names the face under the cursor; the upper middle of the view is the top face (z = 50)
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.3);
  await expect(page.locator('.hover-name strong')).toHaveText(/^Face \d$/);
  const hoveredFace = (await page.locator('.hover-name strong').textContent())!;
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.3);
  const chips = page.locator('[data-testid=nograsp-list] button');
  await expect(chips).toHaveCount(1);
  await expect(chips.first()).toContainText(hoveredFace);
  // clicking the name removes it, clicking the face again adds it
  await chips.first().click();
  await expect(chips).toHaveCount(0);
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.3);
  await expect(chips).toHaveCount(1);
  await page.mouse.move(box.x + 5, box.y + box.height - 5);
  const marked = await pixelStats(page, canvas);
  expect(marked.red).toBeGreaterThan(500);
  await page.screenshot({ path: `${shots}/3-annotator-nograsp.png` });
  await expectAccessible(page, 'the Annotator, step 1 with a noGrasp face');
  await page.getByRole('button', { name: 'Save noGrasp faces, find the conditions' }).click();

  // step 2: the conditions by category, counted by hand for a cube
  const categories = page.locator('[data-testid=categories]');
  await expect(categories).toBeVisible({ timeout: 60_000 });
  const count = (cls: string) => page.locator(`section.category[data-class=${cls}] [data-testid=count]`);
  await expect(count('TwoParallelPlanarFacesOutwards')).toHaveText('3');
  await expect(count('PlanarFaceOutwards')).toHaveText('6');
  await expect(count('TwoParallelPlanarFacesInwards')).toHaveText('0');
  await expect(count('CylindricalFaceOutwards')).toHaveText('0');
  await expect(count('CylindricalFaceInwards')).toHaveText('0');
  // more than 4 entries: starts collapsed
  await expect(page.locator('section.category[data-class=PlanarFaceOutwards] .category-head')).toHaveAttribute('aria-expanded', 'false');
  const pairs = page.locator('section.category[data-class=TwoParallelPlanarFacesOutwards] button.condition');
  await expect(pairs).toHaveCount(3);
  await expect(page.locator('section.category[data-class=TwoParallelPlanarFacesOutwards] button.condition.nograsp')).toHaveCount(1);
  await expect(pairs.first()).toContainText('distance 50 mm');
  await expect(pairs.first()).toContainText('overlapping area 2500 mm²');
  await pairs.nth(1).hover();
  await page.screenshot({ path: `${shots}/4-annotator-conditions.png` });
  await expectAccessible(page, 'the Annotator, step 2');
  expect((await pixelStats(page, canvas)).variance).toBeGreaterThan(50);

  // the planner
  await page.getByRole('button', { name: 'Grasp Planner' }).click();
  await expect(page).toHaveURL(/\/plan/);
  await page.getByTestId('gripper-select').selectOption(SCHUNK);
  await expect(page.getByTestId('status')).toHaveText('2 valid matches (1 invalid)', { timeout: 60_000 });
  const matches = page.getByTestId('match');
  await expect(matches).toHaveCount(2);
  // the best match is selected by default, score with two decimals: 1 - 5/55
  await expect(matches.first()).toHaveAttribute('aria-pressed', 'true');
  await expect(matches.first()).toContainText('0.91');
  await matches.first().click();
  await expect(page).toHaveURL(/match=/);
  // the chosen match, by its faces (the score view may order two matches of equal feasibility otherwise);
  // read from the pressed one, not from the first: the plan may arrive after the click and put an
  // executable match first (CI once read the other match's faces here)
  const chosen = page.locator('[data-testid="match"][aria-pressed="true"]');
  await expect(chosen).toHaveCount(1);
  const chosenFaces = /Part: (Face \d+ \+ Face \d+)/.exec((await chosen.textContent()) ?? '')![1];
  await rendered(page);
  await page.waitForFunction(() => !document.querySelector('.progress'));
  await page.waitForTimeout(500);
  const plannerPixels = await pixelStats(page, canvas, `${shots}/5-planner-canvas.png`);
  expect(plannerPixels.variance).toBeGreaterThan(50);
  // at the pose the camera looks across the jaws: the gripped faces show at an angle beside the fingers
  // that press on them (about 750 px of orange at 1280 × 800, more than 2000 in the old view from above)
  expect(plannerPixels.orange).toBeGreaterThan(400);
  await page.screenshot({ path: `${shots}/5-planner.png` });
  await expectAccessible(page, 'the Grasp Planner by category');

  // by feasibility score, invalid matches with their reasons
  await page.getByRole('button', { name: 'By feasibility score' }).click();
  await expect(page.getByTestId('by-score').getByTestId('match')).toHaveCount(2);
  await page.getByLabel('Show invalid matches').check();
  await expect(page.getByTestId('match')).toHaveCount(3);
  await expect(page.locator('.reason')).toHaveText([`✗ ${hoveredFace} is marked noGrasp (must not be touched)`]);
  await page.screenshot({ path: `${shots}/6-planner-by-score.png` });
  await expectAccessible(page, 'the Grasp Planner by score with invalid matches');

  // a deep link reloads to the same state
  const url = page.url();
  expect(decodeURIComponent(url)).toContain('gripper=' + SCHUNK);
  await page.reload();
  await expect(page.getByTestId('status')).toHaveText('2 valid matches (1 invalid)', { timeout: 60_000 });
  await expect(page.getByTestId('by-score').getByTestId('match')).toHaveCount(3);
  await expect(page.getByTestId('match').filter({ hasText: `Part: ${chosenFaces} ·` })).toHaveAttribute('aria-pressed', 'true');
  await rendered(page);
  await page.waitForTimeout(500);
  expect((await pixelStats(page, canvas)).orange).toBeGreaterThan(400);

  // at 1920x1080 the layout holds
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.waitForTimeout(500);
  await page.screenshot({ path: `${shots}/7-planner-1920.png` });
  expect((await pixelStats(page, canvas)).variance).toBeGreaterThan(50);
  expect(errors).toEqual([]);
  await deletePart(cube.iri);
});

test('stored noGrasp flags show when the Annotator opens and can be cleared', async ({ page }) => {
  // its own state: a cube annotated with its top face noGrasp
  const cube = await addBox('E2EFlagsCube', 'E2E flags cube', [50, 50, 50]);
  await setNoGrasp(boxFaces(cube), [cube.face(2)]);
  await annotate(cube.iri);
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.goto(base() + '/parts/' + encodeURIComponent(cube.iri) + '/annotate');
  await rendered(page);
  // annotated: the conditions show at once; the flag comes from the store (brep/faces.rq ?noGrasp)
  await expect(page.locator('[data-testid=categories]')).toBeVisible();
  await page.getByRole('button', { name: 'Back to noGrasp faces' }).click();
  const chips = page.locator('[data-testid=nograsp-list] button');
  await expect(chips).toHaveCount(1);
  expect((await pixelStats(page, page.locator('app-part-viewer canvas'))).red).toBeGreaterThan(500);
  await page.screenshot({ path: `${shots}/10-annotator-1920-stored-flag.png` });
  await chips.first().click();
  await expect(chips).toHaveCount(0);
  // clearing is a change: the button applies it
  await page.getByRole('button', { name: 'Save noGrasp faces, find the conditions' }).click();
  await expect(page.locator('section.category[data-class=TwoParallelPlanarFacesOutwards] button.condition.nograsp')).toHaveCount(0);
  await page.getByRole('button', { name: 'Grasp Planner' }).click();
  await page.getByTestId('gripper-select').selectOption(SCHUNK);
  await expect(page.getByTestId('status')).toHaveText('3 valid matches (0 invalid)', { timeout: 60_000 });
  await deletePart(cube.iri);
});

test('upload a part, refuse broken and non-OntoBREP files, delete the part', async ({ page }) => {
  await deletePart('http://kb.local/rest/kb/bd-thesis-dev.owl#E2ETestBox');
  await page.goto(base() + '/parts');
  const rows = page.locator('[data-testid=parts-table] tbody tr[data-part]');
  await expect(rows.first()).toBeVisible();
  const n = await rows.count();
  const input = page.getByTestId('upload-input');

  await input.setInputFiles({ name: 'broken.ttl', mimeType: 'text/turtle',
    buffer: Buffer.from('@prefix ex: <http://example.org/> .\nex:a ex:b ex:c .\nex:d ex:e "unterminated .\n') });
  await expect(page.getByTestId('upload-error')).toContainText('broken.ttl');
  await expect(page.getByTestId('upload-error')).toContainText(/line 3/);
  await expect(rows).toHaveCount(n);
  await expectAccessible(page, 'the part list with an upload error');

  await input.setInputFiles({ name: 'plain.ttl', mimeType: 'text/turtle',
    buffer: Buffer.from('@prefix ex: <http://example.org/> .\nex:a ex:b ex:c .\n') });
  await expect(page.getByTestId('upload-error')).toContainText('no OntoBREP part');
  await expect(rows).toHaveCount(n);
  await page.screenshot({ path: `${shots}/8-upload-error.png` });

  await input.setInputFiles({ name: 'e2e-box.ttl', mimeType: 'text/turtle', buffer: Buffer.from(boxTurtle()) });
  await expect(rows).toHaveCount(n + 1);
  const row = page.locator('tr[data-part$="#E2ETestBox"]');
  await expect(row).toContainText('E2E test box');
  await expect(row.locator('td[data-label=Faces]')).toHaveText('6');
  await page.screenshot({ path: `${shots}/9-uploaded.png` });
  // it renders
  await row.getByRole('link', { name: 'Annotate' }).click();
  await rendered(page);
  expect((await pixelStats(page, page.locator('app-part-viewer canvas'))).variance).toBeGreaterThan(50);
  await page.goto(base() + '/parts');
  await expect(rows).toHaveCount(n + 1);

  await row.getByRole('button', { name: 'Delete' }).click();
  await expect(page.getByRole('dialog')).toContainText('Delete E2E test box?');
  await expectAccessible(page, 'the delete dialog');
  await page.getByRole('button', { name: 'Delete part' }).click();
  await expect(rows).toHaveCount(n);
  await expect(page.locator('tr[data-part$="#E2ETestBox"]')).toHaveCount(0);
});

test('an upload is written once, in its own graph; a store without REST transactions gets the temporary graph', async ({ page }) => {
  const part = 'http://kb.local/rest/kb/bd-thesis-dev.owl#E2ETxBox';
  const graphsOf = async () => (await select(`SELECT DISTINCT ?g WHERE { GRAPH ?g { <${part}> ?p ?o } }`)).map((r) => r['g']);
  const inDefaultGraph = async () => (await select(`SELECT (COUNT(*) AS ?n) WHERE { <${part}> ?p ?o }`))[0]['n'];
  const leftovers = async () => (await select(`SELECT DISTINCT ?g WHERE { GRAPH ?g { ?s ?p ?o } FILTER STRSTARTS(STR(?g), "urn:upload:") }`)).length;
  await deletePart(part);
  // requests that succeed show as succeeded (DevTools used to list the transaction's POST and COMMIT as net::ERR_ABORTED)
  const failed: string[] = [];
  page.on('requestfailed', (r) => failed.push(`${r.method()} ${r.url()}: ${r.failure()?.errorText}`));
  await page.goto(base() + '/parts');
  const row = page.locator('tr[data-part$="#E2ETxBox"]');
  const input = page.getByTestId('upload-input');

  // the store's transactions: the file's statements in one graph <urn:kb:upload:…>, nothing temporary
  await input.setInputFiles({ name: 'tx-box.ttl', mimeType: 'text/turtle', buffer: Buffer.from(boxTurtle('E2ETxBox', 'E2E transaction box')) });
  await expect(row).toContainText('E2E transaction box');
  const graphs = await graphsOf();
  expect(graphs).toHaveLength(1);
  expect(graphs[0]).toMatch(/^urn:kb:upload:[0-9a-f-]{36}$/);
  expect(await leftovers()).toBe(0);
  expect(failed).toEqual([]);
  await deletePart(part);
  expect(await graphsOf()).toEqual([]);

  // a store that answers 404 to POST …/transactions (a SPARQL endpoint without RDF4J's REST
  // transactions): the older way, a temporary graph moved into the default graph
  await page.route('**/repositories/kb/transactions', (route) =>
    route.request().method() === 'POST' ? route.fulfill({ status: 404, body: 'no transactions here' }) : route.continue());
  await page.reload();
  await input.setInputFiles({ name: 'tx-box.ttl', mimeType: 'text/turtle', buffer: Buffer.from(boxTurtle('E2ETxBox', 'E2E transaction box')) });
  await expect(row).toContainText('E2E transaction box');
  expect(await graphsOf()).toEqual([]);
  expect(Number(await inDefaultGraph())).toBeGreaterThan(0);
  expect(await leftovers()).toBe(0);
  await deletePart(part);
});

test('store errors are shown where the user acted, never a blank screen', async ({ page }) => {
  await page.goto(base() + '/settings');
  await page.getByLabel(/Store URL/).fill('http://127.0.0.1:9/repositories/kb');
  await page.getByRole('button', { name: 'Save' }).click();
  await page.getByRole('link', { name: 'Parts', exact: true }).click();
  await expect(page.getByRole('alert')).toContainText('unreachable');
  await page.goto(base() + '/settings');
  await page.getByRole('button', { name: 'Use the default' }).click();
  await page.getByRole('link', { name: 'Parts', exact: true }).click();
  await expect(page.locator('[data-testid=parts-table] tbody tr[data-part]').first()).toBeVisible();
  // an unknown part in a deep link
  await page.goto(base() + '/parts/' + encodeURIComponent('http://example.org/none#Nothing') + '/annotate');
  await expect(page.getByRole('alert')).toContainText('Part not found');
});
