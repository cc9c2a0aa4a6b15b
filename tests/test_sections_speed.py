"""Accuracy of the fast 2D panel-method kernels (issue 16) and of the fixed-size default lid.

The solver's influence matrices use (a) closed-form panel integrals of the
deep-water wave part built on Taylor tables of ``H(w) = F(w) + ln w + gamma``
(:func:`seaload.sections.green.deep_wave_panel_integrals`) and (b) a shorter
k-quadrature of the finite-depth correction (``green._FD_QUADRATURE``).  They
are checked here against the exact routines (``exp1``, ``green_deep`` through
the adaptive-quadrature reference path, ``green_finite_depth_series``) over the
argument range the solver visits, and the end results against the reference
path; the default lid (16 panels for 64-128 hull panels) against converged
512-panel answers.
"""

import numpy as np
import pytest

from seaload.sections import bem, geometry, green
from seaload.sections.irregular import rectangle_eigenfrequencies

KEYS = ("added_mass", "radiation_damping", "excitation_force", "excitation_force_haskind", "radiation_far_field", "diffraction_far_field")


def _exact_H(w):
    """H = e^w (E1(w) + i pi) + ln w + gamma from the independent exp1 (series / continued fraction / asymptotic)."""
    return np.exp(w) * (green.exp1(w) + 1j * np.pi) + np.log(w) + green.EULER_GAMMA


def test_tabulated_H_matches_exp1_over_the_solver_range():
    # w = nu (Y + i|X|) in the second quadrant: |w| from 1e-4 (low frequency, near the free surface) to
    # 60 (short waves, wide sections); the tables cover |Re w|, Im w <= 24, the small-|w| series |w| < 0.5,
    # the exact routine the rest.  Measured: 1.3e-14 relative at most (Taylor cells, 14 terms).
    rng = np.random.default_rng(1)
    r = np.concatenate([10 ** rng.uniform(-4, np.log10(60), 20000), [0.5, 0.4999999, 2.0, 24.0]])
    th = np.concatenate([rng.uniform(np.pi / 2, np.pi, 20000), [np.pi, np.pi / 2, 0.75 * np.pi, np.pi]])
    w = r * np.exp(1j * th)
    w = np.minimum(w.real, 0.0) + 1j * np.maximum(w.imag, 0.0)  # on the axes exactly
    w = np.concatenate([w, -np.linspace(0.01, 30, 300) + 0j, 1j * np.linspace(0.01, 30, 300)])
    fast = np.array([green._wave_H_fast(x, green._TABH_COARSE, green._TABH_FINE) for x in w])
    rel = np.abs(fast - _exact_H(w)) / np.abs(_exact_H(w))
    # 1e-12: 15 x the measured maximum; the closed-form panel integrals difference H at the panel ends,
    # so the table error is amplified by ~1/(nu l) at most (<= 3e4 at the lowest frequencies swept)
    assert rel.max() < 1e-12
    assert green._wave_H_fast(0j, green._TABH_COARSE, green._TABH_FINE) == pytest.approx(1j * np.pi, abs=1e-15)


def _panel_section(depth, n=64, lid=16, shape="rectangle"):
    sec = geometry.rectangle(2.0, 1.0, n_panels=n) if shape == "rectangle" else geometry.triangle(2.0, 1.0, n_panels=n)
    return bem.PanelSection(sec.contours(5.0, depth), depth, irregular_frequency_removal=True, lid_panels=lid)


@pytest.mark.parametrize("depth", [np.inf, 2.0, 1.1])
def test_solver_matrices_match_the_reference_quadrature(depth, monkeypatch):
    # The solver's S and dS/dn (body + lid panels) against the reference path: adaptive Gauss quadrature
    # of the deep wave part (tol 1e-9) and the (10 points, kd 32) k-quadrature of the finite-depth
    # correction.  nu from 0.01 to 40 1/m (kd = 0.02-80; |w| up to ~100, beyond the tables).
    # Measured: <= 3e-8 of the largest entry from the finite-depth quadrature; 2.5e-7 of the largest dS/dn
    # at nu = 40 on the lid's self panel (nu l = 9.5), which is the *reference's* error (its Gauss orders
    # stop at 24; the closed form matches adaptive quadrature of exp1 to 2e-16 there, test below).
    ps = _panel_section(depth, n=32, lid=8)  # the argument range matters, not the panel count
    for nu in (0.01, 1.0, 10.0, 40.0):
        S, Sn = ps.influence(nu)
        monkeypatch.setattr(green, "REFERENCE_QUADRATURE", True)
        S0, Sn0 = ps.influence(nu)
        monkeypatch.setattr(green, "REFERENCE_QUADRATURE", False)
        # 1e-6 of the largest entry: 4 x the largest measured difference (the reference's, above)
        assert np.max(np.abs(S - S0)) < 1e-6 * np.max(np.abs(S0)), nu
        assert np.max(np.abs(Sn - Sn0)) < 1e-6 * np.max(np.abs(Sn0)), nu
        # 1e-6 of each potential entry (the task's kernel tolerance; measured 8e-8 finite depth, 4e-7 deep)
        assert np.all(np.abs(S - S0) <= 1e-6 * np.abs(S0) + 1e-13 * np.max(np.abs(S0))), nu


def test_deep_wave_panel_integrals_match_adaptive_quadrature_of_exp1():
    # Independent truth: scipy's adaptive quadrature of -(1/pi) Re F(w) - i e^{nu Y} cos(nu X) along the
    # panel, F from green.exp1, split where X = 0 (the log singularity of F at w = 0 on the lid).  Pairs:
    # lid and hull self panels, adjacent panels at the waterline, lid-hull, far apart.
    from scipy.integrate import quad

    ps = _panel_section(np.inf, n=32, lid=8)
    nl = ps.n_panels
    pairs = [(nl - 1, nl - 1), (nl - 4, nl - 5), (0, 0), (0, 1), (0, nl - 1), (nl - 1, 0), (8, 20), (16, 16), (3, 28)]
    for nu in (0.01, 1.0, 10.0, 40.0):
        W, Wy, Wz = green.deep_wave_panel_integrals(ps.midpoints, ps.a, ps.b, nu)
        assert np.array_equal(Wz, nu * W)
        for i, j in pairs:
            p, a, b, ell = ps.midpoints[i], ps.a[j], ps.b[j], ps.lengths[j]
            t = (b - a) / ell

            def parts(s):
                q = a + t * s
                X, Y = p[0] - q[0], p[1] + q[1]
                w = complex(nu * Y, nu * abs(X))
                F = np.exp(w) * (green.exp1(w) + 1j * np.pi) if w != 0 else 0j
                return -F.real / np.pi, -np.exp(nu * Y) * np.cos(nu * X), nu / np.pi * np.sign(X) * F.imag, nu * np.exp(nu * Y) * np.sin(nu * X)

            brk = [0.0, ell]
            if t[0] != 0 and 0 < (p[0] - a[0]) / t[0] < ell:
                brk.insert(1, (p[0] - a[0]) / t[0])
            vals = [sum(quad(lambda s: parts(s)[c], lo, hi, limit=200, epsabs=1e-14, epsrel=1e-12)[0]
                        for lo, hi in zip(brk[:-1], brk[1:])) for c in range(4)]
            # 1e-12 of the panel length (values O(l)): measured <= 3e-15 relative to l
            assert abs(W[i, j] - complex(vals[0], vals[1])) < 1e-12 * ell, (nu, i, j)
            assert abs(Wy[i, j] - complex(vals[2], vals[3])) < 1e-12 * max(1.0, nu) * ell, (nu, i, j)


def test_finite_depth_solver_matrices_match_the_eigenfunction_series():
    # Independent of both quadratures: panel integrals of John's eigenfunction series
    # (green_finite_depth_series) by 24-point Gauss-Legendre, for field points at least 0.5 m
    # (d/4) horizontally from the panel (series converges, integrand smooth over a 0.1 m panel).
    d = 2.0
    ps = _panel_section(d)
    x, wq = np.polynomial.legendre.leggauss(24)
    t = 0.5 * (x + 1)
    for nu in (0.05, 1.0, 6.0):
        S, Sn = ps.influence(nu)
        worst = 0.0
        for i in range(0, ps.n_panels, 7):
            p, nrm = ps.midpoints[i], ps.normals[i]
            for j in range(0, ps.n_panels, 5):
                a, b, ell = ps.a[j], ps.b[j], ps.lengths[j]
                q = a + (b - a) * t[:, None]
                if np.min(np.abs(q[:, 0] - p[0])) < 0.5:
                    continue
                G, Gy, Gz = green.green_finite_depth_series(p[0], p[1], q[:, 0], q[:, 1], nu, d)
                s_ref = 0.5 * ell * np.sum(wq * G)
                sn_ref = 0.5 * ell * np.sum(wq * (nrm[0] * Gy + nrm[1] * Gz))
                worst = max(worst, abs(S[i, j] - s_ref) / np.max(np.abs(S)), abs(Sn[i, j] - sn_ref) / np.max(np.abs(Sn)))
        # 1e-7 of the largest entry: measured <= 3e-8 (the reduced k-quadrature's change, above)
        assert worst < 1e-7, nu


@pytest.mark.parametrize("depth", [np.inf, 2.0])
def test_end_results_match_the_reference_kernels(depth, monkeypatch):
    # Same panels and lid: added mass, damping, exciting forces (direct and Haskind) and far-field
    # amplitudes with the fast kernels against the reference path, 0.3 rad/s to 1.3 x the first
    # irregular frequency.  Measured: <= 6e-10 of each curve's peak (deep), <= 5e-8 (d = 2 m).
    ps = _panel_section(depth, lid=16, shape="triangle")
    w1 = rectangle_eigenfrequencies(2.0, 1.0, 1)[0][0]
    omegas = np.array([0.3, 1.5, 3.0, 0.99 * w1, 1.3 * w1])
    fast = [bem.radiation_and_diffraction_unchecked(ps, w) for w in omegas]
    monkeypatch.setattr(green, "REFERENCE_QUADRATURE", True)
    ref = [bem.radiation_and_diffraction_unchecked(ps, w) for w in omegas]
    for k in KEYS:
        a = np.array([r[k] for r in fast])
        b = np.array([r[k] for r in ref])
        peak = np.max(np.abs(b), axis=0)
        # 1e-6 of the peak (task tolerance 1e-4): 20 x the measured maximum
        assert np.all(np.max(np.abs(a - b), axis=0) <= 1e-6 * peak + 1e-12 * peak.max()), k


def _coefficient_curves(section, depth, omegas, lid_panels=None):
    contours = section.contours(omegas.max(), depth)
    ps = bem.PanelSection(contours, depth, irregular_frequency_removal=True, lid_panels=lid_panels)
    rows = []
    for w in omegas:
        r = bem.radiation_and_diffraction_unchecked(ps, w)
        rows.append(np.concatenate([r["added_mass"].ravel(), r["radiation_damping"].ravel(), np.abs(r["excitation_force"])]))
    return np.array(rows), ps.n_panels - ps.n_body


def _relative_to_peak(a, ref):
    peak = np.max(np.abs(ref), axis=0)
    keep = peak > 1e-6 * peak.max()  # zero by symmetry (e.g. sway-heave coupling)
    return float(np.max(np.abs(a - ref)[:, keep] / peak[keep]))


@pytest.mark.parametrize("shape", ["triangle", "rectangle"])
def test_default_lid_is_small_and_changes_results_less_than_the_discretisation(shape, monkeypatch):
    # The default lid (16 panels here) against the former default (panels of the hull's mean length:
    # 31 rectangle, 45 triangle at 64 hull panels) and both against the converged answer (512 hull
    # panels, former default lid), deep water, 0.3 rad/s to 1.01 x the second irregular frequency
    # (the lid is what removes them).  Measured (64 hull panels; new lid 23 / 16 panels, former 45 / 31):
    # change 8.7e-5 (triangle), 5.8e-5 (rectangle); discretisation error 4.7e-3 / 3.8e-3; error with
    # the new lid within 1 % of the former's.
    make = {"triangle": geometry.triangle, "rectangle": geometry.rectangle}[shape]
    w = rectangle_eigenfrequencies(2.0, 1.0, 2)[0]
    omegas = np.sort(np.concatenate([np.linspace(0.3, 3.5, 4), [0.99 * w[0], 1.01 * w[0], 0.99 * w[1], 1.01 * w[1]]]))
    new, n_new = _coefficient_curves(make(2.0, 1.0, n_panels=64), np.inf, omegas)
    assert n_new <= 24  # 16 (rectangle), 23 (triangle) at 64 hull panels; the former default: 31, 45
    monkeypatch.setattr(bem, "_LID_PANELS", 10**6)  # the former default: panels of the mean hull panel length
    old, n_old = _coefficient_curves(make(2.0, 1.0, n_panels=64), np.inf, omegas)
    converged, _ = _coefficient_curves(make(2.0, 1.0, n_panels=512), np.inf, omegas)
    assert n_old > 1.5 * n_new
    change = _relative_to_peak(new, old)
    err_old = _relative_to_peak(old, converged)
    err_new = _relative_to_peak(new, converged)
    # 1e-3: 1.6 x the largest measured change; and at most a quarter of the discretisation error
    assert change < 1e-3
    assert change < 0.25 * err_old
    # the smaller lid does not move the answer away from the converged one (measured within 1 %)
    assert err_new < 1.05 * err_old


def test_default_lid_count_rule():
    # 16 panels while the hull's mean panel length gives more; half of that count for fine hulls
    # (measured at 256 hull panels up to 2.5 x the 8th irregular frequency: 16 lid panels added 1e-3
    # of the peak, 45 panels none; a 20 x 9 m rectangle at lambda = 3.9 m needs > 17); never more
    # than the former default; an explicit count is kept.
    v = np.array([[1.0, 0.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 0.0]])

    def contour(n_side):
        pts = [v[0]]
        for a, b, m in zip(v[:-1], v[1:], (n_side, 2 * n_side, n_side)):
            s = np.linspace(0, 1, m + 1)[1:]
            pts.extend(a + (b - a) * s[:, None])
        return np.array(pts)

    counts = {}
    for n_side in (4, 16, 32, 64, 128):
        ps = bem.PanelSection([contour(n_side)], irregular_frequency_removal=True)
        counts[4 * n_side] = ps.n_panels - ps.n_body
    assert counts[16] < 16 and counts[64] == 16
    assert 16 < counts[128] <= 33 and counts[512] > counts[256] > counts[128]
    ps = bem.PanelSection([contour(16)], irregular_frequency_removal=True, lid_panels=40)
    assert ps.n_panels - ps.n_body == 40
