"""Peak-resolving frequency grids: refine a solver's frequency grid until every peak of its curves is resolved.

One mechanism for every study of the workbook (issue 12): :func:`resolve_peaks` calls
``solve(omega) -> xarray.Dataset`` on a coarse grid, finds the interior maxima of the
curves to be resolved (resonances, gap resonances, irregular-frequency spikes of the
ordinary panel method), bisects the grid on both sides of each under-resolved peak,
solves *only the new frequencies*, merges, and repeats until every peak

* has both neighbours at >= ``neighbour_ratio`` (default 0.75) of its height, and
* changes its height by < ``rtol`` (default 1 %) on further refinement: measured
  between the last two rounds, and estimated by the parabola through the peak and
  its two neighbours (correction below ``rtol / 2``).

:func:`peak_resolution` is the matching check (the worst neighbour ratio of the
interior maxima of each curve); it is what the independent check of issue 12 measures
over the committed datasets (both neighbours within 25 % of each interior maximum).

A *curve* is one 1-D slice along ``dim`` of a real array: by default the absolute
value of every numeric data variable that has ``dim``, one curve per combination of its
other coordinates (dofs, headings, depths, methods, ...).  Curves whose largest value
is below ``zero_tol`` (1e-6) times the largest value of their variable are zero by
symmetry (e.g. |f6| of a square barge at 45 degrees) or round-off and are ignored, and so
are maxima below that floor.

Peaks on a discontinuity or a kink
----------------------------------
A jump in a curve (a step between two branches) cannot be resolved by refinement: the
neighbour on the low side stays low at any spacing.  A finite jump at a maximum makes
:func:`resolve_peaks` bisect towards it until ``min_spacing``, ``max_points`` or
``max_rounds`` stops it and then warn with :class:`PeakResolutionWarning` naming the
curve and the frequency; :func:`peak_resolution` reports its ratio (< 0.75) like any
other.  Non-finite samples are dropped from a curve, so the neighbours of a sample are
the nearest finite ones (datasets stacked from cases on different grids are NaN between
each case's samples); a spike the caller removed by setting it to NaN is therefore not
a maximum, and its finite neighbours are checked across the gap like any other samples.
A kink at the maximum (a cusp, not a parabola) converges linearly in the spacing, but the
parabola test does not see its error: the accepted height is bounded by the neighbour
test only, (1 - neighbour ratio) / 2 below the tip for a symmetric kink on an even local
grid (raise ``neighbour_ratio`` for such curves: 0.98 gives 1 %).
"""

import json
import warnings

import numpy as np
import xarray as xr

from .progress import ProgressBar

__all__ = ["resolve_peaks", "resolve_groups", "peak_resolution", "refinement_summary", "PeakResolutionWarning",
           "interior_maxima"]

#: A peak is accepted only if the parabola through it and its neighbours raises it by less than
#: ``ESTIMATE_FRACTION * rtol``: for a Lorentzian sampled with both neighbours >= 0.75 of the peak, the
#: true error of the sampled height is up to 1.4 times the parabola's correction (worst case: the true
#: peak midway between two samples, sample 0.958, parabola 0.988, truth 1); 0.5 leaves a margin over 1/1.4.
ESTIMATE_FRACTION = 0.5

#: A peak whose height grew by at least ``POLE_GROWTH`` over the last ``POLE_ROUNDS`` bisection rounds is
#: reported as unbounded: an undamped resonance of the model (a pole, height ~ 1 / distance: an inertia-only
#: Morison model at a natural frequency, a near-trapped 2D gap mode), which refinement cannot converge, and it
#: spends no more of the point budget.  A finite resonance grows like a pole only while the spacing is wider
#: than it, so only one narrower than ~1e-3 of the spacing where those rounds started can be classed unbounded
#: (measured, damped oscillator at 1.23 rad/s from a 0.2 rad/s grid: damping ratio 3e-4 resolved in 34 points,
#: 1e-4 classed unbounded with its sampled height at 98.5 % of the true peak); the workbook's damped
#: resonances have damping ratios above 1e-3.
POLE_GROWTH = 100.0
POLE_ROUNDS = 12

#: Relative tolerance for matching the frequencies a solver returns to the ones it was asked for.
_COORD_RTOL = 1e-9


class PeakResolutionWarning(UserWarning):
    """:func:`resolve_peaks` stopped (``max_points``, ``max_rounds`` or ``min_spacing``) with peaks unresolved."""


# ---------------------------------------------------------------------------
# curves and peaks (pure)


def _check_grid(omega, dim):
    try:
        omega = np.asarray(omega, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{dim} must be a 1-D array of numbers: {exc}") from exc
    if omega.ndim != 1 or omega.size < 3:
        raise ValueError(f"{dim} must be a 1-D array of at least 3 values (a peak needs two neighbours), got shape {omega.shape}")
    if not np.all(np.isfinite(omega)):
        raise ValueError(f"{dim} has non-finite values: {omega[~np.isfinite(omega)].tolist()}")
    if np.any(omega <= 0):
        raise ValueError(f"{dim} must be > 0, got min {omega.min():g}")
    if np.any(np.diff(omega) <= 0):
        raise ValueError(f"{dim} must be strictly increasing")
    return omega


def _default_curves(ds, dim):
    """|v| of every numeric (real or complex, not bool) data variable of ``ds`` that has ``dim``."""
    out = []
    for name, v in ds.data_vars.items():
        if dim in v.dims and np.issubdtype(v.dtype, np.number) and not np.issubdtype(v.dtype, np.bool_):
            out.append(abs(v).rename(name))
    return out


def _as_curve_list(selected, dim):
    """The caller's ``curves(ds)`` result as a list of real DataArrays having ``dim``."""
    items = [selected] if isinstance(selected, xr.DataArray) else list(selected)
    if not items:
        raise ValueError("curves(ds) selected no curve")
    out = []
    for k, da in enumerate(items):
        if not isinstance(da, xr.DataArray):
            raise ValueError(f"curves(ds) must return a DataArray or a list of them, item {k} is {type(da).__name__}")
        if dim not in da.dims:
            raise ValueError(f"curve {da.name or k!r} has no dimension {dim!r} (dims {da.dims})")
        if np.iscomplexobj(da.values):
            da = abs(da)
        out.append(da if da.name is not None else da.rename(f"curve{k}"))
    return out


def _distinct_scalar_coords(arrays):
    """For each array, the 0-d coordinates (``removal="ordinary"`` left by a ``.sel``) that tell it apart from the
    other arrays of the same name, as label text; '' for a name used once."""
    out = []
    for da in arrays:
        same = [o for o in arrays if o.name == da.name]
        keys = sorted({c for o in same for c in o.coords if o[c].ndim == 0})
        varying = [c for c in keys if len({_plain(o[c].values[()]) if c in o.coords else None for o in same}) > 1]
        out.append(", ".join(f"{c}={_plain(da[c].values[()])}" for c in varying if c in da.coords))
    return out


def _slices(da, dim, prefix=""):
    """(labels, values of shape (n_dim, n_curves), variable scale) of the 1-D slices of ``da`` along ``dim``."""
    other = [d for d in da.dims if d != dim]
    values = np.asarray(da.transpose(dim, *other).values, dtype=float).reshape(da.sizes[dim], -1)
    labels = []
    for index in np.ndindex(*[da.sizes[d] for d in other]):
        parts = [prefix] if prefix else []
        parts += [f"{d}={_plain(da[d].values[i]) if d in da.coords else i}" for d, i in zip(other, index)]
        labels.append(f"{da.name}[{', '.join(parts)}]" if parts else str(da.name))
    finite = values[np.isfinite(values)]
    scale = float(np.max(np.abs(finite))) if finite.size else 0.0
    return labels, values, scale


def _plain(value):
    value = value.item() if isinstance(value, np.generic) else value
    return round(value, 6) if isinstance(value, float) else value


def interior_maxima(y, floor=0.0):
    """Indices of the interior maxima of the samples ``y``.

    ``i`` is an interior maximum if ``y[i-1] < y[i] >= y[i+1]`` (a two-sample
    plateau counts once), all three are finite and ``y[i] > floor``.

    Parameters
    ----------
    y : array_like
        1-D samples, ordered along the abscissa.
    floor : float
        Maxima at or below it are not counted (round-off level).

    Returns
    -------
    numpy.ndarray of int
    """
    y = np.asarray(y, dtype=float)
    if y.size < 3:
        return np.array([], dtype=int)
    left, mid, right = y[:-2], y[1:-1], y[2:]
    ok = np.isfinite(left) & np.isfinite(mid) & np.isfinite(right)
    with np.errstate(invalid="ignore"):
        peak = ok & (mid > left) & (mid >= right) & (mid > floor)
    return np.flatnonzero(peak) + 1


def _neighbour_ratios(y, peaks):
    """min(y[i-1], y[i+1]) / y[i] of each peak index i."""
    return np.minimum(y[peaks - 1], y[peaks + 1]) / y[peaks]


def _parabola_correction(x, y, i):
    """Relative height correction (vertex - y[i]) / y[i] of the parabola through samples i-1, i, i+1."""
    x0, x1, x2 = x[i - 1], x[i], x[i + 1]
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    # divided differences: p(t) = y1 + b (t - x1) + c (t - x1)^2
    d01, d12 = (y1 - y0) / (x1 - x0), (y2 - y1) / (x2 - x1)
    c = (d12 - d01) / (x2 - x0)
    if c >= 0:  # not concave (a plateau of equal samples): no correction
        return 0.0
    b = d01 + c * (x1 - x0)
    return float(-b * b / (4 * c) / y1)


def _curve_set(ds, curves, dim, zero_tol, x):
    """[(label, x, y, floor)] of the curves of ``ds`` to resolve: finite samples only, zero curves left out.

    Non-finite samples are dropped, so that the neighbours of a sample are the nearest finite ones: a
    dataset stacked from cases on different grids (outer join) is NaN between each case's own samples.
    """
    selected = _default_curves(ds, dim) if curves is None else _as_curve_list(curves(ds), dim)
    out, seen = [], {}
    for da, prefix in zip(selected, _distinct_scalar_coords(selected)):
        labels, values, scale = _slices(da, dim, prefix)
        if scale == 0.0:
            continue
        for label, y in zip(labels, values.T):
            # labels key the peaks from round to round: two curves must never share one
            seen[label] = seen.get(label, 0) + 1
            label = label if seen[label] == 1 else f"{label} #{seen[label]}"
            finite = np.isfinite(y)
            if finite.any() and np.max(y[finite]) > zero_tol * scale:
                out.append((label, x[finite], y[finite], zero_tol * scale))
    return out


# ---------------------------------------------------------------------------
# the check


def peak_resolution(data, *, dim="omega", curves=None, zero_tol=1e-6):
    """Worst neighbour ratio of the interior maxima of every curve of ``data`` (issue 12's check).

    Parameters
    ----------
    data : xarray.Dataset or xarray.DataArray
        Committed dataset or one variable; every numeric data variable with
        ``dim`` (its absolute value) is checked unless ``curves`` is given.
    dim : str
        Abscissa dimension (``omega``, ``lambda_over_L``, ``ka``, ``i``, ...).
        If it has a 1-D index coordinate the samples are ordered by it.
    curves : callable, optional
        ``curves(ds) -> DataArray or list of DataArrays`` (as in :func:`resolve_peaks`).
    zero_tol : float
        Curves whose maximum is below ``zero_tol`` times their variable's
        maximum are zero by symmetry and skipped; so are maxima below that floor.

    Returns
    -------
    list of dict
        One per curve with at least one interior maximum: ``curve`` (label),
        ``n_peaks``, ``worst_ratio`` = min over its interior maxima of
        min(left, right neighbour) / maximum, and ``at`` (the abscissa of that
        worst maximum).  A curve is resolved in issue 12's sense if
        ``worst_ratio >= 0.75``.  Curves without an interior maximum are not
        listed.  A jump at a maximum keeps its ratio below 1 at any spacing (see
        the module notes).  Non-finite samples are dropped: the neighbours of a
        sample are the nearest finite ones.
    """
    if isinstance(data, xr.DataArray):
        data = data.to_dataset(name=data.name or "curve")
    if not isinstance(data, xr.Dataset):
        raise ValueError(f"data must be an xarray Dataset or DataArray, not {type(data).__name__}")
    if dim not in data.dims:
        raise ValueError(f"data has no dimension {dim!r} (dims {dict(data.sizes)})")
    if dim in data.indexes:
        data = data.sortby(dim)
    x = data[dim].values if dim in data.coords else np.arange(data.sizes[dim])
    out = []
    for label, xc, y, floor in _curve_set(data, curves, dim, zero_tol, x):
        peaks = interior_maxima(y, floor)
        if peaks.size:
            ratios = _neighbour_ratios(y, peaks)
            k = int(np.argmin(ratios))
            out.append({"curve": label, "n_peaks": int(peaks.size), "worst_ratio": float(ratios[k]), "at": _plain(xc[peaks[k]])})
    return out


# ---------------------------------------------------------------------------
# the refinement


def _peak_table(curve_set, rows=()):
    """{label: (x, y, [(x_peak, height, history)])}: each curve's samples and interior maxima, with each
    maximum's heights in the previous rounds (from the assessment ``rows``, at most POLE_ROUNDS)."""
    history = {(r["curve"], r["at"]): r["history"] for r in rows}
    return {label: (x, y, [(x[i], y[i], history.get((label, float(x[i])), ())) for i in interior_maxima(y, floor)])
            for label, x, y, floor in curve_set}


def _height_change(before, x, y, i):
    """(relative change, height history) of peak ``i`` since the previous round ``before``.

    Against the previous round's maximum inside the bracket (x[i-1], x[i+1]) if it had one there (the
    history then continues that maximum's heights); else (a maximum that appeared with the new samples)
    against the previous curve's linear interpolant at x[i]: a sample added on a smooth stretch (a ripple of
    round-off size) then changes nothing, while a resonance the coarse grid stepped over differs from the
    interpolant by its own height.
    """
    xp, yp, peaks = before
    near = [(abs(xk - x[i]), h, hist) for xk, h, hist in peaks if x[i - 1] <= xk <= x[i + 1]]
    if near:
        _, h, hist = min(near, key=lambda item: item[0])
        return abs(y[i] - h) / y[i], (tuple(hist) + (float(h),))[-POLE_ROUNDS:]
    return abs(y[i] - np.interp(x[i], xp, yp)) / y[i], ()


def _assess(curve_set, previous, rtol, neighbour_ratio, min_peak=0.0):
    """Every peak of the current grid with its ratio, height change, height history and bracket."""
    rows = []
    for label, x, y, floor in curve_set:
        before = previous.get(label) if previous is not None else None
        for i in interior_maxima(y, max(floor, min_peak * np.max(y))):
            ratio = float(min(y[i - 1], y[i + 1]) / y[i])
            # first round: nothing to compare with; the parabola decides
            measured, history = (0.0, ()) if before is None else _height_change(before, x, y, i)
            # both: two samples either side of the true peak can agree to 1e-4 while 3 % below it (seen on a
            # damped oscillator), which the parabola through the three samples shows
            estimate = _parabola_correction(x, y, i)
            converged = ratio >= neighbour_ratio and measured < rtol and estimate < ESTIMATE_FRACTION * rtol
            rows.append({"curve": label, "at": float(x[i]), "height": float(y[i]), "neighbour_ratio": ratio,
                         "change": float(max(measured, estimate)), "converged": bool(converged),
                         "history": history, "unbounded": bool(not converged and len(history) == POLE_ROUNDS
                                                               and y[i] >= POLE_GROWTH * history[0]),
                         "bracket": (float(x[i - 1]), float(x[i]), float(x[i + 1]))})
    return rows


def _new_points(grid, rows, min_spacing):
    """Midpoints on both sides of every unconverged peak (worst first), skipping intervals below ``min_spacing``
    and values already on the ``grid`` (a midpoint between finite samples can be a sample the solver gave NaN)."""
    order = sorted((r for r in rows if not r["converged"] and not r["unbounded"]), key=lambda r: (r["neighbour_ratio"], -r["change"], r["at"], r["curve"]))
    points = []
    for r in order:
        left, mid, right = r["bracket"]
        for a, b in ((left, mid), (mid, right)):
            if b - a > min_spacing:
                points.append(0.5 * (a + b))
    # keep the worst-first order, drop repeats (peaks of several curves share brackets)
    seen, unique = set(grid.tolist()), []
    for p in points:
        if p not in seen:
            seen.add(p)
            unique.append(p)
    return unique


def _solve_checked(solve, points, dim, reference_attrs):
    ds = solve(np.asarray(points, dtype=float))
    if not isinstance(ds, xr.Dataset):
        raise ValueError(f"solve must return an xarray.Dataset, returned {type(ds).__name__}")
    if dim not in ds.dims or dim not in ds.coords:
        raise ValueError(f"solve returned a dataset without a {dim!r} dimension coordinate (dims {dict(ds.sizes)})")
    got = np.sort(np.asarray(ds[dim].values, dtype=float))
    want = np.sort(np.asarray(points, dtype=float))
    if got.shape != want.shape or not np.allclose(got, want, rtol=_COORD_RTOL, atol=0.0):
        raise ValueError(f"solve was asked for {want.size} values of {dim} and returned {got.size} other ones")
    if reference_attrs is not None:
        # a number that differs between calls is a discretisation that depends on the frequencies asked for
        # (e.g. solve_section's automatic panel size follows the highest omega of the call): the merged
        # curves would mix two discretisations
        for key, value in reference_attrs.items():
            new = ds.attrs.get(key)
            if isinstance(value, (int, float, np.number)) and isinstance(new, (int, float, np.number)) and not (
                    value == new or (np.isnan(value) and np.isnan(new))):
                raise ValueError(f"solve returned attrs[{key!r}] = {new!r} for the new frequencies and {value!r} for the "
                                 "first grid: fix the discretisation (e.g. give the Section n_panels or panel_size) so "
                                 "that it does not depend on the frequencies solved")
    return ds.sortby(dim)


def _merge(ds, new, dim):
    merged = xr.concat([ds, new], dim=dim, data_vars="minimal", coords="minimal", compat="override",
                       combine_attrs="override")
    return merged.sortby(dim)


def resolve_peaks(solve, omega, *, curves=None, rtol=0.01, neighbour_ratio=0.75, max_rounds=12, max_points=None,
                  extra=None, min_spacing=None, zero_tol=1e-6, min_peak=0.0, dim="omega"):
    """Solve on ``omega``, then refine the grid around every peak until each is resolved to ``rtol``.

    Parameters
    ----------
    solve : callable
        ``solve(values) -> xarray.Dataset`` with dimension coordinate ``dim``
        holding exactly ``values`` (any extra dimensions: headings, dofs,
        depths, methods).  Called once on the initial grid (with ``extra``),
        then once per round on the new values only.  Its discretisation must not
        depend on the values asked for (a numeric attr that differs between calls
        is a ValueError).
    omega : array_like
        Initial grid, > 0, finite, strictly increasing, >= 3 values (rad/s for
        ``dim="omega"``; any positive abscissa otherwise, e.g. ``lambda_over_L``).
    curves : callable, optional
        ``curves(ds) -> DataArray or list of DataArrays`` with ``dim``: what
        must be resolved (complex values are taken in absolute value).  Default:
        ``abs`` of every numeric data variable with ``dim``.  Every 1-D slice
        along ``dim`` is a curve; curves below ``zero_tol`` times their
        variable's maximum are ignored.
    rtol : float, default 0.01
        A peak is converged when its height changed by less than ``rtol``
        (relative) between the last two rounds and the parabola through it and
        its neighbours raises it by less than ``ESTIMATE_FRACTION * rtol``.
    neighbour_ratio : float, default 0.75
        ... and both its neighbours are at >= this fraction of its height.
    max_rounds : int, default 12
        Refinement rounds at most (each bisects the brackets of the unconverged
        peaks: a peak n times narrower than the initial spacing needs about
        log2(n) + 2 rounds).
    max_points : int, optional
        Total grid size at most; default 4 x the initial grid (with ``extra``).
        When a round would exceed it, the worst-resolved peaks are refined first.
    extra : array_like, optional
        Values added to the initial grid (those inside its range): predicted
        irregular frequencies, natural-frequency estimates, gap-resonance
        estimates.  A peak narrower than the grid spacing with no sample on it is
        invisible to the refinement; seed it here.
    min_spacing : float, optional
        Intervals shorter than this are not bisected further (a jump at a
        maximum stops here).  Default 1e-6 x the grid's range.
    zero_tol : float, default 1e-6
        Curves and maxima below ``zero_tol`` x their variable's maximum are zero
        by symmetry or round-off and ignored.
    min_peak : float, default 0
        Maxima below ``min_peak`` x their own curve's largest value are not
        refined (cost control for expensive solves: the small humps of a decaying
        short-wave tail); :func:`peak_resolution` still counts them.
    dim : str, default "omega"
        The abscissa dimension of ``solve``'s datasets.

    Returns
    -------
    xarray.Dataset
        The merged dataset on the refined grid (sorted along ``dim``; attrs of
        the first solve), with ``attrs["grid_refinement"]``: a JSON string with
        ``initial_points``, ``final_points``, ``solves`` (calls of ``solve``),
        ``added_per_round``, ``rounds``, ``n_peaks``, ``converged``,
        ``worst_neighbour_ratio``, ``max_change`` and ``unresolved`` (up to 20
        peaks: curve, at, height, neighbour_ratio, change).

    Warns
    -----
    PeakResolutionWarning
        If it stops with peaks not converged; the message names them.

    Notes
    -----
    Deterministic: the new values of a round are midpoints of the current
    grid's intervals, in an order fixed by the peaks' ratios, changes,
    positions and labels.  Issue 12 item 1 (peaks resolved to 1 %); the
    acceptance check is :func:`peak_resolution`.
    """
    if not callable(solve):
        raise ValueError("solve must be callable: solve(omega_array) -> xarray.Dataset")
    if curves is not None and not callable(curves):
        raise ValueError("curves must be a callable curves(ds) -> DataArray or list of DataArrays")
    grid = _check_grid(omega, dim)
    if not (0 < rtol < 1):
        raise ValueError(f"rtol must be in (0, 1), got {rtol!r}")
    if not (0 < neighbour_ratio < 1):
        raise ValueError(f"neighbour_ratio must be in (0, 1), got {neighbour_ratio!r}")
    if int(max_rounds) != max_rounds or max_rounds < 0:
        raise ValueError(f"max_rounds must be a non-negative integer, got {max_rounds!r}")
    if extra is not None:
        extra = np.atleast_1d(np.asarray(extra, dtype=float))
        if extra.ndim != 1 or not np.all(np.isfinite(extra)):
            raise ValueError("extra must be a 1-D array of finite values")
        inside = extra[(extra > grid[0]) & (extra < grid[-1])]
        grid = np.unique(np.concatenate([grid, inside]))
    if max_points is None:
        max_points = 4 * grid.size
    if int(max_points) != max_points or max_points < grid.size:
        raise ValueError(f"max_points must be an integer >= the initial grid size {grid.size}, got {max_points!r}")
    if not (0 <= min_peak < 1):
        raise ValueError(f"min_peak must be in [0, 1), got {min_peak!r}")
    if min_spacing is None:
        min_spacing = 1e-6 * (grid[-1] - grid[0])
    if not min_spacing > 0:
        raise ValueError(f"min_spacing must be > 0, got {min_spacing!r}")

    ds = _solve_checked(solve, grid, dim, None)
    reference_attrs = dict(ds.attrs)
    solves, added = 1, []
    previous, stop = None, None
    bar = ProgressBar("resolve_peaks", max_rounds, unit="rounds at most")
    for round_ in range(max_rounds + 1):
        x = ds[dim].values
        curve_set = _curve_set(ds, curves, dim, zero_tol, x)
        rows = _assess(curve_set, previous, rtol, neighbour_ratio, min_peak)
        if all(r["converged"] or r["unbounded"] for r in rows):
            break
        if round_ == max_rounds:
            stop = f"max_rounds = {max_rounds}"
            break
        points = _new_points(x, rows, min_spacing)
        room = int(max_points) - x.size
        if not points:
            stop = f"min_spacing = {min_spacing:g} (or only already-solved values left to add)"
            break
        if room <= 0:
            stop = f"max_points = {max_points}"
            break
        points = points[:room]
        previous = _peak_table(curve_set, rows)
        ds = _merge(ds, _solve_checked(solve, np.sort(points), dim, reference_attrs), dim)
        solves += 1
        added.append(len(points))
        bar.update()
    bar.close()

    unresolved = [r for r in rows if not r["converged"] and not r["unbounded"]]
    unbounded = [r for r in rows if r["unbounded"]]

    def listed(selection):
        return [{k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()
                 if k not in ("bracket", "converged", "unbounded", "history")} for r in selection[:20]]

    record = {
        "dim": dim, "initial_points": int(grid.size), "final_points": int(ds.sizes[dim]), "solves": solves,
        "rounds": len(added), "added_per_round": added, "n_peaks": len(rows),
        "converged": not unresolved and not unbounded,
        "worst_neighbour_ratio": round(min((r["neighbour_ratio"] for r in rows), default=1.0), 4),
        "max_change": round(max((r["change"] for r in rows), default=0.0), 6),
        "rtol": rtol, "neighbour_ratio": neighbour_ratio, "stopped_by": stop,
        "unresolved": listed(unresolved), "n_unresolved": len(unresolved),
        "unbounded": listed(unbounded), "n_unbounded": len(unbounded),
    }
    ds.attrs["grid_refinement"] = json.dumps(record, sort_keys=True)
    if unresolved:
        names = "; ".join(f"{r['curve']} at {dim} = {r['at']:.6g} (neighbour ratio {r['neighbour_ratio']:.2f}, "
                          f"change {r['change']:.2%})" for r in unresolved[:5])
        more = f" and {len(unresolved) - 5} more" if len(unresolved) > 5 else ""
        warnings.warn(f"resolve_peaks stopped by {stop} with {len(unresolved)} of {len(rows)} peaks not resolved to "
                      f"rtol {rtol:g} / neighbour ratio {neighbour_ratio:g}: {names}{more}", PeakResolutionWarning,
                      stacklevel=2)
    if unbounded:
        names = "; ".join(f"{r['curve']} at {dim} = {r['at']:.6g} (height {r['height']:.4g})" for r in unbounded[:5])
        more = f" and {len(unbounded) - 5} more" if len(unbounded) > 5 else ""
        warnings.warn(f"resolve_peaks: {len(unbounded)} of {len(rows)} peaks grow without bound under refinement "
                      f"(x{POLE_GROWTH:g} over {POLE_ROUNDS} bisection rounds: an undamped resonance of the model, "
                      f"not refined further): {names}{more}", PeakResolutionWarning, stacklevel=2)
    return ds


def resolve_groups(solve, omega, groups, *, dim="omega", **kwargs):
    """:func:`resolve_peaks` of each group of a study on its own grid, merged into one dataset.

    For studies whose parts cost and peak differently (cheap strip theory with
    sharp 2D gap resonances beside a smooth, costly 3D solve): each group gets
    the frequencies its own curves need, instead of every group solving at the
    union of all peaks.

    Parameters
    ----------
    solve : callable
        ``solve(values, group) -> xarray.Dataset`` as in :func:`resolve_peaks`;
        the groups' datasets must not overlap in their data (e.g. each fills its
        own ``method`` entries).
    omega : array_like
        Initial grid of every group.
    groups : sequence
        Group keys (e.g. method names), passed to ``solve``.
    dim : str, default "omega"
    **kwargs
        Passed to :func:`resolve_peaks` (``curves``, ``rtol``, ``max_points``, ...).

    Returns
    -------
    xarray.Dataset
        The groups merged with an outer join along ``dim``: a group's variables
        are NaN at the other groups' extra values (:func:`peak_resolution` and
        :func:`seaload.plotting.line` skip them); ``attrs["grid_refinement"]`` is
        a JSON object ``{"groups": {group: record}}`` of the records of
        :func:`resolve_peaks`.
    """
    groups = list(groups)
    if not groups:
        raise ValueError("groups must not be empty")
    parts, records = [], {}
    for group in groups:
        ds = resolve_peaks(lambda values, group=group: solve(values, group), omega, dim=dim, **kwargs)
        records[str(group)] = json.loads(ds.attrs.pop("grid_refinement"))
        parts.append(ds)
    merged = xr.merge(parts, join="outer", compat="no_conflicts", combine_attrs="override")
    merged.attrs["grid_refinement"] = json.dumps({"groups": records})
    return merged.sortby(dim)


def _summary_line(r, prefix="", brief=False):
    status = "all converged" if r["converged"] else ", ".join(
        ([f"{r['n_unresolved']} NOT converged" + ("" if brief else f" (stopped by {r['stopped_by']})")]
         if r["n_unresolved"] else []) +
        ([f"{r['n_unbounded']} unbounded (undamped resonances)"] if r.get("n_unbounded") else []))
    if brief:
        return f"{prefix}{r['initial_points']} -> {r['final_points']} {r['dim']} values, {r['n_peaks']} peaks, {status}"
    return (f"{prefix}{r['initial_points']} -> {r['final_points']} {r['dim']} values in {r['rounds']} rounds "
            f"({r['solves']} solves); {r['n_peaks']} peaks, worst neighbour ratio {r['worst_neighbour_ratio']:.2f}, "
            f"largest height change {r['max_change']:.2%}; {status}")


def refinement_summary(ds, *, brief=False):
    """The refinement :func:`resolve_peaks` (one line) or :func:`resolve_groups` (a line per group) recorded in
    ``ds.attrs``, for a notebook's output; ``brief``: points, peaks and status only (no rounding-sensitive
    ratios or changes, for checked outputs)."""
    r = json.loads(ds.attrs["grid_refinement"])
    if "groups" in r:
        return "grid refinement:\n" + "\n".join(_summary_line(g, f"  {name}: ", brief) for name, g in r["groups"].items())
    return _summary_line(r, "grid refinement: ", brief)
