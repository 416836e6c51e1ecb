import { describe, expect, it } from 'vitest';
import { byLabel } from './parts.service';

describe('byLabel', () => {
  it('orders numbers in labels by value, letters without regard to case, ties by IRI', () => {
    const parts = [
      { iri: 'urn:p:10', label: 'Bench part 10' },
      { iri: 'urn:p:2', label: 'Bench part 2' },
      { iri: 'urn:p:1', label: 'Bench part 1' },
      { iri: 'urn:b', label: 'bearing ring' },
      { iri: 'urn:a', label: 'Bearing ring' },
      { iri: 'urn:c', label: 'Cube block' },
    ];
    expect(byLabel(parts).map((p) => p.iri)).toEqual(['urn:a', 'urn:b', 'urn:p:1', 'urn:p:2', 'urn:p:10', 'urn:c']);
    expect(parts[0].iri).toBe('urn:p:10'); // the input stays as it was
  });
});
