"""Sectional loads of a rigid floating box from Capytaine pressures (seaload.loads.sectional3d).

Box 12 x 4 x 1 m (draft 1 m), 0.5 m panels, deep water, uniform mass
m = rho V: small enough for the default test run (two meshes, ~90 BEM
problems in all, ~15 s on 2 cores).
"""

import json

import numpy as np
import pytest
import xarray as xr

cpt = pytest.importorskip("capytaine")

from seaload.loads import (  # noqa: E402
    Cut,
    internal_load_components,
    internal_loads,
    restoring_stiffness,
    side_mask,
    solve_pressures,
    split_mesh,
)
from seaload.motions import MassDistribution, MassModel, PointMass, SegmentMass, hydrostatic_stiffness, rao  # noqa: E402

L, B, H = 12.0, 4.0, 1.0
RHO, G = 1000.0, 9.81
V = L * B * H
MASS = RHO * V
RADII = (np.sqrt((B**2 + H**2) / 12), np.sqrt((L**2 + H**2) / 12), np.sqrt((L**2 + B**2) / 12))
MASS_MODEL = MassModel(mass=MASS, center_of_gravity=(0.0, 0.0, -H / 2), radii_of_gyration=RADII)
CENTRE = (0.0, 0.0, 0.0)
SCALE_F = RHO * G * B * L  # force scale of the whole box, N/m
SCALE_M = RHO * G * B * L**2  # moment scale, N m/m


def box_mesh():
    """Immersed part of a box built taller than its draft (deck at z = +1 m, never on z = 0)."""
    return cpt.mesh_parallelepiped(size=(L, B, 2 * H), center=(0, 0, 0), resolution=(24, 8, 4)).immersed_part()


def solved(mesh, omega, beta):
    body = cpt.FloatingBody(mesh, dofs=cpt.rigid_body_dofs(rotation_center=CENTRE))
    ds = solve_pressures(body, omega, beta, rho=RHO, g=G)
    md = MassDistribution.uniform_over_hull(mesh, MASS_MODEL)
    xi = rao(ds, inertia_matrix=md.inertia_matrix(CENTRE), hydrostatic_stiffness=restoring_stiffness(ds, md))
    return ds, md, xi


@pytest.fixture(scope="module")
def skew_cut_box():
    """Mesh split at x = 1.3 and y = 0.7, inside panels (the clipping triangulates, so y-symmetry is lost)."""
    mesh = split_mesh(split_mesh(box_mesh(), Cut("x", 1.3)), Cut("y", 0.7))
    return solved(mesh, [0.4, 1.2, 2.2], [0.0, np.pi / 4, np.pi / 2])


@pytest.fixture(scope="module")
def symmetric_box():
    """Mesh cut at x = 0 on existing panel edges: symmetric about y = 0 and x = 0."""
    mesh = split_mesh(box_mesh(), Cut("x", 0.0))
    return solved(mesh, [0.2, 0.4, 0.8, 1.2, 1.6, 2.0], [0.0, np.pi / 4])


# ---------------------------------------------------------------------------------------
# geometry and mass distribution (no BEM)
# ---------------------------------------------------------------------------------------
def test_split_mesh_puts_the_plane_on_panel_edges():
    mesh = box_mesh()
    verts = np.asarray(mesh.vertices)[np.asarray(mesh.faces)]
    with pytest.raises(ValueError, match="straddle"):
        side_mask(verts, mesh.faces_normals, Cut("x", 1.3))
    split = split_mesh(mesh, Cut("x", 1.3))
    v = np.asarray(split.vertices)[np.asarray(split.faces)]
    plus = side_mask(v, split.faces_normals, Cut("x", 1.3), "+")
    minus = side_mask(v, split.faces_normals, Cut("x", 1.3), "-")
    assert not np.any(plus & minus) and np.all(plus | minus)
    a = np.asarray(split.faces_areas)
    # wetted areas of the two parts, exact: bottom + 2 sides + end (the split
    # is exact up to round-off in the clipped vertices)
    assert a[plus].sum() == pytest.approx((6 - 1.3) * (B + 2 * H) + B * H, rel=1e-12)
    assert a[minus].sum() == pytest.approx((6 + 1.3) * (B + 2 * H) + B * H, rel=1e-12)
    # a plane through the end face keeps that face once; a plane missing the body changes nothing
    assert split_mesh(mesh, Cut("x", -L / 2)).nb_faces == mesh.nb_faces
    assert split_mesh(mesh, Cut("y", 5.0)).nb_faces == mesh.nb_faces
    end = side_mask(verts, mesh.faces_normals, Cut("x", -L / 2), "+")
    assert end.all()  # the end face x = -L/2 (normal -x) belongs to the body, side "+"
    assert not side_mask(verts, mesh.faces_normals, Cut("x", L / 2), "+").any()


def test_uniform_mass_over_the_hull_is_the_uniform_box():
    mesh = split_mesh(box_mesh(), Cut("x", 1.3))
    md = MassDistribution.uniform_over_hull(mesh, MASS_MODEL)
    m, cog, inertia = md.total()
    # round-off only: the columns under the horizontal bottom panels are exact
    assert m == pytest.approx(MASS, rel=1e-12)
    np.testing.assert_allclose(cog, (0, 0, -H / 2), atol=1e-12)
    np.testing.assert_allclose(np.diag(inertia), MASS * np.array(RADII) ** 2, rtol=1e-12)
    # the same box as one uniform segment with section radii B/sqrt(12), H/sqrt(12): an independent construction
    seg = MassDistribution([SegmentMass(-L / 2, L / 2, MASS, 0.0, -H / 2, (B / np.sqrt(12), H / np.sqrt(12)))],
                           mass_model=MASS_MODEL)
    for side in "+-":
        a, b = md.part(Cut("x", 1.3), side), seg.part(Cut("x", 1.3), side)
        assert a[0] == pytest.approx(b[0], rel=1e-12)
        np.testing.assert_allclose(a[1], b[1], atol=1e-12)
        np.testing.assert_allclose(a[2], b[2], rtol=1e-12, atol=1e-9 * MASS)
    part = seg.part(Cut("x", 1.3), "+")
    assert part[0] == pytest.approx(MASS * 4.7 / 12, rel=1e-12)
    assert part[2][1, 1] == pytest.approx(part[0] * (4.7**2 + H**2) / 12, rel=1e-12)


def test_mass_distribution_rejects_bad_input():
    with pytest.raises(ValueError):
        MassDistribution([PointMass(1.0, (0, 0, 0))], mass_model=MASS_MODEL)  # wrong total mass
    with pytest.raises(ValueError):
        PointMass(-1.0, (0, 0, 0))
    with pytest.raises(ValueError):
        SegmentMass(1.0, 0.0, 10.0)
    md = MassDistribution([PointMass(10.0, (1.0, 0, 0)), SegmentMass(-1, 1, 5.0, y=0.0)])
    with pytest.raises(ValueError, match="cut plane"):
        md.part(Cut("x", 1.0))  # a point mass on the plane
    with pytest.raises(ValueError, match="cut plane"):
        md.part(Cut("y", 0.0))  # a line mass along the y-cut plane
    # two point masses at x = 1 and x = -1 (kg, m): the part x > 0 is one of them
    pm = MassDistribution([PointMass(3.0, (1.0, 0.0, -0.5)), PointMass(3.0, (-1.0, 0.0, -0.5))])
    m, cog, inertia = pm.part(Cut("x", 0.0), "+")
    assert (m, tuple(cog)) == (3.0, (1.0, 0.0, -0.5)) and np.all(inertia == 0)
    with pytest.raises(ValueError):
        Cut("z", 0.0)


# ---------------------------------------------------------------------------------------
# pressures and whole-body balance
# ---------------------------------------------------------------------------------------
def test_pressures_reproduce_capytaine_forces_and_airy_pressure(symmetric_box):
    ds, md, xi = symmetric_box
    beyond = Cut("x", -L)  # the whole body on side "+"
    comp = internal_load_components(ds, xi, md, beyond, moment_point=CENTRE)
    for name, var in (("Froude_Krylov", "Froude_Krylov_force"), ("diffraction", "diffraction_force")):
        ref = ds[var].transpose("omega", "wave_direction", "influenced_dof").values
        # the same face sums as Capytaine's integrate_pressure: round-off
        np.testing.assert_allclose(-comp[name].values, ref, rtol=0, atol=1e-10 * np.abs(ref).max())
    # incident pressure at the face centres = rho g e^{kz} e^{ik(x cos b + y sin b)} (deep water, independent formula)
    x, y, z = ds["face_center"].values.T
    k = ds.omega.values**2 / G
    beta = ds.wave_direction.values
    ref = RHO * G * np.exp(k[:, None, None] * z) * np.exp(
        1j * k[:, None, None] * (x * np.cos(beta)[None, :, None] + y * np.sin(beta)[None, :, None]))
    np.testing.assert_allclose(ds["Froude_Krylov_pressure"].values, ref, rtol=1e-12)
    # restoring stiffness from exact panel integrals = the closed-form box values (round-off)
    c_ref = hydrostatic_stiffness(
        waterplane_area=L * B, waterplane_center=(0, 0), waterplane_inertia=(L * B**3 / 12, B * L**3 / 12, 0),
        displaced_volume=V, center_of_buoyancy=(0, 0, -H / 2), mass=MASS, center_of_gravity=(0, 0, -H / 2),
        rho=RHO, g=G)
    c = restoring_stiffness(ds, md)
    np.testing.assert_allclose(c.values, c_ref.values, rtol=0, atol=1e-12 * np.abs(c_ref.values).max())


def _whole_body_residual(ds, xi, md):
    """(-w^2 (M + A) - i w B + C) xi - F_ex: what the whole-body load must equal (zero for the RAO)."""
    m = md.inertia_matrix(CENTRE).values
    c = restoring_stiffness(ds, md).values
    w = ds.omega.values[:, None, None]
    a = ds.added_mass.transpose("omega", "influenced_dof", "radiating_dof").values
    b = ds.radiation_damping.transpose("omega", "influenced_dof", "radiating_dof").values
    lhs = -(w**2) * (m + a) - 1j * w * b + c
    x = xi.transpose("omega", "wave_direction", "radiating_dof").values
    f = ds.excitation_force.transpose("omega", "wave_direction", "influenced_dof").values
    return np.einsum("wij,wbj->wbi", lhs, x) - f


def test_cut_beyond_the_body_gives_zero_and_cut_at_its_end_gives_the_whole_body(skew_cut_box):
    ds, md, xi = skew_cut_box
    # no face and no mass on side "+" of a plane at or beyond the bow: exactly zero
    for xc in (L / 2, L / 2 + 3.0):
        assert np.all(internal_loads(ds, xi, md, Cut("x", xc), side="+").values == 0)
    assert np.all(internal_loads(ds, xi, md, Cut("y", -B), side="-").values == 0)
    # the stern plane on side "+" holds the whole body: the equation-of-motion residual, ~0 for the RAO
    whole = internal_loads(ds, xi, md, Cut("x", -L / 2), side="+", moment_point=CENTRE).values
    # the RAO solves the same 6x6 system: round-off (measured ~1e-14 of the force scale)
    scale = np.array([SCALE_F] * 3 + [SCALE_M] * 3)
    assert np.abs(whole / scale).max() < 1e-9
    # with a motion that is not the RAO the whole-body load is the residual of the equation of motion
    wrong = xi * 1.1
    whole = internal_loads(ds, wrong, md, Cut("x", -L / 2), side="+", moment_point=CENTRE).values
    resid = _whole_body_residual(ds, wrong, md)
    assert np.abs(resid / scale).max() > 1e-3  # a real imbalance, so the comparison below can fail
    np.testing.assert_allclose(whole / scale, resid / scale, rtol=0, atol=1e-10)  # round-off


@pytest.mark.parametrize("cut", [Cut("x", 1.3), Cut("y", 0.7), Cut("x", -3.0)])
def test_the_two_sides_balance(skew_cut_box, cut):
    ds, md, xi = skew_cut_box
    plus = internal_loads(ds, xi, md, cut, side="+").values
    minus = internal_loads(ds, xi, md, cut, side="-").values
    scale = np.array([SCALE_F] * 3 + [SCALE_M] * 3)
    assert np.abs(plus / scale).max() > 1e-3  # the loads themselves are not negligible
    # L+ + L- = whole-body residual = 0 for the RAO: round-off of the 6x6 solve
    assert np.abs((plus + minus) / scale).max() < 1e-9


def test_head_seas_on_a_symmetric_box_give_no_antisymmetric_loads(symmetric_box):
    ds, md, xi = symmetric_box
    loads = internal_loads(ds, xi, md, Cut("x", 0.0))
    head = loads.sel(wave_direction=0.0)
    sym = np.abs(head.sel(load=["Fz", "My"])).max().item()
    anti = np.abs(head.sel(load=["Fy", "Mx", "Mz"])).max().item()
    # the mesh is exactly mirror-symmetric, so the antisymmetric loads are round-off of the BEM solve
    assert anti < 1e-9 * sym
    # in oblique seas the same loads are of the order of the vertical ones (the test can fail)
    oblique = np.abs(loads.sel(wave_direction=np.pi / 4, load=["Fy", "Mx", "Mz"])).max().item()
    assert oblique > 0.1 * sym


def test_long_waves_midship_bending_moment_vanishes_and_hogs_under_a_crest(symmetric_box):
    ds, md, xi = symmetric_box
    comp = internal_load_components(ds, xi, md, Cut("x", 0.0), side="-").sel(wave_direction=0.0, load="My")
    my = comp["internal_load"]
    fk = np.abs(comp["Froude_Krylov"].sel(omega=0.2)).item()
    # the uniform box follows a 685 m wave: the Froude-Krylov and hydrostatic moments (~0.12 rho g B L^2
    # each) cancel to the wave-curvature term ~ (kL)^2 / 100; measured |My| / |M_FK| = 2.4e-5 at omega = 0.2
    assert abs(my.sel(omega=0.2).item()) < 1e-4 * fk
    ratio = abs(my.sel(omega=0.4).item()) / abs(my.sel(omega=0.2).item())
    # leading term proportional to k^2 = omega^4 / g^2: a factor 16 per doubling of omega, up to O(kL) terms
    assert 10 < ratio < 30
    # crest amidships at t = 0 (Re e^{ikx} = 1 at x = 0): more buoyancy amidships, hogging (My > 0 on side "-")
    assert my.sel(omega=0.4).real.item() > 0


# ---------------------------------------------------------------------------------------
# independent box estimates
# ---------------------------------------------------------------------------------------
def box_froude_krylov_estimate(k, omega, surge, heave, pitch, xc):
    """Loads (Fx, Fz, My) on the part x > xc of the uniform free box: incident-wave and hydrostatic pressures,
    rotated weight and inertia, integrated in closed form (no diffraction, no radiation).  Head seas, deep water,
    moments about (xc, 0, 0); the load is inertia minus external forces."""
    a, b = xc, L / 2
    i0 = (np.exp(1j * k * b) - np.exp(1j * k * a)) / (1j * k)  # ∫ e^{ikx} dx
    i1 = (b - a) * np.exp(1j * k * b) / (1j * k) - i0 / (1j * k)  # ∫ (x - a) e^{ikx} dx
    jz = -1 / k**2 + np.exp(-k * H) * (H / k + 1 / k**2)  # ∫_{-H}^0 z e^{kz} dz
    mass_per_m, zg = RHO * B * H, -H / 2
    mp = mass_per_m * (b - a)
    int_zeta = heave * (b - a) - pitch * (b**2 - a**2) / 2  # ∫ zeta dx, zeta = heave - pitch x
    int_xzeta = heave * (b - a) ** 2 / 2 - pitch * ((b**3 - a**3) / 3 - a * (b**2 - a**2) / 2)  # ∫ (x-a) zeta dx
    zeta_end = heave - pitch * b
    e_kh, e_kb = np.exp(-k * H), np.exp(1j * k * b)
    fk = np.array([-RHO * G * B * (1 - e_kh) / k * e_kb, RHO * G * B * e_kh * i0,
                   -RHO * G * B * e_kh * i1 - RHO * G * B * e_kb * jz])
    hydro = np.array([RHO * G * zeta_end * H * B, -RHO * G * B * int_zeta,
                      RHO * G * B * int_xzeta - RHO * G * zeta_end * B * H**2 / 2])
    weight = np.array([mp * G * pitch, 0.0, mp * G * pitch * zg])
    inertia = -(omega**2) * np.array([mp * (surge + pitch * zg), mass_per_m * int_zeta,
                                      mp * zg * surge + pitch * mp * H**2 / 3 - mass_per_m * int_xzeta])
    return inertia - fk - hydro - weight, fk


@pytest.mark.parametrize("xc", [0.0])
def test_froude_krylov_hydrostatic_and_inertia_terms_match_a_closed_form_box(symmetric_box, xc):
    ds, md, xi = symmetric_box
    comp = internal_load_components(ds, xi, md, Cut("x", xc)).sel(wave_direction=0.0, load=["Fx", "Fz", "My"])
    part = (comp["Froude_Krylov"] + comp["hydrostatic"] + comp["gravity"] + comp["inertia"]).values
    for i, w in enumerate(ds.omega.values):
        x = xi.sel(wave_direction=0.0).isel(omega=i)
        est, fk = box_froude_krylov_estimate(w**2 / G, w, *(complex(x.sel(radiating_dof=d)) for d in
                                                             ("Surge", "Heave", "Pitch")), xc)
        # one-point (centroid) panel quadrature of e^{ikx} e^{kz} on 0.5 m panels: error ~ (k dx)^2 / 24 < 0.3 %
        # of the Froude-Krylov term itself (the total is a cancellation, so compare to that scale)
        np.testing.assert_allclose(part[i], est, rtol=0, atol=3e-3 * np.abs(fk).max())


def test_midship_bending_moment_is_plausible_against_the_froude_krylov_estimate(symmetric_box):
    ds, md, xi = symmetric_box
    my = internal_loads(ds, xi, md, Cut("x", 0.0)).sel(wave_direction=0.0, load="My")
    ratios = []
    for w in (0.8, 1.2, 1.6):
        x = xi.sel(wave_direction=0.0, omega=w)
        est, _ = box_froude_krylov_estimate(w**2 / G, w, *(complex(x.sel(radiating_dof=d)) for d in
                                                             ("Surge", "Heave", "Pitch")), 0.0)
        ratios.append(abs(my.sel(omega=w).item()) / abs(est[2]))
    # plausibility only: diffraction and radiation (heave added mass ~1.5 x the mass of this flat box) are
    # missing from the estimate and reduce the moment; measured ratios 0.61, 0.51, 0.39.  Same order required.
    assert all(0.25 < r < 1.1 for r in ratios), ratios


def test_bad_input_raises(skew_cut_box):
    ds, md, xi = skew_cut_box
    with pytest.raises(ValueError):
        internal_loads(ds, xi, md, Cut("x", 0.0), side="up")
    with pytest.raises(ValueError, match="straddle"):
        internal_loads(ds, xi, md, Cut("x", 0.2))  # the mesh was not split there
    with pytest.raises(ValueError, match="omega"):
        internal_loads(ds, xi.isel(omega=[0]), md, Cut("x", 1.3))
    with pytest.raises(ValueError, match="g ="):
        internal_loads(ds, xi, md, Cut("x", 1.3), g=9.80665)
    moved = xi.copy()
    moved.attrs["rotation_center"] = json.dumps([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="RAO about"):
        internal_loads(ds, moved, md, Cut("x", 1.3))
    body = cpt.FloatingBody(box_mesh(), dofs=cpt.rigid_body_dofs(rotation_center=CENTRE))
    with pytest.raises(ValueError):
        solve_pressures(body, [0.0, 1.0])
    assert isinstance(internal_loads(ds, xi, md, ("x", 1.3)), xr.DataArray)


def test_centreline_cut_of_a_symmetric_box_in_head_seas(symmetric_box):
    """The y = 0 cut (paper C's F1-F6): in head seas the two halves are mirror images, so by Newton's third
    law the loads unchanged by the mirror y -> -y (Fx, Fz and the pseudo-vector component My: F1, F3, F5)
    vanish, while F2 (split force), F4 (splitting moment) and F6 do not."""
    ds, md, xi = symmetric_box
    loads = internal_loads(ds, xi, md, Cut("y", 0.0), moment_point=(0.0, 0.0, 1.0))
    head = loads.sel(wave_direction=0.0)
    split = np.abs(head.sel(load=["Fy", "Mx"])).max().item()
    mirror_even = np.abs(head.sel(load=["Fx", "Fz", "My"])).max().item()
    assert mirror_even < 1e-9 * split  # the mesh is exactly mirror-symmetric in y: round-off of the BEM solve
    assert "F2 transverse split force" in head.attrs["load_names"]
