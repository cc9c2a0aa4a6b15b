"""3D shallow-draft theory (Wu & Price 1986, paper A §3.1, eqs. 13-19).

For B/h >> 1 and a flat bottom, the radiation and diffraction problems are
solved on the flat projection S_0 of the hull onto z = 0.  There
dphi/dn = -dphi/dz and, as G satisfies the free-surface condition,
dG/dn = -nu G (eq. 13, nu = omega^2/g): Green's identity loses its
double layer and becomes, in the normalisation G ~ -1/(4 pi r) of Capytaine
(paper: G ~ 1/r, the same equation multiplied by -4 pi; eq. 14)

    phi(P) - nu ∬_{S_0} phi(Q) G(P, Q) dS = ∬_{S_0} v(Q) G(P, Q) dS,   P on S_0,

with v = dphi/dn on S_0 (normal out of the body, -z): v_j = n_j for a unit
velocity of the rigid mode j (n_3 = -1, n_4 = -(y - c_y), n_5 = x - c_x;
surge, sway and yaw have n_j = 0 on S_0), v_7 = -dphi_0/dn = dphi_0/dz for
diffraction (eq. 15).  G is Capytaine's Delhommeau free-surface Green
function for source and field points on z = 0 (the off-diagonal
influence coefficients ``S`` of ``Delhommeau.evaluate``).  The self-influence
coefficients of panels on z = 0 are replaced by a polar-coordinate
quadrature of the exact deep-water Green function on the free surface,

    G(R) = -1/(2 pi R) + (nu/4) [H_0(nu R) + Y_0(nu R)] - i (nu/2) J_0(nu R)

(Struve H_0, Bessel Y_0, J_0; Wehausen & Laitone 1960 §13 with z = zeta = 0),
because Capytaine 3.0's own diagonal for such panels has the wrong sign of
its imaginary part (+nu A/2 instead of -nu A/2; compare its off-diagonal
terms, which agree with this formula).  In finite depth the smooth
difference G_d - G_inf(nu) at R -> 0 (same log singularity) is added, taken
from Capytaine's finite- and infinite-depth functions at a small distance.

Coefficients (eq. 16) and forces (eq. 17): per unit velocity potential psi_j,
A_ij = -rho Re ∬ psi_j n_i dS, B_ij = -rho omega Im ∬ psi_j n_i dS (the
project's F = (omega^2 A + i omega B) xi), F_i = -i omega rho ∬_{S_w} phi_0 n_i
dS (true wetted surface, :mod:`seaload.shallow.froude_krylov`) - i omega rho
∬_{S_0} phi_7 n_i dS.  Horizontal modes have no added mass, damping or
diffraction force: their motions follow from eq. (18), the vertical ones
from eq. (19) (:func:`shallow_draft_rao`).
"""

import logging

import numpy as np
import xarray as xr
from scipy.linalg import lu_factor, lu_solve
from scipy.spatial import cKDTree
from scipy.special import j0, struve, y0
from threadpoolctl import threadpool_limits

import capytaine as cpt

from ..bem3d.meshes import max_edge_length
from ..bem3d.solve import GREEN_FUNCTION_SETTINGS
from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..io import finalize_dataset
from ..motions import MassModel, hydrostatic_stiffness, inertia_matrix, rao
from ..waves import airy_waves_velocity, check_omega, check_water_depth, check_wave_direction, wavenumber
from .froude_krylov import prism_froude_krylov
from .plan import PlanForm

LOG = logging.getLogger(__name__)

__all__ = ["shallow_draft_3d", "shallow_draft_rao", "plate_influence", "VERTICAL_DOFS", "HORIZONTAL_DOFS"]

VERTICAL_DOFS = ("Heave", "Roll", "Pitch")
HORIZONTAL_DOFS = ("Surge", "Sway", "Yaw")
_IV = [RIGID_BODY_DOFS.index(d) for d in VERTICAL_DOFS]

_GX, _GW = np.polynomial.legendre.leggauss(10)


def _green_function():
    # Delhommeau with the workbook's deterministic finite-depth settings;
    # "low_freq" singularities are the only ones Capytaine supports on z = 0.
    return cpt.Delhommeau(gf_singularities="low_freq", **GREEN_FUNCTION_SETTINGS)


def _deep_free_surface_green(R, nu):
    """Exact deep-water G on z = zeta = 0 (module formula), R > 0 array, 1/m."""
    x = nu * R
    return -1.0 / (2 * np.pi * R) + 0.25 * nu * (struve(0, x) + y0(x)) - 0.5j * nu * j0(x)


def _self_integrals(mesh, nu):
    """∬_{panel i} G(c_i, q) dS_q for every panel (deep water, on z = 0), by polar quadrature about c_i.

    Per edge, the triangle (c, a, b) in polar coordinates: ∫ dtheta ∫_0^{R(theta)} G(R) R dR.
    The Rankine part gives -R(theta)/(2 pi); the log part of Y_0,
    (nu/2pi)(ln(nu R/2) + gamma), is integrated in R analytically, the
    (smooth) remainder by 10-point Gauss in R; 10-point Gauss in theta
    (relative change < 1e-7 from 16 points on square and triangular panels).
    """
    v = mesh.vertices[mesh.faces][:, :, :2] - mesh.faces_centers[:, None, :2]   # (n, 4, 2) about the centres
    # congruent panels (structured grids) share their self-integral: compute each shape once
    scale = float(np.sqrt(mesh.faces_areas.max()))
    keys = np.round(v.reshape(len(v), -1) / scale, 9)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    return _self_integrals_about_origin(v[first], nu)[inverse.ravel()]


def _self_integrals_about_origin(v, nu):
    """Polar quadrature of ∬ G dS over panels with vertices ``v`` (n, 4, 2) about the origin (see above)."""
    with np.errstate(divide="ignore", invalid="ignore"):   # degenerate (triangle) edges are masked out
        return _polar_quadrature(v, nu)


def _polar_quadrature(v, nu):
    d1, d2 = v[:, 2] - v[:, 0], v[:, 3] - v[:, 1]
    area_scale = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / 2 + 1e-300
    gam = np.euler_gamma
    out = np.zeros(len(v), complex)
    t = 0.5 * (_GX + 1)
    for e in range(4):
        a = v[:, e]
        b = v[:, (e + 1) % 4]
        th_a = np.arctan2(a[:, 1], a[:, 0])
        dth = np.angle(np.exp(1j * (np.arctan2(b[:, 1], b[:, 0]) - th_a)))   # in (-pi, pi]
        edge = b - a
        L = np.hypot(edge[:, 0], edge[:, 1])
        ok = L > 1e-14 * np.sqrt(area_scale)
        if not np.any(ok):
            continue
        # distance along direction theta to the edge line
        nrm = np.column_stack([edge[:, 1], -edge[:, 0]]) / np.where(ok, L, 1.0)[:, None]
        p = np.abs(np.sum(a * nrm, axis=1))
        th = th_a[:, None] + dth[:, None] * t[None, :]         # (n, q)
        cosang = np.abs(np.cos(th) * nrm[:, 0:1] + np.sin(th) * nrm[:, 1:2])
        Rm = p[:, None] / np.maximum(cosang, 1e-300)
        # ∫_0^Rm G R dR
        rank = -Rm / (2 * np.pi)
        logpart = nu / (2 * np.pi) * (0.5 * Rm**2 * (np.log(nu * Rm / 2) + gam) - 0.25 * Rm**2)
        r = Rm[..., None] * t[None, None, :]                   # (n, q, q)
        x = nu * r
        smooth = (0.25 * nu * (struve(0, x) + y0(x)) - nu / (2 * np.pi) * (np.log(x / 2) + gam)
                  - 0.5j * nu * j0(x))
        radial = rank + logpart + Rm * np.sum(0.5 * _GW * smooth * r, axis=-1)
        out[ok] += (np.abs(dth) * np.sum(0.5 * _GW[None, :] * radial, axis=1))[ok]
    return out


def _finite_depth_offset(gf, k0, nu, water_depth):
    """Limit R -> 0 of G_d(k0) - G_inf(nu) on z = 0 (smooth), from Capytaine at R = delta, 1/m."""
    # delta = 3 % of the smaller length scale: the real part then varies by
    # ~1e-3 1/m between delta = 10 % and 3 % in shallow water (k0 d = 0.6),
    # i.e. < 1e-3 of the self-influence of any panel; eps >= 1e-4 m because
    # Capytaine merges closer vertices.
    eps = max(0.03 * min(water_depth, 1.0 / k0) / 20, 1e-4)
    delta = 20 * eps
    # a tiny square of side eps, as two rectangles (Capytaine 3.0 mishandles one-face meshes)
    xs = np.array([-0.5, 0.0, 0.5]) * eps
    verts = np.array([[x, y, 0.0] for x in xs for y in (-eps / 2, eps / 2)])
    tiny = cpt.Mesh(verts, np.array([[0, 2, 3, 1], [2, 4, 5, 3]]))
    pt = np.array([[delta, 0.0, 0.0]])
    sd, _ = gf.evaluate(pt, tiny, free_surface=0.0, water_depth=water_depth, wavenumber=k0,
                        early_dot_product=False)
    si, _ = gf.evaluate(pt, tiny, free_surface=0.0, water_depth=np.inf, wavenumber=nu, early_dot_product=False)
    return complex((np.sum(sd) - np.sum(si)) / eps**2)


def plate_influence(mesh, omega, *, water_depth=np.inf, g=DEFAULTS["g"], green_function=None, rows=None):
    """Influence matrix S_ij = ∬_{panel j} G(c_i, q) dS of a panel mesh lying on z = 0, m.

    Parameters
    ----------
    mesh : capytaine.Mesh
        Panels on z = 0 (collocation at the panel centres).
    omega : float
        rad/s.
    water_depth : float
        m.
    g : float
        m/s^2.
    green_function : capytaine.Delhommeau, optional
    rows : array of int, optional
        Collocation panels (rows) wanted; default all.

    Returns
    -------
    numpy.ndarray, complex, (n_rows, n)
        With G ~ -1/(4 pi r) (Capytaine's normalisation); diagonal by
        :func:`_self_integrals` (module docstring).
    """
    gf = green_function or _green_function()
    nu = omega**2 / g
    k = float(wavenumber(omega, water_depth, g))
    rows = np.arange(mesh.nb_faces) if rows is None else np.asarray(rows, int)
    S, _ = gf.evaluate(mesh.faces_centers[rows], mesh, free_surface=0.0, water_depth=water_depth, wavenumber=k,
                       early_dot_product=False)
    S = np.array(S, dtype=complex)
    diag = _self_integrals(mesh, nu)[rows]
    if np.isfinite(water_depth):
        diag = diag + mesh.faces_areas[rows] * _finite_depth_offset(gf, k, nu, water_depth)
    S[np.arange(len(rows)), rows] = diag
    return S


def _mirror_group(mesh, tol=1e-9):
    """Reflection symmetries of a plate mesh in x = 0 and y = 0 (as Capytaine's ReflectionSymmetricMesh).

    Returns ``(quarter, elements)``: the panels of the fundamental region and,
    per group element, its mirror signs (ex, ey) in {0, 1} and the image index
    of every panel.  No panel centre may lie on a symmetry plane.
    """
    c = mesh.faces_centers[:, :2]
    scale = tol * max(1.0, float(np.abs(c).max()))
    tree = cKDTree(c)
    planes = []
    for axis in (0, 1):
        m = c.copy()
        m[:, axis] *= -1
        dist, idx = tree.query(m)
        same_area = np.allclose(mesh.faces_areas[idx], mesh.faces_areas, rtol=1e-9)
        if np.all(dist < scale) and same_area and not np.any(np.abs(c[:, axis]) < scale):
            planes.append((axis, idx))
    n = len(c)
    elements = [((0, 0), np.arange(n))]
    for axis, idx in planes:
        elements += [(tuple(1 if a == axis else e for a, e in enumerate(signs)), idx[perm]) for signs, perm in elements]
    quarter = np.ones(n, bool)
    for axis, _ in planes:
        quarter &= c[:, axis] < 0
    return np.nonzero(quarter)[0], elements


def _solve_symmetric(mesh, w, nu, rhs_v, gf, water_depth, g, symmetry):
    """phi on all panels for (I - nu S) phi = S v, block-diagonalised by the mirror symmetries."""
    q, elements = _mirror_group(mesh) if symmetry else (np.arange(mesh.nb_faces), [((0, 0), np.arange(mesh.nb_faces))])
    SQ = plate_influence(mesh, w, water_depth=water_depth, g=g, green_function=gf, rows=q)
    phi = np.zeros((mesh.nb_faces, rhs_v.shape[1]), complex)
    used = {e for e, _ in elements}
    parities = [(px, py) for px in (1, -1) for py in (1, -1)
                if (px == 1 or (1, 0) in used) and (py == 1 or (0, 1) in used)]
    for px, py in parities:
        chi = [px ** ex * py ** ey for (ex, ey), _ in elements]
        Sp = sum(x * SQ[:, perm[q]] for x, (_, perm) in zip(chi, elements))
        vp = sum(x * rhs_v[perm[q]] for x, (_, perm) in zip(chi, elements)) / len(elements)
        phip = lu_solve(lu_factor(np.eye(len(q)) - nu * Sp), Sp @ vp)
        for x, (_, perm) in zip(chi, elements):
            phi[perm[q]] += x * phip
    return phi


def _check_common(draft, omega, water_depth, rho, g):
    if not (np.isfinite(draft) and draft > 0):
        raise ValueError(f"draft must be finite and > 0 m, got {draft!r}")
    omega = np.atleast_1d(check_omega(omega))
    if omega.ndim != 1:
        raise ValueError("omega must be a scalar or a 1-D array (rad/s)")
    water_depth = float(check_water_depth(water_depth))
    if not water_depth > draft:
        raise ValueError(f"water_depth = {water_depth:g} m must exceed the draft {draft:g} m")
    for name, v in (("rho", rho), ("g", g)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    return omega, water_depth


def _check_reference_point(reference_point):
    c = np.asarray(reference_point, float)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise ValueError(f"reference_point must be (x, y, z) in m, got {reference_point!r}")
    return c


def _assemble(omega, beta, added_mass, damping, fk, diffraction, *, water_depth, rho, g, reference_point,
              hydrostatics=None, attrs=None, parameters=None, method=None):
    """Project dataset (Capytaine's layout) from (n_omega, 6, 6) coefficients and (n_omega, n_beta, 6) forces."""
    k = wavenumber(omega, water_depth, g)
    dofs = list(RIGID_BODY_DOFS)
    ds = xr.Dataset(
        {
            "added_mass": (("omega", "influenced_dof", "radiating_dof"), added_mass),
            "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), damping),
            "Froude_Krylov_force": (("omega", "wave_direction", "influenced_dof"), fk),
            "diffraction_force": (("omega", "wave_direction", "influenced_dof"), diffraction),
        },
        coords={"omega": omega, "wave_direction": beta, "influenced_dof": dofs, "radiating_dof": dofs,
                "wavenumber": ("omega", k), "wavelength": ("omega", 2 * np.pi / k),
                "period": ("omega", 2 * np.pi / omega), "freq": ("omega", omega / (2 * np.pi)),
                "rho": float(rho), "g": float(g), "water_depth": float(water_depth)},
    )
    ds["excitation_force"] = ds.Froude_Krylov_force + ds.diffraction_force
    if hydrostatics is not None:
        ds["hydrostatic_stiffness"] = hydrostatics[0]
        ds["inertia_matrix"] = hydrostatics[1]
    ds.attrs.update(attrs or {})
    ds.attrs["rotation_center"] = str(np.asarray(reference_point, float).tolist())
    return finalize_dataset(ds, parameters=parameters, method=method)


def _hydrostatics(plan, draft, mass_model, reference_point, rho, g):
    """(stiffness, inertia) DataArrays of a free-floating wall-sided body (seaload.motions)."""
    if mass_model is None:
        return None
    if not isinstance(mass_model, MassModel):
        raise ValueError("mass_model must be a seaload.motions.MassModel")
    m = plan.moments()
    volume = m["area"] * draft
    xf, yf = m["center"]
    c = hydrostatic_stiffness(
        waterplane_area=m["area"], waterplane_center=(xf, yf), waterplane_inertia=(m["Ixx"], m["Iyy"], m["Ixy"]),
        displaced_volume=volume, center_of_buoyancy=(xf, yf, -draft / 2), mass=mass_model.mass,
        center_of_gravity=mass_model.center_of_gravity, rotation_center=reference_point, rho=rho, g=g)
    return c, inertia_matrix(mass_model, reference_point)


def _default_panel_size(plan, omega_max, water_depth, g):
    x0, x1, y0, y1 = plan.extent()
    lam = 2 * np.pi / float(wavenumber(omega_max, water_depth, g))
    return min(min(x1 - x0, y1 - y0) / 8.0, lam / 8.0)


def _solve_plate(mesh, omega, beta, nmodes, gf, water_depth, rho, g, A, B, dif, symmetry=True):
    """Eq. (14) for the three vertical modes and each diffraction problem (fills A, B, dif)."""
    centers, areas = mesh.faces_centers, mesh.faces_areas
    for i, w in enumerate(omega):
        nu = w**2 / g
        v7 = np.stack([airy_waves_velocity(centers[:, 0], centers[:, 1], 0.0, w, b, water_depth, g)[:, 2]
                       for b in beta], axis=1)
        phi = _solve_symmetric(mesh, w, nu, np.hstack([nmodes, v7]), gf, water_depth, g, symmetry)
        integ = (nmodes * areas[:, None]).T @ phi          # ∬ phi n_i dS, (3, 3 + nb)
        A[i][np.ix_(_IV, _IV)] = -rho * integ[:, :3].real
        B[i][np.ix_(_IV, _IV)] = -rho * w * integ[:, :3].imag
        dif[i][:, _IV] = (-1j * w * rho * integ[:, 3:]).T


def shallow_draft_3d(plan, draft, omega, wave_direction=0.0, *, water_depth=np.inf, panel_size=None,
                     rho=DEFAULTS["rho"], g=DEFAULTS["g"], reference_point=(0.0, 0.0, 0.0), mass_model=None,
                     symmetry=True, n_threads=1):
    """Wu & Price (1986) 3D shallow-draft theory: hydrodynamic dataset of a wall-sided flat-bottomed body.

    Parameters
    ----------
    plan : seaload.shallow.PlanForm
        Waterplane (= S_0): :func:`plan_rectangle`, :func:`plan_triangle`, :func:`twin_pontoons`, :func:`polygon`.
    draft : float
        h, m (used by the Froude-Krylov forces and hydrostatics only).
    omega : float or array_like
        rad/s, > 0.
    wave_direction : float or array_like, default 0
        Direction of propagation beta, rad.
    water_depth : float, default inf
        m, > draft.
    panel_size : float, optional
        Largest panel edge of S_0, m (default: min(plan length, beam)/8 and
        the shortest wavelength / 8).
    rho, g : float
        kg/m^3 (1000), m/s^2 (9.81).
    reference_point : 3-tuple, default (0, 0, 0)
        Rotation centre of Roll, Pitch, Yaw, m.
    mass_model : seaload.motions.MassModel, optional
        If given, ``hydrostatic_stiffness`` and ``inertia_matrix`` are added.
    symmetry : bool, default True
        Use the mirror symmetries of S_0 in x = 0 and y = 0 (detected): one
        quarter of the influence rows and four quarter-size LU
        factorisations instead of one full one (the same result to round-off).
    n_threads : int or None, default 1
        BLAS/OpenMP threads (threadpoolctl), as :func:`seaload.bem3d.solve_body`; None: no limit.

    Returns
    -------
    xarray.Dataset
        Capytaine's layout and signs (``added_mass``, ``radiation_damping``
        on (omega, influenced_dof, radiating_dof); ``Froude_Krylov_force``,
        ``diffraction_force``, ``excitation_force`` on (omega,
        wave_direction, influenced_dof), per m of wave amplitude); added mass,
        damping and diffraction are zero in Surge, Sway, Yaw (eq. 18).
        ``attrs``: ``nb_panels`` (unknowns), ``panel_size`` (largest edge, m).

    Raises
    ------
    ValueError
        Non-positive draft or frequency, water depth not deeper than the
        draft, |wave_direction| > 2 pi, not a PlanForm.
    """
    if not isinstance(plan, PlanForm):
        raise ValueError("plan must be a seaload.shallow.PlanForm (rectangle, triangle, twin_pontoons, polygon)")
    omega, water_depth = _check_common(draft, omega, water_depth, rho, g)
    beta = check_wave_direction(wave_direction)
    c = _check_reference_point(reference_point)
    if panel_size is None:
        panel_size = _default_panel_size(plan, omega.max(), water_depth, g)
    mesh = plan.mesh(panel_size)
    centers = mesh.faces_centers
    n = mesh.nb_faces
    nmodes = np.column_stack([-np.ones(n), -(centers[:, 1] - c[1]), centers[:, 0] - c[0]])  # Heave, Roll, Pitch
    gf = _green_function()
    nw, nb = omega.size, beta.size
    A = np.zeros((nw, 6, 6))
    B = np.zeros((nw, 6, 6))
    dif = np.zeros((nw, nb, 6), complex)
    with threadpool_limits(limits=n_threads):
        _solve_plate(mesh, omega, beta, nmodes, gf, water_depth, rho, g, A, B, dif, symmetry)
    fk = prism_froude_krylov(plan, draft, omega, beta, water_depth=water_depth, rho=rho, g=g, reference_point=c)
    hs = _hydrostatics(plan, draft, mass_model, c, rho, g)
    params = {"solver": "seaload.shallow.shallow_draft_3d", "plan": plan.name,
              "polygons": [p.vertices.tolist() for p in plan.polygons], "draft": float(draft),
              "panel_size": float(panel_size), "nb_panels": int(n), "water_depth": water_depth,
              "rho": float(rho), "g": float(g), "reference_point": c.tolist()}
    return _assemble(omega, beta, A, B, fk, dif, water_depth=water_depth, rho=rho, g=g, reference_point=c,
                     hydrostatics=hs, parameters=params, method="shallow_draft_3d (Wu & Price 1986 eqs. 13-19)",
                     attrs={"nb_panels": int(n), "panel_size": float(max_edge_length(mesh))})


def shallow_draft_rao(ds, *, inertia_matrix=None, hydrostatic_stiffness=None, additional_damping=None):
    """Motions by Wu & Price (1986) eqs. (18)-(19): horizontal and vertical modes decoupled.

    Surge, sway and yaw from eq. (18), X_i = F_i / (-omega^2 M_ii) (Froude-
    Krylov forces only, no added mass, damping or restoring); heave, roll and
    pitch from eq. (19), the 3 x 3 system (M + A, B, C) of
    :func:`seaload.motions.rao` restricted to those dofs.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`shallow_draft_3d` or :func:`shallow_draft_strip` (all six dofs).
    inertia_matrix, hydrostatic_stiffness : DataArray, optional
        Default: the dataset's.
    additional_damping : optional
        As :func:`seaload.motions.rao` (vertical dofs).

    Returns
    -------
    xarray.DataArray
        ``RAO`` on (omega, wave_direction, radiating_dof), Surge..Yaw.
    """
    m = inertia_matrix if inertia_matrix is not None else ds.get("inertia_matrix")
    c = hydrostatic_stiffness if hydrostatic_stiffness is not None else ds.get("hydrostatic_stiffness")
    if m is None or c is None:
        raise ValueError("shallow_draft_rao needs inertia_matrix and hydrostatic_stiffness (pass mass_model= "
                         "to the solver or give them here)")
    dofs = list(RIGID_BODY_DOFS)
    m = xr.DataArray(np.asarray(m), dims=("influenced_dof", "radiating_dof"),
                     coords={"influenced_dof": dofs, "radiating_dof": dofs})
    c = xr.DataArray(np.asarray(c), dims=m.dims, coords=m.coords)
    vert = list(VERTICAL_DOFS)
    sub = ds.sel(influenced_dof=vert, radiating_dof=vert)
    xv = rao(sub, inertia_matrix=m.sel(influenced_dof=vert, radiating_dof=vert),
             hydrostatic_stiffness=c.sel(influenced_dof=vert, radiating_dof=vert),
             additional_damping=additional_damping)
    w = ds.omega.values
    f = ds.excitation_force.transpose("omega", "wave_direction", "influenced_dof").sel(influenced_dof=dofs).values
    xi = np.empty_like(f)
    for i, d in enumerate(dofs):
        if d in vert:
            xi[..., i] = xv.sel(radiating_dof=d).transpose("omega", "wave_direction").values
        else:
            mii = float(m.sel(influenced_dof=d, radiating_dof=d))
            if mii > 0:
                xi[..., i] = f[..., i] / (-(w[:, None] ** 2) * mii)
            else:   # e.g. zero radii of gyration: the yaw response is undefined
                LOG.warning("shallow_draft_rao: M_%s = %g, RAO set to NaN", d, mii)
                xi[..., i] = np.nan
    out = xr.DataArray(xi, dims=("omega", "wave_direction", "radiating_dof"),
                       coords={"omega": ds.omega, "wave_direction": ds.wave_direction, "radiating_dof": dofs})
    out.name = "RAO"
    out.attrs = {"long_name": "Response amplitude operator (Wu & Price 1986 eqs. 18-19)", "units": "m/m or rad/m"}
    return out
