"""Benchmark of the 2D panel method (seaload.sections): time per frequency through ``solve_section``, the floor, convergence.

Time per frequency = one ``solve_section`` call over a sweep of 40 frequencies
divided by 40, at its defaults (irregular-frequency removal on, default lid),
3 radiation modes + diffraction, forces, Haskind and far field; one thread
(NUMBA_NUM_THREADS, OMP/OPENBLAS_NUM_THREADS and threadpoolctl set to 1);
numba compilation and the frequency-independent Rankine matrices excluded by a
warm-up call; CPU time (``time.process_time``) of the best of 3 sweeps, since
the machine is shared.  Section: rectangle B = 2 m, T = 1 m with
``n_panels`` = 64 and 128 hull panels; deep water and d = 2T.  The sweep runs
from 0.3 rad/s to 1.6 x the first irregular frequency (4.1 rad/s), so the lid
is active.

Beside it, the *floor* at the same size: a dense complex LU with the same 4
right-hand sides (``scipy.linalg.lu_factor``/``lu_solve``) plus N^2 evaluations
of a log and a complex exponential (the cheapest conceivable kernel), N the
number of unknowns (hull + lid panels); and the split of ``solve_section``'s
time into influence matrices (of which the deep-water wave part and, at d =
2T, the finite-depth correction) and the rest.  The eigenfunction-matching
method (paper D's macroelement, ``method="eigenfunction"``, 30 modes per
region) is timed on the same rectangle and sweep at d = 2T.  Targets (issue 16):
<= 2 ms deep and <= 5 ms at d = 2T at 64 hull panels.  Prints; run with
``python benchmarks/sections.py``.
"""

import os

for _v in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_v] = "1"

import math  # noqa: E402
import time  # noqa: E402

import numba as nb  # noqa: E402
import numpy as np  # noqa: E402
from scipy.linalg import lu_factor, lu_solve  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

from seaload.sections import bem, geometry, green, solve_section  # noqa: E402
from seaload.sections.irregular import rectangle_eigenfrequencies  # noqa: E402

G = 9.81
BEAM, DRAFT = 2.0, 1.0
TARGETS = {np.inf: 2.0, 2.0: 5.0}  # ms per frequency at 64 hull panels


def sweep():
    w1 = float(rectangle_eigenfrequencies(BEAM, DRAFT, 1)[0][0])
    return np.linspace(0.3, 1.6 * w1, 40)


def best_cpu(fn, repeats=3):
    fn()  # warm up: compilation, cached section
    best = np.inf
    for _ in range(repeats):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def solve_section_time(n, depth, omegas, method="bem"):
    sec = geometry.rectangle(BEAM, DRAFT, n_panels=n)
    return best_cpu(lambda: solve_section(sec, omegas, water_depth=depth, method=method)) / len(omegas)


def split_time(n, depth, omegas):
    """CPU time per frequency of the influence matrices, of the deep wave part and of the finite-depth correction."""
    sec = geometry.rectangle(BEAM, DRAFT, n_panels=n)
    ps = bem._cached_section(sec.contours(omegas.max(), depth), depth, True)
    nus = omegas**2 / G
    infl = best_cpu(lambda: [ps.influence(nu) for nu in nus]) / len(nus)
    wave = best_cpu(lambda: [green.deep_wave_panel_integrals(ps.midpoints, ps.a, ps.b, nu) for nu in nus]) / len(nus)
    fd = np.nan
    if np.isfinite(depth):
        def correction():
            for nu in nus:
                nodes = green.finite_depth_nodes(nu, depth, ps.width(), *green._FD_QUADRATURE)
                cr, ci = green._column_coefficients(nodes)
                green._finite_depth_matrices(nodes, cr, ci, ps.midpoints, ps.normals, ps.a, ps.b, [None])
        fd = best_cpu(correction) / len(nus)
    return ps.n_panels, ps.n_body, infl, wave, fd


@nb.njit(cache=True)
def _log_exp(y, z, out):
    n = y.size
    for i in range(n):
        for j in range(n):
            dy = y[i] - y[j] + 1e-3
            dz = z[i] + z[j] - 1e-3
            out[i, j] = math.log(dy * dy + dz * dz) + np.exp(complex(dz, dy))



def floor_time(n_unknowns):
    """Dense LU + 4 solves and N^2 log + complex-exp evaluations at N unknowns, CPU s."""
    rng = np.random.default_rng(0)
    A = rng.standard_normal((n_unknowns, n_unknowns)) + 1j * rng.standard_normal((n_unknowns, n_unknowns)) + 4 * n_unknowns * np.eye(n_unknowns)
    rhs = rng.standard_normal((n_unknowns, 4)) + 0j
    y = rng.uniform(-1, 1, n_unknowns)
    z = rng.uniform(-1, 0, n_unknowns)
    out = np.empty((n_unknowns, n_unknowns), complex)
    reps = 40
    lu_t = best_cpu(lambda: [lu_solve(lu_factor(A), rhs) for _ in range(reps)]) / reps
    ker_t = best_cpu(lambda: [_log_exp(y, z, out) for _ in range(reps)]) / reps
    return lu_t, ker_t


def coefficients(n, depth, omega):
    r = bem.radiation_and_diffraction([rectangle(BEAM, DRAFT, n)], omega, water_depth=depth, irregular_frequency_removal=True)
    return np.array([r["added_mass"][0, 0], r["added_mass"][1, 1], r["radiation_damping"][0, 0], r["radiation_damping"][1, 1],
                     abs(r["excitation_force"][0]), abs(r["excitation_force"][1])])


def rectangle(beam, draft, n):
    """Uniformly panelled rectangle contour (for the convergence table)."""
    ns = n // 4
    v = np.array([[beam / 2, 0.0], [beam / 2, -draft], [-beam / 2, -draft], [-beam / 2, 0.0]])
    out = []
    for a, b, m in zip(v[:-1], v[1:], [ns, n - 2 * ns, ns]):
        t = np.linspace(0, 1, m + 1)[:-1]
        out.append(a + (b - a) * t[:, None])
    out.append(v[-1:])
    return np.vstack(out)


def main():
    omegas = sweep()
    with threadpool_limits(1):
        print(f"solve_section per frequency, defaults (lid on), rectangle {BEAM} x {DRAFT} m, {len(omegas)} frequencies "
              f"{omegas[0]:.2f}-{omegas[-1]:.2f} rad/s, 1 thread, CPU time, best of 3:")
        for depth in (np.inf, 2 * DRAFT):
            for n in (64, 128):
                t = solve_section_time(n, depth, omegas)
                n_all, n_body, infl, wave, fd = split_time(n, depth, omegas)
                lu_t, ker_t = floor_time(n_all)
                target = f"  (target {TARGETS[depth]:.0f} ms: {'met' if 1e3 * t <= TARGETS[depth] else f'missed by {1e3 * t - TARGETS[depth]:.2f} ms'})" if n == 64 else ""
                fd_s = f", finite-depth correction {1e3 * fd:5.2f}" if np.isfinite(fd) else ""
                print(f"  depth {depth!s:>4} {n_body:4d} hull + {n_all - n_body:3d} lid panels: {1e3 * t:6.2f} ms{target}\n"
                      f"      influence matrices {1e3 * infl:5.2f} ms (deep wave part {1e3 * wave:5.2f}{fd_s}), rest {1e3 * (t - infl):5.2f} ms;"
                      f" floor {1e3 * (lu_t + ker_t):5.2f} ms (LU + 4 solves {1e3 * lu_t:5.2f}, N^2 log+exp {1e3 * ker_t:5.2f})")
        te = solve_section_time(64, 2 * DRAFT, omegas, method="eigenfunction")
        print(f"  eigenfunctions, depth {2 * DRAFT}, 30 modes per region: {1e3 * te:6.2f} ms")
        print("convergence (lid on): max relative change of (a22, a33, b22, b33, |F2|, |F3|) when the panels double")
        for depth in (np.inf, 2 * DRAFT):
            for om in (1.5, 3.0):
                c = [coefficients(n, depth, om) for n in (32, 64, 128, 256)]
                ch = [np.max(np.abs(c[i + 1] / c[i] - 1)) for i in range(3)]
                print(f"  depth {depth!s:>4} omega {om}: " + ", ".join(f"{n}->{2 * n}: {x:.1e}" for n, x in zip((32, 64, 128), ch)))


if __name__ == "__main__":
    main()
