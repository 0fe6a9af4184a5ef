"""The one error a malformed model file raises."""
from __future__ import annotations


class ModelFileError(ValueError):
    """A model or data file is malformed; the message names the file and the field.

    Attributes
    ----------
    path : str or None
        The file, when known.
    field : str or None
        Dotted path of the offending field, e.g. ``weights[2]`` or ``cpds.teabag_contact.table``.
    """

    def __init__(self, message: str, path: str | None = None, field: str | None = None):
        self.path = path
        self.field = field
        where = ", ".join(p for p in (f"file {path}" if path else "", f"field '{field}'" if field else "") if p)
        super().__init__(f"{where}: {message}" if where else message)
