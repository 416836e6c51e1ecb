// "The part rests on a stable face; it holds its weight": the Grasp Planner draws and plans the
// part resting in its current placement (planning/placements.rq), the operator chooses another
// ("Rests on": choose-placement.ru, then plan.ru), the grasp card says for which placement its
// poses were planned, and the part's material decides whether a grip holds it (set-material.ru;
// the store's weight reason shown as it says it). Each test makes and deletes its own part.
import { Page, expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expectAccessible } from './a11y';
import { drawnBox } from './pixels';
import { SCHUNK, addBox, annotate, deletePart, planned, select } from './store';
import { rendered } from './view';

const base = () => process.env['E2E_BASE_URL']!;
const SME = 'http://kb.local/rest/kb/smerobotics.owl#';
const here = dirname(fileURLToPath(import.meta.url));
const sparql = (path: string) => readFileSync(join(here, '..', '..', 'sparql', path), 'utf8');
const plannerUrl = (iri: string, gripper?: string) =>
  `${base()}/parts/${encodeURIComponent(iri)}/plan${gripper ? `?gripper=${encodeURIComponent(gripper)}` : ''}`;
const match = (page: Page, faces: string) => page.getByTestId('match').filter({ hasText: `Part: ${faces} ·` });
const shots = 'test-results/screenshots';

/** The conditions ("Face1-Face2") of the pair's executable modes, and the placements the modes were planned for. */
async function plan(part: string): Promise<{ executable: string[]; placements: string[]; rows: Record<string, string>[] }> {
  const rows = await planned('modes.rq', part);
  const pair = (r: Record<string, string>) => r['condition'].slice(r['condition'].lastIndexOf('_') + 1);
  return {
    executable: [...new Set(rows.filter((r) => r['isExecutable'] === 'true').map(pair))].sort(),
    placements: [...new Set(rows.map((r) => r['placement'] ?? 'as drawn'))],
    rows,
  };
}

/** The drawn part's silhouette in the Front view (looking along +y: x across, z up), once a frame shows it. */
async function frontAspect(page: Page): Promise<number> {
  await page.getByRole('button', { name: 'Front', exact: true }).click();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return (await drawnBox(page)).aspect;
}

test('the part rests on its most stable face; another placement is planned and drawn so, and the saved grasp says which', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // 20 (x) × 100 (y) × 40 (z), drawn standing on its 20 × 100 face (Face 1, z = 0). By hand: a box rests most
  // likely on its largest faces, the 100 × 40 pair x = 0 (Face 3) and x = 20 (Face 4); equally stable, the nearer
  // to standing as drawn first (both down normals have z = 0: no difference), then the smaller down normal:
  // (−1, 0, 0) (Face 3) before (1, 0, 0) (Face 4). Then the 20 × 100 pair, as drawn (Face 1, down (0, 0, −1)) before
  // Face 2, then the 20 × 40 ends (Face 5, Face 6).
  const box = await addBox('E2EPlacementBox', 'E2E placement box', [20, 100, 40]);
  await annotate(box.iri, { restingPlacements: true });
  const stored = await select(`${sparql('planning/placements.rq')}\nVALUES ?object { <${box.iri}> }\n`);
  const faceOf = (rank: number) => stored.find((r) => r['rank'] === String(rank))!['face'];
  const iriOf = (rank: number) => stored.find((r) => r['rank'] === String(rank))!['placement'];
  const percentOf = (rank: number) => Math.round(Number(stored.find((r) => r['rank'] === String(rank))!['stability']) * 100);
  expect([1, 2, 3, 4, 5, 6].map(faceOf)).toEqual([3, 4, 1, 2, 5, 6].map(box.face));
  expect(stored.find((r) => r['current'] === 'true')!['rank']).toBe('1');

  // without a gripper: the part drawn lying on Face 3, the list in rank order with rank 1 chosen
  await page.goto(plannerUrl(box.iri));
  const restsOn = page.getByRole('combobox', { name: 'Rests on' });
  await expect(restsOn.locator('option')).toHaveText([
    `On Face 3 (most stable, ${percentOf(1)} %)`, `On Face 4 (${percentOf(2)} %)`, `On Face 1 (${percentOf(3)} %)`,
    `On Face 2 (${percentOf(4)} %)`, `On Face 5 (${percentOf(5)} %)`, `On Face 6 (${percentOf(6)} %)`,
  ]);
  await expect(restsOn).toHaveValue(iriOf(1));
  await rendered(page);
  // lying on Face 3 the box is 40 wide (its z) and 20 high (its x) seen from the front; standing as drawn 20 by 40
  await expect.poll(() => frontAspect(page), { message: 'the part lies on Face 3: twice as wide as high' }).toBeGreaterThan(1.7);
  await expect.poll(() => frontAspect(page)).toBeLessThan(2.3);
  await page.screenshot({ path: `${shots}/29-planner-rests-on.png` });
  await expectAccessible(page, 'the Grasp Planner without a gripper, with the "Rests on" and "Material" choices');

  // with the Schunk: planned for rank 1. On Face 3 the x pair lies flat (no finger gets under it); the z pair stands up
  await page.getByTestId('gripper-select').selectOption(SCHUNK);
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first',
    { timeout: 90_000 });
  const first = await plan(box.iri);
  expect(first.placements).toEqual([iriOf(1)]);
  expect(first.executable).toEqual(['Face1-Face2', 'Face5-Face6']);
  const card = page.getByTestId('grasp');
  await expect(card.getByTestId('planned-placement')).toHaveText('Planned resting on Face 3');

  // "On Face 1" (as drawn): chosen in the store, the plan dropped and made again for it
  await restsOn.selectOption(iriOf(3));
  await expect(page.getByText('Planned again for the part resting on Face 1.')).toBeVisible({ timeout: 90_000 });
  await expect(restsOn).toHaveValue(iriOf(3));
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first');
  const second = await plan(box.iri);
  expect(second.placements).toEqual([iriOf(3)]);
  // standing on Face 1 the z pair is the one on the table, the x pair is gripped now
  expect(second.executable).toEqual(['Face3-Face4', 'Face5-Face6']);
  expect((await select(`PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
    SELECT ?p WHERE { <${box.iri}> grasp:chosenPlacement ?p }`)).map((r) => r['p'])).toEqual([iriOf(3)]);
  // the poses were read again: the x pair's, planned for Face 1, saved; the card says for which placement
  const xPair = match(page, 'Face 3 + Face 4');
  await xPair.click();
  await expect(card.getByTestId('executable')).toContainText(/✓ Executable: \d+ collision-free poses?/);
  await expect(card.getByTestId('planned-placement')).toHaveText('Planned resting on Face 1');
  await card.getByTestId('save-grasp').click();
  await expect(card.getByTestId('saved-notice')).toBeVisible();
  await expect(card.getByTestId('planned-placement')).toHaveText('Planned resting on Face 1');
  // the robot's query: the saved grasp first, with the placement it was planned for
  const grasps = await select(`${sparql('planning/grasps.rq')}\nVALUES (?object ?gripper) { (<${box.iri}> <${SCHUNK}>) }\n`);
  expect(grasps[0]['selected']).toBe('true');
  expect(grasps[0]['mode']).toContain('_Face3-Face4_');
  expect(grasps[0]['placement']).toBe(iriOf(3));
  await page.screenshot({ path: `${shots}/30-planner-placement.png` });
  await expectAccessible(page, 'the Grasp Planner planned for the chosen placement, with a saved grasp');

  // drawn standing on Face 1 now (the gripper put away so that only the part is measured)
  await page.getByTestId('gripper-select').selectOption('');
  await expect(page.getByTestId('grasp')).toHaveCount(0);
  await expect.poll(() => frontAspect(page), { message: 'the part stands on Face 1: half as wide as high' }).toBeLessThan(0.6);
  await expect.poll(() => frontAspect(page)).toBeGreaterThan(0.4);
  // a reload shows the stored choice
  await page.reload();
  await expect(page.getByRole('combobox', { name: 'Rests on' })).toHaveValue(iriOf(3));

  // "Place on this face": a face clicked in the view (the part stands on Face 1, so any face seen from
  // above is another) offers the placement that rests the part on it, and choosing it stores it
  await rendered(page);
  const view = (await page.locator('app-part-viewer canvas').boundingBox())!;
  const at = { x: view.x + view.width * 0.5, y: view.y + view.height * 0.4 };
  await page.mouse.move(at.x, at.y);
  await expect(page.locator('.hover-name strong')).toHaveText(/^Face \d$/);
  const hovered = (await page.locator('.hover-name strong').textContent())!;
  const rank = [1, 2, 3, 4, 5, 6].find((r) => faceOf(r) === box.face(Number(hovered.replace('Face ', ''))))!;
  expect(rank).not.toBe(3);
  await page.mouse.click(at.x, at.y);
  const offer = page.getByTestId('place-on-face-button');
  await expect(offer).toHaveText(`Place on ${hovered}`);
  await page.screenshot({ path: `${shots}/31-planner-place-on-face.png` });
  await expectAccessible(page, 'the Grasp Planner offering to rest the part on a clicked face');
  await offer.click();
  await expect(page.getByRole('combobox', { name: 'Rests on' })).toHaveValue(iriOf(rank));
  await expect(page.getByTestId('place-on-face')).toHaveCount(0);
  await expect.poll(async () => (await select(`PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
    SELECT ?p WHERE { <${box.iri}> grasp:chosenPlacement ?p }`)).map((r) => r['p'])).toEqual([iriOf(rank)]);
  expect(errors).toEqual([]);
  await deletePart(box.iri);
});

test('steel makes an 80 mm cube too heavy for the Schunk\'s grip, with the store\'s reason shown; aluminium is held again', async ({ page }) => {
  // 80³ mm³ = 5.12·10⁻⁴ m³: aluminium (2,700 kg/m³, the default) 1.38 kg, steel (7,850 kg/m³) 4.02 kg
  const cube = await addBox('E2EMaterialCube', 'E2E material cube', [80, 80, 80]);
  await annotate(cube.iri, { restingPlacements: true });
  await page.goto(plannerUrl(cube.iri, SCHUNK));
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first',
    { timeout: 90_000 });
  const material = page.getByRole('combobox', { name: 'Material' });
  await expect(material).toHaveValue(SME + 'Aluminium');
  await expect(material.locator('option:checked')).toHaveText('aluminium (default)');
  // (parts/materials.rq orders them by label)
  await expect(material.locator('option')).toHaveText(['ABS plastic', 'acetal (POM)', 'aluminium (default)', 'brass', 'nylon (PA 12)',
    'stainless steel', 'steel', 'titanium', 'wood (beech)']);
  await expect(page.getByTestId('material-note')).toHaveText('2700 kg/m³: the planner weighs the part by its volume and this density.');

  await material.selectOption(SME + 'Steel');
  await expect(page.getByText('Planned again for the part made of steel.')).toBeVisible({ timeout: 90_000 });
  await expect(page.getByTestId('plan-status')).toContainText('No executable grasp with this gripper');
  expect((await select(`${sparql('parts/material.rq')}\nVALUES ?object { <${cube.iri}> }\n`))[0])
    .toMatchObject({ material: SME + 'Steel', stated: 'true' });
  const steel = await plan(cube.iri);
  expect(steel.executable).toEqual([]);
  // the side pairs touch without collision but slip: the store says so in numbers, and the GUI shows it as it is
  const reason = steel.rows.find((r) => r['condition'].endsWith('Face3-Face4'))!['reason'];
  expect(reason).toMatch(/^the part weighs 4\.02 kg; two pads at 80 N and μ 0\.3 hold \d+\.\d\d kg here with the safety factor 2$/);
  const xPair = match(page, 'Face 3 + Face 4');
  await expect(xPair.getByTestId('not-executable-line')).toHaveText(`✗ not executable: ${reason}`);
  await xPair.click();
  const why = page.getByTestId('grasp').getByTestId('not-executable');
  await expect(why).toContainText('✗ Not executable. The grip cannot hold the part\'s weight:');
  await expect(why.locator('.cause')).toHaveText([reason]);
  await expect(page.getByTestId('grasp').getByTestId('save-grasp')).toBeDisabled();
  await page.screenshot({ path: `${shots}/31-planner-too-heavy.png` });
  await expectAccessible(page, 'the Grasp Planner with a part too heavy for the grip');

  await material.selectOption(SME + 'Aluminium');
  await expect(page.getByText('Planned again for the part made of aluminium.')).toBeVisible({ timeout: 90_000 });
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first');
  expect((await plan(cube.iri)).executable).toEqual(['Face3-Face4', 'Face5-Face6']);
  await expect(xPair.getByTestId('not-executable-line')).toHaveCount(0);
  await deletePart(cube.iri);
});
