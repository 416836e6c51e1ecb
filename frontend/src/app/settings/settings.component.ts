import { ChangeDetectionStrategy, Component, inject, signal } from '@angular/core';
import { FormsModule } from '@angular/forms';
import { StoreErrorComponent } from '../shared/store-error.component';
import { KnowledgeBase } from '../sparql/knowledge-base.service';
import { QueryFiles } from '../sparql/query-files.service';
import { DEFAULT_STORE_URL, SettingsService, cleanStoreUrl, storeUrlProblem } from '../sparql/settings.service';

@Component({
  selector: 'app-settings',
  imports: [FormsModule, StoreErrorComponent],
  changeDetection: ChangeDetectionStrategy.OnPush,
  template: `
    <h1 tabindex="-1">Settings</h1>
    <form class="settings" (submit)="save($event)" novalidate>
      <label for="store-url">Store URL (SPARQL endpoint of an RDF4J Server or GraphDB repository)</label>
      <input id="store-url" type="url" name="storeUrl" [(ngModel)]="url" placeholder="/repositories/kb" size="60"
        aria-describedby="store-url-help" [attr.aria-invalid]="!!invalid()">
      <p class="muted" id="store-url-help">Default: <code>{{ defaultUrl }}</code> on the same origin as this page. Another server must allow
        this page's origin via CORS. Saved in this browser. "Test connection" tries the URL as typed, before saving.</p>
      <div class="actions">
        <button type="submit" class="primary">Save</button>
        <button type="button" (click)="reset()">Use the default</button>
        <button type="button" (click)="check()" [disabled]="checking()">@if (checking()) { Testing… } @else { Test connection }</button>
      </div>
    </form>
    @if (status(); as s) { <p class="notice" role="status">{{ s }}</p> }
    @if (invalid(); as e) { <p class="error" role="alert" data-testid="url-invalid">{{ e }}</p> }
    @if (error(); as e) { <app-store-error [error]="e" /> }
  `,
  styles: `.settings { display: flex; flex-direction: column; gap: 8px; max-width: 720px; } .actions { display: flex; gap: 8px; flex-wrap: wrap; }
    input { max-width: 100%; }`,
})
export class SettingsComponent {
  private readonly settings = inject(SettingsService);
  private readonly kb = inject(KnowledgeBase);
  private readonly files = inject(QueryFiles);
  protected readonly defaultUrl = DEFAULT_STORE_URL;
  protected url = this.settings.storeUrl();
  protected readonly status = signal<string | null>(null);
  protected readonly error = signal<unknown>(null);
  protected readonly invalid = signal<string | null>(null);
  protected readonly checking = signal(false);

  private clear(): void {
    this.status.set(null);
    this.error.set(null);
    this.invalid.set(null);
  }

  protected save(event: Event): void {
    event.preventDefault();
    this.clear();
    const url = cleanStoreUrl(this.url);
    const problem = storeUrlProblem(url);
    if (problem) {
      this.invalid.set(`Not saved: ${problem}.`);
      return;
    }
    this.settings.setStoreUrl(url);
    this.url = this.settings.storeUrl();
    this.status.set(`Saved: ${this.url}`);
  }

  protected reset(): void {
    this.clear();
    this.settings.setStoreUrl(DEFAULT_STORE_URL);
    this.url = DEFAULT_STORE_URL;
    this.status.set('Using the default store URL');
  }

  /** Tries the URL in the field, saved or not. */
  protected async check(): Promise<void> {
    this.clear();
    const url = cleanStoreUrl(this.url);
    const problem = storeUrlProblem(url);
    if (problem) {
      this.invalid.set(problem);
      return;
    }
    this.checking.set(true);
    try {
      const r = await this.kb.query(await this.files.get('parts/list.rq'), 'Test connection', { at: url });
      this.status.set(`Connected to ${url}: ${r.results.bindings.length} parts in the store${url === this.settings.storeUrl() ? '' : ' (not saved yet)'}`);
    } catch (e) {
      this.error.set(e);
    } finally {
      this.checking.set(false);
    }
  }
}
