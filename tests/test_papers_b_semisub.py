"""Paper B driver: one peak-resolved lambda/L grid per method (seaload.papers.b.semisub, seaload.grids)."""

import json
import warnings

import numpy as np

from seaload import grids, plotting
from seaload.papers.b import semisub


def test_each_method_on_its_own_grid_and_the_figure_curves_resolved():
    """Strip theory and Morison (cheap) refined separately around the peaks of the curves paper B draws for the
    SWATH: the merged study holds each method on its own grid (NaN elsewhere, never a NaN at its own samples),
    the first grid inside every method's grid, and every figure curve's peaks either resolved (both neighbours
    >= 75 % of the peak, the refinement's own test) or listed in the record as unresolved/unbounded."""
    r0 = np.geomspace(0.4, 4.0, 7)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        study = grids.resolve_groups(lambda r, m: semisub.paper_b_study("swath", r, [60, 90], methods=(m,), n_stations=6),
                                     r0, ("strip", "morison"), dim="lambda_over_L", curves=semisub.figure_curves("swath"),
                                     max_points=28)
    record = json.loads(study.attrs["grid_refinement"])["groups"]
    x = study.lambda_over_L.values
    for m in ("strip", "morison"):
        own = np.isfinite(study.RAO.sel({"method": m}).isel(heading=0, radiating_dof=2).values)
        assert own.sum() == record[m]["final_points"] and np.all(np.isin(r0, x[own]))
    # the two grids differ where the two models peak differently (the test is not trivially one grid)
    assert record["strip"]["final_points"] != record["morison"]["final_points"] or len(x) > record["strip"]["final_points"]
    rows = grids.peak_resolution(study, dim="lambda_over_L", curves=semisub.figure_curves("swath"))
    bad = [r for r in rows if r["worst_ratio"] < 0.75]
    reported = sum(g["n_unresolved"] + g["n_unbounded"] for g in record.values())
    assert len(bad) <= reported                    # every unresolved figure curve is one the record admits


def test_robust_top_ignores_a_narrow_spike_but_not_a_broad_peak():
    """The axis scale of B's panels: a spike 1 % of the log axis wide and 100x the curve is left out; a broad
    peak sets the scale."""
    x = np.geomspace(0.25, 8.0, 400)
    broad = np.exp(-np.log(x / 1.3) ** 2)
    spike = broad + 100.0 * (np.abs(np.log(x / 0.5)) < 0.005 * np.log(32))
    assert 0.9 < plotting.robust_top(x, broad, log_x=True, fraction=0.95) <= 1.0
    assert plotting.robust_top(x, spike, log_x=True, fraction=0.95) < 1.01
    assert np.isnan(plotting.robust_top([1.0], [2.0]))
