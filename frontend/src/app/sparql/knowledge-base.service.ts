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
    await drain(await this.send(`${this.url}/statements${infer}`, {
      method: 'POST',
      headers: { 'Content-Type': 'application/sparql-update', Accept: 'application/json' },
      body: text,
    }, what));
  }

  /** Uploads RDF into a named graph (`context`), reporting upload progress 0..1. */
  upload(body: Blob | string, contentType: string, context: string, onProgress?: (fraction: number) => void): Promise<void> {
    const url = `${this.url}/statements?context=${encodeURIComponent(`<${context}>`)}`;
    return sendWithProgress('POST', url, body, contentType, this.url, onProgress);
  }

  /**
   * Begins a transaction of the RDF4J REST protocol (`POST …/transactions`, as RDF4J Server and GraphDB
   * have it): what it adds, changes and asks stays its own until `commit`, so an upload is written once and
   * checked before anyone sees it. `null` when the store has no such transactions, or does not let this
   * page read where the transaction is (a store on another origin must expose `Location` via CORS).
   */
  async begin(what = 'Starting a transaction'): Promise<StoreTransaction | null> {
    let r: Response;
    try {
      r = await this.send(`${this.url}/transactions`, { method: 'POST' }, what);
    } catch (e) {
      if (e instanceof KbError && [404, 405, 501].includes(e.status)) return null;
      throw e;
    }
    const location = r.headers.get('Location');
    await drain(r);
    if (!location) return null;
    return new StoreTransaction(this.sameOriginPath(new URL(location, new URL(this.url, document.baseURI))), this.url,
      (url, init, w) => this.send(url, init, w));
  }

  /**
   * The transaction's URL as this page should call it: a store configured as a same-origin path (the
   * default, also behind the dev server's proxy) gets the path, whatever host the server put in `Location`.
   */
  private sameOriginPath(location: URL): string {
    return this.url.startsWith('/') ? location.pathname + location.search : location.href;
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
    if (!r.ok) throw KbError.fromResponse(r.status, await r.text(), what, r.headers.get('Retry-After'));
    return r;
  }
}

type Send = (url: string, init: RequestInit, what: string) => Promise<Response>;

/**
 * Reads an answer's body that is not needed: a response whose body is never read is cancelled when
 * it is collected, and the browser then lists a request that succeeded as failed (net::ERR_ABORTED).
 */
async function drain(r: Response): Promise<void> {
  try {
    await r.arrayBuffer();
  } catch {
    /* the answer is in: what is left of it does not matter */
  }
}

/** One open transaction of the store (see {@link KnowledgeBase.begin}); end it with commit or rollback. */
export class StoreTransaction {
  private ended = false;

  constructor(readonly url: string, private readonly storeUrl: string, private readonly send: Send) {}

  /** Adds RDF into a named graph (`action=ADD`), reporting upload progress 0..1. */
  add(body: Blob | string, contentType: string, context: string, onProgress?: (fraction: number) => void): Promise<void> {
    return sendWithProgress('PUT', this.action('ADD', `&context=${encodeURIComponent(`<${context}>`)}`), body, contentType,
      this.storeUrl, onProgress);
  }

  /** A SELECT that sees the transaction's own changes. */
  async query(text: string, what = 'Query'): Promise<SparqlResults> {
    const r = await this.send(this.action('QUERY'), {
      method: 'POST',
      headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' },
      body: new URLSearchParams({ query: text }),
    }, what);
    return (await r.json()) as SparqlResults;
  }

  async update(text: string, what = 'Update'): Promise<void> {
    await drain(await this.send(this.action('UPDATE'), {
      method: 'PUT', headers: { 'Content-Type': 'application/sparql-update', Accept: 'application/json' }, body: text,
    }, what));
  }

  async commit(what = 'Saving'): Promise<void> {
    this.ended = true;
    await drain(await this.send(this.action('COMMIT'), { method: 'PUT', headers: { Accept: 'application/json' } }, what));
  }

  /** Rolls back; never fails (the store drops a transaction left open after its time-out anyway). */
  async rollback(): Promise<void> {
    if (this.ended) return;
    this.ended = true;
    try {
      await drain(await this.send(this.url, { method: 'DELETE' }, 'Rolling back'));
    } catch {
      /* the error that led here matters more */
    }
  }

  private action(name: string, more = ''): string {
    return `${this.url}${this.url.includes('?') ? '&' : '?'}action=${name}${more}`;
  }
}

/** An XMLHttpRequest (fetch reports no upload progress) with the store's error handling. */
function sendWithProgress(method: string, url: string, body: Blob | string, contentType: string, storeUrl: string,
                          onProgress?: (fraction: number) => void): Promise<void> {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open(method, url);
    xhr.setRequestHeader('Content-Type', contentType);
    xhr.setRequestHeader('Accept', 'application/json');
    xhr.timeout = TIMEOUT_MS;
    xhr.upload.onprogress = (e) => e.lengthComputable && onProgress?.(e.loaded / e.total);
    xhr.onload = () => xhr.status >= 200 && xhr.status < 300
      ? resolve()
      : reject(KbError.fromResponse(xhr.status, xhr.responseText, 'Upload'));
    xhr.onerror = () => reject(KbError.unreachable(storeUrl, 'Upload'));
    xhr.ontimeout = () => reject(new KbError('Upload timed out', 503));
    xhr.send(body);
  });
}
