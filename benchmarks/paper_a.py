"""Cost versus error of paper A's shallow-draft theories (Wu & Price 1986) against full 3D Capytaine, every A case.

For each case of paper A Figs. 1-4 (``seaload.papers.a.shallow.paper_a_case``:
the hulls, mass models and assumed values of the A notebook) and each method
at several resolutions: unknowns, wall and CPU time per frequency (all the
radiation and diffraction problems of the case's headings), and the error of
each plotted RAO curve against a converged full-3D reference (Richardson
extrapolation of three Capytaine meshes, ``seaload.bem3d.converge``), as max
over omega of |RAO - RAO_ref| / max |RAO_ref|.  Then, per case, the CPU cost
ratio full 3D / simplified method at the cheapest resolutions where both are
within 10 % on every curve (or which method never gets there).

* A-F1: 2.4 x 0.8 x 0.105 m barge, heave and pitch in head seas, roll in beam
  seas; shallow 3D (flat plate) against full 3D.  Also the low band omega <= 4
  rad/s (k h <= 0.17), the flat plate's range.
* A-F2: twin-pontoon semi-submersible in transit, roll and heave in beam seas.
* A-F3: triangular deck 108 x 124.6 x 3.05 m, surge in head seas (eq. 18: no
  panels at all for surge, so its error does not change with the plate mesh).
* A-F4: 3.0 x 0.75 x 0.0159 m barge (B/h = 47), surge in head seas, heave and
  roll in beam seas; shallow 3D and the 2D shallow strip theory.  Full 3D on
  the edge-clustered box without a lid (the A notebook's reference).

BLAS/OpenMP limited to one thread; full 3D and the plate use the barges' mirror
symmetries.  Unknowns: panels (hull + irregular-frequency lid for full 3D; the
flat contour C_0 of one section for the strip theory).  CPU time is the
comparable figure on a shared machine (wall time includes waiting).

Usage::

    python benchmarks/paper_a.py [--quick] [--cases F1 F4]
"""

import argparse
import logging
import sys
import time
import warnings

import capytaine as cpt
import numpy as np
from threadpoolctl import threadpool_limits

from seaload.bem3d import converge, solve_body
from seaload.motions import inertia_matrix, rao
from seaload.shallow import shallow_draft_3d, shallow_draft_rao, shallow_draft_strip
from seaload.papers.a import shallow as sd
from _timing import timed  # noqa: E402  (benchmarks/ is on sys.path when a script runs)

HEAD, BEAM = sd.wave_direction_from_paper_a([180.0, 90.0])


def _grid(case, n):
    # the A notebook's frequencies, but A-F1 over 2.5-7.5 rad/s (the band of the README's A-F1 table)
    return np.linspace(2.5, 7.5, n) if case.name == "F1" else sd.paper_a_omega(case, n)


#: per case: RAO curves (dof, wave_direction), shallow-3D plate panel sizes, full-3D panel sizes, reference
#: (Richardson) panel sizes, strip panels (None: no strip theory), m
SETUP = {
    "F1": {"curves": (("Heave", HEAD), ("Pitch", HEAD), ("Roll", BEAM)), "shallow": (0.2, 0.133, 0.1, 0.067, 0.05),
           "full": (0.2, 0.133, 0.1, 0.067), "reference": (0.1, 0.0667, 0.0444), "strip": None},
    "F2": {"curves": (("Roll", BEAM), ("Heave", BEAM)), "shallow": (0.1, 0.067, 0.05),
           "full": (0.1, 0.067, 0.05), "reference": (0.1, 0.05, 0.025), "strip": None},
    "F3": {"curves": (("Surge", HEAD),), "shallow": (10.0,),
           "full": (8.0, 6.0, 4.0), "reference": (6.0, 4.0, 2.67), "strip": None},
    "F4": {"curves": (("Surge", HEAD), ("Heave", BEAM), ("Roll", BEAM)), "shallow": (0.15, 0.1, 0.075, 0.05),
           "full": (0.15, 0.1, 0.075), "reference": (0.1, 0.0667, 0.0444), "strip": (20, 40, 80)},
}
QUICK = {"F1": {"shallow": (0.2, 0.1), "full": (0.2, 0.1)}, "F2": {"shallow": (0.1, 0.05), "full": (0.1, 0.067)},
         "F3": {"full": (8.0, 6.0)}, "F4": {"shallow": (0.15, 0.075), "full": (0.15, 0.1), "strip": (20, 40)}}


def errors(r, ref, curves, band=None):
    """{dof: max |RAO - RAO_ref| / max |RAO_ref|} over the omega grid (or over omega <= band)."""
    out = {}
    keep = slice(None) if band is None else ref.omega.values <= band
    for dof, beta in curves:
        x = np.abs(r.sel(radiating_dof=dof, wave_direction=beta).values)[keep]
        x0 = np.abs(ref.sel(radiating_dof=dof, wave_direction=beta).values)[keep]
        out[dof] = np.max(np.abs(x - x0)) / x0.max()
    return out


def run_case(name, quick):
    case = sd.paper_a_case(name)
    setup = dict(SETUP[name], **(QUICK[name] if quick else {}))
    omega = _grid(case, 3 if quick else 6)
    betas = sorted({b for _, b in setup["curves"]})
    m = inertia_matrix(case.mass_model)
    t0 = time.perf_counter()
    ref = rao(converge(case.full_body, omega, resolutions=setup["reference"], wave_direction=betas), inertia_matrix=m)
    print(f"\n{name}: reference = Richardson on full-3D meshes h = {setup['reference']} m "
          f"({time.perf_counter() - t0:.0f} s); omega = {np.round(omega, 2).tolist()} rad/s")
    rows = []
    shallow_draft_3d(case.plan, case.draft, omega[:1], betas, panel_size=setup["shallow"][0])    # warm-up
    for h in setup["shallow"]:
        ds, wall, cpu = timed(lambda: shallow_draft_3d(case.plan, case.draft, omega, betas, panel_size=h,
                                                       mass_model=case.mass_model), len(omega))
        rows.append(("shallow 3D", h, int(ds.attrs["nb_panels"]), wall, cpu, shallow_draft_rao(ds)))
    for n in setup["strip"] or ():
        ds, wall, cpu = timed(lambda: shallow_draft_strip(case.length, case.beam, case.draft, omega, betas,
                                                          n_panels=n, mass_model=case.mass_model), len(omega))
        rows.append(("strip", n, n, wall, cpu, shallow_draft_rao(ds)))
    solve_body(case.full_body(setup["full"][0]), omega[:1], betas)                                # warm-up
    for h in setup["full"]:
        body = case.full_body(h)
        ds, wall, cpu = timed(lambda: solve_body(body, omega, betas), len(omega))
        n = body.mesh.nb_faces + (0 if body.lid_mesh is None else body.lid_mesh.nb_faces)
        rows.append(("full 3D", h, int(n), wall, cpu, rao(ds, inertia_matrix=m)))
    curves = setup["curves"]
    dofs = [d for d, _ in curves]
    criteria = [("every curve", None, dofs)]
    if name == "F1":
        criteria += [("every curve, omega <= 4", 4.0, dofs), ("heave", None, ["Heave"])]
    vertical = [d for d in dofs if d in ("Heave", "Roll", "Pitch")]
    if vertical and len(vertical) < len(dofs):
        # surge by eq. 18 (Froude-Krylov only) is the same in every resolution; the vertical modes are the panels'
        criteria.append(("vertical modes", None, vertical))
    print(f"{'method':<11} {'res.':>6} {'unknowns':>8} {'wall s/omega':>12} {'cpu s/omega':>11}   "
          + "  ".join(f"{d:>6}" for d in dofs) + ("   (omega <= 4: " + " ".join(dofs) + ")" if name == "F1" else ""))
    err = []
    for method, res, n, wall, cpu, r in rows:
        e = {band: errors(r, ref, curves, band=band) for band in {c[1] for c in criteria}}
        err.append((method, res, cpu, e))
        print(f"{method:<11} {res:6g} {n:8d} {wall:12.3f} {cpu:11.3f}   "
              + "  ".join(f"{100 * e[None][d]:5.1f}%" for d in dofs)
              + ("   (" + " ".join(f"{100 * e[4.0][d]:.1f}%" for d in dofs) + ")" if name == "F1" else ""))
    for simplified in sorted({r[0] for r in rows} - {"full 3D"}):
        for label, band, which in criteria:
            best = {}
            for method, res, cpu, e in err:
                ok = max(e[band][d] for d in which) <= 0.10
                if method in (simplified, "full 3D") and ok and (method not in best or cpu < best[method][1]):
                    best[method] = (res, cpu)
            if len(best) == 2:
                print(f"{name}: within 10 % ({label}): {simplified} at {best[simplified][0]:g}, full 3D at "
                      f"{best['full 3D'][0]:g} m; CPU cost ratio full 3D / {simplified} = "
                      f"{best['full 3D'][1] / best[simplified][1]:.1f}")
            else:
                print(f"{name}: within 10 % ({label}): reached only by "
                      f"{', '.join(sorted(best)) if best else 'neither'} ({simplified} vs full 3D)")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer frequencies and resolutions")
    parser.add_argument("--cases", nargs="+", default=list(SETUP), choices=list(SETUP), help="paper A figures")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, stream=sys.stdout, force=True)
    cpt.set_logging("ERROR")
    warnings.simplefilter("ignore")
    with threadpool_limits(limits=1):
        for name in args.cases:
            run_case(name, args.quick)


if __name__ == "__main__":
    main()
