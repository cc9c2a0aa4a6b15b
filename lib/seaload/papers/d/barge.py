"""Paper D barge workflows: box barge with its mass model, solve, RAOs, midship loads, drift, design charts.

Kokkinowrachos & Bardis (1983), *Hydrodynamic characteristics for the design
of rectangular barges in restricted water depth* (paper D of the workbook):

* Figs. 5-6: pitch RAO and midship vertical bending moment of the
  120 x 40 x 5 m barge at d = 121.5 m, head seas (:func:`barge_responses`);
* Figs. 7-8: motions and mean drift forces of the 60 x 40 x 5.4 m barge at
  d = 200, 30, 10 m (:func:`barge_drift`);
* Figs. 9-11: non-dimensional exciting forces, added masses and damping of
  barges l/a = 1, 2, 3, a/h = 4 for seven d/h (:func:`design_chart_case`,
  the solver of :func:`seaload.sweep.sweep`);
* Figs. 12-16: midship bending moment, shear, torsion and drift of the
  l/a = 3 barges against ka for d/a = 0.5, 1, 2, inf.

Every value the paper leaves out (where the radii of gyration are taken,
the longitudinal mass distribution, viscous roll damping, rho and g) is in
:data:`PAPER_D`, the one place the notebooks read them from.

Methods: every workflow takes ``methods``; ``"3d"`` is Capytaine
(:mod:`seaload.bem3d`, the paper's SING-A), ``"strip"`` calls
:func:`seaload.strip.strip_theory` (the paper's Grim strip theory) once that
module exists, and raises :class:`NotImplementedError` until then.  Results
carry a ``solver`` dimension (not ``method``: ``Dataset.sel(method=...)`` is
xarray's fill-method keyword) so that 3D and strip curves plot together.

Conventions: Capytaine's (SI, radians, e^{-i omega t}, z up from the mean
free surface, wave_direction = direction of propagation, dofs Surge..Yaw
about the waterline origin (0, 0, 0), where paper D takes its moments).
"""

import dataclasses
import functools
import json
import logging
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ...constants import DEFAULTS, RIGID_BODY_DOFS
from ...grids import resolve_peaks
from ...io import combined_provenance, finalize_dataset
from ...progress import progress
from ...motions import MassModel, critical_damping_fraction, hydrostatic_stiffness, inertia_matrix, rao
from ...peaks import peak
from ...waves import angular_frequency, wavenumber
from ...bem3d.bodies import box_barge
from ...bem3d.solve import MAX_PANEL_OVER_CLEARANCE, MIN_KD, check_kd, make_solver, solve_body

LOG = logging.getLogger(__name__)

__all__ = [
    "PAPER_D",
    "Barge",
    "paper_d_barge",
    "barge_mass_distribution", "stated_mass_numbers",
    "barge_stiffness",
    "barge_body",
    "omega_from_ka",
    "barge_responses",
    "barge_drift",
    "chart_coefficients",
    "load_coefficients",
    "drift_coefficients",
    "design_chart_case",
    "depth_series", "drift_figure_curves",
    "design_chart_panels", "CHART_FORCES", "CHART_PARTS",
    "peak",
]

#: Paper D inputs, as stated (OCR, CASES.md §D) and as assumed where the paper is silent.
PAPER_D = {
    "barges": {
        # length, beam, draft, KG (above keel), radii of gyration i_x, i_y, i_z (m)
        "F5": {"length": 120.0, "beam": 40.0, "draft": 5.0, "kg": 6.2, "radii_of_gyration": (15.2, 36.6, 39.1)},
        "F7": {"length": 60.0, "beam": 40.0, "draft": 5.4, "kg": 5.4, "radii_of_gyration": (14.40, 17.64, 21.34)},
        "F12": {"length": 120.0, "beam": 40.0, "draft": 5.0, "kg": 5.0, "radii_of_gyration": (15.0, 42.0, 44.3)},
        # draft 2 m (a/h = 10, the figure's caption); the OCR also allows 2.5 m
        "F16": {"length": 120.0, "beam": 40.0, "draft": 2.0, "kg": 2.0, "radii_of_gyration": (15.0, 42.0, 44.3)},
    },
    "water_depth": {"F5": 121.5, "F7": (200.0, 30.0, 10.0)},
    "depth_over_half_beam": (0.5, 1.0, 2.0, np.inf),                 # Figs. 12-16
    "charts": {"length_over_half_beam": (1.0, 2.0, 3.0), "half_beam_over_draft": 4.0,
               "depth_over_draft": (1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0), "wave_direction_deg": (0.0, 45.0, 90.0),
               # assumed scale of the non-dimensional charts (the 40 m beam of the paper's barges)
               "half_beam": 20.0},
    # assumed: the paper does not say about which point its radii of gyration are; taken about G
    "radii_about": "cog",
    # assumed: mass = rho V (free floating), uniform section (radii s_y, s_z fitted to i_x, i_y, i_z) along the
    # length, with the part needed to reach i_y moved to the end tenths (or the middle fifth) of the hull
    "end_fraction_length": 0.1,
    "centre_fraction_length": 0.2,
    # assumed: no viscous roll damping, as the paper's potential-flow SING-A (a fraction of critical may be given)
    "roll_damping_fraction": 0.0,
    # not stated in the paper: Capytaine's (and the workbook's) defaults
    "rho": DEFAULTS["rho"],
    "g": DEFAULTS["g"],
}

#: the solvers a workflow can run (the ``solver`` coordinate of the results)
METHODS = ("3d", "strip")

@dataclass(frozen=True)
class Barge:
    """A rectangular barge of paper D, centred on the waterline origin.

    Parameters
    ----------
    length, beam, draft : float
        2l, 2a, h in m.
    kg : float
        Height of the centre of gravity above the keel, m.
    radii_of_gyration : (float, float, float)
        i_x, i_y, i_z, m, about G (:data:`PAPER_D` ``"radii_about"``).
    name : str
    """

    length: float
    beam: float
    draft: float
    kg: float
    radii_of_gyration: tuple
    name: str = "barge"

    def __post_init__(self):
        object.__setattr__(self, "radii_of_gyration", tuple(float(v) for v in self.radii_of_gyration))

    @property
    def half_length(self):
        """l, m."""
        return self.length / 2

    @property
    def half_beam(self):
        """a, m."""
        return self.beam / 2

    @property
    def volume(self):
        """Displaced volume V = 2l 2a h, m^3."""
        return self.length * self.beam * self.draft

    @property
    def center_of_gravity(self):
        """(0, 0, KG - h), m (z from the waterline)."""
        return (0.0, 0.0, self.kg - self.draft)

    def mass_model(self, rho=PAPER_D["rho"]):
        """:class:`~seaload.motions.MassModel`: m = rho V, G at KG above the keel, the paper's radii."""
        return MassModel(mass=rho * self.volume, center_of_gravity=self.center_of_gravity,
                         radii_of_gyration=tuple(self.radii_of_gyration), radii_about=PAPER_D["radii_about"])

    def parameters(self):
        """The barge as a plain dict (provenance)."""
        return {"name": self.name, "length": self.length, "beam": self.beam, "draft": self.draft, "kg": self.kg,
                "radii_of_gyration": list(self.radii_of_gyration)}


def paper_d_barge(figure, **changes):
    """The barge of a paper D figure (``"F5"``, ``"F7"``, ``"F12"``, ``"F16"``), optionally modified.

    Figs. 6, 8, 13-15 use the barge of Figs. 5, 7, 12, 12.
    """
    spec = dict(PAPER_D["barges"][figure])
    spec.update(changes)
    return Barge(name=f"paper D {figure}", **spec)


# --------------------------------------------------------------------------
#  Mass and stiffness
# --------------------------------------------------------------------------

def barge_mass_distribution(barge, rho=PAPER_D["rho"]):
    """Longitudinal mass distribution reproducing the barge's mass, G and three radii of gyration.

    Paper D gives no mass distribution (needed for the bending moment of
    Figs. 6, 12-14).  Assumed: every cross-section carries its mass at
    (y, z) = (0, z_G) with r.m.s. spreads s_y, s_z fitted to the radii,
    s_y^2 = (i_x^2 + i_z^2 - i_y^2)/2, s_z^2 = (i_x^2 + i_y^2 - i_z^2)/2;
    along x the mass is uniform, except a fraction f moved to the two end
    tenths of the length (if i_y exceeds the uniform value) or to the middle
    fifth (if below) so that the longitudinal spread r^2 = i_y^2 - s_z^2 is
    met exactly.

    Parameters
    ----------
    barge : Barge
    rho : float
        kg/m^3; the mass is rho V.

    Returns
    -------
    seaload.motions.MassDistribution
        Checked against ``barge.mass_model(rho)`` (mass and G).

    Raises
    ------
    ValueError
        If the radii cannot be met by such a distribution.
    """
    from ...motions import MassDistribution, SegmentMass

    kx, ky, kz = (float(v) for v in barge.radii_of_gyration)
    sy2, sz2, r2 = (kx**2 + kz**2 - ky**2) / 2, (kx**2 + ky**2 - kz**2) / 2, (ky**2 + kz**2 - kx**2) / 2
    if min(sy2, sz2, r2) < 0:
        raise ValueError(f"radii of gyration {barge.radii_of_gyration} violate the triangle inequality of a body")
    length, mass, zg = barge.length, rho * barge.volume, barge.center_of_gravity[2]
    half = length / 2
    uniform = length**2 / 12
    section = dict(y=0.0, z=zg, section_radii=(float(np.sqrt(sy2)), float(np.sqrt(sz2))))
    if r2 >= uniform:
        e = PAPER_D["end_fraction_length"] * length
        f = (r2 - uniform) / ((half - e / 2) ** 2 + e**2 / 12 - uniform)
        pieces = [(-half, -half + e), (half - e, half)]
    else:
        c = PAPER_D["centre_fraction_length"] * length
        f = (uniform - r2) / (uniform - c**2 / 12)
        pieces = [(-c / 2, c / 2)]
    if not 0 <= f <= 1:
        raise ValueError(f"the radius of gyration i_y = {ky} m cannot be met (fraction {f:.3g} moved)")
    elements = [SegmentMass(a, b, f * mass / len(pieces), **section) for a, b in pieces if f > 0]
    if f < 1:
        elements.append(SegmentMass(-half, half, (1 - f) * mass, **section))
    return MassDistribution(elements, mass_model=barge.mass_model(rho))



def stated_mass_numbers(barge, figure):
    """Ours for paper D's stated KG and radii of gyration of ``figure`` (keys of :mod:`seaload.papers.stated`).

    Those of the mass distribution the loads and motions use (:func:`barge_mass_distribution`): G above the
    keel (m) and the radii of gyration about G (m), keyed ``"<figure> KG"``, ``"<figure> i_x"`` ... ``i_z``.
    """
    md = barge_mass_distribution(barge)
    _, g_point, _ = md.total()
    return {f"{figure} KG": float(g_point[2]) + barge.draft,
            **dict(zip((f"{figure} i_x", f"{figure} i_y", f"{figure} i_z"), md.radii_of_gyration()))}


def barge_stiffness(barge, rho=PAPER_D["rho"], g=PAPER_D["g"]):
    """Hydrostatic-plus-gravity stiffness of the free-floating box about the waterline origin (closed form)."""
    length, beam, draft = barge.length, barge.beam, barge.draft
    return hydrostatic_stiffness(
        waterplane_area=length * beam, waterplane_center=(0.0, 0.0),
        waterplane_inertia=(length * beam**3 / 12, beam * length**3 / 12, 0.0), displaced_volume=barge.volume,
        center_of_buoyancy=(0.0, 0.0, -draft / 2), mass=rho * barge.volume,
        center_of_gravity=barge.center_of_gravity, rho=rho, g=g)


def _roll_damping(ds, fraction, m, c):
    """Additional linear roll damping (fraction of critical) as :func:`seaload.motions.rao` wants it."""
    if not fraction:
        return None
    return critical_damping_fraction(ds, "Roll", fraction, inertia_matrix=m, hydrostatic_stiffness=c)


# --------------------------------------------------------------------------
#  Bodies and frequencies
# --------------------------------------------------------------------------

def barge_body(barge, *, panel_size, water_depth=np.inf, symmetric=True):
    """Capytaine body of the barge (:func:`~seaload.bem3d.box_barge`, lid, dofs about (0, 0, 0)).

    Parameters
    ----------
    barge : Barge
    panel_size : float
        Largest panel edge, m.  The hull's x nodes include x = 0, so the
        midship cut lies on panel edges.
    water_depth : float
        m (checked against the draft).
    symmetric : bool
        Keep Capytaine's two reflection symmetries (4 x faster); False gives a
        plain mesh, as :mod:`seaload.drift` requires.

    Notes
    -----
    The mesh does not depend on the depth: bodies are built once per
    (barge, panel_size, symmetric) and reused (building and cleaning a mesh
    takes about a second), so they must not be modified.
    """
    if not float(water_depth) > barge.draft:
        raise ValueError(f"water_depth = {water_depth} m is not deeper than the draft {barge.draft} m")
    return _built_body(barge, gap_resolved_panel_size(barge, panel_size, water_depth), bool(symmetric))


def gap_resolved_panel_size(barge, panel_size, water_depth):
    """``panel_size``, or less where the gap under the keel needs it (m).

    Panels no larger than :data:`~seaload.bem3d.solve.MAX_PANEL_OVER_CLEARANCE` times the under-keel
    clearance d - h: at d/h = 1.5 (paper D's charts, a 2.5 m gap) 3.33 m panels put the heave added mass
    1.4 % and the damping 2.1 % below their 1.67 m values, 2.5 m panels 0.2 % and 0.5 %.
    """
    clearance = float(water_depth) - barge.draft
    return float(min(float(panel_size), MAX_PANEL_OVER_CLEARANCE * clearance))


@functools.lru_cache(maxsize=8)
def _built_body(barge, panel_size, symmetric):
    import capytaine as cpt

    body = box_barge(barge.length, barge.beam, barge.draft, panel_size=panel_size)
    if symmetric:
        return body
    return cpt.FloatingBody(mesh=body.mesh.merged(), lid_mesh=body.lid_mesh.merged(),
                            dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)), name=body.name)


def omega_from_ka(ka, half_beam, water_depth=np.inf, g=PAPER_D["g"]):
    """Angular frequency (rad/s) of the waves of wavenumber k = ka / a in depth d: omega^2 = g k tanh(kd).

    Paper D's abscissa ka (a the half-beam) through :func:`seaload.waves.angular_frequency`.
    """
    return angular_frequency(np.asarray(ka, float) / half_beam, water_depth, g)


# --------------------------------------------------------------------------
#  First-order responses with midship loads (Figs. 5-6, 12-14)
# --------------------------------------------------------------------------

_COEFFICIENTS = ("added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force", "excitation_force")


def _motions(ds, mass_distribution, stiffness, roll_damping_fraction):
    """(inertia matrix, RAO) about (0, 0, 0) with the distribution's inertia, so that the loads balance."""
    m = mass_distribution.inertia_matrix((0.0, 0.0, 0.0))
    xi = rao(ds, inertia_matrix=m, hydrostatic_stiffness=stiffness,
             additional_damping=_roll_damping(ds, roll_damping_fraction, m, stiffness))
    return m, xi


def _responses_3d(barge, omega, wave_direction, *, water_depth, panel_size, rho, g, roll_damping_fraction):
    from ...loads import Cut, internal_loads, restoring_stiffness, solve_pressures

    body = barge_body(barge, panel_size=panel_size, water_depth=water_depth)
    pressures = solve_pressures(body, omega, wave_direction, water_depth=water_depth, rho=rho, g=g,
                                solver=make_solver(body=body, water_depth=water_depth))
    md = barge_mass_distribution(barge, rho)
    c = restoring_stiffness(pressures, md)
    m, xi = _motions(pressures, md, c, roll_damping_fraction)
    # side "-": the aft half; the beam stress resultant at midship (My > 0 hogging), moments about (0, 0, 0)
    loads = internal_loads(pressures, xi, md, Cut("x", 0.0), side="-")
    out = _index_coords_only(pressures[list(_COEFFICIENTS)])
    out = out.drop_vars([v for v in ("face", "xyz", "face_vertex") if v in out.coords])
    out["inertia_matrix"] = m
    out["hydrostatic_stiffness"] = c
    out["RAO"] = xi
    out["internal_load"] = _index_coords_only(loads)
    out.attrs = {"nb_hull_panels": int(body.mesh.nb_faces), "nb_lid_panels": int(body.lid_mesh.nb_faces),
                 "panel_size": float(panel_size)}
    return out


def _responses_strip(barge, omega, wave_direction, *, water_depth, panel_size, rho, g, roll_damping_fraction):
    """Paper D's strip theory (:func:`seaload.strip.strip_theory`, loads by :mod:`seaload.loads.strip`).

    The rectangular section is panelled with :data:`STRIP_SECTION_PANELS`
    panels and the hull cut into :data:`STRIP_STATIONS` strips (``panel_size``
    is the 3D mesh's and is not used); same mass distribution and midship cut
    as the 3D route.
    """
    try:
        from ...loads import strip as strip_loads
        from ...strip import prismatic, strip_theory
    except ImportError as exc:
        raise NotImplementedError(
            f"method 'strip' needs seaload.strip.strip_theory and seaload.loads.strip: {exc}") from exc
    from ...loads import Cut
    from ...sections.geometry import rectangle

    hull = prismatic(rectangle(barge.beam, barge.draft, n_panels=STRIP_SECTION_PANELS), barge.length, STRIP_STATIONS)
    ds, sectional = strip_theory(hull, omega, wave_direction, water_depth=water_depth, rho=rho, g=g,
                                 return_sectional=True)
    md = barge_mass_distribution(barge, rho)
    c = strip_loads.restoring_stiffness(hull, md, rho=rho, g=g)
    m, xi = _motions(ds, md, c, roll_damping_fraction)
    out = _index_coords_only(ds[list(_COEFFICIENTS)])
    out["inertia_matrix"], out["hydrostatic_stiffness"], out["RAO"] = m, c, xi
    loads = strip_loads.internal_loads(hull, sectional, xi, md, Cut("x", 0.0), side="-")
    out["internal_load"] = _index_coords_only(loads)
    out.attrs = {"strip_stations": STRIP_STATIONS, "strip_section_panels": STRIP_SECTION_PANELS}
    return out


def _index_coords_only(obj):
    """``obj`` without its non-index coordinates (so that the methods' results concatenate)."""
    return obj.drop_vars([v for v in obj.coords if v not in obj.dims])


#: strip-theory discretisation (rectangular section panels, strips along the length)
STRIP_SECTION_PANELS = 60
STRIP_STATIONS = 24


_SOLVERS = {"3d": _responses_3d, "strip": _responses_strip}


def _check_methods(methods):
    methods = [methods] if isinstance(methods, str) else list(methods)
    unknown = [m for m in methods if m not in METHODS]
    if unknown or not methods:
        raise ValueError(f"methods must be a non-empty subset of {METHODS}, got {methods!r}")
    return methods


def _by_solver(parts, methods):
    out = xr.concat(parts, dim="solver", coords="different", compat="equals", join="outer",
                    combine_attrs="drop_conflicts")
    out = out.assign_coords(solver=list(methods))
    out["solver"].attrs = {"long_name": "Method (3d: Capytaine panel method; strip: strip theory)", "units": "1"}
    return out


def barge_responses(barge, omega, wave_direction=(0.0,), *, water_depth, panel_size, methods=("3d",),
                    rho=PAPER_D["rho"], g=PAPER_D["g"], roll_damping_fraction=PAPER_D["roll_damping_fraction"]):
    """Coefficients, excitation, RAOs and midship sectional loads of a paper D barge.

    Parameters
    ----------
    barge : Barge
    omega : array_like
        rad/s.
    wave_direction : array_like
        rad (0: head seas along +x, the paper's alpha = 0).
    water_depth : float
        m (``np.inf`` deep).
    panel_size : float
        Largest panel edge of the 3D mesh, m.
    methods : sequence of {"3d", "strip"}
        One entry of the ``solver`` dimension each.
    rho, g : float
    roll_damping_fraction : float
        Additional linear roll damping as a fraction of critical.

    Returns
    -------
    xarray.Dataset
        On (solver, omega, ...): Capytaine's ``added_mass``,
        ``radiation_damping``, ``excitation_force`` (...) about (0, 0, 0);
        ``RAO`` (m/m, rad/m); ``internal_load`` at midship x = 0 on
        (omega, wave_direction, load), the load on the aft half from the
        fore half, body axes, moments about (0, 0, 0): ``Fz`` vertical shear
        (N/m), ``Mx`` torsion, ``My`` vertical bending (N m/m, > 0 hogging);
        coordinates ``wavenumber`` and ``ka`` (a the half-beam).

    Raises
    ------
    ValueError
        Unknown method, or k d < :data:`MIN_KD` in finite depth.
    """
    methods = _check_methods(methods)
    omega = np.atleast_1d(np.asarray(omega, float))
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    check_kd(omega, water_depth, g)
    parts = [_SOLVERS[m](barge, omega, beta, water_depth=water_depth, panel_size=panel_size, rho=rho, g=g,
                         roll_damping_fraction=roll_damping_fraction) for m in methods]
    out = _by_solver(parts, methods)
    k = wavenumber(omega, water_depth, g=g)
    out = out.assign_coords(wavenumber=("omega", k), ka=("omega", k * barge.half_beam), water_depth=float(water_depth))
    out["ka"].attrs = {"long_name": "ka (a half-beam)", "units": "1"}
    out["internal_load"].attrs.update({"long_name": "Midship sectional load per unit wave amplitude",
                                       "units": "N/m (forces), N m/m (moments)"})
    out.attrs.update(rho=float(rho), g=float(g), water_depth=float(water_depth))
    return finalize_dataset(out, method="+".join(methods), parameters={
        "barge": barge.parameters(), "omega": omega, "wave_direction": beta, "water_depth": float(water_depth),
        "panel_size": float(panel_size), "methods": methods, "rho": rho, "g": g,
        "roll_damping_fraction": roll_damping_fraction, "mass_distribution": _mass_assumptions()})


def _mass_assumptions():
    return {k: PAPER_D[k] for k in ("radii_about", "end_fraction_length", "centre_fraction_length")}


# --------------------------------------------------------------------------
#  Motions and mean drift forces (Figs. 7-8, 15-16)
# --------------------------------------------------------------------------

def barge_drift(barge, omega, wave_direction, *, water_depth, panel_size, drift_methods=("near_field", "far_field"),
                near_field_wave_direction=None, middle_field_n_theta=None, rho=PAPER_D["rho"], g=PAPER_D["g"],
                roll_damping_fraction=PAPER_D["roll_damping_fraction"]):
    """Motions and mean drift forces of a free-floating paper D barge (3D, :mod:`seaload.drift`).

    One first-order Capytaine solve (direct method, plain mesh with lid)
    gives the coefficients, the RAOs and the far field (momentum flux,
    Maruo-Newman; paper D Figs. 15-16) and middle field (control cylinder);
    the near field (pressure integration, Pinkster; paper D Fig. 8) uses an
    indirect solve of the same problems with the same RAOs.

    Parameters
    ----------
    barge : Barge
    omega : array_like
        rad/s.
    wave_direction : array_like
        rad.
    water_depth : float
        m.
    panel_size : float
        Largest panel edge, m.
    drift_methods : sequence of {"near_field", "far_field", "middle_field"}
        Drift routes (:mod:`seaload.drift`).  The first-order solution is
        Capytaine's direct method (coefficients, RAOs, far and middle field);
        the near field adds an indirect-method solve of the same problems
        (its hull velocities come from the sources, more accurate than from
        the direct panel potentials: tests/test_drift_routes.py) and uses the
        same RAOs.
    near_field_wave_direction : array_like, optional
        The directions (a subset of ``wave_direction``, rad) at which the
        near field is evaluated (default all): it costs a second solve and
        about one velocity evaluation of the whole mesh per frequency and
        direction.  Elsewhere its values are NaN.
    middle_field_n_theta : int, optional
        Directions on the middle field's control cylinder
        (:func:`seaload.drift.middle_field_drift`; default its own).
    rho, g, roll_damping_fraction : float

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``radiation_damping``, ``excitation_force``, ``RAO``
        (omega, wave_direction, radiating_dof) and ``drift_force`` on
        (drift_method, omega, wave_direction, influenced_dof = Surge, Sway,
        Yaw), N/m^2 and N m/m^2 per unit wave amplitude squared, yaw about
        the origin; coordinates ``wavenumber``, ``ka``.
    """
    from ... import drift

    omega = np.atleast_1d(np.asarray(omega, float))
    beta = np.atleast_1d(np.asarray(wave_direction, float))
    routes = ("near_field", "far_field", "middle_field")
    unknown = [m for m in drift_methods if m not in routes]
    if unknown or not drift_methods:
        raise ValueError(f"drift_methods must be a non-empty subset of {routes}, got {drift_methods!r}")
    check_kd(omega, water_depth, g)
    body = barge_body(barge, panel_size=panel_size, water_depth=water_depth, symmetric=False)
    sol = drift.solve_first_order(body, omega, beta, water_depth=water_depth, rho=rho, g=g,
                                  solver=make_solver(method="direct", body=body, water_depth=water_depth))
    m = inertia_matrix(barge.mass_model(rho))
    c = barge_stiffness(barge, rho, g)
    damping = _roll_damping(sol.dataset, roll_damping_fraction, m, c)
    xi = drift.motion_rao(sol, inertia_matrix=m, hydrostatic_stiffness=c, additional_damping=damping)
    forces = []
    for name in drift_methods:
        if name == "far_field":
            forces.append(drift.far_field_drift(sol, xi).drift_force)
            continue
        if name == "middle_field":
            forces.append(drift.middle_field_drift(sol, xi, n_theta=middle_field_n_theta).drift_force)
            continue
        nf_beta, sub_xi = beta, xi
        if near_field_wave_direction is not None:
            idx = [int(np.argmin(abs(beta - b))) for b in np.atleast_1d(near_field_wave_direction)]
            if not np.allclose(beta[idx], near_field_wave_direction):
                raise ValueError(f"near_field_wave_direction {near_field_wave_direction} not in {beta}")
            nf_beta, sub_xi = beta[idx], xi.isel(wave_direction=idx)
        sources = drift.solve_first_order(body, omega, nf_beta, water_depth=water_depth, rho=rho, g=g,
                                          solver=make_solver(method="indirect", body=body, water_depth=water_depth))
        forces.append(drift.near_field_drift(sources, sub_xi).drift_force)
    out = sol.dataset[["added_mass", "radiation_damping", "excitation_force"]]
    for dim in ("radiating_dof", "influenced_dof"):
        out[dim] = out[dim].astype(str)
    out = out.drop_vars([v for v in out.coords if v not in ("omega", "wave_direction", "radiating_dof", "influenced_dof")])
    out["RAO"] = xi.assign_coords(radiating_dof=[str(d) for d in xi.radiating_dof.values])
    drift_da = xr.concat(forces, dim="drift_method", coords="minimal", compat="override", join="outer").assign_coords(
        drift_method=list(drift_methods))
    out = xr.merge([out, drift_da.drop_vars("wavenumber", errors="ignore").rename(influenced_dof="drift_dof")],
                   compat="override")
    out["drift_force"].attrs.update({"moment_point": "[0.0, 0.0]"})
    k = wavenumber(omega, water_depth, g=g)
    out = out.assign_coords(wavenumber=("omega", k), ka=("omega", k * barge.half_beam), water_depth=float(water_depth))
    out["ka"].attrs = {"long_name": "ka (a half-beam)", "units": "1"}
    out.attrs = {"rho": float(rho), "g": float(g), "water_depth": float(water_depth),
                 "nb_hull_panels": int(body.mesh.nb_faces), "nb_lid_panels": int(body.lid_mesh.nb_faces)}
    return finalize_dataset(out, method="3d", parameters={
        "barge": barge.parameters(), "omega": omega, "wave_direction": beta, "water_depth": float(water_depth),
        "panel_size": float(panel_size), "drift_methods": list(drift_methods), "middle_field_n_theta": middle_field_n_theta,
        "rho": rho, "g": g, "roll_damping_fraction": roll_damping_fraction})


def drift_figure_curves(motion_headings_deg=(0.0, 90.0), drift_headings_deg=(45.0, 90.0)):
    """``curves(ds)`` for :func:`seaload.grids.resolve_peaks` on a :func:`barge_drift` dataset: the curves of
    D-F7 (|RAO| of surge, heave, pitch in head seas; heave, roll in beam seas) and D-F8 (the horizontal drift
    forces and yaw moment of every route, at the drift headings)."""
    def curves(ds):
        xi = abs(ds.RAO)
        beta = ds.wave_direction.values

        def at(alpha):
            i = int(np.argmin(abs(beta - np.radians(alpha))))
            return i if abs(beta[i] - np.radians(alpha)) < 1e-9 else None

        out = []
        for alpha in motion_headings_deg:
            i = at(alpha)
            dofs = ("Surge", "Heave", "Pitch") if abs(alpha) < 1e-9 else ("Sway", "Heave", "Roll")
            if i is not None:
                out.append(xi.isel(wave_direction=i).sel(radiating_dof=list(dofs)).rename(f"RAO_{alpha:g}"))
        for alpha in drift_headings_deg:
            i = at(alpha)
            if i is not None:
                dofs = ["Sway"] if abs(alpha - 90.0) < 1e-9 else list(ds.drift_force.drift_dof.values)
                out.append(abs(ds.drift_force.isel(wave_direction=i).sel(drift_dof=dofs)).rename(f"drift_{alpha:g}"))
        return out

    return curves


def depth_series(study, barge, water_depths, *, ka=None, omega=None, g=PAPER_D["g"], refine=None, **kwargs):
    """Run ``study`` (:func:`barge_responses` or :func:`barge_drift`) for several water depths, stacked on ``water_depth``.

    Give either ``omega`` (rad/s, the same at every depth: Figs. 7-8) or
    ``ka`` (the same ka grid at every depth, omega varying: Figs. 12-16, whose
    results are then on a ``ka`` dimension with ``omega`` on (water_depth, ka)).
    ``kwargs`` go to ``study`` (wave_direction, panel_size, methods, ...).

    ``refine``: None, or the keyword arguments of :func:`seaload.grids.resolve_peaks` (``max_points``,
    ``curves``, ...): each depth's grid is then refined from ``omega`` / ``ka`` around the peaks of its
    curves, the depths stacked with an outer join (NaN where a depth was not solved), and
    ``attrs["grid_refinement"]`` records ``{"groups": {depth: record}}``.
    """
    if (ka is None) == (omega is None):
        raise ValueError("give exactly one of ka or omega")

    def one(d, x):
        w = x if ka is None else omega_from_ka(x, barge.half_beam, d, g)
        ds = study(barge, w, water_depth=float(d), g=g, **kwargs).drop_vars("water_depth")
        if ka is not None:
            ds = ds.assign_coords(ka=("omega", np.asarray(x, float))).swap_dims(omega="ka").reset_coords("omega")
            ds = ds.set_coords("omega").drop_vars("wavenumber")
        return ds

    parts, records = [], {}
    for d in progress(water_depths, f"{getattr(study, '__name__', 'study')} over depth", unit="depths"):
        if refine is None:
            parts.append(one(d, omega if ka is None else ka))
            continue
        ds = resolve_peaks(lambda x, d=d: one(d, x), omega if ka is None else ka,
                           dim="omega" if ka is None else "ka", **refine)
        records[f"{float(d):g}"] = json.loads(ds.attrs.pop("grid_refinement"))
        parts.append(ds)
    out = xr.concat(parts, dim="water_depth", coords="different", compat="equals", join="outer",
                    combine_attrs="drop_conflicts")
    out = out.assign_coords(water_depth=np.asarray(water_depths, float),
                            depth_over_half_beam=("water_depth", np.asarray(water_depths, float) / barge.half_beam))
    out["water_depth"].attrs = {"long_name": "Water depth", "units": "m"}
    out["depth_over_half_beam"].attrs = {"long_name": "Water depth / half-beam d/a", "units": "1"}
    parameters, method = combined_provenance({f"water_depth={float(d):g}": p for d, p in zip(water_depths, parts)})
    out = finalize_dataset(out, method=method, parameters=parameters)
    if records:
        out.attrs["grid_refinement"] = json.dumps({"groups": records})
    return out


# --------------------------------------------------------------------------
#  Paper D's non-dimensional forms
# --------------------------------------------------------------------------

def _n_rotations(*dofs):
    return sum(RIGID_BODY_DOFS.index(str(d)) >= 3 for d in dofs)


def _length_powers(coord, length):
    return xr.DataArray([length ** _n_rotations(d) for d in coord.values], dims=coord.dims, coords={coord.name: coord})


def chart_coefficients(ds, barge, *, rho=PAPER_D["rho"], g=PAPER_D["g"]):
    """Paper D's non-dimensional forces and coefficients (Figs. 9-11, CASES.md §D.4), l the half-length.

    f_k = F_k / (rho g 2a l^p), a_kj / (rho V l^q), b_kj / (rho V l^q sqrt(g/l)), per unit wave amplitude,
    p = 1 for forces, 2 for moments (about the waterline origin), q the number of rotation indices
    (0, 1 or 2); V = 2l 2a h.  The damping scale sqrt(g/l) is the reading of the OCR "pV7L" in CASES.md.

    Returns
    -------
    xarray.Dataset
        ``excitation_force`` (complex), ``added_mass``, ``radiation_damping``, all dimensionless.
    """
    l, a, v = barge.half_length, barge.half_beam, barge.volume
    out = xr.Dataset()
    out["excitation_force"] = ds.excitation_force / (rho * g * 2 * a * l * _length_powers(ds.influenced_dof, l))
    scale = rho * v * _length_powers(ds.influenced_dof, l) * _length_powers(ds.radiating_dof, l)
    out["added_mass"] = ds.added_mass / scale
    out["radiation_damping"] = ds.radiation_damping / (scale * np.sqrt(g / l))
    for name, text in (("excitation_force", "f_k = F_k / (rho g 2a l^p), p = 1 (forces), 2 (moments)"), ("added_mass", "a_kj / (rho V l^q)"),
                       ("radiation_damping", "b_kj / (rho V l^q sqrt(g/l))")):
        out[name].attrs = {"long_name": text, "units": "1"}
    return out


def load_coefficients(loads, barge, *, rho=PAPER_D["rho"], g=PAPER_D["g"]):
    """Sectional loads in paper D's form: forces / (rho g a^2), moments / (rho g a^3) (Figs. 6, 12-14), a the half-beam."""
    a = barge.half_beam
    names = loads["load"]  # (not loads.load: DataArray.load() is a method)
    powers = xr.DataArray([2 if str(n).startswith("F") else 3 for n in names.values], dims="load",
                          coords={"load": names})
    out = loads / (rho * g * a**powers)
    out.attrs = {"long_name": "Q / (rho g a^2), M / (rho g a^3) per unit wave amplitude", "units": "1"}
    return out


def drift_coefficients(drift_force, barge, *, rho=PAPER_D["rho"], g=PAPER_D["g"]):
    """Mean drift loads in paper D's form: F / (1/2 rho g a), M_z / (1/2 rho g a^2), per unit amplitude squared (Figs. 8, 15-16)."""
    a = barge.half_beam
    dim = "drift_dof" if "drift_dof" in drift_force.dims else "influenced_dof"
    powers = xr.DataArray([2 if d == "Yaw" else 1 for d in drift_force[dim].values], dims=dim,
                          coords={dim: drift_force[dim]})
    out = drift_force / (0.5 * rho * g * a**powers)
    out.attrs = {"long_name": "f^(2) = F / (1/2 rho g a A^2), M / (1/2 rho g a^2 A^2)", "units": "1"}
    return out


# --------------------------------------------------------------------------
#  Design charts (Figs. 9-11): the solver of seaload.sweep
# --------------------------------------------------------------------------

def design_chart_case(length_over_half_beam, depth_over_draft, *, ka, wave_direction, half_beam=20.0,
                      half_beam_over_draft=4.0, panel_size=2.5, rho=PAPER_D["rho"], g=PAPER_D["g"]):
    """One barge of paper D's design charts: non-dimensional forces and coefficients on a ka grid.

    The solver of :func:`seaload.sweep.sweep` for Figs. 9-11 (module level,
    so that dask can pickle it): one Capytaine solve (symmetric mesh) of the
    barge 2l x 2a x h, l = (l/a) a, h = a / (a/h), in d = (d/h) h.

    Parameters
    ----------
    length_over_half_beam : float
        l/a.
    depth_over_draft : float
        d/h (> 1).
    ka : list of float
        Wavenumbers times the half-beam (the same grid for every depth).
    wave_direction : list of float
        rad.
    half_beam : float
        a, m (the charts are non-dimensional; 20 m is the paper's barge beam).
    half_beam_over_draft : float
        a/h (paper: 4).
    panel_size : float
        Largest panel edge, m.

    Returns
    -------
    xarray.Dataset
        :func:`chart_coefficients` on (ka, wave_direction, influenced_dof,
        radiating_dof), with ``omega`` on ka; NaN where k d < :data:`MIN_KD`
        (not solved: below the validated range of the finite-depth Green function).
    """
    draft = half_beam / half_beam_over_draft
    depth = float(depth_over_draft) * draft
    barge = Barge(length=2 * length_over_half_beam * half_beam, beam=2 * half_beam, draft=draft, kg=draft,
                  radii_of_gyration=(0.0, 0.0, 0.0), name=f"chart l/a={length_over_half_beam:g}")
    ka = np.asarray(ka, float)
    solved = ka / half_beam * depth >= MIN_KD
    if not np.any(solved):
        raise ValueError(f"every ka has k d < {MIN_KD} in d/h = {depth_over_draft}")
    omega = omega_from_ka(ka, half_beam, depth, g)
    body = barge_body(barge, panel_size=panel_size, water_depth=depth)
    ds = solve_body(body, omega[solved], wave_direction, water_depth=depth, rho=rho, g=g)
    for dim in ("radiating_dof", "influenced_dof"):
        ds[dim] = ds[dim].astype(str)
    out = chart_coefficients(ds, barge, rho=rho, g=g).reindex(omega=omega)
    out = out.assign_coords(ka=("omega", ka)).swap_dims(omega="ka").reset_coords("omega")
    out = out.drop_vars([v for v in out.coords if v not in ("ka", "wave_direction", "radiating_dof", "influenced_dof")])
    out = out.set_coords("omega")
    out["omega"].attrs = {"long_name": "Angular frequency", "units": "rad/s"}
    out["ka"].attrs = {"long_name": "ka (a half-beam)", "units": "1"}
    out.attrs = {"nb_hull_panels": int(body.mesh.nb_faces),
                 "panel_size": gap_resolved_panel_size(barge, panel_size, depth), "method": "3d"}
    return out


_DOF_NUMBER = {d: i + 1 for i, d in enumerate(RIGID_BODY_DOFS)}

#: (wave direction in degrees, dof) of the exciting-force panels of the design charts
CHART_FORCES = ((0.0, "Surge"), (0.0, "Heave"), (0.0, "Pitch"), (45.0, "Sway"), (45.0, "Roll"), (45.0, "Yaw"),
                (90.0, "Sway"), (90.0, "Heave"), (90.0, "Roll"))

#: The real and imaginary parts paper D draws (D-F10a-e, CASES.md D.4): (heading alpha deg, dofs); the
#: components that vanish by the barge's symmetry at that heading are left out.
CHART_PARTS = {0.0: ("Surge", "Heave", "Pitch"), 45.0: ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"),
               90.0: ("Sway", "Heave", "Roll")}


def design_chart_panels(charts, length_over_half_beam, kind, *, limits=False):
    """Panels of paper D's design charts (Figs. 9-11) for one l/a, for :func:`seaload.plotting.curve_panels`.

    Parameters
    ----------
    charts : xarray.Dataset
        :func:`design_chart_case` swept over ``length_over_half_beam`` and
        ``depth_over_draft``.
    length_over_half_beam : float
    kind : {"forces", "parts", "parts45", "parts90", "coefficients"}
        Amplitudes |f_k| at the headings of :data:`CHART_FORCES`; real and
        imaginary parts of the forces of :data:`CHART_PARTS` at alpha = 0, 45 or
        90 deg (Figs. 10a-e; e^{-i omega t} phases, the paper's time convention
        is not stated); the diagonal added masses and damping coefficients a_kk, b_kk.

    limits : bool, default False
        Attach the long-wave limits of :func:`chart_long_wave_limits` to the |f3| and b33 panels.

    Returns
    -------
    list of (title, DataArray) or (title, DataArray, reference)
    """
    ds = charts.sel(length_over_half_beam=length_over_half_beam)
    ref = chart_long_wave_limits(charts, length_over_half_beam) if limits else None

    def with_limit(panel, dof, name):
        return panel + (ref[name],) if ref is not None and dof == "Heave" else panel
    tag = f"l/a = {length_over_half_beam:g}"
    f = ds.excitation_force
    if kind == "forces":
        return [with_limit((f"|f{_DOF_NUMBER[d]}|, α = {a:g}°, {tag}", abs(f.sel(influenced_dof=d).sel(
            wave_direction=np.radians(a), method="nearest"))), d, "f3") for a, d in CHART_FORCES]
    parts = {"parts": 0.0, "parts45": 45.0, "parts90": 90.0}
    if kind in parts:
        alpha = parts[kind]
        at = f.sel(wave_direction=np.radians(alpha), method="nearest")
        return [(f"f{_DOF_NUMBER[d]}{part[0]}, α = {alpha:g}°, {tag}", getattr(at.sel(influenced_dof=d), part[1]))
                for d in CHART_PARTS[alpha] for part in (("R", "real"), ("I", "imag"))]
    if kind == "coefficients":
        return [with_limit((f"{letter}{_DOF_NUMBER[d]}{_DOF_NUMBER[d]}, {tag}", ds[var].sel(influenced_dof=d, radiating_dof=d)),
                           d if letter == "b" else None, "b33")
                for d in RIGID_BODY_DOFS for letter, var in (("a", "added_mass"), ("b", "radiation_damping"))]
    raise ValueError(f"kind must be 'forces', 'parts', 'parts45', 'parts90' or 'coefficients', got {kind!r}")


# --------------------------------------------------------------------------
#  Reading and plotting
# --------------------------------------------------------------------------

#: Reference curves of the long-wave limits are drawn up to this k d (beyond, they are no limit of anything).
LIMIT_KD_MAX = 0.5


def long_wave_limits(ds, *, g=PAPER_D["g"]):
    """The k d -> 0 limits of :mod:`seaload.bem3d.limits` on the grid of a :func:`depth_series`, as reference curves.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`depth_series` over ``omega`` (dimensions ``water_depth``, ``omega``); infinite depths are
        dropped (no long-wave limit there).

    Returns
    -------
    xarray.Dataset
        On (water_depth, omega): ``surge_rao`` (1 / tanh k d, m/m) and ``heave_rao`` (1, m/m), each with a
        ``long_name``; NaN where k d > :data:`LIMIT_KD_MAX`.  (The coefficients' limits are in
        :mod:`seaload.bem3d.limits`.)
    """
    from ...bem3d import limits
    depths = [float(d) for d in ds.water_depth.values if np.isfinite(d)]
    w = ds.omega.values
    rows = {name: [] for name in ("surge_rao", "heave_rao")}
    for d in depths:
        rows["surge_rao"].append(limits.long_wave_surge_rao(w, d, g=g))
        rows["heave_rao"].append(np.ones_like(w))
    coords = {"water_depth": depths, "omega": w}
    texts = {"surge_rao": ("long-wave limit 1/tanh kd", "m/m"), "heave_rao": ("long-wave limit 1", "m/m")}
    kd = np.array([wavenumber(w, d, g=g) * d for d in depths])
    out = xr.Dataset({name: (("water_depth", "omega"), np.where(kd <= LIMIT_KD_MAX, np.array(v), np.nan))
                      for name, v in rows.items()}, coords=coords)
    for name, (text, units) in texts.items():
        out[name].attrs = {"long_name": text, "units": units}
    return out


def chart_long_wave_limits(charts, length_over_half_beam, *, rho=PAPER_D["rho"], g=PAPER_D["g"]):
    """Long-wave limits of paper D's design charts for one l/a, in the charts' form, on (depth_over_draft, ka).

    f3 -> rho g A_wp / (rho g 2a l) = 2 and b33 -> rho omega A_wp^2 / (4 d) / (rho V sqrt(g/l)) with
    A_wp = 4 l a, V = 8 l a h (:mod:`seaload.bem3d.limits`); a and a/h from ``PAPER_D["charts"]``; NaN where
    k d > :data:`LIMIT_KD_MAX`.
    """
    from ...bem3d import limits
    ds = charts.sel(length_over_half_beam=length_over_half_beam)
    a = float(PAPER_D["charts"]["half_beam"])
    draft = a / float(PAPER_D["charts"]["half_beam_over_draft"])
    l = float(length_over_half_beam) * a
    awp, volume = 4 * l * a, 8 * l * a * draft
    b33 = [limits.long_wave_heave_damping(ds.omega.sel(depth_over_draft=r).values, awp, float(r) * draft, rho=rho)
           / (rho * volume * np.sqrt(g / l)) for r in ds.depth_over_draft.values]
    out = xr.Dataset({"b33": (("depth_over_draft", "ka"), np.array(b33))},
                     coords={"depth_over_draft": ds.depth_over_draft.values, "ka": ds.ka.values})
    out["f3"] = xr.full_like(out["b33"], limits.long_wave_heave_force(awp, rho=rho, g=g) / (rho * g * 2 * a * l))
    kd = out.ka / a * out.depth_over_draft * draft
    out = out.where(kd <= LIMIT_KD_MAX)
    out["b33"].attrs = {"long_name": "long-wave limit ρωA_wp²/(4d)", "units": "1"}
    out["f3"].attrs = {"long_name": "long-wave limit ρgA_wp", "units": "1"}
    return out
