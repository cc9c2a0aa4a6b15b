"""Strip / Morison / 3D side by side on one structure (seaload.structures.compare).

Checks, each against something independent of the method's own code:
long-wave limits of the RAOs (the structure follows the wave particle: heave
and beam-sea sway -> 1, roll / pitch -> the wave slope k); the two halves'
centreline loads balance (strip and Morison to round-off; 3D exactly up to the
known residual (C_panels - C_closed) xi of using the closed-form hydrostatics
for the motions); mirror symmetry in head seas (F1, F3, F5 vanish); the
common mass and hydrostatics; paper B's eq. 11 against the Morison split
force of the bare pontoons in long waves.
"""

import warnings

import numpy as np
import pytest

from seaload.loads import restoring_stiffness
from seaload.motions import rao as solve_rao
from seaload.papers.b import semisub
from seaload.structures import compare, structure
from seaload.waves import wavenumber

G = 9.81
BEAM, HEAD = np.pi / 2, np.pi


def omega_of(lam_over_l, s):
    lam = np.asarray(lam_over_l, float) * s.reference_length
    return np.sqrt(2 * np.pi * G / lam)


@pytest.fixture(scope="module")
def msv():
    return structure("msv_survival")


@pytest.fixture(scope="module")
def loads_pair(msv):
    """Centreline loads on both halves, beam and oblique seas, every method (coarse 3D: L / 12 panels)."""
    omega = omega_of([0.8, 1.5, 3.0], msv)
    kw = dict(methods=compare.METHODS, diffraction=("exact", "even"), panel_size=msv.reference_length / 12,
              n_stations=8)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")     # Morison validity / Capytaine resolution warnings of the coarse model
        return [compare.centreline_loads(msv, omega, [BEAM, 2.2], side=side, **kw) for side in "+-"]


def test_long_wave_limits(msv):
    # lambda / L = 40: the RAOs tend to the particle motion with O(kL) corrections; at kL = 0.16 the
    # heave/sway error of a free body is of order (k d)^2 + (omega^2 A / C) ~ a few per cent: 5 % tolerance.
    omega = omega_of([40.0], msv)
    k = float(wavenumber(omega, np.inf, G)[0])
    h = msv.reference_length / 10
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = compare.motions(msv, omega, [BEAM, HEAD], panel_size=h, n_stations=8)
    # the coarse 3D mesh's polygonal columns have 10 % less waterplane than the closed-form stiffness
    # assumes, so the 3D RAO tends to 1 only with its own panel-exact stiffness (the common closed-form
    # one gives 0.87 here; the notebooks use finer meshes)
    p = compare.pressures_3d(msv, omega, [BEAM, HEAD], panel_size=h)
    own = solve_rao(ds.isel(method=compare.METHODS.index("3d")).drop_vars("method"),
                    hydrostatic_stiffness=restoring_stiffness(p, msv.mass_distribution()))
    for m in compare.METHODS:
        x = abs(own if m == "3d" else ds.RAO.sel({"method": m})).isel(omega=0)
        assert float(x.sel(wave_direction=BEAM, radiating_dof="Heave")) == pytest.approx(1.0, rel=0.05), m
        assert float(x.sel(wave_direction=HEAD, radiating_dof="Heave")) == pytest.approx(1.0, rel=0.05), m
        assert float(x.sel(wave_direction=BEAM, radiating_dof="Sway")) == pytest.approx(1.0, rel=0.05), m
        assert float(x.sel(wave_direction=HEAD, radiating_dof="Surge")) == pytest.approx(1.0, rel=0.05), m
        # rotations follow the wave slope k (rad/m) only to O(omega^2 / omega_n^2) (pitch natural period
        # ~ 40-50 s against T = 48 s here): only the order of magnitude (a factor 3) is a fair check
        assert 0.3 * k < float(x.sel(wave_direction=HEAD, radiating_dof="Pitch")) < 3 * k, m


def test_common_mass_and_hydrostatics(msv):
    ds = compare.motions(msv, omega_of([2.0], msv), [BEAM], methods=("strip", "morison"), n_stations=8)
    assert "method" not in ds.inertia_matrix.dims
    c = ds.hydrostatic_stiffness
    np.testing.assert_array_equal(c.isel(method=0), c.isel(method=1))
    assert float(ds.inertia_matrix.sel(influenced_dof="Heave", radiating_dof="Heave")) == pytest.approx(
        msv.mass_model().mass, rel=1e-12)
    # closed-form hydrostatics: heave stiffness rho g A_wp of the six columns
    awp = sum(np.pi * d * d / 4 for _, _, d in msv.columns)
    c33 = float(ds.hydrostatic_stiffness.isel(method=0).sel(influenced_dof="Heave", radiating_dof="Heave"))
    assert c33 == pytest.approx(1000.0 * G * awp, rel=1e-12)


def _scale(ld):
    """Per-component scale: max |force| for Fx..Fz, max |moment| for Mx..Mz (beam seas make F5, F6 tiny)."""
    a = abs(ld.internal_load)
    f = float(a.sel(load=["Fx", "Fy", "Fz"]).max())
    m = float(a.sel(load=["Mx", "My", "Mz"]).max())
    return np.array([f, f, f, m, m, m])


@pytest.mark.parametrize("method", ["strip_exact", "strip_even", "morison"])
def test_halves_balance(loads_pair, method):
    plus, minus = (ld.sel({"method": method}) for ld in loads_pair)
    residual = abs(plus.internal_load + minus.internal_load).max(["omega", "wave_direction"]).values
    # both halves are built from the same per-hull quantities and the same mass split: round-off only
    assert np.all(residual <= 1e-9 * _scale(plus))


def test_halves_balance_3d(msv, loads_pair):
    """3D: L+ + L- = (C_panels - C_closed) xi exactly (the motions use the closed-form stiffness)."""
    plus, minus = (ld.sel({"method": "3d"}) for ld in loads_pair)
    p = compare.pressures_3d(msv, plus.omega.values, plus.wave_direction.values,
                             panel_size=msv.reference_length / 12)
    c_panel = restoring_stiffness(p, msv.mass_distribution()).values
    c_closed = msv.hydrostatic_stiffness().values
    xi = plus.RAO.transpose("omega", "wave_direction", "radiating_dof").values
    expected = np.einsum("ij,wbj->wbi", c_panel - c_closed, xi)
    total = (plus.internal_load + minus.internal_load).transpose("omega", "wave_direction", "load").values
    # the identity is algebraic (same pressures, same RAO): round-off relative to each component's scale
    assert np.all(np.abs(total - expected).max(axis=(0, 1)) <= 1e-8 * _scale(plus))


def test_head_seas_mirror_symmetry(msv):
    # head seas on a structure symmetric in y: the halves are mirror images, so F1, F3, F5 (the components
    # even under the reflection) must equal their own negatives by the balance; checked per method, with
    # the 3D method's own (panel-exact) hydrostatics so that its halves balance exactly
    omega = omega_of([0.8, 1.5, 3.0], msv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ld = compare.centreline_loads(msv, omega, [HEAD], diffraction=("exact", "integrand", "even"),
                                      panel_size=msv.reference_length / 12, n_stations=8, hydrostatics="own")
    scale = _scale(ld)
    a = abs(ld.internal_load).max(["omega", "wave_direction"])
    for method in ld.method.values:
        row = a.sel({"method": method}).values
        # 3D: the mesh is mirror symmetric to 1e-7 m (make_body's symmetry detection), so 1e-6 of the scale
        assert np.all(row[[0, 2, 4]] <= 1e-6 * scale[[0, 2, 4]]), method
        if method != "morison":
            # and the split force is not trivially zero (Morison: no transverse flow in head seas, Fy = 0)
            assert row[1] > 1e-3 * scale[1], method


def test_split_force_eq11_matches_morison_on_bare_hulls():
    # paper B eq. 11 is the Morison inertia force of one hull in the beam-sea flow minus the hull's share
    # of the rigid-body inertia when the twin hulls sway with the mean of the flow at the two hulls: build
    # exactly that (bare SWATH hulls, C_m = 2, mass rho V per hull on its axis, sway = mean incident particle
    # displacement, no waterplane) and compare the Morison centreline Fy with eq. 11
    import xarray as xr

    from seaload.loads import Cut
    from seaload.motions import MassDistribution, SegmentMass
    from seaload.morison import sectional_loads
    from seaload.waves import airy_waves_velocity

    s = structure("swath")
    omega = omega_of([0.8, 2.0, 10.0], s)
    hulls = s.hull_elements()
    vol = np.pi * s.hull_diameter**2 / 4 * s.hull_length
    zc = s.hull_axis_z
    md = MassDistribution([SegmentMass(-s.hull_length / 2, s.hull_length / 2, 1000.0 * vol, y=y, z=zc,
                                       section_radii=(0.0, 0.0)) for y in (-s.half_spacing, s.half_spacing)])
    v = np.mean([airy_waves_velocity(0.0, y, zc, omega, BEAM)[..., 1] for y in (-s.half_spacing, s.half_spacing)],
                axis=0)
    xi = np.zeros((len(omega), 1, 6), complex)
    xi[:, 0, 1] = v / (-1j * omega)
    rao = xr.DataArray(xi, dims=("omega", "wave_direction", "radiating_dof"),
                       coords={"omega": omega, "wave_direction": [BEAM],
                               "radiating_dof": ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]})
    fy = abs(sectional_loads(hulls, rao, md, cut=Cut("y", 0.0), side="+").internal_load.sel(load="Fy"))
    q = compare.split_force_eq11(s, omega)
    # the Morison model integrates the phase e^{iky} exactly at the hull axes, as eq. 11 does; only the
    # segment quadrature along x (uniform flow in beam seas: exact) remains: round-off
    np.testing.assert_allclose(fy.isel(wave_direction=0).values, np.abs(q), rtol=1e-9)


def test_split_force_eq11_transit_uses_the_wetted_pontoon():
    # transit: the pontoons pierce the surface; eq. 11 then takes the wetted box L x b x d centred at d / 2
    from seaload.morison import split_force_simplified

    s = structure("msv_transit")
    omega = omega_of([2.0, 8.0], s)
    by_hand = split_force_simplified(omega, 89.0 * 13.2 * 8.0, 4.0, 3.96 * 13.2)
    np.testing.assert_allclose(compare.split_force_eq11(s, omega), by_hand, rtol=1e-12)


def test_peak_wavelength_ratio_is_exact_for_a_parabola_in_log_lambda():
    import xarray as xr

    r = np.geomspace(0.25, 8.0, 9)
    y = 1.0 - (np.log(r) - np.log(0.6)) ** 2
    curve = xr.DataArray(y, dims="omega", coords={"wavelength_over_L": ("omega", r)})
    assert compare.peak_wavelength_ratio(curve) == pytest.approx(0.6, rel=1e-12)
    # window: the largest value inside [1, 8] is at its lower end (no interior maximum): the grid value
    assert compare.peak_wavelength_ratio(curve, 1.0, 8.0) == pytest.approx(r[r >= 1.0][0], rel=1e-12)


def test_added_mass_table_normalisation(msv):
    # B-T2's reading: A22, A33 / (rho V), A44, A55 / (rho V L^2), at the grid point lambda / L = 1.23 only
    omega = omega_of([1.23, 3.0], msv)
    ds = compare.motions(msv, omega, [BEAM], methods=("morison",))
    t = semisub.added_mass_table(msv, ds)
    rv = 1000.0 * msv.displaced_volume()
    a = ds.added_mass.isel(method=0, omega=0)
    a33 = float(a.sel(influenced_dof="Heave", radiating_dof="Heave"))
    a44 = float(a.sel(influenced_dof="Roll", radiating_dof="Roll"))
    assert float(t.isel(method=0).sel(coefficient="A33")) == pytest.approx(a33 / rv, rel=1e-12)
    assert float(t.isel(method=0).sel(coefficient="A44")) == pytest.approx(a44 / (rv * 89.0**2), rel=1e-12)
    with pytest.raises(ValueError, match="not on the frequency grid"):
        semisub.added_mass_table(msv, ds, 1.5)
    assert float(semisub.paper_b_t2_table().sel({"method": "3d", "coefficient": "A33"})) == 2.06


def test_morison_drag_linearisation_damps_the_motions(msv):
    # with a wave height the Morison drag is linearised on the relative velocity (one iteration per direction):
    # it adds damping (B = 1/2 rho C_d a u* >= 0) and excitation, never removing the inertia-only result's
    # added mass (drag does not change A)
    omega = omega_of([1.5, 3.0], msv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plain = compare.motions(msv, omega, [BEAM, HEAD], methods=("morison",))
        drag = compare.motions(msv, omega, [BEAM, HEAD], methods=("morison",), wave_height=10.0)
    np.testing.assert_allclose(drag.added_mass, plain.added_mass, rtol=1e-12)
    b_plain = plain.radiation_damping.sel(influenced_dof="Sway", radiating_dof="Sway")
    b_drag = drag.radiation_damping.sel(influenced_dof="Sway", radiating_dof="Sway")
    assert np.all(b_drag.values > b_plain.values)
    assert drag.RAO.sizes["wave_direction"] == 2


def test_paper_b_panels_refuses_unknown_figure_set():
    with pytest.raises(ValueError, match="motions' or 'loads'"):
        semisub.paper_b_panels({}, "drift")
