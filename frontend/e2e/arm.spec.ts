// The Grasp Planner draws the workcell's arm (the UR5e of workcell.ttl) at the selected
// pose's joint values, says whether it reaches the pose, lets the operator move the part's pick
// location (out of reach: no executable grasp, the reach reason; back: executable again), and
// "Export for the robot" downloads the grasps as a file. Its own part, deleted at the end.
import { readFileSync } from 'node:fs';
import { Page, expect, test } from '@playwright/test';
import { expectAccessible } from './a11y';
import { armJointPixels } from './pixels';
import { SCHUNK, addBox, annotate, deletePart, planned } from './store';
import { rendered } from './view';

const base = () => process.env['E2E_BASE_URL']!;
const planner = (iri: string) => `${base()}/parts/${encodeURIComponent(iri)}/plan?gripper=${encodeURIComponent(SCHUNK)}`;
const shots = 'test-results/screenshots';

async function settled(page: Page) {
  await page.waitForFunction(() => !document.querySelector('.progress'), null, { timeout: 120_000 });
  await rendered(page);
  await page.waitForTimeout(500);
}

test('the arm at the grasp, moved out of reach and back, and the grasps exported for the robot', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // a 50 mm cube at the workcell's default place, x 450 mm in front of the UR5e's base: the
  // side pairs are gripped from above, well inside the arm's 850 mm
  const cube = await addBox('E2EArmCube', 'E2E arm cube', [50, 50, 50]);
  await annotate(cube.iri);
  await page.goto(planner(cube.iri));
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first',
    { timeout: 120_000 });
  await expect(page.getByTestId('pick-x')).toHaveValue('450');
  await expect(page.getByTestId('pick-y')).toHaveValue('0');
  await expect(page.getByTestId('pick-note')).toContainText('The workcell\'s default place');
  await expect(page.getByTestId('pick-note')).toContainText('the UR5e\'s base stands at x 0 mm, y 0 mm and reaches 850 mm');

  // the best match's first pose: reachable, the arm drawn at its joint values
  const card = page.getByTestId('grasp');
  const reach = card.getByTestId('reach');
  await expect(reach).toContainText('✓ Reachable by the UR5e');
  await expect(reach).toHaveAttribute('data-arm', 'arm');
  // the GUI's forward kinematics of the ontology's chain at the stored joint values puts the gripper where
  // the store's inverse kinematics said (grasp:workcellPose): two computations, one place
  const gap = Number(await reach.getAttribute('data-flange-gap'));
  expect(gap).toBeLessThan(0.5);
  await reach.locator('summary').click();
  await expect(reach.locator('dt')).toHaveText(['shoulder pan joint', 'shoulder lift joint', 'elbow joint', 'wrist 1 joint', 'wrist 2 joint',
    'wrist 3 joint']);
  await expect(page.locator('app-part-viewer .legend')).toContainText('UR5e (arm)');
  await settled(page);
  await card.getByTestId('whole-arm').click();
  await settled(page);
  const withArm = await armJointPixels(page);
  expect(withArm, 'joint housings drawn').toBeGreaterThan(400);
  await page.screenshot({ path: `${shots}/40-planner-arm.png` });
  await card.getByTestId('show-arm').uncheck();
  await expect(reach).toHaveAttribute('data-arm', 'hidden');
  await settled(page);
  expect(await armJointPixels(page), 'no housings with the arm hidden').toBeLessThan(withArm / 20);
  await card.getByTestId('show-arm').check();
  await expectAccessible(page, 'the Grasp Planner with the arm');

  // "Export for the robot": the file downloads, its first grasp is the store's first, in metres in the workcell's frame
  await page.getByTestId('export-format').selectOption('json');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-robot').click()]);
  expect(download.suggestedFilename()).toMatch(/\.json$/);
  const doc = JSON.parse(readFileSync((await download.path())!, 'utf8'));
  const rows = await planned('grasps.rq', cube.iri);
  expect(doc.grasps.length).toBe(new Set(rows.map((r) => r['pose'])).size);
  const first = doc.grasps[0], row = rows[0];
  expect(first.provenance.pose).toBe(row['pose']);
  const p = first.grasp_pose.pose.position;
  expect(p.x).toBeCloseTo(Number(row['w14']) / 1000, 6);
  expect(p.y).toBeCloseTo(Number(row['w24']) / 1000, 6);
  expect(p.z).toBeCloseTo(Number(row['w34']) / 1000, 6);
  const q = first.grasp_pose.pose.orientation;
  expect(Math.hypot(q.x, q.y, q.z, q.w)).toBeCloseTo(1, 9);
  await page.getByTestId('export-format').selectOption('yaml');
  const [yaml] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-robot').click()]);
  expect(yaml.suggestedFilename()).toMatch(/\.ya?ml$/);
  expect(readFileSync((await yaml.path())!, 'utf8')).toMatch(/^\s*grasp_pose:/m);

  // moved 1.5 m from the robot's base: out of reach, planned again, nothing executable, the reason in words
  await page.getByTestId('pick-x').fill('1500');
  await page.getByTestId('pick-move').click();
  await expect(page.getByTestId('plan-status')).toContainText('No executable grasp with this gripper', { timeout: 120_000 });
  await expect(page.getByTestId('pick-note')).toContainText('Set for this part');
  await expect(page.getByTestId('export-robot')).toBeDisabled();
  const yPair = page.getByTestId('match').filter({ hasText: 'Part: Face 5 + Face 6 ·' });
  await expect(yPair.getByTestId('not-executable-line')).toContainText('beyond the arm\'s reach');
  await yPair.click();
  const why = card.getByTestId('not-executable');
  await expect(why).toContainText(/The UR5e reaches none of the \d+ poses where the gripper would hold the part/);
  await expect(why).toContainText(/beyond its 850 mm reach/);
  expect(await planned('grasps.rq', cube.iri)).toEqual([]);
  await settled(page);
  await page.screenshot({ path: `${shots}/41-planner-out-of-reach.png` });

  // back in front of the robot: executable again
  await page.getByTestId('pick-x').fill('450');
  await page.getByTestId('pick-move').click();
  await expect(page.getByTestId('plan-status')).toHaveText('2 of 3 valid matches executable: collision-free poses found, ranked first',
    { timeout: 120_000 });
  await expect(card.getByTestId('reach')).toContainText('✓ Reachable by the UR5e');
  expect((await planned('grasps.rq', cube.iri)).length).toBeGreaterThan(0);

  // what the operator typed wrong is said, and nothing moves
  await page.getByTestId('pick-y').fill('');
  await page.getByTestId('pick-move').click();
  await expect(page.getByTestId('pick-problem')).toHaveText('y is not a number: enter millimetres');
  expect(errors).toEqual([]);
  await deletePart(cube.iri);
});
