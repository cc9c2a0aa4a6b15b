"""Paper C's GVA 4000 study (notebooks ``C_gva4000_opposed_motion``, ``C_gva4000_long_term``): improved strip theory (opposed motion potentials) vs Morison, 3D and paper B's strip.

Lindberg, Mathisen & Børresen, *Improved strip theory for wave-induced loads
on twin hull semisubmersibles* (the workbook's paper C; CASES.md §C):

* :func:`gva4000_study` -- RAOs and centreline loads F1..F6 of one draught by
  several methods (:func:`seaload.structures.compare.centreline_loads`) on a
  lambda/L grid at the paper's headings, with the paper's non-dimensional
  forms (:func:`paper_c_coefficients`);
* :func:`short_term_study` -- significant responses 4 sigma against the mean
  period T1 in long-crested ISSC seas (C-F6, F10, F11;
  :func:`seaload.spectra.significant_response_curve`);
* :func:`section_split_study` -- the 2D illustration of C eqs. 13-20: the
  diffraction force on each pontoon of one twin section in beam seas by paper
  B's two assumptions and paper C's opposed motion potentials, against the
  directly integrated pressure (:func:`seaload.sections.split.diffraction_split`);
* :func:`combine_paper_c` -- one dataset for disk;
* :func:`key_numbers`, :func:`eq11_ratio` -- the checked numbers
  (paper C's validation hooks, CASES.md C.6);
* :func:`study_panels`, :func:`short_term_panels`, :func:`section_panels`, :func:`panel_figure` -- figures.

"Improved strip theory" is the strip method with ``diffraction="exact"``: each
pontoon's own Haskind force, equal by linearity to the opposed-motion split of
paper C; "usual strip theory" is paper B's ``"even"`` (assumption a) and
``"integrand"`` (assumption b).  Headings are paper C's beta (deg, 0 = head
seas), converted once by :func:`seaload.structures.heading_to_wave_direction`;
the magnitudes plotted do not depend on the paper's axis signs.

Non-dimensional forms (C-F3 to C-F17, C.4 nomenclature; B = distance between
the pontoon centrelines, L = the pontoon length 80.6 m, a = wave amplitude):
surge, sway, heave x_i / a; roll, pitch, yaw x_i / (k a) (per wave slope:
the paper's pitch axis label is illegible, "x5/(a/lambda)?"; k a tends to 1
for a wave-following platform); F1, F2, F3 / (rho g B L a); F4 (about the
longitudinal axis) / (rho g B^2 L a); F5, F6 / (rho g B L^2 a) (assumed:
the paper's labels are illegible); significant values with H_s in place of a.
"""

import json
import logging
import warnings

import numpy as np
import xarray as xr

from ...bem3d.solve import quiet_loggers
from ...constants import DEFAULTS, RIGID_BODY_DOFS
from ...grids import resolve_peaks
from ...io import combined_provenance, finalize_dataset, stack_cases
from ...loads import LOADS
from ...sections.split import HULLS, SPLITS, diffraction_split
from ...spectra import significant_response_curve
from ...waves import angular_frequency, wavenumber
from ...structures import compare
from ...structures.headings import heading_to_wave_direction, wave_direction_to_heading
from ...structures.models import structure as build_structure

LOG = logging.getLogger(__name__)

__all__ = ["PAPER_C_REFINEMENT", "figure_curves", "PAPER_C_NAMES", "omega_for_wavelength_ratio", "paper_c_coefficients", "gva4000_study",
           "short_term_study", "section_split_study", "combine_paper_c", "panel_figure",
           "CURVE_STYLES", "FIGURES", "study_panels", "short_term_panels", "section_panels", "key_numbers",
           "eq11_ratio", "eq11_inertia_coefficient", "long_term_study", "long_term_figure"]

#: Paper C's names of the centreline loads (C-E6) by load component.
PAPER_C_NAMES = {"Fx": "F1", "Fy": "F2", "Fz": "F3", "Mx": "F4", "My": "F5", "Mz": "F6"}

#: (length exponent of B, of L) of the normalisation rho g B^p L^q a of each load (module docstring).
_LOAD_SCALES = {"Fx": (1, 1), "Fy": (1, 1), "Fz": (1, 1), "Mx": (2, 1), "My": (1, 2), "Mz": (1, 2)}

#: line style of each method label of :func:`gva4000_study` (the workbook's method styles where they exist).
CURVE_STYLES = {
    "strip_exact": {"color": "C2", "linestyle": "--", "label": "improved strip (opposed motion)"},
    "strip_even": {"color": "C1", "linestyle": ":", "label": "usual strip, B (a) even"},
    "strip_integrand": {"color": "C3", "linestyle": "-.", "label": "usual strip, B (b) integrand"},
    "strip": {"color": "C2", "linestyle": "--", "label": "strip"},
    "morison": {"color": "C4", "linestyle": "-", "label": "Morison"},
    "3d": {"color": "k", "linestyle": "none", "marker": "^", "markersize": 4, "label": "3D sink-source"},
    "even": {"color": "C1", "linestyle": ":", "label": "B (a) even"},
    "integrand": {"color": "C3", "linestyle": "-.", "label": "B (b) integrand"},
    "opposed": {"color": "C2", "linestyle": "--", "label": "C opposed motion"},
    "one_pontoon": {"color": "C0", "linestyle": "none", "marker": "x", "markersize": 4,
                    "label": "B one-pontoon potential"},
    "direct": {"color": "k", "linestyle": "none", "marker": "o", "markersize": 3, "mfc": "none",
               "label": "direct pressure"},
}


def omega_for_wavelength_ratio(lambda_over_L, reference_length, water_depth=np.inf, g=DEFAULTS["g"]):
    """Angular frequencies (rad/s, ascending) of waves of length lambda = ``lambda_over_L`` x L.

    omega^2 = g k tanh(k d) with k = 2 pi / lambda (explicit; deep water: omega^2 = g k).
    """
    lam = np.asarray(lambda_over_L, float) * float(reference_length)
    if np.any(~np.isfinite(lam)) or np.any(lam <= 0):
        raise ValueError("lambda_over_L and reference_length must be finite and > 0")
    return np.sort(angular_frequency(2 * np.pi / lam, water_depth, g))


def _breadth(structure):
    """B of paper C: the distance between the pontoon centrelines, m."""
    return 2.0 * float(structure.half_spacing)


def paper_c_coefficients(ds, structure):
    """Paper C's non-dimensional |RAO| and |F1..F6| (module docstring) of a :func:`gva4000_study`-like dataset.

    Parameters
    ----------
    ds : xarray.Dataset
        ``RAO`` (..., radiating_dof) and/or ``internal_load`` (..., load), per
        unit wave amplitude, with a ``wavenumber`` coordinate on ``omega``.
    structure : Structure
        Gives B (pontoon spacing) and L (:attr:`Structure.reference_length`).

    Returns
    -------
    xarray.Dataset
        ``motion`` = |x_i| / a (translations) or |x_i| / (k a) (rotations),
        ``load_coefficient`` = |F| / (rho g B^p L^q a), both dimensionless.
    """
    b, length = _breadth(structure), structure.reference_length
    rho_g = structure.rho * structure.g
    out = xr.Dataset()
    if "RAO" in ds:
        k = ds["wavenumber"]
        scale = xr.DataArray([1.0, 1.0, 1.0, np.nan, np.nan, np.nan], dims="radiating_dof",
                             coords={"radiating_dof": list(RIGID_BODY_DOFS)})
        scale = xr.where(np.isnan(scale), k, scale).sel(radiating_dof=ds.RAO.radiating_dof)
        out["motion"] = (abs(ds.RAO) / scale).assign_attrs(
            long_name="|x_i| / a (translations), |x_i| / (k a) (rotations)", units="1")
    if "internal_load" in ds:
        scale = xr.DataArray([rho_g * b**p * length**q for p, q in (_LOAD_SCALES[n] for n in LOADS)], dims="load",
                             coords={"load": list(LOADS)}).sel(load=ds.internal_load["load"].values)
        out["load_coefficient"] = (abs(ds.internal_load) / scale).assign_attrs(
            long_name="|F| / (rho g B L a), |F4| / (rho g B^2 L a), |F5|, |F6| / (rho g B L^2 a)", units="1")
    return out


#: Peak refinement of paper C's figure curves (:func:`seaload.grids.resolve_peaks` on lambda / L, one grid for
#: the methods of a draught, so that the short-term integrals see every method on the same frequencies): up
#: to 6 times the initial points.
PAPER_C_REFINEMENT = {"max_points_factor": 6, "max_rounds": 16, "min_spacing": 1e-10}


def _figure_curve(study, var, sel, beta):
    """The curves of one panel of :data:`FIGURES` (heading nearest ``beta``; the motions of one strip split)."""
    da = study[var].sel(sel).isel(wave_direction=int(np.argmin(abs(study.beta.values - beta))))
    if var == "motion":
        da = da.sel({"method": [m for m in da.method.values if m in ("strip_exact", "morison", "3d")]})
    return da


def figure_curves(draught):
    """``curves(ds)`` for :func:`seaload.grids.resolve_peaks`: the curves of :data:`FIGURES` of ``draught``
    (those whose heading the study has)."""
    def curves(ds):
        return [_figure_curve(ds, var, sel, beta).rename(fig.replace("-", "_"))
                for fig, _, var, sel, beta, _ in FIGURES[draught] if np.any(abs(ds.beta.values - beta) < 1e-9)]

    return curves


def _resolved_on_wavelength(solve, lambda_over_L, curves=None):
    """:func:`seaload.grids.resolve_peaks` of ``solve(lambda_over_L) -> dataset on omega`` on the lambda / L grid
    (:data:`PAPER_C_REFINEMENT`), back on ascending omega."""
    r0 = np.sort(np.asarray(lambda_over_L, float))
    ds = resolve_peaks(lambda r: solve(r).swap_dims({"omega": "wavelength_over_L"}), r0, dim="wavelength_over_L",
                       curves=curves, max_points=PAPER_C_REFINEMENT["max_points_factor"] * r0.size,
                       max_rounds=PAPER_C_REFINEMENT["max_rounds"], min_spacing=PAPER_C_REFINEMENT["min_spacing"])
    return ds.swap_dims({"wavelength_over_L": "omega"}).sortby("omega")


def gva4000_study(draught, lambda_over_L, headings_deg, *, methods=("strip", "morison"),
                  diffraction=("exact", "even", "integrand"), wave_height=None, panel_size=None, n_stations=20,
                  water_depth=np.inf, resolve=False):
    """RAOs and centreline loads of GVA 4000 at one draught, paper C's headings, on a lambda/L grid.

    Parameters
    ----------
    draught : {"operational", "transit"}
        20.5 m (C-T1) or 7.2 m (C-T3): ``structure("gva4000_<draught>")``.
    lambda_over_L : array_like
        Wavelengths over L = 80.6 m (the pontoon length).
    headings_deg : sequence of float
        Paper C headings beta, deg (0 head seas, 90 beam seas).
    methods, diffraction, wave_height, panel_size, n_stations, water_depth
        As :func:`seaload.structures.compare.centreline_loads` (``wave_height``: the
        regular-wave height of the Morison drag linearisation, m).
    resolve : bool, default False
        Refine the lambda / L grid from ``lambda_over_L`` until every peak of the curves of
        :data:`FIGURES` is resolved (:func:`figure_curves`, :data:`PAPER_C_REFINEMENT`);
        ``attrs["grid_refinement"]`` records it.

    Returns
    -------
    xarray.Dataset
        :func:`compare.centreline_loads` (``internal_load``, ``RAO`` on method, omega,
        wave_direction, ...) plus :func:`paper_c_coefficients`, and the coordinate
        ``beta`` (paper heading, deg) on ``wave_direction``.
    """
    if resolve:
        kw = dict(methods=methods, diffraction=diffraction, wave_height=wave_height, panel_size=panel_size,
                  n_stations=n_stations, water_depth=water_depth)
        return _resolved_on_wavelength(lambda r: gva4000_study(draught, r, headings_deg, **kw), lambda_over_L,
                                       figure_curves(draught))
    s = build_structure(f"gva4000_{draught}")
    omega = omega_for_wavelength_ratio(lambda_over_L, s.reference_length, water_depth, s.g)
    headings = np.asarray(headings_deg, float)
    beta = heading_to_wave_direction(headings, "C")
    from ...morison.model import MorisonValidityWarning

    # Expected, so silenced (and recorded in attrs): paper C shows Morison down to lambda/L = 0.4 although
    # lambda < 5 D there; the Morison drag damping differs per heading (compare logs it); Capytaine's
    # mesh-resolution warning for the short waves of coarse (ci) meshes.
    with warnings.catch_warnings(), quiet_loggers(compare.__name__, "capytaine"):
        warnings.simplefilter("ignore", MorisonValidityWarning)
        ds = compare.centreline_loads(s, omega, beta, methods=methods, diffraction=diffraction,
                                      water_depth=water_depth, panel_size=panel_size, n_stations=n_stations,
                                      wave_height=wave_height)
    ds = xr.merge([ds, paper_c_coefficients(ds, s)], combine_attrs="override")
    ds = ds.assign_coords(beta=("wave_direction", headings, {"long_name": "paper C heading (0 = head seas)",
                                                            "units": "deg"}))
    if "3d" in methods:
        ds.attrs["panel_size"] = float(panel_size) if panel_size is not None else s.reference_length / 20
    if "morison" in methods:
        largest = max(max(e.dims) for e in s.morison_elements())
        ds.attrs["morison_validity"] = (f"Morison outside paper B's lambda > 5 D for lambda/L < "
                                        f"{5 * largest / s.reference_length:.2f} (D = {largest:g} m)")
    return ds


def short_term_study(ds, structure, t1_values, *, hs=1.0, heading_deg=45.0, loads=("Fx", "My", "Mz")):
    """Significant centreline loads in long-crested ISSC seas against T1 (paper C Figs. 6, 10, 11).

    Parameters
    ----------
    ds : xarray.Dataset
        :func:`gva4000_study` output with the heading ``heading_deg``.
    structure : Structure
    t1_values : array_like
        Mean periods T1 of the ISSC spectrum, s.
    hs : float, default 1
        Significant wave height, m (R_s / H_s does not depend on it for linear transfer functions; the
        Morison drag was linearised at the regular-wave height of ``ds``).
    heading_deg : float
        Paper C heading beta, deg.
    loads : sequence of str

    Returns
    -------
    xarray.Dataset
        ``significant`` R_s (N, N m) and ``significant_coefficient`` R_s / (rho g B^p L^q H_s) on
        (t1, method, load); coordinate ``wave_variance_fraction`` (t1).
    """
    rao = ds.internal_load.sel(wave_direction=ds.wave_direction[np.argmin(abs(ds.beta.values - heading_deg))],
                               load=list(loads)).reset_coords(drop=True)
    curve = significant_response_curve(rao.assign_attrs(units="N/m"), hs, t1_values)
    b, length = _breadth(structure), structure.reference_length
    scale = xr.DataArray([structure.rho * structure.g * b**_LOAD_SCALES[n][0] * length**_LOAD_SCALES[n][1]
                          for n in loads], dims="load", coords={"load": list(loads)})
    out = xr.Dataset({"significant": curve.assign_attrs(units="N or N m", long_name="significant response 4 sigma"),
                      "significant_coefficient": (curve / (scale * hs)).assign_attrs(
                          units="1", long_name="R_s / (rho g B L H_s), F5, F6: / (rho g B L^2 H_s)")})
    out.attrs.update(heading_deg=float(heading_deg), hs=float(hs), sea="long-crested ISSC")
    return out


#: Return periods of the long-term study, years.
LONG_TERM_RETURN_PERIODS = (20.0, 100.0)


def long_term_study(ds, *, methods, scatter=None, model=None, return_periods_years=LONG_TERM_RETURN_PERIODS,
                    fractile=0.9, n_levels=121):
    """Long-term design values of the centreline loads of a :func:`gva4000_study` (beyond paper C).

    Two routes to the load met once in a return period, on the same transfer functions
    (:mod:`seaload.statistics`):

    * **full long-term**: Rayleigh maxima in every cell of the scatter diagram (ISSC spectrum of its Hs, Tz),
      weighted by its probability and its number of response cycles, headings equally likely among the
      study's (long-crested seas); the level of per-cycle exceedance 1 / N over the return period;
    * **environmental contour** (IFORM, DNV-RP-C205 §3.6): the largest ``fractile`` value of the 3-h maximum
      over the (Hs, Tz) contour of the return period and over the study's headings (the worst heading: the
      joint model has no direction).

    Parameters
    ----------
    ds : xarray.Dataset
        :func:`gva4000_study` (``internal_load`` on method, omega, wave_direction, load; N/m, N m/m).
    methods : sequence of str
        Methods of ``ds`` to evaluate (e.g. ``("strip_exact", "3d")``).
    scatter : xarray.DataArray, optional
        Probabilities on (hs, tz); default :func:`seaload.statistics.north_atlantic_scatter`.
    model : seaload.statistics.HsTzModel, optional
        Joint model of the contour; default :data:`seaload.statistics.DNV_NORTH_ATLANTIC`.
    return_periods_years : sequence of float
    fractile : float, default 0.9
        Of the 3-h maximum in the contour's sea state.
    n_levels : int
        Points of the exceedance curves, from 0 to 1.3 times the longest return period's long-term level.

    Returns
    -------
    xarray.Dataset
        ``exceedance`` (method, load, level_fraction): long-term probability per cycle of exceeding
        ``level_fraction`` times ``long_term_level`` of the longest return period; ``long_term_level``,
        ``contour_level`` (method, load, return_period; N, N m), ``contour_over_long_term``, the contour's worst
        ``worst_hs``, ``worst_tz``, ``worst_heading`` (paper C's beta, deg) and ``cycles``.
    """
    from ... import statistics as st

    scatter = st.north_atlantic_scatter() if scatter is None else st.check_scatter(scatter)
    model = st.DNV_NORTH_ATLANTIC if model is None else model
    periods = [float(t) for t in return_periods_years]
    if not periods or min(periods) <= 0:
        raise ValueError(f"return_periods_years must be positive, got {return_periods_years!r}")
    fractions = np.linspace(0.0, 1.3, int(n_levels))
    contours = {t: st.environmental_contour(model, t) for t in periods}
    parts = []
    for m in methods:
        rao = ds.internal_load.sel({"method": m}).dropna("omega", how="all").dropna("wave_direction", how="all")
        if rao.sizes["omega"] < 3 or rao.sizes["wave_direction"] < 1:
            raise ValueError(f"method {m!r} has loads at fewer than 3 frequencies")
        directions = rao.wave_direction.values
        heads = xr.DataArray(np.full(directions.size, 1.0 / directions.size), dims="heading",
                             coords={"heading": directions})
        probability = scatter * heads
        s = st.sea_state_statistics(rao, scatter["hs"], scatter["tz"], heading_probability=heads)
        levels = xr.concat([st.return_level(s["sigma"], s["response_period"], probability, t) for t in periods],
                           dim="return_period")
        top = levels["level"].isel(return_period=int(np.argmax(periods)))
        curves = xr.concat([st.long_term_exceedance(s["sigma"].sel(load=load), s["response_period"].sel(load=load),
                                                    probability, fractions * max(float(top.sel(load=load)), 1e-300))
                            .assign_coords(level_fraction=("level", fractions)).swap_dims(level="level_fraction")
                            .drop_vars("level") for load in rao["load"].values], dim="load")
        worst = []
        for t in periods:
            ext = st.contour_extremes(rao, contours[t], fractile=fractile)["extreme"]
            flat = ext.stack(state=("angle", "wave_direction"))
            at = flat.fillna(-np.inf).argmax("state")
            hs_tz = contours[t][["hs", "tz"]].broadcast_like(ext).stack(state=("angle", "wave_direction"))
            worst.append(xr.Dataset({
                "contour_level": flat.max("state"),
                "worst_hs": hs_tz["hs"].isel(state=at), "worst_tz": hs_tz["tz"].isel(state=at),
                "worst_heading": xr.DataArray(flat["wave_direction"].values[at.values], dims="load",
                                              coords={"load": rao["load"].values}),
            }).drop_vars(["state", "angle", "wave_direction"], errors="ignore"))
        worst = xr.concat(worst, dim="return_period")
        parts.append(xr.Dataset({"exceedance": curves, "long_term_level": levels["level"], "cycles": levels["cycles"],
                                 **worst.data_vars}))
    out = xr.concat(parts, dim="model").assign_coords(model=list(methods), return_period=periods)
    out["worst_heading"] = xr.apply_ufunc(
        lambda w: wave_direction_to_heading(w, "C"), out["worst_heading"])
    out["contour_over_long_term"] = out["contour_level"] / out["long_term_level"]
    units = ds.internal_load.attrs.get("units", "")
    attrs = {
        "exceedance": {"long_name": "Long-term probability of exceeding level_fraction x the longest return period's "
                                    "level, per response cycle", "units": "1"},
        "long_term_level": {"long_name": "Long-term load of the return period (full long-term method)",
                            "units": "N (forces), N m (moments)"},
        "contour_level": {"long_name": f"{fractile:g} fractile of the 3-h maximum, worst sea state of the IFORM "
                                       "contour and worst heading", "units": "N (forces), N m (moments)"},
        "contour_over_long_term": {"long_name": "Contour level / long-term level", "units": "1"},
        "cycles": {"long_name": "Response cycles in the return period", "units": "1"},
        "worst_hs": {"long_name": "Hs of the contour's worst sea state", "units": "m"},
        "worst_tz": {"long_name": "Tz of the contour's worst sea state", "units": "s"},
        "worst_heading": {"long_name": "Paper C heading beta of the contour's worst sea state", "units": "deg"},
        "level_fraction": {"long_name": "Load / long-term load of the longest return period", "units": "1"},
        "return_period": {"long_name": "Return period", "units": "year"},
        "model": {"long_name": "Method", "units": "1"},
    }
    for name, a in attrs.items():
        out[name].attrs = a
    out.attrs["load_units_of_the_transfer_functions"] = units
    return finalize_dataset(out, method="long-term (scatter diagram, Rayleigh maxima) and IFORM contour", parameters={
        "methods": list(methods), "scatter": scatter.attrs.get("source", "given"), "model": model.params(),
        "return_periods_years": periods, "fractile": float(fractile), "n_levels": int(n_levels),
        "study": json.loads(ds.attrs["parameters"]) if "parameters" in ds.attrs else None})


def long_term_figure(lt, *, loads=("Fy", "Fz", "Mx", "Mz")):
    """Long-term exceedance curves of :func:`long_term_study`, one panel per load, one line per method.

    Each panel: log10 of the probability of exceedance per cycle against the load (MN or MN m), the
    long-term levels of the return periods (open circles on the curves) and the contour levels (filled
    squares, at the same exceedance: to the right of a circle, the contour is conservative).
    """
    from ... import plotting

    loads = [n for n in loads if n in lt["load"].values]
    fig, axes = plotting.figure(1, len(loads), width=3.1 * len(loads), height=3.2, squeeze=False)
    axes = axes.ravel()
    for ax, load in zip(axes, loads):
        scale = 1e6
        unit = "MN m" if load.startswith("M") else "MN"
        for m in lt["model"].values:
            style = {k: v for k, v in CURVE_STYLES.get(str(m), {}).items() if k not in ("label", "linestyle", "marker")}
            label = CURVE_STYLES.get(str(m), {}).get("label", str(m))
            sel = lt.sel(model=m, load=load)
            top = float(sel["long_term_level"].max())
            x = sel["level_fraction"].values * top / scale
            q = sel["exceedance"].values
            ok = q > 0
            ax.plot(x[ok], np.log10(q[ok]), label=label, linestyle="-" if m != "3d" else "--", **style)
            for t in sel["return_period"].values:
                q_t = float(sel["cycles"].sel(return_period=t)) ** -1
                ax.plot(float(sel["long_term_level"].sel(return_period=t)) / scale, np.log10(q_t), "o", mfc="none",
                        label="long-term level (20, 100 years)", **{k: v for k, v in style.items() if k == "color"})
                ax.plot(float(sel["contour_level"].sel(return_period=t)) / scale, np.log10(q_t), "s",
                        label="IFORM contour, 90 % of the 3-h maximum", **{k: v for k, v in style.items() if k == "color"})
        ax.set_title(f"{PAPER_C_NAMES[load]} ({load}), North Atlantic", fontsize=9)
        ax.set_xlabel(f"{PAPER_C_NAMES[load]} [{unit}]")
        ax.set_ylabel("log10 P(exceedance) per cycle")
        ax.set_ylim(bottom=-10, top=0)
    plotting.shared_legend(fig, axes)
    return fig, axes


def section_split_study(draught, lambda_over_L, *, n_panels=40, water_depth=np.inf, resolve=False):
    """Per-pontoon diffraction force of the GVA 4000 twin section in beam seas by each split (C eqs. 13-20).

    Parameters
    ----------
    draught : {"operational", "transit"}
    lambda_over_L : array_like
        Wavelengths over L = 80.6 m.
    n_panels : int
        2D panels per pontoon.
    water_depth : float
        m.
    resolve : bool, default False
        Refine the lambda / L grid from ``lambda_over_L`` until every peak of every curve is resolved
        (:func:`seaload.grids.resolve_peaks`, :data:`PAPER_C_REFINEMENT`; 2D solves are cheap).

    Returns
    -------
    xarray.Dataset
        ``diffraction_force_per_hull`` (split, omega, hull, influenced_dof), ``direct_diffraction_force``
        (omega, hull, influenced_dof; the pressure integrated over each hull), ``Froude_Krylov_force``,
        ``diffraction_force`` (the section's Haskind total), per unit length and wave amplitude (N/m per m,
        N m/m per m), waves travelling towards +y (wave_direction = pi/2: the starboard hull is the weather
        hull); ``split_coefficient`` on (distribution, omega, hull) = |sway force| / (rho g B a) per unit
        length for each split and ``"direct"``.
    """
    if resolve:
        return _resolved_on_wavelength(lambda r: section_split_study(draught, r, n_panels=n_panels,
                                                                     water_depth=water_depth), lambda_over_L)
    s = build_structure(f"gva4000_{draught}")
    section = s.section(n_panels=n_panels)
    omega = omega_for_wavelength_ratio(lambda_over_L, s.reference_length, water_depth, s.g)
    rows = [diffraction_split(section, w, np.pi / 2, water_depth=water_depth, rho=s.rho, g=s.g) for w in omega]
    dofs = ["Sway", "Heave", "Roll"]
    hull_dims = ("omega", "hull", "influenced_dof")
    k = np.atleast_1d(wavenumber(omega, water_depth, s.g))
    ds = xr.Dataset(
        {"diffraction_force_per_hull": (("split",) + hull_dims,
                                        np.stack([r["diffraction_force_per_hull"] for r in rows], axis=1)),
         "direct_diffraction_force": (hull_dims, np.stack([r["direct_diffraction_force_per_hull"] for r in rows])),
         "Froude_Krylov_force": (hull_dims, np.stack([r["Froude_Krylov_force"] for r in rows])),
         "diffraction_force": (("omega", "influenced_dof"), np.stack([r["diffraction_force"] for r in rows]))},
        coords={"split": list(SPLITS), "omega": omega, "hull": list(HULLS), "influenced_dof": dofs,
                "wavenumber": ("omega", k), "wavelength_over_L": ("omega", 2 * np.pi / k / s.reference_length),
                "wave_direction": np.pi / 2},
    )
    norm = s.rho * s.g * _breadth(s)
    sway = xr.concat([abs(ds.diffraction_force_per_hull.sel(influenced_dof="Sway")),
                      abs(ds.direct_diffraction_force.sel(influenced_dof="Sway")).expand_dims(split=["direct"])],
                     dim="split").rename(split="distribution") / norm
    ds["split_coefficient"] = sway.assign_attrs(long_name="|sway diffraction force per hull| / (rho g B a)",
                                                units="1")
    ds["wavelength_over_L"].attrs = {"long_name": "lambda / L (L = 80.6 m)", "units": "1"}
    ds.attrs.update(structure=s.name, n_panels=int(n_panels))
    return finalize_dataset(ds, method="2D panel method, diffraction splits (seaload.sections.split)",
                            parameters={"draught": draught, "n_panels": int(n_panels), "water_depth": water_depth})


def combine_paper_c(draughts, section=None, short_term=None):
    """One dataset for disk: the draught studies on a ``case`` dimension, the 2D and short-term parts merged.

    Parameters
    ----------
    draughts : dict
        ``{"operational": gva4000_study(...), "transit": ...}``, stacked with
        :func:`seaload.io.stack_cases` (outer join on omega, method, wave_direction).
    section : xarray.Dataset, optional
        :func:`section_split_study`; its variables get the prefix ``section_`` and its frequency
        dimension is renamed ``omega_2d`` (its own grid).
    short_term : xarray.Dataset, optional
        :func:`short_term_study`; variables prefixed ``short_term_``.
    """
    out = stack_cases(draughts)
    parts = [out]
    if section is not None:
        sec = section.drop_attrs(deep=False).rename(omega="omega_2d", wavenumber="wavenumber_2d",
                                                    wavelength_over_L="wavelength_over_L_2d",
                                                    wave_direction="wave_direction_2d")
        parts.append(sec.rename({v: f"section_{v}" for v in sec.data_vars}))
    if short_term is not None:
        st = short_term.drop_attrs(deep=False)
        parts.append(st.rename({v: f"short_term_{v}" for v in st.data_vars}))
    merged = xr.merge(parts, join="outer", compat="no_conflicts", combine_attrs="override")
    if short_term is not None:
        merged.attrs.update(short_term_heading_deg=short_term.attrs["heading_deg"], short_term_hs=short_term.attrs["hs"])
    named = {**draughts, **({"section": section} if section is not None else {}),
             **({"short_term": short_term} if short_term is not None else {})}
    parameters, method = combined_provenance(named)
    return finalize_dataset(merged, parameters=parameters, method=method)


def _style(name):
    style = dict(CURVE_STYLES.get(str(name), {"label": str(name)}))
    return style


def eq11_inertia_coefficient(structure):
    """C_m of paper B's eq. 11 for the pontoon section in sway (DNV rectangle, :mod:`seaload.morison.coefficients`).

    Submerged pontoon: the b x h rectangle; surface-piercing (transit): the section mirrored about the
    water surface, b x 2 T (paper B §2.4: "the cross-section mirrored about the water surface").
    """
    from ...morison.coefficients import rectangle_inertia_coefficient

    height = structure.pontoon_height if structure.pontoons_submerged else 2.0 * structure.draft
    return rectangle_inertia_coefficient(height, structure.pontoon_beam)


def eq11_ratio(study, draught, methods, lambda_over_L=4.0):
    """|F2| / |B eq. 11| in beam seas at the grid wave nearest ``lambda_over_L``, per method.

    lambda/L = 4 (k p / 2 = 0.50) is a long wave for eq. 11 yet below the operational heave/roll
    resonances (lambda/L > 8), where the motions rather than the wave forces set F2.
    """
    s = build_structure(f"gva4000_{draught}")
    lam = study.wavelength_over_L.values
    w = study.omega.values[int(np.nanargmin(abs(np.log(lam / lambda_over_L))))]
    q = abs(compare.split_force_eq11(s, [w], cm=eq11_inertia_coefficient(s))[0])
    f2 = study.internal_load.sel(load="Fy", omega=w).isel(wave_direction=int(np.argmin(abs(study.beta.values - 90))))
    return {m: float(abs(f2.sel({"method": m})) / q) for m in methods}


def key_numbers(operational, transit):
    """The checked numbers of the notebook (paper C's validation hooks, CASES.md C.6).

    Returns
    -------
    dict
        ``sway_peak`` {method: lambda/L of the transit sway maximum in 0.4-1.0}; ``split_ratio``
        {"even", "integrand", "3d": |F2 improved strip| / |F2 other| at the grid point nearest the improved
        strip's sway peak}; ``heave_agreement`` max | |x3 Morison| / |x3 strip| - 1 | over 1 <= lambda/L <= 6,
        operational head seas (away from the heave resonance near lambda/L = 10); ``eq11_operational``,
        ``eq11_transit`` {method: |F2| / |B eq. 11|} at lambda/L = 4 (:func:`eq11_ratio`).
    """
    beam = int(np.argmin(abs(transit.beta.values - 90)))
    sway = transit.motion.sel(radiating_dof="Sway").isel(wave_direction=beam)
    peaks = {m: compare.peak_wavelength_ratio(sway.sel({"method": m}), 0.4, 1.0)
             for m in ("strip_exact", "3d") if m in transit.method.values}
    near = int(np.argmin(abs(np.log(transit.wavelength_over_L.values / peaks["strip_exact"]))))
    f2 = transit.load_coefficient.sel(load="Fy").isel(wave_direction=beam, omega=near)
    ratio = {m.replace("strip_", ""): float(f2.sel({"method": "strip_exact"}) / f2.sel({"method": m}))
             for m in ("strip_even", "strip_integrand", "3d") if m in transit.method.values}
    head = int(np.argmin(abs(operational.beta.values)))
    heave = operational.motion.sel(radiating_dof="Heave").isel(wave_direction=head)
    band = (operational.wavelength_over_L >= 1.0) & (operational.wavelength_over_L <= 6.0)
    agree = abs(heave.sel({"method": "morison"}) / heave.sel({"method": "strip_exact"}) - 1).where(band)
    return {"sway_peak": peaks, "split_ratio": ratio,
            "split_ratio_lambda_over_L": float(transit.wavelength_over_L.values[near]),
            "heave_agreement": float(agree.max()),
            "eq11_operational": eq11_ratio(operational, "operational", ("strip_exact", "morison")),
            "eq11_transit": eq11_ratio(transit, "transit", ("strip_exact", "3d"))}


#: (figure, title, variable, selector, heading beta deg, y label) of the two draughts' figures (CASES.md C.4)
FIGURES = {
    "operational": [
        ("C-F3", "surge, β = 0°", "motion", {"radiating_dof": "Surge"}, 0.0, "x1 / a"),
        ("C-F4", "heave, β = 0°", "motion", {"radiating_dof": "Heave"}, 0.0, "x3 / a"),
        ("C-F5", "pitch, β = 0°", "motion", {"radiating_dof": "Pitch"}, 0.0, "x5 / (k a)"),
        ("C-F7", "split force F2, β = 90°", "load_coefficient", {"load": "Fy"}, 90.0, "F2 / (ρ g B L a)"),
        ("C-F8", "vertical shear F3, β = 90°", "load_coefficient", {"load": "Fz"}, 90.0, "F3 / (ρ g B L a)"),
        ("C-F9", "splitting moment F4, β = 90°", "load_coefficient", {"load": "Mx"}, 90.0, "F4 / (ρ g B² L a)"),
    ],
    "transit": [
        ("C-F12", "sway, β = 90°", "motion", {"radiating_dof": "Sway"}, 90.0, "x2 / a"),
        ("C-F13", "heave, β = 90°", "motion", {"radiating_dof": "Heave"}, 90.0, "x3 / a"),
        ("C-F14", "pitch, β = 0°", "motion", {"radiating_dof": "Pitch"}, 0.0, "x5 / (k a)"),
        ("C-F15", "split force F2, β = 90°", "load_coefficient", {"load": "Fy"}, 90.0, "F2 / (ρ g B L a)"),
        ("C-F16", "vertical shear F3, β = 90°", "load_coefficient", {"load": "Fz"}, 90.0, "F3 / (ρ g B L a)"),
        ("C-F17", "splitting moment F4, β = 90°", "load_coefficient", {"load": "Mx"}, 90.0, "F4 / (ρ g B² L a)"),
    ],
}


def study_panels(study, draught):
    """Panels (title, DataArray, ylabel) of :data:`FIGURES` for :func:`panel_figure`.

    Motion panels show one strip curve (the RAOs do not depend on the diffraction split).
    """
    panels = []
    for fig, title, var, sel, beta, ylabel in FIGURES[draught]:
        panels.append((f"{fig}: {title}", _figure_curve(study, var, sel, beta), ylabel))
    return panels


def short_term_panels(short):
    """Panels of C-F6, F10, F11 (significant F1, F5, F6 against T1)."""
    beta = short.attrs["heading_deg"]
    names = {"Fx": ("C-F6", "F1s / (ρ g B L Hs)"), "My": ("C-F10", "F5s / (ρ g B L² Hs)"),
             "Mz": ("C-F11", "F6s / (ρ g B L² Hs)")}
    return [(f"{names[n][0]}: {PAPER_C_NAMES[n]}, β = {beta:g}°, ISSC", short.significant_coefficient.sel(load=n),
             names[n][1]) for n in short["load"].values if n in names]


def section_panels(section):
    """Panels of the 2D illustration: |sway diffraction force| on the lee (port) and weather (starboard) pontoon."""
    return [(f"2D, beam seas: {side} pontoon", section.split_coefficient.sel(hull=hull), "|f2,D| / (ρ g B a)")
            for hull, side in (("port", "lee (port)"), ("starboard", "weather (starboard)"))]


def panel_figure(panels, *, ncols=3, xlabel="λ / L (L = 80.6 m)", xscale="log",
                 ylim_from=("strip_exact", "morison", "opposed", "direct", None)):
    """A grid of curves, one panel per (title, DataArray, ylabel), one line per ``method``/``split`` value.

    Parameters
    ----------
    panels : list of (str, xarray.DataArray, str)
        Each DataArray is real, on ``omega`` (abscissa ``wavelength_over_L``) or ``t1`` (abscissa T1),
        optionally with a ``method``, ``split`` or ``distribution`` dimension drawn with :data:`CURVE_STYLES`.
    ylim_from : sequence
        Curves that set the y range (0 to 1.6 x their maximum without spikes narrower than 0.5 % of the
        axis, :func:`seaload.plotting.robust_top`; all curves if none is present): the improved strip theory
        and Morison, so that the narrow spikes of paper B's integrand split (standing-wave and irregular
        frequencies), the strip sections' 2D gap modes and single 3D outliers are clipped, not scaled to.
    """
    from ... import plotting

    n = len(panels)
    ncols = min(ncols, n)
    nrows = int(np.ceil(n / ncols))
    fig, axes = plotting.figure(nrows, ncols, width=3.4 * ncols, height=2.7 * nrows, squeeze=False)
    axes = axes.ravel()
    for ax, (title, da, ylabel) in zip(axes, panels):
        along = "t1" if "t1" in da.dims else "omega"
        x = da["t1"].values if along == "t1" else da["wavelength_over_L"].values
        family = next((d for d in ("method", "split", "distribution") if d in da.dims), None)
        top = 0.0
        for value in (da[family].values if family else [None]):
            curve = np.asarray((da.sel({family: value}) if family else da).transpose(along).values)
            plotting.plot_finite(ax, x, curve, **_style(value))
            if (value in ylim_from or str(value) in ylim_from) and np.sum(np.isfinite(curve)) >= 2:
                # without the narrow spikes (2D gap modes of the strip sections, < 0.5 % of the axis) that a
                # peak-resolved grid samples to their full height (plotting.robust_top)
                top = max(top, plotting.robust_top(x, curve, log_x=along == "omega" and xscale == "log",
                                                   fraction=0.995))
        if top > 0:
            ax.set_ylim(0.0, 1.6 * top)
        if along == "omega":
            from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

            ax.set_xscale(xscale)
            lo, hi = np.nanmin(x), np.nanmax(x)
            ticks = [t for t in (0.2, 0.4, 1.0, 2.0, 4.0, 8.0 if hi < 12 else 13.5) if lo * 0.99 <= t <= hi * 1.01]
            ax.xaxis.set_major_locator(FixedLocator(ticks))
            ax.xaxis.set_major_formatter(ScalarFormatter())
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.set_xlabel(xlabel)
        else:
            ax.set_xlabel("T1 [s]")
        ax.set_title(title, fontsize=9)
        ax.set_ylabel(ylabel)
    for ax in axes[n:]:
        ax.set_visible(False)
    plotting.shared_legend(fig, axes)
    return fig, axes
