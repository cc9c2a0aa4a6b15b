"""Grid convergence of Capytaine results: numerical uncertainty by the Eca & Hoekstra (2014) procedure.

:func:`converge` solves a body on four or more geometrically similar meshes
and :func:`grid_uncertainty` estimates, for every real quantity (added mass,
damping, real and imaginary parts of the forces) and every frequency,
direction and dof separately, the discretisation uncertainty of the finest
mesh by the least-squares procedure of Eca & Hoekstra (2014), with the
paper's factors (nothing here is tuned to the bodies of this project).
Equation and section numbers below are the paper's, as cited by two public
implementations of the procedure and a literature note that agree with each
other (the paper's full text was not available here, only its abstract).

Error estimate (section 2)
--------------------------
With h_i the representative panel size of grid i (h_1 the finest) and phi_i
the value on it, four power-series expansions of the error are fitted to all
n_g >= 4 values in the least-squares sense:

* delta_RE:  phi_i = phi_0 + alpha h_i^p                      (eq. 1, 8),
* delta_1:   phi_i = phi_0 + alpha h_i                         (eq. 5, 9),
* delta_2:   phi_i = phi_0 + alpha h_i^2                       (eq. 6, 10),
* delta_12:  phi_i = phi_0 + alpha_1 h_i + alpha_2 h_i^2       (eq. 7, 11),

each both unweighted and with the weights w_i = (1/h_i) / sum_j (1/h_j)
(eq. 16), and of each pair the one with the smaller standard deviation is
kept (sigma = sqrt(n_g sum w_i (phi_i - phi_fit,i)^2 / (n_g - n_par)),
w_i = 1/n_g unweighted; eqs. 12-15 and their weighted forms).  The observed
order p is that of the kept delta_RE fit.  Then (section 2.4, appendix A):

* monotone convergence (the changes between consecutive grids all have the
  same sign and p > 0):

  - 0.5 <= p <= 2: the error is delta_RE;
  - p > 2: the fit with the smaller sigma of delta_1 and delta_2 (delta_RE
    would give too small an error for a nominally second-order method);
  - 0 < p < 0.5: the fit with the smallest sigma of delta_1, delta_2, delta_12;

  the value is the extrapolated phi_0 of the fit used;
* anomalous behaviour (section 2.4.2: oscillatory convergence, here changes
  of both signs between consecutive grids beyond round-off, or monotone
  divergence, p <= 0): the fit with the smallest sigma of delta_1, delta_2
  and delta_12 gives the error, but **nothing is extrapolated**: the value is
  the finest-grid phi_1.

Uncertainty (section 3)
-----------------------
With the error estimate eps = |phi_fit(h_1) - phi_0| of the fit used, its
sigma and the data range parameter Delta_phi = (max phi_i - min phi_i) /
(n_g - 1) (eq. 19), the uncertainty of the finest-grid value phi_1 is

* U = Fs eps + sigma + |phi_1 - phi_fit(h_1)|            if sigma < Delta_phi (eq. 20),
* U = 3 (sigma / Delta_phi) (eps + sigma + |phi_1 - phi_fit(h_1)|)   otherwise (eq. 21),

with the safety factor Fs = 1.25 for monotone convergence with 0.5 <= p < 2.1
and sigma < Delta_phi, Fs = 3 otherwise.  The exact value is expected in
phi_1 +- U (the paper's target is 95 % coverage); the extrapolated phi_0 lies
inside that band (|phi_1 - phi_0| <= eps + |phi_1 - phi_fit(h_1)| <= U).

The representative panel size of a mesh is h = sqrt(S / N) (wetted area S,
N hull panels), measured on the meshes actually built.

Measured: Capytaine's direct (potential) BIE with flat constant panels
converges at about second order in the panel size on the hemisphere (observed
p = 1.4-2.3), the indirect (source) method at first order and pre-asymptotically
(p from -1.7 to 3.7 on 256-900 panels, so mostly Fs = 3); the bands cover
Hulme's values for both (tests/test_bem3d_hemisphere.py).  On the truncated
cylinder (sharp bottom corner) the direct method's observed orders are
1.3-2 and the bands are marginal: err/U of 0.9-1.0 for many values, misses by
up to 32 % on some grid sets (tests/test_bem3d_converge_cylinder.py).  Synthetic
noisy data: tests/test_bem3d_converge.py.

References
----------
Eca, L. & Hoekstra, M. (2014) A procedure for the estimation of the numerical
uncertainty of CFD calculations based on grid refinement studies. J. Comput.
Phys. 262, 104-130, doi:10.1016/j.jcp.2014.01.006.
"""

import logging
from typing import NamedTuple

import numpy as np

from ..progress import progress
from .solve import solve_body

LOG = logging.getLogger(__name__)

__all__ = ["converge", "grid_uncertainty", "GridUncertainty", "representative_panel_size", "MONOTONE",
           "NOT_MONOTONE", "CONVERGED", "DIVERGING", "STATUS_MEANINGS", "FIT_NONE", "FIT_RE", "FIT_P1", "FIT_P2",
           "FIT_P12", "FIT_WEIGHTED", "FIT_MEANINGS", "MIN_GRIDS"]

#: Behaviour of the values with refinement (``*_status`` codes).
MONOTONE, NOT_MONOTONE, CONVERGED, DIVERGING = 0, 2, 3, 4
STATUS_MEANINGS = ("0 monotone convergence (extrapolated), 2 not monotone: oscillatory (anomalous, not "
                   "extrapolated), 3 converged to round-off, 4 monotone divergence (anomalous, not extrapolated)")

#: Fit used for the error estimate (``*_fit`` codes); FIT_WEIGHTED is added when the 1/h-weighted fit was kept.
FIT_NONE, FIT_RE, FIT_P1, FIT_P2, FIT_P12, FIT_WEIGHTED = -1, 0, 1, 2, 3, 4
FIT_MEANINGS = ("-1 none (converged), 0 phi0 + a h^p, 1 phi0 + a h, 2 phi0 + a h^2, 3 phi0 + a1 h + a2 h^2; "
                "+4: weighted with 1/h (Eca & Hoekstra 2014, eqs. 1, 5-7, 16)")

#: The least-squares procedure needs a residual for the three-parameter fits: four grids at least (section 2.3).
MIN_GRIDS = 4

#: Observed orders for which delta_RE is the error estimate (section 2.4.1) ...
P_RE = (0.5, 2.0)
#: ... and for which the safety factor is 1.25 (section 3, with sigma < Delta_phi).
P_FS = (0.5, 2.1)
FS_GOOD, FS_POOR = 1.25, 3.0

#: First scan of the order of the delta_RE fit.
_P_SCAN = np.arange(-10.0, 10.0, 0.01) + 0.005

_REAL_VARIABLES = ("added_mass", "radiation_damping")
_COMPLEX_VARIABLES = ("Froude_Krylov_force", "diffraction_force", "excitation_force")


class GridUncertainty(NamedTuple):
    """Result of :func:`grid_uncertainty`, arrays of the shape of one grid's values.

    Attributes
    ----------
    value : numpy.ndarray
        phi_0 of the fit used where convergence is monotone, else the finest-grid value phi_1.
    uncertainty : numpy.ndarray
        U of the finest-grid value, same units (eqs. 20-21): the exact value is expected in phi_1 +- U.
    error : numpy.ndarray
        Error estimate eps = |phi_fit(h_1) - phi_0| of the finest grid (0 where converged).
    order : numpy.ndarray
        Observed order p of the kept delta_RE fit (NaN where not monotone or converged).
    sigma : numpy.ndarray
        Standard deviation of the fit used (eqs. 12-15), same units as phi.
    fit : numpy.ndarray of int8
        Fit used (:data:`FIT_MEANINGS`).
    status : numpy.ndarray of int8
        :data:`STATUS_MEANINGS`.
    safety_factor : numpy.ndarray
        Fs used, 1.25 or 3 (NaN where converged).
    """

    value: np.ndarray
    uncertainty: np.ndarray
    error: np.ndarray
    order: np.ndarray
    sigma: np.ndarray
    fit: np.ndarray
    status: np.ndarray
    safety_factor: np.ndarray


class _Fit(NamedTuple):
    kind: int          # FIT_* code including FIT_WEIGHTED
    phi0: float
    at_h1: float       # fitted value on the finest grid
    sigma: float
    p: float           # order of a delta_RE fit, NaN otherwise


def representative_panel_size(body):
    """h = sqrt(wetted area / number of hull panels), m (Eca & Hoekstra 2014, section 2.1)."""
    mesh = body.mesh.merged() if hasattr(body.mesh, "merged") else body.mesh
    return float(np.sqrt(mesh.faces_areas.sum() / mesh.nb_faces))


def _weights(x, weighted):
    """Normalised weights: 1/h (eq. 16) or uniform."""
    w = 1.0 / x if weighted else np.ones_like(x)
    return w / w.sum()


def _sigma(phi, fitted, w, n_par):
    """Standard deviation of a (weighted) fit, sqrt(n_g sum w_i r_i^2 / (n_g - n_par)) (eqs. 12-15)."""
    return float(np.sqrt(phi.size * np.sum(w * (phi - fitted) ** 2) / (phi.size - n_par)))


def _linear_fit(x, phi, powers, weighted):
    """Weighted least squares of phi on [1, x^q for q in powers] (delta_1, delta_2, delta_12, eqs. 9-11)."""
    w = _weights(x, weighted)
    design = np.column_stack([np.ones_like(x)] + [x ** q for q in powers])
    sw = np.sqrt(w)
    coef = np.linalg.lstsq(design * sw[:, None], phi * sw, rcond=None)[0]
    fitted = design @ coef
    kind = {(1,): FIT_P1, (2,): FIT_P2, (1, 2): FIT_P12}[tuple(powers)] + (FIT_WEIGHTED if weighted else 0)
    return _Fit(kind, float(coef[0]), float(fitted[0]), _sigma(phi, fitted, w, design.shape[1]), np.nan)


def _re_profile(p, x, phi, w):
    """phi_0, alpha and the weighted residual sum of phi_0 + alpha x^p at fixed orders p (array)."""
    p = np.atleast_1d(np.asarray(p, dtype=float))
    xp = x[None, :] ** p[:, None]
    dx = xp - (xp @ w)[:, None]
    dphi = phi - w @ phi
    var = (dx * dx) @ w
    cov = dx @ (w * dphi)
    with np.errstate(invalid="ignore", divide="ignore"):
        alpha = np.where(var > 0, cov / var, 0.0)
    phi0 = w @ phi - alpha * (xp @ w)
    res = phi[None, :] - phi0[:, None] - alpha[:, None] * xp
    return phi0, alpha, (res * res) @ w


def _re_fit(x, phi, weighted):
    """delta_RE fit phi_0 + alpha x^p (eq. 8): phi_0 and alpha linear at each p, p by nested scans.

    A scan of p in [-10, 10] (step 0.01), then four finer scans around the best point (down to a
    step of 1e-10); the degenerate p = 0 (x^p = 1) is never evaluated.
    """
    w = _weights(x, weighted)
    grid = _P_SCAN
    step = 0.01
    for _ in range(5):
        s = _re_profile(grid, x, phi, w)[2]
        p = float(grid[int(np.argmin(s))])
        step /= 100.0
        grid = p + step * np.arange(-100, 101)
        grid = grid[np.abs(grid) > 0.5 * step]
    phi0, alpha, _ = _re_profile(p, x, phi, w)
    fitted = phi0[0] + alpha[0] * x ** p
    return _Fit(FIT_RE + (FIT_WEIGHTED if weighted else 0), float(phi0[0]), float(fitted[0]),
                _sigma(phi, fitted, w, 3), p)


def _best(fits):
    """The fit with the smallest standard deviation (the first one on a tie)."""
    return min(fits, key=lambda f: f.sigma)


def _one_quantity(x, phi, tiny):
    """Eca & Hoekstra (2014) procedure for one quantity: x = h / h_1 ascending, phi the values (n_g >= 4).

    Returns (value, U, eps, p, sigma, fit code, status, Fs) for a quantity that is not converged to round-off;
    changes between grids below ``tiny`` (round-off) count as zero in the monotonicity test.
    """
    steps = np.where(np.abs(np.diff(phi)) <= tiny, 0.0, np.diff(phi))
    monotone = bool(np.all(steps >= 0) or np.all(steps <= 0))

    def fixed(*powers_list):
        return [_best([_linear_fit(x, phi, q, False), _linear_fit(x, phi, q, True)]) for q in powers_list]

    p = np.nan
    status = NOT_MONOTONE
    if monotone:
        re = _best([_re_fit(x, phi, False), _re_fit(x, phi, True)])
        p = re.p
        status = MONOTONE if p > 0 else DIVERGING
    if status == MONOTONE and P_RE[0] <= p <= P_RE[1]:
        used = re
    elif status == MONOTONE and p > P_RE[1]:
        used = _best(fixed((1,), (2,)))
    else:                      # 0 < p < 0.5, or anomalous behaviour
        used = _best(fixed((1,), (2,), (1, 2)))
    data_range = (phi.max() - phi.min()) / (phi.size - 1)                       # eq. 19
    eps = abs(used.at_h1 - used.phi0)
    off_fit = abs(phi[0] - used.at_h1)
    good = status == MONOTONE and P_FS[0] <= p < P_FS[1] and used.sigma < data_range
    fs = FS_GOOD if good else FS_POOR
    if used.sigma < data_range:
        u = fs * eps + used.sigma + off_fit                                     # eq. 20
    else:
        u = FS_POOR * used.sigma / data_range * (eps + used.sigma + off_fit)     # eq. 21
    value = used.phi0 if status == MONOTONE else phi[0]
    return value, u, eps, p, used.sigma, used.kind, status, fs


def grid_uncertainty(h, phi, *, rtol=1e-9):
    """Numerical uncertainty of the finest-grid values by the Eca & Hoekstra (2014) procedure, elementwise.

    Parameters
    ----------
    h : array_like, shape (n_g,)
        Representative cell sizes of the grids (any order, distinct, > 0), n_g >= 4.
    phi : array_like, shape (n_g, ...)
        Real values of one or many quantities on each grid (``phi[i]`` on ``h[i]``).
    rtol : float, default 1e-9
        Quantities whose changes between grids are all below ``rtol`` times the largest
        magnitude in ``phi`` count as converged to round-off (e.g. the zero cross terms of a
        symmetric body): value phi_1, uncertainty the spread of the values.

    Returns
    -------
    GridUncertainty
        Arrays of shape ``phi.shape[1:]``; see the module docstring for the procedure
        (eqs. 1, 5-21 of the paper).

    Raises
    ------
    ValueError
        Fewer than four grids, h not distinct and positive, shapes that do not match, or
        values that are not finite.
    """
    h = np.asarray(h, dtype=float)
    phi = np.asarray(phi, dtype=float)
    if h.ndim != 1 or h.size < MIN_GRIDS:
        raise ValueError(f"the procedure needs at least {MIN_GRIDS} grids (a residual for the three-parameter "
                         f"fits), got h of shape {h.shape}")
    if phi.shape[:1] != h.shape:
        raise ValueError(f"phi must have one row per grid: h has {h.size}, phi has shape {phi.shape}")
    if not (np.all(np.isfinite(h)) and np.all(h > 0)):
        raise ValueError(f"grid sizes must be finite and positive, got {h!r}")
    if not np.all(np.isfinite(phi)):
        raise ValueError("phi must be finite (a failed solve?)")
    order = np.argsort(h)
    h, phi = h[order], phi[order]
    if np.any(np.diff(h) <= 0):
        raise ValueError(f"grid sizes must be distinct, got {h!r}")
    x = h / h[0]
    shape = phi.shape[1:]
    flat = phi.reshape(h.size, -1)
    scale = float(np.max(np.abs(flat))) if flat.size else 0.0
    tiny = rtol * max(scale, np.finfo(float).tiny)
    n = flat.shape[1]
    out = {name: np.full(n, np.nan) for name in ("value", "uncertainty", "error", "order", "sigma", "fs")}
    fit = np.full(n, FIT_NONE, dtype=np.int8)
    status = np.full(n, CONVERGED, dtype=np.int8)
    for j in range(n):
        f = flat[:, j]
        if np.all(np.abs(np.diff(f)) <= tiny):
            out["value"][j], out["uncertainty"][j] = f[0], f.max() - f.min()
            out["error"][j], out["sigma"][j] = 0.0, 0.0
            continue
        (out["value"][j], out["uncertainty"][j], out["error"][j], out["order"][j], out["sigma"][j], fit[j],
         status[j], out["fs"][j]) = _one_quantity(x, f, tiny)
    r = {k: v.reshape(shape) for k, v in out.items()}
    return GridUncertainty(r["value"], r["uncertainty"], r["error"], r["order"], r["sigma"], fit.reshape(shape),
                           status.reshape(shape), r["fs"])


def converge(make_body, omega, *, resolutions, wave_direction=0.0, water_depth=np.inf, method="direct", **kwargs):
    """Solve on four or more meshes and estimate each result's discretisation uncertainty (Eca & Hoekstra 2014).

    Parameters
    ----------
    make_body : callable
        ``make_body(resolution) -> capytaine.FloatingBody``, e.g.
        ``lambda h: box_barge(120, 40, 5, panel_size=h)``.
    omega : float or array_like
        Angular frequencies, rad/s.
    resolutions : sequence of 4 or more
        Arguments of ``make_body`` giving geometrically similar meshes (e.g.
        panel sizes h, h/1.25, h/1.5, h/2).  The representative panel sizes are
        measured on the meshes built (:func:`representative_panel_size`);
        consecutive ones must differ by 5 % at least (closer meshes, e.g. the
        same mesh twice after the builder's rounding, add no information).
    wave_direction : float or array_like, default 0
        rad.
    water_depth : float, default ``np.inf``
        m.
    method : {"direct", "indirect"}, default "direct"
        Capytaine's boundary integral equation.
    **kwargs
        Passed to :func:`seaload.bem3d.solve_body` (rho, g, n_jobs, ...).

    Returns
    -------
    xarray.Dataset
        As :func:`solve_body` on the finest mesh, with, for each variable ``v``:
        ``v`` the best estimate (extrapolated phi_0 where convergence is
        monotone, the finest-mesh value elsewhere), ``v_fine`` (finest mesh),
        ``v_uncertainty`` (U of ``v_fine``: the exact value is expected in
        ``v_fine +- v_uncertainty``, eqs. 20-21), ``v_error`` (error estimate
        of ``v_fine``), ``v_sigma`` (standard deviation of the fit), all in the
        units of ``v`` (complex variables carry the real part's in the real part
        and the imaginary part's in the imaginary part), and ``v_order``
        (observed order p), ``v_fit`` (:data:`FIT_MEANINGS`) and ``v_status``
        (:data:`STATUS_MEANINGS`), with a dimension ``part`` (real, imag) for
        complex variables.  Attrs record the panel counts and sizes.

    Raises
    ------
    ValueError
        Fewer than four resolutions, or meshes too similar.

    Notes
    -----
    Besides the solves, the estimate costs about 5 ms per real quantity that is not converged to
    round-off (the order scan of two delta_RE fits).

    References
    ----------
    Eca & Hoekstra (2014), see the module docstring.
    """
    resolutions = list(resolutions)
    if len(resolutions) < MIN_GRIDS:
        raise ValueError(f"converge needs at least {MIN_GRIDS} resolutions, got {len(resolutions)}")
    bodies = [make_body(r) for r in resolutions]
    h = np.array([representative_panel_size(b) for b in bodies])
    order = np.argsort(h)                         # finest first
    bodies = [bodies[i] for i in order]
    h = h[order]
    ratios = h[1:] / h[:-1]
    if np.any(ratios < 1.05):
        raise ValueError(f"representative panel sizes {np.round(h, 6).tolist()} m: consecutive meshes must differ "
                         "by 5 % at least (meshes too similar)")
    datasets = [solve_body(b, omega, wave_direction, water_depth=water_depth, method=method, **kwargs)
                for b in progress(bodies, "converge", unit="meshes")]
    fine = datasets[0]
    out = fine.copy()
    for name in _REAL_VARIABLES + _COMPLEX_VARIABLES:
        if name not in fine:
            continue
        dims = fine[name].dims
        f = np.stack([d[name].transpose(*dims).values for d in datasets])
        attrs = dict(fine[name].attrs)
        long_name = attrs.get("long_name", name)
        units = attrs.get("units", "")
        complex_var = np.iscomplexobj(f)
        parts = [grid_uncertainty(h, f.real)] + ([grid_uncertainty(h, f.imag)] if complex_var else [])
        if complex_var:
            joined = {k: parts[0][i] + 1j * parts[1][i] for i, k in enumerate(("value", "uncertainty", "error"))}
            joined["sigma"] = parts[0].sigma + 1j * parts[1].sigma
            stacked = {k: np.stack([getattr(parts[0], k), getattr(parts[1], k)]) for k in ("order", "fit", "status")}
            odims = ("part",) + dims
        else:
            joined = {k: getattr(parts[0], k) for k in ("value", "uncertainty", "error", "sigma")}
            stacked = {k: getattr(parts[0], k) for k in ("order", "fit", "status")}
            odims = dims
        out[name] = (dims, joined["value"], attrs)
        out[f"{name}_fine"] = (dims, f[0], {**attrs, "long_name": f"{long_name} (finest mesh)"})
        out[f"{name}_uncertainty"] = (dims, joined["uncertainty"], {
            "long_name": f"{long_name}: numerical uncertainty U of the finest-mesh value (Eca & Hoekstra 2014)",
            "units": units})
        out[f"{name}_error"] = (dims, joined["error"], {
            "long_name": f"{long_name}: discretisation error estimate of the finest-mesh value", "units": units})
        out[f"{name}_sigma"] = (dims, joined["sigma"], {
            "long_name": f"{long_name}: standard deviation of the least-squares fit", "units": units})
        out[f"{name}_order"] = (odims, stacked["order"], {"long_name": f"observed order of convergence of {name}",
                                                          "units": "1"})
        out[f"{name}_fit"] = (odims, stacked["fit"], {"long_name": f"error expansion fitted to {name}",
                                                      "flag_meanings": FIT_MEANINGS, "units": "1"})
        out[f"{name}_status"] = (odims, stacked["status"], {"long_name": f"convergence behaviour of {name}",
                                                            "flag_meanings": STATUS_MEANINGS, "units": "1"})
    if "part" in out.dims:
        out = out.assign_coords(part=["real", "imag"])
    out.attrs.update(
        convergence_method=("least-squares error fits and safety factors 1.25 / 3 of Eca & Hoekstra (2014), "
                            "J. Comput. Phys. 262, 104-130"),
        convergence_bie_method=str(method),
        convergence_nb_hull_panels=" ".join(str(int(d.attrs["nb_hull_panels"])) for d in datasets),
        convergence_panel_size=" ".join(f"{x:.6g}" for x in h),
    )
    n_bad = sum(int(out[v].isin([NOT_MONOTONE, DIVERGING]).sum()) for v in out.data_vars if v.endswith("_status"))
    if n_bad:
        LOG.warning("%d value(s) do not converge monotonically (irregular frequency or resonance?): not "
                    "extrapolated, Fs = 3, flagged in *_status", n_bad)
    return out
