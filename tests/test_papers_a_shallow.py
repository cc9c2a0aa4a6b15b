"""seaload.papers.a.shallow: paper A case workflows (Figs. 1-4), checked against independent references.

References (none produced by the workflow under test): closed-form geometry of the
plans (areas, the uniform-plate radii of gyration stated in PAPER_A), the mirror
symmetry of the barges (the heading-convention claim), long-wave limits of the
RAOs (heave -> 1, roll and pitch -> k zeta, eq. 18 surge -> 1), Capytaine's own
panel counts, and hand-made arrays for the accuracy metric.  Everything runs in
a few seconds on coarse meshes.
"""

import numpy as np
import pytest
import xarray as xr

from seaload.bem3d import box_barge
from seaload.shallow import shallow_draft_3d, shallow_draft_rao
from seaload.io import stack_cases
from seaload.papers.a import shallow as sd
from seaload.progress import TIMING_ATTR, without_timings

G = 9.81


def test_paper_a_heading_conversion():
    # paper A: beta from the bow to the direction of travel, 180 deg head seas; Capytaine: the same angle in rad
    assert np.allclose(sd.wave_direction_from_paper_a([90.0, 120.0, 180.0]), [np.pi / 2, 2 * np.pi / 3, np.pi],
                       rtol=0, atol=1e-15)


def test_heading_reading_does_not_change_barge_amplitudes():
    # The docstring's claim: for the doubly symmetric A-F4 barge |RAO| is the same at beta, -beta and
    # 180 deg - beta, so either reading of paper A's convention gives the same curves.  Mirror images of the
    # structured S_0 grid are exact, so round-off only (1e-9 of the largest response).
    case = sd.paper_a_case("F4")
    beta = sd.wave_direction_from_paper_a([120.0, -120.0, 60.0])
    ds = shallow_draft_3d(case.plan, case.draft, [4.0], beta, panel_size=0.375, mass_model=case.mass_model)
    x = np.abs(shallow_draft_rao(ds).sel(radiating_dof=["Surge", "Heave", "Roll", "Pitch"]).values[0])
    assert np.allclose(x[1], x[0], rtol=0, atol=1e-9 * x.max())
    assert np.allclose(x[2], x[0], rtol=0, atol=1e-9 * x.max())


def test_paper_a_cases_geometry():
    f3 = sd.paper_a_case("F3")
    side = 124.6
    # equilateral triangle of side 124.6 m (L = side sqrt(3)/2 = 107.9 ~ 108 m): area sqrt(3)/4 side^2 to 0.1 %
    assert f3.plan.area == pytest.approx(np.sqrt(3) / 4 * side**2, rel=1e-3)
    # the stated rule for the assumed radii: uniform plate, k_xx^2 = Ixx / A (= side^2 / 24), k_zz^2 = (Ixx + Iyy) / A
    m = f3.plan.moments()
    kxx, kyy, kzz = f3.mass_model.radii_of_gyration
    assert kxx == pytest.approx(np.sqrt(m["Ixx"] / m["area"]), rel=2e-3)   # L = 108 is not exactly side sqrt(3)/2
    assert kyy == pytest.approx(np.sqrt(m["Iyy"] / m["area"]), rel=2e-3)
    assert kzz == pytest.approx(np.sqrt((m["Ixx"] + m["Iyy"]) / m["area"]), rel=2e-3)
    # free floating: mass = rho V
    assert f3.mass_model.mass == pytest.approx(1000.0 * m["area"] * 3.05, rel=1e-12)
    f2 = sd.paper_a_case("F2")
    assert f2.plan.area == pytest.approx(2 * 2.0 * 0.4, rel=1e-12) and f2.beam == pytest.approx(1.6)
    f4 = sd.paper_a_case("F4")
    assert (f4.length, f4.beam, f4.draft) == (3.0, 0.75, 0.0159) and f4.strip
    with pytest.raises(ValueError, match="figure"):
        sd.paper_a_case("F5")


@pytest.fixture(scope="module")
def f1_long_waves():
    """A-F1 barge at two long-wave frequencies, head and beam seas, coarse meshes (about 1 s)."""
    case = sd.paper_a_case("F1")
    omega = np.array([0.6, 0.4])         # lambda / L = 71 and 160
    return case, sd.compare_methods(case, omega, sd.wave_direction_from_paper_a([180.0, 90.0]),
                                    full_panel_size=0.4, shallow_panel_size=0.2, strip_panels=20)


def test_compare_methods_layout_and_cost(f1_long_waves):
    case, ds = f1_long_waves
    assert list(ds.method.values) == list(sd.METHODS)
    assert ds.RAO.dims == ("method", "omega", "wave_direction", "radiating_dof")
    assert np.all(np.diff(ds.omega.values) > 0)                            # sorted as Capytaine's datasets
    body = box_barge(2.4, 0.8, 0.105, panel_size=0.4)
    # unknowns: Capytaine's hull + lid panels, the 12 x 4 grid of 0.2 m plate panels, the strip's 20 panels
    assert list(ds.unknowns.values) == [body.mesh.nb_faces + body.lid_mesh.nb_faces, 12 * 4, 20]
    for m in sd.METHODS:
        assert ds.attrs[f"{TIMING_ATTR}_{m.replace(' ', '_')}"] >= 0
    clean = without_timings(ds)
    assert not any(k.startswith(TIMING_ATTR) for k in clean.attrs) and "parameters" in clean.attrs
    assert np.allclose(ds.wavelength_over_length * case.length, 2 * np.pi * G / ds.omega**2, rtol=1e-12)


def test_compare_methods_long_wave_limits(f1_long_waves):
    # every method follows the wave in long waves: heave -> 1, pitch (head) and roll (beam) -> k zeta,
    # surge (eq. 18 and full 3D) -> 1.  Corrections O(k L) ~ 1-2 % at lambda/L >= 70; 3 % allows them.
    _, ds = f1_long_waves
    head, beam = sd.wave_direction_from_paper_a([180.0, 90.0])
    for dof, beta, q in (("Heave", head, "amplitude"), ("Surge", head, "amplitude"),
                         ("Pitch", head, "over_wave_slope"), ("Roll", beam, "over_wave_slope")):
        x = sd.response(ds, dof, beta, q)
        assert np.allclose(x.values, 1.0, rtol=0.03), (dof, x.values)


def test_response_units(f1_long_waves):
    _, ds = f1_long_waves
    head = np.pi
    rad = sd.response(ds, "Pitch", head)
    assert np.allclose(sd.response(ds, "Pitch", head, "deg_per_mm"), rad * 180 / np.pi / 1000, rtol=1e-14)
    assert sd.response(ds, "Pitch", head, "deg_per_mm").attrs["units"] == "deg/mm"
    assert sd.response(ds, "Heave", head).attrs["units"] == "m/m"
    with pytest.raises(KeyError):
        sd.response(ds, "Heave", 0.0)      # not a heading of the dataset (pi and pi/2): no silent nearest pick
    with pytest.raises(ValueError, match="quantity"):
        sd.response(ds, "Pitch", head, "dB")
    with pytest.raises(ValueError, match="rotations"):
        sd.response(ds, "Heave", head, "over_wave_slope")


def test_accuracy_metric():
    # hand-made curves: max |x - x_ref| = 0.3 against a reference peaking at 2.0 -> 15 %
    da = xr.DataArray([[1.0, 2.0, 0.5], [1.1, 1.7, 0.5]], dims=("method", "omega"),
                      coords={"method": ["3D", "shallow 3D"], "omega": [1.0, 2.0, 3.0]})
    acc = sd.accuracy(da)
    assert float(acc.sel({"method": "3D"})) == 0.0
    assert float(acc.sel({"method": "shallow 3D"})) == pytest.approx(0.15, rel=1e-12)


def test_strip_needs_a_barge():
    with pytest.raises(ValueError, match="rectangular barge"):
        sd.compare_methods(sd.paper_a_case("F3"), [0.5], [np.pi], full_panel_size=30.0, shallow_panel_size=30.0,
                           strip_panels=10)


def test_stack_cases_drops_timings(f1_long_waves):
    _, ds = f1_long_waves
    both = stack_cases({"a": ds, "b": ds})
    assert both.sizes["case"] == 2 and "method" in both.RAO.dims
    assert not any(k.startswith(TIMING_ATTR) for k in both.attrs)
    assert '"a"' in both.attrs["parameters"]
