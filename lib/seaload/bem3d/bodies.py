"""Capytaine floating bodies for the workbook's hulls: barges, semi-submersibles, SWATH.

Every builder returns a :class:`capytaine.FloatingBody` with the six rigid-body
dofs ``Surge .. Yaw`` about ``rotation_center`` (default the waterline origin
(0, 0, 0), where paper D takes its moments), an irregular-frequency lid
(Capytaine's extended boundary integral equation, ``lid_mesh``) and
Capytaine's reflection symmetries when the hull has them.

Resolution is a maximum panel edge ``panel_size`` (m), or is derived from the
shortest wavelength to be solved with :func:`panel_size_for`.

Hulls are built *through* the waterline (they extend above z = 0) and are then
clipped with ``immersed_part()``: a deck face lying on z = 0 is never produced
that way.  :func:`check_hull_mesh` (used by every builder) refuses such faces
explicitly, because Capytaine silently returns nonsense for them (e.g.
negative damping for ``mesh_parallelepiped(size=(L, B, T), center=(0, 0,
-T/2)).immersed_part()``, whose deck lies on the free surface).

Conventions (Capytaine's): SI units, z up, z = 0 on the mean free surface,
normals out of the body into the fluid.
"""

import logging
import math
import warnings

import numpy as np
import capytaine as cpt

from ..constants import DEFAULTS
from ..resolution import ResolutionWarning  # shared with the 2D panel method
from ..waves import wavenumber, check_omega, check_water_depth
from .meshes import (MeshBuilder, add_cylinder, add_disk_plate, add_prism, add_rect_plate, add_triangle_plate, check_lengths,
                     cosine_nodes, grid_faces, is_mirror_symmetric, max_edge_length, n_panels, open_box_mesh, ring_nodes,
                     _z_levels)

LOG = logging.getLogger(__name__)

__all__ = [
    "panel_size_for",
    "check_hull_mesh",
    "make_body",
    "hemisphere",
    "box_barge",
    "clustered_box_barge",
    "triangular_deck",
    "semi_submersible",
    "swath",
    "max_panel_size",
]

#: :func:`make_body` warns (ResolutionWarning) when the lid's panels are wider than this many drafts
#: (measured: 2 is harmless on the paper A hulls, 3 already adds 5-10 % to the damping; see _check_lid_clearance).
MAX_LID_PANEL_OVER_DRAFT = 2.0




#: Tolerance (m) used to decide that a panel lies on the free surface or below the sea bed.
Z_TOL = 1e-6


# --------------------------------------------------------------------------
#  Resolution
# --------------------------------------------------------------------------

def panel_size_for(omega_max, *, panels_per_wavelength=8.0, water_depth=np.inf, g=DEFAULTS["g"]):
    """Maximum panel edge resolving the shortest wavelength to be solved.

    Parameters
    ----------
    omega_max : float
        Highest angular frequency of the computation, rad/s.
    panels_per_wavelength : float, default 8
        Panels per shortest wavelength (>= 5; 6 is the minimum accepted by
        :func:`seaload.bem3d.solve_body` without a warning, 8 leaves margin).
    water_depth : float, default ``np.inf``
        Water depth, m.
    g : float, default 9.81
        Acceleration of gravity, m/s^2.

    Returns
    -------
    float
        ``2 pi / k(omega_max) / panels_per_wavelength``, m.
    """
    omega_max = float(check_omega(omega_max, "omega_max"))
    if not panels_per_wavelength >= 5:
        raise ValueError(f"panels_per_wavelength must be >= 5, got {panels_per_wavelength!r}")
    k = wavenumber(omega_max, float(check_water_depth(water_depth)), g=g)
    return float(2 * np.pi / k / panels_per_wavelength)


def _resolve_panel_size(panel_size, omega_max, panels_per_wavelength, water_depth, g):
    if panel_size is None and omega_max is None:
        raise ValueError("give either panel_size (m) or omega_max (rad/s) with panels_per_wavelength")
    if panel_size is not None and omega_max is not None:
        raise ValueError("give panel_size or omega_max, not both")
    if panel_size is None:
        panel_size = panel_size_for(omega_max, panels_per_wavelength=panels_per_wavelength,
                                    water_depth=water_depth, g=g)
    panel_size = float(panel_size)
    if not (np.isfinite(panel_size) and panel_size > 0):
        raise ValueError(f"panel_size must be finite and > 0 m, got {panel_size!r}")
    return panel_size


def max_panel_size(body):
    """Largest panel edge (m) of the hull and lid meshes of ``body``."""
    sizes = [max_edge_length(body.mesh)]
    if body.lid_mesh is not None:
        sizes.append(max_edge_length(body.lid_mesh))
    return max(sizes)


# --------------------------------------------------------------------------
#  Checks, symmetry, body assembly
# --------------------------------------------------------------------------

def check_hull_mesh(mesh, water_depth=np.inf, *, tol=Z_TOL):
    """Refuse hull meshes that Capytaine would solve silently but wrongly.

    Parameters
    ----------
    mesh : capytaine mesh
        Wetted hull mesh (already clipped at z = 0), normals out of the body.
    water_depth : float, default ``np.inf``
        Water depth, m; the sea bed is z = -water_depth.
    tol : float, default 1e-6
        Geometric tolerance, m.

    Returns
    -------
    mesh
        The same mesh, for chaining.

    Raises
    ------
    ValueError
        * a hull panel lies on the free surface (centre |z| < tol, vertical
          normal): a deck face left by clipping a box whose top is at z = 0 --
          Capytaine then returns e.g. negative damping;
        * a panel lies above the free surface (mesh not clipped);
        * a vertex lies below (or on) the sea bed;
        * the enclosed volume is not positive (normals into the body);
        * the mesh is empty or contains NaN.
    """
    water_depth = float(check_water_depth(water_depth))
    full = mesh.merged() if hasattr(mesh, "merged") else mesh
    if full.nb_faces == 0:
        raise ValueError("hull mesh has no panel below the free surface")
    if not np.all(np.isfinite(full.vertices)):
        raise ValueError("hull mesh has non-finite vertex coordinates")
    zc = full.faces_centers[:, 2]
    nz = full.faces_normals[:, 2]
    on_fs = (np.abs(zc) < tol) & (np.abs(nz) > 1.0 - 1e-6)
    if np.any(on_fs):
        raise ValueError(
            f"{int(on_fs.sum())} hull panel(s) lie on the free surface z = 0 with a vertical normal "
            "(typically a deck face kept by immersed_part() when the hull top is exactly at z = 0); "
            "Capytaine would silently return wrong coefficients (e.g. negative damping). "
            "Build the hull through the waterline (top above z = 0) before clipping, "
            "or put horizontal faces off z = 0.")
    if np.any(zc > tol):
        raise ValueError(f"{int((zc > tol).sum())} hull panel(s) above the free surface: "
                         "clip the mesh with mesh.immersed_part() first")
    zmin = float(full.vertices[:, 2].min())
    if water_depth < np.inf and zmin <= -water_depth + tol:
        raise ValueError(f"hull reaches z = {zmin:.6g} m, at or below the sea bed z = {-water_depth:.6g} m "
                         f"(water_depth = {water_depth:.6g} m shallower than the draft)")
    # Volume by the divergence theorem; the (missing) waterplane has z = 0
    # and contributes nothing, so an open wetted surface is fine.
    volume = float(np.sum(zc * nz * full.faces_areas))
    if not volume > 0:
        raise ValueError(f"enclosed volume {volume:.6g} m^3 is not positive: normals point into the body")
    # Closed by the waterplane, the surface gives the same volume from the x,
    # y and z components of the divergence theorem; a leak breaks that.
    vx = float(np.sum(full.faces_centers[:, 0] * full.faces_normals[:, 0] * full.faces_areas))
    vy = float(np.sum(full.faces_centers[:, 1] * full.faces_normals[:, 1] * full.faces_areas))
    spread = max(abs(vx - volume), abs(vy - volume)) / volume
    if spread > 1e-2:
        raise ValueError(f"hull mesh is not watertight (with the waterplane): volumes from x, y, z "
                         f"components {vx:.6g}, {vy:.6g}, {volume:.6g} m^3 differ by {spread:.1%}")
    if spread > 1e-4:
        LOG.warning("hull mesh nearly watertight only: volume components differ by %.2g", spread)
    return mesh


def check_body(body, water_depth=np.inf):
    """The one validation of a body before any 3D solve, whatever built it (a builder here or raw Capytaine).

    Parameters
    ----------
    body : capytaine.FloatingBody
    water_depth : float, default ``np.inf``
        m.

    Returns
    -------
    body
        The same body, for chaining.

    Raises
    ------
    ValueError
        Not a FloatingBody; a hull mesh refused by :func:`check_hull_mesh` (deck face on z = 0, inverted
        normals, zero volume, not watertight, above the free surface, through the sea floor); no dof; a dof
        name other than Surge, Sway, Heave, Roll, Pitch, Yaw (the workbook's datasets, motions and loads know
        only rigid-body dofs, so ``"Heev"`` is a typo, not a mode).
    """
    from ..constants import RIGID_BODY_DOFS

    if not isinstance(body, cpt.FloatingBody):
        raise ValueError(f"expected a capytaine.FloatingBody, got {type(body).__name__}")
    check_hull_mesh(body.mesh, water_depth)
    if body.nb_dofs == 0:
        raise ValueError(f"body {body.name} has no degree of freedom (add capytaine.rigid_body_dofs())")
    unknown = [d for d in body.dofs if d not in RIGID_BODY_DOFS]
    if unknown:
        raise ValueError(f"unknown dof name(s) {unknown} on body {body.name}: the workbook knows "
                         f"{', '.join(RIGID_BODY_DOFS)}")
    return body


def _symmetry_planes(mesh, tol):
    """Mirror planes of ``mesh`` among x = 0 (``"yOz"``) and y = 0 (``"xOz"``)."""
    size = float(np.ptp(mesh.vertices, axis=0).max())
    tol = tol * max(1.0, size)
    return {plane for plane, axis in (("yOz", 0), ("xOz", 1)) if is_mirror_symmetric(mesh, axis, tol)}


def _with_symmetries(mesh, planes):
    """Wrap ``mesh`` in Capytaine's ReflectionSymmetricMesh for each of ``planes``."""
    part = mesh
    if "xOz" in planes:
        part = part.clipped(origin=(0, 0, 0), normal=(0, 1, 0))   # keeps y <= 0
    if "yOz" in planes:
        part = part.clipped(origin=(0, 0, 0), normal=(1, 0, 0))   # keeps x <= 0
    name = mesh.name
    if "yOz" in planes:
        part = cpt.ReflectionSymmetricMesh(part, plane="yOz", name=None if "xOz" in planes else name)
    if "xOz" in planes:
        part = cpt.ReflectionSymmetricMesh(part, plane="xOz", name=name)
    return part


def make_body(mesh, *, lid=True, rotation_center=(0.0, 0.0, 0.0), water_depth=np.inf,
              panel_size=None, symmetry=True, center_of_mass=None, mass=None, name=None):
    """Clip a hull mesh at z = 0, check it, add symmetries, a lid and rigid-body dofs.

    Parameters
    ----------
    mesh : capytaine mesh
        Hull surface, normals out of the body; it may extend above z = 0
        (recommended) and is clipped with ``immersed_part()``.
    lid : bool or capytaine mesh, default True
        Irregular-frequency lid on the interior waterplane z = 0 (Capytaine's
        extended BIE, ``FloatingBody(lid_mesh=...)``): a mesh, or True for
        Capytaine's ``mesh.generate_lid`` (which leaves a band of about one
        panel uncovered along the waterline), or False.
    rotation_center : 3-tuple, default (0, 0, 0)
        Point about which Roll, Pitch and Yaw are defined, m.
    water_depth : float, default ``np.inf``
        Used to check that the hull is above the sea bed, m.
    panel_size : float, optional
        Lid panel edge, m (default: Capytaine's, the mean hull panel radius).
    symmetry : bool, default True
        Detect mirror symmetry in the planes x = 0 and y = 0 and use
        Capytaine's ReflectionSymmetricMesh (2 to 4 times faster solves).
    center_of_mass, mass : optional
        Passed to :class:`capytaine.FloatingBody` (hydrostatics, RAOs).
    name : str, optional

    Returns
    -------
    capytaine.FloatingBody
    """
    hull = mesh.merged() if hasattr(mesh, "merged") else mesh
    hull = hull.immersed_part()
    check_hull_mesh(hull, water_depth)
    planes = _symmetry_planes(hull, 1e-7) if symmetry else set()
    lid_mesh = None
    if isinstance(lid, cpt.meshes.abstract_meshes.AbstractMesh):
        lid_mesh = lid.merged() if hasattr(lid, "merged") else lid
        if np.any(np.abs(lid_mesh.vertices[:, 2]) > Z_TOL):
            raise ValueError("the lid mesh must lie on z = 0")
        # Hull and lid must share their symmetries, else Capytaine drops them all.
        planes &= _symmetry_planes(lid_mesh, 1e-7)
        lid_mesh = _with_symmetries(lid_mesh, planes)
    hull = _with_symmetries(hull, planes)
    LOG.debug("symmetry planes of %s: %s", name, sorted(planes))
    if lid_mesh is None and lid:
        radius = None if panel_size is None else panel_size / np.sqrt(2)
        lid_mesh = hull.generate_lid(z=0.0, faces_max_radius=radius)
        if lid_mesh.nb_faces == 0:
            LOG.warning("no lid generated for %s (no interior waterplane?)", name)
            lid_mesh = None
    if lid_mesh is not None:
        _check_lid_clearance(hull, lid_mesh, name)
    body = cpt.FloatingBody(
        mesh=hull, lid_mesh=lid_mesh,
        dofs=cpt.rigid_body_dofs(rotation_center=np.asarray(rotation_center, dtype=float)),
        center_of_mass=center_of_mass, mass=mass, name=name)
    LOG.info("body %s: %d hull panels, %d lid panels", name, body.mesh.nb_faces,
             0 if lid_mesh is None else lid_mesh.nb_faces)
    return body


def _check_lid_clearance(hull, lid_mesh, name):
    """Warn when the lid panels are wider than MAX_LID_PANEL_OVER_DRAFT drafts of the hull.

    Capytaine integrates the influence of one panel on a distant one with a
    one-point rule; a lid within a draft h of the bottom, with panels much
    wider than h, is "distant" from the bottom panels for that rule but not
    in fact, and the solution is polluted (measured on the 3.0 x 0.75 x
    0.0159 m barge of paper A Fig. 4: with 0.15 m panels the heave added mass
    at 7 rad/s is 43 instead of 530 kg; with 0.05 m, +5-10 % damping).  Such
    a lid is also not needed: the first irregular frequency satisfies
    omega_1^2 = g k_1 coth(k_1 h) > g / h, above the highest frequency that
    panels wider than h resolve (omega^2 = 2 pi g / (8 panels)).  Build thin
    hulls with ``lid=False``.
    """
    depth = -float(np.min(hull.vertices[:, 2]))
    edge = max_edge_length(lid_mesh)
    if edge > MAX_LID_PANEL_OVER_DRAFT * depth * (1 + 1e-6):   # round-off of a mesh built at exactly 2 drafts
        warnings.warn(
            f"{name}: irregular-frequency lid panels of {edge:.3g} m are wider than {MAX_LID_PANEL_OVER_DRAFT:g} "
            f"drafts ({depth:.3g} m): Capytaine's one-point quadrature between lid and bottom is inaccurate; "
            f"the first irregular frequency is above sqrt(g / draft) = {np.sqrt(DEFAULTS['g'] / depth):.3g} rad/s "
            "anyway, so build this hull with lid=False", ResolutionWarning, stacklevel=3)


# --------------------------------------------------------------------------
#  Hulls
# --------------------------------------------------------------------------

def hemisphere(radius=1.0, *, panel_size=None, omega_max=None, panels_per_wavelength=8.0,
               lid=False, rotation_center=(0.0, 0.0, 0.0)):
    """Floating hemisphere (centre on the free surface), axisymmetric mesh.

    The validation body of Hulme (1982, J. Fluid Mech. 121, 443-463).  The
    mesh is Capytaine's sphere (``mesh_sphere``, RotationSymmetricMesh) with
    ``n`` panels along a quarter meridian and ``4 n`` around,
    ``n = ceil(pi radius / 2 / panel_size)``, i.e. 4 n^2 panels.

    Parameters
    ----------
    radius : float, default 1
        m.
    panel_size : float
        Maximum panel edge, m (or ``omega_max`` and ``panels_per_wavelength``).
    lid : bool, default False
        Irregular-frequency lid (the first irregular frequency of the
        hemisphere is above the range of the Hulme tests).
    rotation_center : 3-tuple, default (0, 0, 0)

    Returns
    -------
    capytaine.FloatingBody
    """
    check_lengths(radius=radius)
    h = _resolve_panel_size(panel_size, omega_max, panels_per_wavelength, np.inf, DEFAULTS["g"])
    n = n_panels(0.5 * np.pi * radius, h)
    mesh = cpt.mesh_sphere(radius=radius, resolution=(2 * n, 4 * n), axial_symmetry=True,
                           name=f"hemisphere_r{radius:g}_n{n}").immersed_part()
    check_hull_mesh(mesh)
    lid_mesh = None
    if lid:
        # Capytaine's generate_lid returns an empty lid for rotation-symmetric
        # meshes; build the disk as a surface of revolution instead.
        r = np.linspace(0.0, radius, n + 1)
        lid_mesh = cpt.RotationSymmetricMesh.from_profile_points(
            np.stack([r, 0 * r, 0 * r], axis=1), n=4 * n).with_normal_vector_going_down()
    return cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh,
                            dofs=cpt.rigid_body_dofs(rotation_center=np.asarray(rotation_center, float)),
                            name=mesh.name)


def _clustered(a, b, n, clustering):
    """n + 1 nodes from a to b, refined towards b: uniform for clustering = 0, half-cosine for 1."""
    s = np.linspace(0.0, 1.0, n + 1)
    t = (1.0 - clustering) * s + clustering * np.sin(0.5 * np.pi * s)
    return a + (b - a) * t


def truncated_cylinder(radius, draft, *, panel_size, clustering=0.6, lid=False, rotation_center=(0.0, 0.0, 0.0),
                       water_depth=np.inf, n_theta=None):
    """Floating truncated vertical circular cylinder, axis z, axisymmetric mesh refined at the bottom corner.

    The classic validation body (Yeung 1981, Garrett 1971; eigenfunction solution in tests/oracles/cylinder.py).
    The profile runs down the side from the waterline and in along the bottom to the axis; both legs are
    refined towards the sharp corner r = radius, z = -draft (``clustering``: 0 uniform, 1 half-cosine, with
    the largest panel ``panel_size`` at the waterline and the axis).

    Parameters
    ----------
    radius, draft : float
        m, > 0.
    panel_size : float
        Largest panel edge, m (also sets the ``n_theta`` panels around, unless given).
    clustering : float in [0, 1], default 0.6
    lid : bool, default False
        Irregular-frequency lid (a disk on z = 0, same radial and angular divisions as the bottom).
    rotation_center : 3-tuple, default (0, 0, 0)
    water_depth : float, default inf
        m; checked against the draft.
    n_theta : int, optional
        Panels around the circumference (default: ceil(2 pi radius / panel_size), at least 16, a multiple of 4).

    Returns
    -------
    capytaine.FloatingBody
        Hull mesh a ``capytaine.RotationSymmetricMesh``.
    """
    check_lengths(radius=radius, draft=draft, panel_size=panel_size)
    if not 0.0 <= clustering <= 1.0:
        raise ValueError(f"clustering must be in [0, 1], got {clustering!r}")
    if np.isfinite(water_depth) and water_depth <= draft:
        raise ValueError(f"water_depth = {water_depth:g} m is not deeper than the draft {draft:g} m")
    # the panels next to the waterline and the axis are the largest (the node spacing shrinks towards the
    # corner): divide by the mean spacing factor of _clustered, 1 - clustering (1 - 2/pi), with a margin
    mean_factor = 1.0 - clustering * (1.0 - 2.0 / np.pi)
    n_side = max(2, int(np.ceil(draft / panel_size / mean_factor * (1.0 + 0.5 * clustering))))
    n_bottom = max(2, int(np.ceil(radius / panel_size / mean_factor * (1.0 + 0.5 * clustering))))
    if n_theta is None:
        n_theta = max(16, 4 * int(np.ceil(2 * np.pi * radius / panel_size / 4)))
    z = _clustered(0.0, -draft, n_side, clustering)
    r = _clustered(0.0, radius, n_bottom, clustering)[::-1]
    profile = np.concatenate([np.stack([np.full_like(z, radius), 0 * z, z], axis=1),
                              np.stack([r[1:], 0 * r[1:], np.full_like(r[1:], -draft)], axis=1)])
    name = f"cylinder_r{radius:g}_t{draft:g}_{n_side}x{n_bottom}x{n_theta}"
    mesh = cpt.RotationSymmetricMesh.from_profile_points(profile, n=int(n_theta), name=name)
    full = mesh.merged()
    if float(np.sum(full.faces_centers[:, 2] * full.faces_normals[:, 2] * full.faces_areas)) < 0:
        mesh = cpt.RotationSymmetricMesh.from_profile_points(profile[::-1].copy(), n=int(n_theta), name=name)
    check_hull_mesh(mesh, water_depth)
    lid_mesh = None
    if lid:
        rl = _clustered(0.0, radius, n_bottom, clustering)
        lid_mesh = cpt.RotationSymmetricMesh.from_profile_points(
            np.stack([rl, 0 * rl, 0 * rl], axis=1), n=int(n_theta)).with_normal_vector_going_down()
    return cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh,
                            dofs=cpt.rigid_body_dofs(rotation_center=np.asarray(rotation_center, float)),
                            name=name)


def box_barge(length, beam, draft, *, panel_size=None, omega_max=None, panels_per_wavelength=8.0,
              bilge_radius=0.0, lid=True, rotation_center=(0.0, 0.0, 0.0), water_depth=np.inf,
              center_of_mass=None, mass=None):
    """Rectangular barge, optionally with rounded bilges, centred on the origin.

    Paper D (Kokkinowrachos & Bardis 1983) barges: 120 x 40 x 5 m and
    60 x 40 x 5.4 m.  The hull (sides, ends, bottom) is built through the
    waterline (one panel row of freeboard, no deck) and clipped at z = 0.

    Parameters
    ----------
    length, beam, draft : float
        m; x along the length, y across.
    panel_size : float
        Maximum panel edge, m (or ``omega_max`` and ``panels_per_wavelength``).
    bilge_radius : float, default 0
        Radius of the two longitudinal bilges, m (< min(draft, beam / 2)).
    lid : bool, default True
        Irregular-frequency lid on the interior waterplane.
    rotation_center : 3-tuple, default (0, 0, 0)
        m.
    water_depth : float, default ``np.inf``
        Only checked against the draft here, m.
    center_of_mass, mass : optional
        Passed to the FloatingBody.

    Returns
    -------
    capytaine.FloatingBody
        Quarter mesh with the two reflection symmetries.
    """
    check_lengths(length=length, beam=beam, draft=draft)
    h = _resolve_panel_size(panel_size, omega_max, panels_per_wavelength, water_depth, DEFAULTS["g"])
    if not 0.0 <= bilge_radius < min(draft, beam / 2):
        raise ValueError(f"bilge_radius must be in [0, min(draft, beam/2)) m, got {bilge_radius!r}")
    b = MeshBuilder()
    add_prism(b, x0=-length / 2, x1=length / 2, yc=0.0, half_beam=beam / 2, z_bottom=-draft,
               z_top=min(h, draft), h=h, bilge_radius=bilge_radius)
    name = f"box_{length:g}x{beam:g}x{draft:g}"
    if lid:
        lb = MeshBuilder()
        add_rect_plate(lb, np.linspace(-length / 2, length / 2, n_panels(length, h, even=True) + 1),
                        np.linspace(-beam / 2, beam / 2, n_panels(beam, h, even=True) + 1), 0.0)
        lid = lb.build(f"lid_{name}")
    return make_body(b.build(name), lid=lid, rotation_center=rotation_center, water_depth=water_depth,
                     panel_size=h, center_of_mass=center_of_mass, mass=mass, name=name)


def clustered_box_barge(length, beam, draft, *, panel_size=None, panels=None, lid=False, water_depth=np.inf,
                        center_of_mass=None, mass=None):
    """Rectangular barge with cosine-spaced panels clustered at its edges, for thin (B/h >> 1) barges.

    A uniform mesh needs panels smaller than the draft before a very shallow
    barge's bilge flow is resolved (on the 3.0 x 0.75 x 0.0159 m barge of
    paper A Fig. 4 the heave added mass of :func:`box_barge` converges at
    first order: 938 / 960 / 993 kg at 0.15 / 0.1 / 0.025 m panels); cosine
    spacing along x, y and z resolves the edges with a few dozen panels per
    side (1003 kg at 120 x 32 x 2, 996 kg at 60 x 16 x 2).  Used for paper
    A's shallow-draft comparisons.

    Parameters
    ----------
    length, beam, draft : float
        m; the box spans |x| <= length/2, |y| <= beam/2, -draft <= z <= 0.
    panel_size : float, optional
        Largest panel edge, m (the middle panels of the cosine spacing): n =
        pi s / (2 panel_size) panels on a side of length s (even, at least 2;
        at least 2 over the draft).
    panels : 3-tuple of int, optional
        Panels along x, y and z instead of ``panel_size``.
    lid : bool, default False
        Irregular-frequency lid on the whole waterplane, on the hull's
        waterline nodes.  Not needed for a thin barge: its first irregular
        frequency is above sqrt(g / draft) (see :func:`make_body`, which warns
        when a lid's panels are wider than two drafts).
    water_depth : float, default ``np.inf``
        Checked against the draft, m.
    center_of_mass, mass : optional
        Passed to the FloatingBody.

    Returns
    -------
    capytaine.FloatingBody
        Rigid-body dofs about the origin (waterline, midship, centreline).
    """
    check_lengths(length=length, beam=beam, draft=draft)
    if (panel_size is None) == (panels is None):
        raise ValueError("give exactly one of panel_size (m) and panels (nx, ny, nz)")
    if panel_size is not None:
        check_lengths(panel_size=panel_size)
        panels = tuple(max(2, 2 * math.ceil(np.pi * s / (4 * panel_size))) for s in (length, beam)) + (
            max(2, math.ceil(np.pi * draft / (2 * panel_size))),)
    panels = tuple(panels)
    if len(panels) != 3 or any(int(n) != n or n < 1 for n in panels):
        raise ValueError(f"panels must be three positive integers (nx, ny, nz), got {panels!r}")
    nx, ny, nz = (int(n) for n in panels)
    name = f"clustered_box_{length:g}x{beam:g}x{draft:g}"
    if lid:
        lb = MeshBuilder()
        add_rect_plate(lb, cosine_nodes(-length / 2, length / 2, nx), cosine_nodes(-beam / 2, beam / 2, ny), 0.0)
        lid = lb.build(f"lid_{name}")
    return make_body(open_box_mesh(length, beam, draft, nx, ny, nz, cosine=True), lid=lid,
                     water_depth=water_depth, center_of_mass=center_of_mass, mass=mass, name=name)


def triangular_deck(length=108.0, beam=124.6, draft=3.05, *, panel_size=None, omega_max=None,
                    panels_per_wavelength=8.0, lid=True, rotation_center=(0.0, 0.0, 0.0),
                    water_depth=np.inf, center_of_mass=None, mass=None):
    """Wall-sided triangular barge (paper A's jack-up deck, Wu & Price 1986, Fig. 3).

    Isosceles triangle in plan: base of width ``beam`` at x = -length/3,
    apex at x = +2 length/3, so that the waterplane centroid is the origin;
    symmetric about y = 0.  The defaults are paper A's 108 x 124.6 x 3.05 m
    (an equilateral triangle of side 124.6 m, CASES.md A-F3).

    Parameters
    ----------
    length : float
        Base-to-apex distance, m.
    beam : float
        Base width, m.
    draft : float
        m.
    panel_size, omega_max, panels_per_wavelength, lid, rotation_center, water_depth, center_of_mass, mass
        As :func:`box_barge`.

    Returns
    -------
    capytaine.FloatingBody
    """
    check_lengths(length=length, beam=beam, draft=draft)
    h = _resolve_panel_size(panel_size, omega_max, panels_per_wavelength, water_depth, DEFAULTS["g"])
    xb, xa = -length / 3, 2 * length / 3
    z_top = min(h, draft)
    b = MeshBuilder()
    # Bottom: columns in x, each with its own (even) number of panels across.
    add_triangle_plate(b, xb, xa, beam / 2, -draft, h, (0.0, 0.0, -1.0))
    zz = _z_levels(-draft, z_top, h)
    # Walls: base, then the two inclined sides.
    corners = [((xb, -beam / 2), (xb, beam / 2)), ((xb, beam / 2), (xa, 0.0)), ((xa, 0.0), (xb, -beam / 2))]
    for (ax, ay), (bx, by) in corners:
        side = np.hypot(bx - ax, by - ay)
        t = np.linspace(0.0, 1.0, n_panels(side, h) + 1)
        wall = np.empty((len(t), len(zz), 3))
        wall[:, :, 0] = (ax + t * (bx - ax))[:, None]
        wall[:, :, 1] = (ay + t * (by - ay))[:, None]
        wall[:, :, 2] = zz[None, :]
        normal = np.array([by - ay, -(bx - ax), 0.0])   # right of the edge: outward (counter-clockwise walk)
        centre_to_edge = np.array([(ax + bx) / 2, (ay + by) / 2, 0.0])
        if normal @ centre_to_edge < 0:
            normal = -normal
        b.add_grid(wall, normal)
    name = f"triangle_{length:g}x{beam:g}x{draft:g}"
    if lid:
        lb = MeshBuilder()
        add_triangle_plate(lb, xb, xa, beam / 2, 0.0, h, (0.0, 0.0, -1.0))
        lid = lb.build(f"lid_{name}")
    return make_body(b.build(name), lid=lid, rotation_center=rotation_center, water_depth=water_depth,
                     panel_size=h, center_of_mass=center_of_mass, mass=mass, name=name)


def _pontoon_top_with_columns(x0, x1, yc, half_beam, columns, h):
    """Top face of a pontoon with circular holes where the columns stand.

    Around each column an O-grid fills the square of side 2 half_beam centred
    on the column; plain structured rectangles fill the rest.  Returns a
    function ``(builder, z) -> None`` adding the top face, and the ring of
    nodes of each hole (to attach the column wall conformingly).
    """
    s = 2 * half_beam
    ny = n_panels(s, h, even=True)
    cols = sorted(columns, key=lambda c: c[0])
    for (xa, _, _), (xb_, _, _) in zip(cols, cols[1:]):
        if xb_ - xa < s - 1e-9:
            raise ValueError(f"columns at x = {xa:g} and {xb_:g} m are closer than the pontoon beam {s:g} m; "
                             "not supported by this parametric model")
    rings = []
    for (xc, yc_col, d) in cols:
        if abs(yc_col - yc) > 1e-9:
            raise ValueError(f"column at y = {yc_col:g} m must stand on the pontoon centreline y = {yc:g} m")
        if not d < s:
            raise ValueError(f"column diameter {d:g} m must be smaller than the pontoon beam {s:g} m")
        if xc - s / 2 < x0 - 1e-9 or xc + s / 2 > x1 + 1e-9:
            raise ValueError(f"column at x = {xc:g} m: its square of side {s:g} m leaves the pontoon "
                             f"[{x0:g}, {x1:g}] m")
        # Square boundary walked counter-clockwise, ny panels per side.
        u = np.linspace(-1.0, 1.0, ny + 1)[:-1]
        sq = np.concatenate([
            np.stack([np.full(ny, 1.0), u], 1), np.stack([-u, np.full(ny, 1.0)], 1),
            np.stack([np.full(ny, -1.0), -u], 1), np.stack([u, np.full(ny, -1.0)], 1)]) * (s / 2)
        circle = sq / np.linalg.norm(sq, axis=1)[:, None] * (d / 2)
        rings.append((xc, yc, sq, circle))

    def top_builder(builder, z):
        edges = [x0] + [v for (xc, _, _, _) in rings for v in (xc - s / 2, xc + s / 2)] + [x1]
        ys = np.linspace(yc - half_beam, yc + half_beam, ny + 1)
        for xa, xb_ in zip(edges[::2], edges[1::2]):
            if xb_ - xa > 1e-9:
                xs = np.linspace(xa, xb_, n_panels(xb_ - xa, h) + 1)
                top = np.empty((len(xs), len(ys), 3))
                top[:, :, 0], top[:, :, 1], top[:, :, 2] = xs[:, None], ys[None, :], z
                builder.add_grid(top, (0.0, 0.0, 1.0))
        for xc, ycc, sq, circle in rings:
            nr = n_panels(s / np.sqrt(2) - np.linalg.norm(circle[0]), h)   # longest radial line: to a corner
            t = np.linspace(0.0, 1.0, nr + 1)
            pts = circle[:, None, :] + t[None, :, None] * (sq - circle)[:, None, :]
            pts = np.concatenate([pts, pts[:1]], axis=0)
            grid = np.empty(pts.shape[:2] + (3,))
            grid[..., 0], grid[..., 1], grid[..., 2] = xc + pts[..., 0], ycc + pts[..., 1], z
            builder.add_grid(grid, (0.0, 0.0, 1.0))
    return top_builder, rings


def semi_submersible(pontoon_length, pontoon_beam, pontoon_height, pontoon_spacing, draft, columns=(), *,
                     panel_size=None, omega_max=None, panels_per_wavelength=8.0, bracings=None,
                     column_height=None, lid=True, rotation_center=(0.0, 0.0, 0.0), water_depth=np.inf,
                     center_of_mass=None, mass=None):
    """Twin-pontoon semi-submersible: two box pontoons and vertical circular columns.

    Transit draught (``draft < pontoon_height``): the pontoons pierce the free
    surface and the columns are dry.  Operational draught (``draft >
    pontoon_height``): the pontoons are submerged and the columns pierce the
    surface.  ``draft == pontoon_height`` puts the pontoon decks on z = 0 and
    is refused (see :func:`check_hull_mesh`).

    Parameters
    ----------
    pontoon_length, pontoon_beam, pontoon_height : float
        Dimensions of each pontoon, m (x along the length).
    pontoon_spacing : float
        Distance between the pontoon centrelines (y = +- spacing / 2), m.
    draft : float
        Keel to waterline, m.
    columns : sequence of (x, y, diameter)
        Column axes and diameters, m; each column stands on a pontoon
        centreline (y = +- spacing / 2), its diameter below the pontoon
        beam, at least one pontoon beam from its neighbours along the
        pontoon.  The pontoon deck is meshed conformingly around it (O-grid).
    panel_size, omega_max, panels_per_wavelength : float
        Resolution (see :func:`box_barge`).
    bracings : sequence of ((x1, y1, z1), (x2, y2, z2), diameter), optional
        Horizontal or inclined braces meshed as closed cylinders with flat
        end caps between the given points (m).  The junctions with the
        columns are not watertight (the end caps are flat): give the end
        points on the column walls.
    column_height : float, optional
        Column top above the keel, m (default: draft + one panel row; only
        the wetted part matters).
    lid, rotation_center, water_depth, center_of_mass, mass
        As :func:`box_barge`.

    Returns
    -------
    capytaine.FloatingBody
    """
    check_lengths(pontoon_length=pontoon_length, pontoon_beam=pontoon_beam, pontoon_height=pontoon_height,
              pontoon_spacing=pontoon_spacing, draft=draft)
    if not pontoon_spacing > pontoon_beam:
        raise ValueError(f"pontoon_spacing {pontoon_spacing:g} m must exceed pontoon_beam {pontoon_beam:g} m")
    h = _resolve_panel_size(panel_size, omega_max, panels_per_wavelength, water_depth, DEFAULTS["g"])
    z_keel, z_deck = -draft, pontoon_height - draft
    if abs(z_deck) < Z_TOL:
        raise ValueError(f"draft = pontoon_height = {draft:g} m puts the pontoon decks on the free surface "
                         "z = 0; Capytaine cannot solve horizontal hull panels on z = 0 (they give "
                         "negative damping). Change the draft by a few cm.")
    if columns and not draft > pontoon_height:
        LOG.info("transit draught: columns are above the waterline and are not meshed")
    b = MeshBuilder()
    lb = MeshBuilder()
    for yc in (-pontoon_spacing / 2, pontoon_spacing / 2):
        if z_deck > 0:
            add_rect_plate(lb, np.linspace(-pontoon_length / 2, pontoon_length / 2,
                                            n_panels(pontoon_length, h, even=True) + 1),
                            np.linspace(yc - pontoon_beam / 2, yc + pontoon_beam / 2,
                                        n_panels(pontoon_beam, h, even=True) + 1), 0.0)
        on_this = [c for c in columns if abs(c[1] - yc) < pontoon_beam / 2]
        if z_deck < 0:
            top_builder, rings = _pontoon_top_with_columns(-pontoon_length / 2, pontoon_length / 2, yc,
                                                           pontoon_beam / 2, on_this, h)
        else:
            top_builder, rings = None, []
        add_prism(b, x0=-pontoon_length / 2, x1=pontoon_length / 2, yc=yc, half_beam=pontoon_beam / 2,
                   z_bottom=z_keel, z_top=z_deck if z_deck < 0 else min(z_deck, h), h=h,
                   closed_top=z_deck < 0, top_builder=top_builder)
        top = z_keel + column_height if column_height is not None else h
        if top <= 0:
            raise ValueError("column_height must bring the column tops above the waterline")
        for xc, ycc, sq, circle in rings:
            zz = _z_levels(z_deck, top, h)
            ring = np.concatenate([circle, circle[:1]])
            wall = np.empty((len(ring), len(zz), 3))
            wall[..., 0] = xc + ring[:, 0][:, None]
            wall[..., 1] = ycc + ring[:, 1][:, None]
            wall[..., 2] = zz[None, :]
            b.add_grid(wall, lambda c, xc=xc, ycc=ycc: np.column_stack([c[:, 0] - xc, c[:, 1] - ycc, 0 * c[:, 2]]))
            add_disk_plate(lb, (xc, ycc, 0.0), np.column_stack([xc + circle[:, 0], ycc + circle[:, 1],
                                                                   np.zeros(len(circle))]), h)
    unplaced = [c for c in columns if min(abs(c[1] - s * pontoon_spacing / 2) for s in (-1, 1)) >= pontoon_beam / 2]
    if unplaced:
        raise ValueError(f"columns {unplaced} do not stand on a pontoon")
    for p1, p2, d in (bracings or ()):
        check_lengths(bracing_diameter=d)
        add_cylinder(b, p1, p2, d / 2, h)
    name = f"semi_{pontoon_length:g}x{pontoon_beam:g}x{pontoon_height:g}_s{pontoon_spacing:g}_T{draft:g}"
    lid = lb.build(f"lid_{name}") if (lid and not lb.empty) else False   # fully submerged: no lid
    return make_body(b.build(name), lid=lid, rotation_center=rotation_center, water_depth=water_depth,
                     panel_size=h, center_of_mass=center_of_mass, mass=mass, name=name)


def swath(hull_length, hull_diameter, hull_spacing, draft, strut_length, strut_thickness, *,
          panel_size=None, omega_max=None, panels_per_wavelength=8.0, strut_x=0.0, lid=True,
          rotation_center=(0.0, 0.0, 0.0), water_depth=np.inf, center_of_mass=None, mass=None):
    """SWATH: two submerged circular hulls, each with one wall-sided surface-piercing strut.

    A simple parametric model: circular cylinders of diameter
    ``hull_diameter`` with flat ends, axes at z = -draft + diameter/2 and
    y = +- spacing/2; on top of each, a strut of constant thickness and
    length with flat ends.  The strut walls meet the hull along the chord at
    half-angle asin(thickness / diameter) from the top: the hull top strip
    under the strut is removed, the junction is conforming.

    Parameters
    ----------
    hull_length, hull_diameter, hull_spacing, draft : float
        m; the hulls must be submerged (draft > hull_diameter).
    strut_length, strut_thickness : float
        m; thickness < diameter, length <= hull length.
    strut_x : float, default 0
        Longitudinal position of the strut centre, m.
    panel_size, omega_max, panels_per_wavelength, lid, rotation_center, water_depth, center_of_mass, mass
        As :func:`box_barge`.

    Returns
    -------
    capytaine.FloatingBody
    """
    check_lengths(hull_length=hull_length, hull_diameter=hull_diameter, hull_spacing=hull_spacing, draft=draft,
              strut_length=strut_length, strut_thickness=strut_thickness)
    R = hull_diameter / 2
    if not draft > hull_diameter:
        raise ValueError(f"draft {draft:g} m must exceed hull_diameter {hull_diameter:g} m (submerged hulls)")
    if not strut_thickness < hull_diameter:
        raise ValueError("strut_thickness must be smaller than hull_diameter")
    if not hull_spacing > hull_diameter:
        raise ValueError("hull_spacing must exceed hull_diameter")
    xs0, xs1 = strut_x - strut_length / 2, strut_x + strut_length / 2
    if xs0 < -hull_length / 2 - 1e-9 or xs1 > hull_length / 2 + 1e-9:
        raise ValueError("the strut must lie within the hull length")
    h = _resolve_panel_size(panel_size, omega_max, panels_per_wavelength, water_depth, DEFAULTS["g"])
    zc = -draft + R
    phs = np.arcsin(strut_thickness / hull_diameter)
    # Hull angles from the top (+z) towards +y; the top strip [-phs, phs] is one panel row.
    n_rest = n_panels(R * (2 * np.pi - 2 * phs), h, minimum=4, even=True)
    phi = np.concatenate([[-phs], np.linspace(phs, 2 * np.pi - phs, n_rest + 1)])
    breaks = sorted({-hull_length / 2, hull_length / 2, xs0, xs1, 0.0})
    xs = np.unique(np.concatenate([np.linspace(a, c, n_panels(c - a, h) + 1)
                                   for a, c in zip(breaks, breaks[1:]) if c - a > 1e-9]))
    top = h
    zz = _z_levels(zc + R * np.cos(phs), top, h)
    b = MeshBuilder()
    lb = MeshBuilder()
    for yc in (-hull_spacing / 2, hull_spacing / 2):
        centre = (0.0, yc, zc)
        ring = ring_nodes(centre, R, phi, axis="x")            # closed: last = first (-phs = 2pi - phs)
        nodes = np.empty((len(xs), len(phi), 3))
        nodes[..., 0] = xs[:, None]
        nodes[..., 1] = ring[None, :, 1]
        nodes[..., 2] = ring[None, :, 2]
        faces = grid_faces(len(xs) - 1, len(phi) - 1)
        # Remove the top strip (first panel row in phi) under the strut.
        i_face = np.repeat(np.arange(len(xs) - 1), len(phi) - 1)
        j_face = np.tile(np.arange(len(phi) - 1), len(xs) - 1)
        xm = 0.5 * (xs[i_face] + xs[i_face + 1])
        keep = ~((j_face == 0) & (xm > xs0) & (xm < xs1))

        def radial(c, yc=yc):
            return np.column_stack([0 * c[:, 0], c[:, 1] - yc, c[:, 2] - zc])
        b.add(nodes.reshape(-1, 3), faces[keep], radial)
        # Flat hull ends: rings plus a central fan.
        nr = n_panels(R, h)
        for x, sign in ((-hull_length / 2, -1.0), (hull_length / 2, 1.0)):
            rr = np.linspace(R / nr, R, nr)
            disk = np.empty((nr, len(phi), 3))
            disk[..., 0] = x
            disk[..., 1] = yc + (ring[:, 1] - yc)[None, :] * (rr / R)[:, None]
            disk[..., 2] = zc + (ring[:, 2] - zc)[None, :] * (rr / R)[:, None]
            b.add_fan((x, yc, zc), disk[0, :-1], (sign, 0.0, 0.0))
            if nr > 1:
                b.add_grid(disk, (sign, 0.0, 0.0))
        # Strut walls (conforming with the hull x nodes) and ends.
        xw = xs[(xs >= xs0 - 1e-9) & (xs <= xs1 + 1e-9)]
        for sy in (-1.0, 1.0):
            wall = np.empty((len(xw), len(zz), 3))
            wall[..., 0], wall[..., 1], wall[..., 2] = xw[:, None], yc + sy * strut_thickness / 2, zz[None, :]
            b.add_grid(wall, (0.0, sy, 0.0))
        yw = np.linspace(yc - strut_thickness / 2, yc + strut_thickness / 2, n_panels(strut_thickness, h) + 1)
        for x, sign in ((xs0, -1.0), (xs1, 1.0)):
            end = np.empty((len(yw), len(zz), 3))
            end[..., 0], end[..., 1], end[..., 2] = x, yw[:, None], zz[None, :]
            b.add_grid(end, (sign, 0.0, 0.0))
        add_rect_plate(lb, xw, yw, 0.0)
    name = f"swath_{hull_length:g}xD{hull_diameter:g}_s{hull_spacing:g}_T{draft:g}"
    lid = lb.build(f"lid_{name}") if lid else False
    return make_body(b.build(name), lid=lid, rotation_center=rotation_center, water_depth=water_depth,
                     panel_size=h, center_of_mass=center_of_mass, mass=mass, name=name)
