"""Low-level mesh helpers of :mod:`seaload.bem3d`: structured quadrilateral patches.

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

LOG = logging.getLogger(__name__)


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
