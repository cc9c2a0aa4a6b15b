"""Paper D barge workflows (seaload.papers.d.barge) against independent references.

References: the paper's stated radii of gyration and the MassDistribution's
own integration of the mass; the closed-form rigid-body inertia matrix
(seaload.motions.inertia_matrix); the exact panel integration of the
hydrostatic stiffness (seaload.loads.restoring_stiffness) and the GM values
derived in CASES.md (D-F5, D-F7); the dispersion relation; long-wave limits
of a free-floating barge (heave -> 1, pitch -> wave slope, surge ->
1/tanh kd) and of the exciting heave force (f3 -> A_wp / (2a l) = 2,
CASES.md D.4).  Coarse meshes: ~15 s in all.
"""

import numpy as np
import pytest

cpt = pytest.importorskip("capytaine")

from seaload import wavenumber  # noqa: E402
from seaload.papers.d import barge as studies  # noqa: E402
from seaload.peaks import peak  # noqa: E402
from seaload.motions import inertia_matrix  # noqa: E402

RHO, G = 1000.0, 9.81


@pytest.mark.parametrize("figure", ["F5", "F7", "F12", "F16"])
def test_mass_distribution_reproduces_the_papers_mass_properties(figure):
    barge = studies.paper_d_barge(figure)
    md = studies.barge_mass_distribution(barge, RHO)
    m, cog, _ = md.total()
    assert m == pytest.approx(RHO * barge.volume, rel=1e-12)
    np.testing.assert_allclose(cog, barge.center_of_gravity, atol=1e-9)
    # the fit is exact by construction; 1e-9 m is round-off of the segment integrals
    np.testing.assert_allclose(md.radii_of_gyration(), barge.radii_of_gyration, atol=1e-9)
    # the same 6x6 matrix as the closed-form rigid-body inertia about the waterline origin (round-off)
    np.testing.assert_allclose(md.inertia_matrix((0.0, 0.0, 0.0)).values, inertia_matrix(barge.mass_model(RHO)).values,
                               rtol=1e-9, atol=1e-6 * m)


def test_mass_distribution_refuses_impossible_radii():
    with pytest.raises(ValueError, match="triangle"):
        studies.barge_mass_distribution(studies.paper_d_barge("F5", radii_of_gyration=(50.0, 10.0, 10.0)))
    with pytest.raises(ValueError, match="cannot be met"):
        studies.barge_mass_distribution(studies.paper_d_barge("F5", radii_of_gyration=(15.0, 80.0, 81.0)))


@pytest.mark.parametrize("figure, gm_t, gm_l", [("F5", 22.97, 236.3), ("F7", 21.99, 52.86)])
def test_stiffness_gives_the_derived_metacentric_heights(figure, gm_t, gm_l):
    barge = studies.paper_d_barge(figure)
    c = studies.barge_stiffness(barge, RHO, G)
    weight = RHO * G * barge.volume
    # CASES.md D-F5 / D-F7 [DER], rounded there to 4 digits
    assert float(c.sel(influenced_dof="Roll", radiating_dof="Roll")) / weight == pytest.approx(gm_t, abs=0.01)
    assert float(c.sel(influenced_dof="Pitch", radiating_dof="Pitch")) / weight == pytest.approx(gm_l, abs=0.1)
    assert float(c.sel(influenced_dof="Heave", radiating_dof="Heave")) == pytest.approx(RHO * G * barge.length * barge.beam)


def test_omega_from_ka_inverts_the_dispersion_relation():
    ka = np.linspace(0.05, 3.0, 13)
    for depth in (10.0, 121.5, np.inf):
        omega = studies.omega_from_ka(ka, 20.0, depth, G)
        # the dispersion solver's own residual is below 1e-12
        np.testing.assert_allclose(wavenumber(omega, depth, g=G) * 20.0, ka, rtol=1e-10)


def test_peak_is_exact_on_a_parabola():
    import xarray as xr

    x = np.linspace(0.0, 1.0, 11)
    da = xr.DataArray(3.0 - 4.0 * (x - 0.537) ** 2, dims="omega", coords={"omega": x})
    w, v = peak(da, "omega")
    assert w == pytest.approx(0.537, abs=1e-12) and v == pytest.approx(3.0, abs=1e-12)


@pytest.fixture(scope="module")
def f5_coarse():
    """The D-F5 barge on an 8 m mesh (deep enough: d = 121.5 m), a long and a resonant wave, head and oblique seas."""
    barge = studies.paper_d_barge("F5")
    return barge, studies.barge_responses(barge, [0.15, 0.6], [0.0, np.pi / 4], water_depth=121.5, panel_size=8.0)


def test_long_waves_free_barge_follows_the_wave(f5_coarse):
    barge, ds = f5_coarse
    long = ds.sel(solver="3d").isel(omega=0)
    xi = long.RAO.sel(wave_direction=0.0)
    k = float(long.wavenumber)
    # kL = 0.28: quasi-static following of the wave, O((kL)^2 / 10) corrections; 3 % margin
    assert abs(complex(xi.sel(radiating_dof="Heave"))) == pytest.approx(1.0, rel=0.03)
    assert abs(complex(xi.sel(radiating_dof="Pitch"))) / k == pytest.approx(1.0, rel=0.03)
    assert abs(complex(xi.sel(radiating_dof="Surge"))) * np.tanh(k * 121.5) == pytest.approx(1.0, rel=0.03)


def test_stiffness_of_the_panel_route_is_the_closed_form(f5_coarse):
    barge, ds = f5_coarse
    # flat panels: the panel integration of the hydrostatics is exact (round-off), yaw-coupling terms vanish for G over B
    np.testing.assert_allclose(ds.hydrostatic_stiffness.sel(solver="3d").values,
                               studies.barge_stiffness(barge, RHO, G).values, rtol=1e-9, atol=1e-3)


def test_head_seas_give_no_antisymmetric_midship_loads(f5_coarse):
    _, ds = f5_coarse
    loads = abs(ds.internal_load.sel(solver="3d", wave_direction=0.0))
    # mirror-symmetric mesh (Capytaine's symmetries): the antisymmetric loads are round-off
    assert float(loads.sel(load=["Fy", "Mx", "Mz"]).max()) < 1e-8 * float(loads.sel(load="My").max())
    # and in oblique seas there is torsion
    assert float(abs(ds.internal_load.sel(solver="3d", wave_direction=np.pi / 4, load="Mx")).max()) > 0


def test_long_wave_heave_force_of_the_design_chart():
    case = studies.design_chart_case(1.0, np.inf, ka=[0.01, 0.02], wave_direction=[0.0], panel_size=5.0)
    f3 = abs(case.excitation_force.sel(influenced_dof="Heave").isel(wave_direction=0)).values
    # f3 -> A_wp / (2a l) = 2 (CASES.md D.4, the half-length reading of "L"), with a correction linear in k
    # (diffraction ~ k h a33 / (rho V); measured 1.977 and 1.953): the linear extrapolation to ka = 0 is 2 up
    # to O(ka^2) (measured 2.0004); 0.2 % margin
    assert 2 * f3[0] - f3[1] == pytest.approx(2.0, rel=2e-3)
    assert set(case.dims) == {"ka", "wave_direction", "influenced_dof", "radiating_dof"}
    assert "omega" in case.coords and case.omega.dims == ("ka",)


def test_shallow_long_waves_are_not_solved():
    """k d < MIN_KD = 0.01, below the validated finite-depth Green function: no solve (NaN) or an error."""
    case = studies.design_chart_case(1.0, 1.5, ka=[0.02, 0.05], wave_direction=[0.0], panel_size=10.0)
    a33 = case.added_mass.sel(influenced_dof="Heave", radiating_dof="Heave").values
    assert np.isnan(a33[0]) and np.isfinite(a33[1])     # k d = 0.0075 and 0.019 (paper D's ka = 0.05)
    with pytest.raises(ValueError, match="k d"):
        studies.barge_responses(studies.paper_d_barge("F12"), [0.005], water_depth=10.0, panel_size=10.0)
    with pytest.raises(ValueError, match="k d"):
        studies.barge_drift(studies.paper_d_barge("F7"), [0.005], [0.0], water_depth=10.0, panel_size=10.0)


def test_drift_vanishes_in_long_waves_and_is_positive_along_short_waves():
    barge = studies.paper_d_barge("F7")
    ds = studies.barge_drift(barge, [0.2, 1.1], [np.pi / 2], water_depth=30.0, panel_size=6.0,
                             drift_methods=["far_field"])
    f = studies.drift_coefficients(ds.drift_force.sel(drift_method="far_field", wave_direction=np.pi / 2), barge)
    sway = f.sel(drift_dof="Sway").values
    # long waves (kl = 0.23 at 30 m) pass the barge: drift ~ (kl)^4, tiny against the short-wave value ~3
    assert abs(sway[0]) < 0.05
    # short waves: reflection from the long side, 0 < f2 <= 2 l / a = 3 (geometric optics, with 10 % mesh margin)
    assert 0.5 < sway[1] < 3.3


def test_strip_route_follows_long_waves_and_shares_the_layout():
    barge = studies.paper_d_barge("F5")
    try:
        ds = studies.barge_responses(barge, [0.15, 0.6], [0.0], water_depth=121.5, panel_size=10.0,
                                     methods=["3d", "strip"])
    except NotImplementedError:
        pytest.skip("strip theory (seaload.strip) not available")
    strip = ds.sel(solver="strip").isel(omega=0, wave_direction=0)
    k = float(strip.wavenumber)
    # independent method, same long-wave limits as the 3D route (3 %: O((kL)^2) at kL = 0.28)
    assert abs(complex(strip.RAO.sel(radiating_dof="Pitch"))) / k == pytest.approx(1.0, rel=0.03)
    assert abs(complex(strip.RAO.sel(radiating_dof="Heave"))) == pytest.approx(1.0, rel=0.03)
    assert np.all(np.isfinite(ds.internal_load.sel(load="My").values))


def test_methods_are_checked_and_strip_is_a_placeholder():
    barge = studies.paper_d_barge("F5")
    with pytest.raises(ValueError, match="methods"):
        studies.barge_responses(barge, [0.5], water_depth=121.5, panel_size=10.0, methods=["panel"])
    try:
        from seaload.loads import strip as _strip_loads  # noqa: F401
        from seaload.strip import strip_theory  # noqa: F401
    except ImportError:  # strip theory not written yet: the placeholder says so
        with pytest.raises(NotImplementedError, match="strip"):
            studies.barge_responses(barge, [0.5], water_depth=121.5, panel_size=10.0, methods=["strip"])


def test_design_chart_parts_at_every_heading_skip_the_components_symmetry_removes():
    """D-F10a-e: real and imaginary parts at 0, 45 and 90 deg; at 90 deg only f2, f3, f4 and at 0 deg only f1,
    f3, f5 (a doubly symmetric barge: the rest vanish), all six at 45 deg."""
    import numpy as np
    import xarray as xr

    from seaload.constants import RIGID_BODY_DOFS
    from seaload.papers.d import barge

    f = xr.DataArray(np.ones((1, 1, 3, 6), complex), dims=("length_over_half_beam", "ka", "wave_direction", "influenced_dof"),
                     coords={"length_over_half_beam": [2.0], "ka": [0.5], "wave_direction": np.radians([0.0, 45.0, 90.0]),
                             "influenced_dof": list(RIGID_BODY_DOFS)})
    charts = xr.Dataset({"excitation_force": f})
    for kind, alpha, n in (("parts", 0, 3), ("parts45", 45, 6), ("parts90", 90, 3)):
        panels = barge.design_chart_panels(charts, 2.0, kind)
        assert len(panels) == 2 * n and all(f"α = {alpha}°" in title for title, _ in panels)
    with pytest.raises(ValueError, match="parts45"):
        barge.design_chart_panels(charts, 2.0, "parts60")
