"""Linear (Airy) waves: dispersion relation and incident-wave kinematics.

Conventions (the workbook's, identical to Capytaine's): complex amplitudes
multiply ``exp(-i omega t)``; z points up with z = 0 on the mean free surface
and the sea bed at z = -water_depth; ``wave_direction`` beta is the direction
of propagation in radians measured from +x towards +y, so the incident
elevation is ``eta = A exp(i k (x cos beta + y sin beta))``.
"""

import logging

import numpy as np

from .constants import G

LOG = logging.getLogger(__name__)

__all__ = [
    "wavenumber",
    "angular_frequency",
    "evanescent_wavenumbers",
    "wavelength",
    "wave_period",
    "phase_velocity",
    "group_velocity",
    "airy_waves_potential",
    "airy_waves_velocity",
    "airy_waves_pressure",
    "airy_waves_free_surface_elevation",
    "check_omega",
    "check_water_depth",
    "check_wave_direction",
]

_MAX_NEWTON = 60


def _as_float_array(value, name, unit):
    """``value`` as a float array; strings and booleans are refused (numpy would convert ``"0.5"`` and ``True``)."""
    raw = np.asarray(value)
    if raw.dtype.kind in "USb" or (raw.dtype.kind == "O" and any(isinstance(v, (str, bytes, bool)) for v in raw.ravel())):
        raise ValueError(f"{name} must be a number or an array of numbers ({unit}), got {value!r}")
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a number or an array of numbers ({unit}), got {value!r}") from exc


def check_omega(omega, name="omega"):
    """Return ``omega`` as a float array, raising ``ValueError`` if any value is not finite and > 0."""
    omega = _as_float_array(omega, name, "rad/s")
    if np.any(~np.isfinite(omega)) or np.any(omega <= 0.0):
        raise ValueError(f"{name} must be finite and > 0 rad/s, got {omega!r}")
    return omega


def check_water_depth(water_depth, name="water_depth"):
    """Return ``water_depth`` as a float array, raising ``ValueError`` unless > 0 (``np.inf`` allowed)."""
    water_depth = _as_float_array(water_depth, name, "m")
    if np.any(np.isnan(water_depth)) or np.any(water_depth <= 0.0):
        raise ValueError(f"{name} must be > 0 m (np.inf for deep water), got {water_depth!r}")
    return water_depth


def check_wave_direction(wave_direction):
    """``wave_direction`` as a non-empty 1-D float array, rad; ValueError if not finite or beyond 2 pi (degrees?)."""
    beta = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    if beta.ndim != 1 or beta.size == 0 or not np.all(np.isfinite(beta)):
        raise ValueError(f"wave_direction must be finite (rad), got {wave_direction!r}")
    if np.any(np.abs(beta) > 2 * np.pi + 1e-12):
        raise ValueError(f"|wave_direction| > 2 pi: {beta.tolist()} -- wave_direction is in radians "
                         "(degrees given by mistake? use np.radians)")
    return beta


def _check_g(g):
    if not (np.isfinite(g) and g > 0):
        raise ValueError(f"g must be finite and > 0 m/s^2, got {g!r}")
    return float(g)


def wavenumber(omega, water_depth=np.inf, g=G):
    """Real root k of the dispersion relation ``omega**2 = g k tanh(k d)``.

    Parameters
    ----------
    omega : array_like
        Angular frequency, rad/s, > 0.
    water_depth : array_like, default ``np.inf``
        Water depth d, m, > 0; ``np.inf`` gives the exact deep-water branch
        ``k = omega**2 / g``.  Broadcast against ``omega``.
    g : float, default 9.81
        Acceleration of gravity, m/s^2.

    Returns
    -------
    numpy.ndarray or float
        Wavenumber k, rad/m.  Relative residual of the dispersion relation
        below 1e-12 for k d from 1e-4 to 1e3.

    Notes
    -----
    Newton iteration on ``f(x) = x tanh x - y`` with ``x = k d`` and
    ``y = omega**2 d / g``, started from Eckart's (1952) approximation
    ``x0 = y / sqrt(tanh y)`` (within 5 % everywhere), which makes the
    iteration converge in a few steps from the shallow to the deep limit.
    """
    omega = check_omega(omega)
    water_depth = check_water_depth(water_depth)
    g = _check_g(g)
    omega, water_depth = np.broadcast_arrays(omega, water_depth)
    shape = omega.shape
    omega, water_depth = omega.ravel(), water_depth.ravel()
    with np.errstate(over="ignore"):
        k = omega**2 / g  # deep water, exact
    finite = np.isfinite(water_depth)
    if np.any(finite):
        d = water_depth[finite]
        w = omega[finite]
        with np.errstate(over="ignore", under="ignore"):
            y = w**2 * d / g
        # y > 40: tanh(y) = 1 to double precision, k d = y exactly; y < 1e-10: the shallow-water limit
        # k = omega / sqrt(g d) (1 + y / 6) to double precision, computed from omega so that y may underflow
        deep, shallow = y > 40.0, y < 1e-10
        middle = ~(deep | shallow)
        x = np.empty_like(y)
        x[deep] = y[deep]
        x[shallow] = w[shallow] * np.sqrt(d[shallow] / g) * (1.0 + y[shallow] / 6.0)
        xm, ym = y[middle] / np.sqrt(np.tanh(y[middle])), y[middle]
        for _ in range(_MAX_NEWTON):
            t = np.tanh(xm)
            f = xm * t - ym
            dx = f / (t + xm * (1.0 - t * t))
            xm = xm - dx
            if np.all(np.abs(dx) <= 1e-15 * xm):
                break
        x[middle] = xm
        k[finite] = x / d
    if not np.all(np.isfinite(k)):
        raise ValueError(f"omega = {float(omega[~np.isfinite(k)].max()):.3g} rad/s is too large: the wavenumber "
                         "overflows double precision")
    if np.any(k <= 0.0):
        raise ValueError(f"omega = {float(omega[k <= 0.0].min()):.3g} rad/s is too small: the wavenumber "
                         "underflows double precision")
    k = k.reshape(shape)
    return k[()] if k.ndim == 0 else k


def evanescent_wavenumbers(omega, water_depth, n, g=G):
    """First ``n`` positive roots kappa_m of ``omega**2 = -g kappa tan(kappa d)``.

    They are the evanescent modes ``cos(kappa_m (z + d)) exp(-kappa_m |x|)`` of
    eigenfunction expansions and finite-depth Green functions (John 1950).

    Parameters
    ----------
    omega : float
        Angular frequency, rad/s, > 0.
    water_depth : float
        Finite water depth d, m, > 0.
    n : int
        Number of roots wanted, >= 0.
    g : float, default 9.81
        Acceleration of gravity, m/s^2.

    Returns
    -------
    numpy.ndarray, shape (n,)
        kappa_m, rad/m, increasing; kappa_m d lies in ((m - 1/2) pi, m pi).

    Notes
    -----
    With ``x = kappa d`` and ``y = omega**2 d / g`` the root of the m-th branch
    is that of ``f(x) = x tan x + y``, increasing on ((m - 1/2) pi, m pi); a
    Newton iteration kept inside a shrinking bracket (bisection fallback) finds it.
    """
    omega = float(check_omega(omega))
    water_depth = float(check_water_depth(water_depth))
    if not np.isfinite(water_depth):
        raise ValueError("evanescent_wavenumbers needs a finite water_depth")
    n = int(n)
    if n < 0:
        raise ValueError(f"n must be >= 0, got {n}")
    g = _check_g(g)
    y = omega**2 * water_depth / g
    m = np.arange(1, n + 1, dtype=float)
    lo = (m - 0.5) * np.pi
    hi = m * np.pi
    # asymptotic start x ~ m pi - y / (m pi), clipped into the bracket
    x = np.clip(hi - y / hi, lo + 1e-3 * (hi - lo), hi - 1e-12 * hi)
    for _ in range(4 * _MAX_NEWTON):
        t = np.tan(x)
        f = x * t + y  # increasing on the bracket: -inf at lo, y at hi
        lo = np.where(f < 0, x, lo)
        hi = np.where(f > 0, x, hi)
        x_new = x - f / (t + x * (1.0 + t * t))
        bad = (x_new <= lo) | (x_new >= hi) | ~np.isfinite(x_new)
        x_new = np.where(bad, 0.5 * (lo + hi), x_new)
        if np.all(np.abs(x_new - x) <= 4e-16 * x_new):
            x = x_new
            break
        x = x_new
    return x / water_depth


def angular_frequency(k, water_depth=np.inf, g=G):
    """Angular frequency omega, rad/s, of waves of wavenumber ``k`` (rad/m): the dispersion relation
    ``omega**2 = g k tanh(k d)`` solved for omega (explicit; deep water ``omega**2 = g k``).

    The inverse of :func:`wavenumber`.  Waves of length lambda: ``angular_frequency(2 * np.pi / lambda)``.

    Parameters
    ----------
    k : array_like
        Wavenumber, rad/m, finite and >= 0.
    water_depth : float, default inf
        Depth d, m (a scalar; inf for deep water).
    g : float
        Acceleration of gravity, m/s^2.
    """
    k = np.asarray(k, float)
    if np.any(~np.isfinite(k)) or np.any(k < 0):
        raise ValueError("the wavenumber k (rad/m) must be finite and >= 0")
    return np.sqrt(g * k * (np.tanh(k * water_depth) if np.isfinite(water_depth) else 1.0))


def wavelength(omega, water_depth=np.inf, g=G):
    """Wavelength 2 pi / k, m, of a wave of angular frequency ``omega`` (rad/s)."""
    return 2 * np.pi / wavenumber(omega, water_depth, g)


def wave_period(omega):
    """Wave period 2 pi / omega, s."""
    return 2 * np.pi / check_omega(omega)


def phase_velocity(omega, water_depth=np.inf, g=G):
    """Phase velocity omega / k, m/s."""
    return check_omega(omega) / wavenumber(omega, water_depth, g)


def group_velocity(omega, water_depth=np.inf, g=G):
    """Group velocity ``c_g = (omega / 2k) (1 + 2kd / sinh 2kd)``, m/s (deep water: omega / 2k)."""
    omega = check_omega(omega)
    k = wavenumber(omega, water_depth, g)
    kd = k * np.asarray(water_depth, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):
        factor = np.where(kd < 350.0, 2 * kd / np.sinh(np.minimum(2 * kd, 700.0)), 0.0)
    return 0.5 * omega / k * (1.0 + factor)


def _depth_profiles(k, z, water_depth):
    """Return cosh(k(z+d))/cosh(kd) and sinh(k(z+d))/cosh(kd), overflow-free; exp(kz) in deep water."""
    z = np.asarray(z, dtype=float)
    if np.any(z > 1e-9 * max(1.0, np.max(np.abs(z), initial=0.0))):
        raise ValueError("incident-wave kinematics are defined for z <= 0 (below the mean free surface)")
    ekz = np.exp(k * z)
    if not np.isfinite(water_depth):
        return ekz, ekz
    if np.any(z < -water_depth * (1 + 1e-12)):
        raise ValueError(f"points below the sea bed z = -{water_depth} m")
    e2 = np.exp(-2 * k * (z + water_depth))
    e2d = np.exp(-2 * k * water_depth)
    return ekz * (1 + e2) / (1 + e2d), ekz * (1 - e2) / (1 + e2d)


def airy_waves_potential(x, y, z, omega, wave_direction=0.0, water_depth=np.inf, g=G, amplitude=1.0):
    """Incident velocity potential, m^2/s, of a regular Airy wave (e^{-i omega t}).

    ``phi = -i g A / omega * cosh(k(z+d))/cosh(kd) * exp(i k (x cos beta + y sin beta))``,
    the same expression as Capytaine's ``airy_waves_potential``; the elevation
    is ``eta = i omega / g * phi(z=0)``.

    Parameters
    ----------
    x, y, z : array_like
        Field point, m (z <= 0).
    omega : float
        Angular frequency, rad/s.
    wave_direction : float, default 0
        Direction of propagation beta, rad.
    water_depth : float, default ``np.inf``
        m.
    g : float, default 9.81
        m/s^2.
    amplitude : float, default 1
        Wave amplitude A, m.
    """
    k = wavenumber(omega, water_depth, g)
    ch, _ = _depth_profiles(k, z, water_depth)
    phase = np.exp(1j * k * (np.asarray(x) * np.cos(wave_direction) + np.asarray(y) * np.sin(wave_direction)))
    return -1j * g * amplitude / omega * ch * phase


def airy_waves_velocity(x, y, z, omega, wave_direction=0.0, water_depth=np.inf, g=G, amplitude=1.0):
    """Incident fluid velocity (u, v, w), m/s, as an array with a last axis of length 3."""
    k = wavenumber(omega, water_depth, g)
    ch, sh = _depth_profiles(k, z, water_depth)
    phase = np.exp(1j * k * (np.asarray(x) * np.cos(wave_direction) + np.asarray(y) * np.sin(wave_direction)))
    pre = -1j * g * amplitude / omega * phase
    u = pre * ch * 1j * k * np.cos(wave_direction)
    v = pre * ch * 1j * k * np.sin(wave_direction)
    w = pre * sh * k
    return np.stack(np.broadcast_arrays(u, v, w), axis=-1)


def airy_waves_pressure(x, y, z, omega, wave_direction=0.0, water_depth=np.inf, g=G, amplitude=1.0, rho=1000.0):
    """Linear dynamic pressure ``p = i omega rho phi``, Pa (hydrostatic part excluded)."""
    return 1j * omega * rho * airy_waves_potential(x, y, z, omega, wave_direction, water_depth, g, amplitude)


def airy_waves_free_surface_elevation(x, y, omega, wave_direction=0.0, water_depth=np.inf, g=G, amplitude=1.0):
    """Incident free-surface elevation ``eta = A exp(i k (x cos beta + y sin beta))``, m."""
    k = wavenumber(omega, water_depth, g)
    return amplitude * np.exp(1j * k * (np.asarray(x) * np.cos(wave_direction) + np.asarray(y) * np.sin(wave_direction)))


def dispersion_table(omega, water_depth, g=G):
    """Wavenumber, wavelength, phase and group velocity on a grid of frequencies and depths.

    Parameters
    ----------
    omega : array_like
        Angular frequencies, rad/s.
    water_depth : array_like
        Water depths, m (``np.inf`` allowed).
    g : float, default 9.81
        m/s^2.

    Returns
    -------
    xarray.Dataset
        ``wavenumber``, ``wavelength``, ``phase_velocity``, ``group_velocity``
        on (``omega``, ``water_depth``), finalised in the project schema.
    """
    import xarray as xr

    from .io import finalize_dataset

    omega = np.atleast_1d(check_omega(omega))
    depth = np.atleast_1d(check_water_depth(water_depth))
    w, d = np.meshgrid(omega, depth, indexing="ij")
    k = wavenumber(w, d, g)
    cg = group_velocity(w, d, g)
    ds = xr.Dataset(
        {
            "wavenumber": (("omega", "water_depth"), k),
            "wavelength": (("omega", "water_depth"), 2 * np.pi / k),
            "phase_velocity": (("omega", "water_depth"), w / k),
            "group_velocity": (("omega", "water_depth"), cg),
        },
        coords={"omega": omega, "water_depth": depth, "g": g},
    )
    return finalize_dataset(ds, method="linear (Airy) wave theory",
                            parameters={"omega": omega, "water_depth": depth, "g": g})


def kinematics_profile(omega, water_depth, n_z=50, g=G):
    """Amplitudes of horizontal and vertical incident-wave velocity and dynamic pressure over depth.

    Per unit wave amplitude, at the crest line x = y = 0 of a wave travelling
    along +x, on ``n_z`` levels from the sea bed (or ``-wavelength`` in deep
    water) to the free surface.

    Returns
    -------
    xarray.Dataset
        ``horizontal_velocity``, ``vertical_velocity`` (1/s) and
        ``pressure_amplitude`` (Pa/m, rho = 1000 kg/m^3) on (``omega``, ``z``);
        ``z`` is made relative, ``z_over_depth`` in [-1, 0].
    """
    import xarray as xr

    from .io import finalize_dataset

    omega = np.atleast_1d(check_omega(omega))
    water_depth = float(check_water_depth(water_depth))
    bottom = water_depth if np.isfinite(water_depth) else float(wavelength(omega.min(), np.inf, g))
    s = np.linspace(-1.0, 0.0, int(n_z))
    z = s * bottom
    vel = np.stack([airy_waves_velocity(0.0, 0.0, z, w, 0.0, water_depth, g) for w in omega])
    p = np.stack([airy_waves_pressure(0.0, 0.0, z, w, 0.0, water_depth, g) for w in omega])
    ds = xr.Dataset(
        {
            "horizontal_velocity": (("omega", "z_over_depth"), np.abs(vel[..., 0]), {"long_name": "Horizontal velocity amplitude per unit wave amplitude", "units": "1/s"}),
            "vertical_velocity": (("omega", "z_over_depth"), np.abs(vel[..., 2]), {"long_name": "Vertical velocity amplitude per unit wave amplitude", "units": "1/s"}),
            "pressure_amplitude": (("omega", "z_over_depth"), np.abs(p)),
        },
        coords={"omega": omega, "z_over_depth": s, "water_depth": water_depth, "g": g},
    )
    ds["z_over_depth"].attrs = {"long_name": "z / depth" if np.isfinite(water_depth) else "z / longest wavelength", "units": "1"}
    return finalize_dataset(ds, method="linear (Airy) wave theory",
                            parameters={"omega": omega, "water_depth": water_depth, "n_z": int(n_z), "g": g})
