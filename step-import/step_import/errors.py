"""The one error the importer raises for a file it refuses."""


class StepImportError(Exception):
    """A file that cannot be imported, with a message meant for the operator (HTTP 400)."""
