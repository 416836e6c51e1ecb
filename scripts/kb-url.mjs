// Where the knowledge base server of this checkout listens (the same PORT/HOST npm start uses),
// and whether it is running.
export const kbUrl = process.env.KB_URL
  ?? `http://${(process.env.HOST && process.env.HOST !== '0.0.0.0') ? process.env.HOST : '127.0.0.1'}:${process.env.PORT ?? 7200}`;

/** True when a server answers at kbUrl within two seconds. */
export async function serverRunning() {
  try {
    const r = await fetch(`${kbUrl}/repositories/kb/size`, { signal: AbortSignal.timeout(2000) });
    return r.ok;
  } catch {
    return false;
  }
}

/** A path the operator typed, relative to the folder npm was started from. */
export function operatorPath(path) {
  const base = process.env.INIT_CWD ?? process.cwd();
  return path.startsWith('/') ? path : `${base}/${path}`;
}
