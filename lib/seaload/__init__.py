"""seaload: wave loads and motions of barges and twin-pontoon semi-submersibles.

The flat public API (as Capytaine's ``cpt.*``), by topic; each name is imported on first use, so that
``import seaload`` stays fast (the subpackages load numpy, scipy, xarray, numba and Capytaine):

Waves
    wavenumber, evanescent_wavenumbers, wavelength, group_velocity, airy_waves_potential,
    airy_waves_velocity, airy_waves_pressure, airy_waves_free_surface_elevation (:mod:`seaload.waves`);
    spectra in :mod:`seaload.spectra`.
2D sections (paper A §3-4, paper D macroelements)
    Section, solve_section, irregular_frequencies; builders in :mod:`seaload.sections`
    (``rectangle``, ``triangle``, ``circle``, ``semicircle``, ``multi_hull``).
Shallow-draft bodies (paper A §3)
    :mod:`seaload.shallow` (plan forms ``plan_rectangle``, ``plan_triangle``, ``twin_pontoons``;
    ``shallow_draft_3d``, ``shallow_draft_strip``).
Strip theory (papers B, C, D)
    Strip, StripHull, prismatic, strip_theory (:mod:`seaload.strip`).
3D panel method, Capytaine (every paper)
    solve_body (:mod:`seaload.bem3d`: ``box_barge``, ``semi_submersible``, ``truncated_cylinder``, ``converge``,
    the mesh builders in :mod:`seaload.bem3d.meshes`); the validation identities of a 3D solution (Haskind,
    energy flux, optical theorem, through the far-field Kochin functions of :mod:`seaload.drift`) in
    :mod:`seaload.validation`.
Morison (paper B)
    morison_model (:mod:`seaload.morison`).
Motions, loads, drift
    MassModel, rao (:mod:`seaload.motions`, with ``MassDistribution``); sectional loads in :mod:`seaload.loads`; mean_drift_force
    (:mod:`seaload.drift`).
Structures of the papers
    structure (:mod:`seaload.structures`: MSV, Simon Stevin, SWATH, GVA 4000).
Frequency grids and peaks
    resolve_peaks, peak_resolution (:mod:`seaload.grids`: refine a study's grid until every peak is resolved);
    :mod:`seaload.peaks` (``peak``, ``first_peak``, ``log_peak``: where a sampled curve peaks).
Long-term statistics (beyond paper C)
    scatter_diagram, north_atlantic_scatter, sea_state_statistics, long_term_exceedance, level_at_exceedance,
    return_level, environmental_contour, contour_extremes (:mod:`seaload.statistics`).
The papers (the top layer: their tables and drivers, one subpackage per paper)
    :mod:`seaload.papers` (``papers.a``: irregular, shallow, hybrid; ``papers.b.semisub``; ``papers.c.gva4000``;
    ``papers.d``: barge, rectangles); the papers' stated numbers in :mod:`seaload.papers.stated`
    (``STATED``, ``compare_stated``: paper / ours / difference tables).
Datasets
    finalize_dataset, save_dataset, load_dataset, stack_cases (:mod:`seaload.io`).
Constants
    DEFAULTS, RIGID_BODY_DOFS.

Subpackages are organised by physics concept: ``waves``, ``spectra``, ``sections``, ``strip``, ``bem3d``,
``shallow``, ``hybrid``, ``morison``, ``motions``, ``loads``, ``drift``, ``structures``, ``grids``, ``peaks``,
``statistics``, ``sweep``, ``progress`` (the progress bars and CPU timings of long loops), ``io``, ``workbook``
(the notebook runner); above them ``papers`` (ARCHITECTURE.md draws the layers).
"""

import os
from importlib import import_module

__version__ = "0.1.0"


def _numba_cache_outside_the_package():
    """numba's cache of compiled kernels below the workbook's cache folder (``$SEALOAD_CACHE_DIR/numba`` or
    ``build/cache/numba``), never in ``lib/seaload/**/__pycache__``; a ``NUMBA_CACHE_DIR`` already set wins.
    Set before numba is first imported (numba reads it once)."""
    if "NUMBA_CACHE_DIR" not in os.environ:
        from .paths import cache_dir

        os.environ["NUMBA_CACHE_DIR"] = str(cache_dir() / "numba")


_numba_cache_outside_the_package()

#: Public name -> the submodule that defines it (imported on first access).
_API = {
    "DEFAULTS": "constants",
    "RIGID_BODY_DOFS": "constants",
    **dict.fromkeys(("wavenumber", "evanescent_wavenumbers", "wavelength", "group_velocity",
                     "airy_waves_potential", "airy_waves_velocity", "airy_waves_pressure",
                     "airy_waves_free_surface_elevation"), "waves"),
    **dict.fromkeys(("finalize_dataset", "load_dataset", "save_dataset", "stack_cases"), "io"),
    **dict.fromkeys(("Section", "irregular_frequencies", "solve_section"), "sections"),
    **dict.fromkeys(("MassModel", "rao"), "motions"),
    "solve_body": "bem3d",
    "mean_drift_force": "drift",
    **dict.fromkeys(("Strip", "StripHull", "prismatic", "strip_theory"), "strip"),
    "morison_model": "morison",
    "structure": "structures",
    **dict.fromkeys(("peak_resolution", "resolve_peaks"), "grids"),
    **dict.fromkeys(("scatter_diagram", "north_atlantic_scatter", "sea_state_statistics", "long_term_exceedance",
                     "level_at_exceedance", "return_level", "environmental_contour", "contour_extremes"),
                    "statistics"),
}

_SUBPACKAGES = ("bem3d", "constants", "drift", "grids", "hybrid", "io", "loads", "morison", "motions", "papers",
                "paths", "peaks", "plotting", "progress", "sections", "shallow", "spectra", "statistics", "strip",
                "structures", "sweep", "validation", "waves", "workbook")

__all__ = sorted(_API)


def __getattr__(name):
    if name in _API:
        value = getattr(import_module(f".{_API[name]}", __name__), name)
        globals()[name] = value
        return value
    if name in _SUBPACKAGES:
        return import_module(f".{name}", __name__)
    raise AttributeError(f"module 'seaload' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_API) | set(_SUBPACKAGES))
