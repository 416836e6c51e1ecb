"""The demo parts that come from STEP: OpenCascade makes the STEP file (step_import.samples),
the importer converts it, both are committed:

  step-import/demo/pillow-block.step  ->  ontologies/parts/pillow-block.ttl

  step-import/.venv/bin/python step-import/demo/make_demo_parts.py          # (re)write both
  step-import/.venv/bin/python step-import/demo/make_demo_parts.py --check  # exit 1 if either differs

The check also runs in the importer's tests (tests/test_demo.py): the committed files are what
the maker and the converter produce, byte for byte. docs/demo-parts.md describes the part.
"""
from __future__ import annotations

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "step-import"))

from step_import import convert, samples  # noqa: E402
from step_import.quiet import claim_stdout  # noqa: E402

# file stem -> maker of the STEP file; the part's label is its STEP product name
DEMO_PARTS = {"pillow-block": samples.pillow_block}


def build() -> dict[str, bytes]:
    """Relative path (from the checkout's root) -> content."""
    files = {}
    for stem, make in DEMO_PARTS.items():
        step = make()
        files[f"step-import/demo/{stem}.step"] = step
        files[f"ontologies/parts/{stem}.ttl"] = convert(step).turtle.encode("utf-8")
    return files


def main(argv: list[str]) -> int:
    claim_stdout()
    check = "--check" in argv
    stale = []
    for rel, content in build().items():
        path = os.path.join(ROOT, rel)
        current = open(path, "rb").read() if os.path.exists(path) else None
        if current == content:
            continue
        if check:
            stale.append(rel)
        else:
            with open(path, "wb") as f:
                f.write(content)
            print(f"wrote {rel}", file=sys.stderr)
    for rel in stale:
        print(f"{rel} differs from a fresh generation: run step-import/demo/make_demo_parts.py", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
