"""``npm run import-step -- FILE.step [--name LABEL] > part.ttl``: one STEP file to OntoBREP
Turtle on standard output; a summary, warnings and errors on standard error."""
from __future__ import annotations

import argparse
import sys
import time

from .quiet import claim_stdout


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="import-step",
        description="Converts a STEP file (AP203/AP214/AP242) to OntoBREP Turtle (millimetres) on standard output.")
    parser.add_argument("file", help="the .step/.stp file")
    parser.add_argument("--name", help="label of the part (of the assembly, when the file has several parts)")
    parser.add_argument("--deflection", type=float, default=None,
                        help="mesh deflection as a fraction of each part's size (default 0.001)")
    parser.add_argument("--angular-deflection", type=float, default=None,
                        help="angular deflection of the mesh, radians (default 0.1: a circle gets ~126 segments)")
    args = parser.parse_args(argv)
    out = claim_stdout()
    started = time.perf_counter()
    from . import Options, StepImportError, convert  # after claim_stdout: OpenCascade loads here
    from .progress import Progress
    options = Options()
    if args.deflection is not None:
        options.relative_deflection = args.deflection
    if args.angular_deflection is not None:
        options.angular_deflection = args.angular_deflection
    try:
        with open(args.file, "rb") as f:
            data = f.read()
    except OSError as e:
        print(f"import-step: cannot read {args.file}: {e.strerror}", file=sys.stderr)
        return 1
    # on a terminal the stages show as they come, on one line; a log or a pipe gets the summary only
    progress = Progress(_show_on_terminal) if sys.stderr.isatty() else None
    try:
        result = convert(data, args.name, options, file_name=args.file, progress=progress)
    except StepImportError as e:
        _clear_terminal_line(progress)
        print(f"import-step: {args.file}: {e}", file=sys.stderr)
        return 1
    _clear_terminal_line(progress)
    out.write(result.document)
    faces = sum(p.stats.faces for p in result.parts)
    triangles = sum(p.stats.triangles for p in result.parts)
    print(f"import-step: {args.file}: {len(result.parts)} part(s), {faces} faces, {triangles} triangles "
          f"in {time.perf_counter() - started:.1f} s", file=sys.stderr)
    for p in result.parts:
        kinds = ", ".join(f"{n} {k}" for k, n in sorted(p.stats.by_surface.items()))
        print(f"  {p.label} <{p.iri}>: {kinds}", file=sys.stderr)
    for line in result.report:
        print(f"  {line}", file=sys.stderr)
    for w in result.warnings:
        print(f"  warning: {w}", file=sys.stderr)
    return 0


def _show_on_terminal(state: dict) -> None:
    text = f"import-step: {state['stage']}"
    if "total" in state:
        text += f": {state['done']:,} of {state['total']:,} faces"
    if state.get("parts", 1) > 1:
        text += f" (part {state['part']:,} of {state['parts']:,})"
    sys.stderr.write("\r\x1b[K" + text)
    sys.stderr.flush()


def _clear_terminal_line(progress) -> None:
    if progress is not None:
        sys.stderr.write("\r\x1b[K")
