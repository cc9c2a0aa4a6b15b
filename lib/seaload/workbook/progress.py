"""Progress of a running notebook on stderr: cell i of n, elapsed time, the last run's time.

A papermill engine (:func:`register_engine`) whose execution manager logs, at the start of every cell,
``<name>  cell i/n  <elapsed> s`` and, when the notebook ran before with the same resolution, ``(last run
<t> s)``.  The lines go through :mod:`logging` (logger ``seaload.workbook.progress``) to the runner's
stderr, never into the notebook, so stored outputs and nbval are unaffected.  Last-run times are kept in
``<build>/timings.json`` (:func:`record_time`, :func:`last_time`), written atomically.
"""

import json
import logging
import os
import time
from pathlib import Path

LOG = logging.getLogger(__name__)

__all__ = ["ENGINE_NAME", "register_engine", "last_time", "record_time", "TIMINGS_FILE", "kernel_usage", "last_usage"]

#: papermill engine name used by the runner.
ENGINE_NAME = "seaload-progress"

#: Last-run times, below the build folder.
TIMINGS_FILE = "timings.json"


def _read(build_dir):
    try:
        with open(build_dir / TIMINGS_FILE, encoding="utf-8") as f:
            data = json.load(f)
        return data if isinstance(data, dict) else {}
    except (OSError, ValueError):
        return {}


def last_time(build_dir, name, resolution):
    """Seconds the last successful run of ``name`` at ``resolution`` took, or None."""
    value = _read(build_dir).get(name, {}).get(resolution)
    return float(value) if isinstance(value, (int, float)) else None


def record_time(build_dir, name, resolution, seconds, *, peak_rss=None, cpu_seconds=None):
    """Store the time of a successful run (atomic rewrite of the timings file).

    ``peak_rss`` (bytes) and ``cpu_seconds`` of its kernel, when known, go under
    ``"<resolution>_peak_rss_gib"`` and ``"<resolution>_kernel_cpu_s"``.
    """
    from ..io.atomic import atomic_write

    data = _read(build_dir)
    entry = data.setdefault(name, {})
    entry[resolution] = round(float(seconds), 1)
    if peak_rss is not None:
        entry[f"{resolution}_peak_rss_gib"] = round(peak_rss / 2**30, 3)
    if cpu_seconds is not None:
        entry[f"{resolution}_kernel_cpu_s"] = round(float(cpu_seconds), 1)
    build_dir.mkdir(parents=True, exist_ok=True)
    text = json.dumps(data, sort_keys=True, indent=1) + "\n"

    def write(tmp):
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)

    atomic_write(build_dir / TIMINGS_FILE, write)


def kernel_usage(parent_pid=None):
    """Peak resident memory (bytes) and CPU time (s) of the IPython kernels started by ``parent_pid``.

    Read from Linux's ``/proc/<pid>/status`` (``VmHWM``, the process's peak resident set) and
    ``/proc/<pid>/stat`` (user + system time) of the children of ``parent_pid`` (default: this process)
    whose command line runs ``ipykernel``; ``(None, None)`` where ``/proc`` is not available.
    """
    parent_pid = os.getpid() if parent_pid is None else int(parent_pid)
    proc = Path("/proc")
    if not proc.is_dir():
        return None, None
    peak, cpu, found = 0, 0.0, False
    ticks = os.sysconf("SC_CLK_TCK")
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            status = (entry / "status").read_text()
            fields = dict(line.split(":", 1) for line in status.splitlines() if ":" in line)
            if int(fields.get("PPid", "0")) != parent_pid:
                continue
            if b"ipykernel" not in (entry / "cmdline").read_bytes():
                continue
            stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, ValueError, IndexError):  # the process ended while being read
            continue
        found = True
        peak = max(peak, int(fields.get("VmHWM", "0 kB").split()[0]) * 1024)
        cpu += (int(stat[11]) + int(stat[12])) / ticks          # utime, stime (fields 14, 15 of stat)
    return (peak, cpu) if found else (None, None)


#: ``name -> (peak resident bytes, CPU s)`` of the kernel of the last run of each notebook in this process.
_USAGE = {}


def last_usage(name):
    """``(peak resident bytes, CPU s)`` of the kernel that last ran notebook ``name`` here, or ``(None, None)``."""
    return _USAGE.get(name, (None, None))


def register_engine(name, estimate=None):
    """Register (or replace) papermill's :data:`ENGINE_NAME` engine, reporting progress of notebook ``name``.

    Parameters
    ----------
    name : str
        Notebook name in the log lines.
    estimate : float, optional
        The last run's time, s.
    """
    from papermill.engines import NBClientEngine, NotebookExecutionManager, papermill_engines

    start = time.perf_counter()
    suffix = f" (last run {estimate:.0f} s)" if estimate is not None else ""

    _USAGE.pop(name, None)

    class Manager(NotebookExecutionManager):
        def cell_complete(self, cell, cell_index=None, **kwargs):
            super().cell_complete(cell, cell_index, **kwargs)
            peak, cpu = kernel_usage()        # the kernel is alive here; its peak and CPU only grow
            if peak is not None:
                old_peak, old_cpu = _USAGE.get(name, (0, 0.0))
                _USAGE[name] = (max(peak, old_peak or 0), max(cpu, old_cpu or 0.0))

        def cell_start(self, cell, cell_index=None, **kwargs):
            super().cell_start(cell, cell_index, **kwargs)
            if cell_index is not None:
                LOG.info("progress %s  cell %d/%d  %.0f s%s", name, cell_index + 1, len(self.nb.cells),
                         time.perf_counter() - start, suffix)

    class Engine(NBClientEngine):
        @classmethod
        def execute_notebook(cls, nb, kernel_name, output_path=None, progress_bar=True, log_output=False,
                             autosave_cell_every=30, **kwargs):
            nb_man = Manager(nb, output_path=output_path, progress_bar=progress_bar, log_output=log_output,
                             autosave_cell_every=autosave_cell_every)
            nb_man.notebook_start()
            try:
                cls.execute_managed_notebook(nb_man, kernel_name, log_output=log_output, **kwargs)
            finally:
                nb_man.cleanup_pbar()
                nb_man.notebook_complete()
            return nb_man.nb

    papermill_engines.register(ENGINE_NAME, Engine)
    return ENGINE_NAME
