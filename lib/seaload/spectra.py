"""Wave spectra and short-term (Gaussian, narrow-band) response statistics.

Conventions: angular frequency ``omega`` in rad/s; one-sided spectral density
``S(omega)`` in m^2 s/rad, so that the variance of the surface elevation is
``m0 = int S d omega``; spectral moments ``m_n = int omega**n S d omega``;
significant wave height ``Hs = 4 sqrt(m0)``; ``wave_direction`` is the
direction of propagation, rad (as in :mod:`seaload.waves`).

Periods of the two-parameter Pierson-Moskowitz (Bretschneider / ISSC) spectrum:

* ``T1 = 2 pi m0 / m1`` -- mean period (the ISSC 1964/1967 parameter);
* ``Tz = 2 pi sqrt(m0 / m2)`` -- mean zero-upcrossing period;
* ``Tp = 2 pi / omega_p`` -- peak period.

A response with complex transfer function ``H`` per unit wave amplitude has
the spectrum ``|H|^2 S``; its "significant" (crest-to-trough) value is
``4 sigma = 4 sqrt(m0)``, the short-term response operator of Carlsen &
Mathisen's GVA 4000 paper (the workbook's paper C).

References
----------
.. [1] ISSC (1964, 1967), Proc. 2nd and 3rd International Ship Structures
   Congress, Committee 1 "Environmental conditions" (the "ISSC spectrum").
.. [2] Pierson, W.J. & Moskowitz, L. (1964), "A proposed spectral form for
   fully developed wind seas", J. Geophys. Res. 69(24), 5181-5190.
.. [3] Hasselmann, K. et al. (1973), "Measurements of wind-wave growth and
   swell decay during the Joint North Sea Wave Project (JONSWAP)",
   Dtsch. Hydrogr. Z. Suppl. A8(12).
.. [4] Longuet-Higgins, M.S., Cartwright, D.E. & Smith, N.D. (1963),
   "Observations of the directional spectrum of sea waves using the motions
   of a floating buoy", Ocean Wave Spectra, Prentice-Hall, 111-136
   (the cos-2s spreading function).
.. [5] DNV-RP-C205 (2021), "Environmental conditions and environmental
   loads", sections 3.5.5 (PM / JONSWAP) and 3.5.8 (directional spreading).
.. [6] Price, W.G. & Bishop, R.E.D. (1974), "Probabilistic Theory of Ship
   Dynamics", Chapman & Hall (response spectra and moments).
"""

import numpy as np
import xarray as xr
from scipy import integrate
from scipy.special import gamma as gamma_fn
from scipy.special import gammaln

from .waves import check_omega

__all__ = [
    "pm_periods",
    "issc_spectrum",
    "jonswap_spectrum",
    "spectral_moment",
    "spreading_function",
    "spreading_normalisation",
    "response_statistics",
    "significant_response_curve",
]


# --------------------------------------------------------------------------- checks


def _check_positive_scalar(value, name, unit):
    """Return ``value`` as a float, raising ``ValueError`` unless it is a finite scalar > 0."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite number > 0 {unit}, got {value!r}") from None
    if arr.ndim != 0 or not np.isfinite(arr) or arr <= 0.0:
        raise ValueError(f"{name} must be a finite scalar > 0 {unit}, got {value!r}")
    return float(arr)


def _check_finite_scalar(value, name):
    """Return ``value`` as a float, raising ``ValueError`` unless it is a finite scalar (an angle, rad)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite number (rad), got {value!r}") from None
    if arr.ndim != 0 or not np.isfinite(arr):
        raise ValueError(f"{name} must be a finite scalar (rad), got {value!r}")
    return float(arr)


def _check_grid(omega, name="omega"):
    """Return a 1-D, strictly increasing, positive frequency grid (>= 2 points)."""
    omega = check_omega(omega, name)
    if omega.ndim != 1 or omega.size < 2:
        raise ValueError(f"{name} must be a 1-D grid of at least 2 frequencies, got shape {omega.shape}")
    if np.any(np.diff(omega) <= 0.0):
        raise ValueError(f"{name} must be strictly increasing")
    return omega


# ------------------------------------------------------------ Pierson-Moskowitz / ISSC


def _pm_period_factors():
    """Periods of ``S = A w^-5 exp(-B w^-4)`` as ``T = 2 pi kappa / B**(1/4)``: the kappa's.

    From ``m_n = (A/4) B**((n-4)/4) Gamma(1 - n/4)``:
    ``T1 = 2 pi m0/m1 = 2 pi B**-1/4 Gamma(1)/Gamma(3/4)``,
    ``Tz = 2 pi sqrt(m0/m2) = 2 pi B**-1/4 sqrt(Gamma(1)/Gamma(1/2))``, and the peak
    ``dS/dw = 0 <=> w_p**4 = 4B/5`` gives ``Tp = 2 pi B**-1/4 (5/4)**(1/4)``.
    """
    return {
        "t1": gamma_fn(1.0) / gamma_fn(0.75),
        "tz": np.sqrt(gamma_fn(1.0) / gamma_fn(0.5)),
        "tp": 1.25**0.25,
    }


def _pm_which_period(t1, tz, tp):
    """Return ``(name, value)`` of the one period given, validating it."""
    given = {k: v for k, v in (("t1", t1), ("tz", tz), ("tp", tp)) if v is not None}
    if len(given) != 1:
        raise ValueError(
            "exactly one of t1 (mean period), tz (zero-crossing period) or tp (peak period) "
            f"must be given, got {sorted(given) or 'none'}"
        )
    (name, value), = given.items()
    return name, _check_positive_scalar(value, name, "s")


def pm_periods(*, t1=None, tz=None, tp=None):
    """Mean, zero-crossing and peak periods of the Pierson-Moskowitz (ISSC) spectrum.

    The single place where the periods of the two-parameter Pierson-Moskowitz /
    Bretschneider / ISSC spectrum are converted into one another; the ratios
    are exact (Gamma-function moments), not the rounded ``Tp = 1.296 T1 =
    1.408 Tz`` of the literature.

    Parameters
    ----------
    t1, tz, tp : float, keyword-only
        Exactly one of: mean period ``T1 = 2 pi m0/m1``, zero-upcrossing period
        ``Tz = 2 pi sqrt(m0/m2)`` or peak period ``Tp = 2 pi/omega_p``, s, > 0.

    Returns
    -------
    dict
        ``{"t1": T1, "tz": Tz, "tp": Tp}``, s.

    Notes
    -----
    For ``S = A omega^-5 exp(-B omega^-4)``,
    ``m_n = (A/4) B^((n-4)/4) Gamma(1 - n/4)`` (substitute ``u = B omega^-4``), hence
    ``T1 = 2 pi B^-1/4 / Gamma(3/4)``, ``Tz = 2 pi B^-1/4 pi^-1/4`` and
    ``Tp = 2 pi B^-1/4 (5/4)^1/4``: ``Tp/T1 = (5/4)^1/4 Gamma(3/4) = 1.2957`` and
    ``Tp/Tz = (5 pi/4)^1/4 = 1.4077``.  See [1]_, [5]_ (section 3.5.5).
    """
    name, value = _pm_which_period(t1, tz, tp)
    factors = _pm_period_factors()
    scale = value / factors[name]  # = 2 pi / B**(1/4)
    return {key: float(scale * kappa) for key, kappa in factors.items()}


def _pm_coefficients(hs, t1, tz, tp):
    """``(A, B)`` of ``S = A w^-5 exp(-B w^-4)`` with ``m0 = A/(4B) = hs**2/16``."""
    hs = _check_positive_scalar(hs, "hs", "m")
    tp = pm_periods(t1=t1, tz=tz, tp=tp)["tp"]
    omega_p = 2 * np.pi / tp
    b = 1.25 * omega_p**4
    a = b * hs**2 / 4.0
    return a, b


def issc_spectrum(omega, hs, *, t1=None, tz=None, tp=None):
    """ISSC (two-parameter Pierson-Moskowitz, Bretschneider) wave spectrum.

    ``S(omega) = A / omega^5 exp(-B / omega^4)``, with A and B fixed by the
    significant wave height and one characteristic period.

    Parameters
    ----------
    omega : array_like
        Angular frequency, rad/s, > 0.
    hs : float
        Significant wave height ``Hs = 4 sqrt(m0)``, m, > 0.
    t1, tz, tp : float, keyword-only
        Exactly one of the mean period ``T1 = 2 pi m0/m1`` (the ISSC
        parameter), the zero-upcrossing period ``Tz = 2 pi sqrt(m0/m2)`` or the
        peak period ``Tp``, s, > 0 (converted by :func:`pm_periods`).

    Returns
    -------
    numpy.ndarray
        Spectral density, m^2 s/rad, same shape as ``omega``.

    Notes
    -----
    With ``omega_p = 2 pi/Tp``: ``B = 5/4 omega_p^4`` and ``A = B Hs^2/4``
    (exact ``m0 = A/(4B)``).  In terms of T1 this is the ISSC form
    ``S = 0.1107 Hs^2 (2 pi/T1)^4 omega^-5 exp(-0.4435 (2 pi/T1)^4 omega^-4)``,
    usually quoted with the rounded coefficients 0.11 and 0.44 [1]_, [2]_, [5]_.
    """
    omega = check_omega(omega)
    a, b = _pm_coefficients(hs, t1, tz, tp)
    return a / omega**5 * np.exp(-b / omega**4)


# ----------------------------------------------------------------------------- JONSWAP


def _jonswap_shape(x, gamma, sigma_a, sigma_b):
    """Peak-enhancement factor ``gamma**r`` at ``x = omega/omega_p``."""
    sigma = np.where(x <= 1.0, sigma_a, sigma_b)
    return gamma ** np.exp(-((x - 1.0) ** 2) / (2.0 * sigma**2))


def _jonswap_normalisation(gamma, sigma_a, sigma_b):
    """Factor N with ``int N S_PM gamma^r d omega = int S_PM d omega`` (grid-independent).

    In ``x = omega/omega_p`` the PM shape is ``x^-5 exp(-5/4 x^-4)`` whose integral
    is exactly 1/5; only the peak-enhancement correction ``S_PM (gamma^r - 1)``,
    which decays like a Gaussian about x = 1, is integrated numerically
    (adaptive quadrature, relative error ~1e-12).
    """

    def correction(x):
        return x**-5 * np.exp(-1.25 * x**-4) * (_jonswap_shape(x, gamma, sigma_a, sigma_b) - 1.0)

    lower, _ = integrate.quad(correction, 0.0, 1.0, epsabs=0.0, epsrel=1e-12, limit=200)
    upper, _ = integrate.quad(correction, 1.0, np.inf, epsabs=0.0, epsrel=1e-12, limit=200)
    return 0.2 / (0.2 + lower + upper)


def jonswap_spectrum(omega, hs, tp, gamma=3.3, sigma_a=0.07, sigma_b=0.09):
    """JONSWAP wave spectrum normalised to the given significant wave height.

    ``S(omega) = N S_PM(omega; Hs, Tp) gamma^r``, ``r = exp(-(omega - omega_p)^2 /
    (2 sigma^2 omega_p^2))``, with ``sigma = sigma_a`` for ``omega <= omega_p``
    and ``sigma_b`` above, and N chosen so that ``4 sqrt(m0) = Hs`` exactly.

    Parameters
    ----------
    omega : array_like
        Angular frequency, rad/s, > 0.
    hs : float
        Significant wave height ``4 sqrt(m0)``, m, > 0.
    tp : float
        Peak period ``2 pi / omega_p``, s, > 0.
    gamma : float, default 3.3
        Peak-enhancement factor, > 0 (1 gives the Pierson-Moskowitz spectrum).
    sigma_a, sigma_b : float, default 0.07, 0.09
        Spectral width parameters below and above the peak, > 0.

    Returns
    -------
    numpy.ndarray
        Spectral density, m^2 s/rad, same shape as ``omega``.

    Notes
    -----
    N is computed by an internal quadrature in ``omega/omega_p`` (independent of
    ``omega``, ``hs`` and ``tp``); it is close to DNV's approximation
    ``1 - 0.287 ln gamma`` [5]_.  The maximum is at ``omega_p`` for
    ``gamma >= 1`` [3]_.
    """
    omega = check_omega(omega)
    hs = _check_positive_scalar(hs, "hs", "m")
    tp = _check_positive_scalar(tp, "tp", "s")
    gamma = _check_positive_scalar(gamma, "gamma", "(dimensionless)")
    sigma_a = _check_positive_scalar(sigma_a, "sigma_a", "(dimensionless)")
    sigma_b = _check_positive_scalar(sigma_b, "sigma_b", "(dimensionless)")
    s_pm = issc_spectrum(omega, hs, tp=tp)
    if gamma == 1.0:
        return s_pm
    omega_p = 2 * np.pi / tp
    norm = _jonswap_normalisation(gamma, sigma_a, sigma_b)
    return norm * s_pm * _jonswap_shape(omega / omega_p, gamma, sigma_a, sigma_b)


# ----------------------------------------------------------------------------- moments


def spectral_moment(omega, s, n):
    """Spectral moment ``m_n = int omega^n S(omega) d omega`` by the trapezoidal rule.

    Parameters
    ----------
    omega : array_like, shape (n_omega,)
        Strictly increasing angular frequencies, rad/s, > 0.
    s : array_like, shape (n_omega, ...)
        Spectral density on ``omega`` (first axis), finite and >= 0,
        e.g. m^2 s/rad for a wave spectrum.
    n : float
        Order of the moment (any real; negative orders give e.g. ``T_-1``).

    Returns
    -------
    float or numpy.ndarray
        ``m_n`` in [s] (rad/s)^(n+1), shape ``s.shape[1:]``.

    Notes
    -----
    The integral is over the given grid only: the caller chooses a grid whose
    tails are negligible (for ``A omega^-5`` tails the part above ``Omega`` of
    ``m_n`` is ~ ``A Omega^(n-4) / (4 - n)``).
    """
    omega = _check_grid(omega)
    s = np.asarray(s, dtype=float)
    if s.ndim == 0 or s.shape[0] != omega.size:
        raise ValueError(f"s must have first dimension {omega.size} (len(omega)), got shape {s.shape}")
    if np.any(~np.isfinite(s)) or np.any(s < 0.0):
        raise ValueError("s must be finite and >= 0")
    try:
        n = float(n)
    except (TypeError, ValueError):
        raise ValueError(f"n must be a real number, got {n!r}") from None
    if not np.isfinite(n):
        raise ValueError(f"n must be finite, got {n!r}")
    weight = (omega**n).reshape((-1,) + (1,) * (s.ndim - 1))
    result = np.trapezoid(weight * s, omega, axis=0)
    return float(result) if np.ndim(result) == 0 else result


# --------------------------------------------------------------------------- spreading


def spreading_normalisation(s):
    """``C(s) = 2^(2s-1) Gamma(s+1)^2 / (pi Gamma(2s+1))``, 1/rad.

    The constant making ``C(s) cos^2s(theta/2)`` integrate to 1 over
    (-pi, pi] [4]_, [5]_; evaluated with log-Gamma (no overflow for large s).
    """
    s = _check_positive_scalar(s, "spreading_s", "(dimensionless)")
    return float(np.exp((2 * s - 1) * np.log(2.0) + 2 * gammaln(s + 1) - gammaln(2 * s + 1)) / np.pi)


def _wrap(angle):
    """Angle wrapped into (-pi, pi], rad."""
    return np.pi - np.mod(np.pi - angle, 2 * np.pi)


def spreading_function(wave_direction, s, main_direction=0.0):
    """Cos-2s directional spreading ``D(theta) = C(s) cos^2s((theta - theta0)/2)``, 1/rad.

    Parameters
    ----------
    wave_direction : array_like
        Direction of propagation theta, rad (any real value; wrapped).
    s : float
        Spreading exponent, > 0 (large s: narrow spreading).
    main_direction : float, default 0
        Mean direction of propagation theta0, rad.

    Returns
    -------
    numpy.ndarray
        D(theta), 1/rad, with ``int_{-pi}^{pi} D = 1`` (see
        :func:`spreading_normalisation`); zero at ``theta0 + pi``.
    """
    theta = np.asarray(wave_direction, dtype=float)
    if np.any(~np.isfinite(theta)):
        raise ValueError("wave_direction must be finite (rad)")
    theta0 = _check_finite_scalar(main_direction, "main_direction")
    c = spreading_normalisation(s)
    half = 0.5 * _wrap(theta - theta0)  # in (-pi/2, pi/2]: cos >= 0
    # exactly 0 opposite to theta0 (cos(pi/2) is 6e-17 in floating point)
    cos_half = np.where(np.abs(half) >= 0.5 * np.pi - 1e-12, 0.0, np.cos(half))
    return c * cos_half ** (2 * float(s))


def _direction_weights(wave_direction):
    """Quadrature weights, rad, of a direction grid (trapezoidal; periodic if it closes the circle).

    The grid is treated as periodic when the gap from its last to its first
    direction (modulo 2 pi) is no larger than its largest interior gap, e.g. a
    uniform grid over [0, 2 pi) without the end point; otherwise it is a sector
    integrated by the ordinary trapezoidal rule.
    """
    theta = np.asarray(wave_direction, dtype=float)
    order = np.argsort(theta)
    ts = theta[order]
    gaps = np.diff(ts)
    if np.any(gaps <= 0.0):
        raise ValueError("wave_direction values must be distinct")
    span = ts[-1] - ts[0]
    if span > 2 * np.pi * (1 + 1e-12):
        raise ValueError("wave_direction must span at most 2 pi rad")
    w = np.zeros_like(ts)
    if ts.size == 1:
        w[:] = 1.0
    else:
        w[:-1] += 0.5 * gaps
        w[1:] += 0.5 * gaps
        wrap_gap = max(2 * np.pi - span, 0.0)
        if wrap_gap <= gaps.max() * (1 + 1e-9):
            w[0] += 0.5 * wrap_gap
            w[-1] += 0.5 * wrap_gap
    out = np.empty_like(w)
    out[order] = w
    return out


def _spreading_weights(wave_direction, s, main_direction):
    """Discrete weights ``D(theta_j) dtheta_j`` renormalised to sum exactly to 1."""
    wd = spreading_function(wave_direction, s, main_direction) * _direction_weights(wave_direction)
    total = wd.sum()
    if not total > 0.0:
        raise ValueError("wave_direction grid carries no energy of the spreading function (all weights 0)")
    return wd / total


# ------------------------------------------------------------------ response statistics


def check_rao(omega, rao, wave_direction):
    """Validate ``rao``: ``(omega, H, has_direction_axis, wave_direction, extra_dims, extra_coords, units)``.

    H is a numpy array ordered (omega[, wave_direction], *extra_dims).
    """
    if isinstance(rao, xr.DataArray):
        if "omega" not in rao.dims:
            raise ValueError(f"rao DataArray needs an 'omega' dimension, got dims {rao.dims}")
        has_dir = "wave_direction" in rao.dims
        lead = ["omega"] + (["wave_direction"] if has_dir else [])
        extra = [d for d in rao.dims if d not in lead]
        rao = rao.transpose(*lead, *extra)
        omega_coord = rao["omega"].values if "omega" in rao.coords else None
        if omega is None:
            if omega_coord is None:
                raise ValueError("omega must be given (rao has no 'omega' coordinate)")
            omega = omega_coord
        elif omega_coord is not None and (
            np.shape(omega) != omega_coord.shape or not np.allclose(omega, omega_coord, rtol=1e-12, atol=0)
        ):
            raise ValueError("omega differs from the 'omega' coordinate of rao")
        if has_dir:
            dir_coord = rao["wave_direction"].values if "wave_direction" in rao.coords else None
            if wave_direction is None:
                if dir_coord is None:
                    raise ValueError("wave_direction must be given (rao has no 'wave_direction' coordinate)")
                wave_direction = dir_coord
            elif dir_coord is not None and (
                np.shape(wave_direction) != dir_coord.shape
                or not np.allclose(wave_direction, dir_coord, rtol=1e-12, atol=1e-15)
            ):
                raise ValueError("wave_direction differs from the 'wave_direction' coordinate of rao")
        coords = {d: rao.coords[d] for d in extra if d in rao.coords}
        units = rao.attrs.get("units")
        h = np.asarray(rao.values)
    else:
        if omega is None:
            raise ValueError("omega must be given when rao is not a DataArray")
        h = np.asarray(rao)
        if h.ndim == 2 and wave_direction is None:
            raise ValueError("a 2-D rao array is (omega, wave_direction): give wave_direction")
        if h.ndim not in (1, 2):
            raise ValueError(f"rao must be 1-D (omega,) or 2-D (omega, wave_direction), got shape {h.shape}")
        has_dir = h.ndim == 2
        extra, coords, units = [], {}, None
    omega = _check_grid(omega)
    if h.ndim == 0 or h.shape[0] != omega.size:
        raise ValueError(f"rao must have first dimension {omega.size} (len(omega)), got shape {h.shape}")
    if not np.issubdtype(h.dtype, np.number) or np.any(~np.isfinite(h)):
        raise ValueError("rao must be finite numbers (NaN or inf found)")
    if wave_direction is not None:
        wave_direction = np.atleast_1d(np.asarray(wave_direction, dtype=float))
        if wave_direction.ndim != 1 or np.any(~np.isfinite(wave_direction)):
            raise ValueError("wave_direction must be a finite 1-D array (rad)")
        if has_dir and h.shape[1] != wave_direction.size:
            raise ValueError(
                f"rao has {h.shape[1]} wave directions but wave_direction has {wave_direction.size}"
            )
    return omega, h, has_dir, wave_direction, extra, coords, units


def _as_spectrum(omega, spectrum):
    """Wave spectrum evaluated on ``omega`` (array, DataArray over omega or callable)."""
    if callable(spectrum) and not isinstance(spectrum, (np.ndarray, xr.DataArray)):
        spectrum = spectrum(omega)
    if isinstance(spectrum, xr.DataArray):
        if spectrum.dims != ("omega",):
            raise ValueError(f"spectrum DataArray must have dims ('omega',), got {spectrum.dims}")
        if "omega" in spectrum.coords and not np.allclose(spectrum["omega"].values, omega, rtol=1e-12, atol=0):
            raise ValueError("spectrum's 'omega' coordinate differs from omega")
        spectrum = spectrum.values
    try:
        s = np.asarray(spectrum, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("spectrum must be real numbers (m^2 s/rad)") from None
    if s.shape != omega.shape:
        raise ValueError(f"spectrum must have shape {omega.shape} (like omega), got {s.shape}")
    if np.any(~np.isfinite(s)) or np.any(s < 0.0):
        raise ValueError("spectrum must be finite and >= 0 (m^2 s/rad)")
    return s


def _response_units(rao_units):
    """Unit of the response amplitude from the rao's unit (response per metre of wave amplitude)."""
    if not rao_units:
        return "[response]"
    u = str(rao_units).strip()
    if u.endswith("/m"):
        return u[:-2].strip() or "1"
    return f"({u}) m"


def response_statistics(omega, rao, spectrum, *, wave_direction=None, spreading_s=None, main_direction=0.0):
    """Short-term statistics of a linear response in irregular waves.

    The response spectrum is ``S_r(omega) = |H(omega)|^2 S(omega)``
    (long-crested) or ``S_r = sum_j |H(omega, theta_j)|^2 S(omega) D_j``
    (short-crested), and the statistics follow from its moments [6]_.

    Parameters
    ----------
    omega : array_like or None
        Strictly increasing angular frequencies, rad/s, > 0.  ``None`` takes
        the ``omega`` coordinate of ``rao`` (a DataArray), otherwise it must
        match that coordinate.
    rao : array_like or xarray.DataArray
        Complex transfer function of the response per unit wave amplitude
        ([response]/m), shape (n_omega,) or (n_omega, n_direction); a
        DataArray must have an ``omega`` dimension, may have
        ``wave_direction`` and any further dimensions (e.g. ``radiating_dof``),
        which are carried to the output.
    spectrum : array_like, xarray.DataArray or callable
        Wave spectrum S(omega), m^2 s/rad, on ``omega`` (or a function of
        omega, e.g. ``lambda w: issc_spectrum(w, 6.0, t1=10.0)``).
    wave_direction : array_like, optional
        Directions of propagation of the rao's second axis, rad (taken from
        the DataArray coordinate if absent).  Needed with ``spreading_s``.
    spreading_s : float, optional
        Exponent s of the cos-2s spreading ``D = C(s) cos^2s((theta -
        theta0)/2)``.  ``None`` (default): long-crested seas, one result per
        direction of ``rao`` (if it has a direction axis).
    main_direction : float, default 0
        Mean direction theta0 of propagation, rad (short-crested seas only).

    Returns
    -------
    xarray.Dataset
        ``m0`` ([r]^2), ``m1`` ([r]^2 rad/s), ``m2`` ([r]^2 rad^2/s^2), ``std``
        (sigma = sqrt(m0), [r]), ``significant`` (4 sigma, the significant
        crest-to-trough / double amplitude of paper C, [r]), ``tz``
        (2 pi sqrt(m0/m2), s) and ``t1`` (2 pi m0/m1, s), each with ``units``
        and ``long_name`` attributes; dimensions ``wave_direction`` (long-crested
        with a direction axis) and the extra dimensions of ``rao``.
        ``tz``/``t1`` are NaN only for an identically zero response.

    Notes
    -----
    With spreading, the discrete weights ``D(theta_j) dtheta_j`` (trapezoidal
    dtheta, periodic when the grid closes the circle) are renormalised to sum
    to exactly 1, so that a direction-independent rao gives exactly the
    long-crested variance whatever the grid.  The integral over omega is the
    trapezoidal rule over the given grid (see :func:`spectral_moment`).
    """
    omega, h, has_dir, wave_direction, extra, coords, units = check_rao(omega, rao, wave_direction)
    s = _as_spectrum(omega, spectrum)
    power = np.abs(h) ** 2 * s.reshape((-1,) + (1,) * (h.ndim - 1))  # |H|^2 S, [r]^2 s/rad
    moments = {n: spectral_moment(omega, power, n) for n in (0, 1, 2)}

    dims = list(extra)
    if spreading_s is not None:
        if wave_direction is None:
            raise ValueError("wave_direction must be given with spreading_s")
        weights = _spreading_weights(wave_direction, spreading_s, main_direction)
        if has_dir:
            moments = {n: np.tensordot(weights, np.asarray(m), axes=(0, 0)) for n, m in moments.items()}
        # a direction-independent rao: weights sum to 1, moments unchanged
    elif has_dir:
        dims = ["wave_direction"] + dims
        coords = {"wave_direction": wave_direction, **coords}

    m0, m1, m2 = (np.asarray(moments[n], dtype=float) for n in (0, 1, 2))
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m0 > 0, 2 * np.pi * np.sqrt(m0 / m2), np.nan)
        t1 = np.where(m0 > 0, 2 * np.pi * m0 / m1, np.nan)
    std = np.sqrt(m0)
    r = _response_units(units)
    r2 = f"({r})^2" if " " in r or "/" in r else f"{r}^2"
    variables = {
        "m0": (m0, r2, "zeroth spectral moment (variance) of the response"),
        "m1": (m1, f"{r2} rad/s", "first spectral moment of the response"),
        "m2": (m2, f"{r2} rad^2/s^2", "second spectral moment of the response"),
        "std": (std, r, "standard deviation sigma = sqrt(m0) of the response"),
        "significant": (4 * std, r, "significant crest-to-trough response 4 sigma"),
        "tz": (tz, "s", "mean zero-upcrossing period 2 pi sqrt(m0/m2) of the response"),
        "t1": (t1, "s", "mean period 2 pi m0/m1 of the response"),
    }
    ds = xr.Dataset(
        {k: (dims, v, {"units": u, "long_name": ln}) for k, (v, u, ln) in variables.items()},
        coords=coords,
    )
    if "wave_direction" in ds.coords:
        ds["wave_direction"].attrs.update(units="rad", long_name="direction of propagation of the waves")
    ds.attrs["sea"] = "long-crested" if spreading_s is None else (
        f"short-crested, cos-2s spreading s = {float(spreading_s):g}, main direction {float(main_direction):g} rad"
    )
    return ds


def significant_response_curve(rao, hs, t1_values, *, omega=None, wave_direction=None):
    """Significant response 4 sigma against the mean wave period T1 in long-crested ISSC seas.

    The short-term response operator of paper C (Lindberg, Mathisen &
    Børresen, GVA 4000, Figs. 6, 10, 11): for each mean period ``T1`` the
    response spectrum ``|H|^2 S_ISSC(omega; Hs, T1)`` is integrated over the
    rao's frequency grid (:func:`response_statistics`) and ``R_s = 4 sqrt(m0)``
    returned.  Linear theory makes ``R_s / Hs`` independent of ``Hs``.

    Parameters
    ----------
    rao : array_like or xarray.DataArray
        Complex transfer function per unit wave amplitude ([response]/m), as
        for :func:`response_statistics` (an ``omega`` dimension, optionally
        ``wave_direction`` and further dimensions, which are kept).
    hs : float
        Significant wave height ``4 sqrt(m0)`` of the sea, m, > 0.
    t1_values : array_like
        Mean periods ``T1 = 2 pi m0/m1`` of the ISSC spectrum, s, > 0.
    omega : array_like, optional
        Frequencies of ``rao``, rad/s (default: its ``omega`` coordinate).
    wave_direction : array_like, optional
        Directions of the rao's second axis, rad (default: its coordinate).

    Returns
    -------
    xarray.DataArray
        ``significant`` R_s = 4 sigma, [response], on (``t1``, then the rao's
        ``wave_direction`` and extra dimensions); coordinate
        ``wave_variance_fraction`` (on ``t1``): the part of the sea's variance
        ``Hs^2/16`` inside the rao's frequency grid -- the response misses the
        rest, so a value well below 1 warns of a grid too short for that T1.

    Notes
    -----
    A frequency-independent rao ``|H|`` gives ``R_s = Hs |H| sqrt(fraction)``;
    ``|H| = omega`` gives ``4 sqrt(m2) = 2 pi Hs / Tz`` (tests/test_spectra_curve.py).
    """
    t1_values = np.atleast_1d(np.asarray(t1_values, dtype=float))
    if t1_values.ndim != 1 or t1_values.size == 0:
        raise ValueError(f"t1_values must be a 1-D array of mean periods (s), got shape {t1_values.shape}")
    hs = _check_positive_scalar(hs, "hs", "m")
    grid = check_rao(omega, rao, wave_direction)[0]
    curves, fraction = [], []
    for t1 in t1_values:
        s = issc_spectrum(grid, hs, t1=_check_positive_scalar(t1, "t1", "s"))
        stats = response_statistics(grid, rao, s, wave_direction=wave_direction)
        curves.append(stats["significant"])
        fraction.append(spectral_moment(grid, s, 0) / (hs**2 / 16.0))
    out = xr.concat(curves, dim="t1", combine_attrs="override")
    out = out.assign_coords(t1=("t1", t1_values, {"units": "s", "long_name": "mean wave period T1 (ISSC)"}),
                            wave_variance_fraction=("t1", np.asarray(fraction), {
                                "units": "1", "long_name": "fraction of the sea's variance on the rao's grid"}))
    out.name = "significant"
    out.attrs.update(sea=f"long-crested ISSC, Hs = {hs:g} m")
    return out
