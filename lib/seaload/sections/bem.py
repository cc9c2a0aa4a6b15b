"""Source-distribution (Frank 1967 close-fit) panel method for 2D sections at zero speed, one or more hulls.

Method
------
Frank, W. (1967) "Oscillation of cylinders in or below the free surface of
deep fluids", NSRDC Report 2375: the wetted contour is divided into straight
panels carrying constant source strengths sigma_j; the potential is
``phi(x) = sum_j sigma_j int_j G(x, q) dl_q`` with the free-surface Green
function of :mod:`seaload.sections.green` (deep or finite depth), and the body
condition is collocated at the panel midpoints::

    sigma_i / 2 + sum_j sigma_j d/dn_i int_j G dl = V_i        (normal into the fluid)

Irregular frequencies (the eigenfrequencies of the interior sloshing problem,
at which this equation is singular; Frank 1967, John 1950) are removed as by
Ohmatsu (1975) (Kleinman 1982 gives the uniqueness proof): source panels are
added on the interior waterline ("lid") of each surface-piercing hull and the
vertical velocity on the lid, seen from inside the hull, is set to zero::

    -sigma_i + sum_j sigma_j d/dz int_j G dl = 0                (lid rows)

(the source layer on z = 0 sends its whole flux downwards).  The exterior
solution is unchanged.  The lid stops one waterline-panel length short of the
hull on each side: a lid touching the hull makes a T-junction of source layers
whose end singularity costs an O(h) error with a large constant (measured on a
2 x 1 rectangle: 6 % in a22 at 0.8 omega_1 with 64 panels, 0.01 % with the
gap).  The interior problem then keeps the free-surface condition only on the
two gaps, so its eigenfrequencies move up to nu ~ 1/gap, i.e. to wavelengths of
a few panels, beyond the resolution of the mesh.

Conventions (the project's): exp(-i omega t); z up, z = 0 the mean free
surface; normals out of the body into the fluid; dofs (Sway, Heave, Roll),
roll about +x (y towards z), ``n_4 = (y - y_r) n_z - (z - z_r) n_y``; forces
``F_i = -int p n_i dl``, ``p = i omega rho phi``; radiation force
``F_i = (omega^2 a_ij + i omega b_ij) xi_j``; incident beam-sea wave of unit
amplitude travelling towards +y, ``phi_0 = -i g/omega f(z) e^{iky}``.
"""

import logging
from collections import OrderedDict

import numpy as np
from scipy.linalg import lu_factor, lu_solve

from ..constants import DEFAULTS
from ..waves import airy_waves_velocity, group_velocity, wavenumber
from . import green
from .geometry import check_panelling

LOG = logging.getLogger(__name__)

__all__ = [
    "DOFS",
    "PanelSection",
    "SourceSolution",
    "rigid_body_normals",
    "solve",
    "radiation_and_diffraction",
    "infinite_frequency_added_mass",
]

#: Degrees of freedom of the 2D section, in this order.
DOFS = ("Sway", "Heave", "Roll")

_GEOM_TOL = 1e-9
#: Gap between the lid ends and the hull, in waterline panel lengths (see module notes).
_LID_GAP = 1.0
#: Default lid: at least this many panels per hull (see :func:`_lid_count`) ...
_LID_PANELS = 16
#: ... or panels this many times the hull's mean panel length, whichever is more.
_LID_COARSENING = 2.0


# --------------------------------------------------------------------------- geometry


def _check_hull(hull, index, water_depth):
    v = np.asarray(hull, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
        raise ValueError(f"hull {index}: expected an array of vertices (y, z) of shape (N+1, 2) with N >= 2, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"hull {index}: vertices must be finite")
    scale = max(1.0, float(np.max(np.abs(v))))
    tol = _GEOM_TOL * scale
    seg = np.diff(v, axis=0)
    if np.any(np.hypot(seg[:, 0], seg[:, 1]) <= tol):
        raise ValueError(f"hull {index}: zero-length panel (repeated vertex)")
    if np.any(v[:, 1] > tol):
        raise ValueError(f"hull {index}: vertices above the free surface z = 0 (give the wetted contour only)")
    if np.isfinite(water_depth) and np.any(v[:, 1] < -water_depth + tol):
        raise ValueError(f"hull {index}: vertices on or below the sea bed z = -{water_depth}")
    closed = np.all(np.abs(v[0] - v[-1]) <= tol)
    if closed:
        if np.any(v[:, 1] >= -tol):
            raise ValueError(f"hull {index}: a closed (submerged) hull must lie strictly below z = 0")
        poly = v
        kind = "submerged"
    else:
        if abs(v[0, 1]) > tol or abs(v[-1, 1]) > tol:
            raise ValueError(f"hull {index}: a surface-piercing hull must start and end on z = 0 (got z = {v[0, 1]}, {v[-1, 1]})")
        if np.any(v[1:-1, 1] >= -tol):
            raise ValueError(f"hull {index}: interior vertices of a surface-piercing hull must be below z = 0")
        if not v[0, 0] > v[-1, 0]:
            raise ValueError(f"hull {index}: order the vertices from the waterline point with the larger y to the one with the smaller y")
        v[0, 1] = 0.0
        v[-1, 1] = 0.0
        poly = np.vstack([v, v[:1]])
        kind = "piercing"
    area = 0.5 * np.sum(poly[:-1, 0] * poly[1:, 1] - poly[1:, 0] * poly[:-1, 1])
    if not area < 0:
        raise ValueError(f"hull {index}: vertices must run clockwise in the y-z plane (y right, z up); signed area {area:.3g} >= 0")
    return v, kind, -area


def _lid_count(v, lid_panels, gap):
    width = v[0, 0] - v[-1, 0] - 2 * gap
    if lid_panels is not None:
        n = int(lid_panels)
        if n < 1:
            raise ValueError(f"lid_panels must be >= 1, got {lid_panels}")
        return n
    # The lid only suppresses the interior resonance, so it need not follow the hull's panelling:
    # _LID_PANELS panels, or panels _LID_COARSENING times the hull's mean panel length when that gives
    # more, and never more than panels of the mean length (the former default).  The hull panels are
    # sized for the shortest wavelength (geometry.auto_panel_size), so the lid keeps half their panels
    # per wavelength.  Measured against 512-panel solutions (tests/test_sections_speed.py): 2 x 1 m
    # rectangle and triangle, 64-128 hull panels, 0.3 rad/s to 1.01 x the fourth irregular frequency,
    # deep and d = 2 m: lids of 16-24 panels change the results from the former default (31-90 panels)
    # by <= 2.7e-4 of each curve's peak, against discretisation errors of 1.0e-3-4.8e-3.  A quarter
    # of the hull's panels per wavelength was too few: on a 20 x 9 m rectangle at omega = 4 rad/s
    # (lambda = 3.9 m, 17 lid panels of 1.2 m) the heave damping, 1e-7 of a33, came out negative.
    seg = np.hypot(*np.diff(v, axis=0).T)
    n_mean = max(2, int(np.ceil(width / float(np.mean(seg)) - 1e-9)))
    return min(n_mean, max(_LID_PANELS, int(np.ceil(n_mean / _LID_COARSENING))))


class PanelSection:
    """Panelled 2D section (one or more hulls) with its frequency-independent influence data.

    Parameters
    ----------
    hulls : sequence of array_like
        Each hull a float array (N+1, 2) of vertices (y, z), m: surface-piercing
        (first and last on z = 0, clockwise from the larger-y waterline point)
        or fully submerged (closed, clockwise).
    water_depth : float, default ``np.inf``
        m.
    irregular_frequency_removal : bool, default False
        Add lid panels on the interior waterline of each surface-piercing hull.
    lid_panels : int or sequence of int, optional
        Lid panel counts (per hull); default: 16, or panels twice the hull's
        mean panel length if that gives more, but never more panels than of the
        mean panel length (measured: changes results by <= 2.7e-4 of each
        curve's peak from a lid of the mean panel length, see :func:`_lid_count`).

    Attributes
    ----------
    a, b : (n, 2) panel end points (body panels first, then lid panels)
    midpoints, normals, lengths : collocation points, unit normals into the fluid (lid: +z), m
    hull_index : (n,) hull of each panel; ``is_lid`` : (n,) bool
    n_body : number of body panels
    areas : submerged area of each hull, m^2
    """

    def __init__(self, hulls, water_depth=np.inf, *, irregular_frequency_removal=False, lid_panels=None):
        if isinstance(hulls, np.ndarray) and hulls.ndim == 2:
            hulls = [hulls]
        hulls = list(hulls)
        if not hulls:
            raise ValueError("at least one hull is needed")
        self.water_depth = float(np.asarray(green._check_depth(water_depth)))
        checked = [_check_hull(h, i, self.water_depth) for i, h in enumerate(hulls)]
        self.hulls = [c[0] for c in checked]
        self.kinds = [c[1] for c in checked]
        self.areas = np.array([c[2] for c in checked])
        a, b, hid = [], [], []
        for i, v in enumerate(self.hulls):
            a.append(v[:-1])
            b.append(v[1:])
            hid.append(np.full(len(v) - 1, i))
        self.n_body = int(sum(len(x) for x in a))
        self.irregular_frequency_removal = bool(irregular_frequency_removal)
        lid = np.zeros(self.n_body, bool)
        if self.irregular_frequency_removal:
            counts = lid_panels if np.ndim(lid_panels) else [lid_panels] * len(self.hulls)
            lid_list = []
            for i, (v, kind) in enumerate(zip(self.hulls, self.kinds)):
                if kind != "piercing":
                    continue
                gap = _LID_GAP * 0.5 * (np.hypot(*(v[1] - v[0])) + np.hypot(*(v[-1] - v[-2])))
                gap = min(gap, 0.25 * (v[0, 0] - v[-1, 0]))
                n = _lid_count(v, counts[i], gap)
                # from smaller to larger y (normal +z), inset by `gap` from the hull
                ys = np.linspace(v[-1, 0] + gap, v[0, 0] - gap, n + 1)
                pts = np.column_stack([ys, np.zeros_like(ys)])
                a.append(pts[:-1])
                b.append(pts[1:])
                hid.append(np.full(n, i))
                lid_list.append(n)
            lid = np.concatenate([lid, np.ones(int(sum(lid_list)), bool)])
        self.a = np.ascontiguousarray(np.concatenate(a))
        self.b = np.ascontiguousarray(np.concatenate(b))
        self.hull_index = np.concatenate(hid)
        self.is_lid = lid
        t = self.b - self.a
        self.lengths = np.hypot(t[:, 0], t[:, 1])
        t = t / self.lengths[:, None]
        self.normals = np.column_stack([-t[:, 1], t[:, 0]])
        self.midpoints = 0.5 * (self.a + self.b)
        self.n_panels = self.a.shape[0]
        self._check_no_overlap()
        self.rankine = green.rankine_matrices(self.midpoints, self.a, self.b, self.water_depth)
        jump = np.where(self.is_lid, -1.0, 0.5)
        self._jump = jump
        LOG.debug("PanelSection: %d body panels, %d lid panels, depth %s", self.n_body, self.n_panels - self.n_body, self.water_depth)

    def _check_no_overlap(self):
        mids = self.midpoints[: self.n_body]
        hid = self.hull_index[: self.n_body]
        for i, v in enumerate(self.hulls):
            others = mids[hid != i]
            if others.size == 0:
                continue
            poly = v if self.kinds[i] == "submerged" else np.vstack([v, v[:1]])
            inside = _points_in_polygon(others, poly)
            if np.any(inside):
                raise ValueError(f"hull {i} overlaps another hull")

    def _gauss_points(self, n, body_only):
        """Gauss-Legendre points ``q`` (panels, n, 2) and weights times panel length ``wl`` (cached)."""
        cache = self.__dict__.setdefault("_gauss_cache", {})
        key = (int(n), bool(body_only))
        if key not in cache:
            x, w = green.gauss_legendre(n)
            t = 0.5 * (x + 1)
            s = self.body if body_only else slice(None)
            a, b, ell = self.a[s], self.b[s], self.lengths[s]
            q = a[:, None, :] + (b - a)[:, None, :] * t[None, :, None]
            cache[key] = (q, 0.5 * w[None, :] * ell[:, None])
        return cache[key]

    @property
    def body(self):
        """Slice of the body panels (the lid panels follow them)."""
        return slice(0, self.n_body)

    def width(self):
        """Horizontal extent of the panels, m."""
        return float(np.ptp(np.concatenate([self.a[:, 0], self.b[:, 0]])))

    def influence(self, nu):
        """Influence matrices at the collocation points for nu = omega^2/g (1/m).

        Returns
        -------
        S : (n, n) complex
            Potential at collocation point i of unit source strength on panel j, m.
        A : (n, n) complex
            Left-hand side of the collocation equations: normal derivative
            (body rows) or vertical derivative (lid rows) including the jump
            (+1/2 body, -1 lid).
        """
        S, Sn = green.panel_influence(self.midpoints, self.a, self.b, nu, self.water_depth, rankine=self.rankine, normals=self.normals)
        Sn[np.diag_indices_from(Sn)] += self._jump
        return S, Sn


def _points_in_polygon(pts, poly):
    y, z = pts[:, 0][:, None], pts[:, 1][:, None]
    y1, z1 = poly[:-1, 0][None, :], poly[:-1, 1][None, :]
    y2, z2 = poly[1:, 0][None, :], poly[1:, 1][None, :]
    cond = (z1 > z) != (z2 > z)
    with np.errstate(divide="ignore", invalid="ignore"):
        yint = y1 + (z - z1) * (y2 - y1) / (z2 - z1)
    return np.sum(cond & (y < yint), axis=1) % 2 == 1


def rigid_body_normals(section, reference_point=(0.0, 0.0), points=None, normals=None):
    """Generalised normals (n_2, n_3, n_4) = (n_y, n_z, (y - y_r) n_z - (z - z_r) n_y) of the body panels.

    Parameters
    ----------
    section : PanelSection
    reference_point : (float, float), default (0, 0)
        Roll reference point (y_r, z_r), m.
    points, normals : array_like, optional
        Evaluate at these points with these normals instead of the body panel midpoints.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        Dimensionless for sway and heave, m for roll.
    """
    yr, zr = _check_reference_point(reference_point)
    p = section.midpoints[section.body] if points is None else np.asarray(points, float)
    n = section.normals[section.body] if normals is None else np.asarray(normals, float)
    return np.column_stack([n[:, 0], n[:, 1], (p[:, 0] - yr) * n[:, 1] - (p[:, 1] - zr) * n[:, 0]])


def _check_reference_point(reference_point):
    rp = np.asarray(reference_point, dtype=float)
    if rp.shape != (2,) or not np.all(np.isfinite(rp)):
        raise ValueError(f"reference_point must be a finite pair (y_r, z_r) in m, got {reference_point!r}")
    return float(rp[0]), float(rp[1])


# --------------------------------------------------------------------------- solution


class SourceSolution:
    """Source strengths on the panels for one frequency and a set of prescribed normal velocities.

    Attributes
    ----------
    section : PanelSection
    omega, nu, wavenumber, g : float
        rad/s, 1/m (omega^2/g), 1/m (real root of the dispersion relation), m/s^2.
    sigma : (n_panels, n_rhs) complex
        Source strengths (m/s per unit of the prescribed velocity), body then lid panels.
    potential : (n_body, n_rhs) complex
        Potential at the body collocation points, m^2/s per (m/s).
    """

    def __init__(self, section, omega, g, sigma, S, wavenumber_=None):
        self.section = section
        self.omega = float(omega)
        self.g = float(g)
        self.nu = self.omega**2 / self.g
        self.wavenumber = float(wavenumber(self.omega, section.water_depth, self.g) if wavenumber_ is None else wavenumber_)
        self.sigma = sigma
        self.potential = S[section.body] @ sigma

    def _field_matrices(self, points):
        p = np.asarray(points, dtype=float)
        if p.ndim != 2 or p.shape[1] != 2 or not np.all(np.isfinite(p)):
            raise ValueError("points must be a finite array of shape (n, 2)")
        if np.any(p[:, 1] > _GEOM_TOL * max(1.0, np.max(np.abs(p)))):
            raise ValueError("field points must lie in the fluid, z <= 0")
        if np.isfinite(self.section.water_depth) and np.any(p[:, 1] < -self.section.water_depth):
            raise ValueError("field points below the sea bed")
        p = p.copy()
        p[:, 1] = np.minimum(p[:, 1], 0.0)
        s = self.section
        return green.panel_influence(p, s.a, s.b, self.nu, s.water_depth)

    def field_potential(self, points):
        """Potential at field points (n, 2) in the fluid (z <= 0, outside the hulls), shape (n, n_rhs)."""
        S, _, _ = self._field_matrices(points)
        return S @ self.sigma

    def field_velocity(self, points):
        """Fluid velocity (d phi/dy, d phi/dz) at field points, shape (n, 2, n_rhs)."""
        _, Sy, Sz = self._field_matrices(points)
        return np.stack([Sy @ self.sigma, Sz @ self.sigma], axis=1)

    def far_field_amplitudes(self):
        """Complex wave amplitudes A+ and A- (shape (2, n_rhs), index 0 = +y side).

        ``eta = (i omega/g) phi(z=0) ~ A+- exp(i k |y|)`` as ``y -> +-inf``, per unit
        of the prescribed normal velocity: with the far field of the Green
        function, ``A+- = (omega/g) c(k) sum_j sigma_j int_j f(zeta) e^{-+ik eta} dl``
        (deep water: f = e^{k zeta}, c = 1; finite depth: f = cosh k(zeta+d), c = cosh kd / (2kN0)).
        """
        s = self.section
        k = self.wavenumber
        d = s.water_depth
        q, wl = s._gauss_points(8, body_only=False)
        eta, zeta = q[..., 0], q[..., 1]
        if np.isfinite(d):
            kd = k * d
            e2 = np.exp(-2 * kd)
            f = 0.5 * (np.exp(k * zeta) + np.exp(-k * (zeta + 2 * d)))  # e^{-kd} cosh k(zeta+d)
            c = 0.5 * (1 + e2) / (kd * e2 + 0.25 * (1 - e2 * e2))  # cosh kd e^{-kd} / (2 k N0 e^{-2kd})
        else:
            f = np.exp(k * zeta)
            c = 1.0
        Ip = np.sum(wl * f * np.exp(-1j * k * eta), axis=1)
        Im = np.sum(wl * f * np.exp(1j * k * eta), axis=1)
        pre = self.omega / self.g * c
        return pre * np.stack([Ip @ self.sigma, Im @ self.sigma])


def _check_positive(value, name):
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return v


def _factorize(section, omega, g):
    omega = _check_positive(omega, "omega (rad/s)")
    g = _check_positive(g, "g (m/s^2)")
    nu = omega**2 / g
    S, A = section.influence(nu)
    return S, lu_factor(A, check_finite=True)


def solve(section, omega, normal_velocity, *, g=DEFAULTS["g"]):
    """Source strengths for prescribed normal velocities on the body panels.

    Parameters
    ----------
    section : PanelSection or sequence of hulls
        The panelled section (build it once to reuse the frequency-independent
        matrices over a frequency sweep).
    omega : float
        rad/s.
    normal_velocity : array_like, shape (n_body,) or (n_body, n_rhs)
        Prescribed normal velocity (into the fluid) at each body panel, m/s,
        one column per problem (e.g. each hull moving separately).
    g : float, default 9.81
        m/s^2.

    Returns
    -------
    SourceSolution

    Warns
    -----
    seaload.resolution.ResolutionWarning
        Panels too coarse for the section or for ``omega``
        (:func:`seaload.sections.geometry.check_panelling`).
    """
    if not isinstance(section, PanelSection):
        section = PanelSection(section)
    _normal_velocity(section, normal_velocity)  # input errors before the resolution warning
    check_panelling(section.hulls, _check_positive(omega, "omega (rad/s)"), section.water_depth,
                    g=_check_positive(g, "g (m/s^2)"))
    return solve_unchecked(section, omega, normal_velocity, g=g)


def _normal_velocity(section, normal_velocity):
    V = np.asarray(normal_velocity)
    V = V.reshape(V.shape[0], -1) if V.ndim else V
    if V.ndim != 2 or V.shape[0] != section.n_body:
        raise ValueError(f"normal_velocity must have {section.n_body} rows (one per body panel), got shape {np.shape(normal_velocity)}")
    if not np.all(np.isfinite(V)):
        raise ValueError("normal_velocity must be finite")
    return V


def solve_unchecked(section, omega, normal_velocity, *, g=DEFAULTS["g"]):
    """:func:`solve` of a PanelSection without the panelling check (callers that checked it once)."""
    V = _normal_velocity(section, normal_velocity)
    S, lu = _factorize(section, omega, g)
    rhs = np.zeros((section.n_panels, V.shape[1]), complex)
    rhs[: section.n_body] = V
    sigma = lu_solve(lu, rhs)
    return SourceSolution(section, omega, g, sigma, S)


_CACHE = OrderedDict()
_CACHE_SIZE = 16


def _cached_section(hulls, water_depth, irregular_frequency_removal, lid_panels=None):
    if isinstance(hulls, PanelSection):
        return hulls
    if isinstance(hulls, np.ndarray) and hulls.ndim == 2:
        hulls = [hulls]
    arrs = [np.ascontiguousarray(np.asarray(h, float)) for h in hulls]
    key = (tuple((h.shape, h.tobytes()) for h in arrs), float(water_depth), bool(irregular_frequency_removal), repr(lid_panels))
    sec = _CACHE.get(key)
    if sec is None:
        sec = PanelSection(arrs, water_depth, irregular_frequency_removal=irregular_frequency_removal, lid_panels=lid_panels)
        _CACHE[key] = sec
        if len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    else:
        _CACHE.move_to_end(key)
    return sec


def panel_gauss_points(section, n=6):
    """Gauss points (n_panels, n, 2) and weights (n_panels, n), m, of the hull panels of ``section``."""
    return section._gauss_points(n, body_only=True)


def radiation_and_diffraction(
    hulls,
    omega,
    *,
    water_depth=np.inf,
    rho=DEFAULTS["rho"],
    g=DEFAULTS["g"],
    reference_point=(0.0, 0.0),
    irregular_frequency_removal=False,
    lid_panels=None,
):
    """Added mass, damping, exciting forces and far-field waves of a 2D section in beam seas.

    One LU factorisation per frequency solves the three rigid-body radiation
    problems (Sway, Heave, Roll of the whole section, unit velocity) and the
    diffraction problem of a unit-amplitude wave travelling towards +y.

    Parameters
    ----------
    hulls : sequence of array_like or PanelSection
        Hull vertices (see :class:`PanelSection`); a ``PanelSection`` (or
        repeated calls with the same hulls, through an internal cache) reuses
        the frequency-independent matrices.  With a ``PanelSection`` its own
        water depth and lid are used and ``water_depth``,
        ``irregular_frequency_removal`` and ``lid_panels`` are ignored.
    omega : float
        Angular frequency, rad/s.
    water_depth : float, default ``np.inf``
        m.
    rho : float, default 1000
        kg/m^3.
    g : float, default 9.81
        m/s^2.
    reference_point : (float, float), default (0, 0)
        Roll reference point (y_r, z_r), m.
    irregular_frequency_removal : bool, default False
        Ohmatsu (1975) lid on each surface-piercing hull.
    lid_panels : int, optional
        Lid panel count per hull (default: see :class:`PanelSection`).

    Returns
    -------
    dict of numpy arrays (per unit length of section)
        ``added_mass`` (3, 3) [kg/m, kg, kg m], ``radiation_damping`` (3, 3)
        [kg/(m s) ...], index [influenced, radiating] over (Sway, Heave, Roll);
        ``Froude_Krylov_force``, ``diffraction_force``, ``excitation_force``,
        ``excitation_force_haskind`` (3,) complex, N/m per m of wave amplitude;
        ``Froude_Krylov_force_per_hull``, ``diffraction_force_per_hull`` (n_hulls, 3);
        ``radiation_force_per_hull`` (n_hulls, 3, 3) complex ``omega^2 a + i omega b``
        on each hull for unit rigid motion of the whole section, with
        ``added_mass_per_hull``, ``radiation_damping_per_hull``;
        ``radiation_far_field`` (2, 3) wave amplitudes A+, A- per unit motion
        amplitude; ``diffraction_far_field`` (2,) scattered amplitudes per unit
        incident amplitude; ``radiation_potential`` (n_body, 3) per unit velocity;
        ``diffraction_potential`` (n_body,); ``panel_midpoints``, ``panel_normals``,
        ``panel_lengths``, ``panel_hull``; ``omega``, ``wavenumber``, ``nu``.

    Warns
    -----
    seaload.resolution.ResolutionWarning
        Panels too coarse for the section or for ``omega``
        (:func:`seaload.sections.geometry.check_panelling`).
    """
    section = _cached_section(hulls, water_depth, irregular_frequency_removal, lid_panels)
    _check_positive(rho, "rho (kg/m^3)")  # input errors before the resolution warning
    _check_reference_point(reference_point)
    check_panelling(section.hulls, _check_positive(omega, "omega (rad/s)"), section.water_depth,
                    g=_check_positive(g, "g (m/s^2)"))
    return radiation_and_diffraction_unchecked(section, omega, rho=rho, g=g, reference_point=reference_point)


def radiation_and_diffraction_unchecked(section, omega, *, rho=DEFAULTS["rho"], g=DEFAULTS["g"], reference_point=(0.0, 0.0)):
    """:func:`radiation_and_diffraction` of a PanelSection without the panelling check (callers that checked it)."""
    rho = _check_positive(rho, "rho (kg/m^3)")
    g = _check_positive(g, "g (m/s^2)")
    omega = _check_positive(omega, "omega (rad/s)")
    yr, zr = _check_reference_point(reference_point)
    d = section.water_depth
    body = section.body
    nb = section.n_body
    mid = section.midpoints[body]
    nrm = section.normals[body]
    ell = section.lengths[body]
    hid = section.hull_index[body]
    nmodes = rigid_body_normals(section, (yr, zr))

    # incident wave at the collocation points (RHS) and at Gauss points (forces)
    beta = np.pi / 2
    q, wl = panel_gauss_points(section)
    ng = q.shape[1]
    # incident velocity at the collocation points and the Gauss points in one call
    pts = np.concatenate([mid, q.reshape(-1, 2)])
    vel0_all = airy_waves_velocity(0.0, pts[:, 0], pts[:, 1], omega, beta, d, g)
    vel0 = vel0_all[:nb]
    dphi0_dn = vel0[:, 1] * nrm[:, 0] + vel0[:, 2] * nrm[:, 1]
    k = wavenumber(omega, d, g)
    vel0_q = vel0_all[nb:].reshape(nb, ng, 3)
    # beam seas: v = i k phi_0 (d/dy of e^{iky}), so phi_0 needs no third evaluation of the dispersion relation
    phi0_q = vel0_q[..., 1] / (1j * k)
    dphi0_dn_q = vel0_q[..., 1] * nrm[:, 0:1] + vel0_q[..., 2] * nrm[:, 1:2]
    nq = np.stack(
        [np.broadcast_to(nrm[:, 0:1], q.shape[:2]), np.broadcast_to(nrm[:, 1:2], q.shape[:2]),
         (q[..., 0] - yr) * nrm[:, 1:2] - (q[..., 1] - zr) * nrm[:, 0:1]], axis=-1)

    S, lu = _factorize(section, omega, g)
    rhs = np.zeros((section.n_panels, 4), complex)
    rhs[:nb, :3] = nmodes
    rhs[:nb, 3] = -dphi0_dn
    sigma = lu_solve(lu, rhs)
    sol = SourceSolution(section, omega, g, sigma, S, k)
    phi = sol.potential  # (nb, 4)
    phi_r = phi[:, :3]
    phi_d = phi[:, 3]

    # radiation: F_i = -omega^2 rho int phi_j n_i dl per unit motion amplitude
    nl = nmodes * ell[:, None]
    hulls_n = len(section.hulls)
    onehot = (hid[None, :] == np.arange(hulls_n)[:, None]).astype(float)  # (n_hulls, nb)
    integ_h = np.einsum("hp,pi,pj->hij", onehot, nl, phi_r)  # int over hull h of phi_j n_i
    Frad_h = -(omega**2) * rho * integ_h
    integ = integ_h.sum(axis=0)
    added_mass = -rho * integ.real
    damping = -rho * omega * integ.imag

    # exciting forces per unit wave amplitude
    fk_h = -1j * omega * rho * np.einsum("hp,pqi,pq->hi", onehot, nq * wl[..., None], phi0_q)
    dif_h = -1j * omega * rho * np.einsum("hp,pi,p->hi", onehot, nl, phi_d)
    fk = fk_h.sum(axis=0)
    dif = dif_h.sum(axis=0)
    # Haskind: F_i = -i omega rho int (phi_0 n_i - phi_i dphi_0/dn) dl
    dphi0_int = np.sum(dphi0_dn_q * wl, axis=1)  # per panel
    haskind = fk + 1j * omega * rho * (phi_r.T @ dphi0_int)

    A = sol.far_field_amplitudes()  # per unit velocity / per unit incident amplitude
    far_rad = -1j * omega * A[:, :3]

    return {
        "dofs": DOFS,
        "omega": omega,
        "nu": omega**2 / g,
        "wavenumber": sol.wavenumber,
        "water_depth": d,
        "rho": rho,
        "g": g,
        "added_mass": added_mass,
        "radiation_damping": damping,
        "Froude_Krylov_force": fk,
        "diffraction_force": dif,
        "excitation_force": fk + dif,
        "excitation_force_haskind": haskind,
        "Froude_Krylov_force_per_hull": fk_h,
        "diffraction_force_per_hull": dif_h,
        "radiation_force_per_hull": Frad_h,
        "added_mass_per_hull": Frad_h.real / omega**2,
        "radiation_damping_per_hull": Frad_h.imag / omega,
        "radiation_far_field": far_rad,
        "diffraction_far_field": A[:, 3],
        "radiation_potential": phi_r,
        "diffraction_potential": phi_d,
        "panel_midpoints": mid.copy(),
        "panel_normals": nrm.copy(),
        "panel_lengths": ell.copy(),
        "panel_hull": hid.copy(),
    }


def infinite_frequency_added_mass(hulls, *, rho=DEFAULTS["rho"], reference_point=(0.0, 0.0)):
    """Added mass (3, 3) at infinite frequency, deep water (phi = 0 on z = 0).

    Same panel method with the Green function ``(1/2pi)(ln r - ln r1)``, the
    ``nu -> inf`` limit of the free-surface Green function (source and
    negative image).  kg/m, kg, kg m per unit length.  Panels too coarse for
    the section's geometry raise a :class:`seaload.resolution.ResolutionWarning`
    (:func:`seaload.sections.geometry.check_panelling`, without its wavelength criterion).
    """
    section = _cached_section(hulls, np.inf, False)
    check_panelling(section.hulls)
    rho = _check_positive(rho, "rho (kg/m^3)")
    R = section.rankine
    inv2pi = 0.5 / np.pi
    S = inv2pi * (R[0] - R[3])
    A = inv2pi * (section.normals[:, 0:1] * (R[1] - R[4]) + section.normals[:, 1:2] * (R[2] - R[5]))
    A[np.diag_indices_from(A)] += 0.5
    nmodes = rigid_body_normals(section, reference_point)
    sigma = np.linalg.solve(A, nmodes)
    phi = S @ sigma
    return -rho * (nmodes * section.lengths[:, None]).T @ phi
