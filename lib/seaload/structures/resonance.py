"""Why two methods put a motion resonance at different frequencies and heights: a term-by-term decomposition.

Paper C (Fig. C-F14, transit draught, head seas) finds the strip-theory pitch
resonance of the GVA 4000 "higher and sharper" than the 3D one, which is
"slightly displaced and less severe" because "the fluid motion between the
pontoons is allowed to transmit out beyond the ends of the pontoons in the 3-D
calculation".  This module measures that statement on any :func:`compare.motions`
dataset.

The 6-dof equations of motion ``Z(omega) xi = F``, ``Z = -omega^2 (M + A) -
i omega B + C`` (:func:`seaload.motions.rao`), are reduced exactly to one
equation for ``dof`` (index p) by eliminating the other dofs o (Schur complement):

    Z_eff = Z_pp - Z_po Z_oo^{-1} Z_op,    F_eff = F_p - Z_po Z_oo^{-1} F_o,    xi_p = F_eff / Z_eff,

and ``Z_eff = C_pp - omega^2 I_eff - i omega B_eff`` defines the effective
inertia I_eff and damping B_eff.  For pitch about the waterline of a platform
whose centre of gravity is high above it, I_eff is well below I_55 + A_55:
surge takes up part of the motion (I_eff ~ I_55 + A_55 - (M_15 + A_15)^2 /
(M_11 + A_11) when the surge damping is small).  The undamped natural
frequency solves ``Re Z_eff = 0`` (omega_n^2 = C_pp / I_eff(omega_n)); there
the response is ``|xi_p| = |F_eff| / (omega_n B_eff)``, the peak of a lightly
damped resonance, with damping ratio ``zeta = B_eff / (2 omega_n I_eff)``.

* :func:`effective_equation` -- I_eff, B_eff, F_eff and xi_p on the frequency grid;
* :func:`resonance_decomposition` -- omega_n and every term at omega_n, per method (the table);
* :func:`term_swaps` -- one method's resonance with some of its terms replaced by
  another method's (which term moves the peak, which sets its height);
* :func:`isolated_hull_strip_motions` -- strip theory of the pontoons (hulls)
  solved one at a time and summed, i.e. without the 2D hydrodynamic interaction
  between them (what 3D partly recovers: the waves between the pontoons
  escape past their ends);
* :func:`resonance_study` -- all of it for one structure and heading, with
  the natural frequencies refined by solving at them.

Frequencies are interpolated linearly between grid points (the matrices, then
Z_eff recomputed); :func:`resonance_study` re-solves at the estimated omega_n,
so the tabulated terms are solved values, not interpolated ones.
"""

import logging

import numpy as np
import xarray as xr
from scipy.optimize import brentq

from ..constants import RIGID_BODY_DOFS
from ..io import finalize_dataset
from .compare import peak_wavelength_ratio

LOG = logging.getLogger(__name__)

__all__ = ["effective_equation", "resonance_decomposition", "term_swaps", "DEFAULT_SWAPS", "table", "TABLE_ROWS",
           "isolated_hull_strip_motions", "resonance_study", "ROTATIONS"]

ROTATIONS = ("Roll", "Pitch", "Yaw")
_INDEX = {d: i + 1 for i, d in enumerate(RIGID_BODY_DOFS)}

#: Swaps of :func:`term_swaps` (terms named by the papers' 1-based indices of ``dof`` p and ``partner`` q:
#: Pitch = 5, Surge = 1): "Apq" the pair (p, q) and (q, p), "A", "B", "F" every term of that kind.
#: (3D's B15 and B11 without its B55 are left out: on the strip's small B55 they give B_eff < 0.)
DEFAULT_SWAPS = (("App",), ("Apq", "Aqq"), ("App", "Apq", "Aqq"), ("Bpp",), ("Bpp", "Bpq", "Bqq"),
                 ("Fp",), ("Fq",), ("F",), ("A", "B"))


def _check_dof(dof, what="dof"):
    if dof not in RIGID_BODY_DOFS:
        raise ValueError(f"{what} must be one of {list(RIGID_BODY_DOFS)}, got {dof!r}")
    return dof


def _one_direction(ds, wave_direction):
    """The dataset at one wave direction (the only one, or the one asked for, rad)."""
    if "excitation_force" not in ds:
        raise ValueError("the dataset has no excitation_force (use seaload.structures.compare.motions)")
    beta = np.atleast_1d(ds.wave_direction.values)
    if wave_direction is None:
        if beta.size != 1:
            raise ValueError(f"the dataset has {beta.size} wave directions: pass wave_direction (rad)")
        i = 0
    else:
        d = np.abs(np.angle(np.exp(1j * (beta - float(wave_direction)))))
        i = int(np.argmin(d))
        if d[i] > 1e-9:
            raise ValueError(f"wave_direction {wave_direction!r} rad is not in the dataset ({beta.tolist()})")
    return ds.isel(wave_direction=i) if "wave_direction" in ds.excitation_force.dims else ds


def _arrays(ds):
    """(omega, M, A, B, C, F) as numpy arrays on (omega, 6, 6) / (omega, 6) for one method and direction."""
    dofs = list(RIGID_BODY_DOFS)
    mat = ("influenced_dof", "radiating_dof")

    def m(name, per_omega):
        da = ds[name].sel(influenced_dof=dofs, radiating_dof=dofs)
        return da.transpose("omega", *mat).values if per_omega else da.transpose(*mat).values

    omega = np.asarray(ds.omega.values, float)
    if omega.ndim != 1 or omega.size < 2 or np.any(np.diff(omega) <= 0) or omega[0] <= 0:
        raise ValueError("the dataset needs at least two increasing frequencies omega > 0")
    c = ds["hydrostatic_stiffness"]
    c = m("hydrostatic_stiffness", "omega" in c.dims)
    if c.ndim == 2:
        c = np.broadcast_to(c, (omega.size, 6, 6))
    f = ds["excitation_force"].sel(influenced_dof=dofs).transpose("omega", "influenced_dof").values
    return omega, m("inertia_matrix", False), m("added_mass", True), m("radiation_damping", True), c, f


def _reduce(omega, mass, a, b, c, f, p):
    """Schur complement of dof p: (Z_eff, F_eff) on omega, and I_eff, B_eff (see module docstring)."""
    w = np.asarray(omega, float)[:, None, None]
    z = -(w**2) * (mass + a) - 1j * w * b + c
    o = [i for i in range(6) if i != p]
    zoo = z[:, o][:, :, o]
    zpo = z[:, p, o]
    zop = z[:, o, p]
    sol = np.linalg.solve(zoo, np.stack([zop, f[:, o]], axis=-1))  # (omega, 5, 2)
    z_eff = z[:, p, p] - np.einsum("wi,wi->w", zpo, sol[..., 0])
    f_eff = f[:, p] - np.einsum("wi,wi->w", zpo, sol[..., 1])
    om = np.asarray(omega, float)
    inertia = (c[:, p, p] - z_eff.real) / om**2
    damping = -z_eff.imag / om
    return z_eff, f_eff, inertia, damping


def _methods(ds):
    if "method" in ds.dims:
        return [str(m) for m in ds.method.values]
    return [None]


def _method(ds, m):
    return ds if m is None else ds.sel({"method": m})


def effective_equation(motions_ds, dof="Pitch", *, wave_direction=None):
    """The single-dof equation of ``dof`` with every other dof eliminated, on the frequency grid.

    Parameters
    ----------
    motions_ds : xarray.Dataset
        :func:`seaload.structures.compare.motions` output (``method`` dimension
        optional): ``inertia_matrix``, ``added_mass``, ``radiation_damping``,
        ``hydrostatic_stiffness``, ``excitation_force`` about one rotation centre.
    dof : str, default "Pitch"
    wave_direction : float, optional
        rad (Capytaine's); required when the dataset has several.

    Returns
    -------
    xarray.Dataset
        On (method, omega): ``effective_inertia`` I_eff (kg m^2 or kg),
        ``effective_damping`` B_eff (kg m^2/s or kg/s), ``effective_excitation``
        F_eff (complex, N m/m or N/m), ``response`` xi_p = F_eff / Z_eff
        (complex, rad/m or m/m; equal to :func:`seaload.motions.rao` of the
        full 6-dof system), ``stiffness`` C_pp.
    """
    p = RIGID_BODY_DOFS.index(_check_dof(dof))
    ds = _one_direction(motions_ds, wave_direction)
    out = []
    for m in _methods(ds):
        omega, mass, a, b, c, f = _arrays(_method(ds, m))
        z_eff, f_eff, inertia, damping = _reduce(omega, mass, a, b, c, f, p)
        one = xr.Dataset({"effective_inertia": ("omega", inertia), "effective_damping": ("omega", damping),
                          "effective_excitation": ("omega", f_eff), "response": ("omega", f_eff / z_eff),
                          "stiffness": ("omega", c[:, p, p].copy())}, coords={"omega": omega})
        out.append(one)
    res = out[0] if _methods(ds) == [None] else xr.concat(out, dim=ds.method)
    res.attrs.update(dof=dof)
    return res


def _interpolated(omega, arrays, x):
    """Arrays (omega, ...) linearly interpolated at x (a scalar inside the grid)."""
    j = int(np.clip(np.searchsorted(omega, x) - 1, 0, len(omega) - 2))
    t = (x - omega[j]) / (omega[j + 1] - omega[j])
    return [(1 - t) * v[j] + t * v[j + 1] for v in arrays]


def _natural_frequency(omega, mass, a, b, c, f, p):
    """(omega_n, interpolated (A, B, C, F) there): the root of Re Z_eff with the largest |F_eff| / (omega B_eff)."""
    z_eff, _, _, _ = _reduce(omega, mass, a, b, c, f, p)
    r = z_eff.real
    brackets = np.nonzero((r[:-1] > 0) & (r[1:] <= 0))[0]
    if brackets.size == 0:
        raise ValueError(f"no resonance of {RIGID_BODY_DOFS[p]} in omega = [{omega[0]:.4g}, {omega[-1]:.4g}] rad/s "
                         "(Re Z_eff never changes sign from + to -)")

    def real_part(x):
        ai, bi, ci, fi = _interpolated(omega, (a, b, c, f), x)
        return _reduce(np.array([x]), mass, ai[None], bi[None], ci[None], fi[None], p)[0].real[0]

    best = None
    for j in brackets:
        x = brentq(real_part, omega[j], omega[j + 1], xtol=1e-12) if r[j + 1] < 0 else omega[j + 1]
        ai, bi, ci, fi = _interpolated(omega, (a, b, c, f), x)
        _, fe, _, be = _reduce(np.array([x]), mass, ai[None], bi[None], ci[None], fi[None], p)
        peak = abs(fe[0]) / (x * abs(be[0])) if be[0] != 0 else np.inf
        if best is None or peak > best[0]:
            best = (peak, x, ai, bi, ci, fi)
    return best[1:]


#: Variables of :func:`resonance_decomposition` (name, long name, units; the table of a notebook).
DECOMPOSITION_VARIABLES = {
    "omega_n": ("Undamped natural frequency, Re Z_eff = 0", "rad/s"),
    "wavelength_over_L_n": ("Deep-water wavelength of omega_n over the reference length", "1"),
    "inertia": ("Rigid-body inertia M_pp", "kg m^2 or kg"),
    "added_mass": ("Added mass A_pp", "kg m^2 or kg"),
    "coupling_inertia": ("I_eff - (M_pp + A_pp): inertia taken up by the other dofs", "kg m^2 or kg"),
    "effective_inertia": ("Effective inertia I_eff", "kg m^2 or kg"),
    "stiffness": ("Hydrostatic stiffness C_pp", "N m/rad or N/m"),
    "damping": ("Radiation damping B_pp", "kg m^2/s or kg/s"),
    "effective_damping": ("Effective damping B_eff", "kg m^2/s or kg/s"),
    "damping_ratio": ("zeta = B_eff / (2 omega_n I_eff)", "1"),
    "excitation": ("|F_p|, exciting force or moment", "N m/m or N/m"),
    "effective_excitation": ("|F_eff|", "N m/m or N/m"),
    "froude_krylov": ("|F_p^FK|, Froude-Krylov part of F_p (when the dataset has it)", "N m/m or N/m"),
    "diffraction": ("|F_p^D|, diffraction part of F_p (when the dataset has it)", "N m/m or N/m"),
    "mass_coupling": ("M_pq (q the partner dof)", "kg m or kg"),
    "added_mass_coupling": ("A_pq", "kg m or kg"),
    "partner_inertia": ("M_qq + A_qq", "kg or kg m^2"),
    "damping_coupling": ("B_pq", "kg m/s or kg/s"),
    "partner_damping": ("B_qq", "kg/s or kg m^2/s"),
    "partner_excitation": ("|F_q|", "N/m or N m/m"),
    "peak_estimate": ("|F_eff| / (omega_n B_eff): response at omega_n (< 0 if B_eff < 0)", "rad/m or m/m"),
    "peak_estimate_normalised": ("peak_estimate / k_n (rotations, per wave slope) or / 1 (translations)", "1"),
    "grid_peak_normalised": ("Largest |xi_p| on the frequency grid, normalised as peak_estimate_normalised", "1"),
    "grid_peak_wavelength_over_L": ("lambda / L of the grid peak (parabola-refined)", "1"),
}


def resonance_decomposition(motions_ds, dof="Pitch", *, partner="Surge", wave_direction=None, reference_length=None):
    """The resonance of ``dof`` term by term for each method: natural frequency, inertias, damping, forcing.

    Parameters
    ----------
    motions_ds : xarray.Dataset
        :func:`seaload.structures.compare.motions` output (see
        :func:`effective_equation`), ``g`` coordinate for the wavelengths.
    dof : str, default "Pitch"
    partner : str, default "Surge"
        The dof whose couplings with ``dof`` are tabulated (all other dofs are
        eliminated exactly in any case).
    wave_direction : float, optional
        rad; required when the dataset has several.
    reference_length : float, optional
        m; default ``motions_ds.attrs["reference_length"]``.

    Returns
    -------
    xarray.Dataset
        On ``method``: the variables of :data:`DECOMPOSITION_VARIABLES` at
        omega_n (linear interpolation between grid points; solve at omega_n
        for solved values, as :func:`resonance_study` does);
        ``froude_krylov`` and ``diffraction`` only when the dataset has
        ``Froude_Krylov_force`` and ``diffraction_force``.  If Re Z_eff
        has several roots in the grid, the one with the largest peak estimate.

    Raises
    ------
    ValueError
        Unknown dofs, several directions without ``wave_direction``, or no
        resonance inside the grid.
    """
    p = RIGID_BODY_DOFS.index(_check_dof(dof))
    q = RIGID_BODY_DOFS.index(_check_dof(partner, "partner"))
    if q == p:
        raise ValueError("partner must differ from dof")
    if reference_length is None:
        reference_length = motions_ds.attrs.get("reference_length", np.nan)
    length = float(reference_length)
    if not (np.isfinite(length) and length > 0):
        raise ValueError("reference_length (m) is needed: pass it or use a compare.motions dataset")
    g = float(motions_ds["g"]) if "g" in motions_ds.coords else 9.81
    ds = _one_direction(motions_ds, wave_direction)
    methods = _methods(ds)
    eq = effective_equation(motions_ds, dof, wave_direction=wave_direction)
    rows = []
    for m in methods:
        omega, mass, a, b, c, f = _arrays(_method(ds, m))
        x, ai, bi, ci, fi = _natural_frequency(omega, mass, a, b, c, f, p)
        _, fe, ie, be = _reduce(np.array([x]), mass, ai[None], bi[None], ci[None], fi[None], p)
        k = x * x / g
        norm = k if dof in ROTATIONS else 1.0
        curve = abs(_method(eq, m).response) / (np.asarray(omega) ** 2 / g if dof in ROTATIONS else 1.0)
        curve = curve.assign_coords(wavelength_over_L=("omega", 2 * np.pi * g / omega**2 / length))
        row = {"omega_n": x, "wavelength_over_L_n": 2 * np.pi / k / length, "inertia": mass[p, p],
               "added_mass": ai[p, p], "effective_inertia": ie[0],
               "coupling_inertia": ie[0] - mass[p, p] - ai[p, p], "stiffness": ci[p, p], "damping": bi[p, p],
               "effective_damping": be[0], "damping_ratio": be[0] / (2 * x * ie[0]), "excitation": abs(fi[p]),
               "effective_excitation": abs(fe[0]), "mass_coupling": mass[p, q], "added_mass_coupling": ai[p, q],
               "partner_inertia": mass[q, q] + ai[q, q], "damping_coupling": bi[p, q], "partner_damping": bi[q, q],
               "partner_excitation": abs(fi[q]), "peak_estimate": abs(fe[0]) / (x * be[0]),
               "peak_estimate_normalised": abs(fe[0]) / (x * be[0]) / norm,
               "grid_peak_normalised": float(curve.max()),
               "grid_peak_wavelength_over_L": peak_wavelength_ratio(curve)}
        for name, var in (("froude_krylov", "Froude_Krylov_force"), ("diffraction", "diffraction_force")):
            if var in ds:
                part = _method(ds, m)[var].sel(influenced_dof=dof).transpose("omega").values
                row[name] = abs(_interpolated(omega, (part,), x)[0])
        rows.append(row)
    data = {}
    for name, (long_name, units) in DECOMPOSITION_VARIABLES.items():
        if not all(name in r for r in rows):
            continue
        vals = np.array([float(r[name]) for r in rows])
        data[name] = (("method",), vals, {"long_name": long_name, "units": units})
    coords = {"method": [m if m is not None else "" for m in methods]}
    out = xr.Dataset(data, coords=coords)
    if methods == [None]:
        out = out.isel(method=0, drop=True)
    out.attrs.update(dof=dof, partner=partner, dof_index=_INDEX[dof], partner_index=_INDEX[partner],
                     reference_length=length)
    return out


#: Rows of :func:`table`: (variable, label with {p}, {q} the dof indices, scale, unit shown).
TABLE_ROWS = (
    ("omega_n", "natural frequency omega_n", 1.0, "rad/s"),
    ("wavelength_over_L_n", "lambda_n / L", 1.0, "-"),
    ("inertia", "I{p}{p} (mass model)", 1e9, "1e9 kg m2"),
    ("added_mass", "A{p}{p}(omega_n)", 1e9, "1e9 kg m2"),
    ("coupling_inertia", "inertia taken by the other dofs", 1e9, "1e9 kg m2"),
    ("effective_inertia", "I_eff", 1e9, "1e9 kg m2"),
    ("stiffness", "C{p}{p}", 1e9, "1e9 N m"),
    ("damping", "B{p}{p}(omega_n)", 1e9, "1e9 kg m2/s"),
    ("effective_damping", "B_eff", 1e9, "1e9 kg m2/s"),
    ("damping_ratio", "zeta = B_eff / (2 omega_n I_eff)", 1.0, "-"),
    ("excitation", "|F{p}|", 1e6, "1e6 N m/m"),
    ("froude_krylov", "|F{p}| Froude-Krylov", 1e6, "1e6 N m/m"),
    ("diffraction", "|F{p}| diffraction", 1e6, "1e6 N m/m"),
    ("effective_excitation", "|F_eff|", 1e6, "1e6 N m/m"),
    ("added_mass_coupling", "A{p}{q}", 1e6, "1e6 kg m"),
    ("damping_coupling", "B{p}{q}", 1e6, "1e6 kg m/s"),
    ("peak_estimate_normalised", "peak |F_eff| / (omega_n B_eff), normalised", 1.0, "-"),
    ("grid_peak_normalised", "largest value on the grid, normalised", 1.0, "-"),
)


def table(decomposition, rows=TABLE_ROWS):
    """A printable table (pandas DataFrame: quantities x methods, plus the unit) of :func:`resonance_decomposition`.

    Units of the rows are those of a rotation (``dof`` pitch, roll or yaw);
    values are divided by the shown scale.
    """
    import pandas as pd

    p, q = decomposition.attrs["dof_index"], decomposition.attrs["partner_index"]
    methods = [str(m) for m in np.atleast_1d(decomposition.method.values)] if "method" in decomposition.dims else [""]
    data = {}
    for name, label, scale, unit in rows:
        if name not in decomposition:
            continue
        vals = np.atleast_1d(decomposition[name].values) / scale
        data[label.format(p=p, q=q)] = [unit] + [float(v) for v in vals]
    return pd.DataFrame.from_dict(data, orient="index", columns=["unit"] + methods)


def _swap_entries(term, p, q):
    """Index sets ([(i, j)] for matrices, [i] for forces) and the variable a swap term replaces."""
    all6 = [(i, j) for i in range(6) for j in range(6)]
    table = {"App": ("added_mass", [(p, p)]), "Apq": ("added_mass", [(p, q), (q, p)]),
             "Aqq": ("added_mass", [(q, q)]), "Bpp": ("radiation_damping", [(p, p)]),
             "Bpq": ("radiation_damping", [(p, q), (q, p)]), "Bqq": ("radiation_damping", [(q, q)]),
             "Fp": ("excitation_force", [p]), "Fq": ("excitation_force", [q]),
             "A": ("added_mass", all6), "B": ("radiation_damping", all6), "F": ("excitation_force", list(range(6)))}
    if term not in table:
        raise ValueError(f"unknown swap term {term!r}: expected one of {list(table)}")
    return table[term]


def _label(terms, p, q):
    names = {"App": f"A{p}{p}", "Apq": f"A{p}{q}", "Aqq": f"A{q}{q}", "Bpp": f"B{p}{p}", "Bpq": f"B{p}{q}",
             "Bqq": f"B{q}{q}", "Fp": f"F{p}", "Fq": f"F{q}", "A": "all A", "B": "all B", "F": "all F"}
    return " + ".join(names[t] for t in terms)


def term_swaps(motions_ds, base, other, *, swaps=DEFAULT_SWAPS, dof="Pitch", partner="Surge", wave_direction=None,
               reference_length=None):
    """The resonance of method ``base`` with some of its terms replaced by method ``other``'s.

    Which term moves the natural frequency (the inertias) and which sets the
    peak height (damping, forcing): e.g. ``term_swaps(mot, "strip", "3d")``.
    Both methods share the frequency grid; the mass and hydrostatics are
    never swapped (:func:`compare.motions` gives every method the same).

    Parameters
    ----------
    motions_ds : xarray.Dataset
        :func:`compare.motions` output with both methods.
    base, other : str
        Method labels.
    swaps : sequence of sequences of str
        Each entry a group of terms replaced together: ``"App"``, ``"Apq"``
        (both off-diagonal entries), ``"Aqq"``, the same with ``B``, ``"Fp"``,
        ``"Fq"``, or ``"A"``, ``"B"``, ``"F"`` (all terms of that kind); p is
        ``dof``, q ``partner``.
    dof, partner, wave_direction, reference_length
        As :func:`resonance_decomposition`.

    Returns
    -------
    xarray.Dataset
        :func:`resonance_decomposition` on a ``method`` dimension labelled
        ``base``, ``"<base> with <other>'s <terms>"`` for each swap, and ``other``.
    """
    methods = _methods(motions_ds)
    for m in (base, other):
        if m not in methods:
            raise ValueError(f"method {m!r} is not in the dataset ({methods})")
    p = RIGID_BODY_DOFS.index(_check_dof(dof))
    q = RIGID_BODY_DOFS.index(_check_dof(partner, "partner"))
    ds = _one_direction(motions_ds, wave_direction)
    ip, iq = _INDEX[dof], _INDEX[partner]
    b_ds, o_ds = _method(ds, base), _method(ds, other)
    variants, labels = [b_ds], [base]
    for group in swaps:
        group = tuple(group)
        v = b_ds.copy(deep=True)
        for term in group:
            name, entries = _swap_entries(term, p, q)
            dofs = list(RIGID_BODY_DOFS)
            for e in entries:
                if name == "excitation_force":
                    sel = {"influenced_dof": dofs[e]}
                else:
                    sel = {"influenced_dof": dofs[e[0]], "radiating_dof": dofs[e[1]]}
                v[name].loc[sel] = o_ds[name].sel(sel).values
        variants.append(v)
        labels.append(f"{base} with {other}'s {_label(group, ip, iq)}")
    variants.append(o_ds)
    labels.append(other)
    keep = ["inertia_matrix", "added_mass", "radiation_damping", "hydrostatic_stiffness", "excitation_force"]
    stacked = xr.concat([v[keep].drop_vars("method", errors="ignore") for v in variants],
                        dim=xr.DataArray(labels, dims="method", name="method"), coords="minimal", compat="override")
    stacked.attrs.update(motions_ds.attrs)
    if "g" in motions_ds.coords:
        stacked = stacked.assign_coords(g=motions_ds["g"])
    return resonance_decomposition(stacked, dof, partner=partner, reference_length=reference_length)


def isolated_hull_strip_motions(structure, omega, wave_direction, *, water_depth=np.inf, n_stations=20):
    """Strip theory with each pontoon (hull) solved alone and the results summed: no 2D interaction between them.

    The same strip hull, columns (Morison) and common mass and hydrostatics as
    the ``"strip"`` method of :func:`seaload.structures.compare.motions`, but
    every hull of the section is a strip hull of its own (at its own y), so
    the 2D waves radiated and diffracted by one pontoon never reach the other.
    The ``"strip"`` and this differ only by that interaction, which in 2D is
    complete (an infinitely long gap traps the waves) and in 3D partial (the
    waves between finite pontoons escape past their ends: paper C on C-F14).

    Parameters
    ----------
    structure : seaload.structures.Structure
    omega : array_like
        rad/s.
    wave_direction : float or array_like
        rad (Capytaine's).
    water_depth : float
        m.
    n_stations : int
        Strip stations.

    Returns
    -------
    xarray.Dataset
        As one method of :func:`compare.motions` (``added_mass``,
        ``radiation_damping``, ``Froude_Krylov_force``, ``diffraction_force``,
        ``excitation_force``, ``RAO``, ``hydrostatic_stiffness``,
        ``inertia_matrix``) about (0, 0, 0).
    """
    from dataclasses import replace

    from ..morison import morison_model
    from ..motions import rao
    from ..strip import StripHull, strip_theory
    from ..strip.hull import Strip
    from . import compare

    omega, beta = compare._grid(omega, wave_direction)
    hull = structure.strip_hull(n_stations)
    n_hulls = hull.n_hulls
    if n_hulls is None or n_hulls < 2:
        raise ValueError(f"{structure.name}: isolated hulls need a strip hull of two or more hulls per section")
    kw = dict(water_depth=water_depth, rho=structure.rho, g=structure.g, reference_point=compare._CENTRE)
    total = None
    for h in range(n_hulls):
        cache = {}
        strips = []
        for s in hull.strips:
            key = id(s.section)
            if key not in cache:
                cache[key] = replace(s.section, hulls=(s.section.hulls[h],), _cache={},
                                     name=f"{s.section.name} hull {h}")
            strips.append(Strip(s.x_start, s.x_end, cache[key], s.submerged))
        one = compare._coefficients(strip_theory(StripHull(strips, name=f"{hull.name} hull {h}"), omega, beta,
                                                 **kw))
        total = one if total is None else total + one
    extra = compare.strip_morison_elements(structure)
    if extra:
        total = total + compare._coefficients(morison_model(extra, omega, beta, **kw))
    _, inertia, stiffness = compare._common(structure)
    total = total.assign_coords(omega=omega, wave_direction=beta)
    total["RAO"] = rao(total, inertia_matrix=inertia, hydrostatic_stiffness=stiffness).reset_coords(drop=True)
    total["hydrostatic_stiffness"] = stiffness.reset_coords(drop=True)
    total["inertia_matrix"] = inertia.reset_coords(drop=True)
    return total


def _solve(structure, omega, beta, methods, isolated, panel_size, n_stations, water_depth):
    from . import compare

    mot = compare.motions(structure, omega, beta, methods=methods, water_depth=water_depth, panel_size=panel_size,
                          n_stations=n_stations)
    if isolated:
        iso = isolated_hull_strip_motions(structure, omega, beta, water_depth=water_depth, n_stations=n_stations)
        iso = iso.assign_coords(method="strip_isolated").expand_dims("method")
        keep = [v for v in mot.data_vars if v in iso.data_vars]
        inertia = mot["inertia_matrix"]
        mot = xr.concat([mot[keep].drop_vars("inertia_matrix"), iso[keep].drop_vars("inertia_matrix")], dim="method",
                        coords="minimal", compat="override", combine_attrs="override")
        mot["inertia_matrix"] = inertia
    return mot


#: A natural frequency within this of a solved frequency needs no refinement, rad/s.
_REFINED = 1e-3


def resonance_study(structure, omega, *, heading_deg=0.0, dof="Pitch", partner="Surge", methods=("strip", "3d"),
                    isolated=True, panel_size=None, n_stations=20, water_depth=np.inf, refine=2, swaps=DEFAULT_SWAPS):
    """The resonance of ``dof`` of one structure by several methods, term by term (paper C, C-F14).

    Solves :func:`compare.motions` (and :func:`isolated_hull_strip_motions`,
    labelled ``"strip_isolated"``, when ``isolated``) on ``omega``, finds
    each method's natural frequency (:func:`resonance_decomposition`) and,
    with ``refine``, solves every method again at those frequencies (until
    each omega_n is within 1e-3 rad/s of a solved frequency) so that the
    table interpolates between solved values next to omega_n.

    Parameters
    ----------
    structure : seaload.structures.Structure
    omega : array_like
        rad/s, bracketing the resonances.
    heading_deg : float, default 0
        The structure's paper heading (0 = head seas).
    dof, partner : str
        As :func:`resonance_decomposition`.
    methods : sequence
        Methods of :func:`compare.motions`.
    isolated : bool, default True
        Add the strip theory without the interaction of the hulls.
    panel_size, n_stations, water_depth
        As :func:`compare.motions`.
    refine : int, default 2
        Passes of re-solving at the estimated natural frequencies (0: none);
        each pass adds at most one frequency per method.
    swaps : sequence
        :func:`term_swaps` groups, base ``"strip"`` and other ``"3d"`` (both
        must be in ``methods``; ``()`` for none).

    Returns
    -------
    (motions, decomposition, swaps) : xarray.Dataset
        The motions on the (refined) grid, the decomposition per method, the
        term swaps (an empty Dataset when not asked).
    """
    from .headings import heading_to_wave_direction

    beta = float(heading_to_wave_direction(float(heading_deg), structure.paper))
    omega = np.sort(np.atleast_1d(np.asarray(omega, float)))
    mot = _solve(structure, omega, [beta], methods, isolated, panel_size, n_stations, water_depth)
    if int(refine) != refine or refine < 0:
        raise ValueError(f"refine must be an integer >= 0, got {refine!r}")
    dec = resonance_decomposition(mot, dof, partner=partner)
    for _ in range(int(refine)):
        grid = mot.omega.values
        extra = np.array(sorted({float(x) for x in dec.omega_n.values}))
        extra = extra[np.min(np.abs(extra[:, None] - grid[None, :]), axis=1) > _REFINED]
        if not extra.size:
            break
        more = _solve(structure, extra, [beta], methods, isolated, panel_size, n_stations, water_depth)
        inertia = mot["inertia_matrix"]
        mot = xr.concat([mot.drop_vars("inertia_matrix"), more.drop_vars("inertia_matrix")], dim="omega",
                        data_vars="minimal", coords="minimal", compat="override",
                        combine_attrs="override").sortby("omega")
        mot["inertia_matrix"] = inertia
        dec = resonance_decomposition(mot, dof, partner=partner)
    params = {"structure": structure.name, "omega": omega.tolist(), "heading_deg": float(heading_deg), "dof": dof,
              "partner": partner, "methods": list(methods), "isolated": bool(isolated), "panel_size": panel_size,
              "n_stations": int(n_stations), "water_depth": float(water_depth), "refine": int(refine)}
    sw = xr.Dataset()
    if swaps:
        sw = finalize_dataset(term_swaps(mot, "strip", "3d", swaps=swaps, dof=dof, partner=partner),
                              method="resonance term swaps", parameters=params)
    dec = finalize_dataset(dec, method="resonance decomposition", parameters=params)
    mot = finalize_dataset(mot, method="+".join(str(m) for m in mot.method.values), parameters=params)
    return mot, dec, sw
