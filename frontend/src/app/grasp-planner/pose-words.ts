// The planner's results in an operator's words: link names, approach directions, why a mode
// or pose is not executable, and the score terms with their units (sparql/README.md,
// "What the planner does", names the terms and the reason texts this reads).
import { formatNumber, humanize } from '../shared/conditions';
import { localName } from '../sparql/sparql-text';
import { Vec3 } from './poses';

/** "SchunkWSG50-110Gearbox_FingerLeft" → "left finger", "…_Body" → "body", "…_SuctionCup" → "suction cup". */
export function linkName(iriOrLocalName: string): string {
  const name = localName(iriOrLocalName);
  const part = name.includes('_') ? name.slice(name.lastIndexOf('_') + 1) : name;
  const finger = /^Finger(\w+)$/.exec(part);
  if (finger) return `${humanize(finger[1]).toLowerCase()} finger`;
  return humanize(part).toLowerCase();
}

/**
 * What of a gripper link touches the part in a capability (its face list), in words: the pads of
 * parallel fingers, their outer faces from inside, their pins in a bore, the notch on a shaft, the cup.
 */
export function contactWord(capabilityClass: string): string {
  if (/Suction/.test(capabilityClass)) return 'cup';
  if (/VShapedNotch/.test(capabilityClass)) return 'notch';
  if (/CylindricalParallelFromInside/.test(capabilityClass)) return 'pin';
  if (/PlanarParallelFromInside/.test(capabilityClass)) return 'outer face';
  return 'pad';
}

/** The contact of each finger (cup) of a capability: "left finger pad · right finger pad". */
export function contactText(capabilityClass: string, links: Iterable<string>): string {
  const word = contactWord(capabilityClass);
  return [...links].map((l) => {
    const name = linkName(l);
    return word === 'cup' && /cup$/.test(name) ? name : `${name} ${word}`;
  }).join(' · ');
}

const AXES = ['x', 'y', 'z'];

/** A coordinate triple with at most two decimals and a real minus sign: "(0, −0.92, −0.38)". */
export function vectorText(v: Vec3): string {
  return `(${v.map((c) => formatNumber(c).replace('-', '−')).join(', ')})`;
}

/** How the gripper comes in, moving along v (object frame, +z up): "from above", "sideways along −y", "along (0, −0.92, −0.38)". */
export function approachWords(v: Vec3): string {
  const length = Math.hypot(...v) || 1;
  const u = v.map((c) => c / length);
  if (u[2] < -0.999) return 'from above';
  if (u[2] > 0.999) return 'from below';
  const axis = u.findIndex((c) => Math.abs(c) > 0.999);
  if (axis >= 0) return `sideways along ${u[axis] < 0 ? '−' : '+'}${AXES[axis]}`;
  if (Math.abs(u[2]) < 1e-3) return `sideways along ${vectorText(u as Vec3)}`;
  return `${u[2] < 0 ? 'from above' : 'from below'} at an angle, along ${vectorText(u as Vec3)}`;
}

const TRIPLE = /\((-?\d+(?:\.\d+)?(?:E-?\d+)?), (-?\d+(?:\.\d+)?(?:E-?\d+)?), (-?\d+(?:\.\d+)?(?:E-?\d+)?)\)/g;

/** One cause of the store's words: link names and directions in words, numbers rounded. */
function causeText(text: string): string {
  return text
    .replace(/^([\w.-]+) hits the (part|table)/, (_m, link: string, what: string) => `the ${linkName(link)} hits the ${what}`)
    .replace(/approaching along /g, 'approaching ')
    .replace(TRIPLE, (_m, x: string, y: string, z: string) => approachWords([Number(x), Number(y), Number(z)]))
    .replace(/(\d+\.\d{3,})( mm)/g, (_m, n: string, unit: string) => formatNumber(Number(n)) + unit);
}

/** "the part weighs 4.02 kg; two pads at 80 N and μ 0.3 hold 2.44 kg here with the safety factor 2" */
const WEIGHT_REASON = /^the part weighs /;
/** "the UR5e reaches none of the 96 poses with contact": the arm takes none of the poses that would grip */
const REACH_HEAD = /^the (.+) reaches none of the (\d+) poses? with contact$/;

/**
 * Why a mode is not executable (the store's `grasp:reason`): a summary and one line per cause.
 * "no collision-free pose among 288 candidates; X_FingerLeft hits the table at the pre-grasp
 * opening (144 poses, e.g. approaching along (0.000, -1.000, 0.000)); …" becomes "None of the 288
 * candidate poses is free of collisions:" and "the left finger hits the table at the pre-grasp
 * opening: 144 poses, e.g. approaching sideways along −y".
 */
export function notExecutableText(reason: string): { summary: string; causes: string[] } {
  // the grip touches without collision but cannot carry the part (the planner's GripHold): its
  // sentence names the weight and what the grip holds, in one piece: shown as the store says it
  if (WEIGHT_REASON.test(reason)) return { summary: 'The grip cannot hold the part\'s weight:', causes: [reason] };
  const parts = reason.split('; ').filter((p) => p.trim());
  const head = /^no collision-free pose among (\d+) candidates$/.exec(parts[0] ?? '');
  const reach = REACH_HEAD.exec(parts[0] ?? '');
  const causes = (head || reach ? parts.slice(1) : parts).map((p) => causeText(p.replace(/ \((\d+) poses?(?:, e\.g\. (.*))?\)$/,
    (_m, n: string, example?: string) => `: ${n} pose${n === '1' ? '' : 's'}${example ? `, e.g. ${example}` : ''}`)));
  const summary = head
    ? `None of the ${head[1]} candidate poses is free of collisions${causes.length ? ':' : '.'}`
    : reach ? `The ${reach[1]} reaches none of the ${reach[2]} poses where the gripper would hold the part${causes.length ? ':' : '.'}`
      : 'No pose of this match can be sampled:';
  return { summary, causes };
}

/** Why one pose collides (`grasp:reason` of a pose): "the left finger hits the table at the pre-grasp opening, approaching sideways along −y". */
export function poseReasonText(reason: string): string {
  return causeText(reason).replace(/ approaching /, ', approaching ');
}

/**
 * A score term (score-terms.rq: name, raw value) as a label and a value with its unit; `capabilityClass`
 * names what holds the part where it matters (a suction cup has no jaw).
 */
export function termText(name: string, value: number, capabilityClass = ''): { label: string; value: string } {
  switch (name) {
    case 'centreOfMassDistance':
      return { label: `${/Suction/.test(capabilityClass) ? 'Cup' : 'Jaw'} centre to centre of mass`, value: `${formatNumber(value, 1)} mm` };
    case 'padContactArea':
      return { label: 'Pad contact area', value: `${formatNumber(value, 0)} mm²` };
    case 'padContactLength':
      return { label: 'Pad contact length', value: `${formatNumber(value, 1)} mm` };
    case 'suctionCoverage':
      return { label: 'Cup on the face', value: `${formatNumber(value * 100, 0)} %` };
    case 'approachClearance':
      // capped at 10 mm by the planner: more is as good
      return { label: 'Approach clearance', value: value >= 10 ? '10 mm or more' : `${formatNumber(value, 1)} mm` };
    case 'approachAngle':
      return { label: 'Approach angle (0° = from above)', value: `${formatNumber((value * 180) / Math.PI, 0)}°` };
    case 'jawOpeningMargin':
      return { label: 'Jaw to its nearer limit', value: `${formatNumber(value, 1)} mm` };
    case 'graspDepth':
      return { label: 'How far the pads reach along the approach', value: `${formatNumber(value, 1)} mm` };
    case 'manipulability':
      // Yoshikawa's measure of the arm (m³): 0 at a singularity, where the arm cannot move the gripper every way
      return { label: 'Arm manipulability (0 = singular)', value: `${formatNumber(value, 4)} m³` };
    case 'jointLimitMargin':
      return { label: 'Arm joints to their nearer limit', value: `${formatNumber((value * 180) / Math.PI, 0)}°` };
    case 'gravityMargin':
      // 1 − safety factor × load: 0 % just holds with the safety factor, below 0 it slips
      return { label: 'Grip margin over the weight', value: `${formatNumber(value * 100, 0).replace('-', '−')} %` };
    default:
      return { label: humanize(name), value: formatNumber(value) };
  }
}

/** The main cause in a few words, for a list entry: "the left finger hits the table at the pre-grasp opening". */
export function mainCause(reason: string): string {
  const { summary, causes } = notExecutableText(reason);
  return (causes[0] ?? summary).replace(/: \d+ poses?(, e\.g\. .*)?$/, '');
}
