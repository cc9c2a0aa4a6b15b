"""Batch execution of the workbook's notebooks with papermill.

Every notebook is executed from the notebooks folder (its working directory)
into ``<build>/notebooks/<name>.ipynb``; ``notebooks/`` itself is only
rewritten by ``store_outputs=True`` (``ci`` resolution only), which stores the
outputs that nbval compares against.  Notebooks run in separate processes when
``jobs > 1``.  Progress is reported through :mod:`logging` (logger
``seaload.workbook.runner``), never into the notebooks.
"""

import logging
import os
import re
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path

from . import progress, storing
from .discovery import (
    RESOLUTIONS,
    NotebookInfo,
    check_parameters,
    coerce_value,
    find_build_dir,
    find_notebooks_dir,
    inspect_parameters,
    notebook_paths,
    resolve_names,
)
from .errors import NotebookFailedError, WorkbookUsageError
from .kernel import KERNEL_NAME, OUTPUT_DIR_ENV, kernel_env, kernel_manager_class

LOG = logging.getLogger(__name__)

__all__ = ["CellFailure", "NotebookResult", "Job", "plan", "execute", "run_jobs", "run", "auto_jobs",
           "NOTEBOOK_MEMORY_GIB"]

#: Memory one notebook's kernel may take at paper resolution, GiB (issue 18's bound; measured peaks are
#: 0.2-0.6 GiB): ``jobs="auto"`` runs no more notebooks at once than the available memory holds at this size.
NOTEBOOK_MEMORY_GIB = 4.0


@dataclass(frozen=True)
class CellFailure:
    """Where and how a notebook failed.

    Attributes
    ----------
    ename, evalue : str
        Exception type name and message.
    cell_index : int or None
        0-based index of the failing cell in the *source* notebook; ``None``
        if the failure is not in a cell (kernel died, bad notebook file...)
        or is in the injected-parameters cell.
    exec_count : int or None
        ``In [n]`` of the failing cell in the executed copy.
    first_line : str
        First non-blank line of the failing cell's source.
    line_number : int or None
        1-based line of the cell that raised (from the kernel's traceback), if known.
    line : str
        That line's source.
    """

    ename: str
    evalue: str
    cell_index: int | None = None
    exec_count: int | None = None
    first_line: str = ""
    line_number: int | None = None
    line: str = ""

    def describe(self):
        """Return e.g. ``cell 2 (In [4]) line 3 `1 / 0`: ZeroDivisionError: division by zero``."""
        where = ""
        if self.cell_index is not None:
            where = f"cell {self.cell_index}"
            if self.exec_count is not None:
                where += f" (In [{self.exec_count}])"
            if self.line_number is not None:
                where += f" line {self.line_number} `{self.line}`: "
            else:
                where += f" `{self.first_line}`: "
        elif self.first_line:
            where = f"injected parameters `{self.first_line}`: "
        return f"{where}{self.ename}: {self.evalue}"


@dataclass(frozen=True)
class NotebookResult:
    """Outcome of executing one notebook.

    Attributes
    ----------
    name : str
        Notebook name.
    output : pathlib.Path
        The executed copy in the build folder.
    elapsed : float
        Wall-clock seconds.
    failure : CellFailure or None
        ``None`` if the notebook ran to the end.
    stored : bool
        Whether the source notebook was rewritten (``store_outputs``; false
        if its bytes were already identical).
    kernel_usage : (int or None, float or None)
        Peak resident memory (bytes) and CPU time (s) of the notebook's
        kernel (:func:`seaload.workbook.progress.kernel_usage`; ``None``
        where not measured).
    """

    name: str
    output: Path
    elapsed: float
    failure: CellFailure | None = None
    stored: bool = False
    kernel_usage: tuple = (None, None)

    @property
    def ok(self):
        """bool: whether the notebook ran without error."""
        return self.failure is None

    def describe(self):
        """Return a one-line summary naming the notebook (and the failing cell)."""
        if self.ok:
            return f"{self.name}: done in {self.elapsed:.1f} s"
        return f"{self.name}: {self.failure.describe()} (executed copy: {self.output})"


@dataclass(frozen=True)
class Job:
    """Everything needed to execute one notebook (picklable, for worker processes).

    Attributes
    ----------
    name : str
    source : pathlib.Path
        The notebook in the notebooks folder.
    output : pathlib.Path
        Where papermill writes the executed notebook.
    parameters : dict
        Injected parameters, ``resolution`` included.
    env : dict of str to str
        Added to the kernel's environment.
    store_outputs : bool
        Write the executed outputs back into ``source``.
    estimate : float or None
        The last run's time, s (:mod:`seaload.workbook.progress`).
    log_level : int
        Level of the runner's log in a worker process.
    """

    name: str
    source: Path
    output: Path
    parameters: dict = field(default_factory=dict)
    env: dict = field(default_factory=dict)
    store_outputs: bool = False
    estimate: float | None = None
    log_level: int = logging.INFO


def _first_line(source):
    return next((line.strip() for line in source.splitlines() if line.strip()), "")


_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def _raising_line(traceback, source):
    """(line number, source line) of the failing cell from IPython's traceback, or (None, "").

    The first frame of the traceback is the cell (``Cell In[n], line k``); deeper frames are library code.
    """
    text = _ANSI.sub("", "\n".join(traceback or []))
    match = re.search(r"Cell In\[\d+\], line (\d+)", text)
    if not match:
        return None, ""
    number = int(match.group(1))
    lines = (source or "").splitlines()
    return (number, lines[number - 1].strip()) if 0 < number <= len(lines) else (None, "")


def _failure_from(exc, positions):
    """Build a :class:`CellFailure` from an exception raised by papermill."""
    from papermill.exceptions import PapermillExecutionError

    if not isinstance(exc, PapermillExecutionError):
        return CellFailure(ename=type(exc).__name__, evalue=str(exc))
    index = storing.source_index(positions, exc.cell_index) if positions else exc.cell_index
    return CellFailure(
        ename=exc.ename,
        evalue=exc.evalue,
        cell_index=index,
        exec_count=exc.exec_count,
        first_line=_first_line(exc.source or ""),
        **dict(zip(("line_number", "line"), _raising_line(exc.traceback, exc.source))),
    )


def stderr_handler():
    """The handler of the runner's log lines: the bare message on stderr (the CLI and worker processes)."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(message)s"))
    return handler


def _log_to_stderr(level):
    """In a spawned worker process (no handler yet): the runner's log lines on stderr, as the CLI shows them."""
    log = logging.getLogger("seaload.workbook")
    if not logging.getLogger().handlers and not log.handlers:
        log.addHandler(stderr_handler())
        log.setLevel(level)


def execute(job):
    """Execute one notebook; a concurrent run of the same notebook and build folder waits (see :func:`_execute`)."""
    from ..io.locks import file_lock

    job.output.parent.mkdir(parents=True, exist_ok=True)
    with file_lock(job.output):
        return _execute(job)


def _execute(job):
    """Execute one notebook; never raises for a notebook error.

    Parameters
    ----------
    job : Job

    Returns
    -------
    NotebookResult
        With a :class:`CellFailure` if papermill, the kernel or the notebook
        raised (``KeyboardInterrupt`` propagates).
    """
    import nbformat
    import papermill

    start = time.perf_counter()
    positions = None
    stored = False
    running = incomplete_path(job.output)
    try:
        source = nbformat.read(job.source, as_version=4)
        positions = storing.executed_positions([storing.cell_tags(c) for c in source.cells])
        job.output.parent.mkdir(parents=True, exist_ok=True)
        job.output.unlink(missing_ok=True)  # no executed copy of an earlier run left to be taken for this one
        _log_to_stderr(job.log_level)
        executed = papermill.execute_notebook(
            str(job.source),
            str(running),
            engine_name=progress.register_engine(job.name, job.estimate),
            parameters=dict(job.parameters),
            kernel_name=KERNEL_NAME,
            language="python",
            progress_bar=False,  # the progress engine's cell lines instead (one stream in serial and parallel runs)
            log_output=False,
            cwd=str(job.source.parent),
            kernel_manager_class=kernel_manager_class(job.env),
            coalesce_streams=True,
        )
        if job.store_outputs:
            kept = storing.stored_notebook(source, executed, positions)
            stored = storing.write_if_changed(job.source, storing.notebook_bytes(kept))
    except Exception as exc:  # reported, with the notebook and cell, by the caller
        LOG.debug("%s raised", job.name, exc_info=True)
        _finish_copy(running, job.output)
        return NotebookResult(job.name, job.output, time.perf_counter() - start, _failure_from(exc, positions))
    _finish_copy(running, job.output)
    return NotebookResult(job.name, job.output, time.perf_counter() - start, stored=stored,
                          kernel_usage=progress.last_usage(job.name))


def incomplete_path(output):
    """Where papermill writes while a notebook runs: ``<name>.incomplete.ipynb`` next to the executed copy.

    Renamed to ``<name>.ipynb`` when the run ends (completed or failed in a cell); a run killed on the way
    leaves the ``.incomplete`` copy, marked as such, and the next run of the notebook replaces it.
    """
    return output.with_name(f"{output.stem}.incomplete{output.suffix}")


def _finish_copy(running, output):
    if running.exists():
        os.replace(running, output)


def plan(
    names=None,
    resolution="paper",
    parameters=None,
    store_outputs=False,
    notebooks_dir=None,
    build_dir=None,
    raw_parameters=None,
):
    """Check a run request and return its jobs; starts no kernel.

    Parameters
    ----------
    names, resolution, parameters, store_outputs, notebooks_dir, build_dir
        As for :func:`run`.
    raw_parameters : dict of str to str, optional
        Parameters as typed on the command line; parsed like ``papermill -p``
        and checked against each notebook's declared types
        (:func:`~seaload.workbook.discovery.coerce_value`).

    Returns
    -------
    list of Job
        In name order.

    Raises
    ------
    WorkbookUsageError
        Bad resolution, ``store_outputs`` with another resolution than
        ``"ci"`` or with parameters, ``resolution`` given in ``parameters``;
        :class:`UnknownNotebookError`; :class:`UnknownParameterError`.
    """
    parameters = dict(parameters or {})
    raw_parameters = dict(raw_parameters or {})
    if set(parameters) & set(raw_parameters):
        raise WorkbookUsageError(f"parameters given twice: {', '.join(set(parameters) & set(raw_parameters))}")
    if resolution not in RESOLUTIONS:
        raise WorkbookUsageError(f"resolution must be one of {', '.join(RESOLUTIONS)}, got {resolution!r}")
    if "resolution" in parameters or "resolution" in raw_parameters:
        raise WorkbookUsageError("set the resolution with resolution=/--resolution, not as a parameter")
    if store_outputs and resolution != "ci":
        raise WorkbookUsageError(
            f"store_outputs (--store-outputs) is only allowed with resolution 'ci', got {resolution!r}"
        )
    if store_outputs and (parameters or raw_parameters):
        raise WorkbookUsageError(
            "store_outputs (--store-outputs) stores the outputs of the default parameters, "
            f"which nbval compares against; refusing parameters {', '.join([*parameters, *raw_parameters])}"
        )
    folder = find_notebooks_dir(notebooks_dir)
    out_dir = find_build_dir(build_dir) / "notebooks"
    available = notebook_paths(folder)
    selected = resolve_names(names, available)
    if not selected:
        raise WorkbookUsageError(f"no notebooks in {str(folder)!r}")
    regeneration = resolution == "paper" and not (parameters or raw_parameters)
    env = kernel_env(resolution, out_dir.parent, committed_root=folder.parent if regeneration else None)
    jobs = []
    for name in selected:
        info = NotebookInfo(name, available[name], inspect_parameters(available[name]))
        values = {"resolution": resolution, **parameters, **raw_parameters}
        check_parameters(info, values)
        for key, text in raw_parameters.items():
            values[key] = coerce_value(key, text, info.parameters[key].type_name)
        jobs.append(Job(name, info.path, out_dir / f"{name}.ipynb", values, env, store_outputs,
                        progress.last_time(out_dir.parent, name, resolution),
                        logging.getLogger("seaload.workbook").getEffectiveLevel()))
    return jobs


def _finished(result, job):
    if result.ok:
        peak, cpu = result.kernel_usage
        progress.record_time(job.output.parent.parent, job.name, job.parameters.get("resolution"), result.elapsed,
                             peak_rss=peak, cpu_seconds=cpu)
        usage = f"  (kernel: peak {peak / 2**30:.2f} GiB resident, {cpu:.0f} s CPU)" if peak is not None else ""
        LOG.info("done     %s  %.1f s%s%s", result.name, result.elapsed, usage,
                 "  (outputs stored)" if result.stored else "")
    else:
        LOG.error(
            "FAILED   %s  %.1f s  %s  (executed copy: %s)",
            result.name,
            result.elapsed,
            result.failure.describe(),
            result.output,
        )
    return result


def _run_serial(jobs):
    results = []
    for job in jobs:
        LOG.info("start    %s", job.name)
        results.append(_finished(execute(job), job))
    return results


def _longest_first(jobs):
    """``jobs`` ordered by their last run's time, longest first (unknown times after, in name order): the
    longest notebook starts at once instead of last on a worker (LPT scheduling)."""
    return sorted(jobs, key=lambda job: (job.estimate is None, -(job.estimate or 0.0), job.name))


def _run_parallel(jobs, n):
    """Run ``jobs`` in ``n`` worker processes, at most ``n`` submitted at once (so a
    submitted job is a started job and its "start" line is true), longest first."""
    pending = _longest_first(jobs)
    results = {}
    with ProcessPoolExecutor(max_workers=n, mp_context=get_context("spawn")) as pool:
        running = {}
        try:
            while pending or running:
                while pending and len(running) < n:
                    job = pending.pop(0)
                    LOG.info("start    %s", job.name)
                    running[pool.submit(execute, job)] = job
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in done:
                    job = running.pop(future)
                    results[job.name] = _finished(_result_of(future, job), job)
        except BaseException:
            for future in running:
                future.cancel()
            raise
    return [results[job.name] for job in jobs]


def _result_of(future, job):
    """The worker's result, or a failure if the worker process itself died."""
    try:
        return future.result()
    except Exception as exc:  # e.g. BrokenProcessPool
        return NotebookResult(job.name, job.output, 0.0, CellFailure(type(exc).__name__, str(exc)))


def run(
    names=None,
    resolution="paper",
    jobs="auto",
    parameters=None,
    store_outputs=False,
    notebooks_dir=None,
    build_dir=None,
):
    """Execute notebooks of the workbook with papermill.

    Parameters
    ----------
    names : list of str, optional
        Notebook names or unique prefixes (``["00", "D_rectangle"]``);
        default: every notebook, in name order.
    resolution : {"paper", "ci"}, optional
        Value of every notebook's ``resolution`` parameter.  ``"paper"``
        without ``parameters`` regenerates the committed ``data/`` and
        ``figures/``; every other run writes them under
        ``<build>/<resolution>-output`` (unless ``SEALOAD_OUTPUT_DIR`` is set),
        and the log says where.
    jobs : int or "auto", optional
        Number of notebooks executed at the same time (worker processes);
        ``"auto"`` (default): :func:`auto_jobs`.
    parameters : dict, optional
        Other parameters injected into every selected notebook; each must be
        defined in the notebook's ``parameters`` cell.
    store_outputs : bool, optional
        Also write the outputs back into ``notebooks/`` (source cells and
        metadata kept, no injected cell, no timing metadata).  Only with
        ``resolution="ci"`` and without ``parameters``.
    notebooks_dir : str or path-like, optional
        Default: ``$SEALOAD_NOTEBOOKS_DIR``, else ``seaload.paths.NOTEBOOKS``.
    build_dir : str or path-like, optional
        Build folder; executed copies go to ``<build_dir>/notebooks/``.
        Default: ``seaload.paths.BUILD``.

    Returns
    -------
    list of NotebookResult
        In name order.

    Raises
    ------
    WorkbookUsageError
        Invalid request (see :func:`plan`); nothing was executed.
    NotebookFailedError
        After all selected notebooks ran, if any failed; its ``results``
        holds every result and its message names each failed notebook and cell.
    """
    check_jobs(jobs)
    todo = plan(names, resolution, parameters, store_outputs, notebooks_dir, build_dir)
    return run_jobs(todo, jobs)


def check_jobs(jobs):
    """Raise :class:`WorkbookUsageError` unless ``jobs`` is an integer >= 1 or ``"auto"``."""
    if jobs == "auto":
        return
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise WorkbookUsageError(f"jobs must be an integer >= 1 or 'auto', got {jobs!r}")


def _available_memory_gib():
    """MemAvailable of /proc/meminfo, GiB; None where it cannot be read."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) / 2**20
    except (OSError, ValueError, IndexError):
        return None
    return None


def auto_jobs(cpus=None, memory_gib=None):
    """Notebooks to run at once: one per core, as many as the available memory holds at
    :data:`NOTEBOOK_MEMORY_GIB` each, at least 1.

    Parameters
    ----------
    cpus : int, optional
        Cores usable by this process (default: its CPU affinity, else ``os.cpu_count()``).
    memory_gib : float, optional
        Available memory, GiB (default: ``MemAvailable`` of ``/proc/meminfo``; unknown: 1 job).

    Returns
    -------
    int
    """
    if cpus is None:
        try:
            cpus = len(os.sched_getaffinity(0))
        except (AttributeError, OSError):
            cpus = os.cpu_count() or 1
    if memory_gib is None:
        memory_gib = _available_memory_gib()
        if memory_gib is None:
            return 1
    return max(1, min(int(cpus), int(memory_gib // NOTEBOOK_MEMORY_GIB)))


def run_jobs(todo, jobs="auto"):
    """Execute planned jobs, up to ``jobs`` at a time.

    Parameters
    ----------
    todo : list of Job
        From :func:`plan`.
    jobs : int or "auto", optional
        Number of worker processes (``"auto"``: :func:`auto_jobs`); 1 runs in
        this process.

    Returns
    -------
    list of NotebookResult
        In the order of ``todo``.

    Raises
    ------
    NotebookFailedError
        After every job ran, if any failed.
    """
    check_jobs(jobs)
    if jobs == "auto":
        jobs = auto_jobs()
    if todo:
        LOG.info("outputs  data/ and figures/ under %s", todo[0].env.get(OUTPUT_DIR_ENV) or os.environ.get(OUTPUT_DIR_ENV))
    n = min(jobs, len(todo))
    results = _run_serial(todo) if n <= 1 else _run_parallel(todo, n)
    if not all(r.ok for r in results):
        raise NotebookFailedError(results)
    return results
