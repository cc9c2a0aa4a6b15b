"""The 2D panel method's defaults (issue 11, item 1, '2D'): automatic panelling and irregular-frequency removal.

Every check compares ``solve_section`` with its defaults (no ``n_panels``, no
``irregular_frequency_removal``) against an independent solution: matched
eigenfunctions for rectangles in finite depth, Ursell's (1949) multipoles for
the semicircle, the far-field energy flux and Haskind's relation at an
irregular frequency.  The criterion is the issue's: within 1 % of each curve's
peak.  The measured errors quoted were obtained with these defaults (about 130
panels per hull, lid on).
"""

import warnings

import numpy as np
import pytest

from seaload import sections
from seaload.resolution import ResolutionWarning
from seaload.sections import geometry
from seaload.waves import group_velocity
from tests.oracles import ursell

RHO, G = 1000.0, 9.81
PAIRS = [("Sway", "Sway"), ("Heave", "Heave"), ("Roll", "Roll"), ("Sway", "Roll")]


def _worst_error(bem, ref):
    """Largest error of added mass, damping (PAIRS) and exciting forces, relative to each curve's peak."""
    errors = {}
    for var in ("added_mass", "radiation_damping"):
        for i, j in PAIRS:
            x = bem[var].sel(influenced_dof=i, radiating_dof=j).values
            y = ref[var].sel(influenced_dof=i, radiating_dof=j).values
            errors[(var, i, j)] = np.max(np.abs(x - y)) / np.max(np.abs(y))
    for k, dof in enumerate(("Sway", "Heave", "Roll")):
        x, y = bem.excitation_force.values[..., k], ref.excitation_force.values[..., k]
        errors[("excitation_force", dof)] = np.max(np.abs(x - y)) / np.max(np.abs(y))
    worst = max(errors, key=errors.get)
    return errors[worst], worst


def _against_eigenfunction(beam, draft, d_over_h):
    depth = d_over_h * draft
    omega = np.sqrt(np.linspace(0.05, 4.0, 12) * G / beam)  # omega^2 B / g from 0.05 to 4
    sec = sections.rectangle(beam, draft)
    bem = sections.solve_section(sec, omega, water_depth=depth)
    # 300 modes: the matched solution's own truncation error is < 1e-5 of the peaks here (200 vs 400 modes)
    eig = sections.solve_section(sec, omega, water_depth=depth, method="eigenfunction", n_modes=300)
    return _worst_error(bem, eig)


@pytest.mark.parametrize("beam, draft, d_over_h", [(10.0, 4.0, 1.2), (2.0, 1.0, 2.0), (8.0, 1.0, 6.0)])
def test_default_panelling_against_eigenfunction(beam, draft, d_over_h):
    """Rectangles at a shallow, a moderate and a deep-ish depth, omega^2 B / g up to 4 (past the first
    irregular frequency of the 10 x 4 and 2 x 1 m sections).

    Measured worst errors (over added mass, damping and exciting forces, 12 frequencies) with the defaults
    (128-130 panels, lid): 10 x 4 m at d/h = 1.2: 0.68 % (sway-roll added mass); 2 x 1 m at d/h = 2: 0.13 %;
    8 x 1 m at d/h = 6: 0.44 %.  The old defaults (40 panels, no lid) were 6.5 %, 1.4 % and 2.3 % off.
    Tolerance: the issue's 1 % of the peak; the worst case keeps a 30 % margin.
    """
    err, where = _against_eigenfunction(beam, draft, d_over_h)
    assert err < 0.01, (err, where)


@pytest.mark.slow
@pytest.mark.parametrize("beam, draft, d_over_h", [(10.0, 4.0, 2.0), (10.0, 4.0, 6.0), (2.0, 1.0, 1.2), (2.0, 1.0, 6.0),
                                                   (8.0, 1.0, 1.1), (8.0, 1.0, 2.0), (20.0, 1.0, 2.0)])
def test_default_panelling_against_eigenfunction_more(beam, draft, d_over_h):
    """The other depths and a shallow-draft 20 x 1 m section (where the per-draft criterion sets the panels).

    Measured with the defaults (old defaults in brackets): 10 x 4 m d/h = 2: 0.25 % (3.7 %), d/h = 6: 0.20 %
    (2.8 %); 2 x 1 m d/h = 1.2: 0.14 % (2.3 %), d/h = 6: 0.11 % (1.1 %); 8 x 1 m d/h = 1.1 (200 panels, the
    clearance criterion): 0.29 % (2.5 %), d/h = 2: 0.39 % (2.0 %); 20 x 1 m d/h = 2 (132 panels): 0.70 % (1.7 %).
    """
    err, where = _against_eigenfunction(beam, draft, d_over_h)
    assert err < 0.01, (err, where)


NU_URSELL = np.array([0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 1.818, 2.0, 2.5])


@pytest.fixture(scope="module")
def semicircle_defaults():
    return sections.solve_section(sections.semicircle(1.0), np.sqrt(NU_URSELL * G))


@pytest.mark.parametrize("dof, oracle", [("Heave", ursell.semicircle_heave), ("Sway", ursell.semicircle_sway)])
def test_default_semicircle_against_ursell(semicircle_defaults, dof, oracle):
    """Semicircle vs Ursell's multipoles with the defaults, through the first irregular frequency (nu R = 1.818).

    Measured (128 panels, lid): heave 0.28 % (mu) / 0.26 % (lambda), sway 0.58 % / 0.78 % of the peak; the
    old defaults (40 panels, no lid) were 20 % / 4.5 % off in heave (at nu R = 1.818) and 1.7 % / 2.0 % in sway.
    Constant panels on the polygonal circle converge at first order (sway lambda 2.3 / 1.2 / 0.63 % at
    40 / 80 / 160 panels), which is what sets the 128 panels per hull; 1 % is the issue's criterion.
    """
    ds, nu = semicircle_defaults, NU_URSELL
    omega = ds.omega.values
    ref = oracle(nu)
    scale = RHO * np.pi / 2
    mu = ds.added_mass.sel(influenced_dof=dof, radiating_dof=dof).values / scale
    lam = ds.radiation_damping.sel(influenced_dof=dof, radiating_dof=dof).values / (scale * omega)
    assert np.max(np.abs(mu - ref.mu)) < 0.01 * np.max(np.abs(ref.mu))  # the 1 % of the peak
    assert np.max(np.abs(lam - ref.lam)) < 0.01 * np.max(np.abs(ref.lam))


@pytest.mark.slow
def test_default_twin_hull_self_convergence():
    """Twin 1 x 1 m hulls 1 m apart (paper A Fig. 6, gap resonance near omega^2 / g = 1.2) -- the eigenfunction
    solver does not do twin hulls, so the defaults (129 panels per hull) are compared with the same automatic
    rule at a quarter of the tolerance (4 x the panels): with first-order convergence the defaults' error is
    4/3 of that difference.  Measured: 0.37 % of the peak (heave added mass) -> error ~0.5 % (the old defaults,
    40 panels and no lid: 1.2 %).  About 90 s (the reference has 513 panels per hull).
    """
    twin = sections.multi_hull(sections.rectangle(1.0, 1.0), [-1.0, 1.0])
    omega = np.sqrt(G * np.linspace(0.2, 2.5, 12))
    coarse = sections.solve_section(twin, omega)
    fine = sections.solve_section(twin.with_resolution(tolerance=2.5e-3), omega)
    err, where = _worst_error(coarse, fine)
    assert 4 / 3 * err < 0.01, (err, where)


def _energy_and_haskind(ds):
    """Heave damping vs its far-field (energy flux) value, and Haskind vs direct heave force, relative."""
    A = ds.radiated_wave_amplitude.sel(radiating_dof="Heave").values[0]  # (side,)
    omega = ds.omega.values[0]
    b_far = RHO * G * group_velocity(omega, np.inf) * np.sum(np.abs(A) ** 2) / omega**2
    b33 = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values[0]
    F = ds.excitation_force.sel(influenced_dof="Heave").values.ravel()[0]
    Fh = ds.excitation_force_haskind.sel(influenced_dof="Heave").values.ravel()[0]
    return abs(b33 / b_far - 1), abs(F - Fh) / abs(F)


def test_default_at_irregular_frequency():
    """10 x 4 m rectangle at 1.9 rad/s, 0.2 % below its first irregular frequency (1.904 rad/s).

    Defaults (130 panels, lid on): heave damping 0.29 % off its far-field (energy flux) value and the
    Haskind heave force 0.27 % off the direct one (measured); 1 % is the issue's criterion.  The ordinary
    method (lid off) is 15 % / 16 % off with the same panels (85 % / 520 % with the old 40 panels) -- and
    says so with an IrregularFrequencyWarning; the 10 % bound below shows the check can fail.
    """
    sec = sections.rectangle(10.0, 4.0)
    energy, haskind = _energy_and_haskind(sections.solve_section(sec, [1.9]))
    assert energy < 0.01 and haskind < 0.01
    with pytest.warns(sections.IrregularFrequencyWarning, match="1.904"):
        plain = sections.solve_section(sec, [1.9], irregular_frequency_removal=False)
    energy, haskind = _energy_and_haskind(plain)
    assert max(energy, haskind) > 0.1  # the check above can fail: without the lid it does


def test_warning_only_without_removal_near_irregular_frequency():
    sec = sections.rectangle(10.0, 4.0, n_panels=40)
    w1 = sections.irregular_frequencies(sec, n=1).omega[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error", sections.IrregularFrequencyWarning)
        sections.solve_section(sec, [w1])  # default: lid on, nothing to warn about
        sections.solve_section(sec, [0.85 * w1], irregular_frequency_removal=False)  # below 0.9 omega_1
        sections.solve_section(sec, [w1], water_depth=8.0, method="eigenfunction")  # no irregular frequencies
        sections.solve_section(sections.submerged_circle(1.0, 2.0, n_panels=32), [4.0], irregular_frequency_removal=False)
    with pytest.warns(sections.IrregularFrequencyWarning):
        sections.solve_section(sec, [0.5, 0.95 * w1], irregular_frequency_removal=False)
    assert issubclass(sections.IrregularFrequencyWarning, UserWarning)


# ---------------------------------------------------------------- the panelling rule itself
def test_explicit_panelling_wins():
    assert len(sections.rectangle(2.0, 1.0, n_panels=40).contours(10.0)[0]) - 1 == 40
    sized = sections.rectangle(2.0, 1.0, panel_size=0.5)
    assert len(sized.contours(10.0)[0]) - 1 == 8  # edges 1 + 2 + 1 m in 0.5 m panels
    c = sections.semicircle(1.0, n_panels=40).contours(10.0)[0]
    assert len(c) - 1 == 40 and np.allclose(np.hypot(*c.T), 1.0)  # the old polygon, vertices on the circle
    # the automatic circle is a fine polygon re-divided: vertices within (pi/512)^2 / 8 = 4.7e-6 R of the circle
    auto = sections.semicircle(1.0).contours()[0]
    assert len(auto) - 1 == geometry.AUTO_PANELS_PER_HULL and np.allclose(np.hypot(*auto.T), 1.0, atol=5e-6)
    assert len(sections.semicircle(1.0).with_resolution(n_panels=64).contours()[0]) - 1 == 64
    assert sections.rectangle(2.0, 1.0, n_panels=64).with_resolution().automatic
    # 16 panels on purpose (a panel size that is easy to check), below the 25.6 panels per hull of the warning
    with pytest.warns(ResolutionWarning, match="hull criterion"):
        ds = sections.solve_section(sections.rectangle(2.0, 1.0, n_panels=16), [1.0])
    assert ds.attrs["panel_size"] == pytest.approx(0.25, rel=0.01)


def test_automatic_panel_size_criteria():
    rect = sections.rectangle(2.0, 1.0)
    base = geometry.auto_panel_size(rect)
    assert base == pytest.approx(4.0 / geometry.AUTO_PANELS_PER_HULL)  # wetted contour 4 m
    # first-order scaling with the tolerance
    assert geometry.auto_panel_size(rect, tolerance=5e-3) == pytest.approx(base / 2)
    assert len(sections.rectangle(2.0, 1.0, tolerance=5e-3).contours()[0]) - 1 >= 2 * geometry.AUTO_PANELS_PER_HULL
    # shortest wavelength: omega = 20 rad/s, lambda = 2 pi g / omega^2 = 0.154 m
    assert geometry.auto_panel_size(rect, 20.0) == pytest.approx(2 * np.pi * G / 400 / geometry.AUTO_PANELS_PER_WAVELENGTH)
    assert geometry.auto_panel_size(rect, 1.0) == base  # long waves: no change
    # keel clearance 0.02 m, gap between hulls 0.04 m, shallow draft
    assert geometry.auto_panel_size(rect, 1.0, 1.02) == pytest.approx(0.02 / geometry.AUTO_PANELS_PER_GAP)
    twin = sections.multi_hull(sections.rectangle(1.0, 1.0), [-0.52, 0.52])
    assert geometry.auto_panel_size(twin) == pytest.approx(0.04 / geometry.AUTO_PANELS_PER_GAP)
    flat = sections.rectangle(40.0, 1.0)
    assert geometry.auto_panel_size(flat) == pytest.approx(1.0 / geometry.AUTO_PANELS_PER_FEATURE)
    sub = sections.submerged_rectangle(2.0, 1.0, 0.05)
    assert geometry.auto_panel_size(sub) == pytest.approx(0.05 / geometry.AUTO_PANELS_PER_GAP)


@pytest.mark.parametrize("tolerance", [0.0, 1.0, -1e-2, np.nan])
def test_bad_tolerance(tolerance):
    with pytest.raises(ValueError, match="tolerance"):
        sections.rectangle(2.0, 1.0, tolerance=tolerance)


def test_automatic_panelling_refuses_a_section_that_would_need_too_many_panels():
    # found by tests/test_properties.py: a 60 x 0.005 m rectangle needs 7.2e4 automatic panels (draft / 6), whose
    # dense matrices exhausted the machine's memory before this limit
    from seaload import sections, solve_section
    from seaload.sections.geometry import MAX_AUTO_PANELS

    with pytest.raises(ValueError, match=f"more than {MAX_AUTO_PANELS}"):
        solve_section(sections.rectangle(60.0, 0.005), [1.0])
    # explicit counts still win, with a warning: 0.3 m panels on a 5 mm draft are far below the feature criterion
    with pytest.warns(ResolutionWarning, match="feature criterion"):
        ds = solve_section(sections.rectangle(60.0, 0.005, n_panels=200), [1.0])
    assert np.isfinite(ds.added_mass.values).all()


@pytest.mark.parametrize("omega", [[], "0.5", [[1.0]]])
def test_bad_omega_is_a_clear_error(omega):
    from seaload import sections, solve_section

    with pytest.raises(ValueError, match="omega must be"):
        solve_section(sections.rectangle(4.0, 2.0), omega)
