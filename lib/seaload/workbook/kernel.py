"""The kernel the notebooks run in: this interpreter, one thread per library.

Every notebook is executed by ipykernel's native kernel of ``sys.executable``
(the environment seaload is installed in), whatever ``python3`` kernelspec
happens to be first on the Jupyter path, and with the thread counts of the
numerical libraries fixed to 1: outputs are deterministic and ``--jobs N``
does not oversubscribe the cores.
"""

import os

__all__ = [
    "KERNEL_NAME",
    "THREAD_ENV",
    "OUTPUT_DIR_ENV",
    "kernel_env",
    "native_kernel_spec",
    "kernel_manager_class",
]

#: Kernel name given to papermill (the native ipykernel name).
KERNEL_NAME = "python3"

#: Environment of every kernel: one thread for OpenMP, BLAS and numba.
THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}

#: Read by :mod:`seaload.paths`: where notebooks write ``data/`` and ``figures/``.
OUTPUT_DIR_ENV = "SEALOAD_OUTPUT_DIR"


def kernel_env(resolution, build_dir, environ=None, *, committed_root=None):
    """Return the variables added to the environment of a notebook's kernel.

    Parameters
    ----------
    resolution : str
        The run's resolution; a run that is not a regeneration writes to ``<build_dir>/<resolution>-output``.
    build_dir : pathlib.Path
        The build folder.
    environ : mapping, optional
        The environment the kernel inherits (default ``os.environ``); a ``SEALOAD_OUTPUT_DIR`` already set
        there is kept.
    committed_root : pathlib.Path, optional
        Given only for a regeneration (paper resolution, default parameters): the repository whose committed
        ``data/`` and ``figures/`` the notebooks then write.

    Returns
    -------
    dict of str to str
        :data:`THREAD_ENV`, ``SEALOAD_PROGRESS=0`` (:mod:`seaload.progress`), plus ``SEALOAD_OUTPUT_DIR`` unless
        inherited.
    """
    environ = os.environ if environ is None else environ
    env = dict(THREAD_ENV)
    env["SEALOAD_PROGRESS"] = "0"    # seaload.progress: no bars in executed notebooks (stored outputs stay identical)
    if OUTPUT_DIR_ENV not in environ:
        env[OUTPUT_DIR_ENV] = str(committed_root if committed_root is not None else build_dir / f"{resolution}-output")
    return env


def native_kernel_spec(env):
    """Return the kernelspec of ipykernel in the current interpreter.

    Parameters
    ----------
    env : mapping of str to str
        Variables set in the kernel's environment.

    Returns
    -------
    jupyter_client.kernelspec.KernelSpec
        ``argv`` starts with ``sys.executable``.
    """
    from ipykernel.kernelspec import RESOURCES, get_kernel_dict
    from jupyter_client.kernelspec import KernelSpec

    spec = get_kernel_dict()
    spec["env"] = dict(env)
    return KernelSpec(resource_dir=RESOURCES, **spec)


def kernel_manager_class(env):
    """Return a kernel manager class starting :func:`native_kernel_spec` kernels.

    Parameters
    ----------
    env : mapping of str to str
        Variables set in the kernel's environment.

    Returns
    -------
    type
        Subclass of :class:`jupyter_client.AsyncKernelManager`, to pass to
        papermill (and on to nbclient) as ``kernel_manager_class``.
    """
    import zmq
    from jupyter_client import AsyncKernelManager
    from traitlets import default

    def kernel_spec(self):
        if self._kernel_spec is None:
            self._kernel_spec = native_kernel_spec(env)
        return self._kernel_spec

    def transport_encryption(self):
        # CurveZMQ keys when available: ipykernel >= 7.4 otherwise warns on stderr
        # that the local TCP connection is unencrypted, for every notebook.
        return "auto" if zmq.has("curve") else "disabled"

    async def interrupt_before_shutdown(self):
        # jupyter_client interrupts the kernel before shutting it down, to stop
        # running code; after papermill's last cell there is none, and the
        # SIGINT only makes ipykernel print "KeyboardInterrupt caught in kernel"
        # on stderr now and then.  Interrupts during execution (timeouts) still go.
        if self.shutting_down:
            return None
        return await AsyncKernelManager._async_interrupt_kernel(self)

    return type(
        "WorkbookKernelManager",
        (AsyncKernelManager,),
        {
            "__doc__": "Native ipykernel of sys.executable, with CurveZMQ transport encryption if available.",
            "kernel_spec": property(kernel_spec),
            "_default_transport_encryption": default("transport_encryption")(transport_encryption),
            "_async_interrupt_kernel": interrupt_before_shutdown,
        },
    )
