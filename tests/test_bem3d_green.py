"""The workbook's finite-depth Green function (seaload.bem3d.green) and 3D solves from k d = 0.01 up.

Independent references: the boundary conditions the Green function must satisfy (free surface, sea floor),
its reciprocity, the long-wave limits of seaload.bem3d.limits (derived from energy flux and hydrostatics,
not from any solver), the Haskind relation, the 2D eigenfunction section for a long barge, and Capytaine's
Delhommeau Green function where that one is reliable (k d >= 0.5).  The point-by-point comparison with a
quadrature of John's integral is tests/test_oracle_john_green.py; the truncated cylinder by eigenfunction
matching is tests/test_oracle_cylinder.py and tests/test_bem3d_finite_depth.py.
"""

import warnings

import numpy as np
import pytest
import capytaine as cpt

from seaload.bem3d import (
    MIN_KD,
    ResolutionWarning,
    box_barge,
    long_wave_heave_added_mass_slope,
    long_wave_heave_damping,
    long_wave_heave_force,
    make_solver,
    solve_body,
    truncated_cylinder,
)
from seaload.bem3d.green import FiniteDepthGreenFunction, wave_part
from seaload.bem3d.solve import GREEN_FUNCTION_SETTINGS
from seaload.sections.geometry import rectangle
from seaload.sections.solve import solve_section

G = 9.81
RHO = 1000.0
DEPTH = 10.0


def omega_at(kd, depth=DEPTH):
    k = kd / depth
    return float(np.sqrt(G * k * np.tanh(kd)))


# ------------------------------------------------------------ the kernel, point by point

# horizontal distances in every representation of the kernel: Linton (R/d < 5e-4), Pidcock (< 0.05),
# eigenfunctions with Pade (< 0.5), eigenfunctions (>= 0.5)
R_OVER_D = [2e-4, 0.01, 0.2, 1.0, 3.0]


@pytest.mark.parametrize("kd", [0.01, 0.3, 3.0])
@pytest.mark.parametrize("r_over_d", R_OVER_D)
def test_wave_part_is_reciprocal(kd, r_over_d):
    z, zeta = -0.13 * DEPTH, -0.71 * DEPTH
    a = wave_part(r_over_d * DEPTH, z, zeta, kd / DEPTH, DEPTH)[0]
    b = wave_part(r_over_d * DEPTH, zeta, z, kd / DEPTH, DEPTH)[0]
    # G(x, xi) = G(xi, x); the series are truncated at an absolute 1e-6 (1/m) in the kernel
    assert abs(a - b) <= 1e-5 * max(abs(a), 1.0 / DEPTH)


@pytest.mark.parametrize("kd", [0.01, 0.3, 3.0])
@pytest.mark.parametrize("r_over_d", R_OVER_D)
def test_wave_part_satisfies_free_surface_and_bottom_conditions(kd, r_over_d):
    """dG/dz = nu G on z = 0 and dG/dz = 0 on z = -d, for the full G = 1/r + 1/r' + G_w.

    The conditions hold at the field point z, not at the source point zeta: they fail if the derivative is
    taken with respect to the wrong vertical coordinate (the Capytaine 3.0 wrapper bug).
    """
    k = kd / DEPTH
    nu = k * np.tanh(kd)
    R, zeta = r_over_d * DEPTH, -0.37 * DEPTH
    Gw, _, dGw = wave_part(R, 0.0, zeta, k, DEPTH)
    r = np.hypot(R, zeta)
    # on z = 0 the Rankine pair 1/r + 1/r' has zero z-derivative and equals 2/r
    scale = max(abs(dGw), nu * (2 / r + abs(Gw)), 1.0 / DEPTH**2)
    # below R/d = 0.05 FinGreen3D's Pidcock representation (clamped below 5e-4) is used: measured 2.4e-4 of
    # the scale at R/d = 2e-4 and 0.01, harmless against a constant-panel BEM's own error (>= 1e-3); from
    # 0.05 up seaload sums John's series to exp(-40): round-off (the oracle test measures <= 1.2e-12)
    tol = 5e-4 if r_over_d < 0.05 else 1e-10
    assert abs(dGw - nu * (2.0 / r + Gw)) <= tol * scale
    Gw, _, dGw = wave_part(R, -DEPTH, zeta, k, DEPTH)
    r, rp = np.hypot(R, -DEPTH - zeta), np.hypot(R, -DEPTH + zeta)
    d_rankine = -(-DEPTH - zeta) / r**3 - (-DEPTH + zeta) / rp**3
    assert abs(dGw + d_rankine) <= tol * max(abs(d_rankine), 1.0 / DEPTH**2)
    # and the source-point derivative is a different number away from z = zeta
    dGw_source = wave_part(R, zeta, -DEPTH, k, DEPTH)[2]
    if r_over_d < 1.0:
        assert abs(dGw_source - dGw) > 1e-2 * abs(d_rankine)


# ------------------------------------------------------------ 3D solves in the long-wave limit

@pytest.fixture(scope="module")
def paper_d_barge():
    """The 60 x 40 x 5.4 m barge of paper D (Fig. 7/8) with 4.5 m panels; no lid (irregular frequencies are
    far above the long-wave range)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ResolutionWarning)
        return box_barge(60.0, 40.0, 5.4, panel_size=4.5, lid=False)


LOW_KD = [0.01, 0.02, 0.05]


@pytest.fixture(scope="module")
def low_kd_solution(paper_d_barge):
    omega = [omega_at(kd) for kd in LOW_KD]
    return solve_body(paper_d_barge, omega, np.arange(5) * np.pi / 8, water_depth=DEPTH, method="direct")


def test_indirect_method_reaches_the_long_wave_damping_as_the_mesh_is_refined():
    """The source (indirect) method converges at first order in the panel size (tests/test_bem3d_converge.py):
    its B33 / limit at kd = 0.01 measured 0.944 / 0.979 / 0.982 at 4.5 / 3 / 2 m panels (direct: 0.996)."""
    omega = [omega_at(0.01)]
    ratios = []
    for panel in (4.5, 3.0):
        body = box_barge(60.0, 40.0, 5.4, panel_size=panel, lid=False)
        ds = solve_body(body, omega, 0.0, water_depth=DEPTH, method="indirect")
        b33 = float(ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave")[0])
        ratios.append(b33 / long_wave_heave_damping(omega[0], 60.0 * 40.0, DEPTH))
    assert abs(ratios[1] - 1.0) < abs(ratios[0] - 1.0)
    assert abs(ratios[1] - 1.0) < 0.025   # first-order mesh error of 3 m panels on a 5.4 m draft


def test_long_wave_heave_damping_force_and_added_mass(low_kd_solution):
    ds = low_kd_solution
    awp = 60.0 * 40.0
    b33 = ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    ratio = b33 / long_wave_heave_damping(ds.omega.values, awp, DEPTH)
    # B33 -> rho omega A_wp^2 / (4 d); the first correction is O((k L)^2) ~ 1e-3 at kd = 0.01 (kL = 0.06),
    # measured 0.996 / 0.989 / 0.951 at kd = 0.01 / 0.02 / 0.05 (3.33 m panels): within 1 % at kd = 0.01
    assert abs(ratio[0] - 1.0) < 0.01
    assert ratio[0] > ratio[1] > ratio[2]                       # and approached monotonically
    f3 = np.abs(ds.excitation_force.sel(influenced_dof="Heave", wave_direction=0.0).values)
    assert abs(f3[0] / long_wave_heave_force(awp) - 1.0) < 0.005  # F3 -> rho g A_wp; 1 - O((kL)^2)
    f1 = np.abs(ds.excitation_force.sel(influenced_dof="Surge", wave_direction=0.0).values)
    kd = np.asarray(LOW_KD)
    # F1 = O(k d): doubling k d doubles it, to O((k L)^2) = 0.4 % at kd = 0.02
    assert f1[1] / f1[0] == pytest.approx(kd[1] / kd[0], rel=5e-3)
    a33 = ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    slope = (a33[0] - a33[1]) / np.log(kd[1] / kd[0])
    # A33 = (rho A_wp^2 / (2 pi d)) ln(1/kd) + C + O((kL)^2 ln kL): the slope between kd = 0.01 and 0.02
    # was 1.4 % above the limit (3.33 m panels)
    assert slope / long_wave_heave_added_mass_slope(awp, DEPTH) == pytest.approx(1.0, abs=0.03)


def test_haskind_damping_from_exciting_force_at_low_kd(low_kd_solution):
    """B_jj = k / (8 pi rho g c_g) * integral over headings of |X_j|^2 (Newman 1962), finite-depth c_g.

    A far-field identity (it tests the exciting forces against the damping, not either alone).
    """
    from seaload.waves import group_velocity, wavenumber
    ds = low_kd_solution
    assert np.allclose(ds.wave_direction.values, np.arange(5) * np.pi / 8)
    k = wavenumber(ds.omega.values, DEPTH)
    cg = group_velocity(ds.omega.values, DEPTH)
    for dof in ("Surge", "Sway", "Heave", "Roll", "Pitch"):
        x2 = np.abs(ds.excitation_force.sel(influenced_dof=dof).values) ** 2      # (omega, beta)
        # doubly symmetric body: |X(beta)|^2 is even with period pi, so the 16-node periodic trapezoid over
        # [0, 2 pi) folds onto the five headings 0 ... pi/2 (exact for trigonometric polynomials of degree
        # < 16 in beta; in long waves |X|^2 is of degree 2)
        integral = np.pi / 4 * (x2[:, 0] + 2 * x2[:, 1] + 2 * x2[:, 2] + 2 * x2[:, 3] + x2[:, 4])
        b_haskind = k / (8 * np.pi * RHO * G * cg) * integral
        b = ds.radiation_damping.sel(influenced_dof=dof, radiating_dof=dof).values
        assert b_haskind == pytest.approx(b, rel=0.02), dof     # the 2 %


def test_finite_depth_solves_are_deterministic(paper_d_barge):
    a = solve_body(paper_d_barge, [omega_at(0.02)], 0.0, water_depth=DEPTH)
    b = solve_body(paper_d_barge, [omega_at(0.02)], 0.0, water_depth=DEPTH)
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        assert a[name].values.tobytes() == b[name].values.tobytes(), name


# ------------------------------------------------------------ where Capytaine's Delhommeau is reliable

CONTINUITY_KD = [0.5, 1.0, 2.0, 3.0]


@pytest.mark.parametrize("depth_over_draft", [2.0, 5.0])
@pytest.mark.parametrize("method", ["direct", "indirect"])
def test_continuity_with_delhommeau_above_kd_half(method, depth_over_draft):
    """The new route and Capytaine's Delhommeau (Prony fit) within 0.5 % of each curve's maximum, kd >= 0.5.

    (This is what lets solve_body hand k d >= KD_SWITCH = 1 to Delhommeau.)

    On the truncated cylinder (a = T = 1 m, 0.14 m panels, axisymmetric) the two Green functions are two
    quadratures of one kernel and agree to ~0.1 %.  On coarse box meshes they differ more, by a mesh effect
    (paper D barge, 3.33 m / 2 m panels on a 5.4 m draft in 10 m: heave added mass at kd = 2 1.6 % / 0.9 %
    apart, shrinking with the panel size), which is why a smooth body is used here.
    """
    d = depth_over_draft
    body = truncated_cylinder(1.0, 1.0, panel_size=0.14, water_depth=d)
    omega = [omega_at(kd, d) for kd in CONTINUITY_KD]
    problems = [cpt.RadiationProblem(body=body, omega=w, radiating_dof=dof, water_depth=d)
                for w in omega for dof in ("Surge", "Heave", "Pitch")]
    problems += [cpt.DiffractionProblem(body=body, omega=w, wave_direction=0.0, water_depth=d) for w in omega]
    datasets = []
    for gf in (FiniteDepthGreenFunction(kd_switch=np.inf, **GREEN_FUNCTION_SETTINGS),   # never Delhommeau
               cpt.Delhommeau(**GREEN_FUNCTION_SETTINGS)):
        results = cpt.BEMSolver(green_function=gf, method=method).solve_all(problems, progress_bar=False)
        datasets.append(cpt.assemble_dataset(results, hydrostatics=False))
    ours, ref = datasets
    for dof in ("Surge", "Heave", "Pitch"):
        for name in ("added_mass", "radiation_damping"):
            a = ours[name].sel(influenced_dof=dof, radiating_dof=dof).values
            b = ref[name].sel(influenced_dof=dof, radiating_dof=dof).values
            assert np.max(np.abs(a - b)) <= 5e-3 * np.max(np.abs(b)), (dof, name)
        a = ours.excitation_force.sel(influenced_dof=dof).values.ravel()
        b = ref.excitation_force.sel(influenced_dof=dof).values.ravel()
        assert np.max(np.abs(a - b)) <= 5e-3 * np.max(np.abs(b)), (dof, "excitation_force")


# ------------------------------------------------------------ the 2D limit, and the wrapper bug

@pytest.fixture(scope="module")
def long_barge():
    """200 x 20 x 5 m (L/B = 10), 2.5 m panels (992), no lid."""
    return box_barge(200.0, 20.0, 5.0, panel_size=2.5, lid=False)


def test_long_barge_tends_to_the_2d_section_and_capytaine_fingreen3d_does_not(long_barge):
    """Heave per metre of a long barge at kd = 0.6 (lambda / L = 0.52) against the eigenfunction section.

    The 3D values per metre differ from 2D by the end effects of L/B = 10 (measured: A33 +7 % and +4 % at
    2.5 m and 1.67 m panels, B33 -5 % at both); Capytaine 3.0's FinGreen3D wrapper gives A33 20 % below 2D
    (and further off on finer meshes), the swapped vertical coordinates of its wave-part gradient.
    """
    omega = omega_at(0.6)
    sec = solve_section(rectangle(20.0, 5.0, n_panels=80), [omega], water_depth=DEPTH, method="eigenfunction")
    a2 = float(sec.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave")[0]) * 200.0
    b2 = float(sec.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave")[0]) * 200.0
    ds = solve_body(long_barge, [omega], 0.0, water_depth=DEPTH, method="direct")
    a3 = float(ds.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave")[0])
    b3 = float(ds.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave")[0])
    assert a3 / a2 == pytest.approx(1.0, abs=0.10)     # end effects of L/B = 10: +7 % (mesh) measured
    assert b3 / b2 == pytest.approx(1.0, abs=0.08)     # -5 % measured, mesh-converged to 0.3 %
    fg = cpt.BEMSolver(green_function=cpt.FinGreen3D(), method="direct").solve(
        cpt.RadiationProblem(body=long_barge, omega=omega, radiating_dof="Heave", water_depth=DEPTH))
    assert fg.added_mass["Heave"] / a3 < 0.85          # the upstream bug, still there in Capytaine 3.0.0


# ------------------------------------------------------------ range and mesh checks

def test_refuses_below_the_validated_kd(paper_d_barge):
    with pytest.raises(ValueError, match="validated range"):
        solve_body(paper_d_barge, [omega_at(0.5 * MIN_KD)], 0.0, water_depth=DEPTH)


def test_warns_when_panels_exceed_the_gap_under_the_keel():
    body = box_barge(20.0, 20.0, 5.0, panel_size=2.5, lid=False)
    with pytest.warns(ResolutionWarning, match="under-keel clearance"):
        solve_body(body, [omega_at(0.5, 6.0)], 0.0, water_depth=6.0)   # clearance 1 m < 2.5 m panels


def test_drift_solves_in_long_waves():
    """seaload.drift uses the same Green function down to k d = 0.01: the drift force vanishes in long waves."""
    from seaload.papers.d import barge as studies
    barge = studies.paper_d_barge("F7")
    omega = [omega_at(0.02), omega_at(1.5)]
    ds = studies.barge_drift(barge, omega, [np.pi / 2], water_depth=DEPTH, panel_size=6.0, drift_methods=["far_field"])
    f2 = studies.drift_coefficients(ds.drift_force.sel(drift_method="far_field", wave_direction=np.pi / 2),
                                    barge).sel(drift_dof="Sway").values
    # long waves pass the barge (drift ~ (k l)^4 = 1e-6 at kd = 0.02, k l = 0.06); short ones reflect (f2 ~ 1-3)
    assert abs(f2[0]) < 1e-3 * abs(f2[1]) and f2[1] > 0.5


def test_2d_section_heave_damping_long_wave_limit():
    """b33 -> (rho B^2 / 2) sqrt(g / d) for a 2D section as k d -> 0 (shallow-water plane waves on both sides)."""
    from seaload.bem3d import long_wave_heave_damping_2d
    omega = [omega_at(kd) for kd in (0.005, 0.01, 0.02)]
    sec = solve_section(rectangle(40.0, 5.4), omega, water_depth=DEPTH, method="eigenfunction")
    b33 = sec.radiation_damping.sel(influenced_dof="Heave", radiating_dof="Heave").values
    ratio = b33 / long_wave_heave_damping_2d(40.0, DEPTH)
    # the correction is O((k B)^2): measured 1.0e-5 / 4.1e-5 / 1.6e-4 at kd = 0.005 / 0.01 / 0.02
    # (k B = 0.02 / 0.04 / 0.08), growing fourfold per doubling of k
    assert abs(ratio[0] - 1.0) < 1e-4
    assert abs(ratio[0] - 1.0) < abs(ratio[1] - 1.0) < abs(ratio[2] - 1.0)


def test_bodies_near_the_sea_floor_keep_the_fingreen3d_route():
    from seaload.bem3d.solve import make_green_function
    body = box_barge(20.0, 20.0, 5.4, panel_size=5.0, lid=False)
    assert make_green_function(body, 10.0).kd_switch == np.inf          # clearance 0.46 d
    assert make_green_function(body, 10.8).kd_switch == 1.0             # clearance 0.50 d
    assert make_green_function(body, np.inf).kd_switch == 1.0           # deep water: Delhommeau anyway
    assert make_green_function().kd_switch == 1.0
