"""How far a conversion is: its stage and, where OpenCascade lets us count, how many faces of
how many are done.

A large file takes tens of seconds; an operator who sees nothing move for that long gives up.
The stages, in the order ``convert`` runs them over the whole file:

- ``reading``: OpenCascade parses the file and translates it into shapes (one call, no counts);
- ``joining faces``: faces on one surface are joined, part by part (counts: the file's faces);
- ``meshing``: the joined faces are triangulated, in batches (counts: the faces after joining);
- ``writing``: every face is written as OntoBREP (counts: the same faces).

Each state is a dict ``{"stage", "part", "parts", "done", "total"}`` (the part being worked on,
1-based; without counts for ``reading``). ``Progress`` hands a state to its ``report`` function when
a stage begins or ends and otherwise at most every ``interval`` seconds: a part of 100,000 faces
must not send 100,000 lines.
"""
from __future__ import annotations

import time
from typing import Callable

STAGES = ("reading", "joining faces", "meshing", "writing")
# five states a second: fluid enough for a progress bar, negligible next to the conversion
INTERVAL_SECONDS = 0.2


class Progress:
    def __init__(self, report: Callable[[dict], None] | None = None, interval: float = INTERVAL_SECONDS,
                 clock: Callable[[], float] = time.monotonic):
        self._report = report
        self._interval = interval
        self._clock = clock
        self._state: dict = {}
        self._last = float("-inf")
        self._sent_done = -1  # the count last reported: a stage's end is reported once

    def stage(self, name: str, total: int | None = None, parts: int | None = None) -> None:
        """Begins a stage (reported at once); ``total`` faces to go through, over ``parts`` parts."""
        self._state = {"stage": name}
        if parts is not None:
            self._state.update(part=1, parts=parts)
        if total is not None:
            self._state.update(done=0, total=total)
        self._send()

    def advance(self, done: int, part: int | None = None) -> None:
        """``done`` of the stage's total are through (working on ``part``)."""
        if self._report is None:
            return
        self._state["done"] = done
        if part is not None:
            self._state["part"] = part
        ended = done >= self._state.get("total", 0) and done != self._sent_done
        if ended or self._clock() - self._last >= self._interval:
            self._send()

    def _send(self) -> None:
        if self._report is None:
            return
        self._last = self._clock()
        self._sent_done = self._state.get("done", -1)
        self._report(dict(self._state))
