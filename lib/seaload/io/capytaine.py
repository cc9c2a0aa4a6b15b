"""Capytaine interoperability: its datasets and netCDF files as workbook datasets, and merges of both.

The workbook's datasets use Capytaine's vocabulary (dims ``omega``, ``wave_direction``, ``radiating_dof``,
``influenced_dof``; ``added_mass``, ``radiation_damping``, ``excitation_force``...; e^{-i omega t}), so a
Capytaine result needs only the workbook's attrs and plain string coordinates to become one.  Two solves of
the same problem agree only to round-off (BLAS threads, summation order: measured 2.5e-16 of the largest added
mass between :func:`seaload.bem3d.solve_body` and a default ``capytaine.BEMSolver``), which
``xarray.merge``'s default exact comparison reports as a conflict: :func:`merge_with_capytaine` checks the
overlap against a tolerance instead, then merges.
"""

import numpy as np
import xarray as xr

from .datasets import WALL_CLOCK_ATTRS, finalize_dataset

__all__ = ["from_capytaine", "merge_with_capytaine", "is_capytaine_dataset"]

#: Relative agreement (to the largest |value| of a variable) required of the overlap of two merged datasets:
#: far above round-off (1e-16 ... 1e-14), far below any difference of method or mesh (1e-4 and up).
MERGE_RTOL = 1e-10


def is_capytaine_dataset(ds):
    """True for a dataset made by Capytaine (``assemble_dataset`` sets ``attrs["capytaine_version"]``)."""
    return "capytaine_version" in ds.attrs


def _plain_coords(ds):
    """Capytaine's pandas-categorical dof coordinates as plain strings (netCDF and merges need them)."""
    out = ds.copy()
    for name in list(out.coords):
        if str(out[name].dtype) in ("category", "object"):
            out = out.assign_coords({name: (out[name].dims, np.asarray(out[name].values).astype(str))})
    return out


def from_capytaine(ds, *, parameters=None, method="capytaine"):
    """A Capytaine dataset (``capytaine.assemble_dataset`` or one of its netCDF files) as a workbook dataset.

    Parameters
    ----------
    ds : xarray.Dataset
        Capytaine's output, complex values merged (:func:`capytaine.io.xarray.merge_complex_values`).
    parameters : dict, optional
        Inputs to record in ``attrs["parameters"]``; default Capytaine's own
        attrs (its version and solver settings), wall-clock ones left out.
    method : str, default "capytaine"
        ``attrs["method"]``.

    Returns
    -------
    xarray.Dataset
        Same values; string dof coordinates; ``units``/``long_name`` on every variable, the workbook's
        provenance attrs; no wall-clock attrs.
    """
    if not isinstance(ds, xr.Dataset):
        raise ValueError(f"expected an xarray.Dataset, got {type(ds).__name__}")
    if not is_capytaine_dataset(ds):
        raise ValueError("not a Capytaine dataset (no capytaine_version attr, set by capytaine.assemble_dataset)")
    out = _plain_coords(ds)
    out.attrs = {k: v for k, v in out.attrs.items() if k not in WALL_CLOCK_ATTRS}
    if parameters is None:
        parameters = {"capytaine_attrs": dict(out.attrs)}
    return finalize_dataset(out, parameters=parameters, method=method)


def _check_overlap(ours, theirs, rtol):
    """Raise ValueError if a variable shared by both differs by more than rtol x its largest |value|."""
    for name in sorted(set(ours.data_vars) & set(theirs.data_vars)):
        a, b = xr.align(ours[name], theirs[name], join="inner")
        if a.size == 0 or a.dtype.kind not in "fcib":
            continue
        a, b = np.asarray(a.values), np.asarray(b.values)
        both = np.isfinite(a) & np.isfinite(b)
        scale = float(np.abs(a[both]).max()) if both.any() else 0.0
        diff = float(np.abs(a[both] - b[both]).max()) if both.any() else 0.0
        if diff > rtol * scale:
            raise ValueError(f"{name!r} differs where both datasets define it: max |difference| {diff:.3g} = "
                             f"{diff / scale:.3g} of its largest value (allowed {rtol:g}); not the same problem "
                             "(mesh, method, depth?)")


def merge_with_capytaine(ours, theirs, *, rtol=MERGE_RTOL):
    """Merge a workbook dataset with a Capytaine one (e.g. other frequencies, or Capytaine's extra variables).

    Parameters
    ----------
    ours : xarray.Dataset
        A workbook dataset (e.g. from :func:`seaload.bem3d.solve_body` or :func:`seaload.io.load_dataset`).
    theirs : xarray.Dataset
        Capytaine's ``assemble_dataset`` output, or a workbook dataset.
    rtol : float, default :data:`MERGE_RTOL`
        Required agreement of the variables both define on shared coordinates.

    Returns
    -------
    xarray.Dataset
        Outer union on every coordinate; ``ours`` where both define a value; ``ours``'s attrs.

    Raises
    ------
    ValueError
        If the overlap disagrees (different mesh, method or depth), or ``theirs`` is not a Capytaine or
        workbook dataset.
    """
    if "seaload_schema" not in theirs.attrs:
        theirs = from_capytaine(theirs)
    theirs = _plain_coords(theirs)
    ours = _plain_coords(ours)
    for coord in ("rho", "g", "water_depth"):
        if coord in ours.coords and coord in theirs.coords and not np.array_equal(ours[coord].values,
                                                                                   theirs[coord].values):
            raise ValueError(f"{coord} differs: {ours[coord].values!r} here, {theirs[coord].values!r} in the other")
    _check_overlap(ours, theirs, rtol)
    merged = ours.combine_first(theirs)
    merged.attrs = dict(ours.attrs)
    return merged
