"""Mesh builders of :mod:`seaload.bem3d` (public: the shallow-draft plates and hybrid boxes use them too).

Every hull of the workbook is assembled from a few structured patches (grids
of nodes); each patch is oriented face by face against an *outward* hint so
that the normals point out of the body, into the fluid (Capytaine's
convention).  Patches may be non-conforming along shared edges (hanging
nodes): with flat constant-strength panels this leaves no gap as long as the
shared edge is a straight line, which is the case for every junction built
here.
"""

import logging

import numpy as np
import capytaine as cpt
from scipy.spatial import cKDTree

LOG = logging.getLogger(__name__)

__all__ = ["MeshBuilder", "n_panels", "grid_faces", "ring_nodes", "cosine_nodes", "max_edge_length", "open_box_mesh",
           "check_lengths", "is_mirror_symmetric", "add_prism", "add_cylinder", "add_rect_plate", "add_disk_plate",
           "add_triangle_plate"]


def n_panels(length, panel_size, *, minimum=1, even=False):
    """Number of panels of size <= ``panel_size`` covering ``length`` (both in m)."""
    n = max(minimum, int(np.ceil(length / panel_size - 1e-9)))
    if even and n % 2:
        n += 1
    return n


def grid_faces(ni, nj, offset=0):
    """Quadrilateral faces of a structured ``(ni+1) x (nj+1)`` grid of nodes (row-major)."""
    i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
    i, j = i.ravel(), j.ravel()
    a = i * (nj + 1) + j
    return offset + np.stack([a, a + nj + 1, a + nj + 2, a + 1], axis=1)


def _faces_normals(vertices, faces):
    """Unnormalised normal of each quadrilateral (cross product of the diagonals)."""
    p = vertices[faces]
    return np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 1])


class MeshBuilder:
    """Accumulate oriented patches and build one :class:`capytaine.Mesh`.

    Faces are stored as quadrilaterals; a triangle repeats its last vertex
    (Capytaine's own convention).  Each added patch is oriented against
    ``outward``: a constant 3-vector, or a callable returning one outward
    vector per face centre (array of shape (n, 3)).
    """

    def __init__(self):
        self._vertices = []
        self._faces = []
        self._nv = 0

    @property
    def empty(self):
        """True until a patch with at least one face has been added."""
        return not self._faces

    def add(self, vertices, faces, outward):
        vertices = np.asarray(vertices, dtype=float).reshape(-1, 3)
        faces = np.asarray(faces, dtype=int).reshape(-1, 4)
        if len(faces) == 0:
            return
        centres = vertices[faces].mean(axis=1)
        hint = outward(centres) if callable(outward) else np.broadcast_to(np.asarray(outward, float), centres.shape)
        normals = _faces_normals(vertices, faces)
        flip = np.einsum("ij,ij->i", normals, hint) < 0.0
        faces = faces.copy()
        # Reverse the orientation; a triangle (last vertex repeated) keeps
        # its repeated vertex last: [a, b, c, c] -> [a, c, b, b].
        tri = faces[:, 2] == faces[:, 3]
        quad_flip, tri_flip = flip & ~tri, flip & tri
        faces[quad_flip] = faces[quad_flip][:, [0, 3, 2, 1]]
        faces[tri_flip] = faces[tri_flip][:, [0, 2, 1, 1]]
        self._vertices.append(vertices)
        self._faces.append(faces + self._nv)
        self._nv += len(vertices)

    def add_grid(self, nodes, outward):
        """Add a structured patch; ``nodes`` has shape (ni+1, nj+1, 3)."""
        nodes = np.asarray(nodes, dtype=float)
        ni, nj = nodes.shape[0] - 1, nodes.shape[1] - 1
        self.add(nodes.reshape(-1, 3), grid_faces(ni, nj), outward)

    def add_fan(self, centre, ring, outward):
        """Add triangles joining ``centre`` to consecutive points of the closed polygon ``ring``."""
        ring = np.asarray(ring, dtype=float)
        n = len(ring)
        vertices = np.vstack([ring, np.asarray(centre, float)[None, :]])
        k = np.arange(n)
        faces = np.stack([k, (k + 1) % n, np.full(n, n), np.full(n, n)], axis=1)
        self.add(vertices, faces, outward)

    def build(self, name=None):
        if not self._faces:
            raise ValueError("empty mesh: no panel was generated")
        vertices = np.vstack(self._vertices)
        faces = np.vstack(self._faces)
        # Merge coincident vertices, so that collapsed quadrilaterals (a
        # column ending at an apex, a band ending on a tangent point) become
        # triangles with their repeated vertex last, or are dropped.
        scale = max(1.0, float(np.abs(vertices).max()))
        keys = np.round(vertices / (1e-9 * scale)).astype(np.int64)
        _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
        vertices = vertices[first]
        faces = inverse.ravel()[faces]
        clean = []
        for f in faces:
            ring = [int(v) for k, v in enumerate(f) if v != f[(k + 1) % 4]]
            if len(ring) == 4:
                clean.append(ring)
            elif len(ring) == 3:
                clean.append(ring + [ring[-1]])
        faces = np.asarray(clean, dtype=int)
        area2 = np.linalg.norm(_faces_normals(vertices, faces), axis=1)
        faces = faces[area2 > 1e-12 * max(1.0, float(np.max(area2)))]
        return cpt.Mesh(vertices, faces, name=name)


def ring_nodes(centre, radius, angles, axis="z"):
    """Points of a circle of ``radius`` about ``centre`` at the given angles (rad).

    ``axis="z"``: circle in a horizontal plane, angle from +x towards +y.
    ``axis="x"``: circle in a plane x = const, angle from +z towards +y.
    """
    c = np.asarray(centre, dtype=float)
    a = np.asarray(angles, dtype=float)
    if axis == "z":
        return np.stack([c[0] + radius * np.cos(a), c[1] + radius * np.sin(a), np.full_like(a, c[2])], axis=1)
    if axis == "x":
        return np.stack([np.full_like(a, c[0]), c[1] + radius * np.sin(a), c[2] + radius * np.cos(a)], axis=1)
    raise ValueError(f"axis must be 'z' or 'x', got {axis!r}")


def max_edge_length(mesh):
    """Largest panel edge of ``mesh`` (m); degenerate (repeated-vertex) edges count as zero."""
    mesh = mesh.merged() if hasattr(mesh, "merged") else mesh
    if mesh.nb_faces == 0:
        return 0.0
    p = mesh.vertices[mesh.faces]
    edges = np.linalg.norm(p - np.roll(p, -1, axis=1), axis=2)
    return float(edges.max())


def cosine_nodes(a, b, n):
    """n + 1 nodes from a to b with cosine spacing (panels clustered at both ends)."""
    s = np.linspace(0.0, 1.0, n + 1)
    return a + (b - a) * 0.5 * (1.0 - np.cos(np.pi * s))


def open_box_mesh(length, beam, draft, nx, ny, nz, cosine=True):
    """Open box hull below z = 0 (bottom and four sides, no lid), for near-field drift and convergence studies.

    Parameters
    ----------
    length, beam, draft : float
        m; the box spans |x| <= length/2, |y| <= beam/2, -draft <= z <= 0.
    nx, ny, nz : int
        Panels along x, y and z.
    cosine : bool, default True
        Cosine spacing, clustering the panels at the edges and the waterline
        (where the near-field drift's waterline integral needs them).

    Returns
    -------
    capytaine.Mesh
        Conforming quadrilaterals, normals out of the body.
    """
    def spacing(a, b, n):
        return cosine_nodes(a, b, n) if cosine else np.linspace(a, b, n + 1)

    xs, ys, zs = spacing(-length / 2, length / 2, nx), spacing(-beam / 2, beam / 2, ny), spacing(-draft, 0, nz)
    verts, faces = [], []

    def grid(p):
        base, n2 = len(verts), p.shape[1]
        verts.extend(p.reshape(-1, 3).tolist())
        for i in range(p.shape[0] - 1):
            for j in range(n2 - 1):
                faces.append([base + i * n2 + j, base + (i + 1) * n2 + j, base + (i + 1) * n2 + j + 1, base + i * n2 + j + 1])

    x, y = np.meshgrid(xs, ys, indexing="ij")
    grid(np.stack([x, y, -draft + 0 * x], -1))
    x, z = np.meshgrid(xs, zs, indexing="ij")
    grid(np.stack([x, -beam / 2 + 0 * x, z], -1))
    grid(np.stack([x, beam / 2 + 0 * x, z], -1))
    y, z = np.meshgrid(ys, zs, indexing="ij")
    grid(np.stack([-length / 2 + 0 * y, y, z], -1))
    grid(np.stack([length / 2 + 0 * y, y, z], -1))
    verts, faces = np.round(np.array(verts), 10), np.array(faces)
    uniq, inv = np.unique(verts, axis=0, return_inverse=True)
    faces = inv.reshape(-1)[faces]
    mesh = cpt.Mesh(vertices=uniq, faces=faces)
    outward = np.sum((mesh.faces_centers - [0, 0, -draft / 2]) * mesh.faces_normals, axis=1) > 0
    faces[~outward] = faces[~outward][:, ::-1]
    return cpt.Mesh(vertices=uniq, faces=faces)


def check_lengths(**values):
    """ValueError unless every ``name=value`` given is finite and > 0 (lengths, m)."""
    for name, v in values.items():
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0 m, got {v!r}")


def is_mirror_symmetric(mesh, axis, tol):
    """True if ``mesh`` (a Mesh) is mirror-symmetric in the plane ``x[axis] = 0``."""
    c = mesh.faces_centers
    m = c.copy()
    m[:, axis] *= -1
    dist, idx = cKDTree(c).query(m)
    if np.any(dist > tol):
        return False
    n = mesh.faces_normals[idx].copy()
    n[:, axis] *= -1
    return bool(np.allclose(n, mesh.faces_normals, atol=1e-6)
                and np.allclose(mesh.faces_areas[idx], mesh.faces_areas, rtol=1e-6))


# --------------------------------------------------------------------------
#  Geometry primitives
# --------------------------------------------------------------------------

def _z_levels(z0, z1, h, *, cut=0.0):
    """Nodes from z0 to z1 (z0 < z1) with spacing <= h, including ``cut`` when inside.

    Above the waterline a single row is kept: it is clipped away anyway.
    """
    if z1 <= z0:
        raise ValueError("empty vertical range")
    if z0 < cut < z1:
        below = np.linspace(z0, cut, n_panels(cut - z0, h) + 1)
        return np.concatenate([below, [z1]])
    return np.linspace(z0, z1, n_panels(z1 - z0, h) + 1)


def _section_profile(half_beam, z_bottom, bilge_radius, h):
    """Lower half-section y >= 0: flat bottom from y = 0, then the bilge arc.

    Returns the (y, z) nodes from (0, z_bottom) to (half_beam, z_bottom + r).
    """
    r = bilge_radius
    flat = half_beam - r
    pts = [(y, z_bottom) for y in np.linspace(0.0, flat, n_panels(flat, h) + 1)] if flat > 0 else [(0.0, z_bottom)]
    if r > 0:
        n_arc = n_panels(0.5 * np.pi * r, h, minimum=2)
        a = np.linspace(-0.5 * np.pi, 0.0, n_arc + 1)[1:]
        pts += [(flat + r * np.cos(t), z_bottom + r + r * np.sin(t)) for t in a]
    return np.array(pts)


def add_prism(builder, *, x0, x1, yc, half_beam, z_bottom, z_top, h, bilge_radius=0.0,
               closed_top=False, top_builder=None):
    """Box (x0..x1, yc +- half_beam, z_bottom..z_top) with optional rounded bilges.

    The sides extend to ``z_top``; the top face is added only if
    ``closed_top`` (by ``top_builder(builder, z_top)`` if given).
    """
    r = bilge_radius
    low = _section_profile(half_beam, z_bottom, r, h)               # y >= 0, lower part
    z_side = _z_levels(z_bottom + r, z_top, h)[1:]                   # vertical walls (first node is in `low`)
    right = np.vstack([low, np.column_stack([np.full(len(z_side), half_beam), z_side])])
    left = right[::-1].copy()
    left[:, 0] *= -1
    profile = np.vstack([left[:-1], right])                         # left[-1] == right[0] == (0, z_bottom)
    profile[:, 0] += yc
    xs = np.linspace(x0, x1, n_panels(x1 - x0, h, even=True) + 1)
    nodes = np.empty((len(xs), len(profile), 3))
    nodes[:, :, 0] = xs[:, None]
    nodes[:, :, 1] = profile[None, :, 0]
    nodes[:, :, 2] = profile[None, :, 1]
    zmid = 0.5 * (z_bottom + z_top)

    def outward_section(c):
        v = c.copy()
        v[:, 0] = 0.0
        v[:, 1] -= yc
        v[:, 2] -= zmid
        return v
    builder.add_grid(nodes, outward_section)

    # End caps: a band under the bilge arcs, then a rectangle up to z_top.
    y_low = np.concatenate([-low[:0:-1, 0], low[:, 0]]) + yc
    z_low = np.concatenate([low[:0:-1, 1], low[:, 1]])
    z_mid = z_bottom + r
    for x, sign in ((x0, -1.0), (x1, 1.0)):
        if r > 0:
            nb = n_panels(r, h)
            t = np.linspace(0.0, 1.0, nb + 1)
            band = np.empty((len(y_low), nb + 1, 3))
            band[:, :, 0] = x
            band[:, :, 1] = y_low[:, None]
            band[:, :, 2] = z_low[:, None] + t[None, :] * (z_mid - z_low[:, None])
            builder.add_grid(band, (sign, 0.0, 0.0))
        zz = _z_levels(z_mid, z_top, h)
        rect = np.empty((len(y_low), len(zz), 3))
        rect[:, :, 0] = x
        rect[:, :, 1] = y_low[:, None]
        rect[:, :, 2] = zz[None, :]
        builder.add_grid(rect, (sign, 0.0, 0.0))
    if closed_top:
        if top_builder is not None:
            top_builder(builder, z_top)
        else:
            ys = np.linspace(yc - half_beam, yc + half_beam, n_panels(2 * half_beam, h, even=True) + 1)
            top = np.empty((len(xs), len(ys), 3))
            top[:, :, 0] = xs[:, None]
            top[:, :, 1] = ys[None, :]
            top[:, :, 2] = z_top
            builder.add_grid(top, (0.0, 0.0, 1.0))


def add_cylinder(builder, p1, p2, radius, h, *, caps=True):
    """Closed circular cylinder from ``p1`` to ``p2`` (any orientation), flat end caps."""
    p1, p2 = np.asarray(p1, float), np.asarray(p2, float)
    axis = p2 - p1
    length = float(np.linalg.norm(axis))
    if length <= 0:
        raise ValueError("cylinder end points coincide")
    e = axis / length
    helper = np.array([0.0, 0.0, 1.0]) if abs(e[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e1 = np.cross(e, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(e, e1)
    nt = 4 * n_panels(0.5 * np.pi * radius, h, minimum=2)
    theta = np.linspace(0.0, 2 * np.pi, nt + 1)
    t = np.linspace(0.0, 1.0, n_panels(length, h) + 1)
    ring = radius * (np.cos(theta)[:, None] * e1 + np.sin(theta)[:, None] * e2)
    nodes = p1 + t[:, None, None] * axis + ring[None, :, :]

    def radial(c):
        d = c - p1
        return d - (d @ e)[:, None] * e
    builder.add_grid(nodes, radial)
    if caps:
        nr = n_panels(radius, h)
        for p, sign in ((p1, -1.0), (p2, 1.0)):
            rr = np.linspace(radius / nr, radius, nr)
            disk = p + rr[:, None, None] * ring[None, :-1, :] / radius
            builder.add_fan(p, disk[0], sign * e)
            if nr > 1:
                closed = np.concatenate([disk, disk[:, :1]], axis=1)
                builder.add_grid(closed, sign * e)


def add_rect_plate(builder, xs, ys, z, outward=(0.0, 0.0, -1.0)):
    """Horizontal structured plate on the node lines ``xs`` x ``ys`` at height ``z``."""
    plate = np.empty((len(xs), len(ys), 3))
    plate[..., 0], plate[..., 1], plate[..., 2] = np.asarray(xs)[:, None], np.asarray(ys)[None, :], z
    builder.add_grid(plate, outward)


def add_disk_plate(builder, centre, ring, h, outward=(0.0, 0.0, -1.0)):
    """Horizontal disk bounded by the closed polygon ``ring`` (n, 3): rings plus a central fan."""
    centre = np.asarray(centre, float)
    ring = np.asarray(ring, float)
    radius = float(np.linalg.norm(ring[0] - centre))
    nr = n_panels(radius, h)
    t = np.linspace(1.0 / nr, 1.0, nr)
    disk = centre + t[:, None, None] * (ring - centre)[None, :, :]
    builder.add_fan(centre, disk[0], outward)
    if nr > 1:
        closed = np.concatenate([disk, disk[:, :1]], axis=1)
        builder.add_grid(closed, outward)


def add_triangle_plate(builder, xb, xa, half_base, z, h, outward):
    """Isosceles triangle, base of half-width ``half_base`` at x = xb, apex (xa, 0), at height z."""
    side = np.hypot(xa - xb, half_base)
    xs = np.linspace(xb, xa, n_panels(side, h) + 1)          # the inclined edges are the longest
    half = half_base * (xa - xs) / (xa - xb)
    for i in range(len(xs) - 1):
        ny = n_panels(2 * half[i], h, even=True)
        t = np.linspace(-1.0, 1.0, ny + 1)
        col = np.empty((2, ny + 1, 3))
        col[0, :, 0], col[1, :, 0] = xs[i], xs[i + 1]
        col[0, :, 1], col[1, :, 1] = half[i] * t, half[i + 1] * t
        col[:, :, 2] = z
        builder.add_grid(col, outward)
