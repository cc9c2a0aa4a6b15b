"""The control cylinder's vertical differentiation (seaload.drift.middlefield.vertical_differentiation)."""

import numpy as np
import pytest

from seaload.drift.middlefield import control_cylinder_quadrature, vertical_differentiation


@pytest.mark.parametrize("depth", [np.inf, 30.0, 10.0])
def test_vertical_differentiation_exact_for_polynomials(depth):
    """Lagrange interpolation through 8 Gauss nodes per segment differentiates degree-7 polynomials exactly."""
    k, draft = 0.1, 5.4
    _, z, _ = control_cylinder_quadrature(60.0, draft, k, depth, n_theta=8)
    dz = vertical_differentiation(draft, k, depth)
    assert dz.shape == (len(z), len(z))
    p = np.polynomial.Polynomial([0.3, -1.0, 0.2, 0.05, -0.01, 2e-3, -1e-4, 3e-6])
    # exact in exact arithmetic: round-off only (measured <= 1.4e-14 of the largest derivative, segments up to
    # 46 m long); 1e-11 leaves room for other BLAS orderings, while any wrong entry or scale factor is O(1)
    assert np.allclose(dz @ p(z), p.deriv()(z), rtol=0, atol=1e-11 * np.abs(p.deriv()(z)).max())


def test_vertical_differentiation_of_a_wave_profile():
    """cosh k(z + d) / cosh kd (finite depth) and exp(kz) (deep water): spectral accuracy per segment."""
    k, draft = 0.25, 5.4
    for depth, f, df in ((30.0, lambda z: np.cosh(k * (z + 30.0)), lambda z: k * np.sinh(k * (z + 30.0))),
                         (np.inf, lambda z: np.exp(k * z), lambda z: k * np.exp(k * z))):
        _, z, _ = control_cylinder_quadrature(60.0, draft, k, depth, n_theta=8)
        dz = vertical_differentiation(draft, k, depth)
        # measured 1.8e-6 (deep, segments to 40 m) and 1.4e-6 (30 m) of the largest derivative; 1e-5 is the
        # accuracy the middle field needs of its velocities (its quadrature is at 1e-4-1e-3 of the force)
        assert np.allclose(dz @ f(z), df(z), rtol=0, atol=1e-5 * np.abs(df(z)).max())
