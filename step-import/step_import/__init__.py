"""STEP (AP203/AP214/AP242) to OntoBREP Turtle, on OpenCascade (see step-import/README.md).

``convert(data, name=None, options=Options())`` is the one entry point; the command line
(``python -m step_import``) and the server's warm worker (``python -m step_import.worker``)
both call it.
"""
from .errors import StepImportError
from .convert import Options, Result, convert

__all__ = ["StepImportError", "Options", "Result", "convert"]
