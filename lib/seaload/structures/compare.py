"""One structure, three methods: strip theory, Morison and 3D sink-source side by side (paper B; paper C).

Mathisen & Carlsen (1982) compare the three methods on the MSV, Simon Stevin
and SWATH "with the same mass model and hydrostatics" (B §3): only the
hydrodynamic coefficients and exciting forces differ.  This module does the
same for any :class:`~seaload.structures.Structure`:

* :func:`motions` -- added mass, damping, Froude-Krylov, diffraction and
  excitation forces and RAOs of each method on one ``method`` dimension;
* :func:`centreline_loads` -- paper C's centreline loads F1..F6 (cut y = 0,
  ``load`` = Fx..Mz, the load on the half ``side`` exerted by the other half)
  at the structure's :meth:`~seaload.structures.Structure.load_moment_point`;
* :func:`split_force_eq11` -- paper B's simplified Morison split force (eq. 11)
  of the structure's two pontoons (hulls).

Methods
-------
``"3d"``
    Capytaine on :meth:`Structure.body` (lid on), per-panel pressures
    (:func:`seaload.loads.solve_pressures`, cached with :func:`seaload.io.cached`);
    loads by pressure integration over one half (:mod:`seaload.loads.sectional3d`).
``"strip"``
    Zero-speed strip theory of :meth:`Structure.strip_hull` (pontoons or hulls)
    **plus the Morison model of the columns and bracings**, as paper B's
    programme does (B §3.1); the SWATH strip hull already contains its struts
    (hull + strut sections), so nothing is added there.  Loads:
    :func:`seaload.loads.strip.centreline_loads` for the pontoons plus
    :func:`seaload.morison.sectional_loads` for the columns/bracings on that
    half (the columns' part carries no mass: the whole mass of the half,
    :meth:`Structure.mass_distribution`, is counted once, in the strip part).
    The diffraction force of each pontoon is shared as ``diffraction``:
    ``"exact"`` (each hull's own Haskind force = paper C's opposed motion),
    ``"integrand"`` (paper B assumption (b), "with odd diffraction force"),
    ``"even"`` (assumption (a), "without odd diffraction force"); the loads'
    ``method`` labels are ``"strip_exact"``, ``"strip_integrand"``, ``"strip_even"``.
``"morison"``
    :func:`seaload.morison.morison_model` of :meth:`Structure.morison_elements`
    (inertia only; with ``wave_height`` the drag is linearised on the relative
    velocity, :func:`seaload.morison.iterate_drag_linearisation`, one
    iteration per wave direction).

Common to every method: the inertia matrix of
:meth:`Structure.mass_distribution` (identical to :meth:`Structure.mass_model`)
and the closed-form :meth:`Structure.hydrostatic_stiffness`, both about the
rotation centre (0, 0, 0) (waterplane centre).  No viscous or mooring
damping is added (paper B neither, apart from Morison drag).

Conventions: Capytaine's axes, dofs and ``wave_direction`` (convert the papers'
headings with :func:`seaload.structures.heading_to_wave_direction`),
e^{-i omega t}, per unit wave amplitude.

Selecting a method: ``ds.sel({"method": "3d"})`` or ``ds.isel(method=i)`` --
NOT ``ds.sel(method="3d")``, where xarray takes ``method`` as its own keyword
(the fill method) and silently returns every method.

Example::

    from seaload.structures import compare, structure, heading_to_wave_direction
    s = structure("gva4000_operational")
    beta = heading_to_wave_direction([90.0], "C")
    mot = compare.motions(s, omega, beta, methods=("strip", "3d"))
    ld = compare.centreline_loads(s, omega, beta, methods=("strip", "3d"),
                                  diffraction=("exact", "even"), motions_ds=mot)
    f2 = ld.internal_load.sel({"method": "strip_exact", "load": "Fy"})

Paper B's figures and table are drawn by :mod:`seaload.papers.b.semisub` from :func:`motions` and
:func:`centreline_loads`; :func:`peak_wavelength_ratio` reads the wavelength of a response peak.

Notes
-----
The 3D loads integrate the hydrostatic pressure over the panels, so the two
halves balance exactly only with the panel-exact stiffness; with the common
closed-form stiffness they balance up to (C_panels - C_closed) xi (a few
per mille for round columns meshed as polygons; see the tests).
"""

import logging

import numpy as np
import xarray as xr

from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..io import cached, finalize_dataset
from ..loads import Cut
from ..loads import internal_loads as _internal_loads_3d
from ..loads import solve_pressures, split_mesh
from ..loads import strip as strip_loads
from ..morison import iterate_drag_linearisation, morison_model, sectional_loads, split_force_simplified
from ..motions import MassDistribution, PointMass, rao as solve_rao
from ..peaks import log_peak
from ..strip import strip_theory
from .models import Swath

LOG = logging.getLogger(__name__)

__all__ = ["METHODS", "LOAD_METHODS", "motions", "centreline_loads", "pressures_3d", "split_force_eq11",
           "strip_morison_elements", "load_method_label", "peak_wavelength_ratio"]

#: Methods of :func:`motions` (and, with the strip diffraction splits, of :func:`centreline_loads`).
METHODS = ("strip", "morison", "3d")
#: Labels of the ``method`` dimension of :func:`centreline_loads` (all options).
LOAD_METHODS = ("strip_exact", "strip_integrand", "strip_even", "morison", "3d")
_COEFFS = ("added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force", "excitation_force")
_CENTRE = (0.0, 0.0, 0.0)
_CUT = Cut("y", 0.0)


def load_method_label(method, diffraction="exact"):
    """Label of a method in :func:`centreline_loads`' ``method`` dimension ("strip" -> "strip_<diffraction>")."""
    return f"strip_{diffraction}" if method == "strip" else method


def strip_morison_elements(structure):
    """Morison elements that paper B's strip programme adds to the strip hull: columns and bracings.

    [] for the SWATH, whose strip hull sections already include the struts.
    """
    if isinstance(structure, Swath):
        return []
    return structure.column_elements() + structure.bracing_elements()


def _check(methods, allowed):
    methods = tuple(methods)
    bad = [m for m in methods if m not in allowed]
    if bad or not methods or len(set(methods)) != len(methods):
        raise ValueError(f"methods must be distinct names from {allowed}, got {methods!r}")
    return methods


def _grid(omega, wave_direction):
    omega = np.atleast_1d(np.asarray(omega, float))
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    if omega.ndim != 1 or np.any(~np.isfinite(omega)) or np.any(omega <= 0):
        raise ValueError(f"omega must be finite and > 0 rad/s, got {omega!r}")
    if beta.ndim != 1 or np.any(~np.isfinite(beta)):
        raise ValueError(f"wave_direction must be finite radians, got {beta!r}")
    return omega, beta


def _common(structure):
    """(mass distribution, inertia matrix, hydrostatic stiffness) shared by every method, about (0, 0, 0)."""
    md = structure.mass_distribution()
    return md, md.inertia_matrix(_CENTRE), structure.hydrostatic_stiffness(_CENTRE)


def _coefficients(ds):
    """The five hydrodynamic variables of a method's dataset, on the common coordinates."""
    out = xr.Dataset({v: ds[v].transpose(*(("omega", "influenced_dof", "radiating_dof") if v in _COEFFS[:2]
                                           else ("omega", "wave_direction", "influenced_dof")))
                      .sel(influenced_dof=list(RIGID_BODY_DOFS)).reset_coords(drop=True) for v in _COEFFS})
    for v in _COEFFS[:2]:
        out[v] = out[v].sel(radiating_dof=list(RIGID_BODY_DOFS))
    return out


def _default_panel_size(structure):
    """Coarse default 3D panel edge, m: L / 20 (a few hundred panels per half; the caller refines)."""
    return structure.reference_length / 20.0


def _split_body(structure, panel_size, water_depth):
    """The structure's FloatingBody with its mesh split at y = 0 (only bracings crossing it change the mesh)."""
    from ..bem3d.bodies import make_body

    body = structure.body(panel_size, water_depth=water_depth)
    mesh = body.mesh.merged() if hasattr(body.mesh, "merged") else body.mesh
    split = split_mesh(mesh, _CUT)
    if split.nb_faces == mesh.nb_faces:
        return body
    return make_body(split, lid=body.lid_mesh if body.lid_mesh is not None else False, water_depth=water_depth,
                     center_of_mass=body.center_of_mass, mass=body.mass, name=body.name)


def pressures_3d(structure, omega, wave_direction, *, water_depth=np.inf, panel_size=None):
    """Cached per-panel pressures and coefficients of the 3D solve (:func:`seaload.loads.solve_pressures`).

    Parameters
    ----------
    structure : Structure
    omega : array_like
        rad/s.
    wave_direction : array_like
        rad (Capytaine).
    water_depth : float
        m.
    panel_size : float, optional
        Hull panel edge, m; default L / 20.

    Returns
    -------
    xarray.Dataset
        As :func:`seaload.loads.solve_pressures` (rotation centre (0, 0, 0), mesh split at y = 0).
    """
    from ..bem3d.solve import make_solver

    omega, beta = _grid(omega, wave_direction)
    h = float(panel_size) if panel_size is not None else _default_panel_size(structure)
    params = {"structure": structure.name, "omega": omega.tolist(), "wave_direction": beta.tolist(),
              "water_depth": float(water_depth), "panel_size": h, "rho": structure.rho, "g": structure.g}

    def compute():
        body = _split_body(structure, h, water_depth)
        LOG.info("3D solve of %s: %d hull panels, %d frequencies", structure.name, body.mesh.nb_faces, len(omega))
        return solve_pressures(body, omega, beta, water_depth=water_depth, rho=structure.rho, g=structure.g,
                               solver=make_solver(body=body, water_depth=water_depth))

    return cached("structure_pressures", params, compute)


#: In-process memo of the last strip solves (motions and loads need the same one); small, keyed on all inputs.
_STRIP_MEMO = {}
_STRIP_MEMO_SIZE = 8


def _strip_solve(structure, omega, beta, water_depth, n_stations):
    """(strip hull, strip dataset, sectional dataset) of the pontoons (hulls) alone (memoised in-process)."""
    key = (structure.name, repr(structure.data), structure.rho, structure.g, tuple(np.asarray(omega, float)),
           tuple(np.asarray(beta, float)), float(water_depth), int(n_stations))
    if key not in _STRIP_MEMO:
        hull = structure.strip_hull(n_stations)
        ds, sectional = strip_theory(hull, omega, beta, water_depth=water_depth, rho=structure.rho,
                                     g=structure.g, reference_point=_CENTRE, return_sectional=True)
        if len(_STRIP_MEMO) >= _STRIP_MEMO_SIZE:
            _STRIP_MEMO.pop(next(iter(_STRIP_MEMO)))
        _STRIP_MEMO[key] = (hull, ds, sectional)
    return _STRIP_MEMO[key]


def _strip_coefficients(structure, omega, beta, water_depth, n_stations):
    _, ds, _ = _strip_solve(structure, omega, beta, water_depth, n_stations)
    out = _coefficients(ds)
    extra = strip_morison_elements(structure)
    if extra:
        col = morison_model(extra, omega, beta, water_depth=water_depth, rho=structure.rho, g=structure.g,
                            reference_point=_CENTRE)
        out = out + _coefficients(col)
    return out


def _morison_coefficients(structure, omega, beta, water_depth, wave_height, inertia, stiffness):
    """(coefficients, RAO or None): drag-iterated per direction with ``wave_height``, else inertia only."""
    elements = structure.morison_elements()
    kw = dict(water_depth=water_depth, rho=structure.rho, g=structure.g, reference_point=_CENTRE)
    if wave_height is None:
        return _coefficients(morison_model(elements, omega, beta, **kw)), None
    coeffs, raos = [], []
    mm = structure.mass_model()
    for b in beta:
        ds, xi, _ = iterate_drag_linearisation(elements, omega, b, wave_height=wave_height, mass_model=mm, **kw)
        # drag damping depends on the direction: keep one RAO per direction, solved with the common matrices
        xi = solve_rao(ds, inertia_matrix=inertia, hydrostatic_stiffness=stiffness)
        coeffs.append(_coefficients(ds))
        raos.append(xi)
    rad = coeffs[0][list(_COEFFS[:2])]
    if len(beta) > 1:
        LOG.warning("Morison drag damping differs per direction: added_mass/radiation_damping of the first "
                    "direction are reported, the RAOs use each direction's own")
    forces = xr.concat([c[list(_COEFFS[2:])] for c in coeffs], dim="wave_direction")
    return xr.merge([rad, forces]), xr.concat(raos, dim="wave_direction")


def motions(structure, omega, wave_direction, *, methods=METHODS, water_depth=np.inf, panel_size=None,
            n_stations=20, wave_height=None, hydrostatics="common"):
    """Hydrodynamic coefficients, exciting forces and RAOs of a structure by several methods (paper B Figs. 5-12).

    Parameters
    ----------
    structure : seaload.structures.Structure
        E.g. ``seaload.structures.structure("msv_survival")``.
    omega : array_like
        Angular frequencies, rad/s.
    wave_direction : float or array_like
        Directions of propagation, rad (Capytaine's; paper heading beta ->
        :func:`seaload.structures.heading_to_wave_direction`).
    methods : sequence of {"strip", "morison", "3d"}
        See the module docstring.
    water_depth : float, default ``np.inf``
        m.
    panel_size : float, optional
        3D hull panel edge, m (default L / 20, coarse).
    n_stations : int, default 20
        Strip stations along the pontoons.
    wave_height : float, optional
        Regular wave height H, m, for the Morison drag linearisation (Morison
        method only); None: inertia-only Morison.
    hydrostatics : {"common", "own"}, default "common"
        ``"common"``: the closed-form :meth:`Structure.hydrostatic_stiffness`
        for every method (paper B).  ``"own"``: the 3D method uses the
        panel-exact stiffness of its mesh (:func:`seaload.loads.restoring_stiffness`),
        consistent with its pressures (its heave RAO then tends to 1 in long
        waves and its centreline loads balance exactly even on coarse meshes,
        whose polygonal columns have less waterplane area); strip and Morison
        are exact already.

    Returns
    -------
    xarray.Dataset
        On (method, omega, ...): ``added_mass``, ``radiation_damping``
        (influenced_dof, radiating_dof), ``Froude_Krylov_force``,
        ``diffraction_force``, ``excitation_force`` (wave_direction,
        influenced_dof, per unit wave amplitude) and ``RAO`` (wave_direction,
        radiating_dof; m/m, rad/m) about (0, 0, 0), ``hydrostatic_stiffness``
        (method, influenced_dof, radiating_dof; rows equal with "common");
        common ``inertia_matrix``; coordinates ``wavelength`` (m) and
        ``wavelength_over_L`` (lambda / :attr:`Structure.reference_length`),
        ``rho``, ``g``, ``water_depth``; ``attrs["structure"]``, ``attrs["reference_length"]``.
        Morison with ``wave_height`` and several directions: added mass and
        damping of the first direction (the drag damping depends on it).
    """
    from ..waves import wavenumber

    from ..loads import restoring_stiffness

    methods = _check(methods, METHODS)
    if hydrostatics not in ("common", "own"):
        raise ValueError(f"hydrostatics must be 'common' or 'own', got {hydrostatics!r}")
    omega, beta = _grid(omega, wave_direction)
    md, inertia, common_stiffness = _common(structure)
    per_method = []
    for m in methods:
        xi = None
        stiffness = common_stiffness
        if m == "3d":
            p = pressures_3d(structure, omega, beta, water_depth=water_depth, panel_size=panel_size)
            c = _coefficients(p)
            if hydrostatics == "own":
                stiffness = restoring_stiffness(p, md)
        elif m == "strip":
            c = _strip_coefficients(structure, omega, beta, water_depth, n_stations)
        else:
            c, xi = _morison_coefficients(structure, omega, beta, water_depth, wave_height, inertia, stiffness)
        c = c.assign_coords(omega=omega, wave_direction=beta)
        if xi is None:
            xi = solve_rao(c, inertia_matrix=inertia, hydrostatic_stiffness=stiffness)
        c["RAO"] = xi.reset_coords(drop=True).assign_coords(omega=omega, wave_direction=beta)
        c["hydrostatic_stiffness"] = stiffness.reset_coords(drop=True)
        per_method.append(c)
    out = xr.concat(per_method, dim=xr.DataArray(list(methods), dims="method", name="method"))
    out["inertia_matrix"] = inertia.reset_coords(drop=True)
    k = np.atleast_1d(wavenumber(omega, water_depth, structure.g))
    lam = 2 * np.pi / k
    out = out.assign_coords(wavelength=("omega", lam), wavelength_over_L=("omega", lam / structure.reference_length),
                            period=("omega", 2 * np.pi / omega), wavenumber=("omega", k), rho=structure.rho,
                            g=structure.g, water_depth=float(water_depth))
    out["wavelength_over_L"].attrs = {"long_name": "Wavelength over the structure's reference length", "units": "1"}
    out.attrs.update(structure=structure.name, reference_length=structure.reference_length,
                     rotation_center=str(list(_CENTRE)))
    return finalize_dataset(out, method="+".join(methods), parameters={
        "structure": structure.name, "methods": list(methods), "water_depth": float(water_depth),
        "panel_size": panel_size, "n_stations": int(n_stations), "wave_height": wave_height,
        "hydrostatics": hydrostatics})


def _massless_half(side):
    """A distribution whose part on ``side`` of y = 0 is empty (1 kg on the other side): the columns' loads
    then carry no weight or inertia, which the strip part of the same half already counts."""
    return MassDistribution([PointMass(1.0, (0.0, -1.0 if side == "+" else 1.0, 0.0))])


def centreline_loads(structure, omega, wave_direction, *, methods=METHODS, diffraction=("exact",), side="+",
                     water_depth=np.inf, panel_size=None, n_stations=20, wave_height=None, moment_point=None,
                     hydrostatics="common", motions_ds=None):
    """Paper C's centreline loads F1..F6 (cut y = 0) of a twin-pontoon structure by several methods (B Figs. 13-21).

    Parameters
    ----------
    structure : seaload.structures.Structure
    omega, wave_direction, water_depth, panel_size, n_stations, wave_height, hydrostatics
        As :func:`motions` (the RAOs of each method are those of :func:`motions`).  With
        ``hydrostatics="common"`` the two 3D halves balance only up to
        (C_panels - C_closed) xi, so in head seas 3D's F1, F3, F5 are half that
        residual instead of zero; ``"own"`` removes it.
    motions_ds : xarray.Dataset, optional
        The output of :func:`motions` for the same arguments (saves solving them again).
    methods : sequence of {"strip", "morison", "3d"}
    diffraction : sequence of {"exact", "integrand", "even"}, default ("exact",)
        Diffraction splits of the strip method (module docstring); each gives a
        ``method`` entry ``"strip_<split>"``.
    side : "+" or "-"
        The half the load acts on: ``"+"`` y > 0 (port in Capytaine's axes).
    moment_point : (x, y, z), optional
        m; default :meth:`Structure.load_moment_point` (waterline origin for
        paper B's structures, deck level above G for GVA 4000).

    Returns
    -------
    xarray.Dataset
        ``internal_load`` on (method, omega, wave_direction, load), load =
        Fx, Fy, Fz (N per m wave amplitude), Mx, My, Mz (N m/m): the force and
        moment exerted ON the half ``side`` BY the other half, body-fixed
        axes (F1 longitudinal shear, F2 split force, F3 vertical shear, F4
        splitting (roll-connecting) moment, F5 pitch-connecting moment, F6
        yaw moment; convert to a paper's axes with
        :func:`seaload.structures.motion_sign`), and ``RAO`` on
        (method, omega, wave_direction, radiating_dof) used for each entry;
        coordinates as :func:`motions`; ``attrs["moment_point"]``, ``attrs["side"]``.
    """
    methods = _check(methods, METHODS)
    diffraction = _check(diffraction, strip_loads.DIFFRACTION_SPLITS)
    omega, beta = _grid(omega, wave_direction)
    if side not in ("+", "-"):
        raise ValueError(f"side must be '+' or '-', got {side!r}")
    if motions_ds is None:
        mot = motions(structure, omega, beta, methods=methods, water_depth=water_depth, panel_size=panel_size,
                      n_stations=n_stations, wave_height=wave_height, hydrostatics=hydrostatics)
    else:
        mot = motions_ds
        if (list(mot.method.values) != list(methods) or not np.allclose(mot.omega.values, omega, rtol=1e-12)
                or not np.allclose(mot.wave_direction.values, beta, rtol=1e-12, atol=1e-12)):
            raise ValueError("motions_ds does not match methods / omega / wave_direction")
    md = structure.mass_distribution()
    o = np.asarray(structure.load_moment_point() if moment_point is None else moment_point, float)
    kw = dict(water_depth=water_depth, rho=structure.rho, g=structure.g, reference_point=_CENTRE)
    labels, loads, raos = [], [], []

    def add(label, value, xi):
        labels.append(label)
        loads.append(value.transpose("omega", "wave_direction", "load").reset_coords(drop=True)
                     .assign_coords(omega=omega, wave_direction=beta))
        raos.append(xi)

    for i, m in enumerate(methods):
        xi = mot.RAO.isel(method=i).drop_vars("method")
        xi_plain = xi.reset_coords(drop=True)
        if m == "3d":
            p = pressures_3d(structure, omega, beta, water_depth=water_depth, panel_size=panel_size)
            add(m, _internal_loads_3d(p, xi_plain, md, _CUT, side=side, moment_point=o), xi)
        elif m == "morison":
            ld = _morison_loads(structure, structure.morison_elements(), xi_plain, md, side, o, wave_height, kw)
            add(m, ld, xi)
        else:
            hull, _, sectional = _strip_solve(structure, omega, beta, water_depth, n_stations)
            extra = strip_morison_elements(structure)
            cols = (sectional_loads(extra, xi_plain, _massless_half(side), cut=_CUT, side=side, moment_point=o,
                                    **kw)["internal_load"] if extra else 0.0)
            for d in diffraction:
                pont = strip_loads.centreline_loads(hull, sectional, xi_plain, md, side=side, moment_point=o,
                                                    diffraction=d)
                add(load_method_label(m, d), pont + cols, xi)
    out = xr.Dataset({"internal_load": xr.concat(loads, dim=xr.DataArray(labels, dims="method", name="method")),
                      "RAO": xr.concat(raos, dim=xr.DataArray(labels, dims="method", name="method"))})
    out["internal_load"].attrs = {"long_name": "Centreline (y = 0) load on the half `side`, per unit wave amplitude",
                                  "units": "N/m (forces), N m/m (moments)"}
    out = out.assign_coords({c: mot[c] for c in ("wavelength", "wavelength_over_L", "period", "wavenumber")})
    out.attrs.update(structure=structure.name, reference_length=structure.reference_length, side=side,
                     moment_point=str(o.tolist()), axes="body-fixed",
                     sign_convention="force and moment exerted ON the half on `side` of y = 0 BY the other half")
    return finalize_dataset(out, method="+".join(labels), parameters={
        "structure": structure.name, "methods": labels, "side": side, "water_depth": float(water_depth),
        "panel_size": panel_size, "n_stations": int(n_stations), "wave_height": wave_height,
        "moment_point": o.tolist(), "hydrostatics": hydrostatics})


def _morison_loads(structure, elements, xi, md, side, o, wave_height, kw):
    """Morison centreline loads; with ``wave_height`` the drag is linearised on each direction's relative velocity."""
    if wave_height is None or xi.sizes["wave_direction"] == 1:
        return sectional_loads(elements, xi, md, cut=_CUT, side=side, moment_point=o, wave_height=wave_height,
                               **kw)["internal_load"]
    return xr.concat([sectional_loads(elements, xi.isel(wave_direction=[i]), md, cut=_CUT, side=side,
                                      moment_point=o, wave_height=wave_height, **kw)["internal_load"]
                      for i in range(xi.sizes["wave_direction"])], dim="wave_direction")


def split_force_eq11(structure, omega, *, cm=2.0, water_depth=np.inf):
    """Paper B's simplified Morison split force, eq. (11), for the structure's two pontoons (hulls), N/m.

    Q_2 = rho C_m Δ ω² e^{-k s} sin(k p / 2) in beam seas, Δ the displacement
    of ONE pontoon (hull) body, s the depth of its centre, p the spacing
    (:func:`seaload.morison.split_force_simplified`).  Columns are not in
    eq. 11 (B §4.2).

    Parameters
    ----------
    structure : Structure
    omega : array_like
        rad/s.
    cm : float, default 2
        Inertia coefficient (paper B's eq. 11 value for a circular cylinder).
    water_depth : float

    Returns
    -------
    numpy.ndarray
        Q_2 per unit wave amplitude, N/m (signed).
    """
    el = structure.hull_elements()[-1]
    zc = float(np.asarray(el.start, float)[2])
    if el.shape == "circular":
        area = np.pi * el.dims[0] ** 2 / 4
    else:
        width, height = el.dims
        wet = min(height, structure.draft)          # transit draught: the wetted part of the pontoon
        area, zc = width * wet, -structure.draft + wet / 2
    volume = area * el.length
    return split_force_simplified(omega, volume, -zc, 2 * structure.half_spacing, cm=cm, water_depth=water_depth,
                                  rho=structure.rho, g=structure.g)


def peak_wavelength_ratio(curve, lo=None, hi=None):
    """lambda / L of the largest value of ``curve`` (on ``omega``, with ``wavelength_over_L``) in [lo, hi].

    :func:`seaload.peaks.log_peak` on the curve's ``wavelength_over_L``: the grid maximum refined with a
    parabola through it and its two neighbours in log(lambda / L) (at the ends of the window the grid value).
    """
    return log_peak(curve.wavelength_over_L.values, curve.values, lo, hi)
