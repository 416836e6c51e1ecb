// The VALUES restrictions of sparql/README.md, as pure functions over the query text
// (the TypeScript twin of kb-plugin's SparqlFiles). Query text itself always comes from
// the sparql/ files; these only insert rows.

/** One SPARQL JSON result term. */
export interface Term {
  type: 'uri' | 'literal' | 'bnode' | 'typed-literal';
  value: string;
  datatype?: string;
  'xml:lang'?: string;
}
export type Binding = Record<string, Term | undefined>;
/** application/sparql-results+json */
export interface SparqlResults {
  head: { vars: string[] };
  results: { bindings: Binding[] };
}

/** `<iri>`, refusing characters that would break out of an IRI reference. */
export function iri(value: string): string {
  if (/[<>"{}|^`\\\s]/.test(value)) throw new Error(`not an IRI: ${value}`);
  return `<${value}>`;
}

/** A string as a SPARQL literal for VALUES rows: quotes, backslashes and line breaks escaped. */
export function literal(value: string): string {
  return `"${value.replace(/[\\"]/g, (c) => '\\' + c).replace(/\n/g, '\\n').replace(/\r/g, '\\r')}"`;
}

/** Inserts `VALUES ?var { <iri> … }` on every `#@restrict ?var` line. */
export function restrict(text: string, variable: string, iris: string[]): string {
  const marker = new RegExp(`^([ \\t]*)#@restrict \\?${variable}[ \\t]*$`, 'gm');
  const values = `VALUES ?${variable} { ${iris.map(iri).join(' ')} }`;
  if (!marker.test(text)) throw new Error(`no "#@restrict ?${variable}" line in the query`);
  return text.replace(marker, (_m, indent: string) => indent + values);
}

/** Inserts `VALUES (?a ?b) { rows }` on every `#@restrict (?a ?b)` line (rows already in SPARQL syntax, e.g. `(<o> <g>)`). */
export function restrictRows(text: string, variables: string, rows: string[]): string {
  const escaped = variables.replace(/[()?]/g, (c) => '\\' + c).replace(/ +/g, '[ \\t]+');
  const marker = new RegExp(`^([ \\t]*)#@restrict ${escaped}[ \\t]*$`, 'gm');
  if (!marker.test(text)) throw new Error(`no "#@restrict ${variables}" line in the update`);
  return text.replace(marker, (_m, indent: string) => `${indent}VALUES ${variables} { ${rows.join(' ')} }`);
}

/** Fills every empty `VALUES vars { }` block (vars: `?x` or `(?a ?b)`) with rows. */
export function fillValues(text: string, vars: string, rows: string[]): string {
  const escaped = vars.replace(/[()?]/g, (c) => '\\' + c).replace(/ +/g, '\\s+');
  const block = new RegExp(`VALUES\\s+${escaped}\\s*\\{\\s*\\}`, 'g');
  if (!block.test(text)) throw new Error(`no empty "VALUES ${vars} { }" block in the update`);
  return text.replace(block, `VALUES ${vars} { ${rows.join(' ')} }`);
}

/** Replaces every `<placeholder>` IRI (e.g. `<urn:upload:the-upload>` of parts/accept-upload.ru) with `<value>`. */
export function replaceIri(text: string, placeholder: string, value: string): string {
  const marked = iri(placeholder);
  if (!text.includes(marked)) throw new Error(`no ${marked} in the update`);
  return text.split(marked).join(iri(value));
}

/** Appends a trailing `VALUES vars { rows }` clause to a query. */
export function appendValues(text: string, vars: string, rows: string[]): string {
  return `${text.trimEnd()}\nVALUES ${vars} { ${rows.join(' ')} }\n`;
}

/** Replaces the `$REPLACE$` slot of a feasibility rule string with rows. */
export function replaceSlot(rule: string, rows: string[]): string {
  if (!rule.includes('$REPLACE$')) throw new Error('the rule string has no $REPLACE$ slot');
  return rule.split('$REPLACE$').join(rows.join(' '));
}

/** `(<a> <b>)` */
export function row(...terms: string[]): string {
  return `(${terms.join(' ')})`;
}

/** Local name: after `#`, else after the last `/` (docs/design.md). */
export function localName(value: string): string {
  const hash = value.indexOf('#');
  return hash >= 0 ? value.slice(hash + 1) : value.slice(value.lastIndexOf('/') + 1);
}

export function str(b: Binding, name: string): string | undefined {
  return b[name]?.value;
}
export function num(b: Binding, name: string): number | undefined {
  const v = b[name]?.value;
  if (v === undefined) return undefined;
  const n = Number(v);
  return Number.isFinite(n) ? n : undefined;
}
export function bool(b: Binding, name: string): boolean | undefined {
  const v = b[name]?.value;
  return v === undefined ? undefined : v === 'true' || v === '1';
}
