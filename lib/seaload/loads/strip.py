"""Strip-theory sectional loads at a transverse cut x = x_c (Kokkinowrachos & Bardis 1983, Figs. 6, 12-14).

The same equilibrium of the part P of the hull on one side of the cut as
:mod:`seaload.loads.sectional3d` (Mathisen & Carlsen 1982, eqs. 3-5), with the
hydrodynamic forces of P from strip theory instead of panel pressures:

    L = -omega^2 M_P xi - F_P,
    F_P = F^FK_P + F^D_P + (omega^2 A_P + i omega B_P) xi + K_P xi + W_P xi,

* F^FK_P, F^D_P, A_P, B_P: the sectional (per unit length) quantities of
  :func:`seaload.strip.sectional_coefficients` integrated over the strips,
  clipped at x_c, of P (:func:`seaload.strip.strip_integration`): the
  end-face Froude-Krylov force of P counts the hull's ends and steps in P but
  not the cut face (which is inside the hull), while the axial (Morison)
  diffraction and added mass are spread over the volume of P;
* K_P xi = rho g ∫_{S_P} zeta n dS, the first-order hydrostatic pressure on
  the wetted surface S_P of P with body-fixed normals, zeta = xi_3 +
  theta_x (y - c_y) - theta_y (x - c_x); obtained exactly by the divergence
  theorem from the volume of P (closed surface) minus its waterplane and its
  cut face -- the same quantity the 3D loads integrate panel by panel;
* W_P xi, M_P: the weight of P in body axes and its inertia, from a
  :class:`~seaload.motions.mass_distribution.MassDistribution`, as in 3D.

Output names, axes and signs are those of
:func:`seaload.loads.sectional3d.internal_load_components` (``load`` = Fx, Fy,
Fz, Mx, My, Mz; body-fixed axes; moments about the cut's waterline origin
(x_c, 0, 0) by default; the load exerted ON the part on ``side`` BY the
rest), so strip and 3D loads overlay directly.

At a step (a cut exactly between two strips of different sections) the cut
face is taken as the smaller of the two sections: exact when one contains
the other (a pontoon stepping down), and the same face on both sides so that
the two sides always balance.
"""

import json
import logging

import numpy as np
import xarray as xr

from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..motions import translation_matrix
from ..strip.hull import Strip, StripHull
from ..strip.sectional import section_moments
from ..strip.theory import END_FACE_MAP, axial_added_mass_coefficient, strip_integration
from ..motions.faces import skew
from ..motions.mass_distribution import MassDistribution, inertia_matrix_6x6
from .sectional3d import (
    LOAD_NAMES_X_CUT,
    LOAD_NAMES_Y_CUT,
    Cut,
    LOADS,
    SIGN_CONVENTION,
    _as_cut,
    _gravity_matrix,
    _rao_array,
    _rotation_selector,
    _side_sign,
)

LOG = logging.getLogger(__name__)

__all__ = ["internal_load_components", "internal_loads", "restoring_stiffness", "hydrostatic_load_matrix",
           "DIFFRACTION_SPLITS", "centreline_load_components", "centreline_loads"]

#: How the sectional diffraction force is shared between the hulls of a twin section in the centreline loads:
#: ``"exact"`` each hull's Haskind force with its own radiation potentials (paper B §A.5 after Ogilvie, equal by
#: linearity to paper C's opposed motion potentials; exact in beam seas), ``"integrand"`` paper B's assumption (b)
#: (the hull's share of the Haskind integrand, "including odd diffraction force"), ``"even"`` paper B's
#: assumption (a) (half the section's diffraction force on each hull, "without odd diffraction force").
DIFFRACTION_SPLITS = ("exact", "integrand", "even")


def _check_sectional(hull, sectional):
    if not isinstance(hull, StripHull):
        raise ValueError(f"hull must be a StripHull, got {type(hull).__name__}")
    if not isinstance(sectional, xr.Dataset) or "x_start" not in sectional or "area_moments" not in sectional:
        raise ValueError("sectional must be the per-unit-length dataset of seaload.strip.sectional_coefficients, "
                         "e.g. the second output of strip_theory(..., return_sectional=True)")
    same = (sectional.sizes.get("strip") == hull.n_strips
            and np.array_equal(sectional["x_start"].values, hull.x_start)
            and np.array_equal(sectional["x_end"].values, hull.x_end)
            and np.array_equal(sectional["section_index"].values, hull.section_index))
    if not same:
        raise ValueError("the sectional coefficients were not computed for this hull (strips differ)")


def _rotation_center(sectional):
    return np.asarray(json.loads(sectional.attrs["rotation_center"]), float)


def _pieces(hull, cut_x, sign):
    """Strips of the part on side ``sign`` (+1: x > cut_x), clipped: (x_start, x_end, section_index, strips)."""
    a, b, idx, strips = [], [], [], []
    for s, i in zip(hull.strips, hull.section_index):
        lo, hi = (max(s.x_start, cut_x), s.x_end) if sign > 0 else (s.x_start, min(s.x_end, cut_x))
        if hi - lo > 1e-12 * max(hull.length, 1.0):
            a.append(lo), b.append(hi), idx.append(i), strips.append(Strip(lo, hi, s.section, s.submerged))
    return np.array(a), np.array(b), np.array(idx, int), strips


def _cut_section(hull, cut_x):
    """Index (into hull.sections) of the section cut at x = cut_x, or None (cut outside the hull or in a gap)."""
    tol = 1e-12 * max(hull.length, 1.0)
    inside = [i for s, i in zip(hull.strips, hull.section_index) if s.x_start + tol < cut_x < s.x_end - tol]
    if inside:
        return int(inside[0])
    touching = [i for s, i in zip(hull.strips, hull.section_index)
                if abs(s.x_start - cut_x) <= tol or abs(s.x_end - cut_x) <= tol]
    if len(touching) < 2:
        return None  # a hull end or a gap: no internal face
    return int(min(touching, key=lambda i: hull.sections[i].area))


def _planar_matrix(area, first, second, normal, point, centre):
    """6x6 ∫ zeta (n, (X - O) x n) dA (hydrostatic load / rho g) of a plane region with moments (A, ∫X, ∫XX^T).

    zeta = xi_3 + b.(X - c) with b = e_z x theta (the rotation selector of
    :mod:`seaload.loads.sectional3d`); exact for the given area moments.
    """
    _, bsel = _rotation_selector()
    e3 = np.zeros(6)
    e3[2] = 1.0
    s, q, o, c = (np.asarray(v, float) for v in (first, second, point, centre))
    int_zeta = area * e3 + (s - area * c) @ bsel  # (6,)
    int_zeta_r = np.outer(s - area * o, e3) + (q - np.outer(s, c) - np.outer(o, s) + area * np.outer(o, c)) @ bsel
    n = np.asarray(normal, float)
    return np.vstack([np.outer(n, int_zeta), -skew(n) @ int_zeta_r])


def hydrostatic_load_matrix(strips, point, rotation_center, *, cut=None, rho=DEFAULTS["rho"], g=DEFAULTS["g"]):
    """6x6 K: hydrostatic pressure load ρ g ∫_S zeta n dS (force, moment about ``point``) on the wetted S = K xi.

    Parameters
    ----------
    strips : sequence of Strip
        The (clipped) strips of the part.
    point, rotation_center : (3,) m
    cut : (x_c, outward normal sign n_x, Section), optional
        The cut face, which is not wetted and is removed.
    """
    _, bsel = _rotation_selector()
    o = np.asarray(point, float)
    part = StripHull(strips)
    vol, xb = part.displaced_volume, part.center_of_buoyancy
    closed = np.vstack([vol * bsel, vol * skew(xb - o) @ bsel])  # divergence theorem over the closed prisms
    area, (xf, yf), (int_yy, int_xx, int_xy) = part.waterplane()
    water = np.zeros((6, 6))
    if area > 0:
        q = np.array([[int_xx, int_xy, 0.0], [int_xy, int_yy, 0.0], [0.0, 0.0, 0.0]])
        water = _planar_matrix(area, [area * xf, area * yf, 0.0], q, [0, 0, 1.0], o, rotation_center)
    face = np.zeros((6, 6))
    if cut is not None:
        xc, nx, section = cut
        s1, sy, sz, syy, syz, szz = section_moments(section)[0]
        first = [xc * s1, sy, sz]
        q = np.array([[xc * xc * s1, xc * sy, xc * sz], [xc * sy, syy, syz], [xc * sz, syz, szz]])
        face = _planar_matrix(s1, first, q, [nx, 0.0, 0.0], o, rotation_center)
    return rho * g * (closed - water - face)


def restoring_stiffness(hull, mass_distribution, rotation_center=(0.0, 0.0, 0.0), *, rho=DEFAULTS["rho"],
                        g=DEFAULTS["g"]):
    """Hydrostatic-plus-gravity stiffness C = -(K + W) of the whole strip hull, body axes, consistent with the loads.

    For a free body in equilibrium (m = rho V, G above B) it equals
    :func:`seaload.motions.hydrostatic_stiffness`; use it in
    :func:`seaload.motions.rao` for the whole-body balance of
    :func:`internal_loads` to hold to round-off.

    Returns
    -------
    xarray.DataArray
        ``hydrostatic_stiffness`` on (influenced_dof, radiating_dof), Surge..Yaw.
    """
    c = np.asarray(rotation_center, float)
    m, cog, _ = mass_distribution.total()
    k = hydrostatic_load_matrix(hull.strips, c, c, rho=rho, g=g) + _gravity_matrix(m, cog, c, g)
    return xr.DataArray(-k, dims=("influenced_dof", "radiating_dof"),
                        coords={"influenced_dof": list(RIGID_BODY_DOFS), "radiating_dof": list(RIGID_BODY_DOFS)},
                        name="hydrostatic_stiffness",
                        attrs={"long_name": "Hydrostatic and gravity stiffness (body axes, strip hull)",
                               "units": "N/m, N or N m (SI, by dof pair)"})


def _cut_face_froude_krylov(sectional, section_index, cut_x, nx, omega, rho):
    """Froude-Krylov load (omega, beta, 6) about the rotation centre of the cut face (outward normal n_x)."""
    e = sum(sectional["hull_end_face_integral" + p].isel(section=section_index)
            .transpose("omega", "wave_direction", "hull", "end_face_moment").values for p in ("_even", "_odd"))
    kappa = sectional.wavenumber.values[:, None] * np.cos(sectional.wave_direction.values)[None, :]
    phase = np.exp(1j * kappa * cut_x)
    return nx * (-1j * omega[:, None, None] * rho) * phase[..., None] * (e.sum(axis=2) @ END_FACE_MAP.T)


def _setup(hull, sectional, rao, moment_point, axial_coefficient, default_point):
    """Constants, rotation centre c, moment point o, axial coefficient, omega and the RAO array (omega, beta, 6)."""
    rho, g = float(sectional.rho), float(sectional.g)
    c = _rotation_center(sectional)
    o = default_point if moment_point is None else np.asarray(moment_point, float)
    if o.shape != (3,) or not np.all(np.isfinite(o)):
        raise ValueError(f"moment_point must be (x, y, z) in m, got {moment_point!r}")
    ca = axial_coefficient if axial_coefficient is not None else sectional.attrs.get("axial_added_mass_coefficient")
    ca = axial_added_mass_coefficient(hull) if ca is None else float(ca)
    omega = sectional.omega.values
    frame = xr.Dataset({"rotation_center": ("xyz", c)},
                       coords={"omega": omega, "wave_direction": sectional.wave_direction.values,
                               "radiating_dof": list(RIGID_BODY_DOFS)})
    return rho, g, c, o, ca, omega, _rao_array(rao, frame)


def _parts(f_fk, f_d, f_r, k_h, xi, mass_distribution, cut, side, o, c, omega, g):
    """The six contributions to the load on the part (forces about c moved to o; weight and inertia of the part)."""
    t = translation_matrix(c, o).T  # moments about the rotation centre -> about O
    m_p, g_p, i_p = mass_distribution.part(cut, side)
    k_w = _gravity_matrix(m_p, g_p, o, g)
    m6 = np.zeros((6, 6)) if m_p == 0 else inertia_matrix_6x6(m_p, g_p, i_p, point=o, rotation_center=c)
    return {
        "Froude_Krylov": -f_fk @ t.T,
        "diffraction": -f_d @ t.T,
        "radiation": -f_r @ t.T,
        "hydrostatic": -np.einsum("ik,wbk->wbi", k_h, xi),
        "gravity": -np.einsum("ik,wbk->wbi", k_w, xi),
        "inertia": -(omega[:, None, None] ** 2) * np.einsum("ik,wbk->wbi", m6, xi),
    }


def internal_load_components(hull, sectional, rao, mass_distribution, cut, *, side="+", moment_point=None,
                             axial_coefficient=None):
    """Contributions to the strip-theory sectional load at a transverse cut, per unit wave amplitude.

    Parameters
    ----------
    hull : StripHull
    sectional : xarray.Dataset
        :func:`seaload.strip.sectional_coefficients` of ``hull`` (or the second
        output of ``strip_theory(..., return_sectional=True)``).
    rao : xarray.DataArray
        Motions (omega, wave_direction, radiating_dof) about the sectional
        rotation centre, e.g. ``seaload.motions.rao(ds, inertia_matrix=md.inertia_matrix(c),
        hydrostatic_stiffness=restoring_stiffness(hull, md, c))``; missing dofs
        are zero motion.
    mass_distribution : MassDistribution
    cut : Cut, ("x", x_c) or float
        A transverse cut (axis "x"); a number is x_c, m.
    side : "+" or "-"
        The part with x > x_c ("+") or x < x_c ("-").
    moment_point : (x, y, z), optional
        Default (x_c, 0, 0), the waterline origin of the cut (paper D).
    axial_coefficient : float, optional
        C_a of the axial added mass and diffraction; default the one
        ``strip_theory`` recorded in ``sectional.attrs``, else Lamb's estimate.

    Returns
    -------
    xarray.Dataset
        As :func:`seaload.loads.sectional3d.internal_load_components`:
        ``Froude_Krylov``, ``diffraction``, ``radiation``, ``hydrostatic``,
        ``gravity``, ``inertia`` and their sum ``internal_load`` on (omega,
        wave_direction, load), load = Fx, Fy, Fz (N/m), Mx, My, Mz (N m/m).
    """
    cut = Cut("x", float(cut)) if np.ndim(cut) == 0 and not isinstance(cut, (Cut, str)) else _as_cut(cut)
    if cut.axis != "x":
        raise ValueError("strip-theory loads are defined at transverse cuts (axis 'x') only")
    sign = _side_sign(side)
    if not isinstance(mass_distribution, MassDistribution):
        raise ValueError("mass_distribution must be a MassDistribution")
    _check_sectional(hull, sectional)
    rho, g, c, o, ca, omega, xi = _setup(hull, sectional, rao, moment_point, axial_coefficient,
                                         cut.default_moment_point())
    a, b, idx, strips = _pieces(hull, cut.position, sign)
    zero = np.zeros((len(omega), sectional.sizes["wave_direction"], 6), complex)
    f_fk, f_d, f_r, k_h = zero, zero, zero, np.zeros((6, 6))
    if len(a):
        r = strip_integration(sectional, a, b, idx, axial_coefficient=ca)
        f_fk = sum(r[f"hull_Froude_Krylov_force{p}"] for p in ("_even", "_odd")).sum(axis=2)
        f_d = sum(r[f"hull_diffraction_force{p}"] for p in ("_even", "_odd")).sum(axis=2)
        w = omega[:, None, None]
        rad = w**2 * r["added_mass"] + 1j * w * r["radiation_damping"]  # (omega, 6, 6)
        f_r = np.einsum("wij,wbj->wbi", rad, xi)
        cut_index = _cut_section(hull, cut.position)
        face = None
        if cut_index is not None:
            face = (cut.position, -sign, hull.sections[cut_index])
            f_fk = f_fk - _cut_face_froude_krylov(sectional, cut_index, cut.position, -sign, omega, rho)
        k_h = hydrostatic_load_matrix(strips, o, c, cut=face, rho=rho, g=g)
    parts = _parts(f_fk, f_d, f_r, k_h, xi, mass_distribution, cut, side, o, c, omega, g)
    return _loads_dataset(parts, sectional, cut, side, o)


def _hull_sides(section):
    """Index of the hull at y > 0 and of the hull at y < 0 of a twin section."""
    if section.n_hulls != 2:
        raise ValueError(f"centreline loads need twin-hull sections, section {section.name!r} has {section.n_hulls} hull(s)")
    ys = [h.wetted_polygon[:, 0] for h in section.hulls]
    port = [bool(np.all(y > 0)) for y in ys]
    starboard = [bool(np.all(y < 0)) for y in ys]
    if sorted(port) != [False, True] or sorted(starboard) != [False, True]:
        raise ValueError(f"section {section.name!r}: the centreline y = 0 must pass between its two hulls")
    return port.index(True), starboard.index(True)


def _one_hull_section(section, index):
    from dataclasses import replace

    return replace(section, hulls=(section.hulls[index],), _cache={})


def centreline_load_components(hull, sectional, rao, mass_distribution, *, side="+", moment_point=None,
                               diffraction="exact", axial_coefficient=None):
    """Strip-theory loads at the centreline y = 0 of a twin-hull (semi-submersible pontoon) strip hull.

    The load on the half ``side`` (``"+"``: y > 0, the port pontoon) exerted by the other half through the deck
    and bracings: paper B eqs. 3-5 and paper C's F1-F6 (``load`` = Fx longitudinal shear, Fy split force,
    Fz vertical shear, Mx splitting moment, My pitch-connecting moment, Mz bending about the vertical axis), with
    the forces on that pontoon from strip theory: its own Froude-Krylov force (exact per hull), its share of
    the diffraction force (``diffraction``: :data:`DIFFRACTION_SPLITS`), its radiation force for the rigid motion
    of the whole structure (per-hull sectional added mass and damping), its hydrostatic restoring pressure, and
    the weight and inertia of the half of ``mass_distribution`` on ``side`` (deck included: give it as lumps).
    Columns and bracings are not in a strip hull; add their Morison loads separately.

    Parameters
    ----------
    hull : StripHull
        Every section a twin section, one hull on each side of y = 0.
    sectional : xarray.Dataset
        :func:`seaload.strip.sectional_coefficients` of ``hull``.
    rao : xarray.DataArray
        Motions (omega, wave_direction, radiating_dof) about the sectional rotation centre.
    mass_distribution : MassDistribution
        Of the whole structure; its part on ``side`` of y = 0 is used.
    side : "+" or "-"
    moment_point : (x, y, z), optional
        Default (0, 0, 0); paper C takes deck level on the vertical through the CG.
    diffraction : {"exact", "integrand", "even"}
    axial_coefficient : float, optional
        As :func:`internal_load_components`.

    Returns
    -------
    xarray.Dataset
        As :func:`internal_load_components`, with ``cut_axis = "y"`` and ``attrs["diffraction_split"]``.
    """
    if diffraction not in DIFFRACTION_SPLITS:
        raise ValueError(f"diffraction must be one of {DIFFRACTION_SPLITS}, got {diffraction!r}")
    sign = _side_sign(side)
    if not isinstance(mass_distribution, MassDistribution):
        raise ValueError("mass_distribution must be a MassDistribution")
    _check_sectional(hull, sectional)
    sides = [_hull_sides(sec) for sec in hull.sections]
    if len({h for h, _ in sides}) != 1:
        raise ValueError("the port hull must have the same index in every section (build them with multi_hull)")
    h = sides[0][0] if sign > 0 else sides[0][1]
    rho, g, c, o, ca, omega, xi = _setup(hull, sectional, rao, moment_point, axial_coefficient, np.zeros(3))
    halves = [_one_hull_section(sec, h) for sec in hull.sections]
    own = sectional.assign(
        added_mass=sectional.hull_added_mass.isel(hull=h),
        radiation_damping=sectional.hull_radiation_damping.isel(hull=h),
        area_moments=(("section", "area_moment"), np.stack([section_moments(sec)[0] for sec in halves])),
    )
    r = strip_integration(own, hull.x_start, hull.x_end, hull.section_index, axial_coefficient=ca)
    f_fk = sum(r[f"hull_Froude_Krylov_force{p}"] for p in ("_even", "_odd"))[:, :, h]
    integrand = sum(r[f"hull_diffraction_force{p}"] for p in ("_even", "_odd"))
    f_d = {"exact": r["hull_diffraction_force"][:, :, h], "integrand": integrand[:, :, h],
           "even": 0.5 * integrand.sum(axis=2)}[diffraction]
    w = omega[:, None, None]
    f_r = np.einsum("wij,wbj->wbi", w**2 * r["added_mass"] + 1j * w * r["radiation_damping"], xi)
    strips = [Strip(s.x_start, s.x_end, halves[i], s.submerged) for s, i in zip(hull.strips, hull.section_index)]
    k_h = hydrostatic_load_matrix(strips, o, c, rho=rho, g=g)
    cut = Cut("y", 0.0)
    parts = _parts(f_fk, f_d, f_r, k_h, xi, mass_distribution, cut, side, o, c, omega, g)
    out = _loads_dataset(parts, sectional, cut, side, o)
    out.attrs["diffraction_split"] = diffraction
    return out


def centreline_loads(hull, sectional, rao, mass_distribution, *, side="+", moment_point=None, diffraction="exact",
                     axial_coefficient=None):
    """The sum of :func:`centreline_load_components`: F1-F6 (``load`` Fx..Mz) per unit wave amplitude."""
    return centreline_load_components(hull, sectional, rao, mass_distribution, side=side, moment_point=moment_point,
                                      diffraction=diffraction, axial_coefficient=axial_coefficient)["internal_load"]


def _loads_dataset(parts, sectional, cut, side, point):
    dims = ("omega", "wave_direction", "load")
    coords = {"omega": sectional.omega.values, "wave_direction": sectional.wave_direction.values,
              "load": list(LOADS), "wavenumber": ("omega", sectional.wavenumber.values)}
    attrs = {"units": "N/m (forces), N m/m (moments)", "cut_axis": cut.axis, "cut_position": float(cut.position),
             "side": side, "moment_point": json.dumps(np.asarray(point, float).tolist()), "axes": "body-fixed",
             "sign_convention": SIGN_CONVENTION,
             "load_names": json.dumps(LOAD_NAMES_X_CUT if cut.axis == "x" else LOAD_NAMES_Y_CUT),
             "method": "zero-speed strip theory"}
    out = xr.Dataset({k: (dims, v, {"long_name": f"{k.replace('_', '-')} contribution to the sectional load"})
                      for k, v in parts.items()}, coords=coords, attrs=attrs)
    out["internal_load"] = (dims, sum(parts.values()),
                            {"long_name": "Sectional (internal) load per unit wave amplitude", **attrs})
    return out


def internal_loads(hull, sectional, rao, mass_distribution, cut, *, side="+", moment_point=None,
                   axial_coefficient=None):
    """Strip-theory sectional load transfer functions at x = x_c: the sum of :func:`internal_load_components`.

    Returns
    -------
    xarray.DataArray
        ``internal_load`` on (omega, wave_direction, load): Fx, Fy
        (horizontal shear), Fz (vertical shear), N/m; Mx (torsion), My
        (vertical bending), Mz (horizontal bending), N m/m; per unit wave
        amplitude, body-fixed axes, about ``moment_point`` (default the
        waterline origin of the cut).
    """
    return internal_load_components(hull, sectional, rao, mass_distribution, cut, side=side,
                                    moment_point=moment_point, axial_coefficient=axial_coefficient)["internal_load"]
