"""Long-term statistics (seaload.statistics): closed forms, Monte Carlo, the published table and model, virocon.

References checked (independent of the code under test):

* closed forms: one sea state, ``Q = exp(-x^2/2 sigma^2)``; mixtures ``sum p_i/T_i e_i / sum p_i/T_i`` written out
  with ``math.exp``; equal sigmas give ``sigma sqrt(2 ln 1/q)`` whatever the weights;
* a seeded Monte Carlo of response cycles (sea state of the cycle, then a Rayleigh amplitude as the modulus
  of two independent Gaussians) from the same North Atlantic diagram;
* the published row and column totals of IACS Rec. 34 / DNV-RP-C205 Table C-2, and DNV's fitted joint-model
  parameters of that table;
* beta = 4.14 (20 y) and 4.50 (100 y) for 3-h sea states (DNV-RP-C205 §3.7.2);
* virocon 2.4 (Haselsteiner et al., an independent IFORM implementation) if installed.
"""

import math

import numpy as np
import pytest
import xarray as xr
from scipy import stats

from seaload import statistics as st
from seaload.spectra import issc_spectrum, pm_periods, spectral_moment

# ------------------------------------------------------------------------------ helpers


def _one_state(sigma, period):
    p = xr.DataArray([1.0], dims="sea_state")
    return xr.DataArray([sigma], dims="sea_state"), xr.DataArray([period], dims="sea_state"), p


def _states(sigmas, periods, probs):
    def da(v):
        return xr.DataArray(np.asarray(v, dtype=float), dims="sea_state")

    return da(sigmas), da(periods), da(probs)


def _resonant_rao(omega, peak=0.7, width=0.15, loads=("F1", "F2")):
    """A smooth resonant transfer function (N/m) with two 'loads' of different shape."""
    h1 = 1e6 / (1 + ((omega - peak) / width) ** 2)
    h2 = 5e5 * omega**2 / (1 + ((omega - 1.2 * peak) / width) ** 2)
    return xr.DataArray(np.stack([h1, h2], axis=1) + 0j, dims=("omega", "load"),
                        coords={"omega": omega, "load": list(loads)}, attrs={"units": "N/m"})


# ----------------------------------------------------------------------- scatter diagram


def test_north_atlantic_table_matches_published_totals():
    """Transcription check: the 0.1-rounded cells against the published integer row/column totals.

    Each total is rounded to an integer (error <= 0.5) and its <= 18 cells to 0.1 (error <= 0.05 each, RMS
    about 0.03 sqrt(18) = 0.12); measured worst row/column misfit 0.5.  A margin of 1.0 flags any misread
    cell by 1.5 or more (it shows in its row and its column).
    """
    counts = np.asarray(st._NORTH_ATLANTIC_COUNTS)
    assert counts.shape == (17, 18)
    assert np.max(np.abs(counts.sum(axis=1) - st.NORTH_ATLANTIC_ROW_TOTALS)) <= 1.0
    assert np.max(np.abs(counts.sum(axis=0) - st.NORTH_ATLANTIC_COLUMN_TOTALS)) <= 1.0
    assert sum(st.NORTH_ATLANTIC_ROW_TOTALS) == sum(st.NORTH_ATLANTIC_COLUMN_TOTALS) == 100000
    assert counts.sum() == pytest.approx(100000.0, abs=1e-6)  # the published cells add up exactly
    sc = st.north_atlantic_scatter()
    assert sc.dims == ("hs", "tz") and float(sc.sum()) == pytest.approx(1.0, abs=1e-12)
    assert sc.hs.values[[0, -1]].tolist() == [0.5, 16.5] and sc.tz.values[[0, -1]].tolist() == [1.5, 18.5]
    assert "IACS" in sc.attrs["source"] and sc.attrs["total_occurrences"] == pytest.approx(1e5)
    st.check_scatter(sc)


def test_saved_north_atlantic_dataset_is_the_table():
    from seaload.io import load_dataset
    from seaload.paths import REPO_ROOT

    path = REPO_ROOT / "data" / "north_atlantic_scatter.nc"
    if not path.exists():
        pytest.skip("data/north_atlantic_scatter.nc not written")
    ds = load_dataset(path)
    xr.testing.assert_allclose(ds["probability"], st.north_atlantic_scatter(), rtol=0, atol=1e-15)
    for name in ("alpha", "beta", "gamma", "a0", "a1", "a2", "b0", "b1", "b2"):
        assert float(ds["dnv_parameters"].sel(parameter=name)) == getattr(st.DNV_NORTH_ATLANTIC, name)
    np.testing.assert_array_equal(ds["row_total"].values, st.NORTH_ATLANTIC_ROW_TOTALS)


@pytest.mark.parametrize("values, match", [
    ([[1.0, -0.1]], "finite and >= 0"),
    ([[1.0, np.nan]], "finite and >= 0"),
    ([[0.0, 0.0]], "all zero"),
    ([[1.0, 2.0, 3.0]], "shape"),
])
def test_scatter_diagram_rejects_bad_values(values, match):
    with pytest.raises(ValueError, match=match):
        st.scatter_diagram(values, [1.0], [5.0, 6.0])


def test_check_scatter_requires_normalised_probabilities():
    counts = xr.DataArray([[1.0, 3.0]], dims=("hs", "tz"), coords={"hs": [1.0], "tz": [5.0, 6.0]})
    with pytest.raises(ValueError, match="sum to 4.0"):
        st.check_scatter(counts)
    with pytest.raises(ValueError, match="dims"):
        st.check_scatter(counts.rename(tz="period") / 4)
    sc = st.scatter_diagram(counts.values, [1.0], [5.0, 6.0])
    assert sc.values.tolist() == [[0.25, 0.75]] and sc.attrs["total_occurrences"] == 4.0


# ------------------------------------------------------------------- long-term closed forms


def test_one_sea_state_is_exactly_rayleigh():
    sigma, period, p = _one_state(2.5, 8.0)
    x = np.linspace(0.0, 20.0, 41)
    q = st.long_term_exceedance(sigma, period, p, x)
    np.testing.assert_allclose(q.values, np.exp(-(x**2) / (2 * 2.5**2)), rtol=1e-14, atol=0)
    level = st.level_at_exceedance(sigma, period, p, 1e-8)
    assert float(level) == pytest.approx(2.5 * math.sqrt(2 * math.log(1e8)), rel=1e-11)  # brentq rtol 1e-12


def test_two_and_three_sea_state_mixtures_in_closed_form():
    sig, per, p = _states([1.0, 3.0], [6.0, 11.0], [0.8, 0.2])
    x = 4.0
    w1, w2 = 0.8 / 6.0, 0.2 / 11.0
    expected = (w1 * math.exp(-16 / 2) + w2 * math.exp(-16 / 18)) / (w1 + w2)
    assert float(st.long_term_exceedance(sig, per, p, [x]).squeeze()) == pytest.approx(expected, rel=1e-14)

    sig, per, p = _states([0.5, 2.0, 4.0], [5.0, 8.0, 12.0], [0.6, 0.3, 0.1])
    w = [0.6 / 5.0, 0.3 / 8.0, 0.1 / 12.0]
    for x in (1.0, 7.0, 15.0):
        expected = sum(wi * math.exp(-x * x / (2 * s * s)) for wi, s in zip(w, (0.5, 2.0, 4.0))) / sum(w)
        assert float(st.long_term_exceedance(sig, per, p, [x]).squeeze()) == pytest.approx(expected, rel=1e-13)
    # the level at the exceedance solves the same equation
    level = float(st.level_at_exceedance(sig, per, p, 1e-6))
    back = float(st.long_term_exceedance(sig, per, p, [level]).squeeze())
    assert back == pytest.approx(1e-6, rel=1e-9)  # brentq rtol 1e-12 on x; dQ/Q = x^2/sigma^2 dx/x ~ 30x


def test_equal_sigmas_give_the_rayleigh_level_whatever_the_weights():
    sig, per, p = _states([1.7, 1.7, 1.7], [4.0, 9.0, 13.0], [0.5, 0.2, 0.3])
    assert float(st.level_at_exceedance(sig, per, p, 1e-8)) == pytest.approx(1.7 * math.sqrt(2 * math.log(1e8)),
                                                                            rel=1e-11)


def test_return_level_counts_cycles_explicitly():
    sigma, period, p = _one_state(1.0, 10.0)
    out = st.return_level(sigma, period, p, 20.0)
    n = 20 * 365.25 * 86400 / 10.0
    assert float(out["cycles"]) == pytest.approx(n, rel=1e-15)
    assert float(out["level"]) == pytest.approx(math.sqrt(2 * math.log(n)), rel=1e-11)
    # two sea states: cycles are the time-weighted sum of the cycle rates
    sig, per, pr = _states([1.0, 2.0], [5.0, 10.0], [0.5, 0.5])
    out = st.return_level(sig, per, pr, 100.0)
    assert float(out["cycles"]) == pytest.approx(100 * 365.25 * 86400 * (0.5 / 5 + 0.5 / 10), rel=1e-15)


@pytest.mark.parametrize("kwargs, match", [
    (dict(probability=[0.5, 0.4]), "sum to"),
    (dict(probability=[1.2, -0.2]), ">= 0"),
    (dict(sigma=[-1.0, 1.0]), "sigma must be finite"),
    (dict(period=[np.nan, 5.0]), "response_period must be finite"),
])
def test_long_term_rejects_bad_input(kwargs, match):
    args = dict(sigma=[1.0, 2.0], period=[5.0, 6.0], probability=[0.5, 0.5]) | kwargs
    sig, per, p = _states(args["sigma"], args["period"], args["probability"])
    with pytest.raises(ValueError, match=match):
        st.long_term_exceedance(sig, per, p, [1.0])
    with pytest.raises(ValueError, match="exceedance must be"):
        st.level_at_exceedance(*_states([1.0], [5.0], [1.0]), 1.5)


# ---------------------------------------------------------------------- short-term inputs


def test_sea_state_statistics_of_a_constant_transfer_function():
    """|H| = 2: sigma = 2 Hs/4 and the response period is the waves' Tz (the ISSC spectrum from (Hs, Tz)).

    Grid 0.05-12 rad/s: the A omega^-5 tail above 12 rad/s holds B/Omega^4 < 4e-5 of m0 and
    2 sqrt(B)/(sqrt(pi) Omega^2) <= 0.8 % of m2 for Tz >= 5 s (measured: sigma 1e-5, Tz 0.35 % at Tz = 5 s).
    """
    omega = np.linspace(0.05, 12.0, 4000)
    rao = xr.DataArray(np.full(omega.size, 2.0 + 0j), dims="omega", coords={"omega": omega})
    sc = st.scatter_diagram([[1.0, 2.0], [3.0, 4.0]], [2.0, 7.0], [5.0, 11.0])
    out = st.sea_state_statistics(rao, sc.hs, sc.tz)
    hs, tz = xr.broadcast(sc.hs, sc.tz)
    np.testing.assert_allclose(out["sigma"].values, 2 * hs.values / 4, rtol=1e-4)
    np.testing.assert_allclose(out["response_period"].values, tz.values, rtol=5e-3)
    # the exact discrete value: the same spectrum integrated on the same grid
    s = issc_spectrum(omega, 7.0, t1=pm_periods(tz=11.0)["t1"])
    m0, m2 = spectral_moment(omega, s, 0), spectral_moment(omega, s, 2)
    assert float(out["sigma"].sel(hs=7.0, tz=11.0)) == pytest.approx(2 * math.sqrt(m0), rel=1e-12)
    assert float(out["response_period"].sel(hs=7.0, tz=11.0)) == pytest.approx(2 * math.pi * math.sqrt(m0 / m2),
                                                                               rel=1e-12)


def test_heading_distribution_long_crested_selects_the_rao_directions():
    omega = np.linspace(0.1, 3.0, 300)
    wd = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    base = _resonant_rao(omega)
    rao = xr.concat([base * (1 + 0.5 * np.cos(d)) for d in wd], dim="wave_direction").assign_coords(wave_direction=wd)
    sc = st.north_atlantic_scatter().isel(hs=slice(2, 5), tz=slice(6, 9))
    headings = xr.DataArray([0.25, 0.75], dims="heading", coords={"heading": wd[[1, 4]]})
    out = st.sea_state_statistics(rao, sc.hs, sc.tz, heading_probability=headings)
    ref = st.sea_state_statistics(rao.sel(wave_direction=wd[4]).drop_vars("wave_direction"), sc.hs, sc.tz)
    xr.testing.assert_allclose(out["sigma"].isel(heading=1, drop=True), ref["sigma"], rtol=1e-14)
    with pytest.raises(ValueError, match="not on the rao's wave_direction grid"):
        st.sea_state_statistics(rao, sc.hs, sc.tz,
                                heading_probability=xr.DataArray([1.0], dims="heading", coords={"heading": [0.1]}))
    # short-crested with a direction-independent rao: the spreading changes nothing
    short = st.sea_state_statistics(rao.isel(wave_direction=0, drop=True), sc.hs, sc.tz, spreading_s=4.0,
                                    heading_probability=headings, wave_direction=wd)
    long = st.sea_state_statistics(rao.isel(wave_direction=0, drop=True), sc.hs, sc.tz)
    xr.testing.assert_allclose(short["sigma"].isel(heading=0, drop=True), long["sigma"], rtol=1e-12)


def test_sea_state_statistics_rejects_bad_sea_states():
    omega = np.linspace(0.1, 3.0, 50)
    rao = xr.DataArray(np.ones(omega.size) + 0j, dims="omega", coords={"omega": omega})
    with pytest.raises(ValueError, match="hs > 0"):
        st.sea_state_statistics(rao, [0.0, 2.0], [8.0, 9.0])
    with pytest.raises(ValueError, match="period_name"):
        st.sea_state_statistics(rao, [2.0], [8.0], period_name="t1")
    with pytest.raises(ValueError, match="hs > gamma"):
        st.DNV_NORTH_ATLANTIC.to_u(0.5, 8.0)


# ---------------------------------------------------------------------------- Monte Carlo


def test_long_term_exceedance_against_monte_carlo_of_cycles():
    """Seeded simulation of 4e6 response cycles from the North Atlantic diagram; the response is the wave
    elevation (|H| = 1, response period 1.7-18.5 s over the diagram).

    Each cycle: its sea state drawn with probability p_i (1/T_i) / sum (the share of cycles), its amplitude
    sigma_i |Z1 + i Z2| (Rayleigh as the modulus of two independent unit Gaussians).  At the levels of
    Q = 1e-3, 3e-4, 1e-4 the count must be within 4 binomial standard deviations of 4e6 Q
    (sd = sqrt(n Q (1 - Q)) = 63, 35, 20).  Weighting by p_i alone (no cycle count) moves the counts by
    18, 11 and 6.5 sd (measured), so the margin separates the two.
    """
    omega = np.linspace(0.05, 6.0, 600)
    rao = xr.DataArray(np.ones(omega.size) + 0j, dims="omega", coords={"omega": omega})
    sc = st.north_atlantic_scatter()
    stat = st.sea_state_statistics(rao, sc.hs, sc.tz)
    sigma, period = stat["sigma"].stack(s=("hs", "tz")), stat["response_period"].stack(s=("hs", "tz"))
    p = sc.stack(s=("hs", "tz"))
    weight = (p / period).values
    weight /= weight.sum()
    rng = np.random.default_rng(20261221)
    n = 4_000_000
    idx = rng.choice(weight.size, size=n, p=weight)
    amplitude = sigma.values[idx] * np.hypot(rng.standard_normal(n), rng.standard_normal(n))
    for q in (1e-3, 3e-4, 1e-4):
        level = float(st.level_at_exceedance(stat["sigma"], stat["response_period"], sc, q))
        count = int(np.count_nonzero(amplitude > level))
        assert abs(count - n * q) <= 4 * math.sqrt(n * q * (1 - q)), (q, count)


# -------------------------------------------------------------------------------- IFORM


def test_reliability_index_of_3_hour_sea_states():
    assert round(st.reliability_index(20), 2) == 4.14  # DNV-RP-C205 3.7.2
    assert round(st.reliability_index(100), 2) == 4.50
    # the definition, through scipy's normal distribution
    assert st.reliability_index(100) == pytest.approx(stats.norm.isf(3 / (100 * 365.25 * 24)), rel=1e-12)
    with pytest.raises(ValueError):
        st.reliability_index(-1)


def test_contour_maps_back_to_the_beta_circle():
    model = st.fit_hs_tz_model(st.north_atlantic_scatter())
    contour = st.environmental_contour(model, 100, n_points=72)
    u1, u2 = model.to_u(contour["hs"].values, contour["tz"].values)
    np.testing.assert_allclose(np.hypot(u1, u2), contour.attrs["beta"], rtol=1e-10)
    # the largest Hs on the contour is the marginal 100-year Hs (u2 = 0), in closed form
    p = stats.norm.sf(contour.attrs["beta"])
    hs_100 = model.gamma + model.alpha * (-math.log(p)) ** (1 / model.beta)
    assert float(contour["hs"].sel(angle=0.0)) == pytest.approx(hs_100, rel=1e-12)
    assert float(contour["tz"].sel(angle=0.0)) == pytest.approx(math.exp(model.mu(hs_100)), rel=1e-12)


def test_fit_reproduces_dnv_published_parameters():
    """Our binned-MLE fit of Table C-2 against DNV's fit of the same table (DNV_NORTH_ATLANTIC).

    The two fits differ in method (DNV's binning and weights are not stated), so the check is on the
    quantities a designer uses: median Tz | Hs (measured 0.06 %), std of ln Tz (3 %), 100-year contour
    Hs (17.59 vs 17.42 m, 1.0 %).  Margins 0.5 %, 6 %, 2 %: a wrong Weibull or lognormal form (e.g. Tz in
    place of ln Tz, or a 2-parameter Weibull) misses them by far more.
    """
    ours = st.fit_hs_tz_model(st.north_atlantic_scatter())
    dnv = st.DNV_NORTH_ATLANTIC
    hs = np.array([1.5, 2.5, 5.5, 10.5])
    np.testing.assert_allclose(np.exp(ours.mu(hs)), np.exp(dnv.mu(hs)), rtol=5e-3)
    np.testing.assert_allclose(ours.sigma(hs), dnv.sigma(hs), rtol=6e-2)
    top = [float(st.environmental_contour(m, 100)["hs"].max()) for m in (ours, dnv)]
    assert top[0] == pytest.approx(top[1], rel=2e-2)


def test_contour_against_virocon():
    vc = pytest.importorskip("virocon")
    m = st.DNV_NORTH_ATLANTIC

    def power3(x, a, b, c):
        return a + b * x**c

    def exp3(x, a, b, c):
        return a + b * np.exp(c * x)

    mu, sg = vc.DependenceFunction(power3), vc.DependenceFunction(exp3)
    mu.parameters = {"a": m.a0, "b": m.a1, "c": m.a2}
    sg.parameters = {"a": m.b0, "b": m.b1, "c": m.b2}
    model = vc.GlobalHierarchicalModel([
        {"distribution": vc.WeibullDistribution(alpha=m.alpha, beta=m.beta, gamma=m.gamma)},
        {"distribution": vc.LogNormalDistribution(), "conditional_on": 0, "parameters": {"mu": mu, "sigma": sg}}])
    for years in (20, 100):
        theirs = vc.IFORMContour(model, vc.calculate_alpha(3, years), n_points=180)
        ours = st.environmental_contour(m, years, n_points=180)
        assert theirs.beta == pytest.approx(ours.attrs["beta"], rel=1e-12)
        # measured 8e-13: both evaluate the same closed forms (their scipy ppf, our tail-accurate form)
        np.testing.assert_allclose(theirs.coordinates[:, 0], ours["hs"].values, rtol=1e-9)
        np.testing.assert_allclose(theirs.coordinates[:, 1], ours["tz"].values, rtol=1e-9)


def test_short_term_extreme_is_the_fractile_of_the_maximum():
    sigma, period = 2.0, 10.0
    x = st.short_term_extreme(sigma, period, fractile=0.9)
    n = 3 * 3600 / period
    assert (1 - math.exp(-x * x / (2 * sigma * sigma))) ** n == pytest.approx(0.9, rel=1e-12)
    assert x / sigma == pytest.approx(4.30, abs=5e-3)  # "about 4.3 sigma" for 1080 cycles
    with pytest.raises(ValueError):
        st.short_term_extreme(1.0, 10.0, fractile=1.0)


def test_worst_sea_state_on_the_contour_for_the_wave_elevation():
    """|H| = 1 (the response is the wave): sigma = Hs/4, period = Tz; the worst point maximises
    Hs/4 sqrt(-2 ln(1 - 0.9^(Tz/10800))) over the contour (closed form; grid truncation < 0.4 %)."""
    omega = np.linspace(0.05, 12.0, 3000)
    rao = xr.DataArray(np.ones(omega.size) + 0j, dims="omega", coords={"omega": omega})
    contour = st.environmental_contour(st.DNV_NORTH_ATLANTIC, 100, n_points=90)
    out = st.contour_extremes(rao, contour)
    hs, tz = contour["hs"].values, contour["tz"].values
    closed = hs / 4 * np.sqrt(-2 * np.log(-np.expm1(np.log(0.9) * tz / 10800)))
    np.testing.assert_allclose(out["extreme"].values, closed, rtol=4e-3)
    assert int(out["worst_angle"].values == contour["angle"].values[np.argmax(closed)]) == 1
    assert float(out["worst_hs"]) == pytest.approx(hs[np.argmax(closed)])
