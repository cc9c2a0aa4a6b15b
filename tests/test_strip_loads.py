"""Strip-theory sectional loads at transverse cuts (seaload.loads.strip).

Checks: zero outside the hull; the whole-body load (a cut at an end) and the
sum of the two sides equal the residual of the equation of motion assembled
independently from the strip_theory dataset (with seaload.motions'
hydrostatic stiffness); free-body equilibrium with the RAOs; closed-form
hydrostatic loads of a box part; per-unit-length equilibrium in beam seas;
midship bending moment and shear of a box against the 3D panel loads
(seaload.loads.sectional3d on Capytaine pressures).
"""

import numpy as np
import pytest

from seaload.motions import MassDistribution, SegmentMass
from seaload.loads import strip as strip_loads
from seaload.motions import rao
from seaload.sections import multi_hull, rectangle
from seaload.strip import Strip, StripHull, prismatic, strip_theory

# The hulls below have coarse 20-24 panel sections on purpose (fast): every check is a balance or symmetry
# identity that holds at any panelling, so the 2D check's hull-criterion warning is expected and ignored.
pytestmark = pytest.mark.filterwarnings("ignore:.*hull criterion:seaload.resolution.ResolutionWarning")

RHO, G = 1000.0, 9.81
L, B, T = 80.0, 10.0, 4.0
CENTRE = np.array([0.0, 0.0, -1.0])  # off the waterline origin, so the moment transfers are exercised


def uniform_mass(hull, z_g=-1.0):
    """Mass rho V spread uniformly along each strip in proportion to its displacement (equilibrium)."""
    segs = []
    for s in hull.strips:
        sec = s.section
        beam = sec.waterline_beam or 2 * np.sqrt(sec.area)
        segs.append(SegmentMass(s.x_start, s.x_end, RHO * sec.area * s.length, sec.centroid[0], z_g,
                                (beam / np.sqrt(12), sec.draft / np.sqrt(12))))
    return MassDistribution(segs)


def stepped_hull():
    """Aft body 10 x 4 m, fore body 8 x 3 m (a step at x = 10), a gap then a short 6 x 2 m bow piece."""
    return StripHull([Strip(-40.0, -10.0, rectangle(10.0, 4.0, n_panels=24)),
                      Strip(-10.0, 10.0, rectangle(10.0, 4.0, n_panels=24)),
                      Strip(10.0, 30.0, rectangle(8.0, 3.0, n_panels=24)),
                      Strip(32.0, 40.0, rectangle(6.0, 2.0, n_panels=20))])


def solved(hull, omega, beta, depth=np.inf):
    md = uniform_mass(hull)
    ds, sec = strip_theory(hull, omega, beta, water_depth=depth, reference_point=CENTRE, mass=md,
                           return_sectional=True)
    return ds, sec, md


@pytest.fixture(scope="module")
def box():
    hull = prismatic(rectangle(B, T, n_panels=30), L, 8)
    return (hull,) + solved(hull, [0.4, 0.8, 1.2], [np.pi, 3 * np.pi / 4, np.pi / 2], depth=25.0)


@pytest.fixture(scope="module")
def stepped():
    hull = stepped_hull()
    return (hull,) + solved(hull, [0.5, 1.0], [np.pi, 2.0])


@pytest.fixture(scope="module")
def twin():
    """Twin hulls 4 x 2 m at y = +-6 m (a catamaran / semi-submersible in transit), oblique seas."""
    hull = prismatic(multi_hull(rectangle(4.0, 2.0, n_panels=16), [-6.0, 6.0]), 30.0, 3)
    return (hull,) + solved(hull, [0.7, 1.3], [2.5, np.pi / 2])


def arbitrary_motion(ds, seed=0):
    rng = np.random.default_rng(seed)
    import xarray as xr

    shape = (ds.sizes["omega"], ds.sizes["wave_direction"], 6)
    values = rng.normal(size=shape) + 1j * rng.normal(size=shape)
    values[..., 3:] /= 20.0  # rotations of the order of translations / L
    return xr.DataArray(values, dims=("omega", "wave_direction", "radiating_dof"),
                        coords={"omega": ds.omega, "wave_direction": ds.wave_direction,
                                "radiating_dof": list(ds.radiating_dof.values)},
                        attrs={"rotation_center": ds.attrs["rotation_center"]})


def residual(ds, xi):
    """[-omega^2 (M + A) - i omega B + C] xi - F_ex from the strip_theory dataset (about the rotation centre)."""
    w = ds.omega.values[:, None, None]
    a = ds.added_mass.transpose("omega", "influenced_dof", "radiating_dof").values
    b = ds.radiation_damping.transpose("omega", "influenced_dof", "radiating_dof").values
    m, c = ds.inertia_matrix.values, ds.hydrostatic_stiffness.values
    lhs = -(w**2) * (m + a) - 1j * w * b + c
    f = ds.excitation_force.transpose("omega", "wave_direction", "influenced_dof").values
    return np.einsum("wij,wbj->wbi", lhs, xi.values) - f


def scales(ds):
    f = np.abs(ds.excitation_force).max().item()
    return np.array([f, f, f, f * L, f * L, f * L])


# ------------------------------------------------------------------ trivial parts and balances
@pytest.mark.parametrize("x_c, side", [(41.0, "+"), (-40.0, "-"), (-55.0, "-"), (40.0, "+")])
def test_cut_outside_the_hull_gives_zero(box, x_c, side):
    hull, ds, sec, md = box
    xi = arbitrary_motion(ds)
    comp = strip_loads.internal_load_components(hull, sec, xi, md, ("x", x_c), side=side)
    for name in comp.data_vars:
        assert np.all(comp[name].values == 0), name


@pytest.mark.parametrize("fixture", ["box", "stepped", "twin"])
def test_cut_at_the_end_is_the_whole_body_load(fixture, request):
    hull, ds, sec, md = request.getfixturevalue(fixture)
    xi = arbitrary_motion(ds)
    load = strip_loads.internal_loads(hull, sec, xi, md, ("x", hull.x_min), side="+", moment_point=CENTRE)
    # the dataset's C is seaload.motions.hydrostatic_stiffness, an independent formula; the body is in
    # equilibrium, so both agree to round-off (relative 1e-9 of the force scale)
    np.testing.assert_allclose(load.values, residual(ds, xi), rtol=0, atol=1e-9 * scales(ds).max())
    load_m = strip_loads.internal_loads(hull, sec, xi, md, ("x", hull.x_max), side="-", moment_point=CENTRE)
    np.testing.assert_allclose(load_m.values, residual(ds, xi), rtol=0, atol=1e-9 * scales(ds).max())


def test_twin_hull_sides_balance(twin):
    hull, ds, sec, md = twin
    xi = arbitrary_motion(ds, seed=2)
    lp = strip_loads.internal_loads(hull, sec, xi, md, ("x", 3.3), side="+", moment_point=CENTRE)
    lm = strip_loads.internal_loads(hull, sec, xi, md, ("x", 3.3), side="-", moment_point=CENTRE)
    np.testing.assert_allclose((lp + lm).values, residual(ds, xi), rtol=0, atol=1e-9 * scales(ds).max())  # round-off


@pytest.mark.parametrize("x_c", [-13.7, -10.0, 0.0, 10.0, 21.3, 31.0, 35.0])
def test_two_sides_balance(stepped, x_c):
    """L(+) + L(-) is the whole-body residual at any cut: inside a strip, at a joint, at the step, in the gap."""
    hull, ds, sec, md = stepped
    xi = arbitrary_motion(ds, seed=1)
    point = (x_c, 0.3, -0.5)
    lp = strip_loads.internal_loads(hull, sec, xi, md, ("x", x_c), side="+", moment_point=point)
    lm = strip_loads.internal_loads(hull, sec, xi, md, ("x", x_c), side="-", moment_point=point)
    from seaload.motions import translation_matrix

    whole = residual(ds, xi) @ translation_matrix(CENTRE, point)  # moments about the same point
    np.testing.assert_allclose((lp + lm).values, whole, rtol=0, atol=1e-9 * scales(ds).max())  # round-off


@pytest.mark.parametrize("fixture", ["box", "stepped", "twin"])
def test_free_body_loads_vanish_at_the_ends(fixture, request):
    hull, ds, sec, md = request.getfixturevalue(fixture)
    c = strip_loads.restoring_stiffness(hull, md, CENTRE)
    xi = rao(ds, inertia_matrix=md.inertia_matrix(CENTRE), hydrostatic_stiffness=c)
    scale = scales(ds).max()
    for x_c, side in ((hull.x_min, "+"), (hull.x_max, "-")):
        end = strip_loads.internal_loads(hull, sec, xi, md, ("x", x_c), side=side)
        assert np.abs(end.values).max() <= 1e-9 * scale  # round-off of the 6 x 6 solve
    mid = strip_loads.internal_loads(hull, sec, xi, md, ("x", 0.0), side="+")
    assert np.abs(mid.sel(load="My")).max() > 1e-4 * scale  # not trivially zero


def test_restoring_stiffness_matches_the_classical_one(stepped, box):
    for hull, ds, _, md in (stepped, box):
        c = strip_loads.restoring_stiffness(hull, md, CENTRE).values
        ref = ds.hydrostatic_stiffness.values
        # divergence-theorem integrals vs Newman's waterplane formulas: round-off
        np.testing.assert_allclose(c, ref, rtol=0, atol=1e-9 * np.abs(ref).max())
    twin = prismatic(multi_hull(rectangle(4.0, 2.0, n_panels=16), [-6.0, 6.0]), 30.0, 3)
    md = uniform_mass(twin)
    ds = strip_theory(twin, [0.8], [0.0], reference_point=CENTRE, mass=md)
    c = strip_loads.restoring_stiffness(twin, md, CENTRE).values
    np.testing.assert_allclose(c, ds.hydrostatic_stiffness.values, rtol=0, atol=1e-9 * np.abs(c).max())


def test_hydrostatic_part_closed_form():
    """Box part x > x_c: heave and roll displacements, pressure integrated by hand over bottom, sides and bow face."""
    hull = prismatic(rectangle(B, T, n_panels=8), L, 4)
    x_c = 7.0
    ell = L / 2 - x_c
    _, _, _, strips = strip_loads._pieces(hull, x_c, +1.0)
    o = np.array([x_c, 0.0, 0.0])
    k = strip_loads.hydrostatic_load_matrix(strips, o, np.zeros(3), cut=(x_c, -1.0, hull.sections[0]))
    # heave xi_3: p = -rho g xi_3 on bottom (n_z = -1, area B ell) and bow face (n_x = +1, area B T)
    assert k[2, 2] == pytest.approx(-RHO * G * B * ell, rel=1e-12)
    assert k[0, 2] == pytest.approx(RHO * G * B * T, rel=1e-12)
    # moment about O of the bottom force (lever (x_c + ell/2) - x_c) and the bow face force (lever z = -T/2)
    assert k[4, 2] == pytest.approx(RHO * G * B * ell * ell / 2 - RHO * G * B * T * T / 2, rel=1e-12)
    # roll theta_x: zeta = theta_x y; sides (n_y = +-1 at y = +-B/2) give F_y = rho g B T ell; the bow face
    # gives M_z = -rho g ∫ y^2 dA = -rho g T B^3/12; sides give M_z = ell/2 F_y
    assert k[1, 3] == pytest.approx(RHO * G * B * T * ell, rel=1e-12)
    assert k[5, 3] == pytest.approx(RHO * G * (B * T * ell * ell / 2 - T * B**3 / 12), rel=1e-12)


def test_beam_seas_uniform_hull_has_no_shear(box):
    """Prismatic hull, uniform mass, beam seas: every station is in equilibrium, so the shear forces vanish."""
    hull, ds, sec, md = box
    xi = rao(ds, inertia_matrix=md.inertia_matrix(CENTRE), hydrostatic_stiffness=strip_loads.restoring_stiffness(
        hull, md, CENTRE))
    scale = scales(ds)[0]
    for x_c in (-23.0, 0.0, 17.5):
        load = strip_loads.internal_loads(hull, sec, xi, md, ("x", x_c), side="+").sel(wave_direction=np.pi / 2)
        for name in ("Fy", "Fz"):
            assert np.abs(load.sel(load=name)).max() <= 1e-9 * scale, name  # round-off


# ------------------------------------------------------------------ against the 3D panel loads
def test_midship_loads_against_3d():
    cpt = pytest.importorskip("capytaine")
    from seaload.loads import Cut, internal_loads, restoring_stiffness, solve_pressures, split_mesh
    from seaload.motions import MassModel

    omega = np.array([0.5, 0.7])  # kL = 2.0 and 4.0
    beta = [np.pi, 3 * np.pi / 4]
    m = RHO * L * B * T
    model = MassModel(m, (0.0, 0.0, -T / 2), (np.sqrt((B**2 + T**2) / 12), np.sqrt((L**2 + T**2) / 12),
                                              np.sqrt((L**2 + B**2) / 12)))
    mesh = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0), resolution=(40, 6, 4)).immersed_part()
    mesh = split_mesh(mesh, Cut("x", 0.0))  # 2 m panels, 424 faces
    p = solve_pressures(cpt.FloatingBody(mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0))), omega, beta)
    md3 = MassDistribution.uniform_over_hull(mesh, model)
    xi3 = rao(p, inertia_matrix=md3.inertia_matrix((0, 0, 0)), hydrostatic_stiffness=restoring_stiffness(p, md3))
    l3 = internal_loads(p, xi3, md3, Cut("x", 0.0), side="+")

    hull = prismatic(rectangle(B, T, n_panels=30), L, 10)
    md = MassDistribution([SegmentMass(-L / 2, L / 2, m, 0.0, -T / 2, (B / np.sqrt(12), T / np.sqrt(12)))])
    ds, sec = strip_theory(hull, omega, beta, mass=md, return_sectional=True)
    xi = rao(ds, inertia_matrix=md.inertia_matrix((0, 0, 0)),
             hydrostatic_stiffness=strip_loads.restoring_stiffness(hull, md))
    l2 = strip_loads.internal_loads(hull, sec, xi, md, ("x", 0.0), side="+")
    assert l2.dims == l3.dims and list(l2["load"].values) == list(l3["load"].values)
    # paper D Fig. 5: pitch RAO, strip vs 3D in head seas; the pitch end-effect bound of the issue (26 %),
    # measured 1.8 % of the peak at kL <= 4
    p2 = np.abs(xi.sel(radiating_dof="Pitch", wave_direction=np.pi)).values
    p3 = np.abs(xi3.sel(radiating_dof="Pitch", wave_direction=np.pi)).values
    assert np.abs(p2 - p3).max() <= 0.26 * p3.max()
    # same names, axes and signs: compare the transfer functions component by component, relative to each
    # component's peak over the range (kL = 2 and 4).  The vertical bending moment in head seas is driven
    # like heave, whose strip-theory end effect the issue bounds at 6 % (+ ~3 % for the 2 m 3D mesh): 10 %;
    # the other loads involve the pitch and yaw end effects, bounded at 26 % by the issue.  Measured: My 4 %,
    # Mx 4 %, Fz 11 % (head) and 16 % (oblique), Fy and Mz 24 % (oblique, at kL = 4).  (At kL = 6.6,
    # omega = 0.9, My differs by 23 % head and 28 % oblique; not asserted.)
    tolerance = {"My": 0.10, "Mz": 0.26, "Mx": 0.26, "Fz": 0.26, "Fy": 0.26}
    my_peak = np.abs(l3.sel(load="My")).max().item()
    for j, heading in enumerate(beta):
        for name in ("Fz", "My", "Fy", "Mz", "Mx"):
            a, b = l2.sel(load=name).values[:, j], l3.sel(load=name).values[:, j]
            peak = np.abs(b).max()
            if peak < 1e-6 * my_peak:  # horizontal loads in head seas: zero in both (round-off)
                assert np.abs(a).max() <= 1e-6 * my_peak, (name, heading)
                continue
            assert np.abs(np.abs(a) - np.abs(b)).max() <= tolerance[name] * peak, (name, heading)


# ------------------------------------------------------------------ bad input
def test_bad_input(box):
    hull, ds, sec, md = box
    xi = arbitrary_motion(ds)
    with pytest.raises(ValueError, match="transverse"):
        strip_loads.internal_loads(hull, sec, xi, md, ("y", 0.0))
    with pytest.raises(ValueError, match="side"):
        strip_loads.internal_loads(hull, sec, xi, md, ("x", 0.0), side="left")
    with pytest.raises(ValueError, match="not computed for this hull"):
        strip_loads.internal_loads(prismatic(rectangle(B, T), L, 4), sec, xi, md, ("x", 0.0))
    with pytest.raises(ValueError, match="MassDistribution"):
        strip_loads.internal_loads(hull, sec, xi, None, ("x", 0.0))
    with pytest.raises(ValueError, match="return_sectional"):
        strip_loads.internal_loads(hull, ds, xi, md, 0.0)  # the 6-dof dataset instead of the sectional one
    np.testing.assert_array_equal(strip_loads.internal_loads(hull, sec, xi, md, 5.0).values,
                                  strip_loads.internal_loads(hull, sec, xi, md, ("x", 5.0)).values)
    with pytest.raises(ValueError, match="moment_point"):
        strip_loads.internal_loads(hull, sec, xi, md, ("x", 0.0), moment_point=(0.0, 1.0))


# ------------------------------------------------------------------ centreline (y = 0) loads of twin hulls
def twin_mass(hull, z_g=-1.0):
    """Each pontoon's displacement as a uniform segment along its own centreline (the halves are separable)."""
    segs = []
    for s in hull.strips:
        for h in s.section.hulls:
            poly = h.wetted_polygon
            a = 0.5 * abs(np.sum(poly[:-1, 0] * poly[1:, 1] - poly[1:, 0] * poly[:-1, 1]))
            segs.append(SegmentMass(s.x_start, s.x_end, RHO * a * s.length, float(np.mean(poly[:-1, 0])), z_g,
                                    (1.0, 0.5)))
    return MassDistribution(segs)


@pytest.fixture(scope="module")
def twin_centreline():
    hull = prismatic(multi_hull(rectangle(4.0, 2.0, n_panels=16), [-6.0, 6.0]), 30.0, 3)
    md = twin_mass(hull)
    ds, sec = strip_theory(hull, [0.5, 0.9, 1.3], [0.0, 2.5, np.pi / 2], reference_point=CENTRE, mass=md,
                           return_sectional=True)
    xi = rao(ds, inertia_matrix=md.inertia_matrix(CENTRE),
             hydrostatic_stiffness=strip_loads.restoring_stiffness(hull, md, CENTRE))
    return hull, ds, sec, md, xi


@pytest.mark.parametrize("split", strip_loads.DIFFRACTION_SPLITS)
def test_centreline_halves_balance_for_every_diffraction_split(twin_centreline, split):
    """Every split shares the same section total, so with the RAOs the two halves' loads cancel (Newton's third
    law through the deck): round-off of the 6x6 solve relative to the load scale."""
    hull, ds, sec, md, xi = twin_centreline
    point = (0.0, 0.0, 5.0)
    plus = strip_loads.centreline_loads(hull, sec, xi, md, side="+", moment_point=point, diffraction=split)
    minus = strip_loads.centreline_loads(hull, sec, xi, md, side="-", moment_point=point, diffraction=split)
    scale = np.abs(plus).max("omega").max("wave_direction")
    assert np.all(np.abs(plus + minus).max(("omega", "wave_direction")) <= 1e-8 * scale.max())


def test_centreline_head_seas_symmetry(twin_centreline):
    """Head seas on a symmetric twin: the halves are mirror images, so F1, F3, F5 (Fx, Fz, My) vanish."""
    hull, ds, sec, md, xi = twin_centreline
    loads = strip_loads.centreline_loads(hull, sec, xi, md, moment_point=(0.0, 0.0, 5.0)).sel(wave_direction=0.0)
    split = np.abs(loads.sel(load=["Fy", "Mx"])).max().item()
    assert np.abs(loads.sel(load=["Fx", "Fz", "My"])).max().item() < 1e-9 * split


def test_centreline_diffraction_splits_differ_where_papers_say():
    """Beam seas: the exact split (each hull's own potentials) against paper B's two assumptions.  Their split
    forces differ (paper B Figs. 13-21); the exact one equals the direct per-hull pressure of the 2D problem
    (seaload.sections.split, independent code, 1e-3 of the peak at 48 panels per hull by its own test)."""
    from seaload.sections.split import SPLITS, diffraction_split
    from seaload.strip.sectional import sectional_coefficients

    twin = multi_hull(rectangle(10.0, 6.0, n_panels=48), [-20.0, 20.0])
    hull = prismatic(twin, 40.0, 1)
    sec = sectional_coefficients(hull, [0.8], [np.pi / 2])
    r = diffraction_split(twin, 0.8)
    port = [h for h in range(2) if np.all(twin.hulls[h].wetted_polygon[:, 0] > 0)][0]
    exact = sec.hull_diffraction_force.isel(section=0, omega=0, wave_direction=0, hull=port).values
    direct = r["direct_diffraction_force_per_hull"][0]
    # same panels, Haskind (Gauss-integrated) vs direct: the first-order discretisation difference, 2e-3 measured
    np.testing.assert_allclose(exact, direct, rtol=0, atol=5e-3 * np.abs(direct).max())
    np.testing.assert_allclose(exact, r["diffraction_force_per_hull"][SPLITS.index("one_pontoon"), 0],
                               rtol=0, atol=1e-6 * np.abs(direct).max())  # same potentials, two codes
    integrand = sum(sec[f"hull_diffraction_force{p}"] for p in ("_even", "_odd")).isel(
        section=0, omega=0, wave_direction=0, hull=port).values
    assert abs(integrand[0] - exact[0]) > 0.05 * abs(exact[0])  # assumption (b) is not the exact split force


def test_centreline_split_force_long_waves_against_paper_B_eq_11():
    """Submerged twin cylinders (r = 1 m, s = 8 m, p = 40 m), beam seas, kp/2 = 0.8: the centreline split force
    F2 = rho Cm Delta omega^2 a exp(-ks) sin(kp/2) (B eq. 11, Cm = 2, Delta per unit length x L).  The mass is
    the displacement, so the even part only accelerates the structure and F2 is the odd hydrodynamic force;
    eq. 11's neglect of the free surface and the other cylinder is 1.5-2.3 % (tests/test_sections_split.py);
    end effects of the 3-strip 60 m hull are absent in strip theory: 4 % tolerance."""
    from seaload.sections import submerged_circle

    radius, s, p, length = 1.0, 8.0, 40.0, 60.0
    hull = prismatic(multi_hull(submerged_circle(radius, s, n_panels=64), [-p / 2, p / 2]), length, 3, submerged=True)
    segs = [SegmentMass(-length / 2, length / 2, RHO * np.pi * radius**2 * length, y, -s, (0.5, 0.5))
            for y in (-p / 2, p / 2)]
    md = MassDistribution(segs)
    k = 2 * 0.8 / p
    omega = np.sqrt(G * k)
    ds, sec = strip_theory(hull, [omega], [np.pi / 2], reference_point=(0.0, 0.0, -s), mass=md,
                           return_sectional=True)
    xi = rao(ds, inertia_matrix=md.inertia_matrix((0.0, 0.0, -s)),
             hydrostatic_stiffness=strip_loads.restoring_stiffness(hull, md, (0.0, 0.0, -s)))
    f2 = strip_loads.centreline_loads(hull, sec, xi, md).sel(load="Fy").values.ravel()[0]
    q2 = RHO * 2.0 * np.pi * radius**2 * length * omega**2 * np.exp(-k * s) * np.sin(0.8)
    assert abs(f2) == pytest.approx(q2, rel=0.04), abs(f2) / q2


def test_centreline_bad_input(box, twin_centreline):
    hull, ds, sec, md = box
    with pytest.raises(ValueError, match="twin-hull"):
        strip_loads.centreline_loads(hull, sec, ds.excitation_force.isel(influenced_dof=0), md)
    hull, ds, sec, md, xi = twin_centreline
    with pytest.raises(ValueError, match="diffraction must be one of"):
        strip_loads.centreline_loads(hull, sec, xi, md, diffraction="odd")
