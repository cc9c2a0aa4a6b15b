"""Wave-induced sectional loads of a rigid floating body from a 3D panel (Capytaine) solution.

The internal load at a cut plane (x = x_c or y = y_c) is obtained, as in
Mathisen & Carlsen (1982, eqs. 3-5) and Kokkinowrachos & Bardis (1983,
Figs. 6, 12-14), from the equilibrium of the part of the body on one side of
the cut: the pressure forces on its wetted faces (incident, diffracted and
radiated waves, and the hydrostatic pressure change due to the motion), its
weight seen in the moving body axes, and its inertia.

Conventions (Capytaine's): SI units, radians, time factor exp(-i omega t),
z up with z = 0 on the mean free surface, ``wave_direction`` = direction of
propagation, face normals out of the body, everything per unit wave
amplitude, motions xi = (u, theta) of the ``rotation_center``.

Workflow::

    mesh = split_mesh(hull_mesh, Cut("x", 0.0))          # cut plane on panel edges
    body = cpt.FloatingBody(mesh, dofs=cpt.rigid_body_dofs(rotation_center=c))
    ds = solve_pressures(body, omegas, [0.0])            # per-panel pressures
    md = MassDistribution.uniform_over_hull(mesh, mass_model)
    xi = seaload.motions.rao(ds, inertia_matrix=md.inertia_matrix(c),
                             hydrostatic_stiffness=restoring_stiffness(ds, md))
    vbm = internal_loads(ds, xi, md, Cut("x", 0.0)).sel(load="My")

References
----------
Mathisen, J. & Carlsen, C. A. (1982). "A comparison of calculation methods
for wave loads on twin pontoon semisubmersibles". Norwegian Maritime
Research 10(1).
Kokkinowrachos, K. & Bardis, L. (1983). "Hydrodynamic characteristics for
the design of rectangular barges in restricted water depth". 2nd Int. Symp.
Ocean Engineering and Ship Handling, SSPA Gothenburg, 107-123.
Newman, J. N. (1977). *Marine Hydrodynamics*, MIT Press, §6.16 (hydrostatic
restoring).
"""

import json
import logging
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..bem3d.bodies import check_body
from ..bem3d.solve import check_kd, check_memory, make_solver, quiet_loggers, warn_resolution
from ..constants import DEFAULTS, RIGID_BODY_DOFS
from ..motions.faces import face_second_moments, skew
from ..motions.mass_distribution import MassDistribution, inertia_matrix_6x6

LOG = logging.getLogger(__name__)

__all__ = [
    "LOADS",
    "LOAD_NAMES_X_CUT",
    "LOAD_NAMES_Y_CUT",
    "Cut",
    "split_mesh",
    "side_mask",
    "solve_pressures",
    "restoring_stiffness",
    "internal_load_components",
    "internal_loads",
]

#: Load components, body-fixed axes: forces (N/m) and moments (N m/m) per unit wave amplitude.
LOADS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")

#: Names of the loads of a cut x = x_c (a transverse section), in ship-structure words.
LOAD_NAMES_X_CUT = {
    "Fx": "longitudinal (axial) force", "Fy": "horizontal shear force", "Fz": "vertical shear force",
    "Mx": "torsional moment", "My": "vertical bending moment", "Mz": "horizontal bending moment",
}

#: Names of the loads of a cut y = y_c: the centreline section of a twin-pontoon semi-submersible
#: (paper B eqs. 3-5, paper C's F1-F6, moments about a point at deck level on the vertical through the CG).
LOAD_NAMES_Y_CUT = {
    "Fx": "F1 longitudinal shear force", "Fy": "F2 transverse split force", "Fz": "F3 vertical shear force",
    "Mx": "F4 splitting moment (about the longitudinal axis)",
    "My": "F5 pitch-connecting moment (about the transverse axis)", "Mz": "F6 bending moment about the vertical axis",
}

#: Relative geometric tolerance (times the mesh size) for "a vertex lies on the cut plane".
GEOMETRY_RTOL = 1e-7

SIGN_CONVENTION = (
    "force and moment exerted ON the part on `side` of the cut BY the rest of the body "
    "(= inertia of the part minus the external pressure and gravity forces on it), "
    "body-fixed axes, moments about moment_point; for side '-' of an x-cut this is the beam "
    "stress resultant on the positive face (Fx > 0 tension, My > 0 hogging), side '+' gives its opposite"
)

_COMPONENTS = ("Froude_Krylov", "diffraction", "radiation", "hydrostatic", "gravity", "inertia")


@dataclass(frozen=True)
class Cut:
    """A cut plane ``axis`` = ``position`` (m), with ``axis`` "x" (a transverse section) or "y" (a longitudinal one)."""

    axis: str
    position: float

    def __post_init__(self):
        if self.axis not in ("x", "y"):
            raise ValueError(f"cut axis must be 'x' or 'y', got {self.axis!r}")
        if not np.isfinite(self.position):
            raise ValueError(f"cut position must be finite, got {self.position!r}")

    @property
    def index(self):
        """0 for x, 1 for y."""
        return "xy".index(self.axis)

    @property
    def normal(self):
        """Unit vector along the cut axis (pointing to side "+")."""
        n = np.zeros(3)
        n[self.index] = 1.0
        return n

    def default_moment_point(self):
        """The plane's intersection with the centreline (y = 0, or x = 0 for a y-cut) at the waterline z = 0."""
        p = np.zeros(3)
        p[self.index] = self.position
        return p


def _as_cut(cut):
    if isinstance(cut, Cut):
        return cut
    try:
        axis, position = cut
    except (TypeError, ValueError):
        raise ValueError(f"cut must be a Cut or (axis, position), got {cut!r}") from None
    return Cut(axis, float(position))


def _side_sign(side):
    if side not in ("+", "-"):
        raise ValueError(f"side must be '+' or '-', got {side!r}")
    return 1.0 if side == "+" else -1.0


# ---------------------------------------------------------------------------------------
# meshes
# ---------------------------------------------------------------------------------------
def _mesh_tol(vertices):
    v = np.asarray(vertices, float)
    return GEOMETRY_RTOL * max(float(np.ptp(v, axis=0).max()), 1.0) if v.size else GEOMETRY_RTOL


def split_mesh(mesh, cut):
    """The hull mesh with the cut plane on panel edges: clipped on both sides of the plane and joined.

    Parameters
    ----------
    mesh : capytaine Mesh
        The immersed hull (build a box taller than its draft and take
        ``.immersed_part()``).
    cut : Cut or (axis, position)

    Returns
    -------
    capytaine Mesh
        Same surface; panels crossed by the plane are split (Capytaine's
        clipping triangulates the cut panels).  Faces lying in the plane (an
        end face when the plane is a body end) are kept once; a plane that
        misses the body returns the mesh unchanged.

    Raises
    ------
    ValueError
        If the wetted area is not conserved (to 1e-9 relative).
    """
    from capytaine.meshes.meshes import Mesh

    cut = _as_cut(cut)
    mesh = mesh.merged() if not isinstance(mesh, Mesh) else mesh
    verts = np.asarray(mesh.vertices, float)
    tol = _mesh_tol(verts)
    s = verts[np.asarray(mesh.faces)][:, :, cut.index] - cut.position  # (faces, 4)
    in_plane = np.all(np.abs(s) <= tol, axis=1)
    if np.all(s >= -tol) or np.all(s <= tol):
        LOG.debug("cut %s does not cross the mesh: unchanged", cut)
        return mesh
    area = float(np.sum(mesh.faces_areas))
    rest = mesh.extract_faces(np.flatnonzero(~in_plane))
    origin = cut.default_moment_point()
    parts = [rest.clipped(origin=origin, normal=cut.normal), rest.clipped(origin=origin, normal=-cut.normal)]
    if np.any(in_plane):
        parts.append(mesh.extract_faces(np.flatnonzero(in_plane)))
    parts = [p for p in parts if p.nb_faces > 0]
    joined = parts[0].join_meshes(*parts[1:]) if len(parts) > 1 else parts[0]
    small = np.asarray(joined.faces_areas) <= 1e-12 * area
    if np.any(small):
        joined = joined.extract_faces(np.flatnonzero(~small))
    new_area = float(np.sum(joined.faces_areas))
    if abs(new_area - area) > 1e-9 * area:
        raise ValueError(f"splitting at {cut} changed the wetted area from {area} to {new_area} m^2")
    LOG.debug("split mesh at %s: %d -> %d faces", cut, mesh.nb_faces, joined.nb_faces)
    return joined


def side_mask(face_vertices, face_normals, cut, side="+"):
    """Faces of the part on ``side`` of ``cut``: boolean mask over faces.

    A face belongs to side "+" if all its vertices have coordinate >= the
    plane position (within a geometric tolerance), to "-" if <=; a face lying
    in the plane (the end face of a body cut at its end) belongs to the side
    the body is on, i.e. opposite to its outward normal.

    Raises
    ------
    ValueError
        If a face straddles the plane (split the mesh with :func:`split_mesh`
        before solving).
    """
    cut = _as_cut(cut)
    sign = _side_sign(side)
    v = np.asarray(face_vertices, float)
    tol = _mesh_tol(v.reshape(-1, 3))
    s = (v[:, :, cut.index] - cut.position) * sign
    on_side, off_side = np.all(s >= -tol, axis=1), np.all(s <= tol, axis=1)
    straddle = ~on_side & ~off_side
    if np.any(straddle):
        raise ValueError(
            f"{int(straddle.sum())} faces straddle the cut plane {cut.axis} = {cut.position}: "
            "split the hull mesh with split_mesh() before solving"
        )
    in_plane = on_side & off_side
    n = np.asarray(face_normals, float)[:, cut.index] * sign
    return (on_side & ~in_plane) | (in_plane & (n < 0))


# ---------------------------------------------------------------------------------------
# Capytaine solve
# ---------------------------------------------------------------------------------------
def _face_geometry(mesh):
    """Centres, normals, areas (Capytaine's) and vertices (n, 4, 3) of the mesh faces."""
    from capytaine.meshes.meshes import Mesh

    centres = np.asarray(mesh.faces_centers, float)
    plain = mesh if isinstance(mesh, Mesh) else mesh.merged()
    verts = np.asarray(plain.vertices, float)[np.asarray(plain.faces)]
    if plain is not mesh and not np.allclose(np.asarray(plain.faces_centers), centres, rtol=0, atol=1e-12):
        raise ValueError("cannot relate the faces of this symmetric mesh to its merged form: pass a plain Mesh")
    return centres, np.asarray(mesh.faces_normals, float), np.asarray(mesh.faces_areas, float), verts


def _rigid_dofs(body):
    from capytaine.bodies.dofs import RotationDof, TranslationDof

    axes = {"Surge": 0, "Sway": 1, "Heave": 2, "Roll": 0, "Pitch": 1, "Yaw": 2}
    centres = set()
    for name, dof in body.dofs.items():
        if name not in RIGID_BODY_DOFS:
            raise ValueError(f"body dof {name!r} is not one of {RIGID_BODY_DOFS}")
        kind = TranslationDof if RIGID_BODY_DOFS.index(name) < 3 else RotationDof
        e = np.zeros(3)
        e[axes[name]] = 1.0
        if not isinstance(dof, kind) or not np.allclose(dof.direction, e):
            raise ValueError(f"dof {name!r} must be Capytaine's rigid-body {kind.__name__} along {e}")
        if kind is RotationDof:
            centres.add(tuple(np.asarray(dof.rotation_center, float)))
    if len(centres) > 1:
        raise ValueError(f"rotation dofs about different centres {centres}")
    dofs = [d for d in RIGID_BODY_DOFS if d in body.dofs]
    if not dofs:
        raise ValueError("body has no rigid-body dofs")
    return dofs, np.array(centres.pop() if centres else (0.0, 0.0, 0.0))


def solve_pressures(body, omega, wave_direction=(0.0,), *, water_depth=np.inf, rho=DEFAULTS["rho"],
                    g=DEFAULTS["g"], solver=None):
    """Per-panel complex pressures of the radiation and diffraction problems of a rigid body (Capytaine).

    Parameters
    ----------
    body : capytaine.FloatingBody
        Hull mesh (normals out of the body, split at the cut planes of
        interest with :func:`split_mesh`) with rigid-body dofs named
        Surge..Yaw (any subset), rotations about one ``rotation_center``; an
        optional lid for irregular frequencies is used by the solver, and
        pressures are returned on the hull faces only.
    omega : array_like
        Angular frequencies, rad/s, > 0.
    wave_direction : array_like
        Directions of propagation, rad.
    water_depth : float
        m (``np.inf`` for deep water).
    rho, g : float
        kg/m^3, m/s^2.
    solver : capytaine.BEMSolver, optional
        Default ``capytaine.BEMSolver()``.

    Returns
    -------
    xarray.Dataset
        ``radiation_pressure`` (omega, radiating_dof, face): Pa per unit
        motion AMPLITUDE (m or rad) of the dof, i.e. Capytaine's convention
        (boundary condition -i omega n.d); ``diffraction_pressure`` and
        ``Froude_Krylov_pressure`` (omega, wave_direction, face): Pa per metre
        of incident wave amplitude (the Froude-Krylov pressure is
        :func:`capytaine.bem.airy_waves.airy_waves_pressure` at the face
        centres); ``added_mass``, ``radiation_damping``,
        ``Froude_Krylov_force``, ``diffraction_force``, ``excitation_force``
        in Capytaine's layout; the face geometry ``face_center``,
        ``face_normal`` (face, xyz), ``face_area`` (face),
        ``face_vertices`` (face, face_vertex, xyz; triangles repeat their last
        vertex) and ``rotation_center`` (xyz).  No wall-clock attrs.

    Notes
    -----
    The pressures are those of Capytaine's results (``result.pressure`` =
    i omega rho phi on each face, one collocation point per panel), so the
    forces integrated from them reproduce Capytaine's forces to round-off.
    """
    import capytaine as cpt
    from capytaine.bem.airy_waves import airy_waves_pressure

    omega = np.atleast_1d(np.asarray(omega, float))
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    if omega.ndim != 1 or omega.size == 0 or np.any(~np.isfinite(omega)) or np.any(omega <= 0):
        raise ValueError(f"omega must be a 1-D array of finite values > 0 rad/s, got {omega}")
    if beta.ndim != 1 or beta.size == 0 or np.any(~np.isfinite(beta)):
        raise ValueError(f"wave_direction must be a 1-D array of finite angles, got {beta}")
    if len(set(omega.tolist())) != omega.size or len(set(beta.tolist())) != beta.size:
        raise ValueError("omega and wave_direction values must be distinct")
    if not (water_depth > 0):
        raise ValueError(f"water_depth must be > 0 m (np.inf for deep water), got {water_depth!r}")
    check_kd(omega, water_depth, g)
    check_body(body, water_depth)
    check_memory(body)
    warn_resolution(body, omega, water_depth, g)
    dofs, centre = _rigid_dofs(body)
    centres, normals, areas, verts = _face_geometry(body.mesh)
    nf = centres.shape[0]
    solver = make_solver(body=body, water_depth=water_depth) if solver is None else solver
    env = dict(water_depth=water_depth, rho=rho, g=g)

    problems = []
    for w in omega:
        problems += [cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, **env) for d in dofs]
        problems += [cpt.DiffractionProblem(body=body, omega=w, wave_direction=b, **env) for b in beta]
    with quiet_loggers("capytaine"):  # its resolution message: ResolutionWarning above, without a time stamp
        results = solver.solve_all(problems, keep_details=True, progress_bar=False)

    p_rad = np.full((omega.size, len(dofs), nf), np.nan + 0j)
    f_rad = np.full((omega.size, len(dofs), len(dofs)), np.nan + 0j)
    p_dif = np.full((omega.size, beta.size, nf), np.nan + 0j)
    p_fk = np.full_like(p_dif, np.nan)
    f_dif = np.full((omega.size, beta.size, len(dofs)), np.nan + 0j)
    f_fk = np.full_like(f_dif, np.nan)
    wavenumber = np.full(omega.size, np.nan)
    iw = {float(w): i for i, w in enumerate(omega)}
    ib = {float(b): i for i, b in enumerate(beta)}
    for res in results:
        if res.pressure is None or getattr(res, "exception", None) is not None:
            raise RuntimeError(f"Capytaine failed on {res.problem}: {getattr(res, 'exception', '')}")
        i = iw[float(res.omega)]
        wavenumber[i] = float(res.wavenumber)
        pressure = np.asarray(res.pressure)[res.body.hull_mask]
        if isinstance(res.problem, cpt.RadiationProblem):
            j = dofs.index(res.radiating_dof)
            p_rad[i, j] = pressure
            f_rad[i, :, j] = [res.forces[d] for d in dofs]
        else:
            j = ib[float(res.wave_direction)]
            p_dif[i, j] = pressure
            f_dif[i, j] = [res.forces[d] for d in dofs]
            p_fk[i, j] = airy_waves_pressure(centres, res.problem)
            fk = body.integrate_pressure(p_fk[i, j])
            f_fk[i, j] = [fk[d] for d in dofs]
    if np.isnan(p_rad).any() or np.isnan(p_dif).any():
        raise RuntimeError("some problems were not solved")

    w2 = omega[:, None, None]
    face_dims = {"face": np.arange(nf), "xyz": ["x", "y", "z"], "face_vertex": np.arange(4)}
    ds = xr.Dataset(
        {
            "radiation_pressure": (("omega", "radiating_dof", "face"), p_rad, {
                "long_name": "Radiation pressure per unit motion amplitude of the radiating dof",
                "units": "Pa/m or Pa/rad"}),
            "diffraction_pressure": (("omega", "wave_direction", "face"), p_dif, {
                "long_name": "Diffraction pressure per unit wave amplitude", "units": "Pa/m"}),
            "Froude_Krylov_pressure": (("omega", "wave_direction", "face"), p_fk, {
                "long_name": "Incident-wave (Froude-Krylov) pressure per unit wave amplitude", "units": "Pa/m"}),
            "added_mass": (("omega", "influenced_dof", "radiating_dof"), f_rad.real / w2**2),
            "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), f_rad.imag / w2),
            "Froude_Krylov_force": (("omega", "wave_direction", "influenced_dof"), f_fk),
            "diffraction_force": (("omega", "wave_direction", "influenced_dof"), f_dif),
            "excitation_force": (("omega", "wave_direction", "influenced_dof"), f_fk + f_dif),
            "face_center": (("face", "xyz"), centres, {"long_name": "Face centre", "units": "m"}),
            "face_normal": (("face", "xyz"), normals, {"long_name": "Face unit normal, out of the body", "units": "1"}),
            "face_area": (("face",), areas, {"long_name": "Face area", "units": "m^2"}),
            "face_vertices": (("face", "face_vertex", "xyz"), verts, {
                "long_name": "Face vertices (triangles repeat the last one)", "units": "m"}),
            "rotation_center": (("xyz",), centre, {"long_name": "Rotation centre of the dofs", "units": "m"}),
        },
        coords={"omega": omega, "wave_direction": beta, "radiating_dof": dofs, "influenced_dof": dofs,
                "wavenumber": ("omega", wavenumber), **face_dims},
        attrs={"rho": float(rho), "g": float(g), "water_depth": float(water_depth), "method": "capytaine",
               "body_name": str(body.name),
               "radiation_pressure_normalisation": "per unit motion amplitude (m or rad) about rotation_center"},
    )
    LOG.info("solved %d problems on %d faces", len(problems), nf)
    return ds


# ---------------------------------------------------------------------------------------
# loads
# ---------------------------------------------------------------------------------------
def _rotation_selector():
    """3x6 matrices: theta = R xi, and b = B xi with b = e_z x theta = (-theta_y, theta_x, 0)."""
    r = np.zeros((3, 6))
    r[:, 3:] = np.eye(3)
    b = skew([0.0, 0.0, 1.0]) @ r
    return r, b


def _hydrostatic_matrix(ds, mask, point, rho, g):
    """6x6 K: first-order hydrostatic pressure load (force, moment about ``point``) on the faces ``mask`` = K xi.

    The hydrostatic pressure at a body point X displaced by zeta(X) =
    xi_3 + b.(X - c) (heave + roll y - pitch x about the rotation centre c)
    changes by -rho g zeta; integrated exactly (zeta is linear) over the plane
    faces with their body-fixed normals.
    """
    c = ds["rotation_center"].values
    x = ds["face_center"].values[mask]
    n = ds["face_normal"].values[mask]
    a = ds["face_area"].values[mask]
    q = face_second_moments(ds["face_vertices"].values[mask], x)  # about each face centre
    o = np.asarray(point, float)
    _, bsel = _rotation_selector()
    e3 = np.zeros(6)
    e3[2] = 1.0
    # ∫ zeta dS = a xi_3 + a (x - c).b   -> row vectors (faces, 6)
    int_zeta = a[:, None] * (e3[None, :] + (x - c) @ bsel)
    # ∫ zeta (X - O) dS = xi_3 a (x - O) + [Q + a (x - O)(x - c)^T] b   -> (faces, 3, 6)
    ro, rc = x - o, x - c
    mom2 = q + a[:, None, None] * np.einsum("fi,fj->fij", ro, rc)
    int_zeta_r = a[:, None, None] * ro[:, :, None] * e3[None, None, :] + mom2 @ bsel
    force = rho * g * np.einsum("fi,fk->ik", n, int_zeta)
    # moment of the face force rho g n ∫zeta dS applied along the face: ∫ (X - O) x (rho g zeta n) dS
    moment = -rho * g * np.einsum("fij,fjk->ik", skew(n), int_zeta_r)
    return np.vstack([force, moment])


def _gravity_matrix(mass, cog, point, g):
    """6x6 W: first-order weight of a part in body axes (force, moment about ``point``) = W xi.

    The weight -m g e_z seen from axes rotated by theta is
    -m g (e_z - theta x e_z): its first-order part m g theta x e_z =
    m g (theta_y, -theta_x, 0) acts at G.
    """
    if mass == 0:
        return np.zeros((6, 6))
    r, _ = _rotation_selector()
    force = -mass * g * skew([0.0, 0.0, 1.0]) @ r
    return np.vstack([force, skew(np.asarray(cog, float) - np.asarray(point, float)) @ force])


def _pressure_load(pressure, mask, x, n, a, point):
    """Force and moment about ``point`` of the pressures (..., face) on the faces ``mask``: (..., 6)."""
    p = pressure[..., mask]
    xm, nm, am = x[mask], n[mask], a[mask]
    gen = np.hstack([nm, np.cross(xm - point, nm)]) * am[:, None]  # (faces, 6)
    return -p @ gen


def restoring_stiffness(pressures, mass_distribution, *, g=None):
    """Hydrostatic-plus-gravity stiffness C of the whole body, about the rotation centre, consistent with the loads.

    C = -(K_hydrostatic + W_gravity) for the whole body, body-fixed axes,
    with the hydrostatic pressure integrated exactly over the plane panels.
    For a free body in equilibrium (m = rho V, G above B) it is the
    classical matrix (Newman 1977, §6.16; :func:`seaload.motions.hydrostatic_stiffness`)
    of the panelled hull; use it in :func:`seaload.motions.rao` for the whole-body
    balance of :func:`internal_loads` to hold to round-off.

    Returns
    -------
    xarray.DataArray
        ``hydrostatic_stiffness`` on (influenced_dof, radiating_dof), Surge..Yaw.
    """
    rho, g = _rho_g(pressures, g)
    c = pressures["rotation_center"].values
    mask = np.ones(pressures.sizes["face"], bool)
    m, cog, _ = mass_distribution.total()
    k = _hydrostatic_matrix(pressures, mask, c, rho, g) + _gravity_matrix(m, cog, c, g)
    return xr.DataArray(-k, dims=("influenced_dof", "radiating_dof"),
                        coords={"influenced_dof": list(RIGID_BODY_DOFS), "radiating_dof": list(RIGID_BODY_DOFS)},
                        name="hydrostatic_stiffness",
                        attrs={"long_name": "Hydrostatic and gravity stiffness (body axes, exact panel integrals)",
                               "units": "N/m, N or N m (SI, by dof pair)"})


def _rho_g(ds, g):
    rho = float(ds.attrs["rho"])
    g_ds = float(ds.attrs["g"])
    if g is not None and not np.isclose(g, g_ds, rtol=1e-12, atol=0):
        raise ValueError(f"g = {g} differs from the pressures' g = {g_ds}: the hydrostatic and weight terms must use one g")
    return rho, g_ds


def _rao_array(rao, ds):
    """RAO values (omega, wave_direction, 6 dofs) aligned on the pressures' coordinates."""
    if isinstance(rao, xr.Dataset):
        rao = rao["RAO"]
    if not isinstance(rao, xr.DataArray) or set(rao.dims) != {"omega", "wave_direction", "radiating_dof"}:
        raise ValueError("rao must be a DataArray on (omega, wave_direction, radiating_dof)")
    unknown = [d for d in rao.radiating_dof.values if d not in RIGID_BODY_DOFS]
    if unknown:
        raise ValueError(f"unknown dofs {unknown} in the RAO")
    missing = [d for d in rao.radiating_dof.values if d not in ds.radiating_dof.values]
    if missing:
        raise ValueError(f"the pressures have no radiation problem for the RAO dofs {missing}")
    for dim in ("omega", "wave_direction"):
        if rao.sizes[dim] != ds.sizes[dim] or not np.allclose(rao[dim].values, ds[dim].values, rtol=1e-12, atol=1e-12):
            raise ValueError(f"RAO {dim} {rao[dim].values} does not match the pressures' {ds[dim].values}")
    centre = rao.attrs.get("rotation_center")
    if centre is not None:
        centre = np.asarray(json.loads(centre) if isinstance(centre, str) else centre, float)
        if not np.allclose(centre, ds["rotation_center"].values, atol=1e-9):
            raise ValueError(f"RAO about {centre.tolist()}, pressures about {ds['rotation_center'].values.tolist()}")
    full = np.zeros((ds.sizes["omega"], ds.sizes["wave_direction"], 6), complex)
    values = rao.transpose("omega", "wave_direction", "radiating_dof").values
    for j, d in enumerate(rao.radiating_dof.values):
        full[:, :, RIGID_BODY_DOFS.index(d)] = values[:, :, j]
    return full


def internal_load_components(pressures, rao, mass_distribution, cut, *, side="+", moment_point=None, g=None):
    """Contributions to the sectional load at a cut plane, per unit wave amplitude.

    Parameters
    ----------
    pressures : xarray.Dataset
        From :func:`solve_pressures` (mesh split at ``cut``).
    rao : xarray.DataArray
        Motions (omega, wave_direction, radiating_dof) about the pressures'
        rotation centre, m/m and rad/m, e.g. from :func:`seaload.motions.rao`;
        missing dofs are taken as zero motion (a body held fixed: all zero).
    mass_distribution : MassDistribution
    cut : Cut or (axis, position)
    side : "+" or "-"
        The part with coordinate above ("+") or below ("-") the plane.
    moment_point : (float, float, float), optional
        Point of the moments, m, fixed in the body; default
        :meth:`Cut.default_moment_point` (the cut plane on the centreline at
        the waterline, where paper D takes its moments).
    g : float, optional
        m/s^2; default (and it must be equal to) the pressures' ``g``.

    Returns
    -------
    xarray.Dataset
        Variables ``Froude_Krylov``, ``diffraction``, ``radiation``,
        ``hydrostatic``, ``gravity``, ``inertia`` and their sum
        ``internal_load``, each complex on (omega, wave_direction, load),
        load = Fx, Fy, Fz (N/m), Mx, My, Mz (N m/m), each term with the sign
        it has in the sum (external forces enter with a minus sign).

    Notes
    -----
    The load L is the force and moment exerted ON the part P on ``side`` BY
    the rest of the body, in body-fixed axes (the axes a structural model
    uses), moments about the body-fixed ``moment_point`` O.  Newton's law
    for P, linearised and written in body axes (Mathisen & Carlsen 1982,
    eqs. 3-5):

        L = -omega^2 M_P xi - F_P,

        F_P = -∫_{S_P} (p_FK + p_D + Σ_j p_R,j xi_j - rho g zeta) n dS + W_P xi,

    with S_P the mean wetted faces of P, zeta(X) = xi_3 + theta_x (y - c_y)
    - theta_y (x - c_x) the vertical displacement of each face point,
    M_P the generalised 6x6 inertia of P (moments about O, motions about c,
    :func:`~seaload.motions.mass_distribution.inertia_matrix_6x6`) and
    W_P xi = m_P g theta x e_z the first-order change of the weight of P in
    body axes, acting at G_P.  Because the pressure is integrated with the
    body-fixed normals, -∫ (-rho g zeta) n dS already contains the rotation
    of the static pressure force into body axes (by the divergence theorem it
    is rho g V_P e_z x theta plus the waterplane term) — no separate term is
    added.  The change of wetted surface at the waterline is of second order.

    For the whole body (a cut beyond an end), L is the residual of the
    equation of motion, [-omega^2 (M + A) - i omega B + C] xi - F_ex, with C from
    :func:`restoring_stiffness`: zero for the RAOs.  L(+) + L(-) equals that
    residual for any cut, so the two sides give opposite loads.

    Sign: for side "-" of an x-cut, L is the beam stress resultant on the
    positive face (Fx > 0 tension, Fz > 0 upward on the aft part, My > 0
    hogging — deck in tension for a moment point below the deck); side "+"
    gives the opposite values.
    """
    cut = _as_cut(cut)
    sign = _side_sign(side)
    if not isinstance(mass_distribution, MassDistribution):
        raise ValueError("mass_distribution must be a MassDistribution")
    rho, g = _rho_g(pressures, g)
    o = cut.default_moment_point() if moment_point is None else np.asarray(moment_point, float)
    if o.shape != (3,) or not np.all(np.isfinite(o)):
        raise ValueError(f"moment_point must be (x, y, z) in m, got {moment_point!r}")
    c = pressures["rotation_center"].values
    xi = _rao_array(rao, pressures)  # (omega, beta, 6)
    mask = side_mask(pressures["face_vertices"].values, pressures["face_normal"].values, cut, side)
    x, n, a = (pressures[v].values for v in ("face_center", "face_normal", "face_area"))
    omega = pressures.omega.values

    f_fk = _pressure_load(pressures["Froude_Krylov_pressure"].transpose("omega", "wave_direction", "face").values,
                          mask, x, n, a, o)
    f_d = _pressure_load(pressures["diffraction_pressure"].transpose("omega", "wave_direction", "face").values,
                         mask, x, n, a, o)
    rad_dofs = [RIGID_BODY_DOFS.index(d) for d in pressures.radiating_dof.values]
    per_dof = _pressure_load(pressures["radiation_pressure"].transpose("omega", "radiating_dof", "face").values,
                             mask, x, n, a, o)  # (omega, dof, 6)
    f_r = np.einsum("wjk,wbj->wbk", per_dof, xi[:, :, rad_dofs])
    k_h = _hydrostatic_matrix(pressures, mask, o, rho, g)
    m_p, g_p, i_p = mass_distribution.part(cut, side)
    k_w = _gravity_matrix(m_p, g_p, o, g)
    m6 = np.zeros((6, 6)) if m_p == 0 else inertia_matrix_6x6(m_p, g_p, i_p, point=o, rotation_center=c)
    parts = {
        "Froude_Krylov": -f_fk,
        "diffraction": -f_d,
        "radiation": -f_r,
        "hydrostatic": -np.einsum("ik,wbk->wbi", k_h, xi),
        "gravity": -np.einsum("ik,wbk->wbi", k_w, xi),
        "inertia": -(omega[:, None, None] ** 2) * np.einsum("ik,wbk->wbi", m6, xi),
    }
    total = sum(parts.values())
    _check_equilibrium(pressures, mass_distribution, rho)
    coords = {"omega": pressures.omega, "wave_direction": pressures.wave_direction, "load": list(LOADS)}
    if "wavenumber" in pressures.coords:
        coords["wavenumber"] = pressures["wavenumber"]
    dims = ("omega", "wave_direction", "load")
    attrs = {
        "units": "N/m (forces), N m/m (moments)", "cut_axis": cut.axis, "cut_position": float(cut.position),
        "side": side, "moment_point": json.dumps(o.tolist()), "axes": "body-fixed",
        "sign_convention": SIGN_CONVENTION,
    }
    attrs["load_names"] = json.dumps(LOAD_NAMES_X_CUT if cut.axis == "x" else LOAD_NAMES_Y_CUT)
    out = xr.Dataset({k: (dims, v, {"long_name": f"{k.replace('_', '-')} contribution to the sectional load"})
                      for k, v in parts.items()}, coords=coords, attrs=attrs)
    out["internal_load"] = (dims, total, {"long_name": "Sectional (internal) load per unit wave amplitude", **attrs})
    LOG.debug("sectional load at %s, side %s: %d faces, part mass %.6g kg (sign %+g)", cut, side, int(mask.sum()),
              m_p, sign)
    return out


def internal_loads(pressures, rao, mass_distribution, cut, *, side="+", moment_point=None, g=None):
    """Sectional load transfer functions at a cut plane: the sum of :func:`internal_load_components`.

    Returns
    -------
    xarray.DataArray
        ``internal_load``, complex on (omega, wave_direction, load), load in
        (Fx, Fy, Fz, Mx, My, Mz): for an x-cut the longitudinal force,
        horizontal shear, vertical shear (N/m), torsion, vertical bending and
        horizontal bending moments (N m/m) per unit wave amplitude, body-fixed
        axes, about ``moment_point``; the force exerted on the part on
        ``side`` by the rest of the body (see :func:`internal_load_components`).
    """
    return internal_load_components(pressures, rao, mass_distribution, cut, side=side, moment_point=moment_point,
                                    g=g)["internal_load"]


def _check_equilibrium(ds, mass_distribution, rho):
    """Log a warning if the body is not freely floating in equilibrium (then the whole-body load is not zero)."""
    x, n, a = (ds[v].values for v in ("face_center", "face_normal", "face_area"))
    vol = float(np.sum(n[:, 2] * a * x[:, 2]))
    if vol <= 0:
        return
    xb = np.array([np.sum(n[:, 2] * a * x[:, 2] * x[:, 0]), np.sum(n[:, 2] * a * x[:, 2] * x[:, 1])]) / vol
    m, cog, _ = mass_distribution.total()
    size = max(float(np.ptp(x, axis=0).max()), 1.0)
    if abs(m - rho * vol) > 1e-3 * rho * vol or np.abs(cog[:2] - xb).max() > 1e-3 * size:
        LOG.warning("body not in hydrostatic equilibrium (m = %.6g kg, rho V = %.6g kg, G_xy = %s, B_xy ~ %s): "
                    "static loads are not balanced", m, rho * vol, cog[:2].tolist(), xb.tolist())
