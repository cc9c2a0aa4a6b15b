"""Geometry of 2D sections: one or more hulls in the y-z plane, panelled for the 2D solvers.

A hull is kept as its whole *outline*, a closed polygon that may rise above the
free surface, so that a heeled section is obtained by rotating the outline and
clipping it again at z = 0 (Wu & Price 1986, Fig. 6: twin hull heeled 15 deg).
The *wetted contour* that the solvers consume is the clipped outline without
its waterline, re-panelled:

* surface-piercing hull: vertices (y_i, z_i), i = 0..N, from the waterline
  point with the larger y, down and round the hull, to the waterline point with
  the smaller y (clockwise with y to the right and z up), so the fluid lies to
  the left of the direction of travel and the outward normal of a panel with
  unit tangent (t_y, t_z) is (-t_z, t_y);
* fully submerged hull: the same orientation, closed (last vertex = first).

Panels are distributed over the contour's straight edges in proportion to their
lengths (at least one each) and clustered towards the corners with a blended
cosine spacing; curved hulls (circles) are outlines with many short edges.

How many panels: a section built with ``n_panels`` (per hull) or ``panel_size``
(m) is panelled so; one built with neither (the default) is panelled at solve
time for an accuracy ``tolerance`` (default 1e-2 of each coefficient curve's
peak) by :func:`auto_panel_size`, from the hull size, its smallest dimension,
the gaps between hulls, the keel clearance and the shortest wavelength.  An
explicit panelling coarser than the same criteria allow at about 5 % of a
curve's peak gets a :class:`seaload.resolution.ResolutionWarning` from the
solvers (:func:`check_panelling`).
"""

from dataclasses import dataclass, field, replace

import numpy as np

__all__ = [
    "DEFAULT_TOLERANCE",
    "auto_panel_size",
    "panelling_criteria",
    "check_panelling",
    "PanellingCriterion",
    "Hull",
    "Section",
    "rectangle",
    "semicircle",
    "circle",
    "triangle",
    "submerged_rectangle",
    "submerged_circle",
    "from_offsets",
    "from_contour",
    "multi_hull",
]

_TOL = 1e-9  # relative geometric tolerance (points on z = 0, closure, coincident vertices)


# --------------------------------------------------------------------------- polygon helpers
def _signed_area(poly):
    """Shoelace signed area of a closed polygon (first vertex repeated last); > 0 counter-clockwise."""
    y, z = poly[:, 0], poly[:, 1]
    return 0.5 * np.sum(y[:-1] * z[1:] - y[1:] * z[:-1])


def _segments_cross(p, q):
    """True where segments p[i] and q[j] properly intersect (shared end points excluded)."""
    a, b = p[:, None, 0, :], p[:, None, 1, :]
    c, d = q[None, :, 0, :], q[None, :, 1, :]

    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])

    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    scale = np.maximum(np.abs(b - a).max(axis=-1), np.abs(d - c).max(axis=-1)) ** 2
    eps = _TOL * scale
    return (o1 * o2 < -eps * eps) & (o3 * o4 < -eps * eps) | (
        (np.abs(o1) <= eps) & (np.abs(o2) <= eps) & _collinear_overlap(a, b, c, d, eps)
    )


def _collinear_overlap(a, b, c, d, eps):
    """Overlap of collinear segments by more than a point."""
    t = b - a
    tt = np.maximum(np.sum(t * t, axis=-1), 1e-300)
    s1 = np.sum((c - a) * t, axis=-1) / tt
    s2 = np.sum((d - a) * t, axis=-1) / tt
    lo, hi = np.minimum(s1, s2), np.maximum(s1, s2)
    return (np.minimum(hi, 1.0) - np.maximum(lo, 0.0)) > 1e-6


def _check_simple(poly, what):
    """Raise ValueError if the closed polygon ``poly`` crosses itself."""
    segs = np.stack([poly[:-1], poly[1:]], axis=1)
    n = len(segs)
    cross = _segments_cross(segs, segs)
    idx = np.arange(n)
    neighbours = (np.abs(idx[:, None] - idx[None, :]) <= 1) | (np.abs(idx[:, None] - idx[None, :]) == n - 1)
    cross &= ~neighbours
    if np.any(cross):
        i, j = np.argwhere(cross)[0]
        raise ValueError(f"{what} crosses itself (edges {i} and {j})")


def _close(poly):
    poly = np.asarray(poly, dtype=float)
    if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
        raise ValueError("a contour is an array of at least three (y, z) points")
    if not np.all(np.isfinite(poly)):
        raise ValueError("contour points must be finite")
    if np.linalg.norm(poly[0] - poly[-1]) > _TOL * np.ptp(poly, axis=0).max():
        poly = np.vstack([poly, poly[:1]])
    else:
        poly = poly.copy()
        poly[-1] = poly[0]
    # drop repeated consecutive vertices
    keep = np.r_[True, np.linalg.norm(np.diff(poly, axis=0), axis=1) > _TOL * np.ptp(poly, axis=0).max()]
    poly = poly[keep]
    if np.linalg.norm(poly[0] - poly[-1]) > 0:
        poly = np.vstack([poly, poly[:1]])
    return poly


def _clip_below_surface(poly):
    """Sutherland-Hodgman clip of a closed polygon to the half plane z <= 0 (closed result, may be empty)."""
    out = []
    pts = poly[:-1]
    n = len(pts)
    for i in range(n):
        p, q = pts[i], pts[(i + 1) % n]
        p_in, q_in = p[1] <= 0.0, q[1] <= 0.0
        if p_in:
            out.append(p)
        if p_in != q_in:
            s = p[1] / (p[1] - q[1])
            out.append(np.array([p[0] + s * (q[0] - p[0]), 0.0]))
    if len(out) < 3:
        return np.empty((0, 2))
    out = np.array(out)
    out[np.abs(out[:, 1]) <= _TOL * np.ptp(poly, axis=0).max(), 1] = 0.0
    return _close(out)


def _cluster(n, clustering):
    """Parameters in [0, 1] of n panels along an edge, blended cosine spacing towards both ends."""
    t = np.linspace(0.0, 1.0, n + 1)
    return (1.0 - clustering) * t + clustering * 0.5 * (1.0 - np.cos(np.pi * t))


def _resample_polyline(points, panel_size):
    """Points at equal arc-length steps (no longer than ``panel_size``) along a polyline, end points kept."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.r_[0.0, np.cumsum(seg)]
    n = max(2, int(np.ceil(s[-1] / panel_size - 1e-9)))
    t = np.linspace(0.0, s[-1], n + 1)
    out = np.column_stack([np.interp(t, s, points[:, 0]), np.interp(t, s, points[:, 1])])
    out[0], out[-1] = points[0], points[-1]
    return out


# --------------------------------------------------------------------------- hull
@dataclass(frozen=True)
class Hull:
    """One hull of a section: its outline (closed, clockwise, may rise above z = 0).

    Parameters
    ----------
    outline : (M, 2) array
        Corner vertices (y, z), m, of the closed polygon (last = first).
    curved : bool
        True if the outline approximates a curve by many short edges: every
        edge is then one panel and no corner clustering is applied.
    resample : bool
        Curved hulls only: the outline is a fine sampling of the curve (much
        finer than any panelling), so the wetted part is re-divided into equal
        arc lengths at the section's panel size instead of one panel per edge
        (the automatic panelling's circles, :func:`circle`).
    """

    outline: np.ndarray
    curved: bool = False
    resample: bool = False

    def __post_init__(self):
        poly = _close(self.outline)
        if _signed_area(poly) > 0:
            poly = poly[::-1].copy()  # make it clockwise
        _check_simple(poly, "hull outline")
        if abs(_signed_area(poly)) <= _TOL * np.ptp(poly, axis=0).max() ** 2:
            raise ValueError("hull outline encloses no area")
        object.__setattr__(self, "outline", poly)

    @property
    def wetted_polygon(self):
        """Closed clockwise polygon of the immersed part (outline clipped at z = 0)."""
        return _clip_below_surface(self.outline)

    def corners(self):
        """Wetted contour through its corner vertices (see module docstring for orientation)."""
        wet = self.wetted_polygon
        if wet.size == 0:
            raise ValueError("hull lies entirely above the free surface")
        on_surface = np.abs(wet[:, 1]) == 0.0
        edges_on_surface = np.flatnonzero(on_surface[:-1] & on_surface[1:])
        if len(edges_on_surface) == 0:
            return wet  # fully submerged (closed)
        if len(edges_on_surface) > 1:
            raise ValueError("hull cuts the free surface in more than two points: split it into separate hulls")
        i = edges_on_surface[0]  # clockwise: the waterline edge runs from smaller to larger y
        ring = wet[:-1]
        start = (i + 1) % len(ring)
        contour = np.vstack([ring[start:], ring[: i + 1]]) if start else ring.copy()
        if contour[0, 0] < contour[-1, 0]:
            raise ValueError("internal error: wetted contour orientation")
        return contour

    @property
    def waterline(self):
        """(y_left, y_right) of the hull's waterline, m; None if submerged."""
        c = self.corners()
        if np.allclose(c[0], c[-1]):
            return None
        return (c[-1, 0], c[0, 0])

    def panelled(self, panel_size, clustering):
        """Wetted contour with panels no longer than ``panel_size`` (m).

        A curved hull keeps one panel per outline edge, unless it is a
        ``resample`` hull: then its wetted polyline is re-divided into equal arc
        lengths no longer than ``panel_size``.
        """
        c = self.corners()
        if self.curved and self.resample:
            return _resample_polyline(c, panel_size)
        pieces = [c[:1]]
        for p, q in zip(c[:-1], c[1:]):
            length = np.linalg.norm(q - p)
            n = 1 if self.curved else max(1, int(np.ceil(length / panel_size - 1e-9)))
            t = _cluster(n, clustering if n > 2 else 0.0)[1:]
            pieces.append(p + t[:, None] * (q - p))
        return np.vstack(pieces)

    def rotated(self, angle, about):
        """Outline rotated by ``angle`` (rad, positive = roll, y towards z) about point ``about``."""
        c, s = np.cos(angle), np.sin(angle)
        r = self.outline - np.asarray(about, float)
        out = np.column_stack([c * r[:, 0] - s * r[:, 1], s * r[:, 0] + c * r[:, 1]]) + np.asarray(about, float)
        return replace(self, outline=out)

    def translated(self, dy, dz=0.0):
        return replace(self, outline=self.outline + np.array([dy, dz]))


# --------------------------------------------------------------------------- section
@dataclass(frozen=True)
class Section:
    """A 2D section: one or more hulls, and how finely to panel them.

    Parameters
    ----------
    hulls : sequence of Hull
    n_panels : int, optional
        Target number of panels on the wetted contour of each hull (the largest
        wetted contour sets the panel size shared by all hulls).
    panel_size : float, optional
        Maximum panel length, m; overrides ``n_panels``.
    tolerance : float, default :data:`DEFAULT_TOLERANCE` (1e-2)
        Accuracy target of the automatic panelling, used when neither
        ``n_panels`` nor ``panel_size`` is given: the panel size is
        :func:`auto_panel_size` for the frequencies and depth of the solve
        (errors below ``tolerance`` times each coefficient curve's peak).
    clustering : float, default 0.5
        Blend between uniform (0) and full cosine (1) spacing towards corners.
    name : str
        Label used in datasets and plots.
    """

    hulls: tuple
    n_panels: int = None
    panel_size: float = None
    clustering: float = 0.5
    name: str = ""
    tolerance: float = None
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        hulls = tuple(self.hulls)
        if not hulls or not all(isinstance(h, Hull) for h in hulls):
            raise ValueError("a Section needs one or more Hull objects")
        object.__setattr__(self, "hulls", hulls)
        if self.n_panels is not None and (int(self.n_panels) != self.n_panels or self.n_panels < 2):
            raise ValueError(f"n_panels must be an integer >= 2, got {self.n_panels!r}")
        if self.tolerance is None:
            object.__setattr__(self, "tolerance", DEFAULT_TOLERANCE)
        if not (np.isfinite(self.tolerance) and 0 < self.tolerance < 1):
            raise ValueError(f"tolerance must be in (0, 1) (a fraction of each curve's peak), got {self.tolerance!r}")
        if self.panel_size is not None and not self.panel_size > 0:
            raise ValueError(f"panel_size must be > 0 m, got {self.panel_size!r}")
        if not 0.0 <= self.clustering <= 1.0:
            raise ValueError(f"clustering must be in [0, 1], got {self.clustering!r}")
        corners = [h.corners() for h in hulls]  # validates each hull
        if len(hulls) > 1:
            polys = [h.wetted_polygon for h in hulls]
            for i in range(len(polys)):
                for j in range(i + 1, len(polys)):
                    si = np.stack([polys[i][:-1], polys[i][1:]], axis=1)
                    sj = np.stack([polys[j][:-1], polys[j][1:]], axis=1)
                    inside = _point_in_polygon(polys[j][0], polys[i]) or _point_in_polygon(polys[i][0], polys[j])
                    if np.any(_segments_cross(si, sj)) or inside:
                        raise ValueError(f"hulls {i} and {j} overlap")
        del corners

    # ---- derived geometry
    @property
    def n_hulls(self):
        return len(self.hulls)

    @property
    def automatic(self):
        """True if the panel size comes from ``tolerance`` (neither ``n_panels`` nor ``panel_size`` given)."""
        return self.n_panels is None and self.panel_size is None

    @property
    def auto_panelled(self):
        """True if :func:`auto_panel_size` alone sets the panels: :attr:`automatic`, and no curved hull keeps the
        vertices of a polygon built with ``n_panels`` (one panel per edge, see :class:`Hull`).  The solvers check
        every other panelling (:func:`check_panelling`)."""
        return self.automatic and all(h.resample or not h.curved for h in self.hulls)

    def nominal_panel_size(self, omega_max=None, water_depth=np.inf):
        """Panel size (m) the section is panelled with: ``panel_size``, the largest contour / ``n_panels``, or automatic."""
        if self.panel_size is not None:
            return float(self.panel_size)
        if self.n_panels is not None:
            return max(_wetted_lengths(self)) / self.n_panels
        return auto_panel_size(self, omega_max, water_depth, tolerance=self.tolerance)

    def contours(self, omega_max=None, water_depth=np.inf):
        """Panelled wetted contours, one (N_i + 1, 2) array per hull (see module docstring).

        Parameters
        ----------
        omega_max : float, optional
            Highest angular frequency of the solve, rad/s, and
        water_depth : float, default ``np.inf``
            water depth, m: used only by the automatic panelling (see
            :func:`auto_panel_size`; without ``omega_max`` its wavelength
            criterion is left out).
        """
        key = ("contours", None, None) if not self.automatic else (
            "contours", None if omega_max is None else float(omega_max), float(water_depth))
        if key not in self._cache:
            size = self.nominal_panel_size(omega_max, water_depth)
            if self.automatic:
                _check_auto_count(self, size, omega_max, water_depth)
            self._cache[key] = [h.panelled(size, self.clustering) for h in self.hulls]
        return [c.copy() for c in self._cache[key]]

    @property
    def surface_piercing(self):
        """One bool per hull."""
        return [h.waterline is not None for h in self.hulls]

    @property
    def waterline_beam(self):
        """Total waterline beam B of all hulls, m (the B of low-frequency limits)."""
        return float(sum(w[1] - w[0] for w in (h.waterline for h in self.hulls) if w is not None))

    @property
    def draft(self):
        """Deepest point of the section below z = 0, m."""
        return float(-min(h.corners()[:, 1].min() for h in self.hulls))

    @property
    def area(self):
        """Submerged area S, m^2 (per unit length: displaced volume)."""
        return float(sum(abs(_signed_area(h.wetted_polygon)) for h in self.hulls))

    @property
    def centroid(self):
        """Centre of buoyancy (y_B, z_B), m."""
        total, m = 0.0, np.zeros(2)
        for h in self.hulls:
            p = h.wetted_polygon
            y, z = p[:, 0], p[:, 1]
            cross = y[:-1] * z[1:] - y[1:] * z[:-1]
            a = 0.5 * cross.sum()
            m += np.array([np.sum((y[:-1] + y[1:]) * cross), np.sum((z[:-1] + z[1:]) * cross)]) / 6.0
            total += a
        return m / total

    def is_symmetric(self, tol=1e-9):
        """True if the section is its own mirror image in y = 0."""
        scale = max(np.ptp(h.outline, axis=0).max() for h in self.hulls)
        def key(ring):
            return (len(ring), *ring.mean(axis=0))

        own = sorted((_canonical_ring(h.wetted_polygon, scale) for h in self.hulls), key=key)
        mirrored = sorted((_canonical_ring(h.wetted_polygon * [-1, 1], scale) for h in self.hulls), key=key)
        return all(a.shape == b.shape and np.allclose(a, b, atol=tol * scale) for a, b in zip(own, mirrored))

    # ---- transformations
    def heeled(self, angle, about=(0.0, 0.0)):
        """The whole section (outlines above water included) rotated by ``angle`` and re-clipped at z = 0.

        Parameters
        ----------
        angle : float
            Heel angle, rad; positive is a positive roll (starboard, +y, up).
        about : (float, float)
            Centre of rotation (y, z), m.

        Notes
        -----
        The displacement is not re-balanced: the heeled section is the same
        outline at the same height (Wu & Price 1986 heel their twin hull this way).
        """
        if abs(angle) > np.pi / 2:
            raise ValueError(f"heel angle {angle!r} rad is beyond 90 deg: radians expected")
        return replace(self, hulls=tuple(h.rotated(angle, about) for h in self.hulls), _cache={})

    def with_resolution(self, n_panels=None, panel_size=None, tolerance=None):
        """The same section panelled differently.

        ``n_panels`` or ``panel_size`` fix the panelling; with neither, the
        panelling is automatic with ``tolerance`` (default: this section's).
        A curved hull built for automatic panelling (a fine polygon, see
        :class:`Hull` ``resample``) is re-divided to the requested size; one
        built with ``n_panels`` keeps its vertices (one panel per edge).
        """
        return replace(self, n_panels=n_panels, panel_size=panel_size,
                       tolerance=self.tolerance if tolerance is None else tolerance, _cache={})


# --------------------------------------------------------------------------- automatic panelling
#: Default accuracy target of the automatic panelling: errors below 1 % of each coefficient curve's peak.
DEFAULT_TOLERANCE = 1e-2
#: Panels on the largest wetted contour at ``tolerance`` = 1e-2 (the semicircle's sway converges at first order).
AUTO_PANELS_PER_HULL = 128
#: Panels across the smaller of each hull's wetted width and height at ``tolerance`` = 1e-2.
AUTO_PANELS_PER_FEATURE = 6
#: Panels across the narrowest gap between hulls, the keel clearance and a submerged hull's depth, at 1e-2.
AUTO_PANELS_PER_GAP = 2
#: Panels per shortest wavelength of the solve at ``tolerance`` = 1e-2.
AUTO_PANELS_PER_WAVELENGTH = 10
#: Number of edges of the fine polygon of the wetted arc of an automatically panelled circle.
_FINE_ARC_EDGES = 512


#: Most panels the automatic panelling may give a section (all hulls): 4000 panels are dense 2D matrices of
#: about 0.25 GB each; a section that needs more (a beam/draft ratio of the order of 1000, a gap of 1e-4 of
#: the beam, a wavelength far below the hull size) is refused with the reason instead of exhausting memory.
MAX_AUTO_PANELS = 4000


def _check_auto_count(section, size, omega_max, water_depth):
    total = sum(length / size for length in _wetted_lengths(section))
    if not np.isfinite(total) or total > MAX_AUTO_PANELS:
        raise ValueError(f"{section.name}: the automatic panelling needs about {total:.3g} panels of {size:.3g} m "
                         f"(more than {MAX_AUTO_PANELS}): the section's smallest feature, gap or wavelength "
                         f"(omega_max = {omega_max}, water_depth = {water_depth}) is tiny against its size; pass "
                         "n_panels or panel_size, or a larger tolerance")


def _wetted_lengths(section):
    return [float(np.sum(np.linalg.norm(np.diff(h.corners(), axis=0), axis=1))) for h in section.hulls]


def _polygon_distance(p, q):
    """Smallest distance between two closed polygons that do not overlap, m (vertex-to-edge, both ways)."""
    def one_way(pts, poly):
        a, b = poly[:-1], poly[1:]
        t = b - a
        tt = np.maximum(np.sum(t * t, axis=1), 1e-300)
        s = np.clip(np.einsum("pk,ek->pe", pts, t) - np.sum(a * t, axis=1), 0.0, None) / tt
        s = np.minimum(s, 1.0)
        foot = a[None] + s[..., None] * t[None]
        return np.min(np.linalg.norm(pts[:, None] - foot, axis=-1))
    return min(one_way(p[:-1], q), one_way(q[:-1], p))


def auto_panel_size(section, omega_max=None, water_depth=np.inf, *, tolerance=DEFAULT_TOLERANCE, g=9.81):
    """Panel size (m) for which the 2D panel method is accurate to ``tolerance`` of each curve's peak.

    The smallest of five lengths, each divided by a panel count measured to
    meet 1e-2 and scaled by ``1e-2 / tolerance`` (first-order convergence,
    the slowest measured; polygonal rectangles converge at second order):

    * the largest wetted contour / ``AUTO_PANELS_PER_HULL`` (128): the
      semicircle against Ursell's multipoles (1949) converges like 1/N and its
      sway damping is 1.0 % of its peak off at 96 panels, 0.8 % at 128;
    * each hull's smaller wetted dimension (width or height) /
      ``AUTO_PANELS_PER_FEATURE`` (6): shallow-draft rectangles against
      matched eigenfunctions (20 x 1 m at d/h = 2: 1.5 % at 2.9 panels per
      draft, 0.65 % at 5.8);
    * the narrowest gap between hulls, the keel clearance ``water_depth -
      draft`` and the depth of a submerged hull's top /
      ``AUTO_PANELS_PER_GAP`` (2): an 8 x 1 m rectangle at d/h = 1.1 (0.1 m
      under the keel) is 1.9 % off at 0.6 panels per clearance, 0.5 % at 1.3;
    * the shortest wavelength ``2 pi / k(omega_max)`` /
      ``AUTO_PANELS_PER_WAVELENGTH`` (10), if ``omega_max`` is given: a 2 x 1 m
      rectangle at d/h = 6 up to omega^2 B / g = 40 is 5.7 % off at 2.5
      panels per wavelength, 0.7 % at 5, 0.16 % at 10.

    All errors are the largest difference over 12-30 frequencies, relative to
    the curve's peak, of added mass, damping (Sway, Heave, Roll, Sway-Roll)
    and exciting forces, with the lid on.  The resulting default for compact
    sections is about 130 panels per hull (rectangles of B/T = 2 to 20 at
    d/h = 1.1 to 6: 0.1-0.7 % off the eigenfunction solution; the semicircle
    0.8 % off Ursell's).  The gap between hulls shares the keel clearance's
    count (both are channels between two walls); there is no independent
    twin-hull solution to calibrate it on, only the self-convergence of
    ``tests/test_sections_defaults.py``.  The same lengths
    (:func:`panelling_criteria`) set the warning thresholds of
    :func:`check_panelling` for explicit panellings.

    Parameters
    ----------
    section : Section
    omega_max : float, optional
        Highest angular frequency to be solved, rad/s.
    water_depth : float, default ``np.inf``
        m.
    tolerance : float, default 1e-2
        Target error relative to each coefficient curve's peak, in (0, 1).
    g : float, default 9.81
        m/s^2 (dispersion relation of the wavelength criterion).

    Returns
    -------
    float
        Maximum panel length, m.

    Notes
    -----
    The errors were measured with irregular-frequency removal on (the lid),
    the default of :func:`seaload.sections.solve_section`; without it the
    error near an irregular frequency is unbounded whatever the panelling.
    """
    if not (np.isfinite(tolerance) and 0 < tolerance < 1):
        raise ValueError(f"tolerance must be in (0, 1), got {tolerance!r}")
    scale = 1e-2 / tolerance
    criteria = panelling_criteria([h.corners() for h in section.hulls], omega_max, water_depth, g=g)
    return float(min(c.length / (c.panels * scale) for c in criteria))


#: Explicit panellings coarser than these many panels per length raise a ResolutionWarning
#: (:func:`check_panelling`).  Hull, feature and gap: the automatic criteria at a tolerance of 5e-2 (one fifth of
#: ``AUTO_PANELS_PER_*``); wavelength: 2.5 panels, because that criterion converges faster than first order and its
#: 1/5 (2 panels per wavelength) is measured 12.6 % off.  The errors measured at these thresholds
#: (:data:`PANELLING_ERRORS`) are 2.5-5.9 % of a coefficient curve's peak.
WARN_PANELS_PER_HULL = AUTO_PANELS_PER_HULL / 5
WARN_PANELS_PER_FEATURE = AUTO_PANELS_PER_FEATURE / 5
WARN_PANELS_PER_GAP = AUTO_PANELS_PER_GAP / 5
WARN_PANELS_PER_WAVELENGTH = 2.5

#: Error measured at and around each warning threshold: the largest difference over added mass, damping (Sway,
#: Heave, Roll, Sway-Roll) and exciting forces, relative to each curve's peak, lid on, ``panel_size`` fixed
#: (rectangles against matched eigenfunctions with 300 modes, 12 frequencies, omega^2 B / g = 0.05-4, or 30 up
#: to 40 for the wavelength; the semicircle against Ursell's multipoles at 12 frequencies, nu R = 0.05-2.5).
PANELLING_ERRORS = {
    "hull": "semicircle vs Ursell (1949): sway damping 3.2 % of its peak off at 26 panels, 4.2 % at 20, "
            "0.8 % at 128",
    "feature": "20 x 1 m rectangle at d/h = 2 vs eigenfunctions: 3.2 % of the peak at 1.2 panels per draft, "
               "4.9 % at 0.8, 0.6 % at 5.8",
    "gap": "8 x 1 m rectangle at d/h = 1.1 vs eigenfunctions: 2.5 % of the peak at 0.4 panels per clearance, "
           "4.4 % at 0.3, 9.5 % at 0.2, 0.4 % at 1.3",
    "wavelength": "2 x 1 m rectangle at d/h = 6 up to omega^2 B / g = 40 vs eigenfunctions: 5.9 % of the peak "
                  "at 2.5 panels per wavelength, 12.6 % at 2, 0.5 % at 5",
}


@dataclass(frozen=True)
class PanellingCriterion:
    """One length the panels must resolve (see :func:`auto_panel_size`).

    Attributes
    ----------
    name : {"hull", "feature", "gap", "wavelength"}
    what : str
        The length in words (``"the keel clearance"``, ...).
    length : float
        m.
    panels : float
        Panels per ``length`` of the automatic panelling at tolerance 1e-2 (``AUTO_PANELS_PER_*``).
    warn_panels : float
        Fewest panels per ``length`` accepted without a warning (``WARN_PANELS_PER_*``).
    """

    name: str
    what: str
    length: float
    panels: float
    warn_panels: float


def _is_closed(contour, scale):
    return bool(np.linalg.norm(contour[0] - contour[-1]) <= _TOL * scale)


def panelling_criteria(contours, omega_max=None, water_depth=np.inf, *, g=9.81):
    """The lengths a 2D panelling must resolve, the criteria of :func:`auto_panel_size`.

    Parameters
    ----------
    contours : sequence of (N_i + 1, 2) arrays
        Wetted contour (y, z), m, of each hull: from waterline to waterline
        (surface piercing) or closed (submerged), as :meth:`Section.contours`
        or :meth:`Hull.corners` give them.
    omega_max : float, optional
        Highest angular frequency, rad/s (the wavelength criterion; left out without it).
    water_depth : float, default ``np.inf``
        m (the keel-clearance criterion in finite depth).
    g : float, default 9.81
        m/s^2.

    Returns
    -------
    list of PanellingCriterion
        The largest wetted contour (``"hull"``), each hull's smaller wetted
        dimension (``"feature"``), each gap between hulls, each submerged
        hull's top depth and the keel clearance (``"gap"``, those > 0), the
        shortest wavelength (``"wavelength"``).

    Raises
    ------
    ValueError
        Two hulls touch (no gap to panel between them).
    """
    contours = [np.asarray(c, float) for c in contours]
    scale = max(float(np.ptp(c, axis=0).max()) for c in contours)
    closed = [_is_closed(c, scale) for c in contours]
    polys = [c if cl else np.vstack([c, c[:1]]) for c, cl in zip(contours, closed)]
    lengths = [float(np.sum(np.linalg.norm(np.diff(c, axis=0), axis=1))) for c in contours]
    i_max = int(np.argmax(lengths))
    out = [PanellingCriterion("hull", f"the largest wetted contour (hull {i_max})", lengths[i_max],
                              AUTO_PANELS_PER_HULL, WARN_PANELS_PER_HULL)]
    for i, p in enumerate(polys):
        width, height = np.ptp(p, axis=0)
        out.append(PanellingCriterion("feature", f"the smaller wetted dimension of hull {i}", float(min(width, height)),
                                      AUTO_PANELS_PER_FEATURE, WARN_PANELS_PER_FEATURE))
    gaps = []
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            gap = float(_polygon_distance(polys[i], polys[j]))
            if gap <= _TOL * scale:
                raise ValueError(f"hulls {i} and {j} touch (gap {gap:.3g} m): the flow between them cannot be "
                                 "panelled; move them apart or join them into one hull")
            gaps.append((f"the gap between hulls {i} and {j}", gap))
    gaps += [(f"the top depth of submerged hull {i}", float(-p[:, 1].max())) for i, (p, cl) in enumerate(zip(polys, closed))
             if cl]
    if np.isfinite(water_depth):
        draft = float(-min(c[:, 1].min() for c in contours))
        gaps.append(("the keel clearance (water_depth - draft)", float(water_depth) - draft))
    out += [PanellingCriterion("gap", what, gap, AUTO_PANELS_PER_GAP, WARN_PANELS_PER_GAP) for what, gap in gaps
            if gap > 0]  # a keel at or below the sea bed is refused by the solvers' own checks
    if omega_max is not None:
        from ..waves import wavenumber

        k = float(wavenumber(float(omega_max), water_depth, g))
        out.append(PanellingCriterion("wavelength", f"the shortest wavelength (omega = {float(omega_max):.4g} rad/s)",
                                      2 * np.pi / k, AUTO_PANELS_PER_WAVELENGTH, WARN_PANELS_PER_WAVELENGTH))
    return out


def check_panelling(contours, omega_max=None, water_depth=np.inf, *, g=9.81, name="section", stacklevel=2):
    """Warn when an explicit 2D panelling is coarser than the automatic panelling's criteria allow at ~5 %.

    The one check of every public 2D solve entry point (:func:`seaload.sections.solve_section` with an
    explicit ``n_panels`` or ``panel_size``, :func:`seaload.sections.bem.radiation_and_diffraction`,
    :func:`~seaload.sections.bem.solve`, :func:`~seaload.sections.bem.infinite_frequency_added_mass`,
    :func:`seaload.sections.diffraction_split`, :func:`seaload.strip.sectional.sectional_coefficients`).
    The panel size of the panelling is the mean panel length of its coarsest hull (wetted contour length
    over its panel count: the nominal size of :meth:`Section.contours`; corner clustering makes mid-edge
    panels up to 1.3 times longer), compared with each :func:`panelling_criteria` length divided by its
    ``WARN_PANELS_PER_*`` count: panels longer than the keel clearance, a gap or a submerged hull's depth
    allow (``"gap"``), too few panels for the hull (``"hull"``) or its smaller dimension (``"feature"``),
    panels too long for the shortest wavelength (``"wavelength"``).  Each violated criterion gives one
    :class:`seaload.resolution.ResolutionWarning` naming it, the error measured at its threshold
    (:data:`PANELLING_ERRORS`), the panel size found and the automatic one.  The automatic panelling
    (tolerance 1e-2) is five times finer than every threshold and never warns.

    Parameters
    ----------
    contours : sequence of (N_i + 1, 2) arrays
        Panelled wetted contours, m (vertices = panel ends).
    omega_max : float, optional
        Highest angular frequency of the solve, rad/s.
    water_depth : float, default ``np.inf``
        m.
    g : float, default 9.81
        m/s^2.
    name : str
        Section name used in the messages.
    stacklevel : int
        Of :func:`warnings.warn`, counted from the caller of this function (2: its caller's caller).

    Returns
    -------
    list of PanellingCriterion
        The violated criteria (empty if none).

    Raises
    ------
    ValueError
        Two hulls touch (from :func:`panelling_criteria`).
    """
    import warnings

    from ..resolution import ResolutionWarning

    contours = [np.asarray(c, float) for c in contours]
    mean = [float(np.sum(np.linalg.norm(np.diff(c, axis=0), axis=1))) / (len(c) - 1) for c in contours]
    i = int(np.argmax(mean))
    h = mean[i]
    criteria = panelling_criteria(contours, omega_max, water_depth, g=g)
    auto = min(c.length / c.panels for c in criteria)
    violated = []
    for c in criteria:
        limit = c.length / c.warn_panels
        if h > limit * (1 + 1e-9):  # round-off of a panelling built at exactly the threshold
            violated.append(c)
            warnings.warn(
                f"{name}: {c.name} criterion: {c.what}, {c.length:.4g} m, gets {c.length / h:.3g} panels of "
                f"{h:.4g} m (mean length on hull {i}), fewer than {c.warn_panels:g} (panels <= {limit:.4g} m); "
                f"expected error of about 3-6 % of the curves' peaks or more (measured: {PANELLING_ERRORS[c.name]}); the "
                f"automatic panelling (no n_panels or panel_size) uses {c.length / c.panels:.4g} m for this "
                f"criterion ({auto:.4g} m overall)", ResolutionWarning, stacklevel=stacklevel + 1)
    return violated


def _point_in_polygon(pt, poly):
    y, z = poly[:-1, 0], poly[:-1, 1]
    y2, z2 = poly[1:, 0], poly[1:, 1]
    crosses = ((z > pt[1]) != (z2 > pt[1])) & (pt[0] < (y2 - y) * (pt[1] - z) / np.where(z2 != z, z2 - z, 1) + y)
    return bool(np.sum(crosses) % 2)


def _canonical_ring(poly, scale):
    ring = poly[:-1]
    if _signed_area(poly) > 0:
        ring = ring[::-1]
    key = np.lexsort((ring[:, 1], ring[:, 0]))[0]
    return np.round(np.roll(ring, -key, axis=0) / scale, 9)


# --------------------------------------------------------------------------- constructors
def _positive(name, value):
    value = float(value)
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a finite length > 0 m, got {value!r}")
    return value


def _freeboard(draft, freeboard):
    return draft if freeboard is None else _positive("freeboard", freeboard)


def rectangle(beam, draft, *, freeboard=None, center=0.0, n_panels=None, panel_size=None, tolerance=None, name=None):
    """Rectangular section, ``beam`` x ``draft`` (m), centred at y = ``center``.

    The outline rises ``freeboard`` (default: the draft) above z = 0, so that it
    can be heeled.  Panelling: ``n_panels`` per hull, or ``panel_size`` (m),
    or (neither) automatic to ``tolerance`` (see :class:`Section`).
    """
    b, h = _positive("beam", beam) / 2, _positive("draft", draft)
    f = _freeboard(h, freeboard)
    outline = np.array([[b, f], [b, -h], [-b, -h], [-b, f]]) + [center, 0.0]
    return Section((Hull(outline),), n_panels=n_panels, panel_size=panel_size, tolerance=tolerance,
                   name=name or f"rectangle B={beam:g} T={draft:g}")


def triangle(beam, draft, *, freeboard=None, center=0.0, n_panels=None, panel_size=None, tolerance=None, name=None):
    """Triangular section, apex down (Wu & Price 1986 Fig. 5 uses draft = beam / 2); panelling as :func:`rectangle`."""
    b, h = _positive("beam", beam) / 2, _positive("draft", draft)
    f = _freeboard(h, freeboard)
    s = b / h  # half-breadth per unit depth
    outline = np.array([[b + s * f, f], [0.0, -h], [-b - s * f, f]]) + [center, 0.0]
    return Section((Hull(outline),), n_panels=n_panels, panel_size=panel_size, tolerance=tolerance,
                   name=name or f"triangle B={beam:g} T={draft:g}")


def circle(radius, draft, *, center=0.0, n_panels=None, tolerance=None, name=None):
    """Circular section of ``radius`` (m) immersed to ``draft`` (m); draft = radius is the half-immersed circle.

    ``draft`` > 2 radius is a fully submerged circle with its top at depth
    ``draft - 2 radius``.  With ``n_panels`` the circle is a polygon whose
    wetted part has about ``n_panels`` edges, vertices on the circle, one panel
    each; without, it is a fine polygon (512 wetted edges, within 5e-6 radius
    of the circle) re-divided at the automatic panel size for ``tolerance``
    (see :class:`Section`).
    """
    r, t = _positive("radius", radius), _positive("draft", draft)
    zc = r - t
    n_wet = _FINE_ARC_EDGES if n_panels is None else n_panels
    if abs(zc) < r:
        theta_wet = 2 * np.arccos(zc / r)  # wetted arc (rad)
        n_total = int(np.ceil(n_wet * 2 * np.pi / theta_wet))
    else:
        n_total = int(n_wet)
    # vertex at the top (theta = 0 measured clockwise from +z); for the half circle the
    # waterline points at theta = +-pi/2 are vertices when n_total is a multiple of 4
    n_total = 4 * int(np.ceil(n_total / 4))
    theta = np.linspace(0.0, 2 * np.pi, n_total + 1)[:-1]
    outline = np.column_stack([center + r * np.sin(theta), zc + r * np.cos(theta)])
    return Section((Hull(outline, curved=True, resample=n_panels is None),), n_panels=n_panels, tolerance=tolerance,
                   name=name or f"circle R={radius:g} T={draft:g}")


def semicircle(radius, *, center=0.0, n_panels=None, tolerance=None, name=None):
    """Half-immersed circular section (the Ursell 1949 case); panelling as :func:`circle`."""
    return circle(radius, radius, center=center, n_panels=n_panels, tolerance=tolerance, name=name or f"semicircle R={radius:g}")


def submerged_rectangle(beam, height, top_depth, *, center=0.0, n_panels=None, panel_size=None, tolerance=None, name=None):
    """Fully submerged rectangle (a semi-submersible pontoon at operational draught), top at z = -top_depth."""
    b, hh, d = _positive("beam", beam) / 2, _positive("height", height), _positive("top_depth", top_depth)
    outline = np.array([[b, -d], [b, -d - hh], [-b, -d - hh], [-b, -d]]) + [center, 0.0]
    return Section((Hull(outline),), n_panels=n_panels, panel_size=panel_size, tolerance=tolerance,
                   name=name or f"submerged rectangle {beam:g}x{height:g}")


def submerged_circle(radius, center_depth, *, center=0.0, n_panels=None, tolerance=None, name=None):
    """Fully submerged circle of ``radius`` (m) with its centre at z = -center_depth."""
    r, d = _positive("radius", radius), _positive("center_depth", center_depth)
    if d <= r:
        raise ValueError(f"center_depth {d} <= radius {r}: the circle is not submerged")
    return circle(r, d + r, center=center, n_panels=n_panels, tolerance=tolerance, name=name or f"submerged circle R={radius:g}")


def from_offsets(half_breadths, z, *, freeboard=0.0, n_panels=None, panel_size=None, tolerance=None, name="offsets"):
    """Symmetric section from half-breadth offsets ``half_breadths`` (m, >= 0) at heights ``z`` (m, <= 0).

    The offsets run from the keel (lowest z) to the waterline (z = 0); the
    section is mirrored about y = 0.  With ``freeboard`` > 0 the topmost
    half-breadth is carried vertically up that far (so the section can be heeled).
    """
    yb, zz = np.asarray(half_breadths, float), np.asarray(z, float)
    if yb.shape != zz.shape or yb.ndim != 1 or len(yb) < 2:
        raise ValueError("half_breadths and z must be 1-D arrays of the same length (>= 2)")
    if np.any(yb < 0) or np.any(np.diff(zz) <= 0):
        raise ValueError("half_breadths must be >= 0 and z strictly increasing from keel to waterline")
    if np.any(zz > 0):
        raise ValueError("offset points lie above the free surface (z > 0)")
    if zz[-1] != 0.0:
        raise ValueError("the last offset must be at the waterline, z = 0")
    stb = np.column_stack([yb, zz])[::-1]
    if freeboard > 0:
        stb = np.vstack([[yb[-1], freeboard], stb])
    port = stb[::-1] * [-1, 1]
    if stb[-1, 0] == 0.0:
        port = port[1:]
    outline = np.vstack([stb, port])
    return Section((Hull(outline),), n_panels=n_panels, panel_size=panel_size, tolerance=tolerance, name=name)


def from_contour(points, *, n_panels=None, name="contour"):
    """Section from a user's wetted contour (y, z), waterline to waterline, or closed if submerged.

    The points are used as given (no re-panelling unless ``n_panels``).  Errors:
    points above z = 0, a contour that neither returns to z = 0 at both ends
    nor closes on itself, a self-intersecting contour.
    """
    p = np.asarray(points, float)
    if p.ndim != 2 or p.shape[1] != 2 or len(p) < 3:
        raise ValueError("a contour is an array of at least three (y, z) points")
    scale = np.ptp(p, axis=0).max()
    if np.any(p[:, 1] > _TOL * scale):
        raise ValueError("contour points lie above the free surface (z > 0)")
    closed = np.linalg.norm(p[0] - p[-1]) <= _TOL * scale
    ends_on_surface = abs(p[0, 1]) <= _TOL * scale and abs(p[-1, 1]) <= _TOL * scale
    if not closed and not ends_on_surface:
        raise ValueError("open contour: it must start and end on z = 0 (surface piercing) or close on itself (submerged)")
    if closed and np.all(np.abs(p[:, 1]) > _TOL * scale):
        hull = Hull(p, curved=n_panels is None)
    else:
        q = p.copy()
        q[[0, -1], 1] = 0.0
        hull = Hull(q, curved=n_panels is None)
    return Section((hull,), n_panels=n_panels or max(2, len(p) - 1), name=name)


def multi_hull(section, offsets, *, name=None):
    """Copies of ``section``'s hulls side by side at the given y ``offsets`` (m).

    Twin hulls (Wu & Price 1986 Fig. 6), four circles (Fig. 7) and the twin
    pontoons of semi-submersibles are built this way.
    """
    offsets = np.asarray(offsets, float).ravel()
    if len(offsets) < 1:
        raise ValueError("offsets needs at least one value")
    hulls = tuple(h.translated(dy) for dy in offsets for h in section.hulls)
    return replace(section, hulls=hulls, name=name or f"{len(offsets)} x {section.name}", _cache={})
