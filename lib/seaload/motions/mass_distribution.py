"""Mass distributions of a rigid body, cut into the parts on either side of a plane.

A :class:`MassDistribution` is a list of point masses (:class:`PointMass`) and
of masses spread uniformly along x (:class:`SegmentMass`); it gives the mass,
centre of gravity and inertia tensor of the whole body or of the part on one
side of a cut plane x = x_c or y = y_c, for the sectional loads of
:mod:`seaload.loads.sectional3d` (the "M(i)" of each structural part in
Mathisen & Carlsen 1982, eq. 3).

All lengths in m, masses in kg, inertia tensors in kg m^2, body-fixed axes
(x forward, y to port, z up, origin on the mean free surface).
"""

import logging
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..constants import RIGID_BODY_DOFS
from .faces import face_second_moments, skew
from .rigid_body import MassModel

LOG = logging.getLogger(__name__)

__all__ = ["PointMass", "SegmentMass", "MassDistribution", "inertia_matrix_6x6"]

#: absolute distance, m, under which a mass is considered to lie on a cut plane
PLANE_TOL = 1e-9


@dataclass(frozen=True)
class PointMass:
    """A lumped mass with its own radii of gyration.

    Parameters
    ----------
    mass : float
        kg, > 0.
    position : (float, float, float)
        Its centre of gravity, m.
    radii_of_gyration : (float, float, float)
        (k_xx, k_yy, k_zz) about body-parallel axes through ``position``, m
        (default 0: a point).
    """

    mass: float
    position: tuple
    radii_of_gyration: tuple = (0.0, 0.0, 0.0)

    def __post_init__(self):
        if not (np.isfinite(self.mass) and self.mass > 0):
            raise ValueError(f"point mass must be > 0 kg, got {self.mass!r}")
        if np.asarray(self.position, float).shape != (3,) or not np.all(np.isfinite(self.position)):
            raise ValueError(f"position must be (x, y, z) in m, got {self.position!r}")
        k = np.asarray(self.radii_of_gyration, float)
        if k.shape != (3,) or np.any(k < 0) or not np.all(np.isfinite(k)):
            raise ValueError(f"radii_of_gyration must be three lengths >= 0 m, got {self.radii_of_gyration!r}")


@dataclass(frozen=True)
class SegmentMass:
    """A mass spread uniformly along x between ``x_start`` and ``x_end``.

    Parameters
    ----------
    x_start, x_end : float
        Ends of the segment, m, x_start < x_end.
    mass : float
        Total mass of the segment, kg, > 0 (mass per unit length
        mass / (x_end - x_start)).
    y, z : float
        Transverse position of the centre of gravity of every cross-section, m.
    section_radii : (float, float)
        (s_y, s_z): r.m.s. spread of the section mass in y and z about (y, z),
        m (default 0: a line mass).  A piece of length l and mass m_l then has,
        about its centre, I_xx = m_l (s_y^2 + s_z^2), I_yy = m_l (l^2/12 + s_z^2),
        I_zz = m_l (l^2/12 + s_y^2) (a uniform box section of breadth B and
        height H has s_y = B/sqrt(12), s_z = H/sqrt(12)).
    """

    x_start: float
    x_end: float
    mass: float
    y: float = 0.0
    z: float = 0.0
    section_radii: tuple = (0.0, 0.0)

    def __post_init__(self):
        if not (np.isfinite(self.x_start) and np.isfinite(self.x_end) and self.x_end > self.x_start):
            raise ValueError(f"segment needs x_start < x_end, got {self.x_start!r}, {self.x_end!r}")
        if not (np.isfinite(self.mass) and self.mass > 0):
            raise ValueError(f"segment mass must be > 0 kg, got {self.mass!r}")
        s = np.asarray(self.section_radii, float)
        if s.shape != (2,) or np.any(s < 0) or not np.all(np.isfinite(s)):
            raise ValueError(f"section_radii must be (s_y, s_z) >= 0 m, got {self.section_radii!r}")


def _cut_axis(cut):
    """(axis index 0 or 1, position) of a cut given as a :class:`~seaload.loads.sectional3d.Cut` or (axis, position)."""
    axis, position = (cut.axis, cut.position) if hasattr(cut, "axis") else cut
    if axis not in ("x", "y"):
        raise ValueError(f"cut axis must be 'x' or 'y', got {axis!r}")
    return "xy".index(axis), float(position)


def _side_sign(side):
    if side not in ("+", "-"):
        raise ValueError(f"side must be '+' or '-', got {side!r}")
    return 1.0 if side == "+" else -1.0


def inertia_matrix_6x6(mass, cog, inertia_at_cog, point=(0.0, 0.0, 0.0), rotation_center=None):
    """6x6 rigid-body inertia matrix, generalised to moments about ``point`` for motions about ``rotation_center``.

    Returns the matrix M such that the inertial force and moment (about
    ``point``) of the body, for the small motion xi = (u, theta) of the
    ``rotation_center``, are -omega^2 M xi:
    M = [[m I, -m [G - c]x], [m [G - O]x, I_G - m [G - O]x [G - c]x]],
    O = point, c = rotation_center (default O: the usual symmetric matrix,
    Capytaine's ``inertia_matrix`` layout).
    """
    o = np.asarray(point, float)
    c = o if rotation_center is None else np.asarray(rotation_center, float)
    g = np.asarray(cog, float)
    out = np.zeros((6, 6))
    out[:3, :3] = mass * np.eye(3)
    out[:3, 3:] = -mass * skew(g - c)
    out[3:, :3] = mass * skew(g - o)
    out[3:, 3:] = np.asarray(inertia_at_cog, float) - mass * skew(g - o) @ skew(g - c)
    return out


class MassDistribution:
    """Point and segment masses of a rigid body.

    Parameters
    ----------
    elements : sequence of PointMass and SegmentMass
    mass_model : seaload.motions.MassModel, optional
        If given, the total mass and centre of gravity must match it
        (relative tolerance ``rtol`` on the mass, ``rtol`` times the body size
        on G), otherwise ValueError.  The radii of gyration are compared and a
        mismatch is only logged: the loads use this distribution's inertia,
        and the RAOs must then be computed with :meth:`inertia_matrix` for the
        whole-body balance to hold.
    rtol : float

    Notes
    -----
    Internally every element is a "lump" (mass, centre, inertia tensor about
    its centre, bounding box) or a segment; a lump must lie wholly on one
    side of a cut (the bounding box is checked), a segment is cut exactly.
    Lumps of negative mass are allowed only through
    :meth:`uniform_over_hull`, where they represent the volume above an
    upward-facing hull face.
    """

    def __init__(self, elements=(), *, mass_model=None, rtol=1e-6, _lumps=None):
        self.segments = []
        masses, centres, tensors, boxes = [], [], [], []
        for el in elements:
            if isinstance(el, SegmentMass):
                self.segments.append(el)
            elif isinstance(el, PointMass):
                masses.append(float(el.mass))
                p = np.asarray(el.position, float)
                centres.append(p)
                tensors.append(el.mass * _tensor_from_radii(el.radii_of_gyration))
                boxes.append(np.stack([p, p], axis=-1))
            else:
                raise ValueError(f"mass elements must be PointMass or SegmentMass, got {type(el).__name__}")
        if _lumps is not None:
            m, p, t, b = _lumps
            masses.extend(m), centres.extend(p), tensors.extend(t), boxes.extend(b)
        self._m = np.asarray(masses, float).reshape(-1)
        self._p = np.asarray(centres, float).reshape(-1, 3)
        self._t = np.asarray(tensors, float).reshape(-1, 3, 3)
        self._box = np.asarray(boxes, float).reshape(-1, 3, 2)
        total = self._m.sum() + sum(s.mass for s in self.segments)
        if not total > 0:
            raise ValueError("a mass distribution needs a positive total mass")
        if mass_model is not None:
            self.check_matches(mass_model, rtol=rtol)

    # -- construction -----------------------------------------------------------------
    @classmethod
    def uniform_over_hull(cls, mesh, mass_model, *, match_vertical_cog=True, rtol=1e-6):
        """Mass spread uniformly over the displaced volume of a hull mesh (the default distribution).

        Parameters
        ----------
        mesh : capytaine Mesh
            Immersed hull, normals out of the body, split at the cut planes
            that will be used (see :func:`seaload.loads.sectional3d.split_mesh`).
        mass_model : seaload.motions.MassModel
            Total mass and G; x_G, y_G must be those of the centre of buoyancy.
        match_vertical_cog : bool
            Shift the distribution vertically so that its z_G is the mass
            model's (a barge with KG different from the centre of buoyancy);
            if False, z_G must already match.

        Notes
        -----
        The volume is split into vertical columns between each face and the
        free surface: V_f = n_z A_f z_f (divergence theorem with the field
        (0, 0, z); positive under bottom faces, negative above upward faces).
        Each column is a lump at (x_f, y_f, z_f/2) with the horizontal second
        moments of its footprint and the vertical spread z_f^2/12 — exact for
        horizontal faces (a box barge: mass per unit length constant between
        the ends), O(panel size^2) in the inertia for inclined faces.  Vertical
        faces carry no volume.
        """
        verts = np.asarray(mesh.vertices, float)[np.asarray(mesh.faces)]
        centres = np.asarray(mesh.faces_centers, float)
        normals = np.asarray(mesh.faces_normals, float)
        areas = np.asarray(mesh.faces_areas, float)
        vol = normals[:, 2] * areas * centres[:, 2]
        keep = np.abs(vol) > 1e-14 * max(np.abs(vol).max(initial=0.0), 1e-300)
        if not np.any(keep) or vol.sum() <= 0:
            raise ValueError("the mesh encloses no displaced volume: is it the immersed hull with outward normals?")
        q = face_second_moments(verts, centres)
        density = mass_model.mass / vol.sum()
        m = density * vol[keep]
        h = -centres[keep, 2]
        s = np.zeros((m.size, 3, 3))
        s[:, :2, :2] = q[keep, :2, :2] / areas[keep, None, None]
        s[:, 2, 2] = h**2 / 12.0
        tensors = m[:, None, None] * (np.trace(s, axis1=1, axis2=2)[:, None, None] * np.eye(3) - s)
        p = np.column_stack([centres[keep, 0], centres[keep, 1], centres[keep, 2] / 2.0])
        boxes = np.stack([verts[keep].min(axis=1), verts[keep].max(axis=1)], axis=-1)
        boxes[:, 2, 0] = np.minimum(boxes[:, 2, 0], 0.0)
        boxes[:, 2, 1] = 0.0
        zg = (m * p[:, 2]).sum() / m.sum()
        if match_vertical_cog:
            dz = float(mass_model.center_of_gravity[2]) - zg
            p[:, 2] += dz
            boxes[:, 2, :] += dz
        return cls(mass_model=mass_model, rtol=rtol, _lumps=(m, p, tensors, boxes))

    # -- properties ---------------------------------------------------------------------
    def _size(self):
        pts = [self._box[..., 0], self._box[..., 1]]
        for s in self.segments:
            pts.append(np.array([[s.x_start, s.y, s.z], [s.x_end, s.y, s.z]]))
        pts = np.concatenate([np.reshape(a, (-1, 3)) for a in pts])
        return max(float(np.ptp(pts, axis=0).max()), 1.0)

    def part(self, cut=None, side="+"):
        """Mass (kg), centre of gravity (m) and inertia tensor about it (kg m^2) of the part on ``side`` of ``cut``.

        Parameters
        ----------
        cut : Cut or (axis, position), optional
            The plane x = x_c or y = y_c; None: the whole body.
        side : "+" or "-"
            The part with coordinate > position ("+") or < position ("-").

        Returns
        -------
        (float, ndarray (3,), ndarray (3, 3))
            (0, nan, zeros) if the part holds no mass.

        Raises
        ------
        ValueError
            If a lump straddles or touches the plane, or a segment along x
            lies on a y-cut plane.
        """
        sign = _side_sign(side)
        m_list, p_list, t_list = [], [], []
        if cut is None:
            lump = np.ones(self._m.shape, bool)
        else:
            i, pos = _cut_axis(cut)
            lo = (self._box[:, i, 0] - pos) * sign
            hi = (self._box[:, i, 1] - pos) * sign
            lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
            tol = PLANE_TOL * self._size()
            inside, outside = lo >= -tol, hi <= tol
            bad = inside == outside  # straddling, or lying in the plane
            if np.any(bad):
                raise ValueError(
                    f"{int(bad.sum())} mass lump(s) straddle or lie on the cut plane {'xy'[i]} = {pos}: "
                    "build the distribution from a mesh split at the cut, or move the point masses"
                )
            lump = inside
        m_list.extend(self._m[lump]), p_list.extend(self._p[lump]), t_list.extend(self._t[lump])
        for seg in self.segments:
            piece = _segment_piece(seg, cut, sign, PLANE_TOL * self._size())
            if piece is not None:
                m_list.append(piece[0]), p_list.append(piece[1]), t_list.append(piece[2])
        return _combine(np.array(m_list), np.array(p_list).reshape(-1, 3), np.array(t_list).reshape(-1, 3, 3))

    def total(self):
        """(mass, G, inertia tensor about G) of the whole body."""
        return self.part(None)

    def radii_of_gyration(self):
        """(k_xx, k_yy, k_zz) of the whole body about G, m (diagonal of the inertia tensor)."""
        m, _, t = self.total()
        return tuple(float(v) for v in np.sqrt(np.maximum(np.diag(t), 0.0) / m))

    def mass_model(self):
        """The :class:`~seaload.motions.MassModel` of the whole body (products of inertia dropped, logged if any)."""
        m, g, t = self.total()
        off = t - np.diag(np.diag(t))
        if np.abs(off).max() > 1e-9 * np.abs(t).max():
            LOG.warning("products of inertia %s dropped from the MassModel", off[np.triu_indices(3, 1)])
        return MassModel(mass=float(m), center_of_gravity=tuple(float(v) for v in g),
                         radii_of_gyration=self.radii_of_gyration())

    def inertia_matrix(self, rotation_center=(0.0, 0.0, 0.0), cut=None, side="+", point=None):
        """6x6 inertia matrix (Capytaine layout, Surge..Yaw) of the body or of a part.

        With ``point`` different from ``rotation_center``, the generalised
        matrix of :func:`inertia_matrix_6x6` (moments about ``point``).
        """
        m, g, t = self.part(cut, side)
        if m == 0:
            values = np.zeros((6, 6))
        else:
            values = inertia_matrix_6x6(m, g, t, point=rotation_center if point is None else point,
                                        rotation_center=rotation_center)
        return xr.DataArray(values, dims=("influenced_dof", "radiating_dof"),
                            coords={"influenced_dof": list(RIGID_BODY_DOFS), "radiating_dof": list(RIGID_BODY_DOFS)},
                            name="inertia_matrix")

    def check_matches(self, mass_model, *, rtol=1e-6):
        """Raise ValueError unless the total mass and G match ``mass_model``; log a radii mismatch."""
        m, g, _ = self.total()
        if abs(m - mass_model.mass) > rtol * mass_model.mass:
            raise ValueError(f"mass distribution totals {m:.6g} kg, mass model {mass_model.mass:.6g} kg")
        gm = np.asarray(mass_model.center_of_gravity, float)
        if np.abs(g - gm).max() > rtol * self._size():
            raise ValueError(f"mass distribution has G = {g.tolist()}, mass model {gm.tolist()}")
        k, km = np.array(self.radii_of_gyration()), mass_model.radii_at_cog()
        if np.any(np.abs(k - km) > 1e-3 * np.maximum(km, 1e-3)):
            LOG.warning("mass distribution radii of gyration %s m differ from the mass model's %s m; "
                        "use MassDistribution.inertia_matrix() for the RAOs", np.round(k, 4).tolist(),
                        np.round(km, 4).tolist())


def _tensor_from_radii(k):
    return np.diag(np.asarray(k, float) ** 2)


def _segment_piece(seg, cut, sign, tol):
    """(mass, centre, inertia tensor about centre) of the part of a segment on one side, or None."""
    a, b = seg.x_start, seg.x_end
    if cut is not None:
        i, pos = _cut_axis(cut)
        if i == 0:
            if sign > 0:
                a = max(a, pos)
            else:
                b = min(b, pos)
            if b - a <= tol:
                return None
        else:
            d = (seg.y - pos) * sign
            if abs(d) <= tol:
                raise ValueError(f"segment at y = {seg.y} lies on the cut plane y = {pos}: split it into two")
            if d < 0:
                return None
    length = b - a
    m = seg.mass * length / (seg.x_end - seg.x_start)
    sy, sz = seg.section_radii
    s = np.diag([length**2 / 12.0, sy**2, sz**2])
    t = m * (np.trace(s) * np.eye(3) - s)
    return m, np.array([(a + b) / 2.0, seg.y, seg.z]), t


def _combine(m, p, t):
    total = m.sum()
    if m.size == 0 or total == 0:
        return 0.0, np.full(3, np.nan), np.zeros((3, 3))
    g = (m[:, None] * p).sum(axis=0) / total
    d = p - g
    shift = m[:, None, None] * (np.einsum("ni,ni->n", d, d)[:, None, None] * np.eye(3) - np.einsum("ni,nj->nij", d, d))
    return float(total), g, (t + shift).sum(axis=0)
