"""2D shallow-draft strip theory (Wu & Price 1986, paper A §3.2, eqs. 20-22).

For L/B > 3 each cross-section's radiation and diffraction problems are
solved on its flat contour C_0 (the beam at z = 0) with the 2D free-surface
Green function of :mod:`seaload.sections.green` (deep or finite depth,
G ~ (1/2 pi) ln r, the paper's eq. 20 multiplied by -2 pi):

    phi(p) - nu ∫_{C_0} phi(q) G(p, q) dl = ∫_{C_0} v(q) G(p, q) dl,

v = dphi/dn with the normal out of the body (-z): v_3 = n_3 = -1,
v_4 = n_4 = -(y - y_r) per unit velocity, v_7 = dphi_0/dz (diffraction);
sway has n_2 = 0 on C_0.  Sectional coefficients (eq. 21)
a_ij = -rho Re ∫ psi_j n_i dl, b_ij = -rho omega Im ∫ psi_j n_i dl, and forces
(eq. 22) f_i = -i omega rho ∫_{C_w} phi_0 n_i dl (true rectangular contour,
closed form of :mod:`seaload.shallow.froude_krylov`) - i omega rho
∫_{C_0} phi_7 n_i dl.

Strip integration over x in [-L/2, L/2] (:func:`shallow_draft_strip`): the
3D normals are n_2, n_3, n_4 of the section and n_5 = -(x - x_r) n_3,
n_6 = (x - x_r) n_2, so A_IJ = ∫ C_I(x) a C_J(x)^T dx with C linear in x; the
sectional diffraction force at x is the one at x = 0 times e^{i k x cos beta}
(ordinary strip theory: the 2D diffraction problem is solved with the body
condition of the oblique incident wave in the section); Froude-Krylov forces
on the whole box, surge included (eq. 18).
"""

import logging

import numpy as np
import xarray as xr

from ..constants import DEFAULTS
from ..io import finalize_dataset
from ..sections import green
from ..sections.solve import BEAM_SEAS, DOFS_2D
from ..waves import airy_waves_velocity, check_wave_direction, wavenumber
from .froude_krylov import _gauss_nodes, depth_integrals, fk_from_integrals, prism_froude_krylov
from .plan import plan_rectangle
from .plate3d import _assemble, _check_common, _check_reference_point, _hydrostatics

LOG = logging.getLogger(__name__)

__all__ = ["shallow_draft_2d", "shallow_draft_strip", "flat_strip_solution"]


def _strip_panels(beam, n_panels):
    if not (isinstance(n_panels, (int, np.integer)) and n_panels >= 2):
        raise ValueError(f"n_panels must be an integer >= 2, got {n_panels!r}")
    # cosine spacing: the flat-plate potential has square-root edge behaviour
    y = -0.5 * beam * np.cos(np.linspace(0.0, np.pi, n_panels + 1))
    a = np.column_stack([y[:-1], np.zeros(n_panels)])
    b = np.column_stack([y[1:], np.zeros(n_panels)])
    return a, b


def flat_strip_solution(beam, omega, rhs_columns, *, water_depth=np.inf, n_panels=40, g=DEFAULTS["g"]):
    """Potential on the flat strip C_0 for prescribed normal velocities (eq. 20).

    Parameters
    ----------
    beam : float
        m.
    omega : float
        rad/s.
    rhs_columns : callable
        ``f(y) -> (n, m)`` normal velocities dphi/dn (normal -z) at the panel
        midpoints y (m), one column per problem.
    water_depth, n_panels, g
        m, panels on C_0 (cosine spacing), m/s^2.

    Returns
    -------
    y, lengths, phi : midpoints (m), panel lengths (m), potentials (n, m).
    """
    a, b = _strip_panels(beam, n_panels)
    mid = 0.5 * (a + b)
    ell = b[:, 0] - a[:, 0]
    nu = omega**2 / g
    S = green.panel_influence(mid, a, b, nu, water_depth)[0]
    v = np.asarray(rhs_columns(mid[:, 0]))
    phi = np.linalg.solve(np.eye(len(mid)) - nu * S, S @ v)
    return mid[:, 0], ell, phi


def _sectional(beam, draft, w, beta, water_depth, n_panels, rho, g, yr, zr):
    """Sectional a, b (3 x 3, Sway/Heave/Roll), diffraction and FK (n_beta, 3) at x = 0."""
    def rhs(y):
        n = np.column_stack([-np.ones_like(y), -(y - yr)])
        v7 = np.stack([airy_waves_velocity(0.0, y, 0.0, w, bb, water_depth, g)[:, 2] for bb in beta], axis=1)
        return np.hstack([n, v7])
    y, ell, phi = flat_strip_solution(beam, w, rhs, water_depth=water_depth, n_panels=n_panels, g=g)
    n = np.column_stack([-np.ones_like(y), -(y - yr)])
    integ = (n * ell[:, None]).T @ phi                 # (2, 2 + nb): Heave, Roll rows
    a = np.zeros((3, 3))
    bd = np.zeros((3, 3))
    a[1:, 1:] = -rho * integ[:, :2].real
    bd[1:, 1:] = -rho * w * integ[:, :2].imag
    dif = np.zeros((len(beta), 3), complex)
    dif[:, 1:] = (-1j * w * rho * integ[:, 2:]).T
    k, Zh, Z1, Zz = depth_integrals(w, draft, water_depth, g)
    fk = np.zeros((len(beta), 3), complex)
    ys, wy = _gauss_nodes(-beam / 2, beam / 2, k)
    for j, bb in enumerate(beta):
        ky = k * np.sin(bb)
        e = wy * np.exp(1j * ky * ys)
        f6 = fk_from_integrals(e.sum(), 0.0, e @ ys, 0.0, ky, Zh, Z1, Zz, (0.0, yr, zr), rho, g)
        fk[j] = f6[1:4]                                # per unit length: Sway, Heave, Roll
    return a, bd, dif, fk


def _check_beam(beam):
    if not (np.isfinite(beam) and beam > 0):
        raise ValueError(f"beam must be finite and > 0 m, got {beam!r}")


def shallow_draft_2d(beam, draft, omega, *, water_depth=np.inf, n_panels=40, rho=DEFAULTS["rho"],
                     g=DEFAULTS["g"], reference_point=(0.0, 0.0)):
    """Sectional coefficients of a flat-bottomed section by the 2D shallow-draft theory (eqs. 20-22).

    Parameters
    ----------
    beam, draft : float
        B and h of the rectangular section, m (h only enters the Froude-Krylov forces).
    omega : float or array_like
        rad/s, > 0.
    water_depth : float, default inf
        m, > draft.
    n_panels : int, default 40
        Panels on the flat contour C_0 (cosine spacing).
    rho, g : float
        kg/m^3, m/s^2.
    reference_point : (float, float)
        Roll axis (y_r, z_r), m.

    Returns
    -------
    xarray.Dataset
        Per unit length, dofs Sway, Heave, Roll, beam seas (wave_direction
        pi/2): the layout of :func:`seaload.solve_section`.  Sway added mass
        and damping are zero (n_2 = 0 on C_0).
    """
    _check_beam(beam)
    omega, water_depth = _check_common(draft, omega, water_depth, rho, g)
    rp = np.asarray(reference_point, float)
    if rp.shape != (2,) or not np.all(np.isfinite(rp)):
        raise ValueError(f"reference_point must be (y_r, z_r) in m, got {reference_point!r}")
    res = [_sectional(beam, draft, w, [BEAM_SEAS], water_depth, n_panels, rho, g, rp[0], rp[1]) for w in omega]
    k = wavenumber(omega, water_depth, g)
    dofs = list(DOFS_2D)
    ds = xr.Dataset(
        {"added_mass": (("omega", "influenced_dof", "radiating_dof"), np.stack([r[0] for r in res])),
         "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), np.stack([r[1] for r in res])),
         "diffraction_force": (("omega", "wave_direction", "influenced_dof"), np.stack([r[2] for r in res])),
         "Froude_Krylov_force": (("omega", "wave_direction", "influenced_dof"), np.stack([r[3] for r in res]))},
        coords={"omega": omega, "wave_direction": [BEAM_SEAS], "influenced_dof": dofs, "radiating_dof": dofs,
                "wavenumber": ("omega", k), "wavelength": ("omega", 2 * np.pi / k),
                "period": ("omega", 2 * np.pi / omega), "rho": float(rho), "g": float(g),
                "water_depth": float(water_depth)},
    )
    ds["excitation_force"] = ds.Froude_Krylov_force + ds.diffraction_force
    ds.attrs.update(per_unit_length=1, reference_point=str(rp.tolist()), nb_panels=int(n_panels))
    params = {"solver": "seaload.shallow.shallow_draft_2d", "beam": float(beam), "draft": float(draft),
              "n_panels": int(n_panels), "water_depth": water_depth, "rho": float(rho), "g": float(g),
              "reference_point": rp.tolist()}
    return finalize_dataset(ds, parameters=params, method="shallow_draft_2d (Wu & Price 1986 eqs. 20-22)")


#: Section dofs (Sway, Heave, Roll) -> body dofs (Surge..Yaw): C(x) = C0 + (x - x_r) C1.
_C0 = np.zeros((6, 3))
_C0[1, 0] = _C0[2, 1] = _C0[3, 2] = 1.0
_C1 = np.zeros((6, 3))
_C1[4, 1] = -1.0   # n_5 = -(x - x_r) n_3
_C1[5, 0] = 1.0    # n_6 = (x - x_r) n_2


def shallow_draft_strip(length, beam, draft, omega, wave_direction=0.0, *, water_depth=np.inf, n_panels=40,
                        rho=DEFAULTS["rho"], g=DEFAULTS["g"], reference_point=(0.0, 0.0, 0.0), mass_model=None):
    """6-dof dataset of a rectangular barge by 2D shallow-draft strip theory (Wu & Price 1986 §3.2).

    Parameters
    ----------
    length, beam, draft : float
        L (x), B (y), h, m; the theory is meant for L/B > 3 (a warning is logged otherwise).
    omega : float or array_like
        rad/s, > 0.
    wave_direction : float or array_like, default 0
        Direction of propagation, rad.
    water_depth, n_panels, rho, g
        As :func:`shallow_draft_2d`.
    reference_point : 3-tuple
        Rotation centre (x_r, y_r, z_r), m.
    mass_model : seaload.motions.MassModel, optional
        Adds ``hydrostatic_stiffness`` and ``inertia_matrix``.

    Returns
    -------
    xarray.Dataset
        The layout of :func:`shallow_draft_3d` (Surge..Yaw); comparable with
        :func:`seaload.bem3d.solve_body`.
    """
    for name, v in (("length", length), ("beam", beam)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0 m, got {v!r}")
    omega, water_depth = _check_common(draft, omega, water_depth, rho, g)
    beta = check_wave_direction(wave_direction)
    c = _check_reference_point(reference_point)
    if length / beam <= 3:
        LOG.warning("shallow_draft_strip: L/B = %.3g <= 3, outside the range of the 2D theory", length / beam)
    xr_ = c[0]
    L0, L1, L2 = length, -xr_ * length, length**3 / 12 + xr_**2 * length
    nw, nb = omega.size, beta.size
    A = np.zeros((nw, 6, 6))
    B = np.zeros((nw, 6, 6))
    dif = np.zeros((nw, nb, 6), complex)
    for i, w in enumerate(omega):
        a, bd, f, _ = _sectional(beam, draft, w, beta, water_depth, n_panels, rho, g, c[1], c[2])
        for out, m in ((A, a), (B, bd)):
            out[i] = (L0 * _C0 @ m @ _C0.T + L1 * (_C0 @ m @ _C1.T + _C1 @ m @ _C0.T) + L2 * _C1 @ m @ _C1.T)
        k = float(wavenumber(w, water_depth, g))
        xs, wx = _gauss_nodes(-length / 2, length / 2, k)
        for j, bb in enumerate(beta):
            e = wx * np.exp(1j * k * np.cos(bb) * xs)
            dif[i, j] = _C0 @ f[j] * e.sum() + _C1 @ f[j] * (e @ (xs - xr_))
    fk = prism_froude_krylov(plan_rectangle(length, beam), draft, omega, beta, water_depth=water_depth, rho=rho, g=g,
                             reference_point=c)
    hs = _hydrostatics(plan_rectangle(length, beam), draft, mass_model, c, rho, g)
    params = {"solver": "seaload.shallow.shallow_draft_strip", "length": float(length), "beam": float(beam),
              "draft": float(draft), "n_panels": int(n_panels), "water_depth": water_depth, "rho": float(rho),
              "g": float(g), "reference_point": c.tolist()}
    return _assemble(omega, beta, A, B, fk, dif, water_depth=water_depth, rho=rho, g=g, reference_point=c,
                     hydrostatics=hs, parameters=params, attrs={"nb_panels": int(n_panels)},
                     method="shallow_draft_strip (Wu & Price 1986 eqs. 20-22, strip integration)")
