"""A disk cache of expensive solves, keyed on every input and on the library's own code.

The key is the SHA-256 of the canonical JSON of the inputs, the seaload
version, a hash of the package's source files and the versions of Python and
of the numerical dependencies (:data:`KEYED_DISTRIBUTIONS`), so a change to
any of them computes afresh and a stale result is never served.  Entries are
written atomically with :func:`seaload.io.save_dataset` and carry their key;
an entry that cannot be read, fails its checksum or holds another key is
recomputed.  Names are confined to the cache folder.
"""

import functools
import hashlib
import logging
import platform
import re
from importlib import metadata
from pathlib import Path

from .datasets import canonical_json, finalize_dataset, load_dataset, save_dataset, SCHEMA_ATTR
from .locks import file_lock

LOG = logging.getLogger(__name__)


@functools.lru_cache(maxsize=1)
def code_fingerprint():
    """SHA-256 over the seaload package's ``.py`` files (paths and contents), hex."""
    root = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        h.update(path.relative_to(root).as_posix().encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return h.hexdigest()


#: Distributions whose versions enter every cache key (results depend on them).
KEYED_DISTRIBUTIONS = ("numpy", "scipy", "xarray", "capytaine", "numba")

#: Allowed cache names: a file-name-safe word, no path separator, not hidden.
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")

#: attr of a cache entry holding its full key.
KEY_ATTR = "cache_key"


@functools.lru_cache(maxsize=1)
def dependency_versions():
    """Python's and :data:`KEYED_DISTRIBUTIONS`' versions (``"missing"`` for an absent one)."""
    out = {"python": platform.python_version()}
    for dist in KEYED_DISTRIBUTIONS:
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "missing"
    return out


def check_cache_name(name):
    """Return ``name`` if it is a file-name-safe word (no ``/``, ``..`` or leading dot), else ValueError."""
    if not isinstance(name, str) or not _NAME.fullmatch(name) or ".." in name:
        raise ValueError(f"cache name must be a file-name-safe word (letters, digits, _ . -), got {name!r}")
    return name


def cache_key(name, parameters):
    """Hex key for a solve called ``name`` with inputs ``parameters`` (dict)."""
    from .. import __version__

    text = canonical_json({"name": check_cache_name(name), "parameters": parameters, "version": __version__,
                           "code": code_fingerprint(), "dependencies": dependency_versions()})
    return hashlib.sha256(text.encode()).hexdigest()


def cached(name, parameters, compute, *, cache_dir=None):
    """Return ``compute()`` for these ``parameters``, computing it at most once.

    Parameters
    ----------
    name : str
        Name of the solve (a file-name-safe word, e.g. ``"rectangle_sections"``).
    parameters : dict
        Every input that determines the result; ``compute`` must depend on nothing else.
    compute : callable
        ``compute() -> xarray.Dataset``.
    cache_dir : path, optional
        Default :func:`seaload.paths.cache_dir`.

    Returns
    -------
    xarray.Dataset
    """
    from ..paths import cache_dir as default_cache_dir

    folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    key = cache_key(name, parameters)
    path = folder / f"{name}-{key[:32]}.nc"
    with file_lock(path):  # a concurrent run of the same solve waits here, then finds the entry
        return _cached_locked(path, key, parameters, compute)


def _cached_locked(path, key, parameters, compute):
    if path.exists():
        try:
            ds = load_dataset(path)
            if ds.attrs.get(KEY_ATTR) == key:
                LOG.info("cache hit %s", path.name)
                ds.attrs.pop(KEY_ATTR)
                return ds
            LOG.warning("cache entry %s holds another key: recomputing", path)
        except Exception as exc:  # damaged, truncated, foreign: recompute, never crash on the cache
            LOG.warning("unreadable cache entry %s (%s): recomputing", path, exc)
    ds = compute()
    if SCHEMA_ATTR not in ds.attrs:
        ds = finalize_dataset(ds, parameters=parameters)
    # an internal entry: its key carries the parameters; the provenance rule is for the datasets of data/
    save_dataset(ds.assign_attrs({KEY_ATTR: key}), path, require_provenance=False)
    return ds
