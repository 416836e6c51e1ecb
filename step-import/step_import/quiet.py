"""OpenCascade prints progress and statistics to the process's standard output (file
descriptor 1, from C++), which is where the command line writes its Turtle and where the
worker speaks its protocol. ``claim_stdout()`` keeps a private copy of the real standard
output for the caller and points descriptor 1 at /dev/null for everything else."""
from __future__ import annotations

import os
import sys


def claim_stdout():
    """Returns a binary file on the real standard output; OpenCascade's prints go nowhere."""
    sys.stdout.flush()
    real = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.close(devnull)
    sys.stdout = sys.stderr  # a stray print() must not reach the Turtle or the protocol either
    return os.fdopen(real, "wb", buffering=0)
