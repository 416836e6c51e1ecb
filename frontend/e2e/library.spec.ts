// The part library as a CAD/PLM user reads it: a picture of each part, its name, the file it came
// from and when it was added, an assembly's parts together under it, the IRI on demand (Copy IRI).
import { Locator, Page, expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { boxTurtle } from './parts';
import { G, addBox, deletePart, deleteStepFile, partsOfStepFile, stepSample } from './store';

const base = () => process.env['E2E_BASE_URL']!;
const rows = (page: Page) => page.locator('[data-testid=parts-table] tbody tr[data-part]');
const row = (page: Page, iri: string) => page.locator(`tr[data-part="${iri}"]`);
const cell = (r: Locator, label: string) => r.locator(`td[data-label="${label}"]`);

/** Today as the page writes dates ("Dec 22, 2026" in the test browser's locale). */
const today = (page: Page) => page.evaluate(() => new Intl.DateTimeFormat(undefined, { dateStyle: 'medium' }).format(new Date()));

/** Waits until every listed part has its picture or says why not: a reload would cut off a picture being drawn. */
async function picturesDone(page: Page): Promise<void> {
  await expect(page.locator('td.thumb img, td.thumb svg[role=img]')).toHaveCount(await rows(page).count());
}

/** What a problem in the page looks like: uncaught errors, console errors, requests that failed. */
function watchProblems(page: Page): string[] {
  const problems: string[] = [];
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && problems.push(`console error: ${m.text()}`));
  page.on('requestfailed', (r) => problems.push(`failed: ${r.method()} ${r.url()} ${r.failure()?.errorText}`));
  return problems;
}

test('an assembly STEP file is one group: its parts under it, the file\'s name and today\'s date, no IRI column', async ({ page }) => {
  const problems = watchProblems(page);
  const step = stepSample('assembly.step');
  await deleteStepFile(step);
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  const n = await rows(page).count();
  // the columns a CAD user expects; the IRI is no column
  await expect(page.locator('[data-testid=parts-table] thead th'))
    .toHaveText(['Picture', 'Name', 'Source file', 'Added', 'Faces', 'Annotated', 'Actions']);
  expect((await page.locator('[data-testid=parts-table] tbody').allInnerTexts()).join(' ')).not.toContain('http://');

  await page.getByTestId('upload-input').setInputFiles({ name: 'fixture.step', mimeType: '', buffer: step });
  await expect(page.getByTestId('upload-done')).toContainText('fixture.step: added Base, Pin');
  await expect(rows(page)).toHaveCount(n + 2);
  const parts = await partsOfStepFile(step);
  const [baseIri, pinIri] = ['Base', 'Pin'].map((label) => [...parts].find(([, l]) => l === label)![0]);

  const date = await today(page);
  const check = async () => {
    const group = page.locator('tbody.assembly').filter({ has: page.locator('tr.group', { hasText: 'Fixture' }) });
    const header = group.locator('tr.group');
    await expect(header.locator('th')).toContainText('Fixture');
    await expect(header.locator('th')).toContainText('assembly · 2 parts');
    await expect(cell(header, 'Source file')).toHaveText('fixture.step');
    await expect(cell(header, 'Added')).toHaveText(date);
    // its parts under it, by name, indented: the pin placed twice is one part
    await expect(group.locator('tr[data-part]')).toHaveCount(2);
    await expect(group.locator('tr[data-part] td.name')).toHaveText(['Base', 'Pin']);
    await expect(group.locator('tr[data-part]').first()).toHaveClass(/in-assembly/);
    for (const [iri, faces] of [[baseIri, '6'], [pinIri, '3']]) {
      await expect(cell(row(page, iri), 'Source file')).toHaveText('fixture.step');
      await expect(cell(row(page, iri), 'Added')).toHaveText(date);
      await expect(cell(row(page, iri), 'Faces')).toHaveText(faces);
    }
    // the IRI on demand: in the name's tooltip
    await expect(row(page, pinIri).locator('td.name')).toHaveAttribute('title', pinIri);
  };
  // as the upload left the list, and as the store lists it
  await check();
  await expect(row(page, baseIri)).toHaveClass(/fresh/);
  await expect(page.locator('tr.group', { hasText: 'Fixture' })).toHaveClass(/fresh/);
  await expectAccessible(page, 'the part list with an assembly');
  await picturesDone(page);
  await page.reload();
  await check();

  // a search keeps a matching part under its group's header
  await page.getByRole('searchbox', { name: 'Search parts by name' }).fill('pin');
  await expect(rows(page)).toHaveCount(1);
  await expect(page.locator('tr.group')).toHaveText(/Fixture/);
  await expect(rows(page).first()).toHaveAttribute('data-part', pinIri);
  await page.getByRole('searchbox', { name: 'Search parts by name' }).fill('');
  // folded: the header alone
  await page.getByRole('button', { name: 'Fold Fixture' }).click();
  await expect(row(page, baseIri)).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Unfold Fixture' })).toHaveAttribute('aria-expanded', 'false');
  await page.getByRole('button', { name: 'Unfold Fixture' }).click();
  await expect(row(page, baseIri)).toBeVisible();
  expect(problems).toEqual([]);
  await deleteStepFile(step);
});

test('a Turtle upload shows its file name and date; the demo parts say where they come from', async ({ page }) => {
  const iri = G + 'E2ELibraryTurtle';
  await deletePart(iri);
  await page.goto(base() + '/parts');
  await expect(rows(page).first()).toBeVisible();
  await page.getByTestId('upload-input').setInputFiles({ name: 'library box.ttl', mimeType: 'text/turtle',
    buffer: Buffer.from(boxTurtle('E2ELibraryTurtle', 'E2E library box')) });
  await expect(page.getByTestId('upload-done')).toContainText('library box.ttl: added E2E library box');
  const date = await today(page);
  for (const when of ['after the upload', 'listed by the store']) {
    if (when !== 'after the upload') await page.reload();
    await expect(cell(row(page, iri), 'Source file'), when).toHaveText('library box.ttl');
    await expect(cell(row(page, iri), 'Added'), when).toHaveText(date);
    await expect(row(page, iri).locator('time')).toHaveAttribute('datetime', /^\d{4}-\d\d-\d\dT\d\d:\d\d/);
  }
  // no assembly: a part of its own
  await expect(row(page, iri)).not.toHaveClass(/in-assembly/);
  // a demo part: loaded with the ontologies, no date recorded
  const cube = row(page, G + 'CubeBlock');
  await expect(cell(cube, 'Source file')).toHaveText('demo data');
  await expect(cell(cube, 'Source file')).toHaveAttribute('title', /ontologies\/parts\/cube-block\.ttl/);
  await expect(cell(cube, 'Added')).toHaveText('—');
  // added without the Part library's upload (straight into the store): nothing recorded
  const bare = await addBox('E2ELibraryBare', 'E2E library bare');
  await page.reload();
  await expect(cell(row(page, bare.iri), 'Source file')).toHaveText('—');
  await expect(cell(row(page, bare.iri), 'Added')).toHaveText('—');
  await deletePart(iri);
  await deletePart(bare.iri);
});

/** The picture's pixels read in the page: how many differ from the light background, and how many there are. */
function pictureStats(img: Locator): Promise<{ drawn: number; total: number; width: number }> {
  return img.evaluate(async (el: HTMLImageElement) => {
    await el.decode();
    const c = document.createElement('canvas');
    c.width = el.naturalWidth;
    c.height = el.naturalHeight;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(el, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - 244) + Math.abs(d[i + 1] - 246) + Math.abs(d[i + 2] - 249) > 24) drawn++;
    }
    return { drawn, total: d.length / 4, width: c.width };
  });
}

test('thumbnails: the part drawn in the page, kept for the next visit; a part over the triangle budget keeps the glyph', async ({ page }) => {
  const problems = watchProblems(page);
  const box = await addBox('E2EThumbBox', 'E2E thumbnail box', [40, 20, 10]);
  // 30,001 triangles (all on one face): over the list's budget of 30,000
  const large = G + 'E2EThumbLarge';
  await deletePart(large);
  await uploadLargePart(large, 30_001);
  const triangleQueries: string[] = [];
  page.on('request', (r) => {
    const query = new URLSearchParams(r.postData() ?? '').get('query') ?? '';
    if (query.includes('kbf:triangleCoordinates')) triangleQueries.push(query.slice(query.lastIndexOf('VALUES')));
  });
  await page.goto(base() + '/parts');
  const picture = row(page, box.iri).getByTestId('thumbnail');
  await expect(picture).toBeVisible();
  const stats = await pictureStats(picture);
  // the box covers a good share of its picture, and not all of it
  expect(stats.drawn / stats.total).toBeGreaterThan(0.1);
  expect(stats.drawn / stats.total).toBeLessThan(0.9);
  expect(stats.width).toBeGreaterThanOrEqual(64);
  expect(triangleQueries.some((q) => q.includes(box.iri))).toBe(true);
  // the large part: the glyph, saying why; its triangles never asked for
  const glyph = row(page, large).locator('td.thumb svg[role=img]');
  await expect(glyph).toHaveAttribute('aria-label', /^No picture: 30,001 triangles, more than the list draws/);
  expect(triangleQueries.some((q) => q.includes(large))).toBe(false);
  await expectAccessible(page, 'the part list with thumbnails');

  await picturesDone(page);
  expect(problems).toEqual([]);

  // the next visit: the same picture, without asking the store for the part's triangles again
  triangleQueries.length = 0;
  await page.reload();
  await expect(row(page, box.iri).getByTestId('thumbnail')).toBeVisible();
  await expect(row(page, large).locator('td.thumb svg[role=img]')).toBeVisible();
  expect(triangleQueries.filter((q) => q.includes(box.iri) || q.includes(large))).toEqual([]);
  expect(problems).toEqual([]);
  await deletePart(box.iri);
  await deletePart(large);
});

test('Copy IRI puts the IRI on the clipboard; without a clipboard the IRI is shown selected', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: base() });
  const box = await addBox('E2ECopyIri', 'E2E copy IRI');
  await page.goto(base() + '/parts');
  const copy = row(page, box.iri).getByRole('button', { name: 'Copy IRI of E2E copy IRI' });
  await copy.click();
  await expect(row(page, box.iri).getByRole('status')).toHaveText('Copied');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(box.iri);

  // a page served over plain HTTP from another host has no clipboard API
  await page.addInitScript(() => Object.defineProperty(Navigator.prototype, 'clipboard', { get: () => undefined }));
  await page.reload();
  await copy.click();
  const field = row(page, box.iri).getByTestId('iri-field');
  await expect(field).toHaveValue(box.iri);
  await expect(field).toBeFocused();
  expect(await field.evaluate((e: HTMLInputElement) => [e.selectionStart, e.selectionEnd])).toEqual([0, box.iri.length]);
  await expectAccessible(page, 'the part list with an IRI to copy by hand');
  await page.keyboard.press('Escape');
  await expect(field).toHaveCount(0);
  await deletePart(box.iri);
});

/** A part whose one face has `count` triangles (on three shared points: the count is what matters). */
async function uploadLargePart(iri: string, count: number): Promise<void> {
  const ns = 'http://kb.local/rest/kb/cad/e2e-thumb-large.owl#';
  const lines = [
    '@prefix cad: <http://kb.local/rest/kb/cad.owl#> .', '@prefix smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> .',
    '@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .', `@prefix p: <${ns}> .`,
    `<${iri}> rdfs:label "E2E thumbnail large" ; smerobotics:shape p:Compound1 .`,
    'p:Compound1 a cad:Compound ; cad:contains p:Solid1 .', 'p:Solid1 a cad:Solid ; cad:boundedBy p:Shell1 .',
    'p:Shell1 cad:contains p:Face1 .', 'p:Face1 a cad:Face ; cad:triangulatedBy p:Triangulation1 .',
    'p:A a cad:Point ; cad:x 0.0 ; cad:y 0.0 ; cad:z 0.0 .', 'p:B a cad:Point ; cad:x 1.0 ; cad:y 0.0 ; cad:z 0.0 .',
    'p:C a cad:Point ; cad:x 0.0 ; cad:y 1.0 ; cad:z 0.0 .',
  ];
  for (let i = 0; i < count; i++) lines.push(`p:Triangulation1 cad:contains p:T${i} . p:T${i} cad:firstNode p:A ; cad:secondNode p:B ; cad:thirdNode p:C .`);
  const r = await fetch(base() + '/repositories/kb/statements', { method: 'POST', headers: { 'Content-Type': 'text/turtle' }, body: lines.join('\n') + '\n' });
  if (!r.ok) throw new Error(`upload: ${r.status} ${await r.text()}`);
}
