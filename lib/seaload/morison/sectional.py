"""Centreline sectional loads from a Morison model, and paper B's simplified split force (eq. 11).

The load on the part P of the structure on one side of a cut plane
(Mathisen & Carlsen 1982, eqs. 3-5: the element loads summed over one side)
is, in body-fixed axes and with the sign convention of
:mod:`seaload.loads.sectional3d` (force exerted ON P BY the rest of the body),

    L = -omega^2 M_P xi - F_P,
    F_P = F_FK,P + F_D,P + F_drag,P + (omega^2 A_P + i omega B_P) xi + H_P xi,

with F, A, B the Morison terms of the segments of P (moments about the
moment point O, motions about the model's reference point c), M_P the
generalised inertia of P (:func:`seaload.motions.inertia_matrix_6x6`) and H_P
the first-order hydrostatic-plus-weight load of P in body axes:

    force  = -rho g (∫_WP ζ dA) e_z + (m_P - rho V_P) g (θ x e_z)
    moment = (B_P - O) x (-rho g V_P θ x e_z) + (G_P - O) x (m_P g θ x e_z)
             - rho g ∫_WP (X - O) x e_z ζ dA,

ζ = ξ_3 + θ_x (y - c_y) - θ_y (x - c_x) the heave of the waterplane points
of P: the terms (M^(i)_33 - rho Δ^(i)) g η_5 and -(M^(i)_33 - rho Δ^(i)) g η_4 of
paper B's eq. (5) in the force, plus the waterplane restoring.  For a cut
y = 0 the six components are paper C's centreline loads F1..F6 (longitudinal
shear, split force, vertical shear, splitting moment about x, pitch-connecting
moment about y, bending about z) in Capytaine's axes.
"""

import json
import logging

import numpy as np
import xarray as xr

from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..loads import LOADS, Cut
from ..motions import MassDistribution, inertia_matrix_6x6
from ..motions.faces import skew
from ..waves import airy_waves_velocity, check_omega, wavenumber
from .model import _assemble, _relative_ustar, model_arrays

LOG = logging.getLogger(__name__)

__all__ = ["CENTRELINE_LOAD_NAMES", "sectional_loads", "split_force_simplified", "part_restoring"]

#: Paper C's names of the centreline loads (cut y = 0), by component.
CENTRELINE_LOAD_NAMES = {
    "Fx": "F1 longitudinal shear force", "Fy": "F2 split (transverse) force", "Fz": "F3 vertical shear force",
    "Mx": "F4 splitting moment (about x)", "My": "F5 pitch-connecting moment (about y)",
    "Mz": "F6 bending moment about the vertical axis",
}


def part_restoring(table, mass, cog, moment_point, rotation_center, rho, g):
    """6x6 H: first-order hydrostatic + weight load of a part (force, moment about O, body axes) = H xi.

    ``table`` holds the part's segments and waterplane pieces; ``mass`` (kg)
    and ``cog`` (m) are the part's.  For the whole body and O = c, -H is the
    classical hydrostatic stiffness of a body in equilibrium.
    """
    o, c = np.asarray(moment_point, float), np.asarray(rotation_center, float)
    h = np.zeros((6, 6))
    ez = np.array([0.0, 0.0, 1.0])
    tz = np.zeros((3, 6))
    tz[:, 3:] = -skew(ez)                       # theta x e_z = T xi
    v = table.displaced_volume()
    if v > 0:
        b = table.center_of_buoyancy()
        h[:3] += -rho * g * v * tz
        h[3:] += skew(b - o) @ (-rho * g * v * tz)
    if mass > 0:
        h[:3] += mass * g * tz
        h[3:] += skew(np.asarray(cog, float) - o) @ (mass * g * tz)
    for a, (xc, yc), (ixx, iyy, ixy) in zip(table.wp_area, table.wp_centre, table.wp_inertia):
        # ∫ zeta dA, ∫ (y - O_y) zeta dA, ∫ (x - O_x) zeta dA as rows on xi
        int_z = np.array([0, 0, a, a * (yc - c[1]), -a * (xc - c[0]), 0])
        int_y = np.array([0, 0, a * (yc - o[1]), ixx + a * (yc - o[1]) * (yc - c[1]),
                          -(ixy + a * (yc - o[1]) * (xc - c[0])), 0])
        int_x = np.array([0, 0, a * (xc - o[0]), ixy + a * (xc - o[0]) * (yc - c[1]),
                          -(iyy + a * (xc - o[0]) * (xc - c[0])), 0])
        h[2] += -rho * g * int_z
        h[3] += -rho * g * int_y
        h[4] += rho * g * int_x
    return h


def _side_masks(table, cut, side):
    i = cut.index
    s = 1.0 if side == "+" else -1.0
    seg = s * (table.centre[:, i] - cut.position) > 0
    end = s * (table.end_centre[:, i] - cut.position) > 0
    wp = s * (table.wp_centre[:, i] - cut.position) > 0
    return seg, end, wp


def _rao_values(rao, omega, beta):
    if isinstance(rao, xr.Dataset):
        rao = rao["RAO"]
    if not isinstance(rao, xr.DataArray) or set(rao.dims) != {"omega", "wave_direction", "radiating_dof"}:
        raise ValueError("rao must be a DataArray on (omega, wave_direction, radiating_dof)")
    for name, ref in (("omega", omega), ("wave_direction", beta)):
        if rao.sizes[name] != len(ref) or not np.allclose(rao[name].values, ref, rtol=1e-12, atol=1e-12):
            raise ValueError(f"RAO {name} {rao[name].values} does not match {ref}")
    full = np.zeros((len(omega), len(beta), 6), complex)
    vals = rao.transpose("omega", "wave_direction", "radiating_dof").values
    for j, d in enumerate(rao.radiating_dof.values):
        if d not in RIGID_BODY_DOFS:
            raise ValueError(f"unknown dof {d!r} in the RAO")
        full[:, :, RIGID_BODY_DOFS.index(d)] = vals[:, :, j]
    return full


def sectional_loads(elements, rao, mass_distribution, *, cut=Cut("y", 0.0), side="+", moment_point=None,
                    water_depth=np.inf, rho=DEFAULTS["rho"], g=DEFAULTS["g"], reference_point=(0.0, 0.0, 0.0),
                    wave_height=None, drag_velocity=None):
    """Sectional loads at a cut plane of a Morison model (paper B eqs. 3-5; paper C's F1..F6 for y = 0).

    Parameters
    ----------
    elements : sequence of MorisonElement
        The model (broken at the cut plane automatically).
    rao : xarray.DataArray
        Motions on (omega, wave_direction, radiating_dof) about
        ``reference_point``, m/m and rad/m (e.g. :func:`seaload.motions.rao` of
        :func:`morison_model` with the inertia of ``mass_distribution``).
    mass_distribution : seaload.motions.MassDistribution
    cut : Cut, default Cut("y", 0)
        The centreline plane by default.
    side : "+" or "-"
        Part with coordinate above ("+", y > 0: port) or below the plane.
    moment_point : (float, float, float), optional
        Default: the cut plane on the centreline at the waterline (origin for y = 0).
        Paper C takes its moments at deck level on the vertical through G.
    water_depth, rho, g, reference_point, wave_height, drag_velocity
        As :func:`seaload.morison.morison_model`; with ``wave_height`` the drag
        is linearised on the relative velocity of the given RAOs (single direction).

    Returns
    -------
    xarray.Dataset
        ``Froude_Krylov``, ``diffraction``, ``drag``, ``radiation``,
        ``hydrostatic_gravity``, ``inertia`` and their sum ``internal_load``,
        complex on (omega, wave_direction, load), load = Fx, Fy, Fz (N/m),
        Mx, My, Mz (N m/m) per unit wave amplitude, body axes.
    """
    if not isinstance(mass_distribution, MassDistribution):
        raise ValueError("mass_distribution must be a seaload.motions.MassDistribution")
    if not isinstance(cut, Cut):
        cut = Cut(*cut)
    if side not in ("+", "-"):
        raise ValueError(f"side must be '+' or '-', got {side!r}")
    omega = np.atleast_1d(check_omega(rao["omega"].values))
    beta = np.atleast_1d(rao["wave_direction"].values)
    planes = ((0, 0.0), (1, 0.0), (cut.index, float(cut.position)))
    table, kin, ustar = model_arrays(elements, omega, beta, water_depth=water_depth, rho=rho, g=g,
                                     reference_point=reference_point, drag_velocity=drag_velocity, planes=planes,
                                     warn=False)
    xi = _rao_values(rao, omega, beta)
    if wave_height is not None and drag_velocity is None:
        if len(beta) != 1:
            raise ValueError("drag linearisation with wave_height needs a single wave direction")
        ustar = _relative_ustar(table, kin, xi[:, 0], wave_height)
    c = kin["reference_point"]
    o = cut.default_moment_point() if moment_point is None else np.asarray(moment_point, float)
    seg, end, wp = _side_masks(table, cut, side)
    part = table.select(seg, end, wp)
    added, damping, fk, diff, drag = _assemble(table, kin, rho, ustar, o, c, masks=(seg, end, wp))
    m_p, g_p, i_p = mass_distribution.part(cut, side)
    m6 = np.zeros((6, 6)) if m_p == 0 else inertia_matrix_6x6(m_p, g_p, i_p, point=o, rotation_center=c)
    h = part_restoring(part, m_p, g_p, o, c, rho, g)
    w2 = omega[:, None, None] ** 2
    rad = np.einsum("wik,wbk->wbi", w2 * added[None] + 1j * omega[:, None, None] * damping, xi)
    parts = {
        "Froude_Krylov": -fk,
        "diffraction": -diff,
        "drag": -drag,
        "radiation": -rad,
        "hydrostatic_gravity": -np.einsum("ik,wbk->wbi", h, xi),
        "inertia": -w2 * np.einsum("ik,wbk->wbi", m6, xi),
    }
    dims = ("omega", "wave_direction", "load")
    attrs = {"units": "N/m (forces), N m/m (moments)", "cut_axis": cut.axis, "cut_position": float(cut.position),
             "side": side, "moment_point": json.dumps(o.tolist()), "axes": "body-fixed", "method": "morison",
             "sign_convention": "force and moment exerted ON the part on `side` of the cut BY the rest of the body"}
    if cut.axis == "y":
        attrs["load_names"] = json.dumps(CENTRELINE_LOAD_NAMES)
    out = xr.Dataset({k: (dims, v, {"long_name": f"{k.replace('_', ' ')} contribution to the sectional load"})
                      for k, v in parts.items()},
                     coords={"omega": omega, "wave_direction": beta, "load": list(LOADS)}, attrs=attrs)
    out["internal_load"] = (dims, sum(parts.values()),
                            {"long_name": "Sectional (internal) load per unit wave amplitude", **attrs})
    return out


def split_force_simplified(omega, volume, centre_depth, spacing, *, cm=2.0, water_depth=np.inf,
                           rho=DEFAULTS["rho"], g=DEFAULTS["g"], amplitude=1.0):
    """Paper B's "simplified Morison" split force between two parallel horizontal cylinders, eq. (11).

    Q_2 = rho C_m Δ ω² a e^{-k s} sin(k p / 2) in beam seas (deep water; in
    finite depth the horizontal acceleration amplitude ω² a cosh k(d - s) / sinh kd
    replaces ω² a e^{-k s}).

    Parameters
    ----------
    omega : array_like
        rad/s.
    volume : float
        Displacement Δ of ONE cylinder, m^3.
    centre_depth : float
        Depth s of the cylinder centres below the free surface, m.
    spacing : float
        Distance p between the cylinder centrelines, m.
    cm : float, default 2
        Inertia coefficient.
    water_depth, rho, g, amplitude
        m, kg/m^3, m/s^2, wave amplitude a (m).

    Returns
    -------
    numpy.ndarray
        Q_2, N (signed: sin(kp/2) changes sign for kp > 2 pi).
    """
    omega = np.atleast_1d(check_omega(omega))
    for name, v in (("volume", volume), ("centre_depth", centre_depth), ("spacing", spacing)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    if not cm >= 1:
        raise ValueError(f"cm must be >= 1, got {cm!r}")
    acc = np.array([abs(airy_waves_velocity(0.0, 0.0, -centre_depth, w, np.pi / 2, water_depth, g)[1]) * w
                    for w in omega])
    k = np.atleast_1d(wavenumber(omega, water_depth, g))
    return rho * cm * volume * acc * amplitude * np.sin(k * spacing / 2.0)
