"""Figures of the workbook in one consistent style, axes labelled from the datasets' attrs.

Every notebook draws through these helpers and saves with :func:`save_figure`,
so a style change is made once.  The Agg backend is used when no display is
present (matplotlib's own fallback); PNG files are written atomically and
carry no time stamp.
"""

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from . import paths
from .io.atomic import atomic_write

STYLE = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.6,
    "legend.frameon": False,
    "font.size": 10,
}

#: one line style per method, so every figure of the workbook reads the same way
METHOD_STYLES = {
    "3D": {"color": "k", "linestyle": "-"},
    "Capytaine": {"color": "k", "linestyle": "-"},
    "BEM": {"color": "C0", "linestyle": "-"},
    "BEM (irregular frequencies removed)": {"color": "C0", "linestyle": "-"},
    "BEM (ordinary)": {"color": "C3", "linestyle": "--"},
    "eigenfunction": {"color": "C1", "linestyle": ":", "marker": "o", "markersize": 3},
    "strip": {"color": "C2", "linestyle": "--"},
    "Morison": {"color": "C4", "linestyle": "-."},
    "paper": {"color": "0.5", "linestyle": "none", "marker": "s", "markersize": 4},
}


def label(da, name=None):
    """Axis label ``"long_name [units]"`` from a DataArray's attrs (xarray's convention)."""
    text = name or da.attrs.get("long_name", da.name or "")
    units = da.attrs.get("units")
    return f"{text} [{units}]" if units and units != "1" else text


def figure(nrows=1, ncols=1, *, width=None, height=None, **kwargs):
    """A new figure in the workbook style; returns ``(fig, axes)`` (axes squeezed like ``plt.subplots``)."""
    with plt.rc_context(STYLE):
        w, h = STYLE["figure.figsize"]
        fig, axes = plt.subplots(
            nrows, ncols, figsize=(width or w * min(ncols, 2) * 0.8 + w * 0.2, height or h * nrows * 0.85 + h * 0.15),
            constrained_layout=True, **kwargs,
        )
    for ax in np.atleast_1d(axes).ravel():
        for key in ("axes.grid",):
            ax.grid(STYLE[key], alpha=STYLE["grid.alpha"])
        ax.spines[["top", "right"]].set_visible(False)
    return fig, axes


def plot_finite(ax, x, y, *args, **kwargs):
    """``ax.plot`` of the finite samples of ``y`` only, so that a curve sampled on its own grid inside a dataset
    stacked on the union of several grids (NaN at the others' values, e.g. :func:`seaload.grids.resolve_groups`)
    is drawn as one line rather than broken at every NaN.  Returns the list of lines."""
    x, y = np.asarray(x), np.asarray(y)
    ok = np.isfinite(y) & np.isfinite(x) if np.issubdtype(x.dtype, np.number) else np.isfinite(y)
    return ax.plot(x[ok], y[ok], *args, **kwargs)


def robust_top(x, y, *, log_x=False, n=2000, fraction=0.995):
    """Upper axis limit that a curve's narrow spikes do not set: the ``fraction`` quantile of the curve
    resampled uniformly (in log x if ``log_x``) on ``n`` points by linear interpolation.

    On a peak-resolved grid the samples crowd around resonances, so a quantile of the samples themselves
    would follow the spikes; on a uniform resample a spike narrower than ``1 - fraction`` of the axis
    (an undamped resonance, a 2D gap mode) is left out and the rest of the curve sets the scale.
    Returns NaN for a curve with fewer than two finite samples.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2:
        return np.nan
    x, y = x[ok], y[ok]
    order = np.argsort(x)
    x, y = x[order], y[order]
    u = np.log(x) if log_x else x
    grid = np.linspace(u[0], u[-1], n)
    return float(np.quantile(np.interp(grid, u, y), fraction))


def line(ax, da, x, *, method=None, xlabel=None, ylabel=None, **kwargs):
    """Plot DataArray ``da`` against its coordinate ``x`` on ``ax``, labelled from attrs.

    ``method`` picks the line style from :data:`METHOD_STYLES` and is the legend
    label unless ``label`` is given.  Non-finite samples are skipped (:func:`plot_finite`).
    """
    style = dict(METHOD_STYLES.get(method, {})) if method else {}
    style.update(kwargs)
    style.setdefault("label", method)
    xs = da[x].values
    plot_finite(ax, xs, np.asarray(da.values), **style)
    ax.set_xlabel(xlabel or label(da[x]))
    ax.set_ylabel(ylabel or label(da))
    return ax


def shared_legend(fig, axes=None, *, fontsize=8, max_columns=4):
    """One legend for a whole figure, below its panels, where it covers no curve.

    Collects the labelled lines of every panel in order of first appearance
    (one entry per label), removes the panels' own legends and places the
    result outside the axes (``constrained_layout`` makes room for it), so a
    multi-panel figure explains every line style and marker once.

    Returns the legend, or ``None`` if no line is labelled.
    """
    axes = np.atleast_1d(fig.axes if axes is None else axes).ravel()
    entries = {}
    for ax in axes:
        if ax.get_legend() is not None:
            ax.get_legend().remove()
        if not ax.get_visible():
            continue
        for handle, text in zip(*ax.get_legend_handles_labels()):
            if text and not text.startswith("_") and text not in entries:
                entries[text] = handle
    if not entries:
        return None
    return fig.legend(list(entries.values()), list(entries), loc="outside lower center",
                      ncols=min(len(entries), max_columns), fontsize=fontsize)


def mark_frequencies(ax, values, *, text=None, **kwargs):
    """Vertical dotted lines at ``values`` (e.g. predicted irregular frequencies), in x-axis units."""
    style = {"color": "0.4", "linestyle": ":", "linewidth": 1.0}
    style.update(kwargs)
    values = np.atleast_1d(np.asarray(values, float))
    for i, v in enumerate(values[np.isfinite(values)]):
        ax.axvline(v, label=text if i == 0 else None, **style)
    return ax


def save_figure(fig, stem, *, folder=None):
    """Save ``fig`` as ``<folder>/<stem>.png`` atomically (default folder :data:`seaload.paths.FIGURES`).

    Returns the path written.  The PNG has no time stamp and a fixed dpi, so
    the same figure gives the same file.
    """
    folder = Path(folder) if folder is not None else paths.FIGURES
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{stem}.png"
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=STYLE["savefig.dpi"], metadata={"Software": None}))
    return path


def coefficient_panels(curves, pairs, x, *, ncols=4, xlabel=None, marks=None, mark_label=None, titles=None):
    """A grid of coefficient curves: one panel per (variable, influenced, radiating) triple, one line per method.

    Parameters
    ----------
    curves : dict
        ``{label: dataset}``; the label picks the line style from
        :data:`METHOD_STYLES` (a label like ``"BEM d/h=3"`` uses the style of
        its first word) and the datasets share the layout of
        :func:`seaload.solve_section`.
    pairs : list of (variable, influenced_dof, radiating_dof)
    x : str or callable
        Name of the coordinate on the horizontal axis, or ``f(ds) -> array``.
    marks : array_like, optional
        x positions of vertical marker lines (e.g. predicted irregular frequencies).
    """
    n = len(pairs)
    ncols = min(ncols, n)
    nrows = int(np.ceil(n / ncols))
    fig, axes = figure(nrows, ncols, width=3.3 * ncols, height=2.7 * nrows)
    axes = np.atleast_1d(axes).ravel()
    for ax, (var, i, j) in zip(axes, pairs):
        for lab, ds in curves.items():
            da = ds[var].sel(influenced_dof=i, radiating_dof=j)
            xs = ds[x].values if isinstance(x, str) else np.asarray(x(ds))
            style = dict(METHOD_STYLES.get(lab, METHOD_STYLES.get(str(lab).split(" ")[0], {})))
            style.setdefault("label", lab)
            if "color" in style and len(curves) > len({str(k).split(" ")[0] for k in curves}):
                style.pop("color")
            plot_finite(ax, xs, da.values, **style)
        short = {"added_mass": "a", "radiation_damping": "b"}.get(var, var)
        idx = {"Surge": 1, "Sway": 2, "Heave": 3, "Roll": 4, "Pitch": 5, "Yaw": 6}
        ax.set_title((titles or {}).get((var, i, j), f"{short}{idx[i]}{idx[j]}"))
        ax.set_xlabel(xlabel or (label(ds[x]) if isinstance(x, str) else ""))
        if marks is not None:
            lo, hi = ax.get_xlim()
            m = np.asarray(marks, float)
            mark_frequencies(ax, m[(m >= lo) & (m <= hi)], text=mark_label)
    for ax in axes[n:]:
        ax.set_visible(False)
    shared_legend(fig, axes)
    return fig, axes


_DOF_INDEX = {"Surge": 1, "Sway": 2, "Heave": 3, "Roll": 4, "Pitch": 5, "Yaw": 6}


def family_panels(ds, pairs, x, *, family, style, ncols=4, xlabel=None, family_label=None, logscale=False):
    """Coefficient panels with one colour per value of ``family`` (e.g. depth ratio) and one line style per ``style`` (method).

    Parameters
    ----------
    ds : xarray.Dataset
        Variables on (style, family, i, influenced_dof, radiating_dof), the
        abscissa ``x`` a coordinate on (family, i) or (i,).
    pairs : list of (variable, influenced_dof, radiating_dof)
    x : str
        Name of the abscissa coordinate.
    family, style : str
        Dimension names.
    """
    n = len(pairs)
    ncols = min(ncols, n)
    nrows = int(np.ceil(n / ncols))
    fig, axes = figure(nrows, ncols, width=3.3 * ncols, height=2.8 * nrows)
    axes = np.atleast_1d(axes).ravel()
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (var, i, j) in zip(axes, pairs):
        for s_index, s_value in enumerate(ds[style].values):
            base = dict(METHOD_STYLES.get(str(s_value), {}))
            base.pop("color", None)
            for f_index, f_value in enumerate(ds[family].values):
                sub = ds.sel({style: s_value, family: f_value})
                da = sub[var].sel(influenced_dof=i, radiating_dof=j)
                xs = sub[x].values
                ok = np.isfinite(da.values) & np.isfinite(xs)
                lab = f"{family_label or family} = {f_value:g}" if s_index == 0 else None
                if s_index > 0 and f_index == 0:
                    lab = str(s_value)
                ax.plot(xs[ok], da.values[ok], color=colours[f_index % len(colours)], label=lab, **base)
        short = {"added_mass": "a", "radiation_damping": "b"}.get(var, var)
        ax.set_title(f"{short}{_DOF_INDEX[i]}{_DOF_INDEX[j]}")
        ax.set_xlabel(xlabel or label(ds[x]))
        if logscale:
            ax.set_xscale("log")
            ax.set_yscale("log")
    for ax in axes[n:]:
        ax.set_visible(False)
    shared_legend(fig, axes)
    return fig, axes


#: line styles of the methods and drift routes in :func:`curve_panels`
CURVE_STYLES = {
    "3d": {"linestyle": "-"},
    "strip": {"linestyle": "--"},
    "far_field": {"linestyle": "-"},
    "near_field": {"linestyle": "none", "marker": "o", "markersize": 3},
    "middle_field": {"linestyle": "none", "marker": "x", "markersize": 4},
}


#: legend names of those values: one vocabulary across the workbook's figures (:data:`seaload.plotting.METHOD_STYLES`)
CURVE_LABELS = {"3d": "3D", "strip": "strip", "far_field": "far field", "near_field": "near field",
                "middle_field": "middle field"}

#: A panel whose largest value is below this fraction of the figure's largest is drawn as zero: it vanishes by
#: symmetry and what the solver returns there is round-off (|f6| of a square barge at 45 deg: 1e-7 of |f1|).
ROUND_OFF_FRACTION = 1e-6


def curve_panels(panels, *, x, family=None, family_label=None, style=None, ncols=3, xlabel=None):
    """A grid of curve panels: one colour per ``family`` value, one line style per ``style`` value.

    Parameters
    ----------
    panels : list of (title, DataArray) or (title, DataArray, reference)
        Each DataArray (real) has dimension ``x`` and optionally ``family``
        and ``style``.  A ``reference`` (e.g. a long-wave limit) is a DataArray along ``x``
        (and optionally ``family``) drawn as thin dotted lines in the family's colour, labelled by its
        ``long_name`` attribute.
    x : str
        Abscissa dimension (e.g. ``"omega"`` or ``"ka"``).
    family : str, optional
        Drawn as colours: a dimension, or a 1-D coordinate along one.
    style : str, optional
        Dimension drawn as line styles (:data:`CURVE_STYLES`).
    """
    n = len(panels)
    ncols = min(ncols, n)
    nrows = int(np.ceil(n / ncols))
    fig, axes = figure(nrows, ncols, width=3.4 * ncols, height=2.7 * nrows, squeeze=False)
    axes = axes.ravel()
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    scale = max(float(np.nanmax(np.abs(p[1].values))) if np.isfinite(p[1].values).any() else 0.0 for p in panels)
    ylabels = []
    for ax, (title, da, *reference) in zip(axes, panels):
        if np.isfinite(da.values).any() and float(np.nanmax(np.abs(da.values))) < ROUND_OFF_FRACTION * scale:
            da = xr.zeros_like(da).where(np.isfinite(da))
            title = f"{title} = 0 (round-off)"
        styles = da[style].values if style and style in da.dims else [None]
        # the family may be a dimension or a 1-D coordinate along one (e.g. d/a along water_depth)
        family_dim = None
        if family and family in da.coords:
            family_dim = family if family in da.dims else da[family].dims[0]
        families = da[family].values if family_dim else [None]
        for si, s in enumerate(styles):
            for fi, f in enumerate(families):
                sub = da if s is None else da.sel({style: s})
                if family_dim:
                    sub = sub.isel({family_dim: fi})
                if sub.dims != (x,):
                    raise ValueError(f"panel {title!r}: curves must be 1-D along {x!r}, got dims {sub.dims}")
                lab = None
                if si == 0 and f is not None:
                    lab = f"{family_label or family} = {f:g}"
                if fi == 0 and s is not None:
                    name = CURVE_LABELS.get(str(s), str(s))
                    lab = f"{lab}, {name}" if lab else name
                plot_finite(ax, sub[x].values, sub.values, color=colours[fi % len(colours)], label=lab,
                        **CURVE_STYLES.get(str(s), {}))
        for ref in reference:
            _plot_reference(ax, ref, x, family_dim, colours)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(xlabel or x)
        ylabels.append(label(da) if da.attrs.get("long_name") else "")
    if len(set(ylabels)) == 1 and ylabels[0]:       # one quantity in every panel: its definition once
        fig.supylabel(ylabels[0], fontsize=8)
    else:
        for ax, text in zip(axes, ylabels):
            ax.set_ylabel(text, fontsize=8)
    for ax in axes[n:]:
        ax.set_visible(False)
    shared_legend(fig, axes)
    return fig, axes


def _plot_reference(ax, ref, x, family_dim, colours):
    """Dotted reference curves (one per family value when ``ref`` has the family dimension); the first line."""
    label = ref.attrs.get("long_name", "reference")
    if family_dim and family_dim in ref.dims:
        lines = [ax.plot(ref.isel({family_dim: fi})[x].values, ref.isel({family_dim: fi}).values, ":", lw=1.0,
                         color=colours[fi % len(colours)], label=label if fi == 0 else None)[0]
                 for fi in range(ref.sizes[family_dim])]
        return lines[0]
    return ax.plot(ref[x].values, np.broadcast_to(ref.values, ref[x].shape), ":", lw=1.0, color="k", label=label)[0]
