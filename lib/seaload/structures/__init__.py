"""Parametric structure models of papers B and C, usable by every method (3D, strip, Morison).

``structure(name)`` for ``name`` in :data:`STRUCTURES` ("msv_transit", "msv_survival",
"simon_stevin_transit", "swath", "gva4000_operational", "gva4000_transit"); the data and
every assumption are in the one table :data:`STRUCTURE_DATA` (:mod:`.data`); heading and sign
conversions from the papers' axes in :mod:`.headings`.
"""

from .data import STRUCTURE_DATA, table_rows
from .headings import PAPERS, heading_to_wave_direction, motion_sign, wave_direction_to_heading
from .models import STRUCTURES, SemiSubmersible, Structure, Swath, structure

__all__ = [
    "STRUCTURE_DATA", "table_rows", "PAPERS", "heading_to_wave_direction", "motion_sign",
    "wave_direction_to_heading", "STRUCTURES", "SemiSubmersible", "Structure", "Swath", "structure",
]
