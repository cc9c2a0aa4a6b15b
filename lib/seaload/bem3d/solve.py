"""Deterministic Capytaine solves: radiation and diffraction of a body at given frequencies.

:func:`solve_body` wraps ``capytaine.BEMSolver`` and returns Capytaine's
assembled dataset (``added_mass``, ``radiation_damping``,
``Froude_Krylov_force``, ``diffraction_force``, ``excitation_force``; the
hydrostatics when the body has a centre of mass), made reproducible:

* wall-clock attributes (``creation_of_dataset``, ``start_of_computation``)
  are dropped;
* finite-depth solves use :class:`seaload.bem3d.green.FiniteDepthGreenFunction`
  (exact Rankine panels plus the FinGreen3D wave part of Liu et al. 2018,
  with Capytaine 3.0's swapped vertical arguments put right), valid and
  deterministic from k d = 0.01 up; deep-water solves use Capytaine's
  Delhommeau Green function, whose settings are fixed here
  (``finite_depth_prony_decomposition_method="fortran"`` would be Nemoh's
  deterministic fit; Capytaine's default ``"python"`` fit randomises its
  sampling interval);
* a fresh Green function per call, so no state is shared between calls;
* the matrix engine is :class:`seaload.bem3d.engine.ReflectionEngine`: Capytaine's, but mirror-symmetric
  meshes (every builder of :mod:`seaload.bem3d.bodies` detects its planes) are stored and factorised in a half
  or a quarter of the plain memory, and each frequency's matrices are freed before the next (Capytaine 3.0
  kept them all: 12-15 GB on paper A's thin barges); :func:`check_memory` refuses, before building them,
  matrices above ``$SEALOAD_MAX_MATRIX_GIB``;
* attributes: seaload and Capytaine versions, panel counts and the
  parameters (strings and numbers only).

Resolution rule: a warning (:class:`ResolutionWarning`) is issued when the
shortest wavelength is below ``MIN_PANELS_PER_WAVELENGTH`` = 5 times the
largest panel edge of the hull or lid (Capytaine's own check is
wavelength < 8 panel radii, i.e. about 5.7 square-panel edges).
"""

import contextlib
import logging
import warnings
from importlib import import_module

import numpy as np
import capytaine as cpt

from ..constants import DEFAULTS
from ..waves import angular_frequency, check_omega, check_water_depth, check_wave_direction, wavenumber
from .meshes import max_edge_length
from .bodies import ResolutionWarning, check_body, max_panel_size
from .engine import ReflectionEngine
from .green import KD_SWITCH, FiniteDepthGreenFunction, MIN_KD_FINITE_DEPTH

LOG = logging.getLogger(__name__)

__all__ = ["solve_body", "make_solver", "DEFAULT_METHOD", "ResolutionWarning", "MIN_PANELS_PER_WAVELENGTH", "WALL_CLOCK_ATTRS"]

#: Shortest wavelength accepted without warning, in largest panel edges.
MIN_PANELS_PER_WAVELENGTH = 5.0

#: Capytaine attrs that depend on the wall clock (dropped).
WALL_CLOCK_ATTRS = ("creation_of_dataset", "start_of_computation", "end_of_computation")

#: Delhommeau settings used by every solve of the workbook (deep water, and the Rankine part in finite depth).
GREEN_FUNCTION_SETTINGS = {"finite_depth_prony_decomposition_method": "fortran"}


#: The workbook's boundary integral equation.  Capytaine's direct (potential) BIE converges at second order
#: in the panel size, the indirect (source) one at first order: hemisphere at 1296 panels, direct within 0.4 %
#: of Hulme (1982), indirect 1-3.7 % off (tests/test_bem3d_hemisphere.py); truncated cylinder at 0.05 m panels,
#: direct within 0.15 % of the eigenfunction solution, indirect 0.6-1.2 %.  Same cost per frequency (the same
#: two matrices are built; measured 1.19 / 1.23 s deep, 2.26 / 2.50 s at d = 3 m, 784-panel hemisphere, 6
#: frequencies).  The indirect method stays where source strengths are needed (seaload.hybrid, the near-field
#: drift velocities); those callers ask for it by name.
DEFAULT_METHOD = "direct"


#: Under-keel clearance, as a fraction of the depth, from which finite-depth solves at k d >= KD_SWITCH are
#: handed to Capytaine's Delhommeau.  Nearer the sea floor Delhommeau is the less accurate of the two (truncated
#: cylinder a = T, 0.07 m panels, k d = 2-3: heave damping / force 2.1 / 1.6 % of their maxima off at d/T = 1.2,
#: against 0.3 / 0.5 % by the FinGreen3D route; 0.4 / 0.1 % at d/T = 2), so such bodies keep the FinGreen3D
#: route at every k d.
MIN_CLEARANCE_FOR_DELHOMMEAU = 0.5


def make_green_function(body=None, water_depth=np.inf):
    """The workbook's Green function: Delhommeau in deep water, :class:`FiniteDepthGreenFunction` in finite depth.

    Parameters
    ----------
    body : capytaine.FloatingBody, optional
        With ``water_depth``: a hull closer to the sea floor than :data:`MIN_CLEARANCE_FOR_DELHOMMEAU` d keeps
        the FinGreen3D route at every k d (``kd_switch = inf``).
    water_depth : float, default inf
        m.
    """
    kd_switch = KD_SWITCH
    if body is not None and np.isfinite(water_depth):
        clearance = float(water_depth) - _draft(body)
        if clearance < MIN_CLEARANCE_FOR_DELHOMMEAU * float(water_depth) * (1.0 - 1e-9):
            kd_switch = np.inf
    return FiniteDepthGreenFunction(kd_switch=kd_switch, **GREEN_FUNCTION_SETTINGS)


def make_solver(method=DEFAULT_METHOD, *, body=None, water_depth=np.inf):
    """A fresh ``capytaine.BEMSolver`` with the workbook's deterministic Green function.

    Parameters
    ----------
    method : {"direct", "indirect"}, default :data:`DEFAULT_METHOD` ("direct")
        Capytaine's boundary integral equation: potential (Green's identity,
        as WAMIT; the workbook's default, see :data:`DEFAULT_METHOD`) or
        source distribution (Nemoh's; needed where source strengths are used:
        the hybrid 3D-strip method and the near-field drift velocities).
    body, water_depth : optional
        The body to be solved and the depth (m), for :func:`make_green_function`'s choice near the sea floor.

    Returns
    -------
    capytaine.BEMSolver
        With :func:`make_green_function`'s Green function and the
        :class:`seaload.bem3d.engine.ReflectionEngine` (mirror-symmetric
        meshes in a half or a quarter of the dense-matrix memory, matrices of
        one frequency freed before the next).
    """
    if method not in ("direct", "indirect"):
        raise ValueError(f"method must be 'direct' or 'indirect', got {method!r}")
    return cpt.BEMSolver(engine=ReflectionEngine(green_function=make_green_function(body, water_depth)),
                         method=method)


#: Smallest k d solved in finite depth: the validated range of the finite-depth Green function
#: (:data:`seaload.bem3d.green.MIN_KD_FINITE_DEPTH`; tests/test_bem3d_green.py).  Capytaine 3.0's own
#: Delhommeau finite-depth Green function, used before, was erratic below k d ~ 0.13.
MIN_KD = MIN_KD_FINITE_DEPTH


def check_kd(omega, water_depth, g=DEFAULTS["g"]):
    """Raise ValueError if some frequency has k d < :data:`MIN_KD` in finite depth."""
    if not np.isfinite(water_depth):
        return
    kd = wavenumber(np.asarray(omega, float), water_depth, g=g) * water_depth
    if np.any(kd < MIN_KD):
        low = float(np.asarray(omega)[kd < MIN_KD].max())
        raise ValueError(f"k d = {float(kd.min()):.3g} < {MIN_KD} at omega <= {low:.4g} rad/s in d = {water_depth:g} m: "
                         "below the validated range of the finite-depth Green function (seaload.bem3d.green); "
                         "raise the lowest frequency (the long-wave limits of seaload.bem3d.limits hold there)")


@contextlib.contextmanager
def quiet_loggers(*names):
    """Raise the given loggers to ERROR for the duration (expected warnings, restored after).

    ``solve_body`` and ``solve_pressures`` use it on Capytaine's logger: its mesh-resolution message
    duplicates :class:`ResolutionWarning` and carries a wall-clock time stamp, which would make stored
    notebook outputs differ from run to run.
    """
    loggers = [logging.getLogger(n) for n in names]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.ERROR)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels):
            lg.setLevel(level)


def _draft(body):
    return -float(body.mesh.merged().vertices[:, 2].min())


def check_solve_inputs(body, omega, wave_direction, water_depth, rho, g):
    omega = np.atleast_1d(check_omega(omega))
    if omega.ndim != 1 or omega.size == 0:
        raise ValueError(f"omega must be a scalar or a non-empty 1-D array (rad/s), got {omega!r}")
    beta = check_wave_direction(wave_direction)
    water_depth = float(check_water_depth(water_depth))
    for name, v in (("rho", rho), ("g", g)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    if not isinstance(body, cpt.FloatingBody):
        raise ValueError(f"expected a capytaine.FloatingBody, got {type(body).__name__}")
    check_kd(omega, water_depth, g)
    draft = _draft(body)
    if water_depth <= draft:
        raise ValueError(f"water_depth = {water_depth:g} m is not deeper than the body (draft {draft:g} m): "
                         "the body would touch or cross the sea floor")
    check_body(body, water_depth)
    check_memory(body)
    return omega, beta, water_depth


#: Largest hull panel edge accepted without warning, in under-keel clearances (d - T): the flow through the
#: gap under the hull needs panels no larger than the gap (the finite-depth tests use half of it at d/T = 1.2).
MAX_PANEL_OVER_CLEARANCE = 1.0


#: Environment variable: the largest dense influence-matrix memory a solve may build, GiB.
MAX_MEMORY_ENV = "SEALOAD_MAX_MATRIX_GIB"

#: Complex matrices of n x n held at once per frequency: S and D (or K), and the LU factors of D (K).
MATRICES_HELD = 3


def symmetry_factor(mesh):
    """Fraction of the plain dense-matrix memory that a (possibly symmetric) Capytaine mesh needs.

    One mirror plane (``ReflectionSymmetricMesh``): 1/2, two nested planes: 1/4 -- S, D and the LU factors
    of :class:`seaload.bem3d.engine.ReflectionEngine` are 2 or 4 blocks of (n/2)^2 or (n/4)^2 entries.  A
    rotation symmetry of order N (``RotationSymmetricMesh``, Capytaine's own FFT block diagonalisation, which
    keeps the N transformed blocks beside their LU copies): 4/3 / N, Capytaine's own estimate
    (``DefaultMatrixEngine.compute_ram_estimation``; tracemalloc peak of one frequency / estimate: 1.09 on the
    2176-panel truncated cylinder, N = 64).  Plain mesh: 1 (measured 1.00-1.01).  Measured for two planes with
    the lid: 1.13 (tests/test_bem3d_engine.py).
    """
    from capytaine.meshes.symmetric_meshes import ReflectionSymmetricMesh, RotationSymmetricMesh

    if isinstance(mesh, ReflectionSymmetricMesh):
        nested = isinstance(mesh.half, ReflectionSymmetricMesh)
        return 0.25 if nested else 0.5
    if isinstance(mesh, RotationSymmetricMesh):
        return 4.0 / 3.0 / mesh.n
    return 1.0


def matrix_memory(body):
    """Estimated bytes of the dense matrices of one frequency of ``body`` (hull and lid panels).

    :data:`MATRICES_HELD` complex128 n x n matrices (n hull + lid panels) times :func:`symmetry_factor`.
    """
    mesh = body.mesh_including_lid
    n = int(mesh.nb_faces)
    return MATRICES_HELD * 16 * n * n * symmetry_factor(mesh)


def memory_limit():
    """Bytes a solve may use for its matrices: ``$SEALOAD_MAX_MATRIX_GIB``, default 75 % of the physical memory."""
    import os

    env = os.environ.get(MAX_MEMORY_ENV)
    if env:
        try:
            gib = float(env)
        except ValueError:
            raise ValueError(f"{MAX_MEMORY_ENV} must be a number of GiB, got {env!r}") from None
        if not gib > 0:
            raise ValueError(f"{MAX_MEMORY_ENV} must be > 0 GiB, got {env!r}")
        return gib * 2**30
    return 0.75 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_memory(body):
    """Raise MemoryError before building matrices that would not fit (:func:`matrix_memory` > :func:`memory_limit`)."""
    need, limit = matrix_memory(body), memory_limit()
    if need > limit:
        n = int(body.mesh_including_lid.nb_faces)
        raise MemoryError(f"{body.name}: {n} panels need about {need / 2**30:.1f} GiB of dense matrices per "
                          f"frequency, above the limit of {limit / 2**30:.1f} GiB ({MAX_MEMORY_ENV}, default 75 % of "
                          "the memory); use larger panels (memory grows as the panel count squared), the builder's "
                          "mirror symmetries, or raise the limit")


def warn_resolution(body, omega, water_depth, g):
    """Warn (:class:`ResolutionWarning`, once, not also as a log record) when the mesh is too coarse.

    Too coarse for omega: shortest wavelength below :data:`MIN_PANELS_PER_WAVELENGTH` largest panel edges.
    Too coarse for the gap: in finite depth, largest hull panel edge above :data:`MAX_PANEL_OVER_CLEARANCE`
    times the under-keel clearance d - T.
    """
    h = max_panel_size(body)
    if np.isfinite(water_depth):
        clearance = water_depth - _draft(body)
        h_hull = float(max_edge_length(body.mesh.merged()))
        if h_hull > MAX_PANEL_OVER_CLEARANCE * clearance:
            warnings.warn(f"largest hull panel edge {h_hull:.4g} m of {body.name} exceeds "
                          f"{MAX_PANEL_OVER_CLEARANCE:g} x the under-keel clearance {clearance:.4g} m: the gap flow is "
                          f"under-resolved; use panels <= {MAX_PANEL_OVER_CLEARANCE * clearance:.4g} m",
                          ResolutionWarning, stacklevel=3)
    lam_min = 2 * np.pi / float(wavenumber(float(omega.max()), water_depth, g=g))
    if lam_min < MIN_PANELS_PER_WAVELENGTH * h:
        omega_lim = float(angular_frequency(2 * np.pi / (MIN_PANELS_PER_WAVELENGTH * h), water_depth, g))
        msg = (f"shortest wavelength {lam_min:.4g} m (omega = {omega.max():.4g} rad/s) is below "
               f"{MIN_PANELS_PER_WAVELENGTH:g} x the largest panel edge {h:.4g} m of {body.name}; "
               f"results are unreliable above omega = {omega_lim:.4g} rad/s: refine the mesh "
               f"(panel_size <= wavelength / {MIN_PANELS_PER_WAVELENGTH:g})")
        warnings.warn(msg, ResolutionWarning, stacklevel=3)


def plain_attrs(attrs):
    """Keep attrs netCDF can store: str, int, float (bool -> int); drop None and wall-clock ones."""
    out = {}
    for key, value in attrs.items():
        if key in WALL_CLOCK_ATTRS or value is None:
            continue
        if isinstance(value, (bool, np.bool_)):
            out[key] = int(value)
        elif isinstance(value, (np.integer, int)):
            out[key] = int(value)
        elif isinstance(value, (np.floating, float)):
            out[key] = float(value)
        else:
            out[key] = str(value)
    return out


def _finalize(ds, parameters):
    """Call the lead's ``seaload.io.finalize_dataset`` when it exists."""
    try:
        io = import_module("seaload.io")
    except ImportError:
        return ds
    finalize = getattr(io, "finalize_dataset", None)
    if finalize is None:
        return ds
    return finalize(ds, parameters=parameters, method=f"capytaine_{parameters['method']}")


def solve_body(body, omega, wave_direction=0.0, *, water_depth=np.inf, rho=DEFAULTS["rho"], g=DEFAULTS["g"],
               n_jobs=1, n_threads=1, method=DEFAULT_METHOD, parameters=None, return_results=False):
    """Solve radiation (every dof) and diffraction (every direction) problems of ``body``.

    Parameters
    ----------
    body : capytaine.FloatingBody
        E.g. from :func:`seaload.bem3d.box_barge`.
    omega : float or array_like
        Angular frequencies, rad/s, > 0.
    wave_direction : float or array_like, default 0
        Directions of propagation of the incident waves, rad (|beta| <= 2 pi).
    water_depth : float, default ``np.inf``
        m; must exceed the draft.
    rho : float, default 1000
        Water density, kg/m^3.
    g : float, default 9.81
        m/s^2.
    n_jobs : int, default 1
        Capytaine's joblib processes.
    n_threads : int or None, default 1
        BLAS/OpenMP threads per process (threadpoolctl); None: no limit.
    method : {"direct", "indirect"}, default :data:`DEFAULT_METHOD` ("direct")
        Capytaine's boundary integral equation.  On the hemisphere the
        direct method converges at second order in the panel size and the
        indirect (source) method at first order (tests/test_bem3d_hemisphere.py).
    parameters : dict, optional
        Extra inputs to record (e.g. the builder's arguments); merged into
        the provenance passed to ``seaload.io.finalize_dataset``.
    return_results : bool, default False
        Also return Capytaine's result objects (with potentials and sources).

    Returns
    -------
    xarray.Dataset
        Capytaine's ``assemble_dataset`` output (coordinates ``omega``,
        ``radiating_dof``, ``influenced_dof``, ``wave_direction``, ...), added
        mass in kg (kg m, kg m^2), damping in kg/s, forces in N (N m) per
        metre of wave amplitude.  If ``return_results``: ``(dataset, results)``.

    Raises
    ------
    ValueError
        omega <= 0, |wave_direction| > 2 pi (degrees by mistake), water depth
        not deeper than the draft, rho or g not positive.

    Warns
    -----
    ResolutionWarning
        Shortest wavelength below 5 largest panel edges.

    References
    ----------
    Ancellin, M. & Dias, F. (2019) Capytaine: a Python-based linear potential
    flow solver. J. Open Source Softw. 4(36), 1341.
    """
    omega, beta, water_depth = check_solve_inputs(body, omega, wave_direction, water_depth, rho, g)
    warn_resolution(body, omega, water_depth, g)
    solver = make_solver(method, body=body, water_depth=water_depth)
    env = dict(water_depth=water_depth, rho=float(rho), g=float(g))
    problems = [cpt.RadiationProblem(body=body, omega=float(w), radiating_dof=dof, **env)
                for w in omega for dof in body.dofs]
    problems += [cpt.DiffractionProblem(body=body, omega=float(w), wave_direction=float(b), **env)
                 for w in omega for b in beta]
    LOG.info("solving %d problems for %s (%d hull + %d lid panels)", len(problems), body.name,
             body.mesh.nb_faces, 0 if body.lid_mesh is None else body.lid_mesh.nb_faces)
    with quiet_loggers("capytaine"):  # its resolution message: ResolutionWarning above, without a time stamp
        results = solver.solve_all(problems, n_jobs=n_jobs, n_threads=n_threads, progress_bar=False,
                                   keep_details=return_results)
    failed = [r for r in results if isinstance(r, (cpt.bem.problems_and_results.FailedRadiationResult,
                                                   cpt.bem.problems_and_results.FailedDiffractionResult))]
    if failed:
        raise RuntimeError(f"{len(failed)} Capytaine problem(s) failed, first: {failed[0].exception!r}")
    ds = cpt.assemble_dataset(results, hydrostatics=body.center_of_mass is not None)
    attrs = plain_attrs({**ds.attrs, **solver.exportable_settings})
    attrs["capytaine_method"] = attrs.pop("method")
    from .. import __version__
    nb_lid = 0 if body.lid_mesh is None else int(body.lid_mesh.nb_faces)
    attrs.update(
        seaload_version=__version__,
        capytaine_version=cpt.__version__,
        body_name=str(body.name),
        nb_hull_panels=int(body.mesh.nb_faces),
        nb_lid_panels=nb_lid,
        max_panel_size=float(max_panel_size(body)),
        mesh_symmetry=type(body.mesh).__name__,
        water_depth=water_depth,
        rho=float(rho),
        g=float(g),
    )
    ds.attrs = attrs
    provenance = {"solver": "seaload.bem3d.solve_body", "method": method, "body_name": str(body.name),
                  "nb_hull_panels": int(body.mesh.nb_faces), "nb_lid_panels": nb_lid,
                  "water_depth": water_depth, "rho": float(rho), "g": float(g),
                  "green_function": str(solver.engine.green_function)}
    if parameters:
        provenance.update(parameters)
    ds = _finalize(ds, provenance)
    ds.attrs = plain_attrs(ds.attrs)
    return (ds, results) if return_results else ds
