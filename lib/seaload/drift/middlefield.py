"""Control-surface ("middle-field") mean drift force and yaw moment: momentum flux through a vertical cylinder.

A third route to the horizontal mean drift loads, between the near field
(pressure on the hull) and the far field (Kochin function at infinity):
momentum conservation in the fluid between the hull S_B and a vertical
circular control cylinder S_C of radius R around it (X.-B. Chen 2007,
"Middle-field formulation for the computation of wave-drift loads",
J. Eng. Math. 59, 61-82, whose starting point this is; Ferreira & Lee 1994
for the control-surface form).  The free surface carries no momentum flux
(p = 0 and the fluid moves with it) and the flat sea bed no horizontal
pressure force, so for any R the mean horizontal force on the body (per unit
wave amplitude squared, n = e_r out of the control volume, v = grad Phi of
the total first-order potential, zeta = (i omega / g) Phi(z = 0))::

    F_h = - rho g / 4 ∮_C |zeta|^2 e_r R dtheta
          + ∬_{S_C} [ rho / 4 |v|^2 e_r - rho / 2 Re(v_h conj(v_r)) ] R dtheta dz,

    M_z = - rho / 2 ∬_{S_C} R Re(v_theta conj(v_r)) R dtheta dz       (about the cylinder's axis)

(the first line from the pressure between z = 0 and zeta, -rho g z plus
rho g zeta; the mean second-order pressure at a fixed point is -rho |v|^2 / 4,
the second-order potential has zero mean).  Only the vertical force and the
roll and pitch moments need Chen's free-surface integral; they are not
computed here (use the near field).  The integrands are smooth on S_C, away
from the hull's sharp edges that make the near field converge slowly; R ->
infinity gives the far field of :mod:`seaload.drift.farfield`, and the result
does not depend on R: measured (tests/test_drift_routes.py, direct method)
within 0.02-0.2 % of the far field for R from 1.25 to 2.2 times the body's
horizontal radius, on a truncated cylinder in finite depth and a free barge
in deep water (yaw included).

Velocities at the control points: from the source distribution (indirect
solutions) with Capytaine's Green function matrices, or (direct solutions,
which have no sources) from Green's representation over the hull,
Phi_s(x) = ∬ (G dPhi_s/dn - Phi_s dG/dn) dS (Capytaine's G, normals out of
the body), evaluated on the cylinder and on two cylinders of radius
R -/+ h: d/dr by the central difference (:func:`radial_step`: h k <= 0.02,
truncation error below 1e-4; much smaller steps pick up the piecewise
interpolation of the tabulated Green function), d/dtheta spectrally on the equispaced periodic nodes, d/dz by the
Gauss-Legendre differentiation of each vertical segment
(:func:`vertical_differentiation`).  Three evaluations of the representation
instead of the six of a Cartesian stencil: half the cost, the same distance
from the far field (paper D barge, 4.5 m panels, d = 10, 30, 200 m, 64
directions: middle - far within 0.16 % of the largest force either way).

Quadrature: the periodic trapezoidal rule in theta (``n_theta`` points) and
composite Gauss-Legendre in z on segments that double in length downwards
from the draft, down to the sea bed (exact truncation) or, in deep water, to
z_b = -max(DEEP_TRUNCATION / (2k), 4 T), where the wave terms are below
exp(-DEEP_TRUNCATION) of their surface values.
"""

import numpy as np
from numpy.polynomial.legendre import leggauss

from ..waves import airy_waves_potential, airy_waves_velocity
from .farfield import check_solution, drift_dataset, horizontal_radius, problem_weights, rigid_motion
from .hull import hull_mesh

__all__ = ["middle_field_drift", "control_cylinder_quadrature", "vertical_differentiation", "radial_step",
           "FD_STEP", "DEEP_TRUNCATION"]

#: Radial central-difference step of Green's representation, as a fraction of the length scale
#: min(1/k, R - r_body) of the field on the control cylinder (see :func:`radial_step`).
FD_STEP = 0.02
#: Deep water: the control cylinder stops where exp(2 k z) = exp(-DEEP_TRUNCATION).
DEEP_TRUNCATION = 20.0
#: Gauss-Legendre points per vertical segment.
N_GAUSS = 8


def _vertical_edges(draft, wavenumber, water_depth):
    """Segment ends (depths below z = 0, m) of the vertical quadrature: T/2, T, then doubling to the bottom."""
    bottom = water_depth if np.isfinite(water_depth) else max(DEEP_TRUNCATION / (2 * wavenumber), 4 * draft)
    edges = [0.0, 0.5 * draft, draft]
    while edges[-1] < bottom:
        edges.append(min(2 * edges[-1], bottom))
    edges = np.array(edges[: np.searchsorted(edges, bottom) + 1])
    edges[-1] = bottom
    return edges


def control_cylinder_quadrature(radius, draft, wavenumber, water_depth=np.inf, *, n_theta=None,
                                center=(0.0, 0.0), n_gauss=N_GAUSS):
    """Nodes and weights on the control cylinder.

    Parameters
    ----------
    radius : float
        R, m.
    draft : float
        Body draft T, m (scale of the first vertical segments).
    wavenumber : float
        k, rad/m.
    water_depth : float, default inf
        m.
    n_theta : int, optional
        Default max(128, 4 k R + 64) rounded up to a multiple of 8.
    center : (float, float)
        Axis of the cylinder, m.

    Returns
    -------
    theta : ndarray (n_theta,)
    z, wz : ndarray (n_z,)
        Vertical nodes (m) and weights (m).
    """
    if not (radius > 0 and draft > 0 and wavenumber > 0):
        raise ValueError("radius, draft and wavenumber must be > 0")
    nt = n_theta if n_theta is not None else max(128, int(np.ceil((4 * wavenumber * radius + 64) / 8) * 8))
    theta = 2 * np.pi * np.arange(nt) / nt
    edges = _vertical_edges(draft, wavenumber, water_depth)
    x, w = leggauss(n_gauss)
    z, wz = [], []
    for top, bot in zip(edges[:-1], edges[1:]):
        z.append(-(top + (bot - top) * (x + 1) / 2))
        wz.append(w * (bot - top) / 2)
    return theta, np.concatenate(z), np.concatenate(wz)


def vertical_differentiation(draft, wavenumber, water_depth=np.inf, *, n_gauss=N_GAUSS):
    """d/dz at the vertical nodes of :func:`control_cylinder_quadrature`, m^-1.

    Differentiation of the Lagrange interpolant through the ``n_gauss``
    Gauss-Legendre nodes of each segment (barycentric formula, Berrut &
    Trefethen 2004, SIAM Rev. 46, eq. 9.4): block diagonal, one block per
    segment, exact for polynomials of degree < ``n_gauss`` in z.

    Returns
    -------
    ndarray (n_z, n_z)
    """
    x, _ = leggauss(n_gauss)
    diff = x[:, None] - x[None, :]
    np.fill_diagonal(diff, 1.0)
    bary = 1.0 / np.prod(diff, axis=1)
    block = (bary[None, :] / bary[:, None]) / diff
    np.fill_diagonal(block, 0.0)
    np.fill_diagonal(block, -block.sum(axis=1))
    edges = _vertical_edges(draft, wavenumber, water_depth)
    n = n_gauss * (len(edges) - 1)
    out = np.zeros((n, n))
    for i, (top, bot) in enumerate(zip(edges[:-1], edges[1:])):
        sl = slice(i * n_gauss, (i + 1) * n_gauss)
        out[sl, sl] = block * (-2.0 / (bot - top))                      # z = -(top + (bot - top)(x + 1) / 2)
    return out


def _green_matrices(solver, points, mesh, result):
    """S and D (dG/dn at the mesh's panels) from ``points`` to ``mesh``, Capytaine's Green function."""
    gf = dict(free_surface=result.free_surface, water_depth=result.water_depth, wavenumber=result.wavenumber)
    return solver.engine.green_function.evaluate(points, mesh, adjoint_double_layer=False, early_dot_product=True,
                                          diagonal_term_in_double_layer=False, **gf)


def radial_step(wavenumber, radius, body_radius):
    """Central-difference step of d/dr on the control cylinder, m.

    ``FD_STEP`` times the shortest length over which the disturbance varies
    there: 1/k (waves) or the gap R - r_body to the hull (the evanescent and
    near-field content).  Measured (free barge of tests/test_drift_routes.py,
    k R = 3.7, against the far field): a step of 1e-3 R (h k = 0.004) puts
    the yaw 3.7e-3 of |F| off, the interpolation noise of the tabulated
    Green function amplified by 1/h (one node's d/dtheta 25 % off); h k from
    0.01 to 0.07 gives 0.2-0.8e-3, truncation (h k)^2 / 6 setting in above.
    """
    return FD_STEP * min(1.0 / wavenumber, radius - body_radius)


def _field_values(solution, problems, radius, axis, theta, z, dz, surface_points, step):
    """Disturbance velocity on the control cylinder and potential at ``surface_points`` for every problem.

    The nodes are ``theta``-major: node (i, j) is at angle theta[i], depth z[j].

    Returns
    -------
    vel : ndarray (n_problems, n_theta * n_z, 3)
        Cartesian velocity, m/s per unit amplitude.
    phi0 : ndarray (n_problems, n_surface)
    """
    body, solver = solution.body, solution.solver
    first = problems[0]
    ct, st = np.cos(theta), np.sin(theta)

    def nodes(r):
        return np.column_stack([np.repeat(axis[0] + r * ct, len(z)), np.repeat(axis[1] + r * st, len(z)),
                                np.tile(z, len(theta))])

    points = nodes(radius)
    if first.sources is not None:
        sig = np.array([r.sources for r in problems]).T
        mesh = body.mesh_including_lid
        gf = dict(free_surface=first.free_surface, water_depth=first.water_depth, wavenumber=first.wavenumber)
        grad = solver.engine.build_fullK_matrix(points, mesh, **gf)
        vel = np.stack([grad[i] @ sig for i in range(3)], axis=-1)           # (n_points, n_p, 3)
        phi0 = solver.engine.build_S_matrix(surface_points, mesh, **gf) @ sig
        return np.moveaxis(vel, 1, 0), phi0.T
    # direct solution: Green's representation of the potential (no sources), differentiated as
    # d/dr by central differences (step: radial_step), d/dtheta spectrally (the nodes are periodic and
    # equispaced in theta) and d/dz by the Gauss-Legendre differentiation of each vertical segment:
    # three evaluations of the representation instead of the six of a Cartesian stencil
    hull = hull_mesh(body)
    hm = body.hull_mask
    phi = np.array([r.potential[hm] for r in problems]).T
    dphi = np.array([r.problem.boundary_condition[hm] for r in problems]).T

    def represent(x):
        s, d = _green_matrices(solver, x, hull, first)
        return s @ dphi - d @ phi

    centre = represent(np.vstack([points, surface_points]))
    on_c, phi0 = centre[: len(points)], centre[len(points):]
    v_r = (represent(nodes(radius + step)) - represent(nodes(radius - step))) / (2 * step)
    grid = on_c.reshape(len(theta), len(z), -1)
    m = np.fft.fftfreq(len(theta), 1.0 / len(theta))
    if len(theta) % 2 == 0:
        m[len(theta) // 2] = 0.0                                          # Nyquist mode: no derivative
    d_theta = np.fft.ifft(1j * m[:, None, None] * np.fft.fft(grid, axis=0), axis=0)
    v_t = (d_theta / radius).reshape(on_c.shape)
    v_z = np.einsum("ij,tjp->tip", dz, grid).reshape(on_c.shape)
    er = np.column_stack([np.repeat(ct, len(z)), np.repeat(st, len(z))])
    vel = np.stack([v_r * er[:, :1] - v_t * er[:, 1:], v_r * er[:, 1:] + v_t * er[:, :1], v_z], axis=-1)
    return np.moveaxis(vel, 1, 0), phi0.T


def middle_field_drift(solution, rao=None, *, radius=None, center=None, n_theta=None, moment_point=None):
    """Mean horizontal drift force and yaw moment by the momentum flux through a control cylinder.

    Parameters
    ----------
    solution : seaload.drift.FirstOrderSolution
        Direct or indirect (``keep_details=True``) Capytaine results.
    rao : xarray.DataArray, optional
        Motions (omega, wave_direction, radiating_dof); ``None`` for a restrained body.
    radius : float, optional
        Control-cylinder radius R, m; default 1.25 times the largest
        horizontal distance of the hull from ``center``.  Must enclose the hull.
    center : (float, float), optional
        Axis of the cylinder, m; default the rotation centre.
    n_theta : int, optional
        See :func:`control_cylinder_quadrature`.
    moment_point : (float, float), optional
        Vertical axis of the yaw moment, m; default the rotation centre.

    Returns
    -------
    xarray.Dataset
        ``drift_force`` on (omega, wave_direction, influenced_dof = Surge, Sway, Yaw), N/m^2 and N m/m^2.
    """
    check_solution(solution)
    body = solution.body
    hull = hull_mesh(body)
    c, dofs = rigid_motion(body)
    axis = np.asarray(c[:2] if center is None else center, float)
    point = np.asarray(c[:2] if moment_point is None else moment_point, float)
    r_body = horizontal_radius(hull, axis)
    big_r = 1.25 * r_body if radius is None else float(radius)
    if not big_r > r_body * (1 + 1e-9):
        raise ValueError(f"control radius {big_r} m does not enclose the hull (radius {r_body:.4g} m about {axis})")
    draft = -float(np.min(hull.vertices[:, 2]))
    if np.isfinite(solution.water_depth) and draft >= solution.water_depth:
        raise ValueError("hull reaches the sea bed")
    rho, g = solution.rho, solution.g
    betas = np.asarray(solution.wave_direction, float)
    nb = len(betas)
    out = np.zeros((len(solution.omega), nb, 3))
    used = []
    for iw, omega in enumerate(solution.omega):
        k = float(solution.wavenumber[iw])
        theta, z, wz = control_cylinder_quadrature(big_r, draft, k, solution.water_depth, n_theta=n_theta)
        used.append(len(theta) * len(z))
        ct, st = np.cos(theta), np.sin(theta)
        xs, ys = axis[0] + big_r * ct, axis[1] + big_r * st
        pts = np.column_stack([np.repeat(xs, len(z)), np.repeat(ys, len(z)), np.tile(z, len(theta))])
        surf = np.column_stack([xs, ys, np.zeros_like(xs)])
        rads = solution.radiation[iw]
        rad_dofs = [d for d in dofs if d in rads]
        problems = list(solution.diffraction[iw]) + [rads[d] for d in rad_dofs]
        dz = vertical_differentiation(draft, k, solution.water_depth)
        vel_s, phi0_s = _field_values(solution, problems, big_r, axis, theta, z, dz, surf,
                                      radial_step(k, big_r, r_body))
        dtheta = 2 * np.pi / len(theta)
        w_side = (big_r * dtheta * np.tile(wz, len(theta)))           # dS at each node
        er = np.column_stack([np.repeat(ct, len(z)), np.repeat(st, len(z))])
        et = np.column_stack([-er[:, 1], er[:, 0]])
        for ib, beta in enumerate(betas):
            wts = problem_weights(rao, omega, beta, ib, nb, dofs, rad_dofs)
            kw = dict(omega=omega, wave_direction=beta, water_depth=solution.water_depth, g=g)
            v = np.einsum("p,pnk->nk", wts, vel_s) + airy_waves_velocity(*pts.T, **kw)
            zeta = 1j * omega / g * (wts @ phi0_s + airy_waves_potential(*surf.T, **kw))
            vr = np.sum(v[:, :2] * er, axis=1)
            vt = np.sum(v[:, :2] * et, axis=1)
            v2 = np.sum(np.abs(v) ** 2, axis=1)
            f_wl = -rho * g / 4 * (np.abs(zeta) ** 2 * big_r * dtheta) @ np.column_stack([ct, st])
            f_side = ((rho / 4 * v2)[:, None] * er - rho / 2 * np.real(v[:, :2] * np.conj(vr)[:, None])).T @ w_side
            mz_axis = -rho / 2 * (big_r * np.real(vt * np.conj(vr))) @ w_side
            f = f_wl + f_side
            da = axis - point                                          # M_p = M_axis + ((axis - p) x F)_z
            out[iw, ib] = [f[0], f[1], mz_axis + da[0] * f[1] - da[1] * f[0]]
    return drift_dataset(solution, out, method="middle_field", moment_point=point,
                         parameters={"control_radius": big_r, "control_center": axis.tolist(),
                                     "control_points": used, "hull_panels": int(hull.nb_faces)})
