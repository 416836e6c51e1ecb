import { Injectable, inject } from '@angular/core';
import { KnowledgeBase } from '../sparql/knowledge-base.service';
import { QueryFiles } from '../sparql/query-files.service';
import { appendValues, fillValues, iri, row } from '../sparql/sparql-text';
import { Material, PartMaterial, parseMaterials, parsePartMaterial } from './materials';

/** What parts are made of: the materials of the ontology, a part's material, and the operator's choice of it. */
@Injectable({ providedIn: 'root' })
export class MaterialsService {
  private readonly kb = inject(KnowledgeBase);
  private readonly files = inject(QueryFiles);
  private all?: Promise<Material[]>;

  /** parts/materials.rq, by label (the ontology's list: asked once). */
  materials(): Promise<Material[]> {
    if (!this.all) {
      this.all = this.files.get('parts/materials.rq').then((q) => this.kb.query(q, 'Loading the materials'))
        .then((r) => parseMaterials(r.results.bindings));
      this.all.catch(() => (this.all = undefined));
    }
    return this.all;
  }

  /** parts/material.rq: the part's material as the planner takes it (null: no such part). */
  async material(partIri: string): Promise<PartMaterial | null> {
    const r = await this.kb.query(appendValues(await this.files.get('parts/material.rq'), '?object', [iri(partIri)]),
      'Loading the part\'s material');
    return parsePartMaterial(r.results.bindings);
  }

  /** parts/set-material.ru: the part is made of this; a real change drops its planned grasps (plan again). */
  async setMaterial(partIri: string, materialIri: string): Promise<void> {
    await this.kb.update(fillValues(await this.files.get('parts/set-material.ru'), '(?object ?material)',
      [row(iri(partIri), iri(materialIri))]), 'Setting the material');
  }
}
