import { Box3, BufferGeometry, Mesh, Object3D, Vector3 } from 'three';

/** The standard views: the direction from the target to the camera (z up). */
export const STANDARD_VIEWS = {
  front: new Vector3(0, -1, 0),
  top: new Vector3(0, -1e-3, 1),
  side: new Vector3(1, 0, 0),
  iso: new Vector3(1, -1.6, 1.1),
} as const;
export type StandardView = keyof typeof STANDARD_VIEWS;

/**
 * The box the view frames: what it shows, but for subtrees marked `userData['unframed']` (an arm
 * reaching in from a metre away: the view frames the part and the gripper), unless `everything`.
 * As Box3.setFromObject: each geometry's box in world coordinates.
 */
export function framedBox(root: Object3D, everything = false): Box3 {
  const box = new Box3();
  root.updateWorldMatrix(true, true);
  const visit = (o: Object3D): void => {
    if (!everything && o.userData['unframed']) return;
    const geometry = (o as Mesh).geometry as BufferGeometry | undefined;
    if (geometry) {
      if (!geometry.boundingBox) geometry.computeBoundingBox();
      box.union(geometry.boundingBox!.clone().applyMatrix4(o.matrixWorld));
    }
    for (const child of o.children) visit(child);
  };
  visit(root);
  return box;
}

/** Distance at which a sphere of this radius just fits the narrower of the vertical and horizontal fields of view (5 % margin). */
export function fitDistance(radius: number, verticalFovDegrees: number, aspect: number): number {
  const v = (verticalFovDegrees * Math.PI) / 180;
  const h = 2 * Math.atan(Math.tan(v / 2) * aspect);
  return (radius / Math.sin(Math.min(v, h) / 2)) * 1.05;
}
