"""Sectional (2D, per unit length) coefficients of the distinct sections of a strip hull, any heading.

For each distinct section and frequency the 2D panel method
(:func:`seaload.sections.bem.radiation_and_diffraction`, with Ohmatsu's lid
when asked) gives the added mass and damping (Sway, Heave, Roll, per unit
length) and the radiation potentials phi_j on the contour.  The wave loads
for a heading beta then follow without a diffraction solve:

* Froude-Krylov, exact pressure integral over the contour C,
  ``f^FK_j = -i omega rho ∫_C phi_0 n_j dl``;
* diffraction by Haskind's relation with the 2D radiation potential
  (Salvesen, Tuck & Faltinsen 1970; Mathisen & Carlsen 1982, App. A,
  eqs. A22-A25), ``f^D_j = i omega rho ∫_C phi_j dphi_0/dn dl``,

with the incident potential at x = 0, ``phi_0 = -i g/omega f(z)
e^{i k y sin beta}`` and its transverse and vertical derivatives only (n_x = 0
on a strip).  The longitudinal factor ``e^{i k x cos beta}`` is applied by the
strip integration (:mod:`seaload.strip.theory`).

The approximation: the 2D radiation potential solves Laplace's equation in
the section plane, while the incident wave's cross-plane part satisfies
``(d_yy + d_zz) phi_0 = k^2 cos^2 beta phi_0``; Green's identity behind Haskind
is then exact in beam seas only, and in head seas the diffraction force is
that of a slender body (k B small).  In beam seas (beta = pi/2) the Haskind
force equals the directly computed 2D diffraction force.

Also computed: ``∫_S phi_0 (1, z - z_r, y - y_r) dA`` over the wetted section
area (the end faces and steps that carry the axial Froude-Krylov force), and
the paper-B split of the forces on each hull of a multi-hull section into
parts even and odd in y (eqs. A13-A14, A24-A25; see :func:`sectional_coefficients`).
"""

import logging

import numpy as np
import xarray as xr

from ..constants import DEFAULTS
from ..io import finalize_dataset
from ..sections import bem
from ..sections.bem import panel_gauss_points
from ..sections.geometry import check_panelling
from ..waves import airy_waves_potential, airy_waves_velocity, check_omega, check_water_depth, wavenumber
from .hull import StripHull
from .quadrature import gauss_order_for, section_area_points

LOG = logging.getLogger(__name__)

__all__ = ["DOFS_2D", "END_FACE_MOMENTS", "check_wave_direction", "section_moments", "sectional_coefficients"]

DOFS_2D = ("Sway", "Heave", "Roll")
#: Weights of the end-face integrals ∫_S phi_0 w dA: 1, (z - z_r), (y - y_r).
END_FACE_MOMENTS = ("area", "z", "y")


_FORCE_UNITS = "N/m or N m/m per m of wave amplitude (per unit length)"
_ATTRS = {
    "added_mass": {"long_name": "Sectional added mass", "units": "kg/m, kg or kg m (per unit length, by dof pair)"},
    "radiation_damping": {"long_name": "Sectional radiation damping",
                          "units": "kg/(m s), kg/s or kg m/s (per unit length, by dof pair)"},
    "beam_sea_diffraction_force": {"long_name": "Sectional diffraction force in beam seas, direct 2D solve",
                                   "units": _FORCE_UNITS},
    "hull_Froude_Krylov_force_even": {"long_name": "Sectional FK force on each hull, incident part even in y (G)",
                                      "units": _FORCE_UNITS},
    "hull_Froude_Krylov_force_odd": {"long_name": "Sectional FK force on each hull, incident part odd in y (H)",
                                     "units": _FORCE_UNITS},
    "hull_diffraction_force_even": {"long_name": "Sectional Haskind diffraction on each hull (integrand share), "
                                                 "incident part even in y (G)", "units": _FORCE_UNITS},
    "hull_diffraction_force_odd": {"long_name": "Sectional Haskind diffraction on each hull (integrand share), "
                                                "incident part odd in y (H)", "units": _FORCE_UNITS},
    "hull_diffraction_force": {"long_name": "Sectional diffraction force on each hull, Haskind with its own "
                                            "radiation potentials (Ogilvie)", "units": _FORCE_UNITS},
    "hull_added_mass": {"long_name": "Sectional added mass of each hull for the rigid motion of the whole section",
                        "units": "kg/m, kg, kg m"},
    "hull_radiation_damping": {"long_name": "Sectional radiation damping of each hull for the rigid motion of the "
                                            "whole section", "units": "kg/(m s), kg/s, kg m/s"},
    "hull_end_face_integral_even": {"long_name": "∫ phi_0 (1, z - z_r, y - y_r) dA over each hull, even part",
                                    "units": "m^4/s, m^5/s"},
    "hull_end_face_integral_odd": {"long_name": "∫ phi_0 (1, z - z_r, y - y_r) dA over each hull, odd part",
                                   "units": "m^4/s, m^5/s"},
}


def check_wave_direction(wave_direction):
    """Headings as a 1-D float array, rad; ValueError if not finite, repeated or beyond 2 pi (degrees given?)."""
    beta = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    if beta.ndim != 1 or beta.size == 0 or not np.all(np.isfinite(beta)):
        raise ValueError(f"wave_direction must be finite angles in rad, got {wave_direction!r}")
    if np.any(np.abs(beta) > 2 * np.pi + 1e-12):
        raise ValueError(f"wave_direction {beta.tolist()} has |beta| > 2 pi: radians expected, not degrees")
    if len(np.unique(beta)) != beta.size:
        raise ValueError("wave_direction has repeated values")
    return beta


def check_omega_1d(omega):
    """Angular frequencies as a 1-D array of distinct values > 0, rad/s."""
    omega = np.atleast_1d(check_omega(omega))
    if omega.ndim != 1 or len(np.unique(omega)) != omega.size:
        raise ValueError("omega must be a scalar or a 1-D array of distinct angular frequencies (rad/s)")
    return omega


def _generalised_normals(q, nrm, yr, zr):
    """(n_y, n_z, (y - y_r) n_z - (z - z_r) n_y) at the Gauss points q (nb, nq, 2): (nb, nq, 3)."""
    ny = np.broadcast_to(nrm[:, None, 0], q.shape[:2])
    nz = np.broadcast_to(nrm[:, None, 1], q.shape[:2])
    return np.stack([ny, nz, (q[..., 0] - yr) * nz - (q[..., 1] - zr) * ny], axis=-1)


def _incident(q, omega, beta, depth, g, mirror=False):
    """Incident potential and velocity (v, w) at points q (..., 2) at x = 0; ``mirror`` evaluates at (-y, z)."""
    y = -q[..., 0] if mirror else q[..., 0]
    phi = airy_waves_potential(0.0, y, q[..., 1], omega, beta, depth, g)
    vel = airy_waves_velocity(0.0, y, q[..., 1], omega, beta, depth, g)[..., 1:]
    if mirror:
        vel = vel * np.array([-1.0, 1.0])  # d/dy of phi(-y) = -v(-y)
    return phi, vel


def _section_loads(phi0, vel0, nq, wl, nrm, phi_r, onehot, omega, rho):
    """Per-hull FK and Haskind diffraction forces (n_hulls, 3) of one incident field on the contour."""
    dphi0_dn = vel0[..., 0] * nrm[:, None, 0] + vel0[..., 1] * nrm[:, None, 1]
    fk = -1j * omega * rho * np.einsum("hp,pqi,pq->hi", onehot, nq * wl[..., None], phi0)
    dif = 1j * omega * rho * np.einsum("hp,pi,p->hi", onehot, phi_r, np.sum(dphi0_dn * wl, axis=1))
    return fk, dif


def _one_section(section, omega, beta, depth, rho, g, yr, zr, removal, k_max):
    """All sectional quantities of one section over (omega, beta)."""
    ps = bem.PanelSection(section.contours(np.max(omega), depth), depth, irregular_frequency_removal=removal)
    if not section.auto_panelled:  # warn once per section here; the per-frequency solves below skip the check
        check_panelling(ps.hulls, float(np.max(omega)), depth, g=g, name=section.name or "section", stacklevel=3)
    q, wl = panel_gauss_points(ps)
    body = ps.body
    nrm = ps.normals[body]
    nq = _generalised_normals(q, nrm, yr, zr)
    hid = ps.hull_index[body]
    nh = section.n_hulls
    onehot = (hid[None, :] == np.arange(nh)[:, None]).astype(float)
    apts, aw, ahull = section_area_points(section, gauss_order_for(section, k_max))
    a_onehot = (ahull[None, :] == np.arange(nh)[:, None]).astype(float)
    moments = np.stack([np.ones(len(aw)), apts[:, 1] - zr, apts[:, 0] - yr], axis=-1) * aw[:, None]

    nw, nb = len(omega), len(beta)
    out = {
        "added_mass": np.zeros((nw, 3, 3)), "radiation_damping": np.zeros((nw, 3, 3)),
        "beam_sea_diffraction_force": np.zeros((nw, 3), complex),
        "hull_added_mass": np.zeros((nw, nh, 3, 3)), "hull_radiation_damping": np.zeros((nw, nh, 3, 3)),
    }
    for name in ("hull_Froude_Krylov_force", "hull_diffraction_force"):
        for part in ("_even", "_odd"):
            out[name + part] = np.zeros((nw, nb, nh, 3), complex)
    out["hull_end_face_integral_even"] = np.zeros((nw, nb, nh, 3), complex)
    out["hull_end_face_integral_odd"] = np.zeros((nw, nb, nh, 3), complex)
    out["hull_diffraction_force"] = np.zeros((nw, nb, nh, 3), complex)
    # per-hull radiation: the rigid-body normal velocity on hull h only (Ogilvie; paper B eqs. A29-A34)
    per_hull_velocity = (bem.rigid_body_normals(ps, (yr, zr))[:, None, :] * onehot.T[:, :, None]).reshape(len(hid), -1)
    for i, w in enumerate(omega):
        r = bem.radiation_and_diffraction_unchecked(ps, w, rho=rho, g=g, reference_point=(yr, zr))
        out["added_mass"][i] = r["added_mass"]
        out["radiation_damping"][i] = r["radiation_damping"]
        out["beam_sea_diffraction_force"][i] = r["diffraction_force"]
        out["hull_added_mass"][i] = r["added_mass_per_hull"]
        out["hull_radiation_damping"][i] = r["radiation_damping_per_hull"]
        phi_r = r["radiation_potential"]
        phi_h = phi_r[:, None, :] if nh == 1 else bem.solve_unchecked(ps, w, per_hull_velocity, g=g).potential.reshape(-1, nh, 3)
        for j, b in enumerate(beta):
            p, v = _incident(q, w, b, depth, g)
            pm, vm = _incident(q, w, b, depth, g, mirror=True)
            ap, _ = _incident(apts, w, b, depth, g)
            apm, _ = _incident(apts, w, b, depth, g, mirror=True)
            for part, s in (("_even", 1.0), ("_odd", -1.0)):
                fk, dif = _section_loads(0.5 * (p + s * pm), 0.5 * (v + s * vm), nq, wl, nrm, phi_r, onehot, w, rho)
                out["hull_Froude_Krylov_force" + part][i, j] = fk
                out["hull_diffraction_force" + part][i, j] = dif
                out["hull_end_face_integral" + part][i, j] = a_onehot @ (0.5 * (ap + s * apm)[:, None] * moments)
            dphi0_dn = np.sum((v[..., 0] * nrm[:, None, 0] + v[..., 1] * nrm[:, None, 1]) * wl, axis=1)
            out["hull_diffraction_force"][i, j] = 1j * w * rho * np.einsum("phi,p->hi", phi_h, dphi0_dn)
    return out


def section_moments(section):
    """Wetted-area moments ∫(1, y, z, y^2, y z, z^2) dA (m^2 to m^4) and waterline moments ∫(1, y, y^2) dy."""
    pts, w, _ = section_area_points(section)
    y, z = pts[:, 0], pts[:, 1]
    area_moments = np.array([np.sum(w * f) for f in (np.ones_like(y), y, z, y * y, y * z, z * z)])
    wl = [h.waterline for h in section.hulls if h.waterline is not None]
    breadth = sum(b - a for a, b in wl)
    first = sum((b * b - a * a) / 2 for a, b in wl)
    second = sum((b**3 - a**3) / 3 for a, b in wl)
    return area_moments, np.array([breadth, first, second])


def sectional_coefficients(hull, omega, wave_direction, *, water_depth=np.inf, rho=DEFAULTS["rho"], g=DEFAULTS["g"],
                           reference_point=(0.0, 0.0, 0.0), irregular_frequency_removal=True):
    """Per-unit-length 2D coefficients and wave loads of every distinct section of a strip hull.

    Parameters
    ----------
    hull : StripHull
    omega : float or array_like
        rad/s, > 0, distinct.
    wave_direction : float or array_like
        Directions of propagation beta, rad (|beta| <= 2 pi).
    water_depth : float
        m, deeper than the hull's draft (``np.inf``: deep water).
    rho, g : float
        kg/m^3, m/s^2.
    reference_point : (x, y, z)
        Rotation centre, m; the 2D roll moment is about (y, z).
    irregular_frequency_removal : bool, default True
        Ohmatsu lid in the 2D panel method.

    Returns
    -------
    xarray.Dataset
        On dims ``section`` (the distinct sections, in the order of
        ``hull.sections``), ``omega``, ``wave_direction``, ``hull``,
        ``influenced_dof``/``radiating_dof`` = Sway, Heave, Roll, per unit
        length (N/m per m of wave amplitude, kg/m, ...):

        * ``added_mass``, ``radiation_damping`` (section, omega, influenced_dof, radiating_dof);
        * ``hull_Froude_Krylov_force_even``/``_odd`` and
          ``hull_diffraction_force_even``/``_odd`` (section, omega,
          wave_direction, hull, influenced_dof): the force on each hull from
          the part of the incident wave even (cos k y sin beta) or odd
          (i sin k y sin beta) in y -- paper B's G and H (eqs. A13-A14,
          A24-A25); the diffraction part is the hull's share of the Haskind
          integrand of the whole section (paper B's assumption (b), "including
          odd diffraction force", not exact for one hull); their sum over the
          parts and the hulls is the section's force.  ``_even`` is paper B's
          G, ``_odd`` its H: summed over mirror-image hulls, G survives for
          Surge, Heave, Pitch and H for Sway, Roll, Yaw, the other cancels
          (the "odd diffraction force" of paper B, Figs. 13-15);
        * ``hull_diffraction_force`` (section, omega, wave_direction, hull,
          influenced_dof): the diffraction force on each hull by Haskind's
          relation with the radiation potential of that hull moving alone,
          the others fixed (Ogilvie 1971; paper B eqs. A29-A34, the idea of
          paper C's opposed-motion potentials): exact in beam seas (it then
          equals the direct per-hull pressure integral), the same strip
          approximation as the whole section's in oblique seas;
        * ``hull_end_face_integral_even``/``_odd`` (..., hull, end_face_moment):
          ``∫_S phi_0 (1, z - z_r, y - y_r) dA`` over each hull's wetted area
          (m^4/s, m^5/s), at x = 0;
        * ``hull_added_mass``, ``hull_radiation_damping`` (section, omega,
          hull, influenced_dof, radiating_dof): the radiation force on each
          hull for the rigid motion of the whole section (their sum over the
          hulls is ``added_mass``, ``radiation_damping``);
        * ``beam_sea_diffraction_force`` (section, omega, influenced_dof): the
          direct 2D diffraction force in beam seas (a check of Haskind's);
        * geometry: ``area_moments`` (section, area_moment) ∫(1, y, z, y^2,
          yz, z^2) dA and ``waterline_moments`` (section, waterline_moment)
          ∫(1, y, y^2) dy over the waterlines;
        * the strips: ``x_start``, ``x_end``, ``section_index`` on ``strip``.

        Coordinates ``rho``, ``g``, ``water_depth``, ``wavenumber``;
        ``attrs["rotation_center"]``.

    Warns
    -----
    seaload.resolution.ResolutionWarning
        A section with an explicit ``n_panels`` or ``panel_size`` panelled too
        coarsely for its geometry, the depth or the highest omega
        (:func:`seaload.sections.geometry.check_panelling`).
    """
    if not isinstance(hull, StripHull):
        raise ValueError(f"hull must be a StripHull (see seaload.strip.prismatic), got {type(hull).__name__}")
    omega = check_omega_1d(omega)
    beta = check_wave_direction(wave_direction)
    depth = float(check_water_depth(water_depth))
    if depth <= hull.draft:
        raise ValueError(f"water_depth {depth} m is not deeper than the hull's draft {hull.draft} m")
    rp = np.asarray(reference_point, dtype=float)
    if rp.shape != (3,) or not np.all(np.isfinite(rp)):
        raise ValueError(f"reference_point must be (x, y, z) in m, got {reference_point!r}")
    nh = hull.n_hulls
    if nh is None:
        raise ValueError("every section of the hull must have the same number of hulls (split the hull otherwise)")
    k = wavenumber(omega, depth, g)
    per_section = []
    for s in hull.sections:
        LOG.debug("strip theory: solving section %r (%d hulls) at %d frequencies", s.name, s.n_hulls, len(omega))
        per_section.append(_one_section(s, omega, beta, depth, rho, g, rp[1], rp[2], irregular_frequency_removal,
                                        float(k.max())))
    geom = [section_moments(s) for s in hull.sections]
    dims = {
        "added_mass": ("section", "omega", "influenced_dof", "radiating_dof"),
        "radiation_damping": ("section", "omega", "influenced_dof", "radiating_dof"),
        "beam_sea_diffraction_force": ("section", "omega", "influenced_dof"),
    }
    dims["hull_diffraction_force"] = ("section", "omega", "wave_direction", "hull", "influenced_dof")
    dims["hull_added_mass"] = ("section", "omega", "hull", "influenced_dof", "radiating_dof")
    dims["hull_radiation_damping"] = ("section", "omega", "hull", "influenced_dof", "radiating_dof")
    for name in per_section[0]:
        if name.startswith("hull_") and name not in dims:
            last = "end_face_moment" if "end_face" in name else "influenced_dof"
            dims[name] = ("section", "omega", "wave_direction", "hull", last)
    data = {name: (d, np.stack([p[name] for p in per_section]), _ATTRS.get(name, {})) for name, d in dims.items()}
    data["area_moments"] = (("section", "area_moment"), np.stack([g_[0] for g_ in geom]),
                            {"long_name": "Wetted-area moments ∫(1, y, z, y^2, yz, z^2) dA", "units": "m^2 to m^4"})
    data["waterline_moments"] = (("section", "waterline_moment"), np.stack([g_[1] for g_ in geom]),
                                 {"long_name": "Waterline moments ∫(1, y, y^2) dy", "units": "m to m^3"})
    data["x_start"] = ("strip", hull.x_start, {"long_name": "Strip start", "units": "m"})
    data["x_end"] = ("strip", hull.x_end, {"long_name": "Strip end", "units": "m"})
    data["section_index"] = ("strip", hull.section_index, {"long_name": "Distinct section of each strip", "units": "1"})
    ds = xr.Dataset(
        data,
        coords={
            "section": np.arange(len(hull.sections)),
            "section_name": ("section", [s.name or f"section {i}" for i, s in enumerate(hull.sections)]),
            "omega": omega, "wave_direction": beta, "hull": np.arange(nh),
            "influenced_dof": list(DOFS_2D), "radiating_dof": list(DOFS_2D),
            "end_face_moment": list(END_FACE_MOMENTS),
            "area_moment": ["1", "y", "z", "yy", "yz", "zz"], "waterline_moment": ["1", "y", "yy"],
            "wavenumber": ("omega", k), "rho": rho, "g": g, "water_depth": depth,
        },
        attrs={"per_unit_length": 1, "rotation_center": str(rp.tolist()),
               "irregular_frequency_removal": int(bool(irregular_frequency_removal))},
    )
    return finalize_dataset(ds, method="strip theory, sectional 2D coefficients")
