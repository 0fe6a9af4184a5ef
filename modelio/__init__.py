"""The basement every stage package may stand on: reading and writing model files safely.

Model files are YAML or JSON a person can read and edit. Loading never runs code (``yaml.safe_load``
only, never pickle); every error names the file and the field; every write is atomic, so a crash
mid-write leaves the old file intact.
"""
from modelio.errors import ModelFileError
from modelio.fields import Fields
from modelio.files import atomic_write_text, read_fields, read_mapping, replace_folder, write_mapping

__all__ = ["ModelFileError", "Fields", "atomic_write_text", "read_fields", "read_mapping", "replace_folder",
           "write_mapping"]
