import { ChangeDetectionStrategy, Component, ElementRef, OnInit, afterRenderEffect, computed, inject, signal, viewChild } from '@angular/core';
import { RouterLink } from '@angular/router';
import { StoreErrorComponent } from '../shared/store-error.component';
import { PartSummary, PartsService, UploadProgress, UploadedPart } from './parts.service';

interface Duplicate {
  fileName: string;
  file: File;
  labels: string;
  existing: UploadedPart[];
}

@Component({
  selector: 'app-parts',
  imports: [RouterLink, StoreErrorComponent],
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
  protected readonly filtered = computed(() => {
    const q = this.search().trim().toLowerCase();
    return this.parts().filter((p) => !q || p.label.toLowerCase().includes(q) || p.iri.toLowerCase().includes(q));
  });
  protected readonly upload = signal<UploadProgress | null>(null);
  protected readonly uploadError = signal<{ fileName: string; error: unknown } | null>(null);
  protected readonly added = signal<{ fileName: string; labels: string; iri: string } | null>(null);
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
  }

  ngOnInit(): void {
    void this.refresh();
  }

  protected async refresh(): Promise<void> {
    this.loading.set(true);
    this.listError.set(null);
    try {
      this.parts.set(await this.service.list());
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
    if (d) await this.send(d.file, true);
  }

  private async send(file: File, replace: boolean): Promise<void> {
    this.uploadError.set(null);
    this.added.set(null);
    this.duplicate.set(null);
    this.deleted.set(null);
    try {
      const result = await this.service.upload(file, file.name, (p) => this.upload.set(p), { replace });
      const labels = (parts: UploadedPart[]) => parts.map((p) => p.label).join(', ');
      if (result.status === 'exists') {
        this.duplicate.set({ fileName: file.name, file, labels: labels(result.existing), existing: result.existing });
      } else {
        await this.refresh();
        this.added.set({ fileName: file.name, labels: labels(result.parts), iri: result.parts[0].iri });
      }
    } catch (e) {
      this.uploadError.set({ fileName: file.name, error: e });
    } finally {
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

