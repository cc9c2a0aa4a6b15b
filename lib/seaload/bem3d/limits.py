"""Long-wave (shallow-water, k d -> 0) limits of a floating body's hydrodynamic coefficients.

The limits every finite-depth solve must reach as k d -> 0 (tests/test_bem3d_green.py checks the workbook's
finite-depth Green function against them; the paper D notebooks draw them):

* 3D heave damping: the body is a volume source q = -i omega A_wp xi in a layer of depth d; its cylindrical
  shallow-water wave carries the power rho omega q^2 / (8 d), so B33 -> rho omega A_wp^2 / (4 d);
* 3D heave added mass: the source's near field -(q / (2 pi d)) ln R gives
  A33 = (rho A_wp^2 / (2 pi d)) ln(1 / (k d)) + C (C depends on the hull);
* 3D heave exciting force: F3 -> rho g A_wp (the hydrostatic pressure of the long wave on the waterplane);
  surge force and pitch moment are O(k d);
* free surge: the body follows the water particles, surge RAO -> 1 / tanh(k d);
* 2D heave damping per unit length: the section radiates a plane wave to each side with elevation
  q / (2 c), c = sqrt(g d), so b33 -> rho g B^2 / (2 sqrt(g d)) = (rho B^2 / 2) sqrt(g / d).

References
----------
Newman, J. N. (1977) Marine Hydrodynamics, MIT Press, sections 6.16-6.17 (Haskind relations, energy flux).
Mei, C. C., Stiassnie, M. & Yue, D. K.-P. (2005) Theory and Applications of Ocean Surface Waves, ch. 4-7
(long waves, radiation by a body in shallow water).
"""

import numpy as np

from ..constants import DEFAULTS
from ..waves import check_omega, check_water_depth, wavenumber

__all__ = [
    "long_wave_heave_damping",
    "long_wave_heave_added_mass_slope",
    "long_wave_heave_force",
    "long_wave_surge_rao",
    "long_wave_heave_damping_2d",
]


def _finite_depth(water_depth):
    d = float(check_water_depth(water_depth))
    if not np.isfinite(d):
        raise ValueError("long-wave limits need a finite water_depth (m)")
    return d


def _positive(name, value):
    value = float(value)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return value


def long_wave_heave_damping(omega, waterplane_area, water_depth, rho=DEFAULTS["rho"]):
    """Heave damping of a 3D body as k d -> 0: B33 = rho omega A_wp^2 / (4 d), kg/s.

    Parameters
    ----------
    omega : float or array_like
        rad/s, > 0.
    waterplane_area : float
        A_wp, m^2.
    water_depth : float
        d, m, finite.
    rho : float, default 1000
        kg/m^3.
    """
    omega = check_omega(omega)
    return rho * omega * _positive("waterplane_area", waterplane_area) ** 2 / (4.0 * _finite_depth(water_depth))


def long_wave_heave_added_mass_slope(waterplane_area, water_depth, rho=DEFAULTS["rho"]):
    """dA33 / d ln(1/(k d)) as k d -> 0: rho A_wp^2 / (2 pi d), kg (A33 = slope ln(1/(k d)) + C)."""
    return rho * _positive("waterplane_area", waterplane_area) ** 2 / (2.0 * np.pi * _finite_depth(water_depth))


def long_wave_heave_force(waterplane_area, rho=DEFAULTS["rho"], g=DEFAULTS["g"]):
    """|F3| per unit wave amplitude as k d -> 0: rho g A_wp, N/m."""
    return rho * g * _positive("waterplane_area", waterplane_area)


def long_wave_surge_rao(omega, water_depth, g=DEFAULTS["g"]):
    """|surge RAO| of a free body as k d -> 0: 1 / tanh(k d), m/m (the horizontal particle excursion)."""
    d = _finite_depth(water_depth)
    k = wavenumber(check_omega(omega), d, g=g)
    return 1.0 / np.tanh(k * d)


def long_wave_heave_damping_2d(beam, water_depth, rho=DEFAULTS["rho"], g=DEFAULTS["g"]):
    """Heave damping per unit length of a 2D section as k d -> 0: (rho B^2 / 2) sqrt(g / d), kg/(m s)."""
    return 0.5 * rho * _positive("beam", beam) ** 2 * np.sqrt(g / _finite_depth(water_depth))
