import { describe, expect, it } from 'vitest';
import { PartSummary, addedDate, addedShown, libraryRows, librarySections, parsePartList, sourceShown } from './library';
import { thumbnailKey } from './thumbnail-cache';

const lit = (v: string | number | boolean) => ({ type: 'literal' as const, value: String(v) });
const uri = (v: string) => ({ type: 'uri' as const, value: v });
const FIXTURE = { iri: 'urn:f#Fixture', label: 'Fixture', source: 'fixture.step', added: '2026-05-12T09:30:00Z' };

function part(iri: string, label: string, more: Partial<PartSummary> = {}): PartSummary {
  return { iri, label, faceCount: 6, conditionCount: 0, annotated: false, ...more };
}

/** What the table shows, one line per row: assemblies as "[label]", their parts indented. */
function lines(parts: PartSummary[], search = '', folded = new Set<string>()): string[] {
  return libraryRows(librarySections(parts, search), folded, !!search.trim()).flatMap((g) => g.rows.map((r) =>
    r.kind === 'assembly' ? `[${r.group.assembly.label}] ${r.group.partCount}${r.open ? '' : ' folded'}` : `${r.inAssembly ? '  ' : ''}${r.part.label}`));
}

describe('the part library', () => {
  const library = [
    part('urn:p#Cube', 'Cube block'),
    part('urn:f#Pin', 'Pin', { assembly: FIXTURE, source: 'fixture.step' }),
    part('urn:p#Bearing', 'bearing ring'),
    part('urn:f#Base', 'Base', { assembly: FIXTURE, source: 'fixture.step', annotated: true, conditionCount: 9 }),
    part('urn:p#Part10', 'Part 10', { source: 'part10.ttl' }),
    part('urn:p#Part2', 'Part 2'),
  ];

  it('puts an assembly where its name sorts, its parts under it by name, the others around it as before', () => {
    expect(lines(library)).toEqual(['bearing ring', 'Cube block', '[Fixture] 2', '  Base', '  Pin', 'Part 2', 'Part 10']);
    const sections = librarySections(library);
    expect(sections.map((s) => s.kind)).toEqual(['parts', 'assembly', 'parts']);
    expect(sections[1]).toMatchObject({ kind: 'assembly', partCount: 2, annotatedCount: 1, assembly: FIXTURE });
  });

  it('keeps a matching part under its assembly, the whole assembly when its name or file matches', () => {
    expect(lines(library, 'pin')).toEqual(['[Fixture] 2', '  Pin']);
    expect(lines(library, 'FIXTURE')).toEqual(['[Fixture] 2', '  Base', '  Pin']);
    // a file name finds its parts
    expect(lines(library, 'part10.ttl')).toEqual(['Part 10']);
    expect(lines(library, 'part')).toEqual(['Part 2', 'Part 10']);
    expect(lines(library, 'nothing like it')).toEqual([]);
  });

  it('finds a part by its IRI only where the search looks like one', () => {
    expect(lines(library, 'urn:p#cube')).toEqual(['Cube block']);
    // "urn" is in every IRI here, but a word is searched for in names
    expect(lines(library, 'urn')).toEqual([]);
  });

  it('folds an assembly to its header, unless a search is on', () => {
    const folded = new Set(['urn:f#Fixture']);
    expect(lines(library, '', folded)).toEqual(['bearing ring', 'Cube block', '[Fixture] 2 folded', 'Part 2', 'Part 10']);
    expect(lines(library, 'base', folded)).toEqual(['[Fixture] 2', '  Base']);
  });

  it('reads list.rq: one part per IRI, the first row\'s assembly, the assembly\'s facts else its part\'s', () => {
    const parts = parsePartList([
      { object: uri('urn:f#Pin'), label: lit('Pin'), faceCount: lit(3), conditionCount: lit(0), annotated: lit(false),
        source: lit('fixture.step'), added: lit('2026-05-12T09:30:00Z'), assembly: uri('urn:f#Fixture'), assemblyLabel: lit('Fixture') },
      // the pin in a second assembly: shown under the first
      { object: uri('urn:f#Pin'), label: lit('Pin'), faceCount: lit(3), conditionCount: lit(0), annotated: lit(false), assembly: uri('urn:g#Other') },
      { object: uri('http://kb.local/rest/kb/bd-thesis-dev.owl#CubeBlock'), label: lit('Cube block'), faceCount: lit(6), conditionCount: lit(9),
        annotated: lit(true), ontologyFile: lit('parts/cube-block.ttl') },
      { object: uri('urn:x#Nameless'), faceCount: lit(4), conditionCount: lit(0), annotated: lit(false) },
    ]);
    expect(parts).toEqual([
      { iri: 'http://kb.local/rest/kb/bd-thesis-dev.owl#CubeBlock', label: 'Cube block', faceCount: 6, conditionCount: 9, annotated: true,
        source: undefined, added: undefined, assembly: undefined, ontologyFile: 'parts/cube-block.ttl' },
      { iri: 'urn:x#Nameless', label: 'Nameless', faceCount: 4, conditionCount: 0, annotated: false,
        source: undefined, added: undefined, assembly: undefined, ontologyFile: undefined },
      { iri: 'urn:f#Pin', label: 'Pin', faceCount: 3, conditionCount: 0, annotated: false, source: 'fixture.step', added: '2026-05-12T09:30:00Z',
        assembly: { iri: 'urn:f#Fixture', label: 'Fixture', source: 'fixture.step', added: '2026-05-12T09:30:00Z' }, ontologyFile: undefined },
    ]);
  });

  it('says where a part came from and when, "—" where nothing was recorded', () => {
    expect(sourceShown({ source: 'fixture.step' })).toEqual({ text: 'fixture.step', title: 'Uploaded from fixture.step' });
    expect(sourceShown({ ontologyFile: 'parts/cube-block.ttl' }))
      .toEqual({ text: 'demo data', title: 'Loaded with the store\'s ontologies from ontologies/parts/cube-block.ttl' });
    expect(sourceShown({}).text).toBe('—');
    expect(addedDate('2026-05-12T23:30:00Z', 'en-GB', 'UTC')).toBe('12 May 2026');
    // the reader's calendar: half past eleven at night in UTC is the next morning in Berlin
    expect(addedDate('2026-05-12T23:30:00Z', 'en-GB', 'Europe/Berlin')).toBe('13 May 2026');
    expect(addedShown({ added: '2026-05-12T09:30:00.5+02:00' }, 'en-GB', 'UTC')).toEqual({ text: '12 May 2026', title: '12 May 2026, 07:30' });
    expect(addedShown({ ontologyFile: 'parts/cube-block.ttl' })).toEqual({ text: '—', title: 'Loaded when the store was set up' });
    expect(addedDate('not a date')).toBeUndefined();
  });

  it('names a picture by IRI, date added and face count: a replaced part gets a new one', () => {
    const before = part('urn:f#Base', 'Base', { added: '2026-05-12T09:30:00Z' });
    expect(thumbnailKey(before)).toBe('urn:f#Base 2026-05-12T09:30:00Z 6');
    expect(thumbnailKey({ ...before, added: '2026-05-13T10:00:00Z' })).not.toBe(thumbnailKey(before));
    expect(thumbnailKey(part('urn:p#Cube', 'Cube block'))).toBe('urn:p#Cube - 6');
  });
});
