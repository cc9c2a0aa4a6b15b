"""Test-suite set-up shared by unit tests and nbval notebook runs.

Notebooks executed by the tests write to a temporary output folder, never over
the committed paper-resolution ``data/`` and ``figures/``: ``SEALOAD_OUTPUT_DIR``
is set before any kernel starts (kernels inherit the environment).  Thread
counts are fixed so results do not depend on the machine's load.
"""

import os
import tempfile

_out = tempfile.mkdtemp(prefix="seaload-test-output-")
os.environ.setdefault("SEALOAD_OUTPUT_DIR", _out)
os.environ.setdefault("SEALOAD_CACHE_DIR", os.path.join(_out, "cache"))
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("SEALOAD_PROGRESS", "0")  # no progress bars in the notebooks nbval runs (seaload.progress)
