"""Paper A shallow-draft case workflows (notebook ``A_shallow_draft_barges``): build plan, hull and mass model, run each method, compare with full 3D.

Wu & Price (1986), paper A of the workbook, §3 and Figs. 1-4 (CASES.md A-F1..A-F4):

* A-F1: pitch RAO of the 2.4 x 0.8 x 0.105 m barge, head seas;
* A-F2: roll of a twin-pontoon semi-submersible in transit, beam seas;
* A-F3: surge of the triangular jack-up deck 108 x 124.6 x 3.05 m against the wave period;
* A-F4: surge, heave and roll of the 3.0 x 0.75 x 0.0159 m barge at paper A's
  headings beta = 90, 120 and 180 deg.

Each case (:func:`paper_a_case`) is solved by :func:`compare_methods` with the
methods of the paper and the full-3D reference on the same hull:

* ``"3D"``: full 3D Capytaine (:func:`seaload.bem3d.solve_body`) on the true
  wetted surface with an irregular-frequency lid, RAOs of the coupled 6-dof
  equations (:func:`seaload.motions.rao`);
* ``"shallow 3D"``: the flat-plate theory on S_0
  (:func:`seaload.shallow.shallow_draft_3d`), motions by eqs. 18-19
  (:func:`seaload.shallow.shallow_draft_rao`);
* ``"shallow strip"``: the 2D flat-strip theory integrated along the length
  (:func:`seaload.shallow.shallow_draft_strip`, rectangular barges only), eqs. 18-19.

Every value the paper leaves out (mass properties, the semi-submersible's
geometry, water depths) is in :data:`PAPER_A`, the one place the notebook
reads them from.  Results carry a ``method`` dimension; select with
``ds.sel({"method": "3D"})`` (``ds.sel(method=...)`` is xarray's fill-method
keyword).  Cost: ``unknowns`` (a coordinate on ``method``: panels of S_0, of
the hull plus lid, or of the strip's flat contour C_0) and CPU seconds per
frequency in ``attrs`` (:data:`seaload.progress.TIMING_ATTR`, machine-dependent: drop it with
:func:`seaload.progress.without_timings` before saving, so that the same inputs give the same
bytes).

Conventions: Capytaine's (SI, radians, e^{-i omega t}, z up from the mean free
surface, wave_direction = direction of propagation from +x towards +y; dofs
about the waterline origin).  Paper A's heading beta is converted once, by
:func:`wave_direction_from_paper_a`.
"""

import logging
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from ...bem3d import box_barge, clustered_box_barge, semi_submersible, solve_body, triangular_deck
from ...constants import DEFAULTS
from ...io import finalize_dataset
from ...motions import MassModel, inertia_matrix, natural_frequency, rao
from ...progress import TIMING_ATTR, timed
from ...waves import angular_frequency, wavenumber
from ...shallow.plan import plan_rectangle, plan_triangle, twin_pontoons
from ...shallow.plate3d import shallow_draft_3d, shallow_draft_rao
from ...shallow.strip2d import shallow_draft_strip

LOG = logging.getLogger(__name__)

__all__ = [
    "PAPER_A", "METHODS", "ShallowCase", "paper_a_case", "wave_direction_from_paper_a",
    "paper_a_omega", "compare_methods", "response", "accuracy",
    "plot_case", "beam_over_draft_study", "beam_over_draft_differences", "plot_beam_over_draft", "RESONANT_DOFS",
]

#: Paper A Figs. 1-4 inputs, as stated (OCR, CASES.md §A) and as assumed where the paper is silent.
PAPER_A = {
    # A-F1: Brown, Eatock Taylor & Patel (1983) barge; L, B, h stated.  Assumed (not in paper A): free floating,
    # G on the waterline above the centre of flotation, k_xx = 0.375 B, k_yy = L / 4, k_zz = 0.62 m
    # (the values of tests/test_shallow.py and benchmarks/paper_a.py).
    "F1": {"length": 2.4, "beam": 0.8, "draft": 0.105, "radii_of_gyration": (0.3, 0.6, 0.62),
           # the issue's B/h sweep of the same plan (draft B / ratio, mass rho V, the same radii of gyration)
           "beam_over_draft": (8.0, 16.0, 32.0)},
    # A-F2: Takaki, Arakawa & Tasai (1971) model; paper A's sketch is illegible ("520", "Deck", "R").
    # Assumed: two box pontoons 2.0 x 0.4 x 0.2 m, centrelines 1.2 m apart (overall breadth B = 1.6 m,
    # the B of lambda/B), transit draught 0.05 m (B/h = 8 per pontoon), columns dry; free floating,
    # G on the waterline, radii of gyration 0.5 / 0.6 / 0.7 m (as tests/test_shallow.py).
    "F2": {"pontoon_length": 2.0, "pontoon_beam": 0.4, "pontoon_height": 0.2, "pontoon_spacing": 1.2,
           "draft": 0.05, "radii_of_gyration": (0.5, 0.6, 0.7)},
    # A-F3: equilateral triangle of side 124.6 m (L = 108 m), h = 3.05 m, stated.  Assumed: free floating,
    # G on the waterline at the centroid, radii of gyration of the uniform waterplane,
    # k_xx = k_yy = side / sqrt(24) = 25.4 m, k_zz = side / sqrt(12) = 36.0 m.
    "F3": {"length": 108.0, "beam": 124.6, "draft": 3.05, "radii_of_gyration": (25.43, 25.43, 35.97)},
    # A-F4: Nojiri's barge via ref. 12; L, B, h stated.  Assumed: free floating, G on the waterline,
    # radii by the same rule as A-F1: k_xx = 0.375 B, k_yy = L / 4, k_zz = 0.26 L.
    "F4": {"length": 3.0, "beam": 0.75, "draft": 0.0159, "radii_of_gyration": (0.28125, 0.75, 0.78),
           "paper_headings_deg": (90.0, 120.0, 180.0)},
    # assumed for every case: deep water (no depth is given for the tanks of Figs. 1, 2 and 4 or for
    # Chakrabarti's basin), no viscous damping (B_v = 0, as eq. 19), Capytaine's rho and g
    "water_depth": np.inf,
    "rho": DEFAULTS["rho"],
    "g": DEFAULTS["g"],
}

#: the methods of :func:`compare_methods` (values of the ``method`` coordinate)
METHODS = ("3D", "shallow 3D", "shallow strip")

#: attrs key prefix of the measured CPU seconds per frequency (one per method)
_STYLES = {
    "3D": {"color": "k", "linestyle": "-"},
    "shallow 3D": {"color": "C0", "linestyle": "-", "marker": "o", "markersize": 4, "markerfacecolor": "none"},
    "shallow strip": {"color": "C2", "linestyle": "--"},
}


def wave_direction_from_paper_a(beta_deg):
    """Capytaine ``wave_direction`` (rad) from paper A's heading beta (deg).

    Paper A (like Bishop & Price's Brunel convention) measures beta from the
    bow (+x) to the direction in which the waves travel: 180 deg is head seas
    (waves travelling towards -x), 90 deg beam seas.  Capytaine's
    ``wave_direction`` is the same angle (direction of propagation from +x
    towards +y), in radians; so the conversion is only deg -> rad.  For the
    doubly symmetric barges of Figs. 1 and 4 the response amplitudes are the
    same at beta, -beta and 180 deg - beta, so the plotted magnitudes do not
    depend on this reading (CASES.md A-F4 marks it ambiguous); only phases do.
    """
    return np.radians(np.asarray(beta_deg, float))


def paper_a_omega(case, n):
    """The ``n`` frequencies (rad/s, ascending) over which the A notebook plots ``case`` (a :class:`ShallowCase`).

    A-F1: 1.5-8 rad/s (paper A Fig. 1's abscissa); A-F2: lambda/B from 6 to 0.5; A-F3: wave periods
    6-20 s; A-F4: lambda/L from 2.5 to 0.3 (deep water).
    """
    if case.name == "F1":
        return np.linspace(1.5, 8.0, n)
    if case.name == "F3":
        return np.sort(2 * np.pi / np.linspace(6.0, 20.0, n))
    ref, span = (case.beam, (6.0, 0.5)) if case.name == "F2" else (case.length, (2.5, 0.3))
    return np.linspace(*angular_frequency(2 * np.pi / (np.array(span) * ref)), n)


@dataclass(frozen=True)
class ShallowCase:
    """One paper A shallow-draft case: waterplane, draft, mass model and the full-3D hull builder.

    Parameters
    ----------
    name : str
        ``"F1"`` .. ``"F4"``.
    plan : seaload.shallow.PlanForm
        Waterplane (S_0).
    draft : float
        m.
    mass_model : seaload.motions.MassModel
    full_body : callable
        ``panel_size (m) -> capytaine.FloatingBody`` (hull + lid, centre of mass and mass set).
    length, beam : float
        Reference lengths of the abscissae lambda/L and lambda/B, m (B: overall breadth).
    strip : bool
        Whether the 2D strip theory applies (rectangular barge).
    """

    name: str
    plan: object
    draft: float
    mass_model: MassModel
    full_body: object = field(repr=False)
    length: float
    beam: float
    strip: bool = False


def _free_floating(volume, radii, rho):
    return MassModel(mass=rho * volume, center_of_gravity=(0.0, 0.0, 0.0), radii_of_gyration=tuple(radii))


def paper_a_case(figure, *, rho=PAPER_A["rho"]):
    """The :class:`ShallowCase` of paper A's Fig. 1, 2, 3 or 4 with the values of :data:`PAPER_A`.

    Parameters
    ----------
    figure : {"F1", "F2", "F3", "F4"}
    rho : float
        kg/m^3 (mass = rho V, free floating).
    """
    if figure not in ("F1", "F2", "F3", "F4"):
        raise ValueError(f"figure must be one of 'F1', 'F2', 'F3', 'F4', got {figure!r}")
    p = PAPER_A[figure]
    if figure in ("F1", "F4"):
        L, B, h = p["length"], p["beam"], p["draft"]
        mm = _free_floating(L * B * h, p["radii_of_gyration"], rho)
        # A-F4 (B/h = 47): full 3D on the edge-clustered box without a lid (see beam_over_draft_study)
        hull = box_barge if figure == "F1" else clustered_box_barge
        return ShallowCase(figure, plan_rectangle(L, B), h, mm, lambda s: hull(
            L, B, h, panel_size=s, center_of_mass=(0.0, 0.0, 0.0), mass=mm.mass), L, B, strip=True)
    if figure == "F2":
        plan = twin_pontoons(p["pontoon_length"], p["pontoon_beam"], p["pontoon_spacing"])
        h = p["draft"]
        mm = _free_floating(plan.area * h, p["radii_of_gyration"], rho)
        return ShallowCase(figure, plan, h, mm, lambda s: semi_submersible(
            p["pontoon_length"], p["pontoon_beam"], p["pontoon_height"], p["pontoon_spacing"], h, panel_size=s,
            center_of_mass=(0.0, 0.0, 0.0), mass=mm.mass),
            p["pontoon_length"], p["pontoon_spacing"] + p["pontoon_beam"])
    L, B, h = p["length"], p["beam"], p["draft"]
    plan = plan_triangle(L, B)
    mm = _free_floating(plan.area * h, p["radii_of_gyration"], rho)
    return ShallowCase(figure, plan, h, mm, lambda s: triangular_deck(
        L, B, h, panel_size=s, center_of_mass=(0.0, 0.0, 0.0), mass=mm.mass), L, B)


def _rao_3d(case, omega, beta, panel_size, water_depth, rho, g):
    body = case.full_body(panel_size)
    ds, cpu = timed(lambda: solve_body(body, omega, beta, water_depth=water_depth, rho=rho, g=g))
    xi = rao(ds, inertia_matrix=inertia_matrix(case.mass_model))
    lid = 0 if body.lid_mesh is None else body.lid_mesh.nb_faces
    return xi, int(body.mesh.nb_faces + lid), cpu


def _rao_shallow_3d(case, omega, beta, panel_size, water_depth, rho, g):
    ds, cpu = timed(lambda: shallow_draft_3d(case.plan, case.draft, omega, beta, water_depth=water_depth,
                                              panel_size=panel_size, rho=rho, g=g, mass_model=case.mass_model))
    return shallow_draft_rao(ds), int(ds.attrs["nb_panels"]), cpu


def _rao_strip(case, omega, beta, n_panels, water_depth, rho, g):
    ds, cpu = timed(lambda: shallow_draft_strip(case.length, case.beam, case.draft, omega, beta,
                                                 water_depth=water_depth, n_panels=n_panels, rho=rho, g=g,
                                                 mass_model=case.mass_model))
    return shallow_draft_rao(ds), int(n_panels), cpu


def compare_methods(case, omega, wave_direction, *, full_panel_size, shallow_panel_size, strip_panels=None,
                    water_depth=PAPER_A["water_depth"], rho=PAPER_A["rho"], g=PAPER_A["g"]):
    """RAOs of one paper A case by full 3D, the 3D shallow-draft theory and (barges) the 2D strip theory.

    Parameters
    ----------
    case : ShallowCase
        From :func:`paper_a_case`.
    omega : array_like
        rad/s (sorted ascending in the result).
    wave_direction : array_like
        Capytaine's direction of propagation, rad (:func:`wave_direction_from_paper_a`); sorted ascending.
    full_panel_size, shallow_panel_size : float
        Largest panel edge of the full-3D hull (and lid) and of S_0, m.
    strip_panels : int, optional
        Panels on the strip's flat contour C_0; None: no strip theory (it
        needs a rectangular barge, ``case.strip``).
    water_depth, rho, g : float
        m, kg/m^3, m/s^2.

    Returns
    -------
    xarray.Dataset
        ``RAO`` (complex, m/m and rad/m, about the waterline origin) on
        (method, omega, wave_direction, radiating_dof); coordinates
        ``unknowns`` on ``method``, ``period``, ``wavenumber``, ``wavelength``,
        ``wavelength_over_length`` and ``wavelength_over_beam`` (lambda/L,
        lambda/B, L and B of the case) on ``omega``; attrs
        ``cpu_seconds_per_omega_<method>`` (CPU s per frequency, all
        radiation and diffraction problems, machine-dependent),
        ``length``, ``beam``, ``draft``, ``case``.
    """
    omega = np.sort(np.atleast_1d(np.asarray(omega, float)))   # ascending, as Capytaine's datasets
    beta = np.sort(np.atleast_1d(np.asarray(wave_direction, float)))
    runs = [("3D", _rao_3d, full_panel_size), ("shallow 3D", _rao_shallow_3d, shallow_panel_size)]
    if strip_panels is not None:
        if not case.strip:
            raise ValueError(f"case {case.name}: the 2D strip theory needs a rectangular barge")
        runs.append(("shallow strip", _rao_strip, strip_panels))
    parts, unknowns, timings = [], [], {}
    for name, run, res in runs:
        xi, n, cpu = run(case, omega, beta, res, water_depth, rho, g)
        parts.append(xi.drop_attrs())
        unknowns.append(n)
        timings[f"{TIMING_ATTR}_{name.replace(' ', '_')}"] = cpu / omega.size
        LOG.info("%s %s: %d unknowns, %.3g CPU s per frequency", case.name, name, n, cpu / omega.size)
    k = wavenumber(omega, water_depth, g)
    lam = 2 * np.pi / k
    methods = [r[0] for r in runs]
    out = xr.concat(parts, dim="method", coords="minimal", compat="override", join="exact")
    out = out.assign_coords(method=methods, unknowns=("method", unknowns), period=("omega", 2 * np.pi / omega),
                            wavenumber=("omega", k), wavelength=("omega", lam),
                            wavelength_over_length=("omega", lam / case.length),
                            wavelength_over_beam=("omega", lam / case.beam))
    out["method"].attrs = {"long_name": "Method (3D: Capytaine; shallow: Wu & Price 1986 §3)", "units": "1"}
    out["unknowns"].attrs = {"long_name": "Unknowns of the integral equation (panels)", "units": "1"}
    out["wavelength_over_length"].attrs = {"long_name": "λ/L", "units": "1"}
    out["wavelength_over_beam"].attrs = {"long_name": "λ/B", "units": "1"}
    ds = out.to_dataset(name="RAO")
    ds["RAO"].attrs = {"long_name": "Response amplitude operator", "units": "m/m or rad/m"}
    ds.attrs.update(timings, case=case.name, length=float(case.length), beam=float(case.beam),
                    draft=float(case.draft))
    m = case.mass_model
    return finalize_dataset(ds, method="+".join(methods), parameters={
        "case": case.name, "plan": [p.vertices.tolist() for p in case.plan.polygons], "draft": case.draft,
        "mass": m.mass, "center_of_gravity": list(m.center_of_gravity), "radii_of_gyration": list(m.radii_of_gyration),
        "omega": omega, "wave_direction": beta, "full_panel_size": full_panel_size,
        "shallow_panel_size": shallow_panel_size, "strip_panels": strip_panels, "water_depth": water_depth,
        "rho": rho, "g": g})


#: the dofs with hydrostatic restoring, whose natural frequencies :func:`beam_over_draft_study` compares
RESONANT_DOFS = ("Heave", "Roll", "Pitch")


def beam_over_draft_study(omega, wave_direction, *, beam_over_draft=PAPER_A["F1"]["beam_over_draft"],
                          shallow_panel_size, full_panel_size, figure="F1", water_depth=PAPER_A["water_depth"],
                          rho=PAPER_A["rho"], g=PAPER_A["g"]):
    """The 3D shallow-draft theory against full 3D as the beam/draft ratio grows, on one paper A barge plan.

    Paper A §3.1 assumes B/h >> 1; the workbook's issue asks that the
    difference from full 3D shrink as B/h grows (B/h = 8, 16, 32 on the A-F1
    plan).  For each ratio the barge of :data:`PAPER_A` ``[figure]`` gets the
    draft h = B / ratio, free floating (m = rho L B h, G on the waterline)
    with the same radii of gyration.  Full 3D uses the cosine-clustered box
    without a lid (:func:`seaload.bem3d.clustered_box_barge`): a thin barge's
    bilge flow needs edge panels smaller than the draft, and a lid within a
    draft of the bottom pollutes the solution while its first irregular
    frequency, above sqrt(g/h) (> 9.9 rad/s at B/h = 8), is out of range.

    Parameters
    ----------
    omega : array_like
        rad/s, ascending; must bracket every natural frequency (they rise as
        h falls: about 5-8 rad/s for the A-F1 plan at B/h = 8-32) and stay
        below the first irregular frequency of the thickest hull (A-F1 plan,
        B/h = 8: 10.2 rad/s).
    wave_direction : array_like
        rad (Capytaine's convention).
    beam_over_draft : sequence of float
        B/h ratios.
    shallow_panel_size, full_panel_size : float
        Largest panel edge of S_0 and of the full-3D clustered box, m.
    figure : {"F1", "F4"}
        Which rectangular barge plan of :data:`PAPER_A`.
    water_depth, rho, g : float
        m, kg/m^3, m/s^2.

    Returns
    -------
    xarray.Dataset
        ``RAO`` (complex, m/m, rad/m) on (beam_over_draft, method, omega,
        wave_direction, radiating_dof) and ``natural_frequency`` (rad/s,
        :func:`seaload.motions.natural_frequency`, uncoupled, each method with
        its own added mass and hydrostatics) on (beam_over_draft, method,
        resonant_dof); coordinates ``draft`` on ``beam_over_draft`` and
        ``unknowns`` on (beam_over_draft, method).  Methods "3D" and
        "shallow 3D".
    """
    if figure not in ("F1", "F4"):
        raise ValueError(f"figure must be a rectangular barge, 'F1' or 'F4', got {figure!r}")
    ratios = [float(r) for r in beam_over_draft]
    if not ratios or min(ratios) <= 1.0:
        raise ValueError(f"beam_over_draft ratios must be > 1 (a shallow draft), got {beam_over_draft!r}")
    omega = np.sort(np.atleast_1d(np.asarray(omega, float)))
    beta = np.sort(np.atleast_1d(np.asarray(wave_direction, float)))
    p = PAPER_A[figure]
    L, B = p["length"], p["beam"]
    raos, freqs, unknowns = [], [], []
    for r in ratios:
        h = B / r
        mm = _free_floating(L * B * h, p["radii_of_gyration"], rho)
        body = clustered_box_barge(L, B, h, panel_size=full_panel_size, center_of_mass=(0.0, 0.0, 0.0), mass=mm.mass)
        full = solve_body(body, omega, beta, water_depth=water_depth, rho=rho, g=g)
        sd = shallow_draft_3d(plan_rectangle(L, B), h, omega, beta, water_depth=water_depth,
                              panel_size=shallow_panel_size, rho=rho, g=g, mass_model=mm)
        m = inertia_matrix(mm)
        raos.append([rao(full, inertia_matrix=m).drop_attrs(), shallow_draft_rao(sd).drop_attrs()])
        freqs.append([[natural_frequency(ds, dof, inertia_matrix=m) for dof in RESONANT_DOFS] for ds in (full, sd)])
        unknowns.append([int(body.mesh.nb_faces), int(sd.attrs["nb_panels"])])
    methods = ["3D", "shallow 3D"]
    xi = xr.concat([xr.concat(pair, dim="method", coords="minimal", compat="override", join="exact")
                    for pair in raos], dim="beam_over_draft", coords="minimal", compat="override", join="exact")
    ds = xi.to_dataset(name="RAO").assign_coords(beam_over_draft=ratios, method=methods,
                                                 resonant_dof=list(RESONANT_DOFS))
    ds["RAO"].attrs = {"long_name": "Response amplitude operator", "units": "m/m or rad/m"}
    ds["natural_frequency"] = (("beam_over_draft", "method", "resonant_dof"), np.array(freqs))
    ds["natural_frequency"].attrs = {"long_name": "Undamped natural frequency (uncoupled)", "units": "rad/s"}
    ds = ds.assign_coords(draft=("beam_over_draft", [B / r for r in ratios]),
                          unknowns=(("beam_over_draft", "method"), np.array(unknowns)))
    ds["beam_over_draft"].attrs = {"long_name": "B/h", "units": "1"}
    ds["draft"].attrs = {"long_name": "Draft h", "units": "m"}
    ds["method"].attrs = {"long_name": "Method (3D: Capytaine; shallow: Wu & Price 1986 §3)", "units": "1"}
    ds["resonant_dof"].attrs = {"long_name": "Degree of freedom with restoring", "units": "1"}
    ds["unknowns"].attrs = {"long_name": "Unknowns of the integral equation (panels)", "units": "1"}
    return finalize_dataset(ds, method="3D+shallow 3D", parameters={
        "figure": figure, "beam_over_draft": ratios, "length": L, "beam": B,
        "radii_of_gyration": list(p["radii_of_gyration"]), "omega": omega, "wave_direction": beta,
        "shallow_panel_size": shallow_panel_size, "full_panel_size": full_panel_size, "water_depth": water_depth,
        "rho": rho, "g": g})


def beam_over_draft_differences(ds, curves):
    """Shallow 3D against full 3D in a :func:`beam_over_draft_study`, per B/h.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`beam_over_draft_study`.
    curves : dict
        ``{dof: wave_direction (rad)}``, the RAO curves to compare.

    Returns
    -------
    xarray.Dataset
        ``rao_difference`` (max over omega of |X_sd| - |X_3D| in magnitude,
        over the 3D curve's peak) on (beam_over_draft, curve) and
        ``natural_frequency_difference`` ((omega_sd - omega_3D) / omega_3D) on
        (beam_over_draft, resonant_dof); both fractions.
    """
    sel = {"method": "shallow 3D"}
    rao_diff = [accuracy(response(ds, dof, b)).sel(sel).reset_coords(drop=True) for dof, b in curves.items()]
    out = xr.Dataset({"rao_difference": xr.concat(rao_diff, dim="curve").assign_coords(curve=list(curves))})
    f = ds.natural_frequency
    ref = f.sel({"method": "3D"})
    out["natural_frequency_difference"] = ((f.sel(sel) - ref) / ref).reset_coords(drop=True)
    out["rao_difference"].attrs = {"long_name": "max |ΔRAO| / 3D peak", "units": "1"}
    out["natural_frequency_difference"].attrs = {"long_name": "Natural frequency, shallow 3D / 3D - 1", "units": "1"}
    return out


def plot_beam_over_draft(ds, panels, *, x="omega"):
    """|RAO| against ``x`` for every B/h of a :func:`beam_over_draft_study`: colour per B/h, line style per method.

    ``panels``: list of (title, dof, wave_direction rad).  Returns ``(fig, axes)``.
    """
    import matplotlib.pyplot as plt

    from ... import plotting

    fig, axes = plotting.figure(1, len(panels), width=3.4 * len(panels), height=3.2, squeeze=False)
    axes = axes.ravel()
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (title, dof, beta) in zip(axes, panels):
        for i, r in enumerate(ds.beam_over_draft.values):
            curve = response(ds.sel(beam_over_draft=r), dof, beta)
            for m in ds.method.values:
                da = curve.sel({"method": m})
                style = {k: v for k, v in _STYLES[str(m)].items() if k != "color"}
                label = f"B/h = {r:g}" if m == "3D" else (str(m) if i == 0 else None)
                plotting.line(ax, da, x, color=colours[i % len(colours)], label=label, **style)
        ax.set_title(title, fontsize=9)
        ax.set_ylim(bottom=0.0)
    plotting.shared_legend(fig, axes)
    return fig, axes


#: paper A's non-dimensional responses (CASES.md A.4 item 9): long_name, units (translations, rotations)
_QUANTITIES = {
    "amplitude": ("{dof} / a", ("m/m", "rad/m")),
    "deg_per_mm": ("{dof} amplitude operator", (None, "deg/mm")),
    "over_wave_slope": ("{dof} / (k a)", (None, "1")),
}


def response(ds, dof, wave_direction, quantity="amplitude"):
    """|RAO| of one dof at one heading in paper A's non-dimensional form, on (method, omega).

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`compare_methods`.
    dof : str
        Surge .. Yaw.
    wave_direction : float
        rad, one of the dataset's headings (to round-off: a nearest pick
        would hide a wrong heading convention).
    quantity : {"amplitude", "deg_per_mm", "over_wave_slope"}
        X/a, Z/a (m/m; theta/a in rad/m for rotations); degrees per mm of
        wave amplitude (Fig. 1); theta/(k a), the rotation over the wave
        slope (Figs. 2, 4; a = zeta_a, the wave amplitude).
    """
    if quantity not in _QUANTITIES:
        raise ValueError(f"quantity must be one of {sorted(_QUANTITIES)}, got {quantity!r}")
    long_name, units = _QUANTITIES[quantity]
    unit = units[dof in ("Roll", "Pitch", "Yaw")]
    if unit is None:
        raise ValueError(f"quantity {quantity!r} is for rotations (Roll, Pitch, Yaw), not {dof}")
    x = abs(ds.RAO.sel(radiating_dof=dof).sel(wave_direction=wave_direction, method="nearest", tolerance=1e-9))
    if quantity == "deg_per_mm":
        x = np.degrees(x) / 1000.0
    elif quantity == "over_wave_slope":
        x = x / ds.wavenumber
    x.attrs = {"long_name": long_name.format(dof=dof), "units": unit}
    return x


def accuracy(da, reference="3D"):
    """max over omega of |x - x_ref| / max |x_ref| for each method (DataArray on ``method``), x_ref = ``reference``."""
    ref = da.sel({"method": reference})
    return abs(da - ref).max("omega") / abs(ref).max("omega")


def plot_case(panels, x, *, ncols=3, xlabel=None):
    """One panel per (title, response DataArray on (method, omega)), one line style per method, against ``x``.

    Returns ``(fig, axes)``.
    """
    from ... import plotting

    n = len(panels)
    ncols = min(ncols, n)
    nrows = int(np.ceil(n / ncols))
    fig, axes = plotting.figure(nrows, ncols, width=max(3.4 * ncols, 5.0), height=2.8 * nrows + 0.4 * (nrows == 1),
                                squeeze=False)
    axes = axes.ravel()
    for ax, (title, da) in zip(axes, panels):
        for m in da.method.values:
            plotting.line(ax, da.sel({"method": m}), x, label=str(m), xlabel=xlabel, **_STYLES.get(str(m), {}))
        ax.set_title(title, fontsize=9)
        ax.set_ylim(bottom=0.0)
    for ax in axes[n:]:
        ax.set_visible(False)
    plotting.shared_legend(fig, axes)
    return fig, axes
