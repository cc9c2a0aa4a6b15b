"""seaload.peaks: where sampled curves peak, against curves whose peak is known in closed form."""

import numpy as np
import pytest

import xarray as xr

from seaload.peaks import first_peak, log_peak, peak


def test_log_peak_recovers_a_parabola_vertex_in_log_x_on_a_geometric_grid():
    # y = 1 - (ln x - ln 0.64)^2 on a coarse geometric grid (25 points over 0.3-8): the three-point parabola in
    # ln x is exact, so the vertex is found to round-off (1e-9 is far above it, far below the grid step, 14 %)
    ratio = np.geomspace(0.3, 8.0, 25)
    y = 1.0 - (np.log(ratio) - np.log(0.64)) ** 2
    assert log_peak(ratio[::-1], y[::-1]) == pytest.approx(0.64, rel=1e-9)         # the order does not matter
    # a window that excludes the maximum returns the window's own largest value (its lower edge), unrefined
    assert log_peak(ratio, y, 1.0, 8.0) == ratio[ratio >= 1.0][0]


def test_log_peak_at_a_grid_end_or_on_a_convex_triple_is_the_grid_point():
    x = np.array([1.0, 2.0, 4.0])
    assert log_peak(x, [3.0, 2.0, 1.0]) == 1.0                  # maximum at the end of the grid
    assert log_peak(x, [1.0, 1.0, 1.0]) == 1.0                  # flat: no concave parabola, first maximum


def test_log_peak_refuses_an_empty_window():
    with pytest.raises(ValueError, match="no point"):
        log_peak([1.0, 2.0], [0.0, 1.0], 3.0, 4.0)


def test_nan_between_a_curves_own_samples_is_skipped():
    """A curve on its own grid inside a dataset stacked on the union of grids (grids.resolve_groups) has NaN at
    the other grids' values: the peak readers see its own samples only, with the same result as without."""
    x = np.linspace(0.5, 1.5, 11)
    y = 1.0 - (x - 1.03) ** 2
    own = xr.DataArray(y, dims="omega", coords={"omega": x})
    others = np.sort(np.concatenate([x, x[:-1] + 0.037]))
    stacked = own.reindex(omega=others)
    assert np.isnan(stacked.values).sum() == 10
    assert peak(stacked, "omega") == peak(own, "omega")
    assert first_peak(stacked, "omega") == first_peak(own, "omega")
    assert log_peak(stacked.omega.values, stacked.values) == log_peak(x, y)
