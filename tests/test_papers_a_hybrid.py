"""Paper A hybrid 3D-strip workflows (seaload.papers.a.hybrid) against independent references.

The hybrid itself is validated against full 3D in tests/test_hybrid.py; here
the workflow's bookkeeping is checked: the comparison dataset against full
3D Capytaine where the hybrid must equal it exactly, the non-dimensional forms
against the formulas written out by hand, the abscissae against the deep-water
dispersion relation, the curve readers against synthetic curves, and the case
table against the numbers stated in paper A (CASES.md A-F9).
"""

import numpy as np
import pytest
import xarray as xr

from seaload.papers.a import hybrid as hs
from seaload.peaks import first_peak

G = 9.81
CUBE = (40.0, 40.0, 20.0)     # A-F12 (c), L/B = 1
OMEGA = np.array([0.3, 0.6])  # rad/s, below the first irregular frequency (~1.06 rad/s)


@pytest.fixture(scope="module")
def complete():
    # At 10 m panels with the end caps alone as 3D panels the midbody has 4
    # strips, so N = 3 is the complete basis: the hybrid is then exactly
    # full 3D (tests/test_hybrid.py::test_complete_basis_is_exactly_full_3d).
    return hs.compare_hybrid(*CUBE, OMEGA, orders=(1, 3), panel_size=10.0, end_length=0.0)


def test_complete_basis_has_no_error_and_the_same_cost(complete):
    assert list(complete.method.values) == ["3D", "hybrid N=1", "hybrid N=3"]
    # P = 16 (bottom) + 2 x 8 (sides) + 2 x 8 (caps = E); hybrid E + (N+1) Q with Q = 8 (bottom 4, sides 2 x 2)
    assert complete.unknowns.values.tolist() == [48, 16 + 2 * 8, 16 + 4 * 8]
    err = hs.error_to_peak(complete, [(v, d) for d in ("Surge", "Heave", "Pitch")
                                      for v in ("added_mass", "radiation_damping")])
    assert err.dims == ("curve", "method", "omega")
    # 1e-5: the mesh's nodes are mirror-symmetric to ~4e-6 m only (as in tests/test_hybrid.py)
    assert float(err.sel({"method": "hybrid N=3"}).max()) < 1e-5
    assert float(err.sel({"method": "3D"}).max()) == 0.0
    # N = 1 is a genuine truncation: not exact
    assert float(err.sel({"method": "hybrid N=1"}).max()) > 1e-4
    assert set(hs.timings(complete)) == {"3D", "hybrid N=1", "hybrid N=3"}
    assert all(t > 0 for t in hs.timings(complete).values())


def test_abscissae_follow_deep_water_dispersion(complete):
    L = CUBE[0]
    np.testing.assert_allclose(complete.x, OMEGA * np.sqrt(L / G), rtol=1e-12)
    np.testing.assert_allclose(complete.kL, OMEGA**2 / G * L, rtol=1e-12)    # k = omega^2 / g
    np.testing.assert_allclose(hs.omega_from_x(complete.x, L), OMEGA, rtol=1e-12)


def test_nondimensional_forms_by_hand(complete):
    nd = hs.nondimensional(complete)
    rho, V, half_beam = 1000.0, 40.0 * 40.0 * 20.0, 20.0
    sel = {"method": "3D"}
    a = complete.added_mass.sel(sel)
    b = complete.radiation_damping.sel(sel)
    for dof, scale in (("Surge", rho * V), ("Heave", rho * V), ("Roll", rho * V * half_beam**2)):
        d = dict(influenced_dof=dof, radiating_dof=dof)
        np.testing.assert_allclose(nd.added_mass.sel(sel).sel(d), a.sel(d) / scale, rtol=1e-12)
        np.testing.assert_allclose(nd.radiation_damping.sel(sel).sel(d), b.sel(d) / (scale * OMEGA), rtol=1e-12)
    d = dict(influenced_dof="Surge", radiating_dof="Pitch")   # one rotation index: one factor B/2
    np.testing.assert_allclose(nd.added_mass.sel(sel).sel(d), a.sel(d) / (rho * V * half_beam), rtol=1e-12)


def test_valid_kl_and_first_peak_on_synthetic_curves():
    kl = np.linspace(0.5, 8.0, 16)
    err = xr.DataArray(np.where(kl < 4.2, 0.001, 0.05), dims="omega", coords={"kL": ("omega", kl)})
    assert hs.valid_kl(err, 0.01) == pytest.approx(kl[kl < 4.2][-1])
    assert hs.valid_kl(err * 0, 0.01) == pytest.approx(8.0)
    assert np.isnan(hs.valid_kl(err + 1.0, 0.01))
    # two Gaussian bumps, the second higher: the first local maximum is the first bump's
    w = np.linspace(0.0, 4.0, 81)
    y = xr.DataArray(np.exp(-(w - 1.0) ** 2 / 0.1) + 2 * np.exp(-(w - 3.0) ** 2 / 0.1), dims="omega",
                     coords={"omega": w})
    x0, y0 = first_peak(y)
    assert x0 == pytest.approx(1.0, abs=1e-3) and y0 == pytest.approx(1.0, abs=1e-3)   # grid step 0.05
    x1, _ = first_peak(y.isel(omega=slice(0, 15)))   # rising only: the maximum, at the end
    assert x1 == pytest.approx(w[14])


def test_case_table_matches_paper_a():
    ds = hs.hybrid_case("F9", [1.0])
    # A-F9: 117 x 45 x 15 m (V = 78 975 m^3, CASES.md [DER]); 16 panels in the bow and stern regions
    assert ds.attrs["volume"] == pytest.approx(78975.0)
    assert ds.attrs["nb_end_panels"] == 16
    assert float(ds.x[0]) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="panel_size"):
        hs.hybrid_case("F12a", [1.0])
    with pytest.raises(ValueError, match="case"):
        hs.hybrid_case("F13", [1.0])
