"""2D free-surface Green functions of a pulsating line source and their constant-strength panel integrals.

Conventions
-----------
Complex amplitudes multiply ``exp(-i omega t)``; z up, z = 0 the mean free
surface, sea bed at z = -d.  ``G(y, z; eta, zeta)`` is the potential at the
field point (y, z) of a unit line source at (eta, zeta): it behaves as
``(1/2pi) ln r`` at the source (unit outward flux), satisfies
``dG/dz = nu G`` on z = 0 (``nu = omega^2/g``), ``dG/dz = 0`` on z = -d, and
radiates outgoing waves ``~ exp(i k |y - eta|)``.  Gradients are with respect
to the *field* point.

Deep water (Wehausen & Laitone 1960, eq. 13.17, 2D form; Newman 1977 §6.16),
with ``X = y - eta``, ``Y = z + zeta``, ``r1`` the distance to the image source
(eta, -zeta) and ``w = nu (Y + i|X|)``::

    G = (1/2pi) ln(r/r1) - (1/pi) PV int_0^inf e^{kY} cos(kX)/(k - nu) dk - i e^{nu Y} cos(nu X)
      = (1/2pi) ln(r/r1) - (1/pi) Re F(w) - i e^{nu Y} cos(nu X),
    F(w) = e^w (E1(w) + i pi),        F'(w) = F(w) - 1/w,

the principal-value integral being ``Re F`` (the ``i pi`` makes ``F`` the
analytic continuation across the cut of E1 on the negative real axis).

Finite depth (John 1950): the eigenfunction series (:func:`green_finite_depth_series`)
converges like ``exp(-m pi |X|/d)`` and is used here only as an independent
check.  The working form is ``G_d = G_inf + (1/2pi) ln(r2/d) + D`` with ``r2``
the distance to the image in the sea bed (eta, -2d - zeta) and ``D`` a
wavenumber integral whose integrand decays at least like ``exp(-k d)``
(all the log singularities near the fluid domain are in the first two terms);
``D`` is evaluated by Gauss-Legendre quadrature in k after subtracting its two
poles (k0 and nu) analytically, and it is a sum of products of functions of
the field point and of the source point, so that panel influence matrices of
``D`` are one matrix product (see :func:`finite_depth_correction_factors`).

Panel integrals
---------------
A constant-strength straight panel from A to B: the Rankine parts
``ln r, ln r1, ln r2`` are integrated analytically (:func:`log_panel_integrals`);
so is the deep-water wave part, since ``F = dH/dw`` with ``H = F + ln w + gamma``
and w is linear along a panel on either side of X = 0
(:func:`deep_wave_panel_integrals`; H from Taylor tables, 1e-14).  The former
Gauss-Legendre quadrature of the smooth part, whose order grows as the field
point approaches the panel's free-surface image
(:func:`deep_regular_panel_integrals`), is kept as the reference path
(``REFERENCE_QUADRATURE``).  The finite-depth correction D is a k-quadrature of
separable factors (above); the solver's matrices use a shorter one
(``_FD_QUADRATURE``, every entry within 8e-8 of the reference).  Self-panel convention: the potential gradient
returned is the principal value (field point *on* the panel contributes no
normal component); the jump ``+sigma/2`` on the side the normal points to is
added by the solver.
"""

import functools
import logging
import math

import numba as nb
import numpy as np

from ..waves import evanescent_wavenumbers, wavenumber

LOG = logging.getLogger(__name__)

__all__ = [
    "exp1",
    "wave_function_F",
    "green_deep",
    "green_finite_depth",
    "green_finite_depth_series",
    "log_panel_integrals",
    "rankine_matrices",
    "deep_regular_panel_integrals",
    "deep_wave_panel_integrals",
    "finite_depth_nodes",
    "finite_depth_correction_factors",
    "panel_influence",
]

EULER_GAMMA = 0.57721566490153286061
_INV_PI = 1.0 / math.pi
_INV_2PI = 0.5 / math.pi

#: True: :func:`panel_influence` integrates the deep-water wave part by adaptive Gauss quadrature
#: (:func:`deep_regular_panel_integrals`, tol 1e-9) and the finite-depth correction with the full
#: k-quadrature (1e-14), the slower reference path the closed forms and the reduced quadrature are
#: tested against; False (default): closed-form panel integrals (:func:`deep_wave_panel_integrals`).
REFERENCE_QUADRATURE = False
#: (Gauss points per piece, k d at which the k-integral of the finite-depth correction stops beyond k0)
#: of the solver's influence matrices (:func:`panel_influence` with ``normals``).  Against the reference
#: (10, 32), on a 2 x 1 m rectangle with a 16-panel lid, d = 1.1 and 2 m, nu = 0.01-40 1/m: (8, 20)
#: changes every entry by <= 8e-8 of itself and <= 3e-8 of the largest entry, with 1.3-1.9 times fewer
#: nodes; (6, 20) would reach 4e-5 of an entry (too few points per oscillation of cos kX over a piece).
#: Field evaluations (no ``normals``) keep the reference quadrature.  tests/test_sections_speed.py.
_FD_QUADRATURE = (8, 20.0)
_FD_QUADRATURE_REFERENCE = (10, 32.0)

# --------------------------------------------------------------------------- complex E1


@nb.njit(cache=True)
def _exp1_series(z):
    """E1(z) by its power series ``-gamma - ln z - sum_{n>=1} (-z)^n/(n n!)`` (Abramowitz & Stegun 5.1.11)."""
    s = 0.0j
    t = 1.0 + 0.0j
    for n in range(1, 400):
        t = t * (-z) / n
        d = t / n
        s += d
        if abs(d) <= 1e-17 * abs(s):
            break
    return -EULER_GAMMA - np.log(z) - s


@nb.njit(cache=True)
def _exp1_cf_scaled(z):
    """``e^z E1(z)`` by the even continued fraction 1/(z+1-) 1/(z+3-) 4/(z+5-) ... (A&S 5.1.22), modified Lentz."""
    tiny = 1e-300
    b = z + 1.0
    c = 1.0 / tiny + 0.0j
    d = 1.0 / b
    h = d
    for i in range(1, 1000):
        an = -float(i * i)
        b += 2.0
        q = an * d + b
        if q == 0:
            q = tiny
        d = 1.0 / q
        c = b + an / c
        if c == 0:
            c = tiny
        de = c * d
        h *= de
        if abs(de - 1.0) < 1e-16:
            break
    return h


@nb.njit(cache=True)
def _exp1_asymptotic_scaled(z):
    """``e^z E1(z) ~ (1/z) sum_n (-1)^n n!/z^n`` (A&S 5.1.51), truncated at the smallest term; for |z| > 36."""
    s = 1.0 + 0.0j
    t = 1.0 + 0.0j
    nmax = int(abs(z))
    for n in range(1, nmax):
        t = -t * n / z
        s += t
        if abs(t) < 1e-17 * abs(s):
            break
    return s / z


@nb.njit(cache=True)
def _exp1_scaled(z):
    """Return ``e^z E1(z)`` for complex ``z != 0`` (principal branch, cut on the negative real axis, upper side at Im z = 0).

    Regions (chosen from measured accuracy against mpmath, all < 2e-14
    relative): power series for |z| <= 2, for arg z in 135-180 degrees (no
    cancellation there) up to |z| = 20 (36 within 17 degrees of the negative
    axis, where the continued fraction converges slowly), and for 90-135
    degrees up to |z| = 6; continued fraction elsewhere; asymptotic series for
    |z| > 36 within 45 degrees of the negative real axis.
    """
    x = z.real
    y = abs(z.imag)
    r = abs(z)
    if r <= 2.0:
        return np.exp(z) * _exp1_series(z)
    if x < 0.0:
        if y <= -x:
            if r > 36.0:
                return _exp1_asymptotic_scaled(z)
            if r <= 20.0 or y <= -0.3 * x:
                return np.exp(z) * _exp1_series(z)
        elif r <= 6.0:
            return np.exp(z) * _exp1_series(z)
    return _exp1_cf_scaled(z)


@nb.njit(cache=True)
def _exp1_scalar(z):
    x = z.real
    y = abs(z.imag)
    r = abs(z)
    if r <= 2.0 or (x < 0.0 and ((y <= -x and r <= 36.0 and (r <= 20.0 or y <= -0.3 * x)) or (y > -x and r <= 6.0))):
        return _exp1_series(z)
    return np.exp(-z) * _exp1_scaled(z)


@nb.njit(cache=True)
def _exp1_array(z, out):
    for i in range(z.size):
        out[i] = _exp1_scalar(z[i])


def exp1(z):
    """Exponential integral ``E1(z) = int_z^inf e^-t / t dt`` for complex arguments (numba).

    Parameters
    ----------
    z : array_like of complex
        Arguments, nonzero.  The branch cut is the negative real axis; on it
        (``Im z == +0``) the value from above, ``-Ei(-z) - i pi``, is returned,
        like ``scipy.special.exp1``.

    Returns
    -------
    numpy.ndarray of complex
        E1(z), relative error < ~1e-14 (series, continued fraction, asymptotic
        expansion; Abramowitz & Stegun 1964, 5.1.11, 5.1.22, 5.1.51).
    """
    z = np.asarray(z, dtype=complex)
    if np.any(z == 0) or not np.all(np.isfinite(z)):
        raise ValueError("exp1 needs finite, nonzero arguments")
    flat = np.ascontiguousarray(z.ravel())
    out = np.empty_like(flat)
    _exp1_array(flat, out)
    return out.reshape(z.shape)[()]


@nb.njit(cache=True)
def _wave_FH(w):
    """Return ``F(w) = e^w (E1(w) + i pi)`` and ``H(w) = F(w) + ln w + gamma`` for Re w <= 0, Im w >= 0.

    ``H`` is continuous at w = 0 (``H ~ -(w ln w)``), which is what is
    integrated numerically once the ``ln r1`` singularity has been taken out.
    """
    r = abs(w)
    if r == 0.0:
        return complex(0.0, 0.5 * math.pi), complex(0.0, math.pi)
    if r <= 2.0:
        # H = e^w (E1 + ln w + gamma + i pi) - (e^w - 1)(ln w + gamma), the
        # bracket being the entire part of the series: no cancellation at small w.
        s = 0.0j
        t = 1.0 + 0.0j
        for n in range(1, 60):
            t = t * (-w) / n
            d = t / n
            s += d
            if abs(d) <= 1e-17 * abs(s):
                break
        ew = np.exp(w)
        lw = np.log(w) + EULER_GAMMA
        H = ew * (complex(0.0, math.pi) - s) - (ew - 1.0) * lw
        F = H - lw
        return F, H
    F = _exp1_scaled(w) + complex(0.0, math.pi) * np.exp(w)
    H = F + np.log(w) + EULER_GAMMA
    return F, H


# Taylor tables of F(w) = e^w (E1(w) + i pi) in the second quadrant, for speed.
# F' = F - 1/w gives the Taylor coefficients about a centre w0 by the stable
# recursion c_n = c_{n-1}/n + (-1)^n / (n w0^n); within a cell |w - w0| <= 0.21 |w0|,
# so 20 terms reach ~1e-15.  Coarse cells (0.5) cover [-24, 0] x [0, 24], fine
# cells (0.125) cover [-2, 0] x [0, 2]; |w| < 0.5 uses the power series.
_TAY_N = 20
_COARSE_H = 0.5
_COARSE_N = 48
_FINE_H = 0.125
_FINE_N = 16


@nb.njit(cache=True)
def _taylor_table(x0, h, n, nterms, of_h=False):
    """Taylor coefficients of F(w) (or, ``of_h``, of H(w) = F(w) + ln w + gamma) about the centres of an n x n
    grid of cells of size h from (x0, 0): F' = F - 1/w gives the recursion of F's coefficients, and H' = F makes
    H's m-th coefficient F's (m-1)-th over m."""
    tab = np.empty((n, n, nterms), np.complex128)
    for ix in range(n):
        for iy in range(n):
            w0 = complex(x0 + (ix + 0.5) * h, (iy + 0.5) * h)
            F, H = _wave_FH(w0)
            c = F
            tab[ix, iy, 0] = H if of_h else F
            p = 1.0 + 0.0j
            for m in range(1, nterms):
                if of_h:
                    tab[ix, iy, m] = c / m
                p = p * (-1.0 / w0)
                c = c / m + p / m
                if not of_h:
                    tab[ix, iy, m] = c
    return tab


_TAB_COARSE = _taylor_table(-_COARSE_H * _COARSE_N, _COARSE_H, _COARSE_N, _TAY_N)
_TAB_FINE = _taylor_table(-_FINE_H * _FINE_N, _FINE_H, _FINE_N, _TAY_N)


@nb.njit(cache=True)
def _wave_F_fast(w, tc, tf):
    """F(w) for Re w <= 0, Im w >= 0 from the Taylor tables (fallback: _wave_FH)."""
    x = w.real
    y = w.imag
    r2 = x * x + y * y
    if r2 < 0.25:
        return _wave_FH(w)[0]
    if x >= -2.0 and y <= 2.0:
        ix = int((x + 2.0) / 0.125)
        iy = int(y / 0.125)
        if ix > 15:
            ix = 15
        if iy > 15:
            iy = 15
        hx = x - (-2.0 + (ix + 0.5) * 0.125)
        hy = y - (iy + 0.5) * 0.125
        tab = tf
    elif x >= -24.0 and y <= 24.0:
        ix = int((x + 24.0) / 0.5)
        iy = int(y / 0.5)
        if ix > 47:
            ix = 47
        if iy > 47:
            iy = 47
        hx = x - (-24.0 + (ix + 0.5) * 0.5)
        hy = y - (iy + 0.5) * 0.5
        tab = tc
    else:
        return _wave_FH(w)[0]
    hh = complex(hx, hy)
    acc = tab[ix, iy, _TAY_N - 1]
    for m in range(_TAY_N - 2, -1, -1):
        acc = acc * hh + tab[ix, iy, m]
    return acc


@nb.njit(cache=True)
def _wave_F_fast_array(w, out, tc, tf):
    for i in range(w.size):
        out[i] = _wave_F_fast(w[i], tc, tf)


@nb.njit(cache=True)
def _wave_F_array(w, out):
    for i in range(w.size):
        out[i] = _wave_FH(w[i])[0]


def wave_function_F(w):
    """``F(w) = e^w (E1(w) + i pi)`` for ``Re w <= 0, Im w >= 0`` (complex array in, complex array out).

    ``PV int_0^inf exp(k s)/(k - nu) dk = F(nu s)`` for ``Re s < 0, Im s >= 0``;
    with ``s = Y + i|X|`` its real part is the principal-value wave integral of
    the 2D deep-water source (Wehausen & Laitone 1960, section 13).
    """
    w = np.asarray(w, dtype=complex)
    if np.any(w.real > 0) or np.any(w.imag < 0):
        raise ValueError("wave_function_F is defined for Re w <= 0 and Im w >= 0")
    flat = np.ascontiguousarray(w.ravel())
    out = np.empty_like(flat)
    _wave_F_array(flat, out)
    return out.reshape(w.shape)[()]


# --------------------------------------------------------------------------- pointwise Green functions


def _check_nu(nu):
    nu = float(nu)
    if not (np.isfinite(nu) and nu > 0):
        raise ValueError(f"nu = omega^2/g must be finite and > 0 1/m, got {nu!r}")
    return nu


@nb.njit(cache=True)
def _green_deep_point(y, z, eta, zeta, nu):
    X = y - eta
    Y = z + zeta
    Zm = z - zeta
    r2 = X * X + Zm * Zm
    r12 = X * X + Y * Y
    sg = 1.0 if X >= 0 else -1.0
    w = complex(nu * Y, nu * abs(X))
    F, H = _wave_FH(w)
    Fp = F - 1.0 / w
    ey = math.exp(nu * Y)
    c = math.cos(nu * X)
    s = math.sin(nu * X)
    G = _INV_2PI * 0.5 * math.log(r2 / r12) - _INV_PI * F.real - 1j * ey * c
    Gy = _INV_2PI * (X / r2 - X / r12) + _INV_PI * nu * sg * Fp.imag + 1j * nu * ey * s
    Gz = _INV_2PI * (Zm / r2 - Y / r12) - _INV_PI * nu * Fp.real - 1j * nu * ey * c
    return G, Gy, Gz


@nb.njit(cache=True)
def _green_deep_array(y, z, eta, zeta, nu, G, Gy, Gz):
    for i in range(y.size):
        G[i], Gy[i], Gz[i] = _green_deep_point(y[i], z[i], eta[i], zeta[i], nu)


def _prepare_points(y, z, eta, zeta, water_depth=np.inf):
    y, z, eta, zeta = (np.asarray(a, dtype=float) for a in (y, z, eta, zeta))
    y, z, eta, zeta = np.broadcast_arrays(y, z, eta, zeta)
    shape = y.shape
    arrs = [np.ascontiguousarray(a.ravel()) for a in (y, z, eta, zeta)]
    if not all(np.all(np.isfinite(a)) for a in arrs):
        raise ValueError("Green function points must be finite")
    tol = 1e-12 * max(1.0, float(np.max(np.abs(np.concatenate(arrs)), initial=0.0)))
    if np.any(arrs[1] > tol) or np.any(arrs[3] > tol):
        raise ValueError("field and source points must lie in the fluid, z <= 0")
    if np.isfinite(water_depth) and (np.any(arrs[1] < -water_depth - tol) or np.any(arrs[3] < -water_depth - tol)):
        raise ValueError(f"field and source points must lie above the sea bed z = -{water_depth}")
    same = (arrs[0] == arrs[2]) & (arrs[1] == arrs[3])
    if np.any(same):
        raise ValueError("field point coincides with the source point (log singularity)")
    return shape, arrs


def green_deep(y, z, eta, zeta, nu):
    """Deep-water 2D free-surface Green function and its gradient (Wehausen & Laitone 1960, eq. 13.17).

    Parameters
    ----------
    y, z : array_like
        Field point, m (z <= 0).
    eta, zeta : array_like
        Source point, m (zeta <= 0).  All four are broadcast together.
    nu : float
        Deep-water wavenumber omega^2/g, 1/m, > 0.

    Returns
    -------
    G, G_y, G_z : numpy.ndarray of complex
        Potential (m^0 per unit source strength: the source has unit flux,
        ``G ~ (1/2pi) ln r``) and its derivatives with respect to the field
        point, 1/m.  ``G ~ -i exp(nu z + nu zeta) exp(i nu |y - eta|)`` far away.
    """
    nu = _check_nu(nu)
    shape, (y, z, eta, zeta) = _prepare_points(y, z, eta, zeta)
    out = [np.empty(y.size, complex) for _ in range(3)]
    _green_deep_array(y, z, eta, zeta, nu, *out)
    return tuple(o.reshape(shape)[()] for o in out)


def _check_depth(water_depth):
    d = float(water_depth)
    if not (d > 0) or np.isnan(d):
        raise ValueError(f"water_depth must be > 0 m (np.inf for deep water), got {water_depth!r}")
    return d


def green_finite_depth_series(y, z, eta, zeta, nu, water_depth, n_terms=None):
    """Finite-depth 2D Green function by John's (1950) eigenfunction series, and its gradient.

    ``G = -i cosh k(z+d) cosh k(zeta+d) e^{ik|X|} / (2 k N0)
    - sum_m cos kappa_m(z+d) cos kappa_m(zeta+d) e^{-kappa_m |X|} / (2 kappa_m N_m)``,
    ``N0 = (d/2)(1 + sinh 2kd / 2kd)``, ``N_m = (d/2)(1 + sin 2 kappa_m d / 2 kappa_m d)``,
    with k the real root of ``nu = k tanh kd`` and kappa_m those of
    ``nu = -kappa tan kappa d``.  Converges like ``exp(-m pi |X| / d)``: not
    usable at X = 0; used as an independent check of :func:`green_finite_depth`.

    Parameters
    ----------
    y, z, eta, zeta : array_like
        Field and source points, m, broadcast together; ``y != eta``.
    nu : float
        omega^2/g, 1/m.
    water_depth : float
        d, m (finite).
    n_terms : int, optional
        Number of evanescent terms; default enough for 1e-15 at the smallest |X|.

    Returns
    -------
    G, G_y, G_z : numpy.ndarray of complex
    """
    nu = _check_nu(nu)
    d = _check_depth(water_depth)
    if not np.isfinite(d):
        raise ValueError("the eigenfunction series needs a finite water_depth")
    shape, (y, z, eta, zeta) = _prepare_points(y, z, eta, zeta, d)
    X = y - eta
    ax = np.abs(X)
    if np.any(ax == 0):
        raise ValueError("the eigenfunction series does not converge at y == eta")
    if n_terms is None:
        n_terms = int(np.ceil(36.0 * d / (np.pi * ax.min()))) + 2
        if n_terms > 200000:
            raise ValueError("|y - eta| too small for the eigenfunction series")
    omega1 = np.sqrt(nu)  # with g = 1 the dispersion relations read nu = k tanh kd
    k = float(wavenumber(omega1, d, g=1.0))
    kap = evanescent_wavenumbers(omega1, d, n_terms, g=1.0)
    sg = np.sign(X)
    kd = k * d
    # cosh k(z+d) cosh k(zeta+d) / (2 k N0), overflow-free
    e2 = np.exp(-2 * kd)
    den0 = kd * e2 + 0.25 * (1 - e2 * e2)  # 2 k N0 exp(-2kd)
    cz = 0.5 * (np.exp(k * z) + np.exp(-k * (z + 2 * d)))
    sz = 0.5 * (np.exp(k * z) - np.exp(-k * (z + 2 * d)))
    cs = 0.5 * (np.exp(k * zeta) + np.exp(-k * (zeta + 2 * d)))
    ph = np.exp(1j * k * ax)
    g0 = -1j * cs * ph / den0
    G = g0 * cz
    Gy = g0 * cz * 1j * k * sg
    Gz = g0 * sz * k
    twoN = kap * d + 0.5 * np.sin(2 * kap * d)  # 2 kappa N_m
    for km, tn in zip(kap, twoN):
        cm = np.cos(km * (zeta + d)) * np.exp(-km * ax) / tn
        G = G - cm * np.cos(km * (z + d))
        Gy = Gy + cm * np.cos(km * (z + d)) * km * sg
        Gz = Gz + cm * np.sin(km * (z + d)) * km
    return G.reshape(shape)[()], Gy.reshape(shape)[()], Gz.reshape(shape)[()]


# --------------------------------------------------------------------------- finite depth: wavenumber integral


@functools.lru_cache(maxsize=32)
def _gauss_legendre(n):
    x, w = np.polynomial.legendre.leggauss(n)
    x.flags.writeable = False
    w.flags.writeable = False
    return x, w


def gauss_legendre(n):
    """Gauss-Legendre nodes and weights on [-1, 1] (``numpy.polynomial.legendre.leggauss``, cached, read-only)."""
    return _gauss_legendre(int(n))


def finite_depth_nodes(nu, water_depth, width, n_per_piece=10, tail=32.0):
    """Quadrature in k for the finite-depth correction D (see module docstring).

    Gauss-Legendre pieces on [0, nu], [nu, k0], [k0, K] (poles at the piece
    ends, never at a node), each piece no longer than ``min(2/d, 4/width)``
    (the integrand is analytic within ~pi/2d of the real axis and oscillates
    like cos(k X) with |X| <= width); by default K = k0 + 32/d where the
    integrand has decayed like exp(-k d) below 1e-14.

    Parameters
    ----------
    nu : float
        omega^2/g, 1/m.
    water_depth : float
        d, m.
    width : float
        Largest horizontal distance |y - eta| the factors will be used for, m.
    n_per_piece : int, default 10
        Gauss points per piece.
    tail : float, default 32
        The integral stops at ``K = k0 + tail/d`` (``(tail + 8)/d`` without poles); the
        integrand has decayed there like ``exp(-tail)``.

    Returns
    -------
    dict
        ``k, w`` nodes and weights (1/m); ``k0``; ``alpha0`` residue of the
        finite-depth kernel at k0; ``lam0, lamnu`` the pole-subtraction
        coefficients; ``c0`` the constant term; ``a, b`` node coefficients;
        ``poles`` False when k0 d is so large that the poles lie beyond K.
    """
    nu = _check_nu(nu)
    d = _check_depth(water_depth)
    width = max(float(width), 1e-12 * d)
    k0 = float(wavenumber(np.sqrt(nu), d, g=1.0))
    lmax = min(2.0 / d, 4.0 / width)
    xg, wg = gauss_legendre(n_per_piece)
    poles = k0 * d < 40.0
    # All nodes are kept as offsets delta = k - k0 from the pole k0, so that the
    # kernel denominators near the two (possibly nearly coincident) poles are
    # computed without cancellation: k0 - nu = f0 = (k0 + nu) exp(-2 k0 d) exactly
    # by the dispersion relation.
    f0 = (k0 + nu) * np.exp(-2 * k0 * d)
    if poles:
        kmax = k0 + tail / d
        segments = [(-k0, -f0), (-f0, 0.0)] if f0 > 1e-12 * k0 else [(-k0, 0.0)]
        lo = 0.0
        while lo < kmax - k0:
            # graded near the origin: the kernel has a pole at k = -k0
            hi = min(kmax - k0, lo + min(lmax, 2 * k0 + lo))
            segments.append((lo, hi))
            lo = hi
    else:
        kmax = (tail + 8.0) / d
        segments = [(-k0, kmax - k0)]
    starts, ends = [], []
    for lo, hi in segments:
        m = max(1, int(np.ceil((hi - lo) / lmax)))
        e = np.linspace(lo, hi, m + 1)
        e[0], e[-1] = lo, hi
        starts.append(e[:-1])
        ends.append(e[1:])
    p0 = np.concatenate(starts)[:, None]
    p1 = np.concatenate(ends)[:, None]
    half = 0.5 * (p1 - p0)
    # offsets measured from the nearer end, for relative accuracy next to a pole
    delta = np.where(xg[None, :] < 0, p0 + half * (1 + xg[None, :]), p1 - half * (1 - xg[None, :])).ravel()
    w = (half * wg[None, :]).ravel()
    k = k0 + delta
    e2d = np.exp(-2 * delta * d)
    # Delta(k) = (k - nu) - (k + nu) e^{-2kd} = delta + f0 - (k + nu) e^{-2kd}
    dk = delta - f0 * (np.expm1(-2 * delta * d) + delta / (k0 + nu) * e2d)
    kmnu = delta + f0  # k - nu
    # a(k) cosh k(z+d) cosh k(zeta+d) = A(k) [e^{-kd} cosh k(z+d)] [e^{-kd} cosh k(zeta+d)]
    a = 2.0 * (k + nu) / (k * dk)
    b = (k + nu) / (2.0 * k * kmnu)
    out = {"k": k, "w": w, "k0": k0, "nu": nu, "d": d, "a": a, "b": b, "poles": poles, "kmax": kmax}
    out["c0"] = float(np.sum(w * np.exp(-k * d) / (2 * k)))
    if poles:
        e20 = np.exp(-2 * k0 * d)
        ddelta = 1.0 - e20 + 2.0 * d * (k0 + nu) * e20
        out["alpha0"] = 2.0 * (k0 + nu) / (k0 * ddelta)
        out["lam0"] = float(np.log((kmax - k0) / k0) - np.sum(w / delta))
        out["lamnu"] = float(np.log((kmax - nu) / nu) - np.sum(w / kmnu))
    return out


def _scaled_cosh(k, z, d):
    """``e^{-kd} cosh k(z+d)`` and ``e^{-kd} sinh k(z+d)`` (bounded by 1 for -d <= z <= 0)."""
    ez = np.exp(k * z)
    em = np.exp(-k * (z + 2 * d))
    return 0.5 * (ez + em), 0.5 * (ez - em)


def finite_depth_correction_factors(nodes, y, z, normals=None):
    """Field-point factors of the finite-depth correction D at points (y, z).

    D(field, source) = -(1/pi) Re[ sum_n P_n(field) c_n Q_n(source) ] - (1/pi) c0
    - i Re[ sum_{n in poles} P_n(field) c'_n Q_n(source) ],
    with ``P = e^{iky} C(z)`` for the 'cosh' family and ``e^{iky} e^{kz}`` for
    the 'exp' family and ``Q`` their source-side counterparts
    (:func:`_source_factors`).  Returns the factor matrices of the potential
    and of the gradient components (and of the normal derivative if
    ``normals`` is given), shapes (n_points, n_columns).
    """
    k = nodes["k"]
    d = nodes["d"]
    kk = [k]
    if nodes["poles"]:
        kk.append(np.array([nodes["k0"]]))
    kc = np.concatenate(kk)  # cosh family: nodes (+ k0)
    ke = np.concatenate([k, [nodes["nu"]]]) if nodes["poles"] else k  # exp family: nodes (+ nu)
    y = np.asarray(y, float)[:, None]
    z = np.asarray(z, float)[:, None]
    ph_c = np.exp(1j * kc * y)
    C, Sh = _scaled_cosh(kc, z, d)
    ph_e = np.exp(1j * ke * y)
    E = np.exp(ke * z)
    P = np.concatenate([ph_c * C, ph_e * E], axis=1)
    Py = np.concatenate([1j * kc * ph_c * C, 1j * ke * ph_e * E], axis=1)
    Pz = np.concatenate([kc * ph_c * Sh, ke * ph_e * E], axis=1)
    if normals is None:
        return P, Py, Pz
    n = np.asarray(normals, float)
    return P, Py, Pz, n[:, 0:1] * Py + n[:, 1:2] * Pz


def _expm1_over_x(x):
    """(e^x - 1)/x for complex x, accurate near 0 (Taylor series below |x| = 0.05, error < 1e-16)."""
    out = np.empty_like(x)
    small = np.abs(x) < 0.05
    xs = x[small]
    acc = np.ones_like(xs)
    term = np.ones_like(xs)
    for m in range(2, 10):
        term = term * xs / m
        acc = acc + term
    out[small] = acc
    xl = x[~small]
    out[~small] = (np.exp(xl) - 1.0) / xl
    return out


def _source_factors(nodes, a, b):
    """Panel integrals of the source-side factors ``e^{-ik eta} C(zeta)`` and ``e^{-ik eta} e^{k zeta}``.

    Exact integrals of exponentials of a linear function along each straight
    panel A -> B.  Returns Q (n_columns, n_panels) and the panel lengths.
    """
    k = nodes["k"]
    d = nodes["d"]
    kc = np.concatenate([k, [nodes["k0"]]]) if nodes["poles"] else k
    ke = np.concatenate([k, [nodes["nu"]]]) if nodes["poles"] else k
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    t = b - a
    ell = np.hypot(t[:, 0], t[:, 1])
    ty = (t[:, 0] / ell)[None, :]
    tz = (t[:, 1] / ell)[None, :]
    ay = a[:, 0][None, :]
    az = a[:, 1][None, :]
    L = ell[None, :]

    def integral(kv, sz, shift):
        kv = kv[:, None]
        # integrand exp(-i k eta + sz k (zeta + shift)), eta = ay + s ty, zeta = az + s tz
        c = kv * (-1j * ty + sz * tz)
        c0 = -1j * kv * ay + sz * kv * (az + shift)
        return np.exp(c0) * L * _expm1_over_x(c * L)

    Qc = 0.5 * (integral(kc, 1.0, 0.0) + integral(kc, -1.0, 2 * d))
    Qe = integral(ke, 1.0, 0.0)
    return np.concatenate([Qc, Qe], axis=0), ell


@nb.njit(cache=True)
def _expm1_over_x_scalar(x):
    """(e^x - 1)/x for complex x, Taylor series below |x| = 0.05 (error < 1e-16)."""
    if abs(x) < 0.05:
        acc = 1.0 + 0.0j
        term = 1.0 + 0.0j
        for m in range(2, 10):
            term = term * x / m
            acc += term
        return acc
    return (np.exp(x) - 1.0) / x


@nb.njit(cache=True)
def _fd_field_column(A, i, n, M, col, c, s, C, Sh, k, nyi, nzi):
    A[i, col] = c * C
    A[i, M + col] = s * C
    # d/dn of e^{iky} C(z): k e^{iky} (i n_y C + n_z Sh)
    gr = k * nzi * Sh
    gi = k * nyi * C
    A[n + i, col] = c * gr - s * gi
    A[n + i, M + col] = s * gr + c * gi


@nb.njit(cache=True)
def _fd_panel_integral(gA, gB, c, ell):
    """``int_0^ell g(s) ds`` for ``g = gA e^{c s}``, ``gB = g(ell)``: ``(gB - gA)/c``, or its Taylor form for small c ell."""
    x = c * ell
    if abs(x) < 0.05:
        return gA * ell * _expm1_over_x_scalar(x)
    return (gB - gA) / c


@nb.njit(cache=True)
def _finite_depth_real_factors(py, pz, ny, nz, ay, az, by, bz, kc, ke, poles, cr, d, A, B, Qpole):
    """Real factor matrices of the finite-depth correction, ``D = -(1/pi) A @ B`` (:func:`panel_influence`).

    Columns m < nc: the 'cosh' family at kc[m], then the 'exp' family at ke (both families share
    the quadrature nodes; with ``poles`` the last column of each is k0 and nu respectively).  Rows
    of A: field points 0..n-1 (potential factor P) then n..2n-1 (normal-derivative factor);
    ``A = [Re P, Im P]``, ``B = [cr Re Q; -cr Im Q]`` so that ``A @ B = Re(P diag(cr) Q)``.
    The source factors Q are exact integrals of exponentials along each panel; end values are
    shared by consecutive panels with a common vertex.  Qpole gets the pole columns' Q.
    """
    n = py.size
    npan = ay.size
    nc = kc.size
    ne = ke.size
    M = nc + ne
    nk = nc - 1 if poles else nc
    # the wavenumbers in use: the nodes, then (poles) k0 and nu
    nw = nk + 2 if poles else nk
    kw = np.empty(nw)
    kw[:nk] = kc[:nk]
    if poles:
        kw[nk] = kc[nc - 1]
        kw[nk + 1] = ke[ne - 1]
    e2kd = np.exp(-2.0 * d * kw)
    for i in range(n):
        y = py[i]
        z = pz[i]
        nyi = ny[i]
        nzi = nz[i]
        for m in range(nw):
            k = kw[m]
            ez = math.exp(k * z)
            c = math.cos(k * y)
            s = math.sin(k * y)
            if m < nk or m == nk:
                em = e2kd[m] / ez  # e^{-k (z + 2d)}
                col = m if m < nk else nc - 1
                _fd_field_column(A, i, n, M, col, c, s, 0.5 * (ez + em), 0.5 * (ez - em), k, nyi, nzi)
            if m < nk or m == nk + 1:
                col = nc + m if m < nk else M - 1
                _fd_field_column(A, i, n, M, col, c, s, ez, ez, k, nyi, nzi)
    g1 = np.empty(nw, np.complex128)  # e^{k zeta - i k eta} at the previous panel's end
    g2 = np.empty(nw, np.complex128)  # e^{-k (zeta + 2d) - i k eta}
    for j in range(npan):
        ty = by[j] - ay[j]
        tz = bz[j] - az[j]
        ell = math.sqrt(ty * ty + tz * tz)
        ty /= ell
        tz /= ell
        shared = j > 0 and ay[j] == by[j - 1] and az[j] == bz[j - 1]
        for m in range(nw):
            k = kw[m]
            if shared:
                gA1 = g1[m]
                gA2 = g2[m]
            else:
                ph = complex(math.cos(k * ay[j]), -math.sin(k * ay[j]))
                e1 = math.exp(k * az[j])
                gA1 = ph * e1
                gA2 = ph * (e2kd[m] / e1)
            ph = complex(math.cos(k * by[j]), -math.sin(k * by[j]))
            e1 = math.exp(k * bz[j])
            gB1 = ph * e1
            gB2 = ph * (e2kd[m] / e1)
            g1[m] = gB1
            g2[m] = gB2
            q1 = _fd_panel_integral(gA1, gB1, complex(k * tz, -k * ty), ell)
            if m < nk or m == nk:
                q2 = _fd_panel_integral(gA2, gB2, complex(-k * tz, -k * ty), ell)
                qc = 0.5 * (q1 + q2)  # e^{-kd} cosh k(zeta + d) = (e^{k zeta} + e^{-k(zeta + 2d)}) / 2
                col = m if m < nk else nc - 1
                B[col, j] = cr[col] * qc.real
                B[M + col, j] = -cr[col] * qc.imag
                if m == nk:
                    Qpole[0, j] = qc
            if m < nk or m == nk + 1:
                col = nc + m if m < nk else M - 1
                B[col, j] = cr[col] * q1.real
                B[M + col, j] = -cr[col] * q1.imag
                if m == nk + 1:
                    Qpole[1, j] = q1


def _column_coefficients(nodes):
    """Real coefficients of the PV part and of the imaginary (residue) part, per factor column."""
    nk = nodes["k"].size
    poles = nodes["poles"]
    cr_c = nodes["w"] * nodes["a"]
    cr_e = -nodes["w"] * nodes["b"]
    if poles:
        cr_c = np.concatenate([cr_c, [nodes["alpha0"] * nodes["lam0"]]])
        cr_e = np.concatenate([cr_e, [-nodes["lamnu"]]])
    cr = np.concatenate([cr_c, cr_e])
    ci = np.zeros_like(cr)
    if poles:
        ci[nk] = nodes["alpha0"]  # +alpha0 C C cos(k0 X) residue
        ci[-1] = -1.0  # -e^{nu Y} cos(nu X) residue of the deep kernel
    return cr, ci


def green_finite_depth(y, z, eta, zeta, nu, water_depth):
    """Finite-depth 2D free-surface Green function and gradient, accurate everywhere in the fluid.

    ``G = G_inf(nu) + (1/2pi) ln(r2/d) + D`` (see module docstring): the deep
    water function (source, free-surface image, deep wave part with E1), the
    image in the sea bed, and a smooth wavenumber integral D evaluated by
    Gauss quadrature with the poles at k0 and nu subtracted.  Valid at
    ``y == eta`` and on z = 0 and z = -d, unlike the eigenfunction series.

    Parameters
    ----------
    y, z, eta, zeta : array_like
        Field and source points, m, with -d <= z, zeta <= 0.
    nu : float
        omega^2/g, 1/m.
    water_depth : float
        d, m; ``np.inf`` returns :func:`green_deep`.

    Returns
    -------
    G, G_y, G_z : numpy.ndarray of complex
    """
    nu = _check_nu(nu)
    d = _check_depth(water_depth)
    if not np.isfinite(d):
        return green_deep(y, z, eta, zeta, nu)
    shape, (y, z, eta, zeta) = _prepare_points(y, z, eta, zeta, d)
    G = np.empty(y.size, complex)
    Gy = np.empty_like(G)
    Gz = np.empty_like(G)
    _green_deep_array(y, z, eta, zeta, nu, G, Gy, Gz)
    X = y - eta
    Zb = z + zeta + 2 * d
    r22 = X * X + Zb * Zb
    G += _INV_2PI * 0.5 * np.log(r22 / d**2)
    Gy += _INV_2PI * X / r22
    Gz += _INV_2PI * Zb / r22
    width = float(np.max(np.abs(X), initial=0.0))
    nodes = finite_depth_nodes(nu, d, width)
    cr, ci = _column_coefficients(nodes)
    k = nodes["k"]
    kc = np.concatenate([k, [nodes["k0"]]]) if nodes["poles"] else k
    ke = np.concatenate([k, [nodes["nu"]]]) if nodes["poles"] else k
    # pointwise: evaluate the separable sum element by element (same factors as the panel matrices)
    P, Py, Pz = finite_depth_correction_factors(nodes, y, z)
    Cs, _ = _scaled_cosh(kc, zeta[:, None], d)
    Qs = np.concatenate([np.exp(-1j * kc * eta[:, None]) * Cs, np.exp(-1j * ke * eta[:, None]) * np.exp(ke * zeta[:, None])], axis=1)
    for A, out in ((P, G), (Py, Gy), (Pz, Gz)):
        out += -_INV_PI * np.sum(A * Qs * cr[None, :], axis=1).real
        if nodes["poles"]:
            out += -1j * np.sum(A * Qs * ci[None, :], axis=1).real
    G += -_INV_PI * nodes["c0"]
    return G.reshape(shape)[()], Gy.reshape(shape)[()], Gz.reshape(shape)[()]


# --------------------------------------------------------------------------- panel integrals


@nb.njit(cache=True)
def _log_panel(px, pz, ay, az, by, bz, on_panel_pv):
    """Analytic integral of ln r over the segment A->B and its gradient at P.

    Returns (L, L_y, L_z).  With local coordinates xi along t = (B-A)/l and
    h along n = (-t_z, t_y): L = u1 ln rA - u2 ln rB - l + h theta, grad L =
    (ln rA - ln rB) t + theta n, theta the signed angle subtended by the panel.
    ``on_panel_pv``: P on the panel gives theta = 0 (principal value).
    """
    ty = by - ay
    tz = bz - az
    ell = math.sqrt(ty * ty + tz * tz)
    ty /= ell
    tz /= ell
    ny = -tz
    nz = ty
    dy = px - ay
    dz = pz - az
    u1 = dy * ty + dz * tz
    h = dy * ny + dz * nz
    u2 = u1 - ell
    ra2 = u1 * u1 + h * h
    rb2 = u2 * u2 + h * h
    la = 0.5 * math.log(ra2) if ra2 > 0 else 0.0
    lb = 0.5 * math.log(rb2) if rb2 > 0 else 0.0
    if abs(h) <= 1e-13 * ell:
        theta = 0.0  # on the panel's line: 0 outside, principal value inside
        h = 0.0
    else:
        theta = math.atan2(h * ell, h * h + u1 * u2)
    L = (u1 * la if ra2 > 0 else 0.0) - (u2 * lb if rb2 > 0 else 0.0) - ell + h * theta
    dl = la - lb
    return L, dl * ty + theta * ny, dl * tz + theta * nz


@nb.njit(cache=True)
def _rankine_kernel(py, pz, ay, az, by, bz, depth, out):
    """out[c, i, j] for c = (L, Ly, Lz) of the source, its free-surface image and (finite depth) sea-bed image."""
    nr = py.size
    npan = ay.size
    for i in range(nr):
        for j in range(npan):
            L, Ly, Lz = _log_panel(py[i], pz[i], ay[j], az[j], by[j], bz[j], True)
            out[0, i, j] = L
            out[1, i, j] = Ly
            out[2, i, j] = Lz
            L, Ly, Lz = _log_panel(py[i], pz[i], ay[j], -az[j], by[j], -bz[j], True)
            out[3, i, j] = L
            out[4, i, j] = Ly
            out[5, i, j] = Lz
            if depth < np.inf:
                L, Ly, Lz = _log_panel(py[i], pz[i], ay[j], -2 * depth - az[j], by[j], -2 * depth - bz[j], True)
                out[6, i, j] = L
                out[7, i, j] = Ly
                out[8, i, j] = Lz


def log_panel_integrals(points, a, b):
    """Integral of ``ln r`` over straight panels and its gradient at field points (analytic).

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Field points (y, z), m.
    a, b : array_like, shape (p, 2)
        Panel end points, m.

    Returns
    -------
    L, L_y, L_z : numpy.ndarray, shape (n, p)
        ``int_panel ln|x - q| dl_q`` (m ln m) and its gradient with respect to
        the field point; for a point on the panel the gradient is the
        principal value (no normal component).
    """
    p = np.ascontiguousarray(np.asarray(points, float).reshape(-1, 2))
    a = np.ascontiguousarray(np.asarray(a, float).reshape(-1, 2))
    b = np.ascontiguousarray(np.asarray(b, float).reshape(-1, 2))
    out = np.zeros((6, p.shape[0], a.shape[0]))
    _rankine_kernel(p[:, 0].copy(), p[:, 1].copy(), a[:, 0].copy(), a[:, 1].copy(), b[:, 0].copy(), b[:, 1].copy(), np.inf, out)
    return out[0], out[1], out[2]


def _columns(*arrays):
    """The y and z columns of each (n, 2) array, contiguous, in order: the numba kernels' point arguments."""
    return [np.ascontiguousarray(x[:, i]) for x in arrays for i in (0, 1)]


def rankine_matrices(points, a, b, water_depth=np.inf):
    """Frequency-independent log-panel integrals of the source, its free-surface image and its sea-bed image.

    Returns an array (9, n, p) (rows 6-8 zero in deep water): for each of the
    three singularities, ``int ln r dl`` and its y and z gradient.  These are
    cached by the solver and reused over a frequency sweep.
    """
    p = np.asarray(points, float)
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    d = float(water_depth)
    out = np.zeros((9, p.shape[0], a.shape[0]))
    _rankine_kernel(*_columns(p, a, b), d, out)
    return out


_GAUSS_ORDERS = np.array([2, 3, 4, 6, 8, 12, 16, 24])
_GX = np.zeros((_GAUSS_ORDERS.size, _GAUSS_ORDERS.max()))
_GW = np.zeros_like(_GX)
for _o, _n in enumerate(_GAUSS_ORDERS):
    _x, _w = np.polynomial.legendre.leggauss(_n)
    _GX[_o, :_n] = 0.5 * (_x + 1.0)  # on [0, 1]
    _GW[_o, :_n] = 0.5 * _w


@nb.njit(cache=True)
def _seg_distance(px, pz, ay, az, by, bz):
    """Distance from P to segment A-B and the parameter t in [0, 1] of the closest point."""
    ty = by - ay
    tz = bz - az
    l2 = ty * ty + tz * tz
    t = ((px - ay) * ty + (pz - az) * tz) / l2
    if t < 0.0:
        t = 0.0
    elif t > 1.0:
        t = 1.0
    qy = ay + t * ty - px
    qz = az + t * tz - pz
    return math.sqrt(qy * qy + qz * qz), t


@nb.njit(cache=True)
def _order_index(s, osc, tol):
    """Smallest Gauss order whose error bounds rho^-2n (analytic, Bernstein ellipse) and (osc/2)^2n/(2n)! are < tol."""
    rho = s + math.sqrt(s * s + 1.0)
    for o in range(_GAUSS_ORDERS.size):
        n = _GAUSS_ORDERS[o]
        e1 = rho ** (-2.0 * n)
        # oscillation/decay over the panel: entire function, Taylor remainder bound
        e2 = 1.0
        x = 0.5 * osc
        for m in range(1, 2 * n + 1):
            e2 *= x / m
        if e1 < tol and e2 < tol:
            return o
    return _GAUSS_ORDERS.size - 1


@nb.njit(cache=True)
def _deep_regular_kernel(py, pz, ay, az, by, bz, nu, gx, gw, tol, tabc, tabf, S, Sy):
    """Gauss integrals over each panel of the smooth deep-water part.

    ``g = -(1/pi) Re H(w) - i e^{nu Y} cos(nu X)`` into S and
    ``g_y = (nu/pi) sgn(X) Im F(w) + i nu e^{nu Y} sin(nu X)`` into Sy;
    the z-derivative of the smooth part is ``nu g`` (caller).  The order grows
    as the field point approaches the panel's free-surface image; a panel
    whose image passes within 0.5 panel lengths is split at the closest point.
    """
    nr = py.size
    npan = ay.size
    for j in range(npan):
        ty = by[j] - ay[j]
        tz = bz[j] - az[j]
        ell = math.sqrt(ty * ty + tz * tz)
        for i in range(nr):
            # distance to the image panel (eta, -zeta)
            dist, tc = _seg_distance(py[i], -pz[i], ay[j], az[j], by[j], bz[j])
            s = 2.0 * dist / ell
            osc = 2.0 * nu * ell
            # the smooth part varies over the panel by ~ nu * ell: relax the
            # geometric tolerance accordingly at low frequency
            tol_ij = tol / min(1.0, 4.0 * nu * ell)
            split = s < 1.0 and tc > 1e-9 and tc < 1.0 - 1e-9
            acc = 0.0j
            accy = 0.0j
            nseg = 2 if split else 1
            for seg in range(nseg):
                if split:
                    t0 = 0.0 if seg == 0 else tc
                    t1 = tc if seg == 0 else 1.0
                    o = _GAUSS_ORDERS.size - 2
                else:
                    t0 = 0.0
                    t1 = 1.0
                    o = _order_index(s, osc, tol_ij)
                n = _GAUSS_ORDERS[o]
                sl = (t1 - t0) * ell
                for q in range(n):
                    t = t0 + (t1 - t0) * gx[o, q]
                    eta = ay[j] + t * ty
                    zeta = az[j] + t * tz
                    X = py[i] - eta
                    Y = pz[i] + zeta
                    wr = nu * Y
                    wi = nu * abs(X)
                    F = _wave_F_fast(complex(wr, wi), tabc, tabf)
                    rw2 = wr * wr + wi * wi
                    reH = F.real + (0.5 * math.log(rw2) + EULER_GAMMA if rw2 > 0.0 else 0.0)
                    ey = math.exp(nu * Y)
                    cx = math.cos(nu * X)
                    sx = math.sin(nu * X)
                    sg = 1.0 if X >= 0 else -1.0
                    wq = gw[o, q] * sl
                    acc += wq * complex(-_INV_PI * reH, -ey * cx)
                    accy += wq * complex(_INV_PI * nu * sg * F.imag, nu * ey * sx)
            S[i, j] = acc
            Sy[i, j] = accy


def deep_regular_panel_integrals(points, a, b, nu, tol=1e-9):
    """Gauss integrals of the smooth part of the deep-water Green function over panels.

    Returns ``(R, R_y, R_z)`` of shape (n_points, n_panels) such that
    ``int_panel G dl = (1/2pi)(L + L1) + (1/pi)(ln nu + gamma) l + R`` and
    ``grad int G dl = (1/2pi) grad(L + L1) + (0, (nu/pi)(L1 + (ln nu + gamma) l)) + (R_y, R_z)``
    with L, L1 the log integrals of the source and of its free-surface image.
    """
    nu = _check_nu(nu)
    p = np.asarray(points, float).reshape(-1, 2)
    a = np.asarray(a, float).reshape(-1, 2)
    b = np.asarray(b, float).reshape(-1, 2)
    S = np.empty((p.shape[0], a.shape[0]), complex)
    Sy = np.empty_like(S)
    _deep_regular_kernel(
        *_columns(p, a, b),
        nu, _GX, _GW, float(tol), _TAB_COARSE, _TAB_FINE, S, Sy,
    )
    return S, Sy, nu * S



# Cells of half the size of F's (0.25 on [-24, 0] x [0, 24], 0.0625 on [-2, 0] x [0, 2]): within a cell
# |w - w0| <= 0.097 |w0|, so 14 terms reach ~1e-14 (measured 1.3e-14 relative against exp1, tests/test_sections_speed.py).
_H_TAY_N = 14
_TABH_COARSE = _taylor_table(-24.0, 0.25, 96, _H_TAY_N, True)
_TABH_FINE = _taylor_table(-2.0, 0.0625, 32, _H_TAY_N, True)


def _small_w_coefficients(n=15):
    """Taylor coefficients of the entire P, Q in ``H(w) = P(w) + Q(w) ln w`` (|w| < 0.5).

    From A&S 5.1.11, ``H = e^w (i pi - s(w)) - (e^w - 1)(ln w + gamma)`` with
    ``s = sum_{n>=1} (-w)^n / (n n!)``: ``Q = 1 - e^w`` and
    ``P = e^w (i pi - s) - gamma (e^w - 1)``.  15 terms: remainder
    ``0.5^15/15! < 3e-17`` at |w| = 0.5.
    """
    fact = np.array([math.factorial(m) for m in range(n)], float)
    P = np.zeros(n, complex)
    Q = np.zeros(n, complex)
    for m in range(n):
        P[m] = 1j * math.pi / fact[m] - sum((-1.0) ** k / (k * fact[k] * fact[m - k]) for k in range(1, m + 1))
        if m >= 1:
            P[m] -= EULER_GAMMA / fact[m]
            Q[m] = -1.0 / fact[m]
    return P, Q


_SMALL_P, _SMALL_Q = _small_w_coefficients()


@nb.njit(cache=True)
def _wave_H_small(w, cp, cq):
    """H(w) for |w| < 0.5 as ``P(w) + Q(w) ln w`` (see :func:`_small_w_coefficients`); ``H(0) = i pi``."""
    n = cp.size
    ap = cp[n - 1]
    aq = cq[n - 1]
    for m in range(n - 2, -1, -1):
        ap = ap * w + cp[m]
        aq = aq * w + cq[m]
    if w == 0:
        return ap
    return ap + aq * np.log(w)


@nb.njit(cache=True)
def _wave_H_fast(w, tc, tf):
    """``H(w) = F(w) + ln w + gamma`` for Re w <= 0, Im w >= 0 (continuous at 0, ``H(0) = i pi``) from Taylor tables."""
    x = w.real
    y = w.imag
    if x * x + y * y < 0.25:
        return _wave_H_small(w, _SMALL_P, _SMALL_Q)
    if x >= -2.0 and y <= 2.0:
        ix = min(int((x + 2.0) * 16.0), 31)
        iy = min(int(y * 16.0), 31)
        hh = complex(x - (-2.0 + (ix + 0.5) * 0.0625), y - (iy + 0.5) * 0.0625)
        tab = tf
    elif x >= -24.0 and y <= 24.0:
        ix = min(int((x + 24.0) * 4.0), 95)
        iy = min(int(y * 4.0), 95)
        hh = complex(x - (-24.0 + (ix + 0.5) * 0.25), y - (iy + 0.5) * 0.25)
        tab = tc
    else:
        return _wave_FH(w)[1]
    acc = tab[ix, iy, _H_TAY_N - 1]
    for m in range(_H_TAY_N - 2, -1, -1):
        acc = acc * hh + tab[ix, iy, m]
    return acc


@nb.njit(cache=True)
def _deep_wave_kernel(py, pz, ay, az, by, bz, nu, tabc, tabf, S, Sy):
    """Closed-form panel integrals of the deep-water wave part (see :func:`deep_wave_panel_integrals`).

    Along a straight panel, on a piece where sgn(X) = s is constant, ``w = nu (Y + i s X)``
    is linear in the arc length q with ``dw/dq = nu (t_z - i s t_y)`` and ``dH/dw = F``, so
    ``int F dq = [H(w)] / (dw/dq)``; ``e^{nu (Y + i X)}`` is a product of a field and a
    source factor, so its integral is too.  A panel crossing the vertical through the field
    point (X = 0) is split there.  End values are shared by consecutive panels with a
    common vertex.
    """
    nr = py.size
    npan = ay.size
    icp = np.empty(npan, np.complex128)  # 1 / (dw/dq) for s = +1
    icm = np.empty(npan, np.complex128)  # for s = -1
    tyv = np.empty(npan)
    tzv = np.empty(npan)
    dg = np.empty(npan, np.complex128)  # int_panel e^{nu zeta - i nu eta} dq
    for j in range(npan):
        ty = by[j] - ay[j]
        tz = bz[j] - az[j]
        ell = math.sqrt(ty * ty + tz * tz)
        ty /= ell
        tz /= ell
        tyv[j] = ty
        tzv[j] = tz
        icp[j] = 1.0 / complex(nu * tz, -nu * ty)
        icm[j] = 1.0 / complex(nu * tz, nu * ty)
        gA = np.exp(complex(nu * az[j], -nu * ay[j]))
        gB = np.exp(complex(nu * bz[j], -nu * by[j]))
        dg[j] = (gB - gA) * icp[j]
    for i in range(nr):
        x0 = py[i]
        z0 = pz[i]
        f = np.exp(complex(nu * z0, nu * x0))
        HB = 0.0j
        for j in range(npan):
            XA = x0 - ay[j]
            YA = z0 + az[j]
            if j > 0 and ay[j] == by[j - 1] and az[j] == bz[j - 1]:
                HA = HB
            else:
                HA = _wave_H_fast(complex(nu * YA, nu * abs(XA)), tabc, tabf)
            XB = x0 - by[j]
            HB = _wave_H_fast(complex(nu * (z0 + bz[j]), nu * abs(XB)), tabc, tabf)
            Ie = f * dg[j]
            if XA * XB < 0.0:
                q = XA / tyv[j]  # X(q) = XA - q t_y = 0
                Hs = _wave_H_fast(complex(nu * (YA + q * tzv[j]), 0.0), tabc, tabf)
                if XA > 0.0:
                    IA = (Hs - HA) * icp[j]
                    IB = (HB - Hs) * icm[j]
                    IFs = IA - IB
                else:
                    IA = (Hs - HA) * icm[j]
                    IB = (HB - Hs) * icp[j]
                    IFs = IB - IA
                IF = IA + IB
            elif XA + XB >= 0.0:
                IF = (HB - HA) * icp[j]
                IFs = IF
            else:
                IF = (HB - HA) * icm[j]
                IFs = -IF
            S[i, j] = complex(-_INV_PI * IF.real, -Ie.real)
            Sy[i, j] = complex(_INV_PI * nu * IFs.imag, nu * Ie.imag)


def deep_wave_panel_integrals(points, a, b, nu):
    """Panel integrals of the wave part of the deep-water Green function, in closed form.

    With ``w = nu (Y + i|X|)`` and the free-surface image taken with the Rankine part,
    ``G = (1/2pi) ln(r/r1) + g``, ``g = -(1/pi) Re F(w) - i e^{nu Y} cos(nu X)``
    (Wehausen & Laitone 1960, eq. 13.17).  Since ``F = dH/dw`` with
    ``H = F + ln w + gamma`` (``F' = F - 1/w``), the integral of F along a straight
    panel is a difference of H at its ends (split where X changes sign); no quadrature.

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Field points (y, z), m, z <= 0.
    a, b : array_like, shape (p, 2)
        Panel end points, m, in the fluid.
    nu : float
        omega^2/g, 1/m.

    Returns
    -------
    W, W_y, W_z : numpy.ndarray of complex, shape (n, p)
        ``int_panel g dl`` (m) and its gradient with respect to the field point
        (``W_z = nu W``); so that ``int G dl = (1/2pi)(L - L1) + W``,
        ``d/dy int G dl = (1/2pi)(L_y + L1_y) + W_y`` and
        ``d/dz int G dl = (1/2pi)(L_z + L1_z) + W_z``, with L, L1 the log integrals
        of the source and of its image (:func:`rankine_matrices`).  Relative error
        ~1e-13 (that of the Taylor tables of F), growing like 1/(nu l) for panels
        much shorter than a wavelength (the end values nearly cancel).
    """
    nu = _check_nu(nu)
    p = np.asarray(points, float).reshape(-1, 2)
    a = np.asarray(a, float).reshape(-1, 2)
    b = np.asarray(b, float).reshape(-1, 2)
    W = np.empty((p.shape[0], a.shape[0]), complex)
    Wy = np.empty_like(W)
    _deep_wave_kernel(
        *_columns(p, a, b),
        nu, _TABH_COARSE, _TABH_FINE, W, Wy,
    )
    return W, Wy, nu * W


def _finite_depth_matrices(nodes, cr, ci, p, normals, a, b, dn_out):
    """Finite-depth correction D of the potential (returned) and of the normal derivative (``dn_out[0]``).

    Same sum as in :func:`panel_influence`'s general path, with the factor matrices built in
    one numba pass (:func:`_finite_depth_real_factors`) and one real matrix product.
    """
    k = nodes["k"]
    poles = nodes["poles"]
    kc = np.concatenate([k, [nodes["k0"]]]) if poles else k
    ke = np.concatenate([k, [nodes["nu"]]]) if poles else k
    n = p.shape[0]
    M = kc.size + ke.size
    A = np.empty((2 * n, 2 * M))
    B = np.empty((2 * M, a.shape[0]))
    Qpole = np.zeros((2, a.shape[0]), complex)
    _finite_depth_real_factors(*_columns(p, normals, a, b), kc, ke, bool(poles), np.ascontiguousarray(cr), float(nodes["d"]), A, B, Qpole)
    D = (-_INV_PI) * (A @ B)
    D = D.astype(complex)
    if poles:
        for m, c in ((kc.size - 1, ci[kc.size - 1]), (M - 1, ci[-1])):
            q = Qpole[0] if m == kc.size - 1 else Qpole[1]
            D.imag -= c * (np.outer(A[:, m], q.real) - np.outer(A[:, M + m], q.imag))
    ell = np.hypot(b[:, 0] - a[:, 0], b[:, 1] - a[:, 1])
    dn_out[0] = D[n:]
    return D[:n] - _INV_PI * nodes["c0"] * ell[None, :]


def panel_influence(points, a, b, nu, water_depth=np.inf, rankine=None, normals=None, tol=1e-9):
    """Potential and gradient at field points of unit-strength constant source panels.

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Field points (y, z), m, in the fluid (z <= 0).
    a, b : array_like, shape (p, 2)
        Panel end points, m.
    nu : float
        omega^2/g, 1/m.
    water_depth : float, default ``np.inf``
        m.
    rankine : numpy.ndarray, optional
        Precomputed :func:`rankine_matrices` for these points and panels
        (frequency independent; pass it to reuse it over a frequency sweep).
    normals : array_like, shape (n, 2), optional
        If given, return the normal derivative instead of the two gradient
        components (saves one matrix product in finite depth).
    tol : float
        Target error of the Gauss integration of the smooth part.

    Returns
    -------
    S, S_y, S_z : numpy.ndarray of complex, shape (n, p)
        ``int_panel G dl`` (m) and its gradient with respect to the field
        point (principal value on the panel itself; the +-1/2 jump of the
        normal derivative is *not* included).  With ``normals``: ``S, S_n``.
    """
    nu = _check_nu(nu)
    d = _check_depth(water_depth)
    p = np.asarray(points, float).reshape(-1, 2)
    a = np.asarray(a, float).reshape(-1, 2)
    b = np.asarray(b, float).reshape(-1, 2)
    if rankine is None:
        rankine = rankine_matrices(p, a, b, d)
    ell = np.hypot(*(b - a).T)
    if REFERENCE_QUADRATURE:
        R, Ry, Rz = deep_regular_panel_integrals(p, a, b, nu, tol)
        cst = _INV_PI * (np.log(nu) + EULER_GAMMA)
        S = _INV_2PI * (rankine[0] + rankine[3]) + cst * ell[None, :] + R
        Sy = _INV_2PI * (rankine[1] + rankine[4]) + Ry
        Sz = _INV_2PI * (rankine[2] + rankine[5]) + nu * _INV_PI * rankine[3] + nu * cst * ell[None, :] + Rz
    elif normals is not None:
        # the solver's call: S and the normal derivative, assembled in one pass
        W, Wy, _ = deep_wave_panel_integrals(p, a, b, nu)
        n = np.asarray(normals, float).reshape(-1, 2)
        S = np.empty_like(W)
        Sn = np.empty_like(W)
        _combine_normal(rankine, W, Wy, nu, np.ascontiguousarray(n[:, 0]), np.ascontiguousarray(n[:, 1]), ell, d, S, Sn)
        if np.isfinite(d):
            _add_finite_depth(S, [Sn], nu, d, p, a, b, n)
        return S, Sn
    else:
        W, Wy, _ = deep_wave_panel_integrals(p, a, b, nu)
        S = _INV_2PI * (rankine[0] - rankine[3]) + W
        Sy = _INV_2PI * (rankine[1] + rankine[4]) + Wy
        Sz = _INV_2PI * (rankine[2] + rankine[5]) + nu * W
    if np.isfinite(d):
        S += _INV_2PI * (rankine[6] - np.log(d) * ell[None, :])
        Sy += _INV_2PI * rankine[7]
        Sz += _INV_2PI * rankine[8]
    if normals is not None:
        n = np.asarray(normals, float).reshape(-1, 2)
        grads = [n[:, 0:1] * Sy + n[:, 1:2] * Sz]
    else:
        grads = [Sy, Sz]
    if np.isfinite(d):
        _add_finite_depth(S, grads, nu, d, p, a, b, normals)
    return (S, *grads)


@nb.njit(cache=True)
def _combine_normal(R, W, Wy, nu, ny, nz, ell, d, S, Sn):
    """``S = (1/2pi)(L - L1) + W`` and its normal derivative (+ the sea-bed image for finite d), in one pass."""
    n, p = W.shape
    fin = d < np.inf
    ld = math.log(d) if fin else 0.0
    for i in range(n):
        for j in range(p):
            w = W[i, j]
            s = _INV_2PI * (R[0, i, j] - R[3, i, j]) + w
            gy = _INV_2PI * (R[1, i, j] + R[4, i, j]) + Wy[i, j]
            gz = _INV_2PI * (R[2, i, j] + R[5, i, j]) + nu * w
            if fin:
                s += _INV_2PI * (R[6, i, j] - ld * ell[j])
                gy += _INV_2PI * R[7, i, j]
                gz += _INV_2PI * R[8, i, j]
            S[i, j] = s
            Sn[i, j] = ny[i] * gy + nz[i] * gz


def _add_finite_depth(S, grads, nu, d, p, a, b, normals):
    """Add the finite-depth correction D (module docstring) to S and to the gradients (or the normal derivative), in place."""
    allx = np.concatenate([p[:, 0], a[:, 0], b[:, 0]])
    fast = normals is not None and not REFERENCE_QUADRATURE  # the solver's matrices
    n_per_piece, tail = _FD_QUADRATURE if fast else _FD_QUADRATURE_REFERENCE
    nodes = finite_depth_nodes(nu, d, np.ptp(allx), n_per_piece, tail)
    cr, ci = _column_coefficients(nodes)
    if fast:
        dn = [None]
        S += _finite_depth_matrices(nodes, cr, ci, p, normals, a, b, dn)
        grads[0] += dn[0]
        return
    factors = finite_depth_correction_factors(nodes, p[:, 0], p[:, 1], normals)
    rows = (factors[0],) + (factors[3:] if normals is not None else factors[1:3])
    Q, ell2 = _source_factors(nodes, a, b)
    n = p.shape[0]
    P = np.vstack(rows)
    # Re[P diag(c) Q] as one real matrix product (half the work of a complex one)
    Qc = cr[:, None] * Q
    D = (-_INV_PI) * (np.hstack([P.real, P.imag]) @ np.vstack([Qc.real, -Qc.imag]))
    D = D.astype(complex)
    if nodes["poles"]:
        idx = np.nonzero(ci)[0]
        D -= 1j * ((P[:, idx] * ci[idx][None, :]) @ Q[idx, :]).real
    S += D[:n] - _INV_PI * nodes["c0"] * ell2[None, :]
    for m, g_ in enumerate(grads):
        g_ += D[(m + 1) * n:(m + 2) * n]

