"""Benchmark of :mod:`seaload.drift`: cost and near/far agreement on the paper D Fig. 8 barge.

The 60 x 40 x 5.4 m barge (KG = 5.4 m, i_x, i_y, i_z = 14.40, 17.64, 21.34 m),
free floating, wave directions 45 and 90 deg, at d = 200, 30 and 10 m, with
cosine-clustered box meshes of increasing resolution and an
irregular-frequency lid.  For each case it prints the time per frequency of
the first-order solve (one diffraction problem per heading plus six radiation
problems), of the far field and of the near field, and the
largest near/far difference relative to the far-field peak of each component.
Run from the repository root::

    /tmp/venv/bin/python benchmarks/drift.py              # all depths, 3 meshes
    /tmp/venv/bin/python benchmarks/drift.py --quick      # d = 200 m, 2 meshes
"""

import argparse
import logging
import time

import numpy as np
import capytaine as cpt

import seaload.drift as dr
from seaload.bem3d.meshes import open_box_mesh
from seaload.motions import MassModel, hydrostatic_stiffness, inertia_matrix

RHO, G = 1000.0, 9.81
LENGTH, BEAM, DRAFT = 60.0, 40.0, 5.4
RADII = (14.40, 17.64, 21.34)




def barge(n, omega_max):
    mesh = open_box_mesh(LENGTH, BEAM, DRAFT, *n)
    lid = mesh.generate_lid(z=mesh.lowest_lid_position(omega_max))
    return cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)), name="D-F8 barge")


def mass_model():
    v = LENGTH * BEAM * DRAFT
    m = inertia_matrix(MassModel(mass=RHO * v, center_of_gravity=(0, 0, 0), radii_of_gyration=RADII))
    c = hydrostatic_stiffness(waterplane_area=LENGTH * BEAM, waterplane_center=(0, 0),
                              waterplane_inertia=(LENGTH * BEAM**3 / 12, BEAM * LENGTH**3 / 12, 0),
                              displaced_volume=v, center_of_buoyancy=(0, 0, -DRAFT / 2), mass=RHO * v,
                              center_of_gravity=(0, 0, 0), rho=RHO, g=G)
    return m, c


def run_case(depth, n, omega, betas):
    body = barge(n, 1.2 * omega.max())
    m, c = mass_model()
    t0 = time.perf_counter()
    sol = dr.solve_first_order(body, omega, betas, water_depth=depth, method="indirect")  # sources for the near field
    t1 = time.perf_counter()
    xi = dr.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c)
    ff = dr.far_field_drift(sol, xi)
    t2 = time.perf_counter()
    nf = dr.near_field_drift(sol, xi)
    t3 = time.perf_counter()
    diff = abs(nf.drift_force - ff.drift_force).max(("omega", "wave_direction"))
    peak = abs(ff.drift_force).max(("omega", "wave_direction"))
    nw = len(omega)
    print(f"d = {depth:6.1f} m  mesh {n}  hull panels {body.mesh.nb_faces:5d}  "
          f"per frequency: solve {(t1 - t0) / nw:6.2f} s, far {(t2 - t1) / nw:5.2f} s, near {(t3 - t2) / nw:6.2f} s  "
          f"|near - far| / peak (Surge, Sway, Yaw) = {np.round((diff / peak).values, 3).tolist()}", flush=True)
    return ff, nf


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="deep water (200 m) and two meshes only")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    cpt.set_logging("ERROR")
    omega = np.array([0.5, 0.8, 1.1])          # rad/s, around the drift-force rise of paper D Fig. 8
    betas = [np.pi / 4, np.pi / 2]
    meshes = [(15, 10, 3), (24, 16, 4)] if args.quick else [(15, 10, 3), (24, 16, 4), (36, 24, 6)]
    depths = [200.0] if args.quick else [200.0, 30.0, 10.0]
    for depth in depths:
        prev = None
        for n in meshes:
            ff, nf = run_case(depth, n, omega, betas)
            if prev is not None:
                # first-order extrapolation of the near field in the panel size h ~ 1 / nx
                r = prev[0] / n[0]
                ext = (nf.drift_force - r * prev[1].drift_force) / (1 - r)
                diff = abs(ext - ff.drift_force).max(("omega", "wave_direction"))
                peak = abs(ff.drift_force).max(("omega", "wave_direction"))
                print(f"    near field extrapolated from meshes {prev[0]} and {n[0]}: |near - far| / peak = "
                      f"{np.round((diff / peak).values, 3).tolist()}", flush=True)
            prev = (n[0], nf)


if __name__ == "__main__":
    main()
