"""Dataset finalisation, atomic netCDF writing and reading, in the project schema.

On disk, complex variables are split the way Capytaine does
(:func:`capytaine.io.xarray.separate_complex_values`: a leading ``complex``
dimension with coordinates ``["re", "im"]``), so a workbook file opens in
Capytaine's tools and Capytaine's files merge with ours.  Files are netCDF-4
written with h5netcdf; they carry no wall-clock time stamps, so the same
inputs give the same bytes.
"""

import json
import logging
import math
import subprocess
from pathlib import Path

import numpy as np
import xarray as xr

from .atomic import atomic_write
from .attributes import attrs_for

LOG = logging.getLogger(__name__)

SCHEMA_ATTR = "seaload_schema"
SCHEMA_VERSION = "1"

#: attrs that other tools (Capytaine, papermill) add and that would make outputs
#: depend on the wall clock; dropped by :func:`finalize_dataset` and on save.
WALL_CLOCK_ATTRS = ("creation_of_dataset", "start_of_computation", "end_of_computation", "date", "run_uuid")

CONVENTIONS = (
    "time factor exp(-i omega t); z up, origin on the mean free surface; "
    "wave_direction = direction of propagation (rad, from +x towards +y); "
    "dofs Surge, Sway, Heave (m) and Roll, Pitch, Yaw (rad) about rotation_center; "
    "forces on the body, per unit wave amplitude"
)


def canonical_json(obj):
    """JSON text of ``obj`` with sorted keys and exact floats: the same value always gives the same text.

    numpy scalars and arrays, tuples, ``inf`` and ``nan`` are accepted (floats
    are written with ``repr``, which round-trips exactly).
    """
    return json.dumps(_plain(obj), sort_keys=True, separators=(",", ":"), allow_nan=True)


def _plain(obj):
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return {"__array__": _plain(obj.tolist()), "dtype": str(obj.dtype)}
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer, int)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        return repr(x) if not math.isfinite(x) else x
    if isinstance(obj, (np.complexfloating, complex)):
        return {"re": _plain(obj.real), "im": _plain(obj.imag)}
    if isinstance(obj, (str, type(None))):
        return obj
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"cannot turn {type(obj).__name__} into canonical JSON: {obj!r}")


def git_commit():
    """The repository's HEAD commit, with ``-dirty`` if ``lib/`` or ``notebooks/`` has uncommitted changes; ``""`` outside git."""
    from ..paths import REPO_ROOT

    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, check=True, timeout=10
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--", "lib", "notebooks"],
            cwd=REPO_ROOT, capture_output=True, text=True, check=True, timeout=10,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""
    return head + ("-dirty" if dirty else "")


def finalize_dataset(ds, *, parameters=None, method=None):
    """Apply the project's attrs and provenance to ``ds`` (returns a new dataset).

    Parameters
    ----------
    ds : xarray.Dataset
        Output of any solver of the workbook, or of Capytaine.
    parameters : dict, optional
        Every input that determined the result (notebook parameters, geometry,
        resolution); stored as canonical JSON in ``attrs["parameters"]``.
    method : str, optional
        Short name of the method, stored in ``attrs["method"]``.

    Notes
    -----
    ``long_name``/``units`` come from the one table
    :data:`seaload.io.attributes.VARIABLE_ATTRS`; attrs already set on a
    variable are kept.  Wall-clock attrs (:data:`WALL_CLOCK_ATTRS`) are removed.
    """
    from .. import __version__

    ds = ds.copy()
    per_length = bool(int(ds.attrs.get("per_unit_length", 0)))
    for name in list(ds.variables):
        table = attrs_for(name, per_unit_length=per_length)
        for key, value in table.items():
            ds[name].attrs.setdefault(key, value)
    for key in WALL_CLOCK_ATTRS:
        ds.attrs.pop(key, None)
    ds.attrs[SCHEMA_ATTR] = SCHEMA_VERSION
    ds.attrs["seaload_version"] = __version__
    ds.attrs["git_commit"] = git_commit()
    ds.attrs["conventions"] = CONVENTIONS
    if method is not None:
        ds.attrs["method"] = str(method)
    if parameters is not None:
        ds.attrs["parameters"] = canonical_json(parameters)
    return ds


#: Provenance attrs that :func:`save_dataset` requires on every dataset it writes.
PROVENANCE_ATTRS = ("parameters", "method", "git_commit", "seaload_version")


def combined_provenance(parts):
    """``(parameters, method)`` of a dataset stacked from ``{name: dataset}``.

    ``parameters`` maps each part's name to its own ``attrs["parameters"]``
    (decoded JSON, ``None`` where a part has none); ``method`` is the parts'
    distinct methods in order, joined by ``" + "``.  Used by every function
    that stacks studies into one dataset, so that no stacking loses the
    inputs of a part.
    """
    import json

    parameters, methods = {}, []
    for name, part in parts.items():
        raw = part.attrs.get("parameters")
        parameters[str(name)] = json.loads(raw) if isinstance(raw, str) else raw
        method = part.attrs.get("method")
        if method is not None and str(method) not in methods:
            methods.append(str(method))
    return parameters, " + ".join(methods) if methods else None


def stack_cases(studies):
    """Stack ``{case name: study dataset}`` along a ``case`` dimension (outer join: missing values are NaN).

    The parts' own attrs are dropped (with them any machine-dependent timing); each case's ``parameters`` and
    ``method`` are kept as ``{case: parameters}`` (:func:`combined_provenance`), and the parts' ``abscissa``
    attrs as ``abscissae``.
    """
    names = list(studies)
    ds = xr.concat([studies[n].drop_attrs(deep=False) for n in names], dim="case", join="outer", coords="different", compat="equals")
    ds = ds.assign_coords(case=names)
    ds["case"].attrs = {"long_name": "Case"}
    abscissae = {n: studies[n].attrs["abscissa"] for n in names if "abscissa" in studies[n].attrs}
    if abscissae:
        ds.attrs["abscissae"] = str(abscissae)
    parameters, method = combined_provenance(studies)
    return finalize_dataset(ds, parameters=parameters, method=method)


def _netcdf_attrs(attrs):
    """Attrs that netCDF can store: str, int, float (bool -> int, others -> canonical JSON)."""
    out = {}
    for key, value in attrs.items():
        if key in WALL_CLOCK_ATTRS:
            continue
        if isinstance(value, (bool, np.bool_)):
            out[key] = int(value)
        elif isinstance(value, (str, int, float, np.integer, np.floating)):
            out[key] = value
        else:
            out[key] = canonical_json(value)
    return out


def _separate_complex(ds):
    ds = ds.copy()
    for name in list(ds.coords):
        if isinstance(getattr(ds[name], "dtype", None), object) and str(ds[name].dtype) == "category":
            ds[name] = ds[name].astype(str)  # Capytaine's pandas-categorical dof coordinates
    has_complex = False
    for name in list(ds.data_vars):
        da = ds[name]
        if np.iscomplexobj(da.values):
            new = xr.DataArray(np.stack([da.values.real, da.values.imag]), dims=("complex",) + da.dims, attrs=da.attrs)
            ds[name] = new
            has_complex = True
    if has_complex:
        ds = ds.assign_coords(complex=["re", "im"])
        ds["complex"].attrs = attrs_for("complex")
    for name in list(ds.coords):
        if np.iscomplexobj(ds[name].values):
            raise ValueError(f"complex coordinate {name!r} cannot be written; make it a data variable")
    return ds


def _merge_complex(ds):
    if "complex" not in ds.dims:
        return ds
    ds = ds.copy()
    for name in list(ds.data_vars):
        da = ds[name]
        if "complex" in da.dims:
            dims = tuple(d for d in da.dims if d != "complex")
            values = da.sel(complex="re").transpose(*dims).values + 1j * da.sel(complex="im").transpose(*dims).values
            ds[name] = xr.DataArray(values, dims=dims, attrs=da.attrs)
    return ds.drop_vars("complex")


#: attrs holding the SHA-256 of a file's payload (every variable's name, dims and values), written by
#: :func:`save_dataset` and verified by :func:`load_dataset`: any change of a value, from a damaged disk block to
#: a flipped bit, is a ValueError instead of a silently different dataset.
CHECKSUM_ATTR = "payload_sha256"


def payload_checksum(ds):
    """SHA-256 (hex) of the values of every variable of ``ds`` (complex values split), in name order.

    Numbers are hashed as float64 or int64 bytes, strings as UTF-8 text, so the checksum does not depend on
    how netCDF stores a dtype (``<U5`` or object strings, int8 booleans).
    """
    import hashlib

    h = hashlib.sha256()
    for name in sorted(str(v) for v in ds.variables):
        da = ds[name]
        if name == CHECKSUM_ATTR:
            continue
        values = np.asarray(da.values)
        h.update(f"{name}\0{','.join(map(str, da.dims))}\0{values.shape}\0".encode())
        if values.dtype.kind in "biu":
            h.update(np.ascontiguousarray(values, dtype=np.int64).tobytes())
        elif values.dtype.kind == "f":
            h.update(np.ascontiguousarray(values, dtype=np.float64).tobytes())
        elif values.dtype.kind == "c":
            h.update(np.ascontiguousarray(values, dtype=np.complex128).tobytes())
        else:
            h.update("\0".join(str(v) for v in values.ravel()).encode())
    return h.hexdigest()


def save_dataset(ds, path, *, require_provenance=True):
    """Write ``ds`` to ``path`` (netCDF-4 via h5netcdf), atomically.

    The file is written to a temporary name in the same folder and renamed
    over ``path`` only when complete, so an interrupted run never leaves a
    half-written file.  Complex variables are split as Capytaine does.

    Parameters
    ----------
    ds : xarray.Dataset
        A dataset finalised with :func:`finalize_dataset`, with the provenance
        attrs :data:`PROVENANCE_ATTRS` and named dimensions (else ValueError).
    path : str or pathlib.Path
        Target file, conventionally ``seaload.paths.DATA / "<notebook stem>.nc"``.
    require_provenance : bool, default True
        False only for the solve cache's internal entries (:func:`seaload.io.cached`), keyed on their parameters.

    Returns
    -------
    pathlib.Path
        The path written.
    """
    path = Path(path)
    if SCHEMA_ATTR not in ds.attrs:
        raise ValueError("save_dataset expects a dataset passed through seaload.io.finalize_dataset")
    missing = [key for key in PROVENANCE_ATTRS if key not in ds.attrs] if require_provenance else []
    if missing:
        raise ValueError(f"save_dataset: the dataset has no {', '.join(missing)} attr(s); pass parameters= and method= "
                         "to seaload.io.finalize_dataset (stacked studies: seaload.io.combined_provenance)")
    unnamed = [dim for dim in ds.dims if str(dim) in ("i", "j", "k", "n") or str(dim).startswith("dim_")]
    if unnamed:
        raise ValueError(f"save_dataset: dimension(s) {unnamed} have no meaningful name; rename them after the "
                         "quantity they index")
    path.parent.mkdir(parents=True, exist_ok=True)
    out = _separate_complex(ds)
    out.attrs = _netcdf_attrs(out.attrs)
    out.attrs[CHECKSUM_ATTR] = payload_checksum(out)
    for name in out.variables:
        out[name].attrs = _netcdf_attrs(out[name].attrs)
    atomic_write(path, lambda tmp: out.to_netcdf(tmp, engine="h5netcdf", invalid_netcdf=False))
    LOG.info("wrote %s", path)
    return path


def load_dataset(path):
    """Read a dataset written by :func:`save_dataset`, or a Capytaine netCDF file (complex values merged back).

    A Capytaine file (``capytaine.export_dataset``; no workbook schema attr, Capytaine's coordinates) is
    returned as a workbook dataset through :func:`seaload.io.capytaine.from_capytaine`.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is not a netCDF file, or neither a seaload nor a Capytaine dataset.
    """
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(path)
    ds = None
    errors = []
    for engine in ("h5netcdf", "scipy"):  # netCDF-4 (ours, Capytaine's with h5netcdf) or netCDF-3 (scipy)
        try:
            with xr.open_dataset(path, engine=engine) as raw:
                ds = raw.load()
            break
        except Exception as exc:  # h5py and the engines raise OSError, KeyError, RuntimeError... on damaged files
            errors.append(f"{engine}: {type(exc).__name__}: {exc}")
    if ds is None:
        raise ValueError(f"{path} is not a netCDF dataset readable by seaload: {'; '.join(errors)}")
    ours = ds.attrs.get(SCHEMA_ATTR) == SCHEMA_VERSION
    stored = ds.attrs.pop(CHECKSUM_ATTR, None)
    try:
        damaged = stored is not None and payload_checksum(ds) != stored
    except Exception as exc:  # a damaged file can decode to values the checksum cannot even read
        raise ValueError(f"{path} is damaged: {type(exc).__name__}: {exc}") from exc
    if damaged:
        raise ValueError(f"{path} is damaged: its values do not match the checksum written with them")
    if not ours:
        from .capytaine import from_capytaine, is_capytaine_dataset

        if SCHEMA_ATTR in ds.attrs or not is_capytaine_dataset(ds):
            raise ValueError(f"{path} is not a seaload dataset (no attrs[{SCHEMA_ATTR!r}] == {SCHEMA_VERSION!r}) "
                             "nor a Capytaine one")
    try:
        ds = _merge_complex(ds)
        for name in ds.variables:
            if ds[name].dtype == object:
                ds[name] = ds[name].astype(str)
    except Exception as exc:  # the complex layout itself damaged
        raise ValueError(f"{path} is damaged: {type(exc).__name__}: {exc}") from exc
    return ds if ours else from_capytaine(ds, parameters={"source_file": path.name})
