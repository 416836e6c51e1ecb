import { describe, expect, it } from 'vitest';
import { describeConversion, newConversionId, progressUrl, readConversionState } from './conversion-progress';

describe('the STEP conversion\'s progress in words', () => {
  it('counts the faces of the stages that count them, with the share done', () => {
    expect(describeConversion({ stage: 'meshing', part: 1, parts: 1, done: 1200, total: 4800 }))
      .toEqual({ detail: 'meshing faces 1,200 of 4,800 (25 %)', fraction: 0.25 });
    expect(describeConversion({ stage: 'writing', part: 3, parts: 26, done: 100, total: 160 }))
      .toEqual({ detail: 'writing faces 100 of 160 (62 %), part 3 of 26', fraction: 0.625 });
    // 100 % only once every face is through
    expect(describeConversion({ stage: 'joining faces', part: 1, parts: 1, done: 4799, total: 4800 })?.detail)
      .toBe('joining faces 4,799 of 4,800 (99 %)');
  });

  it('names the stages without counts, and says nothing for what the upload line says already', () => {
    expect(describeConversion({ stage: 'reading' })).toEqual({ detail: 'reading the STEP file' });
    expect(describeConversion({ stage: 'queued', queued: true })).toEqual({ detail: 'waiting for the converter, which converts one file at a time' });
    // the GUI's own state while a refused file waits to be sent again
    expect(describeConversion({ stage: 'busy', seconds: 12 })).toEqual({ detail: 'the converter has other operators\' files waiting: sent again in 12 s' });
    expect(describeConversion({ stage: 'starting' })).toEqual({ detail: 'starting the converter' });
    expect(describeConversion({ stage: 'meshing' })).toEqual({ detail: 'meshing faces' });
    for (const stage of ['waiting', 'failed', 'a stage of a later server']) expect(describeConversion({ stage }), stage).toBeUndefined();
  });

  it('reads the endpoint\'s JSON, and nothing else as a state', () => {
    expect(readConversionState({ stage: 'writing', part: 1, parts: 2, done: 5, total: 9, fraction: 0.556, seconds: 1.5, queued: false }))
      .toEqual({ stage: 'writing', part: 1, parts: 2, done: 5, total: 9, fraction: 0.556, seconds: 1.5, queued: false });
    expect(readConversionState({ stage: 'waiting', queued: false })).toEqual({ stage: 'waiting', queued: false,
      part: undefined, parts: undefined, done: undefined, total: undefined, fraction: undefined, seconds: undefined });
    for (const other of [null, 'text', [], { error: 'not found' }, { stage: 3 }]) expect(readConversionState(other)).toBeUndefined();
  });
});

describe('naming and finding a conversion', () => {
  it('names each conversion with a fresh token the server takes', () => {
    const ids = new Set(Array.from({ length: 50 }, () => newConversionId()));
    expect(ids.size).toBe(50);
    for (const id of ids) expect(id).toMatch(/^[A-Za-z0-9-]{8,64}$/);
  });

  it('asks the import URL\'s own path, on the store\'s origin or the import service\'s', () => {
    expect(progressUrl('/import/step', 'abc12345', 'http://127.0.0.1:7200/parts')).toBe('http://127.0.0.1:7200/import/step/progress?id=abc12345');
    expect(progressUrl('http://host:7201/import/step/', 'abc12345', 'http://127.0.0.1:7200/'))
      .toBe('http://host:7201/import/step/progress?id=abc12345');
    expect(progressUrl('http://host:7201/import/step?name=x#top', 'abc12345', 'http://127.0.0.1:7200/'))
      .toBe('http://host:7201/import/step/progress?id=abc12345');
  });
});
