"""Paper A hybrid 3D-strip case workflows (notebook ``A_hybrid_3d_strip``): run the hybrid and full 3D on one hull, compare, plot.

Wu & Price (1986), paper A of the workbook, §5 and Figs. 9-12 (CASES.md A-E16, A-F9, A-F12):

* A-F9: heave and roll added mass and damping of the fully submerged
  pontoon 117 x 45 x 15 m at 15 m submergence, hybrid (16 end panels) vs 3D;
* A-F12: surge added mass and damping of the floating boxes 120, 80 and
  40 x 40 x 20 m (L/B = 3, 2, 1), hybrid vs 3D;
* the polynomial order N of the midbody expansion (paper A eq. 31: N = 2 at
  low, N = 3 at higher frequency): hybrid N = 1, 2, 3 against 3D over kL.

:func:`compare_hybrid` solves one box by full 3D Capytaine
(:func:`seaload.bem3d.solve_body`, with its two reflection symmetries) and by
:func:`seaload.hybrid.hybrid_3d_strip` of each order on the *same* hull mesh
(no lid: the hybrid has none), so that the difference is the hybrid's own
truncation error.  Results carry a ``method`` dimension (``"3D"``,
``"hybrid N=3"``, ...; select with ``ds.sel({"method": "3D"})``:
``ds.sel(method=...)`` is xarray's fill-method keyword), the cost as the
``unknowns`` coordinate on ``method`` (panels P for 3D, E + (N+1) Q for the
hybrid) and CPU seconds per frequency in ``attrs``
(:data:`seaload.progress.TIMING_ATTR`, machine-dependent: not saved by
:func:`seaload.io.stack_cases`).

Every value the paper leaves out is in :data:`PAPER_A_HYBRID`, the one place
the notebook reads them from.  Conventions: Capytaine's (SI, radians,
e^{-i omega t}, z up from the mean free surface).
"""

import logging

import numpy as np
import xarray as xr

from ...bem3d import solve_body
from ...constants import DEFAULTS
from ...io import finalize_dataset
from ...sections.nondim import nondimensional_coefficients
from ...progress import TIMING_ATTR, timed
from ...hybrid.boxes import box_body, hybrid_3d_strip

LOG = logging.getLogger(__name__)

__all__ = ["PAPER_A_HYBRID", "REFERENCE", "method_label", "compare_hybrid", "hybrid_case", "omega_from_x",
           "nondimensional", "error_to_peak", "valid_kl", "timings", "plot_curves"]

#: Paper A Figs. 9 and 12 inputs, as stated (OCR, CASES.md §A) and as assumed where the paper is silent.
PAPER_A_HYBRID = {
    # A-F9: L x B x h and H stated.  Assumed: H to the top face (CASES.md: maybe to the centre); roll about the
    # pontoon's centre (0, 0, -H - h/2), as for Ohkawa's submerged hexahedrons; "16 panels in the bow and stern
    # regions" read as the two end caps only (end_length = 0), 4 x 2 panels each, hence an 11.25 m panel edge
    # (45 / 4 across, 15 / 2 up); the full 3D reference on the same mesh (160 panels; the paper's 3D has 88).
    "F9": {"length": 117.0, "beam": 45.0, "draft": 15.0, "submergence": 15.0, "end_length": 0.0,
           "panel_size": 11.25, "rotation_center": (0.0, 0.0, -22.5)},
    # A-F12 (Wu 1985 via paper A): L x B x h stated.  Assumed: end regions of one panel row (the library's
    # default; the caps alone lose the surge near the ends, see the notebook); origin on the waterline.
    "F12a": {"length": 120.0, "beam": 40.0, "draft": 20.0},
    "F12b": {"length": 80.0, "beam": 40.0, "draft": 20.0},
    "F12c": {"length": 40.0, "beam": 40.0, "draft": 20.0},
    # assumed for every case: deep water (not given), Capytaine's rho and g
    "water_depth": np.inf,
    "rho": DEFAULTS["rho"],
    "g": DEFAULTS["g"],
}

#: the ``method`` value of the full 3D reference
REFERENCE = "3D"

#: line styles of :func:`plot_curves`: the paper's (3D as circles, the hybrid as lines), one dash per order
_STYLES = {REFERENCE: {"linestyle": "none", "marker": "o", "markersize": 4, "markerfacecolor": "none"}}
_ORDER_DASHES = {0: (0, (1, 3)), 1: ":", 2: "--", 3: "-"}


def method_label(order):
    """``"hybrid N=<order>"``, the ``method`` value of the hybrid of polynomial degree ``order``."""
    return f"hybrid N={int(order)}"


def omega_from_x(x, length, g=DEFAULTS["g"]):
    """omega (rad/s) from the abscissa x = omega sqrt(L/g) (the notebook's reading of paper A's axis)."""
    return np.asarray(x, float) * np.sqrt(g / length)


def compare_hybrid(length, beam, draft, omega, *, orders=(3,), panel_size, end_length=None, submergence=None,
                   rotation_center=(0.0, 0.0, 0.0), water_depth=PAPER_A_HYBRID["water_depth"],
                   rho=PAPER_A_HYBRID["rho"], g=PAPER_A_HYBRID["g"]):
    """Added mass and damping of a box by full 3D and by the hybrid 3D-strip method of each order.

    Parameters
    ----------
    length, beam, draft : float
        Box dimensions, m (``draft``: the height of a submerged box).
    omega : array_like
        rad/s (sorted ascending in the result).
    orders : sequence of int, default (3,)
        Polynomial degrees N of the hybrid's midbody expansion.
    panel_size : float
        Largest panel edge of the hull mesh shared by both methods, m.
    end_length : float, optional
        Length of each 3D end region, m (see :func:`seaload.hybrid.hybrid_3d_strip`;
        default one panel row, 0: the end caps only).
    submergence : float, optional
        Depth of the top face of a fully submerged box, m.
    rotation_center : 3-tuple, default (0, 0, 0)
        m.
    water_depth, rho, g : float
        m, kg/m^3, m/s^2.

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``radiation_damping`` on (method, omega,
        influenced_dof, radiating_dof), ``method`` = ["3D", "hybrid N=...", ...];
        coordinates ``unknowns`` on ``method`` (3D: hull panels P; hybrid:
        E + (N+1) Q), ``x`` = omega sqrt(L/g) and ``kL`` on ``omega``; attrs
        ``length``, ``beam``, ``draft``, ``volume``, ``panel_size``,
        ``nb_end_panels``, ``nb_midbody_strips``, ``nb_contour_panels`` and
        ``cpu_seconds_per_omega_<method>`` (spaces as underscores; CPU s per
        frequency, six radiation and one diffraction problem, machine-dependent).
    """
    omega = np.sort(np.atleast_1d(np.asarray(omega, float)))
    orders = [int(n) for n in orders]
    env = dict(water_depth=water_depth, rho=rho, g=g)
    body = box_body(length, beam, draft, panel_size=panel_size, submergence=submergence,
                    rotation_center=rotation_center, water_depth=water_depth, symmetry=True)
    parts, unknowns, cpu = [], [], {}
    # The indirect BIE on the same mesh: the hybrid is a reduction of exactly that system, so the difference
    # is the error of the midbody expansion alone (the direct BIE would add the two methods' mesh errors).
    ref, cpu[REFERENCE] = timed(lambda: solve_body(body, omega, method="indirect", **env))
    parts.append(ref)
    unknowns.append(int(body.mesh.nb_faces))
    hybrid_attrs = {}
    for n in orders:
        ds, cpu[method_label(n)] = timed(lambda: hybrid_3d_strip(
            length, beam, draft, omega, order=n, panel_size=panel_size, end_length=end_length,
            submergence=submergence, rotation_center=rotation_center, **env))
        parts.append(ds)
        unknowns.append(int(ds.attrs["nb_unknowns"]))
        hybrid_attrs = {k: int(ds.attrs[k]) for k in ("nb_end_panels", "nb_midbody_strips", "nb_contour_panels")}
        if ds.attrs["nb_unknowns_full_3d"] != unknowns[0]:
            raise RuntimeError("the hybrid and full 3D meshes differ")   # both come from box_body
    methods = [REFERENCE] + [method_label(n) for n in orders]
    names = ["added_mass", "radiation_damping"]
    out = xr.concat([p[names].drop_attrs(deep=False) for p in parts], dim="method", coords="minimal",
                    compat="override", join="exact")
    k = out.wavenumber.values
    out = out.assign_coords(method=methods, unknowns=("method", unknowns), x=("omega", omega * np.sqrt(length / g)),
                            kL=("omega", k * length))
    out["method"].attrs = {"long_name": "Method (3D: Capytaine; hybrid: Wu & Price 1986 §5, order N)", "units": "1"}
    out["unknowns"].attrs = {"long_name": "Unknowns of the integral equation", "units": "1"}
    out["x"].attrs = {"long_name": "ω √(L/g)", "units": "1"}
    out["kL"].attrs = {"long_name": "k L", "units": "1"}
    volume = float(length * beam * draft)
    out.attrs.update(hybrid_attrs, length=float(length), beam=float(beam), draft=float(draft), volume=volume,
                     panel_size=float(panel_size),
                     **{f"{TIMING_ATTR}_{m.replace(' ', '_')}": cpu[m] / omega.size for m in methods})
    for m in methods:
        LOG.info("%gx%gx%g box, %s: %d unknowns, %.3g CPU s per frequency", length, beam, draft, m,
                 unknowns[methods.index(m)], cpu[m] / omega.size)
    return finalize_dataset(out, method="+".join(methods), parameters={
        "length": length, "beam": beam, "draft": draft, "omega": omega, "orders": orders, "panel_size": panel_size,
        "end_length": end_length, "submergence": submergence, "rotation_center": list(rotation_center),
        "water_depth": water_depth, "rho": rho, "g": g})


def hybrid_case(name, x, *, orders=(3,), panel_size=None):
    """:func:`compare_hybrid` on a case of :data:`PAPER_A_HYBRID` at the abscissae x = omega sqrt(L/g).

    Parameters
    ----------
    name : {"F9", "F12a", "F12b", "F12c"}
    x : array_like
        omega sqrt(L/g), dimensionless.
    orders : sequence of int, default (3,)
    panel_size : float, optional
        m; default the case's (F9: 11.25 m, the paper's end discretisation);
        required for the F12 boxes.

    Returns
    -------
    xarray.Dataset
        As :func:`compare_hybrid`, with attrs ``case``.
    """
    if name not in ("F9", "F12a", "F12b", "F12c"):
        raise ValueError(f"case must be F9, F12a, F12b or F12c, got {name!r}")
    p = dict(PAPER_A_HYBRID[name])
    default_size = p.pop("panel_size", None)
    h = default_size if panel_size is None else panel_size
    if h is None:
        raise ValueError(f"case {name}: give panel_size (m)")
    env = {k: PAPER_A_HYBRID[k] for k in ("water_depth", "rho", "g")}
    omega = omega_from_x(x, p["length"], env["g"])
    ds = compare_hybrid(p.pop("length"), p.pop("beam"), p.pop("draft"), omega, orders=orders, panel_size=h, **p, **env)
    ds.attrs["case"] = name
    return ds


def nondimensional(ds):
    """a_ij / (rho V (B/2)^p), b_ij / (rho V omega (B/2)^p), p the number of rotational indices (paper A's form).

    Wraps :func:`seaload.sections.nondim.nondimensional_coefficients` with
    V = L B h (the box volume) and the rotation length B/2 (paper A Figs. 5
    and 9); keeps the ``method`` dimension and the coordinates.
    """
    return nondimensional_coefficients(ds, volume=ds.attrs["volume"], roll_length=ds.attrs["beam"] / 2)


def _short(var, dof):
    i = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw").index(dof) + 1
    return f"{'a' if var == 'added_mass' else 'b'}{i}{i}"


def error_to_peak(ds, curves, reference=REFERENCE):
    """|x - x_ref| / max over omega of |x_ref| at every frequency, for diagonal coefficient curves.

    Parameters
    ----------
    ds : xarray.Dataset
        With ``method`` and ``omega`` dimensions (:func:`compare_hybrid`, or
        :func:`nondimensional` of it).
    curves : list of (variable, dof)
        E.g. ``[("added_mass", "Surge"), ("radiation_damping", "Surge")]``.
    reference : str, default "3D"

    Returns
    -------
    xarray.DataArray
        On (curve, method, omega), dimensionless; ``curve`` labels such as
        ``"a11"``, ``"b33"``.  Its maximum over ``omega`` is the accuracy of
        a curve over the computed range.
    """
    errs = []
    for var, dof in curves:
        da = ds[var].sel(influenced_dof=dof, radiating_dof=dof, drop=True)
        ref = da.sel({"method": reference})
        errs.append(abs(da - ref) / abs(ref).max("omega"))
    out = xr.concat(errs, dim="curve").assign_coords(curve=[_short(v, d) for v, d in curves])
    out.attrs = {"long_name": "|x − x_3D| / max |x_3D|", "units": "1"}
    return out


def valid_kl(error, threshold):
    """Largest kL of the grid up to which ``error`` stays <= ``threshold`` at every frequency.

    Parameters
    ----------
    error : xarray.DataArray
        On ``omega`` (one method, e.g. the worst curve of :func:`error_to_peak`),
        with a ``kL`` coordinate.
    threshold : float

    Returns
    -------
    float
        kL of the last grid point before the first exceedance (the largest kL
        if there is none; NaN if the first point already exceeds it).
    """
    e = np.asarray(error.values, float)
    kl = np.asarray(error["kL"].values, float)
    order = np.argsort(kl)
    e, kl = e[order], kl[order]
    bad = np.flatnonzero(~(e <= threshold))
    if bad.size == 0:
        return float(kl[-1])
    return float(kl[bad[0] - 1]) if bad[0] > 0 else float("nan")


def timings(ds):
    """{method: CPU seconds per frequency} from the attrs of :func:`compare_hybrid`."""
    return {str(m): float(ds.attrs[f"{TIMING_ATTR}_{str(m).replace(' ', '_')}"]) for m in ds.method.values}


def plot_curves(panels, x="x", *, ncols=2, xlabel=None, ylabel=None):
    """Coefficient panels: 3D as open circles, the hybrid orders as lines, one colour per family.

    Parameters
    ----------
    panels : list of (title, {family label: DataArray on (method, omega)})
        Each DataArray carries the abscissa ``x`` as a coordinate on ``omega``.
    x : str, default "x"
    ncols : int, default 2
    xlabel : str, optional
        Default from the attrs of ``x``.
    ylabel : str, optional
        Default none (the panel titles name the quantities).

    Returns
    -------
    (matplotlib.figure.Figure, ndarray of Axes)
    """
    from ... import plotting

    ncols = min(ncols, len(panels))
    shape = (-(-len(panels) // ncols), ncols)
    fig, grid = plotting.figure(*shape, width=3.4 * shape[1], height=2.7 * shape[0] + 0.3, squeeze=False)
    axes = grid.ravel()
    for ax, (title, families) in zip(axes, panels):
        for colour, (family, da) in enumerate(families.items()):
            for m in da.method.values:
                m = str(m)
                style = dict(_STYLES[m]) if m in _STYLES else {"linestyle": _ORDER_DASHES.get(int(m.split("=")[-1]), "-")}
                lab = f"{family}, {m}" if family else m
                plotting.line(ax, da.sel({"method": m}), x, label=lab, color=f"C{colour}", xlabel=xlabel, **style)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel(ylabel or "")
    for ax in axes[len(panels):]:
        ax.set_visible(False)
    plotting.shared_legend(fig, axes)
    return fig, axes
