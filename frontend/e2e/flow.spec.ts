// The operator's flow: every test makes its own parts.
import { Page, expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { rendered } from './view';
import { boxTurtle } from './parts';
import { G, SCHUNK, addBox, annotate, boxFaces, deletePart, setNoGrasp } from './store';

const base = () => process.env['E2E_BASE_URL']!;
const annotator = (iri: string) => `${base()}/parts/${encodeURIComponent(iri)}/annotate`;
const planner = (iri: string, query = '') => `${base()}/parts/${encodeURIComponent(iri)}/plan${query}`;
const chips = (page: Page) => page.locator('[data-testid=nograsp-list] button');
const rows = (page: Page) => page.locator('[data-testid=parts-table] tbody tr[data-part]');

async function uploadFile(page: Page, name: string, text: string) {
  await page.getByTestId('upload-input').setInputFiles({ name, mimeType: 'text/turtle', buffer: Buffer.from(text) });
}

test('6 · an upload leads on to the Annotator; a part already in the store is never "added" again', async ({ page }) => {
  const iri = G + 'E2EUpload6';
  await deletePart(iri);
  const turtle = boxTurtle('E2EUpload6', 'E2E upload six');
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  const n = await rows(page).count();
  await uploadFile(page, 'six.ttl', turtle);
  await expect(page.getByRole('status').filter({ hasText: 'six.ttl: added' })).toBeVisible();
  await expect(rows(page)).toHaveCount(n + 1);
  await expect(page.getByTestId('upload-done')).toContainText('six.ttl: added E2E upload six');
  await expectAccessible(page, 'the part list after an upload');
  // the way on is focused: Enter opens the new part's Annotator
  const next = page.getByRole('link', { name: /Next: mark its noGrasp faces/ });
  await expect(next).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page).toHaveURL(/E2EUpload6\/annotate$/);
  await rendered(page);
  // the same file again: said so, nothing added; open it, or replace it
  await page.goto(base() + '/parts');
  await uploadFile(page, 'six.ttl', turtle);
  const exists = page.getByTestId('upload-exists');
  await expect(exists).toContainText('E2E upload six is already in the store; nothing was added');
  await expect(page.getByTestId('upload-done')).toHaveCount(0);
  await expect(rows(page)).toHaveCount(n + 1);
  await expectAccessible(page, 'the part list with a duplicate upload');
  await exists.getByRole('link', { name: 'Open the stored part' }).click();
  await expect(page).toHaveURL(/annotate/);
  await page.goto(base() + '/parts');
  await uploadFile(page, 'six.ttl', turtle);
  await page.getByRole('button', { name: 'Replace the stored part' }).click();
  await expect(page.getByTestId('upload-done')).toContainText('added E2E upload six');
  await expect(rows(page)).toHaveCount(n + 1);
  await expect(page.locator(`tr[data-part="${iri}"] td[data-label=Faces]`)).toHaveText('6');
  await deletePart(iri);
});

test('7 · noGrasp picks not applied yet survive the breadcrumb, Back and a reload', async ({ page }) => {
  const b = await addBox('E2EFlow7', 'E2E flow seven');
  await page.goto(base() + '/parts');
  await page.goto(annotator(b.iri));
  await rendered(page);
  // a face picked in 3D (the centre of the view is on the part)
  const c = (await page.locator('app-part-viewer canvas').boundingBox())!;
  await page.mouse.click(c.x + c.width / 2, c.y + c.height / 2);
  await expect(chips(page)).toHaveCount(1);
  const picked = (await chips(page).first().textContent())!.replace('×', '').trim();
  await page.locator('.crumbs').getByRole('link', { name: 'Parts' }).click();
  await expect(page).toHaveURL(/\/parts$/);
  await page.goBack();
  await rendered(page);
  await expect(chips(page)).toHaveCount(1);
  await expect(chips(page).first()).toContainText(picked);
  await expect(page.getByTestId('draft-notice')).toContainText('not applied yet');
  const other = picked === 'Face 3' ? 'Face 4' : 'Face 3';
  await page.getByRole('checkbox', { name: new RegExp(`^${other} ·`) }).check();
  await page.reload();
  await rendered(page);
  await expect(chips(page)).toHaveCount(2);
  await expect(chips(page).filter({ hasText: picked })).toHaveCount(1);
  await expect(chips(page).filter({ hasText: other })).toHaveCount(1);
  await expectAccessible(page, 'the Annotator with a restored draft');
  // discarding goes back to the store's flags
  await page.getByRole('button', { name: 'Discard them' }).click();
  await expect(chips(page)).toHaveCount(0);
  await deletePart(b.iri);
});

test('8 · reopening an annotated part shows its conditions at once; Apply only when the noGrasp set changed', async ({ page }) => {
  const b = await addBox('E2EFlow8', 'E2E flow eight');
  await setNoGrasp(boxFaces(b), [b.face(2)]);
  await annotate(b.iri);
  const updates: string[] = [];
  page.on('request', (r) => r.method() === 'POST' && r.url().includes('/statements') && updates.push(r.url()));
  await page.goto(annotator(b.iri));
  await expect(page.locator('section.category[data-class=TwoParallelPlanarFacesOutwards] [data-testid=count]')).toHaveText('3');
  await expect(page.locator('section.category[data-class=PlanarFaceOutwards] [data-testid=count]')).toHaveText('6');
  await rendered(page);
  expect(updates).toEqual([]);
  await page.getByRole('button', { name: 'Back to noGrasp faces' }).click();
  await expect(chips(page)).toHaveText([/Face 2/]);
  const apply = page.getByTestId('apply');
  await expect(apply).toHaveText('Show the geometric conditions');
  await apply.click();
  await expect(page.locator('[data-testid=categories]')).toBeVisible();
  expect(updates).toEqual([]);
  await page.getByRole('button', { name: 'Back to noGrasp faces' }).click();
  await page.getByRole('checkbox', { name: /^Face 4 ·/ }).check();
  await expect(apply).toHaveText('Save noGrasp faces, find the conditions');
  await page.getByRole('checkbox', { name: /^Face 4 ·/ }).uncheck();
  await expect(apply).toHaveText('Show the geometric conditions');
  await deletePart(b.iri);
});

test('10 · plain words with units: reasons, ranges, hover labels, the part\'s label in the breadcrumb', async ({ page }) => {
  const b = await addBox('E2EFlow10', 'E2E words box', [150, 20, 10]);
  await annotate(b.iri);
  await page.goto(planner(b.iri, '?gripper=' + encodeURIComponent(SCHUNK) + '&invalid=1'));
  await expect(page.getByTestId('status')).toHaveText('2 valid matches (1 invalid)', { timeout: 60_000 });
  await expect(page.locator('.crumbs')).toContainText('E2E words box');
  // the 150 mm pair does not fit a jaw that closes on 0-110 mm (hand-checked against the Schunk's PlanarClosingRange)
  await expect(page.locator('.reason')).toHaveText(['✗ jaw opening needed: 150 mm; this gripper opens 0–110 mm from outside']);
  const panel = page.locator('aside.panel');
  await expect(panel).toContainText('opens 0–110 mm from outside');
  await expect(panel).toContainText('opens 20–130 mm from inside');
  await expect(panel).not.toContainText('distanceEuclidean');
  expect(await panel.textContent()).not.toMatch(/\d\.00 mm/);
  await page.goto(annotator(b.iri));
  await expect(page.locator('.crumbs')).toContainText('E2E words box');
  await expect(page.locator('aside.panel')).toContainText('distance 150 mm');
  await rendered(page);
  const c = (await page.locator('app-part-viewer canvas').boundingBox())!;
  await page.mouse.move(c.x + c.width / 2, c.y + c.height / 2);
  await expect(page.locator('app-part-viewer .hover-name')).toHaveText(/^\s*Face \d · plane\s*$/);
  await deletePart(b.iri);
});

test('11 · Settings: "Test connection" tries the URLs as typed; Save refuses what is not an http(s) URL', async ({ page }) => {
  await page.goto(base() + '/settings');
  const field = page.getByLabel(/Store URL/);
  const importField = page.getByLabel(/STEP import URL/);
  await field.fill('http://127.0.0.1:9/repositories/kb');
  await page.getByRole('button', { name: 'Test connection' }).click();
  const storeAlert = page.getByRole('alert').filter({ hasText: 'the store at' });
  await expect(storeAlert).toContainText('127.0.0.1:9');
  await expect(storeAlert).toContainText('unreachable');
  // the STEP import's default follows the store URL as typed: the same origin
  await expect(page.getByTestId('import-error')).toContainText('The STEP import at http://127.0.0.1:9/import/step is unreachable');
  await expect(page.locator('.store')).toContainText('Store: /repositories/kb');
  await field.fill('/repositories/kb');
  await page.getByRole('button', { name: 'Test connection' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Connected' })).toContainText('Connected to /repositories/kb');
  await expect(page.getByTestId('import-status')).toHaveText('The STEP import at /import/step answers');
  for (const bad of ['ftp://example.org/kb', 'javascript:alert(1)', 'repositories kb']) {
    await field.fill(bad);
    await page.getByRole('button', { name: 'Save' }).click();
    await expect(page.getByTestId('url-invalid')).toContainText('Not saved');
    await expect(page.locator('.store')).toContainText('Store: /repositories/kb');
  }
  await field.fill('/repositories/kb');
  await importField.fill('ftp://example.org/import/step');
  await page.getByRole('button', { name: 'Save' }).click();
  await expect(page.getByTestId('import-url-invalid')).toContainText('Not saved');
  await page.screenshot({ path: 'test-results/screenshots/11-settings-refused.png' });
  await expectAccessible(page, 'Settings with a refused URL');
  // a path that is not the import: said so
  await importField.fill('/repositories/kb/size');
  await page.getByRole('button', { name: 'Test connection' }).click();
  await expect(page.getByTestId('import-error')).toContainText('/repositories/kb/size');
  await importField.fill(base() + '/import/step');
  await field.fill('http://127.0.0.1:7200/repositories/kb');
  await page.getByRole('button', { name: 'Save' }).click();
  await expect(page.locator('.store')).toContainText('Store: http://127.0.0.1:7200/repositories/kb');
  await expect(page.getByRole('status').filter({ hasText: /^Saved: / })).toContainText(`STEP import: ${base()}/import/step`);
  await page.getByRole('button', { name: 'Use the default' }).click();
  await expect(page.locator('.store')).toContainText('Store: /repositories/kb');
  await expect(importField).toHaveValue('');
});

test('12 · states that mislead no more: store down, not annotated, deleted or malformed parts', async ({ page }) => {
  const b = await addBox('E2EFlow12', 'E2E flow twelve');
  await page.goto(base() + '/settings');
  await page.getByLabel(/Store URL/).fill('http://127.0.0.1:9/repositories/kb');
  await page.getByRole('button', { name: 'Save' }).click();
  await page.getByRole('link', { name: 'Parts', exact: true }).click();
  await expect(page.getByRole('alert')).toContainText('unreachable');
  await expect(page.getByText('No parts in the store yet')).toHaveCount(0);
  const listError = page.getByTestId('list-error');
  await expectAccessible(page, 'the part list with the store down');
  await listError.getByRole('link', { name: /Settings/ }).click();
  await expect(page).toHaveURL(/settings/);
  await page.goto(annotator(b.iri));
  await expect(page.getByRole('alert')).toContainText('unreachable');
  await expect(page.getByRole('alert').getByRole('link', { name: /Settings/ })).toBeVisible();
  await page.goto(base() + '/settings');
  await page.getByRole('button', { name: 'Use the default' }).click();
  // "Plan grasps" on a part that is not annotated leads to the Annotator
  await page.getByRole('link', { name: 'Parts', exact: true }).click();
  await page.locator(`tr[data-part="${b.iri}"]`).getByRole('link', { name: 'Plan grasps' }).click();
  await expect(page).toHaveURL(/annotate/);
  await expect(page.getByTestId('annotate-first')).toBeVisible();
  await page.goto(planner(b.iri));
  await expect(page.getByTestId('not-annotated').getByRole('link', { name: 'Annotate it first' })).toBeVisible();
  // deleted, unknown and malformed parts: a plain "part not found"
  await deletePart(b.iri);
  for (const id of [b.iri, 'http://example.org/none#Nothing', 'not an iri>{}']) {
    for (const url of [annotator(id), planner(id)]) {
      await page.goto(url);
      await expect(page.getByTestId('not-found')).toContainText('Part not found');
      await expect(page.locator('main')).not.toContainText(/SPARQL|failed \(|not an IRI/);
    }
  }
  await expectAccessible(page, 'the Planner of a part that is not there');
});

test('13 · upload errors give the position once: line and column', async ({ page }) => {
  await page.goto(base() + '/parts');
  const error = page.getByTestId('upload-error');
  await uploadFile(page, 'truncated.ttl', '@prefix ex: <http://example.org/> .\nex:a ex:b ');
  await expect(error).toContainText('truncated.ttl');
  await expect(error).toContainText(/\(line 2, column \d+\)/);
  await uploadFile(page, 'garbage.ttl', 'garbage here %%\n');
  await expect(error).toContainText('garbage.ttl');
  await expect(error).toContainText(/line 1\b/);
  expect(((await error.textContent()) ?? '').match(/line/g)?.length).toBe(1);
  await uploadFile(page, 'broken.ttl', '@prefix ex: <http://example.org/> .\nex:a ex:b ex:c .\nex:d ex:e "unterminated .\n');
  await expect(error).toContainText('broken.ttl');
  expect(((await error.textContent()) ?? '').match(/line 3/g)?.length).toBe(1);
});

test('14 · delete: a danger-styled confirm, the backdrop closes the dialog, a notice when done', async ({ page }) => {
  const b = await addBox('E2EFlow14', 'E2E flow fourteen');
  await page.goto(base() + '/parts');
  const row = page.locator(`tr[data-part="${b.iri}"]`);
  await row.getByRole('button', { name: 'Delete' }).click();
  const dialog = page.getByRole('dialog');
  await expect(dialog).toBeVisible();
  const confirm = dialog.getByRole('button', { name: 'Delete part' });
  // --danger #b42318 as the background, white text
  expect(await confirm.evaluate((e) => getComputedStyle(e).backgroundColor)).toBe('rgb(180, 35, 24)');
  await page.mouse.click(5, 5);
  await expect(dialog).toBeHidden();
  await expect(row).toBeVisible();
  await row.getByRole('button', { name: 'Delete' }).click();
  await confirm.click();
  await expect(page.getByTestId('delete-done')).toHaveText('Deleted E2E flow fourteen.');
  await expect(row).toHaveCount(0);
  await expectAccessible(page, 'the part list after a delete');
});

test('15 · planner choices are history entries: Back undoes them', async ({ page }) => {
  const b = await addBox('E2EFlow15', 'E2E flow fifteen');
  await annotate(b.iri);
  await page.goto(planner(b.iri));
  await page.getByTestId('gripper-select').selectOption(SCHUNK);
  await expect(page.getByTestId('status')).toHaveText('3 valid matches (0 invalid)', { timeout: 60_000 });
  await page.getByRole('button', { name: 'By feasibility score' }).click();
  await expect(page).toHaveURL(/view=score/);
  await page.getByTestId('match').nth(1).click();
  await expect(page).toHaveURL(/match=/);
  await expect(page.getByTestId('match').nth(1)).toHaveAttribute('aria-pressed', 'true');
  await page.goBack();
  await expect(page).not.toHaveURL(/match=/);
  await expect(page.getByTestId('match').first()).toHaveAttribute('aria-pressed', 'true');
  await page.goBack();
  await expect(page).not.toHaveURL(/view=score/);
  await expect(page.getByTestId('by-category')).toBeVisible();
  await page.goBack();
  await expect(page).not.toHaveURL(/gripper=/);
  await expect(page.getByTestId('gripper-select')).toHaveValue('');
  await deletePart(b.iri);
});

test('16 · the planner\'s headings do not skip a level; greyed entries keep AA contrast (axe-core)', async ({ page }) => {
  const b = await addBox('E2EFlow16', 'E2E flow sixteen');
  await setNoGrasp(boxFaces(b), [b.face(3)]);
  await annotate(b.iri);
  await page.goto(planner(b.iri, '?gripper=' + encodeURIComponent(SCHUNK) + '&invalid=1'));
  await expect(page.getByTestId('status')).toHaveText('2 valid matches (1 invalid)', { timeout: 60_000 });
  const levels = await page.locator('main h1, main h2, main h3, main h4').evaluateAll((hs) => hs.map((h) => Number(h.tagName[1])));
  for (let i = 1; i < levels.length; i++) expect(levels[i] - levels[i - 1]).toBeLessThanOrEqual(1);
  await expectAccessible(page, 'the Grasp Planner by category with invalid matches');
  await page.getByRole('button', { name: 'By feasibility score' }).click();
  await expectAccessible(page, 'the Grasp Planner by score with invalid matches');
  await page.goto(annotator(b.iri));
  await expect(page.locator('button.condition.nograsp').first()).toBeVisible();
  await expectAccessible(page, 'the Annotator with greyed noGrasp conditions');
  await page.getByRole('button', { name: 'Back to noGrasp faces' }).click();
  await expectAccessible(page, 'the Annotator, step 1 of an annotated part');
  await deletePart(b.iri);
});
