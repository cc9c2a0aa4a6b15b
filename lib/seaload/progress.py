"""Progress bars of the library's long loops: sweeps, convergence studies, frequency refinement, depth series.

One bar, :class:`ProgressBar`, drawn where a person is watching and nowhere else:

* in a terminal: one line on stderr, rewritten in place (only if stderr is a tty);
* in JupyterLab (an IPython kernel): a text line below the cell, updated in place through a display handle;
* in batch runs: nothing.  The workbook's runner and the test suite set ``SEALOAD_PROGRESS=0`` in the
  kernels' environment, so progress never enters an executed notebook's stored outputs or what nbval compares
  (those stay byte-identical between runs).

:func:`progress` wraps an iterable, as ``tqdm`` does, without the dependency.  :func:`timed` measures the
CPU time of one call (the cost per frequency that the papers' method comparisons report).
"""

import os
import sys
import time

__all__ = ["ProgressBar", "progress", "PROGRESS_ENV", "progress_enabled", "timed", "TIMING_ATTR", "without_timings"]

#: ``"0"`` turns every bar off (set by the runner and the tests for the kernels they start).
PROGRESS_ENV = "SEALOAD_PROGRESS"


def progress_enabled():
    """False when ``$SEALOAD_PROGRESS`` is ``"0"``, ``"false"`` or ``"no"``."""
    return os.environ.get(PROGRESS_ENV, "1").strip().lower() not in ("0", "false", "no")


def _ipython_kernel():
    """The running IPython kernel's shell, or None (a plain interpreter or a terminal IPython)."""
    shell = sys.modules.get("IPython") and sys.modules["IPython"].get_ipython()
    return shell if shell is not None and getattr(shell, "kernel", None) is not None else None


class ProgressBar:
    """``label: [####      ] i/n unit, elapsed s, about r s left`` in a terminal or a notebook, or nothing.

    Parameters
    ----------
    label : str
    total : int
        Number of steps (nothing is drawn for 0).
    unit : str, default "steps"
    stream : file, optional
        Terminal stream (default ``sys.stderr``); used only if it is a tty.
    enabled : bool, default True
        False draws nothing (the ``progress=`` argument of the library's loops).
    """

    WIDTH = 30

    def __init__(self, label, total, *, unit="steps", stream=None, enabled=True):
        self.label, self.total, self.unit, self.done = str(label), int(total), str(unit), 0
        self.stream = stream if stream is not None else sys.stderr
        self.start = time.monotonic()
        self._handle = None
        self._tty = False
        if enabled and self.total > 0 and progress_enabled():
            if stream is None and _ipython_kernel() is not None:
                from IPython.display import display

                self._handle = display({"text/plain": self.text()}, raw=True, display_id=True)
            else:
                isatty = getattr(self.stream, "isatty", None)
                self._tty = bool(isatty is not None and isatty())
        self._draw()

    @property
    def active(self):
        """True if the bar is drawn somewhere."""
        return self._tty or self._handle is not None

    def text(self):
        """The bar's current line."""
        filled = int(self.WIDTH * min(self.done, self.total) / max(self.total, 1))
        elapsed = time.monotonic() - self.start
        line = f"{self.label}: [{'#' * filled}{' ' * (self.WIDTH - filled)}] {self.done}/{self.total} {self.unit}, {elapsed:.0f} s"
        if 0 < self.done < self.total:
            line += f", about {elapsed * (self.total - self.done) / self.done:.0f} s left"
        return line

    def update(self, n=1):
        """Advance by ``n`` steps."""
        self.done += int(n)
        self._draw()

    def close(self):
        """End the line (terminal); the notebook keeps the last state."""
        if self._tty:
            self.stream.write("\n")
            self.stream.flush()
        self._tty = False
        self._handle = None

    def _draw(self):
        if self._tty:
            self.stream.write("\r" + self.text())
            self.stream.flush()
        elif self._handle is not None:
            self._handle.update({"text/plain": self.text()}, raw=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def progress(iterable, label, *, total=None, unit="steps", enabled=True):
    """Yield the items of ``iterable`` with a :class:`ProgressBar` (``total`` from ``len`` when not given)."""
    if total is None:
        try:
            total = len(iterable)
        except TypeError:
            total = 0
    with ProgressBar(label, total, unit=unit, enabled=enabled) as bar:
        for item in iterable:
            yield item
            bar.update()


#: Prefix of the attrs ``<TIMING_ATTR>_<method>`` (CPU seconds per frequency) that method comparisons record.
TIMING_ATTR = "cpu_seconds_per_omega"


def timed(fn):
    """``(fn(), CPU seconds)``: the result of the call and the process CPU time it took (``time.process_time``)."""
    t0 = time.process_time()
    out = fn()
    return out, time.process_time() - t0


def without_timings(ds):
    """``ds`` without the machine-dependent ``cpu_seconds_per_omega_*`` attrs (deterministic bytes on disk)."""
    out = ds.copy()
    out.attrs = {k: v for k, v in ds.attrs.items() if not k.startswith(TIMING_ATTR)}
    return out
