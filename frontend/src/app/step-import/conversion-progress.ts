// How far a STEP conversion is, as GET /import/step/progress answers it (docs/protocol.md,
// "Following a STEP conversion"; kb-plugin's ConversionProgress), read and put in words without a
// browser (pure, unit-tested).

/** One state of a conversion; counts where the converter knows them. */
export interface ConversionState {
  stage: string;
  part?: number;
  parts?: number;
  done?: number;
  total?: number;
  fraction?: number;
  seconds?: number;
  queued?: boolean;
}

/** A state in words for the upload's progress line, and the share of its stage that is done. */
export interface ConversionText {
  detail: string;
  fraction?: number;
}

const STAGE_WORDS: Record<string, string> = {
  receiving: 'receiving the file',
  queued: 'waiting for the converter, which converts one file at a time',
  starting: 'starting the converter',
  reading: 'reading the STEP file',
  done: 'converted',
};

/** The stages that count faces, as the progress line names what they do with them. */
const COUNTING: Record<string, string> = {
  'joining faces': 'joining faces',
  meshing: 'meshing faces',
  writing: 'writing faces',
};

const numbers = new Intl.NumberFormat('en');

/** A JSON answer of the progress endpoint as a state; undefined when it is none (another service answered). */
export function readConversionState(json: unknown): ConversionState | undefined {
  if (typeof json !== 'object' || json === null) return undefined;
  const o = json as Record<string, unknown>;
  if (typeof o['stage'] !== 'string') return undefined;
  const count = (k: string) => (typeof o[k] === 'number' && Number.isFinite(o[k]) ? (o[k] as number) : undefined);
  return {
    stage: o['stage'], part: count('part'), parts: count('parts'), done: count('done'), total: count('total'),
    fraction: count('fraction'), seconds: count('seconds'), queued: o['queued'] === true,
  };
}

/**
 * "meshing faces 1,200 of 4,800 (25 %)", with ", part 3 of 26" for a file of several parts; undefined
 * when the state says nothing beyond the upload's own stage (the server has not seen the conversion
 * yet, it failed, or a stage this GUI does not know): the line then shows the stage and its seconds.
 */
export function describeConversion(s: ConversionState): ConversionText | undefined {
  const counting = COUNTING[s.stage];
  if (counting && s.done !== undefined && s.total !== undefined && s.total > 0) {
    const fraction = Math.min(1, Math.max(0, s.done / s.total));
    const part = s.parts !== undefined && s.parts > 1 && s.part !== undefined ? `, part ${numbers.format(s.part)} of ${numbers.format(s.parts)}` : '';
    return {
      detail: `${counting} ${numbers.format(s.done)} of ${numbers.format(s.total)} (${Math.floor(fraction * 100)} %)${part}`,
      fraction,
    };
  }
  // the GUI's own state while it waits to send the file again (the import's queue was full)
  if (s.stage === 'busy' && s.seconds !== undefined) {
    return { detail: `the converter has other operators' files waiting: sent again in ${numbers.format(s.seconds)} s` };
  }
  const words = counting ?? STAGE_WORDS[s.stage];
  return words ? { detail: words } : undefined;
}

/** A random name for one conversion (8 to 64 of A-Z a-z 0-9 -); also where crypto.randomUUID is not offered (plain http). */
export function newConversionId(): string {
  const bytes = crypto.getRandomValues(new Uint8Array(16));
  return Array.from(bytes, (b) => b.toString(16).padStart(2, '0')).join('');
}

/** Where the progress of the conversion `id` at the import URL `importUrl` is read: its path + /progress. */
export function progressUrl(importUrl: string, id: string, base: string): string {
  const url = new URL(importUrl, base);
  url.pathname = url.pathname.replace(/\/+$/, '') + '/progress';
  url.search = `?id=${encodeURIComponent(id)}`;
  url.hash = '';
  return url.href;
}
