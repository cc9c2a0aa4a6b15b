"""Validation identities of 3D linear potential flow, from the hull values of Capytaine's results.

Three checks that do not depend on how the boundary integral equation was solved (direct or indirect BIE,
with or without an irregular-frequency lid): each needs only the potential and its normal derivative on the
hull, through the elevation Kochin function H(theta) of :func:`seaload.drift.farfield.kochin_elevation`
(Green's second identity with a plane wave; e^{-i omega t}, z up, outgoing far field
eta ~ H sqrt(2 / (pi k r)) e^{i (k r - pi/4)}).

Haskind relation (Newman 1962; Mei, Stiassnie & Yue 2005, §7.5)
    The exciting force of mode j for waves travelling towards beta, from the radiation potential of mode j
    alone.  With Capytaine's radiation condition dphi_j/dn = -i omega n_j (unit motion amplitude) and its
    incident potential phi_0 = -(i g / omega) f0(z) e^{i k (x cos beta + y sin beta)}::

        F_j(beta) = -i omega rho ∬ (phi_0 + phi_D) n_j dS = -4 i rho g^2 N0 H_j(beta + pi) / omega^2

    with H_j the Kochin function of phi_j per unit motion amplitude about the origin and
    N0 = ∫ f0^2 dz (:func:`seaload.drift.farfield.depth_normalisation`).

Damping from the radiated energy flux
    Energy flux through a large vertical cylinder, (rho g c_g / (pi k)) ∫ |H|^2 dtheta, equals the mean power
    omega^2 xi^T B xi* / 2 of the damping force, so that::

        B_ij = (2 rho g c_g / (pi k omega^2)) Re ∫_0^{2 pi} H_i conj(H_j) dtheta.

Energy conservation of the diffraction problem (optical theorem; Mei et al. 2005, §7.4)
    A body without dissipation scatters as much energy as it removes from the incident wave::

        ∫_0^{2 pi} |H_D|^2 dtheta = -2 pi Re H_D(beta).

The directions are summed by the trapezoidal rule on :func:`seaload.drift.farfield.default_n_theta`
points (exact for these trigonometric polynomials up to an exponentially small tail).
"""

import numpy as np

__all__ = ["kochin_functions", "haskind_excitation_force", "damping_from_energy_flux",
           "diffraction_energy_residual"]


def _hull_values(result):
    """Centres, normals, areas, potential and normal velocity on the hull faces of one Capytaine result."""
    if getattr(result, "potential", None) is None:
        raise ValueError("the result has no potential: solve with keep_details=True "
                         "(seaload.bem3d.solve_body(..., return_results=True))")
    body = result.problem.body
    hm = body.hull_mask
    mesh = body.mesh
    return dict(centers=np.asarray(mesh.faces_centers, float), normals=np.asarray(mesh.faces_normals, float),
                areas=np.asarray(mesh.faces_areas, float)), np.asarray(result.potential)[hm], \
        np.asarray(result.problem.boundary_condition)[hm]


def _environment(results):
    """(omega, k, water_depth, rho, g) shared by all results, else ValueError."""
    keys = {(float(r.omega), float(r.wavenumber), float(r.water_depth), float(r.rho), float(r.g)) for r in results}
    if len(keys) != 1:
        raise ValueError(f"the results must share one frequency, depth, rho and g, got {sorted(keys)}")
    omega, k, d, rho, g = keys.pop()
    if not (np.isfinite(k) and k > 0 and omega > 0):
        raise ValueError(f"the identities need a finite frequency > 0 rad/s, got omega = {omega!r}")
    return omega, k, d, rho, g


def _directions(k, results, n_theta):
    from .drift.farfield import default_n_theta, horizontal_radius

    if n_theta is None:
        n_theta = default_n_theta(k, horizontal_radius(results[0].problem.body.mesh))
    n_theta = int(n_theta)
    if n_theta < 8:
        raise ValueError(f"n_theta must be >= 8, got {n_theta!r}")
    return 2 * np.pi * np.arange(n_theta) / n_theta


def kochin_functions(results, theta):
    """Elevation Kochin functions of Capytaine results (radiation: per unit motion amplitude).

    Parameters
    ----------
    results : sequence of capytaine results
        Radiation or diffraction results at one frequency, solved with ``keep_details=True``.
    theta : array_like
        Far-field directions, rad.

    Returns
    -------
    complex ndarray, shape (len(results), len(theta))
        H(theta), dimensionless, about the origin (the phase origin of Capytaine's incident wave).
    """
    from .drift.farfield import kochin_elevation

    results = list(results)
    if not results:
        raise ValueError("no results given")
    omega, k, d, _, g = _environment(results)
    values = [_hull_values(r) for r in results]
    geometry = values[0][0]
    phi = np.array([v[1] for v in values])
    dphi = np.array([v[2] for v in values])
    h, _ = kochin_elevation(theta, potential=phi, normal_velocity=dphi, omega=omega, wavenumber=k,
                            water_depth=d, g=g, **geometry)
    return h


def _radiation_by_dof(results):
    from capytaine.bem.problems_and_results import RadiationResult

    out = {}
    for r in results:
        if not isinstance(r, RadiationResult):
            raise ValueError(f"expected radiation results, got {type(r).__name__}")
        if r.radiating_dof in out:
            raise ValueError(f"two radiation results for dof {r.radiating_dof!r}")
        out[r.radiating_dof] = r
    return out


def haskind_excitation_force(radiation_results, wave_direction):
    """Exciting forces from the radiation potentials alone (Haskind relation, module docstring).

    Parameters
    ----------
    radiation_results : sequence of capytaine.RadiationResult
        One frequency, one result per dof, ``keep_details=True``.
    wave_direction : float or array_like
        Directions of propagation of the incident waves, rad.

    Returns
    -------
    dict
        dof name -> complex ndarray over ``wave_direction``: F_j, N (N m) per metre of wave amplitude, to be
        compared with Capytaine's ``excitation_force`` (Froude-Krylov plus diffraction).
    """
    from .drift.farfield import depth_normalisation

    by_dof = _radiation_by_dof(radiation_results)
    if not by_dof:
        raise ValueError("no radiation results given")
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    if beta.ndim != 1 or not np.all(np.isfinite(beta)):
        raise ValueError(f"wave_direction must be finite (rad), got {wave_direction!r}")
    omega, k, d, rho, g = _environment(by_dof.values())
    h = kochin_functions(by_dof.values(), beta + np.pi)
    factor = -4j * rho * g ** 2 * depth_normalisation(k, d) / omega ** 2
    return {dof: factor * h[i] for i, dof in enumerate(by_dof)}


def damping_from_energy_flux(radiation_results, *, n_theta=None):
    """Radiation damping matrix from the energy flux of the radiated waves (module docstring).

    Parameters
    ----------
    radiation_results : sequence of capytaine.RadiationResult
        One frequency, one result per dof, ``keep_details=True``.
    n_theta : int, optional
        Far-field directions on [0, 2 pi); default :func:`seaload.drift.farfield.default_n_theta`.

    Returns
    -------
    dofs : list of str
    B : ndarray, shape (n_dofs, n_dofs)
        kg/s (kg m/s, kg m^2/s), index [influenced, radiating], to be compared with Capytaine's
        ``radiation_damping``.
    """
    from .drift.farfield import group_phase_ratio

    by_dof = _radiation_by_dof(radiation_results)
    if not by_dof:
        raise ValueError("no radiation results given")
    omega, k, d, rho, g = _environment(by_dof.values())
    theta = _directions(k, list(by_dof.values()), n_theta)
    h = kochin_functions(by_dof.values(), theta)
    c_g = group_phase_ratio(k, d) * omega / k
    flux = (h @ h.conj().T).real * (2 * np.pi / theta.size)         # Re ∫ H_i conj(H_j) dtheta
    return list(by_dof), 2 * rho * g * c_g / (np.pi * k * omega ** 2) * flux


def diffraction_energy_residual(diffraction_result, *, n_theta=None):
    """Relative energy balance of a diffraction problem: (∫|H|^2 + 2 pi Re H(beta)) / ∫|H|^2.

    Parameters
    ----------
    diffraction_result : capytaine.DiffractionResult
        ``keep_details=True``; the body fixed, no dissipation.
    n_theta : int, optional
        Far-field directions on [0, 2 pi).

    Returns
    -------
    float
        Dimensionless; zero for the exact solution (optical theorem).
    """
    from capytaine.bem.problems_and_results import DiffractionResult

    if not isinstance(diffraction_result, DiffractionResult):
        raise ValueError(f"expected a diffraction result, got {type(diffraction_result).__name__}")
    _, k, _, _, _ = _environment([diffraction_result])
    theta = _directions(k, [diffraction_result], n_theta)
    beta = float(diffraction_result.wave_direction)
    h = kochin_functions([diffraction_result], np.append(theta, beta))[0]
    scattered = float(np.sum(np.abs(h[:-1]) ** 2) * (2 * np.pi / theta.size))
    if scattered == 0.0:
        raise ValueError("the body scatters no wave (empty hull?)")
    return (scattered + 2 * np.pi * float(h[-1].real)) / scattered
