"""3D finite-depth solves against the truncated-cylinder eigenfunction oracle, k d = 0.01 ... 3, d/T = 1.2 ... 10.

The oracle (tests/oracles/cylinder.py, Yeung 1981 / Garrett 1971 matching, converged to <= 4e-4 of each
curve's maximum) is independent of every Green function.  solve_body uses the FinGreen3D route below
k d = 1 and Capytaine's Delhommeau above, except near the sea floor (clearance < d/2: d/T < 2 here), where the
FinGreen3D route is kept at every k d (seaload.bem3d.solve.make_green_function), so both are covered.

Measured, direct method, worst difference over k d = 0.01 ... 3 in each curve relative to the curve's maximum
(a = T = 1 m; axisymmetric meshes of seaload.bem3d.truncated_cylinder, clustered at the bottom corner), worst
over d/T = 2, 5, 10, and at d/T = 1.2 where it differs:

=======  ======  ==========================================================
panel    panels  surge A/B/F, heave A/B/F, pitch A/B/F (%)
=======  ======  ==========================================================
0.14 m   1152    0.35 0.22 0.14, 0.33 1.03 0.29, 1.78 1.96 0.83
0.10 m   2176    0.24 0.19 0.09, 0.21 0.66 0.16, 1.09 1.12 0.48
0.07 m   4416    0.17 0.16 0.05, 0.16 0.40 0.09, 0.67 0.70 0.28
=======  ======  ==========================================================

At d/T = 1.2 (bottom panels no larger than half the 0.2 m gap from 0.1 m down), FinGreen3D route at every k d:
heave 0.29 0.80 1.05 at 0.1 m and 0.16 0.33 0.50 at 0.07 m; handing k d >= 1 to Delhommeau there gave heave
1.06 1.38 1.63 and 0.88 2.11 1.62, which is why bodies near the sea floor keep the FinGreen3D route.  The error
falls like h^1.3-1.5 in the panel size h; the issue's 1 % of each curve's maximum is met from 0.07 m panels
(slow test); the default test checks 0.1 m panels against their measured mesh error.  The indirect (source)
method is first order: 2-5 % at 0.1 m.
"""

import numpy as np
import pytest

from seaload.bem3d import solve_body, truncated_cylinder
from tests.oracles.cylinder import truncated_cylinder as cylinder_oracle

G = 9.81
DOFS = ("Surge", "Heave", "Pitch")


def _omega(kd, depth):
    k = np.asarray(kd, float) / depth
    return np.sqrt(G * k * np.tanh(k * depth))


def _worst_differences(depth_over_draft, kd, panel_size, method="direct"):
    depth = float(depth_over_draft)
    body = truncated_cylinder(1.0, 1.0, panel_size=panel_size, water_depth=depth)
    omega = _omega(kd, depth)
    ds = solve_body(body, omega, 0.0, water_depth=depth, method=method)
    ref = cylinder_oracle(1.0, 1.0, depth, omega)
    worst = {}
    for dof in DOFS:
        for name in ("added_mass", "radiation_damping"):
            a = ds[name].sel(influenced_dof=dof, radiating_dof=dof).values
            b = ref[name].sel(influenced_dof=dof, radiating_dof=dof).values
            worst[(dof, name)] = float(np.max(np.abs(a - b)) / np.max(np.abs(b)))
        a = ds.excitation_force.sel(influenced_dof=dof).values.ravel()
        b = ref.excitation_force.sel(influenced_dof=dof).values.ravel()
        worst[(dof, "excitation_force")] = float(np.max(np.abs(a - b)) / np.max(np.abs(b)))
    return worst


@pytest.mark.parametrize("depth_over_draft", [1.2, 10.0])
def test_cylinder_at_tenth_radius_panels_within_its_mesh_error(depth_over_draft):
    worst = _worst_differences(depth_over_draft, [0.01, 0.05, 0.3, 0.8, 2.0], 0.1)
    # 0.1 m panels: measured <= 1.22 % (pitch), <= 1.05 % (heave force at d/T = 1.2), <= 0.8 % otherwise,
    # over the full k d = 0.01 ... 3 grid: 1.5 % is their mesh error with a margin
    for key, value in worst.items():
        assert value < 0.015, (key, value)


@pytest.mark.slow
@pytest.mark.parametrize("depth_over_draft", [1.2, 2.0, 5.0, 10.0])
def test_cylinder_converged_within_one_percent(depth_over_draft):
    kd = [0.01, 0.03, 0.1, 0.3, 0.5, 1.0, 2.0, 3.0]
    worst = _worst_differences(depth_over_draft, kd, 0.07)
    for key, value in worst.items():
        assert value < 0.01, (key, value)         # the criterion; measured <= 0.70 % (d/T >= 2)
    coarse = _worst_differences(depth_over_draft, kd, 0.14)
    assert max(coarse.values()) > max(worst.values())   # and it is a mesh error: it shrinks with the panels
