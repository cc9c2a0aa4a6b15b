"""Input/output in the project schema: attrs table, netCDF round trip, solve cache."""

from .attributes import VARIABLE_ATTRS, attrs_for
from .datasets import (CONVENTIONS, PROVENANCE_ATTRS, canonical_json, combined_provenance, finalize_dataset, load_dataset,
                       save_dataset, stack_cases)
from .cache import cached, cache_key
from .capytaine import from_capytaine, merge_with_capytaine
