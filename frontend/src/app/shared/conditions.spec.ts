import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { groupByClass, humanize, paramText, parseConditions } from './conditions';

const fixture = (name: string) => JSON.parse(readFileSync(join(__dirname, '../../testing/fixtures', name), 'utf8'));

describe('geometric conditions for the Annotator', () => {
  it('CubeBlock: 3 outward face pairs, 6 planar faces, the other classes empty', () => {
    const conditions = parseConditions(fixture('CubeBlock-schunk.plan.json').conditions.results.bindings);
    const counts = Object.fromEntries(groupByClass(conditions).map((c) => [c.name, c.conditions.length]));
    expect(counts).toEqual({
      'Two parallel planar faces outwards': 3, 'Two parallel planar faces inwards': 0, 'Cylindrical face outwards': 0,
      'Cylindrical face inwards': 0, 'Planar face outwards': 6,
    });
    const pair = conditions.find((c) => c.iri.endsWith('_Face1-Face2'))!;
    expect(pair.faces.length).toBe(2);
    expect(paramText(pair.params)).toEqual(['distance 50 mm', 'overlapping area 2500 mm²']);
    expect(pair.noGraspFaces).toEqual([]);
  });

  it('marks conditions with a noGrasp face', () => {
    const conditions = parseConditions(fixture('CubeBlock-schunk-face1-nograsp.plan.json').conditions.results.bindings);
    const flagged = conditions.filter((c) => c.noGraspFaces.length);
    expect(flagged.map((c) => c.iri.replace(/^.*#/, '')).sort()).toEqual([
      'PlanarFaceOutwards_Face1', 'TwoParallelPlanarFacesOutwards_Face1-Face2',
    ]);
  });

  it('GraspDevObj: all five classes present, the bore has radius 8 mm', () => {
    const conditions = parseConditions(fixture('GraspDevObj-schunk.plan.json').conditions.results.bindings);
    const groups = groupByClass(conditions);
    expect(groups.every((g) => g.conditions.length > 0)).toBe(true);
    const bore = groups.find((g) => g.name === 'Cylindrical face inwards')!.conditions[0];
    expect(bore.params.radius).toBe(8);
    expect(humanize('VShapedNotchFromOutsideGrasp')).toBe('V shaped notch from outside grasp');
  });
});
