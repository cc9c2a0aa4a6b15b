"""Plan forms of shallow-draft bodies: polygons in the x-y plane, their moments, plan integrals and S_0 meshes.

A :class:`PlanForm` is the waterplane (= the flat plate S_0 of Wu & Price
1986, §3.1) of a wall-sided body: one or more non-overlapping simple polygons
(twin pontoons: two rectangles).  It provides

* exact area moments (waterplane area, centre of flotation, second moments);
* plan integrals of the incident-wave phase, ``∬ (1, x, y) e^{i k.x} dA``,
  by Gauss quadrature on a fan triangulation (spectral accuracy; used for
  the Froude-Krylov forces of the wall-sided body, see
  :mod:`seaload.shallow.froude_krylov`);
* a panel mesh of S_0 on z = 0 built with the same patch helpers as the
  hull meshes of :mod:`seaload.bem3d` (structured grid for rectangles,
  columns for the isosceles triangle, rings about the centroid otherwise).
"""

import logging
from dataclasses import dataclass

import numpy as np

from ..bem3d.meshes import MeshBuilder, add_disk_plate, add_rect_plate, add_triangle_plate, check_lengths, n_panels

LOG = logging.getLogger(__name__)

__all__ = ["Polygon", "PlanForm", "plan_rectangle", "plan_triangle", "twin_pontoons", "polygon"]

_DOWN = (0.0, 0.0, -1.0)  # normal of S_0 out of the body, into the fluid below


@dataclass(frozen=True)
class Polygon:
    """A simple polygon of the plan, vertices (n, 2) in m, counter-clockwise.

    ``kind`` selects the S_0 mesher: ``"rectangle"`` (axis-aligned),
    ``"triangle"`` (isosceles, base parallel to y, apex on y = yc: the
    parameters ``(xb, xa, half_base)``) or ``"polygon"`` (star-shaped about
    its centroid: rings).
    """

    vertices: np.ndarray
    kind: str = "polygon"
    params: tuple = ()

    def signed_area(self):
        v = self.vertices
        return 0.5 * float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))


def _as_polygon(vertices, kind="polygon", params=()):
    v = np.asarray(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3 or not np.all(np.isfinite(v)):
        raise ValueError(f"a polygon needs >= 3 finite vertices (x, y) in m, got shape {v.shape}")
    p = Polygon(v, kind, tuple(params))
    a = p.signed_area()
    if abs(a) <= 1e-12 * max(1.0, float(np.ptp(v, axis=0).max())) ** 2:
        raise ValueError("polygon has zero area")
    if a < 0:
        p = Polygon(v[::-1].copy(), kind, tuple(params))
    return p


class PlanForm:
    """Waterplane of a wall-sided shallow-draft body: one or more polygons (x, y), m.

    Parameters
    ----------
    polygons : sequence of Polygon or array_like (n, 2)
        Non-overlapping simple polygons (orientation is normalised to
        counter-clockwise).
    name : str, optional
    """

    def __init__(self, polygons, name=None):
        polys = [p if isinstance(p, Polygon) else _as_polygon(p) for p in polygons]
        if not polys:
            raise ValueError("a plan form needs at least one polygon")
        self.polygons = tuple(polys)
        self.name = name or "plan"
        self._triangles = np.concatenate([_fan(p.vertices) for p in self.polygons])

    def __repr__(self):
        return f"PlanForm({self.name!r}, {len(self.polygons)} polygon(s), area {self.area:.6g} m^2)"

    # ------------------------------------------------------------- moments
    @property
    def area(self):
        """Waterplane area A_w, m^2."""
        return float(sum(p.signed_area() for p in self.polygons))

    def moments(self):
        """Exact area moments: dict with ``area`` (m^2), ``center`` (x_F, y_F) (m), ``Ixx = ∬ y^2``,
        ``Iyy = ∬ x^2``, ``Ixy = ∬ x y`` (m^4, about the origin)."""
        x, y, w = self.quadrature(0.0, 0.0)
        a = float(w.sum())
        return {"area": a, "center": (float(w @ x) / a, float(w @ y) / a),
                "Ixx": float(w @ y**2), "Iyy": float(w @ x**2), "Ixy": float(w @ (x * y))}

    def extent(self):
        """(x_min, x_max, y_min, y_max), m."""
        v = np.vstack([p.vertices for p in self.polygons])
        return float(v[:, 0].min()), float(v[:, 0].max()), float(v[:, 1].min()), float(v[:, 1].max())

    # ------------------------------------------------------------- quadrature
    def quadrature(self, kx, ky, *, order=None):
        """Gauss points (x, y) and signed weights (m^2) integrating ``f(x, y) e^{i(kx x + ky y)}`` over the plan.

        Fan triangulation of each polygon from its first vertex (signed, so
        valid for any simple polygon) and a collapsed (Duffy) Gauss-Legendre
        rule on each triangle; triangles are subdivided until
        |k| x diameter <= 8, with 20 x 20 points each, which integrates the
        phase to round-off (Taylor remainder of e^{i 8 s} at degree 40).
        """
        kmag = float(np.hypot(kx, ky))
        tri = self._triangles
        if kmag > 0:
            diam = np.max(np.linalg.norm(tri - np.roll(tri, 1, axis=1), axis=2), axis=1)
            m = int(np.ceil(kmag * diam.max() / 8.0))
            if m > 1:
                tri = _subdivide(tri, m)
        n = order or 20
        g, w = np.polynomial.legendre.leggauss(n)
        g, w = 0.5 * (g + 1), 0.5 * w
        u, v = np.meshgrid(g, g, indexing="ij")
        wu = np.outer(w, w) * u
        p0, p1, p2 = tri[:, 0], tri[:, 1], tri[:, 2]
        e1, e2 = p1 - p0, p2 - p1
        det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]          # 2 x signed area
        pts = (p0[:, None, None, :] + u[None, :, :, None] * e1[:, None, None, :]
               + (u * v)[None, :, :, None] * e2[:, None, None, :])
        weights = det[:, None, None] * wu[None]
        return pts[..., 0].ravel(), pts[..., 1].ravel(), weights.ravel()

    def phase_integrals(self, kx, ky):
        """``(I0, Ix, Iy) = ∬ (1, x, y) e^{i(kx x + ky y)} dA`` (m^2, m^3, m^3), complex."""
        x, y, w = self.quadrature(kx, ky)
        e = w * np.exp(1j * (kx * x + ky * y))
        return complex(e.sum()), complex(e @ x), complex(e @ y)

    # ------------------------------------------------------------- mesh of S_0
    def mesh(self, panel_size):
        """Panel mesh of S_0 on z = 0 with edges <= ``panel_size`` (m), normals -z (out of the body).

        Returns
        -------
        capytaine.Mesh
        """
        check_lengths(panel_size=panel_size)
        h = float(panel_size)
        b = MeshBuilder()
        for p in self.polygons:
            if p.kind == "rectangle":
                x0, x1, y0, y1 = p.params
                add_rect_plate(b, np.linspace(x0, x1, n_panels(x1 - x0, h, even=True) + 1),
                                np.linspace(y0, y1, n_panels(y1 - y0, h, even=True) + 1), 0.0, _DOWN)
            elif p.kind == "triangle":
                xb, xa, half_base, yc = p.params
                sub = MeshBuilder()
                add_triangle_plate(sub, xb, xa, half_base, 0.0, h, _DOWN)
                m = sub.build()
                b.add(m.vertices + np.array([0.0, yc, 0.0]), m.faces, _DOWN)
            else:
                ring = _refine_ring(p.vertices, h)
                c = _centroid(p.vertices)
                add_disk_plate(b, (c[0], c[1], 0.0), np.column_stack([ring, np.zeros(len(ring))]), h, _DOWN)
        return b.build(f"S0_{self.name}_h{h:g}")


def _centroid(v):
    x, y = v[:, 0], v[:, 1]
    cr = x * np.roll(y, -1) - np.roll(x, -1) * y
    a = 0.5 * cr.sum()
    return np.array([((x + np.roll(x, -1)) * cr).sum(), ((y + np.roll(y, -1)) * cr).sum()]) / (6 * a)


def _refine_ring(v, h):
    pts = []
    for a, b in zip(v, np.roll(v, -1, axis=0)):
        n = n_panels(float(np.hypot(*(b - a))), h)
        t = np.linspace(0.0, 1.0, n + 1)[:-1]
        pts.append(a + t[:, None] * (b - a))
    return np.vstack(pts)


def _fan(v):
    """Triangles (v0, v_i, v_{i+1}) of a polygon, shape (n - 2, 3, 2)."""
    return np.stack([np.broadcast_to(v[0], (len(v) - 2, 2)), v[1:-1], v[2:]], axis=1)


def _subdivide(tri, m):
    """Split each triangle into m^2 similar ones (barycentric lattice, orientation kept)."""
    def node(s, t):
        return tri[:, 0] + (s / m) * (tri[:, 1] - tri[:, 0]) + (t / m) * (tri[:, 2] - tri[:, 0])
    out = []
    for i in range(m):
        for j in range(m - i):
            out.append(np.stack([node(i, j), node(i + 1, j), node(i, j + 1)], axis=1))
            if i + j < m - 1:
                out.append(np.stack([node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)], axis=1))
    return np.concatenate(out)


# ------------------------------------------------------------------ constructors

def plan_rectangle(length, beam, *, center=(0.0, 0.0), name=None):
    """Rectangular plan ``length`` (along x) x ``beam`` (along y), m, centred on ``center``."""
    check_lengths(length=length, beam=beam)
    cx, cy = map(float, center)
    x0, x1, y0, y1 = cx - length / 2, cx + length / 2, cy - beam / 2, cy + beam / 2
    poly = Polygon(np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]), "rectangle", (x0, x1, y0, y1))
    return PlanForm([poly], name=name or f"rect_{length:g}x{beam:g}")


def plan_triangle(length=108.0, beam=124.6, *, name=None):
    """Isosceles triangular plan: base ``beam`` at x = -length/3, apex at x = 2 length/3 (centroid at the origin).

    The same geometry as :func:`seaload.bem3d.triangular_deck`; the defaults
    are paper A's jack-up deck (equilateral, side 124.6 m; CASES.md A-F3).
    """
    check_lengths(length=length, beam=beam)
    xb, xa = -length / 3, 2 * length / 3
    poly = Polygon(np.array([[xb, -beam / 2], [xa, 0.0], [xb, beam / 2]]), "triangle", (xb, xa, beam / 2, 0.0))
    return PlanForm([poly], name=name or f"tri_{length:g}x{beam:g}")


def twin_pontoons(length, beam, spacing, *, name=None):
    """Two rectangular pontoons ``length`` x ``beam`` (m) with centrelines at y = +- spacing/2.

    The waterplane of :func:`seaload.bem3d.semi_submersible` at transit
    draught (pontoons piercing the surface, columns dry).
    """
    check_lengths(length=length, beam=beam, spacing=spacing)
    if not spacing > beam:
        raise ValueError(f"spacing {spacing:g} m must exceed the pontoon beam {beam:g} m (pontoons would overlap)")
    polys = [plan_rectangle(length, beam, center=(0.0, s * spacing / 2)).polygons[0] for s in (-1, 1)]
    return PlanForm(polys, name=name or f"twin_{length:g}x{beam:g}_s{spacing:g}")


def polygon(vertices, *, name=None):
    """Plan form from one polygon's vertices (n, 2), m (star-shaped about its centroid for meshing)."""
    return PlanForm([_as_polygon(vertices)], name=name)
