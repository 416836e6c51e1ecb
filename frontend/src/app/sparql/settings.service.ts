import { Injectable, signal } from '@angular/core';

const KEY = 'grasp-gui.storeUrl';
export const DEFAULT_STORE_URL = '/repositories/kb';

/** Where the store is: same origin by default, or another RDF4J Server/GraphDB (localStorage). */
@Injectable({ providedIn: 'root' })
export class SettingsService {
  readonly storeUrl = signal(read());

  setStoreUrl(url: string): void {
    const clean = cleanStoreUrl(url);
    const problem = storeUrlProblem(clean);
    if (problem) throw new Error(problem);
    this.storeUrl.set(clean);
    try {
      if (clean === DEFAULT_STORE_URL) localStorage.removeItem(KEY);
      else localStorage.setItem(KEY, clean);
    } catch {
      /* storage disabled: keep it for this session */
    }
  }
}

/** Trimmed, without trailing slashes; empty means the default. */
export function cleanStoreUrl(url: string): string {
  return url.trim().replace(/\/+$/, '') || DEFAULT_STORE_URL;
}

/** Why a store URL cannot be used, or null: an http(s) URL, or a path on this page's origin ("/repositories/kb"). */
export function storeUrlProblem(url: string): string | null {
  if (/^\/(?!\/)/.test(url)) return null;
  let parsed: URL;
  try {
    parsed = new URL(url);
  } catch {
    return `"${url}" is not a URL: enter an http:// or https:// address (e.g. http://localhost:7200/repositories/kb) or a path such as /repositories/kb`;
  }
  if (parsed.protocol !== 'http:' && parsed.protocol !== 'https:') {
    return `"${url}" is not an http(s) URL: the store is reached over HTTP (http:// or https://)`;
  }
  return null;
}

function read(): string {
  try {
    return localStorage.getItem(KEY) || DEFAULT_STORE_URL;
  } catch {
    return DEFAULT_STORE_URL;
  }
}
