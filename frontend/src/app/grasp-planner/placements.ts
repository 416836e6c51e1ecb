// How a part can rest on the table (planning/placements.rq, stored by
// annotation/30-resting-placements.ru), in the operator's words, and which one the planner
// plans for. Pure: no three.js, no store.
import { faceLabel } from '../shared/conditions';
import { Binding, bool, localName, num, str } from '../sparql/sparql-text';
import { Mat4, matrixOf } from './poses';

export interface RestingPlacement {
  iri: string;
  /** 1 = most stable */
  rank: number;
  /** the probability of coming to rest so, 0..1 */
  stability: number;
  /** radians */
  tippingAngle?: number;
  /** the one the planner plans for: the operator's choice, else rank 1 */
  current: boolean;
  /** the part's faces lying on the table; none when it rests on edges or corners only */
  faces: string[];
  /** 4×4 row-major: the object's frame into the table's (table plane z = 0, +z up) */
  transformation: Mat4;
}

/** placements.rq rows (one per placement and support face) → placements by rank. */
export function parsePlacements(rows: Binding[]): RestingPlacement[] {
  const out = new Map<string, RestingPlacement>();
  for (const b of rows) {
    const iri = str(b, 'placement');
    const transformation = matrixOf(b, 'a');
    if (!iri || !transformation) continue;
    let p = out.get(iri);
    if (!p) {
      p = {
        iri, rank: num(b, 'rank') ?? Number.MAX_SAFE_INTEGER, stability: num(b, 'stability') ?? 0,
        tippingAngle: num(b, 'tippingAngle'), current: bool(b, 'current') ?? false, faces: [], transformation,
      };
      out.set(iri, p);
    }
    const face = str(b, 'face');
    if (face && !p.faces.includes(face)) p.faces.push(face);
  }
  return [...out.values()].sort((a, b) => a.rank - b.rank || (a.iri < b.iri ? -1 : a.iri > b.iri ? 1 : 0));
}

/** The placement the planner plans for (and the view draws): the current one, else rank 1; null: none stored (as drawn). */
export function currentPlacement(placements: readonly RestingPlacement[]): RestingPlacement | null {
  return placements.find((p) => p.current) ?? placements.find((p) => p.rank === 1) ?? placements[0] ?? null;
}

/** "34 %"; below half a percent "< 1 %" (a cylinder's end face), never "0 %" for a way it can rest. */
export function stabilityText(stability: number): string {
  const percent = stability * 100;
  return percent < 0.5 ? '< 1 %' : `${Math.round(percent)} %`;
}

/** What it lies on: "Face 3", "Face 1 + Face 2", or "its edges" (a placement without a face on the table). */
export function supportText(p: RestingPlacement): string {
  return p.faces.length ? faceLabel(p.faces) : 'its edges';
}

/** The choice as the "Rests on" list shows it: "On Face 3 (most stable, 38 %)", "On Face 1 + Face 2 (12 %)", "On its edges (9 %)". */
export function placementOption(p: RestingPlacement): string {
  return `On ${supportText(p)} (${p.rank === 1 ? 'most stable, ' : ''}${stabilityText(p.stability)})`;
}

/**
 * For which placement a plan was made (modes.rq's ?placement: absent when the part was planned
 * as drawn): "resting on Face 3", "resting on its edges", "standing as drawn".
 */
export function restingText(placementIri: string | undefined, placements: readonly RestingPlacement[]): string {
  if (!placementIri) return 'standing as drawn';
  const p = placements.find((x) => x.iri === placementIri);
  return p ? `resting on ${supportText(p)}` : `resting as ${localName(placementIri)}`;
}

/**
 * The placement that rests the part on a face the operator clicked ("Place on this face"): the
 * most stable one with that face on the table, the face alone before it with others (a part on
 * two coplanar faces). Undefined: the part cannot come to rest on it (it would tip over).
 */
export function placementOnFace(placements: readonly RestingPlacement[], faceIri: string): RestingPlacement | undefined {
  const on = placements.filter((p) => p.faces.includes(faceIri));
  return on.find((p) => p.faces.length === 1) ?? on[0];
}
