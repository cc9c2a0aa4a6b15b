"""Tests of seaload.structures: one geometry for the 3D, strip and Morison models of papers B and C.

Oracles: Capytaine's mesh volume and hydrostatic stiffness of the built bodies (independent
integrals over the panels) against the closed-form geometry; the strip hull's section areas; the
Morison discretisation; the tabulated data of C-T1/C-T3 where the geometry reproduces them.
"""

import capytaine as cpt
import numpy as np
import pytest
from capytaine.bem.airy_waves import froude_krylov_force

from seaload.bem3d.meshes import n_panels
from seaload.constants import RIGID_BODY_DOFS
from seaload.morison import discretise, morison_model
from seaload.motions import rao
from seaload.structures import (
    STRUCTURE_DATA,
    STRUCTURES,
    heading_to_wave_direction,
    motion_sign,
    structure,
    table_rows,
    wave_direction_to_heading,
)

RHO, G = 1000.0, 9.81
PANEL = 4.0   # m: coarse meshes, built in ~1-3 s each (no BEM solve here)


def _polygon_deficit(n):
    """Relative area lost by a regular n-gon inscribed in its circle."""
    return 1.0 - n / (2 * np.pi) * np.sin(2 * np.pi / n)


def _circle_sides(s, h):
    """Sides of the meshed circles: the semi's O-grid (4 x panels per pontoon beam), the SWATH hull ring."""
    if hasattr(s, "pontoon_beam"):
        return 4 * n_panels(s.pontoon_beam, h, even=True)
    r = s.hull_diameter / 2
    phs = np.arcsin(s.strut_thickness / s.hull_diameter)
    return n_panels(r * (2 * np.pi - 2 * phs), h, minimum=4, even=True) + 1


def _circular_parts(s):
    """(volume, |V z| , heave, roll, pitch contributions) of the parts meshed as polygons (columns, hulls, braces)."""
    if hasattr(s, "pontoon_beam"):
        wet = max(s.draft - s.pontoon_height, 0.0)
        cols = [(np.pi * d * d / 4, x, y) for x, y, d in s.columns] if wet > 0 else []
        v = sum(a * wet for a, _, _ in cols) + sum(np.pi * d * d / 4 * np.linalg.norm(p2 - p1)
                                                   for p1, p2, d in s._wet_bracings())
        vz = sum(a * wet * wet / 2 for a, _, _ in cols) + sum(
            np.pi * d * d / 4 * np.linalg.norm(p2 - p1) * abs(p1[2]) for p1, p2, d in s._wet_bracings())
        heave = sum(a for a, _, _ in cols)
        roll = sum(a * (y * y + np.sqrt(4 * a / np.pi) ** 2 / 16) for a, _, y in cols)
        pitch = sum(a * (x * x + np.sqrt(4 * a / np.pi) ** 2 / 16) for a, x, _ in cols)
        return v, vz, heave, roll, pitch
    r = s.hull_diameter / 2
    v = 2 * np.pi * r * r * s.hull_length
    return v, v * abs(s.hull_axis_z), 0.0, 0.0, 0.0


@pytest.fixture(scope="module", params=STRUCTURES)
def built(request):
    s = structure(request.param)
    return s, s.body(panel_size=PANEL, lid=False)   # no lid: not needed for hydrostatics


def test_body_volume_is_the_declared_displacement(built):
    s, body = built
    mesh = body.mesh.merged() if hasattr(body.mesh, "merged") else body.mesh
    vol = float(np.sum(mesh.faces_centers[:, 2] * mesh.faces_normals[:, 2] * mesh.faces_areas))
    v_circ = _circular_parts(s)[0]
    # mesh accuracy: boxes are exact; each circle is an inscribed polygon of n sides, which loses
    # delta(n) of its area when regular and up to ~1.6 delta(n) with the O-grid's unequal angles
    bound = 2.0 * _polygon_deficit(_circle_sides(s, PANEL)) * v_circ + 1e-9 * s.displaced_volume()
    assert abs(vol - s.displaced_volume()) <= bound
    assert vol <= s.displaced_volume() * (1 + 1e-9)          # inscribed polygons only lose volume


def test_body_hydrostatics_match_the_waterplane(built):
    s, body = built
    c3d = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    cwp = s.hydrostatic_stiffness()
    v_circ, vz, heave, roll, pitch = _circular_parts(s)
    delta = _polygon_deficit(_circle_sides(s, PANEL))
    area = s.waterplane()[0]
    # mesh accuracy: (i) each polygon-approximated part shifts a term by at most ~2 x 1.6 delta(n)
    # of its own contribution (areas lose delta, second moments up to 2 delta); (ii) Capytaine
    # integrates the waterplane moments with face-centre values, low by sum A_f w_f^2 / 12
    # <= A_wp h^2 / 12 for panels of width w_f <= h (boxes are otherwise exact)
    for dof, contrib, quad in (("Heave", heave, 0.0), ("Roll", roll + vz, area * PANEL**2 / 12),
                               ("Pitch", pitch + vz, area * PANEL**2 / 12)):
        a = float(c3d.sel(influenced_dof=dof, radiating_dof=dof))
        b = float(cwp.sel(influenced_dof=dof, radiating_dof=dof))
        assert abs(a - b) <= RHO * G * (3.5 * delta * contrib + quad) + 1e-6 * abs(b), (dof, a, b)


def test_morison_froude_krylov_matches_capytaine_in_transit(built):
    # transit draughts: box pontoons at the surface, meshed exactly (operational meshes at this
    # coarse panel size lose up to 8 % of the pitch moment in Capytaine's one-point panel
    # quadrature, checked at 1 m panels to agree within 1 % for the MSV: not a default test)
    s, body = built
    if getattr(s, "pontoons_submerged", True):
        pytest.skip("operational/survival draught or SWATH: Capytaine mesh too coarse at 3 m panels")
    omega, beta = 0.4, 0.7
    f = froude_krylov_force(cpt.DiffractionProblem(body=body, omega=omega, wave_direction=beta))
    ref = np.array([f[d] for d in RIGID_BODY_DOFS])
    got = morison_model(s.morison_elements(), [omega], [beta]).Froude_Krylov_force.isel(omega=0, wave_direction=0)
    # 2 %: kinematics at the pontoon axes over a submerged height k T < 0.12, lid and end-face
    # pressures with their linear variation (measured: below 0.5 % of the largest component)
    np.testing.assert_allclose(got.values, ref, atol=0.02 * np.abs(ref).max())


@pytest.mark.slow
@pytest.mark.parametrize("name", ["msv_survival", "gva4000_operational"])
def test_morison_froude_krylov_matches_fine_capytaine_meshes(name):
    # operational draughts with 1 m panels (~15 s each): measured 2.6 % (MSV, pitch) and 0.5 %
    # (GVA 4000) of the largest component at lambda = 685 m; 4 %: Morison's centre kinematics
    # (with first-order moment corrections) leave O((k D)^2) errors, and the Capytaine meshes
    # still move the moments by ~1 % between 1.5 m and 1 m panels
    s = structure(name)
    body = s.body(panel_size=1.0, lid=False)
    omega, beta = 0.3, 0.7
    f = froude_krylov_force(cpt.DiffractionProblem(body=body, omega=omega, wave_direction=beta))
    ref = np.array([f[d] for d in RIGID_BODY_DOFS])
    got = morison_model(s.morison_elements(), [omega], [beta]).Froude_Krylov_force.isel(omega=0, wave_direction=0)
    np.testing.assert_allclose(got.values, ref, atol=0.04 * np.abs(ref).max())


@pytest.mark.parametrize("name", STRUCTURES)
def test_morison_raos_reach_the_long_wave_limits(name):
    # lambda = 2.5 km: a free-floating body follows the wave -- surge, sway, heave amplitudes -> 1
    # and pitch, roll -> the wave slope k (paper B B-F5..F12, paper C C-F3..F5).  This needs the
    # Morison FK, added mass, junction corrections and the element hydrostatics to be consistent.
    s = structure(name)
    md = s.mass_distribution()
    omega = 0.005
    k = omega**2 / G
    ds = morison_model(s.morison_elements(), [omega], [np.pi, np.pi / 2], mass_model=s.mass_model())
    xi = np.abs(rao(ds, inertia_matrix=md.inertia_matrix()).isel(omega=0))
    head, beam = xi.isel(wave_direction=0), xi.isel(wave_direction=1)
    got = [head.sel(radiating_dof="Surge"), head.sel(radiating_dof="Heave"), head.sel(radiating_dof="Pitch") / k,
           beam.sel(radiating_dof="Sway"), beam.sel(radiating_dof="Heave"), beam.sel(radiating_dof="Roll") / k]
    # 0.5 %: the first corrections are O(k D) ~ 1e-4 and, for roll and pitch, O(omega^2 / omega_n^2)
    # with the long natural periods of the small-GM columns (~1e-3 for GVA 4000)
    np.testing.assert_allclose(np.array(got, float), 1.0, rtol=5e-3)


def test_msv_survival_morison_added_mass_matches_paper_b_table_2():
    # B-T2, "Morison's formula" column, lambda/L = 1.23: A22, A33 on rho V and A55 on rho V L^2
    # (normalisation not printed [AMB]).  These three are independent of the vessel's scale; the
    # fourth, A44 = 0.144, was used to fix the illegible draught (data table) and is not tested.
    s = structure("msv_survival")
    omega = np.sqrt(2 * np.pi * G / (1.23 * 89.0))
    a = morison_model(s.morison_elements(), [omega], [np.pi / 2]).added_mass.isel(omega=0)
    rho_v = RHO * s.displaced_volume()
    got = [float(a.sel(influenced_dof=d, radiating_dof=d)) / rho_v for d in ("Sway", "Heave")]
    got.append(float(a.sel(influenced_dof="Pitch", radiating_dof="Pitch")) / (rho_v * 89.0**2))
    # 5 %: assumed columns (6 x 9 m) and box pontoons for the MSV's unknown details; DnV's 1977
    # coefficients may differ from DNV-RP-C205's by a few % (measured: 1.4 %, 2.2 %, 1.6 %)
    np.testing.assert_allclose(got, [0.86, 1.59, 0.132], rtol=0.05)


def test_declared_displacement_is_the_morison_volume():
    for name in STRUCTURES:
        s = structure(name)
        table = discretise(s.morison_elements())
        np.testing.assert_allclose(table.displaced_volume(), s.displaced_volume(), rtol=1e-12)
        # 1 mm: exact for the semis; the SWATH strut element replaces the circular segment under the
        # strut (0.7 m^2) by a slab of the same area, shifting its centroid by centimetres (x 0.7 / 218)
        np.testing.assert_allclose(table.center_of_buoyancy(), s.center_of_buoyancy(), atol=1e-3)


def test_morison_model_hydrostatics_match_the_closed_form():
    for name in STRUCTURES:
        s = structure(name)
        ds = morison_model(s.morison_elements(), [0.3], [0.0], mass_model=s.mass_model())
        # round-off for the semis; the SWATH's 0.1 mm shift of z_B (above) is 1e-5 of C_44 there
        np.testing.assert_allclose(ds.hydrostatic_stiffness.values, s.hydrostatic_stiffness().values,
                                   atol=(5e-5 if name == "swath" else 1e-9) * np.abs(ds.hydrostatic_stiffness.values).max())


@pytest.mark.parametrize("name", STRUCTURES)
def test_strip_hull_volume_is_the_pontoon_volume(name):
    s = structure(name)
    hull = s.strip_hull(8)
    if hasattr(s, "pontoon_beam"):
        pontoons = 2 * s.pontoon_length * s.pontoon_beam * min(s.pontoon_height, s.draft)
        np.testing.assert_allclose(hull.displaced_volume, pontoons, rtol=1e-12)   # rectangles: exact
        area, _, _ = hull.waterplane()
        np.testing.assert_allclose(area, 0.0 if s.pontoons_submerged else 2 * s.pontoon_length * s.pontoon_beam)
    else:
        # hulls + struts; each circle is a 48-gon (delta = 0.29 %) -> 0.6 % with margin
        np.testing.assert_allclose(hull.displaced_volume, s.displaced_volume(), rtol=6e-3)
        np.testing.assert_allclose(hull.length, s.hull_length)


def test_gva4000_draughts():
    op, tr = structure("gva4000_operational"), structure("gva4000_transit")
    assert op.pontoons_submerged and not tr.pontoons_submerged
    assert all(h.waterline is None for h in op.section().hulls)         # fully submerged pontoons
    assert all(h.waterline is not None for h in tr.section().hulls)     # surface-piercing
    assert len(op.column_elements()) == 4 and tr.column_elements() == []
    # C-T3: transit displacement 17 200 m^3 and waterplane ~2384 m^2 (OCR "238"), by construction of the
    # equivalent box length; C-T1 operational 25 320 m^3 within 0.2 % (bracing layout assumed)
    np.testing.assert_allclose(tr.displaced_volume(), 17200.0, rtol=1e-12)
    np.testing.assert_allclose(tr.waterplane()[0], 2384.0, rtol=3e-3)
    np.testing.assert_allclose(op.displaced_volume(), 25320.0, rtol=2e-3)


def test_mass_models_and_distributions_are_consistent():
    for name in STRUCTURES:
        s = structure(name)
        mm, md = s.mass_model(), s.mass_distribution()
        np.testing.assert_allclose(md.radii_of_gyration(), mm.radii_at_cog(), rtol=1e-9)
        m, g, _ = md.total()
        np.testing.assert_allclose(m, RHO * s.displaced_volume(), rtol=1e-12)
        np.testing.assert_allclose(g, mm.center_of_gravity, atol=1e-9)
        # free floating in equilibrium: G above B on one vertical; positive GM_T at every condition
        assert abs(mm.center_of_gravity[0] - s.center_of_buoyancy()[0]) < 1e-9
        c = s.hydrostatic_stiffness()
        assert float(c.sel(influenced_dof="Roll", radiating_dof="Roll")) > 0
    # C-T1 radii are about the waterline: about G (1 m below) roll is sqrt(29.3^2 - 1^2)
    np.testing.assert_allclose(structure("gva4000_operational").radii_of_gyration()[0], np.sqrt(29.3**2 - 1.0))


def test_data_table_documents_every_value():
    for name in STRUCTURES:
        rows = table_rows(name)
        assert rows and all(kind in ("source", "assumed") and note for _, _, kind, note in rows)
    assert "assumed" in STRUCTURE_DATA["msv_transit"]["draft"]


def test_heading_conversion_round_trip_and_signs():
    beta = np.array([0.0, 45.0, 90.0, 180.0, 270.0])
    for paper in ("B", "C"):
        wd = heading_to_wave_direction(beta, paper)
        np.testing.assert_allclose(wave_direction_to_heading(wd, paper), beta, atol=1e-12)
    # head seas travel aft (towards -x); paper C's beam seas beta = 90 travel to starboard (-y)
    np.testing.assert_allclose(heading_to_wave_direction(0.0, "C"), np.pi)
    np.testing.assert_allclose(heading_to_wave_direction(90.0, "C"), 1.5 * np.pi)
    # paper axes = Capytaine's turned 180 deg about z: a proper rotation (det +1) that flips x and y
    signs = [motion_sign(d, "C") for d in ("Surge", "Sway", "Heave")]
    assert signs == [-1.0, -1.0, 1.0] and np.prod(signs) == 1.0
    assert [motion_sign(d, "C") for d in ("Roll", "Pitch", "Yaw")] == signs   # axial vectors alike
    assert motion_sign("Fy", "B") == motion_sign("Sway", "B")
    with pytest.raises(ValueError, match="paper"):
        heading_to_wave_direction(0.0, "A")
    with pytest.raises(ValueError, match="unknown dof"):
        motion_sign("Heave2", "C")


def test_unknown_structure_raises():
    with pytest.raises(ValueError, match="unknown structure"):
        structure("thialf")
