"""Compare two folders of workbook datasets value by value: ``python -m seaload.workbook compare DIR_A DIR_B``.

For every ``.nc`` file in both folders (and each file found in only one of them, which is a difference): the
same variables, coordinates, dimensions and sizes, dtypes, attrs, and values equal bit for bit.  Where values
differ, the largest absolute and relative difference per variable is reported.  Provenance attrs that change
with every commit (:data:`IGNORED_ATTRS`) are not compared.  Files are read as stored (complex values split
into ``re`` / ``im``, no decoding of the payload), so what is compared is what is on disk.
"""

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

__all__ = ["IGNORED_ATTRS", "FileComparison", "compare_datasets", "compare_folders", "format_report"]

#: Attrs that record the code, not the results: the commit, the package version, the solve-cache key (a hash
#: of the package's source files).
IGNORED_ATTRS = ("git_commit", "seaload_version", "cache_key")


@dataclass
class FileComparison:
    """Differences of one file: ``differences`` (lines of text), ``max_differences`` ({variable: (abs, rel)})."""

    name: str
    differences: list = field(default_factory=list)
    max_differences: dict = field(default_factory=dict)

    @property
    def identical(self):
        return not self.differences


def _attrs(attrs, ignored):
    return {k: v for k, v in attrs.items() if k not in ignored}


def _same_attr_values(a, b):
    if isinstance(a, (np.ndarray, np.generic, float)) or isinstance(b, (np.ndarray, np.generic, float)):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
    return type(a) is type(b) and a == b


def _compare_attrs(where, a, b, ignored, out):
    a, b = _attrs(a, ignored), _attrs(b, ignored)
    for key in sorted(set(a) | set(b)):
        if key not in a or key not in b:
            out.append(f"{where}: attr {key!r} only in {'B' if key not in a else 'A'}")
        elif not _same_attr_values(a[key], b[key]):
            out.append(f"{where}: attr {key!r} differs: {a[key]!r} != {b[key]!r}")


def _max_difference(a, b):
    """(largest |a - b|, largest |a - b| / max |a|) over the finite pairs; NaN where only one is NaN is inf."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    nan_a, nan_b = np.isnan(a), np.isnan(b)
    if np.any(nan_a != nan_b):
        return float("inf"), float("inf")
    d = np.abs(np.where(nan_a, 0.0, a - b))
    scale = float(np.nanmax(np.abs(a))) if np.any(~nan_a) else 0.0
    dmax = float(d.max()) if d.size else 0.0
    return dmax, (dmax / scale if scale > 0 else (0.0 if dmax == 0 else float("inf")))


def _compare_variable(name, va, vb, ignored, result):
    out = result.differences
    if va.dims != vb.dims:
        out.append(f"{name}: dims {va.dims} != {vb.dims}")
        return
    if va.shape != vb.shape:
        out.append(f"{name}: shape {va.shape} != {vb.shape}")
        return
    if va.dtype != vb.dtype:
        out.append(f"{name}: dtype {va.dtype} != {vb.dtype}")
        return
    _compare_attrs(name, va.attrs, vb.attrs, ignored, out)
    a, b = va.values, vb.values
    if a.dtype.kind in "biufc":
        if a.tobytes() == b.tobytes():
            return
        if a.dtype.kind in "fc" and np.array_equal(a, b, equal_nan=True):
            out.append(f"{name}: equal values, different bits (signed zeros or NaN payloads)")
            return
        if a.dtype.kind == "c":
            result.max_differences[name] = max(_max_difference(a.real, b.real), _max_difference(a.imag, b.imag))
        else:
            result.max_differences[name] = _max_difference(a, b)
        dabs, drel = result.max_differences[name]
        out.append(f"{name}: values differ, largest |A - B| = {dabs:.3g} ({drel:.3g} of max |A|)")
    elif not np.array_equal(a, b):
        out.append(f"{name}: values differ")


def compare_datasets(a, b, *, name="", ignored_attrs=IGNORED_ATTRS):
    """:class:`FileComparison` of two datasets (as read from disk, undecoded)."""
    result = FileComparison(name)
    out = result.differences
    if dict(a.sizes) != dict(b.sizes):
        out.append(f"dimensions {dict(a.sizes)} != {dict(b.sizes)}")
    _compare_attrs("dataset", a.attrs, b.attrs, set(ignored_attrs), out)
    for kind, names_a, names_b in (("coordinate", set(a.coords), set(b.coords)),
                                   ("variable", set(a.data_vars), set(b.data_vars))):
        for missing in sorted(names_a ^ names_b):
            out.append(f"{kind} {missing!r} only in {'A' if missing in names_a else 'B'}")
        for var in sorted(names_a & names_b):
            _compare_variable(var, a[var].variable, b[var].variable, set(ignored_attrs), result)
    return result


def _open(path):
    return xr.open_dataset(path, engine="h5netcdf", decode_cf=False, decode_times=False, cache=False)


def compare_folders(dir_a, dir_b, *, ignored_attrs=IGNORED_ATTRS):
    """[:class:`FileComparison`] of every ``.nc`` file in either folder (sorted by name)."""
    dir_a, dir_b = Path(dir_a), Path(dir_b)
    for d in (dir_a, dir_b):
        if not d.is_dir():
            raise ValueError(f"{d} is not a folder")
    names_a = {p.name for p in dir_a.glob("*.nc")}
    names_b = {p.name for p in dir_b.glob("*.nc")}
    results = []
    for name in sorted(names_a | names_b):
        if name not in names_a or name not in names_b:
            results.append(FileComparison(name, [f"only in {'A' if name in names_a else 'B'}"]))
            continue
        with _open(dir_a / name) as a, _open(dir_b / name) as b:
            results.append(compare_datasets(a, b, name=name, ignored_attrs=ignored_attrs))
    return results


def format_report(results, ignored_attrs=IGNORED_ATTRS):
    """Text of the comparison: one line per identical file, the differences of the others, a summary."""
    lines = []
    for r in results:
        if r.identical:
            lines.append(f"{r.name}: identical")
        else:
            lines.append(f"{r.name}: {len(r.differences)} difference(s)")
            lines += [f"    {d}" for d in r.differences]
    n_diff = sum(not r.identical for r in results)
    lines.append(f"{len(results) - n_diff} of {len(results)} file(s) identical (attrs not compared: "
                 f"{', '.join(ignored_attrs)})")
    return "\n".join(lines)
