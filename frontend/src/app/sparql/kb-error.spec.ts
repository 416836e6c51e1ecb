import { describe, expect, it } from 'vitest';
import { contentTypeOf } from '../parts/parts.service';
import { KbError, endPosition } from './kb-error';

describe('store errors and upload types', () => {
  it('reads the server error JSON with line and column', () => {
    const e = KbError.fromResponse(400, '{"error":"Expected \'.\'","line":3,"column":17}', 'Upload');
    expect(e.status).toBe(400);
    expect(e.readable).toBe("Upload failed (400): Expected '.' (line 3, column 17)");
  });
  it('shows a position once, from the fields, also when the parser wrote it into the message', () => {
    const garbage = KbError.fromResponse(400, '{"error": "malformed RDF: Expected \':\', found \' \' [line 1]", "line": 1}', 'Upload');
    expect(garbage.readable).toBe("Upload failed (400): malformed RDF: Expected ':', found ' ' (line 1)");
    const both = KbError.fromResponse(400, '{"error": "malformed RDF: bad IRI (line 3, column 7)", "line": 3, "column": 7}', 'Upload');
    expect(both.readable).toBe('Upload failed (400): malformed RDF: bad IRI (line 3, column 7)');
    const textOnly = KbError.fromResponse(400, 'malformed RDF: XML structures must match. [line 1, column 75]', 'Upload');
    expect([textOnly.line, textOnly.column]).toEqual([1, 75]);
    expect(textOnly.readable.match(/line/g)!.length).toBe(1);
    const sparql = KbError.fromResponse(400, '{"error": "malformed SPARQL: Encountered \\"<EOF>\\" at line 1, column 24.", "line": 1, "column": 24}', 'Query');
    expect(sparql.readable).toBe('Query failed (400): malformed SPARQL: Encountered "<EOF>". (line 1, column 24)');
  });
  it('places "unexpected end of file" at the end of the text', () => {
    const eof = KbError.fromResponse(400, '{"error": "malformed RDF: Unexpected end of file"}', 'Upload');
    expect(eof.atEndOfInput).toBe(true);
    // "@prefix … .\nex:a ex:b " ends on line 2 after 10 characters: column 11
    const { line, column } = endPosition('@prefix ex: <http://example.org/> .\nex:a ex:b ');
    expect([line, column]).toEqual([2, 11]);
    expect(endPosition('a .\n')).toEqual({ line: 2, column: 1 });
    expect(eof.at(line, column).readable).toBe('Upload failed (400): malformed RDF: Unexpected end of file (line 2, column 11)');
  });
  it('names timeouts and plain-text errors', () => {
    expect(KbError.fromResponse(503, 'query cancelled after 30 s', 'Matching').readable)
      .toBe('Matching timed out or the store is busy (503): query cancelled after 30 s');
    expect(KbError.fromResponse(500, '', 'Query').readable).toBe('Query failed (500): HTTP 500');
  });
  it('keeps when a busy store advises to try again, from the JSON or the Retry-After header', () => {
    const body = '{"error": "the server is busy with other grasp plans (all 1 running and 8 waiting; PLAN_WORKERS, PLAN_QUEUE set how many): nothing was changed, try again in 4 s", "retryAfter": 4}';
    expect(KbError.fromResponse(503, body, 'Planning grasp poses').retryAfter).toBe(4);
    expect(KbError.fromResponse(503, 'busy', 'Planning grasp poses', '7').retryAfter).toBe(7);
    // the header wins over the body; a date, a 0 or another status give none
    expect(KbError.fromResponse(503, body, 'Planning grasp poses', '2').retryAfter).toBe(2);
    expect(KbError.fromResponse(503, 'busy', 'Planning', 'Wed, 21 Oct 2026 07:28:00 GMT').retryAfter).toBeUndefined();
    expect(KbError.fromResponse(503, '{"error": "x", "retryAfter": 0}', 'Planning').retryAfter).toBeUndefined();
    expect(KbError.fromResponse(500, body, 'Planning', '4').retryAfter).toBeUndefined();
    expect(KbError.fromResponse(503, 'query cancelled after 30 s', 'Matching').retryAfter).toBeUndefined();
  });
  it('maps file names to RDF content types', () => {
    expect(contentTypeOf('part.ttl')).toBe('text/turtle');
    expect(contentTypeOf('Part.OWL')).toBe('application/rdf+xml');
    expect(contentTypeOf('part.jsonld')).toBe('application/ld+json');
    expect(contentTypeOf('part.step')).toBeUndefined();
  });
});
