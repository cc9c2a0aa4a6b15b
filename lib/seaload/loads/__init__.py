"""Wave-induced sectional (internal) loads of floating bodies.

:mod:`.sectional3d` integrates Capytaine's per-panel pressures over the part of
the hull on one side of a cut plane (Mathisen & Carlsen 1982, eqs. 3-5;
Kokkinowrachos & Bardis 1983, Figs. 6, 12-14); :class:`seaload.motions.MassDistribution`
gives the inertia of that part.  :mod:`.strip` holds the strip-theory sectional loads.
"""

from .sectional3d import (
    LOADS,
    Cut,
    split_mesh,
    side_mask,
    solve_pressures,
    restoring_stiffness,
    internal_load_components,
    internal_loads,
)

__all__ = [
    "LOADS",
    "Cut",
    "split_mesh",
    "side_mask",
    "solve_pressures",
    "restoring_stiffness",
    "internal_load_components",
    "internal_loads",
]
