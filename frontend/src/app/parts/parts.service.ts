import { Injectable, inject } from '@angular/core';
import { KbError, endPosition } from '../sparql/kb-error';
import { KnowledgeBase } from '../sparql/knowledge-base.service';
import { QueryFiles } from '../sparql/query-files.service';
import { SparqlResults, appendValues, fillValues, iri, literal, localName, num, replaceIri, str } from '../sparql/sparql-text';
import { ConversionState, describeConversion } from '../step-import/conversion-progress';
import { isStepFile } from '../step-import/step-answer';
import { StepImport } from '../step-import/step-import.service';
import { PartSummary, assemblyOf, byLabel, parsePartList } from './library';

/** The graph IRI parts/accept-upload.ru and parts/discard-upload.ru name, replaced with the upload's graph. */
const UPLOAD_PLACEHOLDER = 'urn:upload:the-upload';

export type { PartSummary } from './library';
export { byLabel } from './library';

/** Content-Type by file name: .ttl Turtle, .owl/.rdf/.xml RDF/XML, .jsonld/.json JSON-LD. */
export function contentTypeOf(fileName: string): string | undefined {
  const ext = fileName.toLowerCase().split('.').pop();
  switch (ext) {
    case 'ttl': return 'text/turtle';
    case 'owl': case 'rdf': case 'xml': return 'application/rdf+xml';
    case 'jsonld': case 'json': return 'application/ld+json';
    default: return undefined;
  }
}

/** A part of an upload: its IRI and label (from the file). */
export interface UploadedPart {
  iri: string;
  label: string;
}

/**
 * How an upload ended: added, or refused because its part is already in the store (nothing
 * changed). `warnings`: what a conversion stage said about the file (the STEP import's);
 * `report`: what it did to it (faces joined, surfaces recognised).
 */
export type UploadResult = { status: 'added'; parts: UploadedPart[]; warnings: string[]; report: string[] }
  | { status: 'exists'; parts: UploadedPart[]; existing: UploadedPart[]; warnings: string[]; prepared: PreparedFile };

/** One stage of an upload as the progress display names it ("Step 2 of 4: Uploading"). */
export interface UploadProgress {
  stage: string;
  step: number;
  steps: number;
  fraction?: number;
  /** what the stage is doing, in words, where its server says ("meshing faces 1,200 of 4,800 (25 %)") */
  detail?: string;
}

/** RDF ready to send: what a conversion stage (e.g. STEP → OntoBREP Turtle) hands to the upload. */
export interface PreparedFile {
  body: Blob;
  contentType: string;
  fileName: string;
  /** what the conversion said about the file, to show the operator */
  warnings: string[];
  /** what the conversion did to the file (faces on one surface joined, …), to show the operator */
  report?: string[];
  /** the one namespace of every IRI of a converted STEP file: the same file gets the same one */
  namespace?: string;
}

/** An upload waiting for its checks (see PartsService.stage). */
interface Staging {
  /** the named graph the file goes into */
  graph: string;
  add(onProgress?: (fraction: number) => void): Promise<void>;
  query(text: string, what: string): Promise<SparqlResults>;
  update(text: string, what: string): Promise<void>;
  /** the upload is kept (commit, or the move into the default graph) */
  keep(): Promise<void>;
  /** the upload is dropped; never fails */
  drop(): Promise<void>;
}

/** The first stage of an upload, by file: a STEP file is converted, RDF is taken as it is. */
export function firstStage(fileName: string): string {
  return isStepFile(fileName) ? 'Converting the STEP file to OntoBREP' : 'Reading the file';
}

/**
 * The part library's store operations: list, upload (checked in a transaction), delete. The
 * list is kept for a moment, so the Annotator and the Planner opened from it know a part's
 * label and annotated flag without asking again.
 */
@Injectable({ providedIn: 'root' })
export class PartsService {
  private readonly kb = inject(KnowledgeBase);
  private readonly files = inject(QueryFiles);
  private readonly stepImport = inject(StepImport);
  private cached?: { at: number; parts: Promise<PartSummary[]> };

  /** The parts in the store; `maxAgeMs`: a list this client fetched or updated that recently will do. */
  async list(maxAgeMs = 0): Promise<PartSummary[]> {
    if (this.cached && Date.now() - this.cached.at < maxAgeMs) return this.cached.parts;
    const parts = this.kb.query(await this.files.get('parts/list.rq'), 'Loading the parts').then((r) => parsePartList(r.results.bindings));
    this.cached = { at: Date.now(), parts };
    parts.catch(() => (this.cached = undefined));
    return parts;
  }

  /** One part from the list (fetched again when older than a few seconds); undefined when the store has no such part. */
  async summary(partIri: string): Promise<PartSummary | undefined> {
    // a part not in a recent list may be another client's: the store decides
    return (await this.list(5000)).find((p) => p.iri === partIri) ?? (await this.list()).find((p) => p.iri === partIri);
  }

  /** After an annotation: the cached list knows the part is annotated now. */
  markAnnotated(partIri: string, conditionCount: number): void {
    void this.cached?.parts.then((parts) => {
      const p = parts.find((x) => x.iri === partIri);
      if (p) Object.assign(p, { annotated: conditionCount > 0, conditionCount });
    });
  }

  /**
   * The RDF to upload: a STEP file (.step/.stp, any case) converted to OntoBREP by the
   * STEP import, RDF files as they are (by extension). `onSent`: how much of a STEP file has
   * reached the converter (0..1); `onConversion`: how far the converter is with it.
   */
  async prepare(file: Blob, fileName: string, onSent?: (fraction: number) => void,
    onConversion?: (state: ConversionState) => void): Promise<PreparedFile> {
    // said before anything is sent: an empty file is a failed export or copy, not a file the store can tell anything about
    if (file.size === 0) throw new KbError('the file is empty (0 bytes): export it from the CAD system again, or choose another file', 400);
    if (isStepFile(fileName)) {
      const converted = await this.stepImport.convert(file, onSent, onConversion);
      return { body: converted.rdf, contentType: converted.contentType, fileName, warnings: converted.warnings, report: converted.report,
        namespace: converted.namespace || undefined };
    }
    const contentType = contentTypeOf(fileName);
    if (!contentType) throw new KbError(`unknown file type; upload .ttl (Turtle), .owl/.rdf (RDF/XML), .jsonld (JSON-LD) or a STEP file (.step, .stp)`, 415);
    return { body: file, contentType, fileName, warnings: [] };
  }

  /** The parts whose shape lives in the namespace (sparql/parts/in-namespace.rq): a converted file that is already in the store. */
  private async inNamespace(namespace: string): Promise<UploadedPart[]> {
    const r = await this.kb.query(appendValues(await this.files.get('parts/in-namespace.rq'), '?namespace', [literal(namespace)]), 'Reading the store');
    return byLabel(r.results.bindings.map((b) => ({ iri: str(b, 'object')!, label: str(b, 'label') ?? localName(str(b, 'object')!) })));
  }

  /**
   * Uploads a file (RDF, or STEP converted first) into a graph of its own inside a store transaction,
   * checks there that it holds OntoBREP parts that are not in the store yet, then commits; otherwise
   * rolls back (store unchanged, nothing was ever visible to others). The file is written once. A store
   * without REST transactions gets the older way: a temporary graph, checked, then moved into the
   * default graph (parts/accept-upload.ru) or dropped. A converted STEP file that is already in the
   * store (its namespace is) is refused before anything is sent to the store. `replace: true` first
   * deletes the parts of the file that are already in the store (their conditions and flags go with them).
   */
  async upload(file: Blob, fileName: string, onProgress: (p: UploadProgress) => void, options: { replace?: boolean; prepared?: PreparedFile } = {}): Promise<UploadResult> {
    const steps = options.replace ? 5 : 4;
    let step = 0;
    const stage = (name: string, fraction?: number, advance = true, detail?: string) => {
      if (advance) step += 1;
      onProgress({ stage: name, step, steps, fraction, detail });
    };
    const first = options.prepared ? 'Reading the converted file' : firstStage(fileName);
    stage(first);
    const converting = (state: ConversionState) => {
      const text = describeConversion(state);
      stage(first, text?.fraction, false, text?.detail);
    };
    // a file refused as already stored comes back with its conversion: "Replace" does not convert it again
    const prepared = options.prepared ?? await this.prepare(file, fileName, (f) => stage(first, f < 1 ? f : undefined, false), converting);
    const warnings = prepared.warnings;
    const sameFile = prepared.namespace ? await this.inNamespace(prepared.namespace) : [];
    if (sameFile.length && !options.replace) return { status: 'exists', parts: sameFile, existing: sameFile, warnings, prepared };
    // the shapes in the store before this upload (the upload's graph is part of the default graph of many stores)
    const before = this.kb.query(await this.files.get('parts/shaped-objects.rq'), 'Reading the store')
      .then((r) => new Set(r.results.bindings.map((b) => str(b, 'object')!)));
    stage('Uploading', 0);
    const stored = await before;
    let staging = await this.stage(prepared);
    try {
      await staging.add((f) => stage('Uploading', f, false));
      stage('Checking the file for OntoBREP parts');
      await this.recordUpload(staging, fileName);
      let found = await this.check(staging);
      const parts = found.map(({ iri, label }) => ({ iri, label }));
      if (parts.length === 0) {
        throw new KbError(`the file is valid RDF but holds no OntoBREP part (no object with smerobotics:shape and faces); nothing was added`, 422);
      }
      // the file's parts that are stored, and whatever else of the same converted file is (never a mix of both)
      const existing = [...parts.filter((p) => stored.has(p.iri)), ...sameFile.filter((p) => !parts.some((q) => q.iri === p.iri))];
      if (existing.length && !options.replace) {
        await staging.drop();
        return { status: 'exists', parts, existing, warnings, prepared };
      }
      if (existing.length) {
        stage('Removing the stored version');
        // deleting reaches into every graph, the file's too: the stored copy goes first, then the file again
        await staging.drop();
        staging = await this.stage(prepared);
        for (const p of existing) await staging.update(fillValues(await this.files.get('parts/delete.ru'), '?object', [iri(p.iri)]), 'Deleting the stored version');
        await staging.add();
        await this.recordUpload(staging, fileName);
        found = await this.check(staging);
      }
      stage('Adding the part to the store');
      await staging.keep();
      this.rememberUpload(found, existing);
      return { status: 'added', parts, warnings, report: prepared.report ?? [] };
    } catch (e) {
      await staging.drop();
      throw e;
    }
  }

  /** parts/record-upload.ru in the staging: the file's name and the time on its parts and assembly, committed with them. */
  private async recordUpload(staging: Staging, fileName: string): Promise<void> {
    const text = replaceIri(await this.files.get('parts/record-upload.ru'), UPLOAD_PLACEHOLDER, staging.graph);
    await staging.update(fillValues(text, '?fileName', [literal(fileName)]), 'Recording the file name');
  }

  /** parts/uploaded-objects.rq in the staging: the file's parts (objects with faces), as the part list shows them. */
  private async check(staging: Staging): Promise<PartSummary[]> {
    const r = await staging.query(appendValues(await this.files.get('parts/uploaded-objects.rq'), '?graph', [iri(staging.graph)]), 'Checking the upload');
    return byLabel(r.results.bindings.filter((b) => (num(b, 'faceCount') ?? 0) > 0).map((b) => ({
      iri: str(b, 'object')!, label: str(b, 'label') ?? localName(str(b, 'object')!), faceCount: num(b, 'faceCount')!,
      conditionCount: 0, annotated: false, source: str(b, 'source'), added: str(b, 'added'), assembly: assemblyOf(b),
    })));
  }

  /**
   * After an upload the cached list learns the file's parts (the check's answer: label, face count,
   * file name, date, assembly; not annotated yet) and forgets the versions they replaced. The part list and the Annotator
   * opening the first part then need no parts/list.rq, which right after a large commit would share
   * the store with the opening (~0.25 s of a 26-part STEP file's way to its first frame). Without a
   * cached list the next list() asks the store; the page asks it again whenever it is opened.
   */
  private rememberUpload(added: PartSummary[], replaced: UploadedPart[]): void {
    const previous = this.cached?.parts;
    if (!previous) return;
    const gone = new Set([...replaced, ...added].map((p) => p.iri));
    const parts = previous.then((list) => byLabel([...list.filter((p) => !gone.has(p.iri)), ...added]));
    parts.catch(() => (this.cached = undefined));
    this.cached = { at: Date.now(), parts };
  }

  /** Where an upload waits for its checks: a store transaction, or a temporary graph on a store without them. */
  private async stage(prepared: PreparedFile): Promise<Staging> {
    const withPosition = (e: unknown) => this.withEndPosition(e, prepared.body);
    const txn = await this.kb.begin('Starting the upload');
    if (txn) {
      // the graph stays the file's (as each ontology file has its own): nothing needs moving after the checks
      const graph = `urn:kb:upload:${crypto.randomUUID()}`;
      return {
        graph,
        add: (onProgress) => txn.add(prepared.body, prepared.contentType, graph, onProgress).catch(async (e) => { throw await withPosition(e); }),
        query: (text, what) => txn.query(text, what),
        update: (text, what) => txn.update(text, what),
        keep: () => txn.commit('Adding the part'),
        drop: () => txn.rollback(),
      };
    }
    const graph = `urn:upload:${crypto.randomUUID()}`;
    const fill = async (file: string) => replaceIri(await this.files.get(file), UPLOAD_PLACEHOLDER, graph);
    return {
      graph,
      add: (onProgress) => this.kb.upload(prepared.body, prepared.contentType, graph, onProgress).catch(async (e) => { throw await withPosition(e); }),
      query: (text, what) => this.kb.query(text, what),
      update: (text, what) => this.kb.update(text, what),
      keep: async () => this.kb.update(await fill('parts/accept-upload.ru'), 'Adding the part'),
      drop: () => this.discard(graph),
    };
  }

  /** "Unexpected end of file" without a position: the end of the file is the position. */
  private async withEndPosition(e: unknown, body: Blob): Promise<unknown> {
    if (!(e instanceof KbError) || e.line !== undefined || !e.atEndOfInput || body.size > 64 * 1024 * 1024) return e;
    const { line, column } = endPosition(await body.text());
    return e.at(line, column);
  }

  private async discard(graph: string): Promise<void> {
    try {
      await this.kb.update(replaceIri(await this.files.get('parts/discard-upload.ru'), UPLOAD_PLACEHOLDER, graph), 'Discarding the upload');
    } catch {
      /* the original error matters more */
    }
  }

  async delete(partIri: string): Promise<void> {
    this.cached = undefined;
    await this.kb.update(fillValues(await this.files.get('parts/delete.ru'), '?object', [iri(partIri)]), 'Deleting the part');
  }
}
