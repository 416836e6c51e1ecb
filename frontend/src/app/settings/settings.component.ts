import { ChangeDetectionStrategy, Component, computed, inject, signal } from '@angular/core';
import { FormsModule } from '@angular/forms';
import { StoreErrorComponent } from '../shared/store-error.component';
import { KnowledgeBase } from '../sparql/knowledge-base.service';
import { QueryFiles } from '../sparql/query-files.service';
import { DEFAULT_STORE_URL, SettingsService, cleanStoreUrl, cleanUrl, defaultStepImportUrl, stepImportUrlProblem, storeUrlProblem } from '../sparql/settings.service';
import { StepImport } from '../step-import/step-import.service';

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
      <label for="step-import-url">STEP import URL (optional: where .step/.stp files are converted)</label>
      <input id="step-import-url" type="url" name="stepImportUrl" [(ngModel)]="importUrl" [placeholder]="importDefault()" size="60"
        aria-describedby="step-import-url-help" [attr.aria-invalid]="!!importInvalid()">
      <p class="muted" id="step-import-url-help">Empty: the store's origin, <code>{{ importDefault() }}</code> (the server that
        <code>npm start</code> runs). Beside a stock RDF4J Server or GraphDB the import runs as its own service (e.g.
        <code>http://host:7201/import/step</code>), which must allow this page's origin via CORS.</p>
      <div class="actions">
        <button type="submit" class="primary">Save</button>
        <button type="button" (click)="reset()">Use the default</button>
        <button type="button" (click)="check()" [disabled]="checking()">@if (checking()) { Testing… } @else { Test connection }</button>
      </div>
    </form>
    @if (status(); as s) { <p class="notice" role="status">{{ s }}</p> }
    @if (invalid(); as e) { <p class="error" role="alert" data-testid="url-invalid">{{ e }}</p> }
    @if (importInvalid(); as e) { <p class="error" role="alert" data-testid="import-url-invalid">{{ e }}</p> }
    @if (error(); as e) { <app-store-error [error]="e" /> }
    @if (importStatus(); as s) { <p class="notice" role="status" data-testid="import-status">{{ s }}</p> }
    @if (importError(); as e) { <div data-testid="import-error"><app-store-error [error]="e" /></div> }
  `,
  styles: `.settings { display: flex; flex-direction: column; gap: 8px; max-width: 720px; } .actions { display: flex; gap: 8px; flex-wrap: wrap; }
    input { max-width: 100%; }`,
})
export class SettingsComponent {
  private readonly settings = inject(SettingsService);
  private readonly kb = inject(KnowledgeBase);
  private readonly files = inject(QueryFiles);
  private readonly stepImport = inject(StepImport);
  protected readonly defaultUrl = DEFAULT_STORE_URL;
  protected url = this.settings.storeUrl();
  protected importUrl = this.settings.stepImportSetting();
  /** the default follows the store URL as saved */
  protected readonly importDefault = computed(() => defaultStepImportUrl(this.settings.storeUrl()));
  protected readonly importStatus = signal<string | null>(null);
  protected readonly importError = signal<unknown>(null);
  protected readonly importInvalid = signal<string | null>(null);
  protected readonly status = signal<string | null>(null);
  protected readonly error = signal<unknown>(null);
  protected readonly invalid = signal<string | null>(null);
  protected readonly checking = signal(false);
  /** bumped by every action, so that a test's late answer never overwrites what a later Save or reset said */
  private action = 0;

  private clear(): void {
    this.action++;
    this.status.set(null);
    this.error.set(null);
    this.invalid.set(null);
    this.importStatus.set(null);
    this.importError.set(null);
    this.importInvalid.set(null);
  }

  protected save(event: Event): void {
    event.preventDefault();
    this.clear();
    const url = cleanStoreUrl(this.url);
    const importUrl = cleanUrl(this.importUrl);
    const problem = storeUrlProblem(url);
    const importProblem = stepImportUrlProblem(importUrl);
    if (problem) this.invalid.set(`Not saved: ${problem}.`);
    if (importProblem) this.importInvalid.set(`Not saved: ${importProblem}.`);
    if (problem || importProblem) return;
    this.settings.setStoreUrl(url);
    this.settings.setStepImportUrl(importUrl);
    this.url = this.settings.storeUrl();
    this.importUrl = this.settings.stepImportSetting();
    this.status.set(`Saved: ${this.url}; STEP import: ${this.settings.stepImportUrl()}${importUrl ? '' : ' (the default)'}`);
  }

  protected reset(): void {
    this.clear();
    this.settings.setStoreUrl(DEFAULT_STORE_URL);
    this.settings.setStepImportUrl('');
    this.url = DEFAULT_STORE_URL;
    this.importUrl = '';
    this.status.set('Using the default store URL and STEP import URL');
  }

  /** Tries the URLs in the fields, saved or not: the store, and the STEP import (its default follows the typed store URL). */
  protected async check(): Promise<void> {
    this.clear();
    const url = cleanStoreUrl(this.url);
    const importUrl = cleanUrl(this.importUrl);
    const problem = storeUrlProblem(url);
    const importProblem = stepImportUrlProblem(importUrl);
    if (problem) this.invalid.set(problem);
    if (importProblem) this.importInvalid.set(importProblem);
    this.checking.set(true);
    const mine = this.action;
    const current = (set: () => void) => { if (this.action === mine) set(); };
    const unsaved = (typed: string, saved: string) => (typed === saved ? '' : ' (not saved yet)');
    const store = problem ? Promise.resolve() : this.files.get('parts/list.rq').then((q) => this.kb.query(q, 'Test connection', { at: url }))
      .then((r) => current(() => this.status.set(`Connected to ${url}: ${r.results.bindings.length} parts in the store${unsaved(url, this.settings.storeUrl())}`)))
      .catch((e) => current(() => this.error.set(e)));
    const target = importUrl || defaultStepImportUrl(url);
    const step = importProblem ? Promise.resolve() : this.stepImport.probe(target)
      .then(() => current(() => this.importStatus.set(`The STEP import at ${target} answers${unsaved(target, this.settings.stepImportUrl())}`)))
      .catch((e) => current(() => this.importError.set(e)));
    await Promise.all([store, step]);
    this.checking.set(false);
  }
}
