// Where the camera looks from at a grasp pose: the default view put the gripper's
// body and its pre-grasp copy between the camera and the part, so that on a hex nut the part
// could not be seen at all. Across the jaws (perpendicular to the closing axis and to the
// approach) both fingers, the part between them and the contact are in view, the body above or
// behind them out of the line of sight. Pure: no three.js.
import { Mat4, Vec3, cross, dot, normalized, rotate } from './poses';

/** How far the camera rises towards the gripper's side (tan ≈ 24°): the contact seen a little from above. */
const LIFT = 0.45;
/**
 * How far it turns from straight across the jaws towards the closing axis (tan ≈ 19°): the gripped
 * faces (their normals along that axis) at an angle instead of edge-on, the fingers still apart.
 */
const TOWARDS_CLOSING = 0.35;
/** The usual viewpoint (front, right, above): of the two sides across the jaws, the camera takes the one nearer to it. */
const ISO: Vec3 = [1, -1, 1];

/**
 * The direction from the grasp towards the camera, in the view's (table's) frame, unit: across the
 * jaws, turned a little towards the closing axis, and `LIFT` back along the approach (the gripper's
 * side). `approach` (unit) and the fingers' placements are in the part's frame, `placement` takes
 * it to the table's (identity: as drawn). With fewer than two fingers (a suction cup) any side of
 * the approach will do: the one nearest the usual view. Null when the approach is unknown.
 */
export function viewAcrossJaws(approach: Vec3, fingers: readonly Mat4[], placement: Mat4): Vec3 | null {
  const a = normalized(rotate(placement, approach));
  if (!a) return null;
  let side: Vec3 | null = null;
  let closing: Vec3 = [0, 0, 0];
  if (fingers.length >= 2) {
    // the fingers' origins lie on the closing axis, one on each side of the part
    const f0 = fingers[0], f1 = fingers[1];
    const axis = normalized(rotate(placement, [f0[3] - f1[3], f0[7] - f1[7], f0[11] - f1[11]]));
    if (axis) {
      side = normalized(cross(axis, a));
      // of its two directions the one towards the usual view: the same view whichever finger is which
      if (side) closing = dot(axis, ISO) < 0 ? [-axis[0], -axis[1], -axis[2]] : axis;
    }
  }
  // a cup, or fingers along the approach: the side of the approach nearest the usual view
  side ??= normalized(cross(cross(a, ISO), a)) ?? normalized(cross(a, [0, 0, 1])) ?? [1, 0, 0];
  if (dot(side, ISO) < 0) side = [-side[0], -side[1], -side[2]];
  let d = normalized([0, 1, 2].map((i) => side![i] + TOWARDS_CLOSING * closing[i] - LIFT * a[i]) as Vec3)!;
  // straight down or up, the orbit controls (z up) cannot turn: lean it towards the usual view
  if (Math.abs(d[2]) > 0.97) d = normalized([d[0] + 0.25 * ISO[0], d[1] + 0.25 * ISO[1], d[2]])!;
  return d;
}
