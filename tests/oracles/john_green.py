"""Finite-depth free-surface Green function by direct quadrature of John's integral.

Independent test oracle (pure numpy/scipy) for ``seaload.bem3d.green.wave_part``:
no eigenfunction series, no Chebyshev fits, nothing shared with FinGreen3D.

Conventions (those of ``wave_part``)
------------------------------------
z up, free surface z = 0, bottom z = -h; field point (R, z), source point
(0, zeta), both in [-h, 0]; time factor exp(-i omega t); nu = omega^2/g =
k tanh(k h); G ~ 1/r near the source; outgoing waves, G ~ i c H0^(1)(k R).
Returned: the wave part G_w = G - 1/r - 1/r' with r = sqrt(R^2 + (z - zeta)^2),
r' = sqrt(R^2 + (z + zeta)^2), and its derivatives with respect to R, to the
field point's z and to the source point's zeta.

Representation (John 1950; Wehausen & Laitone 1960, eq. 13.18)
--------------------------------------------------------------
    G = 1/r + 1/r2 + 2 PV int_0^inf F(mu) J0(mu R) dmu + i c0 cosh k(z+h) cosh k(zeta+h) J0(k R),
    F(mu) = (mu + nu) e^{-mu h} cosh mu(z+h) cosh mu(zeta+h) / (mu sinh mu h - nu cosh mu h),
    r2 = sqrt(R^2 + (z + zeta + 2h)^2).

Residue term (derived here).  The integrand has one pole on the positive real
axis, at mu = k.  Splitting J0 = (H0^(1) + H0^(2))/2, the H0^(1)(mu R) part
decays in Im mu > 0 and the H0^(2) part in Im mu < 0; a contour indented
*below* the pole picks up the pole when the H0^(1) part is rotated upwards and
not when the H0^(2) part is rotated downwards, so only H0^(1)(kR) ~ e^{ikR}
survives at large R: outgoing for exp(-i omega t).  Indenting below the pole
is PV + i pi Res.  With D(mu) = mu sinh mu h - nu cosh mu h,
D'(k) = sinh kh + kh / cosh kh and (k + nu) e^{-kh} = k / cosh kh:

    2 i pi Res_{mu=k}[F J0] = i c0 cosh k(z+h) cosh k(zeta+h) J0(kR),
    c0 = 2 pi k / (k h + sinh k h cosh k h) = 4 pi k / (2 k h + sinh 2 k h)
       = 2 pi (k^2 - nu^2) / ((k^2 - nu^2) h + nu)   (> 0).

The PV integral is real, so Im G_w equals the residue term exactly, and the far
field is G ~ i c0 cosh cosh H0^(1)(kR) (c = c0 cosh k(z+h) cosh k(zeta+h) > 0).

Numerical treatment
-------------------
With s = z + zeta < 0, zp = z + h, zq = zeta + h, every exponential is written
with a non-positive exponent (no overflow at any mu h):

    2 F = (mu + nu) e^{mu s} P(mu) / D1(mu),   D1 = mu tanh mu h - nu = (mu - k) Q(mu),
    P = (1 + e^{-2 mu zp}) (1 + e^{-2 mu zq}) / (1 + e^{-2 mu h}).

Near the pole Q is evaluated without cancellation,
Q = tanh mu h + k h shc((mu - k) h) / (cosh mu h cosh k h), shc(x) = sinh(x)/x.

1. G_w = 1/r2 + PV int (2F - e^{mu s}) J0 dmu + residue: the -1/r' of G_w is the
   exact integral of e^{mu s} J0 (int_0^inf e^{-a mu} J0(mu R) dmu = 1/sqrt(a^2 + R^2)),
   so the singular 1/r never appears and R = 0, z = zeta is a regular point.
   The subtraction is done analytically, 2F - e^{mu s} = e^{mu s} N / D1 with
   N = 2 nu + [(mu + nu)(ep + eq + ep eq - e2h) + 2 mu e2h] / (1 + e2h),
   ep = e^{-2 mu zp}, eq = e^{-2 mu zq}, e2h = e^{-2 mu h} (no cancellation of the
   leading 1 in floating point, which would leave round-off noise of the size
   of e^{mu s} in the remainder).
2. For large mu, 2F - e^{mu s} = 2 nu e^{mu s} / (mu - nu) + O(e^{-mu (2h - |z - zeta|)}),
   2h - |z - zeta| >= h, which decays only like e^{mu s}/mu when z + zeta -> 0 (and
   carries the log singularity of G_w at R -> 0, z, zeta -> 0).  Its expansion
   2 nu e^{mu s} (1/mu + nu/mu^2 + nu^2/mu^3) is subtracted in the regularised
   form  A(mu) = sum_{n=1}^{3} 2 nu^n Delta_n(mu) / mu^n,
   Delta_n = sum_j (-1)^j C(n, j) e^{-a_j mu} = e^{mu s} (1 - e^{-b mu})^n,
   a_j = -s + j b  (n-th difference, O(mu^n) at mu = 0), and added back in closed form:
       int_0^inf Delta_n mu^{-n} J0(mu R) dmu = sum_j (-1)^j C(n, j) Phi_n(a_j),
       Phi_0 = 1/rho, Phi_1 = -L, Phi_2 = a L - rho, Phi_3 = -(a^2/2 - R^2/4) L + 3 a rho / 4,
       rho = sqrt(a^2 + R^2), L = log(a + rho)
   (Phi_n' = -Phi_{n-1}, so the n-th derivative in a of both sides agree; the
   n-th difference removes the undetermined polynomial of degree n - 1, and
   both sides vanish as a -> infinity).  The remainder decays like
   2 nu^4 e^{mu s} / (mu^3 (mu - nu)) (times mu for the z derivatives).
3. PV on [0, 2k]: ``scipy.integrate.quad(weight='cauchy', wvar=k)`` applied to
   (mu - k) x integrand, which is smooth (the factor 1/Q).  [2k, M]: the smooth
   remainder, ``scipy.integrate.quad_vec`` (the four integrands at once),
   breakpoints in a geometric sequence and every two J0 periods.  M: the
   remainder bound above below tol / h, and e^{-M min(h, b)} < 1e-16.  Both
   quadratures raise if their error estimate is not met.
4. Derivatives, differentiated under the integral sign:
   d/dR J0(mu R) = -mu J1(mu R); d/dz (2F - e^{mu s}) = mu e^{mu s} Nz / D1 with
   Nz = 2 nu + [(mu + nu)(eq - ep - ep eq - e2h) + 2 mu e2h] / (1 + e2h)
   (sinh mu(z+h) in place of cosh mu(z+h)), likewise for zeta; the closed forms
   differentiated analytically (d Phi_n(a_j)/dz = Phi_{n-1}(a_j), dPhi_n/dR by hand).

Accuracy (tests/test_oracle_john_green.py, h = 10 m, kd = 0.01..3), all in units of
max(|G_w|, 1/h) for G_w and max(|dG_w|, 1/h^2) for the derivatives:
a 60-term eigenfunction series at R/h >= 0.5: <= 5e-13; a second decomposition
(b / 2.7, principal value on [0, 1.6 k], tol 1e-11): <= 4e-13; the free-surface
condition dG/dz = nu G at z = 0: <= 8e-13 (units nu max(|G|, 1/h)); the bottom
condition dG/dz = 0 at z = -h: <= 1e-13; fourth-order finite differences of G:
<= 2e-8 (their own truncation); Laplace on the axis (dG_w/dR / R = -G_zz / 2):
<= 7e-8 (finite differences); symmetry in (z, zeta): <= 1e-16.  The oracle is
good to ~1e-12, the 1e-8 target with margin.
Domain: z + zeta <= -1e-3 h (the surface log singularity is excluded) and R > 0
or z + zeta > -2h (the bottom image).
"""

import math

import numpy as np
from scipy.integrate import quad, quad_vec
from scipy.special import j0, j1

__all__ = ["john_green", "residue_coefficient"]

_BINOM = {1: (1, -1), 2: (1, -2, 1), 3: (1, -3, 3, -1)}


def residue_coefficient(wavenumber, water_depth):
    """c0 = 2 pi k / (k h + sinh k h cosh k h): Im G = c0 cosh k(z+h) cosh k(zeta+h) J0(k R)."""
    k, h = float(wavenumber), float(water_depth)
    return 2.0 * math.pi * k / (k * h + math.sinh(k * h) * math.cosh(k * h))


def _propagating_mode(z, zeta, k, h):
    """c0 cosh k(z+h) cosh k(zeta+h) and its z and zeta derivatives, without overflow at large k h."""
    e = math.exp(-2.0 * k * h)
    ep, eq = math.exp(-2.0 * k * (z + h)), math.exp(-2.0 * k * (zeta + h))
    # cosh a cosh b / (k h + sinh k h cosh k h) with every exponential scaled by e^{-2 k h}
    front = 2.0 * math.pi * k * math.exp(k * (z + zeta)) / ((1.0 - e) * (1.0 + e) + 4.0 * k * h * e)
    return (front * (1.0 + ep) * (1.0 + eq), k * front * (1.0 - ep) * (1.0 + eq),
            k * front * (1.0 + ep) * (1.0 - eq))


def _phi(n, a, R):
    """Phi_n(a) and dPhi_n/dR (regularised int_0^inf e^{-a mu} mu^-n J0(mu R) dmu, up to a polynomial in a)."""
    rho = math.hypot(a, R)
    if n == 0:
        return 1.0 / rho, -R / rho ** 3
    L = math.log(a + rho)
    if n == 1:
        return -L, -R / (rho * (a + rho))
    if n == 2:
        return a * L - rho, -R / (a + rho)
    if n == 3:
        c = a * a / 2.0 - R * R / 4.0
        return -c * L + 0.75 * a * rho, 0.5 * R * L - c * R / (rho * (a + rho)) + 0.75 * a * R / rho
    raise ValueError(n)


def _closed_form(s, R, nu, b):
    """int_0^inf A(mu) J0 dmu and its derivatives (d/dR, d/ds)."""
    g = gr = gs = 0.0
    for n, w in _BINOM.items():
        c = 2.0 * nu ** n
        for j, wj in enumerate(w):
            a = j * b - s
            p, pr = _phi(n, a, R)
            q, _ = _phi(n - 1, a, R)
            g += c * wj * p
            gr += c * wj * pr
            gs += c * wj * q
    return g, gr, gs


def _shc(x):
    return 1.0 + x * x / 6.0 if abs(x) < 1e-4 else math.sinh(x) / x


class _Integrand:
    """The pieces of the integrands at one mu (plain floats, math module: quad calls this point by point)."""

    def __init__(self, R, z, zeta, k, h, b):
        self.R, self.k, self.h, self.b = R, k, h, b
        self.nu = k * math.tanh(k * h)
        self.s = z + zeta
        self.zp, self.zq = z + h, zeta + h

    def pieces(self, mu):
        """N, Nz, Nzeta, Q, e^{mu s}, A, dA/ds at mu: 2F - e^{mu s} = e^{mu s} N / D1, D1 = (mu - k) Q,
        d/dz (2F - e^{mu s}) = mu e^{mu s} Nz / D1 (Nzeta for zeta)."""
        h, k, nu, s = self.h, self.k, self.nu, self.s
        e2h = math.exp(-2.0 * mu * h)
        ep = math.exp(-2.0 * mu * self.zp)
        eq = math.exp(-2.0 * mu * self.zq)
        es = math.exp(mu * s)
        # (mu + nu) P - D1 = 2 nu + (mu + nu) (P - 1) + mu (1 - tanh mu h): the leading 1 of
        # (mu + nu) P / D1 cancels against the subtracted e^{mu s} analytically, not in floating point
        c = 1.0 / (1.0 + e2h)
        epq = ep * eq
        N = 2.0 * nu + ((mu + nu) * (ep + eq + epq - e2h) + 2.0 * mu * e2h) * c
        Nz = 2.0 * nu + ((mu + nu) * (eq - ep - epq - e2h) + 2.0 * mu * e2h) * c
        Nzeta = 2.0 * nu + ((mu + nu) * (ep - eq - epq - e2h) + 2.0 * mu * e2h) * c
        x = (mu - k) * h
        if abs(x) < 0.5 and k * h < 300.0:  # no cancellation near the pole
            Q = math.tanh(mu * h) + k * h * _shc(x) / (math.cosh(mu * h) * math.cosh(k * h))
        else:
            Q = (mu * math.tanh(mu * h) - nu) / (mu - k)
        A = As = 0.0
        if mu > 0.0:
            eb = math.exp(-self.b * mu)
            for n in (1, 2, 3):
                d = es * (1.0 - eb) ** n  # n-th difference of e^{-a_j mu}
                cn = 2.0 * nu ** n * d / mu ** n
                A += cn
                As += cn * mu
        else:
            A = sum(2.0 * nu ** n * self.b ** n for n in (1, 2, 3))
        return N, Nz, Nzeta, Q, es, A, As

    def cauchy(self, mu, which):
        """(mu - k) x integrand, smooth through mu = k (quad weight='cauchy' divides by mu - k)."""
        N, Nz, Nzeta, Q, es, A, As = self.pieces(mu)
        d = mu - self.k
        if which == 0:
            return (es * N / Q - d * A) * j0(mu * self.R)
        if which == 1:
            return -(es * N / Q - d * A) * mu * j1(mu * self.R)
        if which == 2:
            return (mu * es * Nz / Q - d * As) * j0(mu * self.R)
        return (mu * es * Nzeta / Q - d * As) * j0(mu * self.R)

    def regular(self, mu):
        """The four integrands (G, d/dR, d/dz, d/dzeta) away from the pole, the derivatives times h."""
        N, Nz, Nzeta, Q, es, A, As = self.pieces(mu)
        D1 = Q * (mu - self.k)
        J0 = j0(mu * self.R)
        f = es * N / D1 - A
        fz = mu * es * Nz / D1 - As
        fzeta = mu * es * Nzeta / D1 - As
        h = self.h
        return np.array([f * J0, -f * mu * j1(mu * self.R) * h, fz * J0 * h, fzeta * J0 * h])


def _upper_limit(R, z, zeta, k, h, b, c, tol):
    """M beyond which the remainder's tail (G and derivatives) is below ``tol / h``."""
    nu = k * math.tanh(k * h)
    s = z + zeta
    # the O(e^{-mu h}) and O(e^{-mu (b - s)}) terms: e^{-M min(h, b)} < 1e-16
    m_exp = 37.0 / min(h, b)
    # the main remainder 2 nu^4 e^{mu s} / (mu^3 (mu - nu)) (x mu h for the scaled derivatives):
    # its tail integral is below bound(M)
    bound = lambda m: 2.0 * nu ** 4 * math.exp(m * s) * (1.0 + m * h) / (m ** 3 * (m - nu) * -s)
    lo = max(4.0 * nu, 1.0 / h)
    hi = lo
    while bound(hi) > tol / h:
        lo, hi = hi, 2.0 * hi
    for _ in range(60):
        if hi / lo < 1.01:
            break
        mid = math.sqrt(lo * hi)
        if bound(mid) > tol / h:
            lo = mid
        else:
            hi = mid
    return max(m_exp, hi, 2.0 * c)


def john_green(R, z, zeta, wavenumber, water_depth, *, b=None, cauchy_factor=2.0, tol=1e-12):
    """Wave part of the finite-depth Green function by quadrature of John's integral.

    Parameters
    ----------
    R : float
        Horizontal distance, m, >= 0.
    z, zeta : float
        Field and source point heights, m, in [-h, 0], with z + zeta <= -1e-3 h.
    wavenumber : float
        Propagating wavenumber k, rad/m (nu = k tanh k h).
    water_depth : float
        h, m.
    b : float, optional
        Step of the regularising differences of the subtracted asymptote (default min(h, 1/nu)); any
        b > 0 gives the same result (the self-checks use two).
    cauchy_factor : float
        The principal value is taken on [0, cauchy_factor k], 1 < cauchy_factor.
    tol : float
        Absolute tolerance of each quadrature, in units of 1/h (1/h^2 for derivatives).

    Returns
    -------
    G_w, dG_w/dR, dG_w/dz, dG_w/dzeta : complex
    """
    R, z, zeta, k, h = (float(v) for v in (R, z, zeta, wavenumber, water_depth))
    if not (R >= 0 and -h <= z <= 0 and -h <= zeta <= 0 and k > 0 and h > 0):
        raise ValueError("need R >= 0, -h <= z, zeta <= 0, k > 0, h > 0")
    s = z + zeta
    if s > -1e-3 * h:
        raise ValueError("john_green needs z + zeta <= -1e-3 h")
    if R == 0.0 and s + 2.0 * h <= 0.0:
        raise ValueError("R = 0 at z = zeta = -h: the bottom image is singular")
    nu = k * math.tanh(k * h)
    if b is None:
        b = min(h, 1.0 / nu)
    c = cauchy_factor * k
    f = _Integrand(R, z, zeta, k, h, b)

    # 1. principal value on [0, c]
    pv = []
    for which, scale in zip(range(4), (1.0, h, h, h)):
        val, err = quad(f.cauchy, 0.0, c, args=(which,), weight="cauchy", wvar=k,
                        epsabs=tol / h / scale, epsrel=1e-12, limit=200)
        if not err < 1e3 * max(tol / h / scale, 1e-12 * abs(val)):
            raise RuntimeError(f"principal value did not converge: {val} +- {err}")
        pv.append(val)
    # 2. the smooth remainder on [c, M]
    M = _upper_limit(R, z, zeta, k, h, b, c, tol)
    pts = list(np.geomspace(c, M, 2 + int(math.log(M / c) / math.log(3.0))))
    if R > 0:
        step = 4.0 * math.pi / R  # two J0 periods
        pts = sorted(set(pts) | set(np.arange(c, M, step)[1:].tolist()))
    reg, err = quad_vec(f.regular, pts[0], pts[-1], points=pts[1:-1], epsabs=tol / h, epsrel=1e-12,
                        norm="max", limit=20000)
    if not err < 1e3 * max(tol / h, 1e-12 * np.max(np.abs(reg))):
        raise RuntimeError(f"regular part did not converge: {reg} +- {err}")
    reg = reg / np.array([1.0, h, h, h])
    # 3. closed forms: bottom image 1/r2, subtracted asymptote, residue
    r2 = math.hypot(R, s + 2.0 * h)
    ca, car, cas = _closed_form(s, R, nu, b)
    m, mz, mzeta = _propagating_mode(z, zeta, k, h)
    g = 1.0 / r2 + ca + pv[0] + reg[0] + 1j * m * j0(k * R)
    gr = -R / r2 ** 3 + car + pv[1] + reg[1] - 1j * k * m * j1(k * R)
    gz = -(s + 2.0 * h) / r2 ** 3 + cas + pv[2] + reg[2] + 1j * mz * j0(k * R)
    gzeta = -(s + 2.0 * h) / r2 ** 3 + cas + pv[3] + reg[3] + 1j * mzeta * j0(k * R)
    return complex(g), complex(gr), complex(gz), complex(gzeta)
