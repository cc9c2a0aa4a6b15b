"""Finite-depth free-surface Green function for Capytaine, valid down to k d = 0.01.

:class:`FiniteDepthGreenFunction` is handed to ``capytaine.BEMSolver`` in place
of Capytaine's ``Delhommeau`` for every finite-depth solve of the workbook.
It splits the finite-depth Green function as HAMS does (Liu et al. 2018),

.. math::  G(x, \\xi) = \\frac{1}{r} + \\frac{1}{r'} + G_w(R, z, \\zeta),

with r = |x - ξ|, r' the distance to the image of ξ above the free surface,
R the horizontal distance:

* ``1/r + 1/r'``: integrated exactly over each panel by Capytaine's Rankine
  routines (Capytaine's deep-water ``Delhommeau`` at zero wavenumber is
  exactly this sum, with the ``I/2`` jump of the double layer), and so is the
  sea-floor image ``1/r_b`` (taken out of ``G_w``), which is nearly singular
  for panels close to the bottom;
* ``G_w`` and its gradient: John's (1950) eigenfunction series, summed here
  (:func:`_series`, scipy's Bessel functions called from numba) from R = 0.05 d
  up; below, the FinGreen3D kernel of Liu et al. (Pidcock's and Linton's
  representations near R = 0), which ships compiled inside Capytaine 3.0
  (``fingreen3d_routine``), called point by point from numba in units of the
  depth; both integrated by 2 x 2 Gauss-Legendre points on the panels near
  the collocation point and by the centroid rule further away;
* from k d = :data:`KD_SWITCH` up, for bodies not close to the sea floor
  (:func:`seaload.bem3d.solve.make_green_function`), Capytaine's Delhommeau.

Why not Capytaine's own routes (measured, Capytaine 3.0.0):

* ``Delhommeau`` in finite depth fits the wave part with exponentials (Prony);
  below k d ~ 0.13 the deterministic Fortran fit is erratic (heave added mass
  of a 60 x 40 x 5.4 m barge in 10 m: -7.65, 14.4, 17.3, 10.6 rho V at
  k d = 0.05, 0.08, 0.10, 0.15) and the Python fit refuses k d < 0.1.
* ``FinGreen3D`` (the HAMS kernel, used here) is wrapped with the vertical
  coordinates swapped: ``integral_of_wave_part_fingreen3D`` in
  ``Green_wave.f90`` calls ``fingreen3d_routine(r, xi_z, x_z, ...)`` when the
  derivative with respect to the *first* variable (field point, adjoint double
  layer, indirect method) is wanted and ``(r, x_z, xi_z, ...)`` for the second
  (direct method), while the routine differentiates with respect to its
  second argument ``ZF`` (the field point).  G is symmetric in z and zeta, so
  the potential is right, but the wave part of dG/dz is taken at the mirrored
  point in both methods; on a 200 x 20 x 5 m barge in 10 m at k d = 0.6 the
  heave added mass per metre came out 20-25 % below the 2D eigenfunction
  value.  This module calls the routine with the arguments in their documented
  order (tests/test_bem3d_green.py checks dG/dz against the free-surface and
  sea-floor conditions, tests/test_oracle_john_green.py against an independent
  quadrature of John's integral, which also found FinGreen3D's own series
  routines inaccurate: hence seaload's summation from R = 0.05 d up).

References
----------
John, F. (1950) On the motion of floating bodies II. Comm. Pure Appl. Math. 3, 45-101.
Liu, Y., Yoshida, S., Hu, C., Sueyoshi, M., Sun, L., Gao, J., Cong, P. & He, G. (2018)
A reliable open-source package for performance evaluation of floating renewable energy
systems in coastal and offshore regions. Energy Convers. Manag. 174, 516-536.
Linton, C. M. (1999) Rapidly convergent representations for Green's functions for
Laplace's equation. Proc. R. Soc. A 455, 1767-1797.
"""

import types as _pytypes
from importlib import import_module

import llvmlite.binding as llvm_binding
import numba
import numpy as np
from numba import types
from numba.extending import get_cython_function_address
import capytaine as cpt
from capytaine.green_functions.abstract_green_function import AbstractGreenFunction

from ..waves import evanescent_wavenumbers

__all__ = ["FiniteDepthGreenFunction", "wave_part", "MIN_KD_FINITE_DEPTH", "NB_DISPERSION_ROOTS"]

#: Roots of the dispersion relation passed to the FinGreen3D kernel (the propagating one and the evanescent
#: ones), as Capytaine's FinGreen3D wrapper passes.
NB_DISPERSION_ROOTS = 200

#: Smallest k d accepted: the validated range of tests/test_bem3d_finite_depth.py.
MIN_KD_FINITE_DEPTH = 0.01

#: From this k d up, finite depth is handed to Capytaine's Delhommeau (Prony fit of the wave part), for bodies
#: not close to the sea floor (seaload.bem3d.solve.make_green_function): there the two agree to about 0.1 % on
#: the truncated cylinder (tests/test_bem3d_green.py asserts 0.5 % for k d >= 0.5), and Delhommeau is the
#: cheaper where panels are small against the depth: on the 0.1 m cylinder (2176 panels) the FinGreen3D route
#: costs 2.5-3 x Delhommeau at d/T = 2 and 6-7 x at d/T = 10 (pairs closer than 0.05 d go to the kernel's costly
#: Pidcock range), while on the paper D barge in 10 m (3.33 m panels) it is 1.2-1.5 x cheaper
#: (benchmarks/finite_depth.py).  (At k d = 13.6 on a 4 x 4 x 2 m box both meet the deep-water solve to 1e-3.)
KD_SWITCH = 1.0

#: Panels whose centre is closer than this many panel radii to the collocation point are integrated with
#: 2 x 2 Gauss points, the others with the centroid rule (the wave part is smooth there).
NEAR_FIELD_RADII = 4.0

#: Smallest R / d handed to the kernel (the lower end of its Pidcock range, just above 5e-4).
LINTON_CLAMP = 5.0001e-4

# The compiled kernels below call FinGreen3D (inside Capytaine's Fortran library) and scipy's Bessel functions
# by *symbol name* (numba ExternalFunction), with the symbols registered in LLVM at import: unlike ctypes
# pointers, a call by name survives numba's on-disk cache (ctypes addresses change from process to process),
# so the kernels compile once per machine instead of 25-37 s in every process.
_FORTRAN = import_module("capytaine.green_functions.Delhommeau_float64")
llvm_binding.load_library_permanently(_FORTRAN.__file__)
#: RR, ZF, ZP, V, WVN(NK), NK, H, GRN(3): Fortran, all by reference (addresses passed as integers)
_ROUTINE = types.ExternalFunction("__fingreen3d_module_MOD_fingreen3d_routine", types.void(*[types.intp] * 8))


def _cython_special(name):
    """A scipy.special scalar function (double -> double) callable by name from cached numba code."""
    symbol = f"seaload_scipy_special_{name}"
    llvm_binding.add_symbol(symbol, get_cython_function_address("scipy.special.cython_special", name))
    return types.ExternalFunction(symbol, types.float64(types.float64))


_J0, _J1, _Y0, _Y1 = (_cython_special(n) for n in ("j0", "j1", "y0", "y1"))
_K0E, _K1E = (_cython_special(n) for n in ("k0e", "k1e"))

#: From this R / d up, G_w is John's eigenfunction series summed here (its terms decay like exp(-k_m R), the
#: sum stops at k_m R > :data:`SERIES_CUTOFF`); below, the FinGreen3D kernel's small-R representations.  The
#: kernel's own series routines are not used: the 'EIGENE' one (0.05 <= R/d < 0.5) returned G_w 10 % off at
#: mid-depth and the 'EIGEN' one (R/d >= 0.5) stops after two modes when one of them vanishes at z = -d/2
#: (tests/test_oracle_john_green.py).
R_SERIES = 0.05
SERIES_CUTOFF = 40.0
#: Evanescent roots available to the series: enough for k_m R = SERIES_CUTOFF at R = R_SERIES d.
NB_SERIES_ROOTS = int(np.ceil(SERIES_CUTOFF / (np.pi * R_SERIES))) + 2


@numba.njit(cache=True)
def _series(grn, r, zf, zp, roots):
    """John's (1950) eigenfunction series for G_w, dG_w/dR, dG_w/dz, in units of the depth (d = 1).

    G = (pi / N0) cosh k(z+1) cosh k(zeta+1) (i J0(kR) - Y0(kR))
        + sum_m 4 / (1 + sin(2 k_m) / (2 k_m)) K0(k_m R) cos k_m(z+1) cos k_m(zeta+1),
    N0 = (1 + sinh(2k) / (2k)) / 2; G_w = G - 1/r - 1/r' (the form FinGreen3D returns, Liu et al. 2018).
    """
    k = roots[0]
    n0 = 0.5 * (1.0 + np.sinh(2.0 * k) / (2.0 * k))
    cz = np.cosh(k * (zf + 1.0))
    sz = np.sinh(k * (zf + 1.0))
    cp = np.cosh(k * (zp + 1.0))
    kr = k * r
    h0 = 1j * _J0(kr) - _Y0(kr)
    h1 = 1j * _J1(kr) - _Y1(kr)
    a = np.pi / n0
    g = a * cz * cp * h0
    gr = -k * a * cz * cp * h1
    gz = k * a * sz * cp * h0
    for m in range(1, roots.size):
        km = roots[m]
        x = km * r
        if x > SERIES_CUTOFF:
            break
        pm = 4.0 / (1.0 + np.sin(2.0 * km) / (2.0 * km))
        e = np.exp(-x)
        k0 = _K0E(x) * e
        k1 = _K1E(x) * e
        cf = np.cos(km * (zf + 1.0))
        cpm = np.cos(km * (zp + 1.0))
        g += pm * k0 * cf * cpm
        gr -= pm * km * k1 * cf * cpm
        gz -= pm * km * k0 * np.sin(km * (zf + 1.0)) * cpm
    d1 = zf - zp
    d2 = zf + zp
    r1 = np.sqrt(r * r + d1 * d1)
    r2 = np.sqrt(r * r + d2 * d2)
    grn[0] = g - 1.0 / r1 - 1.0 / r2
    grn[1] = gr + r / r1**3 + r / r2**3
    grn[2] = gz + d1 / r1**3 + d2 / r2**3


@numba.njit(cache=True)
def _kernel(scalars, roots, nk, grn, r, zf, zp):
    """One call of ``fingreen3d_routine(RR, ZF, ZP, V, WVN, NK, H, GRN)`` in units of the depth.

    ``scalars = [RR, ZF, ZP, V d, 1, d]`` and ``roots`` are the dispersion roots times d: the routine's series
    stop at an absolute 1e-6, which in units of d is a relative 1e-6 of 1/d whatever the depth (in metres it
    would be 1.5 % of the derivative scale 1/d^2 at d = 121.5 m).  Below R = :data:`LINTON_CLAMP` d the
    routine switches to Linton's representation, which violates the free-surface condition (dG/dz - nu G =
    -2.5e-3 / m^2 instead of 0 at z = 0, zeta = -0.37 d, k d = 0.01, d = 10 m; tests/test_bem3d_green.py);
    G_w is an even, smooth function of R there, so it is evaluated at R = LINTON_CLAMP d instead (an
    O((R/d)^2) = 2.5e-7 change) and dG/dR scaled by R / (LINTON_CLAMP d).
    """
    d = scalars[5]
    r_nd = max(r / d, LINTON_CLAMP)
    if r_nd >= R_SERIES:
        _series(grn, r_nd, zf / d, zp / d, roots)
    else:
        scalars[0] = r_nd
        scalars[1] = zf / d
        scalars[2] = zp / d
        _ROUTINE(scalars[0:].ctypes.data, scalars[1:].ctypes.data, scalars[2:].ctypes.data,
                 scalars[3:].ctypes.data, roots.ctypes.data, nk.ctypes.data, scalars[4:].ctypes.data,
                 grn.ctypes.data)
    grn[0] = grn[0] / d
    grn[1] = grn[1] / (d * d) * min(1.0, (r / d) / r_nd)
    grn[2] = grn[2] / (d * d)


def _kernel_inputs(wavenumber, water_depth):
    """The scratch ``scalars`` and the dimensionless roots of :func:`_kernel` for one frequency and depth."""
    d = float(water_depth)
    nu = wavenumber * np.tanh(wavenumber * d)
    n = max(NB_DISPERSION_ROOTS, NB_SERIES_ROOTS)
    return np.array([0.0, 0.0, 0.0, nu * d, 1.0, d]), dispersion_roots(wavenumber, d, n) * d


@numba.njit(cache=True)
def _wave_part_points(r, zf, zp, scalars, roots):
    n = r.size
    out = np.empty((n, 3), np.complex128)
    nk = np.array([min(roots.size, NB_DISPERSION_ROOTS)], np.int32)
    grn = np.empty(3, np.complex128)
    for i in range(n):
        _kernel(scalars, roots, nk, grn, r[i], zf[i], zp[i])
        out[i, 0] = grn[0]
        out[i, 1] = grn[1]
        out[i, 2] = grn[2]
    return out


def dispersion_roots(wavenumber, water_depth, n=NB_DISPERSION_ROOTS):
    """The propagating wavenumber k and the first ``n - 1`` evanescent ones, rad/m (the kernel's ``WVN``)."""
    nu = wavenumber * np.tanh(wavenumber * water_depth)  # omega^2 / g
    ev = evanescent_wavenumbers(np.sqrt(nu), water_depth, n - 1, g=1.0)
    return np.concatenate([[wavenumber], ev])


def wave_part(r, z, zeta, wavenumber, water_depth):
    """Wave part G_w = G - 1/r - 1/r' of the finite-depth Green function, and its derivatives.

    Parameters
    ----------
    r : array_like
        Horizontal distance R between field and source points, m, >= 0.
    z, zeta : array_like
        Vertical coordinates of the field and source points, m, in [-water_depth, 0].
    wavenumber : float
        Propagating wavenumber k, rad/m, > 0 (omega^2 = g k tanh k d).
    water_depth : float
        d, m, finite.

    Returns
    -------
    G, dG_dR, dG_dz : numpy.ndarray (complex)
        G_w in 1/m, its derivatives with respect to R and to the *field* point's z, 1/m^2; time factor
        exp(-i omega t), G ~ 1/r near the source (so Capytaine's matrices carry -1/(4 pi) G).
    """
    r, z, zeta = np.broadcast_arrays(*(np.asarray(a, float) for a in (r, z, zeta)))
    shape = r.shape
    scalars, roots = _kernel_inputs(float(wavenumber), water_depth)
    out = _wave_part_points(r.ravel().copy(), z.ravel().copy(), zeta.ravel().copy(), scalars, roots)
    return tuple(out[:, i].reshape(shape) for i in range(3))


@numba.njit(cache=True)
def _wave_matrices(points, dot_normals, quad_points, quad_weights, centers, radii, areas, scalars, roots,
                   adjoint, early, near):
    """-1/(4 pi) times the panel integrals of G_w and of its gradient (Capytaine's S and K conventions).

    Panels within ``near`` radii of the collocation point: 2 x 2 Gauss points; the others: centroid rule.
    """
    n_i = points.shape[0]
    n_j = centers.shape[0]
    n_q = quad_points.shape[1]
    S = np.zeros((n_i, n_j), np.complex128)
    if early:
        K = np.zeros((1, n_i, n_j), np.complex128)
    else:
        K = np.zeros((3, n_i, n_j), np.complex128)
    nk = np.array([min(roots.size, NB_DISPERSION_ROOTS)], np.int32)
    grn = np.empty(3, np.complex128)
    c = -1.0 / (4.0 * np.pi)
    depth = scalars[5]
    vertical = LINTON_CLAMP * scalars[5]   # R below which the kernel is evaluated at this R (see _kernel)
    aligned = dict()
    aligned[(0.0, 1.0)] = (0j, 0j, 0j)    # typed by its first entry; (z, zeta) = (0, 1) never occurs
    del aligned[(0.0, 1.0)]
    for j in range(n_j):
        for i in range(n_i):
            x0 = points[i, 0]
            x1 = points[i, 1]
            x2 = points[i, 2]
            dist = np.sqrt((x0 - centers[j, 0]) ** 2 + (x1 - centers[j, 1]) ** 2 + (x2 - centers[j, 2]) ** 2)
            nq = n_q if dist < near * radii[j] else 1
            g = 0j
            g0 = 0j
            g1 = 0j
            g2 = 0j
            for q in range(nq):
                if nq == 1:
                    xi0 = centers[j, 0]
                    xi1 = centers[j, 1]
                    xi2 = centers[j, 2]
                    w = areas[j]
                else:
                    xi0 = quad_points[j, q, 0]
                    xi1 = quad_points[j, q, 1]
                    xi2 = quad_points[j, q, 2]
                    w = quad_weights[j, q]
                dx0 = x0 - xi0
                dx1 = x1 - xi1
                rh = np.sqrt(dx0 * dx0 + dx1 * dx1)
                # gradient with respect to the field point x (adjoint): ZF = z, ZP = zeta; with respect to the
                # source point xi (direct): the routine differentiates with respect to its ZF argument and G is
                # symmetric in (z, zeta), so ZF = zeta, ZP = z
                zf, zp, sgn = (x2, xi2, 1.0) if adjoint else (xi2, x2, -1.0)
                if rh < vertical:
                    # vertically aligned points (panel columns of walls, lid over bottom): G_w depends on
                    # (z, zeta) only there, and such pairs repeat: evaluate each once (the costly Pidcock range)
                    key = (zf, zp)
                    if key in aligned:
                        value = aligned[key]
                        grn[0] = value[0]
                        grn[1] = value[1] * (rh / vertical)
                        grn[2] = value[2]
                    else:
                        _kernel(scalars, roots, nk, grn, vertical, zf, zp)
                        aligned[key] = (grn[0], grn[1], grn[2])
                        grn[1] = grn[1] * (rh / vertical)
                else:
                    _kernel(scalars, roots, nk, grn, rh, zf, zp)
                # the sea-floor image 1/r_b of the source, r_b^2 = R^2 + (z + zeta + 2d)^2, is integrated exactly
                # with the Rankine panels (FiniteDepthGreenFunction.evaluate): take it out of G_w here
                sb = zf + zp + 2.0 * depth
                rb = np.sqrt(rh * rh + sb * sb)
                g += w * (grn[0] - 1.0 / rb)
                dgr = grn[1] + rh / rb**3
                if rh > 1e-12:
                    g0 += w * dgr * sgn * dx0 / rh
                    g1 += w * dgr * sgn * dx1 / rh
                g2 += w * (grn[2] + sb / rb**3)
            S[i, j] = c * g
            if early:
                if adjoint:
                    K[0, i, j] = c * (dot_normals[i, 0] * g0 + dot_normals[i, 1] * g1 + dot_normals[i, 2] * g2)
                else:
                    K[0, i, j] = c * (dot_normals[j, 0] * g0 + dot_normals[j, 1] * g1 + dot_normals[j, 2] * g2)
            else:
                K[0, i, j] = c * g0
                K[1, i, j] = c * g1
                K[2, i, j] = c * g2
    return S, K


def _mirror_z(a, water_depth):
    a = np.array(a, float)
    a[..., 2] = -2.0 * water_depth - a[..., 2]
    return a


def _bottom_image(mesh, water_depth):
    """The mirror image of ``mesh`` in the sea floor z = -d (normals mirrored), as Capytaine's Rankine routines
    read a mesh: the arrays are mirrored directly (building a capytaine Mesh recomputes them, 0.2 s for 400
    panels)."""
    points, weights = mesh.quadrature_points
    normals = np.array(mesh.faces_normals, float)
    normals[:, 2] *= -1.0
    return _pytypes.SimpleNamespace(
        vertices=_mirror_z(mesh.vertices, water_depth), faces=np.asarray(mesh.faces)[:, ::-1],
        faces_centers=_mirror_z(mesh.faces_centers, water_depth), faces_normals=normals,
        faces_areas=np.asarray(mesh.faces_areas), faces_radiuses=np.asarray(mesh.faces_radiuses),
        quadrature_points=(_mirror_z(points, water_depth), np.asarray(weights)), nb_faces=int(mesh.nb_faces))


class FiniteDepthGreenFunction(AbstractGreenFunction):
    """Capytaine Green function: exact Rankine panels plus the FinGreen3D wave part, called rightly.

    Deep water (``water_depth = inf``) and finite depth with k d >= ``kd_switch`` are delegated to Capytaine's
    ``Delhommeau`` with the given settings, so one solver object serves every depth and frequency.

    Parameters
    ----------
    kd_switch : float, default :data:`KD_SWITCH`
        k d from which Delhommeau's finite-depth Green function is used (``np.inf``: never).
    near_field_radii : float, default :data:`NEAR_FIELD_RADII`
        Panels closer than this many panel radii to a collocation point get 2 x 2 Gauss points for the wave
        part; ``np.inf`` integrates every panel with 2 x 2 points.
    **delhommeau_settings
        Passed to ``capytaine.Delhommeau`` (deep water and the Rankine part).
    """

    floating_point_precision = "float64"

    def __init__(self, *, kd_switch=KD_SWITCH, near_field_radii=NEAR_FIELD_RADII, **delhommeau_settings):
        self.kd_switch = float(kd_switch)
        self.near_field_radii = float(near_field_radii)
        self.delhommeau = cpt.Delhommeau(**delhommeau_settings)
        self.exportable_settings = {
            **self.delhommeau.exportable_settings,
            "green_function": "seaload.FiniteDepthGreenFunction",
            "finite_depth_kernel": "FinGreen3D (Liu et al. 2018), argument order corrected",
            "finite_depth_quadrature": f"Gauss-Legendre 2x2 within {self.near_field_radii:g} panel radii",
            "finite_depth_kd_switch_to_delhommeau": self.kd_switch,
            "nb_dispersion_roots": NB_DISPERSION_ROOTS,
        }

    def __str__(self):
        return f"FiniteDepthGreenFunction(kd_switch={self.kd_switch:g}, near_field_radii={self.near_field_radii:g})"

    __repr__ = __str__

    def _repr_pretty_(self, p, cycle):
        p.text(str(self))

    def evaluate(self, mesh1, mesh2, *, free_surface=0.0, water_depth=np.inf, wavenumber=1.0,
                 adjoint_double_layer=True, early_dot_product=True, diagonal_term_in_double_layer=True):
        """Capytaine's ``evaluate`` interface: the matrices S and K (or D) between ``mesh1`` and ``mesh2``."""
        kwargs = dict(adjoint_double_layer=adjoint_double_layer, early_dot_product=early_dot_product,
                      diagonal_term_in_double_layer=diagonal_term_in_double_layer)
        if not np.isfinite(water_depth) or free_surface == np.inf or float(wavenumber) * water_depth >= self.kd_switch:
            return self.delhommeau.evaluate(mesh1, mesh2, free_surface=free_surface, water_depth=water_depth,
                                            wavenumber=wavenumber, **kwargs)
        if free_surface != 0.0:
            raise NotImplementedError("FiniteDepthGreenFunction needs the free surface at z = 0")
        k = float(wavenumber)
        if not (0.0 < k < np.inf):
            raise NotImplementedError("FiniteDepthGreenFunction needs 0 < wavenumber < inf in finite depth")
        # 1/r + 1/r', exactly integrated, with the I/2 jump: Delhommeau at zero wavenumber in deep water
        S, K = self.delhommeau.evaluate(mesh1, mesh2, free_surface=0.0, water_depth=np.inf, wavenumber=0.0,
                                        **kwargs)
        # the sea-floor image 1/r_b, exactly integrated too: the Rankine kernel over the mirror image of mesh2
        # in z = -d (near the sea floor, at small under-keel clearance, a quadrature of it is poor)
        Sb, Kb = self.delhommeau.evaluate_rankine_only(
            mesh1, _bottom_image(mesh2, float(water_depth)), adjoint_double_layer=adjoint_double_layer,
            early_dot_product=early_dot_product, diagonal_term_in_double_layer=False)
        S = S + Sb
        K = K + Kb
        points, dot_normals = self._get_colocation_points_and_normals(mesh1, mesh2, adjoint_double_layer)
        quad_points, quad_weights = mesh2.with_quadrature("Gauss-Legendre 2").quadrature_points
        scalars, roots = _kernel_inputs(k, water_depth)
        Sw, Kw = _wave_matrices(np.ascontiguousarray(points, float), np.ascontiguousarray(dot_normals, float),
                                np.ascontiguousarray(quad_points), np.ascontiguousarray(quad_weights),
                                np.ascontiguousarray(mesh2.faces_centers), np.ascontiguousarray(mesh2.faces_radiuses),
                                np.ascontiguousarray(mesh2.faces_areas), scalars, roots,
                                bool(adjoint_double_layer), bool(early_dot_product), self.near_field_radii)
        S = S + Sw
        if early_dot_product:
            K = K + Kw[0]
        else:
            K = K + Kw
        return S, K
