import { describe, expect, it } from 'vitest';
import { densityText, materialOption, parseMaterials, parsePartMaterial } from './materials';

const SME = 'http://kb.local/rest/kb/smerobotics.owl#';
const lit = (v: string | number | boolean) => ({ type: 'literal' as const, value: String(v) });
const uri = (v: string) => ({ type: 'uri' as const, value: v });

describe('materials', () => {
  it('reads materials.rq in its order and names the default', () => {
    const list = parseMaterials([
      { material: uri(SME + 'ABS'), label: lit('ABS plastic'), density: lit('1040.0'), isDefault: lit(false) },
      { material: uri(SME + 'Aluminium'), label: lit('aluminium'), density: lit('2700.0'), isDefault: lit(true) },
      { material: uri(SME + 'Steel'), label: lit('steel'), density: lit('7850.0'), isDefault: lit(false) },
      // a second label of the same material: listed once
      { material: uri(SME + 'Steel'), label: lit('Stahl'), density: lit('7850.0'), isDefault: lit(false) },
    ]);
    expect(list.map(materialOption)).toEqual(['ABS plastic', 'aluminium (default)', 'steel']);
    expect(list[2]).toEqual({ iri: SME + 'Steel', label: 'steel', density: 7850, isDefault: false });
    expect(densityText(list[2])).toBe('7850 kg/m³');
  });

  it('reads a part\'s material: named, the default, or with a stated mass', () => {
    expect(parsePartMaterial([{ object: uri('urn:p'), material: uri(SME + 'Steel'), stated: lit(true) }]))
      .toEqual({ material: SME + 'Steel', stated: true, mass: undefined });
    expect(parsePartMaterial([{ object: uri('urn:p'), material: uri(SME + 'Aluminium'), stated: lit(false), mass: lit('1.25') }]))
      .toEqual({ material: SME + 'Aluminium', stated: false, mass: 1.25 });
    expect(parsePartMaterial([])).toBeNull();
  });
});
