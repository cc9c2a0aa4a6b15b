"""Paper D's 2D rectangle over several depths (notebook ``D_rectangle_sections``, paper D Figs. 3-4).

The rectangle's coefficients by the 2D panel method (irregular frequencies removed) and by the eigenfunction
expansion, non-dimensional as paper D.
"""

import numpy as np
import xarray as xr

from ...io import finalize_dataset
from ...sections.geometry import rectangle
from ...sections.nondim import nondimensional_coefficients
from ...sections.solve import solve_section
from ...waves import angular_frequency

__all__ = ["rectangle_depth_study"]


def rectangle_depth_study(half_beam, draft, depth_ratios, *, ka=None, omega=None, methods=("bem", "eigenfunction"),
                          n_panels=120, n_modes=60, rho=1000.0, g=9.81):
    """Coefficients of a rectangle of half-beam a and draft h over several depth ratios d/h (paper D, Figs. 3-4).

    Give the frequencies either as ``ka`` (k the finite-depth wavenumber: the
    same ka grid at every depth, omega varies) or as ``omega`` (rad/s, the same
    at every depth).  Non-dimensional as paper D: a_ij / (rho V (2a)^p),
    b_ij / (rho omega V (2a)^p), V = 2 a h, p the number of Roll indices.

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``radiation_damping`` (non-dimensional) and the
        dimensional ``excitation_force`` on (solver, depth_ratio,
        frequency_index, ...), with ``ka`` and ``omega`` coordinates on
        (depth_ratio, frequency_index).
    """
    if (ka is None) == (omega is None):
        raise ValueError("give exactly one of ka or omega")
    depth_ratios = np.asarray(depth_ratios, float)
    if np.any(depth_ratios <= 1.0):
        raise ValueError("depth ratios d/h must be > 1 (water deeper than the draft)")
    section = rectangle(2 * half_beam, draft, n_panels=n_panels)
    volume = 2 * half_beam * draft
    per_method = []
    for method in methods:
        per_depth = []
        for r in depth_ratios:
            d = r * draft
            if ka is not None:
                w = angular_frequency(np.asarray(ka, float) / half_beam, d, g)
            else:
                w = np.asarray(omega, float)
            # the panel method runs with the lid: a 40 m x 5 m section's first irregular frequency is 1.44 rad/s
            ds = solve_section(section, w, water_depth=d, method=method, n_modes=n_modes, rho=rho, g=g,
                               irregular_frequency_removal=(method == "bem"))
            nd = nondimensional_coefficients(ds, volume=volume, roll_length=2 * half_beam)
            nd["excitation_force"] = ds.excitation_force.isel(wave_direction=0, drop=True)
            nd = nd.drop_vars(["wavelength", "period", "water_depth"]).rename(omega="frequency_index")
            nd = nd.assign_coords(frequency_index=np.arange(len(w)), omega=("frequency_index", w),
                                  ka=("frequency_index", ds.wavenumber.values * half_beam))
            per_depth.append(nd.drop_vars("wavenumber"))
        per_method.append(xr.concat(per_depth, dim="depth_ratio", coords="different", compat="equals"))
    # the dimension is "solver", not "method": Dataset.sel(method=...) is xarray's fill-method keyword
    out = xr.concat(per_method, dim="solver", coords="different", compat="equals")
    out = out.assign_coords(solver=list(methods), depth_ratio=depth_ratios)
    out["ka"].attrs = {"long_name": "ka (a half-beam)", "units": "1"}
    out["omega"].attrs = {"long_name": "Angular frequency", "units": "rad/s"}
    out["depth_ratio"].attrs = {"long_name": "Water depth / draft d/h", "units": "1"}
    out["solver"].attrs = {"long_name": "2D solver"}
    out["frequency_index"].attrs = {"long_name": "Index of the frequency (ka or omega grid, as given)", "units": "1"}
    return finalize_dataset(out, method=" + ".join(f"2D {m}" for m in methods), parameters={
                                 "half_beam": half_beam, "draft": draft, "depth_ratios": depth_ratios,
                                             "ka": ka, "omega": omega, "methods": list(methods), "n_panels": n_panels,
                                             "n_modes": n_modes, "rho": rho, "g": g})
