import { Binding, localName, num, str } from '../sparql/sparql-text';

export const GRASP = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';
export const CAD = 'http://kb.local/rest/kb/cad.owl#';

/** The five condition classes, in the order the Annotator lists them. */
export const CONDITION_CLASSES = [
  'TwoParallelPlanarFacesOutwards',
  'TwoParallelPlanarFacesInwards',
  'CylindricalFaceOutwards',
  'CylindricalFaceInwards',
  'PlanarFaceOutwards',
].map((name) => GRASP + name);

/** Parameters a condition may carry, with units (docs/design.md: mm, mm²). */
export const PARAMETERS: { key: keyof ConditionParams; label: string; unit: string }[] = [
  { key: 'distanceEuclidean', label: 'distance', unit: 'mm' },
  { key: 'overlappingArea', label: 'overlapping area', unit: 'mm²' },
  { key: 'radius', label: 'radius', unit: 'mm' },
  { key: 'area', label: 'area', unit: 'mm²' },
];
export const UNIT_OF_PROPERTY: Record<string, string> = {
  [CAD + 'distanceEuclidean']: 'mm', [GRASP + 'overlappingArea']: 'mm²', [CAD + 'radius']: 'mm', [CAD + 'area']: 'mm²',
};

export interface ConditionParams {
  distanceEuclidean?: number;
  overlappingArea?: number;
  radius?: number;
  area?: number;
}

export interface GeometricCondition {
  iri: string;
  conditionClass: string;
  faces: string[];
  noGraspFaces: string[];
  params: ConditionParams;
}

/** Rows of annotation/conditions.rq (one per condition × face) → conditions, in row order. */
export function parseConditions(rows: Binding[]): GeometricCondition[] {
  const out = new Map<string, GeometricCondition>();
  for (const b of rows) {
    const iri = str(b, 'geoCondI');
    const face = str(b, 'face');
    if (!iri || !face) continue;
    let c = out.get(iri);
    if (!c) {
      c = { iri, conditionClass: str(b, 'geoCondClass') ?? '', faces: [], noGraspFaces: [], params: {} };
      out.set(iri, c);
    }
    if (!c.faces.includes(face)) c.faces.push(face);
    if (str(b, 'noGrasp') === 'true' && !c.noGraspFaces.includes(face)) c.noGraspFaces.push(face);
    for (const p of PARAMETERS) {
      const v = num(b, p.key);
      if (v !== undefined) c.params[p.key] = v;
    }
  }
  return [...out.values()];
}

export interface ConditionCategory {
  conditionClass: string;
  name: string;
  conditions: GeometricCondition[];
}

/** Always the five classes (count 0 included), conditions sorted by their faces' names. */
export function groupByClass(conditions: GeometricCondition[]): ConditionCategory[] {
  return CONDITION_CLASSES.map((cls) => ({
    conditionClass: cls,
    name: humanize(localName(cls)),
    conditions: conditions.filter((c) => c.conditionClass === cls)
      .sort((a, b) => faceLabel(a.faces).localeCompare(faceLabel(b.faces), 'en', { numeric: true })),
  }));
}

/** "TwoParallelPlanarFacesOutwards" → "Two parallel planar faces outwards" */
export function humanize(name: string): string {
  const words = name.replace(/([a-z0-9])([A-Z])/g, '$1 $2').replace(/([A-Z])([A-Z][a-z])/g, '$1 $2')
    .replace(/-/g, ' ').toLowerCase();
  return words.charAt(0).toUpperCase() + words.slice(1);
}

/** "Face 1 + Face 2": the faces' names as an operator reads them, in natural order. */
export function faceLabel(faces: readonly string[]): string {
  return faces.map(faceName).sort((a, b) => a.localeCompare(b, 'en', { numeric: true })).join(' + ');
}

/** "Face12" → "Face 12" (the same rule as the 3D view's hover label). */
export function faceName(faceIri: string): string {
  return localName(faceIri).replace(/([A-Za-z])(\d)/g, '$1 $2');
}

/** One number format for measures: at most two decimals, no trailing zeros (17, 8.5, 706.86). */
export function formatNumber(v: number, digits = 2): string {
  if (!Number.isFinite(v)) return String(v);
  const rounded = Number(v.toFixed(digits));
  return String(Object.is(rounded, -0) ? 0 : rounded);
}

export function paramText(params: ConditionParams): string[] {
  return PARAMETERS.filter((p) => params[p.key] !== undefined)
    .map((p) => `${p.label} ${formatNumber(params[p.key]!)} ${p.unit}`);
}
