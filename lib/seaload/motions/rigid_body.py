"""Rigid-body motions (RAOs) from any method's hydrodynamic dataset.

The equation of motion in the frequency domain, time factor e^{-i omega t},
for the complex motion amplitudes xi (m for translations, rad for rotations)
per unit wave amplitude:

    [-omega^2 (M + A(omega)) - i omega (B(omega) + B_v) + (C + C_m)] xi = F_ex(omega, beta)

with M the rigid-body inertia matrix, A and B the added mass and radiation
damping, B_v an additional linear (viscous) damping, C the hydrostatic
stiffness and C_m a mooring stiffness; all about the dataset's
``rotation_center``.  The datasets may come from Capytaine, strip theory,
Morison models or mixtures, as long as they share the dof names Surge..Yaw
(or a subset) and the reference point.
"""

import logging
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..constants import RIGID_BODY_DOFS

LOG = logging.getLogger(__name__)

__all__ = [
    "MassModel",
    "inertia_matrix",
    "hydrostatic_stiffness",
    "rao",
    "translation_matrix",
    "transfer_reference_point",
    "critical_damping_fraction",
    "linearised_quadratic_damping",
    "natural_frequency",
]


def _check_dofs(dofs):
    unknown = [d for d in dofs if d not in RIGID_BODY_DOFS]
    if unknown:
        raise ValueError(f"unknown dof names {unknown}: expected a subset of {list(RIGID_BODY_DOFS)}")
    return list(dofs)


def _matrix(values, dofs, name):
    return xr.DataArray(
        np.asarray(values, dtype=float), dims=("influenced_dof", "radiating_dof"),
        coords={"influenced_dof": list(dofs), "radiating_dof": list(dofs)}, name=name,
    )


@dataclass(frozen=True)
class MassModel:
    """Mass, centre of gravity and radii of gyration of a rigid body.

    Parameters
    ----------
    mass : float
        kg (per unit length for a 2D section).
    center_of_gravity : (float, float, float)
        (x, y, z) of G, m.
    radii_of_gyration : (float, float, float)
        (k_xx, k_yy, k_zz), m, about axes through ``radii_about``.
    radii_about : "cog" or (float, float, float)
        Point the radii are given about: ``"cog"`` (default), or a point such
        as the waterline origin (0, 0, 0) as papers often state them; they are
        converted to G with the parallel-axis theorem,
        k_G^2 = k_P^2 - (distance between the parallel axes)^2.
    """

    mass: float
    center_of_gravity: tuple = (0.0, 0.0, 0.0)
    radii_of_gyration: tuple = (0.0, 0.0, 0.0)
    radii_about: object = "cog"

    def __post_init__(self):
        if not (np.isfinite(self.mass) and self.mass > 0):
            raise ValueError(f"mass must be > 0 kg, got {self.mass!r}")
        k = np.asarray(self.radii_of_gyration, float)
        if k.shape != (3,) or np.any(k < 0) or not np.all(np.isfinite(k)):
            raise ValueError(f"radii_of_gyration must be three lengths >= 0 m, got {self.radii_of_gyration!r}")
        if np.asarray(self.center_of_gravity, float).shape != (3,):
            raise ValueError("center_of_gravity must be (x, y, z) in m")
        if not (isinstance(self.radii_about, str) and self.radii_about == "cog"):
            self.radii_at_cog()  # validates the conversion

    def radii_at_cog(self):
        """(k_xx, k_yy, k_zz) about axes through G, m."""
        k = np.asarray(self.radii_of_gyration, float)
        if isinstance(self.radii_about, str):
            if self.radii_about != "cog":
                raise ValueError(f"radii_about must be 'cog' or a point (x, y, z), got {self.radii_about!r}")
            return k
        d = np.asarray(self.center_of_gravity, float) - np.asarray(self.radii_about, float)
        shift = np.array([d[1] ** 2 + d[2] ** 2, d[0] ** 2 + d[2] ** 2, d[0] ** 2 + d[1] ** 2])
        k2 = k**2 - shift
        if np.any(k2 < -1e-12 * np.maximum(k**2, 1.0)):
            raise ValueError(
                f"radii of gyration {tuple(k)} about {self.radii_about} are smaller than the distance to G: inconsistent"
            )
        return np.sqrt(np.maximum(k2, 0.0))


def inertia_matrix(mass_model, rotation_center=(0.0, 0.0, 0.0), dofs=RIGID_BODY_DOFS):
    """6x6 rigid-body inertia matrix about ``rotation_center`` (Capytaine's ``inertia_matrix`` layout).

    M = [[m I, -m [r_G]x], [m [r_G]x, I_G - m [r_G]x [r_G]x]] with r_G = G - rotation_center.
    Returns a DataArray on (influenced_dof, radiating_dof) restricted to ``dofs``.
    """
    dofs = _check_dofs(dofs)
    m = float(mass_model.mass)
    r = np.asarray(mass_model.center_of_gravity, float) - np.asarray(rotation_center, float)
    k = mass_model.radii_at_cog()
    rx = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    full = np.zeros((6, 6))
    full[:3, :3] = m * np.eye(3)
    full[:3, 3:] = -m * rx
    full[3:, :3] = m * rx
    full[3:, 3:] = m * np.diag(k**2) - m * rx @ rx
    idx = [RIGID_BODY_DOFS.index(d) for d in dofs]
    return _matrix(full[np.ix_(idx, idx)], dofs, "inertia_matrix")


def hydrostatic_stiffness(*, waterplane_area, waterplane_center, waterplane_inertia, displaced_volume,
                          center_of_buoyancy, mass, center_of_gravity, rotation_center=(0.0, 0.0, 0.0),
                          rho=1000.0, g=9.81, dofs=RIGID_BODY_DOFS):
    """Linear hydrostatic-plus-gravity stiffness of a free-floating body, about ``rotation_center``.

    Parameters
    ----------
    waterplane_area : float
        A_w, m^2.
    waterplane_center : (float, float)
        Centre of flotation (x_F, y_F), m.
    waterplane_inertia : (float, float, float)
        (I_xx, I_yy, I_xy) = (∬ y^2, ∬ x^2, ∬ x y) over the waterplane, m^4, about the origin.
    displaced_volume : float
        V, m^3.
    center_of_buoyancy, center_of_gravity : (float, float, float)
        m.
    mass : float
        kg (need not equal rho V: the unbalanced part is simply not restored).

    Notes
    -----
    The standard small-angle result (e.g. Newman 1977, §6.16; the same terms as
    Capytaine's ``compute_hydrostatic_stiffness`` for a rigid body), with
    moments about the rotation centre c:
    C33 = rho g A_w; C34 = rho g ∬(y - c_y); C35 = -rho g ∬(x - c_x);
    C44 = rho g ∬(y - c_y)^2 + rho g V (z_B - c_z) - m g (z_G - c_z);
    C55 = rho g ∬(x - c_x)^2 + rho g V (z_B - c_z) - m g (z_G - c_z);
    C45 = -rho g ∬(x - c_x)(y - c_y); C46 = -rho g V (x_B - c_x) + m g (x_G - c_x);
    C56 = -rho g V (y_B - c_y) + m g (y_G - c_y).
    """
    cx, cy, cz = np.asarray(rotation_center, float)
    aw = float(waterplane_area)
    xf, yf = waterplane_center
    ixx, iyy, ixy = waterplane_inertia
    # waterplane moments about the rotation centre
    sy = aw * (yf - cy)
    sx = aw * (xf - cx)
    syy = ixx - 2 * cy * aw * yf + cy**2 * aw
    sxx = iyy - 2 * cx * aw * xf + cx**2 * aw
    sxy = ixy - cx * aw * yf - cy * aw * xf + cx * cy * aw
    xb, yb, zb = center_of_buoyancy
    xg, yg, zg = center_of_gravity
    v, m = float(displaced_volume), float(mass)
    c = np.zeros((6, 6))
    c[2, 2] = rho * g * aw
    c[2, 3] = c[3, 2] = rho * g * sy
    c[2, 4] = c[4, 2] = -rho * g * sx
    c[3, 3] = rho * g * syy + rho * g * v * (zb - cz) - m * g * (zg - cz)
    c[4, 4] = rho * g * sxx + rho * g * v * (zb - cz) - m * g * (zg - cz)
    c[3, 4] = c[4, 3] = -rho * g * sxy
    c[3, 5] = -rho * g * v * (xb - cx) + m * g * (xg - cx)
    c[4, 5] = -rho * g * v * (yb - cy) + m * g * (yg - cy)
    dofs = _check_dofs(dofs)
    idx = [RIGID_BODY_DOFS.index(d) for d in dofs]
    return _matrix(c[np.ix_(idx, idx)], dofs, "hydrostatic_stiffness")


def _as_matrix(value, dofs, name):
    """``value`` as a (influenced_dof, radiating_dof) matrix over ``dofs``, or a ValueError naming what is wrong."""
    if value is None:
        return xr.zeros_like(_matrix(np.zeros((len(dofs), len(dofs))), dofs, name))
    if isinstance(value, xr.DataArray):
        if not {"influenced_dof", "radiating_dof"} <= set(value.dims):
            raise ValueError(f"{name} must have dims (influenced_dof, radiating_dof), got {value.dims}")
        _check_dofs(list(value.influenced_dof.values) + list(value.radiating_dof.values))
        missing = [d for d in dofs if d not in value.influenced_dof.values or d not in value.radiating_dof.values]
        if missing:
            raise ValueError(f"{name} lacks the dataset's dof(s) {missing}")
        return value.sel(influenced_dof=dofs, radiating_dof=dofs)
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a numeric {len(dofs)} x {len(dofs)} matrix, got {value!r}") from exc
    if array.shape != (len(dofs), len(dofs)):
        raise ValueError(f"{name} must be {len(dofs)} x {len(dofs)} (dofs {', '.join(dofs)}), got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} has non-finite entries")
    return _matrix(array, dofs, name)


def rao(ds, *, inertia_matrix=None, hydrostatic_stiffness=None, additional_damping=None,
        mooring_stiffness=None):
    """Response amplitude operators of a rigid body from a hydrodynamic dataset.

    Parameters
    ----------
    ds : xarray.Dataset
        With ``added_mass``, ``radiation_damping`` on (omega, influenced_dof,
        radiating_dof) and ``excitation_force`` on (omega, wave_direction,
        influenced_dof) — Capytaine's layout — for any subset of Surge..Yaw.
    inertia_matrix, hydrostatic_stiffness : DataArray or array, optional
        Default: the dataset's variables of those names.
    additional_damping : DataArray, array or callable, optional
        Linear damping B_v (e.g. viscous roll damping); a callable
        ``f(omega) -> matrix`` for frequency-dependent values.
    mooring_stiffness : DataArray or array, optional

    Returns
    -------
    xarray.DataArray
        ``RAO`` on (omega, wave_direction, radiating_dof), complex, per unit
        wave amplitude (m/m, rad/m), the same layout as Capytaine's ``rao``.
    """
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        if name not in ds:
            raise ValueError(f"dataset has no {name!r}: cannot compute RAOs")
    dofs = _check_dofs(list(ds.radiating_dof.values))
    if list(ds.influenced_dof.values) != dofs:
        ds = ds.sel(influenced_dof=dofs)
    m = _as_matrix(inertia_matrix if inertia_matrix is not None else ds.get("inertia_matrix"), dofs, "inertia_matrix")
    c = _as_matrix(hydrostatic_stiffness if hydrostatic_stiffness is not None else ds.get("hydrostatic_stiffness"), dofs, "hydrostatic_stiffness")
    if inertia_matrix is None and "inertia_matrix" not in ds:
        raise ValueError("no inertia matrix: pass inertia_matrix= or add one to the dataset")
    cm = _as_matrix(mooring_stiffness, dofs, "mooring_stiffness")
    omega = ds.omega.values
    if np.any(omega <= 0):
        raise ValueError("RAOs need omega > 0")
    a = ds.added_mass.transpose("omega", "influenced_dof", "radiating_dof").values
    b = ds.radiation_damping.transpose("omega", "influenced_dof", "radiating_dof").values
    if callable(additional_damping):
        bv = np.stack([np.asarray(additional_damping(w), float) for w in omega])
    else:
        bv = np.broadcast_to(_as_matrix(additional_damping, dofs, "additional_damping").values, a.shape)
    w = omega[:, None, None]
    lhs = -(w**2) * (m.values + a) - 1j * w * (b + bv) + (c.values + cm.values)
    f = ds.excitation_force.transpose("omega", "wave_direction", "influenced_dof").values
    xi = np.linalg.solve(lhs[:, None, :, :], f[..., None])[..., 0]
    out = xr.DataArray(
        xi, dims=("omega", "wave_direction", "radiating_dof"),
        coords={"omega": ds.omega, "wave_direction": ds.wave_direction, "radiating_dof": dofs}, name="RAO",
        attrs={"long_name": "Response amplitude operator", "units": "m/m or rad/m"},
    )
    if "rotation_center" in ds.attrs or "rotation_center" in ds:
        out.attrs["rotation_center"] = str(np.asarray(ds.get("rotation_center", ds.attrs.get("rotation_center"))).tolist())
    return out


def translation_matrix(from_point, to_point):
    """6x6 T with xi_from = T xi_to for small rigid motions (Surge..Yaw).

    u(P_from) = u(P_to) + theta x (P_from - P_to).  Coefficient matrices
    transform as A_to = T^T A_from T, forces as F_to = T^T F_from (moments
    re-taken about the new point), motions as xi_to = T^{-1} xi_from.
    """
    d = np.asarray(from_point, float) - np.asarray(to_point, float)
    dx = np.array([[0, -d[2], d[1]], [d[2], 0, -d[0]], [-d[1], d[0], 0]])
    t = np.eye(6)
    t[:3, 3:] = -dx
    return t


def transfer_reference_point(ds, from_point, to_point):
    """Coefficients, forces and RAOs of a 6-dof dataset moved from one reference point to another.

    Transforms ``added_mass``, ``radiation_damping``, ``hydrostatic_stiffness``,
    ``inertia_matrix`` (T^T X T), the force variables (T^T F) and ``RAO``
    (T^{-1} xi) where present; the dataset must have all six dofs in
    Capytaine's order.  ``attrs["rotation_center"]`` records the new point.
    """
    for dim in ("influenced_dof", "radiating_dof"):
        if dim in ds.dims and list(ds[dim].values) != list(RIGID_BODY_DOFS):
            raise ValueError("transfer_reference_point needs all six dofs Surge..Yaw in order")
    t = translation_matrix(from_point, to_point)
    out = ds.copy()
    for name in ("added_mass", "radiation_damping", "hydrostatic_stiffness", "inertia_matrix"):
        if name in ds:
            da = ds[name]
            other = [d for d in da.dims if d not in ("influenced_dof", "radiating_dof")]
            v = da.transpose(*other, "influenced_dof", "radiating_dof").values
            out[name] = (tuple(other) + ("influenced_dof", "radiating_dof"), t.T @ v @ t, da.attrs)
    for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        if name in ds:
            da = ds[name]
            other = [d for d in da.dims if d != "influenced_dof"]
            v = da.transpose(*other, "influenced_dof").values
            out[name] = (tuple(other) + ("influenced_dof",), v @ t, da.attrs)
    if "RAO" in ds:
        da = ds["RAO"]
        other = [d for d in da.dims if d != "radiating_dof"]
        v = da.transpose(*other, "radiating_dof").values
        out["RAO"] = (tuple(other) + ("radiating_dof",), v @ np.linalg.inv(t).T, da.attrs)
    out.attrs["rotation_center"] = str(np.asarray(to_point, float).tolist())
    return out


def critical_damping_fraction(ds, dof, fraction, *, inertia_matrix, hydrostatic_stiffness):
    """Linear damping B_v(omega) = 2 zeta sqrt(C (M + A(omega))) on one dof, as a callable for :func:`rao`.

    The usual way to add viscous roll (or pitch) damping to sharp-bilge
    barges: ``fraction`` zeta of critical damping, evaluated with the added
    mass at each frequency.
    """
    if not 0 <= fraction < 1:
        raise ValueError(f"fraction of critical damping must be in [0, 1), got {fraction!r}")
    dofs = _check_dofs(list(ds.radiating_dof.values))
    i = dofs.index(_check_dofs([dof])[0])
    m = _as_matrix(inertia_matrix, dofs, "inertia_matrix").values[i, i]
    c = _as_matrix(hydrostatic_stiffness, dofs, "hydrostatic_stiffness").values[i, i]
    if c <= 0:
        raise ValueError(f"no positive restoring in {dof}: critical damping undefined")
    a_ii = ds.added_mass.sel(influenced_dof=dof, radiating_dof=dof)

    def damping(omega):
        out = np.zeros((len(dofs), len(dofs)))
        out[i, i] = 2 * fraction * np.sqrt(c * (m + float(a_ii.sel(omega=omega))))
        return out

    return damping


def linearised_quadratic_damping(amplitude, omega, quadratic_coefficient):
    """Equivalent linear damping of a quadratic damping force B_q |v| v (Lorentz / Krylov-Bogoliubov).

    B_eq = 8 / (3 pi) * omega * |xi| * B_q for a harmonic motion of amplitude
    |xi| (m or rad) at ``omega`` (rad/s): the linear damping that dissipates the
    same energy per cycle.
    """
    if quadratic_coefficient < 0:
        raise ValueError("quadratic damping coefficient must be >= 0")
    return 8.0 / (3.0 * np.pi) * np.asarray(omega) * np.abs(amplitude) * quadratic_coefficient


def natural_frequency(ds, dof, *, inertia_matrix, hydrostatic_stiffness=None):
    """Undamped natural frequency of one dof: the lowest root of C - omega^2 (M + A(omega)) = 0, rad/s.

    The uncoupled resonance of ``dof`` (its diagonal terms only), with the
    frequency-dependent added mass interpolated by a cubic spline on the
    dataset's ``omega`` grid; the root is found by Brent's method inside the
    first grid interval where the sign changes.  This is the resonance
    frequency the workbook compares between methods (paper A §3: eqs. 19 vs
    full 3D), less sensitive to the damping than the peak of an RAO.

    Parameters
    ----------
    ds : xarray.Dataset
        ``added_mass`` on (omega, influenced_dof, radiating_dof), at least
        four frequencies, and ``hydrostatic_stiffness`` unless given.
    dof : str
        ``"Heave"``, ``"Roll"`` or ``"Pitch"`` (any dof with restoring).
    inertia_matrix, hydrostatic_stiffness : xarray.DataArray or ndarray
        (dof x dof) M in kg, kg m^2 and C in N/m, N m/rad (default: the dataset's).

    Returns
    -------
    float
        rad/s.

    Raises
    ------
    ValueError
        Unknown dof, no positive restoring, or no root inside the grid.
    """
    from scipy.interpolate import CubicSpline
    from scipy.optimize import brentq

    dofs = _check_dofs(list(ds.radiating_dof.values))
    i = dofs.index(_check_dofs([dof])[0])
    if hydrostatic_stiffness is None:
        hydrostatic_stiffness = ds.hydrostatic_stiffness
    m = _as_matrix(inertia_matrix, dofs, "inertia_matrix").values[i, i]
    c = _as_matrix(hydrostatic_stiffness, dofs, "hydrostatic_stiffness").values[i, i]
    if c <= 0:
        raise ValueError(f"no positive restoring in {dof}: no natural frequency")
    a = ds.added_mass.sel(influenced_dof=dof, radiating_dof=dof).transpose("omega", ...)
    w = a.omega.values
    if w.size < 4:
        raise ValueError(f"natural_frequency needs at least 4 frequencies, got {w.size}")
    spline = CubicSpline(w, np.squeeze(a.values))

    def residual(x):
        return c - x**2 * (m + spline(x))

    f = residual(w)
    sign_change = np.nonzero(np.sign(f[:-1]) != np.sign(f[1:]))[0]
    if sign_change.size == 0:
        raise ValueError(f"{dof}: no natural frequency in omega = [{w[0]:g}, {w[-1]:g}] rad/s")
    j = sign_change[0]
    return float(brentq(residual, w[j], w[j + 1], xtol=1e-12))
