"""The 2D panel method against independent solutions: Ursell's multipoles, eigenfunction matching, limits.

These are the acceptance checks of issue 3; each tolerance says why it is what it is.
"""

import warnings

import numpy as np
import pytest

import seaload
from seaload import sections
from seaload.resolution import ResolutionWarning
from tests.oracles import ursell

RHO, G = 1000.0, 9.81

# ---------------------------------------------------------------- semicircle vs Ursell (deep water)
NU_R = np.array([0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 1.818, 2.0, 2.25, 2.5])


@pytest.fixture(scope="module")
def semicircle_bem():
    R = 1.0
    omega = np.sqrt(NU_R * G / R)
    sec = sections.semicircle(R, n_panels=128)
    return sections.solve_section(sec, omega, irregular_frequency_removal=True)


@pytest.mark.parametrize("mode, dof, oracle", [("heave", "Heave", ursell.semicircle_heave), ("sway", "Sway", ursell.semicircle_sway)])
def test_semicircle_against_ursell(semicircle_bem, mode, dof, oracle):
    ds = semicircle_bem
    ref = oracle(NU_R)
    scale_a = RHO * np.pi / 2  # rho pi R^2 / 2
    mu = ds.added_mass.sel(influenced_dof=dof, radiating_dof=dof).values / scale_a
    lam = ds.radiation_damping.sel(influenced_dof=dof, radiating_dof=dof).values / (scale_a * ds.omega.values)
    # 128 panels on the half circle: the inscribed polygon loses 0.04 % of the area and constant-strength
    # panels converge like 1/N; 1 % of the curve's peak covers both with margin, and the comparison runs
    # straight through the first irregular frequency (nu R = 1.818), which the lid must remove
    assert np.max(np.abs(mu - ref.mu)) < 0.01 * np.max(np.abs(ref.mu))
    assert np.max(np.abs(lam - ref.lam)) < 0.01 * np.max(np.abs(ref.lam))


def test_semicircle_infinite_frequency_limits():
    # phi = 0 on the free surface as omega -> inf: heave mu -> 1, sway mu -> 4 / pi^2 (the oracle's
    # Fourier-series result), both approached like 1/nu; at nu R = 200 the O(1/nu) terms are < 0.5 %
    R = 1.0
    omega = np.sqrt(200.0 * G / R)
    # 1.3 panels per wavelength at nu R = 200, on purpose: the phi = 0 limit approached here does not resolve the
    # wave, and the added masses reach it within 1 % anyway; the check still says the wave is not resolved
    with pytest.warns(ResolutionWarning, match="wavelength criterion"):
        ds = sections.solve_section(sections.semicircle(R, n_panels=128), omega, irregular_frequency_removal=True)
    scale_a = RHO * np.pi / 2
    assert ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").item() / scale_a == pytest.approx(1.0, abs=0.01)
    assert ds.added_mass.sel(influenced_dof="Sway", radiating_dof="Sway").item() / scale_a == pytest.approx(4 / np.pi**2, abs=0.01)


# ---------------------------------------------------------------- BEM vs eigenfunction matching (finite depth)
DEPTH_RATIOS = [1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0]
PAIRS = [("Sway", "Sway"), ("Heave", "Heave"), ("Roll", "Roll"), ("Sway", "Roll")]


@pytest.mark.parametrize("d_over_h", DEPTH_RATIOS)
def test_bem_against_eigenfunction(d_over_h):
    h, a = 1.0, 4.0  # a / h = 4 (paper D's barges)
    depth = d_over_h * h
    ka = np.linspace(0.05, 1.6, 24)
    omega = np.sqrt(G * ka / a * np.tanh(ka / a * depth))
    sec = sections.rectangle(2 * a, h, n_panels=160)
    # ka <= 1.6 stays below 0.9 x the first irregular frequency (ka = 4.2): the ordinary method is valid and cheaper
    bem = sections.solve_section(sec, omega, water_depth=depth, irregular_frequency_removal=False)
    # 120 modes: the matched solution's own truncation error is < 0.1 % there (errors fall ~4x per doubling)
    eig = sections.solve_section(sec, omega, water_depth=depth, method="eigenfunction", n_modes=120)
    for var in ("added_mass", "radiation_damping"):
        for i, j in PAIRS:
            x = bem[var].sel(influenced_dof=i, radiating_dof=j).values
            y = eig[var].sel(influenced_dof=i, radiating_dof=j).values
            # the criterion: within 1 % of each curve's peak (both methods converged to < 0.5 %)
            assert np.max(np.abs(x - y)) < 0.01 * np.max(np.abs(y)), (var, i, j, d_over_h)
    fx, fy = bem.excitation_force.values, eig.excitation_force.values
    for k in range(3):
        assert np.max(np.abs(fx[..., k] - fy[..., k])) < 0.01 * np.max(np.abs(fy[..., k]))


def test_finite_depth_tends_to_deep():
    # The sea bed reflects the body's local (multipole) flow, which decays algebraically: the
    # finite-depth coefficients approach the deep-water ones like (h/d)^2 (a dipole image), not like
    # exp(-2kd).  At kd >= 8 the wave part is converged, so doubling d must cut the difference by
    # about 4 (> 3 allowed for the next-order terms), and at d/h = 40 it is below 1e-4 of the scale.
    sec = sections.rectangle(2.0, 1.0, n_panels=80)
    omega = np.array([2.0, 3.0])
    deep = sections.solve_section(sec, omega)
    diffs = []
    for d_over_h in (10.0, 20.0, 40.0):
        fin = sections.solve_section(sec, omega, water_depth=d_over_h * 1.0)
        diffs.append(max(np.abs(deep[v] - fin[v]).max().item() / np.abs(deep[v]).max().item()
                         for v in ("added_mass", "radiation_damping", "excitation_force")))
    assert diffs[0] / diffs[1] > 3 and diffs[1] / diffs[2] > 3
    assert diffs[2] < 1e-4


# ---------------------------------------------------------------- low-frequency limits
def test_low_frequency_finite_depth():
    B, h, d = 8.0, 1.0, 4.0
    sec = sections.rectangle(B, h, n_panels=160)
    kd = np.array([0.02, 0.01])
    k = kd / d
    omega = np.sqrt(G * k * np.tanh(kd))
    ds = sections.solve_section(sec, omega, water_depth=d)
    b33 = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    # long-wave limit b33 -> (rho B^2 / 2) sqrt(g / d): corrections O((kB)^2) ~ (0.04)^2 here; 2 % allows the
    # panel method's 1 % discretisation error on top
    assert b33 == pytest.approx(RHO * B**2 / 2 * np.sqrt(G / d) * np.ones(2), rel=0.02)
    a33 = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    assert abs(a33[1] - a33[0]) < 0.01 * a33[0]  # finite limit: halving kd changes it by < 1 %
    b22 = ds.radiation_damping.sel(influenced_dof="Sway", radiating_dof="Sway").values
    ratio = (b22[0] / omega[0] ** 2) / (b22[1] / omega[1] ** 2)
    assert ratio == pytest.approx(1.0, abs=0.03)  # b22 ~ omega^2: b22 / omega^2 constant to O(kd)


def test_low_frequency_deep_heave_log_divergence():
    # deep water, nu B -> 0: a33 ~ (rho B^2 / pi) ln(1 / nu B) + const, so the increase from nu B to
    # nu B / 10 is (rho B^2 / pi) ln 10 up to the next terms of the expansion, O(nu B ln nu B); the
    # measured local slope is 4 % high at nu B ~ 0.02 and 1 % at 5e-4, so between 1e-3 and 1e-4: 2 %
    B = 2.0
    sec = sections.rectangle(B, 1.0, n_panels=120)
    nuB = np.array([1e-3, 1e-4])
    ds = sections.solve_section(sec, np.sqrt(nuB / B * G))
    a33 = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    assert (a33[1] - a33[0]) == pytest.approx(RHO * B**2 / np.pi * np.log(10.0), rel=0.02)


# ---------------------------------------------------------------- irregular frequencies
def _spikiness(y):
    """Largest deviation of a curve from the mean of its neighbours, relative to the curve's range."""
    mid = 0.5 * (y[:-2] + y[2:])
    return np.max(np.abs(y[1:-1] - mid)) / np.ptp(y)


def test_triangle_irregular_frequency_predicted_and_removed():
    # paper A Fig. 5: triangle with h = B/2; heave irregular frequency omega sqrt(B / 2g) = 1.524
    B = 2.0
    sec = sections.triangle(B, B / 2, n_panels=96)
    pred = sections.irregular_frequencies(sec, n=2)
    w1 = pred.omega[0]
    assert w1 * np.sqrt(B / (2 * G)) == pytest.approx(1.5243, rel=1e-3)  # the closed-form root (Appendix of paper A)
    omega = w1 * np.linspace(0.9, 1.1, 41)
    with pytest.warns(sections.IrregularFrequencyWarning):
        plain = sections.solve_section(sec, omega, irregular_frequency_removal=False)
    lid = sections.solve_section(sec, omega, irregular_frequency_removal=True)
    a_plain = plain.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    a_lid = lid.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    # the ordinary method fails near the predicted frequency (a spike several times the smooth curve's
    # point-to-point variation), the lid method does not
    assert _spikiness(a_plain) > 10 * _spikiness(a_lid)
    i_spike = np.argmax(np.abs(a_plain[1:-1] - 0.5 * (a_plain[:-2] + a_plain[2:]))) + 1
    assert abs(omega[i_spike] / w1 - 1) < 0.02
    # unchanged away from it: omega <= 0.9 omega_1 to 1e-3 of each curve's peak (the requirement).
    # The lid changes the discrete problem, so the two solutions differ by discretisation error, which
    # falls like h^0.9 at the triangle's 45-degree waterline corners: 2.4e-3 (b44) at 96 panels,
    # 1.2e-3 at 192, 0.9e-3 at 256 -- hence 256 panels for this check.
    fine = sections.triangle(B, B / 2, n_panels=256)
    low = np.sqrt(G / B) * np.linspace(0.3, 0.9 * w1 / np.sqrt(G / B), 6)
    with warnings.catch_warnings():  # the grid ends at 0.9 omega_1, the warning's threshold, on purpose
        warnings.simplefilter("ignore", sections.IrregularFrequencyWarning)
        p = sections.solve_section(fine, low, irregular_frequency_removal=False)
    q = sections.solve_section(fine, low, irregular_frequency_removal=True)
    for var in ("added_mass", "radiation_damping"):
        for i, j in [("Sway", "Sway"), ("Heave", "Heave"), ("Roll", "Roll"), ("Sway", "Roll")]:
            a, b = (x[var].sel(influenced_dof=i, radiating_dof=j).values for x in (p, q))
            assert np.abs(a - b).max() < 1e-3 * np.abs(a).max(), (var, i, j)


def _twin_gap_resonance(n_panels):
    hull = sections.rectangle(1.0, 1.0, n_panels=n_panels)
    twin = sections.multi_hull(hull, [-1.0, 1.0])
    omega = np.sqrt(G * np.linspace(0.2, 2.5, 47))
    plain = sections.solve_section(twin, omega, irregular_frequency_removal=False)  # the sweep ends below 0.9 omega_1
    lid = sections.solve_section(twin, omega, irregular_frequency_removal=True)
    b_plain = plain.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    b_lid = lid.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    w1 = sections.irregular_frequencies(twin, n=1).omega.min()
    return omega, b_plain, b_lid, w1


def test_twin_hull_gap_resonance_survives_removal():
    # paper A Fig. 6 (upright): the physical piston-mode resonance of the gap must stay with the lid on
    omega, b_plain, b_lid, w1 = _twin_gap_resonance(64)
    below = omega < 0.9 * w1
    peak = np.argmax(b_plain[below])
    assert peak == np.argmax(b_lid[below])  # the resonance peak is at the same frequency
    assert b_lid[peak] == pytest.approx(b_plain[peak], rel=1e-2)  # and has the same height
    # away from the sharp resonance the curves agree to 1e-3 of the peak; within +-10 % of it the
    # discretisation-level difference between the two discrete problems is amplified by the
    # resonance's quality factor (3.5e-3 at 64 panels per hull, 1.3e-3 at 128, 0.4e-3 at 256: see the
    # slow test below for the 1e-3 criterion everywhere)
    away = below & (np.abs(omega / omega[peak] - 1) > 0.1)
    assert np.max(np.abs(b_plain[away] - b_lid[away])) < 1e-3 * b_plain.max()
    assert np.max(np.abs(b_plain[below] - b_lid[below])) < 5e-3 * b_plain.max()


@pytest.mark.slow
def test_twin_hull_removal_unchanged_everywhere_when_converged():
    # with 256 panels per hull the lid leaves the whole curve below 0.9 omega_1 unchanged to 1e-3 of the peak
    omega, b_plain, b_lid, w1 = _twin_gap_resonance(256)
    below = omega < 0.9 * w1
    assert np.max(np.abs(b_plain[below] - b_lid[below])) < 1e-3 * b_plain.max()


def test_four_circles_resonance_same_limit_with_and_without_lid():
    """Paper A Fig. 7's four half-immersed circles (a = 1 m, 3 m apart) at their sharp roll resonance
    (omega^2 a / g = 0.66, far below the irregular frequency 1.818): the two discrete problems differ by
    up to 50 % there at 48 panels per hull, but both converge at first order to the same limit.

    Measured roll added mass (t m^2/m) at 48/96/192/384 panels: ordinary 334, 309, 297, 292; lid 178, 233,
    260, 273. The 96/192 Richardson limits (p = 1) are 285.4 and 287.2, 0.6 % apart; the 2 % tolerance is
    the size of the next-order term measured from the 192/384 limits (286.0, 286.4), tripled.
    """
    omega = np.sqrt(0.66 * G)
    limits = []
    for lid in (False, True):
        a = []
        for n in (96, 192):
            circles = sections.multi_hull(sections.semicircle(1.0, n_panels=n), [-4.5, -1.5, 1.5, 4.5])
            ds = sections.solve_section(circles, [omega], irregular_frequency_removal=lid)
            a.append(float(ds.added_mass.sel(influenced_dof="Roll", radiating_dof="Roll").values[0]))
        assert abs(a[1] - a[0]) > 0.01 * abs(a[1])  # pre-asymptotic: the raw values really differ
        limits.append(2 * a[1] - a[0])
    assert limits[1] == pytest.approx(limits[0], rel=2e-2)


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"omega": 0.0}, "omega"),
        ({"omega": [1.0, -1.0]}, "omega"),
        ({"omega": 1.0, "water_depth": 0.5}, "draft"),
        ({"omega": 1.0, "water_depth": -3.0}, "water_depth"),
        ({"omega": 1.0, "method": "strip"}, "method"),
        ({"omega": 1.0, "method": "eigenfunction"}, "finite water_depth"),
    ],
)
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sections.solve_section(sections.rectangle(2.0, 1.0), **kwargs)


def test_eigenfunction_refuses_other_shapes():
    with pytest.raises(ValueError, match="rectangle"):
        sections.solve_section(sections.triangle(2.0, 1.0), 1.0, water_depth=3.0, method="eigenfunction")


def test_schema():
    ds = sections.solve_section(sections.rectangle(8.0, 1.0), [0.5, 1.0], water_depth=3.0, method="eigenfunction")
    assert list(ds.influenced_dof.values) == ["Sway", "Heave", "Roll"]
    assert ds.added_mass.dims == ("omega", "influenced_dof", "radiating_dof")
    assert ds.excitation_force.dims == ("omega", "wave_direction", "influenced_dof")
    assert float(ds.wave_direction[0]) == pytest.approx(np.pi / 2)
    for name in ds.variables:
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs, name
    np.testing.assert_allclose(ds.wavenumber.values, seaload.wavenumber(ds.omega.values, 3.0))
