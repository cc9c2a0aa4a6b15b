"""seaload.shallow: Wu & Price (1986) 3D and 2D shallow-draft theories against independent references.

References used here (none produced by the code under test):

* full 3D Capytaine (seaload.bem3d.box_barge / semi_submersible + solve_body) on the same hulls;
* the 2D free-surface panel method (seaload.solve_section on seaload.sections.rectangle);
* closed forms: the Froude-Krylov surge force of a wall-sided rectangle
  (CASES.md A-F3 [DER]), long-wave limits (heave RAO -> 1, pitch -> wave slope),
  Capytaine's own off-diagonal Green-function values for the diagonal fix.

A-F1 barge (L x B x h = 2.4 x 0.8 x 0.105 m, Brown et al. 1983 via paper A):
KG and radii of gyration are not in paper A; assumed here, for both methods
alike: free floating (m = rho V), G on the waterline (KG = h), k_xx = 0.3 m
(0.375 B), k_yy = 0.6 m (L/4), k_zz = 0.62 m.
"""

import warnings

import numpy as np
import pytest

import seaload
from seaload.bem3d import box_barge, semi_submersible, solve_body, triangular_deck
from seaload.motions import MassModel, inertia_matrix, natural_frequency, rao
from seaload.sections import rectangle as section_rectangle
from seaload.shallow import (
    prism_froude_krylov, plan_rectangle, shallow_draft_2d, shallow_draft_3d, shallow_draft_rao, shallow_draft_strip,
    plan_triangle, twin_pontoons, polygon,
)
from seaload.shallow.plate3d import _deep_free_surface_green, _green_function, plate_influence

L, B, H = 2.4, 0.8, 0.105
RHO, G = 1000.0, 9.81
MASS = MassModel(mass=RHO * L * B * H, center_of_gravity=(0.0, 0.0, 0.0), radii_of_gyration=(0.3, 0.6, 0.62))
OMEGA = np.linspace(1.5, 9.0, 11)
HEAD, BEAM = 0.0, np.pi / 2


def _dd(ds, name, dof):
    return ds[name].sel(influenced_dof=dof, radiating_dof=dof).values


@pytest.fixture(scope="module")
def af1():
    """Shallow-draft (0.1 m panels, 192 unknowns) and full 3D (0.1 m panels) datasets of the A-F1 barge."""
    sd = shallow_draft_3d(plan_rectangle(L, B), H, OMEGA, [HEAD, BEAM], panel_size=0.1, mass_model=MASS)
    body = box_barge(L, B, H, panel_size=0.1, center_of_mass=(0.0, 0.0, 0.0), mass=MASS.mass)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # resolution warning at 9 rad/s (lambda = 0.76 m = 7.6 panels is fine)
        full = solve_body(body, OMEGA, [HEAD, BEAM])
    return sd, full


# ------------------------------------------------------------------ inputs

@pytest.mark.parametrize("args, kwargs, match", [
    ((plan_rectangle(L, B), -0.1, 1.0), {}, "draft"),
    ((plan_rectangle(L, B), 0.0, 1.0), {}, "draft"),
    ((plan_rectangle(L, B), H, 0.0), {}, "omega"),
    ((plan_rectangle(L, B), H, -1.0), {}, "omega"),
    ((plan_rectangle(L, B), H, 1.0), {"water_depth": 0.1}, "water_depth"),
    ((plan_rectangle(L, B), H, 1.0, 180.0), {}, "degrees"),
    (((2.4, 0.8), H, 1.0), {}, "PlanForm"),
])
def test_bad_inputs_3d(args, kwargs, match):
    with pytest.raises(ValueError, match=match):
        shallow_draft_3d(*args, **kwargs)


@pytest.mark.parametrize("call, match", [
    (lambda: shallow_draft_2d(-1.0, 0.1, 1.0), "beam"),
    (lambda: shallow_draft_2d(1.0, -0.1, 1.0), "draft"),
    (lambda: shallow_draft_2d(1.0, 0.1, [1.0, 0.0]), "omega"),
    (lambda: shallow_draft_2d(1.0, 0.1, 1.0, n_panels=1), "n_panels"),
    (lambda: shallow_draft_strip(4.0, 1.0, 0.1, 1.0, water_depth=0.05), "water_depth"),
    (lambda: twin_pontoons(2.0, 0.5, 0.4), "overlap"),
    (lambda: plan_rectangle(-1.0, 1.0), "length"),
    (lambda: polygon([[0, 0], [1, 0], [2, 0]]), "zero area"),
])
def test_bad_inputs_other(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# ------------------------------------------------------------------ plan forms and Froude-Krylov

def test_plan_moments_exact():
    tri = plan_triangle()
    m = tri.moments()
    # equilateral-ish triangle 108 x 124.6 m: area = L B / 2, centroid at the origin by construction
    assert m["area"] == pytest.approx(108.0 * 124.6 / 2, rel=1e-12)
    assert np.allclose(m["center"], (0.0, 0.0), atol=1e-9 * 108)
    r = plan_rectangle(L, B).moments()
    assert r["Iyy"] == pytest.approx(L**3 * B / 12, rel=1e-12) and r["Ixx"] == pytest.approx(B**3 * L / 12, rel=1e-12)


@pytest.mark.parametrize("omega", [0.05, 1.0, 4.0, 12.0])
def test_fk_surge_closed_form_rectangle(omega):
    # CASES.md A-F3 [DER]: F_1 = -rho g i k cos(beta) Z_1 I_0, deep water Z_1 = (1 - e^{-kh})/k,
    # I_0 = L B sinc(k_x L/2) sinc(k_y B/2) for a centred rectangle; written here independently.
    beta = 0.3
    k = omega**2 / G
    kx, ky = k * np.cos(beta), k * np.sin(beta)
    i0 = L * B * np.sinc(kx * L / 2 / np.pi) * np.sinc(ky * B / 2 / np.pi)
    expected = -RHO * G * 1j * kx * (1 - np.exp(-k * H)) / k * i0
    f = prism_froude_krylov(plan_rectangle(L, B), H, omega, beta)[0, 0]
    # quadrature of the plan integral is exact to round-off (plan.py), so 1e-10
    assert abs(f[0] - expected) <= 1e-10 * abs(RHO * G * L * B * H * k) + 1e-12
    # heave: rho g e^{-kh} I_0 (bottom pressure)
    assert f[2] == pytest.approx(RHO * G * np.exp(-k * H) * i0, rel=1e-10)


def test_fk_matches_capytaine_triangle_finite_depth():
    # Independent: Capytaine integrates the incident pressure over the hull panels (its FK).
    om, beta, d = np.array([0.5, 1.0]), [0.0, 2.0], 30.0
    body = triangular_deck(panel_size=6.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = solve_body(body, om, beta, water_depth=d)
    fk = prism_froude_krylov(plan_triangle(), 3.05, om, beta, water_depth=d)
    ref_fk = ref.Froude_Krylov_force.transpose("omega", "wave_direction", "influenced_dof").values
    scale = np.abs(ref_fk).max(axis=(0, 1))   # per dof
    # Capytaine's one-point panel quadrature (6 m panels, k L up to 12) is the error: ~1 % of each dof's max
    assert np.all(np.abs(fk - ref_fk) <= 0.02 * scale + 1e-6 * scale.max())


# ------------------------------------------------------------------ the Green function on z = 0

def test_diagonal_fix_consistent_with_capytaine_offdiagonal():
    # The closed-form deep-water G on z = 0 used for the self-influence must
    # agree with Capytaine's own off-diagonal coefficients (far panels,
    # where its one-point rule is accurate): within 1 % of |G|.
    mesh = plan_rectangle(L, B).mesh(0.1)
    k = 5.0
    S, _ = _green_function().evaluate(mesh, mesh, free_surface=0.0, water_depth=np.inf, wavenumber=k,
                                      early_dot_product=False)
    c = mesh.faces_centers
    R = np.linalg.norm(c - c[0], axis=1)
    far = R > 0.45
    g_cpt = S[0, far] / mesh.faces_areas[far]
    g_ref = _deep_free_surface_green(R[far], k)
    assert np.max(np.abs(g_cpt - g_ref) / np.abs(g_ref)) < 0.01
    # self term: imaginary part -(nu/2) ∬ J0(nu R) dS = -(nu/2) A (1 - nu^2 <R^2>/4 + ...), <R^2> = a^2/6
    # for a square of side a (Capytaine's own diagonal has the opposite sign); next term ~ (nu a)^4/1000
    Sd = plate_influence(mesh, np.sqrt(k * G))
    a = 0.1
    assert Sd[0, 0].imag == pytest.approx(-0.5 * k * a**2 * (1 - k**2 * a**2 / 24), rel=1e-4)
    # real part: Rankine 2 x (-1/4pi) ∬ 1/r = -(1/2pi) 4 a ln(1 + sqrt 2) for a square of side a,
    # plus the wave part (~ nu a^2 ln(nu a)/2pi, 20 % here), checked against Capytaine's real part (0.1 %)
    assert Sd[0, 0].real == pytest.approx(S[0, 0].real, rel=2e-3)


# ------------------------------------------------------------------ 3D shallow draft vs full 3D (A-F1)

def test_af1_coefficients_close_to_3d_at_low_frequency(af1):
    sd, full = af1
    low = OMEGA <= 4.5   # k h <= 0.22: the flat-plate assumption
    # B/h = 7.6 only: the flat plate over-predicts the added mass (it ignores the draft);
    # measured at 1.5-4.5 rad/s: heave 9-16 %, pitch 10-21 %, roll 16-30 % (roll weights the edges)
    for dof, tol in (("Heave", 0.20), ("Pitch", 0.25), ("Roll", 0.35)):
        a, a3 = _dd(sd, "added_mass", dof)[low], _dd(full, "added_mass", dof)[low]
        assert np.all((a > a3) & ((a - a3) / a3 < tol)), (dof, a, a3)
    b, b3 = _dd(sd, "radiation_damping", "Heave")[low], _dd(full, "radiation_damping", "Heave")[low]
    # waves radiated from z = 0 instead of the bottom z = -h: amplitude ~e^{kh} too large, damping
    # ~e^{2kh} (deep-water decay of the far field); measured ratios 1.05-1.35 against e^{2kh} = 1.05-1.54
    e2kh = np.exp(2 * OMEGA[low] ** 2 / G * H)
    assert np.all((b > b3) & (b / b3 < 1.05 * e2kh)), (b / b3, e2kh)


def test_symmetric_matrices():
    # asymmetric plan (triangle, pitch-heave coupled): the collocation scheme is not exactly symmetric;
    # the measured asymmetry is < 0.5 % of sqrt(A_ii A_jj)
    ds = shallow_draft_3d(plan_triangle(), 3.05, [0.5, 0.8], 0.0, panel_size=10.0)
    for name in ("added_mass", "radiation_damping"):
        m = ds[name].values
        norm = np.sqrt(np.abs(np.einsum("wii->wi", m)[:, :, None] * np.einsum("wii->wi", m)[:, None, :])) + 1e-30
        assert np.max(np.abs(m - m.transpose(0, 2, 1)) / norm) < 5e-3
        assert np.all(np.einsum("wii->wi", m)[:, 2:5] > 0)


def test_af1_raos(af1):
    sd, full = af1
    r_sd = shallow_draft_rao(sd)
    r_3d = rao(full, inertia_matrix=inertia_matrix(MASS))
    heave = np.abs(r_sd.sel(radiating_dof="Heave", wave_direction=HEAD).values)
    heave3 = np.abs(r_3d.sel(radiating_dof="Heave", wave_direction=HEAD).values)
    # 10 % of the 3D peak (=1, long waves) over 1.5-9 rad/s (measured 8.5 % at 0.05 m 3D panels)
    assert np.max(np.abs(heave - heave3)) < 0.10 * heave3.max()
    for dof, beta in (("Pitch", HEAD), ("Roll", BEAM)):
        x = np.abs(r_sd.sel(radiating_dof=dof, wave_direction=beta).values)
        x3 = np.abs(r_3d.sel(radiating_dof=dof, wave_direction=beta).values)
        low = OMEGA <= 3.0     # below the resonances, k h <= 0.1
        assert np.all(np.abs(x[low] - x3[low]) <= 0.10 * x3[low]), (dof, x, x3)


@pytest.mark.xfail(strict=True, reason="measured: pitch RAO peak 0.975 vs 3D 1.099 rad/m (11 % low, max "
                   "difference 17 % of the peak); roll peak 4.2 vs 8.2 rad/m: the flat plate at z = 0 radiates "
                   "~e^{2kh} too much damping at resonance (k h = 0.33)")
def test_af1_pitch_roll_raos_within_10_percent_everywhere(af1):
    sd, full = af1
    r_sd, r_3d = shallow_draft_rao(sd), rao(full, inertia_matrix=inertia_matrix(MASS))
    for dof, beta in (("Pitch", HEAD), ("Roll", BEAM)):
        x = np.abs(r_sd.sel(radiating_dof=dof, wave_direction=beta).values)
        x3 = np.abs(r_3d.sel(radiating_dof=dof, wave_direction=beta).values)
        assert np.max(np.abs(x - x3)) < 0.10 * x3.max()


def _resonances(sd, full):
    """{dof: (shallow-draft, full 3D)} undamped natural frequencies, each with its own added mass and C."""
    m = inertia_matrix(MASS)
    return {dof: tuple(natural_frequency(ds, dof, inertia_matrix=m) for ds in (sd, full))
            for dof in ("Heave", "Pitch", "Roll")}


def test_af1_resonance_frequencies_below_3d(af1):
    # the over-predicted added mass lowers every natural frequency (physics of the flat-plate bias)
    for dof, (w_sd, w_3d) in _resonances(*af1).items():
        assert w_sd < w_3d, (dof, w_sd, w_3d)


@pytest.mark.xfail(strict=True, reason="measured (0.05 m panels both): heave 4.89 vs 5.21 rad/s (-6.2 %), "
                   "pitch 5.26 vs 5.82 (-9.6 %), roll 4.92 vs 5.32 (-7.5 %): B/h = 7.6 is too small for 3 %")
def test_af1_resonance_frequencies_within_3_percent(af1):
    for dof, (w_sd, w_3d) in _resonances(*af1).items():
        assert abs(w_sd - w_3d) / w_3d < 0.03, (dof, w_sd, w_3d)


@pytest.fixture(scope="module")
def beam_over_draft():
    """The A-F1 plan at B/h = 8, 16, 32 (seaload.papers.a.shallow): full 3D on clustered boxes, 0.1 m panels (8 s)."""
    from seaload.papers.a import shallow as studies

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # resolution warning at 9 rad/s (lambda = 0.76 m, 7.6 plate panels)
        ds = studies.beam_over_draft_study(np.linspace(1.5, 9.0, 16), [HEAD, BEAM], beam_over_draft=(8, 16, 32),
                                           shallow_panel_size=0.1, full_panel_size=0.1)
    return studies.beam_over_draft_differences(ds, {"Heave": HEAD, "Pitch": HEAD, "Roll": BEAM})


# Measured here (0.1 m panels, 16 frequencies) and, in brackets, with 0.05 m panels and 31 frequencies,
# so the trends are not the grid's:
#   max |RAO| difference / 3D peak   heave 7.2 / 3.5 / 1.8 % (7.9 / 4.2 / 2.0), pitch 16 / 11 / 5.1 % (17 / 10 / 5.0),
#                                    roll 71 / 40 / 15 % (67 / 38 / 15)
#   natural frequency difference     heave -5.9 / -4.8 / -3.4 % (-6.1 / -4.2 / -2.6), pitch -9.2 / -7.5 / -5.3 %
#                                    (-9.5 / -7.0 / -4.6), roll -6.9 / -6.9 / -5.9 % (-7.6 / -6.9 / -5.5)
def test_rao_difference_shrinks_with_beam_over_draft(beam_over_draft):
    # the B/h = 8, 16, 32: max |RAO| difference over 1.5-9 rad/s relative to the 3D peak
    d = beam_over_draft.rao_difference
    for curve in d.curve.values:
        x = d.sel(curve=curve).values
        assert np.all(np.diff(x) < 0), (curve, x)
    # in the theory's regime (B/h = 32) heave and pitch meet the 10 %
    assert float(d.sel(curve="Heave", beam_over_draft=32)) < 0.10
    assert float(d.sel(curve="Pitch", beam_over_draft=32)) < 0.10


def test_natural_frequency_difference_shrinks_with_beam_over_draft(beam_over_draft):
    d = beam_over_draft.natural_frequency_difference
    # the plate over-predicts every added mass: all its natural frequencies are below full 3D
    assert np.all(d.values < 0), d.values
    for dof in ("Heave", "Pitch"):
        x = d.sel(resonant_dof=dof).values
        assert np.all(np.diff(x) > 0), (dof, x)
    # roll: its resonance climbs with 1/h (5.3 -> 7.6 rad/s), so nu h falls slowly and so does the difference
    # (equal at B/h = 8 and 16 on this grid); only the end points are ordered
    roll = d.sel(resonant_dof="Roll").values
    assert roll[-1] > roll[0], roll


def test_surge_eq18_long_waves(af1):
    sd, full = af1
    x = np.abs(shallow_draft_rao(sd).sel(radiating_dof="Surge", wave_direction=HEAD).values)
    x3 = np.abs(rao(full, inertia_matrix=inertia_matrix(MASS)).sel(radiating_dof="Surge", wave_direction=HEAD).values)
    long = 2 * np.pi * G / OMEGA**2 >= 4 * L     # lambda >= 4 L: diffraction (absent in eq. 18) small
    # measured < 2 %; 3 % allows the 3D discretisation (0.1 m panels)
    assert np.all(np.abs(x[long] - x3[long]) <= 0.03 * x3[long])


def test_low_frequency_limits():
    om = np.array([0.2, 0.3])
    ds = shallow_draft_3d(plan_rectangle(L, B), H, om, [HEAD], panel_size=0.2, mass_model=MASS)
    r = shallow_draft_rao(ds)
    k = om**2 / G
    # heave follows the wave (1 m/m) and pitch the wave slope k (rad/m): within k L (~ 1 %) corrections
    assert np.allclose(np.abs(r.sel(radiating_dof="Heave", wave_direction=HEAD)), 1.0, rtol=0.02)
    assert np.allclose(np.abs(r.sel(radiating_dof="Pitch", wave_direction=HEAD)), k, rtol=0.02)
    # surge: FK only (eq. 18), |X1| -> (1 - e^{-kh})/(kh) -> 1
    assert np.allclose(np.abs(r.sel(radiating_dof="Surge", wave_direction=HEAD)), 1.0, rtol=0.02)
    # damping -> 0 (radiated power ~ k A^2 ...): small against omega A
    b = _dd(ds, "radiation_damping", "Heave")
    a = _dd(ds, "added_mass", "Heave")
    assert np.all(b < 0.2 * om * a)


def test_finite_depth_close_to_capytaine():
    # shallow water (d = 0.5 m, k d ~ 1): same flat-plate error budget as deep water
    om, d = [3.0], 0.5
    sd = shallow_draft_3d(plan_rectangle(L, B), B / 16, om, [BEAM], water_depth=d, panel_size=0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        full = solve_body(box_barge(L, B, B / 16, panel_size=0.1), om, [BEAM], water_depth=d)
    for dof in ("Heave", "Roll"):
        a, a3 = _dd(sd, "added_mass", dof), _dd(full, "added_mass", dof)
        assert np.all(np.abs(a - a3) / a3 < 0.15), (dof, a, a3)


def test_semi_submersible_transit():
    # twin pontoons 2 x 0.4 x 0.2 m, spacing 1.2 m, transit draft 0.05 m (B/h = 8 per pontoon)
    om = [3.0]
    sd = shallow_draft_3d(twin_pontoons(2.0, 0.4, 1.2), 0.05, om, [BEAM], panel_size=0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        full = solve_body(semi_submersible(2.0, 0.4, 0.2, 1.2, 0.05, panel_size=0.1), om, [BEAM])
    for dof in ("Heave", "Roll", "Pitch"):
        a, a3 = _dd(sd, "added_mass", dof), _dd(full, "added_mass", dof)
        assert np.all(np.abs(a - a3) / a3 < 0.15), (dof, a, a3)    # measured 11-12 %
    f = np.abs(sd.excitation_force.sel(influenced_dof="Roll").values)
    f3 = np.abs(full.excitation_force.sel(influenced_dof="Roll").values)
    assert np.all(np.abs(f - f3) / f3 < 0.10)                       # measured 7 %


def test_dataset_schema_matches_capytaine(af1):
    sd, full = af1
    for name in ("added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force", "excitation_force"):
        assert sd[name].dims == full[name].dims
    assert list(sd.radiating_dof.values) == [str(d) for d in full.radiating_dof.values]
    assert float(sd.water_depth) == np.inf and "wavenumber" in sd.coords


# ------------------------------------------------------------------ 2D shallow draft vs 2D BEM

@pytest.fixture(scope="module")
def flat_sections():
    om = np.array([1.0, 2.0, 3.0, 4.0])
    out = {}
    for bh in (8, 32):
        h = 1.0 / bh
        out[bh] = (shallow_draft_2d(1.0, h, om), seaload.solve_section(section_rectangle(1.0, h, n_panels=120), om))
    return out


def test_2d_against_bem_flat_rectangle(flat_sections):
    sd, ref = flat_sections[32]
    for dof in ("Heave", "Roll"):
        a, a_ref = _dd(sd, "added_mass", dof), _dd(ref, "added_mass", dof)
        b, b_ref = _dd(sd, "radiation_damping", dof), _dd(ref, "radiation_damping", dof)
        # B/h = 32: measured 2-5 % (A), 0.2-10 % (B, largest for roll at low frequency where B ~ 0)
        assert np.all(np.abs(a - a_ref) / a_ref < 0.06), (dof, a, a_ref)
        big = b_ref > 0.05 * b_ref.max()
        assert np.all(np.abs(b - b_ref)[big] / b_ref[big] < 0.12), (dof, b, b_ref)
    # Froude-Krylov on the true contour: the same integral as the BEM's Gauss quadrature, 1e-9
    assert np.allclose(sd.Froude_Krylov_force.values, ref.Froude_Krylov_force.values, rtol=1e-9,
                       atol=1e-9 * np.abs(ref.Froude_Krylov_force.values).max())
    assert np.all(_dd(sd, "added_mass", "Sway") == 0)


def test_2d_difference_shrinks_with_beam_over_draft(flat_sections):
    d = {bh: np.abs(_dd(s, "added_mass", "Heave") - _dd(r, "added_mass", "Heave")) / _dd(r, "added_mass", "Heave")
         for bh, (s, r) in flat_sections.items()}
    assert np.all(d[32] < d[8])


def test_2d_panel_convergence():
    a = [_dd(shallow_draft_2d(1.0, 0.03, [2.0], n_panels=n), "added_mass", "Heave")[0] for n in (20, 40, 80)]
    # cosine panels: changes 2e-4 then 4e-5 (relative); converged to 1e-3
    assert abs(a[1] - a[2]) < abs(a[0] - a[1]) and abs(a[1] - a[2]) / a[2] < 1e-3


def test_2d_finite_depth_against_bem():
    om, d = np.array([1.5, 3.0]), 0.3
    sd = shallow_draft_2d(1.0, 1 / 32, om, water_depth=d)
    ref = seaload.solve_section(section_rectangle(1.0, 1 / 32, n_panels=120), om, water_depth=d)
    a, a_ref = _dd(sd, "added_mass", "Heave"), _dd(ref, "added_mass", "Heave")
    # finite depth d/h = 9.6: the gap under the keel matters more; measured in report, 10 %
    assert np.all(np.abs(a - a_ref) / a_ref < 0.10), (a, a_ref)


def test_strip_against_3d_shallow_long_barge():
    # L/B = 8: the strip integration of the 2D flat strip vs the 3D flat plate (same theory, no end effects)
    om = [3.0, 5.0]
    st = shallow_draft_strip(4.0, 0.5, 0.02, om, [BEAM])
    s3 = shallow_draft_3d(plan_rectangle(4.0, 0.5), 0.02, om, [BEAM], panel_size=0.0625)
    for dof in ("Heave", "Roll"):
        a, a3 = _dd(st, "added_mass", dof), _dd(s3, "added_mass", dof)
        assert np.all(np.abs(a - a3) / a3 < 0.15), (dof, a, a3)          # measured 14 % / 2 % (ends)
        f = np.abs(st.excitation_force.sel(influenced_dof=dof).values)
        f3 = np.abs(s3.excitation_force.sel(influenced_dof=dof).values)
        assert np.all(np.abs(f - f3) / f3 < 0.10), (dof, f, f3)          # measured 7 %
    # strip identities: A55 = a33 L^3/12 about the midship, A33 = a33 L
    a33 = _dd(st, "added_mass", "Heave") / 4.0
    assert np.allclose(_dd(st, "added_mass", "Pitch"), a33 * 4.0**3 / 12, rtol=1e-12)


def _polygon_ft_edges(vertices, kx, ky):
    """∬ e^{i k.x} dA of a polygon by the divergence theorem: (-i/k^2) Σ_edges (k.n) L e^{i k.M} sinc(k.e/2)."""
    v = np.asarray(vertices, float)
    k = np.array([kx, ky])
    total = 0.0j
    for a, b in zip(v, np.roll(v, -1, axis=0)):
        e = b - a
        n = np.array([e[1], -e[0]])            # outward for counter-clockwise vertices, |n| = L
        q = k @ e
        total += (k @ n) * np.exp(1j * k @ (0.5 * (a + b))) * np.sinc(q / 2 / np.pi)
    return -1j * total / (k @ k)


@pytest.mark.parametrize("period", [6.0, 10.0, 20.0])
def test_af3_triangle_surge_eq18_closed_form(period):
    # A-F3: eq. (18) surge of the triangular deck, |X1/a| = Z_1 |I_0| / (A h) in deep water
    # (CASES.md A-F3 [DER]), with I_0 from the edge formula above (independent of the plan quadrature)
    omega = 2 * np.pi / period
    tri = plan_triangle()
    mass = MassModel(mass=RHO * tri.area * 3.05, radii_of_gyration=(30.0, 30.0, 40.0))
    ds = shallow_draft_3d(tri, 3.05, [omega], [0.0], panel_size=25.0, mass_model=mass)
    x1 = np.abs(shallow_draft_rao(ds).sel(radiating_dof="Surge").values[0, 0])
    k = omega**2 / G
    i0 = _polygon_ft_edges(tri.polygons[0].vertices, k, 0.0)
    expected = (1 - np.exp(-k * 3.05)) / k * abs(i0) / (tri.area * 3.05)
    assert x1 == pytest.approx(expected, rel=1e-9)   # both exact: round-off only
    assert x1 < 1.0 and (period < 20 or x1 > 0.95)   # tends to 1 in long waves, deep water


@pytest.mark.slow
def test_af1_heave_raos_fine_3d():
    # the brief's 10 % criterion against a finer 3D mesh (0.05 m: 1152 hull + 768 lid panels; ~40 s)
    om = np.linspace(1.5, 9.0, 16)
    sd = shallow_draft_3d(plan_rectangle(L, B), H, om, [HEAD], panel_size=0.1, mass_model=MASS)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        full = solve_body(box_barge(L, B, H, panel_size=0.05, center_of_mass=(0, 0, 0), mass=MASS.mass), om, [HEAD])
    x = np.abs(shallow_draft_rao(sd).sel(radiating_dof="Heave").values)
    x3 = np.abs(rao(full, inertia_matrix=inertia_matrix(MASS)).sel(radiating_dof="Heave").values)
    assert np.max(np.abs(x - x3)) < 0.10 * x3.max()    # measured 8.5 %


def test_af2_semi_submersible_roll_follows_wave_slope_in_long_waves():
    # A-F2 validation: roll / (k zeta) -> 1 as lambda / B -> inf (beam seas), free floating
    plan = twin_pontoons(2.0, 0.4, 1.2)
    h = 0.05
    mass = MassModel(mass=RHO * plan.area * h, radii_of_gyration=(0.5, 0.6, 0.7))
    om = np.array([0.25, 0.35])      # lambda / B_total = 620 and 320
    ds = shallow_draft_3d(plan, h, om, [BEAM], panel_size=0.2, mass_model=mass)
    roll = np.abs(shallow_draft_rao(ds).sel(radiating_dof="Roll", wave_direction=BEAM).values)
    # the quasi-static limit, corrections O((k B)^2) ~ 1e-3 and the added inertia ~ omega^2 A44 / C44 ~ 1e-2
    assert np.allclose(roll / (om**2 / G), 1.0, rtol=0.03)


def test_deterministic():
    a = shallow_draft_3d(plan_triangle(), 3.05, [0.6], [0.0, 1.0], panel_size=20.0)
    b = shallow_draft_3d(plan_triangle(), 3.05, [0.6], [0.0, 1.0], panel_size=20.0)
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        assert np.array_equal(a[name].values, b[name].values)
    assert a.attrs["parameters"] == b.attrs["parameters"]


@pytest.mark.parametrize("plan, h, depth", [(plan_rectangle(L, B), 0.1, np.inf), (twin_pontoons(2.0, 0.4, 1.2), 0.1, 0.5),
                                           (plan_triangle(), 12.0, np.inf)])
def test_symmetry_reduction_is_exact(plan, h, depth):
    # the mirror-symmetry block reduction must reproduce the full solve; off-centre reference point
    # mixes the parities. Round-off for the rectangles; the triangle's mirrored triangular panels
    # differ in Capytaine's coefficients at the 1e-5 level (measured 5e-5 relative)
    kw = dict(panel_size=h, water_depth=depth, reference_point=(0.1, 0.05, -0.02))
    om = [0.6] if plan.name.startswith("tri") else [3.0]
    a = shallow_draft_3d(plan, 0.05 if depth < 1 else 1.0, om, [0.0, 1.0], **kw)
    b = shallow_draft_3d(plan, 0.05 if depth < 1 else 1.0, om, [0.0, 1.0], symmetry=False, **kw)
    tol = 2e-4 if plan.name.startswith("tri") else 1e-10
    for name in ("added_mass", "radiation_damping", "diffraction_force"):
        assert np.abs(a[name].values - b[name].values).max() <= tol * np.abs(b[name].values).max()
