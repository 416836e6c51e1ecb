import { describe, expect, it } from 'vitest';
import { defaultStepImportUrl, stepImportUrlProblem } from '../sparql/settings.service';
import { literal } from '../sparql/sparql-text';
import { isStepFile, readImportHeaders, stepImportError } from './step-answer';

describe('STEP files by name', () => {
  it('takes .step and .stp in any case, nothing else', () => {
    for (const name of ['part.step', 'PART.STEP', 'a.b.Stp', 'bracket.stp ', 'x.sTeP']) expect(isStepFile(name), name).toBe(true);
    for (const name of ['part.ttl', 'part.step.ttl', 'step', 'part.stl', 'part.steps', 'part_step']) expect(isStepFile(name), name).toBe(false);
  });
});

describe('the answer headers of POST /import/step', () => {
  // headers as the endpoint sends them (kb-plugin StepImportHandler), looked up case-insensitively like XHR does
  const headers = (h: Record<string, string>) => (name: string) =>
    Object.entries(h).find(([k]) => k.toLowerCase() === name.toLowerCase())?.[1] ?? null;

  it('reads warnings, namespace, parts, seconds and the Server-Timing phases', () => {
    const info = readImportHeaders(headers({
      'x-import-warnings': '["Face7 of part \\"Cube\\" could not be triangulated", "part \\"Cube\\" is made of faces"]',
      'x-import-namespace': 'http://kb.local/rest/kb/cad/fixture-804e58a4814b5a7d.owl#',
      'x-import-parts': '2',
      'x-import-seconds': '0.131',
      'server-timing': 'read;dur=33, mesh;dur=84, write;dur=14',
      'x-import-report': '["Cylinder: 3 faces of the file lay on one surface with others and were joined to them"]',
    }));
    expect(info.report).toEqual(['Cylinder: 3 faces of the file lay on one surface with others and were joined to them']);
    expect(info.warnings).toEqual(['Face7 of part "Cube" could not be triangulated', 'part "Cube" is made of faces']);
    expect(info.namespace).toBe('http://kb.local/rest/kb/cad/fixture-804e58a4814b5a7d.owl#');
    expect(info.parts).toBe(2);
    expect(info.seconds).toBe(0.131);
    expect(info.timings).toEqual({ read: 0.033, mesh: 0.084, write: 0.014 });
  });

  it('goes without the headers (a server that hides them): no warnings, no namespace', () => {
    const info = readImportHeaders(headers({ 'x-import-warnings': 'not json' }));
    expect(info).toEqual({ warnings: [], report: [], namespace: '', parts: 0, seconds: undefined, timings: {} });
  });
});

describe('errors of the STEP import in words', () => {
  const url = 'http://127.0.0.1:7201/import/step';
  it('shows the converter\'s reason for a refused file, from JSON or text', () => {
    const json = stepImportError(400, '{"error": "the STEP file is truncated: it does not end with \'END-ISO-10303-21;\'"}', url);
    expect(json.readable).toBe('Refused by the STEP import: the STEP file is truncated: it does not end with \'END-ISO-10303-21;\'');
    expect(json.status).toBe(400);
    expect(json.settingsHint).toBe(false);
    expect(stepImportError(400, 'not a STEP file: a STEP file (ISO 10303-21) begins with \'ISO-10303-21;\'\n', url).readable)
      .toBe('Refused by the STEP import: not a STEP file: a STEP file (ISO 10303-21) begins with \'ISO-10303-21;\'');
  });

  it('names each status the endpoint answers', () => {
    expect(stepImportError(413, '{"error": "request body exceeds the limit of 1024 bytes"}', url).readable)
      .toBe('The file is larger than the STEP import accepts (413): request body exceeds the limit of 1024 bytes');
    expect(stepImportError(415, 'send the STEP file … (not text/plain)', url).readable)
      .toBe('The STEP import did not take the file\'s type (415): send the STEP file … (not text/plain)');
    expect(stepImportError(503, '{"error": "converting the STEP file took longer than the time limit of 30 s"}', url).readable)
      .toBe('The STEP import is unavailable or took longer than its time limit (503): converting the STEP file took longer than the time limit of 30 s');
    expect(stepImportError(500, '{"error": "the STEP converter stopped unexpectedly (exit code 137, killed)"}', url).readable)
      .toBe('The STEP converter failed on this file (500): the STEP converter stopped unexpectedly (exit code 137, killed)');
  });

  it('a full queue is a busy converter that says when to send the file again (Retry-After)', () => {
    const said = 'the server is busy with other STEP files (all 1 running and 4 waiting; STEP_QUEUE sets how many wait): nothing was changed, try again in 3 s';
    const busy = stepImportError(503, said + '\n', url, '3');
    expect(busy.retryAfter).toBe(3);
    expect(busy.readable).toBe(`The STEP converter is busy with other operators' files (503): ${said}`);
    expect(busy.settingsHint).toBe(false);
    // without Retry-After a 503 is no queue: nothing to wait for
    expect(stepImportError(503, 'the STEP import is not installed', url).retryAfter).toBeUndefined();
  });

  it('points to Settings where the URL may be wrong: unreachable, not there, switched off', () => {
    const unreachable = stepImportError(0, '', url);
    expect(unreachable.readable).toBe(`The STEP import at ${url} is unreachable`);
    expect(unreachable.settingsHint).toBe(true);
    const missing = stepImportError(404, '<!DOCTYPE html><html><body>Not Found</body></html>', 'http://host:8080/import/step');
    expect(missing.readable).toBe('There is no STEP import at http://host:8080/import/step (HTTP 404)');
    expect(missing.settingsHint).toBe(true);
    expect(stepImportError(503, '{"error": "the STEP import is switched off on this server (STEP_IMPORT=off)"}', url).settingsHint).toBe(true);
    expect(stepImportError(503, '{"error": "converting the STEP file took longer than the time limit of 30 s"}', url).settingsHint).toBe(false);
    expect(stepImportError(500, 'crash', url).settingsHint).toBe(false);
  });
});

describe('the STEP import URL setting', () => {
  it('defaults to the store\'s origin', () => {
    expect(defaultStepImportUrl('/repositories/kb')).toBe('/import/step');
    expect(defaultStepImportUrl('http://127.0.0.1:7200/repositories/kb')).toBe('http://127.0.0.1:7200/import/step');
    expect(defaultStepImportUrl('https://kb.example.org:8443/rdf4j-server/repositories/kb')).toBe('https://kb.example.org:8443/import/step');
  });

  it('takes http(s) URLs, same-origin paths, and empty for the default', () => {
    for (const ok of ['', '/import/step', 'http://host:7201/import/step', 'https://x.org/import/step']) expect(stepImportUrlProblem(ok), ok).toBeNull();
    for (const bad of ['ftp://host/import/step', 'javascript:alert(1)', 'import step', '//host/import/step']) expect(stepImportUrlProblem(bad), bad).not.toBeNull();
  });
});

describe('a namespace as a SPARQL literal', () => {
  it('quotes, and escapes what would end the literal', () => {
    expect(literal('http://kb.local/rest/kb/cad/fixture-804e58a4814b5a7d.owl#')).toBe('"http://kb.local/rest/kb/cad/fixture-804e58a4814b5a7d.owl#"');
    expect(literal('a"b\\c\nd')).toBe('"a\\"b\\\\c\\nd"');
  });
});
