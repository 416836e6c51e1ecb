import { Injectable, inject } from '@angular/core';
import { SettingsService } from '../sparql/settings.service';
import { ConversionState, newConversionId, progressUrl, readConversionState } from './conversion-progress';
import { StepImportError, StepImportInfo, readImportHeaders, stepImportError } from './step-answer';

/** A converted STEP file: its parts as OntoBREP RDF, stored nowhere yet. */
export interface StepConversion extends StepImportInfo {
  rdf: Blob;
  /** RDF4J's binary RDF (what this GUI asks for) or Turtle (an import service that offers only that). */
  contentType: string;
}

/**
 * Binary RDF first: the same statements as the Turtle, which the store reads ~7× faster
 * (0.1 s against 0.85 s for a 240,000-statement part; docs/benchmarks.md).
 */
const ACCEPT = 'application/x-binary-rdf, text/turtle;q=0.9, application/json;q=0.5';

/**
 * The endpoint's own limit (QUERY_TIMEOUT_SECONDS, 30 s by default) ends a slow conversion with
 * a 503; the browser waits longer than any such limit, so that the operator reads the server's
 * reason, not a guess of the client's.
 */
const TIMEOUT_MS = 600_000;

/** How often the conversion's progress is asked for while it runs. */
const POLL_MS = 500;
/** How often a file the import's full queue refused is sent again (after the Retry-After it advised). */
const BUSY_RETRIES = 5;

/**
 * Polls the conversion's progress until `answered()`. Stops for good on an answer that is no state
 * (a 404 of a server without progress, another service) or when the server cannot be reached; a
 * poll in flight when the conversion is answered is let finish (aborting it would show as a failed
 * request) and its state dropped.
 */
async function followConversion(url: string, onState: (state: ConversionState) => void, answered: () => boolean): Promise<void> {
  while (!answered()) {
    let state: ConversionState | undefined;
    try {
      const r = await fetch(url, { headers: { Accept: 'application/json' }, cache: 'no-store' });
      state = r.ok ? readConversionState(await r.json().catch(() => undefined)) : undefined;
    } catch {
      return;
    }
    if (!state || answered()) return;
    onState(state);
    await new Promise((resolve) => setTimeout(resolve, POLL_MS));
  }
}

/** The STEP import (POST /import/step): a STEP file in, its parts as OntoBREP out. Stores nothing. */
@Injectable({ providedIn: 'root' })
export class StepImport {
  private readonly settings = inject(SettingsService);

  get url(): string {
    return this.settings.stepImportUrl();
  }

  /**
   * `onSent`: the share of the file sent so far (0..1); the conversion follows, and `onConversion`
   * hears how far it is (polled while it runs, from a server that offers it).
   */
  async convert(file: Blob, onSent?: (fraction: number) => void, onConversion?: (state: ConversionState) => void): Promise<StepConversion> {
    // a full queue (other operators' files) answers 503 with Retry-After at once: wait that long and send
    // the file again, a few times, saying so, before it counts as failed
    for (let attempt = 1; ; attempt++) {
      try {
        return await this.convertOnce(file, onSent, onConversion);
      } catch (e) {
        if (!(e instanceof StepImportError) || e.status !== 503 || e.retryAfter === undefined || attempt > BUSY_RETRIES) throw e;
        onConversion?.({ stage: 'busy', seconds: e.retryAfter });
        await new Promise((r) => setTimeout(r, e.retryAfter! * 1000));
      }
    }
  }

  private convertOnce(file: Blob, onSent?: (fraction: number) => void, onConversion?: (state: ConversionState) => void): Promise<StepConversion> {
    const url = this.url;
    // the file's name labels the parts whose STEP product name names nothing ("(Unsaved)", "Body")
    const name = file instanceof File ? file.name : '';
    const id = newConversionId();
    const query = [name ? `file=${encodeURIComponent(name)}` : '', onConversion ? `progress=${id}` : ''].filter(Boolean).join('&');
    const target = query ? `${url}${url.includes('?') ? '&' : '?'}${query}` : url;
    let answered = false;
    const conversion = new Promise<StepConversion>((resolve, reject) => {
      const xhr = new XMLHttpRequest();
      xhr.open('POST', target);
      // browsers give .step files no type, or a wrong one: the endpoint wants it said
      xhr.setRequestHeader('Content-Type', 'model/step');
      xhr.setRequestHeader('Accept', ACCEPT);
      xhr.responseType = 'blob';
      xhr.timeout = TIMEOUT_MS;
      xhr.upload.onprogress = (e) => e.lengthComputable && onSent?.(e.loaded / e.total);
      // the file is there: from now on the converter has something to say
      if (onConversion) xhr.upload.onload = () => void followConversion(progressUrl(url, id, location.href), onConversion, () => answered);
      xhr.onload = async () => {
        if (xhr.status >= 200 && xhr.status < 300) {
          const body = xhr.response as Blob;
          const contentType = (xhr.getResponseHeader('Content-Type') ?? '').split(';')[0].trim() || 'text/turtle';
          resolve({ ...readImportHeaders((name) => xhr.getResponseHeader(name)), rdf: body.slice(0, body.size, contentType), contentType });
        } else {
          reject(stepImportError(xhr.status, await (xhr.response as Blob | null)?.text() ?? '', url, xhr.getResponseHeader('Retry-After')));
        }
      };
      xhr.onerror = () => reject(stepImportError(0, '', url));
      xhr.ontimeout = () => reject(new StepImportError(`The STEP import at ${url} gave no answer within ${TIMEOUT_MS / 1000} s`, 503, false));
      xhr.send(file);
    });
    return conversion.finally(() => (answered = true));
  }

  /**
   * Whether a STEP import answers at `url` (Settings' "Test connection"): an empty file is
   * refused with a 400 by a working endpoint without converting anything; any other answer is
   * the endpoint's error in words.
   */
  async probe(url: string): Promise<void> {
    let r: Response;
    try {
      r = await fetch(url, { method: 'POST', headers: { 'Content-Type': 'model/step', Accept: 'application/json' }, body: new Blob([]) });
    } catch {
      throw stepImportError(0, '', url);
    }
    const text = await r.text();
    if (r.status === 400 && /empty/.test(text)) return;
    if (r.ok || r.status === 400) throw new StepImportError(`${url} answers, but not as a STEP import (HTTP ${r.status})`, r.status, true);
    throw stepImportError(r.status, text, url);
  }
}
