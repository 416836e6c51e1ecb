import { ChangeDetectionStrategy, Component, DestroyRef, ElementRef, afterRenderEffect, inject, input, signal, viewChild } from '@angular/core';

/**
 * "Copy IRI": the IRI of a part (or an assembly) on the clipboard, for a robot program, a SPARQL
 * query or a colleague. Where the browser refuses the clipboard (a page served over plain HTTP has
 * no clipboard API; a denied permission), the IRI is shown selected under the button, to copy with
 * Ctrl+C; Escape closes it. The IRI is in the button's tooltip too.
 */
@Component({
  selector: 'app-copy-iri',
  changeDetection: ChangeDetectionStrategy.OnPush,
  template: `
    <button type="button" (click)="copy()" [title]="'Copy the IRI ' + iri()" [attr.aria-label]="'Copy IRI of ' + label()">Copy IRI</button>
    @if (copied()) { <span class="copied" role="status">Copied</span> }
    @if (shown()) {
      <span class="by-hand">
        <input #field type="text" readonly [value]="iri()" [attr.aria-label]="'IRI of ' + label()" data-testid="iri-field"
          (keydown.escape)="shown.set(null)">
        <span class="hint">The browser did not allow the clipboard: copy the IRI with Ctrl+C (Escape closes this).</span>
      </span>
    }
  `,
  styles: `
    :host { position: relative; display: inline-block; }
    .copied { margin-left: 6px; color: var(--ok); font-size: 12px; }
    .by-hand { position: absolute; z-index: 2; top: calc(100% + 4px); right: 0; width: min(560px, 90vw); padding: 8px;
      background: #fff; border: 1px solid var(--line); border-radius: 6px; box-shadow: 0 4px 14px rgba(20, 28, 40, .15);
      white-space: normal; text-align: left; }
    input { width: 100%; font: 12px ui-monospace, monospace; padding: 4px 6px; border: 1px solid var(--accent); border-radius: 4px; }
    .hint { display: block; margin-top: 4px; font-size: 12px; color: var(--muted); }
    /* a phone: along the bottom of the screen, where no card's edge cuts it off */
    @media (max-width: 699px) { .by-hand { position: fixed; top: auto; bottom: 12px; left: 12px; right: 12px; width: auto; } }
  `,
})
export class CopyIriComponent {
  readonly iri = input.required<string>();
  /** what the IRI names, for the button's accessible name */
  readonly label = input.required<string>();
  protected readonly copied = signal(false);
  /** set where the clipboard was refused; a new object at every refusal, so the IRI is selected again */
  protected readonly shown = signal<object | null>(null);
  private readonly field = viewChild<ElementRef<HTMLInputElement>>('field');
  private timer?: ReturnType<typeof setTimeout>;

  constructor() {
    afterRenderEffect(() => {
      this.shown();
      const field = this.field()?.nativeElement;
      field?.focus();
      field?.select();
    });
    inject(DestroyRef).onDestroy(() => clearTimeout(this.timer));
  }

  protected async copy(): Promise<void> {
    clearTimeout(this.timer);
    try {
      if (!navigator.clipboard) throw new Error('no clipboard API');
      await navigator.clipboard.writeText(this.iri());
      this.shown.set(null);
      this.copied.set(true);
      this.timer = setTimeout(() => this.copied.set(false), 3000);
    } catch {
      this.copied.set(false);
      this.shown.set({});
    }
  }
}
