import { Injectable, inject } from '@angular/core';
import { KbError } from './kb-error';
import { SettingsService } from './settings.service';
import { SparqlResults } from './sparql-text';

export interface Sparql {
  /** infer: false asks the store to leave out inferred statements (RDF4J/GraphDB `infer` parameter) */
  query(text: string, what?: string, options?: { infer?: boolean }): Promise<SparqlResults>;
  update(text: string, what?: string, options?: { infer?: boolean }): Promise<void>;
}

const TIMEOUT_MS = 120_000;

/** The store over the RDF4J REST protocol: queries, updates, RDF uploads. Components never build requests. */
@Injectable({ providedIn: 'root' })
export class KnowledgeBase implements Sparql {
  private readonly settings = inject(SettingsService);

  get url(): string {
    return this.settings.storeUrl();
  }

  /** `options.at`: another endpoint than the saved one (Settings tests the URL as typed). */
  async query(text: string, what = 'Query', options: { infer?: boolean; at?: string } = {}): Promise<SparqlResults> {
    const body = new URLSearchParams({ query: text });
    if (options.infer === false) body.set('infer', 'false');
    const r = await this.send(options.at ?? this.url, {
      method: 'POST',
      headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' },
      body,
    }, what);
    try {
      return (await r.json()) as SparqlResults;
    } catch {
      throw new KbError(`${what}: the answer is not SPARQL JSON results; is this the URL of a SPARQL endpoint (…/repositories/<id>)?`, r.status);
    }
  }

  async update(text: string, what = 'Update', options: { infer?: boolean } = {}): Promise<void> {
    const infer = options.infer === false ? '?infer=false' : '';
    await this.send(`${this.url}/statements${infer}`, {
      method: 'POST',
      headers: { 'Content-Type': 'application/sparql-update', Accept: 'application/json' },
      body: text,
    }, what);
  }

  /** Uploads RDF into a named graph (`context`), reporting upload progress 0..1. */
  upload(body: Blob | string, contentType: string, context: string, onProgress?: (fraction: number) => void): Promise<void> {
    const url = `${this.url}/statements?context=${encodeURIComponent(`<${context}>`)}`;
    return new Promise((resolve, reject) => {
      const xhr = new XMLHttpRequest();
      xhr.open('POST', url);
      xhr.setRequestHeader('Content-Type', contentType);
      xhr.setRequestHeader('Accept', 'application/json');
      xhr.timeout = TIMEOUT_MS;
      xhr.upload.onprogress = (e) => e.lengthComputable && onProgress?.(e.loaded / e.total);
      xhr.onload = () => xhr.status >= 200 && xhr.status < 300
        ? resolve()
        : reject(KbError.fromResponse(xhr.status, xhr.responseText, 'Upload'));
      xhr.onerror = () => reject(KbError.unreachable(this.url, 'Upload'));
      xhr.ontimeout = () => reject(new KbError('Upload timed out', 503));
      xhr.send(body);
    });
  }

  private async send(url: string, init: RequestInit, what: string): Promise<Response> {
    const abort = new AbortController();
    const timer = setTimeout(() => abort.abort(), TIMEOUT_MS);
    let r: Response;
    try {
      r = await fetch(url, { ...init, signal: abort.signal });
    } catch (e) {
      throw abort.signal.aborted ? new KbError(`${what} timed out after ${TIMEOUT_MS / 1000} s`, 503)
        : KbError.unreachable(url, what);
    } finally {
      clearTimeout(timer);
    }
    if (!r.ok) throw KbError.fromResponse(r.status, await r.text(), what);
    return r;
  }
}
