"""Zero-speed strip theory (seaload.strip): 2D limits, symmetry, Haskind, surge Froude-Krylov, 3D comparison, inputs.

Independent references: the 2D eigenfunction solver (paper D's macroelement
method) for the sectional coefficients in finite depth; the direct 2D
diffraction solve for the Haskind forces in beam seas; closed-form end-face
integrals of the box; Lamb's table of spheroid added masses; Capytaine
(seaload.bem3d) on the same box for the 3D coefficients and forces.
"""

import warnings

import numpy as np
import pytest

from seaload.sections import multi_hull, rectangle, solve_section, submerged_circle
from seaload.strip import (
    Strip,
    StripHull,
    axial_added_mass_coefficient,
    lamb_longitudinal_coefficient,
    phase_integrals,
    prismatic,
    sectional_coefficients,
    strip_theory,
)

RHO, G = 1000.0, 9.81
DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def diag(ds, name, dof):
    return ds[name].sel(influenced_dof=dof, radiating_dof=dof).values


# ------------------------------------------------------------------ paper D path: rectangle, finite depth
@pytest.fixture(scope="module")
def barge_finite_depth():
    """Paper D's 120 x 40 x 5 m barge in 10 m of water, head, oblique and beam seas."""
    section = rectangle(40.0, 5.0, n_panels=40)
    omega = np.array([0.3, 0.6, 0.9])
    ds = strip_theory(prismatic(section, 120.0, 12), omega, [np.pi, 3 * np.pi / 4, np.pi / 2], water_depth=10.0)
    return section, omega, ds


def test_prismatic_sections_match_the_eigenfunction_solution(barge_finite_depth):
    section, omega, ds = barge_finite_depth
    e = solve_section(section, omega, water_depth=10.0, method="eigenfunction")
    for dof in ("Sway", "Heave", "Roll"):
        for name in ("added_mass", "radiation_damping"):
            strip = diag(ds, name, dof) / 120.0
            ref = e[name].sel(influenced_dof=dof, radiating_dof=dof).values
            # 40-panel section vs matched eigenfunctions: measured 0.2-1.6 % (the panel method's O(h) error on
            # a B/T = 8 rectangle); 3 % leaves room for the lid, not for a strip-integration error (that is 1e-15)
            np.testing.assert_allclose(strip, ref, rtol=0.03, err_msg=f"{name} {dof}")


def test_irregular_frequency_removed_by_default():
    """At the first irregular frequency of the 40 x 5 m section (paper A's interior eigenvalue), heave is right."""
    from seaload.sections import irregular_frequencies

    section = rectangle(40.0, 5.0, n_panels=40)
    omega = float(irregular_frequencies(section, n=1).omega[0])
    ref = solve_section(section, [omega], water_depth=10.0, method="eigenfunction")
    a_ref = ref.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    f_ref = np.abs(ref.excitation_force.sel(influenced_dof="Heave").values)
    for removal in (True, False):
        ds = strip_theory(prismatic(section, 120.0, 4), [omega], [np.pi / 2], water_depth=10.0,
                          irregular_frequency_removal=removal)
        a = diag(ds, "added_mass", "Heave") / 120.0
        f = np.abs(ds.excitation_force.sel(influenced_dof="Heave").values) / 120.0
        if removal:
            # the 40-panel error of the previous test (measured 0.3 % in a33, 1.1 % in |F3| here)
            np.testing.assert_allclose(a, a_ref, rtol=0.03)
            np.testing.assert_allclose(f, f_ref, rtol=0.03)
        else:
            assert np.abs(a / a_ref - 1).max() > 0.5  # the unremoved irregular frequency (measured a33 -0.42 x)


def test_strip_moments_of_a_prismatic_hull(barge_finite_depth):
    section, omega, ds = barge_finite_depth
    two_d = solve_section(section, omega, water_depth=10.0, irregular_frequency_removal=True)
    a33 = two_d.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    a22 = two_d.added_mass.sel(influenced_dof="Sway", radiating_dof="Sway").values
    length, beam, draft = 120.0, 40.0, 5.0
    # the axial (surge) added mass rho C_a ∫ t t^T dV adds rho C_a L ∫z^2 dA to pitch and rho C_a L ∫y^2 dA to yaw
    axial = RHO * ds.attrs["axial_added_mass_coefficient"] * length
    # same 2D solver, so only the x-integration is tested: exact moments L, L^3/12 (round-off)
    np.testing.assert_allclose(diag(ds, "added_mass", "Heave"), a33 * length, rtol=1e-10)
    np.testing.assert_allclose(diag(ds, "added_mass", "Pitch"),
                               a33 * length**3 / 12 + axial * beam * draft**3 / 3, rtol=1e-10)
    np.testing.assert_allclose(diag(ds, "added_mass", "Yaw"),
                               a22 * length**3 / 12 + axial * draft * beam**3 / 12, rtol=1e-10)


def test_long_hull_2d_limit_deep_water():
    """A very long prismatic hull's heave and sway per unit length are the 2D section's, for any heading's forces."""
    section = rectangle(10.0, 4.0, n_panels=30)
    omega = np.array([0.8, 1.2])
    length = 2000.0
    ds = strip_theory(prismatic(section, length, 4), omega, [np.pi / 2])
    two_d = solve_section(section, omega, irregular_frequency_removal=True)
    for dof in ("Sway", "Heave"):
        ref = two_d.added_mass.sel(influenced_dof=dof, radiating_dof=dof).values
        np.testing.assert_allclose(diag(ds, "added_mass", dof) / length, ref, rtol=1e-10)  # round-off
        ref_f = two_d.excitation_force_haskind.sel(influenced_dof=dof).values[:, 0]
        # beam seas: 2D Haskind force per unit length times the length (round-off)
        np.testing.assert_allclose(ds.excitation_force.sel(influenced_dof=dof).values[:, 0] / length, ref_f,
                                   rtol=1e-10)


def test_matrices_symmetric_and_decoupled(barge_finite_depth):
    _, _, ds = barge_finite_depth
    for name in ("added_mass", "radiation_damping"):
        m = ds[name].transpose("omega", "influenced_dof", "radiating_dof").values
        scale = np.abs(m).max(axis=(1, 2))[:, None, None]
        # heave-pitch and sway-yaw couplings are built from the same moments: symmetric to round-off
        sym = [(2, 4), (1, 5), (3, 5), (0, 4)]
        for i, j in sym:
            np.testing.assert_allclose(m[:, i, j], m[:, j, i], rtol=0, atol=1e-12 * scale.max())
        # a section symmetric in y: vertical (Surge, Heave, Pitch) and horizontal (Sway, Roll, Yaw) modes uncouple
        v, h = [0, 2, 4], [1, 3, 5]
        assert np.abs(m[:, v][:, :, h]).max() <= 1e-9 * scale.max()
        # midship-symmetric hull about x = 0: heave-pitch and sway-yaw couplings vanish
        assert np.abs(m[:, 2, 4]).max() <= 1e-9 * scale.max()
        # the sway-roll coupling is as symmetric as the 2D panel method's (strip integration adds no asymmetry)
        asym = np.abs(m[:, 1, 3] - m[:, 3, 1])
        assert np.all(asym <= 0.05 * np.abs(m[:, 1, 3]))  # 2D Frank method, 40 panels: measured 1.6 %


def test_stepped_hull_couplings_symmetric():
    """Two different sections: heave-pitch couplings appear and stay symmetric."""
    hull = StripHull([Strip(-30.0, 0.0, rectangle(10.0, 4.0, n_panels=24)),
                      Strip(0.0, 20.0, rectangle(8.0, 3.0, n_panels=24))])
    ds = strip_theory(hull, [0.9], [np.pi])
    a = ds.added_mass.isel(omega=0).values
    assert abs(a[2, 4]) > 1e-3 * np.sqrt(a[2, 2] * a[4, 4])
    np.testing.assert_allclose(a[2, 4], a[4, 2], rtol=1e-12)  # same moments: round-off
    assert len(hull.sections) == 2


def test_oblique_parity_and_head_sea_zeros(barge_finite_depth):
    _, _, ds = barge_finite_depth
    f = ds.excitation_force
    scale = np.abs(f).max()
    head = f.sel(wave_direction=np.pi)
    # head seas on a y-symmetric hull: no sway, roll, yaw force (round-off of the even/odd split)
    for dof in ("Sway", "Roll", "Yaw"):
        assert np.abs(head.sel(influenced_dof=dof)).max() <= 1e-9 * scale
    beam = f.sel(wave_direction=np.pi / 2)
    # beam seas on a fore-aft symmetric hull: no surge force, pitch or yaw moment from the strips
    # (the end faces cancel pairwise)
    for dof in ("Surge", "Pitch", "Yaw"):
        assert np.abs(beam.sel(influenced_dof=dof)).max() <= 1e-9 * scale


# ------------------------------------------------------------------ Haskind vs direct diffraction
@pytest.mark.parametrize("section", [
    rectangle(10.0, 4.0, n_panels=40),
    multi_hull(rectangle(6.0, 3.0, n_panels=30), [-8.0, 8.0]),
    submerged_circle(2.0, 5.0, n_panels=40),
], ids=["rectangle", "twin", "submerged"])
def test_haskind_beam_seas_matches_direct_diffraction(section):
    omega = np.array([0.5, 1.0, 1.5])
    sec = sectional_coefficients(prismatic(section, 50.0, 2), omega, [np.pi / 2], water_depth=30.0)
    hask = sum(sec[f"hull_diffraction_force{p}"] for p in ("_even", "_odd")).sum("hull")
    hask = hask.isel(section=0, wave_direction=0)
    direct = sec.beam_sea_diffraction_force.isel(section=0)
    fk = sum(sec[f"hull_Froude_Krylov_force{p}"] for p in ("_even", "_odd")).sum("hull")
    fk = fk.isel(section=0, wave_direction=0)
    scale = np.abs(hask + fk).max("influenced_dof")
    # Haskind and the direct pressure integral differ by the discretisation error of the two 2D boundary
    # problems (measured <= 1 % of the exciting force with 30-40 panels per hull); 3 % bounds it
    assert np.all(np.abs(hask - direct).max("influenced_dof") <= 0.03 * scale)


# coarse 20-24 panel sections on purpose (fast): what this test checks (an identity, a count, an exact
# quadrature) holds at any panelling, so the 2D check's hull-criterion warning is expected
@pytest.mark.filterwarnings("ignore:.*hull criterion:seaload.resolution.ResolutionWarning")
def test_twin_hull_even_odd_parts():
    """Paper B, App. A: on a symmetric twin hull the even parts of heave are equal, the odd parts opposite."""
    section = multi_hull(rectangle(6.0, 3.0, n_panels=24), [-8.0, 8.0])
    ds = strip_theory(prismatic(section, 60.0, 3), [0.6, 1.1], [np.pi / 2, np.pi / 4])
    for name in ("hull_Froude_Krylov_force", "hull_diffraction_force"):
        even, odd = ds[name + "_even"], ds[name + "_odd"]
        total = ds[name.replace("hull_", "")]
        scale = np.abs(total).max()
        # sum over hulls and parts is the whole force (round-off)
        assert np.abs((even + odd).sum("hull") - total).max() <= 1e-10 * scale
        h0, h1 = (x.sel(influenced_dof="Heave") for x in (even.isel(hull=0), even.isel(hull=1)))
        assert np.abs(h0 - h1).max() <= 1e-6 * scale  # mirror images: equal to the panel symmetry (round-off)
        o0, o1 = (x.sel(influenced_dof="Heave") for x in (odd.isel(hull=0), odd.isel(hull=1)))
        assert np.abs(o0 + o1).max() <= 1e-6 * scale
        # the odd part of the total heave force vanishes (the F = 2G of eq. A26)
        assert np.abs(odd.sel(influenced_dof="Heave").sum("hull")).max() <= 1e-6 * scale


def test_per_hull_diffraction_ogilvie_matches_direct_in_beam_seas():
    """Paper B eqs. A29-A34: each hull's Haskind force with its own radiation potentials = its pressure force."""
    section = multi_hull(rectangle(6.0, 3.0, n_panels=30), [-8.0, 8.0])
    omega = np.array([0.6, 1.0, 1.4])
    length = 50.0
    ds = strip_theory(prismatic(section, length, 2), omega, [np.pi / 2, 2.0])
    direct = solve_section(section, omega, irregular_frequency_removal=True)
    for name in ("hull_diffraction_force", "hull_Froude_Krylov_force"):
        per_hull = ds[name].sel(wave_direction=np.pi / 2) / length
        ref = direct[name].isel(wave_direction=0).transpose(*per_hull.dims)
        # FK: the same contour quadrature (round-off); diffraction: Haskind vs direct on 30 panels per hull,
        # measured 0.5 % of the largest force; 3 % as for the whole section above
        tol = 1e-10 if "Froude" in name else 0.03
        assert np.abs(per_hull - ref).max() <= tol * np.abs(ref).max(), name
        # the hulls' forces add up to the section's (linearity, round-off), in oblique seas too
        total = ds[name.replace("hull_", "")]
        assert np.abs(ds[name].sum("hull") - total).max() <= 1e-10 * np.abs(total).max()


# coarse 20-24 panel sections on purpose (fast): what this test checks (an identity, a count, an exact
# quadrature) holds at any panelling, so the 2D check's hull-criterion warning is expected
@pytest.mark.filterwarnings("ignore:.*hull criterion:seaload.resolution.ResolutionWarning")
def test_sections_solved_once(monkeypatch):
    from seaload.sections import bem

    calls = []
    original = bem.radiation_and_diffraction_unchecked  # the per-frequency solve (checked once per section)

    def counting(*args, **kwargs):
        calls.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr(bem, "radiation_and_diffraction_unchecked", counting)
    a, b = rectangle(10.0, 4.0, n_panels=20), rectangle(10.0, 4.0, n_panels=20)  # equal but distinct objects
    hull = StripHull([Strip(-20.0, 0.0, a), Strip(0.0, 20.0, b)])
    strip_theory(hull, [0.7, 0.9], [0.0])
    assert len(calls) == 2  # one section, two frequencies
    calls.clear()
    strip_theory(prismatic(a, 40.0, 10), [0.7, 0.9, 1.1], [0.0])
    assert len(calls) == 3


# ------------------------------------------------------------------ surge: Froude-Krylov on the end faces
def box_end_face_fk(length, beam, draft, omega, beta):
    """Closed form: -rho g ∫_S e^{kz} e^{i k y sin b} dA (e^{i k L/2 cos b} - e^{-i k L/2 cos b}), deep water."""
    k = omega**2 / G
    ky = k * np.sin(beta)
    width = beam if abs(ky) < 1e-12 else 2 * np.sin(ky * beam / 2) / ky
    depth = (1 - np.exp(-k * draft)) / k
    return -RHO * G * width * depth * 2j * np.sin(k * length / 2 * np.cos(beta))


@pytest.mark.parametrize("beta", [0.0, np.pi, 2 * np.pi / 3])
def test_surge_froude_krylov_closed_form(beta):
    length, beam, draft = 80.0, 10.0, 4.0
    omega = np.array([0.3, 0.8, 1.4])
    ds = strip_theory(prismatic(rectangle(beam, draft, n_panels=24), length, 5), omega, [beta])
    fk = ds.Froude_Krylov_force.sel(influenced_dof="Surge").values[:, 0]
    ref = np.array([box_end_face_fk(length, beam, draft, w, beta) for w in omega])
    # Gauss quadrature on the fan triangles of the end faces vs the exact integral: 1e-8 of the force
    np.testing.assert_allclose(fk, ref, rtol=1e-8, atol=1e-8 * np.abs(ref).max())


# coarse 20-24 panel sections on purpose (fast): what this test checks (an identity, a count, an exact
# quadrature) holds at any panelling, so the 2D check's hull-criterion warning is expected
@pytest.mark.filterwarnings("ignore:.*hull criterion:seaload.resolution.ResolutionWarning")
def test_surge_froude_krylov_long_wave_limit():
    """kL -> 0: F_1 -> -i rho g k cos(beta) V, the pressure gradient times the volume (finite depth too)."""
    length, beam, draft, depth = 60.0, 20.0, 3.0, 30.0
    omega = 0.02
    from seaload.waves import wavenumber

    k = float(wavenumber(omega, depth, G))
    ds = strip_theory(prismatic(rectangle(beam, draft, n_panels=20), length, 3), [omega], [0.0], water_depth=depth)
    f1 = complex(ds.Froude_Krylov_force.sel(influenced_dof="Surge").values[0, 0])
    ref = -1j * RHO * G * k * length * beam * draft  # the pressure difference rho g k L zeta over the end face
    # corrections: sin(kL/2)/(kL/2) - 1 = (kL)^2/24 = 2e-4 (kL = 0.07) and the depth profile
    # cosh k(z + d)/cosh kd - 1 >= -k^2 d T = -1.2e-4 over the draft; 5e-4 bounds their sum
    assert abs(f1 - ref) <= 5e-4 * abs(ref)


def test_lamb_coefficients():
    # Lamb (1932), Hydrodynamics, §373 table: k_1 = 0.210 (a/b = 2), 0.082 (4), 0.045 (6), 0.021 (10); sphere 0.5
    for ratio, k1 in [(2.0, 0.210), (4.0, 0.082), (6.0, 0.045), (10.0, 0.021)]:
        assert lamb_longitudinal_coefficient(ratio) == pytest.approx(k1, abs=6e-4)  # table given to 3 decimals
    assert lamb_longitudinal_coefficient(1.0) == 0.5
    hull = prismatic(rectangle(10.0, 4.0), 80.0, 4)
    ds = strip_theory(hull, [0.8], [0.0])
    ca = axial_added_mass_coefficient(hull)
    assert ds.attrs["axial_added_mass_coefficient"] == ca
    np.testing.assert_allclose(diag(ds, "added_mass", "Surge"), RHO * ca * hull.displaced_volume, rtol=1e-12)
    assert np.all(diag(ds, "radiation_damping", "Surge") == 0.0)


def test_phase_integrals_against_quadrature():
    kappa = np.array([0.0, 1e-7, 0.3, 2.0])
    a, b = np.array([-3.0, 1.0]), np.array([1.0, 6.0])
    p0, p1 = phase_integrals(kappa, a, b, 0.7)
    x, w = np.polynomial.legendre.leggauss(60)
    for j in range(2):
        xs = 0.5 * (b[j] - a[j]) * x + 0.5 * (a[j] + b[j])
        ws = 0.5 * (b[j] - a[j]) * w
        e = np.exp(1j * kappa[:, None] * xs[None, :])
        np.testing.assert_allclose(p0[:, j], e @ ws, rtol=1e-12, atol=1e-14)  # 60-point Gauss: exact here
        np.testing.assert_allclose(p1[:, j], (e * (xs - 0.7)) @ ws, rtol=1e-12, atol=1e-13)


# ------------------------------------------------------------------ against Capytaine (the 3D reference)
BOX = (80.0, 10.0, 4.0)
K_B = np.array([1.0, 1.6, 2.3])  # the range of k B


@pytest.fixture(scope="module")
def box_strip_and_3d():
    from seaload.bem3d import box_barge, solve_body

    length, beam, draft = BOX
    omega = np.sqrt(G * K_B / beam)
    betas = [np.pi, np.pi / 2]
    strip = strip_theory(prismatic(rectangle(beam, draft, n_panels=40), length, 20), omega, betas)
    body = box_barge(length, beam, draft, panel_size=2.0)  # coarse: 424 hull panels, ~3 s
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d3 = solve_body(body, omega, betas)
    return strip, d3


def test_heave_and_pitch_coefficients_against_3d(box_strip_and_3d):
    strip, d3 = box_strip_and_3d
    # Tolerances: the 3D solution (direct BIE, the default) differs from pure strip theory by the end effect,
    # not an error.  Measured strip/3D on the 1 m mesh: A33 0.98-1.03, B33 1.11-1.12, A55 1.00-1.16,
    # B55 1.21-1.33; on this 2 m mesh: A33 0.96-1.00, B33 1.13-1.14, A55 0.97-1.12, B55 1.24-1.37 (the 2 m mesh
    # error, <= 3 % in heave and 4 % in pitch damping, is added to the end effect).  (The earlier bounds of 10 % and
    # 30 % came from the indirect BIE, whose coarse-mesh error happened to bring strip and 3D closer.)
    # 17 % and 45 %: the 2 m values plus 3 % and 8 % margin for the mesh error's variation over k B.
    for name in ("added_mass", "radiation_damping"):
        np.testing.assert_allclose(diag(strip, name, "Heave"), diag(d3, name, "Heave"), rtol=0.17)
        np.testing.assert_allclose(diag(strip, name, "Pitch"), diag(d3, name, "Pitch"), rtol=0.45)


def test_exciting_forces_against_3d(box_strip_and_3d):
    strip, d3 = box_strip_and_3d
    f2, f3 = strip.excitation_force, d3.excitation_force.sel(wave_direction=strip.wave_direction)
    # beam seas: sway and heave are 2D problems along most of the hull; measured strip/3D (direct BIE) 0.98-0.99
    # (sway) and 1.05-1.08 (heave) on the 1 m mesh, 1.07-1.13 (heave) on this 2 m mesh, whose error is <= 4.6 %;
    # 16 %: the 2 m heave ratio plus a 3 % margin for the mesh error's variation over k B
    for dof in ("Sway", "Heave"):
        a = f2.sel(wave_direction=np.pi / 2, influenced_dof=dof).values
        b = f3.sel(wave_direction=np.pi / 2, influenced_dof=dof).values
        np.testing.assert_allclose(np.abs(a), np.abs(b), rtol=0.16, err_msg=dof)


def test_head_sea_forces_against_3d():
    """Head seas, kL = 2-6 (away from the heave cancellation at kL = 2 pi n): heave and pitch vs Capytaine."""
    from seaload.bem3d import box_barge, solve_body

    length, beam, draft = BOX
    k = np.array([2.0, 4.0, 6.0]) / length
    omega = np.sqrt(G * k)
    strip = strip_theory(prismatic(rectangle(beam, draft, n_panels=30), length, 20), omega, [np.pi])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d3 = solve_body(box_barge(length, beam, draft, panel_size=2.0), omega, [np.pi])
    for dof, tol in (("Heave", 0.10), ("Pitch", 0.26)):
        a = strip.excitation_force.sel(influenced_dof=dof).values[:, 0]
        b = d3.excitation_force.sel(influenced_dof=dof).values[:, 0]
        # relative to the largest force of the range: the head-sea forces change sign along kL.  Heave: the
        # issue's 6 % end effect plus mesh (measured 8.1 % on 2 m, 7.8 % on 1 m panels: mesh-converged);
        # pitch: the 26 % pitch end-effect bound (measured 20 % on both meshes, in the real part of
        # the diffraction moment: strip theory's 2D damping is 20 % above the 3D one)
        assert np.abs(a - b).max() <= tol * np.abs(b).max(), dof
    # surge in the long wave (kL = 2): FK on the end faces plus the Morison diffraction C_a FK; C_a = 0.03
    # (Lamb) vs the 3D box's ~0.1 (its surge added mass is 3x the spheroid's) makes ~7 %; at kL >= 4 the
    # end faces diffract and radiate (measured 30 %), which the Morison estimate does not model
    a = complex(strip.excitation_force.sel(influenced_dof="Surge").values[0, 0])
    b = complex(d3.excitation_force.sel(influenced_dof="Surge").values[0, 0])
    assert abs(a - b) <= 0.10 * abs(b)


@pytest.mark.slow
def test_heave_and_pitch_coefficients_against_fine_3d():
    from seaload.bem3d import box_barge, solve_body

    length, beam, draft = BOX
    omega = np.sqrt(G * K_B / beam)
    strip = strip_theory(prismatic(rectangle(beam, draft, n_panels=60), length, 20), omega, [np.pi])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d3 = solve_body(box_barge(length, beam, draft, panel_size=1.0), omega, [np.pi])
    # converged-ish 3D (1 m panels, 1520 panels, direct BIE): the end effect, measured strip/3D (40-panel
    # sections) 0.98-1.03 (A33), 1.11-1.12 (B33), 1.00-1.16 (A55), 1.21-1.33 (B55); 15 % and 40 %: those plus a
    # margin of the 2 m -> 1 m change (<= 3 % heave, 4 % pitch), which bounds the remaining mesh error
    for name in ("added_mass", "radiation_damping"):
        np.testing.assert_allclose(diag(strip, name, "Heave"), diag(d3, name, "Heave"), rtol=0.15)
        np.testing.assert_allclose(diag(strip, name, "Pitch"), diag(d3, name, "Pitch"), rtol=0.40)


def test_froude_krylov_same_convention_as_capytaine(box_strip_and_3d):
    strip, d3 = box_strip_and_3d
    for dof in ("Surge", "Heave", "Pitch"):
        a = strip.Froude_Krylov_force.sel(wave_direction=np.pi, influenced_dof=dof).values
        b = d3.Froude_Krylov_force.sel(wave_direction=np.pi, influenced_dof=dof).values
        # same sign and phase convention: Capytaine's one-point-per-panel FK on 2 m panels vs exact pressure
        # integrals (measured <= 0.9 % in surge and heave, 3 % in pitch where the head-sea moment nearly cancels)
        assert np.abs(a - b).max() <= 0.05 * np.abs(b).max(), dof


def test_reference_point_transfer():
    """Coefficients and forces about another point equal seaload.motions.transfer_reference_point of the origin's."""
    from seaload.motions import transfer_reference_point

    hull = StripHull([Strip(-30.0, 5.0, rectangle(10.0, 4.0, n_panels=24)),
                      Strip(5.0, 25.0, rectangle(8.0, 3.0, center=0.5, n_panels=24))])
    point = (3.0, -0.7, -1.5)
    args = ([0.6, 1.1], [np.pi, 2.2])
    at_origin = strip_theory(hull, *args)
    direct = strip_theory(hull, *args, reference_point=point)
    moved = transfer_reference_point(at_origin, (0.0, 0.0, 0.0), point)
    for name in ("added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force"):
        scale = np.abs(direct[name]).max().item()
        # the 2D roll normal is linear in the reference point, so the panel method's roll potential about
        # another point is the same linear combination of its sway/heave/roll solutions: round-off (3e-16)
        np.testing.assert_allclose(direct[name].values, moved[name].values, rtol=0, atol=1e-12 * scale,
                                   err_msg=name)


def test_n_panels_repanels_every_section():
    hull = prismatic(rectangle(10.0, 4.0, n_panels=12), 40.0, 4)
    a = strip_theory(hull, [0.9], [np.pi], n_panels=30)
    b = strip_theory(prismatic(rectangle(10.0, 4.0, n_panels=30), 40.0, 4), [0.9], [np.pi])
    np.testing.assert_allclose(a.added_mass.values, b.added_mass.values, rtol=1e-12)  # same panels: round-off


def test_submerged_twin_pontoons():
    """Two submerged pontoons (a semi-submersible's lower hull): runs, no waterplane, heave FK from the volume."""
    pontoons = multi_hull(submerged_circle(2.0, 8.0, n_panels=32), [-15.0, 15.0])
    hull = prismatic(pontoons, 60.0, 3, submerged=True)
    ds = strip_theory(hull, [0.3, 0.8], [np.pi / 2, np.pi])
    assert hull.waterplane()[0] == 0.0
    assert "hull_Froude_Krylov_force_even" in ds
    # long waves (omega = 0.3, k = 0.009): heave FK on a submerged body -> rho V dw/dt-type term
    # -omega^2 rho V e^{kz}... i.e. |F3^FK| ~ rho g k V e^{-k z_c}; (kR)^2 and k * spacing corrections ~ 1 %
    k = 0.3**2 / G
    fk = abs(complex(ds.Froude_Krylov_force.sel(influenced_dof="Heave").values[0, 1]))
    ref = RHO * G * k * hull.displaced_volume * np.exp(-k * 8.0) * abs(np.sinc(k * 60.0 / (2 * np.pi)))
    assert fk == pytest.approx(ref, rel=0.02)


# ------------------------------------------------------------------ datasets and bad input
def test_dataset_schema_and_rao(barge_finite_depth):
    from seaload.motions import MassModel, rao

    _, omega, ds = barge_finite_depth
    assert list(ds.influenced_dof.values) == list(DOFS) and list(ds.radiating_dof.values) == list(DOFS)
    assert float(ds.water_depth) == 10.0 and ds.added_mass.attrs["units"]
    mass = MassModel(RHO * 120 * 40 * 5, (0.0, 0.0, -1.0), (12.0, 35.0, 36.0))
    ds2 = strip_theory(prismatic(rectangle(40.0, 5.0, n_panels=40), 120.0, 12), [0.05, 0.6], [np.pi],
                       water_depth=10.0, mass=mass)
    xi = rao(ds2)
    assert xi.dims == ("omega", "wave_direction", "radiating_dof") and np.all(np.isfinite(xi.values))
    # long waves: a free barge heaves with the wave, |xi_3| = sin(kL/2)/(kL/2) = 0.985 at kL = 0.6 (omega = 0.05,
    # d = 10 m) with an inertia correction omega^2 (m + a33)/C33 < 1 %; 3 % bounds both
    assert abs(abs(complex(xi.sel(radiating_dof="Heave").values[0, 0])) - 1.0) < 0.03


@pytest.mark.parametrize("make, match", [
    (lambda: StripHull([Strip(0.0, 10.0, rectangle(2.0, 1.0)), Strip(-10.0, 0.0, rectangle(2.0, 1.0))]), "order"),
    (lambda: StripHull([Strip(0.0, 10.0, rectangle(2.0, 1.0)), Strip(5.0, 15.0, rectangle(2.0, 1.0))]), "overlap"),
    (lambda: Strip(0.0, 10.0, rectangle(2.0, 1.0), submerged=True), "submerged"),
    (lambda: Strip(10.0, 0.0, rectangle(2.0, 1.0)), "x_start < x_end"),
    (lambda: prismatic(rectangle(2.0, 1.0), -5.0, 3), "length"),
    (lambda: strip_theory(prismatic(rectangle(2.0, 1.0), 10.0, 2), [1.0], [180.0]), "degrees"),
    (lambda: strip_theory(prismatic(rectangle(2.0, 1.0), 10.0, 2), [0.0], [0.0]), "omega"),
    (lambda: strip_theory(prismatic(rectangle(2.0, 4.0), 10.0, 2), [1.0], [0.0], water_depth=3.0), "draft"),
    (lambda: strip_theory(rectangle(2.0, 1.0), [1.0], [0.0]), "StripHull"),
    (lambda: strip_theory(prismatic(rectangle(2.0, 1.0), 10.0, 2), [1.0], [0.0], mass=5.0), "mass"),
    (lambda: strip_theory(prismatic(rectangle(2.0, 1.0), 10.0, 2), [1.0], [0.0],
                          axial_added_mass_coefficient=-1.0), "axial"),
])
def test_bad_input_raises(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_per_hull_radiation_sums_to_the_section():
    """The per-hull radiation forces of a twin section add up to the section's (one solve, split by hull)."""
    from seaload.sections import multi_hull, rectangle
    from seaload.strip import prismatic
    from seaload.strip.sectional import sectional_coefficients

    twin = multi_hull(rectangle(4.0, 3.0, n_panels=24), [-6.0, 6.0])
    sec = sectional_coefficients(prismatic(twin, 20.0, 2), [0.6, 1.1], [0.0])
    for name, part in (("added_mass", "hull_added_mass"), ("radiation_damping", "hull_radiation_damping")):
        total = sec[name].values
        np.testing.assert_allclose(sec[part].sum("hull").values, total, rtol=0, atol=1e-10 * np.abs(total).max())
    # the symmetric twin: heave on each hull is half of the section's, sway-heave cross terms opposite
    a = sec.hull_added_mass.isel(section=0, omega=0)
    np.testing.assert_allclose(a.isel(hull=0).sel(influenced_dof="Heave", radiating_dof="Heave"),
                               0.5 * sec.added_mass.isel(section=0, omega=0).sel(influenced_dof="Heave", radiating_dof="Heave"), rtol=1e-8)
