// What the Grasp Planner adds to the part in the 3D view: the gripper's links at a grasp pose,
// an outline of them at the pre-grasp pose (the approach), and the table the part
// rests on. Poses are in the object's frame; the part and all placed in its frame go into one
// group whose matrix is the resting placement's (object frame → table frame: table plane z = 0,
// +z up, where the planner puts the table), identity when the part has none (as drawn: the table
// under its lowest point). Millimetres.
import {
  BufferGeometry, DoubleSide, Group, LineBasicMaterial, LineSegments, Matrix4, Mesh, MeshBasicMaterial, Object3D, PlaneGeometry,
} from 'three';
import { BrepObject } from '../brep/brep-owl-loader';
import { IDENTITY, Mat4 } from './poses';

export const GHOST_COLOR = '#5b7fc7';
export const TABLE_COLOR = '#dfe4ea';

/** A row-major 4×4 (the store's a11 … a44) as a three.js matrix (Matrix4.set takes rows). */
export function toMatrix4(m: Mat4): Matrix4 {
  return new Matrix4().set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], m[12], m[13], m[14], m[15]);
}

function place(o: Object3D, m: Mat4): void {
  o.matrixAutoUpdate = false;
  o.matrix.copy(toMatrix4(m));
  o.matrixWorldNeedsUpdate = true;
}

/** The gripper's links (each a BrepObject in its own shape's coordinates) placed at a pose, and their pre-grasp ghost. */
export class GraspScene {
  /** the links at the grasp: faces to hover and paint */
  readonly gripper = new Group();
  /** the links at the pre-grasp pose as outlines, not pickable; shares the links' edge geometry */
  readonly ghost = new Group();
  private readonly ghosts = new Map<string, Object3D>();
  private static readonly ghostEdges = new LineBasicMaterial({ color: GHOST_COLOR, transparent: true, opacity: 0.7 });

  constructor(readonly links: ReadonlyMap<string, BrepObject>) {
    this.gripper.name = 'gripper at the grasp';
    this.ghost.name = 'gripper at the pre-grasp pose';
    for (const [iri, link] of links) {
      this.gripper.add(link);
      const copy = new Group();
      copy.name = `${link.name} (pre-grasp)`;
      // an outline (the links' edges): a see-through copy in front of the part hid the contact
      const edges = new LineSegments(link.edges.geometry, GraspScene.ghostEdges);
      edges.raycast = () => undefined;
      copy.add(edges);
      this.ghosts.set(iri, copy);
      this.ghost.add(copy);
    }
  }

  /** Puts each link where `grasp` says, and its ghost where `preGrasp` says; links without a placement are hidden. */
  place(grasp: ReadonlyMap<string, Mat4>, preGrasp: ReadonlyMap<string, Mat4> | null): void {
    for (const [iri, link] of this.links) {
      const m = grasp.get(iri);
      link.visible = !!m;
      if (m) place(link, m);
      const ghost = this.ghosts.get(iri)!;
      const g = preGrasp?.get(iri);
      ghost.visible = !!g;
      if (g) place(ghost, g);
    }
  }
}

/**
 * Puts the part's frame (a group holding the part, and the gripper at its pose) where the part
 * rests: the placement's matrix, or as drawn (identity) when it has none.
 */
export function restOn(frame: Object3D, placement: Mat4 | null): void {
  place(frame, placement ?? IDENTITY);
}

/**
 * The table under a part: a square in the table's plane (a hair below it, so the part's bottom
 * face wins the depth test), around the part with room for the fingers. With a placement that
 * plane is the table frame's z = 0; without one, the plane of the part's lowest point.
 */
export function tableUnder(part: BrepObject, placement: Mat4 | null = null): Mesh {
  const table = new Mesh(new PlaneGeometry(1, 1),
    // see-through a little: a link that goes below the table (the planner's "hits the table") shows under it
    new MeshBasicMaterial({ color: TABLE_COLOR, side: DoubleSide, transparent: true, opacity: 0.75, depthWrite: false,
      polygonOffset: true, polygonOffsetFactor: 4, polygonOffsetUnits: 4 }));
  table.name = 'table';
  table.raycast = () => undefined;
  putTableUnder(table, part, placement);
  return table;
}

/** Moves (and sizes) a table from `tableUnder` under the part resting in `placement` (null: as drawn). */
export function putTableUnder(table: Mesh, part: BrepObject, placement: Mat4 | null): void {
  const geometry: BufferGeometry = part.mesh.geometry;
  if (!geometry.boundingBox) geometry.computeBoundingBox();
  const box = geometry.boundingBox!.clone();
  // (the box of the turned box: a little larger than the part's when the turn is not by right angles, which only widens the table)
  if (placement) box.applyMatrix4(toMatrix4(placement));
  const half = Math.max(box.max.x - box.min.x, box.max.y - box.min.y) * 0.8 + 30;
  table.scale.set(2 * half, 2 * half, 1);
  table.position.set((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2, (placement ? 0 : box.min.z) - 0.2);
  table.updateMatrix();
}
