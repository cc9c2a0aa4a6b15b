"""Paper C study helpers (seaload.papers.c.gva4000) against independent relations."""

import numpy as np
import pytest
import xarray as xr

from seaload import wavenumber
from seaload.constants import RIGID_BODY_DOFS
from seaload.loads import LOADS
from seaload.structures import structure
from seaload.papers.c import gva4000 as st


@pytest.mark.parametrize("depth", [np.inf, 30.0])
def test_omega_for_wavelength_ratio_inverts_the_dispersion_relation(depth):
    # seaload.wavenumber solves omega^2 = g k tanh(k d) for k independently (Newton); 1e-9: its tolerance
    ratio = np.array([0.3, 1.0, 8.0])
    omega = st.omega_for_wavelength_ratio(ratio, 80.6, depth)
    assert np.all(np.diff(omega) > 0)
    np.testing.assert_allclose(2 * np.pi / wavenumber(omega, depth), np.sort(ratio)[::-1] * 80.6, rtol=1e-9)


def test_paper_c_coefficients_by_hand():
    # identity: |x| / a for translations, |x| / (k a) for rotations; rho g B^p L^q a for the loads (round-off)
    s = structure("gva4000_transit")
    k = np.array([0.01, 0.1])
    rao = xr.DataArray(np.full((2, 6), 2.0 - 1.0j), dims=("omega", "radiating_dof"),
                       coords={"omega": [0.3, 1.0], "radiating_dof": list(RIGID_BODY_DOFS)})
    load = xr.DataArray(np.full((2, 6), 3.0e6j), dims=("omega", "load"), coords={"omega": [0.3, 1.0], "load": list(LOADS)})
    ds = xr.Dataset({"RAO": rao, "internal_load": load}, coords={"wavenumber": ("omega", k)})
    out = st.paper_c_coefficients(ds, s)
    amp, b, length, rg = np.sqrt(5.0), 51.7, 80.6, 1000.0 * 9.81
    np.testing.assert_allclose(out.motion.sel(radiating_dof="Heave"), amp, rtol=1e-12)
    np.testing.assert_allclose(out.motion.sel(radiating_dof="Pitch"), amp / k, rtol=1e-12)
    np.testing.assert_allclose(out.load_coefficient.sel(load="Fy"), 3e6 / (rg * b * length), rtol=1e-12)
    np.testing.assert_allclose(out.load_coefficient.sel(load="Mx"), 3e6 / (rg * b * b * length), rtol=1e-12)
    np.testing.assert_allclose(out.load_coefficient.sel(load="My"), 3e6 / (rg * b * length**2), rtol=1e-12)


def test_short_term_study_of_a_constant_load():
    # constant |F|: R_s = Hs |F| sqrt(fraction of the sea's variance on the grid) (closed form of
    # significant_response_curve, tests/test_spectra_curve.py); 1e-12: identity on the same grid
    s = structure("gva4000_operational")
    omega = np.linspace(0.2, 3.0, 400)
    load = xr.DataArray(np.full((1, 400, 1, 6), 2.0e6 + 0j), dims=("method", "omega", "wave_direction", "load"),
                        coords={"method": ["strip_exact"], "omega": omega, "wave_direction": [3.9], "load": list(LOADS)})
    ds = xr.Dataset({"internal_load": load}).assign_coords(beta=("wave_direction", [45.0]))
    out = st.short_term_study(ds, s, [6.0, 12.0], hs=3.0)
    frac = out.wave_variance_fraction.values
    expected = 3.0 * 2.0e6 * np.sqrt(frac)
    np.testing.assert_allclose(out.significant.sel(load="Fx").squeeze("method"), expected, rtol=1e-12)
    np.testing.assert_allclose(out.significant_coefficient.sel(load="My").squeeze("method"),
                               expected / (1000.0 * 9.81 * 51.7 * 80.6**2 * 3.0), rtol=1e-12)


def test_section_split_study_opposed_motion_equals_the_direct_pressure():
    # The opposed-motion and one-pontoon routes share the potentials (equal to round-off, 1e-6 of the
    # peak); the direct pressure integration is another discretisation of the same force: 1e-2 of the
    # peak at 40 panels per pontoon (first-order panel error; seaload.sections.split's own test finds
    # ~2e-3 at 48 panels on a simpler section).  Paper B's even split is not the per-pontoon force.
    ds = st.section_split_study("transit", [0.5, 1.0, 2.0], n_panels=40)
    c = ds.split_coefficient
    peak = float(c.sel(distribution="direct").max())
    np.testing.assert_allclose(c.sel(distribution="opposed"), c.sel(distribution="one_pontoon"), atol=1e-6 * peak)
    np.testing.assert_allclose(c.sel(distribution="opposed"), c.sel(distribution="direct"), atol=1e-2 * peak)
    assert float(abs(c.sel(distribution="even") - c.sel(distribution="direct")).max()) > 0.1 * peak


def test_long_term_study_reduces_to_one_sea_state_in_closed_form():
    # one cell of probability 1 and one heading: the level of the return period is sigma sqrt(2 ln N), N the
    # response cycles T_R / T_z (Rayleigh maxima), with sigma and T_z of the response spectrum computed here
    # independently by seaload.spectra (the driver goes through seaload.statistics)
    import xarray as xr
    from seaload import spectra, statistics as st
    from seaload.papers.c.gva4000 import long_term_study

    omega = np.linspace(0.2, 2.5, 80)
    beta = np.array([np.pi])
    h = 1e6 * np.exp(-((omega - 0.8) / 0.3) ** 2) * (1 + 0.3j)          # a load transfer function, N/m
    loads = ["Fy", "Mx"]
    il = xr.DataArray(np.stack([h, 40 * h], axis=-1)[None, :, None, :], dims=("method", "omega", "wave_direction", "load"),
                      coords={"method": ["strip_exact"], "omega": omega, "wave_direction": beta, "load": loads},
                      attrs={"units": "N/m (forces), N m/m (moments)"})
    ds = xr.Dataset({"internal_load": il})
    scatter = st.scatter_diagram(np.array([[1.0]]), [6.0], [8.0])
    lt = long_term_study(ds, methods=("strip_exact",), scatter=scatter, return_periods_years=(20.0,))
    rs = spectra.response_statistics(omega, il.isel(method=0, wave_direction=0),
                                     spectra.issc_spectrum(omega, 6.0, tz=8.0))
    cycles = 20.0 * st.SECONDS_PER_YEAR / rs["tz"].values
    expected = rs["std"].values * np.sqrt(2 * np.log(cycles))
    got = lt.long_term_level.sel(model="strip_exact", return_period=20.0).values
    # the same closed form: only the level search (Brent, xtol 1e-14) and the spectral quadrature differ
    np.testing.assert_allclose(got, expected, rtol=1e-6)
    np.testing.assert_allclose(lt.cycles.sel(model="strip_exact", return_period=20.0).values, cycles, rtol=1e-9)
    # the contour's 90 % fractile of a 3-h maximum is a sea state of the 20-year contour, far steeper than Hs 6 m
    assert np.all(lt.contour_level.values > got)
