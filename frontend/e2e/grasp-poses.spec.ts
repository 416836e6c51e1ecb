// The Grasp Planner draws the gripper on the part at a planned pose, steps through
// a match's poses, saves one, and shows the saved grasp when it opens again; a match that is
// valid but not executable says why. Each test makes its own part.
import { Page, expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { camera, gripperStats, snapshotCanvas, unchangedPixels } from './pixels';
import { SCHUNK, VACUUM, addBox, addDemoCopy, addPrism, annotate, boxFaces, deletePart, plan, planned, setNoGrasp } from './store';
import { rendered } from './view';

const base = () => process.env['E2E_BASE_URL']!;
const planner = (iri: string, query = '') => `${base()}/parts/${encodeURIComponent(iri)}/plan?gripper=${encodeURIComponent(SCHUNK)}${query}`;
const shots = 'test-results/screenshots';
const match = (page: Page, faces: string) => page.getByTestId('match').filter({ hasText: `Part: ${faces} ·` });
/** the view after a change: the progress gone, a frame drawn */
async function settled(page: Page) {
  await page.waitForFunction(() => !document.querySelector('.progress'), null, { timeout: 90_000 });
  await rendered(page);
  await page.waitForTimeout(500);
}

test('grasp poses: the gripper on the part at its pose, the next pose, save, reload and reopen: the saved grasp is selected', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // a 50 mm cube (faces 1 z = 0, 2 z = 50, 3 x = 0, 4 x = 50, 5 y = 0, 6 y = 50), never planned
  const cube = await addBox('E2EPoseCube', 'E2E pose cube', [50, 50, 50]);
  await annotate(cube.iri);
  expect(await planned('modes.rq', cube.iri)).toEqual([]);

  await page.goto(planner(cube.iri));
  // opening plans it: the x and y pairs can be gripped from above, the z pair has its bottom face on the table
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first',
    { timeout: 90_000 });
  expect(new Set((await planned('modes.rq', cube.iri)).map((m) => m['mode'])).size).toBe(3);

  const yPair = match(page, 'Face 5 + Face 6');
  await yPair.click();
  await expect(yPair).toHaveAttribute('aria-pressed', 'true');
  const card = page.getByTestId('grasp');
  await expect(card.getByTestId('executable')).toContainText(/✓ Executable: \d+ collision-free poses/);
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 1 of \d+$/);
  // rank, score and terms in words; the jaw closes on the 50 mm pair and stands 10 mm off each face before the grasp
  await expect(card.getByTestId('pose-rank')).toHaveText(/^1 of \d+$/);
  await expect(card.getByTestId('pose-score')).toContainText(/^0\.\d+|^1 /);
  // one number per thing: the match's feasibility in the card is the list's
  const listed = (await yPair.locator('.score').textContent())!.trim();
  expect(listed).toMatch(/^(0\.\d\d|1\.00)$/);
  await expect(card.getByTestId('feasibility')).toHaveText(`${listed} (the match's, as in the list)`);
  // the pre-grasp opening in words: wider than the grasp's, so that the fingers pass the part
  await expect(card.getByTestId('pre-grasp-opening')).toHaveText('70 mm while approaching (the pre-grasp opening: wider, '
    + 'so that the fingers pass the part before they close on it)');
  await expect(card).toContainText('50 mm at the grasp, 70 mm while approaching');
  await expect(card).toContainText('40 mm from above');
  for (const term of ['Pad contact area', 'Approach clearance', 'Jaw centre to centre of mass', 'Jaw to its nearer limit', 'Approach angle']) {
    await expect(card.getByText(term)).toBeVisible();
  }
  await settled(page);
  // the fingers (blue) on the part, right next to the selected faces (orange)
  const first = await gripperStats(page);
  expect(first.orange).toBeGreaterThan(300);
  expect(first.fingerNearOrange).toBeGreaterThan(200);
  await page.screenshot({ path: `${shots}/20-planner-pose.png` });
  await expectAccessible(page, 'the Grasp Planner with the gripper at a pose');

  // the next poses (pose 2 is pose 1 with the fingers swapped; pose 3 tilts the approach): the URL names them, the gripper moves
  await card.getByTestId('next-pose').click();
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 2 of \d+$/);
  await card.getByTestId('next-pose').click();
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 3 of \d+$/);
  await card.getByTestId('previous-pose').click();
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 2 of \d+$/);
  await card.getByTestId('next-pose').click();
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 3 of \d+$/);
  await expect(page).toHaveURL(/pose=3/);
  await expect(card.getByTestId('pose-rank')).toHaveText(/^3 of \d+$/);
  await settled(page);
  const second = await gripperStats(page);
  expect(second.fingerNearOrange).toBeGreaterThan(200);
  const moved = second.cells.reduce((n, c, i) => n + Math.abs(c - first.cells[i]), 0);
  expect(moved, 'finger pixels moved between the poses').toBeGreaterThan(200);

  // save: the robot program's query returns it first
  await card.getByTestId('save-grasp').click();
  await expect(card.getByTestId('saved-notice')).toHaveText('★ The saved grasp: robot programs get it first.');
  await expect(yPair.getByTestId('saved-badge')).toBeVisible();
  const grasps = await planned('grasps.rq', cube.iri);
  expect(grasps[0]).toMatchObject({ selected: 'true', poseRank: '3' });
  expect(grasps[0]['condition']).toMatch(/Face5-Face6$/);
  expect(grasps.filter((g) => g['selected'] === 'true')).toHaveLength(1);
  await expectAccessible(page, 'the Grasp Planner with a saved grasp');

  // reload: the same pose, saved
  await page.reload();
  await expect(page.getByTestId('grasp').getByTestId('saved-notice')).toBeVisible({ timeout: 60_000 });
  await expect(page.getByTestId('grasp').getByTestId('pose-position')).toHaveText(/^Pose 3 of \d+$/);
  // opening the planner again without a match in the URL selects the saved grasp (not the best match)
  await page.goto(planner(cube.iri));
  await expect(page.getByTestId('grasp').getByTestId('saved-notice')).toBeVisible({ timeout: 60_000 });
  await expect(match(page, 'Face 5 + Face 6')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('grasp').getByTestId('pose-position')).toHaveText(/^Pose 3 of \d+$/);
  await expect(page.getByTestId('grasp')).toContainText('Face 5 + Face 6');
  await settled(page);
  expect((await gripperStats(page)).fingerNearOrange).toBeGreaterThan(200);

  // clearing it: grasps.rq has no saved grasp any more
  await page.getByTestId('grasp').getByTestId('clear-grasp').click();
  await expect(page.getByTestId('grasp').getByTestId('save-grasp')).toBeEnabled();
  await expect(page.getByTestId('saved-badge')).toHaveCount(0);
  expect((await planned('grasps.rq', cube.iri)).some((g) => g['selected'] === 'true')).toBe(false);
  expect(errors).toEqual([]);
  await deletePart(cube.iri);
});

test('a valid match that is not executable says why in words, with the colliding link drawn', async ({ page }) => {
  // a 50 mm cube standing as drawn: its z pair is refused before any pose is sampled, saying what would help
  const cube = await addBox('E2EPoseBlocked', 'E2E blocked cube', [50, 50, 50]);
  await annotate(cube.iri);
  await page.goto(planner(cube.iri, '&view=score'));
  await expect(page.getByTestId('plan-status')).toContainText('2 of 3 valid matches executable', { timeout: 90_000 });
  // ranked after the executable ones
  await expect(page.getByTestId('match').nth(2)).toContainText('Part: Face 1 + Face 2 ·');
  await expect(match(page, 'Face 1 + Face 2').getByTestId('not-executable-line')).toHaveText('✗ not executable: the faces lie flat on '
    + 'top of each other: one finger would have to go under the part, into the table (rest the part on another face to grip these)');
  await deletePart(cube.iri);

  // the V-notch on the flange of the flanged shaft (a copy of the demo part, standing as drawn on its
  // Ø60 × 10 mm flange, the Ø20 mm shaft up to 70 mm): the notches close on the flange from above, the
  // fingers are 60 mm long, so the gripper body comes down onto the shaft's top: every pose collides.
  // Valid: the two flat pairs (flat on top of each other), the V-notch and the flat pads on the flange
  // and on the shaft; executable: the V-notch and the flat pads on the shaft
  const shaft = await addDemoCopy('flanged-shaft', 'FlangedShaft', 'E2EPoseNotch', 'E2E flanged shaft');
  await annotate(shaft.iri);
  await page.goto(planner(shaft.iri, '&view=score'));
  await expect(page.getByTestId('plan-status')).toContainText('2 of 6 valid matches executable', { timeout: 90_000 });
  const notch = match(page, 'Face 2').filter({ hasText: 'V-shaped notch' });
  await expect(notch.getByTestId('not-executable-line')).toHaveText('✗ not executable: the body hits the part at the grasp');
  await notch.click();
  const card = page.getByTestId('grasp');
  const why = card.getByTestId('not-executable');
  await expect(why).toContainText(/✗ Not executable\. None of the \d+ candidate poses is free of collisions:/);
  await expect(why.locator('.cause').first()).toHaveText(/^the body hits the part at the grasp: \d+ poses, e\.g\. approaching from above$/);
  await expect(card.getByTestId('pose-reason')).toContainText(/body in magenta\)\.$/);
  // the pose drawn is not executable: no score to compare with executable poses, no rank among them
  await expect(card.getByTestId('pose-score')).toHaveText('none: not executable (the pose that came closest, shown to say why)');
  await expect(card.getByTestId('pose-rank')).toHaveCount(0);
  await expect(card.getByTestId('save-grasp')).toBeDisabled();
  await expect(page.locator('app-part-viewer .legend')).toContainText('colliding link (body)');
  await settled(page);
  expect((await gripperStats(page)).magenta).toBeGreaterThan(50);
  await page.screenshot({ path: `${shots}/21-planner-not-executable.png` });
  await expectAccessible(page, 'the Grasp Planner with a match that is not executable');
  await deletePart(shaft.iri);
});

test('a noGrasp change drops the plan; the planner plans the part again; "Plan again" replans', async ({ page }) => {
  const cube = await addBox('E2EPoseReplan', 'E2E replanned cube', [50, 50, 50]);
  await annotate(cube.iri);
  await page.goto(planner(cube.iri));
  await expect(page.getByTestId('plan-status')).toContainText('2 of 3 valid matches executable', { timeout: 90_000 });
  // the Annotator's update: Face 4 (x = 50) must not be touched
  await setNoGrasp(boxFaces(cube), [cube.face(4)]);
  expect(await planned('modes.rq', cube.iri)).toEqual([]);
  await page.goto(planner(cube.iri));
  await expect(page.getByTestId('status')).toHaveText('2 valid matches (1 invalid)', { timeout: 60_000 });
  // planned again: the x pair invalid, the y pair executable, the z pair still on the table
  await expect(page.getByTestId('plan-status')).toHaveText('1 of 2 valid matches executable: collision-free poses found, ranked first',
    { timeout: 90_000 });
  expect(new Set((await planned('modes.rq', cube.iri)).map((m) => m['mode'])).size).toBe(3);
  await expect(page.getByTestId('match').first()).toContainText('Part: Face 5 + Face 6 ·');
  await page.getByTestId('replan').click();
  await expect(page.locator('.progress')).toBeVisible();
  await expect(page.locator('.progress')).toHaveCount(0, { timeout: 90_000 });
  await expect(page.getByTestId('plan-status')).toContainText('1 of 2 valid matches executable');
  await expect(page.getByTestId('grasp').getByTestId('pose-position')).toHaveText(/^Pose 1 of \d+$/);
  await deletePart(cube.iri);
});

test('while another operator\'s plan fills the store\'s planner, the GUI says so and plans when the store advises', async ({ page }) => {
  // The e2e server plans one part at a time with no queue (PLAN_WORKERS=1, PLAN_QUEUE=0, e2e/server.mjs). Another
  // operator's plan, of a 16-sided prism (a few seconds), is sent straight to the store just before the GUI's own
  // plan goes out: the real server answers the GUI 503 with Retry-After, and the GUI sends it again then
  const other = await addPrism('E2EOtherOperator', 'E2E other operator', 16, 40, 30);
  await annotate(other.iri);
  const cube = await addBox('E2EBusyCube', 'E2E busy cube', [50, 50, 50]);
  await annotate(cube.iri);
  const answers: { status: number; retryAfter: string | null }[] = [];
  page.on('response', (r) => {
    if (r.url().endsWith('/repositories/kb/statements') && /graspPlan/.test(r.request().postData() ?? '')) {
      answers.push({ status: r.status(), retryAfter: r.headers()['retry-after'] ?? null });
    }
  });
  let otherPlan: Promise<Response> | null = null;
  await page.route('**/repositories/kb/statements', async (route) => {
    if (!otherPlan && route.request().method() === 'POST' && /graspPlan/.test(route.request().postData() ?? '')) {
      otherPlan = plan(other.iri);
      // the other plan reaches the store and takes its place first
      await new Promise((r) => setTimeout(r, 500));
    }
    await route.continue();
  });
  await page.goto(planner(cube.iri));
  await expect(page.getByTestId('planning-waiting')).toHaveText(/^· the store is planning for other operators: sent again in \d+ s$/,
    { timeout: 60_000 });
  // by hand: a 50 mm cube standing on the table, the x and y pairs reachable, the z pair with a face on the table
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first',
    { timeout: 120_000 });
  await expect(page.getByTestId('plan-error')).toHaveCount(0);
  expect((await otherPlan!).status).toBe(204);
  // the store refused first, saying when to try again, and took the plan when it was sent again
  expect(answers[0].status).toBe(503);
  expect(Number(answers[0].retryAfter)).toBeGreaterThanOrEqual(1);
  expect(answers.at(-1)!.status).toBe(204);
  expect(new Set((await planned('modes.rq', cube.iri)).map((m) => m['mode'])).size).toBe(3);
  await page.unroute('**/repositories/kb/statements');
  await deletePart(cube.iri);
  await deletePart(other.iri);
});

test('planning again that fails keeps the stored plan and the saved grasp on screen; no planning without a valid match', async ({ page }) => {
  // A 16-sided prism (8 pairs of parallel sides) takes the planner a few seconds; "Plan again" is then
  // sent with the protocol's own `timeout=1`, so the real server runs the update, gives up after a
  // second, rolls it back and answers 503, as it does to any update over QUERY_TIMEOUT_SECONDS
  const prism = await addPrism('E2EPlanFails', 'E2E plan fails', 16, 40, 30);
  await annotate(prism.iri);
  await page.goto(planner(prism.iri));
  const status = page.getByTestId('plan-status');
  await expect(status).toHaveText(/^\d+ of \d+ valid matches executable: collision-free poses found, ranked first$/, { timeout: 120_000 });
  const before = (await status.textContent())!;
  const card = page.getByTestId('grasp');
  await card.getByTestId('save-grasp').click();
  await expect(card.getByTestId('saved-notice')).toBeVisible();
  const saved = (await planned('grasps.rq', prism.iri))[0]['pose'];
  await settled(page);

  const answers: number[] = [];
  await page.route('**/repositories/kb/statements', async (route) => {
    if (route.request().method() === 'POST' && /graspPlan/.test(route.request().postData() ?? '')) {
      const url = new URL(route.request().url());
      url.searchParams.set('timeout', '1');
      const response = await route.fetch({ url: url.href });
      answers.push(response.status());
      await route.fulfill({ response });
    } else {
      await route.continue();
    }
  });
  await page.getByTestId('replan').click();
  // while it runs: the time it has taken so far, not a guess ("a few seconds")
  await expect(page.getByTestId('planning-time')).toHaveText(/^\d+ s$/);
  const error = page.getByTestId('plan-error');
  await expect(error).toContainText('Planning again failed, so nothing was changed: the poses planned before are shown.');
  await expect(error).toContainText('exceeded the time limit of 1 s and was rolled back: nothing was changed');
  expect(answers).toEqual([503]);
  // a store at work, not a wrong address: no advice to change the store URL
  await expect(error).not.toContainText('Settings');
  // what was shown stays: the plan, the pose, the saved grasp, the gripper drawn
  await expect(status).toHaveText(before);
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 1 of \d+$/);
  await expect(card.getByTestId('saved-notice')).toBeVisible();
  await expect(card).not.toContainText('not planned yet');
  await settled(page);
  expect((await gripperStats(page)).finger).toBeGreaterThan(200);
  // and the store still has it
  expect((await planned('grasps.rq', prism.iri))[0]).toMatchObject({ pose: saved, selected: 'true' });

  // the retry, the store answering again
  await page.unroute('**/repositories/kb/statements');
  await page.getByTestId('plan-retry').click();
  await expect(error).toHaveCount(0, { timeout: 120_000 });
  await expect(status).toHaveText(before);
  await deletePart(prism.iri);

  // a 10 mm cube with the suction cup (its faces of 100 mm² are smaller than the cup's 707 mm²): no valid
  // match, so no plan.ru is sent and nothing is stored for the pair
  const small = await addBox('E2ENoValidMatch', 'E2E no valid match', [10, 10, 10]);
  await annotate(small.iri);
  const plans: string[] = [];
  page.on('request', (r) => {
    if (/graspPlan/.test(r.postData() ?? '')) plans.push(r.url());
  });
  await page.goto(`${base()}/parts/${encodeURIComponent(small.iri)}/plan?gripper=${encodeURIComponent(VACUUM)}`);
  await expect(page.getByTestId('status')).toContainText('0 valid matches', { timeout: 60_000 });
  await page.waitForFunction(() => !document.querySelector('.progress'), null, { timeout: 60_000 });
  await page.waitForTimeout(500);
  expect(plans).toEqual([]);
  expect(await planned('modes.rq', small.iri, VACUUM)).toEqual([]);
  await deletePart(small.iri);
});

test('at a pose the camera looks across the jaws: the contact of a small part is not hidden by the gripper', async ({ page }) => {
  // a nut-sized part (17 × 17 × 8 mm, lying flat) held from above by one side pair
  const nut = await addBox('E2EPoseSmall', 'E2E small part', [17, 17, 8]);
  await annotate(nut.iri);
  await page.goto(planner(nut.iri));
  await expect(page.getByTestId('plan-status')).toContainText('executable', { timeout: 120_000 });
  const card = page.getByTestId('grasp');
  await expect(card.getByTestId('pose-position')).toHaveText(/^Pose 1 of \d+$/);
  await settled(page);
  // the jaws close along x for Face 3 + Face 4 (x = 0, x = 17), along y for Face 5 + Face 6
  const faces = (await card.locator('.what').textContent()) ?? '';
  const closing = /Face 3 \+ Face 4/.test(faces) ? [1, 0, 0] : /Face 5 \+ Face 6/.test(faces) ? [0, 1, 0] : null;
  expect(closing, `the selected pair in "${faces}"`).not.toBeNull();
  const { eye, target } = await camera(page);
  const d = eye.map((e, i) => e - target[i]);
  const len = Math.hypot(...d);
  const dir = d.map((c) => c / len);
  // across the jaws, turned 0.35 towards the closing axis (the gripped faces at an angle, not edge-on) and
  // 0.45 up per 1 across: (1, 0.35, 0.45) / √1.325 in (across, closing, up)
  const norm = Math.sqrt(1 + 0.35 ** 2 + 0.45 ** 2);
  expect(Math.abs(dir[0] * closing![0] + dir[1] * closing![1] + dir[2] * closing![2])).toBeCloseTo(0.35 / norm, 2);
  expect(dir[2]).toBeCloseTo(0.45 / norm, 2);
  // the part seen alone (the gripper and the arm switched off: the same framing), then with the gripper: most of the
  // part's pixels are still the part's (only the fingers at its sides and the see-through body over it differ)
  await card.getByTestId('show-arm').uncheck();
  await card.getByTestId('show-gripper').uncheck();
  await settled(page);
  expect(await camera(page)).toEqual({ eye, target });
  await snapshotCanvas(page);
  await card.getByTestId('show-gripper').check();
  await settled(page);
  const seen = await unchangedPixels(page);
  expect(seen.part).toBeGreaterThan(800);
  expect(seen.unchanged / seen.part, `part pixels still the part's: ${seen.unchanged} of ${seen.part}`).toBeGreaterThan(0.6);
  await card.getByTestId('show-gripper').uncheck();
  await expect(page.locator('app-part-viewer .legend')).not.toContainText('gripper body');
  await card.getByTestId('show-gripper').check();
  await expect(page.locator('app-part-viewer .legend')).toContainText('gripper body (see-through)');
  await page.screenshot({ path: `${shots}/23-planner-small-part.png` });
  await deletePart(nut.iri);
});
