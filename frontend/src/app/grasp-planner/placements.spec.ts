import { describe, expect, it } from 'vitest';
import { Binding } from '../sparql/sparql-text';
import { currentPlacement, parsePlacements, placementOnFace, placementOption, restingText, stabilityText, supportText } from './placements';

const NS = 'http://kb.local/rest/kb/cad/e2e-box.owl#';
const BOX = 'http://kb.local/rest/kb/bd-thesis-dev.owl#Box';
const lit = (v: string | number | boolean) => ({ type: 'literal' as const, value: String(v) });
const uri = (v: string) => ({ type: 'uri' as const, value: v });

/** A placements.rq row: the 12 upper entries row-major, as the store sends them (a41…a44 = 0 0 0 1). */
function row(rank: number, stability: number, current: boolean, face: string | null, m: number[]): Binding {
  const b: Binding = {
    object: uri(BOX), placement: uri(`${BOX}_RestingPlacement${rank}`), rank: lit(rank), stability: lit(stability),
    tippingAngle: lit(0.5), current: lit(current), ...(face ? { face: uri(NS + face) } : {}),
  };
  m.forEach((v, i) => (b[`a${Math.floor(i / 4) + 1}${(i % 4) + 1}`] = lit(v)));
  b['a41'] = lit(0); b['a42'] = lit(0); b['a43'] = lit(0); b['a44'] = lit(1);
  return b;
}

// The 20 x 100 x 40 box of e2e/placement.spec.ts as the store gave it: on Face 3 (x = 0) x' = -z, z' = x;
// as drawn (Face 1, z = 0) the identity
const ON_FACE3 = [0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0];
const AS_DRAWN = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];

describe('resting placements', () => {
  it('"Place on this face": the clicked face\'s placement, the face alone before it with others; none it cannot rest on', () => {
    const list = parsePlacements([
      row(1, 0.3, true, 'Face3', ON_FACE3),
      row(2, 0.2, false, 'Face1', AS_DRAWN), row(2, 0.2, false, 'Face2', AS_DRAWN),
      row(3, 0.1, false, 'Face2', AS_DRAWN),
    ]);
    expect(placementOnFace(list, NS + 'Face3')?.rank).toBe(1);
    // Face 2 alone (rank 3) before Face 1 + Face 2 (rank 2): the operator clicked that one face
    expect(placementOnFace(list, NS + 'Face2')?.rank).toBe(3);
    expect(placementOnFace(list, NS + 'Face1')?.rank).toBe(2);
    expect(placementOnFace(list, NS + 'Face9')).toBeUndefined();
  });

  it('reads placements.rq (one row per support face) in rank order, with the matrix and every face', () => {
    const list = parsePlacements([
      row(3, 0.1363, false, 'Face1', AS_DRAWN),
      row(1, 0.3405, true, 'Face3', ON_FACE3),
      row(2, 0.12, false, 'Face10', AS_DRAWN),
      row(2, 0.12, false, 'Face2', AS_DRAWN),
      row(4, 0.09, false, null, AS_DRAWN),
    ]);
    expect(list.map((p) => p.rank)).toEqual([1, 2, 3, 4]);
    expect(list[0]).toMatchObject({ iri: `${BOX}_RestingPlacement1`, stability: 0.3405, current: true, faces: [NS + 'Face3'] });
    expect(list[0].transformation).toEqual([...ON_FACE3, 0, 0, 0, 1]);
    expect(list[1].faces).toEqual([NS + 'Face10', NS + 'Face2']);
    expect(list[3].faces).toEqual([]);
    expect(currentPlacement(list)?.rank).toBe(1);
  });

  it('the current one is the chosen one, else rank 1; none stored: none', () => {
    const chosen = parsePlacements([row(1, 0.4, false, 'Face3', ON_FACE3), row(2, 0.4, true, 'Face4', ON_FACE3)]);
    expect(currentPlacement(chosen)?.rank).toBe(2);
    // (a row set without ?current, e.g. an older query: rank 1)
    expect(currentPlacement(parsePlacements([row(2, 0.4, false, 'Face4', ON_FACE3), row(1, 0.4, false, 'Face3', ON_FACE3)]))?.rank).toBe(1);
    expect(currentPlacement([])).toBeNull();
  });

  it('says them in the GUI\'s face names: "On Face 3 (most stable, 38 %)", "On Face 1 + Face 2 (12 %)", "On its edges (9 %)"', () => {
    const [first, second, third] = parsePlacements([
      row(1, 0.381, true, 'Face3', ON_FACE3),
      row(2, 0.12, false, 'Face2', AS_DRAWN), row(2, 0.12, false, 'Face1', AS_DRAWN),
      row(3, 0.094, false, null, AS_DRAWN),
    ]);
    expect(placementOption(first)).toBe('On Face 3 (most stable, 38 %)');
    // faces in natural order, as the match list names a condition's faces
    expect(placementOption(second)).toBe('On Face 1 + Face 2 (12 %)');
    expect(placementOption(third)).toBe('On its edges (9 %)');
    expect(supportText(third)).toBe('its edges');
    // a cylinder's end face: 0.06 % is not "0 %"; 0.5 % rounds to 1 %
    expect(stabilityText(0.000623)).toBe('< 1 %');
    expect(stabilityText(0.005)).toBe('1 %');
    expect(stabilityText(1)).toBe('100 %');
  });

  it('says for which placement a plan was made (modes.rq ?placement)', () => {
    const list = parsePlacements([row(1, 0.3, true, 'Face3', ON_FACE3), row(2, 0.2, false, null, AS_DRAWN)]);
    expect(restingText(`${BOX}_RestingPlacement1`, list)).toBe('resting on Face 3');
    expect(restingText(`${BOX}_RestingPlacement2`, list)).toBe('resting on its edges');
    expect(restingText(undefined, list)).toBe('standing as drawn');
    expect(restingText(`${BOX}_RestingPlacement9`, list)).toBe('resting as Box_RestingPlacement9');
  });
});
