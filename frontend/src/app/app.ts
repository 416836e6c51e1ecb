import { ChangeDetectionStrategy, Component, inject } from '@angular/core';
import { NavigationEnd, Router, RouterLink, RouterLinkActive, RouterOutlet } from '@angular/router';
import { filter } from 'rxjs';
import { QueryFiles } from './sparql/query-files.service';
import { SettingsService } from './sparql/settings.service';

@Component({
  selector: 'app-root',
  imports: [RouterOutlet, RouterLink, RouterLinkActive],
  changeDetection: ChangeDetectionStrategy.OnPush,
  template: `
    <header class="top">
      <a class="brand" routerLink="/parts">Semantic grasp planning</a>
      <nav aria-label="Main">
        <a routerLink="/parts" routerLinkActive="active" ariaCurrentWhenActive="page">Parts</a>
        <a routerLink="/settings" routerLinkActive="active" ariaCurrentWhenActive="page">Settings</a>
      </nav>
      <span class="store muted" title="SPARQL endpoint">Store: {{ settings.storeUrl() }}</span>
    </header>
    <main><router-outlet /></main>
  `,
  styles: `
    :host { display: flex; flex-direction: column; height: 100vh; }
    .top { display: flex; align-items: center; flex-wrap: wrap; gap: 4px 24px; padding: 10px 20px; border-bottom: 1px solid var(--line); background: var(--panel); }
    .brand { font-weight: 700; color: var(--ink); text-decoration: none; }
    nav { display: flex; gap: 14px; }
    nav a { color: var(--muted); text-decoration: none; padding: 4px 2px; }
    nav a.active { color: var(--accent); border-bottom: 2px solid var(--accent); }
    .store { margin-left: auto; font-size: 12px; overflow-wrap: anywhere; }
    main { flex: 1; min-height: 0; overflow: auto; padding: 16px 20px; }
    @media (max-width: 599px) { .top { padding: 8px 12px; } main { padding: 12px; } .store { margin-left: 0; } }
  `,
})
export class App {
  protected readonly settings = inject(SettingsService);
  private readonly router = inject(Router);
  private lastPath?: string;

  constructor() {
    // the shape queries every 3D view needs first: fetched while the view's code loads
    inject(QueryFiles).preload(['brep/faces.rq', 'brep/triangles.rq', 'parts/list.rq', 'annotation/conditions.rq']);
    // the 3D view's code and a WebGL renderer with compiled shaders, prepared while the operator looks at the list
    whenIdle(() => void import('./part-viewer/render-surface').then((m) => m.warmUp()));
    // after a route change (not a query change: planner choices) the focus goes to the page's heading
    this.router.events.pipe(filter((e): e is NavigationEnd => e instanceof NavigationEnd)).subscribe((e) => {
      const path = e.urlAfterRedirects.split(/[?#]/)[0];
      if (this.lastPath !== undefined && path !== this.lastPath) focusHeading();
      this.lastPath = path;
    });
  }
}

function whenIdle(task: () => void): void {
  const w = window as Window & { requestIdleCallback?: (cb: () => void, o?: { timeout: number }) => number };
  if (w.requestIdleCallback) w.requestIdleCallback(task, { timeout: 1500 });
  else setTimeout(task, 200);
}

/** Focuses the main heading once the routed page has rendered it (lazy pages take a moment). */
function focusHeading(tries = 40): void {
  const h1 = document.querySelector<HTMLElement>('main h1');
  if (h1) h1.focus({ preventScroll: true });
  else if (tries > 0) setTimeout(() => focusHeading(tries - 1), 25);
}
