// What POST /import/step answers, read without a browser (pure, unit-tested): the headers of a
// conversion and the errors in words an operator can act on. The endpoint: docs/deploy.md,
// kb-plugin's StepImportHandler.
import { KbError } from '../sparql/kb-error';

/** A STEP file by its name: .step or .stp, any case. */
export function isStepFile(fileName: string): boolean {
  return /\.(step|stp)$/i.test(fileName.trim());
}

/** What a conversion's answer says besides its Turtle. */
export interface StepImportInfo {
  /** sentences to show (e.g. a face OpenCascade could not triangulate) */
  warnings: string[];
  /** what the conversion did, in sentences (faces on one surface joined, B-splines recognised) */
  report: string[];
  /** the namespace of every IRI of the file: the same file always gets the same one */
  namespace: string;
  /** how many parts (smerobotics:Part) the file became */
  parts: number;
  /** the conversion's own time in the converter, seconds */
  seconds?: number;
  /** its phases from Server-Timing (read, mesh, write), seconds */
  timings: Record<string, number>;
}

/** Reads X-Import-Warnings, X-Import-Report, X-Import-Namespace, X-Import-Parts, X-Import-Seconds and Server-Timing. */
export function readImportHeaders(header: (name: string) => string | null): StepImportInfo {
  const sentences = (name: string): string[] => {
    try {
      const parsed = JSON.parse(header(name) ?? '[]');
      return Array.isArray(parsed) ? parsed.map(String) : [];
    } catch {
      return []; // nothing readable: nothing to show
    }
  };
  const warnings = sentences('X-Import-Warnings');
  // an import service of an earlier version sends no report: none to show
  const report = sentences('X-Import-Report');
  const number = (v: string | null) => (v !== null && v.trim() !== '' && Number.isFinite(Number(v)) ? Number(v) : undefined);
  const timings: Record<string, number> = {};
  for (const entry of (header('Server-Timing') ?? '').split(',')) {
    const [name, ...params] = entry.trim().split(';');
    const dur = params.map((p) => p.trim()).find((p) => p.startsWith('dur='));
    if (name && dur && Number.isFinite(Number(dur.slice(4)))) timings[name.trim()] = Number(dur.slice(4)) / 1000;
  }
  return {
    warnings,
    report,
    namespace: (header('X-Import-Namespace') ?? '').trim(),
    parts: number(header('X-Import-Parts')) ?? 0,
    seconds: number(header('X-Import-Seconds')),
    timings,
  };
}

/** A failed conversion; `settingsHint` when the import's URL may be what is wrong. */
export class StepImportError extends KbError {
  constructor(message: string, status: number, readonly settingsHint: boolean, retryAfter?: number) {
    super(message, status, undefined, undefined, retryAfter);
    this.name = 'StepImportError';
  }
}

/** The endpoint's error answer (JSON `{"error": …}` or text) in words, by status. Nothing was stored in any case. */
export function stepImportError(status: number, body: string, url: string, retryAfterHeader?: string | null): StepImportError {
  let said = body.trim();
  // a full queue says when to send the file again (Retry-After, also in the JSON): KbError reads both
  const retryAfter = KbError.fromResponse(status, body, 'STEP import', retryAfterHeader).retryAfter;
  try {
    const json = JSON.parse(body);
    if (json && typeof json === 'object' && (json.error ?? json.message)) said = String(json.error ?? json.message);
  } catch {
    /* plain text */
  }
  // an HTML error page (a proxy, a server without the import) is no message to show
  if (/^<(!doctype|html)/i.test(said)) said = '';
  const reason = said ? `: ${said}` : '';
  const m = (text: string, hint = false) => new StepImportError(text, status, hint, retryAfter);
  switch (status) {
    case 0: return m(`The STEP import at ${url} is unreachable`, true);
    case 400: return m(`Refused by the STEP import${reason || ': the converter cannot read the file'}`);
    case 404: case 405: return m(`There is no STEP import at ${url} (HTTP ${status})`, true);
    case 413: return m(`The file is larger than the STEP import accepts (413)${reason}`);
    case 415: return m(`The STEP import did not take the file's type (415)${reason}`);
    case 500: return m(`The STEP converter failed on this file (500)${reason}`);
    case 503: return retryAfter !== undefined
      ? m(`The STEP converter is busy with other operators' files (503)${reason}`)
      : m(`The STEP import is unavailable or took longer than its time limit (503)${reason}`, /switched off|not installed/.test(said));
    default: return m(`Converting the STEP file failed (HTTP ${status})${reason}`, status === 403);
  }
}
