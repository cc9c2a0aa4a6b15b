"""Paper B's semi-submersibles (notebook ``B_semisub_motions_loads``): three methods side by side.

Mathisen & Carlsen (1982) compare strip theory, Morison and 3D sink-source on the MSV, Simon Stevin and SWATH
with the same mass model and hydrostatics (B §3).  :func:`paper_b_study` runs
:func:`seaload.structures.compare.motions` and :func:`seaload.structures.compare.centreline_loads` of one
structure on a lambda / L grid; :func:`normalised_rao`, :func:`normalised_centreline_loads` and
:func:`added_mass_table` (with :data:`PAPER_B_T2`) put them in paper B's normalisations;
:func:`paper_b_panels` and :func:`plot_method_panels` draw Figs. 5-21.
"""

import json

import numpy as np
import xarray as xr

from ...io import finalize_dataset
from ...loads import strip as strip_loads
from ...structures import heading_to_wave_direction, structure as make
from ...grids import resolve_groups
from ...structures.compare import METHODS, centreline_loads, motions, split_force_eq11

__all__ = ["PAPER_B_T2", "PAPER_B_MOTION_FIGURES", "PAPER_B_LOAD_FIGURES", "added_mass_table", "paper_b_t2_table",
           "normalised_rao", "split_force_scale", "normalised_centreline_loads", "paper_b_study", "rao_curves",
           "load_curves", "sway_force_curves", "paper_b_panels", "paper_b_studies", "plot_method_panels", "PAPER_B_REFINEMENT",
           "figure_curves"]


# ------------------------------------------------------------------------------------------------
#  Paper B's figures and table: normalisations, the B-T2 table, peaks
# ------------------------------------------------------------------------------------------------

#: B-T2 as printed (OCR verbatim, CASES.md): MSV at survival draught, lambda / L = 1.23; A22, A33 / (rho V),
#: A44, A55 / (rho V L^2) (the normalisation that :data:`STRUCTURE_DATA` uses to read the MSV draught).
PAPER_B_T2 = {
    "lambda_over_L": 1.23,
    "values": {"morison": {"A22": 0.86, "A33": 1.59, "A44": 0.144, "A55": 0.132},
               "strip": {"A22": 1.16, "A33": 3.15, "A44": 0.0283, "A55": 0.261},
               "3d": {"A22": 1.51, "A33": 2.06, "A44": 0.0467, "A55": 0.0715}},
}
_T2_DOFS = {"A22": "Sway", "A33": "Heave", "A44": "Roll", "A55": "Pitch"}


def added_mass_table(structure, motions_ds, lambda_over_l=PAPER_B_T2["lambda_over_L"]):
    """Paper B's B-T2 coefficients of :func:`motions` output at one wavelength.

    A22 = A_sway,sway / (rho V), A33 = A_heave,heave / (rho V), A44, A55 =
    A_roll,roll, A_pitch,pitch / (rho V L^2), V the structure's displacement,
    L its reference length, rotations about (0, 0, 0) (waterplane centre).

    Parameters
    ----------
    structure : Structure
    motions_ds : xarray.Dataset
        From :func:`motions`; must contain the frequency of ``lambda_over_l``
        (relative 1e-6: pick it exactly, it is a table value, not interpolated).
    lambda_over_l : float, default 1.23

    Returns
    -------
    xarray.DataArray
        On (method, coefficient) with coefficient = A22, A33, A44, A55, dimensionless.
    """
    r = motions_ds.wavelength_over_L.values
    i = int(np.argmin(np.abs(r - lambda_over_l)))
    if abs(r[i] - lambda_over_l) > 1e-6 * lambda_over_l:
        raise ValueError(f"lambda/L = {lambda_over_l} is not on the frequency grid (nearest {r[i]:.6g})")
    a = motions_ds.added_mass.isel(omega=i)
    scale = {"A22": 1.0, "A33": 1.0, "A44": structure.reference_length**2, "A55": structure.reference_length**2}
    rv = structure.rho * structure.displaced_volume()
    vals = [a.sel(influenced_dof=d, radiating_dof=d).reset_coords(drop=True) / (rv * scale[c])
            for c, d in _T2_DOFS.items()]
    out = xr.concat(vals, dim=xr.DataArray(list(_T2_DOFS), dims="coefficient", name="coefficient"))
    out.attrs = {"long_name": "B-T2 added mass coefficient (A / rho V; rotations A / rho V L^2)", "units": "1"}
    return out.transpose("method", "coefficient")


def paper_b_t2_table():
    """The printed B-T2 values as a DataArray on (method, coefficient), method = morison, strip, 3d."""
    v = PAPER_B_T2["values"]
    methods = list(v)
    return xr.DataArray([[v[m][c] for c in _T2_DOFS] for m in methods], dims=("method", "coefficient"),
                        coords={"method": methods, "coefficient": list(_T2_DOFS)}, name="paper_B_T2",
                        attrs={"long_name": "Paper B, Table 2 (OCR)", "units": "1"})


def normalised_rao(ds):
    """|RAO| in paper B's normalisation: translations eta / a, rotations eta / (a / lambda) = eta lambda / a."""
    rot = xr.DataArray([d in ("Roll", "Pitch", "Yaw") for d in ds.radiating_dof.values], dims="radiating_dof",
                       coords={"radiating_dof": ds.radiating_dof.values})
    out = abs(ds.RAO) * xr.where(rot, ds.wavelength, 1.0)
    out.attrs = {"long_name": "eta / a (rotations eta lambda / a)", "units": "1"}
    return out


def split_force_scale(structure):
    """rho g p L, N/m^2 (force per metre of wave amplitude): paper B's split-force scale, p the pontoon spacing."""
    return structure.rho * structure.g * 2 * structure.half_spacing * structure.reference_length


def normalised_centreline_loads(structure, loads):
    """|F2| / (rho g p L a) and |F5| / (rho g p L^2 a): paper B's Figs. 13-20 (``load`` = Fy, My)."""
    force = split_force_scale(structure)
    il = abs(loads.internal_load.sel(load=["Fy", "My"]))
    scale = xr.DataArray([force, force * structure.reference_length], dims="load", coords={"load": ["Fy", "My"]})
    out = il / scale
    out.attrs = {"long_name": "Q2 / (rho g p L a), Q5 / (rho g p L^2 a)", "units": "1"}
    return out


def paper_b_study(name, lambda_over_l, headings_deg, *, panel_size=None, n_stations=20,
                  diffraction=strip_loads.DIFFRACTION_SPLITS, side="-", methods=METHODS):
    """Motions and centreline loads of one structure of paper B on a lambda / L grid (B Figs. 5-21, B-T2).

    Parameters
    ----------
    name : str
        :func:`seaload.structures.structure` name.
    lambda_over_l : array_like
        Wavelengths over the reference length (deep water).
    headings_deg : array_like
        Paper B headings beta, deg (0 = head seas), converted with
        :func:`seaload.structures.heading_to_wave_direction`.
    panel_size : float, optional
        3D panel edge, m (default L / 20).
    n_stations : int
    diffraction : sequence
        Strip diffraction splits of the loads.
    side : "+" or "-", default "-"
        Half of the loads: paper B sums over the starboard half (y < 0 in Capytaine's axes).
    methods : sequence of {"strip", "morison", "3d"}
        The methods computed (default all).

    Returns
    -------
    xarray.Dataset
        :func:`motions` variables on (method, lambda_over_L, heading, ...),
        ``internal_load`` on (load_method, lambda_over_L, heading, load) from
        :func:`centreline_loads`, ``normalised_rao`` and
        ``normalised_load`` (:func:`normalised_rao`, :func:`normalised_centreline_loads`);
        ``omega``, ``wavelength``, ``wave_direction`` as coordinates.
    """
    s = make(name)
    r = np.asarray(lambda_over_l, float)
    omega = np.sqrt(2 * np.pi * s.g / (r * s.reference_length))
    beta = heading_to_wave_direction(np.asarray(headings_deg, float), s.paper)
    kw = dict(water_depth=np.inf, panel_size=panel_size, n_stations=n_stations)
    mot = motions(s, omega, beta, methods=tuple(methods), **kw)
    ld = centreline_loads(s, omega, beta, methods=tuple(methods), diffraction=diffraction, side=side, motions_ds=mot,
                          **kw)
    mot["normalised_rao"] = normalised_rao(mot)
    ld["normalised_load"] = normalised_centreline_loads(s, ld)
    ld = ld.rename({"method": "load_method", "RAO": "load_RAO"}).drop_vars("load_RAO")
    out = xr.merge([mot, ld[["internal_load", "normalised_load"]]], compat="override", combine_attrs="override")
    out = out.assign_coords(lambda_over_L=("omega", r), heading=("wave_direction", np.asarray(headings_deg, float)))
    out = out.swap_dims({"omega": "lambda_over_L", "wave_direction": "heading"})
    out.attrs.update(structure=name, reference_length=s.reference_length, pontoon_spacing=2 * s.half_spacing,
                     side=side)
    return out


def rao_curves(study, heading, dof, *, morison=True):
    """{method: normalised RAO curve on lambda / L} of a :func:`paper_b_study` at one paper heading (deg)."""
    return {m: study.normalised_rao.sel({"method": m}).sel(heading=heading, radiating_dof=dof)
            for m in study.method.values if morison or m != "morison"}


def load_curves(study, heading, component, *, morison=True, eq11=False):
    """{load method: normalised centreline load on lambda / L} of a :func:`paper_b_study`, optionally with
    paper B's eq. 11 (``"eq. 11"``, :func:`split_force_eq11` over rho g p L) for the split force."""
    out = {m: study.normalised_load.sel(load_method=m).sel(heading=heading, load=component)
           for m in study.load_method.values if morison or m != "morison"}
    if eq11:
        s = make(study.attrs["structure"])
        q = np.abs(split_force_eq11(s, study.omega.values)) / split_force_scale(s)
        out["eq. 11"] = xr.DataArray(q, dims="lambda_over_L", coords={"lambda_over_L": study.lambda_over_L})
    return out


def sway_force_curves(study, heading=90):
    """{method: |sway exciting force| / (rho g p L a) on lambda / L} of a :func:`paper_b_study` (B Fig. 21)."""
    f = abs(study.excitation_force.sel(heading=heading, influenced_dof="Sway")) / split_force_scale(
        make(study.attrs["structure"]))
    return {m: f.sel({"method": m}) for m in f.method.values}


#: Paper B's motion figures: (title, structure, paper heading deg, dof, y label); Morison drawn for the MSV at
#: survival draught only (where paper B shows it).
PAPER_B_MOTION_FIGURES = (
    ("B-F5 MSV transit, heave, β = 90°", "msv_transit", 90, "Heave", "η3 / a"),
    ("B-F6 MSV transit, pitch, β = 0°", "msv_transit", 0, "Pitch", "η5 λ / a"),
    ("B-F7 Simon Stevin transit, sway, β = 90°", "simon_stevin_transit", 90, "Sway", "η2 / a"),
    ("B-F8 Simon Stevin transit, roll, β = 90°", "simon_stevin_transit", 90, "Roll", "η4 λ / a"),
    ("B-F9 SWATH, sway, β = 90°", "swath", 90, "Sway", "η2 / a"),
    ("B-F10 SWATH, heave, β = 90°", "swath", 90, "Heave", "η3 / a"),
    ("B-F11 MSV survival, sway, β = 90°", "msv_survival", 90, "Sway", "η2 / a"),
    ("B-F12 MSV survival, roll, β = 90°", "msv_survival", 90, "Roll", "η4 λ / a"),
)

#: Paper B's centreline-load figures: (title, structure, heading deg, load, y label, with eq. 11); load "F2 exciting"
#: is the sway exciting force of B-F21; Morison drawn for the MSV only.
PAPER_B_LOAD_FIGURES = (
    ("B-F13 MSV transit, Q2, β = 90°", "msv_transit", 90, "Fy", "Q2 / ρgpLa", True),
    ("B-F14 MSV transit, Q5, β = 45°", "msv_transit", 45, "My", "Q5 / ρgpL²a", False),
    ("B-F15 Simon Stevin, Q2, β = 90°", "simon_stevin_transit", 90, "Fy", "Q2 / ρgpLa", True),
    ("B-F16 Simon Stevin, Q5, β = 60°", "simon_stevin_transit", 60, "My", "Q5 / ρgpL²a", False),
    ("B-F17 SWATH, Q2, β = 90°", "swath", 90, "Fy", "Q2 / ρgpLa", False),
    ("B-F18 SWATH, Q5, β = 60°", "swath", 60, "My", "Q5 / ρgpL²a", False),
    ("B-F19 MSV survival, Q2, β = 90°", "msv_survival", 90, "Fy", "Q2 / ρgpLa", True),
    ("B-F20 MSV survival, Q5, β = 45°", "msv_survival", 45, "My", "Q5 / ρgpL²a", False),
    ("B-F21 MSV survival, sway exciting force, β = 90°", "msv_survival", 90, "F2 exciting", "F2 / ρgpLa", False),
)


def paper_b_panels(studies, which):
    """Panels for :func:`plot_method_panels` from ``{structure name: paper_b_study}``: ``which`` = "motions" or "loads"."""
    if which == "motions":
        return [(title, rao_curves(studies[name], heading, dof, morison=name == "msv_survival"), ylabel)
                for title, name, heading, dof, ylabel in PAPER_B_MOTION_FIGURES]
    if which == "loads":
        return [(title, sway_force_curves(studies[name], heading) if load == "F2 exciting" else
                 load_curves(studies[name], heading, load, morison=name.startswith("msv"), eq11=eq11), ylabel)
                for title, name, heading, load, ylabel, eq11 in PAPER_B_LOAD_FIGURES]
    raise ValueError(f"which must be 'motions' or 'loads', got {which!r}")


#: Peak refinement of paper B's figure curves (:func:`seaload.grids.resolve_groups`, one lambda / L grid per
#: method): up to 12 times the initial points and 16 bisection rounds (the strip theory's 2D twin-pontoon gap
#: resonances are ~1e-4 of lambda / L wide; the inertia-only Morison model's undamped resonances are poles,
#: reported unbounded after 12 rounds; ``min_spacing`` in lambda / L lets the refinement follow a gap resonance
#: down to where it is classed resolved or unbounded instead of stopping at grids' default, 1e-6 of the range).
PAPER_B_REFINEMENT = {"max_points_factor": 12, "max_rounds": 16, "min_spacing": 1e-10}


def figure_curves(name):
    """``curves(ds)`` for :func:`seaload.grids.resolve_peaks`: the curves of structure ``name`` that paper B's
    figures draw (:data:`PAPER_B_MOTION_FIGURES`, :data:`PAPER_B_LOAD_FIGURES`), for whichever methods ``ds``
    holds."""
    motion = [(h, dof) for _, n, h, dof, _ in PAPER_B_MOTION_FIGURES if n == name]
    loads = [(h, load) for _, n, h, load, _, _ in PAPER_B_LOAD_FIGURES if n == name and load != "F2 exciting"]
    sway = [h for _, n, h, load, _, _ in PAPER_B_LOAD_FIGURES if n == name and load == "F2 exciting"]

    def curves(ds):
        out = [ds.normalised_rao.sel(heading=h, radiating_dof=dof).rename(f"normalised_rao_{dof}_{h:g}")
               for h, dof in motion]
        out += [ds.normalised_load.sel(heading=h, load=load).rename(f"normalised_load_{load}_{h:g}")
                for h, load in loads]
        out += [abs(ds.excitation_force.sel(heading=h, influenced_dof="Sway")).rename(f"sway_force_{h:g}")
                for h in sway]
        return out

    return curves


def paper_b_studies(headings_deg, lambda_over_l, *, panels_per_length, n_stations=20, parameters=None,
                    resolve=False):
    """:func:`paper_b_study` of each structure of ``{name: paper headings deg}`` (3D panels L / panels_per_length),
    and their concatenation along ``structure`` as one project dataset: ``(studies, dataset)``.

    With ``resolve=True`` each structure and method gets its own lambda / L grid, refined from
    ``lambda_over_l`` until every peak of the curves paper B's figures draw is resolved
    (:func:`figure_curves`, :func:`seaload.grids.resolve_groups`, :data:`PAPER_B_REFINEMENT`); the dataset
    then holds NaN where a method was not solved, and ``attrs["grid_refinement"]`` records the refinement
    of each structure.
    """
    r0 = np.asarray(lambda_over_l, float)

    def study(name, h):
        kw = dict(n_stations=n_stations, panel_size=make(name).reference_length / panels_per_length)
        if not resolve:
            return paper_b_study(name, r0, h, **kw)
        return resolve_groups(lambda r, m: paper_b_study(name, r, h, methods=(m,), **kw), r0, METHODS,
                              dim="lambda_over_L", curves=figure_curves(name),
                              max_points=PAPER_B_REFINEMENT["max_points_factor"] * r0.size,
                              max_rounds=PAPER_B_REFINEMENT["max_rounds"],
                              min_spacing=PAPER_B_REFINEMENT["min_spacing"])

    studies = {name: study(name, h) for name, h in headings_deg.items()}
    ds = xr.concat(list(studies.values()), dim=xr.DataArray(list(studies), dims="structure", name="structure"),
                   join="outer", combine_attrs="drop_conflicts")
    if resolve:
        ds.attrs["grid_refinement"] = json.dumps({n: json.loads(st.attrs["grid_refinement"]) for n, st in studies.items()},
                                                 sort_keys=True)
    return studies, finalize_dataset(ds, method="3d+strip+morison", parameters=parameters)


_STYLE_OF = {"3d": ("3D", "3D"), "strip": ("strip", "strip"), "morison": ("Morison", "Morison"),
             "strip_exact": ("strip", "strip, exact (own-pontoon) diffraction"),
             "strip_integrand": ("strip", "strip INCLUDING odd diffraction (b)"),
             "strip_even": ("strip", "strip WITHOUT odd diffraction (a)")}
_EXTRA = {"strip_integrand": {"color": "C1", "linestyle": "-."}, "strip_even": {"color": "C9", "linestyle": ":"}}


def plot_method_panels(panels, *, ncols=2, x="lambda_over_L"):
    """Paper B style panels: one per (title, {method label: curve}, ylabel), log lambda / L axis.

    Method labels: those of :func:`motions` / :func:`centreline_loads` (styles
    from :data:`seaload.plotting.METHOD_STYLES`), or any other label (a grey
    dashed curve, e.g. ``"eq. 11"``).  Returns ``(fig, axes)``.
    """
    from matplotlib.ticker import NullFormatter

    from ... import plotting

    n = len(panels)
    nrows = int(np.ceil(n / ncols))
    fig, axes = plotting.figure(nrows, ncols, height=2.4 * nrows + 0.5)
    axes = np.atleast_1d(axes).ravel()
    for ax, (title, curves, ylabel) in zip(axes, panels):
        for key, da in curves.items():
            style, text = _STYLE_OF.get(key, (None, key))
            kwargs = dict(_EXTRA.get(key, {}))
            if style is None:
                kwargs.update(color="0.5", linestyle="--")
            plotting.line(ax, da, x, method=style, label=text, xlabel="λ / L", ylabel=ylabel, **kwargs)
        # the scale of the curves without their narrow spikes: strip theory's 2D gap modes and Morison's undamped
        # resonances (narrower than 0.5 % of the log axis) and the integrand split (b)'s standing-wave peaks
        # (paper B's own spikes, narrower than 5 %) run off the panel; the resonances of the motions stay inside
        top = max(plotting.robust_top(da[x].values, da.values, log_x=True,
                                      fraction=0.95 if key == "strip_integrand" else 0.995) for key, da in curves.items())
        if np.isfinite(top) and top > 0:
            ax.set_ylim(top=1.15 * top)
        ax.set_xscale("log")
        ax.set_xticks([0.25, 0.5, 1, 2, 4, 8], ["0.25", "0.5", "1", "2", "4", "8"])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_title(title, fontsize=9)
        ax.set_ylim(bottom=0)
    for ax in axes[n:]:
        ax.set_visible(False)
    plotting.shared_legend(fig, axes)
    return fig, axes
