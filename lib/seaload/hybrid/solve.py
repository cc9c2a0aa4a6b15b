"""Hybrid 3D-strip method of paper A §5 (Wu & Price 1986, eqs. 29-33) on Capytaine's Green function.

Formulation
-----------
Capytaine's *indirect* (source) boundary integral equation is used, so that
the hybrid result differs from :func:`seaload.bem3d.solve_body` (default
``method="indirect"``) only by the midbody expansion: on every panel i,

    sigma_i / 2 + sum_j sigma_j  ∬_j dG(x_i, xi)/dn_i dS  =  v_i      (Capytaine's K sigma = v)
    phi_i = sum_j sigma_j  ∬_j G(x_i, xi) dS                           (phi = S sigma)

with v the normal velocity (radiation: -i omega n.dof, diffraction:
-dphi_I/dn).  Paper A writes the same split for Green's identity (its eq.
32, the potential as unknown); with sources the structure is identical.

* **End regions** S_s + S_b: one constant source strength per 3D panel.
* **Midbody** S_m (x_s <= x <= x_b, constant section, paper A eqs. 29-31):
  the source strength is a polynomial of degree N in x,
  sigma(x, y, z) = sum_n sigma_n(y, z) chi_n(x), with chi_n the Legendre
  polynomial P_n of t = (2 x - x_s - x_b) / (x_b - x_s); one unknown
  sigma_{n,q} per contour panel q of C_w and per order n.  The longitudinal
  integrals ∫ G chi_n dxi of eq. 32 are done numerically: the midbody is cut
  into the M x-strips of the 3D mesh, and the influence of (q, n) is
  sum_m chi_n(x_m) K[:, (m, q)] -- the midpoint rule on the panel strips,
  with each strip's panel integral done exactly as in full 3D by Capytaine.
  Unknowns: E + (N+1) Q instead of E + M Q.
* **Collocation**: on every end panel, and on the midbody contour at N+1
  stations x_c in x (Chebyshev-Gauss points of the strip-centre range, or
  Chebyshev-Lobatto, or Chebyshev-Gauss moved to the nearest strip centres;
  see :func:`collocation_stations`).  A station between two strip centres
  collocates the linear interpolation in x of the two strips' equations,
  so the stations stay symmetric fore and aft.  Only these rows of S and K
  are evaluated (against all P source panels): E + at most 2 (N+1) Q rows
  instead of P, and an LU of size E + (N+1) Q instead of P; with a
  port/starboard symmetry, half of each (:class:`HybridSystem`).
* **Potential on the midbody** (for the pressure integration): the potential
  computed at the N+1 stations is interpolated by the polynomial of degree
  N through them (paper A eq. 30, the potential's own polynomial
  expansion) to every midbody strip, then the pressure i omega rho phi is
  integrated by Capytaine (``FloatingBody.integrate_pressure``).
* **Self-check**: with N + 1 = M every strip is collocated, the basis
  change is invertible and the interpolation is the identity: the method is
  then *exactly* Capytaine's full 3D indirect method (tested).

The diagonal jump term: Capytaine's ``Delhommeau.evaluate`` adds I/2 to K
only for the first min(n1, n2) panels, assuming the two meshes are equal;
the collocation sub-mesh differs from the source mesh, so K is built with
``diagonal_term_in_double_layer=False`` and 1/2 is added at (row r, column
of the panel collocated by r) -- what Capytaine adds for panels off the free
surface (hull panels; the method has no lid; checked in the tests).

Diffraction is solved directly (incident-wave boundary condition, Capytaine's
``DiffractionProblem``); the Froude-Krylov force comes from Capytaine's
``assemble_dataset`` on the whole hull, as in full 3D.
"""

import logging
import time
from types import SimpleNamespace

import numpy as np
import scipy.linalg
from scipy.spatial import cKDTree
import capytaine as cpt
import xarray as xr

from ..constants import DEFAULTS
from ..bem3d.meshes import is_mirror_symmetric
from ..bem3d.solve import check_solve_inputs, make_solver, plain_attrs
from .split import split_midbody

LOG = logging.getLogger(__name__)

__all__ = ["haskind_diffraction_force", "legendre_basis", "collocation_stations", "mirror_permutation",
           "hybrid_solve", "HybridSystem"]

#: Capytaine's jump term of the adjoint double layer on a hull panel (off the free surface).
DIAGONAL_TERM = 0.5


def legendre_basis(x, x_s, x_b, order):
    """chi_n(x) = P_n(t), t = (2 x - x_s - x_b) / (x_b - x_s), n = 0..order (paper A eq. 31).

    Parameters
    ----------
    x : array_like
        Abscissae, m.
    x_s, x_b : float
        Ends of the midbody, m.
    order : int
        Polynomial degree N >= 0.

    Returns
    -------
    ndarray, shape (len(x), order + 1)
        Dimensionless.
    """
    t = (2.0 * np.asarray(x, dtype=float) - x_s - x_b) / (x_b - x_s)
    return np.polynomial.legendre.legvander(t, int(order))


def collocation_stations(split, order, stations="chebyshev"):
    """The N+1 midbody collocation stations and their weights on the strips.

    Parameters
    ----------
    split : MidbodySplit
    order : int
        Polynomial degree N; needs N + 1 <= M strips.
    stations : {"chebyshev", "lobatto", "strips"}
        Chebyshev-Gauss points cos((2j+1) pi / (2N+2)) or Chebyshev-Lobatto
        points cos(j pi / N), mapped onto [x_1, x_M] (first and last strip
        centres).  A station between two strip centres collocates the linear
        interpolation in x of the two strips' equations (two rows of S and K
        per contour panel).  ``"strips"``: the Chebyshev-Gauss points moved
        to the nearest strip centre (one row each; cheaper, less accurate:
        measured 1.8 % instead of 0.6 % for the 120 x 40 x 20 m box at N = 3),
        except a point half-way between two centres (the midbody centre when
        M is even and N + 1 odd), which keeps the mean of the two.  The
        stations are symmetric fore and aft whatever the strip count.  With
        N + 1 = M the stations are the strip centres.

    Returns
    -------
    x : ndarray, shape (N+1,)
        Station abscissae, m (increasing).
    weights : ndarray, shape (N+1, M)
        Weights of the strips' rows in each station's equation (one or two
        non-zero, summing to 1).
    """
    n = int(order) + 1
    M = split.nb_strips
    if n > M:
        raise ValueError(f"order N = {order} needs N + 1 = {n} midbody strips, the mesh has "
                         f"{M}: lower the order or refine the mesh (panel_size)")
    if stations in ("chebyshev", "strips"):
        t = np.cos((2 * np.arange(n) + 1) * np.pi / (2 * n))[::-1]
    elif stations == "lobatto":
        t = -np.cos(np.arange(n) * np.pi / (n - 1)) if n > 1 else np.zeros(1)
    else:
        raise ValueError(f"stations must be 'chebyshev', 'lobatto' or 'strips', got {stations!r}")
    xc = split.x_strips
    if n == M:
        x = xc.copy()
    elif stations != "strips":
        x = 0.5 * (xc[0] + xc[-1]) + 0.5 * (xc[-1] - xc[0]) * t
    else:
        x = 0.5 * (xc[0] + xc[-1]) + 0.5 * (xc[-1] - xc[0]) * t
        x[np.abs(x - 0.5 * (xc[0] + xc[-1])) < 1e-9 * (xc[-1] - xc[0])] = 0.5 * (xc[0] + xc[-1])
        nearest = np.abs(x[:, None] - xc[None, :]).argmin(axis=1)
        gaps = np.sort(np.abs(x[:, None] - xc[None, :]), axis=1)
        tie = (gaps[:, 1] - gaps[:, 0]) < 1e-6 * (xc[-1] - xc[0])
        if len(set(nearest[~tie].tolist())) == int((~tie).sum()):
            x = np.where(tie, x, xc[nearest])
    weights = np.zeros((n, M))
    for i, xi in enumerate(x):
        if M == 1:
            weights[i, 0] = 1.0
            continue
        m = int(np.clip(np.searchsorted(xc, xi) - 1, 0, M - 2))
        theta = float(np.clip((xi - xc[m]) / (xc[m + 1] - xc[m]), 0.0, 1.0))
        weights[i, m], weights[i, m + 1] = 1.0 - theta, theta
    weights[np.abs(weights) < 1e-9] = 0.0
    weights /= weights.sum(axis=1, keepdims=True)
    return x, weights


def mirror_permutation(mesh, *, tol=1e-7):
    """Panel permutation of the mirror image in the plane y = 0, or None if the mesh has no such symmetry.

    ``None`` also when a panel is its own image (a panel straddling y = 0):
    the symmetric/antisymmetric split below needs the panels in pairs.
    """
    scale = max(1.0, float(np.ptp(mesh.vertices, axis=0).max()))
    if not is_mirror_symmetric(mesh, 1, tol * scale):      # centres, normals and areas (bem3d's check)
        return None
    c = mesh.faces_centers
    idx = cKDTree(c).query(c * np.array([1.0, -1.0, 1.0]))[1]
    if np.any(idx == np.arange(len(c))):
        return None
    return idx


class HybridSystem:
    """The hybrid 3D-strip unknowns, collocation rows and basis of one body (frequency independent).

    With a port/starboard mirror symmetry (y = 0) of the mesh, the sources
    are split into symmetric and antisymmetric parts (sigma(pi i) = +-sigma(i),
    pi the mirror permutation), and only the rows and unknowns of the half
    y < 0 are kept: two systems of half size, half the rows of S and K
    (the same device as Capytaine's ReflectionSymmetricMesh).

    Parameters
    ----------
    mesh : capytaine.Mesh
        Wetted hull, plain (not symmetric) mesh.
    split : MidbodySplit
        From :func:`seaload.hybrid.split_midbody`.
    order : int
        Polynomial degree N of the midbody expansion (paper A eq. 31).
    stations : str
        See :func:`collocation_stations`.
    symmetry : bool, default True
        Use the mirror symmetry y = 0 when the mesh has it.
    """

    def __init__(self, mesh, split, order, stations="chebyshev", symmetry=True):
        order = _check_order(order)
        self.mesh, self.split, self.order = mesh, split, order
        self.x_stations, weights = collocation_stations(split, order, stations)
        self.evaluated = np.flatnonzero(np.any(weights != 0.0, axis=0))           # strips whose rows are built
        self.weights = weights[:, self.evaluated]                                # (N+1, n_e)
        self.chi = legendre_basis(split.x_strips, split.x_s, split.x_b, order)  # (M, N+1)
        chi_st = legendre_basis(self.x_stations, split.x_s, split.x_b, order)    # (N+1, N+1)
        # Lagrange interpolation from the stations to every strip centre (eq. 30 for phi).
        self.interp = np.linalg.solve(chi_st.T, self.chi.T).T                    # (M, N+1)
        self.mirror = mirror_permutation(mesh) if symmetry else None
        if self.mirror is not None:
            half = mesh.faces_centers[:, 1] < 0.0
            self.parities = (1.0, -1.0)
        else:
            half = np.ones(mesh.nb_faces, dtype=bool)
            self.mirror = np.arange(mesh.nb_faces)
            self.parities = (0.0,)
        self.end = split.end[half[split.end]]
        self.strips = split.strips[:, half[split.strips[0]]]                     # (M, Q_half)
        if not np.all(half[self.strips]):
            raise ValueError("the midbody contour is not the same on every strip")
        self.rows = np.concatenate([self.end, self.strips[self.evaluated].ravel()])
        # A light collocation "mesh": Delhommeau.evaluate only reads the
        # centres, the normals and the count of the receiving mesh (building
        # a capytaine.Mesh would recompute the geometry of every panel).
        self.row_mesh = SimpleNamespace(faces_centers=mesh.faces_centers[self.rows],
                                        faces_normals=mesh.faces_normals[self.rows], nb_faces=int(self.rows.size))

    @property
    def nb_unknowns(self):
        """E + (N+1) Q, all parities together."""
        return int(self.split.nb_end_panels + (self.order + 1) * self.split.nb_contour_panels)

    @property
    def nb_rows(self):
        """Rows of S and K evaluated (against all P panels)."""
        return int(self.rows.size)

    def matrices(self, green_function, wavenumber, water_depth):
        """Square matrices (A, B) of the hybrid equations, one pair per parity.

        ``A u = v`` is the indirect equation collocated on the end panels and
        at the midbody stations (of the half y < 0 with the symmetry), with
        the midbody expansion substituted; ``phi = B u`` the potential there.
        Columns: the end panels, then (n, q) n-major.  Rows: the end panels,
        then (station, q).
        """
        S, K = green_function.evaluate(self.row_mesh, self.mesh, free_surface=0.0, water_depth=water_depth,
                                       wavenumber=wavenumber, adjoint_double_layer=True,
                                       diagonal_term_in_double_layer=False)
        K[np.arange(self.rows.size), self.rows] += DIAGONAL_TERM
        return [(self.combine_rows(self._reduce(K, s)), self.combine_rows(self._reduce(S, s))) for s in self.parities]

    def _reduce(self, M, parity):
        """Right-multiply the (R x P) panel matrix by sigma = T u (with sigma(pi j) = parity sigma(j))."""
        def cols(idx):
            return M[:, idx] + parity * M[:, self.mirror[idx]] if parity else M[:, idx]
        mid = np.einsum("rmq,mn->rnq", cols(self.strips), self.chi).reshape(M.shape[0], -1)
        return np.hstack([cols(self.end), mid])

    def combine_rows(self, rows):
        """Rows at the evaluated strips -> rows at the stations (end rows unchanged)."""
        E, Q = self.end.size, self.strips.shape[1]
        rows = np.asarray(rows)
        mid = rows[E:].reshape((self.evaluated.size, Q) + rows.shape[1:])
        mid = np.tensordot(self.weights, mid, axes=(1, 0)).reshape(((self.order + 1) * Q,) + rows.shape[1:])
        return np.concatenate([rows[:E], mid])

    def solve(self, matrices, boundary_conditions):
        """Potential on every hull panel for the normal velocities ``boundary_conditions`` (P, nprob)."""
        v = np.asarray(boundary_conditions)
        phi = np.zeros(v.shape, dtype=complex)
        E, Q = self.end.size, self.strips.shape[1]
        for (A, B), s in zip(matrices, self.parities):
            rhs = 0.5 * (v[self.rows] + s * v[self.mirror[self.rows]]) if s else v[self.rows]
            u = scipy.linalg.lu_solve(scipy.linalg.lu_factor(A, check_finite=False), self.combine_rows(rhs),
                                      check_finite=False)
            phi_rows = B @ u
            part = np.zeros(v.shape, dtype=complex)
            part[self.end] = phi_rows[:E]
            at_stations = phi_rows[E:].reshape((self.order + 1, Q) + v.shape[1:])
            part[self.strips] = np.tensordot(self.interp, at_stations, axes=(1, 0))
            if s:
                half = np.concatenate([self.end, self.strips.ravel()])
                part[self.mirror[half]] = s * part[half]
            phi += part
        return phi


def haskind_diffraction_force(phi_radiation, v_diffraction, areas, rho):
    """Diffraction force from the radiation potentials by the Haskind relation, N (N m) per m.

    With Capytaine's conventions (radiation potential phi_j of a unit
    displacement, d phi_j/dn = -i omega n_j; diffraction boundary condition
    v_D = d phi_D/dn = -d phi_I/dn; force -∬ i omega rho phi n_j dS), Green's
    second identity for phi_D and phi_j gives

        F_D,j = -rho ∬ phi_j d phi_I/dn dS = rho ∬ phi_j v_D dS.

    Parameters
    ----------
    phi_radiation : ndarray, shape (P, ndof)
        Radiation potentials on the hull panels, m^2/s per m (rad) of motion.
    v_diffraction : ndarray, shape (P, ndir)
        Diffraction boundary condition on the panels, m/s per m of wave amplitude.
    areas : ndarray, shape (P,)
        Panel areas, m^2.
    rho : float
        kg/m^3.

    Returns
    -------
    ndarray, shape (ndof, ndir)
        Diffraction force per unit wave amplitude.
    """
    return rho * np.einsum("pj,pb,p->jb", phi_radiation, v_diffraction, areas)


def _check_order(order):
    if isinstance(order, (bool, np.bool_)) or not float(order).is_integer() or int(order) < 0:
        raise ValueError(f"order must be an integer >= 0 (polynomial degree N), got {order!r}")
    return int(order)


def _plain_body(body):
    """The body with a plain (merged) hull mesh and no lid."""
    if body.lid_mesh is not None:
        raise ValueError("the hybrid 3D-strip method has no irregular-frequency lid: build the body "
                         "with lid=False (and compare with a full 3D solve without lid)")
    if type(body.mesh) is cpt.Mesh:
        return body
    return cpt.FloatingBody(mesh=body.mesh.merged(), dofs=body.dofs, mass=body.mass,
                            center_of_mass=body.center_of_mass, name=body.name)


def hybrid_solve(body, omega, wave_direction=0.0, *, x_ends, order=2, water_depth=np.inf,
                 rho=DEFAULTS["rho"], g=DEFAULTS["g"], stations="chebyshev", symmetry=True, parameters=None):
    """Radiation and diffraction by the hybrid 3D-strip method (paper A §5, eqs. 29-33), any body.

    Parameters
    ----------
    body : capytaine.FloatingBody
        Hull without lid; between ``x_ends`` it must be a structured prism
        (see :func:`seaload.hybrid.split_midbody`); the end regions may have
        any shape.
    omega : float or array_like
        Angular frequencies, rad/s.
    wave_direction : float or array_like, default 0
        Directions of propagation, rad.
    x_ends : (float, float)
        (x_s, x_b), the ends of the parallel midbody, m (panel edges).
    order : int, default 2
        Polynomial degree N in x on the midbody (paper A eq. 31: N = 2 at low
        frequency, N = 3 at higher ones).
    water_depth : float, default ``np.inf``
        m.
    rho : float, default 1000
        kg/m^3.
    g : float, default 9.81
        m/s^2.
    stations : {"chebyshev", "lobatto", "strips"}, default "chebyshev"
        Collocation stations on the midbody (:func:`collocation_stations`).
    symmetry : bool, default True
        Use the port/starboard mirror symmetry of the mesh, if any
        (:class:`HybridSystem`); the result is the same to round-off.
    parameters : dict, optional
        Extra provenance merged into ``attrs["parameters"]``.

    Returns
    -------
    xarray.Dataset
        Capytaine's dataset layout (as :func:`seaload.bem3d.solve_body`):
        ``added_mass``, ``radiation_damping``, ``Froude_Krylov_force``,
        ``diffraction_force``, ``excitation_force`` (direct) and
        ``excitation_force_haskind`` (Froude-Krylov + Haskind diffraction
        force from the hybrid radiation potentials); attrs ``nb_unknowns``
        (E + (N+1) Q), ``nb_unknowns_full_3d`` (P), ``nb_end_panels``,
        ``nb_midbody_strips``, ``nb_contour_panels``, ``order``, ``x_s``,
        ``x_b``, ``mirror_symmetry``, ``nb_rows_per_parity``.  No timings
        (datasets carry no wall clock; see ``benchmarks/hybrid.py``).

    Raises
    ------
    ValueError
        Bad frequencies, directions, depth, rho, g (as ``solve_body``); a lid;
        a midbody that is not a structured prism; N + 1 > M strips.
    """
    order = _check_order(order)
    body = _plain_body(body)
    omega, beta, water_depth = check_solve_inputs(body, omega, wave_direction, water_depth, rho, g)
    try:
        x_s, x_b = (float(v) for v in x_ends)
    except (TypeError, ValueError):
        raise ValueError(f"x_ends must be a pair (x_s, x_b) in m, got {x_ends!r}") from None
    split = split_midbody(body.mesh, x_s, x_b)
    system = HybridSystem(body.mesh, split, order, stations, symmetry=bool(symmetry))
    gf = make_solver("indirect").engine.green_function
    env = dict(water_depth=water_depth, rho=float(rho), g=float(g))
    results, haskind = [], []
    t_build = t_solve = 0.0
    for w in omega:
        problems = [cpt.RadiationProblem(body=body, omega=float(w), radiating_dof=dof, **env) for dof in body.dofs]
        problems += [cpt.DiffractionProblem(body=body, omega=float(w), wave_direction=float(b), **env) for b in beta]
        t0 = time.perf_counter()
        matrices = system.matrices(gf, problems[0].wavenumber, water_depth)
        t1 = time.perf_counter()
        phi = system.solve(matrices, np.stack([p.boundary_condition for p in problems], axis=1))
        t_solve += time.perf_counter() - t1
        t_build += t1 - t0
        for j, pb in enumerate(problems):
            pressure = 1j * pb.omega * pb.rho * phi[:, j]
            results.append(pb.make_results_container(body.integrate_pressure(pressure)))
        nrad = len(body.dofs)
        haskind.append(haskind_diffraction_force(phi[:, :nrad], np.stack(
            [p.boundary_condition for p in problems[nrad:]], axis=1), body.mesh.faces_areas, float(rho)))
    LOG.info("hybrid 3D-strip N=%d: %d unknowns (full 3D %d), build %.3g s, solve %.3g s for %d frequencies",
             order, system.nb_unknowns, split.nb_panels, t_build, t_solve, len(omega))
    ds = cpt.assemble_dataset(results, hydrostatics=False)
    hk = xr.DataArray(np.array(haskind), dims=("omega", "influenced_dof", "wave_direction"),
                      coords={"omega": ds.omega, "influenced_dof": list(body.dofs),
                              "wave_direction": ds.wave_direction})
    ds["excitation_force_haskind"] = ds["Froude_Krylov_force"] + hk.transpose(*ds["Froude_Krylov_force"].dims)
    from .. import __version__
    from ..io import finalize_dataset
    ds.attrs = plain_attrs(ds.attrs)
    ds.attrs.update(
        seaload_version=__version__, capytaine_version=cpt.__version__, body_name=str(body.name),
        nb_unknowns=system.nb_unknowns, nb_unknowns_full_3d=int(split.nb_panels),
        nb_end_panels=split.nb_end_panels, nb_midbody_strips=split.nb_strips,
        nb_contour_panels=split.nb_contour_panels, order=order, x_s=split.x_s, x_b=split.x_b,
        collocation_stations=str(stations), mirror_symmetry=int(len(system.parities) == 2),
        nb_rows_per_parity=system.nb_rows, water_depth=water_depth, rho=float(rho), g=float(g))
    provenance = {"solver": "seaload.hybrid.hybrid_solve", "order": order, "x_ends": [split.x_s, split.x_b],
                  "stations": str(stations), "symmetry": bool(symmetry), "body_name": str(body.name),
                  "nb_hull_panels": int(split.nb_panels), "water_depth": water_depth, "rho": float(rho),
                  "g": float(g)}
    if parameters:
        provenance.update(parameters)
    ds = finalize_dataset(ds, parameters=provenance, method="hybrid_3d_strip")
    ds.attrs = plain_attrs(ds.attrs)
    return ds
