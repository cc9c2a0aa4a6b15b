"""Zero-speed strip theory: 6-dof coefficients and wave loads of a slender hull from its 2D sections.

Method (Salvesen, Tuck & Faltinsen 1970 at zero speed; Mathisen & Carlsen
1982, App. A; Kokkinowrachos & Bardis 1983, "Grim's formulation" with
DIFRAC-K sections).  On a strip the hull normal has n_x = 0, so with
xi = x - x_r the 3D generalised normals are those of the section,
n_2, n_3, n_4, and n_5 = -xi n_3, n_6 = xi n_2.  Written with the 6 x 3 map
``T(xi) = T_0 + xi T_1`` (Sway, Heave, Roll rows of T_0 the identity; Pitch
row of T_1 = -Heave, Yaw row = +Sway):

* added mass and damping ``A = Σ_strips ∫ T(xi) a(x) T(xi)^T dx`` (a the
  2D 3 x 3 matrix per unit length, the moments ∫1, ∫xi, ∫xi^2 exact on each
  prismatic strip);
* exciting forces ``F = Σ ∫ T(xi) f(beta) e^{i k x cos beta} dx`` with the
  sectional Froude-Krylov and Haskind diffraction forces f of
  :mod:`seaload.strip.sectional` (transverse wavenumber k sin beta on the
  section, the longitudinal phase integrated exactly on each strip);
* surge, which 2D strips lack: the Froude-Krylov pressure on every end face
  and step, ``-i omega rho Σ_strips [∫_S phi_0 n dA]_{x_start}^{x_end}``
  (interior faces of touching strips cancel, so only the exposed area of a
  step counts), with its pitch and yaw moments (surge-pitch coupling kept); an
  axial added mass ``rho C_a ∫_V t t^T dV``, t = (1, 0, 0, 0, z - z_r,
  -(y - y_r)), the axial motion of each volume element, and no wave damping
  (a slender body radiates little in surge); the axial diffraction force is
  C_a times the end-face Froude-Krylov force (G. I. Taylor's long-wave
  result F = rho (1 + C_a) V du/dt for a body in a pressure gradient).  C_a
  is Lamb's (1932, §373) longitudinal coefficient of the prolate spheroid of
  the hull's length and the double-body section area (see
  :func:`axial_added_mass_coefficient`), or the caller's value.
"""

import json
import logging

import numpy as np
import xarray as xr
from scipy.special import spherical_jn

from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..io import finalize_dataset
from ..motions import MassDistribution, MassModel, hydrostatic_stiffness, inertia_matrix
from .hull import StripHull
from .sectional import sectional_coefficients

LOG = logging.getLogger(__name__)

__all__ = ["strip_theory", "strip_integration", "axial_added_mass_coefficient", "lamb_longitudinal_coefficient",
           "phase_integrals", "STRIP_MAP"]

#: T_0 and T_1 (6 x 3): the 3D generalised normals n = (T_0 + (x - x_r) T_1) (n_2, n_3, n_4) of a strip.
STRIP_MAP = (np.zeros((6, 3)), np.zeros((6, 3)))
STRIP_MAP[0][1, 0] = STRIP_MAP[0][2, 1] = STRIP_MAP[0][3, 2] = 1.0
STRIP_MAP[1][4, 1] = -1.0
STRIP_MAP[1][5, 0] = 1.0

#: U (6 x 3): end-face generalised normal per unit n_x, acting on ∫ phi_0 (1, z - z_r, y - y_r) dA.
END_FACE_MAP = np.zeros((6, 3))
END_FACE_MAP[0, 0] = 1.0  # n_1 = n_x
END_FACE_MAP[4, 1] = 1.0  # n_5 = (z - z_r) n_x - xi n_z, n_z = 0 on an end face
END_FACE_MAP[5, 2] = -1.0  # n_6 = xi n_y - (y - y_r) n_x


def lamb_longitudinal_coefficient(aspect_ratio):
    """Axial added-mass coefficient k_1 of a prolate spheroid of semi-axes a >= b (Lamb 1932, §373).

    ``k_1 = alpha_0 / (2 - alpha_0)``, ``alpha_0 = 2 (1 - e^2)/e^3 (artanh e - e)``,
    ``e = sqrt(1 - (b/a)^2)``; 0.5 for a sphere (aspect ratio a/b = 1), about
    0.045 at a/b = 6, -> 0 for a slender body.  ``aspect_ratio`` < 1 (oblate)
    is clamped to the sphere.
    """
    r = float(aspect_ratio)
    if not (np.isfinite(r) and r > 0):
        raise ValueError(f"aspect ratio must be > 0, got {aspect_ratio!r}")
    if r <= 1.0 + 1e-6:
        return 0.5
    e = np.sqrt(1.0 - 1.0 / r**2)
    alpha0 = 2 * (1 - e * e) / e**3 * (np.arctanh(e) - e)
    return float(alpha0 / (2 - alpha0))


def axial_added_mass_coefficient(hull):
    """C_a of :func:`lamb_longitudinal_coefficient` for the equivalent spheroid of a strip hull.

    Semi-axes a = L/2 and b = sqrt(S'/pi) with S' the largest per-hull
    section area, doubled for surface-piercing hulls (the double body mirrored
    in z = 0, the high-frequency image).  A Morison-type estimate: the 3D
    surge added mass of a barge is frequency dependent and depends on the end
    shape; strip theory has nothing better (paper A's hybrid method exists
    for this reason).
    """
    best = 0.0
    for s in hull.strips:
        sec = s.section
        factor = 2.0 if any(sec.surface_piercing) else 1.0
        best = max(best, factor * sec.area / sec.n_hulls)
    if best <= 0:
        raise ValueError("the hull displaces no volume")
    return lamb_longitudinal_coefficient(0.5 * hull.length / np.sqrt(best / np.pi))


_default_axial_coefficient = axial_added_mass_coefficient


def phase_integrals(kappa, x_start, x_end, x_ref):
    """P_0 = ∫ e^{i kappa x} dx and P_1 = ∫ (x - x_ref) e^{i kappa x} dx over each strip (exact).

    Parameters
    ----------
    kappa : array_like
        k cos beta, rad/m (any shape ``s``).
    x_start, x_end : array_like (n,)
        Strip ends, m.
    x_ref : float
        m.

    Returns
    -------
    P0, P1 : complex arrays ``s + (n,)``, m and m^2.
    """
    kap = np.asarray(kappa, float)[..., None]
    a, b = np.asarray(x_start, float), np.asarray(x_end, float)
    h, m = 0.5 * (b - a), 0.5 * (a + b)
    u = kap * h
    e = np.exp(1j * kap * m)
    j0, j1 = spherical_jn(0, u), spherical_jn(1, u)
    p0 = e * 2 * h * j0
    p1 = e * ((m - x_ref) * 2 * h * j0 + 2j * h * h * j1)
    return p0, p1


def _axial_matrix(area_moments, y_r, z_r):
    """∫_S t t^T dA (6 x 6, per unit length) with t = (1, 0, 0, 0, z - z_r, -(y - y_r)) from the area moments."""
    s1, sy, sz, syy, syz, szz = area_moments
    ey, ez = sy - y_r * s1, sz - z_r * s1
    eyy = syy - 2 * y_r * sy + y_r**2 * s1
    ezz = szz - 2 * z_r * sz + z_r**2 * s1
    eyz = syz - y_r * sz - z_r * sy + y_r * z_r * s1
    m = np.zeros((6, 6))
    idx = [0, 4, 5]
    sub = np.array([[s1, ez, -ey], [ez, ezz, -eyz], [-ey, -eyz, eyy]])
    m[np.ix_(idx, idx)] = sub
    return m


def strip_integration(sectional, x_start, x_end, section_index, *, axial_coefficient=0.0, end_faces=True):
    """Strip-integrate sectional coefficients over strips [x_start, x_end] (6 dofs, about the rotation centre).

    Parameters
    ----------
    sectional : xarray.Dataset
        From :func:`seaload.strip.sectional_coefficients`.
    x_start, x_end : array_like (n,)
        Strip ends, m (may be parts of the hull's strips: the loads integrate
        the part on one side of a cut).
    section_index : array_like (n,) int
        Distinct section of each strip (``sectional.section``).
    axial_coefficient : float
        C_a of the axial added mass and diffraction.
    end_faces : bool
        Include the Froude-Krylov force of both end faces of every strip.

    Returns
    -------
    dict of numpy arrays
        ``added_mass``, ``radiation_damping`` (omega, 6, 6);
        ``hull_Froude_Krylov_force_even``/``_odd``, ``hull_diffraction_force_even``/``_odd``
        and ``hull_diffraction_force`` (Ogilvie's per-hull split)
        (omega, wave_direction, hull, 6) per unit wave amplitude;
        ``end_face_Froude_Krylov_force`` (omega, wave_direction, hull, 6), the
        end-face part (already in the FK sums), even + odd.
    """
    a = np.asarray(x_start, float)
    b = np.asarray(x_end, float)
    idx = np.asarray(section_index, int)
    rc = np.asarray(_rotation_center(sectional))
    xr_, yr, zr = rc
    omega = sectional.omega.values
    beta = sectional.wave_direction.values
    k = sectional.wavenumber.values
    rho = float(sectional.rho)
    t0, t1 = STRIP_MAP
    length = b - a
    xim = 0.5 * (a + b) - xr_
    mom = np.stack([length, length * xim, length * (xim**2 + length**2 / 12)])  # (3, n)
    nw, nb, nh = len(omega), len(beta), sectional.sizes["hull"]
    out = {}
    for name in ("added_mass", "radiation_damping"):
        c = sectional[name].transpose("section", "omega", "influenced_dof", "radiating_dof").values[idx]  # (n, w, 3, 3)
        out[name] = (np.einsum("s,swij,ai,bj->wab", mom[0], c, t0, t0)
                     + np.einsum("s,swij,ai,bj->wab", mom[1], c, t0, t1)
                     + np.einsum("s,swij,ai,bj->wab", mom[1], c, t1, t0)
                     + np.einsum("s,swij,ai,bj->wab", mom[2], c, t1, t1))
    area_moments = sectional["area_moments"].values[idx]  # (n, 6)
    axial = np.einsum("s,sij->ij", length, np.stack([_axial_matrix(m, yr, zr) for m in area_moments]))
    out["added_mass"] = out["added_mass"] + rho * axial_coefficient * axial[None]
    kappa = k[:, None] * np.cos(beta)[None, :]  # (w, b)
    p0, p1 = phase_integrals(kappa, a, b, xr_)  # (w, b, n)
    delta = np.exp(1j * kappa[..., None] * b) - np.exp(1j * kappa[..., None] * a)  # (w, b, n)
    iw = -1j * omega[:, None, None, None] * rho
    dims = ("section", "omega", "wave_direction", "hull", "influenced_dof")

    def integrated(name):
        f = sectional[name].transpose(*dims).values[idx]  # (n, w, b, h, 3)
        return np.einsum("wbs,swbhi,ai->wbha", p0, f, t0) + np.einsum("wbs,swbhi,ai->wbha", p1, f, t1)

    end_total = np.zeros((nw, nb, nh, 6), complex)
    axial_diffraction = np.zeros((nw, nb, nh, 6), complex)
    for part in ("_even", "_odd"):
        for name in ("hull_Froude_Krylov_force", "hull_diffraction_force"):
            out[name + part] = integrated(name + part)
        e = sectional["hull_end_face_integral" + part].transpose(
            "section", "omega", "wave_direction", "hull", "end_face_moment").values[idx]  # (n, w, b, h, 3)
        end = (iw * np.einsum("wbs,swbhm->wbhm", delta, e)) @ END_FACE_MAP.T  # (w, b, h, 6)
        if end_faces:
            out["hull_Froude_Krylov_force" + part] = out["hull_Froude_Krylov_force" + part] + end
            end_total = end_total + end
        # axial (Morison) diffraction: C_a times the Froude-Krylov force on the end faces of every strip
        out["hull_diffraction_force" + part] = out["hull_diffraction_force" + part] + axial_coefficient * end
        axial_diffraction = axial_diffraction + axial_coefficient * end
    # per-hull diffraction with each hull's own radiation potentials (Ogilvie), plus its axial part
    out["hull_diffraction_force"] = integrated("hull_diffraction_force") + axial_diffraction
    out["end_face_Froude_Krylov_force"] = end_total
    return out


def _rotation_center(ds):
    return json.loads(ds.attrs["rotation_center"])


def _check_mass(mass):
    """(MassModel, inertia matrix DataArray about a point -> callable) from a MassModel or MassDistribution."""
    if mass is None or isinstance(mass, MassModel):
        return mass, None
    if isinstance(mass, MassDistribution):
        return mass.mass_model(), mass
    raise ValueError("mass must be a seaload.motions.MassModel or seaload.motions.MassDistribution, "
                     f"got {type(mass).__name__}")


def _hydrostatics(hull, model, rotation_center, rho, g):
    area, centre, inertia = hull.waterplane()
    return hydrostatic_stiffness(waterplane_area=area, waterplane_center=centre, waterplane_inertia=inertia,
                                 displaced_volume=hull.displaced_volume, center_of_buoyancy=hull.center_of_buoyancy,
                                 mass=model.mass, center_of_gravity=model.center_of_gravity,
                                 rotation_center=rotation_center, rho=rho, g=g)


def _repanelled(hull, n_panels):
    if n_panels is None:
        return hull
    if int(n_panels) != n_panels or n_panels < 2:
        raise ValueError(f"n_panels must be an integer >= 2, got {n_panels!r}")
    from .hull import Strip

    cache = {}
    strips = []
    for s in hull.strips:
        key = id(s.section)
        if key not in cache:
            cache[key] = s.section.with_resolution(n_panels=int(n_panels))
        strips.append(Strip(s.x_start, s.x_end, cache[key], s.submerged))
    return StripHull(strips, name=hull.name)


def strip_theory(hull, omega, wave_direction=0.0, *, water_depth=np.inf, rho=DEFAULTS["rho"], g=DEFAULTS["g"],
                 reference_point=(0.0, 0.0, 0.0), n_panels=None, irregular_frequency_removal=True, mass=None,
                 axial_added_mass_coefficient=None, return_sectional=False):
    """Zero-speed strip theory: added mass, damping and exciting forces of a strip hull (6 dofs).

    Parameters
    ----------
    hull : StripHull
        Stations along x (:func:`seaload.strip.prismatic` for a constant section).
    omega : float or array_like
        Angular frequencies, rad/s.
    wave_direction : float or array_like, default 0
        Directions of propagation beta, rad (0: waves travelling towards +x,
        pi: head seas on a bow at +x; |beta| <= 2 pi).
    water_depth : float, default ``np.inf``
        m.
    rho, g : float
        kg/m^3 and m/s^2.
    reference_point : (x, y, z), default (0, 0, 0)
        Rotation centre of the dofs, m.
    n_panels : int, optional
        Re-panel every section with this many panels per hull (default: the
        sections' own panelling).
    irregular_frequency_removal : bool, default True
        Lid in the 2D panel method.
    mass : MassModel or MassDistribution, optional
        Adds ``inertia_matrix`` and ``hydrostatic_stiffness`` (buoyancy +
        gravity, :func:`seaload.motions.hydrostatic_stiffness`) about
        ``reference_point``, so that :func:`seaload.motions.rao` applies.
    axial_added_mass_coefficient : float, optional
        C_a of the axial (surge) added mass rho C_a V and diffraction force;
        default :func:`axial_added_mass_coefficient` (Lamb's spheroid).
    return_sectional : bool, default False
        Also return the sectional dataset (:func:`seaload.strip.sectional_coefficients`),
        which :mod:`seaload.loads.strip` integrates over part of the hull.

    Returns
    -------
    xarray.Dataset
        Capytaine's layout and names, dofs Surge..Yaw: ``added_mass``,
        ``radiation_damping`` (omega, influenced_dof, radiating_dof);
        ``Froude_Krylov_force``, ``diffraction_force``, ``excitation_force``
        (omega, wave_direction, influenced_dof) per unit wave amplitude; for
        multi-hull sections the per-hull forces (omega, wave_direction, hull,
        influenced_dof): ``hull_Froude_Krylov_force`` (exact pressure
        integral), ``hull_diffraction_force`` (Haskind with the radiation
        potentials of each hull moving alone, Ogilvie; paper B eqs. A29-A34:
        exact in beam seas) and paper B's split by the parity in y of the
        incident wave, ``hull_Froude_Krylov_force_even``/``_odd``,
        ``hull_diffraction_force_even``/``_odd`` (G and H of eqs. A13-A14,
        A24-A25; the diffraction part is the hull's share of the whole
        section's Haskind integrand, assumption (b); on mirror-image hulls the
        even part survives the sum over hulls for Surge, Heave, Pitch and the
        odd part for Sway, Roll, Yaw: keeping only the surviving part is
        paper B's "strip theory WITHOUT odd diffraction force"); with
        ``mass``: ``inertia_matrix``, ``hydrostatic_stiffness``.  Coordinates
        ``rho``, ``g``, ``water_depth``, ``wavenumber``, ``wavelength``,
        ``period``; ``attrs["rotation_center"]``, ``attrs["axial_added_mass_coefficient"]``.
        With ``return_sectional``: ``(dataset, sectional)``.

    Raises
    ------
    ValueError
        Not a StripHull, bad frequencies, headings beyond 2 pi (degrees),
        depth not below the keel, a bad mass.

    Notes
    -----
    Sectional coefficients are computed once per distinct section (the
    hull's :func:`~seaload.strip.hull.section_key`), so a prismatic hull costs
    one 2D solve per frequency.  Heave and pitch are uncoupled from the
    horizontal dofs for a section symmetric in y.  See the module docstring
    for the formulas and the Haskind approximation in oblique seas
    (:mod:`seaload.strip.sectional`).
    """
    if not isinstance(hull, StripHull):
        raise ValueError(f"hull must be a StripHull (see seaload.strip.prismatic), got {type(hull).__name__}")
    model, distribution = _check_mass(mass)
    hull = _repanelled(hull, n_panels)
    ca = axial_added_mass_coefficient
    if ca is None:
        ca = _default_axial_coefficient(hull)
    if not (np.isfinite(ca) and ca >= 0):
        raise ValueError(f"axial_added_mass_coefficient must be >= 0, got {ca!r}")
    sectional = sectional_coefficients(hull, omega, wave_direction, water_depth=water_depth, rho=rho, g=g,
                                       reference_point=reference_point,
                                       irregular_frequency_removal=irregular_frequency_removal)
    r = strip_integration(sectional, hull.x_start, hull.x_end, hull.section_index, axial_coefficient=ca)
    ds = assemble_dataset(sectional, r)
    rp = np.asarray(reference_point, float)
    if model is not None:
        ds["hydrostatic_stiffness"] = _hydrostatics(hull, model, rp, rho, g)
        im = distribution.inertia_matrix(rp) if distribution is not None else inertia_matrix(model, rp)
        ds["inertia_matrix"] = im
    ds.attrs.update(axial_added_mass_coefficient=float(ca), hull=hull.name, n_strips=hull.n_strips,
                    n_distinct_sections=len(hull.sections),
                    irregular_frequency_removal=int(bool(irregular_frequency_removal)))
    parameters = {"hull": hull.name, "strips": [[s.x_start, s.x_end] for s in hull.strips],
                  "sections": [[h.outline for h in s.hulls] for s in hull.sections],
                  "n_panels": [s.n_panels for s in hull.sections], "water_depth": float(water_depth), "rho": rho,
                  "g": g, "reference_point": rp.tolist(), "axial_added_mass_coefficient": float(ca),
                  "irregular_frequency_removal": bool(irregular_frequency_removal)}
    ds = finalize_dataset(ds, parameters=parameters, method="zero-speed strip theory")
    sectional.attrs["axial_added_mass_coefficient"] = float(ca)
    return (ds, sectional) if return_sectional else ds


def assemble_dataset(sectional, integrated):
    """The 6-dof dataset (Capytaine's layout) of the arrays of :func:`strip_integration`."""
    dofs = list(RIGID_BODY_DOFS)
    omega = sectional.omega.values
    k = sectional.wavenumber.values
    hull_dims = ("omega", "wave_direction", "hull", "influenced_dof")
    data = {name: (("omega", "influenced_dof", "radiating_dof"), integrated[name])
            for name in ("added_mass", "radiation_damping")}
    fk = sum(integrated[f"hull_Froude_Krylov_force{p}"] for p in ("_even", "_odd"))
    dif = sum(integrated[f"hull_diffraction_force{p}"] for p in ("_even", "_odd"))
    data["Froude_Krylov_force"] = (("omega", "wave_direction", "influenced_dof"), fk.sum(axis=2))
    data["diffraction_force"] = (("omega", "wave_direction", "influenced_dof"), dif.sum(axis=2))
    if sectional.sizes["hull"] > 1:
        for name in ("hull_Froude_Krylov_force", "hull_diffraction_force"):
            for p, words in (("_even", "even"), ("_odd", "odd")):
                data[name + p] = (hull_dims, integrated[name + p], {
                    "long_name": f"{name[5:].replace('_', ' ')} on each hull from the part of the incident wave "
                                 f"{words} in y (paper B eqs. A13-A14, A24-A25)",
                    "units": "N/m or N m/m"})
        data["hull_Froude_Krylov_force"] = (hull_dims, integrated["hull_Froude_Krylov_force_even"]
                                            + integrated["hull_Froude_Krylov_force_odd"], {
            "long_name": "Froude-Krylov force on each hull", "units": "N/m or N m/m"})
        data["hull_diffraction_force"] = (hull_dims, integrated["hull_diffraction_force"], {
            "long_name": "Diffraction force on each hull, Haskind with that hull's own radiation potentials "
                         "(Ogilvie; paper B eqs. A29-A34)", "units": "N/m or N m/m"})
    ds = xr.Dataset(
        data,
        coords={"omega": omega, "wave_direction": sectional.wave_direction.values, "influenced_dof": dofs,
                "radiating_dof": dofs, "hull": sectional.hull.values, "wavenumber": ("omega", k),
                "wavelength": ("omega", 2 * np.pi / k), "period": ("omega", 2 * np.pi / omega),
                "rho": float(sectional.rho), "g": float(sectional.g), "water_depth": float(sectional.water_depth)},
        attrs={"rotation_center": sectional.attrs["rotation_center"]},
    )
    if sectional.sizes["hull"] == 1:
        ds = ds.drop_vars("hull")
    ds["excitation_force"] = ds.Froude_Krylov_force + ds.diffraction_force
    return ds
