"""The server's warm converter (kb-plugin's StepWorker starts ``python -m step_import.worker``).

Importing OpenCascade takes seconds; a worker that stays up answers a file in the time of
its conversion. The protocol, one request at a time, on standard input and output:

  request:  one JSON line {"length": N, "name": "…", "fileName": "…", "relativeDeflection": r, "angularDeflection": a,
            "format": "turtle"|"binary", "progress": true|false} then N bytes of STEP
  progress: with "progress": true, while converting, JSON lines
            {"progress": {"stage": "reading"|"joining faces"|"meshing"|"writing", "part": i, "parts": n,
            "done": k, "total": m}} (step_import/progress.py: part, parts, done and total where known; done and
            total count faces; one line as each stage begins and ends, between them at most five a second)
  answer:   one JSON line {"ok": true, "length": M, "mediaType": "text/turtle"|"application/x-binary-rdf",
            "warnings": [...], "report": [...], "namespace": "…", "parts": [{"iri", "label", "faces", "mergedFaces"}], "seconds": s,
            "timings": {"read", "mesh", "write"}} then M bytes of UTF-8 Turtle or binary RDF,
            or {"ok": false, "kind": "input"|"internal", "error": "…"} (input: the file is refused)

A client that does not ask for progress gets none: the answer is then the first line after its
request, as before there was progress; one that asks skips the lines with a "progress" key.

The first line the worker writes is {"ready": true} once it has converted a small part of
its own (so that the first real file does not pay for loading libraries). End of input ends it.
"""
from __future__ import annotations

import gc
import json
import sys
import time
import traceback

from .quiet import claim_stdout


def _read_exactly(stream, n: int) -> bytes:
    chunks, left = [], n
    while left > 0:
        chunk = stream.read(left)
        if not chunk:
            raise EOFError("input ended in the middle of a request")
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def _answer(out, header: dict, body: bytes = b"") -> None:
    out.write(json.dumps(header).encode("utf-8") + b"\n" + body)
    out.flush()


def serve(inp, out) -> None:
    from . import Options, StepImportError, convert, samples
    from .progress import Progress
    convert(samples.write_step([("warm-up", samples.shaft_shape())]))
    # the libraries' objects live as long as the worker: later collections need not walk them (~5 % of a file)
    gc.collect()
    gc.freeze()
    _answer(out, {"ready": True})
    while True:
        line = inp.readline()
        if not line:
            return
        try:
            request = json.loads(line)
            data = _read_exactly(inp, int(request["length"]))
        except (ValueError, KeyError, EOFError) as e:
            _answer(out, {"ok": False, "kind": "internal", "error": f"bad request to the worker: {e}"})
            return
        started = time.perf_counter()
        try:
            options = Options()
            if request.get("relativeDeflection") is not None:
                options.relative_deflection = float(request["relativeDeflection"])
            if request.get("angularDeflection") is not None:
                options.angular_deflection = float(request["angularDeflection"])
            options.binary = request.get("format") == "binary"
            progress = Progress(lambda state: _answer(out, {"progress": state})) if request.get("progress") else None
            result = convert(data, request.get("name"), options, file_name=request.get("fileName"), progress=progress)
        except StepImportError as e:
            _answer(out, {"ok": False, "kind": "input", "error": str(e)})
            continue
        except Exception as e:  # noqa: BLE001 - a converter bug or an OpenCascade failure: report, keep serving
            traceback.print_exc(file=sys.stderr)
            _answer(out, {"ok": False, "kind": "internal", "error": f"{type(e).__name__}: {e}"})
            continue
        body = result.document
        _answer(out, {
            "ok": True, "length": len(body), "mediaType": result.media_type, "warnings": result.warnings, "report": result.report,
            "namespace": result.namespace,
            "parts": [{"iri": p.iri, "label": p.label, "faces": p.stats.faces, "mergedFaces": p.stats.merged_faces}
                      for p in result.parts],
            "seconds": round(time.perf_counter() - started, 3),
            "timings": {k: round(v, 3) for k, v in result.timings.items()},
        }, body)


def main() -> int:
    out = claim_stdout()
    serve(sys.stdin.buffer, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
