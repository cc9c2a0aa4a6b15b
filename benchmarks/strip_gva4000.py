"""Timing of 6-dof RAOs of GVA 4000 (paper C) by strip theory, Morison and 3D, single thread.

Both draughts of ``seaload.structures.structure("gva4000_operational")`` (20.5 m,
C-T1) and ``"gva4000_transit"`` (7.2 m, C-T3), 60 frequencies (lambda/L =
0.3 ... 14 operational, 0.3 ... 8 transit, geometric) x 3 headings (paper C's
beta = 0, 45, 90 deg), through :func:`seaload.structures.compare.motions`
exactly as notebooks/C_gva4000_opposed_motion.ipynb calls it at its ``paper``
resolution:

* strip: 20 stations, the structures' 40 2D panels per pontoon (+ the Morison
  columns and bracings at operational draught);
* Morison: all elements, drag linearised on the relative velocity of a 7 m
  regular wave (one iteration loop per heading);
* 3D: Capytaine with the lid, hull panels of ``--panel-size`` m (2.5 m: the
  notebook's paper resolution), per-panel pressures (the cache is a fresh
  temporary folder, so nothing is served from disk).

CPU time (``time.process_time``) is the comparable number (the machine may be
shared); BLAS/OpenMP are limited to one thread with threadpoolctl.  One warm-up
call per method first (numba compilation, Green-function tabulation).

Usage::

    python benchmarks/strip_gva4000.py [--n-omega 60] [--panel-size 2.5] [--draughts operational transit]
"""

import argparse
import os
import tempfile
import warnings

import numpy as np
from threadpoolctl import threadpool_limits
from _timing import timed  # noqa: E402  (benchmarks/ is on sys.path when a script runs)

RANGES = {"operational": (0.3, 14.0), "transit": (0.3, 8.0)}
HEADINGS = (0.0, 45.0, 90.0)
WAVE_HEIGHT = 7.0  # m, the regular-wave height of the SSPA tests (paper C), for the Morison drag



def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n-omega", type=int, default=60)
    parser.add_argument("--panel-size", type=float, default=2.5, help="3D hull panel edge, m")
    parser.add_argument("--draughts", nargs="+", default=["operational", "transit"], choices=sorted(RANGES))
    args = parser.parse_args(argv)
    os.environ["SEALOAD_CACHE_DIR"] = tempfile.mkdtemp(prefix="seaload-bench-")  # never a cache hit

    import capytaine as cpt

    from seaload.structures import compare, heading_to_wave_direction, structure
    from seaload.papers.c.gva4000 import omega_for_wavelength_ratio

    cpt.set_logging("ERROR")  # (it reconfigures logging: the table is printed)
    beta = heading_to_wave_direction(HEADINGS, "C")
    options = {"strip": {"n_stations": 20}, "morison": {"wave_height": WAVE_HEIGHT},
               "3d": {"panel_size": args.panel_size}}
    rows = []
    with threadpool_limits(limits=1), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for draught in args.draughts:
            s = structure(f"gva4000_{draught}")
            omega = omega_for_wavelength_ratio(np.geomspace(*RANGES[draught], args.n_omega), s.reference_length)
            body = s.body(args.panel_size)
            for method, kw in options.items():
                compare.motions(s, omega[:1], beta[:1], methods=(method,), **kw)  # warm-up
                ds, wall, cpu = timed(lambda: compare.motions(s, omega, beta, methods=(method,), **kw))
                heave = abs(ds.RAO.sel({"method": method}).sel(radiating_dof="Heave").isel(wave_direction=2))
                res = {"strip": "20 stations x 40 2D panels", "morison": f"{len(s.morison_elements())} elements",
                       "3d": f"{body.mesh.nb_faces} hull + {body.lid_mesh.nb_faces} lid panels"}[method]
                rows.append((draught, method, res, wall, cpu, float(heave.max())))
    print(f"GVA 4000, {args.n_omega} frequencies x {len(HEADINGS)} headings (beta = {HEADINGS} deg), 1 thread")
    header = (f"{'draught':>12} {'method':>8} {'resolution':>30} {'wall s':>8} {'cpu s':>8} {'cpu/strip':>10}"
              f" {'max |x3/a| beam':>16}")
    print(header)
    print("-" * len(header))
    for draught, method, res, wall, cpu, heave in rows:
        base = next(c for d, m, _, _, c, _ in rows if d == draught and m == "strip")
        print(f"{draught:>12} {method:>8} {res:>30} {wall:8.1f} {cpu:8.1f} {cpu / base:10.2f} {heave:16.3f}")


if __name__ == "__main__":
    main()
