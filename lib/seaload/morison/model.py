"""Morison-element hydrodynamic model of a structure (Mathisen & Carlsen 1982, §2.4.1, eqs. 6-10).

For each wetted segment of volume V with transverse directions e_j (j = 1, 2),
inertia coefficients C_m,j and drag coefficients C_d,j, and the incident-wave
velocity u and acceleration a = -i omega u at its centre (e^{-i omega t}):

* added mass           A = rho (C_m,j - 1) V e_j e_j^T            (eq. 8)
* Froude-Krylov force  F_FK = rho V (I - e e^T) a + end pressures  (eq. 10, first part)
* diffraction force    F_D = rho (C_m,j - 1) V e_j (e_j . a)       (eq. 10, the (C_m - 1) part)
* linearised drag      B = 1/2 rho C_d,j a_j u*_j e_j e_j^T, F_drag = B u   (eqs. 9-10)

with a_j the projected area normal to e_j; the moment of the FK force also
carries the first correction for the variation of the transverse acceleration
over the segment, rho eps_ijk (P grad a)_kl J_lj (J the segment volume's second
moments), which the centre value misses for wide pontoons.  Axial forces (paper B §2.4.1:
"axial forces acting at the exposed ends ... and correction forces at the
intersection of members must also be included ... on the basis of the pressure
due to the incoming wave"):

* each exposed end adds -p n A (incident pressure at the end centre times the
  end area, n out of the element), the moment of the pressure gradient over
  the face, rho (J a) x n (J its second-moment tensor: exact for a linearly
  varying pressure), the axial added mass of
  :func:`seaload.morison.coefficients.plate_end_added_mass` and its
  (C_m - 1)-type excitation m_end (e . a);
* a "junction" end (a column on a pontoon deck, a brace on a column wall)
  adds the pressure terms only: they cancel the covered face that the
  supporting element's closed-volume Morison force counts;
* a member cut by the free surface adds the pressure of its unwetted
  waterplane lid, p(z=0) A_wp, normal to its axis, with the moment of its
  gradient (rho V a is the force on the element closed by the lid, by the
  divergence theorem; for a pontoon in transit this turns rho V a_z into the
  bottom-pressure force).

With these terms the long-wave limits (surge, sway, heave -> 1, roll and pitch
-> the wave slope) hold for every structure of :mod:`seaload.structures`.
Forces and coefficients are summed into 6x6 matrices about
``reference_point`` (the rotation centre of the dofs).  The diffraction
component in phase with the velocity is not represented (paper B, Fig. 4),
nor is wave radiation damping: the model's ``radiation_damping`` is the
linearised drag damping alone.

Drag linearisation (equivalent linearisation, Lorentz / Borgman): for a
harmonic relative velocity of amplitude U the linear damping that dissipates
the same mean power as 1/2 rho C_d a |u| u is obtained with
u* = 8 / (3 pi) U; for a Gaussian relative velocity of standard deviation
sigma, u* = sqrt(8 / pi) sigma.  Each transverse component is linearised
separately.  :func:`iterate_drag_linearisation` iterates u* with the RAOs
(relative velocity = incident minus body velocity at each segment).
"""

import logging
import warnings

import numpy as np
import xarray as xr

from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..io import finalize_dataset
from ..motions.faces import skew
from ..motions import hydrostatic_stiffness, inertia_matrix, rao as solve_rao
from ..waves import (airy_waves_potential, airy_waves_pressure, airy_waves_velocity, check_omega,
                     check_water_depth, wavenumber)
from .elements import discretise

LOG = logging.getLogger(__name__)

__all__ = [
    "MorisonValidityWarning",
    "morison_model",
    "linearised_drag_velocity",
    "iterate_drag_linearisation",
    "element_hydrostatics",
    "VALIDITY_WAVELENGTH_RATIO",
]

#: Morison's formula with kinematics at the element centre needs lambda > 5 D (paper B, §2.4.1).
VALIDITY_WAVELENGTH_RATIO = 5.0

_DIMS6 = ("influenced_dof", "radiating_dof")


class MorisonValidityWarning(UserWarning):
    """Wavelength shorter than 5 element diameters: Morison's formula is outside its validity."""


def linearised_drag_velocity(amplitude=None, *, std=None):
    """Linearising velocity u*, m/s, of a quadratic drag force (energy equivalence).

    Parameters
    ----------
    amplitude : array_like, optional
        Amplitude U of a harmonic relative velocity, m/s: u* = 8 U / (3 pi).
    std : array_like, optional
        Standard deviation sigma of a Gaussian relative velocity, m/s:
        u* = sqrt(8 / pi) sigma.

    Returns
    -------
    numpy.ndarray
        u* such that B = 1/2 rho C_d A u* dissipates the mean power of
        1/2 rho C_d A |u| u (Lorentz 1922; Borgman 1967).
    """
    if (amplitude is None) == (std is None):
        raise ValueError("give either amplitude (regular waves) or std (irregular waves)")
    if amplitude is not None:
        u = np.abs(np.asarray(amplitude, dtype=complex if np.iscomplexobj(amplitude) else float))
        return 8.0 / (3.0 * np.pi) * u
    s = np.asarray(std, float)
    if np.any(s < 0):
        raise ValueError("std must be >= 0 m/s")
    return np.sqrt(8.0 / np.pi) * s


def _kinematics(points, omega, beta, water_depth, g, rho, hessian=False):
    """Incident velocity (n_omega, n_beta, n, 3), pressure (n_omega, n_beta, n) per unit amplitude and,
    with ``hessian``, the velocity gradient du_i/dx_j (n_omega, n_beta, n, 3, 3)."""
    n = len(points)
    vel = np.zeros((len(omega), len(beta), n, 3), complex)
    p = np.zeros((len(omega), len(beta), n), complex)
    grad = np.zeros((len(omega), len(beta), n, 3, 3), complex) if hessian else None
    if n == 0:
        return (vel, p, grad) if hessian else (vel, p)
    x, y, z = points.T
    k = np.atleast_1d(wavenumber(omega, water_depth, g))
    for i, w in enumerate(omega):
        for j, b in enumerate(beta):
            vel[i, j] = airy_waves_velocity(x, y, z, w, b, water_depth, g)
            p[i, j] = airy_waves_pressure(x, y, z, w, b, water_depth, g, rho=rho)
            if hessian:
                # phi ~ f(z) exp(i k (x cos b + y sin b)) with f'' = k^2 f (Laplace): the Hessian of phi
                phi = airy_waves_potential(x, y, z, w, b, water_depth, g)
                kh = 1j * k[i] * np.array([np.cos(b), np.sin(b)])
                hxy = kh[:, None] * kh[None, :]
                grad[i, j, :, :2, :2] = phi[:, None, None] * hxy[None]
                grad[i, j, :, :2, 2] = kh[None, :] * vel[i, j, :, 2:3]
                grad[i, j, :, 2, :2] = grad[i, j, :, :2, 2]
                grad[i, j, :, 2, 2] = k[i] ** 2 * phi
    return (vel, p, grad) if hessian else (vel, p)


#: Levi-Civita symbol.
_EPS = np.zeros((3, 3, 3))
_EPS[0, 1, 2] = _EPS[1, 2, 0] = _EPS[2, 0, 1] = 1.0
_EPS[0, 2, 1] = _EPS[2, 1, 0] = _EPS[1, 0, 2] = -1.0


def _arm(points, point):
    """(n, 3, 6) maps: velocity at ``points`` = J xi for motions xi about ``point``; J^T f = (f, r x f) about it."""
    r = np.asarray(points, float) - np.asarray(point, float)
    j = np.zeros((len(r), 3, 6))
    j[:, :, :3] = np.eye(3)
    j[:, :, 3:] = -skew(r.reshape(-1, 3))
    return j


def _segment_tensors(table, rho, ustar):
    """Added-mass tensors (n, 3, 3) and linearised drag tensors (n_omega, n, 3, 3)."""
    e = np.stack([table.e1, table.e2], axis=1)                         # (n, 2, 3)
    outer = np.einsum("nji,njk->njik", e, e)                            # (n, 2, 3, 3)
    m = rho * np.einsum("n,nj,njik->nik", table.volume, table.ca, outer)
    area = table.width * table.length[:, None]                          # (n, 2)
    d = 0.5 * rho * np.einsum("nj,wnj,njik->wnik", table.cd * area, ustar, outer)
    return m, d


def _assemble(table, kin, rho, ustar, moment_point, rotation_center, masks=None):
    """Added mass, damping (omega) and FK, diffraction, drag forces (omega, beta) as 6-vectors / 6x6 matrices.

    Moments about ``moment_point``, motions about ``rotation_center`` (equal for a whole-body model);
    ``masks`` = (segments, ends, waterplane pieces) restricts the sums to a part of the structure.
    """
    seg, end, wp = masks if masks is not None else (slice(None),) * 3
    if masks is not None:
        table = table.select(seg, end, wp)
    omega = kin["omega"]
    vel, ustar = kin["vel"][:, :, seg], ustar[:, seg]
    m, d = _segment_tensors(table, rho, ustar)
    jm = _arm(table.centre, rotation_center)          # motion -> velocity at the segment centre
    jf = _arm(table.centre, moment_point)             # force at the centre -> (force, moment about O)
    acc = -1j * omega[:, None, None, None] * vel      # (w, b, n, 3)
    added = np.einsum("nia,nij,njb->ab", jf, m, jm)
    damping = np.einsum("nia,wnij,njb->wab", jf, d, jm)
    normal = np.eye(3)[None] - np.einsum("ni,nj->nij", table.axis, table.axis)
    fk = np.einsum("nia,nij,wbnj->wba", jf, rho * table.volume[:, None, None] * normal, acc)
    # moment of the variation of the transverse acceleration over the segment's volume (the first
    # correction to the centre value; the axial part's is the end faces' business):
    # rho ∫ (r - c) x P (grad a)(r - c) dV = rho eps_ijk (P grad a)_kl J_lj, P = I - e e^T
    grad_a = -1j * omega[:, None, None, None, None] * np.einsum("nkm,wbnml->wbnkl", normal, kin["grad"][:, :, seg])
    fk[..., 3:] += rho * np.einsum("ijk,wbnkl,nlj->wbi", _EPS, grad_a, table.inertia)
    diff = np.einsum("nia,nij,wbnj->wba", jf, m, acc)
    drag = np.einsum("nia,wnij,wbnj->wba", jf, d, vel)
    if len(table.end_area):
        ef = _arm(table.end_centre, moment_point)
        em = _arm(table.end_centre, rotation_center)
        f_end = -kin["p_end"][:, :, end, None] * (table.end_area[:, None] * table.end_normal)[None, None]
        fk = fk + np.einsum("nia,wbni->wba", ef, f_end)
        # moment of the pressure variation over each face (exact for linear p, grad p = -rho a):
        # ∬ (r - r_c) x (-p n) dA = rho (J a) x n with J the face's second-moment tensor
        acc_end = -1j * omega[:, None, None, None] * kin["vel_end"][:, :, end]
        ja = np.einsum("nij,wbnj->wbni", table.end_inertia, acc_end)
        fk[..., 3:] += rho * np.cross(ja, table.end_normal[None, None]).sum(axis=2)
        m_end = table.end_added_mass[:, None, None] * np.einsum("ni,nj->nij", table.end_axis, table.end_axis)
        added = added + np.einsum("nia,nij,njb->ab", ef, m_end, em)
        diff = diff + np.einsum("nia,nij,wbnj->wba", ef, m_end, acc_end)
    if len(table.wp_area):
        # Surface-piercing members: rho V a is the FK force on the element closed by its waterplane
        # "lid"; the lid is not wetted, so its pressure force p(z=0) A_wp e_z is added back, in the
        # directions normal to the axis (the axial part is the end pressures' business).
        pts = np.column_stack([table.wp_centre, np.zeros(len(table.wp_area))])
        wf = _arm(pts, moment_point)
        lid = np.array([0.0, 0.0, 1.0])[None] - table.wp_axis[:, 2:3] * table.wp_axis
        f_lid = kin["p_wp"][:, :, wp, None] * (table.wp_area[:, None] * lid)[None, None]
        fk = fk + np.einsum("nia,wbni->wba", wf, f_lid)
        # moment of the pressure variation across the piece (exact for linear p: grad p = -rho a):
        # ∬ (y - y_c) p dA = I_xx dp/dy + I_xy dp/dx, ∬ (x - x_c) p dA = I_yy dp/dx + I_xy dp/dy
        acc_wp = -1j * omega[:, None, None, None] * kin["vel_wp"][:, :, wp]
        ixx, iyy, ixy = (table.wp_inertia[:, i] * lid[:, 2] for i in range(3))
        dpx, dpy = -rho * acc_wp[..., 0], -rho * acc_wp[..., 1]
        fk[..., 3] += np.sum(ixx * dpy + ixy * dpx, axis=-1)
        fk[..., 4] -= np.sum(iyy * dpx + ixy * dpy, axis=-1)
    return added, damping, fk, diff, drag


def _check_wavelengths(table, elements, omega, water_depth, g):
    lam = 2 * np.pi / np.atleast_1d(wavenumber(omega, water_depth, g))
    dmax = np.zeros(len(elements))
    np.maximum.at(dmax, table.element, table.dimension)
    for i in np.flatnonzero(dmax > 0):
        bad = lam < VALIDITY_WAVELENGTH_RATIO * dmax[i]
        if np.any(bad):
            warnings.warn(
                f"Morison element {i} {elements[i].name!r} (D = {dmax[i]:.4g} m): wavelengths "
                f"{np.round(lam[bad], 3).tolist()} m are shorter than {VALIDITY_WAVELENGTH_RATIO:g} D "
                "(paper B's validity limit, kinematics at the element centre)", MorisonValidityWarning, stacklevel=3)


def element_hydrostatics(table, *, mass_model=None, rotation_center=(0.0, 0.0, 0.0), rho=DEFAULTS["rho"],
                         g=DEFAULTS["g"]):
    """Hydrostatic stiffness (6x6 DataArray) from the element geometry: volume, buoyancy centre, waterplane.

    The waterplane is that of the surface-piercing pieces (columns, struts,
    pontoons in transit).  With ``mass_model`` the gravity terms use its mass
    and G; without it the buoyancy part only is returned (mass rho V with G
    taken at the rotation centre's height, i.e. no -m g z_G term).
    Formula: :func:`seaload.motions.hydrostatic_stiffness` (Newman 1977, §6.16).
    """
    v = table.displaced_volume()
    b = table.center_of_buoyancy()
    area, centre, inertia = table.waterplane()
    if mass_model is None:
        mass, cog = rho * v, (b[0], b[1], rotation_center[2])
    else:
        mass, cog = mass_model.mass, mass_model.center_of_gravity
    return hydrostatic_stiffness(waterplane_area=area, waterplane_center=centre, waterplane_inertia=inertia,
                                 displaced_volume=v, center_of_buoyancy=b, mass=mass, center_of_gravity=cog,
                                 rotation_center=rotation_center, rho=rho, g=g)


def _incident_ustar(table, vel, wave_height):
    """u* from the incident velocity alone (fixed body), (n_omega, n, 2); single wave direction."""
    e = np.stack([table.e1, table.e2], axis=1)
    comp = np.einsum("nji,wni->wnj", e, vel[:, 0])
    return linearised_drag_velocity(comp * wave_height / 2.0)


def _check_inputs(omega, wave_direction, water_depth, rho, g, reference_point):
    omega = np.atleast_1d(check_omega(omega))
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    if beta.ndim != 1 or not np.all(np.isfinite(beta)):
        raise ValueError(f"wave_direction must be finite angles in rad, got {wave_direction!r}")
    if np.any(np.abs(beta) > 4 * np.pi):
        raise ValueError(f"wave_direction {beta} looks like degrees: radians expected")
    water_depth = float(check_water_depth(water_depth))
    for name, v in (("rho", rho), ("g", g)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    c = np.asarray(reference_point, float)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise ValueError(f"reference_point must be (x, y, z) in m, got {reference_point!r}")
    return omega, beta, water_depth, c


def model_arrays(elements, omega, wave_direction, *, water_depth=np.inf, rho=DEFAULTS["rho"], g=DEFAULTS["g"],
                 reference_point=(0.0, 0.0, 0.0), wave_height=None, drag_velocity=None, planes=((0, 0.0), (1, 0.0)),
                 warn=True):
    """The pieces of :func:`morison_model` as arrays: (table, kinematics dict, u* (n_omega, n, 2))."""
    omega, beta, water_depth, c = _check_inputs(omega, wave_direction, water_depth, rho, g, reference_point)
    elements = list(elements)
    table = discretise(elements, rho=rho, planes=planes)
    if warn:
        _check_wavelengths(table, elements, omega, water_depth, g)
    vel, _, grad = _kinematics(table.centre, omega, beta, water_depth, g, rho, hessian=True)
    vel_end, p_end = _kinematics(table.end_centre, omega, beta, water_depth, g, rho)
    wp_points = np.column_stack([table.wp_centre, np.zeros(len(table.wp_area))])
    vel_wp, p_wp = _kinematics(wp_points, omega, beta, water_depth, g, rho)
    if drag_velocity is not None:
        ustar = np.asarray(drag_velocity, float)
        if ustar.shape != (len(omega), table.n_segments, 2) or np.any(ustar < 0) or not np.all(np.isfinite(ustar)):
            raise ValueError(f"drag_velocity must be >= 0 m/s of shape (n_omega, n_segments, 2) = "
                             f"{(len(omega), table.n_segments, 2)}, got {ustar.shape}")
    elif wave_height is not None:
        if not (np.isfinite(wave_height) and wave_height > 0):
            raise ValueError(f"wave_height must be > 0 m, got {wave_height!r}")
        if len(beta) != 1:
            raise ValueError("the drag linearisation depends on the wave direction: give one wave_direction "
                             "with wave_height (call once per heading)")
        ustar = _incident_ustar(table, vel, wave_height)
    else:
        ustar = np.zeros((len(omega), table.n_segments, 2))
    kin = dict(omega=omega, beta=beta, water_depth=water_depth, reference_point=c, vel=vel, vel_end=vel_end,
               p_end=p_end, p_wp=p_wp, vel_wp=vel_wp, grad=grad)
    return table, kin, ustar


def morison_model(elements, omega, wave_direction, *, water_depth=np.inf, rho=DEFAULTS["rho"], g=DEFAULTS["g"],
                  reference_point=(0.0, 0.0, 0.0), wave_height=None, drag_velocity=None, mass_model=None):
    """Hydrodynamic dataset of a structure of Morison elements (paper B, eqs. 6-10).

    Parameters
    ----------
    elements : sequence of MorisonElement
    omega : array_like
        Angular frequencies, rad/s.
    wave_direction : float or array_like
        Directions of propagation, rad (Capytaine's convention).
    water_depth : float, default ``np.inf``
        m.
    rho, g : float
        kg/m^3, m/s^2.
    reference_point : (float, float, float)
        Rotation centre of the dofs and moment point, m.
    wave_height : float, optional
        Regular wave height H, m: drag linearised with u* = 8/(3 pi) |u| H/2 of
        the incident velocity (body fixed; :func:`iterate_drag_linearisation`
        includes the motions).  One wave direction only.  None: no drag.
    drag_velocity : array, optional
        u* per (omega, segment, transverse direction), m/s (overrides ``wave_height``).
    mass_model : seaload.motions.MassModel, optional
        Adds ``inertia_matrix`` and the gravity terms of ``hydrostatic_stiffness``.

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``radiation_damping`` (the linearised drag damping),
        ``Froude_Krylov_force``, ``diffraction_force`` (the (C_m - 1) part),
        ``drag_force``, ``excitation_force`` (their sum), ``hydrostatic_stiffness``
        (and ``inertia_matrix``) in the project schema, per unit wave amplitude.

    Warns
    -----
    MorisonValidityWarning
        For wavelengths below 5 times an element's largest section dimension.
    """
    table, kin, ustar = model_arrays(elements, omega, wave_direction, water_depth=water_depth, rho=rho, g=g,
                                     reference_point=reference_point, wave_height=wave_height,
                                     drag_velocity=drag_velocity)
    c = kin["reference_point"]
    added, damping, fk, diff, drag = _assemble(table, kin, rho, ustar, c, c)
    return _dataset(kin, added, damping, fk, diff, drag,
                    element_hydrostatics(table, mass_model=mass_model, rotation_center=c, rho=rho, g=g),
                    None if mass_model is None else inertia_matrix(mass_model, rotation_center=c),
                    rho, g, wave_height, len(list(elements)))


def _dataset(kin, added, damping, fk, diff, drag, stiffness, inertia, rho, g, wave_height, n_elements):
    omega, beta = kin["omega"], kin["beta"]
    dofs = list(RIGID_BODY_DOFS)
    k = np.atleast_1d(wavenumber(omega, kin["water_depth"], g))
    force_dims = ("omega", "wave_direction", "influenced_dof")
    unit = "N/m or N m/m (force or moment per metre of wave amplitude)"
    ds = xr.Dataset(
        {
            "added_mass": (("omega",) + _DIMS6, np.broadcast_to(added, (len(omega), 6, 6)).copy()),
            "radiation_damping": (("omega",) + _DIMS6, damping,
                                  {"long_name": "Linearised drag damping (Morison; no wave radiation)"}),
            "Froude_Krylov_force": (force_dims, fk),
            "diffraction_force": (force_dims, diff,
                                  {"long_name": "Diffraction force (Morison (C_m - 1) part) per unit wave amplitude"}),
            "drag_force": (force_dims, drag, {"long_name": "Linearised drag excitation per unit wave amplitude",
                                              "units": unit}),
            "excitation_force": (force_dims, fk + diff + drag),
            "hydrostatic_stiffness": (_DIMS6, stiffness.values),
        },
        coords={"omega": omega, "wave_direction": beta, "influenced_dof": dofs, "radiating_dof": dofs,
                "period": ("omega", 2 * np.pi / omega), "wavenumber": ("omega", k),
                "wavelength": ("omega", 2 * np.pi / k), "rho": rho, "g": g, "water_depth": kin["water_depth"]},
    )
    if inertia is not None:
        ds["inertia_matrix"] = (_DIMS6, inertia.values)
    ds.attrs["rotation_center"] = str(np.asarray(kin["reference_point"], float).tolist())
    return finalize_dataset(ds, method="morison", parameters={
        "n_elements": n_elements, "wave_height": wave_height, "reference_point": kin["reference_point"]})


def _relative_ustar(table, kin, xi, wave_height):
    """u* from the relative velocity (incident minus body) at the segment centres, (n_omega, n, 2)."""
    jm = _arm(table.centre, kin["reference_point"])
    body = -1j * kin["omega"][:, None, None] * np.einsum("nij,wj->wni", jm, xi)
    rel = kin["vel"][:, 0] - body
    e = np.stack([table.e1, table.e2], axis=1)
    return linearised_drag_velocity(np.einsum("nji,wni->wnj", e, rel) * wave_height / 2.0)


def iterate_drag_linearisation(elements, omega, wave_direction, *, wave_height, mass_model, water_depth=np.inf,
                               rho=DEFAULTS["rho"], g=DEFAULTS["g"], reference_point=(0.0, 0.0, 0.0),
                               mooring_stiffness=None, rtol=1e-4, max_iterations=100, relaxation=0.5):
    """Regular-wave RAOs with the drag linearised on the relative velocity, iterated to convergence.

    u*_j = 8/(3 pi) |e_j . (u - v_body)| H/2 at every segment; the model is
    rebuilt with the new u* and the RAOs re-solved with
    :func:`seaload.motions.rao` until max |Δu*| <= ``rtol`` max u*.  The
    update is under-relaxed (u* <- (1 - r) u* + r u*_new) to damp the
    oscillation of the fixed-point iteration at resonance.

    Parameters
    ----------
    wave_direction : float
        One direction of propagation, rad.
    wave_height : float
        Regular wave height H, m.
    mass_model : seaload.motions.MassModel
    rtol, max_iterations, relaxation : float, int, float

    Returns
    -------
    (xarray.Dataset, xarray.DataArray, int)
        The converged model (as :func:`morison_model`), its RAOs and the
        number of iterations.

    Warns
    -----
    RuntimeWarning
        If the iteration has not converged after ``max_iterations``.
    """
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    if len(beta) != 1:
        raise ValueError("iterate_drag_linearisation takes one wave direction")
    if not 0 < relaxation <= 1:
        raise ValueError(f"relaxation must be in (0, 1], got {relaxation!r}")
    table, kin, ustar = model_arrays(elements, omega, beta, water_depth=water_depth, rho=rho, g=g,
                                     reference_point=reference_point, wave_height=wave_height)
    for it in range(1, max_iterations + 1):
        ds = morison_model(elements, kin["omega"], beta, water_depth=water_depth, rho=rho, g=g,
                           reference_point=reference_point, drag_velocity=ustar, mass_model=mass_model)
        xi = solve_rao(ds, mooring_stiffness=mooring_stiffness)
        new = _relative_ustar(table, kin, xi.isel(wave_direction=0).transpose("omega", "radiating_dof").values,
                              wave_height)
        change = np.abs(new - ustar).max()
        scale = max(new.max(), 1e-300)
        if change <= rtol * scale:
            ds = morison_model(elements, kin["omega"], beta, water_depth=water_depth, rho=rho, g=g,
                               reference_point=reference_point, drag_velocity=new, mass_model=mass_model)
            return ds, solve_rao(ds, mooring_stiffness=mooring_stiffness), it
        ustar = (1 - relaxation) * ustar + relaxation * new
    warnings.warn(f"drag linearisation not converged after {max_iterations} iterations "
                  f"(last relative change {change / scale:.2g})", RuntimeWarning, stacklevel=2)
    return ds, xi, max_iterations
