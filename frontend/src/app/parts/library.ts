// The Part library as an operator reads it (sparql/parts/list.rq): parts by name, the parts of an
// assembly (a STEP file of several parts) together under the assembly, where each came from and
// when. Pure: no store, no Angular.
import { Binding, bool, localName, num, str } from '../sparql/sparql-text';

/** The assembly that places a part (smerobotics:Assembly), with what the upload recorded about it. */
export interface AssemblyRef {
  iri: string;
  label: string;
  /** the uploaded file's name */
  source?: string;
  /** when it was added (xsd:dateTime as the store wrote it) */
  added?: string;
}

export interface PartSummary {
  iri: string;
  label: string;
  faceCount: number;
  conditionCount: number;
  annotated: boolean;
  /** the name of the file the part was uploaded from */
  source?: string;
  /** when it was added (xsd:dateTime as the store wrote it) */
  added?: string;
  assembly?: AssemblyRef;
  /** loaded with the store's ontologies (a demo part): the file's path below ontologies/ */
  ontologyFile?: string;
}

/** The assembly of a part in list.rq's (or uploaded-objects.rq's) row, when the row names one. */
export function assemblyOf(b: Binding): AssemblyRef | undefined {
  const iri = str(b, 'assembly');
  if (!iri) return undefined;
  return { iri, label: str(b, 'assemblyLabel') ?? localName(iri), source: str(b, 'assemblySource') ?? str(b, 'source'),
    added: str(b, 'assemblyAdded') ?? str(b, 'added') };
}

/** list.rq rows → one summary per part (its first row: a part in two assemblies shows under the first), by label. */
export function parsePartList(rows: Binding[]): PartSummary[] {
  const byIri = new Map<string, PartSummary>();
  for (const b of rows) {
    const iri = str(b, 'object');
    if (!iri || byIri.has(iri)) continue;
    byIri.set(iri, {
      iri, label: str(b, 'label') ?? localName(iri),
      faceCount: num(b, 'faceCount') ?? 0, conditionCount: num(b, 'conditionCount') ?? 0, annotated: bool(b, 'annotated') ?? false,
      source: str(b, 'source'), added: str(b, 'added'), assembly: assemblyOf(b), ontologyFile: str(b, 'ontologyFile'),
    });
  }
  return byLabel([...byIri.values()]);
}

const labels = new Intl.Collator('en', { numeric: true, sensitivity: 'base' });

/** By label as an operator reads it (numbers by value, letters without regard to case), then by IRI. */
function compareNamed(a: { iri: string; label: string }, b: { iri: string; label: string }): number {
  return labels.compare(a.label, b.label) || (a.iri < b.iri ? -1 : a.iri > b.iri ? 1 : 0);
}

/**
 * Parts in the order an operator reads a list: by label, numbers by value ("part 2" before
 * "part 10", which the queries' ORDER BY, comparing text, puts the other way round), then by IRI.
 */
export function byLabel<T extends { iri: string; label: string }>(parts: T[]): T[] {
  return [...parts].sort(compareNamed);
}

/** An assembly with the parts it places that the search leaves (all of them without a search). */
export interface AssemblyGroup {
  kind: 'assembly';
  assembly: AssemblyRef;
  parts: PartSummary[];
  /** how many parts it places in all, and how many of them are annotated */
  partCount: number;
  annotatedCount: number;
}

/** Parts that no assembly places, one after the other in the list. */
export interface LooseParts {
  kind: 'parts';
  parts: PartSummary[];
}

export type LibrarySection = AssemblyGroup | LooseParts;

/**
 * The library as the table shows it: assemblies and the parts of no assembly together by label,
 * each assembly followed by its parts (by label). A search (any case) keeps the parts whose name or
 * file name contains it, under their assembly, and the whole of an assembly whose name or file name
 * contains it; an assembly with nothing left goes. A search that looks like an IRI (":", "/", "#")
 * also finds the part of that IRI (pasted from "Copy IRI"); other words never match inside IRIs, where
 * "dev" would find every part of the bd-thesis-dev ontology.
 */
export function librarySections(parts: PartSummary[], search = ''): LibrarySection[] {
  const q = search.trim().toLowerCase();
  const has = (text: string | undefined) => !!text && text.toLowerCase().includes(q);
  const iriLike = /[:/#]/.test(q);
  const partMatches = (p: PartSummary) => !q || has(p.label) || has(p.source) || (iriLike && has(p.iri));
  const groups = new Map<string, AssemblyGroup>();
  const entries: (AssemblyGroup | PartSummary)[] = [];
  for (const p of parts) {
    if (!p.assembly) {
      entries.push(p);
      continue;
    }
    let g = groups.get(p.assembly.iri);
    if (!g) {
      g = { kind: 'assembly', assembly: p.assembly, parts: [], partCount: 0, annotatedCount: 0 };
      groups.set(p.assembly.iri, g);
      entries.push(g);
    }
    g.parts.push(p);
    g.partCount += 1;
    if (p.annotated) g.annotatedCount += 1;
  }
  const sections: LibrarySection[] = [];
  const named = (e: AssemblyGroup | PartSummary) => ('kind' in e ? e.assembly : e);
  for (const e of [...entries].sort((a, b) => compareNamed(named(a), named(b)))) {
    if ('kind' in e) {
      const whole = !q || has(e.assembly.label) || has(e.assembly.source);
      const kept = byLabel(whole ? e.parts : e.parts.filter(partMatches));
      if (kept.length) sections.push({ ...e, parts: kept });
    } else if (partMatches(e)) {
      const last = sections.at(-1);
      if (last?.kind === 'parts') last.parts.push(e);
      else sections.push({ kind: 'parts', parts: [e] });
    }
  }
  return sections;
}

/** How many parts the sections show. */
export function shownParts(sections: LibrarySection[]): number {
  return sections.reduce((n, s) => n + s.parts.length, 0);
}

/** "12 May 2026" (the date in the reader's calendar); undefined for no or a malformed date. */
export function addedDate(added: string | undefined, locale?: string, timeZone?: string): string | undefined {
  const d = added ? new Date(added) : undefined;
  if (!d || Number.isNaN(d.getTime())) return undefined;
  return new Intl.DateTimeFormat(locale, { dateStyle: 'medium', timeZone }).format(d);
}

/** "12 May 2026, 14:03": the date with the time, for a tooltip. */
export function addedDateTime(added: string | undefined, locale?: string, timeZone?: string): string | undefined {
  const d = added ? new Date(added) : undefined;
  if (!d || Number.isNaN(d.getTime())) return undefined;
  return new Intl.DateTimeFormat(locale, { dateStyle: 'medium', timeStyle: 'short', timeZone }).format(d);
}

/** What the table says about where a part or an assembly came from, and the tooltip that says more. */
export interface Shown {
  text: string;
  title?: string;
}

/** The "Source file" cell: the uploaded file's name, "demo data" for a part loaded with the ontologies, else "—". */
export function sourceShown(item: { source?: string; ontologyFile?: string }): Shown {
  if (item.source) return { text: item.source, title: `Uploaded from ${item.source}` };
  if (item.ontologyFile) return { text: 'demo data', title: `Loaded with the store's ontologies from ontologies/${item.ontologyFile}` };
  return { text: '—', title: 'Not recorded: added to the store without the Part library\'s upload' };
}

/** The "Added" cell: the date (the time in the tooltip), else "—". */
export function addedShown(item: { added?: string; ontologyFile?: string }, locale?: string, timeZone?: string): Shown {
  const date = addedDate(item.added, locale, timeZone);
  if (date) return { text: date, title: addedDateTime(item.added, locale, timeZone) };
  return { text: '—', title: item.ontologyFile ? 'Loaded when the store was set up' : 'Not recorded' };
}

/** One row of the table: an assembly's header, or a part (under an assembly's header, or on its own). */
export type LibraryRow = { kind: 'assembly'; group: AssemblyGroup; open: boolean } | { kind: 'part'; part: PartSummary; inAssembly: boolean };

/** A run of rows the table keeps together (an HTML row group): an assembly with its parts, or parts of none. */
export interface RowGroup {
  key: string;
  assembly: boolean;
  rows: LibraryRow[];
}

/** The sections as table rows: an assembly's parts under its header unless the operator folded it (a search shows them all). */
export function libraryRows(sections: LibrarySection[], folded: ReadonlySet<string> = new Set(), searching = false): RowGroup[] {
  return sections.map((s) => {
    if (s.kind === 'parts') {
      return { key: `parts ${s.parts[0].iri}`, assembly: false, rows: s.parts.map((part) => ({ kind: 'part' as const, part, inAssembly: false })) };
    }
    const open = searching || !folded.has(s.assembly.iri);
    const parts = open ? s.parts.map((part) => ({ kind: 'part' as const, part, inAssembly: true })) : [];
    return { key: s.assembly.iri, assembly: true, rows: [{ kind: 'assembly' as const, group: s, open }, ...parts] };
  });
}
