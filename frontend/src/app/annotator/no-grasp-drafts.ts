import { Injectable } from '@angular/core';
import { NoGraspSelection } from './no-grasp-selection';

const PREFIX = 'grasp-gui.noGraspDraft:';

/**
 * noGrasp picks that are not applied yet, per part, in the tab's sessionStorage: leaving the
 * Annotator (breadcrumb, Back, reload) keeps them, and reopening the part restores them.
 */
@Injectable({ providedIn: 'root' })
export class NoGraspDrafts {
  keep(partIri: string, selection: NoGraspSelection): void {
    try {
      if (selection.changed) sessionStorage.setItem(PREFIX + partIri, JSON.stringify(selection.selected));
      else sessionStorage.removeItem(PREFIX + partIri);
    } catch {
      /* storage disabled: nothing kept */
    }
  }

  read(partIri: string): string[] | undefined {
    try {
      const text = sessionStorage.getItem(PREFIX + partIri);
      const faces: unknown = text ? JSON.parse(text) : undefined;
      return Array.isArray(faces) ? faces.filter((f): f is string => typeof f === 'string') : undefined;
    } catch {
      return undefined;
    }
  }
}
