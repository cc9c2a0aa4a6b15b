"""Dispersion relation and Airy kinematics against analytical limits and identities."""

import numpy as np
import pytest

import seaload
from seaload import waves
from seaload.waves import angular_frequency, wavenumber

G = 9.81


@pytest.mark.parametrize("kd", np.logspace(-4, 3, 57))
def test_dispersion_residual(kd):
    # Build omega from a known kd, then recover k: residual of omega^2 = g k tanh(kd)
    # below 1e-12 relative (the requirement; Newton converges to round-off).
    d = 7.0
    k_true = kd / d
    omega = np.sqrt(G * k_true * np.tanh(kd))
    k = seaload.wavenumber(omega, d)
    residual = abs(G * k * np.tanh(k * d) - omega**2) / omega**2
    assert residual < 1e-12
    assert k == pytest.approx(k_true, rel=1e-11)  # conditioning of k from omega is O(1)


def test_deep_water_branch_exact():
    omega = np.linspace(0.1, 5, 11)
    assert np.array_equal(seaload.wavenumber(omega), omega**2 / G)


def test_shallow_and_deep_limits():
    # kd -> 0: k sqrt(g d) / omega = 1 + (kd)^2 / 6 + O((kd)^4); at kd ~ 1e-3 the
    # neglected term is ~1e-13
    d, omega = 10.0, 1e-3
    k = seaload.wavenumber(omega, d)
    assert k * np.sqrt(G * d) / omega == pytest.approx(1.0 + (k * d) ** 2 / 6, rel=1e-12)
    # kd large: finite depth equals deep water to round-off (tanh(kd) = 1 in double)
    assert seaload.wavenumber(5.0, 1000.0) == pytest.approx(25.0 / G, rel=1e-15)


def test_vectorised_broadcast():
    omega = np.array([0.5, 1.0])
    depth = np.array([[5.0], [np.inf]])
    k = seaload.wavenumber(omega, depth)
    assert k.shape == (2, 2)
    assert k[1, 1] == 1.0 / G
    assert k[0, 0] == pytest.approx(seaload.wavenumber(0.5, 5.0), rel=1e-15)


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, np.inf])
def test_bad_omega(bad):
    with pytest.raises(ValueError, match="omega"):
        seaload.wavenumber(bad, 10.0)


@pytest.mark.parametrize("bad", [0.0, -3.0, np.nan])
def test_bad_depth(bad):
    with pytest.raises(ValueError, match="water_depth"):
        seaload.wavenumber(1.0, bad)


@pytest.mark.parametrize("y", [1e-4, 0.1, 1.0, 10.0, 400.0])
def test_evanescent_roots(y):
    d = 3.0
    omega = np.sqrt(y * G / d)
    kappa = seaload.evanescent_wavenumbers(omega, d, 40)
    x = kappa * d
    m = np.arange(1, 41)
    # each root lies on its own branch ((m - 1/2) pi, m pi) ...
    assert np.all(x > (m - 0.5) * np.pi) and np.all(x < m * np.pi)
    # ... and satisfies x tan x + y = 0 to round-off: one ulp of x (eps x) moves the
    # residual by eps x |d(x tan x)/dx| = eps x |tan x + x sec^2 x|: that is the scale (10 ulps allowed)
    t = np.tan(x)
    residual = np.abs(x * t + y) / (x * np.abs(t + x * (1 + t * t)))
    assert np.all(residual < 10 * np.finfo(float).eps)


def test_evanescent_large_m_asymptote():
    # kappa_m d -> m pi - y / (m pi) for large m (first-order expansion of x tan x = -y)
    d, omega = 2.0, 1.3
    y = omega**2 * d / G
    x = seaload.evanescent_wavenumbers(omega, d, 2000)[-1] * d
    mpi = 2000 * np.pi
    assert x == pytest.approx(mpi - y / mpi, abs=2 * y**2 / mpi**3 + 1e-12)


def test_group_velocity_limits():
    # deep water: c_g = g / (2 omega); shallow: c_g -> sqrt(g d) (to O((kd)^2))
    assert seaload.group_velocity(2.0) == pytest.approx(G / 4.0, rel=1e-14)
    d = 1.0
    omega = 1e-3 * np.sqrt(G / d)
    assert seaload.group_velocity(omega, d) == pytest.approx(np.sqrt(G * d), rel=1e-6)


@pytest.mark.parametrize("depth", [np.inf, 12.0])
def test_airy_identities(depth):
    omega, beta = 1.1, 0.3
    x, y, z = 1.7, -0.4, -2.5
    phi = seaload.airy_waves_potential(x, y, z, omega, beta, depth)
    # elevation from the kinematic/dynamic condition eta = i omega / g phi(z=0)
    eta = seaload.airy_waves_free_surface_elevation(x, y, omega, beta, depth)
    assert 1j * omega / G * seaload.airy_waves_potential(x, y, 0.0, omega, beta, depth) == pytest.approx(eta, rel=1e-14)
    # velocity is the gradient of the potential (central differences, step 1e-5: error ~1e-10)
    h = 1e-5
    vel = seaload.airy_waves_velocity(x, y, z, omega, beta, depth)
    grad = [
        (seaload.airy_waves_potential(x + h, y, z, omega, beta, depth) - seaload.airy_waves_potential(x - h, y, z, omega, beta, depth)) / (2 * h),
        (seaload.airy_waves_potential(x, y + h, z, omega, beta, depth) - seaload.airy_waves_potential(x, y - h, z, omega, beta, depth)) / (2 * h),
        (seaload.airy_waves_potential(x, y, z + h, omega, beta, depth) - seaload.airy_waves_potential(x, y, z - h, omega, beta, depth)) / (2 * h),
    ]
    assert np.allclose(vel, grad, rtol=1e-8, atol=1e-12)
    # free-surface condition -omega^2 phi + g dphi/dz = 0 at z = 0
    w0 = seaload.airy_waves_velocity(x, y, 0.0, omega, beta, depth)[2]
    phi0 = seaload.airy_waves_potential(x, y, 0.0, omega, beta, depth)
    assert abs(-omega**2 * phi0 + G * w0) < 1e-12 * abs(G * w0)
    # pressure p = i omega rho phi; at the surface p = rho g eta
    p0 = seaload.airy_waves_pressure(x, y, 0.0, omega, beta, depth)
    assert p0 == pytest.approx(1000.0 * G * eta, rel=1e-14)


def test_airy_bottom_condition_and_matches_capytaine():
    import capytaine as cpt

    depth, omega = 8.0, 0.9
    # vertical velocity vanishes at the sea bed
    assert abs(seaload.airy_waves_velocity(0.3, 0.2, -depth, omega, 0.5, depth)[2]) < 1e-14
    # same expression and sign convention as Capytaine's airy_waves_potential
    body = cpt.FloatingBody(mesh=cpt.mesh_sphere(radius=1.0, center=(0, 0, -3.0), resolution=(4, 4)), dofs=cpt.rigid_body_dofs())
    pb = cpt.DiffractionProblem(body=body, omega=omega, wave_direction=0.5, water_depth=depth)
    pts = np.array([[0.3, 0.2, -1.0], [1.0, -2.0, -5.0]])
    ref = cpt.bem.airy_waves.airy_waves_potential(pts, pb)
    ours = seaload.airy_waves_potential(pts[:, 0], pts[:, 1], pts[:, 2], omega, 0.5, depth)
    assert np.allclose(ours, ref, rtol=1e-12)


def test_airy_rejects_points_above_surface():
    with pytest.raises(ValueError, match="z <= 0"):
        seaload.airy_waves_potential(0.0, 0.0, 0.5, 1.0)


def test_wavenumber_extreme_but_valid_magnitudes_have_their_asymptotics():
    from seaload.waves import wavenumber

    # shallow limit k = omega / sqrt(g d) where omega^2 d / g underflows; deep limit k = omega^2 / g
    assert wavenumber(1e-170, 10.0) == pytest.approx(1e-170 / np.sqrt(9.81 * 10.0), rel=1e-12)
    assert wavenumber(1e-6, 10.0) == pytest.approx(1e-6 / np.sqrt(9.81 * 10.0), rel=1e-12)
    assert wavenumber(1e100, 10.0) == pytest.approx(1e200 / 9.81, rel=1e-12)
    # both sides of the two branch switches (y = 1e-10 and y = 40) against the Newton solution's residual
    for y in (0.99e-10, 1.01e-10, 39.9, 40.1):
        omega = np.sqrt(y * 9.81 / 10.0)
        k = wavenumber(omega, 10.0)
        assert k * np.tanh(k * 10.0) * 9.81 == pytest.approx(omega**2, rel=1e-13)


@pytest.mark.parametrize("bad", ["0.5", True, [0.5, "1"], b"1"])
def test_wavenumber_refuses_strings_and_booleans(bad):
    from seaload.waves import wavenumber

    with pytest.raises(ValueError, match="must be a number"):
        wavenumber(bad, 10.0)


def test_wavenumber_overflow_is_a_clear_error():
    from seaload.waves import wavenumber

    with pytest.raises(ValueError, match="too large"):
        wavenumber(1e160, 10.0)


@pytest.mark.parametrize("depth", [np.inf, 5.0, 100.0])
def test_angular_frequency_inverts_wavenumber(depth):
    # wavenumber() solves omega^2 = g k tanh(k d) by Newton iteration (residual below 1e-12); angular_frequency
    # is its closed-form inverse, so the round trip k -> omega -> k agrees to the solver's tolerance
    lam = np.array([1.0, 10.0, 100.0, 1000.0])
    k = 2 * np.pi / lam
    omega = angular_frequency(k, depth)
    np.testing.assert_allclose(wavenumber(omega, depth), k, rtol=1e-10)
    if np.isinf(depth):
        np.testing.assert_allclose(2 * np.pi * G / omega**2, lam, rtol=1e-12)   # deep water: lambda = 2 pi g / omega^2


def test_angular_frequency_refuses_bad_wavenumbers():
    for bad in (-1.0, np.nan, np.inf):
        with pytest.raises(ValueError, match="wavenumber"):
            angular_frequency(bad)
