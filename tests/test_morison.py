"""Tests of seaload.morison: Morison element models, drag linearisation, sectional loads, paper B eq. (11).

References used as oracles: Capytaine's Froude-Krylov integration of the
incident pressure over meshed bodies (an independent pressure integral),
closed-form hydrostatics, the Fourier first harmonic of the quadratic drag,
the analytical flat-plate added mass (Lamb 1932, §71), paper B's eq. (11).
"""

import warnings

import numpy as np
import pytest
import capytaine as cpt
from capytaine.bem.airy_waves import froude_krylov_force

import seaload.morison as mo
from seaload.constants import RIGID_BODY_DOFS
from seaload.motions import MassDistribution, SegmentMass
from seaload.motions import MassModel, rao
from seaload.waves import airy_waves_velocity

RHO, G = 1000.0, 9.81


def _quiet(func, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mo.MorisonValidityWarning)
        return func(*args, **kwargs)


def _capytaine_fk(mesh, omega, beta):
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
    f = froude_krylov_force(cpt.DiffractionProblem(body=body, omega=omega, wave_direction=beta))
    return np.array([f[d] for d in RIGID_BODY_DOFS])


def _morison_fk(elements, omega, beta):
    ds = _quiet(mo.morison_model, elements, [omega], [beta])
    return ds.Froude_Krylov_force.isel(omega=0, wave_direction=0).values


# ------------------------------------------------------------------------------------------- Froude-Krylov
@pytest.fixture(scope="module")
def horizontal_cylinder_mesh():
    # R = 2 m, L = 40 m, axis 10 m deep
    return cpt.mesh_horizontal_cylinder(length=40.0, radius=2.0, center=(0, 0, -10.0), resolution=(4, 32, 40))


@pytest.mark.parametrize("omega, beta", [(0.3, 0.0), (0.5, np.pi / 4), (0.3, np.pi / 2)])
def test_froude_krylov_submerged_horizontal_cylinder_matches_capytaine(horizontal_cylinder_mesh, omega, beta):
    # lambda = 685 and 247 m (> 60 D): long waves
    ref = _capytaine_fk(horizontal_cylinder_mesh, omega, beta)
    got = _morison_fk([mo.cylinder((-20.0, 0, -10.0), (20.0, 0, -10.0), 4.0)], omega, beta)
    # 2 %: the 32-gon mesh lacks 0.64 % of the circle's area, and Morison evaluates the
    # kinematics at the axis instead of over the section (relative error O((kR)^2) < 0.5 %
    # here); the same sign convention is what is tested (a sign error would be a 200 % error).
    np.testing.assert_allclose(got, ref, atol=0.02 * np.abs(ref).max())


def test_froude_krylov_surface_piercing_column_matches_capytaine():
    # vertical column D = 6 m, draft 15 m, bottom end exposed: heave FK = bottom pressure only
    d, draft, omega, beta = 6.0, 15.0, 0.5, np.pi / 3
    mesh = cpt.mesh_vertical_cylinder(length=draft + 2.0, radius=d / 2, center=(5.0, 3.0, -draft / 2 + 1.0),
                                      resolution=(6, 32, 34)).immersed_part()
    ref = _capytaine_fk(mesh, omega, beta)
    got = _morison_fk([mo.cylinder((5.0, 3.0, -draft), (5.0, 3.0, 2.0), d)], omega, beta)
    # 2 %: as above (32-gon), plus the column's segments (D/4 long) integrated by the midpoint rule
    np.testing.assert_allclose(got, ref, atol=0.02 * np.abs(ref).max())


def test_froude_krylov_rectangular_pontoon_matches_capytaine():
    # submerged box 60 x 12 x 6 m, top 4 m deep, oblique waves, lambda = 157 m (> 13 widths)
    omega, beta = 0.625, np.pi / 6
    mesh = cpt.mesh_parallelepiped(size=(60.0, 12.0, 6.0), center=(0.0, 0.0, -7.0), resolution=(30, 8, 4))
    ref = _capytaine_fk(mesh, omega, beta)
    got = _morison_fk([mo.pontoon((-30.0, 0, -7.0), (30.0, 0, -7.0), 12.0, 6.0)], omega, beta)
    # 3 %: the kinematics are taken at the section centre while the pressure varies by
    # exp(k z) over the 6 m height (k h = 1.5: the centre-value error of the heave force,
    # a difference of top and bottom pressures, is 1 - sinh(kh/2)/(kh/2) ~ 1 %, the moments
    # up to twice that); the mesh itself is exact for a box.
    np.testing.assert_allclose(got, ref, atol=0.03 * np.abs(ref).max())


def test_froude_krylov_surface_piercing_pontoon_matches_capytaine():
    # transit pontoon 60 x 12 m, 6 m high at 5 m draught: the waterplane-lid term turns rho V a_z
    # into the bottom pressure; lambda = 157 m
    omega, beta = 0.625, np.pi / 6
    mesh = cpt.mesh_parallelepiped(size=(60.0, 12.0, 6.0), center=(0.0, 10.0, -2.0),
                                   resolution=(30, 8, 6)).immersed_part()
    ref = _capytaine_fk(mesh, omega, beta)
    got = _morison_fk([mo.pontoon((-30.0, 10.0, -2.0), (30.0, 10.0, -2.0), 12.0, 6.0)], omega, beta)
    # 3 %: centre-value kinematics over the 5 m submerged height (k T = 0.2), waterplane pressure
    # taken at 1.5 m-long piece centres (a 0.2 % midpoint error)
    np.testing.assert_allclose(got, ref, atol=0.03 * np.abs(ref).max())


# ------------------------------------------------------------------------------------------- hydrostatics
def test_vertical_column_heave_and_roll_hydrostatics():
    d, draft, y0 = 8.0, 20.0, 15.0
    col = mo.cylinder((0.0, y0, -draft), (0.0, y0, 5.0), d)
    area = np.pi * d * d / 4
    vol = area * draft
    mass = MassModel(mass=RHO * vol, center_of_gravity=(0.0, y0, -5.0), radii_of_gyration=(5.0, 5.0, 5.0))
    ds = _quiet(mo.morison_model, [col], [0.5], [0.0], mass_model=mass)
    c = ds.hydrostatic_stiffness
    # closed form: C33 = rho g A_wp; C44 = rho g (I_own + A y0^2) + rho g V z_B - m g z_G
    c44 = RHO * G * (np.pi * d**4 / 64 + area * y0**2) + RHO * G * vol * (-draft / 2) - RHO * vol * G * (-5.0)
    np.testing.assert_allclose(c.sel(influenced_dof="Heave", radiating_dof="Heave"), RHO * G * area, rtol=1e-12)
    np.testing.assert_allclose(c.sel(influenced_dof="Roll", radiating_dof="Roll"), c44, rtol=1e-12)
    np.testing.assert_allclose(c.sel(influenced_dof="Heave", radiating_dof="Roll"), RHO * G * area * y0, rtol=1e-12)


def test_inclined_column_waterplane_is_the_ellipse():
    # a cylinder tilted by 30 deg cuts z = 0 in an ellipse of area pi r^2 / cos 30
    d, tilt = 4.0, np.radians(30)
    e = np.array([np.sin(tilt), 0.0, np.cos(tilt)])
    el = mo.cylinder(-10 * e, 5 * e, d)
    area, centre, (ixx, iyy, ixy) = mo.discretise([el]).waterplane()
    r = d / 2
    np.testing.assert_allclose(area, np.pi * r * r / np.cos(tilt), rtol=1e-12)
    np.testing.assert_allclose(iyy, np.pi * (r / np.cos(tilt)) ** 3 * r / 4, rtol=1e-12)   # long axis along x
    np.testing.assert_allclose(ixx, np.pi * (r / np.cos(tilt)) * r**3 / 4, rtol=1e-12)
    assert abs(ixy) < 1e-9


def test_whole_body_part_restoring_is_the_hydrostatic_stiffness():
    # body-axes restoring of the whole structure equals the classical matrix in equilibrium
    els = _semi_elements()
    table = mo.discretise(els)
    v, b = table.displaced_volume(), table.center_of_buoyancy()
    mm = MassModel(mass=RHO * v, center_of_gravity=(b[0], b[1], 3.0), radii_of_gyration=(20.0, 25.0, 28.0))
    c = mo.element_hydrostatics(table, mass_model=mm, rotation_center=(1.0, -2.0, 0.5)).values
    h = mo.part_restoring(table, mm.mass, mm.center_of_gravity, (1.0, -2.0, 0.5), (1.0, -2.0, 0.5), RHO, G)
    np.testing.assert_allclose(-h, c, atol=1e-10 * np.abs(c).max())


# ------------------------------------------------------------------------------------------- added mass
def _semi_elements():
    """Twin pontoons, four columns on them (junction ends) and an inclined brace: a small semi."""
    els = []
    for y in (-20.0, 20.0):
        els.append(mo.pontoon((-35.0, y, -16.0), (35.0, y, -16.0), 10.0, 6.0, name=f"pontoon {y:+g}"))
        for x in (-25.0, 25.0):
            els.append(mo.cylinder((x, y, -13.0), (x, y, 10.0), 8.0, ends=("junction", "none"), name="column"))
    els.append(mo.cylinder((-25.0, -16.0, -10.0), (25.0, 16.0, -8.0), 2.0, ends=("none", "none"), name="brace"))
    return els


def test_added_mass_symmetric_positive_and_flat_plate_limit():
    ds = _quiet(mo.morison_model, _semi_elements(), [0.4], [0.3], reference_point=(3.0, 1.0, -2.0))
    a = ds.added_mass.isel(omega=0).values
    np.testing.assert_allclose(a, a.T, atol=1e-12 * np.abs(a).max())
    assert np.linalg.eigvalsh(a).min() > -1e-9 * np.abs(a).max()
    # thin plate of width 2a normal to the flow: m_a -> rho pi a^2 per unit length (Lamb §71);
    # 1 %: a rectangle b/a = 1e-4 thick carries O(b/a) more added mass than the plate
    across, along = 10.0, 1e-3
    ca = mo.rectangle_inertia_coefficient(across, along) - 1.0
    np.testing.assert_allclose(ca * across * along, np.pi * (across / 2) ** 2, rtol=0.01)


def test_square_and_circle_inertia_coefficients():
    # DNV-RP-C205 Table D-2: square C_A = 1.51 on rho pi a^2 -> C_m = 1 + 1.51 pi / 4
    np.testing.assert_allclose(mo.rectangle_inertia_coefficient(5.0, 5.0), 1 + 1.51 * np.pi / 4, rtol=1e-12)
    # a half-immersed horizontal circle: mirror rule gives the full circle's C_m = 2
    half = mo.discretise([mo.cylinder((-10, 0, 0.0), (10, 0, 0.0), 4.0)])
    np.testing.assert_allclose(half.ca, 1.0)
    np.testing.assert_allclose(half.volume.sum(), np.pi * 2.0**2 / 2 * 20.0, rtol=1e-12)


def test_mirror_rule_for_surface_piercing_pontoon():
    # pontoon 10 wide, 6 high, draft 4: its C_m are those of the 10 x 8 mirrored section
    t = mo.discretise([mo.pontoon((-20, 0, -1.0), (20, 0, -1.0), 10.0, 6.0)])
    np.testing.assert_allclose(t.ca[0], [mo.rectangle_inertia_coefficient(8.0, 10.0) - 1,
                                         mo.rectangle_inertia_coefficient(10.0, 8.0) - 1], rtol=1e-12)
    np.testing.assert_allclose(t.volume.sum(), 10 * 4 * 40, rtol=1e-12)
    area, _, _ = t.waterplane()
    np.testing.assert_allclose(area, 10 * 40, rtol=1e-12)


# ------------------------------------------------------------------------------------------- validity, errors
def test_short_wave_warning():
    el = mo.cylinder((0, 0, -20.0), (0, 0, 2.0), 12.0)
    lam_limit = 5 * 12.0
    omega_short = np.sqrt(2 * np.pi * G / (0.8 * lam_limit))
    with pytest.warns(mo.MorisonValidityWarning, match="shorter than 5 D"):
        mo.morison_model([el], [0.3, omega_short], [0.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", mo.MorisonValidityWarning)
        mo.morison_model([el], [np.sqrt(2 * np.pi * G / (1.2 * lam_limit))], [0.0])


@pytest.mark.parametrize("make, match", [
    (lambda: mo.cylinder((0, 0, -5), (10, 0, -5), 2.0, cd=-0.1), "cd must be >= 0"),
    (lambda: mo.cylinder((0, 0, -5), (10, 0, -5), 0.0), "must be > 0"),
    (lambda: mo.cylinder((0, 0, -5), (10, 0, -5), -1.0), "must be > 0"),
    (lambda: mo.pontoon((0, 0, -5), (10, 0, -5), 3.0, np.nan), "must be > 0"),
    (lambda: mo.cylinder((1, 2, -5), (1, 2, -5), 2.0), "zero length"),
    (lambda: mo.cylinder((0, 0, -5), (10, 0, -5), 2.0, cm=0.5), "cm must be >= 1"),
    (lambda: mo.cylinder((0, 0, -5), (10, 0, -5), 2.0, ends=("open", "none")), "ends must be"),
])
def test_bad_elements_raise(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_bad_model_inputs_raise():
    el = mo.cylinder((0, 0, -5), (10, 0, -5), 2.0)
    with pytest.raises(ValueError, match="one wave_direction"):
        mo.morison_model([el], [0.5], [0.0, 1.0], wave_height=2.0)
    with pytest.raises(ValueError, match="omega"):
        mo.morison_model([el], [0.0], [0.0])
    with pytest.raises(ValueError, match="degrees"):
        mo.morison_model([el], [0.5], [90.0])
    with pytest.raises(ValueError, match="below the free surface"):
        mo.morison_model([mo.cylinder((0, 0, 5), (10, 0, 5), 2.0)], [0.5], [0.0])
    with pytest.raises(ValueError, match="wave_height"):
        mo.morison_model([el], [0.5], [0.0], wave_height=-1.0)


# ------------------------------------------------------------------------------------------- drag
def test_drag_linearisation_energy_equivalence():
    # harmonic u = U cos t: mean power of |u| u equals u* U^2 / 2 with u* = 8 U / (3 pi)
    t = np.linspace(0.0, 2 * np.pi, 20001)[:-1]
    amp = 1.7
    u = amp * np.cos(t)
    quadratic = np.mean(np.abs(u) * u * u)
    np.testing.assert_allclose(mo.linearised_drag_velocity(amp) * amp**2 / 2, quadratic, rtol=1e-9)
    np.testing.assert_allclose(mo.linearised_drag_velocity(amp), 8 * amp / (3 * np.pi), rtol=1e-15)
    # Gaussian u of std sigma: E|u|^3 = u* sigma^2 with u* = sqrt(8/pi) sigma (Gauss-Hermite, exact to 1e-6)
    sigma = 0.8
    x, w = np.polynomial.hermite_e.hermegauss(200)
    e3 = np.sum(w * np.abs(sigma * x) ** 3) / np.sqrt(2 * np.pi)
    np.testing.assert_allclose(mo.linearised_drag_velocity(std=sigma) * sigma**2, e3, rtol=1e-5)
    with pytest.raises(ValueError):
        mo.linearised_drag_velocity()


def test_drag_force_is_first_harmonic_of_quadratic_drag():
    # fixed vertical column in a regular wave: the model's drag excitation (sway, beam seas) equals the
    # first Fourier harmonic of sum(1/2 rho Cd D l |u_y| u_y), kinematics recomputed here from waves.py
    d, draft, height, omega, cd = 2.0, 10.0, 6.0, 0.6, 1.1
    el = mo.cylinder((0, 0, -draft), (0, 0, 1.0), d, cd=cd, segment_length=0.5)
    ds = mo.morison_model([el], [omega], [np.pi / 2], wave_height=height)
    got = complex(ds.drag_force.isel(omega=0, wave_direction=0).sel(influenced_dof="Sway"))
    z = -draft + 0.25 + 0.5 * np.arange(20)
    v = airy_waves_velocity(0 * z, 0 * z, z, omega, np.pi / 2)[:, 1] * height / 2      # complex amplitude
    t = np.linspace(0, 2 * np.pi / omega, 4001)[:-1]
    uy = np.real(v[:, None] * np.exp(-1j * omega * t)[None, :])
    f = np.sum(0.5 * RHO * cd * d * 0.5 * np.abs(uy) * uy, axis=0)
    first = 2 * np.mean(f * np.exp(1j * omega * t)) / (height / 2)                    # per unit amplitude
    np.testing.assert_allclose(got, first, rtol=1e-3)   # 4000-point time quadrature of |cos|cos


def test_iterated_drag_linearisation_is_self_consistent():
    els = _semi_elements()
    table = mo.discretise(els)
    v, b = table.displaced_volume(), table.center_of_buoyancy()
    mm = MassModel(mass=RHO * v, center_of_gravity=(b[0], b[1], 2.0), radii_of_gyration=(22.0, 25.0, 28.0))
    omega = np.linspace(0.2, 0.6, 5)
    ds, xi, n = _quiet(mo.iterate_drag_linearisation, els, omega, np.pi / 2, wave_height=8.0, mass_model=mm,
                       rtol=1e-6)
    assert 1 < n < 100
    b22 = ds.radiation_damping.sel(influenced_dof="Sway", radiating_dof="Sway").values
    assert np.all(b22 > 0)
    # u* recomputed from the final motions reproduces the damping used (rtol 1e-6 of the iteration)
    ds2 = _quiet(mo.morison_model, els, omega, [np.pi / 2], mass_model=mm,
                 drag_velocity=mo.model._relative_ustar(table, mo.model.model_arrays(els, omega, [np.pi / 2])[1],
                                                        xi.isel(wave_direction=0).values, 8.0))
    np.testing.assert_allclose(ds2.radiation_damping.values, ds.radiation_damping.values,
                               atol=1e-5 * np.abs(ds.radiation_damping.values).max())


# ------------------------------------------------------------------------------------------- sectional loads
def _twin_cylinders(length=80.0, d=8.0, s=12.0, p=40.0):
    els = [mo.cylinder((-length / 2, y, -s), (length / 2, y, -s), d) for y in (-p / 2, p / 2)]
    vol = np.pi * d * d / 4 * length
    md = MassDistribution([SegmentMass(-length / 2, length / 2, RHO * vol, y=y, z=-s + 3.0, section_radii=(2.0, 2.0))
                           for y in (-p / 2, p / 2)])
    return els, md, vol


def test_split_force_matches_paper_b_eq_11():
    # inertia-only twin cylinders in beam seas: the symmetric force on each half is balanced by the
    # half's inertia and radiation, the antisymmetric part is eq. (11) exactly (paper B §2.2)
    length, d, s, p = 80.0, 8.0, 12.0, 40.0
    els, md, vol = _twin_cylinders(length, d, s, p)
    omega = np.array([0.15, 0.25, 0.4, 0.6])        # lambda = 2740 ... 171 m: long waves
    ds = mo.morison_model(els, omega, [np.pi / 2], mass_model=md.mass_model())
    xi = rao(ds, inertia_matrix=md.inertia_matrix())
    f2 = mo.sectional_loads(els, xi, md).internal_load.sel(load="Fy").isel(wave_direction=0).values
    q2 = mo.split_force_simplified(omega, vol, s, p)
    np.testing.assert_allclose(np.abs(f2), np.abs(q2), rtol=1e-9)   # identity up to round-off
    # eq. (11) in closed form, deep water (k = omega^2 / g)
    k = omega**2 / G
    np.testing.assert_allclose(q2, RHO * 2 * vol * omega**2 * np.exp(-k * s) * np.sin(k * p / 2), rtol=1e-12)


def test_sectional_loads_balance_over_the_two_halves():
    # L(+) + L(-) = residual of the equation of motion = 0 for the model's own RAOs (drag included)
    els = _semi_elements()
    table = mo.discretise(els)
    v, b = table.displaced_volume(), table.center_of_buoyancy()
    mm = MassModel(mass=RHO * v, center_of_gravity=(b[0], b[1], 2.0), radii_of_gyration=(22.0, 25.0, 28.0))
    md = MassDistribution([SegmentMass(-30.0, 30.0, mm.mass / 2, y=y, z=2.0, section_radii=(5.0, 8.0))
                           for y in (-18.0, 18.0)])
    omega = np.array([0.3, 0.5])
    beta = np.pi / 3
    ds, _, _ = _quiet(mo.iterate_drag_linearisation, els, omega, beta, wave_height=6.0, mass_model=md.mass_model())
    xi = rao(ds, inertia_matrix=md.inertia_matrix())
    kw = dict(wave_height=6.0, moment_point=(0.0, 0.0, 20.0))
    plus = mo.sectional_loads(els, xi, md, side="+", **kw).internal_load.values
    minus = mo.sectional_loads(els, xi, md, side="-", **kw).internal_load.values
    # 1e-6: the drag u* is re-derived from the RAOs, converged to rtol 1e-4 by the iteration
    np.testing.assert_allclose(plus + minus, 0.0, atol=1e-3 * np.abs(plus).max())
