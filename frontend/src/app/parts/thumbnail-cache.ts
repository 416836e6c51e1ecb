// The part library's thumbnails, kept: in memory for the page's life and in localStorage across
// visits, so a part is drawn once per version. Pure but for the Storage it is given.
import type { PartSummary } from './library';

/** A part's picture: drawn (a PNG data URL), too large to draw in the list, or none (why, for the tooltip). */
export type Thumbnail = { kind: 'image'; url: string } | { kind: 'large'; triangles: number } | { kind: 'none'; reason: string };

const PREFIX = 'grasp-gui.thumbnail ';

/**
 * What names one version of a part's picture: its IRI, when it was added and its face count. A part
 * replaced by a new upload of its file keeps its IRI but has a new date (and often other faces), so it
 * gets a new picture; a demo part has no date, and its face count still tells an edited one apart.
 */
export function thumbnailKey(part: Pick<PartSummary, 'iri' | 'added' | 'faceCount'>): string {
  return `${part.iri} ${part.added ?? '-'} ${part.faceCount}`;
}

/** How a thumbnail is stored: the data URL itself, or "large <triangles>". Failures are not stored (WebGL may work next time). */
function encode(t: Thumbnail): string | undefined {
  return t.kind === 'image' ? t.url : t.kind === 'large' ? `large ${t.triangles}` : undefined;
}

function decode(text: string | null): Thumbnail | undefined {
  if (!text) return undefined;
  if (text.startsWith('data:image/')) return { kind: 'image', url: text };
  const large = /^large (\d+)$/.exec(text);
  return large ? { kind: 'large', triangles: Number(large[1]) } : undefined;
}

export class ThumbnailCache {
  private readonly memory = new Map<string, Thumbnail>();

  /** `storage`: localStorage, or nothing where the browser refuses it (private windows, policies). */
  constructor(private readonly storage?: Storage) {}

  get(key: string): Thumbnail | undefined {
    let t = this.memory.get(key);
    if (!t) {
      t = decode(this.read(PREFIX + key));
      if (t) this.memory.set(key, t);
    }
    return t;
  }

  set(key: string, t: Thumbnail): void {
    this.memory.set(key, t);
    const text = encode(t);
    if (!text || !this.storage) return;
    try {
      this.storage.setItem(PREFIX + key, text);
    } catch {
      // full (about 5 MB per origin): the older pictures make room, this one is kept in memory at least
      this.keepOnly(new Set());
      try {
        this.storage.setItem(PREFIX + key, text);
      } catch {
        /* in memory only */
      }
    }
  }

  /** Forgets the stored pictures of other keys (deleted parts, replaced versions), so storage does not fill up with them. */
  keepOnly(keys: ReadonlySet<string>): void {
    if (!this.storage) return;
    try {
      const stale: string[] = [];
      for (let i = 0; i < this.storage.length; i++) {
        const k = this.storage.key(i);
        if (k?.startsWith(PREFIX) && !keys.has(k.slice(PREFIX.length))) stale.push(k);
      }
      for (const k of stale) this.storage.removeItem(k);
    } catch {
      /* storage refused: nothing to tidy */
    }
  }

  private read(key: string): string | null {
    try {
      return this.storage?.getItem(key) ?? null;
    } catch {
      return null;
    }
  }
}
