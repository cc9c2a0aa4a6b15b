"""The John-integral oracle (tests/oracles/john_green.py) and ``seaload.bem3d.green.wave_part`` against it.

(a) Self-checks of the oracle, each independent of FinGreen3D:

* a 60-term eigenfunction series (its own dispersion roots, scipy brentq) at R/h >= 0.5;
* a second quadrature setting (other regularisation step b, other principal-value interval, looser
  tolerance), which changes every closed form and every integrand of the decomposition;
* the free-surface condition dG/dz = nu G at z = 0 and the bottom condition dG/dz = 0 at z = -h;
* finite differences of the oracle's own G for dG/dR and dG/dz; Laplace on the axis
  (dG_w/dR / R -> -G_zz / 2 as R -> 0, G_zz from the z derivative) for dG/dR near R = 0;
* the symmetry G(z, zeta) = G(zeta, z), dG/dz(z, zeta) = dG/dzeta(zeta, z);
* the three forms of the residue coefficient c0.

Measured (h = 10 m, kd = 0.01..3, units as in (b)): series <= 5e-13, second setting <= 4e-13, free
surface <= 8e-13, bottom <= 1e-13, finite differences <= 2e-8 and Laplace on the axis <= 7e-8 (both the
differences' own truncation), symmetry <= 1e-16: the oracle is good to ~1e-12, the 1e-8 target with margin.

(b) ``wave_part`` on a grid over every FinGreen3D branch (R/h < 0.0005 Linton, < 0.05 Pidcock,
< 0.5 series + epsilon algorithm, >= 0.5 series), kd = 0.01, 0.1, 1, 3, h = 10 m, z and zeta in
{-0.01 h, -0.5 h, -0.95 h} (all nine pairs), in three height classes:
"surface" (z = zeta = -0.01 h), "mixed" (z != zeta), "interior" (z = zeta = -0.5 h, -0.95 h).

Error measure: |wave_part - oracle| / max(|oracle|, 1/h) for G_w, / max(|oracle|, 1/h^2) for the
derivatives.  G_w is O(1/h) for points O(h) apart (its gradient O(1/h^2)); a plain relative error
is meaningless where the quantity vanishes (dG/dR at R = 0, dG/dz at the bottom, zeros of Re G_w),
and an absolute error eps/h changes a panel's wave-part influence coefficient by eps x area/h, at
most eps times its Rankine part (>= area/h for panels within ~h).  Constant-panel BEM tolerates
~1e-4 of such kernel error (BEM_TOL).

Measured maxima over the grid, G_w / dG_w/dR / dG_w/dz (the ranges are named after FinGreen3D's routines):

    branch (R/h)              all heights               surface / mixed / interior: see MEASURED
    linton  [0, 5e-4)         5.0e-3 / 3.9e+1 / 1.2e-2  FinGreen3D (seaload clamps R to 5e-4 h)
    pidcock [5e-4, 0.05)      4.7e-3 / 3.1e+1 / 1.3e-1  FinGreen3D
    eigene  [0.05, 0.5)       8.6e-2 / 2.6e+0 / 2.5e-2  FinGreen3D; seaload's own series: 1.2e-12
    eigen   [0.5, inf)        3.8e-4 / 4.5e-2 / 1.3e-2  FinGreen3D; seaload's own series: 4.9e-13

Below R/h = 0.05 the errors are where both points are at one height (z = zeta), which in a panel method
means neighbouring panels at one depth closer than 0.05 d (the vertically aligned pairs of walls and lid
over bottom are "mixed" and accurate); the BEM-level checks (tests/test_bem3d_finite_depth.py) stay within
0.7 % of the cylinder oracle with such pairs present.

Per branch and height class (MEASURED below), those above BEM_TOL are strict xfails carrying the
numbers, the others are asserted with the tolerance in TOLERANCE (the measured maximum rounded up by
2-5x, never above BEM_TOL).
"""

import functools
import itertools
import math

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import hankel1, j0, j1, k0, k1

from seaload.bem3d.green import wave_part
from tests.oracles.john_green import john_green, residue_coefficient

H = 10.0
KD = (0.01, 0.1, 1.0, 3.0)
HEIGHTS = (-0.01, -0.5, -0.95)  # z/h and zeta/h
#: FinGreen3D's branches (fingreen3d_routine switches on RR/H): [lower, upper) and grid values of R/h
#: strictly inside (5e-4 h and 5e-2 h themselves round to the neighbouring branch in floating point)
BRANCHES = {
    "linton": ((0.0, 5e-4), (0.0, 1e-4, 4.9e-4)),
    "pidcock": ((5e-4, 5e-2), (5.1e-4, 5e-3, 0.02, 0.049)),
    "eigene": ((5e-2, 0.5), (0.051, 0.1, 0.25, 0.49)),
    "eigen": ((0.5, np.inf), (0.51, 1.0, 3.0)),
}
CLASSES = ("surface", "mixed", "interior")
QUANTITIES = ("G", "dG_dR", "dG_dz")
BEM_TOL = 1e-4

#: max errors measured on the grid (Capytaine 3.0.0's FinGreen3D), (G_w, dG_w/dR, dG_w/dz), with where
#: the worst cases sit.  Findings:
#: * linton / pidcock "surface" (both points 0.01 h below the surface, R < 0.05 h): G_w off by up to
#:   5e-3 (1e-3 or more at kd >= 0.1; 5e-5 at kd = 0.01), dG/dz by up to 1.3e-1, and for R < ~0.005 h
#:   dG/dR has the wrong slope (kernel dG/dR / R = +78 /m^3 at kd = 1 against -1.93 from the oracle and
#:   from -G_zz/2, the kernel's own -G_zz/2 being -4.9): errors up to 39 x 1/h^2; still 2e-3 in dG/dz at
#:   R/h = 0.049.
#: * linton / pidcock "interior" (z = zeta, R < ~0.005 h): G_w off by up to 1.6e-3 at kd = 3 (2e-4 at
#:   kd = 1); dG/dR again linear in R with a wrong slope (kd = 1, z = zeta = -h/2: kernel dG/dR / R =
#:   +1.0 /m^3, oracle -0.0022), up to 11 x 1/h^2.
#: The two findings below were FinGreen3D's own series routines, which seaload has replaced from R/h = 0.05
#: up by its own summation of John's series (measured now: <= 1.2e-12 everywhere there):
#: * eigene "interior" and "mixed" (R/h in [0.05, 0.1]): the series (50 terms at R/h = 0.05, converging like
#:   exp(-m pi R/h)) with its epsilon extrapolation is erratic (z = zeta = -0.95 h, R/h = 0.051, kd = 0.01:
#:   G_w 1.47 instead of 1.62, 9e-2; dG/dR +0.66 instead of -0.36; z = zeta = -0.45 h: 7e-3 / 7); worst
#:   where a height sits at mid-depth (every other term vanishes: cos(kappa_m h/2) ~ 0 for odd m at low kd)
#:   or near the bottom.  Worst at kd = 0.01, but 5.7e-3 (G_w) and 0.5 (dG/dR) remain at kd = 1; at
#:   R/h = 0.25: 4e-6 (G_w), 1.5e-3 (dG/dR); at 0.49: 5e-6, 1.7e-4.
#: * eigen (R/h >= 0.5) with a height at mid-depth at kd = 0.01: the series stops when all three terms of
#:   one mode are below 1e-6 (absolute), which happens at the mode vanishing at z = -h/2, so the sum is
#:   truncated after 2 evanescent modes: 3.8e-4 (G_w), 4.5e-2 (dG/dR), 1.3e-2 (dG/dz) at R/h = 0.51;
#:   1e-6 / 6e-5 at R/h = 1; <= 1.1e-6 / 1e-4 at kd >= 0.1.
MEASURED = {
    ("linton", "surface"): (5.0e-3, 3.9e1, 1.2e-2),
    ("linton", "mixed"): (2.5e-6, 1.9e-6, 8.6e-5),
    ("linton", "interior"): (8.7e-4, 6.6e0, 3.7e-5),
    ("pidcock", "surface"): (4.7e-3, 3.1e1, 1.3e-1),
    ("pidcock", "mixed"): (2.4e-6, 3.0e-6, 8.6e-5),
    ("pidcock", "interior"): (1.6e-3, 1.1e1, 1.5e-7),
    # R/h >= 0.05: seaload's own eigenfunction series (seaload.bem3d.green._series), no longer FinGreen3D's
    ("eigene", "surface"): (6.9e-15, 1.2e-12, 9.7e-13),
    ("eigene", "mixed"): (2.3e-13, 2.5e-13, 2.7e-13),
    ("eigene", "interior"): (1.3e-13, 2.0e-13, 3.3e-13),
    ("eigen", "surface"): (1.6e-15, 5.4e-15, 6.5e-15),
    ("eigen", "mixed"): (4.1e-13, 4.9e-13, 1.8e-13),
    ("eigen", "interior"): (2.8e-13, 2.2e-13, 2.6e-13),
}
#: asserted tolerance where the measured maximum is within BEM_TOL (about 2-5x the measured value, so a
#: regression shows; the dG/dz of the mixed cases at R/h < 0.05, 8.6e-5, is kept at BEM_TOL itself)
TOLERANCE = {
    ("linton", "mixed"): (1e-5, 1e-5, BEM_TOL),
    ("linton", "interior"): (None, None, BEM_TOL),
    ("pidcock", "mixed"): (1e-5, 1e-5, BEM_TOL),
    ("pidcock", "interior"): (None, None, 1e-6),
    # the series is summed to exp(-40) and the oracle is good to ~1e-12: 1e-10 shows any regression
    ("eigene", "surface"): (1e-10, 1e-10, 1e-10),
    ("eigene", "mixed"): (1e-10, 1e-10, 1e-10),
    ("eigene", "interior"): (1e-10, 1e-10, 1e-10),
    ("eigen", "surface"): (1e-10, 1e-10, 1e-10),
    ("eigen", "mixed"): (1e-10, 1e-10, 1e-10),
    ("eigen", "interior"): (1e-10, 1e-10, 1e-10),
}


def _height_class(zh, zetah):
    if zh == zetah == HEIGHTS[0]:
        return "surface"
    return "mixed" if zh != zetah else "interior"


def _scales(values):
    g, *ders = values
    return [max(abs(g), 1.0 / H)] + [max(abs(d), 1.0 / H ** 2) for d in ders]


def _errors(a, b):
    """|a_i - b_i| / scale(b_i), a and b tuples (G, dG/dR, dG/dz, ...)."""
    return [abs(x - y) / s for x, y, s in zip(a, b, _scales(b))]


@functools.lru_cache(maxsize=None)
def _oracle(R, z, zeta, k, **kw):
    return john_green(R, z, zeta, k, H, **kw)


# --------------------------------------------------------------- independent eigenfunction series
def _evanescent_roots(k, h, n):
    """kappa_m, m = 1..n, of nu = -kappa tan(kappa h), nu = k tanh k h: kappa_m h = m pi - delta,
    (m pi - delta) tan(delta) = nu h, delta in (0, pi/2)."""
    y = k * math.tanh(k * h) * h
    return np.array([(m * math.pi - brentq(lambda d: (m * math.pi - d) * math.tan(d) - y, 0.0,
                                            math.pi / 2 - 1e-12, xtol=1e-16, rtol=1e-15)) / h
                     for m in range(1, n + 1)])


def _series(R, z, zeta, k, h, n=60):
    """John's eigenfunction series (G_w, dG_w/dR, dG_w/dz): i c0 cosh cosh H0(kR) + sum C_m cos cos K0(kappa_m R)."""
    c0 = residue_coefficient(k, h)
    zp, zq = z + h, zeta + h
    H0, H1 = hankel1(0, k * R), hankel1(1, k * R)
    g = 1j * c0 * math.cosh(k * zp) * math.cosh(k * zq) * H0
    gr = -1j * c0 * k * math.cosh(k * zp) * math.cosh(k * zq) * H1
    gz = 1j * c0 * k * math.sinh(k * zp) * math.cosh(k * zq) * H0
    for kap in _evanescent_roots(k, h, n):
        C = 4.0 * kap / (kap * h + math.sin(kap * h) * math.cos(kap * h))
        cc = math.cos(kap * zp) * math.cos(kap * zq)
        g += C * cc * k0(kap * R)
        gr -= C * kap * cc * k1(kap * R)
        gz -= C * kap * math.sin(kap * zp) * math.cos(kap * zq) * k0(kap * R)
    r, r1 = math.hypot(R, z - zeta), math.hypot(R, z + zeta)
    return (g - 1.0 / r - 1.0 / r1, gr + R / r ** 3 + R / r1 ** 3, gz + (z - zeta) / r ** 3 + (z + zeta) / r1 ** 3)


# =============================================================== (a) the oracle itself
def test_residue_coefficient_forms():
    # c0 = 2 pi k / (kh + sinh kh cosh kh) = 4 pi k / (2kh + sinh 2kh) = 2 pi (k^2 - nu^2) / ((k^2 - nu^2) h + nu)
    for kd in KD:
        k = kd / H
        nu = k * math.tanh(kd)
        c0 = residue_coefficient(k, H)
        assert c0 == pytest.approx(4 * math.pi * k / (2 * kd + math.sinh(2 * kd)), rel=1e-13)
        assert c0 == pytest.approx(2 * math.pi * (k * k - nu * nu) / ((k * k - nu * nu) * H + nu), rel=1e-10)
        # and it is the imaginary part of the oracle (the principal-value integral is real)
        g = _oracle(3.0, -1.0, -4.0, k)[0]
        assert g.imag == pytest.approx(c0 * math.cosh(k * (H - 1)) * math.cosh(k * (H - 4)) * j0(3 * k), rel=1e-13)


@pytest.mark.parametrize("kd", KD)
def test_oracle_matches_eigenfunction_series(kd):
    """R/h >= 0.5, where 60 modes converge to machine precision; measured <= 5e-13; asserted 1e-10."""
    k = kd / H
    worst = 0.0
    for rh, (zh, zetah) in itertools.product((0.5, 1.0, 3.0), itertools.product(HEIGHTS, repeat=2)):
        o = _oracle(rh * H, zh * H, zetah * H, k)
        worst = max(worst, *_errors(o[:3], _series(rh * H, zh * H, zetah * H, k, H)))
    assert worst < 1e-10


@pytest.mark.parametrize("kd", KD)
def test_oracle_second_quadrature_setting(kd):
    """Regularisation step b / 2.7, principal value on [0, 1.6 k], tolerance 10x looser: every closed form
    and integrand changes.  Near the surface, at small R (where the kernel is doubted).  Measured <= 4e-13."""
    k = kd / H
    nu = k * math.tanh(kd)
    b = min(H, 1 / nu) / 2.7
    worst = 0.0
    for rh, (zh, zetah) in itertools.product((0.0, 1e-4, 5e-3, 0.051),
                                             [(-0.01, -0.01), (-0.01, -0.95), (-0.5, -0.5), (-0.95, -0.95)]):
        args = (rh * H, zh * H, zetah * H, k)
        worst = max(worst, *_errors(_oracle(*args, b=b, cauchy_factor=1.6, tol=1e-11), _oracle(*args)))
    assert worst < 1e-10


@pytest.mark.parametrize("kd", KD)
def test_oracle_free_surface_and_bottom_conditions(kd):
    """dG/dz = nu G on z = 0 (G = 2/r + G_w there) and dG/dz = 0 on z = -h.  Measured <= 8e-13 (in units of
    nu max(|G|, 1/h)) and <= 1e-13 (in units of max(|dG_w/dz|, 1/h^2)); asserted 1e-9."""
    k = kd / H
    nu = k * math.tanh(kd)
    worst_fs = worst_bottom = 0.0
    for R, zeta in itertools.product((0.0, 1e-3, 0.05, 1.0, 10.0), (-0.1, -5.0, -9.5)):
        g, _, gz, _ = _oracle(R, 0.0, zeta, k)
        G = g + 2.0 / math.hypot(R, zeta)
        worst_fs = max(worst_fs, abs(gz - nu * G) / (nu * max(abs(G), 1.0 / H)))
        g, _, gz, _ = _oracle(R, -H, zeta, k)
        rankine = (H + zeta) / math.hypot(R, H + zeta) ** 3 + (H - zeta) / math.hypot(R, H - zeta) ** 3
        worst_bottom = max(worst_bottom, abs(gz + rankine) / max(abs(gz), 1.0 / H ** 2))
    assert worst_fs < 1e-9
    assert worst_bottom < 1e-9


@pytest.mark.parametrize("kd", (0.1, 3.0))
def test_oracle_derivatives_by_finite_differences(kd):
    """Fourth-order central differences of the oracle's own G_w, step 2 mm (0.01 of the smallest length,
    |z + zeta| = 0.2 m); their truncation, (2 mm / 0.2 m)^4, is ~1e-8.  Measured <= 2e-8; asserted 1e-7."""
    k = kd / H
    d = 2e-3
    fd = lambda f: (8 * (f(d) - f(-d)) - (f(2 * d) - f(-2 * d))) / (12 * d)
    worst = 0.0
    for R, (z, zeta) in itertools.product((0.05, 5.0), [(-0.1, -0.1), (-0.1, -9.5), (-9.5, -5.0)]):
        o = _oracle(R, z, zeta, k)
        dR = fd(lambda e: _oracle(R + e, z, zeta, k)[0])
        dz = fd(lambda e: _oracle(R, z + e, zeta, k)[0])
        dzeta = fd(lambda e: _oracle(R, z, zeta + e, k)[0])
        worst = max(worst, *_errors((dR, dz, dzeta), o[1:]))
    assert worst < 1e-7


@pytest.mark.parametrize("kd", (0.1, 1.0, 3.0))
def test_oracle_laplace_on_axis(kd):
    """G_w is harmonic and even in R: dG_w/dR / R -> G_RR(0) = -G_zz(0) / 2 as R -> 0; G_zz from fourth-order
    differences of the oracle's dG_w/dz (2 mm).  An independent check of dG/dR near the axis, where the kernel
    disagrees.  Measured <= 7e-8 (in units of max(|G_zz|, 1/h^3)); asserted 1e-6."""
    k = kd / H
    d = 2e-3
    R = 1e-4  # dG_w/dR / R = G_RR(0) (1 + O(R^2 / (z + zeta)^2)), 2.5e-7 here
    worst = 0.0
    for z, zeta in [(-0.1, -0.1), (-5.0, -5.0), (-9.5, -9.5), (-0.1, -9.5)]:
        f = lambda e: _oracle(0.0, z + e, zeta, k)[2]
        gzz = (8 * (f(d) - f(-d)) - (f(2 * d) - f(-2 * d))) / (12 * d)
        slope = _oracle(R, z, zeta, k)[1] / R
        worst = max(worst, abs(slope + gzz / 2) / max(abs(gzz), 1.0 / H ** 3))
    assert worst < 1e-6


def test_oracle_symmetry():
    """G(z, zeta) = G(zeta, z), dG/dz(z, zeta) = dG/dzeta(zeta, z).  Measured <= 1e-16; asserted 1e-11."""
    worst = 0.0
    for kd, R, (z, zeta) in itertools.product((0.01, 3.0), (0.0, 0.05, 5.0), [(-0.1, -9.5), (-5.0, -9.5)]):
        a = _oracle(R, z, zeta, kd / H)
        b = _oracle(R, zeta, z, kd / H)
        worst = max(worst, *_errors((b[0], b[1], b[3], b[2]), a))
    assert worst < 1e-11


# =============================================================== (b) wave_part against the oracle
@pytest.fixture(scope="module")
def grid_errors():
    """errors[(branch, class)] = array (n_points, 3) of the G_w, dG/dR, dG/dz errors."""
    errors = {key: [] for key in itertools.product(BRANCHES, CLASSES)}
    for branch, (_, values) in BRANCHES.items():
        for kd in KD:
            k = kd / H
            pts = [(rh * H, zh * H, zetah * H, _height_class(zh, zetah))
                   for rh in values for zh, zetah in itertools.product(HEIGHTS, repeat=2)]
            R, z, zeta, _ = (np.array(c) for c in zip(*pts))
            w = wave_part(R, z, zeta, k, H)
            for i, (Ri, zi, zetai, cls) in enumerate(pts):
                errors[(branch, cls)].append(_errors([w[j][i] for j in range(3)], _oracle(Ri, zi, zetai, k)[:3]))
    return {key: np.array(v) for key, v in errors.items()}


def test_grid_inside_branches():
    for (lower, upper), values in BRANCHES.values():
        for rh in values:
            assert lower <= abs(rh * H / H) < upper  # as the Fortran computes it: RHP = DABS(RR/H)


def _cases():
    for (branch, cls), measured in MEASURED.items():
        tols = TOLERANCE.get((branch, cls), (None, None, None))
        for q, m, tol in zip(QUANTITIES, measured, tols):
            if tol is None:
                assert m > BEM_TOL
                yield pytest.param(branch, cls, q, BEM_TOL, id=f"{branch}-{cls}-{q}", marks=pytest.mark.xfail(
                    strict=True, reason=f"FinGreen3D {branch} branch, {cls} heights: {q} error {m:.1e} "
                                        f"(measured max over the grid) > {BEM_TOL:g}"))
            else:
                assert m <= tol <= BEM_TOL
                yield pytest.param(branch, cls, q, tol, id=f"{branch}-{cls}-{q}")


@pytest.mark.parametrize("branch, cls, quantity, tol", list(_cases()))
def test_wave_part_against_oracle(grid_errors, branch, cls, quantity, tol):
    err = grid_errors[(branch, cls)][:, QUANTITIES.index(quantity)].max()
    assert err <= tol, f"{branch} {cls} {quantity}: max error {err:.2e} > {tol:g}"


def test_measured_table_is_current(grid_errors):
    """MEASURED (the xfail reasons, the report) is what the grid gives, to within 30 %."""
    for key, measured in MEASURED.items():
        got = grid_errors[key].max(axis=0)
        big = np.asarray(measured) > BEM_TOL   # round-off-level entries are bounded by TOLERANCE instead
        np.testing.assert_allclose(got[big], np.asarray(measured)[big], rtol=0.3)


def test_wave_part_imaginary_part():
    """Im G_w = c0 cosh k(z+h) cosh k(zeta+h) J0(kR) exactly (the propagating mode), on the whole grid, every
    branch.  Measured <= 6e-7 (Linton's branch builds it from its own normalisation); asserted 2e-6."""
    worst = 0.0
    for kd in KD:
        k = kd / H
        c0 = residue_coefficient(k, H)
        rh = np.concatenate([v for _, v in BRANCHES.values()])
        R, zh, zetah = (a.ravel() for a in np.meshgrid(rh, HEIGHTS, HEIGHTS, indexing="ij"))
        R, z, zeta = R * H, zh * H, zetah * H
        w = wave_part(R, z, zeta, k, H)
        ch = np.cosh(k * (z + H)) * np.cosh(k * (zeta + H))
        sh = np.sinh(k * (z + H)) * np.cosh(k * (zeta + H))
        exact = (c0 * ch * j0(k * R), -c0 * k * ch * j1(k * R), c0 * k * sh * j0(k * R))
        for wi, ei, floor in zip(w, exact, (1 / H, 1 / H ** 2, 1 / H ** 2)):
            worst = max(worst, np.max(np.abs(wi.imag - ei) / np.maximum(np.abs(wi), floor)))
    assert worst < 2e-6


@pytest.mark.parametrize("kd", (0.1, 1.0, 3.0))
def test_wave_part_derivative_is_field_point_z(kd):
    """wave_part's third output is dG/dz at the field point z, not dG/dzeta (Capytaine's wrapper swapped
    them).  Where z != zeta the two differ by O(1) (measured 0.7..2.4 in units of max(|dG/dz|, 1/h^2)) while
    wave_part matches dG/dz to <= 4e-7 (asserted 1e-5); called with z and zeta swapped it gives the oracle's
    dG/dzeta."""
    k = kd / H
    for rh, (zh, zetah) in itertools.product((1e-4, 0.02, 0.25, 1.0), [(-0.01, -0.95), (-0.95, -0.01)]):
        R, z, zeta = rh * H, zh * H, zetah * H
        o = _oracle(R, z, zeta, k)
        scale_z, scale_zeta = (max(abs(d), 1 / H ** 2) for d in o[2:])
        assert abs(o[2] - o[3]) > 0.5 * scale_z  # the two derivatives really differ here
        w_z = wave_part(R, z, zeta, k, H)[2]
        assert abs(w_z - o[2]) < 1e-5 * scale_z
        assert abs(w_z - o[3]) > 0.5 * scale_z
        w_swapped = wave_part(R, zeta, z, k, H)[2]  # dG/d(first height) at (zeta, z) = dG/dzeta at (z, zeta)
        assert abs(w_swapped - o[3]) < 1e-5 * scale_zeta
