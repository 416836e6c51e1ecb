import { describe, expect, it } from 'vitest';
import { Binding } from '../sparql/sparql-text';
import { GraspMode } from './planning';
import {
  IDENTITY, Mat4, groupPoses, groupScoreTerms, matrixOf, multiply, orderByPlan, parentAxisInObject, parseFingerJoints,
  parsePlannedModes, parseSavedGrasp, planIsCurrent, plannedFor, preGraspPlacements, rotate, translated,
} from './poses';
import { approachWords, contactText, linkName, mainCause, notExecutableText, poseReasonText, termText, vectorText } from './pose-words';

const S = 'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox';
const BODY = S + '_Body', LEFT = S + '_FingerLeft', RIGHT = S + '_FingerRight';
const lit = (v: string | number | boolean) => ({ type: 'literal' as const, value: String(v) });
const uri = (v: string) => ({ type: 'uri' as const, value: v });

/** A poses.rq row: 12 numbers row-major (the last row 0 0 0 1), as the store sends them. */
function row(pose: string, rank: number, link: string, m: number[], extra: Binding = {}): Binding {
  const b: Binding = {
    mode: uri('urn:mode'), pose: uri(pose), poseRank: lit(rank), poseScore: lit(0.8), isCollisionFree: lit('true'),
    jawOpening: lit(50), preGraspJawOpening: lit(70), approachX: lit(0), approachY: lit(-1), approachZ: lit(0),
    approachDistance: lit(40), link: uri(link), ...extra,
  };
  m.forEach((v, i) => (b[`l${Math.floor(i / 4) + 1}${(i % 4) + 1}`] = lit(v)));
  b['l41'] = lit('0.0e0'); b['l42'] = lit('0.0e0'); b['l43'] = lit('0.0e0'); b['l44'] = lit('1.0e0');
  return b;
}

// The cube's z pair (Face1 z = 0, Face2 z = 50) gripped from the side, approaching along -y (numbers as the store gave
// them for CubeBlock x Schunk): the gripper's x axis goes to +z, its y axis to -x, its z axis (the approach axis) to -y.
const LEFT_AT_GRASP = [0, -1, 0, 25, 0, 0, -1, 49.5, 1, 0, 0, 0];
const RIGHT_AT_GRASP = [0, 1, 0, 25, 0, 0, -1, 49.5, -1, 0, 0, 50];
const BODY_AT_GRASP = [0, -1, 0, 25, 0, 0, -1, 121.5, 1, 0, 0, 25];
// the fingers' own transformations (gripper-parts.rq): left at x = -40, right turned 180° about z at x = +40, both z = 72
const LEFT_OWN: Mat4 = [1, 0, 0, -40, 0, 1, 0, 0, 0, 0, 1, 72, 0, 0, 0, 1];
const RIGHT_OWN: Mat4 = [-1, 0, 0, 40, 0, -1, 0, 0, 0, 0, 1, 72, 0, 0, 0, 1];

describe('placement maths (4x4 row-major, mm)', () => {
  it('multiplies: a 90° turn about z after a 10 mm shift along x puts the shift on +y', () => {
    const turn: Mat4 = [0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    const shift: Mat4 = [1, 0, 0, 10, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    expect(multiply(turn, shift)).toEqual([0, -1, 0, 0, 1, 0, 0, 10, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(multiply(shift, turn)).toEqual([0, -1, 0, 10, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(multiply(IDENTITY, turn)).toEqual(turn);
    expect(rotate(turn, [1, 0, 0])).toEqual([0, 1, 0]);
    expect(translated(turn, [1, 2, 3])).toEqual([0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]);
  });

  it('reads a11…a44 and l11…l44 from result rows; a missing entry is no matrix', () => {
    const b = row('urn:p', 1, LEFT, LEFT_AT_GRASP);
    expect(matrixOf(b, 'l')).toEqual([...LEFT_AT_GRASP, 0, 0, 0, 1]);
    const partial: Binding = { a11: lit(1) };
    expect(matrixOf(partial, 'a')).toBeUndefined();
  });

  it('turns a finger joint axis from the parent frame into the object frame', () => {
    // the left finger opens along -x of the gripper, which the pose turns to -z; the right one (+x) to +z
    const left = parentAxisInObject([...LEFT_AT_GRASP, 0, 0, 0, 1], LEFT_OWN, [-1, 0, 0]);
    const right = parentAxisInObject([...RIGHT_AT_GRASP, 0, 0, 0, 1], RIGHT_OWN, [1, 0, 0]);
    expect(left.map((c) => c + 0)).toEqual([0, 0, -1]);
    expect(right.map((c) => c + 0)).toEqual([0, 0, 1]);
  });

  it('puts the pre-grasp pose 40 mm back along the approach with each finger 10 mm further out', () => {
    const [pose] = groupPoses([row('urn:p', 1, BODY, BODY_AT_GRASP), row('urn:p', 1, LEFT, LEFT_AT_GRASP), row('urn:p', 1, RIGHT, RIGHT_AT_GRASP)]);
    const joints = parseFingerJoints([
      { finger: uri(LEFT), axisX: lit(-1), axisY: lit(0), axisZ: lit(0), jointValue: lit(40), lowerLimit: lit(0), upperLimit: lit(55),
        approachX: lit(0), approachY: lit(0), approachZ: lit(1) },
      { finger: uri(RIGHT), axisX: lit(1), axisY: lit(0), axisZ: lit(0), jointValue: lit(40), lowerLimit: lit(0), upperLimit: lit(55),
        approachX: lit(0), approachY: lit(0), approachZ: lit(1) },
    ]);
    const pre = preGraspPlacements(pose, joints, new Map([[LEFT, LEFT_OWN], [RIGHT, RIGHT_OWN]]));
    const t = (m: Mat4) => [m[3], m[7], m[11]];
    // back against (0, -1, 0) by 40: y + 40; the jaw opens from 50 to 70 mm: each finger 10 mm, left down, right up
    expect(t(pre.get(BODY)!)).toEqual([25, 161.5, 25]);
    expect(t(pre.get(LEFT)!)).toEqual([25, 89.5, -10]);
    expect(t(pre.get(RIGHT)!)).toEqual([25, 89.5, 60]);
    // the finger origins (on the pads) are then 70 mm apart: the pre-grasp opening
    expect(t(pre.get(RIGHT)!)[2] - t(pre.get(LEFT)!)[2]).toBe(70);
    // rotations stay
    expect(pre.get(LEFT)!.filter((_, i) => i % 4 !== 3)).toEqual([...LEFT_AT_GRASP, 0, 0, 0, 1].filter((_, i) => i % 4 !== 3));
  });

  it('without finger joints (suction) only the approach moves the links', () => {
    const [pose] = groupPoses([row('urn:p', 1, BODY, BODY_AT_GRASP, { preGraspJawOpening: undefined, jawOpening: undefined })]);
    const pre = preGraspPlacements(pose, parseFingerJoints([]), new Map());
    expect(pre.get(BODY)![7]).toBe(161.5);
  });
});

describe('the store\'s planning rows', () => {
  it('groups poses.rq rows per pose, in rank order, with each link\'s placement', () => {
    const poses = groupPoses([
      row('urn:p2', 2, BODY, BODY_AT_GRASP), row('urn:p1', 1, LEFT, LEFT_AT_GRASP),
      row('urn:p1', 1, BODY, BODY_AT_GRASP, {}), row('urn:p2', 2, LEFT, LEFT_AT_GRASP),
    ]);
    expect(poses.map((p) => p.iri)).toEqual(['urn:p1', 'urn:p2']);
    expect([...poses[0].placements.keys()]).toEqual([LEFT, BODY]);
    expect(poses[0]).toMatchObject({ rank: 1, jawOpening: 50, preGraspJawOpening: 70, approach: [0, -1, 0], approachDistance: 40, collisionFree: true });
  });

  const mode = (capability: string, condition: string, valid: boolean): GraspMode => ({
    key: `${capability} ${condition}`, capability, capabilityClass: '', condition, conditionClass: '', faces: [], params: {},
    valid, reasons: [], checks: [],
  });
  const planned = (m: string, rank: number, capability: string, condition: string, valid: boolean, executable: boolean, reason?: string): Binding => ({
    mode: uri(m), modeRank: lit(rank), capability: uri(capability), condition: uri(condition), isValid: lit(valid),
    isExecutable: lit(executable), poseCount: lit(executable ? 42 : 1), ...(reason ? { reason: lit(reason) } : {}),
  });

  it('reads modes.rq (one row per reason), checks that the plan fits the matches, orders by the plan\'s rank', () => {
    const plan = parsePlannedModes([
      planned('urn:m1', 3, 'urn:c', 'urn:z', true, false, 'no collision-free pose among 2 candidates'),
      planned('urn:m1', 3, 'urn:c', 'urn:z', true, false, 'second reason'),
      planned('urn:m2', 1, 'urn:c', 'urn:y', true, true),
      planned('urn:m3', 2, 'urn:c', 'urn:x', true, true),
    ]);
    expect(plan.get('urn:c urn:z')).toMatchObject({ iri: 'urn:m1', rank: 3, executable: false, poseCount: 1,
      reasons: ['no collision-free pose among 2 candidates', 'second reason'] });
    const modes = [mode('urn:c', 'urn:x', true), mode('urn:c', 'urn:y', true), mode('urn:c', 'urn:z', true)];
    expect(planIsCurrent(modes, plan)).toBe(true);
    expect(orderByPlan(modes, plan).map((m) => m.condition)).toEqual(['urn:y', 'urn:x', 'urn:z']);
    expect(orderByPlan(modes, null).map((m) => m.condition)).toEqual(['urn:x', 'urn:y', 'urn:z']);
    // a face flagged noGrasp since: the match is invalid now, the plan says valid
    expect(planIsCurrent([mode('urn:c', 'urn:x', false), modes[1], modes[2]], plan)).toBe(false);
    // a condition gone or new
    expect(planIsCurrent(modes.slice(0, 2), plan)).toBe(false);
    expect(planIsCurrent([], new Map())).toBe(false);
  });

  it('reads for which placement each mode was planned; a plan for another one (or as drawn) is not current', () => {
    const pl = (m: string, condition: string, placement?: string): Binding => ({
      ...planned(m, 1, 'urn:c', condition, true, true), ...(placement ? { placement: uri(placement) } : {}),
    });
    const plan = parsePlannedModes([pl('urn:m1', 'urn:x', 'urn:p1'), pl('urn:m2', 'urn:y', 'urn:p1')]);
    expect(plan.get('urn:c urn:x')?.placement).toBe('urn:p1');
    expect(plannedFor(plan, 'urn:p1')).toBe(true);
    expect(plannedFor(plan, 'urn:p3')).toBe(false);
    expect(plannedFor(plan, undefined)).toBe(false);
    // planned as drawn (no grasp:forPlacement), and the part has no placements either
    const asDrawn = parsePlannedModes([pl('urn:m1', 'urn:x')]);
    expect(asDrawn.get('urn:c urn:x')?.placement).toBeUndefined();
    expect(plannedFor(asDrawn, undefined)).toBe(true);
    expect(plannedFor(asDrawn, 'urn:p1')).toBe(false);
  });

  it('reads score terms and the saved grasp', () => {
    const terms = groupScoreTerms([
      { mode: uri('urn:m'), pose: uri('urn:p'), term: lit('approachAngle'), value: lit(0) },
      { mode: uri('urn:m'), pose: uri('urn:p'), term: lit('padContactArea'), value: lit('1257.1') },
    ]);
    expect(terms.get('urn:p')).toEqual([{ name: 'approachAngle', value: 0 }, { name: 'padContactArea', value: 1257.1 }]);
    expect(parseSavedGrasp([])).toBeNull();
    expect(parseSavedGrasp([{ pose: uri('urn:p'), mode: uri('urn:m'), selection: uri('urn:s') }])).toEqual({ pose: 'urn:p', mode: 'urn:m' });
  });
});

describe('plain words', () => {
  it('names the gripper\'s contact surfaces, not its face numbers', () => {
    const fingers = ['http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox_FingerLeft',
      'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox_FingerRight'];
    const G = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';
    expect(contactText(G + 'PlanarParallelFromOutsideGrasp', fingers)).toBe('left finger pad · right finger pad');
    expect(contactText(G + 'PlanarParallelFromInsideGrasp', fingers)).toBe('left finger outer face · right finger outer face');
    expect(contactText(G + 'CylindricalParallelFromInsideGrasp', fingers)).toBe('left finger pin · right finger pin');
    expect(contactText(G + 'VShapedNotchFromOutsideGrasp', fingers)).toBe('left finger notch · right finger notch');
    expect(contactText(G + 'PlanarSurfaceVacuumSuctionGrasp', ['http://kb.local/rest/kb/smerobotics.owl#VacuumGripperSC30_SuctionCup']))
      .toBe('suction cup');
  });

  it('names links and approach directions', () => {
    expect(linkName(LEFT)).toBe('left finger');
    expect(linkName(BODY)).toBe('body');
    expect(linkName('http://kb.local/rest/kb/smerobotics.owl#VacuumGripperSC30_SuctionCup')).toBe('suction cup');
    expect(approachWords([0, 0, -1])).toBe('from above');
    expect(approachWords([0, 0, 1])).toBe('from below');
    expect(approachWords([0, -1, 0])).toBe('sideways along −y');
    expect(approachWords([0, -0.924, -0.383])).toBe('from above at an angle, along (0, −0.92, −0.38)');
    expect(vectorText([1, -0.5, 0])).toBe('(1, −0.5, 0)');
  });

  it('says why a mode is not executable, cause by cause', () => {
    const reason = 'no collision-free pose among 288 candidates; SchunkWSG50-110Gearbox_FingerLeft hits the table at the pre-grasp '
      + 'opening (144 poses, e.g. approaching along (0.000, -1.000, 0.000)); SchunkWSG50-110Gearbox_Body hits the part at the grasp '
      + '(1 poses, e.g. approaching along (0.000, 0.000, -1.000)); the pads miss the faces (3 poses)';
    expect(notExecutableText(reason)).toEqual({
      summary: 'None of the 288 candidate poses is free of collisions:',
      causes: [
        'the left finger hits the table at the pre-grasp opening: 144 poses, e.g. approaching sideways along −y',
        'the body hits the part at the grasp: 1 pose, e.g. approaching from above',
        'the pads miss the faces: 3 poses',
      ],
    });
    expect(mainCause(reason)).toBe('the left finger hits the table at the pre-grasp opening');
    expect(mainCause('the notches miss the face here')).toBe('the notches miss the face here');
    expect(notExecutableText('the notches miss the face here')).toEqual({ summary: 'No pose of this match can be sampled:', causes: ['the notches miss the face here'] });
    expect(notExecutableText('the faces are 123.456 mm apart, beyond what the fingers\' joints reach').causes)
      .toEqual(['the faces are 123.46 mm apart, beyond what the fingers\' joints reach']);
    // a grip that cannot carry the part: the store's sentence as it is, in the list and on the card
    const heavy = 'the part weighs 4.02 kg; two pads at 80 N and μ 0.3 hold 2.44 kg here with the safety factor 2';
    expect(notExecutableText(heavy)).toEqual({ summary: 'The grip cannot hold the part\'s weight:', causes: [heavy] });
    expect(mainCause(heavy)).toBe(heavy);
    // the arm reaches none of the poses: the store's reason, its count and example as for collisions
    const far = 'the UR5e reaches none of the 96 poses with contact; beyond the arm\'s reach (96 poses, e.g. 1,009 mm from the '
      + 'robot\'s base: beyond its 850 mm reach)';
    expect(notExecutableText(far)).toEqual({
      summary: 'The UR5e reaches none of the 96 poses where the gripper would hold the part:',
      causes: ['beyond the arm\'s reach: 96 poses, e.g. 1,009 mm from the robot\'s base: beyond its 850 mm reach'],
    });
    expect(mainCause(far)).toBe('beyond the arm\'s reach');
    expect(poseReasonText('SchunkWSG50-110Gearbox_FingerRight hits the table at the pre-grasp opening approaching along (0.000, -1.000, 0.000)'))
      .toBe('the right finger hits the table at the pre-grasp opening, approaching sideways along −y');
  });

  it('gives the score terms with units', () => {
    expect(termText('approachAngle', Math.PI / 2)).toEqual({ label: 'Approach angle (0° = from above)', value: '90°' });
    expect(termText('approachClearance', 10).value).toBe('10 mm or more');
    expect(termText('approachClearance', 3.25).value).toBe('3.3 mm');
    expect(termText('centreOfMassDistance', 6e-15).value).toBe('0 mm');
    expect(termText('padContactArea', 1257.13).value).toBe('1257 mm²');
    expect(termText('suctionCoverage', 0.5).value).toBe('50 %');
    expect(termText('jawOpeningMargin', 25.0000003).value).toBe('25 mm');
    expect(termText('graspDepth', 17.25)).toEqual({ label: 'How far the pads reach along the approach', value: '17.3 mm' });
    // 1 − safety factor × load: 0.375 → 37.5 % margin; a grip that slips has a negative one
    expect(termText('gravityMargin', 0.375)).toEqual({ label: 'Grip margin over the weight', value: '38 %' });
    expect(termText('gravityMargin', -0.64).value).toBe('−64 %');
    expect(termText('manipulability', 0.0412345)).toEqual({ label: 'Arm manipulability (0 = singular)', value: '0.0412 m³' });
    expect(termText('jointLimitMargin', Math.PI / 2)).toEqual({ label: 'Arm joints to their nearer limit', value: '90°' });
    expect(termText('somethingNew', 1.234).label).toBe('Something new');
    // a suction cup has no jaw: its centre is what the term measures from
    expect(termText('centreOfMassDistance', 11.52).label).toBe('Jaw centre to centre of mass');
    expect(termText('centreOfMassDistance', 11.52, 'http://kb.local/rest/kb/bd-thesis-dev.owl#PlanarSurfaceVacuumSuctionGrasp'))
      .toEqual({ label: 'Cup centre to centre of mass', value: '11.5 mm' });
  });
});
