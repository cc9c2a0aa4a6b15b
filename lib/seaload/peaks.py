"""Peaks of sampled response curves: the grid maximum refined by the vertex of a parabola.

:func:`peak` reads the largest value of a curve and where it is; :func:`first_peak` the first local maximum
(a curve with several resonances).  Both refine the grid maximum by the vertex of the parabola through it and
its two neighbours, on a uniform grid only (on a non-uniform one the grid point is returned).
"""

import numpy as np

__all__ = ["peak", "first_peak"]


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
    i = int(np.nanargmax(y))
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
    y = np.asarray(da.values, float)
    inner = np.flatnonzero((y[1:-1] >= y[:-2]) & (y[1:-1] > y[2:])) + 1
    if inner.size == 0:
        return peak(da, dim)
    return peak(da.isel({dim: slice(0, inner[0] + 2)}), dim)
