"""Tests of seaload.sections.irregular: interior eigenproblem of 2D sections.

Independent references:

* rectangle: nu_n = (n pi/B) coth(n pi h/B) (separation of variables);
* paper A's 90-degree triangle: roots of tan kh = -tanh kh (symmetric) and
  tan kh = tanh kh (antisymmetric), paper A Appendix eqs. A2-A4, solved here
  with brentq;
* half-immersed circle and heeled rectangle (no closed form): a Rayleigh-Ritz
  solution of the variational form nu = min int_D |grad phi|^2 / int_lid phi^2
  with trial functions w(y, z) * P_i(y) P_j(z) (w vanishes on the hull) and
  Gauss quadrature -- a different method (domain, polynomial, upper bound)
  from the boundary-element solver under test.
"""

import math
import time

import numpy as np
import pytest
from numpy.polynomial import legendre as leg
from scipy.optimize import brentq

from seaload.sections import irregular

G = 9.81


# --------------------------------------------------------------------------
# Geometry helpers
# --------------------------------------------------------------------------
def rectangle(beam, draft, yc=0.0):
    return np.array(
        [[yc + beam / 2, 0.0], [yc + beam / 2, -draft], [yc - beam / 2, -draft], [yc - beam / 2, 0.0]]
    )


def half_circle(a=1.0, n_edges=256, yc=0.0):
    th = np.linspace(0.0, -np.pi, n_edges + 1)
    v = np.column_stack([yc + a * np.cos(th), a * np.sin(th)])
    v[[0, -1], 1] = 0.0
    return v


def clip_below_waterline(poly):
    """Clip a clockwise closed polygon (no repeated vertex) to z <= 0.

    Returns the wetted hull in the seaload convention: starts at the
    waterline point with larger y, runs clockwise to the one with smaller y.
    """
    out = []
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        if a[1] <= 0.0:
            out.append(a.copy())
        if (a[1] < 0.0) != (b[1] < 0.0) and a[1] != b[1]:
            s = a[1] / (a[1] - b[1])
            p = a + s * (b - a)
            p[1] = 0.0
            out.append(p)
    out = np.array(out)
    on_wl = np.flatnonzero(out[:, 1] == 0.0)
    assert len(on_wl) == 2, "clip helper expects a single waterline crossing pair"
    start = on_wl[np.argmax(out[on_wl, 0])]
    return np.roll(out, -start, axis=0)


def heeled_rectangle(beam, draft, heel_deg, freeboard=None):
    freeboard = draft if freeboard is None else freeboard
    box = np.array(
        [[beam / 2, freeboard], [beam / 2, -draft], [-beam / 2, -draft], [-beam / 2, freeboard]]
    )
    th = math.radians(heel_deg)
    rot = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    return clip_below_waterline(box @ rot.T)


# --------------------------------------------------------------------------
# Independent references
# --------------------------------------------------------------------------
def rectangle_nu(beam, draft, n):
    k = np.arange(1, n + 1) * np.pi / beam
    return k / np.tanh(k * draft)


def triangle_kh_roots(m_max=3):
    """Roots kh of tan kh = -tanh kh (symmetric) and tan kh = tanh kh (antisym.)."""
    sym = [brentq(lambda x: math.tan(x) + math.tanh(x), (m - 0.5) * math.pi + 1e-9, m * math.pi)
           for m in range(1, m_max + 1)]
    anti = [brentq(lambda x: math.tan(x) - math.tanh(x), m * math.pi, (m + 0.5) * math.pi - 1e-9)
            for m in range(1, m_max + 1)]
    return np.array(sym), np.array(anti)


def _ritz(weight, pts, wts, lid_y, lid_w, degree, box):
    """Rayleigh-Ritz eigenvalues nu of the interior problem (ascending)."""
    (y0, y1), (z0, z1) = box
    eye = np.eye(degree + 1)
    idx = [(i, j) for i in range(degree + 1) for j in range(degree + 1 - i)]
    ii = np.array([p[0] for p in idx])
    jj = np.array([p[1] for p in idx])

    def basis(y, z):
        wv, wy, wz = weight(y, z)
        sy, dy = (2 * y - y0 - y1) / (y1 - y0), 2 / (y1 - y0)
        sz, dz = (2 * z - z0 - z1) / (z1 - z0), 2 / (z1 - z0)
        vy, vz = leg.legvander(sy, degree), leg.legvander(sz, degree)
        dvy = np.stack([leg.legval(sy, leg.legder(eye[i])) for i in range(degree + 1)], -1) * dy
        dvz = np.stack([leg.legval(sz, leg.legder(eye[i])) for i in range(degree + 1)], -1) * dz
        p, py, pz = vy[:, ii] * vz[:, jj], dvy[:, ii] * vz[:, jj], vy[:, ii] * dvz[:, jj]
        return wv[:, None] * p, wy[:, None] * p + wv[:, None] * py, wz[:, None] * p + wv[:, None] * pz

    f, fy, fz = basis(pts[:, 0], pts[:, 1])
    stiff = (fy * wts[:, None]).T @ fy + (fz * wts[:, None]).T @ fz
    fl, _, _ = basis(lid_y, np.zeros_like(lid_y))
    mass = (fl * lid_w[:, None]).T @ fl
    s, vec = np.linalg.eigh(stiff)  # stiffness is SPD; drop its null-ish directions
    t = vec[:, s > 1e-12 * s.max()] / np.sqrt(s[s > 1e-12 * s.max()])
    mu = np.linalg.eigvalsh(t.T @ mass @ t)
    mu = mu[mu > 1e-12 * mu.max()]
    return np.sort(1.0 / mu)


def ritz_half_disk(a=1.0, degree=12, nq=60):
    """Half-immersed circle: trial functions (a^2 - r^2) P_i(y) P_j(z), polar quadrature."""
    x, w = leg.leggauss(nq)
    r, wr = 0.5 * a * (x + 1), 0.5 * a * w
    th, wt = 1.5 * np.pi + 0.5 * np.pi * x, 0.5 * np.pi * w
    rr, tt = np.meshgrid(r, th, indexing="ij")
    pts = np.column_stack([(rr * np.cos(tt)).ravel(), (rr * np.sin(tt)).ravel()])
    wts = (np.outer(wr, wt) * rr).ravel()

    def weight(y, z):
        return a * a - y * y - z * z, -2 * y, -2 * z

    return _ritz(weight, pts, wts, a * x, a * w, degree, ((-a, a), (-a, 0.0)))


def ritz_convex_hull(hull, degree=16, nq=48):
    """Convex polygonal hull: trial functions prod(edge distances) P_i(y) P_j(z)."""
    edges = [(hull[k], hull[k + 1]) for k in range(len(hull) - 1)]
    normals = []
    for a, b in edges:
        t = (b - a) / np.linalg.norm(b - a)
        normals.append(np.array([t[1], -t[0]]))  # inward for a clockwise contour

    def weight(y, z):
        d = np.array([(y - a[0]) * nv[0] + (z - a[1]) * nv[1] for (a, _), nv in zip(edges, normals)])
        wy = sum(nv[0] * np.prod(np.delete(d, e, 0), 0) for e, nv in enumerate(normals))
        wz = sum(nv[1] * np.prod(np.delete(d, e, 0), 0) for e, nv in enumerate(normals))
        return np.prod(d, 0), wy, wz

    # fan triangulation from the centroid, Duffy-mapped Gauss-Legendre
    x, w = leg.leggauss(nq)
    u, wu = 0.5 * (x + 1), 0.5 * w
    uu, vv = np.meshgrid(u, u, indexing="ij")
    ww = np.outer(wu, wu)
    c = hull.mean(0)
    pts, wts = [], []
    for k in range(len(hull)):
        a, b = hull[k], hull[(k + 1) % len(hull)]
        pts.append((c + uu[..., None] * (a - c) + (uu * vv)[..., None] * (b - a)).reshape(-1, 2))
        jac = abs((a - c)[0] * (b - a)[1] - (a - c)[1] * (b - a)[0])
        wts.append((ww * jac * uu).ravel())
    yl, yr = hull[-1, 0], hull[0, 0]
    lid_y, lid_w = 0.5 * (yr - yl) * x + 0.5 * (yr + yl), 0.5 * (yr - yl) * w
    box = ((hull[:, 0].min(), hull[:, 0].max()), (hull[:, 1].min(), 0.0))
    return _ritz(weight, np.vstack(pts), np.concatenate(wts), lid_y, lid_w, degree, box)


# --------------------------------------------------------------------------
# Rectangle
# --------------------------------------------------------------------------
@pytest.mark.parametrize("b_over_h", [2.0, 1.0, 0.5])
def test_rectangle_matches_closed_form(b_over_h):
    beam = 4.0
    draft = beam / b_over_h
    res = irregular.interior_eigenfrequencies(rectangle(beam, draft), 3, n_panels=256)
    nu_exact = rectangle_nu(beam, draft, 3)
    # 256 constant panels: measured relative error 1.3e-5 / 7.4e-5 / 1.7e-4 in
    # omega for modes 1-3 (second-order discretisation error); 3e-4 margin.
    np.testing.assert_allclose(res.omega, np.sqrt(G * nu_exact), rtol=3e-4)
    np.testing.assert_allclose(res.nu, res.omega**2 / G, rtol=1e-13)  # definition
    # sin(n pi (y + B/2)/B): odd n even in y (heave), even n odd (sway/roll)
    assert res.parity == ("symmetric", "antisymmetric", "symmetric")
    omega_cf, parity_cf = irregular.rectangle_eigenfrequencies(beam, draft, 3)
    np.testing.assert_allclose(omega_cf, np.sqrt(G * nu_exact), rtol=1e-13)  # same formula
    assert parity_cf == res.parity


@pytest.mark.parametrize("b_over_h", [2.0, 1.0, 0.5])
def test_rectangle_converges_second_order(b_over_h):
    beam, draft = 1.0, 1.0 / b_over_h
    exact = np.sqrt(G * rectangle_nu(beam, draft, 3))
    errs = [
        np.abs(irregular.interior_eigenfrequencies(rectangle(beam, draft), 3, n_panels=n).omega / exact - 1)
        for n in (64, 128, 256)
    ]
    # doubling the panels divides the error by ~4 (measured 3.4-3.9 for all
    # three aspect ratios); > 2.5 proves at least second-order-like convergence.
    assert np.all(errs[0] / errs[1] > 2.5)
    assert np.all(errs[1] / errs[2] > 2.5)


# --------------------------------------------------------------------------
# Paper A triangle (Fig. A-F5)
# --------------------------------------------------------------------------
def test_triangle_paper_a_roots_and_parity():
    beam = 2.0
    h = beam / 2
    hull = np.array([[h, 0.0], [0.0, -h], [-h, 0.0]])
    kh_sym, kh_anti = triangle_kh_roots(2)
    nu_sym = kh_sym * np.tanh(kh_sym) / h  # eq. A4, symmetric
    nu_anti = kh_anti / np.tanh(kh_anti) / h  # eq. A4, antisymmetric
    nu_ref = np.sort(np.concatenate([nu_sym, nu_anti]))[:3]
    res = irregular.interior_eigenfrequencies(hull, 3, n_panels=256)
    # measured relative error 1.1e-5 / 5.1e-5 / 1.1e-4 (omega) at 256 panels
    np.testing.assert_allclose(res.omega, np.sqrt(G * nu_ref), rtol=2e-4)
    # heave-type (symmetric) first, sway/roll-type (antisymmetric) second
    assert res.parity == ("symmetric", "antisymmetric", "symmetric")
    # paper A's quoted values omega sqrt(B/2g): 1.54 (from the approximation
    # A6; exact root 1.5243) and 1.98; 5e-4 = four quoted digits of the roots
    scaled = res.omega[:2] * math.sqrt(beam / (2 * G))
    np.testing.assert_allclose(scaled, [1.5243, 1.9823], atol=5e-4)
    omega_cf, par_cf = irregular.triangle_eigenfrequencies(h, 3)
    np.testing.assert_allclose(omega_cf, np.sqrt(G * nu_ref), rtol=1e-10)  # root tolerance
    assert par_cf == res.parity


# --------------------------------------------------------------------------
# Half-immersed circle (Fig. A-F7) and paper A's eq. 24
# --------------------------------------------------------------------------
def test_half_circle_against_ritz():
    nu_ref = ritz_half_disk(1.0, degree=12)[:3]
    # Ritz is spectrally converged: degree 12 vs 18 agree to 1e-8
    np.testing.assert_allclose(nu_ref[0], 1.8181630, rtol=1e-7)
    res = irregular.interior_eigenfrequencies(half_circle(1.0, 256), 3, n_panels=256)
    # 256-edge inscribed polygon + 256 panels: measured relative error in nu
    # 1.5e-5 / 8.2e-5 / 2.0e-4 (polygon area deficit and discretisation, both
    # O(N^-2)); 4e-4 margin.
    np.testing.assert_allclose(res.nu, nu_ref, rtol=4e-4)
    assert res.parity == ("symmetric", "antisymmetric", "symmetric")


def test_four_circles_eq24_vs_interior():
    hulls = [half_circle(1.0, 128, yc) for yc in (-4.5, -1.5, 1.5, 4.5)]
    est = np.array([irregular.equivalent_rectangle_estimate(h, 1)[0] for h in hulls])
    # eq. 24 with alpha_1 = 1/8: closed form for the semicircle is 1.8729 (the
    # paper quotes 1.87); 2e-3 covers the 128-edge polygon's area deficit (4e-4)
    np.testing.assert_allclose(est**2 / G, 1.8729, atol=2e-3)
    res = irregular.irregular_frequencies(hulls, n=1, n_panels=128)
    assert sorted(res.hull_index.tolist()) == [0, 1, 2, 3]
    # interior eigenvalue 1.81816 (Ritz); 128-edge polygon, 128 panels: measured +8.6e-5
    np.testing.assert_allclose(res.nu, 1.81816, rtol=5e-4)
    # eq. 24 overestimates the first irregular frequency of the circle by 3 %
    assert np.all(est**2 / G - res.nu > 0.05)


def test_eq24_rectangle_exact_and_triangle_paper_values():
    beam, draft = 3.0, 1.2
    est = irregular.equivalent_rectangle_estimate(rectangle(beam, draft), 4)
    # C = 1 -> B_e = B, h_e = h: exact rectangle result (rounding only)
    np.testing.assert_allclose(est, np.sqrt(G * rectangle_nu(beam, draft, 4)), rtol=1e-12)
    h = 1.0
    tri = np.array([[h, 0.0], [0.0, -h], [-h, 0.0]])
    scaled = irregular.equivalent_rectangle_estimate(tri, 2) * math.sqrt(h / G)
    # paper A quotes 1.53 and 1.94 from eq. 24 (two decimals -> 5e-3)
    np.testing.assert_allclose(scaled, [1.53, 1.94], atol=5e-3)
    assert irregular.equivalent_rectangle_exponent(1) == 0.125


# --------------------------------------------------------------------------
# Multi-hull sections
# --------------------------------------------------------------------------
def test_twin_hull_doubles_single_hull_values():
    single = irregular.interior_eigenfrequencies(rectangle(1.0, 0.5), 3, n_panels=128)
    pontoon = np.array([[0.3, -2.0], [0.3, -2.6], [-0.3, -2.6], [-0.3, -2.0], [0.3, -2.0]])
    hulls = [rectangle(1.0, 0.5, yc=-2.0), pontoon, rectangle(1.0, 0.5, yc=2.0)]
    twin = irregular.irregular_frequencies(hulls, n=3, n_panels=128)
    # identical discretisation up to a translation: rounding-level agreement
    np.testing.assert_allclose(twin.omega, np.repeat(single.omega, 2), rtol=1e-10)
    # the submerged pontoon (index 1) has no irregular frequencies
    assert twin.hull_index.tolist() == [0, 2, 0, 2, 0, 2]
    assert twin.parity == tuple(np.repeat(single.parity, 2))
    assert twin.complete_below == pytest.approx(single.omega[-1], rel=1e-10)
    none = irregular.irregular_frequencies([pontoon])
    assert none.omega.size == 0 and none.complete_below == math.inf


# --------------------------------------------------------------------------
# Heeled (asymmetric) hull
# --------------------------------------------------------------------------
def test_heeled_rectangle_converges_and_differs_from_upright():
    hull = heeled_rectangle(2.0, 1.0, 15.0)
    assert hull.shape == (4, 2) and hull[0, 0] > hull[-1, 0]
    levels = [irregular.interior_eigenfrequencies(hull, 3, n_panels=n) for n in (128, 256, 512)]
    assert all(lv.parity == (None, None, None) for lv in levels)
    nu = np.array([lv.nu for lv in levels])
    d1, d2 = np.abs(nu[1] - nu[0]), np.abs(nu[2] - nu[1])
    # changes shrink ~4x per doubling (measured 3.6-3.9); > 2.5 = converging
    assert np.all(d1 / d2 > 2.5)
    ref = ritz_convex_hull(hull, degree=16)[:3]
    # Ritz is an upper bound converging slowly (105-degree waterline corner):
    # degree 16 is 1e-5..4e-5 high (vs degree 24); BEM at 512 panels is
    # 1e-5..6e-5 high (vs Richardson of 512/1024); measured difference
    # <= 2.5e-5, so 1.5e-4 leaves margin for both.
    np.testing.assert_allclose(nu[2], ref, rtol=1.5e-4)
    upright = irregular.interior_eigenfrequencies(rectangle(2.0, 1.0), 3, n_panels=512)
    # heel lowers every frequency: measured -1.1 %, -2.3 %, -2.9 % in nu,
    # two orders above the discretisation error
    assert np.all(nu[2] < upright.nu * (1 - 5e-3))
    # port-starboard mirror image (heel -15 deg) has the same spectrum
    mirrored = irregular.interior_eigenfrequencies(heeled_rectangle(2.0, 1.0, -15.0), 3, n_panels=512)
    np.testing.assert_allclose(mirrored.nu, nu[2], rtol=1e-9)  # mirrored panels


def test_scaling_and_auto_refinement():
    base = irregular.interior_eigenfrequencies(rectangle(1.0, 0.5), 3, n_panels=64)
    big = irregular.interior_eigenfrequencies(rectangle(10.0, 5.0, yc=7.0), 3, n_panels=64)
    # Laplace problem is scale-free: nu ~ 1/length (geometry is normalised inside)
    np.testing.assert_allclose(big.nu * 10.0, base.nu, rtol=1e-10)
    auto = irregular.interior_eigenfrequencies(rectangle(1.0, 0.5), 3)
    assert auto.converged and np.all(auto.change <= 1e-3 * auto.omega)
    # stopping rule: change < 1e-3 -> error ~ change/3 for second order
    np.testing.assert_allclose(auto.omega, np.sqrt(G * rectangle_nu(1.0, 0.5, 3)), rtol=1e-3)
    fixed = irregular.interior_eigenfrequencies(rectangle(1.0, 0.5), 2, n_panels=64)
    assert np.all(np.isnan(fixed.change)) and fixed.n_panels == 64


def test_speed_64_panels():
    hull = rectangle(1.0, 0.5)
    irregular.interior_eigenfrequencies(hull, 3, n_panels=64)  # warm-up
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        irregular.interior_eigenfrequencies(hull, 3, n_panels=64)
        best = min(best, time.perf_counter() - t0)
    assert best < 0.1  # requirement; measured ~3 ms


# --------------------------------------------------------------------------
# Invalid input
# --------------------------------------------------------------------------
@pytest.mark.parametrize(
    "hull, match",
    [
        ([[0.5, -0.1], [0.5, -1.0], [-0.5, -1.0], [-0.5, 0.0]], "z = 0"),  # not reaching z = 0
        ([[0.5, 0.0], [0.5, -1.0], [-0.5, -1.0], [-0.5, -0.3]], "z = 0"),  # open at the end
        ([[0.5, 0.0], [-0.5, -1.0], [0.5, -1.0], [-0.5, 0.0]], "self-intersecting"),
        ([[0.5, -0.5], [0.0, -1.0], [-0.5, -0.5], [0.5, -0.5]], "closed"),  # submerged
        ([[-0.5, 0.0], [-0.5, -1.0], [0.5, -1.0], [0.5, 0.0]], "larger y"),  # reversed
        ([[0.5, 0.0], [0.5, 0.3], [-0.5, -1.0], [-0.5, 0.0]], "below z = 0"),
        ([[0.5, 0.0, 1.0], [-0.5, 0.0, 1.0]], "shape"),
        ([[0.5, 0.0], [-0.5, 0.0]], "at least 3"),
    ],
)
def test_invalid_hull_raises(hull, match):
    with pytest.raises(ValueError, match=match):
        irregular.interior_eigenfrequencies(np.array(hull), 3, n_panels=32)


def test_invalid_arguments_raise():
    hull = rectangle(1.0, 0.5)
    with pytest.raises(ValueError, match="n must be"):
        irregular.interior_eigenfrequencies(hull, 0)
    with pytest.raises(ValueError, match="n_panels"):
        irregular.interior_eigenfrequencies(hull, 3, n_panels=2)
    with pytest.raises(ValueError, match="g must be"):
        irregular.interior_eigenfrequencies(hull, 3, g=-1.0)
    with pytest.raises(ValueError, match="empty"):
        irregular.irregular_frequencies([])
    with pytest.raises(ValueError, match="mode number"):
        irregular.equivalent_rectangle_exponent(0)


def test_collinear_disjoint_edges_are_valid():
    # keel notch: the two bottom edges are collinear but disjoint (a simple polygon)
    hull = np.array([[1.0, 0.0], [1.0, -1.0], [0.2, -1.0], [0.0, -0.8], [-0.2, -1.0],
                     [-1.0, -1.0], [-1.0, 0.0]])
    res = irregular.interior_eigenfrequencies(hull, 2, n_panels=256)
    rect = rectangle_nu(2.0, 1.0, 2)
    # notch removes fluid from the interior: frequencies cannot fall below the
    # 2 x 1 rectangle's (min-max: trial functions of the smaller domain extend
    # by zero).  Symmetric mode: +2.5 %, far above the ~1e-4 discretisation
    # error.  Antisymmetric mode has its node at the notch: +0.02 % (1024
    # panels), so only check it is unchanged within 1e-3.
    assert res.nu[0] > rect[0] * 1.02
    np.testing.assert_allclose(res.nu[1], rect[1], rtol=1e-3)
    assert res.parity == ("symmetric", "antisymmetric")
