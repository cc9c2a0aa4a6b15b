"""How the diffraction force of a twin-hull section divides between its two hulls.

The Haskind relation gives only the *total* diffraction force of a section,
but the centreline split force and splitting moment of a semi-submersible need
the force on each pontoon.  This module gives the four distributions the papers
discuss, per unit length of section and per unit wave amplitude, for any
heading in the strip approximation (the incident wave's transverse variation
``exp(i k y sin(beta))`` kept, its longitudinal derivative neglected, paper B
eq. A23):

``"even"``
    paper B assumption (a): half the Haskind total on each hull ("strip theory
    WITHOUT odd diffraction force");
``"integrand"``
    paper B assumption (b): the Haskind integrand restricted to each hull
    ("INCLUDING odd diffraction force"; B notes it is not theoretically
    justified, because Green's identity holds only over the whole contour);
``"opposed"``
    paper C's opposed motion potentials sigma_i (the two hulls moving in
    opposite directions): odd part ``D_i = (F_port - F_starboard) / 2`` from
    Green's second identity (C eqs. 13-20), ``F_port = F_D / 2 + D``;
``"one_pontoon"``
    paper B §A.5 (after Ogilvie): the radiation potential of the port hull
    moving alone, the starboard one fixed (B eq. A29), ``F_starboard = F_D - F_port``.

``"opposed"`` and ``"one_pontoon"`` are exact for the 2D problem (in beam seas
they equal the directly integrated diffraction pressure on each hull) and equal
to each other by linearity (``phi_port = (psi + sigma) / 2``).

Conventions: the project's (Capytaine's) axes, y to port, e^{-i omega t};
normals out of the body; ``wave_direction`` is the direction of propagation
(pi/2: beam seas from starboard travelling to port).  Forces are at the
section's station x = 0: strip theory multiplies them by ``exp(i k x cos(beta))``.
"""

import numpy as np

from ..constants import DEFAULTS
from ..waves import airy_waves_potential, airy_waves_velocity
from .bem import _cached_section, _check_positive, panel_gauss_points, radiation_and_diffraction_unchecked, solve_unchecked, rigid_body_normals
from .geometry import check_panelling

SPLITS = ("even", "integrand", "opposed", "one_pontoon")
HULLS = ("port", "starboard")

__all__ = ["SPLITS", "HULLS", "hull_sides", "incident_on_contour", "diffraction_split"]


def hull_sides(section):
    """Port (+1) / starboard (-1) sign of each body panel of a twin-hull panelled section.

    Parameters
    ----------
    section : seaload.sections.bem.PanelSection
        Exactly two hulls, one wholly at y > 0 (port) and one wholly at y < 0.

    Returns
    -------
    sign : numpy.ndarray, shape (n_body,)
        +1.0 on the port hull's panels, -1.0 on the starboard hull's.
    port : int
        Index of the port hull.
    """
    if len(section.hulls) != 2:
        raise ValueError(f"a split between two hulls needs a twin-hull section, got {len(section.hulls)} hull(s)")
    mid = section.midpoints[section.body]
    hid = section.hull_index[section.body]
    side = []
    for h in range(2):
        y = mid[hid == h, 0]
        if np.all(y > 0):
            side.append(1.0)
        elif np.all(y < 0):
            side.append(-1.0)
        else:
            raise ValueError(f"hull {h} straddles the centreline y = 0: port and starboard are undefined")
    if side[0] == side[1]:
        raise ValueError("both hulls lie on the same side of the centreline y = 0")
    return np.asarray(side)[hid], int(np.argmax(side))


def _check_heading(wave_direction):
    beta = float(wave_direction)
    if not np.isfinite(beta) or abs(beta) > 2 * np.pi:
        raise ValueError(f"wave_direction must be in radians, |beta| <= 2 pi, got {wave_direction!r} (degrees by mistake?)")
    return beta


def incident_on_contour(section, omega, wave_direction, *, g=DEFAULTS["g"], reference_point=(0.0, 0.0)):
    """Incident wave on the body panels of a section, in the strip approximation.

    Parameters
    ----------
    section : seaload.sections.bem.PanelSection
    omega : float
        rad/s.
    wave_direction : float
        Direction of propagation, rad (pi/2: beam seas towards +y).
    g : float, default 9.81
        m/s^2.
    reference_point : (float, float), default (0, 0)
        Roll reference point (y_r, z_r), m.

    Returns
    -------
    phi0_n : numpy.ndarray, shape (n_body, 3) complex
        ``int_panel phi_0 n_i dl`` for (Sway, Heave, Roll), m^3/s (roll m^4/s)
        per m of wave amplitude (six-point Gauss rule on each panel).
    dphi0_dn : numpy.ndarray, shape (n_body,) complex
        ``int_panel d phi_0 / dn dl``, m^2/s per m of amplitude, with the
        transverse and vertical velocity only (paper B eq. A23).
    """
    beta = _check_heading(wave_direction)
    d = section.water_depth
    nrm = section.normals[section.body]
    q, wl = panel_gauss_points(section)
    yr, zr = reference_point
    phi0 = airy_waves_potential(0.0, q[..., 0], q[..., 1], omega, beta, d, g)
    vel = airy_waves_velocity(0.0, q[..., 0], q[..., 1], omega, beta, d, g)
    dn = vel[..., 1] * nrm[:, 0:1] + vel[..., 2] * nrm[:, 1:2]
    n_i = np.stack([np.broadcast_to(nrm[:, 0:1], q.shape[:2]), np.broadcast_to(nrm[:, 1:2], q.shape[:2]),
                    (q[..., 0] - yr) * nrm[:, 1:2] - (q[..., 1] - zr) * nrm[:, 0:1]], axis=-1)
    return np.einsum("pq,pqi->pi", phi0 * wl, n_i), np.sum(dn * wl, axis=1)


def diffraction_split(section, omega, wave_direction=np.pi / 2, *, water_depth=np.inf, rho=DEFAULTS["rho"],
                      g=DEFAULTS["g"], reference_point=(0.0, 0.0), irregular_frequency_removal=True,
                      lid_panels=None):
    """Froude-Krylov and diffraction forces on each hull of a twin-hull section.

    Parameters
    ----------
    section : seaload.sections.Section or seaload.sections.bem.PanelSection
        Two hulls, one on each side of y = 0 (surface-piercing or submerged).
    omega : float
        Angular frequency, rad/s.
    wave_direction : float, default pi/2
        Direction of propagation, rad.
    water_depth : float, default inf
        m (ignored when a PanelSection is given).
    rho, g : float
        kg/m^3, m/s^2.
    reference_point : (float, float), default (0, 0)
        Roll reference point (y_r, z_r), m.
    irregular_frequency_removal : bool, default True
        Ohmatsu lid in each surface-piercing hull (the Haskind integrals are
        only as good as the radiation potentials).
    lid_panels : int, optional
        Lid panels per hull.

    Returns
    -------
    dict
        ``Froude_Krylov_force`` (2, 3) on (port, starboard) x (Sway, Heave, Roll), N/m (roll N m/m)
        per m of wave amplitude; ``diffraction_force`` (3,) the section's
        Haskind total (paper B eq. A22); ``odd_diffraction_force`` (3,) the odd
        part D = (F_port - F_starboard)/2 from the opposed motion potentials
        (paper C eq. 20); ``diffraction_force_per_hull`` (4, 2, 3) for the
        distributions of :data:`SPLITS`; ``direct_diffraction_force_per_hull``
        (2, 3) from the diffraction pressure, in beam seas only (None otherwise);
        ``radiation_potential``, ``opposed_potential`` (n_body, 3) per unit
        velocity, m^2/s per (m/s).

    Notes
    -----
    With normals out of the body and ``p = i omega rho phi``, the diffraction
    force of any potential ``chi`` with ``d chi/dn = n_i`` on the hulls it
    moves is ``i omega rho int chi d phi_0/dn dl`` (Green's second identity
    with ``d phi_D/dn = -d phi_0/dn``).  For the opposed potential
    (``d sigma_i/dn = +n_i`` on port, ``-n_i`` on starboard) this is
    ``F_port - F_starboard``, i.e. ``2 D_i``.
    """
    name, explicit = "section", True
    if not hasattr(section, "hulls") or not hasattr(section, "body"):
        name, explicit = section.name or name, not section.auto_panelled
        section = _cached_section(section.contours(), water_depth, irregular_frequency_removal, lid_panels)
    beta = _check_heading(wave_direction)
    sign, port = hull_sides(section)
    order = [port, 1 - port]  # rows: port, starboard
    nmodes = rigid_body_normals(section, reference_point)
    if explicit:  # a PanelSection, or a Section with n_panels or panel_size; after the input errors above
        check_panelling(section.hulls, _check_positive(omega, "omega (rad/s)"), section.water_depth,
                        g=_check_positive(g, "g (m/s^2)"), name=name)
    # rigid modes, opposed modes, port hull alone (paper B eq. A29)
    velocities = np.concatenate([nmodes, nmodes * sign[:, None], nmodes * (sign[:, None] > 0)], axis=1)
    sol = solve_unchecked(section, omega, velocities, g=g)
    psi, sigma, alone = sol.potential[:, :3], sol.potential[:, 3:6], sol.potential[:, 6:]
    phi0_n, dphi0_dn = incident_on_contour(section, omega, beta, g=g, reference_point=reference_point)
    hid = section.hull_index[section.body]
    onehot = (hid[None, :] == np.asarray(order)[:, None]).astype(float)  # (2, n_body)
    fk = -1j * omega * rho * onehot @ phi0_n
    iwr = 1j * omega * rho
    total = iwr * psi.T @ dphi0_dn
    odd = 0.5 * iwr * sigma.T @ dphi0_dn
    f_port = iwr * alone.T @ dphi0_dn
    splits = np.stack([
        np.stack([0.5 * total, 0.5 * total]),
        iwr * np.einsum("hp,pi,p->hi", onehot, psi, dphi0_dn),
        np.stack([0.5 * total + odd, 0.5 * total - odd]),
        np.stack([f_port, total - f_port]),
    ])
    direct = None
    if np.isclose(np.sin(beta), 1.0, rtol=0.0, atol=1e-12):
        r = radiation_and_diffraction_unchecked(section, omega, rho=rho, g=g, reference_point=reference_point)
        direct = r["diffraction_force_per_hull"][order]
    return {
        "splits": SPLITS,
        "hulls": HULLS,
        "Froude_Krylov_force": fk,
        "diffraction_force": total,
        "odd_diffraction_force": odd,
        "diffraction_force_per_hull": splits,
        "direct_diffraction_force_per_hull": direct,
        "radiation_potential": psi,
        "opposed_potential": sigma,
    }
