"""CPU per frequency of the workbook's finite-depth Green function against Capytaine's Delhommeau.

Case: paper D's 60 x 40 x 5.4 m barge (Figs. 7-8) in d = 10 m, the notebooks' 3.33 m panels with the
irregular-frequency lid, both mirror symmetries, one thread.  One "frequency" is the six radiation problems
plus one diffraction problem.  Routes:

* ``seaload``: ``solve_body``'s Green function for this body (``make_green_function(body, d)``: the FinGreen3D
  route at every k d, since the hull is closer to the sea floor than d/2);
* ``seaload, kd >= 1 to Delhommeau``: the route bodies further from the sea floor get;
* ``Delhommeau``: Capytaine's own finite-depth Green function (Prony fit), only where it is reliable.

Usage (from the repository root)::

    python benchmarks/finite_depth.py [--panel-size 3.33] [--method direct] [--repeat 3]
"""

import argparse
import logging
import warnings

import capytaine as cpt
import numpy as np
from threadpoolctl import threadpool_limits

from _timing import timed
from seaload.bem3d import ResolutionWarning, box_barge
from seaload.bem3d.green import FiniteDepthGreenFunction
from seaload.bem3d.solve import GREEN_FUNCTION_SETTINGS, make_green_function

DEPTH = 10.0
G = 9.81
KD = (0.02, 0.05, 0.5, 2.0)
DELHOMMEAU_KD = (0.5, 2.0)


def problems(body, kd):
    k = kd / DEPTH
    omega = float(np.sqrt(G * k * np.tanh(kd)))
    out = [cpt.RadiationProblem(body=body, omega=omega, radiating_dof=dof, water_depth=DEPTH) for dof in body.dofs]
    return out + [cpt.DiffractionProblem(body=body, omega=omega, wave_direction=0.0, water_depth=DEPTH)]


def cpu_per_frequency(green_function, body, kd, method, repeat):
    best = np.inf
    for _ in range(repeat):
        solver = cpt.BEMSolver(green_function=green_function, method=method)   # no LU cache between rounds
        pbs = problems(body, kd)
        res, _, cpu = timed(lambda: solver.solve_all(pbs, progress_bar=False), 1)
        best = min(best, cpu)
    heave = [r for r in res if getattr(r, "radiating_dof", None) == "Heave"][0]
    return best, heave.added_mass["Heave"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--panel-size", type=float, default=3.33)
    parser.add_argument("--method", default="direct", choices=("direct", "indirect"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ResolutionWarning)
        body = box_barge(60.0, 40.0, 5.4, panel_size=args.panel_size)
    routes = {
        "seaload": make_green_function(body, DEPTH),
        "kd >= 1 Delhommeau": FiniteDepthGreenFunction(**GREEN_FUNCTION_SETTINGS),
        "Delhommeau": cpt.Delhommeau(**GREEN_FUNCTION_SETTINGS),
    }
    print(f"60 x 40 x 5.4 m barge, d = {DEPTH:g} m, {body.mesh.nb_faces} hull + {body.lid_mesh.nb_faces} lid panels "
          f"({args.panel_size:g} m), method {args.method}, one thread, best of {args.repeat}")
    print(f"{'route':>18} {'kd':>6} {'CPU s/freq':>11} {'A33/(rho V)':>12}")
    with threadpool_limits(1):
        cpu_per_frequency(routes["seaload"], body, 0.5, args.method, 1)    # warm-up: numba, tabulation
        for kd in KD:
            # rounds interleaved between the routes, best of each: a shared machine's load hits them alike
            names = [n for n in routes if n != "Delhommeau" or kd in DELHOMMEAU_KD]
            best = {n: (np.inf, None) for n in names}
            for _ in range(args.repeat):
                for n in names:
                    cpu, a33 = cpu_per_frequency(routes[n], body, kd, args.method, 1)
                    best[n] = (min(best[n][0], cpu), a33)
            for n in names:
                cpu, a33 = best[n]
                print(f"{n:>18} {kd:6.2f} {cpu:11.3f} {a33 / (1000.0 * 60 * 40 * 5.4):12.4f}", flush=True)

if __name__ == "__main__":
    main()
