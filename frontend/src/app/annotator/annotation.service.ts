import { Injectable, inject } from '@angular/core';
import { GeometricCondition, parseConditions } from '../shared/conditions';
import { KnowledgeBase } from '../sparql/knowledge-base.service';
import { QueryFiles } from '../sparql/query-files.service';
import { appendValues, fillValues, iri, restrict } from '../sparql/sparql-text';

/** The Annotator's store steps, as kb-plugin's Annotator: noGrasp update, annotation sequence, conditions. */
@Injectable({ providedIn: 'root' })
export class AnnotationService {
  private readonly kb = inject(KnowledgeBase);
  private readonly files = inject(QueryFiles);

  /** annotation/no-grasp.ru with both VALUES blocks filled; nothing to do for no rows. */
  async setNoGrasp(rows: string[]): Promise<void> {
    if (!rows.length) return;
    await this.kb.update(fillValues(await this.files.get('annotation/no-grasp.ru'), '(?face ?noGrasp)', rows), 'Saving the no-grasp faces');
  }

  /** Every annotation/NN-*.ru in name order, restricted to the part at each `#@restrict ?object` line. */
  async annotate(partIri: string, onStep: (file: string, index: number, total: number) => void): Promise<void> {
    const sequence = await this.files.annotationSequence();
    if (!sequence.length) throw new Error('no annotation files (sparql/annotation/NN-*.ru) found in the GUI build');
    for (const [i, file] of sequence.entries()) {
      onStep(file, i, sequence.length);
      const text = await this.files.get(file);
      await this.kb.update(text.includes('#@restrict ?object') ? restrict(text, 'object', [partIri]) : text,
        `Annotating (${file.replace('annotation/', '')})`, { infer: false }); // asserted geometry only: faster scans
    }
  }

  async conditions(partIri: string): Promise<GeometricCondition[]> {
    const r = await this.kb.query(appendValues(await this.files.get('annotation/conditions.rq'), '?object', [iri(partIri)]),
      'Loading the geometric conditions');
    return parseConditions(r.results.bindings);
  }
}
