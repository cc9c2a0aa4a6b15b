"""Peak memory and time of the largest full-3D solve of notebooks/A_shallow_draft_barges.ipynb at paper resolution.

Usage::

    PYTHONPATH=lib python benchmarks/memory_a_shallow.py [--omegas 2] [--modes reflection,capytaine,plain]

The notebook's paper settings (its cell 4 and cell 8): full-3D panel edges F1 0.05, F2 0.05, F3 4.0, F4 0.05 m
(``sd.paper_a_case(f).full_body``) and the B/h study's clustered boxes (A-F1 plan, B/h = 8, 16, 32) at 0.05 m.
The script picks the body with the most unknowns (hull + lid panels) and solves it, each mode in a fresh Python
process (so ``ru_maxrss`` is that solve's peak), at the last ``--omegas`` of the notebook's frequencies and its
headings:

* ``reflection``: the workbook's default, Capytaine's mirror-symmetric mesh with
  :class:`seaload.bem3d.engine.ReflectionEngine`;
* ``capytaine``: the same mesh with Capytaine 3.0's own ``DefaultMatrixEngine`` (what the notebook ran before:
  its lru_cache keeps every frequency's matrices, so the peak grows with the number of frequencies);
* ``plain``: the unfolded mesh (``seaload.drift.hull.plain_body``), no symmetry.

Printed per mode: panels, unknowns, the dense-matrix estimate of :func:`seaload.bem3d.solve.matrix_memory`, the
resident memory after imports and mesh building, the peak resident memory, wall and CPU seconds per frequency.
Threads: one (``OMP_NUM_THREADS=1`` etc. are set for the child processes), as the workbook's runs.
"""

import argparse
import json
import os
import subprocess
import sys
import time

PAPER = {"F1": 0.05, "F2": 0.05, "F3": 4.0, "F4": 0.05}
BH_PANEL, BH_RATIOS, N_OMEGA = 0.05, (8.0, 16.0, 32.0), 60


def candidates():
    """{label: (builder, omega grid, headings)} of every full-3D body the notebook solves at paper resolution."""
    import numpy as np
    from seaload.bem3d import clustered_box_barge
    from seaload.papers.a import shallow as sd

    head, beam = sd.wave_direction_from_paper_a([180.0, 90.0])
    headings = {"F1": [head], "F2": [beam], "F3": [head], "F4": list(sd.wave_direction_from_paper_a([90.0, 120.0, 180.0]))}
    out = {}
    for f, h in PAPER.items():
        case = sd.paper_a_case(f)
        out[f"{f} full 3D, {h:g} m"] = (lambda case=case, h=h: case.full_body(h), sd.paper_a_omega(case, N_OMEGA),
                                        headings[f])
    p = sd.PAPER_A["F1"]
    for r in BH_RATIOS:
        L, B = p["length"], p["beam"]
        out[f"B/h = {r:g} clustered box, {BH_PANEL:g} m"] = (
            lambda L=L, B=B, r=r: clustered_box_barge(L, B, B / r, panel_size=BH_PANEL, center_of_mass=(0, 0, 0),
                                                      mass=1000.0 * L * B * B / r),
            np.linspace(1.5, 9.0, N_OMEGA), [head, beam])
    return out


def largest():
    sizes = {label: build().mesh_including_lid.nb_faces for label, (build, _, _) in candidates().items()}
    for label, n in sizes.items():
        print(f"  {label:32s} {n:6d} unknowns")
    return max(sizes, key=sizes.get)


def child(label, mode, n_omega):
    """Run in a fresh process: build, solve ``n_omega`` frequencies, report as JSON on stdout."""
    import resource
    import warnings

    import capytaine as cpt
    from seaload.bem3d import solve as sv
    from seaload.drift.hull import plain_body

    warnings.simplefilter("ignore")
    build, omega, beta = candidates()[label]
    body = build()
    if mode == "plain":
        body = plain_body(body)
    if mode == "capytaine":
        sv.make_solver = lambda method="direct", *, body=None, water_depth=float("inf"): cpt.BEMSolver(
            green_function=sv.make_green_function(body, water_depth), method=method)
    rss0 = int(open("/proc/self/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    wall, cpu = time.perf_counter(), time.process_time()
    sv.solve_body(body, omega[-n_omega:], beta)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    print(json.dumps({"panels": int(body.mesh.nb_faces), "unknowns": int(body.mesh_including_lid.nb_faces),
                      "mesh": type(body.mesh_including_lid).__name__, "estimate": sv.matrix_memory(body),
                      "rss_before": rss0, "peak": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
                      "wall": wall / n_omega, "cpu": cpu / n_omega, "problems": len(body.dofs) + len(beta)}))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--omegas", type=int, default=2, help="frequencies solved per mode (the notebook's highest)")
    ap.add_argument("--modes", default="reflection,capytaine,plain")
    ap.add_argument("--label", default=None, help="body to solve (default: the largest)")
    ap.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        return child(args.child[0], args.child[1], int(args.child[2]))
    print("full-3D bodies of A_shallow_draft_barges at paper resolution:")
    label = args.label or largest()
    print(f"largest: {label}; {args.omegas} frequencies per mode, one thread\n")
    env = {**os.environ, **{v: "1" for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}}
    gib = 2.0**30
    print(f"{'mode':11s} {'mesh':24s} {'panels':>6s} {'unknowns':>8s} {'matrices est.':>13s} {'RSS before':>10s} "
          f"{'peak RSS':>9s} {'wall s/omega':>12s} {'CPU s/omega':>11s}")
    for mode in args.modes.split(","):
        out = subprocess.run([sys.executable, __file__, "--child", label, mode, str(args.omegas)], env=env,
                             capture_output=True, text=True, check=True).stdout
        r = json.loads(out.strip().splitlines()[-1])
        print(f"{mode:11s} {r['mesh']:24s} {r['panels']:6d} {r['unknowns']:8d} {r['estimate'] / gib:9.3f} GiB "
              f"{r['rss_before'] / gib:6.3f} GiB {r['peak'] / gib:5.3f} GiB {r['wall']:12.1f} {r['cpu']:11.1f}",
              flush=True)


if __name__ == "__main__":
    main()
