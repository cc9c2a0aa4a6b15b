"""``solve_section``: 2D section coefficients over frequency in the project schema.

One entry point for both 2D methods of the workbook:

* ``method="bem"`` -- the free-surface Green-function panel method of
  :mod:`seaload.sections.bem` (any section: mono, twin, multi-hull, heeled,
  submerged; infinite or finite depth; optional irregular-frequency removal);
* ``method="eigenfunction"`` -- matched eigenfunctions (paper D's
  macroelement method, :mod:`seaload.sections.eigenfunction`) for a single
  upright rectangle in finite depth.

Results are per unit length, for the dofs Sway, Heave, Roll (roll about
``reference_point``, default the origin on the free surface) and beam seas
travelling towards +y (``wave_direction = pi/2``).
"""

import logging
import warnings

import numpy as np
import xarray as xr

from ..constants import DEFAULTS
from ..io import finalize_dataset
from ..resolution import ResolutionWarning
from ..waves import check_omega, check_water_depth, wavenumber
from .geometry import check_panelling

LOG = logging.getLogger(__name__)

DOFS_2D = ("Sway", "Heave", "Roll")
BEAM_SEAS = np.pi / 2

__all__ = ["solve_section", "section_parameters", "DOFS_2D", "BEAM_SEAS", "rectangle_dimensions", "IrregularFrequencyWarning",
           "IRREGULAR_WARNING_RATIO", "ResolutionWarning"]

#: Without irregular-frequency removal, frequencies at or above this fraction of the first predicted
#: irregular frequency raise :class:`IrregularFrequencyWarning` (the ordinary method's error grows like
#: 1 / (omega_1 - omega) towards it; above it lie the higher irregular frequencies).
IRREGULAR_WARNING_RATIO = 0.9


class IrregularFrequencyWarning(UserWarning):
    """A 2D panel solve without irregular-frequency removal reaches a predicted irregular frequency."""


def rectangle_dimensions(section, tol=1e-9):
    """(half_beam, draft, y_center) if ``section`` is one upright surface-piercing rectangle, else None."""
    if section.n_hulls != 1 or not section.surface_piercing[0]:
        return None
    c = section.hulls[0].corners()
    if len(c) != 4:
        return None
    (y0, z0), (y1, z1), (y2, z2), (y3, z3) = c
    scale = max(abs(y0 - y3), abs(z1))
    ok = (abs(y0 - y1) <= tol * scale and abs(y2 - y3) <= tol * scale and abs(z1 - z2) <= tol * scale and z0 == 0 and z3 == 0)
    if not ok:
        return None
    return 0.5 * (y0 - y3), -z1, 0.5 * (y0 + y3)


def _check_inputs(section, omega, water_depth):
    omega = np.atleast_1d(check_omega(omega))
    if omega.ndim != 1 or omega.size == 0:
        raise ValueError(f"omega must be a scalar or a non-empty 1-D array of angular frequencies (rad/s), got {omega!r}")
    if len(np.unique(omega)) != len(omega):
        raise ValueError("omega has repeated values")
    water_depth = float(check_water_depth(water_depth))
    if water_depth <= section.draft:
        raise ValueError(f"water_depth {water_depth} m is not deeper than the section's draft {section.draft} m")
    return omega, water_depth


def _warn_irregular(contours, surface_piercing, omega, g):
    """IrregularFrequencyWarning if any omega >= IRREGULAR_WARNING_RATIO x the first predicted irregular frequency."""
    from .irregular import irregular_frequencies

    piercing = [c for c, sp in zip(contours, surface_piercing) if sp]
    if not piercing:
        return
    # rtol 1e-2: the prediction only places the warning threshold, 10 % below omega_1
    w1 = float(np.min(irregular_frequencies(piercing, n=1, g=g, rtol=1e-2).omega))
    near = omega >= IRREGULAR_WARNING_RATIO * w1
    if np.any(near):
        warnings.warn(
            f"irregular_frequency_removal=False and {int(near.sum())} of {len(omega)} frequencies are at or above "
            f"{IRREGULAR_WARNING_RATIO:g} x the first predicted irregular frequency {w1:.4g} rad/s (from "
            f"{float(omega[near].min()):.4g} rad/s): the ordinary panel method is wrong near irregular "
            "frequencies; leave irregular_frequency_removal at its default (True)",
            IrregularFrequencyWarning, stacklevel=3)


def _solve_one_bem(contours, omega, water_depth, rho, g, reference_point, removal):
    from . import bem

    section = bem._cached_section(contours, water_depth, removal)  # checked once by solve_section
    r = bem.radiation_and_diffraction_unchecked(section, omega, rho=rho, g=g, reference_point=reference_point)
    return {
        "added_mass": r["added_mass"],
        "radiation_damping": r["radiation_damping"],
        "Froude_Krylov_force": r["Froude_Krylov_force"],
        "diffraction_force": r["diffraction_force"],
        "excitation_force_haskind": r["excitation_force_haskind"],
        "radiated_wave_amplitude": r["radiation_far_field"],
        "scattered_wave_amplitude": r["diffraction_far_field"],
        "hull_Froude_Krylov_force": r["Froude_Krylov_force_per_hull"],
        "hull_diffraction_force": r["diffraction_force_per_hull"],
        "hull_radiation_force": r["radiation_force_per_hull"],
    }


def _solve_one_eigen(section, omega, water_depth, rho, g, reference_point, n_modes):
    from .eigenfunction import rectangle_eigenfunction

    dims = rectangle_dimensions(section)
    if dims is None:
        raise ValueError("method='eigenfunction' solves a single upright rectangle only; use method='bem'")
    if not np.isfinite(water_depth):
        raise ValueError("method='eigenfunction' needs a finite water_depth")
    half_beam, draft, y_center = dims
    r = rectangle_eigenfunction(half_beam, draft, water_depth, omega, n_modes=n_modes, rho=rho, g=g,
                                reference_point=reference_point, y_center=y_center)
    return {
        "added_mass": r["added_mass"],
        "radiation_damping": r["radiation_damping"],
        "Froude_Krylov_force": r["Froude_Krylov_force"],
        "diffraction_force": r["diffraction_force"],
        "radiated_wave_amplitude": r["radiated_amplitude"],
        "scattered_wave_amplitude": r["scattered_amplitude"],
    }


_LAYOUT = {
    "added_mass": ("influenced_dof", "radiating_dof"),
    "radiation_damping": ("influenced_dof", "radiating_dof"),
    "Froude_Krylov_force": ("wave_direction", "influenced_dof"),
    "diffraction_force": ("wave_direction", "influenced_dof"),
    "excitation_force_haskind": ("wave_direction", "influenced_dof"),
    "radiated_wave_amplitude": ("side", "radiating_dof"),
    "scattered_wave_amplitude": ("wave_direction", "side"),
    "hull_Froude_Krylov_force": ("wave_direction", "hull", "influenced_dof"),
    "hull_diffraction_force": ("wave_direction", "hull", "influenced_dof"),
    "hull_radiation_force": ("hull", "influenced_dof", "radiating_dof"),
}

_HULL_ATTRS = {
    "hull_Froude_Krylov_force": {"long_name": "Froude-Krylov force on each hull per unit wave amplitude", "units": "N/m or N m/m per m"},
    "hull_diffraction_force": {"long_name": "Diffraction force on each hull per unit wave amplitude", "units": "N/m or N m/m per m"},
    "hull_radiation_force": {"long_name": "Radiation force on each hull per unit motion amplitude of the whole section", "units": "N/m per m or per rad"},
}


def section_parameters(section):
    """The inputs of a :class:`~seaload.sections.geometry.Section` that determine its panels (for ``attrs["parameters"]``)."""
    return {"section": section.name, "hulls": [h.outline for h in section.hulls], "n_panels": section.n_panels,
            "panel_size": section.panel_size, "tolerance": section.tolerance if section.automatic else None}


def solve_section(section, omega, *, water_depth=np.inf, method="bem", irregular_frequency_removal=None,
                  rho=DEFAULTS["rho"], g=DEFAULTS["g"], reference_point=(0.0, 0.0), n_modes=30):
    """Added mass, damping and beam-sea exciting forces of a 2D section, per unit length.

    Parameters
    ----------
    section : seaload.sections.Section
        One or more hulls (see :mod:`seaload.sections.geometry`).
    omega : float or array_like
        Angular frequencies, rad/s, > 0.
    water_depth : float, default ``np.inf``
        m; must exceed the section's draft.
    method : {"bem", "eigenfunction"}
        Panel method (any section) or matched eigenfunctions (one rectangle, finite depth).
    irregular_frequency_removal : bool, optional
        ``"bem"`` only: add interior-waterline (lid) sources that remove the
        irregular frequencies of surface-piercing hulls.  Default (None): True
        for ``"bem"``.  With False, frequencies at or above 0.9 times the first
        predicted irregular frequency
        (:func:`seaload.sections.irregular_frequencies`) raise an
        :class:`IrregularFrequencyWarning`.
    rho, g : float
        kg/m^3 and m/s^2 (Capytaine's defaults 1000 and 9.81).
    reference_point : (float, float)
        (y, z) of the roll axis, m.
    n_modes : int, default 30
        ``"eigenfunction"`` only: modes per region.

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``radiation_damping`` on (omega, influenced_dof,
        radiating_dof); ``Froude_Krylov_force``, ``diffraction_force``,
        ``excitation_force`` on (omega, wave_direction, influenced_dof) per unit
        wave amplitude, beam seas; ``radiated_wave_amplitude`` on (omega, side,
        radiating_dof) per unit motion amplitude (side ``+`` is y > 0);
        ``scattered_wave_amplitude``; for ``"bem"`` also
        ``excitation_force_haskind`` and per-hull forces.  Coordinates
        ``wavenumber``, ``wavelength``, ``period`` along omega; ``rho``, ``g``,
        ``water_depth`` scalar.  Dofs Sway, Heave, Roll.

    Notes
    -----
    The panel method panels ``section`` with its own ``n_panels`` or
    ``panel_size`` if given, else automatically for the highest frequency and
    the depth of this call and the section's ``tolerance``
    (:func:`seaload.sections.geometry.auto_panel_size`); the panel size used
    is recorded in ``attrs["panel_size"]`` (m; corner clustering makes
    the panels mid-edge up to 1.3 times longer).  An explicit ``n_panels`` or
    ``panel_size`` coarser than the automatic criteria allow at about 5 % of
    a curve's peak raises a :class:`seaload.resolution.ResolutionWarning`
    naming the criterion (keel clearance or gap, panels per hull or per
    feature, panels per wavelength at the highest omega;
    :func:`seaload.sections.geometry.check_panelling`).
    """
    if method not in ("bem", "eigenfunction"):
        raise ValueError(f"method must be 'bem' or 'eigenfunction', got {method!r}")
    omega, water_depth = _check_inputs(section, omega, water_depth)
    if method == "eigenfunction" and irregular_frequency_removal:
        raise ValueError("irregular_frequency_removal applies to method='bem' (eigenfunctions have no irregular frequencies)")
    removal = (method == "bem") if irregular_frequency_removal is None else bool(irregular_frequency_removal)
    records = []
    if method == "bem":
        contours = section.contours(omega.max(), water_depth)
        if not section.auto_panelled:  # the automatic panelling meets the criteria by construction
            check_panelling(contours, omega.max(), water_depth, g=g, name=section.name or "section")
        if not removal:
            _warn_irregular(contours, section.surface_piercing, omega, g)
        panel_size = section.nominal_panel_size(omega.max(), water_depth)
        for w in omega:
            records.append(_solve_one_bem(contours, w, water_depth, rho, g, reference_point, removal))
    else:
        panel_size = np.nan
        for w in omega:
            records.append(_solve_one_eigen(section, w, water_depth, rho, g, reference_point, n_modes))
    data = {}
    for name, dims in _LAYOUT.items():
        if name not in records[0]:
            continue
        values = np.stack([np.asarray(r[name]) for r in records])
        if dims[0] == "wave_direction":
            values = values[:, None, ...]
        data[name] = (("omega",) + dims, values, _HULL_ATTRS.get(name, {}))
    k = wavenumber(omega, water_depth, g)
    ds = xr.Dataset(
        data,
        coords={
            "omega": omega, "influenced_dof": list(DOFS_2D), "radiating_dof": list(DOFS_2D),
            "wave_direction": [BEAM_SEAS], "side": ["+", "-"],
            "wavenumber": ("omega", k), "wavelength": ("omega", 2 * np.pi / k), "period": ("omega", 2 * np.pi / omega),
            "rho": rho, "g": g, "water_depth": water_depth,
        },
    )
    if "hull_radiation_force" in ds:
        ds = ds.assign_coords(hull=np.arange(section.n_hulls))
    ds["excitation_force"] = ds.Froude_Krylov_force + ds.diffraction_force
    ds.attrs.update(per_unit_length=1, section=section.name, reference_point=str(list(map(float, reference_point))),
                    irregular_frequency_removal=int(removal), panel_size=panel_size)
    parameters = {**section_parameters(section), "method": method, "water_depth": water_depth, "irregular_frequency_removal": removal, "rho": rho, "g": g,
                  "reference_point": list(reference_point), "n_modes": n_modes if method == "eigenfunction" else None}
    return finalize_dataset(ds, parameters=parameters, method=f"2D {method}")
