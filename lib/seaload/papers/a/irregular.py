"""Paper A's 2D sections (notebook ``A_irregular_frequencies``): ordinary vs irregular-frequency-removed solutions.

Paper A (Wu & Price 1986, Figs. 5-7) plots the coefficients of a section over
a non-dimensional frequency, solved by the ordinary integral equation and by
the modified one, with the predicted irregular frequencies marked.
"""

import warnings

import numpy as np
import xarray as xr

from ...io import finalize_dataset
from ...sections.irregular import equivalent_rectangle_estimate, irregular_frequencies
from ...sections.nondim import nondimensional_coefficients
from ...sections.solve import IrregularFrequencyWarning, section_parameters, solve_section

ABSCISSAE = {
    # name: (omega from x and L, x from omega and L, label)
    "omega*sqrt(L/g)": (lambda x, L, g: x * np.sqrt(g / L), lambda w, L, g: w * np.sqrt(L / g), "ω √(L/g)"),
    "omega^2*L/g": (lambda x, L, g: np.sqrt(x * g / L), lambda w, L, g: w**2 * L / g, "ω² L/g"),
}


def irregular_frequency_study(section, x, *, abscissa, length, roll_length, water_depth=np.inf,
                              n_predicted=2, refine=6, g=9.81, rho=1000.0):
    """Coefficients of ``section`` by the ordinary and the lid-modified panel method on a grid of ``x``.

    Parameters
    ----------
    section : Section
    x : array_like
        Non-dimensional frequencies (see ``abscissa``).
    abscissa : {"omega*sqrt(L/g)", "omega^2*L/g"}
        Definition of x with L = ``length`` (paper A Fig. 5: omega sqrt(B/2g), i.e. L = B/2; Fig. 7: omega^2 a/g).
    length : float
        L, m.
    roll_length : float
        Length scaling rotations in the non-dimensional coefficients, m.
    n_predicted : int
        Number of irregular frequencies predicted per hull.
    refine : int, default 6
        Extra frequencies on each side of every predicted irregular frequency
        inside the range of ``x``, at relative distances 1e-4 ... 1e-2: the
        ordinary method's failure is a spike whose width shrinks with the panel
        size (about 0.2 % of omega at 128 panels on the triangle), which an even
        grid steps over.

    Returns
    -------
    xarray.Dataset
        Non-dimensional ``added_mass``, ``radiation_damping`` on
        (removal, frequency_index, influenced_dof, radiating_dof) with ``removal`` in
        ["ordinary", "removed"] and coordinates ``x``, ``omega`` on frequency_index; the
        predicted irregular frequencies ``irregular_x`` (interior eigenproblem)
        and ``eq24_x`` (paper A's equivalent-rectangle estimate), in x units.
    """
    if abscissa not in ABSCISSAE:
        raise ValueError(f"abscissa must be one of {sorted(ABSCISSAE)}, got {abscissa!r}")
    to_omega, to_x, text = ABSCISSAE[abscissa]
    x = np.asarray(x, float)
    pred = irregular_frequencies(section.contours(), n=n_predicted, g=g)
    if refine > 0 and len(pred.omega):
        near = np.asarray(pred.omega)[:, None] * (1 + np.concatenate([-np.geomspace(1e-2, 1e-4, refine), np.geomspace(1e-4, 1e-2, refine)]))
        extra = to_x(near.ravel(), length, g)
        x = np.unique(np.concatenate([x, extra[(extra > x.min()) & (extra < x.max())]]))
    omega = to_omega(x, length, g)
    volume = section.area
    parts = []
    for removal in (False, True):
        with warnings.catch_warnings():
            # the ordinary solution is wanted here, irregular frequencies included (paper A's point)
            warnings.simplefilter("ignore", IrregularFrequencyWarning)
            ds = solve_section(section, omega, water_depth=water_depth, irregular_frequency_removal=removal, rho=rho, g=g)
        parts.append(nondimensional_coefficients(ds, volume=volume, roll_length=roll_length).drop_vars(["wavenumber", "wavelength", "period"]))
    out = xr.concat(parts, dim="removal").assign_coords(removal=["ordinary", "removed"])
    # the cases of a figure have different grids (refined at their own irregular frequencies): indexed, not on omega
    out = out.rename(omega="frequency_index").assign_coords(frequency_index=np.arange(len(x)), x=("frequency_index", x),
                                                            omega=("frequency_index", omega))
    out["frequency_index"].attrs = {"long_name": "Index of the frequency on this case's grid", "units": "1"}
    out["removal"].attrs = {"long_name": "Integral equation: ordinary or with irregular-frequency removal (lid)"}
    out["x"].attrs = {"long_name": text.replace("L", f"L") + f" (L = {length:g} m)", "units": "1"}
    out["omega"].attrs = {"long_name": "Angular frequency", "units": "rad/s"}
    eq24 = np.sort(np.concatenate([
        equivalent_rectangle_estimate(c, n=n_predicted, g=g) for c, sp in zip(section.contours(), section.surface_piercing) if sp
    ])) if any(section.surface_piercing) else np.array([])
    out["irregular_x"] = ("irregular", to_x(np.asarray(pred.omega), length, g), {"long_name": "Irregular frequency (interior eigenproblem)", "units": "1"})
    out["eq24_x"] = ("estimate", to_x(eq24, length, g), {"long_name": "Irregular frequency, paper A eq. (24)", "units": "1"})
    out = out.assign_coords(irregular=np.arange(out.sizes["irregular"]), estimate=np.arange(out.sizes["estimate"]))
    out["irregular"].attrs = {"long_name": "Index of the predicted irregular frequency", "units": "1"}
    out["estimate"].attrs = {"long_name": "Index of the eq. (24) estimate", "units": "1"}
    out.attrs.update(section=section.name, abscissa=abscissa, length=length, roll_length=roll_length)
    return finalize_dataset(out, method="2D panel method: ordinary and lid-modified integral equations", parameters={
        **section_parameters(section), "x": x, "abscissa": abscissa, "length": length, "roll_length": roll_length,
        "water_depth": water_depth, "n_predicted": n_predicted, "refine": refine, "g": g, "rho": rho})
