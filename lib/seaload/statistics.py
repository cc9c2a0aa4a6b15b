"""Long-term response statistics: scatter diagrams, long-term exceedance, return levels, IFORM contours.

The short-term statistics of one sea state (Gaussian, narrow band: Rayleigh amplitudes) come from
:func:`seaload.spectra.response_statistics`; this module combines them over the sea states of a site.

Conventions: significant wave height ``hs`` (m), zero-up-crossing period ``tz`` (s) of the waves; the
response period is the mean zero-up-crossing period ``2 pi sqrt(m0/m2)`` of the *response* spectrum (s);
probabilities are per sea state (a scatter diagram sums to 1); exceedance probabilities of
:func:`long_term_exceedance` are *per response cycle*; ``wave_direction`` and headings are directions of
propagation, rad (as in :mod:`seaload.spectra`).

Long-term method (all sea states, [1]_ §6, [2]_ §3.7):
``Q(x) = sum_i p_i nu_i exp(-x^2 / (2 sigma_i^2)) / sum_i p_i nu_i`` with ``nu_i = 1/Tz_i`` the response
up-crossing rate of sea state i: a response cycle drawn at random from the long term is in sea state i
with probability ``p_i nu_i / sum p nu``.

Environmental contour (IFORM, [3]_, [2]_ §3.7.2): the DNV joint model of ``hs`` (three-parameter Weibull)
and ``tz`` given ``hs`` (lognormal, [2]_ §3.6.3), mapped to independent standard normals by the
Rosenblatt transform; the contour of a return period is the circle ``|u| = beta`` with
``Phi(-beta) = (sea-state duration) / (return period)``.

References
----------
.. [1] Faltinsen, O.M. (1990), "Sea loads on ships and offshore structures", Cambridge University Press,
   ch. 2 (short- and long-term statistics).
.. [2] DNV-RP-C205 (2010, 2021), "Environmental conditions and environmental loads": §3.5 (spectra),
   §3.6.3 (joint Hs-Tz model), §3.7 (long-term statistics, environmental contours), Appendix C
   (Table C-2: North Atlantic scatter diagram).
.. [3] Winterstein, S.R., Ude, T.C., Cornell, C.A., Bjerager, P. & Haver, S. (1993), "Environmental
   parameters for extreme response: inverse FORM with omission factors", ICOSSAR 93, Innsbruck.
.. [4] IACS Recommendation No. 34 (Rev. 1, 2001, Corr. 2001), "Standard wave data" (the North Atlantic
   scatter diagram, areas 8, 9, 15 and 16 of Global Wave Statistics, by 100 000 observations).
.. [5] Rosenblatt, M. (1952), "Remarks on a multivariate transformation", Ann. Math. Stat. 23, 470-472.
"""

from dataclasses import asdict, dataclass

import numpy as np
import xarray as xr
from scipy import optimize
from scipy.special import ndtr, ndtri

from .spectra import issc_spectrum, response_statistics

__all__ = [
    "SEA_STATE_DURATION_S",
    "SECONDS_PER_YEAR",
    "scatter_diagram",
    "check_scatter",
    "north_atlantic_scatter",
    "north_atlantic_dataset",
    "sea_state_statistics",
    "long_term_exceedance",
    "level_at_exceedance",
    "return_level",
    "HsTzModel",
    "DNV_NORTH_ATLANTIC",
    "fit_hs_tz_model",
    "reliability_index",
    "environmental_contour",
    "short_term_extreme",
    "contour_extremes",
]

#: Duration of a stationary sea state, s (3 h: the usual reference duration of scatter diagrams).
SEA_STATE_DURATION_S = 3 * 3600.0
#: Seconds in a year of 365.25 days.
SECONDS_PER_YEAR = 365.25 * 24 * 3600.0
#: Sum of probabilities accepted as 1 (a scatter diagram normalised by :func:`scatter_diagram`).
_SUM_TOLERANCE = 1e-9


# ------------------------------------------------------------------------ scatter diagrams


def _period_dim(da):
    periods = [d for d in ("tz", "tp") if d in da.dims]
    if "hs" not in da.dims or len(periods) != 1:
        raise ValueError(f"a scatter diagram has dims ('hs', 'tz') or ('hs', 'tp'), got {da.dims}")
    return periods[0]


def scatter_diagram(values, hs, tz=None, *, tp=None, source=None):
    """A wave scatter diagram: probabilities of sea states on (``hs``, ``tz``) (or ``tp``), summing to 1.

    Parameters
    ----------
    values : array_like, shape (n_hs, n_period)
        Occurrences (counts, or probabilities) of each (Hs, period) class, finite and >= 0, not all 0;
        normalised here to sum to 1.
    hs : array_like
        Class centres of the significant wave height, m, > 0, strictly increasing.
    tz, tp : array_like, keyword ``tp``
        Class centres of the zero-up-crossing period Tz (or, exclusively, the peak period Tp), s, > 0,
        strictly increasing.
    source : str, optional
        Provenance, stored in ``attrs["source"]``.

    Returns
    -------
    xarray.DataArray
        ``probability`` on (``hs``, ``tz`` or ``tp``); ``attrs["total_occurrences"]`` is the sum of
        ``values`` before normalisation.
    """
    if (tz is None) == (tp is None):
        raise ValueError("give exactly one of tz (zero-up-crossing periods) or tp (peak periods)")
    name, period = ("tz", tz) if tz is not None else ("tp", tp)
    coords = {}
    for key, c, unit in (("hs", hs, "m"), (name, period, "s")):
        c = np.asarray(c, dtype=float)
        if c.ndim != 1 or c.size == 0 or np.any(~np.isfinite(c)) or np.any(c <= 0) or np.any(np.diff(c) <= 0):
            raise ValueError(f"{key} must be a strictly increasing 1-D array of finite values > 0 ({unit})")
        coords[key] = c
    try:
        v = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("scatter values must be real numbers") from None
    if v.shape != (coords["hs"].size, coords[name].size):
        raise ValueError(f"scatter values must have shape {(coords['hs'].size, coords[name].size)} (hs, {name}), "
                         f"got {v.shape}")
    if np.any(~np.isfinite(v)) or np.any(v < 0):
        raise ValueError("scatter values must be finite and >= 0")
    total = float(v.sum())
    if not total > 0:
        raise ValueError("scatter values are all zero")
    da = xr.DataArray(v / total, dims=("hs", name), coords=coords, name="probability")
    da["hs"].attrs.update(units="m", long_name="significant wave height Hs (class centre)")
    da[name].attrs.update(units="s", long_name=("zero-up-crossing" if name == "tz" else "peak") + " period (class centre)")
    da.attrs.update(units="1", long_name="probability of the sea state", total_occurrences=total)
    if source is not None:
        da.attrs["source"] = str(source)
    return da


def check_scatter(scatter):
    """Validate a scatter diagram (from :func:`scatter_diagram`) and return it.

    Raises ``ValueError`` unless ``scatter`` is a DataArray on (``hs``, ``tz``/``tp``) with finite
    probabilities >= 0 summing to 1 within 1e-9 (normalise counts with :func:`scatter_diagram`).
    """
    if not isinstance(scatter, xr.DataArray):
        raise ValueError("a scatter diagram is an xarray.DataArray (see seaload.statistics.scatter_diagram)")
    _period_dim(scatter)
    v = scatter.values
    if np.any(~np.isfinite(v)) or np.any(v < 0):
        raise ValueError("scatter probabilities must be finite and >= 0")
    if abs(float(v.sum()) - 1.0) > _SUM_TOLERANCE:
        raise ValueError(f"scatter probabilities sum to {float(v.sum())!r}, not 1: normalise with scatter_diagram()")
    return scatter


#: IACS Rec. No. 34 (Rev. 1, 2001) North Atlantic scatter diagram, occurrences per 100 000 sea states:
#: rows Hs = 0.5 ... 16.5 m, columns Tz = 1.5 ... 18.5 s (class centres, 1 m and 1 s classes) [4]_; the same
#: table is DNV-RP-C205 Table C-2 [2]_.
_NORTH_ATLANTIC_COUNTS = (
    (0.0, 0.0, 1.3, 133.7, 865.6, 1186.0, 634.2, 186.3, 36.9, 5.6, 0.7, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    (0.0, 0.0, 0.0, 29.3, 986.0, 4976.0, 7738.0, 5569.7, 2375.7, 703.5, 160.7, 30.5, 5.1, 0.8, 0.1, 0.0, 0.0, 0.0),
    (0.0, 0.0, 0.0, 2.2, 197.5, 2158.8, 6230.0, 7449.5, 4860.4, 2066.0, 644.5, 160.2, 33.7, 6.3, 1.1, 0.2, 0.0, 0.0),
    (0.0, 0.0, 0.0, 0.2, 34.9, 695.5, 3226.5, 5675.0, 5099.1, 2838.0, 1114.1, 337.7, 84.3, 18.2, 3.5, 0.6, 0.1, 0.0),
    (0.0, 0.0, 0.0, 0.0, 6.0, 196.1, 1354.3, 3288.5, 3857.5, 2685.5, 1275.2, 455.1, 130.9, 31.9, 6.9, 1.3, 0.2, 0.0),
    (0.0, 0.0, 0.0, 0.0, 1.0, 51.0, 498.4, 1602.9, 2372.7, 2008.3, 1126.0, 463.6, 150.9, 41.0, 9.7, 2.1, 0.4, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.2, 12.6, 167.0, 690.3, 1257.9, 1268.6, 825.9, 386.8, 140.8, 42.2, 10.9, 2.5, 0.5, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.0, 3.0, 52.1, 270.1, 594.4, 703.2, 524.9, 276.7, 111.7, 36.7, 10.2, 2.5, 0.6, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.7, 15.4, 97.9, 255.9, 350.6, 296.9, 174.6, 77.6, 27.7, 8.4, 2.2, 0.5, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.2, 4.3, 33.2, 101.9, 159.9, 152.2, 99.2, 48.3, 18.7, 6.1, 1.7, 0.4, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.2, 10.7, 37.9, 67.5, 71.7, 51.5, 27.3, 11.4, 4.0, 1.2, 0.3, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3, 3.3, 13.3, 26.6, 31.4, 24.7, 14.2, 6.4, 2.4, 0.7, 0.2, 0.1),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 1.0, 4.4, 9.9, 12.8, 11.0, 6.8, 3.3, 1.3, 0.4, 0.1, 0.0),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3, 1.4, 3.5, 5.0, 4.6, 3.1, 1.6, 0.7, 0.2, 0.1, 0.0),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.4, 1.2, 1.8, 1.8, 1.3, 0.7, 0.3, 0.1, 0.0, 0.0),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.4, 0.6, 0.7, 0.5, 0.3, 0.1, 0.1, 0.0, 0.0),
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.2, 0.2, 0.2, 0.1, 0.1, 0.0, 0.0, 0.0),
)
#: The published row (Hs) and column (Tz) totals of the same table (integers; the cells are rounded to 0.1).
NORTH_ATLANTIC_ROW_TOTALS = (3050, 22575, 23810, 19128, 13289, 8328, 4806, 2586, 1309, 626, 285, 124, 51, 21, 8, 3, 1)
NORTH_ATLANTIC_COLUMN_TOTALS = (0, 0, 1, 165, 2091, 9280, 19922, 24879, 20870, 12898, 6245, 2479, 837, 247, 66, 16,
                                3, 1)
_NORTH_ATLANTIC_SOURCE = ("IACS Recommendation No. 34 'Standard wave data' (Rev. 1 2001, Corr. Nov. 2001), North "
                          "Atlantic scatter diagram (Global Wave Statistics areas 8, 9, 15, 16), occurrences per "
                          "100 000 sea states; identical to DNV-RP-C205 Appendix C Table C-2")


def north_atlantic_scatter():
    """The standard North Atlantic scatter diagram (IACS Rec. No. 34 = DNV-RP-C205 Table C-2), as probabilities.

    Returns
    -------
    xarray.DataArray
        ``probability`` on ``hs`` = 0.5 ... 16.5 m by ``tz`` = 1.5 ... 18.5 s (class centres), summing to 1;
        ``attrs["total_occurrences"]`` = 100 000 and ``attrs["source"]`` [4]_, [2]_.

    Notes
    -----
    Transcription check (tests/test_statistics.py): every row and column sum of the 0.1-rounded cells is
    within 0.5 of the published integer totals and the cells sum to 100 000.0.
    """
    return scatter_diagram(_NORTH_ATLANTIC_COUNTS, np.arange(0.5, 17.0, 1.0), np.arange(1.5, 19.0, 1.0),
                           source=_NORTH_ATLANTIC_SOURCE)


def north_atlantic_dataset():
    """The North Atlantic scatter diagram with its joint-model parameters, as written to
    ``data/north_atlantic_scatter.nc``.

    Variables: ``probability`` and ``occurrences`` (per 100 000) on (``hs``, ``tz``); the published
    ``row_total`` (``hs``) and ``column_total`` (``tz``); ``dnv_parameters`` (DNV's fit,
    :data:`DNV_NORTH_ATLANTIC`) and ``fitted_parameters`` (:func:`fit_hs_tz_model`) on ``parameter``.
    Finalised with :func:`seaload.io.finalize_dataset`; write it with :func:`seaload.io.save_dataset`.
    """
    from .io import finalize_dataset

    sc = north_atlantic_scatter()
    fitted = fit_hs_tz_model(sc)
    names = list(DNV_NORTH_ATLANTIC.params())
    ds = xr.Dataset(
        {"probability": sc,
         "occurrences": (("hs", "tz"), np.asarray(_NORTH_ATLANTIC_COUNTS),
                         {"units": "1", "long_name": "occurrences per 100 000 sea states"}),
         "row_total": ("hs", np.asarray(NORTH_ATLANTIC_ROW_TOTALS, dtype=float),
                       {"units": "1", "long_name": "published total of the Hs class (per 100 000)"}),
         "column_total": ("tz", np.asarray(NORTH_ATLANTIC_COLUMN_TOTALS, dtype=float),
                          {"units": "1", "long_name": "published total of the Tz class (per 100 000)"}),
         "dnv_parameters": ("parameter", [DNV_NORTH_ATLANTIC.params()[n] for n in names],
                            {"units": "alpha, gamma: m; others: 1 (ln Tz with Tz in s, Hs in m)",
                             "long_name": "DNV joint Hs-Tz model parameters of this diagram",
                             "source": DNV_NORTH_ATLANTIC.source}),
         "fitted_parameters": ("parameter", [fitted.params()[n] for n in names],
                               {"units": "alpha, gamma: m; others: 1 (ln Tz with Tz in s, Hs in m)",
                                "long_name": "joint Hs-Tz model parameters, seaload binned maximum-likelihood fit",
                                "source": "seaload.statistics.fit_hs_tz_model"})},
        coords={"parameter": names})
    ds["probability"].attrs.pop("total_occurrences", None)
    ds.attrs.update(source=_NORTH_ATLANTIC_SOURCE,
                    model="F(Hs) = 1 - exp(-((Hs - gamma)/alpha)^beta); ln Tz | Hs normal, mean a0 + a1 Hs^a2, "
                          "std b0 + b1 exp(b2 Hs) (DNV-RP-C205 3.6.3)")
    return finalize_dataset(ds, parameters={"table": "IACS Rec. 34 Rev. 1 / DNV-RP-C205 Table C-2",
                                            "hs_classes_m": [0.5, 16.5, 1.0], "tz_classes_s": [1.5, 18.5, 1.0]},
                            method="tabulated scatter diagram; DNV joint-model parameters; binned MLE fit")


# -------------------------------------------------------------- short-term response by sea state


def _heading_weights(heading_probability):
    if heading_probability is None:
        return None
    if not isinstance(heading_probability, xr.DataArray) or heading_probability.dims != ("heading",):
        raise ValueError("heading_probability must be a DataArray on dim 'heading' (directions of propagation, rad)")
    v = heading_probability.values.astype(float)
    if np.any(~np.isfinite(v)) or np.any(v < 0) or abs(v.sum() - 1.0) > _SUM_TOLERANCE:
        raise ValueError("heading_probability must be finite, >= 0 and sum to 1 (within 1e-9)")
    if np.any(~np.isfinite(heading_probability["heading"].values)):
        raise ValueError("headings must be finite (rad)")
    return heading_probability


def _unit_hs_statistics(rao, period_name, periods, *, omega, wave_direction, spreading_s, main_direction):
    """``std`` and ``tz`` of the response for Hs = 1 m, one ISSC spectrum per period value (dim period_name)."""
    from .spectra import check_rao  # the one validation of an rao and its grid

    grid = check_rao(omega, rao, wave_direction)[0]
    out = []
    for t in periods:
        s = issc_spectrum(grid, 1.0, **{period_name: float(t)})
        ds = response_statistics(grid, rao, s, wave_direction=wave_direction, spreading_s=spreading_s,
                                 main_direction=main_direction)
        out.append(ds[["std", "tz"]].rename(tz="response_period"))
    return xr.concat(out, dim=period_name).assign_coords({period_name: np.asarray(periods, dtype=float)})


def sea_state_statistics(rao, hs, period, *, period_name="tz", omega=None, wave_direction=None, spreading_s=None,
                         heading_probability=None):
    """Response standard deviation and response zero-up-crossing period in ISSC sea states.

    Each sea state is the ISSC (two-parameter Pierson-Moskowitz) spectrum of its Hs and Tz (or Tp); the
    conversion to the ISSC mean period is exact, ``T1 = 1.0864 Tz = Tp / 1.2957``
    (:func:`seaload.spectra.pm_periods`).  The rao is linear, so ``sigma = Hs sigma(Hs = 1 m)`` and the
    response period does not depend on Hs; a response with drag linearised per sea state (Morison) needs an
    rao per Hs: call this once per Hs class with its rao and concatenate.

    Parameters
    ----------
    rao : xarray.DataArray
        Complex transfer function per unit wave amplitude on ``omega`` [, ``wave_direction``, extra dims such
        as ``load``], as for :func:`seaload.spectra.response_statistics` (e.g. ``internal_load`` of
        :func:`seaload.papers.c.gva4000.gva4000_study`, or the short-term study's rao).
    hs, period : xarray.DataArray or array_like
        Significant wave heights (m) and periods (s) of the sea states, broadcast against each other, e.g.
        the ``hs`` and ``tz`` coordinates of a scatter diagram, or the points of a contour (dim ``angle``).
    period_name : {"tz", "tp"}
        Which period ``period`` is.
    omega, wave_direction : array_like, optional
        As for :func:`seaload.spectra.response_statistics` (default: the rao's coordinates).
    spreading_s : float, optional
        Cos-2s spreading exponent (short-crested seas); ``None``: long-crested.
    heading_probability : xarray.DataArray, optional
        Probabilities of the main direction of propagation (dim ``heading``, rad, summing to 1).  Long-crested
        seas need the headings on the rao's ``wave_direction`` grid; with ``spreading_s`` each heading is the
        main direction of the spreading.  The outputs gain the dim ``heading``; give
        :func:`long_term_exceedance` the joint probability ``scatter * heading_probability``.

    Returns
    -------
    xarray.Dataset
        ``sigma`` (response standard deviation, [r]) and ``response_period`` (2 pi sqrt(m0/m2) of the response
        spectrum, s) on the broadcast dims of ``hs`` and ``period`` (+ ``heading``, the rao's
        ``wave_direction`` if long-crested without headings, and its extra dims).
    """
    if period_name not in ("tz", "tp"):
        raise ValueError(f"period_name must be 'tz' or 'tp', got {period_name!r}")
    hs = hs if isinstance(hs, xr.DataArray) else xr.DataArray(np.asarray(hs, dtype=float), dims=_dims_of(hs, "sea_state"))
    period = period if isinstance(period, xr.DataArray) else xr.DataArray(
        np.asarray(period, dtype=float), dims=_dims_of(period, "sea_state"))
    hs, period = xr.broadcast(hs.astype(float), period.astype(float))
    if np.any(~np.isfinite(hs.values)) or np.any(hs.values <= 0) or np.any(~np.isfinite(period.values)) \
            or np.any(period.values <= 0):
        raise ValueError("sea states need finite hs > 0 (m) and period > 0 (s)")
    unique = np.unique(period.values)
    headings = _heading_weights(heading_probability)
    key = "_period"

    def unit(**kw):
        return _unit_hs_statistics(rao, period_name, unique, omega=omega, wave_direction=wave_direction, **kw)

    if headings is None:
        table = unit(spreading_s=spreading_s, main_direction=0.0)
    elif spreading_s is not None:
        table = xr.concat([unit(spreading_s=spreading_s, main_direction=float(h)) for h in headings["heading"].values],
                          dim="heading").assign_coords(heading=headings["heading"].values)
    else:
        table = unit(spreading_s=None, main_direction=0.0)
        if "wave_direction" not in table.dims:
            raise ValueError("long-crested seas with a heading distribution need an rao with a 'wave_direction' axis")
        grid = table["wave_direction"].values
        index = []
        for h in headings["heading"].values:
            match = np.flatnonzero(np.abs(np.angle(np.exp(1j * (grid - h)))) < 1e-9)
            if match.size != 1:
                raise ValueError(f"heading {h!r} rad is not on the rao's wave_direction grid (long-crested seas)")
            index.append(int(match[0]))
        table = table.isel(wave_direction=xr.DataArray(index, dims="heading")).drop_vars("wave_direction")
        table = table.assign_coords(heading=headings["heading"].values)
    table = table.rename({period_name: key})
    at = table.sel({key: period})
    at = at.drop_vars(key)
    sigma = (hs * at["std"]).assign_attrs(units=at["std"].attrs.get("units", "[response]"),
                                          long_name="standard deviation of the response")
    tr = at["response_period"].assign_attrs(units="s", long_name="mean zero-up-crossing period 2 pi sqrt(m0/m2) of the response")
    out = xr.Dataset({"sigma": sigma, "response_period": tr})
    out.attrs["sea"] = (f"ISSC spectrum from (hs, {period_name}); " + ("long-crested" if spreading_s is None else
                        f"short-crested, cos-2s s = {float(spreading_s):g}"))
    return out


def _dims_of(values, name):
    n = np.ndim(values)
    if n > 1:
        raise ValueError("give multi-dimensional sea states as xarray.DataArray (named dims)")
    return (name,) if n == 1 else ()


# ------------------------------------------------------------------------ long-term statistics


def _long_term_inputs(sigma, response_period, probability):
    """Validate and align; returns (sigma, period, probability, sea-state dims)."""
    for name, da in (("sigma", sigma), ("response_period", response_period), ("probability", probability)):
        if not isinstance(da, xr.DataArray):
            raise ValueError(f"{name} must be an xarray.DataArray over the sea states")
    dims = list(probability.dims)
    if not dims:
        raise ValueError("probability must have at least one sea-state dimension")
    p = probability.astype(float)
    if np.any(~np.isfinite(p.values)) or np.any(p.values < 0):
        raise ValueError("probability must be finite and >= 0")
    if abs(float(p.sum()) - 1.0) > _SUM_TOLERANCE:
        raise ValueError(f"probabilities of the sea states sum to {float(p.sum())!r}, not 1 (within 1e-9)")
    sigma, period, p = xr.broadcast(sigma.astype(float), response_period.astype(float), p)
    active = p > 0
    if np.any(~np.isfinite(sigma.values)) or np.any(sigma.values < 0):
        raise ValueError("sigma must be finite and >= 0")
    bad = active & ~(np.isfinite(period) & (period > 0))
    if bool(bad.any()):
        raise ValueError("response_period must be finite and > 0 in every sea state of probability > 0 "
                         "(a NaN period comes from an identically zero response)")
    return sigma, period.where(active, 1.0), p, dims


def _exceedance(sigma, period, p, dims, levels):
    rate = p / period  # response cycles per second, weighted by occurrence
    x = levels
    with np.errstate(divide="ignore", invalid="ignore"):
        shape = xr.where(sigma > 0, np.exp(-(x**2) / (2 * sigma**2)), xr.where(x > 0, 0.0, 1.0))
    return (rate * shape).sum(dims) / rate.sum(dims)


def _as_levels(levels):
    lv = np.atleast_1d(np.asarray(levels, dtype=float))
    if lv.ndim != 1 or np.any(~np.isfinite(lv)) or np.any(lv < 0):
        raise ValueError("levels must be a 1-D array of finite values >= 0 (units of the response)")
    return xr.DataArray(lv, dims="level", coords={"level": lv})


def long_term_exceedance(sigma, response_period, probability, levels):
    """Long-term probability that a response maximum (per cycle) exceeds each level.

    ``Q(x) = sum_i p_i/T_i exp(-x^2 / (2 sigma_i^2)) / sum_i p_i/T_i`` [1]_, [2]_: Rayleigh-distributed
    maxima in each sea state (narrow-band Gaussian response), sea states weighted by their probability and
    their number of response cycles ``1/T_i``.  A single sea state of probability 1 gives exactly
    ``exp(-x^2 / (2 sigma^2))``.

    Parameters
    ----------
    sigma : xarray.DataArray
        Standard deviation of the response in each sea state, [r], finite and >= 0 (e.g.
        :func:`sea_state_statistics`); dims not in ``probability`` (e.g. ``load``) are carried.
    response_period : xarray.DataArray
        Mean zero-up-crossing period of the response spectrum in each sea state, s, > 0.
    probability : xarray.DataArray
        Probability of each sea state (its dims are the ones summed over), >= 0, summing to 1 within 1e-9.
    levels : array_like
        Response levels x >= 0, [r].

    Returns
    -------
    xarray.DataArray
        Exceedance probability per cycle on (``level``, other dims of ``sigma``).
    """
    sigma, period, p, dims = _long_term_inputs(sigma, response_period, probability)
    q = _exceedance(sigma, period, p, dims, _as_levels(levels)).transpose("level", ...)
    return q.rename("exceedance").assign_attrs(units="1", long_name="long-term probability of exceedance per "
                                               "response cycle")


def _columns(sigma, response_period, probability):
    """Per extra-dim column: cycle rates ``p/T`` and sigmas as (n_sea_states, n_columns) arrays."""
    sigma, period, p, dims = _long_term_inputs(sigma, response_period, probability)
    rate = (p / period).transpose(*dims, ...)
    sig = sigma.transpose(*dims, ...)
    extra = [d for d in sig.dims if d not in dims]
    n_ss = int(np.prod([sig.sizes[d] for d in dims]))
    s2 = sig.values.reshape(n_ss, -1)
    r2 = np.broadcast_to(rate.values.reshape(n_ss, -1), s2.shape)
    coords = {d: sig.coords[d] for d in extra if d in sig.coords}
    return r2, s2, extra, [sig.sizes[d] for d in extra], coords


def _solve_level(rate, sigma, q):
    """x with ``sum rate exp(-x^2/2 sigma^2) / sum rate = q`` (Brent on log Q; rtol 1e-12)."""
    keep = (rate > 0) & (sigma > 0)
    if not np.any(keep):
        raise ValueError("the response is zero in every sea state: no level has a positive exceedance")
    log_w = np.log(rate[keep] / rate.sum())
    s = sigma[keep]

    def f(x):
        z = log_w - x**2 / (2 * s**2)
        zmax = z.max()
        return zmax + np.log(np.exp(z - zmax).sum()) - np.log(q)

    if f(0.0) <= 0:  # q above the probability of a positive maximum (sea states of zero response)
        return 0.0
    upper = s.max() * np.sqrt(2 * np.log(1 / q)) * (1 + 1e-9)  # Q(upper) <= q
    return optimize.brentq(f, 0.0, upper, xtol=1e-14 * upper, rtol=1e-12)


def level_at_exceedance(sigma, response_period, probability, exceedance):
    """Response level whose long-term exceedance probability per cycle is ``exceedance`` (e.g. 1e-8).

    Solves ``Q(x) = q`` (:func:`long_term_exceedance`) for ``log Q`` by Brent's method on the bracket
    ``[0, sigma_max sqrt(2 ln(1/q))]`` (at its upper end ``Q <= q``); relative tolerance 1e-12.

    Parameters
    ----------
    sigma, response_period, probability : xarray.DataArray
        As for :func:`long_term_exceedance`.
    exceedance : float
        Per-cycle probability ``0 < q < 1``.

    Returns
    -------
    xarray.DataArray
        The level, [r], on the dims of ``sigma`` not in ``probability``.
    """
    q = float(exceedance)
    if not 0.0 < q < 1.0:
        raise ValueError(f"exceedance must be a probability in (0, 1), got {exceedance!r}")
    rate, sig, extra, shape, coords = _columns(sigma, response_period, probability)
    levels = np.array([_solve_level(rate[:, j], sig[:, j], q) for j in range(sig.shape[1])])
    out = xr.DataArray(levels.reshape(shape), dims=extra, coords=coords)
    return out.rename("level").assign_attrs(long_name=f"response level of long-term exceedance {q:g} per cycle")


def return_level(sigma, response_period, probability, return_period_years, *, seconds_per_year=SECONDS_PER_YEAR):
    """Response level exceeded on average once in ``return_period_years`` (long-term method).

    The number of response cycles in the return period is ``N = T_R * seconds_per_year * sum_i p_i/T_i``
    (each sea state contributes its share of the time at its own cycle rate), and the level is the one of
    per-cycle exceedance ``1/N`` (:func:`level_at_exceedance`).  The duration of a sea state cancels from
    this count; it matters for the contour (:func:`reliability_index`) and the short-term extreme
    (:func:`short_term_extreme`).

    Returns
    -------
    xarray.Dataset
        ``level`` ([r]), ``cycles`` N and ``exceedance`` 1/N (per cycle), on the extra dims of ``sigma``.
    """
    t_r = float(return_period_years)
    if not (np.isfinite(t_r) and t_r > 0):
        raise ValueError(f"return_period_years must be finite and > 0, got {return_period_years!r}")
    rate, sig, extra, shape, coords = _columns(sigma, response_period, probability)
    cycles = t_r * float(seconds_per_year) * rate.sum(axis=0)
    if np.any(cycles <= 1):
        raise ValueError("the return period holds fewer than one response cycle")
    levels = np.array([_solve_level(rate[:, j], sig[:, j], 1.0 / cycles[j]) for j in range(sig.shape[1])])

    def da(v, **attrs):
        return xr.DataArray(np.asarray(v).reshape(shape), dims=extra, coords=coords, attrs=attrs)

    return xr.Dataset({"level": da(levels, long_name=f"{t_r:g}-year response level (long-term)"),
                       "cycles": da(cycles, units="1", long_name=f"response cycles in {t_r:g} years"),
                       "exceedance": da(1.0 / cycles, units="1", long_name="exceedance probability per cycle")},
                      attrs={"return_period_years": t_r})


# ------------------------------------------------------------- joint Hs-Tz model and IFORM


@dataclass(frozen=True)
class HsTzModel:
    """DNV-RP-C205 §3.6.3 joint model of Hs and Tz [2]_.

    ``F(hs) = 1 - exp(-((hs - gamma)/alpha)^beta)`` (three-parameter Weibull, m) and ``ln Tz | Hs``
    normal with mean ``a0 + a1 hs^a2`` and standard deviation ``b0 + b1 exp(b2 hs)`` (Tz in s).
    """

    alpha: float
    beta: float
    gamma: float
    a0: float
    a1: float
    a2: float
    b0: float
    b1: float
    b2: float
    source: str = ""

    def __post_init__(self):
        values = [self.alpha, self.beta, self.gamma, self.a0, self.a1, self.a2, self.b0, self.b1, self.b2]
        if not all(np.isfinite(values)) or self.alpha <= 0 or self.beta <= 0:
            raise ValueError("HsTzModel parameters must be finite with alpha > 0 and beta > 0")

    def params(self):
        """The nine parameters as a dict (without ``source``)."""
        d = asdict(self)
        d.pop("source")
        return d

    def mu(self, hs):
        """Mean of ln Tz given Hs."""
        return self.a0 + self.a1 * np.asarray(hs, dtype=float) ** self.a2

    def sigma(self, hs):
        """Standard deviation of ln Tz given Hs (> 0 required)."""
        s = self.b0 + self.b1 * np.exp(self.b2 * np.asarray(hs, dtype=float))
        if np.any(s <= 0):
            raise ValueError("the model gives a standard deviation of ln Tz <= 0 at these Hs")
        return s

    def cdf_hs(self, hs):
        z = np.clip((np.asarray(hs, dtype=float) - self.gamma) / self.alpha, 0.0, None)
        return -np.expm1(-(z**self.beta))

    def ppf_hs(self, prob):
        prob = np.asarray(prob, dtype=float)
        return self.gamma + self.alpha * (-np.log1p(-prob)) ** (1 / self.beta)

    def to_u(self, hs, tz):
        """Rosenblatt transform [5]_: (hs, tz) -> independent standard normals (u1, u2)."""
        hs = np.asarray(hs, dtype=float)
        tz = np.asarray(tz, dtype=float)
        if np.any(hs <= self.gamma) or np.any(tz <= 0):
            raise ValueError(f"Rosenblatt transform needs hs > gamma = {self.gamma:g} m and tz > 0 s")
        u1 = -ndtri(np.exp(-(((hs - self.gamma) / self.alpha) ** self.beta)))  # = Phi^-1(F(hs)), accurate in the tail
        u2 = (np.log(tz) - self.mu(hs)) / self.sigma(hs)
        return u1, u2

    def from_u(self, u1, u2):
        """Inverse Rosenblatt transform: (u1, u2) -> (hs, tz)."""
        u1 = np.asarray(u1, dtype=float)
        tail = ndtr(-u1)  # 1 - Phi(u1), accurate for large u1
        hs = self.gamma + self.alpha * (-np.log(tail)) ** (1 / self.beta)
        tz = np.exp(self.mu(hs) + self.sigma(hs) * np.asarray(u2, dtype=float))
        return hs, tz


#: DNV-RP-C205 fitted parameters of the North Atlantic scatter diagram (Table C-2), as given in DNV-RP-C205
#: (2010) Appendix C / DNV Classification Note 30.7 [2]_: Hs Weibull alpha 3.041 m, beta 1.484, gamma 0.661 m;
#: ln Tz mean 0.700 + 1.27 Hs^0.131, standard deviation 0.1334 + 0.0264 exp(-0.1906 Hs).
DNV_NORTH_ATLANTIC = HsTzModel(alpha=3.041, beta=1.484, gamma=0.661, a0=0.700, a1=1.27, a2=0.131,
                               b0=0.1334, b1=0.0264, b2=-0.1906,
                               source="DNV-RP-C205 Appendix C (fit of Table C-2, North Atlantic); "
                                      "DNV Classification Note 30.7")


def _edges(centres):
    c = np.asarray(centres, dtype=float)
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[max(c[0] - (mid[0] - c[0]), 0.0)], mid, [np.inf]])


def fit_hs_tz_model(scatter):
    """Fit the DNV joint model (:class:`HsTzModel`) to a scatter diagram by binned maximum likelihood.

    Hs: multinomial likelihood of the three-parameter Weibull over the Hs classes (edges halfway between
    centres, the last class open above).  Tz | Hs: for each Hs class with >= 0.1 % of the sea states, the
    lognormal of ln Tz by binned maximum likelihood over the Tz classes, then ``a0 + a1 hs^a2`` and
    ``b0 + b1 exp(b2 hs)`` by least squares weighted by the class probabilities.

    Parameters
    ----------
    scatter : xarray.DataArray
        On (``hs``, ``tz``), summing to 1 (:func:`check_scatter`).

    Returns
    -------
    HsTzModel
    """
    check_scatter(scatter)
    if _period_dim(scatter) != "tz":
        raise ValueError("the DNV Hs-Tz model is fitted to a scatter diagram on (hs, tz)")
    scatter = scatter.transpose("hs", "tz")
    hs_c, tz_c = scatter["hs"].values, scatter["tz"].values
    p = scatter.values
    p_hs = p.sum(axis=1)
    he = _edges(hs_c)

    def nll_hs(x):
        alpha, beta, gamma = np.exp(x[0]), np.exp(x[1]), x[2]
        z = np.clip((he - gamma) / alpha, 0.0, None)
        cdf = -np.expm1(-(z**beta))
        prob = np.clip(np.diff(cdf), 1e-300, None)
        return -np.sum(p_hs * np.log(prob))

    x0 = np.array([np.log(2.5), np.log(1.4), 0.5 * he[0]])
    best = min((optimize.minimize(nll_hs, x0 + dx, method="Nelder-Mead",
                                  options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 20000})
                for dx in (np.zeros(3), np.array([0.3, 0.0, -0.2]))), key=lambda r: r.fun)
    alpha, beta, gamma = float(np.exp(best.x[0])), float(np.exp(best.x[1])), float(best.x[2])

    le = np.log(_edges(tz_c))
    mus, sds, wts, hss = [], [], [], []
    for i, h in enumerate(hs_c):
        row = p[i]
        if row.sum() < 1e-3:
            continue

        def nll_t(x, row=row):
            cdf = ndtr((le - x[0]) / np.exp(x[1]))
            return -np.sum(row * np.log(np.clip(np.diff(cdf), 1e-300, None)))

        m0 = np.sum(row * np.log(tz_c)) / row.sum()
        r = optimize.minimize(nll_t, [m0, np.log(0.15)], method="Nelder-Mead",
                              options={"xatol": 1e-12, "fatol": 1e-15, "maxiter": 20000})
        mus.append(r.x[0])
        sds.append(np.exp(r.x[1]))
        wts.append(row.sum())
        hss.append(h)
    hss, mus, sds, wts = map(np.asarray, (hss, mus, sds, wts))
    w = np.sqrt(wts)
    a, _ = optimize.curve_fit(lambda h, a0, a1, a2: a0 + a1 * h**a2, hss, mus, p0=[0.7, 1.27, 0.13],
                              sigma=1 / w, maxfev=20000)
    b, _ = optimize.curve_fit(lambda h, b0, b1, b2: b0 + b1 * np.exp(b2 * h), hss, sds, p0=[0.13, 0.03, -0.2],
                              sigma=1 / w, maxfev=20000)
    return HsTzModel(alpha, beta, gamma, *map(float, a), *map(float, b),
                     source=f"binned maximum-likelihood fit to {scatter.attrs.get('source', 'a scatter diagram')}")


def reliability_index(return_period_years, sea_state_duration_s=SEA_STATE_DURATION_S, *,
                      seconds_per_year=SECONDS_PER_YEAR):
    """IFORM reliability index ``beta = -Phi^-1(T_s / T_R)`` of a return period [3]_.

    With 3-hour sea states: 4.14 at 20 years, 4.50 at 100 years (DNV-RP-C205 §3.7.2).
    """
    t_r, t_s = float(return_period_years), float(sea_state_duration_s)
    if not (np.isfinite(t_r) and np.isfinite(t_s) and t_r > 0 and t_s > 0):
        raise ValueError("return period (years) and sea-state duration (s) must be finite and > 0")
    p = t_s / (t_r * float(seconds_per_year))
    if not p < 0.5:
        raise ValueError("the return period must be longer than two sea-state durations")
    return float(-ndtri(p))


def environmental_contour(model, return_period_years, *, sea_state_duration_s=SEA_STATE_DURATION_S,
                          n_points=360):
    """IFORM environmental contour of (Hs, Tz) for a return period [3]_, [2]_.

    The circle ``u = beta (cos theta, sin theta)`` in standard-normal space mapped back by the inverse
    Rosenblatt transform of ``model``.

    Returns
    -------
    xarray.Dataset
        ``hs`` (m), ``tz`` (s), ``u1``, ``u2`` on ``angle`` (theta, rad, ``n_points`` from 0);
        ``attrs["beta"]``.
    """
    if not isinstance(model, HsTzModel):
        raise ValueError("model must be a seaload.statistics.HsTzModel")
    n = int(n_points)
    if n < 8:
        raise ValueError("n_points must be >= 8")
    beta = reliability_index(return_period_years, sea_state_duration_s)
    theta = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    u1, u2 = beta * np.cos(theta), beta * np.sin(theta)
    hs, tz = model.from_u(u1, u2)
    ds = xr.Dataset({"hs": ("angle", hs, {"units": "m", "long_name": "significant wave height"}),
                     "tz": ("angle", tz, {"units": "s", "long_name": "zero-up-crossing period"}),
                     "u1": ("angle", u1, {"units": "1"}), "u2": ("angle", u2, {"units": "1"})},
                    coords={"angle": ("angle", theta, {"units": "rad", "long_name": "angle in u-space"})})
    ds.attrs.update(beta=beta, return_period_years=float(return_period_years),
                    sea_state_duration_s=float(sea_state_duration_s), model=str(model.params()))
    return ds


def short_term_extreme(sigma, response_period, *, fractile=0.9, duration_s=SEA_STATE_DURATION_S):
    """Fractile of the largest response maximum in a stationary sea state.

    With ``N = duration/T_r`` independent Rayleigh maxima, ``P(max <= x) = (1 - exp(-x^2/2 sigma^2))^N``, so
    the ``fractile`` value is ``sigma sqrt(-2 ln(1 - fractile^(1/N)))`` (the 90 % fractile of a 3-h maximum
    is 4.46, 4.30 and 4.20 sigma for response periods of 5, 10 and 15 s).  The most probable maximum is the 1/e = 37 %
    fractile, ~ ``sigma sqrt(2 ln N)``.
    """
    f = float(fractile)
    if not 0.0 < f < 1.0:
        raise ValueError(f"fractile must be in (0, 1), got {fractile!r}")
    d = float(duration_s)
    if not (np.isfinite(d) and d > 0):
        raise ValueError("duration_s must be finite and > 0")
    n = d / response_period
    return sigma * np.sqrt(-2.0 * np.log(-np.expm1(np.log(f) / n)))


def contour_extremes(rao, contour, *, fractile=0.9, sea_state_duration_s=None, omega=None, wave_direction=None,
                     spreading_s=None, heading_probability=None):
    """Short-term extreme response along an environmental contour and the worst sea state.

    Parameters
    ----------
    rao : xarray.DataArray
        As for :func:`sea_state_statistics`.
    contour : xarray.Dataset
        :func:`environmental_contour` output (``hs``, ``tz`` on ``angle``).
    fractile : float, default 0.9
        Fractile of the maximum in one sea state (DNV's 90 % fractile of the 3-h maximum for ULS).
    sea_state_duration_s : float, optional
        Duration of the sea state (default: the contour's, 3 h).

    Returns
    -------
    xarray.Dataset
        ``sigma``, ``response_period``, ``extreme`` on ``angle`` (and the rao's extra dims), and the worst
        sea state per response: ``worst_hs``, ``worst_tz``, ``worst_angle``, ``worst_extreme``.
    """
    d = float(contour.attrs.get("sea_state_duration_s", SEA_STATE_DURATION_S)) if sea_state_duration_s is None \
        else float(sea_state_duration_s)
    st = sea_state_statistics(rao, contour["hs"], contour["tz"], omega=omega, wave_direction=wave_direction,
                              spreading_s=spreading_s, heading_probability=heading_probability)
    extreme = short_term_extreme(st["sigma"], st["response_period"], fractile=fractile, duration_s=d)
    i = extreme.fillna(-np.inf).argmax(dim="angle")
    out = st.assign(extreme=extreme.assign_attrs(long_name=f"{fractile:g} fractile of the {d / 3600:g}-h maximum"))
    out = out.assign(worst_hs=contour["hs"].isel(angle=i), worst_tz=contour["tz"].isel(angle=i),
                     worst_angle=contour["angle"].isel(angle=i), worst_extreme=extreme.isel(angle=i))
    out.attrs.update(fractile=float(fractile), sea_state_duration_s=d, beta=contour.attrs.get("beta"))
    return out
