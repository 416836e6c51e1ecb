// What a part is made of (sparql/parts/materials.rq, material.rq): the planner weighs a part by
// its material's density unless the part states its mass. Pure: no store.
import { formatNumber } from '../shared/conditions';
import { Binding, bool, num, str } from '../sparql/sparql-text';

export interface Material {
  iri: string;
  label: string;
  /** kg/m³ */
  density: number;
  /** the one the planner takes for a part that names none */
  isDefault: boolean;
}

/** A part's material as the planner takes it. */
export interface PartMaterial {
  material: string;
  /** false: the part names none, the planner takes the default */
  stated: boolean;
  /** kg, when the part states its mass: then the material does not change its weight */
  mass?: number;
}

/** materials.rq rows → the materials in its (label) order. */
export function parseMaterials(rows: Binding[]): Material[] {
  const out: Material[] = [];
  for (const b of rows) {
    const iri = str(b, 'material'), density = num(b, 'density');
    if (!iri || density === undefined || out.some((m) => m.iri === iri)) continue;
    out.push({ iri, label: str(b, 'label') ?? iri, density, isDefault: bool(b, 'isDefault') ?? false });
  }
  return out;
}

/** material.rq rows → the part's material (null: no such part). */
export function parsePartMaterial(rows: Binding[]): PartMaterial | null {
  const b = rows.find((r) => str(r, 'material'));
  return b ? { material: str(b, 'material')!, stated: bool(b, 'stated') ?? false, mass: num(b, 'mass') } : null;
}

/** The choice as the "Material" list shows it: "aluminium (default)", "steel". */
export function materialOption(m: Material): string {
  return m.isDefault ? `${m.label} (default)` : m.label;
}

/** "7850 kg/m³" */
export function densityText(m: Material): string {
  return `${formatNumber(m.density, 0)} kg/m³`;
}
