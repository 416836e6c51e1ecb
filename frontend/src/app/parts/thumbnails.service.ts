import { Injectable, inject, signal } from '@angular/core';
import { KnowledgeBase } from '../sparql/knowledge-base.service';
import { QueryFiles } from '../sparql/query-files.service';
import { SparqlResults, appendValues, iri, num } from '../sparql/sparql-text';
import type { PartSummary } from './library';
import { Thumbnail, ThumbnailCache, thumbnailKey } from './thumbnail-cache';

/** The picture's width and height in CSS pixels (the table shows it at this size). */
export const THUMBNAIL_SIZE = 72;
/**
 * Parts with more triangles keep the glyph: loading them (brep/triangles.rq) takes the store
 * about a second per 100,000 triangles, more than a small picture in a list is worth.
 */
export const TRIANGLE_BUDGET = 30_000;

const NO_ROWS: SparqlResults = { head: { vars: [] }, results: { bindings: [] } };

/**
 * The part library's thumbnails: cached ones at once, the others drawn one part at a time while the
 * browser is idle, after the list is on the screen (it appears as fast as without pictures). Each asks
 * the store two small things (brep/triangle-count.rq, then brep/triangles.rq without faces or edges)
 * and draws with the one shared offscreen renderer; three.js and the loader are loaded only then.
 * `states` holds every picture known by thumbnailKey.
 */
@Injectable({ providedIn: 'root' })
export class PartThumbnails {
  private readonly kb = inject(KnowledgeBase);
  private readonly files = inject(QueryFiles);
  private readonly cache = new ThumbnailCache(localStorageIfAllowed());
  private readonly known = signal<ReadonlyMap<string, Thumbnail>>(new Map());
  readonly states = this.known.asReadonly();
  private queue: PartSummary[] = [];
  private running = false;
  /** set once the browser turned out to have no WebGL: every part keeps the glyph, without asking the store */
  private noWebGL?: string;

  /** The pictures of these parts, in this order; stored pictures of parts no longer listed are forgotten. */
  show(parts: PartSummary[]): void {
    const known = new Map(this.known());
    const todo: PartSummary[] = [];
    for (const p of parts) {
      const key = thumbnailKey(p);
      if (known.has(key)) continue;
      const cached = this.cache.get(key);
      if (cached) known.set(key, cached);
      else todo.push(p);
    }
    this.known.set(known);
    this.cache.keepOnly(new Set(parts.map(thumbnailKey)));
    this.queue = todo;
    if (!this.running && todo.length) void this.run();
  }

  /** No more drawing (the list is left, or an upload needs the store): the part being drawn is finished. */
  stop(): void {
    this.queue = [];
  }

  private async run(): Promise<void> {
    this.running = true;
    try {
      while (this.queue.length) {
        await idle();
        // taken after the wait: a stop() meanwhile leaves it
        const part = this.queue.shift();
        if (!part) break;
        const key = thumbnailKey(part);
        if (this.known().has(key)) continue;
        let t: Thumbnail;
        try {
          t = await this.draw(part);
        } catch (e) {
          t = { kind: 'none', reason: `no picture: ${e instanceof Error ? e.message : String(e)}` };
        }
        this.cache.set(key, t);
        this.known.update((m) => new Map(m).set(key, t));
      }
    } finally {
      this.running = false;
    }
  }

  private async draw(part: PartSummary): Promise<Thumbnail> {
    if (this.noWebGL) return { kind: 'none', reason: `no picture: ${this.noWebGL}` };
    const restrict = async (file: string) => appendValues(await this.files.get(file), '?object', [iri(part.iri)]);
    // geometry is asserted data: without inference the store answers faster
    const count = await this.kb.query(await restrict('brep/triangle-count.rq'), 'Counting the part\'s triangles', { infer: false });
    const triangles = num(count.results.bindings[0] ?? {}, 'triangles') ?? 0;
    if (triangles === 0) return { kind: 'none', reason: 'no picture: the part has no triangles' };
    if (triangles > TRIANGLE_BUDGET) return { kind: 'large', triangles };
    const [{ BrepOwlLoader }, { ThumbnailRenderer, WebGLUnavailable }] = await Promise.all([
      import('../brep/brep-owl-loader'), import('../part-viewer/thumbnail-renderer')]);
    const renderer = ThumbnailRenderer.shared(THUMBNAIL_SIZE);
    try {
      renderer.ready();
    } catch (e) {
      if (e instanceof WebGLUnavailable) this.noWebGL = e.message;
      throw e;
    }
    const rows = await this.kb.query(await restrict('brep/triangles.rq'), 'Loading the part\'s triangles', { infer: false });
    const object = new BrepOwlLoader(this.kb, this.files).parse({ faces: NO_ROWS, triangles: rows });
    return { kind: 'image', url: await renderer.render(object) };
  }
}

/** localStorage, unless the browser refuses it (a sandboxed frame, a privacy setting throws on access). */
function localStorageIfAllowed(): Storage | undefined {
  try {
    return typeof localStorage === 'undefined' ? undefined : localStorage;
  } catch {
    return undefined;
  }
}

/** Resolves when the browser is idle (at the latest after half a second), so drawing never holds up what the operator does. */
function idle(): Promise<void> {
  return new Promise((resolve) => {
    const w = window as Window & { requestIdleCallback?: (cb: () => void, o?: { timeout: number }) => number };
    if (w.requestIdleCallback) w.requestIdleCallback(() => resolve(), { timeout: 500 });
    else setTimeout(resolve, 50);
  });
}
