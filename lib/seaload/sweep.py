"""Parameter sweeps: a grid of cases through any solver, cached case by case, in parallel on dask.

:func:`sweep` runs ``solver(**case, **fixed)`` for every combination of the
grid's coordinates (their outer product) and returns one dataset with the swept
parameters as new leading dimensions, e.g. Paper D's design charts::

    grid = {"length_over_half_beam": [1, 2, 3], "depth_over_draft": [1.5, 3, 6, 12],
            "wave_direction": np.radians([0, 45, 90])}
    ds = sweep(barge_coefficients, grid, name="paper_d_barges",
               fixed={"half_beam_over_draft": 4, "omega": list(omega)})

Design
------
* Every case is cached with :func:`seaload.io.cached` under ``name`` and the
  case's parameters (``fixed`` and the case values together).  Cache look-ups
  and writes happen in the calling process only; workers just compute and send
  the dataset back.  So every key is made with the caller's code fingerprint
  (workers started at another moment, while someone edits the package, could
  hash other sources), and workers need no access to the cache folder (a
  remote scheduler works too).  Each case is written as soon as it arrives, and
  atomically, so an interrupted sweep leaves only complete entries and a
  restart computes only the missing cases.
* Cases found in the cache are loaded without being submitted; when nothing is
  missing no cluster is started.
* The result is assembled in grid order (C order over the grid's coordinates,
  as given), never in completion order.  Every case, new or cached, is read
  back from its cache entry, so a cold and a warm run return identical datasets.
"""

import contextlib
import logging
import os
import re
import sys
import time
import uuid
import warnings

import numpy as np
import pandas as pd
import xarray as xr

from .io import cached, canonical_json, finalize_dataset
from .progress import ProgressBar

LOG = logging.getLogger(__name__)

#: Thread counts set to 1 in every worker: the parallelism is across cases.
THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}

_NAME_PATTERN = re.compile(r"^[A-Za-z0-9_.\-]+$")


class SweepCaseError(RuntimeError):
    """A case of a sweep failed; ``case`` holds its swept parameter values.

    The original exception is the ``__cause__``.  Cases completed before the
    failure stay in the cache.
    """

    def __init__(self, message, case):
        super().__init__(message)
        self.case = dict(case)


# ---------------------------------------------------------------------------
# grid and cases (pure)


def normalize_grid(grid):
    """Swept parameter names and values of ``grid``, validated.

    Parameters
    ----------
    grid : xarray.Dataset or dict
        A dataset whose (index) coordinates are the swept parameters (data
        variables are ignored), or a mapping ``name -> 1-D values``.

    Returns
    -------
    dict
        ``name -> 1-D numpy array``, in the grid's order.

    Raises
    ------
    ValueError
        If the grid is empty, a coordinate is not 1-D along its own dimension,
        has no values or repeats a value, a dimension has no coordinate, or a
        name is not a valid Python identifier (it is passed as a keyword).
    """
    if isinstance(grid, xr.Dataset):
        for dim in grid.dims:
            if dim not in grid.coords:
                raise ValueError(f"grid dimension {dim!r} has no coordinate: give its values as a coordinate")
        items = []
        for coord_name, coord in grid.coords.items():
            if coord.dims != (coord_name,):
                raise ValueError(
                    f"grid coordinate {coord_name!r} must be 1-D along its own dimension, has dims {coord.dims}"
                )
            items.append((coord_name, coord.values))
    elif isinstance(grid, dict):
        items = [(key, np.asarray(values)) for key, values in grid.items()]
    else:
        raise ValueError(f"grid must be an xarray.Dataset or a dict name -> values, not {type(grid).__name__}")
    if not items:
        raise ValueError("grid is empty: give at least one swept parameter")
    out = {}
    for key, values in items:
        if not isinstance(key, str) or not key.isidentifier():
            raise ValueError(f"grid parameter name {key!r} is not a valid Python identifier")
        if values.ndim != 1:
            raise ValueError(f"grid parameter {key!r} must be 1-D, has shape {values.shape}")
        if values.size == 0:
            raise ValueError(f"grid parameter {key!r} has no values")
        if pd.Index(values).has_duplicates:
            raise ValueError(f"grid parameter {key!r} has duplicate values: {values.tolist()}")
        out[key] = values
    return out


def _plain(value):
    """Python scalar of a numpy scalar (``np.float64(2.0) -> 2.0``); other values unchanged."""
    return value.item() if isinstance(value, np.generic) else value


def grid_cases(values):
    """Every case of the grid, in C order over its parameters.

    Parameters
    ----------
    values : dict
        ``name -> 1-D array``, as returned by :func:`normalize_grid`.

    Returns
    -------
    list of dict
        One ``{name: python scalar}`` per case; the last parameter varies fastest.
    """
    names = list(values)
    shape = tuple(len(values[n]) for n in names)
    return [
        {n: _plain(values[n][i]) for n, i in zip(names, index)}
        for index in np.ndindex(*shape)
    ]


def _check_fixed(fixed, names):
    fixed = dict(fixed or {})
    overlap = sorted(set(fixed) & set(names))
    if overlap:
        raise ValueError(f"parameters {overlap} are both swept (grid) and fixed")
    for key in fixed:
        if not isinstance(key, str) or not key.isidentifier():
            raise ValueError(f"fixed parameter name {key!r} is not a valid Python identifier")
    try:
        canonical_json(fixed)
    except TypeError as exc:
        raise ValueError(f"fixed parameters must be JSON-like values (numbers, strings, lists, arrays): {exc}") from exc
    return fixed


def _with_case_dims(ds, case):
    """``ds`` with each swept parameter of ``case`` as a new length-1 dimension.

    A solver may already return a parameter as a scalar coordinate or a
    length-1 dimension (Capytaine does so for ``wave_direction``); its value
    must then match the case (to 1e-9 relative) and is replaced by the exact
    grid value, so that the result's coordinates equal the grid's.
    """
    new, attrs = {}, {}
    for key, value in case.items():
        if key in ds.data_vars:
            raise ValueError(f"the solver returned a data variable named like the swept parameter {key!r}")
        if key in ds.coords:
            _check_returned_value(ds[key], key, value)
            attrs[key] = ds[key].attrs  # re-made below, in front and in the grid's order
            ds = ds.isel({key: 0}, drop=True) if key in ds.dims else ds.drop_vars(key)
        elif key in ds.dims:
            if ds.sizes[key] != 1:
                raise ValueError(f"the solver returned a dimension {key!r} of size {ds.sizes[key]} for a swept parameter")
            ds = ds.isel({key: 0}, drop=True)
        new[key] = [value]
    ds = ds.expand_dims(new)  # in the grid's order, in front
    for key, value in attrs.items():
        ds[key].attrs.update(value)
    return ds


def _check_returned_value(coord, key, value):
    """Raise ValueError unless ``coord`` (returned by a solver) holds the one case value ``value``."""
    if coord.size != 1 or (coord.ndim == 1 and coord.dims != (key,)) or coord.ndim > 1:
        raise ValueError(f"the solver returned a coordinate {key!r} of dims {coord.dims}, not the one value of the case")
    got = coord.values.reshape(()).item()
    if isinstance(value, str) or isinstance(got, str):
        same = got == value
    else:
        # rtol: a solver may recompute the parameter in floating point (e.g. a depth from draft times ratio)
        same = bool(np.isclose(got, value, rtol=1e-9, atol=0.0))
    if not same:
        raise ValueError(f"the solver returned {key}={got!r} for the case {key}={value!r}")


def combine_cases(datasets, values):
    """One dataset of the case results, the swept parameters as leading dimensions.

    Parameters
    ----------
    datasets : list of xarray.Dataset
        One per case, in the order of :func:`grid_cases` ``(values)``.
    values : dict
        ``name -> 1-D array`` of the grid.

    Returns
    -------
    xarray.Dataset
        Dimensions ``(*values, ...)``; cases whose other coordinates differ are
        aligned on their union (outer join, missing values NaN).  Attrs common
        to all cases are kept, the others dropped.
    """
    names = list(values)
    cases = grid_cases(values)
    if len(datasets) != len(cases):
        raise ValueError(f"{len(datasets)} datasets for {len(cases)} cases")
    expanded = [_with_case_dims(ds, case) for ds, case in zip(datasets, cases)]
    shape = tuple(len(values[n]) for n in names)
    nested = _nest(expanded, shape)
    out = xr.combine_nested(
        nested, concat_dim=names, data_vars="all", coords="different", compat="no_conflicts",
        join="outer", combine_attrs="drop_conflicts",
    )
    ragged = sorted({d for ds in expanded for d, size in ds.sizes.items() if d not in names and out.sizes[d] != size})
    if ragged:
        # A data-quality message the caller must see, whatever the logging setup: a warning, not a log record.
        warnings.warn(f"cases differ along {ragged}: aligned on the union of their coordinates (NaN where missing)",
                      stacklevel=2)
    return out.transpose(*names, ...)


def _nest(items, shape):
    """Nested lists of ``items`` (C order) with the given shape."""
    if len(shape) == 1:
        return list(items)
    step = len(items) // shape[0]
    return [_nest(items[i * step:(i + 1) * step], shape[1:]) for i in range(shape[0])]


# ---------------------------------------------------------------------------
# the cache, in the calling process


class _Missing(Exception):
    """Raised by the look-up's ``compute`` so that :func:`seaload.io.cached` stores nothing."""


def _lookup(name, parameters, cache_dir):
    """The cached dataset of a case, or ``None`` if it has not been computed."""

    def missing():
        raise _Missing

    try:
        return cached(name, parameters, missing, cache_dir=cache_dir)
    except _Missing:
        return None


def _store(name, parameters, ds, cache_dir):
    """Write a freshly computed case (finalised with its parameters) and read it back."""
    cached(name, parameters, lambda: ds, cache_dir=cache_dir)
    back = _lookup(name, parameters, cache_dir)
    if back is None:  # pragma: no cover - the entry was removed between the write and the read
        raise RuntimeError(f"cache entry of {name} {parameters} vanished right after it was written")
    return back


# ---------------------------------------------------------------------------
# on the workers


def _limit_threads():
    """Set the thread counts of :data:`THREAD_ENV` in this process (also for libraries imported later)."""
    os.environ.update(THREAD_ENV)
    if "numba" in sys.modules:
        try:
            sys.modules["numba"].set_num_threads(1)
        except (AttributeError, ValueError):  # pragma: no cover - numba without threading layer
            pass


def solve_case(solver, case, fixed):
    """Run one case on a worker: ``solver(**case, **fixed)`` with one thread per library.

    Returns
    -------
    xarray.Dataset
        The solver's result, unmodified.

    Raises
    ------
    TypeError
        If the solver does not return an :class:`xarray.Dataset`.
    """
    _limit_threads()
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - threadpoolctl is in environment.txt
        limits = contextlib.nullcontext()
    else:
        limits = threadpool_limits(1)
    with limits:
        ds = solver(**case, **fixed)
    if not isinstance(ds, xr.Dataset):
        raise TypeError(f"the solver must return an xarray.Dataset, returned {type(ds).__name__}")
    return ds


# ---------------------------------------------------------------------------
# dask


def _available_cpus():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


@contextlib.contextmanager
def _dask_client(client, scheduler_address, n_workers, threads_per_worker, n_cases):
    """A dask client: ``client``, one to ``scheduler_address`` or ``$DASK_SCHEDULER_ADDRESS``, or a new LocalCluster's.

    Clients and clusters made here are closed on exit; a given ``client`` is left open.
    """
    from distributed import Client, LocalCluster

    if client is not None:
        yield client
        return
    address = scheduler_address or os.environ.get("DASK_SCHEDULER_ADDRESS")
    if address:
        LOG.info("connecting to the dask scheduler at %s", address)
        with Client(address) as new_client:
            yield new_client
        return
    n = int(n_workers) if n_workers is not None else max(1, min(n_cases, _available_cpus()))
    LOG.info("starting a LocalCluster of %d worker processes x %d threads", n, threads_per_worker)
    with LocalCluster(
        n_workers=n, threads_per_worker=threads_per_worker, processes=True, env=dict(THREAD_ENV),
        dashboard_address=":0", silence_logs=logging.WARNING,  # any free port: 8787 may be taken
    ) as cluster, Client(cluster) as new_client:
        yield new_client


def _run_missing(client, solver, missing, fixed, name, cache_dir, bar):
    """Compute the ``missing`` cases (``index -> (case, parameters)``) and store them as they arrive.

    Returns
    -------
    dict
        ``index -> dataset`` read back from the cache.
    """
    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    futures = {}
    for index, (case, _) in missing.items():
        future = client.submit(solve_case, solver, case, fixed, key=f"sweep-{name}-{index}-{token}", pure=False)
        futures[future] = index
    results = {}
    arrivals = as_completed(list(futures))
    try:
        for future in arrivals:
            index = futures[future]
            case, parameters = missing[index]
            try:
                results[index] = _store(name, parameters, future.result(), cache_dir)
            except Exception as exc:
                others = [f for f in futures if not f.done()]
                client.cancel(others)
                _store_finished(futures, missing, results, name, cache_dir)
                LOG.error("sweep %s: case %s failed; cancelled %d pending cases", name, case, len(others))
                raise SweepCaseError(
                    f"sweep {name!r}: case {case} failed: {type(exc).__name__}: {exc}", case
                ) from exc
            bar.update()
    finally:
        client.cancel([f for f in futures if not f.done()])
        # the traceback of an error keeps this frame: drop the futures so the scheduler can forget the tasks
        arrivals.clear()
        futures.clear()
        future = None  # noqa: F841
    return results


def _store_finished(futures, missing, results, name, cache_dir):
    """After a failure: cache the cases that finished but were not yet collected."""
    for future, index in futures.items():
        if index in results or future.status != "finished":
            continue
        _, parameters = missing[index]
        try:
            results[index] = _store(name, parameters, future.result(), cache_dir)
        except Exception:  # the failing case is reported by the caller
            LOG.debug("not caching case %s", parameters, exc_info=True)


# ---------------------------------------------------------------------------
# the public function


def sweep(solver, grid, *, name, client=None, scheduler_address=None, n_workers=None, threads_per_worker=1,
          progress=True, cache_dir=None, fixed=None):
    """Run ``solver`` on every case of ``grid`` (cached, in parallel) and combine the results.

    Parameters
    ----------
    solver : callable
        ``solver(**case, **fixed) -> xarray.Dataset``; a module-level function
        (it is pickled to the workers).  Its result must depend only on its
        arguments, and it should not return the swept parameters as data
        variables (a scalar coordinate or length-1 dimension equal to the
        case value is accepted).
    grid : xarray.Dataset or dict
        Swept parameters: the dataset's coordinates, or ``name -> 1-D values``.
        Every combination (outer product) is one case.
    name : str
        Name of the solve, used for the cache entries (letters, digits, ``_.-``).
        It must identify the solver: two solvers must not share a name.
    client : distributed.Client, optional
        Existing client to run on (left open).
    scheduler_address : str, optional
        Address of a running scheduler, when ``client`` is not given.
        Default ``$DASK_SCHEDULER_ADDRESS``; if neither, a
        ``LocalCluster(processes=True)`` is started and closed by this call.
    n_workers : int, optional
        Worker processes of the LocalCluster; default the number of missing
        cases, at most the number of available CPUs.
    threads_per_worker : int
        Threads per LocalCluster worker.  BLAS/OpenMP/numba use one thread each.
    progress : bool
        Draw a progress bar on stderr, only if stderr is a terminal (never on stdout).
    cache_dir : path, optional
        Cache folder; default :func:`seaload.paths.cache_dir`.
    fixed : dict, optional
        Parameters common to all cases, passed to the solver and part of every case's cache key.

    Returns
    -------
    xarray.Dataset
        The swept parameters as leading dimensions with the grid's values and
        order, then the solver's dimensions; finalised with
        ``parameters = {**fixed, **grid values}`` and ``method`` the cases'
        common ``attrs["method"]`` or the solver's qualified name.

    Raises
    ------
    ValueError
        Bad grid (empty, non-1-D coordinate, duplicate values), bad ``name``,
        or a parameter both swept and fixed.
    SweepCaseError
        A case failed (message names its parameters).  The pending cases are
        cancelled; those already completed stay cached.
    """
    if not callable(solver):
        raise ValueError(f"solver must be callable, got {type(solver).__name__}")
    if not isinstance(name, str) or not _NAME_PATTERN.match(name):
        raise ValueError(f"name must be a non-empty word of letters, digits and '_.-', got {name!r}")
    if n_workers is not None and n_workers < 1:
        raise ValueError(f"n_workers must be at least 1, got {n_workers}")
    if threads_per_worker < 1:
        raise ValueError(f"threads_per_worker must be at least 1, got {threads_per_worker}")
    values = normalize_grid(grid)
    fixed = _check_fixed(fixed, values)
    cases = grid_cases(values)

    datasets = {}
    missing = {}
    for index, case in enumerate(cases):
        parameters = {**fixed, **case}
        ds = _lookup(name, parameters, cache_dir)
        if ds is None:
            missing[index] = (case, parameters)
        else:
            datasets[index] = ds
    LOG.info("sweep %s: %d cases, %d in cache, %d to compute", name, len(cases), len(datasets), len(missing))

    if missing:
        bar = ProgressBar(f"sweep {name}", len(missing), unit="cases", enabled=progress)
        try:
            with _dask_client(client, scheduler_address, n_workers, threads_per_worker, len(missing)) as dask_client:
                datasets.update(_run_missing(dask_client, solver, missing, fixed, name, cache_dir, bar))
        finally:
            bar.close()

    combined = combine_cases([datasets[i] for i in range(len(cases))], values)
    if isinstance(grid, xr.Dataset):
        for key in values:
            combined[key].attrs.update(grid[key].attrs)
    method = combined.attrs.get("method") or f"{solver.__module__}.{getattr(solver, '__qualname__', repr(solver))}"
    grid_parameters = {key: [_plain(v) for v in vals] for key, vals in values.items()}
    return finalize_dataset(combined, parameters={**fixed, **grid_parameters}, method=method)
