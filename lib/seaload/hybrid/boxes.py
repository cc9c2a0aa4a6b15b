"""Box bodies for the hybrid 3D-strip method: floating boxes (A-F12) and the submerged pontoon (A-F9)."""

import logging

import numpy as np

from ..constants import DEFAULTS
from ..bem3d import box_barge, make_body
from ..bem3d.meshes import MeshBuilder, add_prism, check_lengths
from .split import strip_edges
from .solve import hybrid_solve

LOG = logging.getLogger(__name__)

__all__ = ["submerged_box", "box_body", "hybrid_3d_strip"]


def submerged_box(length, beam, height, submergence, *, panel_size, rotation_center=(0.0, 0.0, 0.0),
                  water_depth=np.inf, symmetry=True):
    """Fully submerged rectangular pontoon (hexahedron), paper A Fig. 9.

    Parameters
    ----------
    length, beam, height : float
        m; x along the length, y across, z up; paper A: 117 x 45 x 15 m
        (``height`` is the pontoon's "draft" h of the text).
    submergence : float
        Depth of the top face below the free surface, m (paper A: H = 15 m;
        CASES.md A-F9 notes it might instead be to the centre).
    panel_size : float
        Maximum panel edge, m.
    rotation_center : 3-tuple, default (0, 0, 0)
        m.
    water_depth : float, default ``np.inf``
        m, checked against the bottom of the box.
    symmetry : bool, default True
        Capytaine's reflection symmetries (for the full 3D reference).

    Returns
    -------
    capytaine.FloatingBody
        Closed hull, no lid, six rigid-body dofs.
    """
    check_lengths(length=length, beam=beam, height=height, submergence=submergence, panel_size=panel_size)
    b = MeshBuilder()
    add_prism(b, x0=-length / 2, x1=length / 2, yc=0.0, half_beam=beam / 2, z_bottom=-submergence - height,
               z_top=-submergence, h=panel_size, closed_top=True)
    name = f"pontoon_{length:g}x{beam:g}x{height:g}_H{submergence:g}"
    return make_body(b.build(name), lid=False, rotation_center=rotation_center, water_depth=water_depth,
                     symmetry=symmetry, name=name)


def box_body(length, beam, draft, *, panel_size, submergence=None, rotation_center=(0.0, 0.0, 0.0),
             water_depth=np.inf, symmetry=True):
    """The box hull shared by the hybrid method and its full 3D reference (no lid).

    Floating: :func:`seaload.bem3d.box_barge` with ``lid=False``; submerged
    (``submergence`` given): :func:`submerged_box` with ``height = draft``.
    """
    if submergence is None:
        body = box_barge(length, beam, draft, panel_size=panel_size, lid=False, rotation_center=rotation_center,
                         water_depth=water_depth)
        if symmetry:
            return body
        return make_body(body.mesh, lid=False, symmetry=False, rotation_center=rotation_center,
                         water_depth=water_depth, name=body.name)
    return submerged_box(length, beam, draft, submergence, panel_size=panel_size, rotation_center=rotation_center,
                         water_depth=water_depth, symmetry=symmetry)


def _ends_from_length(edges, length, end_length):
    """(x_s, x_b): the panel edges nearest to -L/2 + end_length and L/2 - end_length."""
    end_length = float(end_length)
    if not (np.isfinite(end_length) and 0.0 <= end_length < length / 2):
        raise ValueError(f"end_length must be in [0, length/2) m, got {end_length!r}")
    x_s = edges[np.argmin(np.abs(edges - (-length / 2 + end_length)))]
    x_b = edges[np.argmin(np.abs(edges - (length / 2 - end_length)))]
    if not x_s < x_b:
        raise ValueError(f"end_length = {end_length:g} m leaves no midbody strip at this panel size")
    return float(x_s), float(x_b)


def hybrid_3d_strip(length, beam, draft, omega, wave_direction=0.0, *, end_length=None, x_ends=None, order=2,
                    panel_size, water_depth=np.inf, submergence=None, rho=DEFAULTS["rho"], g=DEFAULTS["g"],
                    rotation_center=(0.0, 0.0, 0.0), stations="chebyshev", symmetry=True):
    """Hybrid 3D-strip radiation and diffraction of a box (paper A §5, eqs. 29-33; A-F9, A-F12).

    The box hull is the mesh of the full 3D reference (:func:`box_body`,
    without lid); its sides and bottom (and top, if submerged) between x_s
    and x_b form the parallel midbody S_m with the source strength a
    polynomial of degree ``order`` in x; the end caps and the hull within
    ``end_length`` of each end are ordinary 3D panels.  See
    :mod:`seaload.hybrid.solve` for the formulation.

    Parameters
    ----------
    length, beam, draft : float
        Box dimensions, m (``draft``: the height of a submerged box).
    omega : float or array_like
        Angular frequencies, rad/s.
    wave_direction : float or array_like, default 0
        Directions of propagation, rad.
    end_length : float, optional
        Length of each end region S_s, S_b along the hull, m, rounded to the
        nearest panel edge (default: one panel row, ``panel_size``); 0 keeps
        only the end caps as 3D panels.
    x_ends : (float, float), optional
        (x_s, x_b) instead of ``end_length``, m (panel edges).
    order : int, default 2
        Polynomial degree N in x (paper A: N = 2 at low, N = 3 at higher frequency).
    panel_size : float
        Maximum panel edge, m (same mesh as the full 3D reference).
    water_depth : float, default ``np.inf``
        m.
    submergence : float, optional
        Depth of the top face of a fully submerged box, m (A-F9: 15 m).
    rho : float, default 1000
        kg/m^3.
    g : float, default 9.81
        m/s^2.
    rotation_center : 3-tuple, default (0, 0, 0)
        m.
    stations : {"chebyshev", "lobatto", "strips"}, default "chebyshev"
        Midbody collocation stations.
    symmetry : bool, default True
        Use the port/starboard symmetry (same result, half the work).

    Returns
    -------
    xarray.Dataset
        As :func:`seaload.bem3d.solve_body`, plus attrs ``nb_unknowns`` and
        ``nb_unknowns_full_3d`` (see :func:`seaload.hybrid.hybrid_solve`).

    Raises
    ------
    ValueError
        Non-positive dimensions or panel size, both ``end_length`` and
        ``x_ends``, an end length outside [0, L/2), too few strips for the
        order, and the errors of :func:`seaload.bem3d.solve_body`.
    """
    if end_length is not None and x_ends is not None:
        raise ValueError("give end_length or x_ends, not both")
    body = box_body(length, beam, draft, panel_size=panel_size, submergence=submergence,
                    rotation_center=rotation_center, water_depth=water_depth, symmetry=False)
    if x_ends is None:
        edges = strip_edges(body.mesh)
        x_ends = _ends_from_length(edges, length, panel_size if end_length is None else end_length)
    parameters = {"length": float(length), "beam": float(beam), "draft": float(draft),
                  "panel_size": float(panel_size), "submergence": None if submergence is None else float(submergence),
                  "end_length": None if end_length is None else float(end_length),
                  "rotation_center": [float(c) for c in rotation_center]}
    return hybrid_solve(body, omega, wave_direction, x_ends=x_ends, order=order, water_depth=water_depth,
                        rho=rho, g=g, stations=stations, symmetry=symmetry,
                        parameters=parameters)
