"""Exact integrals over the plane polygonal faces of a panel mesh (the loads and Morison models use them).

Capytaine stores each face as a quadrilateral (triangles repeat their last
vertex) and computes centres and areas from the split into the triangles
(a, b, c) and (a, c, d); the same split is used here, so the first moments
agree with Capytaine's ``faces_centers`` to round-off.
"""

import numpy as np

__all__ = ["face_triangles", "face_second_moments", "skew"]


def skew(v):
    """Cross-product matrices [v]x of vectors ``v`` (..., 3) -> (..., 3, 3), with [v]x w = v x w."""
    v = np.asarray(v, float)
    out = np.zeros(v.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def face_triangles(face_vertices):
    """The two triangles (a, b, c), (a, c, d) of each face, shape (n, 2, 3, 3); degenerate for triangles."""
    v = np.asarray(face_vertices, float)
    if v.ndim != 3 or v.shape[1:] != (4, 3):
        raise ValueError(f"face vertices must have shape (n_faces, 4, 3), got {v.shape}")
    return np.stack([v[:, [0, 1, 2]], v[:, [0, 2, 3]]], axis=1)


def face_second_moments(face_vertices, centers):
    """Second moments ∫ (X - c)(X - c)^T dS of each plane face about ``centers``, m^4, shape (n, 3, 3).

    For a triangle of area A and vertices v_k relative to the point,
    ∫ r r^T dS = A/12 (Σ_k v_k v_k^T + s s^T) with s = Σ_k v_k — exact for a
    linear density over a plane triangle (e.g. Dunavant 1985; the standard
    polynomial moment formula of the simplex).
    """
    tri = face_triangles(face_vertices) - np.asarray(centers, float)[:, None, None, :]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, :, 1] - tri[:, :, 0], tri[:, :, 2] - tri[:, :, 0]), axis=-1)
    s = tri.sum(axis=2)
    q = np.einsum("ftki,ftkj->ftij", tri, tri) + np.einsum("fti,ftj->ftij", s, s)
    return np.einsum("ft,ftij->fij", area / 12.0, q)
