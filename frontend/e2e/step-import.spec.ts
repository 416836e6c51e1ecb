// STEP files in the GUI: converted by the server's POST /import/step, then the validated
// upload path. The files are made by OpenCascade (step_import.samples, e2e/global-setup.ts); the
// expected conditions and matches are worked out by hand from their geometry (samples.py), as in
// kb-plugin's StepImportEndpointTest.
import { readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { Page, expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { canvasStats, pixelStats } from './pixels';
// @ts-expect-error plain JavaScript module, shared with bench/bench.mjs
import { makeStepSamples, startStepImportService } from './server.mjs';
import { SCHUNK, annotate, deleteParts, deleteStepFile, demoStep, partsInNamespace, partsOfStepFile, stepSample, storeSize } from './store';
import { rendered } from './view';

const base = () => process.env['E2E_BASE_URL']!;
const shots = 'test-results/screenshots';
const rows = (page: Page) => page.locator('[data-testid=parts-table] tbody tr[data-part]');
const row = (page: Page, iri: string) => page.locator(`tr[data-part="${iri}"]`);

/** Browsers give .step files no type: the GUI must say model/step itself. */
async function chooseFile(page: Page, name: string, buffer: Buffer) {
  await page.getByTestId('upload-input').setInputFiles({ name, mimeType: '', buffer });
}

/** Records every text the upload's progress display shows, in order. */
async function recordProgress(page: Page) {
  await page.evaluate(() => {
    const seen: string[] = ((window as unknown as { progressTexts: string[] }).progressTexts = []);
    new MutationObserver(() => {
      const text = document.querySelector('[data-testid=upload-progress]')?.textContent?.replace(/\s+/g, ' ').trim();
      if (text && seen.at(-1) !== text) seen.push(text);
    }).observe(document.body, { subtree: true, childList: true, characterData: true });
  });
  return () => page.evaluate(() => (window as unknown as { progressTexts: string[] }).progressTexts);
}

/**
 * The stage names in the order they were shown ("Step 2 of 4: Uploading… 40 %" → "2/4 Uploading"; the
 * converter's words after " — " are not the stage's name).
 */
function stages(texts: string[]): string[] {
  const out: string[] = [];
  for (const t of texts) {
    const m = /Step (\d) of (\d): (.+?)(?:…| — )/.exec(t);
    const s = m ? `${m[1]}/${m[2]} ${m[3]}` : '';
    if (s && out.at(-1) !== s) out.push(s);
  }
  return out;
}

test('STEP upload: a block with a hole and a pocket is converted, drawn, annotated and planned with the Schunk gripper', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // no request that succeeds shows as failed in DevTools, in the whole upload-annotate-plan run
  const failed: string[] = [];
  page.on('requestfailed', (r) => failed.push(`${r.method()} ${r.url()}: ${r.failure()?.errorText}`));
  // the converted part travels as RDF4J's binary RDF (the store reads it ~7x faster than Turtle)
  // and the list shows the new part without asking the store again (parts/list.rq would share it with the opening)
  const adds: string[] = [];
  let listQueries = 0;
  page.on('request', (r) => {
    if (/[?&]action=ADD/.test(r.url())) adds.push(r.headers()['content-type'] ?? '');
    if (r.headers()['content-type']?.startsWith('application/x-www-form-urlencoded')
      && new URLSearchParams(r.postData() ?? '').get('query')?.includes('AS ?annotated')) listQueries += 1;
  });
  const step = stepSample('block.step');
  await deleteStepFile(step);
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  const n = await rows(page).count();
  const listed = listQueries;
  expect(listed).toBeGreaterThan(0); // the page's own list: the query is recognised
  const progress = await recordProgress(page);
  // the extension in capitals: .STEP is a STEP file too
  await chooseFile(page, 'Block.STEP', step);
  const done = page.getByTestId('upload-done');
  await expect(done).toContainText('Block.STEP: added Block with hole and pocket.');
  // one progress display that named every stage, in order
  expect(stages(await progress())).toEqual(['1/4 Converting the STEP file to OntoBREP', '2/4 Uploading',
    '3/4 Checking the file for OntoBREP parts', '4/4 Adding the part to the store']);
  expect(adds).toEqual(['application/x-binary-rdf']);
  expect(listQueries).toBe(listed);
  await expect(rows(page)).toHaveCount(n + 1);
  const [iri] = [...(await partsOfStepFile(step)).keys()];
  // 12 faces: 11 planes and the bore
  await expect(row(page, iri).locator('td[data-label=Faces]')).toHaveText('12');
  await expect(row(page, iri)).toHaveClass(/fresh/);
  await expect(page.getByTestId('import-warnings')).toHaveCount(0);
  await expectAccessible(page, 'the part list after a STEP upload');
  await page.screenshot({ path: `${shots}/20-step-uploaded.png` });

  // on into the Annotator: the way on has the focus
  await expect(page.getByRole('link', { name: 'Next: mark its noGrasp faces in the Annotator' })).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page).toHaveURL(/\/annotate$/);
  expect(decodeURIComponent(page.url())).toContain(iri);
  await rendered(page);
  const canvas = page.locator('app-part-viewer canvas');
  expect((await pixelStats(page, canvas, `${shots}/21-step-annotator.png`)).variance).toBeGreaterThan(50);
  // drawn: the part covers a good share of the view
  const drawn = await canvasStats(page);
  const size = await canvas.evaluate((c: HTMLCanvasElement) => c.width * c.height);
  expect(drawn.area / size).toBeGreaterThan(0.05);
  await expect(page.getByTestId('face-list').locator('li')).toHaveCount(12);
  await expect(page.getByTestId('face-list')).toContainText('cylinder');
  await page.getByRole('button', { name: 'Find the geometric conditions' }).click();

  // the conditions, counted by hand: outwards pairs x, y, z, floor/bottom, x = 0/wall 35, wall 50/x = 60,
  // y = 0/wall 8, wall 32/y = 40; inwards the pocket's walls 15 and 24 apart; the bore; 11 planar faces
  await expect(page.getByTestId('categories')).toBeVisible({ timeout: 60_000 });
  const count = (cls: string) => page.locator(`section.category[data-class=${cls}] [data-testid=count]`);
  await expect(count('TwoParallelPlanarFacesOutwards')).toHaveText('8');
  await expect(count('TwoParallelPlanarFacesInwards')).toHaveText('2');
  await expect(count('CylindricalFaceInwards')).toHaveText('1');
  await expect(count('CylindricalFaceOutwards')).toHaveText('0');
  await expect(count('PlanarFaceOutwards')).toHaveText('11');
  await expectAccessible(page, 'the Annotator of a STEP part, step 2');

  // planned: the Schunk gripper (outside 0-110 mm, inside 20-130 mm, bore 8-63 mm): the 8 outwards pairs,
  // the 24 mm slot and the bore are valid, the 15 mm slot is too narrow
  await page.getByRole('button', { name: 'Grasp Planner' }).click();
  await expect(page).toHaveURL(/\/plan/);
  await page.getByTestId('gripper-select').selectOption(SCHUNK);
  await expect(page.getByTestId('status')).toHaveText('10 valid matches (1 invalid)', { timeout: 60_000 });
  await expect(page.getByTestId('match')).toHaveCount(10);
  // ranked by the plan, the first match is an executable one (the bore's is not: the fingers would hit the
  // part and the table), drawn with the gripper at its best pose and its faces and pads in orange
  await page.getByRole('button', { name: 'By feasibility score' }).click();
  await page.getByTestId('match').first().click();
  await expect(page.getByTestId('executable')).toBeVisible({ timeout: 60_000 });
  await rendered(page);
  await page.waitForFunction(() => !document.querySelector('.progress'));
  await page.waitForTimeout(500);
  const planned = await pixelStats(page, canvas, `${shots}/22-step-planner.png`);
  expect(planned.variance).toBeGreaterThan(50);
  expect(planned.orange).toBeGreaterThan(300);
  await expectAccessible(page, 'the Grasp Planner of a STEP part');
  expect(errors).toEqual([]);
  expect(failed).toEqual([]);
  await deleteStepFile(step);
});

test('a large STEP file: the converter says what it does and how far, with a bar; the upload ends as before', async ({ page }) => {
  // 38 plates of 106 faces each (38 parts): OpenCascade reads it for seconds, then meshing and writing its
  // 4,028 faces take ~2 s more, counted, which the GUI's polls (every 0.5 s) cannot miss
  const dir: string = makeStepSamples(['bench-spread-4028.step']);
  const step = readFileSync(join(dir, 'bench-spread-4028.step'));
  rmSync(dir, { recursive: true, force: true });
  const failed: string[] = [];
  page.on('requestfailed', (r) => failed.push(`${r.method()} ${r.url()}: ${r.failure()?.errorText}`));
  const consoleErrors: string[] = [];
  page.on('console', (m) => m.type() === 'error' && consoleErrors.push(m.text()));
  const polls: number[] = [];
  let namespace = '';
  page.on('response', (r) => {
    if (r.url().includes('/import/step/progress?')) polls.push(r.status());
    else if (r.url().includes('/import/step?')) namespace = r.headers()['x-import-namespace'] ?? '';
  });
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  const n = await rows(page).count();
  // every text of the progress line, with whether it had a bar and the bar's value then
  await page.evaluate(() => {
    const seen: { text: string; bar: number | null }[] = ((window as unknown as { shown: typeof seen }).shown = []);
    new MutationObserver(() => {
      const line = document.querySelector('[data-testid=upload-progress]');
      const text = line?.textContent?.replace(/\s+/g, ' ').trim();
      const bar = line?.querySelector<HTMLProgressElement>('[data-testid=conversion-progress]');
      if (text && seen.at(-1)?.text !== text) seen.push({ text, bar: bar ? bar.value : null });
    }).observe(document.body, { subtree: true, childList: true, characterData: true, attributes: true });
  });
  await chooseFile(page, 'plates.step', step);
  const done = page.getByTestId('upload-done');
  await expect(done).toContainText('plates.step: added', { timeout: 120_000 });
  await expect(done).toContainText('(38 parts, highlighted in the list)');
  const shown = await page.evaluate(() => (window as unknown as { shown: { text: string; bar: number | null }[] }).shown);
  const converting = 'Step 1 of 4: Converting the STEP file to OntoBREP';
  // the converter's own stage, in its words
  expect(shown.some((s) => s.text.startsWith(`${converting} — reading the STEP file`)), JSON.stringify(shown)).toBe(true);
  // and its counts, with the bar at their share
  const counted = shown.filter((s) => new RegExp(`^${converting} — (joining|meshing|writing) faces [\\d,]+ of 4,028 \\(\\d+ %\\), part \\d+ of 38`).test(s.text));
  expect(counted.length, JSON.stringify(shown)).toBeGreaterThan(0);
  for (const s of counted) {
    const [through, total] = /faces ([\d,]+) of ([\d,]+)/.exec(s.text)!.slice(1).map((count) => Number(count.replace(/,/g, '')));
    expect(s.bar, s.text).toBeCloseTo(through / total, 6);
  }
  // the upload's stages as before
  expect(stages(shown.map((s) => s.text))).toEqual([`1/4 Converting the STEP file to OntoBREP`, '2/4 Uploading',
    '3/4 Checking the file for OntoBREP parts', '4/4 Adding the part to the store']);
  // the polls answered, none failed, nothing in the console
  expect(polls.length).toBeGreaterThan(0);
  expect(polls.every((status) => status === 200), String(polls)).toBe(true);
  expect(failed).toEqual([]);
  expect(consoleErrors).toEqual([]);
  await expect(rows(page)).toHaveCount(n + 38);
  const polled = polls.length;
  expect(namespace).not.toBe('');
  await deleteParts([...(await partsInNamespace(namespace)).keys()]);
  expect((await partsInNamespace(namespace)).size).toBe(0);
  // the polling ended with the conversion: none while the list was checked and the parts deleted
  expect(polls.length).toBe(polled);
});

test('bad STEP files: a readable error, nothing stored; an unreachable import points to Settings', async ({ page }) => {
  const block = stepSample('block.step');
  await deleteStepFile(block);
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  const n = await rows(page).count();
  const before = await storeSize();
  const error = page.getByTestId('upload-error');
  const bad: [string, Buffer, string][] = [
    ['half.stp', block.subarray(0, Math.floor(block.length / 2)), 'half.stp: Refused by the STEP import: the STEP file is truncated'],
    ['notes.step', Buffer.from('these are my notes, not a CAD file\n'), 'notes.step: Refused by the STEP import: not a STEP file'],
    ['wire.step', stepSample('wire-only.step'), 'wire.step: Refused by the STEP import: the STEP file contains no solid and no face'],
    // an empty file is said before anything is sent (it used to get "send the STEP file as the body")
    ['empty.step', Buffer.alloc(0), 'empty.step: the file is empty (0 bytes): export it from the CAD system again, or choose another file'],
  ];
  for (const [name, buffer, message] of bad) {
    await chooseFile(page, name, buffer);
    await expect(error).toContainText(message);
    await expect(page.getByTestId('upload-progress')).toHaveCount(0);
    await expect(rows(page)).toHaveCount(n);
    expect(await storeSize(), name).toBe(before);
  }
  // the converter's reason, not the store's: no link to the store URL
  await expect(error.getByRole('link', { name: /Settings/ })).toHaveCount(0);
  await page.screenshot({ path: `${shots}/23-step-refused.png` });
  await expectAccessible(page, 'the part list with a refused STEP file');

  // an import URL where nothing answers
  await page.goto(base() + '/settings');
  await page.getByLabel(/STEP import URL/).fill('http://127.0.0.1:9/import/step');
  await page.getByRole('button', { name: 'Save' }).click();
  await expect(page.getByRole('status').filter({ hasText: /^Saved: / })).toContainText('STEP import: http://127.0.0.1:9/import/step');
  await page.getByRole('link', { name: 'Parts', exact: true }).click();
  await chooseFile(page, 'block.step', block);
  await expect(error).toContainText('block.step: The STEP import at http://127.0.0.1:9/import/step is unreachable');
  await expect(rows(page)).toHaveCount(n);
  expect(await storeSize()).toBe(before);
  await expectAccessible(page, 'the part list with the STEP import unreachable');
  await error.getByRole('link', { name: 'Check the STEP import URL in Settings' }).click();
  await expect(page).toHaveURL(/settings/);
  await page.getByLabel(/STEP import URL/).fill('');
  await page.getByRole('button', { name: 'Save' }).click();
  await expect(page.getByRole('status').filter({ hasText: /^Saved: / })).toContainText('STEP import: /import/step (the default)');
});

test('re-imports: the demo STEP file is refused with "replace" offered; an assembly adds all its parts and replaces them', async ({ page }) => {
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  const n = await rows(page).count();
  const before = await storeSize();
  // the demo part comes from this very file: the same namespace, nothing sent to the store
  await chooseFile(page, 'pillow-block.step', demoStep());
  const exists = page.getByTestId('upload-exists');
  await expect(exists).toContainText('pillow-block.step: Pillow block is already in the store (imported from the same STEP file); nothing was added.');
  await expect(exists.getByRole('button', { name: 'Replace the stored part' })).toBeVisible();
  await expect(page.getByTestId('upload-done')).toHaveCount(0);
  await expect(rows(page)).toHaveCount(n);
  expect(await storeSize()).toBe(before);
  await expectAccessible(page, 'the part list with a re-imported STEP file');
  await exists.getByRole('button', { name: 'Keep it as it is' }).click();
  await expect(exists).toHaveCount(0);

  // an assembly of a base and a pin placed twice: two parts, both in the list, on to the first
  const assembly = stepSample('assembly.step');
  await deleteStepFile(assembly);
  await page.reload();
  await expect(rows(page)).toHaveCount(n);
  await chooseFile(page, 'fixture.step', assembly);
  const done = page.getByTestId('upload-done');
  await expect(done).toContainText('fixture.step: added Base, Pin (2 parts, highlighted in the list).');
  await expect(rows(page)).toHaveCount(n + 2);
  const parts = await partsOfStepFile(assembly);
  expect([...parts.values()].sort()).toEqual(['Base', 'Pin']);
  const [baseIri, pinIri] = ['Base', 'Pin'].map((label) => [...parts].find(([, l]) => l === label)![0]);
  await expect(row(page, baseIri)).toHaveClass(/fresh/);
  await expect(row(page, pinIri)).toHaveClass(/fresh/);
  // the base is a 100 x 50 x 10 box, the pin a cylinder (3 faces)
  await expect(row(page, baseIri).locator('td[data-label=Faces]')).toHaveText('6');
  await expect(row(page, pinIri).locator('td[data-label=Faces]')).toHaveText('3');
  await expectAccessible(page, 'the part list after an assembly upload');
  await page.screenshot({ path: `${shots}/24-step-assembly.png` });

  // the same assembly again, after the base was annotated: refused, then replaced at the operator's word
  await annotate(baseIri);
  await page.reload();
  await expect(row(page, baseIri)).toContainText('yes');
  await chooseFile(page, 'fixture.step', assembly);
  await expect(exists).toContainText('fixture.step: Base, Pin are already in the store (imported from the same STEP file); nothing was added.');
  const progress = await recordProgress(page);
  await exists.getByRole('button', { name: 'Replace the stored parts' }).click();
  await expect(done).toContainText('fixture.step: added Base, Pin');
  expect(stages(await progress())).toEqual(['1/5 Reading the converted file', '2/5 Uploading', '3/5 Checking the file for OntoBREP parts',
    '4/5 Removing the stored version', '5/5 Adding the part to the store']);
  await expect(rows(page)).toHaveCount(n + 2);
  // replaced: the stored copy with its conditions is gone, the new one not annotated yet
  await expect(row(page, baseIri).locator('td[data-label=Annotated]')).toHaveText('no');
  await page.getByRole('link', { name: 'Next: mark the noGrasp faces of Base in the Annotator' }).click();
  await expect(page.getByTestId('crumb-part')).toHaveText('Base');
  await rendered(page);
  expect((await pixelStats(page, page.locator('app-part-viewer canvas'))).variance).toBeGreaterThan(50);
  await deleteStepFile(assembly);
});

test('the STEP import\'s warnings are shown with the added part', async ({ page }) => {
  // six faces of a cube and a seventh of zero area, without a solid
  const sliver = stepSample('sliver-surface-model.step');
  await deleteStepFile(sliver);
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  await chooseFile(page, 'sliver.step', sliver);
  await expect(page.getByTestId('upload-done')).toContainText('sliver.step: added Cube faces and a sliver.');
  const warnings = page.getByTestId('import-warnings');
  await expect(warnings).toContainText('The STEP import says about sliver.step:');
  await expect(warnings.locator('li')).toHaveCount(2);
  await expect(warnings).toContainText('do not close into a solid');
  await expect(warnings).toContainText('could not be triangulated by OpenCascade');
  await expectAccessible(page, 'the part list with the STEP import\'s warnings');
  await deleteStepFile(sliver);
});

test('a cylinder an exporter wrote in halves, named "(Unsaved)": one face, labelled after the file, the import\'s report shown', async ({ page }) => {
  // step_import.samples: a Ø40 × 50 cylinder as two half cylinders with half discs (6 faces in the file)
  const step = stepSample('unnamed-split-cylinder.step');
  await deleteStepFile(step);
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  await chooseFile(page, 'nema17-rod.step', step);
  await expect(page.getByTestId('upload-done')).toContainText('nema17-rod.step: added nema17-rod.');
  const [iri] = [...(await partsOfStepFile(step)).keys()];
  // the lateral face whole, the two discs whole: 3 faces
  await expect(row(page, iri).locator('td[data-label=Faces]')).toHaveText('3');
  const report = page.getByTestId('import-report');
  await expect(report).toContainText('The STEP import made nema17-rod.step as its designer drew it:');
  await expect(report.locator('li')).toHaveText(['nema17-rod: 3 faces of the file lay on one surface with others and were joined to them '
    + '(a cylinder written in halves is one face): 3 faces']);
  await expect(page.getByTestId('import-warnings')).toHaveCount(0);
  await expectAccessible(page, 'the part list with the STEP import\'s report');
  await deleteStepFile(step);
});

test('the STEP import as its own service (beside a stock RDF4J Server): its URL in Settings, CORS, its body limit, switched off', async ({ page }) => {
  type Service = { url: string; stop(): Promise<void> };
  // two StepImportServer processes on other origins than the GUI's, which they allow (CORS_ORIGINS)
  const own: Service = await startStepImportService({ CORS_ORIGINS: base(), MAX_BODY_BYTES: '100000' });
  const off: Service = await startStepImportService({ CORS_ORIGINS: base(), STEP_IMPORT: 'off' });
  const shaft = stepSample('shaft.step');
  try {
    await deleteStepFile(shaft);
    await page.goto(base() + '/settings');
    const field = page.getByLabel(/STEP import URL/);
    await field.fill(own.url);
    await page.getByRole('button', { name: 'Test connection' }).click();
    await expect(page.getByTestId('import-status')).toHaveText(`The STEP import at ${own.url} answers (not saved yet)`);
    await page.getByRole('button', { name: 'Save' }).click();
    await expect(page.getByRole('status').filter({ hasText: /^Saved: / })).toContainText(`STEP import: ${own.url}`); // the notices of a Test connection before go with the next render

    await page.getByRole('link', { name: 'Parts', exact: true }).click();
    await expect(rows(page).first()).toBeVisible();
    const n = await rows(page).count();
    const before = await storeSize();
    // over the service's body limit (100,000 bytes): 413, in words
    await chooseFile(page, 'big.step', Buffer.concat([shaft, Buffer.alloc(150_000, 0x20)]));
    const error = page.getByTestId('upload-error');
    await expect(error).toContainText('big.step: The file is larger than the STEP import accepts (413): request body exceeds the limit of 100000 bytes');
    expect(await storeSize()).toBe(before);
    // converted there, stored here
    await chooseFile(page, 'shaft.step', shaft);
    await expect(page.getByTestId('upload-done')).toContainText('shaft.step: added Shaft with bore and cone.');
    await expect(rows(page)).toHaveCount(n + 1);
    const [iri] = [...(await partsOfStepFile(shaft)).keys()];
    // bottom and top annuli, the shaft, the cone, the bore
    await expect(row(page, iri).locator('td[data-label=Faces]')).toHaveText('5');

    // an import switched off (STEP_IMPORT=off): 503 with its reason, and the way to the setting
    await page.goto(base() + '/settings');
    await field.fill(off.url);
    await page.getByRole('button', { name: 'Test connection' }).click();
    await expect(page.getByTestId('import-error')).toContainText('switched off');
    await page.getByRole('button', { name: 'Save' }).click();
    await page.getByRole('link', { name: 'Parts', exact: true }).click();
    const stored = await storeSize();
    await chooseFile(page, 'block.step', stepSample('block.step'));
    await expect(error).toContainText('block.step: The STEP import is unavailable or took longer than its time limit (503): the STEP import is switched off');
    await expect(error.getByRole('link', { name: 'Check the STEP import URL in Settings' })).toBeVisible();
    expect(await storeSize()).toBe(stored);
    await expectAccessible(page, 'the part list with the STEP import switched off');
  } finally {
    await page.goto(base() + '/settings');
    await page.getByRole('button', { name: 'Use the default' }).click();
    await own.stop();
    await off.stop();
    await deleteStepFile(shaft);
  }
});
