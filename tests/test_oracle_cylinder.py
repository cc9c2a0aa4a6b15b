"""Validation of the truncated-cylinder eigenfunction oracle, tests/oracles/cylinder.py.

Everything here is compared with something the Galerkin matching does not
impose by construction: finite differences of the basis functions and of the
particular solutions, the truncation convergence, reciprocity, the energy
flux of the radiated wave, the Haskind relations (exciting force and
damping), closed-form Froude-Krylov forces checked against brute-force
quadrature of the incident pressure, two analytic limits, and one Capytaine
run for the signs and phases.  Every tolerance carries a comment saying where
it comes from.
"""

import numpy as np
import pytest

from seaload.waves import airy_waves_pressure, evanescent_wavenumbers, group_velocity, wavenumber
from tests.oracles.cylinder import (
    DOFS,
    default_n_modes,
    exterior_radial,
    exterior_vertical,
    heave_froude_krylov,
    heave_particular,
    interior_radial,
    interior_vertical,
    mode_convergence,
    pitch_froude_krylov,
    pitch_particular,
    potential,
    solve_frequency,
    surge_froude_krylov,
    truncated_cylinder,
)

G = 9.81
RHO = 1000.0
PAIRS = [("Surge", "Surge"), ("Heave", "Heave"), ("Pitch", "Pitch"), ("Surge", "Pitch"), ("Pitch", "Surge")]


def omega_for_kd(kd, d):
    kd = np.asarray(kd, dtype=float)
    k = kd / d
    return np.sqrt(G * k * np.tanh(kd))


def coef(ds, var, r, i):
    return ds[var].sel(radiating_dof=r, influenced_dof=i).values


@pytest.fixture(scope="module")
def sweep():
    """a = T = 1, d/T = 1.2, 2, 5, 10, kd = 0.01 ... 3 at the default N and 2N."""
    kd = np.geomspace(0.01, 3.0, 15)
    out = {}
    for d in (1.2, 2.0, 5.0, 10.0):
        out[d] = mode_convergence(1.0, 1.0, d, omega_for_kd(kd, d))
    return out


# ------------------------------------------------------------ ingredients
def test_dispersion_roots():
    omega, d = 1.3, 4.0
    k = wavenumber(omega, d)
    kn = evanescent_wavenumbers(omega, d, 50)
    # library Newton iterations converge to ~1e-15 relative
    assert abs(G * k * np.tanh(k * d) / omega**2 - 1) < 1e-12
    np.testing.assert_allclose(-G * kn * np.tan(kn * d) / omega**2, 1.0, rtol=1e-9)
    n = np.arange(1, 51)
    assert np.all((kn * d > (n - 0.5) * np.pi) & (kn * d < n * np.pi))


def _laplacian(f, x, y, z, h):
    """4th-order 5-point second differences in x, y, z."""
    tot = 0.0
    for e in np.eye(3):
        g = lambda t: f(x + t * e[0], y + t * e[1], z + t * e[2])
        tot = tot + (-g(2 * h) + 16 * g(h) - 30 * g(0.0) + 16 * g(-h) - g(-2 * h)) / (12 * h**2)
    return tot


def _dz(f, x, y, z, h):
    return (f(x, y, z - 2 * h) - 8 * f(x, y, z - h) + 8 * f(x, y, z + h) - f(x, y, z + 2 * h)) / (12 * h)


@pytest.mark.parametrize("m", [0, 1])
def test_exterior_basis_laplace_free_surface_bottom(m):
    a, T, d, omega = 1.0, 1.0, 3.0, 1.6
    s = solve_frequency(a, T, d, omega, n_modes=6)
    kap, sc = s.kappa, s.scale
    nu = omega**2 / G

    def f(x, y, z):
        r = np.hypot(x, y)
        val, _ = exterior_radial(m, kap, r, a)
        ang = (x / r) ** m
        return val * exterior_vertical(kap, sc, z, d) * ang[..., None]

    x = np.array([1.3, -0.9, 2.5, 0.2])
    y = np.array([0.4, 1.1, -1.0, -1.6])
    z = np.array([-0.5, -2.2, -1.4, -2.8])
    lap = _laplacian(f, x, y, z, 1e-2)
    # truncation h^4/90 f^(6): the steepest mode k_6 ~ 6 pi / 3 ~ 6.3 gives
    # k^6 h^4 / 90 ~ 7e-5 of |f|; round-off 1e-16 / h^2 ~ 1e-12
    assert np.max(np.abs(lap) / np.max(np.abs(f(x, y, z)), axis=0)) < 3e-4
    # free surface phi_z = (omega^2/g) phi at z = 0 (the z-dependence is entire,
    # a central difference across z = 0 is legitimate) and phi_z = 0 on the bed
    xs, ys = np.array([1.2, -2.0, 0.7]), np.array([0.3, 0.5, -1.5])
    z0 = np.zeros(3)
    h = 1e-3
    fs = _dz(f, xs, ys, z0, h) - nu * f(xs, ys, z0)
    bed = _dz(f, xs, ys, z0 - d, h)
    # 4th-order difference: h^4 k^5 / 30 ~ 3e-10 of |f| for the steepest mode
    scale = np.max(np.abs(f(xs, ys, z0 - 1.0)))
    assert np.max(np.abs(fs)) < 1e-7 * scale
    assert np.max(np.abs(bed)) < 1e-7 * scale
    # the propagating mode is outgoing: R_0 = H_m^(1), d/dr -> i k R_0 at large r
    val, der = exterior_radial(m, kap, np.array([400.0]), a)
    assert abs(der[0, 0] / val[0, 0] - 1j * s.wavenumber) < 2.0 / 400.0  # O(1/r) correction


@pytest.mark.parametrize("m", [0, 1])
def test_interior_basis_laplace_bed_and_cylinder_bottom(m):
    a, T, d = 1.0, 1.0, 3.0
    s = solve_frequency(a, T, d, 1.6, n_modes=12)
    lam = s.lam

    def f(x, y, z):
        r = np.hypot(x, y)
        val, _ = interior_radial(m, lam, r, a)
        ang = (x / r) ** m
        return val * interior_vertical(lam, z, d) * ang[..., None]

    x, y, z = np.array([0.3, -0.5, 0.6]), np.array([0.2, 0.4, -0.6]), np.array([-1.5, -2.3, -2.0])
    lap = _laplacian(f, x, y, z, 1e-2)
    # against |f| lam^2 (the size of each second derivative): the 4th-order truncation
    # (lam h)^4 / 90 is 9e-7 for lam_M = 6 pi / 2 ~ 9.4; round-off 1e-16 / h^2
    scale = np.max(np.abs(f(x, y, z)), axis=0) * np.maximum(lam, 1.0) ** 2
    assert np.max(np.abs(lap) / scale) < 1e-5
    h = 1e-3
    for zb in (-d, -T):
        dz = _dz(f, x, y, np.full(3, zb), h)
        # cos(lam s) has a zero slope at s = 0 and s = h exactly; difference error h^4 lam^5/30
        assert np.max(np.abs(dz)) < 1e-6


def test_particular_solutions_laplace_and_body_conditions():
    T, d = 1.0, 2.5
    heave = lambda x, y, z: heave_particular(np.hypot(x, y), z, T, d)
    pitch = lambda x, y, z: pitch_particular(x, y, z, T, d)
    x, y, z = np.array([0.3, -0.7, 0.1]), np.array([0.5, 0.2, -0.8]), np.array([-1.2, -2.0, -2.4])
    for f in (heave, pitch):
        # polynomials of degree <= 3: the 5-point stencil is exact up to round-off
        assert np.max(np.abs(_laplacian(f, x, y, z, 1e-2))) < 1e-9
        assert np.max(np.abs(_dz(f, x, y, np.full(3, -d), 1e-3))) < 1e-9  # bed
    # body condition on the cylinder bottom z = -T, n = (0, 0, -1): dpsi/dn = -psi_z = n_j
    zb = np.full(3, -T)
    np.testing.assert_allclose(-_dz(heave, x, y, zb, 1e-3), -1.0, atol=1e-9)  # n_3 = -1
    np.testing.assert_allclose(-_dz(pitch, x, y, zb, 1e-3), x, atol=1e-9)     # n_5 = z n_x - x n_z = x


def test_matching_pointwise_improves_with_modes():
    """The side body condition and the gap continuity, pointwise, away from the edge."""
    a, T, d, omega = 1.0, 1.0, 3.0, 1.5
    zs = np.linspace(-0.7, -0.3, 5) * T      # side, away from the waterline and the edge
    zg = np.linspace(-2.7, -1.5, 5)          # gap, away from the edge
    target = {"Surge": np.ones_like(zs), "Heave": 0 * zs, "Pitch": zs}
    errs = {}
    for N in (100, 400):
        s = solve_frequency(a, T, d, omega, n_modes=N)
        e = 1e-6
        for name in ("Surge", "Heave", "Pitch"):
            f = lambda r, z: potential(s, name, r, 0.0, z)
            dr = (-3 * f(a, zs) + 4 * f(a + e, zs) - f(a + 2 * e, zs)) / (2 * e)
            jump = np.abs(f(a, zg) - f(a * (1 - 1e-12), zg))
            errs[name, N] = (np.max(np.abs(dr - target[name])), np.max(jump) / np.max(np.abs(f(a, zg))))
    for name in ("Surge", "Heave", "Pitch"):
        (v1, c1), (v4, c4) = errs[name, 100], errs[name, 400]
        # Gibbs-type pointwise error of the Z_n series of the radial velocity, which jumps
        # at z = -T (body data above, singular gap flow below): measured at N = 100
        # 4.5 % (surge, heave), 6.6 % (pitch) of the unit velocity, continuity 0.07-2.2 %;
        # at N = 400 both have fallen by 2x and 8x: each must fall with N
        assert v1 < 0.08 and c1 < 0.05
        assert v4 < 0.6 * v1 and c4 < 0.5 * c1


# ------------------------------------------------------------ convergence
def test_mode_convergence(sweep):
    worst = {}
    for d, (coarse, fine) in sweep.items():
        assert coarse.attrs["n_modes"] == default_n_modes(1.0, 1.0, d)
        assert fine.attrs["n_modes"] == 2 * coarse.attrs["n_modes"]
        curves = [(v, r, i) for v in ("added_mass", "radiation_damping") for r, i in PAIRS]
        for v, r, i in curves:
            c, f = coef(coarse, v, r, i), coef(fine, v, r, i)
            worst[d, v, r, i] = np.max(np.abs(c - f)) / np.max(np.abs(f))
        for v in ("excitation_force", "diffraction_force", "Froude_Krylov_force"):
            for i in DOFS:
                c, f = coarse[v].sel(influenced_dof=i).values, fine[v].sel(influenced_dof=i).values
                worst[d, v, i] = np.max(np.abs(c - f)) / np.max(np.abs(f))
    # the brief's criterion: <= 0.2 % of each curve's maximum between N and 2N
    # (measured <= 4e-4, at d/T = 10 in the Surge-Pitch added mass)
    bad = {k: v for k, v in worst.items() if v > 2e-3}
    assert not bad, bad
    assert max(worst.values()) < 1e-3  # the margin the module notes claim


# ------------------------------------------------------------ identities
def test_symmetry_and_decoupling(sweep):
    for d, (ds, _) in sweep.items():
        for v in ("added_mass", "radiation_damping"):
            a15, a51 = coef(ds, v, "Pitch", "Surge"), coef(ds, v, "Surge", "Pitch")
            # reciprocity holds for the truncated Galerkin system only to truncation
            # error (the two projections differ): measured <= 6e-5 at d/T = 10
            np.testing.assert_allclose(a15, a51, rtol=2e-4)
            for r, i in [("Surge", "Heave"), ("Heave", "Surge"), ("Heave", "Pitch"), ("Pitch", "Heave")]:
                assert np.all(coef(ds, v, r, i) == 0.0)  # decoupled by symmetry


def test_energy_flux_damping(sweep):
    for d, (ds, _) in sweep.items():
        omega = ds.omega.values
        k = wavenumber(omega, d)
        cg = group_velocity(omega, d)
        for dof, pim in (("Surge", np.pi), ("Heave", 2 * np.pi), ("Pitch", np.pi)):
            alpha = ds.far_field_coefficient.sel(radiating_dof=dof).values
            # radiated wave eta = (i omega/g) phi(z = 0), |H_m(kr)| ~ sqrt(2/(pi k r)):
            # power = int rho g |eta|^2 C_g / 2 r dtheta = B / 2 per unit velocity^2
            b_wave = RHO * omega**2 * cg * np.abs(alpha) ** 2 * 2 * pim / (np.pi * G * k)
            b_press = coef(ds, "radiation_damping", dof, dof)
            b_flux = ds.radiation_damping_far_field.sel(radiating_dof=dof).values
            # the wave-amplitude form and the oracle's Wronskian form are the same number
            np.testing.assert_allclose(b_wave, b_flux, rtol=1e-12)
            if dof == "Pitch":
                # pitch's particular solution has a radial derivative outside the span
                # of the gap cosines: the identity holds to truncation error (3e-5 measured)
                np.testing.assert_allclose(b_wave, b_press, rtol=2e-4)
            else:
                # exact for the truncated system: round-off relative to the curve maximum
                np.testing.assert_allclose(b_wave, b_press, rtol=0, atol=1e-10 * np.max(b_press))


def test_haskind_exciting_force(sweep):
    for d, (ds, _) in sweep.items():
        direct = ds.excitation_force.values
        haskind = ds.excitation_force_haskind.values
        # the brief's 1e-3; measured round-off for surge and heave, 3e-5 for pitch (as above)
        np.testing.assert_allclose(haskind, direct, rtol=1e-3)
        np.testing.assert_allclose(haskind[:, :2], direct[:, :2], rtol=1e-10)


def test_haskind_damping_from_exciting_force(sweep):
    for d, (ds, _) in sweep.items():
        omega = ds.omega.values
        k = wavenumber(omega, d)
        cg = group_velocity(omega, d)
        for j, dof in enumerate(DOFS):
            x = np.abs(ds.excitation_force.sel(influenced_dof=dof).values) ** 2
            # Newman: B_jj = k/(8 pi rho g C_g) int_0^2pi |X_j(beta)|^2 dbeta; axisymmetric:
            # |X_1(beta)|^2 = |X_1|^2 cos^2 beta (integral pi), heave constant (2 pi)
            b = k * x / (8 * RHO * G * cg) * (2.0 if dof == "Heave" else 1.0)
            b_press = coef(ds, "radiation_damping", dof, dof)
            # independent of the pressure integral; truncation error as above for pitch
            np.testing.assert_allclose(b, b_press, rtol=1e-9 if dof != "Pitch" else 2e-4)


# ------------------------------------------------------------ limits and closed forms
def test_long_wave_heave_exciting_force():
    a, T = 1.0, 1.0
    for d in (2.0, 5.0):
        kd = np.array([0.04, 0.02, 0.01])
        ds = truncated_cylinder(a, T, d, omega_for_kd(kd, d))
        err = np.abs(ds.excitation_force.sel(influenced_dof="Heave").values / (RHO * G * np.pi * a**2) - 1)
        # the corrections are O(k^2 d^2) (FK: -(k^2/2)(d^2 - h^2) - (ka)^2/8; diffraction
        # ~ omega^2 A_33 / (rho g pi a^2) ~ k^2 d): 5e-5 at kd = 0.01, d = 5
        assert err[-1] < 1e-3
        assert np.all(np.diff(err) < 0)
        assert err[0] / err[-1] > 8  # about quadratic in kd (16 for exactly k^2)


def test_gap_flow_heave_added_mass():
    a, T = 1.0, 1.0
    gaps = np.array([0.04, 0.02, 0.01])
    ratio = []
    a33 = []
    for h in gaps:
        d = T + h
        ds = truncated_cylinder(a, T, d, omega_for_kd(0.05, d))
        a33.append(float(coef(ds, "added_mass", "Heave", "Heave")[0]))
        ratio.append(a33[-1] / (RHO * np.pi * a**4 / (8 * h)))
    ratio = np.array(ratio)
    assert np.all(np.diff(a33) > 0)               # grows as the gap closes
    assert np.all(ratio > 1) and np.all(np.diff(ratio) < 0)
    # the excess over the leading gap-flow term falls like h (times a log): local
    # slopes measured 0.87, 0.88; a wrong leading coefficient would give slope -> 0
    slopes = np.log((ratio[:-1] - 1) / (ratio[1:] - 1)) / np.log(gaps[:-1] / gaps[1:])
    assert np.all((slopes > 0.7) & (slopes < 1.05))


def _incident_fk_quadrature(a, T, d, omega, n=48):
    """F_j^FK = -int p0 n_j dS by tensor Gauss-Legendre quadrature of seaload's Airy pressure."""
    xt, wt = np.polynomial.legendre.leggauss(2 * n)
    th, wt = np.pi * (xt + 1), np.pi * wt
    xz, wz = np.polynomial.legendre.leggauss(n)
    z, wz = 0.5 * T * (xz - 1), 0.5 * T * wz
    xr, wr = np.polynomial.legendre.leggauss(n)
    r, wr = 0.5 * a * (xr + 1), 0.5 * a * wr
    TH, Z = np.meshgrid(th, z, indexing="ij")
    p = airy_waves_pressure(a * np.cos(TH), a * np.sin(TH), Z, omega, 0.0, d)
    w = np.outer(wt, wz) * a
    side = np.array([np.sum(-p * np.cos(TH) * w), 0.0, np.sum(-p * Z * np.cos(TH) * w)])
    TH, R = np.meshgrid(th, r, indexing="ij")
    X, Y = R * np.cos(TH), R * np.sin(TH)
    p = airy_waves_pressure(X, Y, np.full_like(X, -T), omega, 0.0, d)
    w = np.outer(wt, wr) * R
    # bottom: n = (0, 0, -1), n_5 = x
    bottom = np.array([0.0, np.sum(p * w), np.sum(-p * X * w)])
    return side + bottom


@pytest.mark.parametrize("a,T,d,kd", [(1.0, 1.0, 3.0, 1.0), (2.0, 0.5, 1.5, 2.5), (0.5, 1.0, 10.0, 0.3)])
def test_froude_krylov_closed_forms(a, T, d, kd):
    omega = float(omega_for_kd(kd, d))
    closed = np.array([f(a, T, d, omega) for f in (surge_froude_krylov, heave_froude_krylov, pitch_froude_krylov)])
    brute = _incident_fk_quadrature(a, T, d, omega)
    # 96 x 48 Gauss points on analytic integrands: round-off level
    np.testing.assert_allclose(closed, brute, rtol=1e-10, atol=1e-10 * np.max(np.abs(closed)))
    ds = truncated_cylinder(a, T, d, omega, n_modes=10)
    # the oracle's FK comes from the Jacobi-Anger m = 0, 1 terms and its own side integrals
    np.testing.assert_allclose(ds.Froude_Krylov_force.values[0], closed, rtol=1e-12,
                               atol=1e-12 * np.max(np.abs(closed)))


def test_dataset_vocabulary():
    ds = truncated_cylinder(1.0, 1.0, 3.0, [1.0, 1.5], n_modes=20)
    assert ds.added_mass.dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds.excitation_force.dims == ("omega", "influenced_dof")
    assert list(ds.radiating_dof.values) == ["Surge", "Heave", "Pitch"]
    assert float(ds.wave_direction) == 0.0 and float(ds.water_depth) == 3.0
    assert float(ds.rho) == RHO and float(ds.g) == G
    np.testing.assert_allclose(ds.excitation_force, ds.Froude_Krylov_force + ds.diffraction_force, rtol=1e-14)
    with pytest.raises(ValueError):
        truncated_cylinder(1.0, 2.0, 2.0, 1.0)


# ------------------------------------------------------------ Capytaine: signs and phases only
def test_capytaine_signs_and_phases():
    cpt = pytest.importorskip("capytaine")
    a, T, d = 1.0, 1.0, 3.0
    omega = float(omega_for_kd(1.0, d))
    mesh = cpt.mesh_vertical_cylinder(length=2 * T, radius=a, center=(0, 0, 0),
                                      resolution=(10, 48, 32)).immersed_part()
    assert 1000 <= mesh.nb_faces <= 2000
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(only=list(DOFS), rotation_center=(0, 0, 0)))
    solver = cpt.BEMSolver(green_function=cpt.Delhommeau(finite_depth_prony_decomposition_method="fortran"),
                           method="direct")
    pbs = [cpt.RadiationProblem(body=body, omega=omega, radiating_dof=dof, water_depth=d, rho=RHO, g=G)
           for dof in DOFS]
    pbs.append(cpt.DiffractionProblem(body=body, omega=omega, wave_direction=0.0, water_depth=d, rho=RHO, g=G))
    res = solver.solve_all(pbs, n_threads=1, progress_bar=False)
    bem = cpt.assemble_dataset(res, hydrostatics=False)
    ref = truncated_cylinder(a, T, d, omega)
    # the same vocabulary: xarray aligns on the dof names
    for v in ("added_mass", "radiation_damping"):
        for r, i in PAIRS:
            x, y = float(coef(bem, v, r, i)[0]), float(coef(ref, v, r, i)[0])
            # signs must agree; magnitudes to the 1248-panel discretisation error,
            # measured 4.0 % (A55) at most, 2.7 % at 2516 panels (converging to the oracle)
            assert np.sign(x) == np.sign(y)
            assert abs(x - y) < 0.06 * abs(y), (v, r, i, x, y)
    for v in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        x = bem[v].sel(wave_direction=0.0).isel(omega=0).sel(influenced_dof=list(DOFS)).values
        y = ref[v].isel(omega=0).values
        # phases measured within 0.25 deg, moduli within 2.3 % (pitch diffraction)
        assert np.all(np.abs(np.angle(x / y)) < np.radians(1.0)), (v, x, y)
        np.testing.assert_allclose(np.abs(x), np.abs(y), rtol=0.04)
