import {
  ChangeDetectionStrategy, Component, DestroyRef, ElementRef, OnInit, afterRenderEffect, computed, effect, inject, signal, untracked, viewChild,
} from '@angular/core';
import { RouterLink } from '@angular/router';
import { StoreErrorComponent } from '../shared/store-error.component';
import { isStepFile } from '../step-import/step-answer';
import { CopyIriComponent } from './copy-iri.component';
import { LibrarySection, addedShown, libraryRows, librarySections, sourceShown } from './library';
import { PartSummary, PartsService, PreparedFile, UploadProgress, UploadedPart } from './parts.service';
import { Thumbnail, thumbnailKey } from './thumbnail-cache';
import { PartThumbnails, THUMBNAIL_SIZE, TRIANGLE_BUDGET } from './thumbnails.service';

interface Duplicate {
  fileName: string;
  file: File;
  labels: string;
  existing: UploadedPart[];
  /** the file as converted: replacing it does not convert it again */
  prepared: PreparedFile;
  step: boolean;
}

/** A finished upload: the parts it added (an assembly's several), the first one leads on to the Annotator. */
interface Added {
  fileName: string;
  labels: string;
  iri: string;
  label: string;
  iris: string[];
  warnings: string[];
  report: string[];
}

@Component({
  selector: 'app-parts',
  imports: [RouterLink, StoreErrorComponent, CopyIriComponent],
  changeDetection: ChangeDetectionStrategy.OnPush,
  templateUrl: './parts.component.html',
  styleUrl: './parts.component.css',
})
export class PartsComponent implements OnInit {
  private readonly service = inject(PartsService);
  protected readonly parts = signal<PartSummary[]>([]);
  protected readonly loading = signal(true);
  protected readonly listError = signal<unknown>(null);
  protected readonly search = signal('');
  /** assemblies with their parts, and the parts of none, by name; what the search leaves */
  protected readonly sections = computed<LibrarySection[]>(() => librarySections(this.parts(), this.search()));
  /** assemblies the operator folded (a search unfolds them all) */
  private readonly folded = signal<ReadonlySet<string>>(new Set());
  protected readonly rowGroups = computed(() => libraryRows(this.sections(), this.folded(), !!this.search().trim()));
  private readonly thumbnails = inject(PartThumbnails);
  /** each listed part's picture by IRI (`url`), or why there is none (`note`, the glyph's tooltip); nothing yet: the glyph */
  protected readonly thumbnail = computed(() => {
    const states = this.thumbnails.states();
    return new Map(this.parts().map((p) => [p.iri, shownThumbnail(states.get(thumbnailKey(p)))]));
  });
  protected readonly thumbnailSize = THUMBNAIL_SIZE;
  protected readonly sourceShown = sourceShown;
  protected readonly addedShown = addedShown;
  protected readonly upload = signal<UploadProgress | null>(null);
  /** seconds in the current stage of an upload (a STEP conversion may take a while): ticks once a second */
  private readonly stageSince = signal(0);
  private readonly now = signal(0);
  protected readonly stageSeconds = computed(() => Math.max(0, Math.floor((this.now() - this.stageSince()) / 1000)));
  protected readonly uploadError = signal<{ fileName: string; error: unknown } | null>(null);
  protected readonly added = signal<Added | null>(null);
  protected readonly fresh = computed(() => new Set(this.added()?.iris ?? []));
  /** the assemblies with a part the last upload added */
  protected readonly freshAssemblies = computed(() => {
    const fresh = this.fresh();
    return new Set(this.parts().filter((p) => p.assembly && fresh.has(p.iri)).map((p) => p.assembly!.iri));
  });
  protected readonly duplicate = signal<Duplicate | null>(null);
  protected readonly deleted = signal<string | null>(null);
  protected readonly toDelete = signal<PartSummary | null>(null);
  protected readonly deleting = signal(false);
  protected readonly deleteError = signal<unknown>(null);
  private readonly fileInput = viewChild.required<ElementRef<HTMLInputElement>>('file');
  private readonly dialog = viewChild.required<ElementRef<HTMLDialogElement>>('confirm');
  private readonly next = viewChild<ElementRef<HTMLAnchorElement>>('next');

  constructor() {
    // after an upload the way on is one key press away: the Annotator link takes the focus
    afterRenderEffect(() => this.next()?.nativeElement.focus());
    // the pictures once the list is there, in its order; none while an upload needs the store, and
    // none for the empty list of a failed read (it would forget every stored picture)
    effect(() => {
      const parts = this.parts();
      const busy = !!this.upload() || this.loading() || !!this.listError();
      untracked(() => (busy ? this.thumbnails.stop() : this.thumbnails.show(this.inListOrder(parts))));
    });
    inject(DestroyRef).onDestroy(() => this.thumbnails.stop());
  }

  /** The parts as the table lists them (without a search), so the pictures come from the top down. */
  private inListOrder(parts: PartSummary[]): PartSummary[] {
    return librarySections(parts).flatMap((s) => s.parts);
  }

  protected toggleFold(assemblyIri: string): void {
    this.folded.update((f) => {
      const next = new Set(f);
      if (!next.delete(assemblyIri)) next.add(assemblyIri);
      return next;
    });
  }

  ngOnInit(): void {
    void this.refresh();
  }

  /** `maxAgeMs`: a list this client fetched or updated that recently will do (PartsService.list). */
  protected async refresh(maxAgeMs = 0): Promise<void> {
    this.loading.set(true);
    this.listError.set(null);
    try {
      this.parts.set(await this.service.list(maxAgeMs));
    } catch (e) {
      this.parts.set([]);
      this.listError.set(e);
    } finally {
      this.loading.set(false);
    }
  }

  protected chooseFile(): void {
    this.fileInput().nativeElement.click();
  }

  protected async onFile(event: Event): Promise<void> {
    const input = event.target as HTMLInputElement;
    const file = input.files?.[0];
    input.value = '';
    if (file) await this.send(file, false);
  }

  protected async replace(): Promise<void> {
    const d = this.duplicate();
    if (d) await this.send(d.file, true, d.prepared);
  }

  private async send(file: File, replace: boolean, prepared?: PreparedFile): Promise<void> {
    this.uploadError.set(null);
    this.added.set(null);
    this.duplicate.set(null);
    this.deleted.set(null);
    this.now.set(Date.now());
    const tick = setInterval(() => this.now.set(Date.now()), 1000);
    const progress = (p: UploadProgress) => {
      if (p.step !== this.upload()?.step) this.stageSince.set(Date.now());
      this.upload.set(p);
    };
    try {
      const result = await this.service.upload(file, file.name, progress, { replace, prepared });
      const labels = (parts: UploadedPart[]) => parts.map((p) => p.label).join(', ');
      if (result.status === 'exists') {
        this.duplicate.set({ fileName: file.name, file, labels: labels(result.existing), existing: result.existing, prepared: result.prepared,
          step: isStepFile(file.name) });
      } else {
        const first = result.parts[0];
        this.added.set({ fileName: file.name, labels: labels(result.parts), iri: first.iri, label: first.label,
          iris: result.parts.map((p) => p.iri), warnings: result.warnings, report: result.report });
        // the list as the upload left it (PartsService keeps it): the way on ("Next") shares the store with nothing
        void this.refresh(5000);
      }
    } catch (e) {
      this.uploadError.set({ fileName: file.name, error: e });
    } finally {
      clearInterval(tick);
      this.upload.set(null);
    }
  }

  protected askDelete(part: PartSummary): void {
    this.deleteError.set(null);
    this.deleted.set(null);
    this.toDelete.set(part);
    this.dialog().nativeElement.showModal();
  }

  protected cancelDelete(): void {
    if (this.deleting()) return;
    this.dialog().nativeElement.close();
    this.toDelete.set(null);
  }

  /** A click on the backdrop (outside the dialog's box) closes it, as Escape does. */
  protected onDialogClick(event: MouseEvent): void {
    const box = this.dialog().nativeElement.getBoundingClientRect();
    const inside = event.clientX >= box.left && event.clientX <= box.right && event.clientY >= box.top && event.clientY <= box.bottom;
    if (event.target === this.dialog().nativeElement && !inside) this.cancelDelete();
  }

  protected async confirmDelete(): Promise<void> {
    const part = this.toDelete();
    if (!part) return;
    this.deleting.set(true);
    this.deleteError.set(null);
    try {
      await this.service.delete(part.iri);
      this.deleting.set(false);
      this.dialog().nativeElement.close();
      this.toDelete.set(null);
      if (this.added()?.iri === part.iri) this.added.set(null);
      await this.refresh();
      this.deleted.set(`Deleted ${part.label}.`);
    } catch (e) {
      this.deleteError.set(e);
    } finally {
      this.deleting.set(false);
    }
  }

  protected percent(f?: number): number {
    return Math.round((f ?? 0) * 100);
  }
}

/** A picture as the table shows it: the image, or the glyph with a tooltip saying why there is none. */
function shownThumbnail(t: Thumbnail | undefined): { url?: string; note?: string } | undefined {
  if (!t) return undefined;
  if (t.kind === 'image') return { url: t.url };
  if (t.kind === 'large') {
    return { note: `No picture: ${t.triangles.toLocaleString('en')} triangles, more than the list draws (${TRIANGLE_BUDGET.toLocaleString('en')}); the Annotator shows the part` };
  }
  return { note: t.reason };
}
