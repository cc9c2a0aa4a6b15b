"""Tests of seaload.drift: far-field (Maruo-Newman) and near-field (Pinkster) mean drift loads.

Independent references: quadrature of the depth integrals; the energy
identity between radiation damping (Capytaine's pressure integration) and
the far-field Kochin function; the optical theorem; the analytic
MacCamy-Fuchs Kochin function of a bottom-mounted cylinder with its
geometric-optics short-wave limit 2/3 rho g A^2 a; near field vs far field;
the short-wave limit 1/2 rho g A^2 L of a long box in beam seas; symmetry.
Meshes are modest (<= ~900 panels) in the default tests; mesh-convergence
runs are marked slow (they run only when "-m slow" is selected).
"""

import numpy as np
import pytest
import capytaine as cpt
from scipy.integrate import quad
from scipy.special import h1vp, jvp

import seaload.drift as dr
from seaload.bem3d.meshes import open_box_mesh
from seaload.motions import MassModel, hydrostatic_stiffness, inertia_matrix

cpt.set_logging("ERROR")
RHO, G = 1000.0, 9.81


def solve_indirect(*args, **kwargs):
    """The indirect-method solve these tests' measured numbers were taken with (sources for the near field)."""
    return dr.solve_first_order(*args, method="indirect", **kwargs)


@pytest.fixture
def slow_only(request):
    expr = request.config.getoption("-m") or ""
    if "slow" not in expr or "not slow" in expr:
        pytest.skip("slow: run with -m slow")


# --------------------------------------------------------------------------
#  Bodies (built through the waterline and clipped; no deck on z = 0)
# --------------------------------------------------------------------------

def hemisphere(resolution=(20, 40), dofs=None):
    mesh = cpt.mesh_sphere(radius=1.0, center=(0, 0, 0), resolution=resolution).immersed_part()
    return cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(only=dofs, rotation_center=(0, 0, 0)), name="hemisphere")




def box_body(length, beam, draft, n, *, cosine=True, lid_omega=None):
    mesh = open_box_mesh(length, beam, draft, *n, cosine=cosine)
    lid = None
    if lid_omega is not None:  # irregular-frequency lid below the free surface
        lid = mesh.generate_lid(z=mesh.lowest_lid_position(lid_omega))
    return cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)), name="box")


def hemisphere_mass(z_g=-0.2, k=0.5):
    v = 2 / 3 * np.pi
    mm = MassModel(mass=RHO * v, center_of_gravity=(0, 0, z_g), radii_of_gyration=(k, k, k))
    c = hydrostatic_stiffness(waterplane_area=np.pi, waterplane_center=(0, 0), waterplane_inertia=(np.pi / 4, np.pi / 4, 0),
                              displaced_volume=v, center_of_buoyancy=(0, 0, -3 / 8), mass=RHO * v,
                              center_of_gravity=(0, 0, z_g), rho=RHO, g=G)
    return inertia_matrix(mm), c


def barge_mass(length=3.0, beam=2.0, draft=0.27):
    """Paper D Fig. 7-8 barge (60 x 40 x 5.4 m, KG = draft, i = 14.4, 17.64, 21.34 m) at scale 1/20."""
    v = length * beam * draft
    mm = MassModel(mass=RHO * v, center_of_gravity=(0, 0, 0), radii_of_gyration=(0.72, 0.882, 1.067))
    c = hydrostatic_stiffness(waterplane_area=length * beam, waterplane_center=(0, 0),
                              waterplane_inertia=(length * beam**3 / 12, beam * length**3 / 12, 0),
                              displaced_volume=v, center_of_buoyancy=(0, 0, -draft / 2), mass=RHO * v,
                              center_of_gravity=(0, 0, 0), rho=RHO, g=G)
    return inertia_matrix(mm), c


@pytest.fixture(scope="module")
def fixed_hemisphere_deep():
    return solve_indirect(hemisphere(), np.linspace(1.0, 4.0, 7), [0.0, 0.7], restrained=True)


@pytest.fixture(scope="module")
def hemisphere_deep_translations():
    return solve_indirect(hemisphere((30, 60), dofs=["Surge", "Sway", "Heave"]), np.linspace(1.0, 4.0, 7), [0.0])


# --------------------------------------------------------------------------
#  Pure functions
# --------------------------------------------------------------------------

@pytest.mark.parametrize("kd", [0.3, 1.0, 3.0, 30.0])
def test_depth_normalisation_and_group_ratio_against_quadrature(kd):
    k, d = 0.7, kd / 0.7
    n0 = quad(lambda z: (np.cosh(k * (z + d)) / np.cosh(k * d)) ** 2, -d, 0)[0]
    # quad is accurate to ~1e-12 on this smooth integrand
    assert dr.depth_normalisation(k, d) == pytest.approx(n0, rel=1e-9)
    f0, df0 = dr.depth_profiles(k, np.array([-0.3 * d]), d)
    assert f0[0] == pytest.approx(np.cosh(0.7 * k * d) / np.cosh(k * d), rel=1e-12)
    assert df0[0] == pytest.approx(k * np.sinh(0.7 * k * d) / np.cosh(k * d), rel=1e-12)
    # n_g = c_g / c from the dispersion relation by finite differences of omega(k)
    om = lambda kk: np.sqrt(G * kk * np.tanh(kk * d))
    cg = (om(k * (1 + 1e-6)) - om(k * (1 - 1e-6))) / (2e-6 * k)
    assert dr.group_phase_ratio(k, d) == pytest.approx(cg / (om(k) / k), rel=1e-6)  # FD error ~1e-10
    assert dr.depth_normalisation(k, np.inf) == 1 / (2 * k)


def cylinder_kochin(ka, theta):
    """MacCamy-Fuchs far field of a fixed bottom-mounted cylinder (radius 1), beta = 0: H = -sum eps_m J_m'/H_m' cos m theta."""
    m = np.arange(int(1.5 * ka) + 40)
    coef = -np.where(m == 0, 1, 2) * jvp(m, ka) / h1vp(m, ka)
    h = np.cos(np.outer(theta, m)) @ coef
    dh = -np.sin(np.outer(theta, m)) @ (m * coef)
    return h, dh, coef.sum()


@pytest.mark.parametrize("ka", [40.0, 80.0])
def test_maruo_cylinder_short_wave_limit_and_optical_theorem(ka):
    nt = dr.default_n_theta(ka, 1.0)
    theta = 2 * np.pi * np.arange(nt) / nt
    h, dh, hb = cylinder_kochin(ka, theta)
    # optical theorem (energy conservation) holds to round-off for the exact Kochin function
    assert 2 * np.pi / nt * np.sum(np.abs(h) ** 2) == pytest.approx(-2 * np.pi * hb.real, rel=1e-10)
    f = dr.maruo_drift_force(theta, h, dh, 0.0, hb, 0.0, wavenumber=ka, rho=RHO, g=G)
    # geometric optics: F = 2/3 rho g A^2 a; the finite-ka correction is 0.35 % at ka = 40, 0.15 % at 80
    assert f[0] / (RHO * G) == pytest.approx(2 / 3, rel=0.01)
    assert abs(f[1]) < 1e-9 * f[0] and abs(f[2]) < 1e-9 * f[0]   # symmetric about beta = 0


def test_maruo_moment_transfers_with_the_reference_point():
    rng = np.random.default_rng(1)
    k, nt = 1.3, 256
    theta = 2 * np.pi * np.arange(nt) / nt
    m = np.arange(-6, 7)
    c = rng.normal(size=m.size) + 1j * rng.normal(size=m.size)
    kochin = lambda t: np.exp(1j * np.outer(t, m)) @ c
    dkochin = lambda t: np.exp(1j * np.outer(t, m)) @ (1j * m * c)
    beta, shift = 0.4, np.array([2.0, -1.5])
    f0 = dr.maruo_drift_force(theta, kochin(theta), dkochin(theta), beta, kochin([beta])[0], dkochin([beta])[0], wavenumber=k)
    # the same waves seen from an origin moved by -shift: H_c = H exp(i k shift.(e_beta - e_theta))
    ph = lambda t: np.exp(1j * k * (shift @ [np.cos(beta), np.sin(beta)] - shift[0] * np.cos(t) - shift[1] * np.sin(t)))
    dph = lambda t: 1j * k * (shift[0] * np.sin(t) - shift[1] * np.cos(t)) * ph(t)
    hc = lambda t: kochin(t) * ph(t)
    dhc = lambda t: dkochin(t) * ph(t) + kochin(t) * dph(t)
    f1 = dr.maruo_drift_force(theta, hc(theta), dhc(theta), beta, hc(np.array([beta]))[0], dhc(np.array([beta]))[0], wavenumber=k)
    # same force; moment about the new origin = moment about the old + shift x F (exact: trigonometric polynomial)
    assert np.allclose(f1[:2], f0[:2], rtol=1e-10)
    assert f1[2] == pytest.approx(f0[2] + shift[0] * f0[1] - shift[1] * f0[0], rel=1e-10)


# --------------------------------------------------------------------------
#  Kochin function of Capytaine solutions
# --------------------------------------------------------------------------

@pytest.mark.parametrize("depth", [np.inf, 2.0])
def test_kochin_energy_identity_against_capytaine_damping(depth):
    """B_jj = 2 rho g c_g / (pi k omega^2) ∫ |H_j|^2 dtheta (radiated energy flux) vs pressure-integrated damping."""
    body = hemisphere(dofs=["Surge", "Heave"])
    sol = solve_indirect(body, [1.5, 3.0], [0.0], water_depth=depth)
    hull = body.mesh
    for iw, omega in enumerate(sol.omega):
        k = sol.wavenumber[iw]
        nt = 128
        theta = 2 * np.pi * np.arange(nt) / nt
        cg = dr.group_phase_ratio(k, depth) * omega / k
        for dof in ("Surge", "Heave"):
            res = sol.radiation[iw][dof]
            h, _ = dr.kochin_elevation(theta, centers=hull.faces_centers, normals=hull.faces_normals,
                                       areas=hull.faces_areas, potential=res.potential, omega=omega,
                                       normal_velocity=res.problem.boundary_condition, wavenumber=k,
                                       water_depth=depth, g=G)
            b_far = 2 * RHO * G * cg / (np.pi * k * omega**2) * (2 * np.pi / nt) * np.sum(np.abs(h) ** 2)
            b = res.radiation_damping[dof]
            # 400-panel discretisation: Green-identity Kochin vs pressure integration differ by <~3 % (measured 0.3-2.6 %)
            assert b_far == pytest.approx(b, rel=0.04), (depth, omega, dof)


def test_fixed_body_optical_theorem_and_positive_drift(fixed_hemisphere_deep):
    ds = dr.far_field_drift(fixed_hemisphere_deep)
    f = ds.drift_force
    beta = f.wave_direction
    along = f.sel(influenced_dof="Surge") * np.cos(beta) + f.sel(influenced_dof="Sway") * np.sin(beta)
    # energy: for a fixed, loss-free body the drift along the waves is >= 0 (module docstring of farfield)
    assert float(along.min()) >= -1e-6 * float(along.max())
    # axisymmetric body: force along the waves, no transverse component, no yaw moment
    across = -f.sel(influenced_dof="Surge") * np.sin(beta) + f.sel(influenced_dof="Sway") * np.cos(beta)
    assert float(abs(across).max()) < 1e-2 * float(along.max())     # polygonal mesh breaks axisymmetry slightly
    assert float(abs(f.sel(influenced_dof="Yaw")).max()) < 1e-2 * float(along.max())  # N m vs N over R = 1 m


# --------------------------------------------------------------------------
#  Near field vs far field
# --------------------------------------------------------------------------

def _max_rel_diff(a, b, dof):
    fa, fb = a.drift_force.sel(influenced_dof=dof), b.drift_force.sel(influenced_dof=dof)
    return float(abs(fa - fb).max() / abs(fb).max())


def test_near_far_fixed_hemisphere_deep(fixed_hemisphere_deep):
    ff = dr.far_field_drift(fixed_hemisphere_deep)
    nf = dr.near_field_drift(fixed_hemisphere_deep)
    # 400 panels: measured 3.2 % of the peak (near field converges ~ first order in panel size)
    assert _max_rel_diff(nf, ff, "Surge") < 0.05
    assert set(nf.term.values) == set(dr.NEAR_FIELD_TERMS)
    assert np.allclose(nf.drift_force_terms.sum("term"), nf.drift_force)
    assert ff.attrs["method"] == "far_field" and nf.attrs["method"] == "near_field"
    assert ff.drift_force.attrs["units"] == "N/m^2 or N m/m^2"


def test_near_far_free_hemisphere_translations(hemisphere_deep_translations):
    m, c = hemisphere_mass()
    sel = ["Surge", "Sway", "Heave"]
    xi = dr.motion_rao(hemisphere_deep_translations, inertia_matrix=m.sel(influenced_dof=sel, radiating_dof=sel),
                       hydrostatic_stiffness=c.sel(influenced_dof=sel, radiating_dof=sel))
    ff = dr.far_field_drift(hemisphere_deep_translations, xi)
    nf = dr.near_field_drift(hemisphere_deep_translations, xi)
    fixed = dr.far_field_drift(hemisphere_deep_translations)
    # the free body drifts differently from the fixed one (surge/heave motions radiate)
    assert _max_rel_diff(ff, fixed, "Surge") > 0.1
    # 900 panels: near vs far within 5 % of the peak (400 panels: 6.2 %)
    assert _max_rel_diff(nf, ff, "Surge") < 0.05


def test_near_far_finite_depth_hemisphere():
    sol = solve_indirect(hemisphere(), [1.5, 2.5, 3.5], [0.0], water_depth=2.0, restrained=True)
    ff, nf = dr.far_field_drift(sol), dr.near_field_drift(sol)
    # d = 2 R, kd = 0.6 .. 2.5; measured 2.9 % of the peak at 400 panels
    assert _max_rel_diff(nf, ff, "Surge") < 0.05


def test_far_field_finite_depth_tends_to_deep():
    body = hemisphere(resolution=(12, 24))
    omega = 2.0                                        # k = 0.41 /m (deep)
    deep = dr.far_field_drift(solve_indirect(body, omega, 0.0, restrained=True)).drift_force.values[0, 0, 0]
    errors = []
    for depth in (1.5, 3.0, 6.0, 12.0):
        f = dr.far_field_drift(solve_indirect(body, omega, 0.0, water_depth=depth, restrained=True))
        kd = float(f.wavenumber[0]) * depth
        errors.append((kd, abs(f.drift_force.values[0, 0, 0] / deep - 1)))
    # shallow water changes the drift a lot; the difference decays like the depth effect e^{-2kd}
    assert errors[0][1] > 0.3
    assert all(e1 > e2 for (_, e1), (_, e2) in zip(errors, errors[1:]))
    # measured: kd = 0.87, 1.39, 2.48, 4.89 -> 184 %, 27 %, 1.1 %, 0.17 %
    assert errors[-1][1] < 0.01


def test_head_seas_symmetry_barge():
    sol = solve_indirect(box_body(3.0, 2.0, 0.27, (12, 8, 2)), [2.5, 4.0], [0.0])
    m, c = barge_mass()
    xi = dr.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c)
    for ds in (dr.far_field_drift(sol, xi), dr.near_field_drift(sol, xi), dr.far_field_drift(sol)):
        f = ds.drift_force
        peak = float(abs(f.sel(influenced_dof="Surge")).max())
        # y-symmetric body in head seas: sway drift and yaw moment vanish (round-off of the mirror mesh)
        assert float(abs(f.sel(influenced_dof=["Sway", "Yaw"])).max()) < 1e-6 * peak


def test_oblique_fixed_barge_near_far_and_energy():
    sol = solve_indirect(box_body(3.0, 2.0, 0.27, (24, 16, 4)), [3.0, 4.5], [np.pi / 4], restrained=True)
    ff, nf = dr.far_field_drift(sol), dr.near_field_drift(sol)
    f = ff.drift_force.isel(wave_direction=0)
    assert float((f.sel(influenced_dof="Surge") + f.sel(influenced_dof="Sway")).min()) > 0   # energy: along the waves >= 0
    # sharp-cornered box, 704 cosine-clustered panels: the near field's velocity-squared term converges slowly
    # near the bilges (measured 6.4 % / 14.7 % of the peak for surge / sway); 10 % needs finer meshes (slow test)
    assert _max_rel_diff(nf, ff, "Surge") < 0.10
    assert _max_rel_diff(nf, ff, "Sway") < 0.20


def test_short_wave_limit_long_box_beam_seas():
    """Fixed wall-sided box in short beam waves: F_y -> 1/2 rho g A^2 L (full reflection from the long side)."""
    length, beam, draft, k = 8.0, 2.0, 1.0, 3.0           # kB = 6, kT = 3 (transmission under the keel ~e^{-2kT})
    omega = np.sqrt(G * k)
    body = box_body(length, beam, draft, (40, 10, 5), cosine=False, lid_omega=1.2 * omega)
    sol = solve_indirect(body, omega, np.pi / 2, restrained=True)
    ff = dr.far_field_drift(sol).drift_force.values[0, 0]
    ratio = ff[1] / (0.5 * RHO * G * length)
    # measured 0.92: diffraction at the ends of an L/B = 4 box lowers the 2D value; 12 % tolerance for end effects
    assert ratio == pytest.approx(1.0, abs=0.12)
    # symmetric about x = 0 up to the lid mesh, which Capytaine does not build mirror-symmetric (measured 1e-4)
    assert abs(ff[0]) < 1e-3 * ff[1] and abs(ff[2]) < 1e-3 * ff[1] * length
    nf = dr.near_field_drift(sol).drift_force.values[0, 0]
    # near field on 900 uniform panels (+ lid): measured 1.01; 15 % for the slow convergence at the bilges
    assert nf[1] / (0.5 * RHO * G * length) == pytest.approx(1.0, abs=0.15)


def test_mean_drift_force_api_and_errors():
    body = hemisphere(resolution=(8, 16))
    m, c = hemisphere_mass()
    ds = dr.mean_drift_force(body, [2.0], [0.0], method="far_field", inertia_matrix=m, hydrostatic_stiffness=c)
    assert ds.drift_force.dims == ("omega", "wave_direction", "influenced_dof")
    assert list(ds.influenced_dof.values) == ["Surge", "Sway", "Yaw"]
    assert "seaload_version" in ds.attrs
    with pytest.raises(ValueError):
        dr.mean_drift_force(body, [2.0], [0.0], method="mid_field", restrained=True)
    with pytest.raises(ValueError):
        dr.mean_drift_force(body, [2.0], [0.0])                      # free body without mass model
    with pytest.raises(ValueError):
        solve_indirect(body, [-1.0], [0.0], restrained=True)
    deck = cpt.mesh_parallelepiped(size=(2, 2, 1), center=(0, 0, -0.5), resolution=(2, 2, 2)).immersed_part()
    with pytest.raises(ValueError):                                  # deck face on z = 0
        solve_indirect(cpt.FloatingBody(mesh=deck, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0))),
                             [1.0], [0.0], restrained=True)
    with pytest.raises(ValueError):
        dr.maruo_drift_force(np.linspace(0, np.pi, 16), np.zeros(16), np.zeros(16), 0.0, 0, 0, wavenumber=1.0)


# --------------------------------------------------------------------------
#  Slow: convergence with mesh / waterline refinement
# --------------------------------------------------------------------------

@pytest.mark.slow
def test_near_field_converges_with_waterline_refinement_free_hemisphere(slow_only):
    m, c = hemisphere_mass()
    diffs = []
    for res in [(10, 20), (20, 40), (40, 80)]:
        sol = solve_indirect(hemisphere(res), [3.0, 3.5], [0.0])
        xi = dr.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c)
        diffs.append(_max_rel_diff(dr.near_field_drift(sol, xi), dr.far_field_drift(sol, xi), "Surge"))
    # near the pitch resonance (|pitch| ~ 2 rad/m): measured 15 %, 10 %, 5 % of the peak, ~ first order in panel size
    assert diffs[0] > diffs[1] > diffs[2]
    assert diffs[2] < 0.06


@pytest.mark.slow
def test_near_far_fixed_barge_fine_mesh(slow_only):
    sol = solve_indirect(box_body(3.0, 2.0, 0.27, (36, 24, 6)), [3.0, 4.5], [np.pi / 4], restrained=True)
    ff, nf = dr.far_field_drift(sol), dr.near_field_drift(sol)
    # 1584 cosine-clustered panels
    assert _max_rel_diff(nf, ff, "Surge") < 0.10
    assert _max_rel_diff(nf, ff, "Sway") < 0.10


# --------------------------------------------------------------------------
#  Free bodies with rotations (all six dofs)
# --------------------------------------------------------------------------
#
# The near field of a free, rotating body is the sum of large, nearly
# cancelling terms; its discretisation error (constant panels: the velocity
# on the hull, above all near the sharp bilges of a box) converges about
# first order in the panel size and is amplified by the motions.  On the
# paper D barge (beam seas, omega = 0.9 rad/s full scale) the near/far ratio
# is 1.78 / 1.58 on uniform 4.5 / 2.5 m panels and 1.29 / 1.19 / 1.14 on
# 704 / 1584 / 2816 cosine-clustered panels, converging to the far field.
# The formula itself is checked here by a first-order (Richardson)
# extrapolation in the panel size from two meshes in the ratio 3 : 2,
# N_inf = 3 N_fine - 2 N_coarse: a wrong or missing term (rotation of the
# force, rotation in the relative elevation, the motion of the panels)
# would survive the extrapolation.

def _extrapolated(coarse, fine):
    """First-order extrapolation in the panel size h, h_fine / h_coarse = 2 / 3."""
    return 3 * fine.drift_force - 2 * coarse.drift_force


def _rel_to_peak(a, ref, dof):
    return float(abs(a.sel(influenced_dof=dof) - ref.sel(influenced_dof=dof)).max()
                 / abs(ref.sel(influenced_dof=dof)).max())


def test_near_far_free_barge_all_dofs_beam_and_oblique():
    # paper D barge at 1/20 (60 x 40 x 5.4 m, KG = draft), omega = 0.9 rad/s full scale, deep water
    omega, betas = [0.9 * np.sqrt(20)], [np.pi / 2, np.pi / 4]
    m, c = barge_mass()
    near, far = [], []
    for n in [(24, 16, 4), (36, 24, 6)]:     # 704 and 1584 cosine-clustered panels, h ratio 2 : 3
        sol = solve_indirect(box_body(3.0, 2.0, 0.27, n), omega, betas)
        xi = dr.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c)
        assert float(abs(xi.sel(radiating_dof="Roll")).max()) > 0.3   # roll is really free (rad/m)
        near.append(dr.near_field_drift(sol, xi))
        far.append(dr.far_field_drift(sol, xi))
    ext = _extrapolated(*near)
    for dof in ["Surge", "Sway"]:
        peak = float(abs(far[1].drift_force.sel(influenced_dof=dof)).max())
        # the far field is mesh-converged: 704 vs 1584 panels within 1 % of the peak (measured 0.35 % / 0.5 %)
        assert float(abs(far[0].drift_force - far[1].drift_force).sel(influenced_dof=dof).max()) < 0.01 * peak
        # the raw near field on these meshes is off by 41 % / 27 % (surge) and 29 % / 19 % (sway) of the
        # peak, decreasing with the panel size; extrapolated: measured 0.9 % (surge) and 0.7 % (sway).
        # 10 % is the acceptance for a barge
        assert _rel_to_peak(ext, far[1].drift_force, dof) < 0.10
        raw = [_rel_to_peak(nf.drift_force, far[1].drift_force, dof) for nf in near]
        assert raw[1] < raw[0]


def test_near_far_free_hemisphere_all_dofs():
    # hemisphere, all six dofs about its centre, G 0.2 R below it; 10 % of critical roll/pitch damping
    # (viscous), as a sphere rotating about its centre radiates nothing and its undamped pitch resonance
    # near omega = 2.6 rad/s gives a meaningless RAO; the near and far fields hold for any motion
    m, c = hemisphere_mass()
    b = np.zeros((6, 6))
    b[3, 3] = b[4, 4] = 0.2 * np.sqrt(float(m.values[4, 4]) * float(c.values[4, 4]))
    omega = [1.5, 2.0, 2.5, 3.0, 3.5]
    near, far = [], []
    for res in [(20, 40), (30, 60)]:        # 400 and 900 panels, h ratio 3 : 2
        sol = solve_indirect(hemisphere(res), omega, [0.0])
        xi = dr.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c, additional_damping=b)
        assert float(abs(xi.sel(radiating_dof="Pitch")).max()) > 1.0   # pitch is really free (rad/m)
        near.append(dr.near_field_drift(sol, xi))
        far.append(dr.far_field_drift(sol, xi))
    ext = _extrapolated(*near)
    # extrapolated: measured 3.9 % of the peak (the far field itself moves 1.1 % between the two meshes);
    # 5 % is the acceptance for a smooth hull
    assert _rel_to_peak(ext, far[1].drift_force, "Surge") < 0.05
    # raw near field: measured 10.4 % (400 panels) and 7.4 % (900 panels) of the peak, largest near the
    # pitch resonance; 10 % bounds the 900-panel one with a margin for solver/platform noise
    assert _rel_to_peak(near[1].drift_force, far[1].drift_force, "Surge") < 0.10
