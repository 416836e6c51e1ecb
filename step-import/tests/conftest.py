import functools
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.dirname(__file__))

from step_import import convert, samples  # noqa: E402
from ontobrep_graph import OntoBrep  # noqa: E402


class Converted:
    def __init__(self, step: bytes, name=None):
        self.step = step
        self.result = convert(step, name)
        self.graph = OntoBrep(self.result.turtle)


@functools.lru_cache(maxsize=None)
def sample(maker: str) -> Converted:
    return Converted(getattr(samples, maker)())


@pytest.fixture(scope="session")
def converted():
    return sample
