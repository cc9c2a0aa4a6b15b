"""Drift routes against an eigenfunction oracle and against each other: far, middle and near field.

Independent references: the mean drift force of a truncated vertical
cylinder in finite depth, fixed or free (surge, heave, pitch), from the
eigenfunction Kochin function of tests/oracles/cylinder_drift.py (optical
theorem exact to 1e-14 there); exactness of the hull-gradient fit on linear
potentials; the independence of the control-surface momentum flux from the
control radius; symmetry.  Numbers in the docstrings were measured with
Capytaine 3.0 and the workbook's Green function (a = T = 1 m, d = 3 m,
``seaload.bem3d.truncated_cylinder``, 200 panels at panel_size = 0.35 m,
392 at 0.25 m).

Measured, fixed cylinder, heading 0 (relative to the oracle):

=========  ==================  =====================  ======================
omega      far, direct         far, indirect          near, indirect (sources)
=========  ==================  =====================  ======================
1.5 rad/s  -1.2 % (392 pan.)   +0.1 % (392)           +4.3 % (392)
2.5        -0.7 % (392)        +1.3 % (392)           +4.0 % (392)
2.5        -0.4 % (720)        +1.2 % (720)           +3.6 % (720)
3.5        -0.6 % (392)        -0.1 % (392)           +0.3 % (392)
=========  ==================  =====================  ======================

The near field from the direct method's panel potentials (``hull_velocity =
"panels"``) was +9.5 / +7.3 / +3.3 % there: worse than from the sources, so
the near field keeps the indirect method.  The middle field (direct) equals
the far field (direct) within 0.02-0.15 % at control radii 1.25 and 2 m:
both are momentum fluxes of the same Green representation.  The middle field from
the indirect method's sources is +4.3 % at 200 panels, omega = 2.5 (far
field indirect +1.1 %): the source distribution's field carries the error
that the near field also shows.

Free cylinder (surge, heave, pitch about the waterline centre, z_G = -0.5 m,
pitch radius of gyration 0.5 m about G), 200 panels: the heave and pitch
resonances lie near omega = 2.5 (|heave| 4.5 m/m, |pitch| 2.6 rad/m); there
the near-field terms are up to 12 times the total drift and cancel: near /
far (same solution, same RAO) = 0.58, while the far field is within 1.8 %
(direct) of the oracle.  At omega = 3.5: far -3.4 % (direct), -1.0 %
(indirect); near (indirect) -0.7 %.  At omega = 1.5 the drift of the free
cylinder almost vanishes (1.0 N/m^2 against 504 N/m^2 fixed): relative
errors are meaningless there.
"""

import numpy as np
import pytest
import xarray as xr
import capytaine as cpt

import seaload.drift as dr
from seaload.bem3d import box_barge, truncated_cylinder
from seaload.bem3d.meshes import open_box_mesh
from tests.oracles import cylinder_drift as oracle

cpt.set_logging("ERROR")
RHO, G = 1000.0, 9.81
A, T, D = 1.0, 1.0, 3.0                      # cylinder radius, draft, water depth, m


@pytest.fixture
def slow_only(request):
    expr = request.config.getoption("-m") or ""
    if "slow" not in expr or "not slow" in expr:
        pytest.skip("slow: run with -m slow")


def cylinder(panel_size, dofs=None):
    body = truncated_cylinder(A, T, panel_size=panel_size, water_depth=D)
    if dofs is None:
        return body
    return cpt.FloatingBody(mesh=body.mesh, dofs=cpt.rigid_body_dofs(only=dofs, rotation_center=(0, 0, 0)),
                            name="cylinder")


def cylinder_mass(dofs=("Surge", "Heave", "Pitch"), z_g=-0.5, radius_of_gyration=0.5, pitch_damping=0.0):
    """Mass, stiffness (and optional additional pitch damping, fraction of critical) about (0, 0, 0)."""
    v = np.pi * A**2 * T
    m = RHO * v
    mass = np.array([[m, 0, m * z_g], [0, m, 0], [m * z_g, 0, m * (radius_of_gyration**2 + z_g**2)]])
    stiff = np.diag([0.0, RHO * G * np.pi * A**2, RHO * G * (np.pi * A**4 / 4 - v * T / 2) - m * G * z_g])
    damp = np.zeros((3, 3))
    damp[2, 2] = 2 * pitch_damping * np.sqrt(mass[2, 2] * stiff[2, 2])
    names = ["Surge", "Heave", "Pitch"]
    idx = [names.index(d) for d in dofs]
    da = lambda a: xr.DataArray(a[np.ix_(idx, idx)], dims=("influenced_dof", "radiating_dof"),
                                coords={"influenced_dof": list(dofs), "radiating_dof": list(dofs)})
    return (mass, stiff, damp), (da(mass), da(stiff), da(damp))


# --------------------------------------------------------------------------
#  Plain bodies and the hull gradient
# --------------------------------------------------------------------------

def test_plain_body_unfolds_the_builders_symmetric_meshes():
    body = box_barge(3.0, 2.0, 0.27, panel_size=0.5)
    assert not isinstance(body.mesh, cpt.Mesh)          # the builder keeps Capytaine's reflection symmetries
    plain = dr.plain_body(body)
    assert isinstance(plain.mesh, cpt.Mesh) and isinstance(plain.lid_mesh, cpt.Mesh)
    assert plain.mesh.nb_faces == body.mesh.merged().nb_faces
    assert plain.lid_mesh.nb_faces == body.lid_mesh.merged().nb_faces
    assert list(plain.dofs) == list(body.dofs) and plain.name == body.name
    # a symmetric body in head seas: no sway drift, no yaw moment (the unfolded mesh keeps the mirror symmetry)
    ds = dr.mean_drift_force(body, [4.0], [0.0], restrained=True)
    f = ds.drift_force.values[0, 0]
    assert f[0] > 0 and abs(f[1]) < 1e-6 * f[0] and abs(f[2]) < 1e-6 * f[0]
    assert ds.attrs["method"] == "far_field"


def test_hull_gradient_is_exact_for_linear_potentials_on_flat_faces():
    mesh = open_box_mesh(3.0, 2.0, 0.5, 6, 4, 2, cosine=True)
    rng = np.random.default_rng(3)
    a = rng.normal(size=(2, 3)) + 1j * rng.normal(size=(2, 3))
    phi = a @ mesh.faces_centers.T                       # two problems, Phi = a . x
    vn = a @ mesh.faces_normals.T
    grad = dr.hull_gradient(mesh, phi, vn)
    # every face of the box is flat and every panel has >= 2 neighbours on its face: exact to round-off
    assert np.allclose(grad, a[:, None, :], rtol=0, atol=1e-12 * np.abs(a).max())


def test_hull_gradient_on_a_curved_hull_converges():
    errs = []
    for res in [(10, 20), (20, 40)]:
        mesh = cpt.mesh_sphere(radius=1.0, resolution=res).immersed_part()
        c = mesh.faces_centers
        phi = np.exp(c[:, 2]) * np.cos(c[:, 0])          # harmonic: e^z cos x
        grad_exact = np.column_stack([-np.exp(c[:, 2]) * np.sin(c[:, 0]), 0 * c[:, 0], np.exp(c[:, 2]) * np.cos(c[:, 0])])
        vn = np.sum(grad_exact * mesh.faces_normals, axis=1)
        grad = dr.hull_gradient(mesh, phi, vn)
        errs.append(np.abs(grad - grad_exact).max())
    # measured max error 0.063 -> 0.037 (|grad| ~ 1): first order in the panel size, set by the one-sided
    # stencils of the waterline row (the least-squares fit is second order only where the stencil is symmetric)
    assert errs[1] < 0.7 * errs[0] and errs[1] < 0.05


# --------------------------------------------------------------------------
#  Truncated cylinder: oracle
# --------------------------------------------------------------------------

def test_oracle_cylinder_drift_identities():
    fixed = oracle.drift_force(A, T, D, 2.5, truncation=True)
    # loss-free bodies: the optical theorem holds to round-off in the oracle (measured 1e-16 .. 1e-14)
    assert abs(fixed["optical_theorem_defect"]) < 1e-10 and fixed["truncation_change"] < 1e-4
    (m, c, b), _ = cylinder_mass(pitch_damping=0.1)
    free = oracle.drift_force(A, T, D, 3.5, inertia=m, stiffness=c)
    assert abs(free["optical_theorem_defect"]) < 1e-10
    damped = oracle.drift_force(A, T, D, 3.5, inertia=m, stiffness=c, damping=b)
    # a damped body dissipates: int |H|^2 < -2 pi Re H(0) (radiated + scattered < removed from the wave)
    assert damped["optical_theorem_defect"] < -1e-3
    # short waves on a fixed cylinder: 2/3 rho g a (geometric optics) times the finite-depth factors; at
    # k a = 0.64 (omega = 2.5) it is 0.34 of that, positive
    assert 0 < fixed["drift"] < 2 / 3 * RHO * G * A


def test_fixed_cylinder_far_and_middle_field_against_oracle():
    omega = 2.5
    ref = oracle.drift_force(A, T, D, omega)["drift"]
    sol = dr.solve_first_order(cylinder(0.35), [omega], [0.0, 0.5], water_depth=D, restrained=True, method="direct")
    far = dr.far_field_drift(sol).drift_force.values[0]
    # 200 panels: measured -1.5 % (-0.7 % at 392 panels); 2.5 % margin for the coarse mesh
    assert far[0, 0] / ref - 1 == pytest.approx(0.0, abs=0.025)
    mid = dr.middle_field_drift(sol, radius=2.0, n_theta=32).drift_force.values[0]
    # momentum flux through R = 2 a vs at infinity, same Green representation: measured 2.4e-4 of F_x here,
    # 1.3e-3 at R = 1.25 a and 1.5e-3 at R = 2 a with 64 directions (central differences of the tabulated
    # Green function, quadrature); 5e-3 bounds them
    assert np.allclose(mid[:, :2], far[:, :2], rtol=0, atol=5e-3 * abs(far[0, 0]))
    # axisymmetric: along the waves at either heading, no yaw moment (polygon: 1e-3 of F a)
    assert abs(far[1, 1] / far[1, 0] - np.tan(0.5)) < 1e-3 and abs(mid[1, 2]) < 1e-3 * far[1, 0] * A


def test_free_cylinder_routes_against_oracle():
    omega = 3.5
    (m, c, b), (mx, cx, _) = cylinder_mass()
    ref = oracle.drift_force(A, T, D, omega, inertia=m, stiffness=c)
    sol = dr.solve_first_order(cylinder(0.35, ["Surge", "Heave", "Pitch"]), [omega], [0.0], water_depth=D,
                               method="direct")
    xi = dr.motion_rao(sol, inertia_matrix=mx, hydrostatic_stiffness=cx)
    # the RAOs themselves (m/m, rad/m): measured |surge|, |heave|, |pitch| 2.1, 3.9, 5.1 % below the oracle's
    # at 200 panels (the pitch added inertia converges slowest, cylinder.py's notes); 7 % margin
    assert np.allclose(np.abs(xi.values[0, 0]), np.abs(ref["xi"]), rtol=0.07)
    far = dr.far_field_drift(sol, xi).drift_force.values[0, 0, 0]
    # 200 panels: measured -3.4 % (surge drift of the freely moving body); 5 % margin
    assert far / ref["drift"] - 1 == pytest.approx(0.0, abs=0.05)


def test_damped_free_cylinder_far_field_against_oracle():
    """Free cylinder with 10 % of critical additional pitch damping, omega = 2.5 (heave/pitch resonance).

    The far field is the momentum flux, exact for a dissipative body (the oracle's optical-theorem
    defect is -9 % here: energy taken out by the damper).  Measured on 200 panels (direct method):
    far field +0.66 %, middle field +0.40 %; near field from the panel potentials +12 %.
    """
    omega = 2.5
    (m, c, b), (mx, cx, bx) = cylinder_mass(pitch_damping=0.1)
    ref = oracle.drift_force(A, T, D, omega, inertia=m, stiffness=c, damping=b)
    assert ref["optical_theorem_defect"] < -0.05
    sol = dr.solve_first_order(cylinder(0.35, ["Surge", "Heave", "Pitch"]), [omega], [0.0], water_depth=D,
                               method="direct")
    xi = dr.motion_rao(sol, inertia_matrix=mx, hydrostatic_stiffness=cx, additional_damping=bx)
    far = dr.far_field_drift(sol, xi).drift_force.values[0, 0, 0]
    # 3 % margin: the undamped cases on this mesh are within 1.5-3.4 %
    assert far / ref["drift"] - 1 == pytest.approx(0.0, abs=0.03)


# --------------------------------------------------------------------------
#  Slow: refinement
# --------------------------------------------------------------------------

@pytest.mark.slow
def test_near_field_converges_on_the_fixed_cylinder(slow_only):
    """Fixed cylinder, omega = 2.5 rad/s, 200 / 392 / 720 panels (0.35 / 0.25 / 0.18 m), relative to the oracle.

    Measured: near field (indirect, sources) +4.50 / +4.04 / +3.58 %; from the direct panel potentials
    +7.75 / +7.27 / +6.50 %; far field direct -1.47 / -0.72 / -0.39 % (about first order); far field
    indirect +1.09 / +1.26 / +1.22 % (not converging to the oracle: the indirect method's hull potential
    keeps an O(1 %) error here).  The near field converges, but so slowly (the velocity is singular at the
    bottom corner) that 2 % needs meshes far beyond these.
    """
    omega = 2.5
    ref = oracle.drift_force(A, T, D, omega)["drift"]
    errs = []
    for ps in (0.35, 0.25, 0.18):
        sol = dr.solve_first_order(cylinder(ps), [omega], [0.0], water_depth=D, restrained=True, method="indirect")
        errs.append(dr.near_field_drift(sol).drift_force.values[0, 0, 0] / ref - 1)
    assert abs(errs[2]) < abs(errs[1]) < abs(errs[0])
    assert abs(errs[2]) < 0.04      # measured 3.58 %


# --------------------------------------------------------------------------
#  Barge (paper D Fig. 7-8 hull at 1/20): the yaw moment by two routes
# --------------------------------------------------------------------------

def barge_body(n=(12, 8, 2)):
    mesh = open_box_mesh(3.0, 2.0, 0.27, *n, cosine=True)
    return cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)), name="barge")


def test_free_barge_middle_field_equals_far_field_with_yaw():
    """Free barge (six dofs), 45 deg, omega = 4 rad/s (0.9 rad/s full scale), 384 panels, direct method.

    Measured: far field (F_x, F_y, M_z) = (4306 N/m^2, 7480 N/m^2, -1405 N m/m^2); the control-cylinder
    flux at R = 2.25 m (1.25 R_body) with 64 directions differs by 3.2e-4, 4.9e-4 and 6.3e-4 of |F| (yaw
    over |F| x 1 m; 128 directions: 6.6e-4, 6.8e-4, 0.3e-4); at R = 3 and 4 m by <= 1.8e-3 (quadrature and the
    differentiation of Green's representation). A radial step of 1e-3 R instead of h k = 0.02 put the yaw 3.7e-3
    off: this test caught it.
    """
    from tests.test_drift import barge_mass
    m, c = barge_mass()
    sol = dr.solve_first_order(barge_body(), [4.0], [np.pi / 4], method="direct")
    xi = dr.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c)
    far = dr.far_field_drift(sol, xi).drift_force.values[0, 0]
    mid = dr.middle_field_drift(sol, xi, n_theta=64).drift_force.values[0, 0]
    scale = np.hypot(*far[:2])
    # the same momentum flux at R = 1.25 R_body and at infinity; quadrature error only (margin 3x)
    assert np.allclose(mid[:2], far[:2], rtol=0, atol=2e-3 * scale)
    assert mid[2] == pytest.approx(far[2], abs=3e-3 * scale * 1.0)
    assert abs(far[2]) > 0.05 * scale * 1.5          # an oblique sea does turn the barge (1.5 m half-length)
    # the moment about another axis follows the force (M_p = M_0 - (p x F)_z) in both routes
    p = (0.4, -0.3)
    far_p = dr.far_field_drift(sol, xi, moment_point=p).drift_force.values[0, 0, 2]
    assert far_p == pytest.approx(far[2] - (p[0] * far[1] - p[1] * far[0]), rel=1e-9)
