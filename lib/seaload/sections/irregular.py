r"""Irregular frequencies of 2D floating sections from the interior eigenproblem.

The source and Green-identity (source-dipole) integral equations for a 2D
section (paper A, Wu & Price 1986, eq. 23) have no unique solution at the
eigenfrequencies of the *fictitious interior problem* (paper A, Appendix
eq. A1): inside each surface-piercing hull, below its interior waterline,

.. math::

    \nabla^2\phi = 0 \ \text{in } D, \qquad
    \phi = 0 \ \text{on the wetted hull } C_w, \qquad
    \partial\phi/\partial z = \nu\phi \ \text{on the lid } z = 0,

with :math:`\nu = \omega^2/g`.  The problem is a mixed Steklov eigenproblem:
with the Dirichlet-to-Neumann (DtN) operator :math:`\Lambda` of the lid
(:math:`\phi` given on the lid, zero on the hull, return
:math:`\partial\phi/\partial z` on the lid), the irregular wavenumbers are the
eigenvalues of :math:`\Lambda\phi = \nu\phi`.  They are all positive.

Numerical method (:func:`interior_eigenfrequencies`): a 2D Rankine boundary
element method, :math:`G = \ln r / 2\pi`, on the closed interior boundary
(hull + lid), straight constant-strength panels with analytically integrated
kernels, collocation at panel mid-points (free term 1/2).  Solving the
Green-identity system with :math:`\phi = 0` on the hull for unit lid data gives
the discrete DtN matrix; its panel-length weighted symmetric part is
diagonalised (the continuous operator is self-adjoint in :math:`L^2` of the
lid).  Panels are cosine-clustered at the waterline ends and at sharp hull
corners.  The geometry is shifted and scaled to unit diameter before
assembly, which keeps the logarithmic capacity of the contour below 1 (the
2D single layer operator is singular when it equals 1).

Closed forms (paper A, and classical):

* rectangle, beam :math:`B`, draft :math:`h` (:func:`rectangle_eigenfrequencies`):
  :math:`\phi_n = \sin(n\pi(y+B/2)/B)\sinh(n\pi(z+h)/B)`,
  :math:`\nu_n = (n\pi/B)\coth(n\pi h/B)`; odd :math:`n` are symmetric in
  :math:`y` (heave), even :math:`n` antisymmetric (sway/roll);
* triangle with 90 degree apex down, draft :math:`h = B/2`
  (:func:`triangle_eigenfrequencies`, paper A eqs. A2-A4):
  symmetric (heave) modes :math:`\tan kh = -\tanh kh`,
  :math:`\nu = k\tanh kh`; antisymmetric (sway/roll) modes
  :math:`\tan kh = \tanh kh`, :math:`\nu = k\coth kh`.  First values
  :math:`\omega\sqrt{B/2g}` = 1.5243 (symmetric), 1.9823 (antisymmetric).

The empirical "equivalent rectangle" of paper A, eq. 24, is
:func:`equivalent_rectangle_estimate`.

Geometry convention (shared with :mod:`seaload.sections`): a surface-piercing
hull is an array of vertices ``(y_i, z_i)``, shape ``(N+1, 2)``, first and last
on ``z = 0``, ordered from the waterline point with larger ``y`` down and round
to the one with smaller ``y`` (clockwise with ``y`` right, ``z`` up).  Closed
polygons (last vertex equal to the first) are fully submerged hulls; they have
no interior free surface and hence no irregular frequencies of this kind.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.optimize import brentq

from ..constants import G as _G_DEFAULT

logger = logging.getLogger(__name__)

__all__ = [
    "InteriorModes",
    "IrregularFrequencies",
    "interior_eigenfrequencies",
    "irregular_frequencies",
    "equivalent_rectangle_estimate",
    "equivalent_rectangle_exponent",
    "rectangle_eigenfrequencies",
    "triangle_eigenfrequencies",
    "is_submerged",
]

#: Relative tolerance (of the hull size) for "on z = 0" and vertex coincidence.
_GEOM_RTOL = 1e-9
#: Turning angle (rad) above which a hull vertex counts as a corner and gets
#: cosine-clustered panels (polygonal circles with fine vertices do not).
_CORNER_ANGLE = math.radians(10.0)
#: Hull panel count of the first level of the automatic refinement.
_N_START = 32

SYMMETRIC = "symmetric"
ANTISYMMETRIC = "antisymmetric"


# --------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class InteriorModes:
    """Interior (irregular-frequency) eigenmodes of one surface-piercing hull.

    Attributes
    ----------
    omega : ndarray
        Irregular frequencies, rad/s, sorted ascending.
    nu : ndarray
        Corresponding wavenumbers ``omega**2 / g``, 1/m.
    parity : tuple of str or None
        ``"symmetric"`` (heave-type, even in ``y`` about the waterline centre),
        ``"antisymmetric"`` (sway/roll-type), or ``None`` when the hull is not
        mirror-symmetric.
    n_panels : int
        Number of hull panels of the (final) discretisation.
    change : ndarray
        ``|omega - omega_previous|`` (rad/s) between the last two refinement
        levels (hull panels doubled); NaN when ``n_panels`` was fixed.
    converged : bool
        True when the relative change met the tolerance (always True for a
        fixed ``n_panels``).
    """

    omega: np.ndarray
    nu: np.ndarray
    parity: tuple
    n_panels: int
    change: np.ndarray
    converged: bool


@dataclass(frozen=True)
class IrregularFrequencies:
    """Irregular frequencies of a whole section (union over its hulls).

    Attributes
    ----------
    omega : ndarray
        Irregular frequencies, rad/s, sorted ascending (the first ``n`` of
        every surface-piercing hull, so ``n * n_hulls`` values).
    nu : ndarray
        ``omega**2 / g``, 1/m.
    hull_index : ndarray of int
        Index (in the input sequence) of the hull each frequency belongs to.
    parity : tuple of str or None
        Mode parity about the hull's own waterline centre (see
        :class:`InteriorModes`).
    complete_below : float
        The list is the complete set of irregular frequencies ``<=`` this
        value (rad/s): the smallest of the hulls' ``n``-th frequencies.  Above
        it, a hull's ``(n+1)``-th frequency may be missing.  ``inf`` when the
        section has no surface-piercing hull.
    converged : bool
        True when every hull's computation converged.
    """

    omega: np.ndarray
    nu: np.ndarray
    hull_index: np.ndarray
    parity: tuple
    complete_below: float
    converged: bool


# --------------------------------------------------------------------------
# Geometry checks
# --------------------------------------------------------------------------
def _as_vertices(hull) -> np.ndarray:
    try:
        v = np.array(hull, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"hull must be an array of (y, z) vertices: {exc}") from None
    if v.ndim != 2 or v.shape[1] != 2:
        raise ValueError(f"hull must have shape (N+1, 2), got {v.shape}")
    if v.shape[0] < 3:
        raise ValueError(f"hull needs at least 3 vertices, got {v.shape[0]}")
    if not np.all(np.isfinite(v)):
        raise ValueError("hull vertices must be finite")
    return v


def _size(v: np.ndarray) -> float:
    ext = np.ptp(v, axis=0)
    return float(np.hypot(ext[0], ext[1]))


def is_submerged(hull) -> bool:
    """Return True for a closed polygon (last vertex equal to the first).

    Parameters
    ----------
    hull : array_like, shape (N+1, 2)
        Vertices ``(y, z)`` in m.

    Returns
    -------
    bool
        True when the hull is a fully submerged closed contour.
    """
    v = _as_vertices(hull)
    scale = _size(v)
    return bool(np.linalg.norm(v[-1] - v[0]) <= _GEOM_RTOL * max(scale, 1.0))


def _segments_intersect(p1, p2, q1, q2) -> np.ndarray:
    """Vectorised test: do segments p1-p2 and q1-q2 cross or touch?"""

    def orient(a, b, c):
        return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (
            c[..., 0] - a[..., 0]
        )

    def on_segment(a, b, c):  # c collinear with a-b: inside its bounding box?
        return (
            (np.minimum(a[..., 0], b[..., 0]) <= c[..., 0])
            & (c[..., 0] <= np.maximum(a[..., 0], b[..., 0]))
            & (np.minimum(a[..., 1], b[..., 1]) <= c[..., 1])
            & (c[..., 1] <= np.maximum(a[..., 1], b[..., 1]))
        )

    d1 = orient(q1, q2, p1)
    d2 = orient(q1, q2, p2)
    d3 = orient(p1, p2, q1)
    d4 = orient(p1, p2, q2)
    proper = (d1 * d2 < 0) & (d3 * d4 < 0)
    touch = (
        ((d1 == 0) & on_segment(q1, q2, p1))
        | ((d2 == 0) & on_segment(q1, q2, p2))
        | ((d3 == 0) & on_segment(p1, p2, q1))
        | ((d4 == 0) & on_segment(p1, p2, q2))
    )
    return proper | touch


def _validate_hull(hull) -> np.ndarray:
    """Check the surface-piercing hull convention and return the vertices.

    Raises
    ------
    ValueError
        If the hull is closed (submerged), does not start and end on z = 0,
        is wrongly ordered, rises to or above z = 0 between its ends, has
        zero-length edges, or if hull + lid is not a simple polygon.
    """
    v = _as_vertices(hull)
    scale = _size(v)
    if scale == 0.0:
        raise ValueError("hull has zero size")
    tol = _GEOM_RTOL * scale
    if np.linalg.norm(v[-1] - v[0]) <= tol:
        raise ValueError(
            "hull is closed (last vertex == first): a fully submerged hull has no "
            "interior free surface and no irregular frequencies"
        )
    if abs(v[0, 1]) > tol or abs(v[-1, 1]) > tol:
        raise ValueError(
            f"hull must start and end on the free surface z = 0; got z_first = {v[0, 1]:.6g} m, "
            f"z_last = {v[-1, 1]:.6g} m (open or not surface-piercing hull)"
        )
    if not v[0, 0] > v[-1, 0] + tol:
        raise ValueError(
            "hull must run from the waterline point with larger y to the one with smaller y "
            f"(got y_first = {v[0, 0]:.6g} m, y_last = {v[-1, 0]:.6g} m)"
        )
    if np.any(v[1:-1, 1] >= -tol):
        raise ValueError("hull vertices between the two waterline points must lie below z = 0")
    edges = np.diff(v, axis=0)
    if np.any(np.hypot(edges[:, 0], edges[:, 1]) <= tol):
        raise ValueError("hull has a zero-length edge (repeated vertex)")
    # Simple polygon test on the closed boundary hull + lid.
    poly = np.vstack([v, v[:1]])
    a, b = poly[:-1], poly[1:]
    m = len(a)
    i, j = np.triu_indices(m, k=2)
    keep = ~((i == 0) & (j == m - 1))  # first and last edge share a vertex
    i, j = i[keep], j[keep]
    if i.size and np.any(_segments_intersect(a[i], b[i], a[j], b[j])):
        raise ValueError("hull contour (with its waterline lid) is self-intersecting")
    # Adjacent edges folding back onto each other.
    t = np.diff(poly, axis=0)
    t /= np.hypot(t[:, 0], t[:, 1])[:, None]
    dots = np.sum(t * np.roll(t, -1, axis=0), axis=1)
    cross = t[:, 0] * np.roll(t, -1, axis=0)[:, 1] - t[:, 1] * np.roll(t, -1, axis=0)[:, 0]
    if np.any((dots < 0) & (np.abs(cross) <= 1e-12)):
        raise ValueError("hull contour folds back onto itself (self-intersecting)")
    return v


def _is_mirror_symmetric(v: np.ndarray) -> bool:
    """True if the hull equals its mirror image about the waterline centre."""
    yc = 0.5 * (v[0, 0] + v[-1, 0])
    mirrored = np.column_stack([2.0 * yc - v[::-1, 0], v[::-1, 1]])
    return bool(np.max(np.abs(mirrored - v)) <= 1e-7 * _size(v))


# --------------------------------------------------------------------------
# Panelling
# --------------------------------------------------------------------------
def _corner_flags(v: np.ndarray) -> np.ndarray:
    """Flag hull vertices to cluster at: waterline ends and sharp turns."""
    t = np.diff(v, axis=0)
    ang = np.arctan2(t[:, 1], t[:, 0])
    turn = np.abs(np.angle(np.exp(1j * (ang[1:] - ang[:-1]))))
    flags = np.ones(len(v), dtype=bool)
    flags[1:-1] = turn > _CORNER_ANGLE
    return flags


def _edge_nodes(m: int, start: bool, end: bool) -> np.ndarray:
    """Parameter values in [0, 1] of ``m`` sub-panels, clustered at flagged ends."""
    s = np.linspace(0.0, 1.0, m + 1)
    if start and end:
        return 0.5 * (1.0 - np.cos(np.pi * s))
    if start:
        return 1.0 - np.cos(0.5 * np.pi * s)
    if end:
        return np.sin(0.5 * np.pi * s)
    return s


def _panels(v: np.ndarray, n_hull: int, n_modes: int):
    """Panel end points of the closed interior boundary (hull then lid).

    Returns
    -------
    a, b : ndarray, shape (M, 2)
        Panel start and end points, traversed clockwise.
    n_lid : int
        Number of lid panels (the last ``n_lid`` panels).
    """
    edges = np.diff(v, axis=0)
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    perim = lengths.sum()
    corners = _corner_flags(v)
    pts = [v[:1]]
    for k in range(len(edges)):
        m = max(1, int(round(n_hull * lengths[k] / perim)))
        s = _edge_nodes(m, corners[k], corners[k + 1])[1:]
        pts.append(v[k] + s[:, None] * edges[k])
    hull_pts = np.vstack(pts)
    beam = v[0, 0] - v[-1, 0]
    n_lid = max(4 * n_modes + 4, n_hull // 2, int(round(n_hull * beam / perim)))
    s = _edge_nodes(n_lid, True, True)
    lid_pts = np.column_stack([v[-1, 0] + s * beam, np.zeros_like(s)])
    nodes = np.vstack([hull_pts, lid_pts[1:]])
    a, b = nodes[:-1], nodes[1:]
    return a, b, n_lid


# --------------------------------------------------------------------------
# Rankine BEM
# --------------------------------------------------------------------------
def _influence(a: np.ndarray, b: np.ndarray):
    """Single and double layer matrices of constant panels, G = ln r / 2 pi.

    ``S[i, j] = int_j G(p_i, q) ds_q`` and
    ``D[i, j] = int_j dG/dn_q(p_i, q) ds_q`` (principal value on i = j), with
    ``p_i`` the mid-point of panel i and ``n`` the outward normal of the
    clockwise contour (``n = (-t_z, t_y)``).
    """
    d = b - a
    L = np.hypot(d[:, 0], d[:, 1])
    t = d / L[:, None]
    nrm = np.column_stack([-t[:, 1], t[:, 0]])
    p = 0.5 * (a + b)
    rel = p[:, None, :] - a[None, :, :]
    xi = np.einsum("ijk,jk->ij", rel, t)
    eta = np.einsum("ijk,jk->ij", rel, nrm)
    np.fill_diagonal(eta, 0.0)
    Lj = L[None, :]

    def prim(x):
        r2 = x * x + eta * eta
        with np.errstate(divide="ignore", invalid="ignore"):
            xlog = np.where(r2 > 0.0, 0.5 * x * np.log(r2), 0.0)
            at = np.where(eta != 0.0, eta * np.arctan(x / eta), 0.0)
        return xlog - x + at

    S = (prim(xi) - prim(xi - Lj)) / (2.0 * np.pi)
    with np.errstate(divide="ignore", invalid="ignore"):
        ang = np.where(eta != 0.0, np.arctan((Lj - xi) / eta) + np.arctan(xi / eta), 0.0)
    D = -ang / (2.0 * np.pi)
    return S, D, L


def _lid_eigen(a: np.ndarray, b: np.ndarray, n_lid: int, n_modes: int):
    """Lowest eigenpairs of the discrete lid DtN operator (unit-size geometry)."""
    S, D, L = _influence(a, b)
    m = len(L)
    lid = slice(m - n_lid, m)
    rhs = D[:, lid].copy()
    rhs[np.arange(m - n_lid, m), np.arange(n_lid)] -= 0.5
    dtn = np.linalg.solve(S, rhs)[lid, :]
    w = np.sqrt(L[lid])
    sym = w[:, None] * dtn / w[None, :]
    sym = 0.5 * (sym + sym.T)
    vals, vecs = np.linalg.eigh(sym)
    vecs = vecs / w[:, None]
    return vals[:n_modes], vecs[:, :n_modes]


def _solve_level(v: np.ndarray, n_hull: int, n_modes: int, symmetric: bool):
    yc = 0.5 * (v[0, 0] + v[-1, 0])
    scale = _size(v)
    u = (v - np.array([yc, 0.0])) / scale
    a, b, n_lid = _panels(u, n_hull, n_modes)
    vals, vecs = _lid_eigen(a, b, n_lid, n_modes)
    if np.any(vals <= 0.0):
        raise RuntimeError("non-positive interior eigenvalue: discretisation too coarse")
    parity = [None] * n_modes
    if symmetric:
        for k in range(n_modes):
            c = np.dot(vecs[:, k], vecs[::-1, k]) / np.dot(vecs[:, k], vecs[:, k])
            parity[k] = SYMMETRIC if c > 0.5 else ANTISYMMETRIC if c < -0.5 else None
    return vals / scale, tuple(parity), len(a) - n_lid


def interior_eigenfrequencies(
    hull,
    n: int = 3,
    *,
    g: float = _G_DEFAULT,
    n_panels: int | None = None,
    rtol: float = 1e-3,
    max_panels: int = 1024,
) -> InteriorModes:
    r"""Irregular frequencies of one surface-piercing hull (interior eigenproblem).

    Solves paper A's interior problem (Wu & Price 1986, Appendix eq. A1):
    Laplace in the hull interior, :math:`\phi = 0` on the wetted contour,
    :math:`\partial\phi/\partial z = \nu\phi` on the interior waterline, by a
    Rankine BEM giving the lid Dirichlet-to-Neumann operator (see module
    notes).  Valid for any simple polygonal hull (triangles, polygonal
    circles, heeled asymmetric hulls).

    Parameters
    ----------
    hull : array_like, shape (N+1, 2)
        Wetted-contour vertices ``(y, z)`` in m, first and last on ``z = 0``,
        from the larger-``y`` waterline point round to the smaller-``y`` one.
    n : int, optional
        Number of frequencies wanted (lowest first).
    g : float, optional
        Acceleration of gravity, m/s^2.
    n_panels : int, optional
        Number of hull panels (approximately: each hull edge gets a rounded
        share, at least one).  The lid gets the same panel density but at
        least ``n_panels // 2`` and ``4 n + 4`` panels (the modes live near
        the lid).  Default ``None``: automatic refinement from
        ``max(32, number of hull edges)`` hull panels, doubling until the relative change of every frequency
        is below ``rtol``.
    rtol : float, optional
        Relative convergence tolerance on omega of the automatic refinement
        (change between two levels; with the second-order convergence the
        remaining error is about a third of it).
    max_panels : int, optional
        Largest hull panel count of the automatic refinement.

    Returns
    -------
    InteriorModes
        Frequencies (rad/s), wavenumbers (1/m), parity, panel count and
        convergence control.

    Raises
    ------
    ValueError
        For an invalid hull (see the geometry convention), ``n < 1``,
        ``g <= 0``, ``n_panels < 3``, ``rtol <= 0`` or ``max_panels < 32``.
    RuntimeError
        If the discretisation is so coarse that an eigenvalue is not positive.

    Notes
    -----
    Error of the constant-panel collocation decreases roughly as
    ``n_panels**-2`` for hulls whose waterline corners are not re-entrant.
    The frequencies are those of the given *polygon*: a polygonal circle
    converges to the polygon's values, not the circle's.
    """
    v = _validate_hull(hull)
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    n = int(n)
    if not g > 0.0:
        raise ValueError(f"g must be positive, got {g!r}")
    if not rtol > 0.0:
        raise ValueError(f"rtol must be positive, got {rtol!r}")
    if int(max_panels) != max_panels or max_panels < _N_START:
        raise ValueError(f"max_panels must be an integer >= {_N_START}, got {max_panels!r}")
    symmetric = _is_mirror_symmetric(v)

    if n_panels is not None:
        if int(n_panels) != n_panels or n_panels < 3:
            raise ValueError(f"n_panels must be an integer >= 3, got {n_panels!r}")
        nu, parity, nh = _solve_level(v, int(n_panels), n, symmetric)
        return InteriorModes(
            omega=np.sqrt(g * nu), nu=nu, parity=parity, n_panels=nh,
            change=np.full(n, np.nan), converged=True,
        )

    n_hull = max(_N_START, len(v) - 1)
    nu, parity, nh = _solve_level(v, n_hull, n, symmetric)
    omega = np.sqrt(g * nu)
    converged = False
    change = np.full(n, np.nan)
    while 2 * n_hull <= max_panels:
        n_hull *= 2
        nu, parity, nh = _solve_level(v, n_hull, n, symmetric)
        new = np.sqrt(g * nu)
        change = np.abs(new - omega)
        omega = new
        logger.debug("interior eigenfrequencies: %d hull panels, omega = %s", nh, omega)
        if np.all(change <= rtol * omega):
            converged = True
            break
    if not converged:
        logger.warning(
            "interior eigenfrequencies not converged to rtol=%g with %d hull panels "
            "(max relative change %.3g)", rtol, nh, float(np.max(change / omega)),
        )
    return InteriorModes(omega=omega, nu=nu, parity=parity, n_panels=nh, change=change,
                         converged=converged)


def irregular_frequencies(
    hulls: Sequence, n: int = 3, g: float = _G_DEFAULT, **kwargs
) -> IrregularFrequencies:
    r"""Irregular frequencies of a multi-hull section (union over the hulls).

    Each surface-piercing hull has its own interior problem (paper A, eq. A1);
    the integral equation (paper A, eq. 23/25 with M hulls) fails at the
    union of their eigenfrequencies.  Fully submerged (closed) hulls are
    skipped.

    Parameters
    ----------
    hulls : sequence of array_like
        Hull vertex arrays ``(y, z)`` in m (see the module's geometry
        convention).  A single ``(N+1, 2)`` array is accepted as one hull.
    n : int, optional
        Number of frequencies per surface-piercing hull.
    g : float, optional
        Acceleration of gravity, m/s^2.
    **kwargs
        Passed to :func:`interior_eigenfrequencies` (``n_panels``, ``rtol``,
        ``max_panels``).

    Returns
    -------
    IrregularFrequencies
        Sorted union (rad/s) with the index of the hull of each frequency.

    Raises
    ------
    ValueError
        If any surface-piercing hull is invalid, or ``hulls`` is empty.
    """
    if isinstance(hulls, np.ndarray) and hulls.ndim == 2:
        hulls = [hulls]
    hulls = list(hulls)
    if not hulls:
        raise ValueError("hulls is empty")
    omegas, idx, par, last = [], [], [], []
    converged = True
    for i, h in enumerate(hulls):
        if is_submerged(h):
            logger.debug("hull %d is fully submerged: no irregular frequencies", i)
            continue
        res = interior_eigenfrequencies(h, n, g=g, **kwargs)
        omegas.append(res.omega)
        idx.append(np.full(n, i))
        par.extend(res.parity)
        last.append(res.omega[-1])
        converged &= res.converged
    if not omegas:
        empty = np.zeros(0)
        return IrregularFrequencies(empty, empty, np.zeros(0, dtype=int), (), math.inf, True)
    omega = np.concatenate(omegas)
    index = np.concatenate(idx)
    # sort by omega; equal frequencies (identical hulls) by hull index
    order = np.lexsort((index, np.round(omega / omega.max(), 9)))
    omega = omega[order]
    return IrregularFrequencies(
        omega=omega,
        nu=omega**2 / g,
        hull_index=index[order],
        parity=tuple(par[k] for k in order),
        complete_below=float(min(last)),
        converged=bool(converged),
    )


# --------------------------------------------------------------------------
# Closed forms and paper A's empirical estimate
# --------------------------------------------------------------------------
def rectangle_eigenfrequencies(beam: float, draft: float, n: int = 3, *, g: float = _G_DEFAULT):
    r"""Interior eigenfrequencies of a rectangular section (closed form).

    :math:`\omega_m^2 = g k_m \coth(k_m h)`, :math:`k_m = m\pi/B`, the
    :math:`h_e = h`, :math:`B_e = B` limit of paper A's eq. 24.  Mode ``m`` is
    :math:`\sin(k_m(y + B/2))\sinh(k_m(z + h))`: symmetric (heave) for odd
    ``m``, antisymmetric (sway/roll) for even ``m``.

    Parameters
    ----------
    beam, draft : float
        Beam B and draft h, m.
    n : int, optional
        Number of frequencies.
    g : float, optional
        Acceleration of gravity, m/s^2.

    Returns
    -------
    omega : ndarray
        Frequencies, rad/s, ascending.
    parity : tuple of str
        ``"symmetric"`` / ``"antisymmetric"`` per mode.
    """
    if not (beam > 0 and draft > 0):
        raise ValueError(f"beam and draft must be positive, got {beam!r}, {draft!r}")
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    m = np.arange(1, int(n) + 1)
    k = m * np.pi / beam
    omega = np.sqrt(g * k / np.tanh(k * draft))
    parity = tuple(SYMMETRIC if mm % 2 else ANTISYMMETRIC for mm in m)
    return omega, parity


def triangle_eigenfrequencies(draft: float, n: int = 3, *, g: float = _G_DEFAULT):
    r"""Interior eigenfrequencies of paper A's triangle (apex 90 deg down, B = 2h).

    Paper A, Appendix eqs. A2-A4: symmetric (heave) modes have
    :math:`\tan kh = -\tanh kh` and :math:`\nu = k\tanh kh`; antisymmetric
    (sway/roll) modes :math:`\tan kh = \tanh kh` and :math:`\nu = k\coth kh`.
    Roots are found exactly (brentq), not with the approximation A5.

    Parameters
    ----------
    draft : float
        Draft h = B/2, m.
    n : int, optional
        Number of frequencies (both parities merged, ascending).
    g : float, optional
        Acceleration of gravity, m/s^2.

    Returns
    -------
    omega : ndarray
        Frequencies, rad/s, ascending.
    parity : tuple of str
    """
    if not draft > 0:
        raise ValueError(f"draft must be positive, got {draft!r}")
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    out = []
    for m in range(1, int(n) + 1):
        # symmetric: sin x cosh x + cos x sinh x = 0 in ((m - 1/2) pi, m pi)
        xs = brentq(lambda x: math.sin(x) + math.cos(x) * math.tanh(x),
                    (m - 0.5) * math.pi, m * math.pi, xtol=1e-14)
        out.append((xs * math.tanh(xs) / draft, SYMMETRIC))
        # antisymmetric: sin x cosh x - cos x sinh x = 0 in (m pi, (m + 1/2) pi)
        xa = brentq(lambda x: math.sin(x) - math.cos(x) * math.tanh(x),
                    m * math.pi, (m + 0.5) * math.pi, xtol=1e-14)
        out.append((xa / math.tanh(xa) / draft, ANTISYMMETRIC))
    out.sort()
    out = out[: int(n)]
    omega = np.sqrt(g * np.array([o[0] for o in out]))
    return omega, tuple(o[1] for o in out)


def equivalent_rectangle_exponent(m: int) -> float:
    r"""Correction exponent of paper A's eq. 24, :math:`\alpha_m = (1 + \ln m)/8`.

    The OCR of paper A reads "α = (1+nm)/8"; ``(1 + ln m)/8`` is the reading
    that reproduces all three numbers the paper quotes from eq. 24:
    :math:`\alpha_1 = 1/8` gives 1.53 (triangle, :math:`\omega\sqrt{B/2g}`) and
    1.87 (half-immersed circle, :math:`\omega^2 a/g`);
    :math:`\alpha_2 = (1+\ln 2)/8 = 0.2116` gives 1.94 (triangle, m = 2).
    The reading ``(1 + m)/8`` fails both the circle (1.90) and m = 2 (2.03).

    Parameters
    ----------
    m : int
        Mode number, >= 1.

    Returns
    -------
    float
        alpha_m (dimensionless).
    """
    if int(m) != m or m < 1:
        raise ValueError(f"mode number m must be a positive integer, got {m!r}")
    return (1.0 + math.log(m)) / 8.0


def _area_and_mid_draft(v: np.ndarray):
    """Immersed area (m^2) and draft below the waterline mid-point (m)."""
    poly = np.vstack([v, v[:1]])
    area = -0.5 * np.sum(poly[:-1, 0] * poly[1:, 1] - poly[1:, 0] * poly[:-1, 1])
    ym = 0.5 * (v[0, 0] + v[-1, 0])
    y0, z0, y1, z1 = v[:-1, 0], v[:-1, 1], v[1:, 0], v[1:, 1]
    lo, hi = np.minimum(y0, y1), np.maximum(y0, y1)
    hit = (lo <= ym) & (ym <= hi) & (hi > lo)
    s = (ym - y0[hit]) / (y1[hit] - y0[hit])
    zs = z0[hit] + s * (z1[hit] - z0[hit])
    zs = zs[zs < 0.0]
    if zs.size == 0:
        raise ValueError("hull contour does not cross the vertical through the waterline mid-point")
    return float(area), float(-zs.max())


def equivalent_rectangle_estimate(hull, n: int = 1, alpha: float | None = None, *,
                                  g: float = _G_DEFAULT) -> np.ndarray:
    r"""Paper A's empirical "equivalent rectangle" irregular frequencies, eq. 24.

    Wu & Price (1986), eq. 24:

    .. math::

        \omega_m = \{g k_m \coth(k_m h_e)\}^{1/2}, \quad k_m = m\pi/B_e, \quad
        B_e = C^{\alpha} B_s, \quad h_e = A/B_e, \quad C = A/(B_s h_s),

    with A the section (immersed) area, :math:`B_s` the waterline beam and
    :math:`h_s` the draft measured at the mid-point of the beam.  For a true
    rectangle (C = 1) it is exact.  The correction exponent is
    :func:`equivalent_rectangle_exponent`, :math:`\alpha_m = (1 + \ln m)/8` (reconstructed from
    the OCR "(1+nm)/8", see there).

    Parameters
    ----------
    hull : array_like, shape (N+1, 2)
        Surface-piercing hull vertices ``(y, z)``, m.
    n : int, optional
        Number of frequencies, m = 1..n (m odd symmetric, even antisymmetric
        in the rectangle analogy).
    alpha : float, optional
        Override the exponent with one value for every m (e.g. 1/8).
        Default: the paper's :math:`\alpha_m`.
    g : float, optional
        Acceleration of gravity, m/s^2.

    Returns
    -------
    ndarray
        omega_1..omega_n, rad/s.
    """
    v = _validate_hull(hull)
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    area, h_s = _area_and_mid_draft(v)
    b_s = v[0, 0] - v[-1, 0]
    c = area / (b_s * h_s)
    m = np.arange(1, int(n) + 1)
    if alpha is None:
        a = np.array([equivalent_rectangle_exponent(mm) for mm in m])
    else:
        a = np.full(m.shape, float(alpha))
    b_e = c**a * b_s
    h_e = area / b_e
    k = m * np.pi / b_e
    return np.sqrt(g * k / np.tanh(k * h_e))
