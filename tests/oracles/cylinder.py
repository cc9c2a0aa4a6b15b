"""Truncated vertical circular cylinder in finite depth: eigenfunction matching.

Independent test oracle (pure numpy/scipy) for the radiation (surge, heave,
pitch) and diffraction problems of a floating vertical circular cylinder of
radius a and draft T in water of depth d > T.  Formulation as in
R. W. Yeung (1981) "Added mass and damping of a vertical cylinder in
finite-depth waters", Applied Ocean Research 3(3) 119-133 (radiation) and
C. J. R. Garrett (1971) "Wave forces on a circular dock", J. Fluid Mech. 46,
129-139 (diffraction).  Neither paper was available here line by line: the
expansions, the particular solutions, the Galerkin matching and every
integral below were derived for this module (tests/test_oracle_cylinder.py
checks them by finite differences, closed forms and identities).

Conventions (those of Capytaine and of the seaload project)
-----------------------------------------------------------
time factor exp(-i omega t); z up, z = 0 mean free surface, origin on the
cylinder axis, sea bed z = -d; h = d - T the gap under the cylinder; polar
angle theta from +x.  Normal n out of the body into the fluid.
Dispersion omega^2 = g k tanh(kd); evanescent k_n: omega^2 = -g k_n tan(k_n d),
k_n d in ((n - 1/2) pi, n pi) (``seaload.waves.wavenumber`` and
``seaload.waves.evanescent_wavenumbers``).  Pressure p = i omega rho phi,
force F_j = -int p n_j dS.  For a motion xi exp(-i omega t) the radiation force
is F = (omega^2 A + i omega B) xi; with psi_k the potential per unit velocity
(phi = -i omega xi psi_k, d psi_k/dn = n_k on the body)
    A_jk = -rho Re int psi_k n_j dS,   B_jk = -rho omega Im int psi_k n_j dS.
Generalised normals: n_1 = n_x (Surge), n_3 = n_z (Heave), n_5 = z n_x - x n_z
(Pitch, rotation about +y through (0, 0, 0), Capytaine's rigid_body_dofs with
rotation_center = (0, 0, 0)).  On the side r = a: n_1 = cos theta, n_3 = 0,
n_5 = z cos theta; on the bottom z = -T: n_1 = 0, n_3 = -1, n_5 = x.
Incident wave (Capytaine's airy_waves_potential), unit amplitude, towards +x:
    phi0 = -i g/omega cosh k(z+d)/cosh(kd) exp(i k x),   eta = exp(i k x),
and, by Jacobi-Anger, exp(i k r cos theta) = sum_m eps_m i^m J_m(kr) cos(m theta)
(eps_0 = 1, eps_m = 2).  Excitation = Froude-Krylov (phi0) + diffraction
(phi_D = phi_total - phi0), per metre of wave amplitude, heading 0.

Method
------
Per azimuthal order m (heave, diffraction m = 0: cos 0; surge, pitch,
diffraction m = 1: cos theta) and with s = z + d:
  exterior r > a:   psi = sum_{n=0}^{N} A_n R_n(r) Z_n(z),
      Z_0 = cosh(k s)/cosh(kd),  R_0 = H_m^(1)(kr)/H_m^(1)(ka)  (outgoing),
      Z_n = cos(k_n s),          R_n = K_m(k_n r)/K_m(k_n a);
  interior r < a, -d < z < -T:   psi = psi_p + sum_{l=0}^{M} B_l R_l(r) cos(lam_l s),
      lam_l = l pi / h,  R_0 = (r/a)^m,  R_l = I_m(lam_l r)/I_m(lam_l a).
The Z_n are orthogonal on (-d, 0) and satisfy the free-surface and bottom
conditions; the cos(lam_l s) satisfy d/dz = 0 on the bed and on the cylinder
bottom, so the bottom body data go in particular solutions (derived here):
  heave: psi_p = (s^2 - r^2/2)/(2h)
         (Laplacian 1/h - 1/h = 0; psi_z = s/h: 0 on the bed, 1 = -n_3 at s = h);
  pitch: psi_p = -r cos(theta) (s^2 - r^2/4)/(2h)
         (Laplacian of x s^2 = 2x, of x r^2 = 8x; psi_z = -x s/h: -x = -n_5 at s = h).
Matching at r = a (Galerkin): the continuity of psi on the gap -d < z < -T
projected on the cos(lam_l s), l = 0..M; the radial velocity on the full depth
projected on the Z_q, q = 0..N, the data being n_j on the side -T < z < 0 and
the interior d psi/dr on the gap.  Every projection is a closed-form integral
(k_0 = i k turns cosh into cos; int_0^h cos(kap s) cos(lam s) ds through
sin(x)/x, free of cancellation when kap ~ lam).  Diffraction: the same
matrix, with the incident term C_m J_m(kr) Z_0, C_m = -i g/omega eps_m i^m, on
the right-hand side; the interior carries the total potential.
M = ceil(N h / d) (>= 4) matches the highest vertical wavenumbers of the two
expansions on the gap (lam_M ~ k_N).  Other ratios converge much more slowly
(Mittra's "relative convergence"): at d/T = 10 (a = T = 1) the worst
coefficient (the pitch or surge-pitch added mass) changes from N = 80 to
N = 320 by 2.8 % with M/N = 0.5 h/d and by 1.5 % with M/N = 2 h/d, against
0.08 % with M/N = h/d.

Forces: side integrals int_{-T}^0 Z_n dz and int_{-T}^0 z Z_n dz, bottom
integrals int_0^a R_l r dr = a I_1/(lam I_0) and int_0^a R_l r^2 dr
= a^2 I_2/(lam I_1), all closed form, times 2 pi (m = 0) or pi (m = 1).
Froude-Krylov in closed form (also ``*_froude_krylov``):
  F1_FK = -2 pi i rho g a J1(ka) (sinh kd - sinh kh)/(k cosh kd)
  F3_FK = 2 pi rho g a J1(ka) cosh(kh)/(k cosh kd)            (-> rho g pi a^2)
  F5_FK = -2 pi i rho g [a J1(ka) (T sinh(kh)/k - (cosh kd - cosh kh)/k^2)
                         + a^2 J2(ka) cosh(kh)/k] / cosh(kd).

Far field and identities (diagnostics in the returned Dataset)
--------------------------------------------------------------
psi_j -> alpha_j H_m(kr) Z_0(z) cos(m theta), alpha_j = A_0/H_m(ka)
(``far_field_coefficient``).  With N0 = int_{-d}^0 Z_0^2 dz
= (2kd + sinh 2kd)/(4k cosh^2 kd) = omega C_g/(g k) and the Wronskian
k R (J_m H_m' - J_m' H_m)(kR) = 2i/pi:
  energy flux through r = R:  B_jj = 2 rho omega N0 pi_m |alpha_j|^2 / pi,
      pi_m = 2 pi (m = 0), pi (m = 1)  (``radiation_damping_far_field``); the
      same as B = rho omega^2 C_g pi_m |alpha|^2 2/(pi g k) from the radiated
      wave amplitude (omega/g)|alpha| sqrt(2/(pi k r)) |cos m theta|;
  Haskind (Green's identity on r = R):
      X_j = -i omega rho int (phi0 dpsi_j/dr - psi_j dphi0/dr) dS
          = -i omega rho pi_m N0 C_m alpha_j 2i/pi  (``excitation_force_haskind``);
  Newman's damping from the exciting force, integrated over headings
  analytically (|X_1(beta)| = |X_1| |cos beta|):
      B_11 = k |X_1|^2/(8 rho g C_g), B_33 = k |X_3|^2/(4 rho g C_g),
      B_55 = k |X_5|^2/(8 rho g C_g).
The truncated Galerkin solution satisfies the energy and Haskind identities
for surge and heave to round-off (the heave particular solution's radial
derivative is a constant, inside the span of the gap cosines); for pitch, and
for the reciprocity A_15 = A_51, B_15 = B_51, only to truncation error
(measured at N = 100: 6.2e-5 relative for A_15/A_51, 3.1e-5 for B_55 and
for the pitch Haskind force at d/T = 10; <= 1.2e-6 at d/T <= 2).

Convergence and the default truncation
--------------------------------------
The flow is singular at the bottom edge (270 deg corner, velocity ~ rho^-1/3),
and the integrated coefficients converge like N^-2 (the change from N to 2N
falls 3.7-4x per doubling).  The error depends mainly on N a / d; the default
N = max(100, ceil(10 d / a)) (``default_n_modes``).  Measured with a = T = 1,
kd = 0.01 ... 3 (15 frequencies), over every added-mass and damping curve
(11, 33, 55, 15, 51) and every excitation, diffraction and Froude-Krylov
curve, the largest change from N to 2N as a fraction of that curve's maximum
(tests/test_oracle_cylinder.py::test_mode_convergence), at the default N = 100:
  d/T = 1.2: 1.5e-4 (A55);  d/T = 2: 8.1e-5 (A55);  d/T = 5: 1.2e-4 (A15);
  d/T = 10: 4.0e-4 (A15).
Other shapes, N = 100 -> 200: a = 2, T = 0.5, d = 1: 1.2e-5;
a = 1, T = 2, d = 2.2: 2.0e-4; a = 0.5, T = 1, d = 10: 1.5e-3 (hence the
10 d / a rule, which gives N = 200 there).  The default is thus converged to
better than 0.05 % (0.2 % asked) in these cases.  ``mode_convergence``
returns the results at N and 2N.
Pointwise, the body condition and the potential continuity converge slowly
(a Gibbs-type 1/(k_N distance) error near the edge; 4 % in d psi/dr at mid
side for N = 100): use the forces, not local velocities, of this oracle.

Capytaine sign / phase check (one case, not a convergence reference)
--------------------------------------------------------------------
a = 1, T = 1, d = 3, k d = 1 (omega = 1.578 rad/s); Capytaine 3.0.0
``mesh_vertical_cylinder(...).immersed_part()``, BEMSolver(method="direct"),
Delhommeau(finite_depth_prony_decomposition_method="fortran"); relative
differences Capytaine - oracle at 1248 / 2516 panels:
  A11 +0.56 / +0.39 %, A33 +0.65 / +0.45 %, A55 +4.0 / +2.7 %,
  A15 +2.2 / +1.4 %, B11 +0.45 / +0.37 %, B33 -0.87 / -0.49 %,
  B55 +3.2 / +2.1 %, B15 +2.0 / +1.3 %;  |X| 0.08 / 0.09 % (surge),
  0.36 / 0.19 % (heave), 1.3 / 0.8 % (pitch), phases within 0.02 deg
  (diffraction force alone: 0.23 / 0.14 deg in heave);
  Froude-Krylov 0.28 / 0.14 % low (the polygon's area), phase 0.00 deg.
Every sign and phase agrees, and the panel solution moves towards the oracle
as the mesh is refined (about first order in the panel size).

Limits (tested)
---------------
kd -> 0: heave exciting force -> rho g pi a^2;  d/T -> 1 (gap h -> 0): the
gap flow psi ~ (a^2 - r^2)/(4h) gives A_33 -> rho pi a^4/(8h), the relative
excess falling about like h (times a logarithm).

Published anchor
----------------
None.  Neither Yeung (1981) nor Garrett (1971) nor Sabuncu & Calisal (1981,
Ocean Eng. 8, 25-63) could be read here, and no tabulated value from them
(or from a later paper quoting them) was found in the reference library;
no number is quoted from memory.  The oracle rests instead on the derived
identities, limits and closed forms above, and on the Capytaine check.

Limits of validity: finite depth only, k d <= 300; d > T > 0; forces and
coefficients for heading 0 only (the cylinder is axisymmetric: X_1(beta)
= X_1 cos beta, X_2 = X_1 sin beta, heave independent of beta).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import xarray as xr
from scipy.special import h1vp, hankel1, ive, jv, jvp, kve

from seaload.waves import evanescent_wavenumbers, wavenumber

__all__ = [
    "DOFS",
    "CylinderModes",
    "truncated_cylinder",
    "mode_convergence",
    "solve_frequency",
    "potential",
    "default_n_modes",
    "interior_count",
    "exterior_vertical",
    "interior_vertical",
    "exterior_radial",
    "interior_radial",
    "heave_particular",
    "pitch_particular",
    "surge_froude_krylov",
    "heave_froude_krylov",
    "pitch_froude_krylov",
]

DOFS = ("Surge", "Heave", "Pitch")
_KD_MAX = 300.0  # cosh(k d) and sinh of complex arguments stay far below overflow


# ------------------------------------------------------------------ helpers
def _sinc(x):
    """sin(x)/x for complex x, 1 at x = 0 (no cancellation near 0)."""
    x = np.asarray(x, dtype=complex)
    small = np.abs(x) < 1e-4
    xs = np.where(small, 1.0, x)
    return np.where(small, 1.0 - x * x / 6.0, np.sin(xs) / xs)


def _cc(kappa, lam, h):
    """int_0^h cos(kappa s) cos(lam s) ds (kappa complex, lam real), broadcast."""
    return 0.5 * h * (_sinc((kappa - lam) * h) + _sinc((kappa + lam) * h))


def default_n_modes(radius, draft, water_depth):
    """Default number N of evanescent exterior modes: max(100, ceil(10 d / a)).

    The truncation error is a function of N a / d (the exterior modes'
    vertical wavelength 2 d / N against the radius that sets the edge flow)
    and falls like N^-2; N a / d >= 10 and N >= 100 keep the change from N to
    2 N below 0.05 % of each curve's maximum in the cases of the module notes.
    """
    return max(100, int(np.ceil(10.0 * water_depth / radius)))


def interior_count(n_modes, draft, water_depth):
    """Interior cosine modes M for N exterior evanescent modes: M = ceil(N h / d), >= 4.

    Matching the highest vertical wavenumbers lambda_M = M pi / h and
    kappa_N ~ N pi / d of the two expansions on the gap (Mittra's
    'relative convergence' ratio).
    """
    h = water_depth - draft
    return max(4, int(np.ceil(n_modes * h / water_depth)))


class _Wave(NamedTuple):
    omega: float
    k: float
    kappa: np.ndarray   # (N+1,) complex: i k, k_1 .. k_N
    scale: np.ndarray   # (N+1,) Z_n(s) = cos(kappa_n s) / scale_n
    lam: np.ndarray     # (M+1,) l pi / h


def _wave(omega, radius, draft, water_depth, g, n_modes):
    d = water_depth
    k = float(wavenumber(omega, d, g))
    if k * d > _KD_MAX:
        raise ValueError(f"k d = {k * d:.1f} > {_KD_MAX}: outside this finite-depth oracle's range")
    kn = evanescent_wavenumbers(omega, d, n_modes, g)
    kappa = np.concatenate([[1j * k], kn]).astype(complex)
    scale = np.ones(n_modes + 1)
    scale[0] = np.cosh(k * d)
    m_int = interior_count(n_modes, draft, water_depth)
    lam = np.arange(m_int + 1) * np.pi / (d - draft)
    return _Wave(float(omega), k, kappa, scale, lam)


# ----------------------------------------------------- public basis functions
def exterior_vertical(kappa, scale, z, water_depth):
    """Z_n(z) = cos(kappa_n (z+d)) / scale_n; kappa_0 = i k gives cosh(k(z+d))/cosh(kd)."""
    s = np.asarray(z, dtype=float)[..., None] + water_depth
    return np.cos(kappa * s) / scale


def interior_vertical(lam, z, water_depth):
    """cos(lam_l (z+d)), lam_l = l pi / (d - T)."""
    s = np.asarray(z, dtype=float)[..., None] + water_depth
    return np.cos(lam * s)


def exterior_radial(m, kappa, r, radius):
    """R_n(r): H_m^(1)(k r)/H_m^(1)(k a) (n = 0), K_m(k_n r)/K_m(k_n a) (n >= 1); and dR_n/dr."""
    r = np.asarray(r, dtype=float)[..., None]
    k0 = kappa[0].imag
    kn = kappa[1:].real
    h0a = hankel1(m, k0 * radius)
    val0 = hankel1(m, k0 * r[..., :1]) / h0a
    der0 = k0 * h1vp(m, k0 * r[..., :1]) / h0a
    # K_m(k r)/K_m(k a) = kve(k r)/kve(k a) exp(-k (r - a))
    kva = kve(m, kn * radius)
    e = np.exp(-kn * (r - radius))
    val = kve(m, kn * r) / kva * e
    # K_m' = -(K_{m-1} + K_{m+1}) / 2
    der = -0.5 * kn * (kve(m - 1, kn * r) + kve(m + 1, kn * r)) / kva * e
    return np.concatenate([val0, val], -1), np.concatenate([der0, der], -1)


def interior_radial(m, lam, r, radius):
    """R_l(r): (r/a)^m (l = 0), I_m(lam r)/I_m(lam a) (l >= 1); and dR_l/dr."""
    r = np.asarray(r, dtype=float)[..., None]
    lm = lam[1:]
    iva = ive(m, lm * radius)
    e = np.exp(lm * (r - radius))
    val = ive(m, lm * r) / iva * e
    der = 0.5 * lm * (ive(m - 1, lm * r) + ive(m + 1, lm * r)) / iva * e
    val0 = (r / radius) ** m
    der0 = m * r ** max(m - 1, 0) / radius**m * np.ones_like(r)
    return np.concatenate([val0, val], -1), np.concatenate([der0, der], -1)


def heave_particular(r, z, draft, water_depth):
    """psi_p = ((z+d)^2 - r^2/2) / (2h), h = d - T: harmonic, dpsi/dz = 0 at z = -d, 1 at z = -T."""
    h = water_depth - draft
    s = np.asarray(z) + water_depth
    return (s**2 - 0.5 * np.asarray(r) ** 2) / (2 * h)


def pitch_particular(x, y, z, draft, water_depth):
    """psi_p = -x ((z+d)^2 - r^2/4) / (2h): harmonic, dpsi/dz = 0 at z = -d, -x at z = -T."""
    h = water_depth - draft
    x, y = np.asarray(x), np.asarray(y)
    s = np.asarray(z) + water_depth
    return -x * (s**2 - 0.25 * (x**2 + y**2)) / (2 * h)


# ------------------------------------------------ closed-form Froude-Krylov
def _fk_common(radius, draft, water_depth, omega, g):
    k = float(wavenumber(omega, water_depth, g))
    return k, k * water_depth, k * (water_depth - draft)


def heave_froude_krylov(radius, draft, water_depth, omega, *, rho=1000.0, g=9.81):
    """F3_FK = rho g cosh(kh)/cosh(kd) 2 pi a J1(ka)/k (bottom disk; kd < 300)."""
    k, kd, kh = _fk_common(radius, draft, water_depth, omega, g)
    return rho * g * np.cosh(kh) / np.cosh(kd) * 2 * np.pi * radius * jv(1, k * radius) / k + 0j


def surge_froude_krylov(radius, draft, water_depth, omega, *, rho=1000.0, g=9.81):
    """F1_FK = -2 pi i rho g a J1(ka) (sinh kd - sinh kh) / (k cosh kd) (side)."""
    k, kd, kh = _fk_common(radius, draft, water_depth, omega, g)
    return -2j * np.pi * rho * g * radius * jv(1, k * radius) * (np.sinh(kd) - np.sinh(kh)) / (k * np.cosh(kd))


def pitch_froude_krylov(radius, draft, water_depth, omega, *, rho=1000.0, g=9.81):
    """F5_FK about (0,0,0): side int z cosh + bottom int x; see the module notes."""
    k, kd, kh = _fk_common(radius, draft, water_depth, omega, g)
    a, T = radius, draft
    # int_{-T}^0 z cosh(k(z+d)) dz
    zc = -(np.cosh(kd) - np.cosh(kh)) / k**2 + T * np.sinh(kh) / k
    side = -2j * np.pi * rho * g * a * jv(1, k * a) * zc / np.cosh(kd)
    bottom = -2j * np.pi * rho * g * np.cosh(kh) / np.cosh(kd) * a**2 * jv(2, k * a) / k
    return side + bottom


# ------------------------------------------------------------------ solver
class CylinderModes(NamedTuple):
    """Per-frequency solution (potentials per unit body velocity / per unit wave amplitude).

    ``ext[name]`` (N+1,) and ``int_[name]`` (M+1,) coefficients of the exterior
    (Z_n R_n) and interior (cos(lam_l (z+d)) R_l) expansions of the azimuthal
    component (cos(m theta) factor) for name in Surge, Heave, Pitch (radiation,
    m = 1, 0, 1) and diffraction_0, diffraction_1 (scattered potential in the
    exterior, total potential in the interior).
    """

    radius: float
    draft: float
    water_depth: float
    g: float
    omega: float
    wavenumber: float
    kappa: np.ndarray
    scale: np.ndarray
    lam: np.ndarray
    ext: dict
    int_: dict
    added_mass: np.ndarray          # (3, 3) [radiating, influenced]
    radiation_damping: np.ndarray   # (3, 3)
    froude_krylov: np.ndarray       # (3,)
    diffraction: np.ndarray         # (3,)
    haskind: np.ndarray             # (3,) exciting force from the radiation far field
    damping_far_field: np.ndarray   # (3,) B_jj from the radiated wave amplitude
    far_field_coefficient: np.ndarray  # (3,) alpha_j: psi_j ~ alpha_j H_m(kr) Z_0(z) cos(m theta)


def _incident_coefficient(m, omega, g):
    """C_m of phi0 = sum_m C_m J_m(kr) Z_0(z) cos(m theta) (Jacobi-Anger)."""
    eps = 1.0 if m == 0 else 2.0
    return -1j * g / omega * eps * 1j**m


def solve_frequency(radius, draft, water_depth, omega, *, rho=1000.0, g=9.81, n_modes=None):
    """Solve every radiation problem and the diffraction problem at one frequency."""
    a, T, d = float(radius), float(draft), float(water_depth)
    if not (a > 0 and T > 0 and d > T):
        raise ValueError(f"need radius > 0, draft > 0 and water_depth > draft, got {a}, {T}, {d}")
    N = default_n_modes(a, T, d) if n_modes is None else int(n_modes)
    if N < 1:
        raise ValueError("n_modes must be >= 1")
    h = d - T
    w = _wave(omega, a, T, d, g, N)
    kap, sc, lam = w.kappa, w.scale, w.lam
    k = w.k
    ne, ni = kap.size, lam.size
    sgn = (-1.0) ** np.arange(ni)

    # vertical integrals (analytic)
    L = _cc(kap[None, :], lam[:, None], h) / sc[None, :]            # (ni, ne) int_0^h cos(lam s) Z_n
    nrm = 0.5 * d * (1.0 + _sinc(2 * kap * d)) / sc**2               # int_0^d Z_n^2
    hl = np.where(np.arange(ni) == 0, h, 0.5 * h)                    # int_0^h cos^2(lam s)
    sk, ck = np.sin(kap * h), np.cos(kap * h)
    sd, cd = np.sin(kap * d), np.cos(kap * d)
    j0 = sk / kap / sc                                               # int_0^h Z_n ds
    j2 = (h**2 * sk / kap + 2 * h * ck / kap**2 - 2 * sk / kap**3) / sc   # int_0^h s^2 Z_n ds
    sig0 = (sd - sk) / kap / sc                                      # int_{-T}^0 Z_n dz
    sig1 = ((cd - ck) / kap**2 + T * sk / kap) / sc                  # int_{-T}^0 z Z_n dz
    lam1 = np.where(lam == 0, 1.0, lam)

    def matrices(m):
        _, dext = exterior_radial(m, kap, a, a)
        _, dint = interior_radial(m, lam, a, a)
        A = np.zeros((ni + ne, ne + ni), dtype=complex)
        # potential continuity projected on cos(lam_l s), gap
        A[:ni, :ne] = L
        A[:ni, ne:] = -np.diag(hl)
        # radial velocity projected on Z_q, full depth
        A[ni:, :ne] = np.diag(nrm * dext)
        A[ni:, ne:] = -(L * dint[:, None]).T
        return A

    # bottom disk integrals of the interior radial functions
    lm = lam[1:]
    rho0 = np.concatenate([[a**2 / 2], a / lm * ive(1, lm * a) / ive(0, lm * a)])   # int R_l r dr, m=0
    rho1 = np.concatenate([[a**3 / 4], a**2 / lm * ive(2, lm * a) / ive(1, lm * a)])  # int R_l r^2 dr, m=1

    # right-hand sides: [potential rows (ni); velocity rows (ne)]
    P_heave = np.where(np.arange(ni) == 0, h**2 / 6 - a**2 / 4, sgn / lam1**2)
    Q_heave = -a / (2 * h) * j0
    P_pitch = np.where(np.arange(ni) == 0, -a * (h**2 / 6 - a**2 / 8), -a * sgn / lam1**2)
    Q_pitch = -(j2 - 0.75 * a**2 * j0) / (2 * h)
    C0, C1 = _incident_coefficient(0, omega, g), _incident_coefficient(1, omega, g)
    e0 = np.zeros(ne)
    e0[0] = 1.0
    rhs0 = {
        "Heave": np.concatenate([P_heave, Q_heave]),
        "diffraction_0": np.concatenate([-C0 * jv(0, k * a) * L[:, 0], -C0 * k * jvp(0, k * a) * nrm[0] * e0]),
    }
    rhs1 = {
        "Surge": np.concatenate([np.zeros(ni), sig0]),
        "Pitch": np.concatenate([P_pitch, sig1 + Q_pitch]),
        "diffraction_1": np.concatenate([-C1 * jv(1, k * a) * L[:, 0], -C1 * k * jvp(1, k * a) * nrm[0] * e0]),
    }
    ext, intr = {}, {}
    for m, rhs in ((0, rhs0), (1, rhs1)):
        A = matrices(m)
        names = list(rhs)
        sol = np.linalg.solve(A, np.stack([rhs[n] for n in names], -1))
        for i, n in enumerate(names):
            ext[n], intr[n] = sol[:ne, i], sol[ne:, i]

    # bottom integrals of the particular solutions
    bot_heave = (h**2 * a**2 / 2 - a**4 / 8) / (2 * h)        # int_0^a psi_p(r, -T) r dr
    bot_pitch = -(h**2 * a**4 / 4 - a**6 / 24) / (2 * h)      # int_0^a psi_p1(r, -T) r^2 dr

    def integrals(name, side_extra=None):
        """(I_1, I_3, I_5) = int psi n_j dS of the potential ``name``."""
        if name in ("Heave", "diffraction_0"):
            part = bot_heave if name == "Heave" else 0.0
            return np.array([0.0, -2 * np.pi * (part + np.sum(intr[name] * sgn * rho0)), 0.0])
        ce = ext[name] if side_extra is None else ext[name] + side_extra
        part = bot_pitch if name == "Pitch" else 0.0
        i1 = np.pi * a * np.sum(ce * sig0)
        i5 = np.pi * a * np.sum(ce * sig1) + np.pi * (part + np.sum(intr[name] * sgn * rho1))
        return np.array([i1, 0.0, i5])

    am = np.zeros((3, 3))
    bd = np.zeros((3, 3))
    for i, name in enumerate(DOFS):
        I = integrals(name)
        am[i] = -rho * I.real + 0.0   # + 0.0: no -0.0 in the decoupled entries
        bd[i] = -rho * omega * I.imag + 0.0

    # excitation: side potential = incident + scattered; interior = total
    inc0 = np.zeros(ne, dtype=complex)
    inc1 = np.zeros(ne, dtype=complex)
    inc0[0] = C0 * jv(0, k * a)
    inc1[0] = C1 * jv(1, k * a)
    exc = -1j * omega * rho * (integrals("diffraction_0") + integrals("diffraction_1", side_extra=inc1))
    # Froude-Krylov: the incident potential's m = 0, 1 terms on the side and the
    # bottom (int_0^a J0(kr) r dr = a J1(ka)/k, int_0^a J1(kr) r^2 dr = a^2 J2(ka)/k)
    z0h = np.cosh(k * h) / np.cosh(k * d)
    fk_bot0 = C0 * z0h * a * jv(1, k * a) / k
    fk_bot1 = C1 * z0h * a**2 * jv(2, k * a) / k
    fk = -1j * omega * rho * np.array([
        np.pi * a * inc1[0] * sig0[0],
        -2 * np.pi * fk_bot0,
        np.pi * a * inc1[0] * sig1[0] + np.pi * fk_bot1,
    ])
    # far field: psi_j ~ alpha_j H_m(kr) Z_0 cos(m theta); Haskind through Green's
    # identity on a control cylinder r = R (Wronskian: k R (J H' - J' H) = 2i/pi)
    m_of = {"Surge": 1, "Heave": 0, "Pitch": 1}
    alpha = np.array([ext[n][0] / hankel1(m_of[n], k * a) for n in DOFS])
    pim = np.array([np.pi if m_of[n] else 2 * np.pi for n in DOFS])
    Cm = np.array([C1, C0, C1])
    haskind = -1j * omega * rho * pim * nrm[0].real * Cm * alpha * (2j / np.pi)
    b_far = 2 * rho * omega * nrm[0].real * pim * np.abs(alpha) ** 2 / np.pi
    return CylinderModes(a, T, d, float(g), float(omega), k, kap, sc, lam, ext, intr, am, bd, fk, exc - fk, haskind, b_far, alpha)


def truncated_cylinder(radius, draft, water_depth, omega, *, rho=1000.0, g=9.81, n_modes=None):
    """Radiation and diffraction of a truncated vertical cylinder in finite depth.

    Parameters
    ----------
    radius, draft, water_depth : float
        a, T, d in m, d > T.
    omega : float or array_like
        rad/s, k d <= 300.
    rho, g : float
        kg/m^3, m/s^2.
    n_modes : int, optional
        Evanescent exterior modes N (interior: ``interior_count(N, T, d)``);
        default ``default_n_modes`` (see module notes).

    Returns
    -------
    xarray.Dataset
        ``added_mass`` (kg, kg m, kg m^2), ``radiation_damping`` on
        (omega, radiating_dof, influenced_dof); ``excitation_force``,
        ``Froude_Krylov_force``, ``diffraction_force`` (N or N m per m of wave
        amplitude, heading 0) on (omega, influenced_dof); diagnostics
        ``excitation_force_haskind`` (omega, influenced_dof) and
        ``radiation_damping_far_field`` (omega, radiating_dof, diagonal B_jj).
    """
    omegas = np.atleast_1d(np.asarray(omega, dtype=float))
    if np.any(~np.isfinite(omegas)) or np.any(omegas <= 0):
        raise ValueError("omega must be finite and > 0")
    N = default_n_modes(radius, draft, water_depth) if n_modes is None else int(n_modes)
    sols = [solve_frequency(radius, draft, water_depth, w, rho=rho, g=g, n_modes=N) for w in omegas]
    st = lambda f: np.stack([f(s) for s in sols])
    dims3 = ("omega", "radiating_dof", "influenced_dof")
    dims1 = ("omega", "influenced_dof")
    ds = xr.Dataset(
        {
            "added_mass": (dims3, st(lambda s: s.added_mass)),
            "radiation_damping": (dims3, st(lambda s: s.radiation_damping)),
            "excitation_force": (dims1, st(lambda s: s.froude_krylov + s.diffraction)),
            "Froude_Krylov_force": (dims1, st(lambda s: s.froude_krylov)),
            "diffraction_force": (dims1, st(lambda s: s.diffraction)),
            "excitation_force_haskind": (dims1, st(lambda s: s.haskind)),
            "radiation_damping_far_field": (("omega", "radiating_dof"), st(lambda s: s.damping_far_field)),
            "far_field_coefficient": (("omega", "radiating_dof"), st(lambda s: s.far_field_coefficient)),
        },
        coords={
            "omega": omegas,
            "radiating_dof": list(DOFS),
            "influenced_dof": list(DOFS),
            "wavenumber": ("omega", st(lambda s: s.wavenumber)),
            "wave_direction": 0.0,
            "rho": float(rho),
            "g": float(g),
            "water_depth": float(water_depth),
        },
        attrs={
            "oracle": "tests.oracles.cylinder.truncated_cylinder (eigenfunction matching)",
            "radius": float(radius),
            "draft": float(draft),
            "n_modes": N,
            "n_interior_modes": interior_count(N, draft, water_depth),
        },
    )
    return ds


def mode_convergence(radius, draft, water_depth, omega, *, rho=1000.0, g=9.81, n_modes=None):
    """The results at N and 2 N evanescent modes (N default ``default_n_modes``): ``(coarse, fine)``."""
    N = default_n_modes(radius, draft, water_depth) if n_modes is None else int(n_modes)
    kw = dict(rho=rho, g=g)
    return (truncated_cylinder(radius, draft, water_depth, omega, n_modes=N, **kw),
            truncated_cylinder(radius, draft, water_depth, omega, n_modes=2 * N, **kw))


_M_OF = {"Surge": 1, "Heave": 0, "Pitch": 1, "diffraction_0": 0, "diffraction_1": 1}


def potential(modes, name, x, y, z):
    """Evaluate a solved potential at fluid points (x, y, z) (arrays, broadcast).

    ``name`` in Surge, Heave, Pitch: the radiation potential per unit body
    velocity (m^2/s per m/s, or per rad/s for Pitch), including the cos(theta)
    factor.  ``diffraction_0`` / ``diffraction_1``: the m = 0 / m = 1
    azimuthal term (with its cos(m theta)) of the TOTAL (incident +
    scattered) potential per unit wave amplitude; the terms m >= 2 are not
    computed (they carry no force).  Points with r < a must lie below the
    cylinder (z <= -T).
    """
    a, T, d = modes.radius, modes.draft, modes.water_depth
    x, y, z = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, y, z)))
    r = np.hypot(x, y)
    ct = np.where(r > 0, x / np.where(r > 0, r, 1.0), 1.0)
    m = _M_OF[name]
    ang = 1.0 if m == 0 else ct
    out = np.zeros(x.shape, dtype=complex)
    ext = r >= a
    if np.any(~ext & (z > -T + 1e-12)):
        raise ValueError("points with r < a must lie under the cylinder (z <= -T)")
    if np.any(ext):
        re, ze = r[ext], z[ext]
        val, _ = exterior_radial(m, modes.kappa, re, a)
        out[ext] = np.sum(modes.ext[name] * val * exterior_vertical(modes.kappa, modes.scale, ze, d), -1)
        if name.startswith("diffraction"):
            k = modes.wavenumber
            c = _incident_coefficient(m, modes.omega, modes.g)
            out[ext] += c * jv(m, k * re) * np.cosh(k * (ze + d)) / np.cosh(k * d)
    if np.any(~ext):
        ri, zi = r[~ext], z[~ext]
        val, _ = interior_radial(m, modes.lam, ri, a)
        out[~ext] = np.sum(modes.int_[name] * val * interior_vertical(modes.lam, zi, d), -1)
        if name == "Heave":
            out[~ext] += heave_particular(ri, zi, T, d)
        elif name == "Pitch":
            out[~ext] += pitch_particular(ri, 0.0, zi, T, d)  # radial part; times cos(theta) below
    return out * ang
