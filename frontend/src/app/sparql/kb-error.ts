/** A failed store request, with what the user needs to read. */
export class KbError extends Error {
  constructor(
    message: string,
    readonly status: number,
    readonly line?: number,
    readonly column?: number,
    /** seconds after which the store advises to try again (its 503 with Retry-After: a full room, not a failure) */
    readonly retryAfter?: number,
  ) {
    super(message);
    this.name = 'KbError';
  }

  /** "… (line 3, column 7)" when the server named a position: once, from the fields. */
  get readable(): string {
    const where = this.line !== undefined
      ? ` (line ${this.line}${this.column !== undefined ? `, column ${this.column}` : ''})` : '';
    return `${this.message}${where}`;
  }

  /** The same error with a position (e.g. the end of the uploaded file for "unexpected end of file"). */
  at(line: number, column: number): KbError {
    return new KbError(this.message, this.status, line, column, this.retryAfter);
  }

  /** Builds the error from a non-2xx answer: JSON {error,line,column,retryAfter} or text, and its Retry-After header. */
  static fromResponse(status: number, body: string, what: string, retryAfterHeader?: string | null): KbError {
    let message = body.trim();
    let line: number | undefined;
    let column: number | undefined;
    let retryAfter = seconds(retryAfterHeader);
    try {
      const json = JSON.parse(body);
      if (json && typeof json === 'object') {
        message = String(json.error ?? json.message ?? body);
        line = typeof json.line === 'number' ? json.line : undefined;
        column = typeof json.column === 'number' ? json.column : undefined;
        if (typeof json.retryAfter === 'number' && json.retryAfter > 0) retryAfter ??= json.retryAfter;
      }
    } catch {
      /* plain text */
    }
    // parsers also write the position into the message ("[line 3]", "(line 3, column 7)", "at line 1, column 24"):
    // take it from there when the fields are missing, and show it once
    const inText = POSITION.exec(message);
    if (inText) {
      line ??= Number(inText[1] ?? inText[3]);
      column ??= inText[2] ?? inText[4] ? Number(inText[2] ?? inText[4]) : undefined;
      message = message.replace(POSITION_ALL, '').replace(/\s+\./g, '.').trim();
    }
    if (!message) message = `HTTP ${status}`;
    const prefix = status === 503 ? `${what} timed out or the store is busy (503): `
      : status === 0 ? '' : `${what} failed (${status}): `;
    return new KbError(prefix + message, status, line, column, status === 503 ? retryAfter : undefined);
  }

  static unreachable(url: string, what: string): KbError {
    return new KbError(`${what}: the store at ${url} is unreachable`, 0);
  }

  /** True for "unexpected end of file" and the like: the position is the end of the input. */
  get atEndOfInput(): boolean {
    return /end of (file|input|stream|document)|premature end|unexpected eof/i.test(this.message);
  }
}

/** Retry-After in seconds (the delay form; an HTTP date is not used by the store) or undefined. */
function seconds(header: string | null | undefined): number | undefined {
  const n = header && /^\s*\d+\s*$/.test(header) ? Number(header) : NaN;
  return n > 0 ? n : undefined;
}

const POSITION_SOURCE = String.raw`\s*(?:[\[(]\s*line:?\s*(\d+)(?:\s*,\s*column:?\s*(\d+))?\s*[\])]|\bat line (\d+)(?:,? column (\d+))?)`;
const POSITION = new RegExp(POSITION_SOURCE, 'i');
const POSITION_ALL = new RegExp(POSITION_SOURCE, 'gi');

/** Line and column (1-based) just after the last character of a text: where "unexpected end of file" happened. */
export function endPosition(text: string): { line: number; column: number } {
  const lines = text.split(/\r\n|\r|\n/);
  return { line: lines.length, column: lines[lines.length - 1].length + 1 };
}

export function errorText(e: unknown): string {
  if (e instanceof KbError) return e.readable;
  if (e instanceof Error) return e.message;
  return String(e);
}
