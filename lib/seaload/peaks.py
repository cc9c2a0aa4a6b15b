"""Peaks of sampled response curves: the grid maximum refined by the vertex of a parabola.

:func:`peak` reads the largest value of a curve and where it is; :func:`first_peak` the first local maximum
(a curve with several resonances).  Both refine the grid maximum by the vertex of the parabola through it and
its two neighbours, on a uniform grid only (on a non-uniform one the grid point is returned).
:func:`log_peak` reads where a curve on a geometric grid (wavelength ratios) peaks, with the parabola in
log x.
"""

import numpy as np

__all__ = ["peak", "first_peak", "log_peak"]


def peak(da, dim):
    """(abscissa, value) of the maximum of a real DataArray along ``dim`` (parabolic refinement on a uniform grid).

    Parameters
    ----------
    da : xarray.DataArray
        A real 1D curve on ``dim`` (NaN ignored).
    dim : str
        Its dimension (a coordinate with the abscissae).

    Returns
    -------
    tuple of float
        The vertex of the parabola through the grid maximum and its two neighbours when the maximum is
        interior, the parabola is concave and the three points are equally spaced; otherwise the grid point.
    """
    y = np.asarray(da.values, float)
    x = np.asarray(da[dim].values, float)
    ok = np.isfinite(y)            # a curve on its own grid inside a stacked dataset: NaN between its samples
    x, y = x[ok], y[ok]
    if y.size == 0:
        raise ValueError(f"curve {da.name!r} has no finite value along {dim!r}")
    i = int(np.argmax(y))
    if 0 < i < len(y) - 1:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        den = y0 - 2 * y1 + y2
        if den < 0 and np.isclose(x[i + 1] - x[i], x[i] - x[i - 1]):
            s = 0.5 * (y0 - y2) / den
            return float(x[i] + s * (x[i + 1] - x[i])), float(y1 - 0.25 * (y0 - y2) * s)
    return float(x[i]), float(y[i])


def first_peak(da, dim="omega"):
    """(abscissa, value) of the first local maximum of a real curve along ``dim`` (parabolic refinement).

    The curve's maximum if it has no interior local maximum.  :func:`peak` on the curve up to one point past
    the first local maximum.
    """
    da = da.isel({dim: np.flatnonzero(np.isfinite(np.asarray(da.values, float)))})
    y = np.asarray(da.values, float)
    inner = np.flatnonzero((y[1:-1] >= y[:-2]) & (y[1:-1] > y[2:])) + 1
    if inner.size == 0:
        return peak(da, dim)
    return peak(da.isel({dim: slice(0, inner[0] + 2)}), dim)


def log_peak(x, y, lo=None, hi=None):
    """Abscissa of the largest ``y`` with ``lo <= x <= hi``, refined by a parabola in log x.

    The grid maximum is refined with the parabola through it and its two neighbours in log x (exact for a
    peak that is parabolic in log x, as on the geometric wavelength grids of papers B and C); at the ends of
    the window, or where the parabola is not concave, the grid abscissa is returned.

    Parameters
    ----------
    x : array_like
        Abscissae > 0 (any order), e.g. lambda / L.
    y : array_like
        Values at ``x`` (NaN ignored).
    lo, hi : float, optional
        Window on ``x`` (inclusive).

    Returns
    -------
    float
        The abscissa of the peak, in the units of ``x``.
    """
    r = np.asarray(x, float)
    y = np.asarray(y, float)
    order = np.argsort(r)
    r, y = r[order], y[order]
    keep = np.isfinite(y)
    if lo is not None:
        keep &= r >= lo
    if hi is not None:
        keep &= r <= hi
    r, y = r[keep], y[keep]
    if len(r) == 0:
        raise ValueError("no point of the curve in the window")
    i = int(np.argmax(y))
    if i == 0 or i == len(r) - 1:
        return float(r[i])
    x = np.log(r[i - 1:i + 2])
    c = np.polyfit(x, y[i - 1:i + 2], 2)
    if c[0] >= 0:
        return float(r[i])
    return float(np.exp(np.clip(-c[1] / (2 * c[0]), x[0], x[2])))
