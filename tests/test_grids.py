"""seaload.grids: peak-resolving frequency grids, against analytic curves and one 2D twin-hull gap resonance.

The references are independent of the refinement: closed-form maxima (damped oscillator), the analytic
function evaluated on a dense grid (two close Lorentzians), and a dense direct 2D solve around the gap
resonance.
"""

import json
import warnings

import numpy as np
import pytest
import xarray as xr

from seaload.grids import PeakResolutionWarning, interior_maxima, peak_resolution, refinement_summary, resolve_peaks

COARSE = np.linspace(0.2, 2.0, 10)  # rad/s: the coarse 10-point start of every analytic case


def oscillator(omega, wn, zeta):
    """Complex RAO of a damped oscillator per unit static response: 1 / (1 - r^2 - 2 i zeta r), r = omega / wn."""
    r = omega / wn
    return 1.0 / (1.0 - r**2 - 2j * zeta * r)


def lorentzian(omega, w0, width):
    return width**2 / ((omega - w0) ** 2 + width**2)


class Recorder:
    """A solve that records the frequencies of every call."""

    def __init__(self, function, **extra_dims):
        self.function, self.calls, self.extra_dims = function, [], extra_dims

    def __call__(self, omega):
        self.calls.append(np.array(omega))
        return xr.Dataset({"rao": ("omega", self.function(omega))}, coords={"omega": omega})


def record(ds):
    return json.loads(ds.attrs["grid_refinement"])


@pytest.mark.parametrize("wn, zeta", [(1.2345, 0.01), (1.2345, 0.005), (0.777, 0.02), (1.9, 0.002)])
def test_damped_oscillator_peak_height_within_1_percent(wn, zeta):
    solve = Recorder(lambda w: oscillator(w, wn, zeta))
    ds = resolve_peaks(solve, COARSE)
    exact = 1.0 / (2 * zeta * np.sqrt(1 - zeta**2))  # max |RAO|, at r = sqrt(1 - 2 zeta^2)
    coarse = np.abs(oscillator(COARSE, wn, zeta)).max()
    assert coarse < 0.6 * exact  # the start misses the peak by > 40 % (measured 45-96 %): the test is not trivial
    height = float(abs(ds.rao).max())
    assert abs(height / exact - 1) < 0.01  # the 1 % of issue 12 (measured 0.00-0.58 %)
    r = record(ds)
    assert r["converged"] and r["n_peaks"] == 1
    # cost bound: a peak n times narrower than the spacing needs ~log2(n) + 2 bisection rounds of 2 points
    # (measured 20-24 points, 6-8 solves for zeta 0.02 ... 0.002, spacing 0.2 rad/s)
    assert r["solves"] == len(solve.calls) <= 10 and r["final_points"] <= 30
    assert peak_resolution(ds)[0]["worst_ratio"] >= 0.75


def test_two_close_peaks_both_resolved():
    def y(w):
        return lorentzian(w, 1.0123, 0.01) + 0.8 * lorentzian(w, 1.0723, 0.01)  # 6 half-widths apart, off the grid

    assert y(COARSE).max() < 0.5  # the 10-point start sees neither peak (both ~1)
    ds = resolve_peaks(lambda w: xr.Dataset({"y": ("omega", y(w))}, coords={"omega": w}), COARSE)
    dense = np.linspace(0.9, 1.2, 600_001)  # the analytic function itself, 5e-7 rad/s spacing
    true = y(dense)[interior_maxima(y(dense))]
    found = ds.y.values[interior_maxima(ds.y.values)]
    assert len(true) == len(found) == 2
    np.testing.assert_allclose(found, true, rtol=0.01)  # issue 12's 1 % (measured -0.03 % and -0.13 %, 32 points)
    assert record(ds)["converged"]


def test_no_interior_peak_no_refinement():
    solve = Recorder(lambda w: 1.0 / (1.0 + w**2))  # monotone: maxima only at the end of the range
    ds = resolve_peaks(solve, COARSE)
    assert len(solve.calls) == 1 and ds.sizes["omega"] == COARSE.size
    r = record(ds)
    assert r["rounds"] == 0 and r["n_peaks"] == 0 and r["converged"]


def test_symmetry_zero_curve_is_ignored():
    def solve(w):
        peaky = np.abs(np.sin(37 * w))  # many under-resolved maxima
        data = np.stack([1.0 / (1 + w**2), scale * peaky], axis=1)
        return xr.Dataset({"f": (("omega", "dof"), data)}, coords={"omega": w, "dof": ["Heave", "Yaw"]})

    scale = 1e-9  # |f6| of a square barge at 45 deg: round-off, 1e-9 of the variable's scale
    ds = resolve_peaks(solve, COARSE)
    assert ds.sizes["omega"] == COARSE.size and record(ds)["n_peaks"] == 0
    assert peak_resolution(ds) == []
    scale = 1e-3  # a small but real component is resolved (control: the zero_tol threshold does it)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PeakResolutionWarning)
        ds = resolve_peaks(solve, COARSE)
    assert record(ds)["n_peaks"] > 0 and ds.sizes["omega"] > COARSE.size
    assert all(p["curve"] == "f[dof=Yaw]" for p in peak_resolution(ds))


def test_solves_only_new_frequencies_and_merges_them_in_order():
    solve = Recorder(lambda w: oscillator(w, 1.2345, 0.01))
    ds = resolve_peaks(solve, COARSE)
    asked = np.concatenate(solve.calls)
    np.testing.assert_array_equal(solve.calls[0], COARSE)
    assert len(np.unique(asked)) == len(asked)  # no frequency solved twice
    np.testing.assert_array_equal(np.sort(asked), ds.omega.values)  # every solved frequency is in the result
    assert np.all(np.diff(ds.omega.values) > 0)
    np.testing.assert_array_equal(ds.rao.values, oscillator(ds.omega.values, 1.2345, 0.01))  # merged in order


def test_extra_dims_and_curves_selection():
    def solve(w):
        data = np.stack([oscillator(w, 1.2345, 0.01), oscillator(w, 0.9, 0.05)], axis=1)
        return xr.Dataset({"rao": (("omega", "wave_direction"), data), "phase_free": ("omega", np.ones_like(w))},
                          coords={"omega": w, "wave_direction": [0.0, np.pi / 2]})

    ds = resolve_peaks(solve, COARSE, curves=lambda ds: ds.rao.sel(wave_direction=np.pi / 2))
    assert record(ds)["n_peaks"] == 1 and abs(float(ds.omega[abs(ds.rao.isel(wave_direction=1)).argmax("omega")]) - 0.9) < 0.01
    ds = resolve_peaks(solve, COARSE)  # default: both headings
    checked = {p["curve"]: p["worst_ratio"] for p in peak_resolution(ds)}
    assert set(checked) == {"rao[wave_direction=0.0]", "rao[wave_direction=1.570796]"}
    assert min(checked.values()) >= 0.75


def test_deterministic():
    def solve(w):
        return xr.Dataset({"y": ("omega", lorentzian(w, 1.0, 0.01) + 0.8 * lorentzian(w, 1.06, 0.01))}, coords={"omega": w})

    a, b = resolve_peaks(solve, COARSE), resolve_peaks(solve, COARSE)
    np.testing.assert_array_equal(a.omega.values, b.omega.values)
    assert a.attrs["grid_refinement"] == b.attrs["grid_refinement"]
    assert refinement_summary(a).startswith("grid refinement: 10 -> ")


def test_extra_seeds_a_peak_the_grid_steps_over():
    def y(w):
        return 0.5 * w + lorentzian(w, 1.3123, 1e-3)  # 2e-3 rad/s wide, on a rising baseline

    def solve(w):
        return xr.Dataset({"y": ("omega", y(w))}, coords={"omega": w})

    blind = resolve_peaks(solve, COARSE)
    assert blind.sizes["omega"] == COARSE.size  # no sample on it: invisible (documented)
    ds = resolve_peaks(solve, COARSE, extra=[1.3125])  # a prediction 2e-4 rad/s off
    w_true = 1.3123  # + 0.5 w shifts the maximum by 0.25 width^2 ~ 2.5e-7: below this test's 1e-4
    peak = int(np.argmax(ds.y.values))
    assert abs(float(ds.omega[peak]) - w_true) < 1e-4
    assert abs(float(ds.y[peak]) / y(w_true) - 1) < 0.01 and record(ds)["converged"]


def test_warns_when_max_points_too_small():
    solve = Recorder(lambda w: oscillator(w, 1.2345, 0.005))
    with pytest.warns(PeakResolutionWarning, match=r"max_points = 12 .*rao at omega = 1\.2"):
        ds = resolve_peaks(solve, COARSE, max_points=12)
    r = record(ds)
    assert not r["converged"] and r["final_points"] <= 12 and r["stopped_by"] == "max_points = 12"
    assert r["unresolved"][0]["curve"] == "rao"


def test_jump_at_a_maximum_is_reported_not_resolved():
    def solve(w):  # rises to 1 at omega = 1.2345 and drops to 0.2: a step, no refinement resolves it
        return xr.Dataset({"y": ("omega", np.where(w < 1.2345, w / 1.2345, 0.2))}, coords={"omega": w})

    with pytest.warns(PeakResolutionWarning, match="min_spacing"):
        ds = resolve_peaks(solve, COARSE, max_points=200, max_rounds=40)
    worst = peak_resolution(ds)[0]
    assert worst["worst_ratio"] < 0.75 and abs(worst["at"] - 1.2345) < 1e-5


def test_kink_at_a_maximum_error_bounded_by_the_neighbour_ratio():
    """A kink is not a parabola: its accepted height is bounded by the neighbour test only (module notes)."""
    def solve(w):
        return xr.Dataset({"y": ("omega", 1.0 - np.abs(w - 1.2345))}, coords={"omega": w})

    ds = resolve_peaks(solve, COARSE)
    worst = peak_resolution(ds)[0]["worst_ratio"]
    error = 1.0 - float(ds.y.max())
    assert record(ds)["converged"] and 0 < error <= (1 - worst) / 2  # measured 3.5 % with ratio 0.86 (bound 7 %)
    ds = resolve_peaks(solve, COARSE, neighbour_ratio=0.98)  # bound 1 %
    assert record(ds)["converged"] and 1.0 - float(ds.y.max()) <= 0.01


def test_peak_resolution_of_given_samples():
    da = xr.DataArray([[0.0, 1.0, 3.0, 2.0, 0.0], [0.0, 1.0, 3.0, np.nan, 0.0]], dims=("case", "omega"),
                      coords={"case": ["a", "b"], "omega": [1.0, 2.0, 3.0, 4.0, 5.0]}, name="v")
    out = peak_resolution(da)
    # b: the NaN is dropped, the neighbours of 3 are 1 and the 0 at omega = 5 (an outer join's NaN, a removed spike)
    assert out == [{"curve": "v[case=a]", "n_peaks": 1, "worst_ratio": 1.0 / 3.0, "at": 3.0},
                   {"curve": "v[case=b]", "n_peaks": 1, "worst_ratio": 0.0, "at": 3.0}]
    reversed_order = da.isel(omega=slice(None, None, -1))  # sorted along the index coordinate first
    assert peak_resolution(reversed_order) == out


@pytest.mark.parametrize("omega, message", [
    ([0.5, 1.0], "at least 3"),
    ([0.5, 1.0, 1.0, 2.0], "strictly increasing"),
    ([1.0, 0.5, 2.0], "strictly increasing"),
    ([-0.5, 1.0, 2.0], "> 0"),
    ([0.5, np.nan, 2.0], "non-finite"),
    ([[0.5, 1.0, 2.0]], "1-D"),
])
def test_bad_grid(omega, message):
    with pytest.raises(ValueError, match=message):
        resolve_peaks(Recorder(np.sin), omega)


def test_bad_solve_and_options():
    def wrong_grid(w):
        return xr.Dataset({"y": ("omega", np.sin(w))}, coords={"omega": w * 1.01})

    with pytest.raises(ValueError, match="returned"):
        resolve_peaks(wrong_grid, COARSE)
    with pytest.raises(ValueError, match="max_points"):
        resolve_peaks(Recorder(np.sin), COARSE, max_points=5)
    with pytest.raises(ValueError, match="rtol"):
        resolve_peaks(Recorder(np.sin), COARSE, rtol=0.0)

    def panel_size_follows_omega(w):  # solve_section's automatic panelling does this: merged curves would mix meshes
        ds = xr.Dataset({"y": ("omega", np.abs(oscillator(w, 1.2345, 0.01)))}, coords={"omega": w})
        return ds.assign_attrs(panel_size=float(1 / w.max()))

    with pytest.raises(ValueError, match="panel_size"):
        resolve_peaks(panel_size_follows_omega, COARSE)


def test_twin_hull_gap_resonance_converges():
    """2D panel method, two 1 m x 1 m rectangles 0.2 m apart: the heave damping's gap (piston) resonance.

    Measured: the 10-point grid's largest b33 is 5.7e3 N s/m^2, the resolved peak 3.76e4 at 2.8316 rad/s
    (32 points, 9 solves, ~2 s, plus ~10 s of numba compilation that the test_sections_* tests share in the
    full suite: conftest gives every pytest session an empty cache); a dense direct solve over 2.80-2.87
    rad/s (every 2e-3 rad/s) peaks 0.08 % higher (3.762e4).
    """
    from seaload import sections
    from seaload.sections import solve_section

    twin = sections.multi_hull(sections.rectangle(1.0, 1.0, n_panels=24), [-0.6, 0.6])  # fixed mesh: 48 panels

    def b33(ds):
        return ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave")

    coarse = np.linspace(1.0, 5.0, 10)
    ds = resolve_peaks(lambda w: solve_section(twin, w), coarse, curves=b33)
    r = record(ds)
    assert r["converged"] and r["final_points"] <= 40  # measured 32
    height = float(abs(b33(ds)).max())
    dense_w = np.linspace(2.80, 2.87, 36)  # the peak at 2.83 rad/s is 2.6e-2 rad/s wide at half height
    dense = float(abs(b33(solve_section(twin, dense_w))).max())
    # 1 %: issue 12; the dense grid's own sampling error is < 0.5 % at 2e-3 rad/s spacing (parabola correction)
    assert abs(height / dense - 1) < 0.01
    assert float(abs(b33(ds.sel(omega=coarse))).max()) < 0.3 * dense  # the uniform coarse grid misses it by > 70 %
    assert peak_resolution(b33(ds))[0]["worst_ratio"] >= 0.75


def test_curves_of_the_same_variable_are_told_apart():
    """Two selections of one variable (``.sel(removal=...)``) are two curves: labelled by the scalar coordinate."""
    def solve(w):
        data = np.stack([np.abs(oscillator(w, 1.2345, 0.01)), np.abs(oscillator(w, 0.9, 0.02))])
        return xr.Dataset({"b": (("removal", "omega"), data)}, coords={"removal": ["ordinary", "removed"], "omega": w})

    ds = resolve_peaks(solve, COARSE, curves=lambda ds: [ds.b.sel(removal="ordinary"), ds.b.sel(removal="removed")])
    r = record(ds)
    assert r["converged"] and r["n_peaks"] == 2
    labels = [p["curve"] for p in peak_resolution(ds, curves=lambda ds: [ds.b.sel(removal=m) for m in ("ordinary", "removed")])]
    assert labels == ["b[removal=ordinary]", "b[removal=removed]"]


def test_min_peak_leaves_small_humps_alone():
    def y(w):  # a resonance and a 3 % hump far from it
        return lorentzian(w, 0.7, 0.01) + 0.03 * lorentzian(w, 1.6543, 0.005)

    def solve(w):
        return xr.Dataset({"y": ("omega", y(w))}, coords={"omega": w})

    grid = np.linspace(0.2, 2.0, 19)  # the hump is on the grid's 1.6 and 1.7 flanks: an interior maximum
    full = resolve_peaks(solve, grid)
    cheap = resolve_peaks(solve, grid, min_peak=0.05)
    assert record(full)["n_peaks"] == 2 and record(cheap)["n_peaks"] == 1
    assert cheap.sizes["omega"] < full.sizes["omega"]
    assert abs(float(cheap.y.max()) / y(0.7) - 1) < 0.01  # the resonance itself is still resolved
    hump = [p for p in peak_resolution(cheap) if p["n_peaks"] == 2]
    assert hump and hump[0]["worst_ratio"] < 0.75  # and the check still sees the unresolved hump


def test_any_abscissa_dimension():
    """Paper B's studies are on lambda / L, paper D's on ka: the same refinement on another dimension name."""
    def solve(ratio):
        return xr.Dataset({"rao": ("lambda_over_L", oscillator(ratio, 1.2345, 0.01))}, coords={"lambda_over_L": ratio})

    ds = resolve_peaks(solve, COARSE, dim="lambda_over_L")
    assert record(ds)["converged"] and record(ds)["dim"] == "lambda_over_L"
    assert abs(float(abs(ds.rao).max()) * 2 * 0.01 * np.sqrt(1 - 0.01**2) - 1) < 0.01
    with pytest.raises(ValueError, match="no dimension 'omega'"):
        peak_resolution(ds)


def test_round_off_noise_on_a_flat_curve_costs_no_points():
    """A flat curve with round-off noise (1e-7) gets new maxima wherever samples are added for another curve's
    resonance (one grid for all curves). Their height is measured against the previous round's interpolant,
    not taken as an unknown change, so they cost nothing: the run needs the points of the resonance alone.
    (Before: each new noise maximum counted as an infinite change and was bisected in turn, 34 points against
    24 here; on paper B's 1300 curves the run stopped at max_points.)"""
    def noise(w):  # deterministic pseudo-random in [-0.5, 0.5)
        return np.modf(np.abs(np.sin(w * 12345.678)) * 43758.5453)[0] - 0.5

    def solve(w):
        return xr.Dataset({"rao": ("omega", oscillator(w, 1.2345, 0.01)), "flat": ("omega", 1.0 + 1e-7 * noise(w))},
                          coords={"omega": w})

    alone = record(resolve_peaks(Recorder(lambda w: oscillator(w, 1.2345, 0.01)), COARSE))
    with warnings.catch_warnings():
        warnings.simplefilter("error", PeakResolutionWarning)
        r = record(resolve_peaks(solve, COARSE))
    assert r["converged"] and r["n_peaks"] > 2    # noise maxima were there to be judged
    assert r["final_points"] <= alone["final_points"] + 1


def test_a_resonance_found_between_rounds_counts_as_a_change():
    """A maximum that appears where the previous round's curve had none, on a narrow resonance the coarse grid
    stepped over, differs from the previous interpolant by its own height: refined, not accepted."""
    def curve(w):
        return 0.2 + lorentzian(w, 1.01, 0.004)

    ds = resolve_peaks(Recorder(curve), np.linspace(0.2, 2.0, 19), extra=[1.005])
    height = float(abs(ds.rao).max())
    assert abs(height / 1.2 - 1) < 0.01 and record(ds)["converged"]


def test_undamped_resonance_is_reported_unbounded_not_refined_forever():
    """1 / (1 - r^2) (no damping) has an infinite peak: the refinement classes it unbounded once it grew
    POLE_GROWTH-fold over POLE_ROUNDS rounds, stops spending points on it and says so; damped peaks down to
    zeta = 0.002 are still resolved (test_damped_oscillator_...), and so is a second, damped peak of the same
    curve."""
    from seaload.grids import POLE_ROUNDS

    def curve(w):
        return 1.0 / np.abs(1.0 - (w / 0.777) ** 2) + np.abs(oscillator(w, 1.61, 0.02))

    with pytest.warns(PeakResolutionWarning, match="grow without bound"):
        ds = resolve_peaks(Recorder(curve), COARSE, max_rounds=30, max_points=200)
    r = record(ds)
    assert r["n_unbounded"] == 1 and r["n_unresolved"] == 0 and not r["converged"]
    assert abs(r["unbounded"][0]["at"] / 0.777 - 1) < 1e-3
    assert r["rounds"] <= POLE_ROUNDS + 6 and r["final_points"] < 200       # stopped by itself, not by the budget
    sel = ds.rao.sel(omega=slice(1.4, 1.8))
    exact = 1.0 / (2 * 0.02 * np.sqrt(1 - 0.02**2))
    assert abs(float(abs(sel).max()) / exact - 1) < 0.02        # the damped peak (plus the pole's tail, 0.3 %)
