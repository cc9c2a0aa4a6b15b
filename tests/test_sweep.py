"""seaload.sweep: grid -> cases -> cached parallel solves -> one dataset with the parameters as dimensions.

One 2-worker LocalCluster is shared by the module; one more (1 worker) checks
the default path that starts and closes its own cluster.  The solvers are tiny
and cheap; each call leaves a file in a folder given as a fixed parameter, so
calls are counted across worker processes.
"""

import multiprocessing
import os
import signal
import subprocess
import sys
import textwrap
import time
import uuid
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import seaload.io as sio
import seaload.io.cache
from seaload import sweep as sw

distributed = pytest.importorskip("distributed")

OMEGA = [0.5, 1.0, 2.0]
GRID = {"a": [1.0, 2.0, 3.0], "b": [0, 10]}  # 6 cases, every value of added_mass distinct


def reference(a, b, omega):
    """The answer of :func:`counting_solver`, computed here without side effects."""
    om = np.asarray(omega, dtype=float)
    return xr.Dataset(
        {
            "added_mass": (("omega",), a * om + b),
            "excitation_force": (("omega",), (a + 1j * b) * om),
        },
        coords={"omega": om},
    )


def _tag(calls_dir):
    run = Path(calls_dir, "RUN")
    return run.read_text().strip() if run.exists() else "run"


def counting_solver(a, b, omega, calls_dir, delay=0.0):
    """``reference`` plus a call file in ``calls_dir``; fails on the case named in ``calls_dir/FAIL``.

    ``delay`` seconds of sleep for the first case only, so that cases complete out of grid order.
    The FAIL and RUN files are side channels of the test, not parameters (the cache key must not see them).
    """
    Path(calls_dir, f"{_tag(calls_dir)}-a{a}-b{b}-{uuid.uuid4().hex}.call").touch()
    fail = Path(calls_dir, "FAIL")
    if fail.exists() and fail.read_text().strip() == f"{a},{b}":
        time.sleep(0.3)  # let the other cases complete first
        raise RuntimeError("deliberate failure")
    if a == 1.0 and b == 0:
        time.sleep(delay)
    return reference(a, b, omega)


def slow_solver(a, b, omega, calls_dir):
    """``counting_solver`` taking 0.4 s per case (for the kill test)."""
    time.sleep(0.4)
    return counting_solver(a, b, omega, calls_dir)


def thread_solver(a):
    """Thread settings seen by the solver on the worker."""
    from threadpoolctl import threadpool_info

    blas = [lib["num_threads"] for lib in threadpool_info()]
    return xr.Dataset({
        name: ((), os.environ.get(name, "unset"))
        for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")
    } | {"max_pool_threads": ((), max(blas, default=1))})


def not_a_dataset(a):
    return a


def capytaine_like_solver(wave_direction, water_depth, omega):
    """Returns ``wave_direction`` as a length-1 dimension and ``water_depth`` as a scalar coordinate, as Capytaine does."""
    om = np.asarray(omega, dtype=float)
    force = np.cos(wave_direction) * om[:, None] / water_depth
    return xr.Dataset({"excitation_force": (("omega", "wave_direction"), force)},
                      coords={"omega": om, "wave_direction": [wave_direction], "water_depth": water_depth})


def _calls(calls_dir, tag=None):
    return sorted(p.name for p in Path(calls_dir).glob("*.call") if tag is None or p.name.startswith(f"{tag}-"))


def _entries(cache):
    return sorted(Path(cache).glob("*.nc"))


def _wait_until_idle(client, timeout=30):
    """Wait until no task is queued or running anywhere (a killed client's running tasks run on)."""

    def scheduled(dask_scheduler):
        return len(dask_scheduler.queued) + sum(len(ws.processing) for ws in dask_scheduler.workers.values())

    def running(dask_worker):
        return len(dask_worker.state.executing) + len(dask_worker.state.ready)

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if client.run_on_scheduler(scheduled) == 0 and sum(client.run(running).values()) == 0:
            return
        time.sleep(0.05)
    raise AssertionError("the cluster did not become idle")


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        with distributed.Client(cluster) as c:
            yield c


@pytest.fixture
def dirs(tmp_path):
    calls, cache = tmp_path / "calls", tmp_path / "cache"
    calls.mkdir()
    return calls, cache


@pytest.fixture
def no_new_cluster(monkeypatch):
    """Make any attempt to start a LocalCluster fail the test."""

    def refuse(*args, **kwargs):
        raise AssertionError("sweep started a LocalCluster")

    monkeypatch.setattr(distributed, "LocalCluster", refuse)


# ---------------------------------------------------------------------------
# with the shared cluster


def test_result_grid_values_and_cache(client, dirs, capsys, no_new_cluster):
    calls, cache = dirs
    fixed = {"omega": OMEGA, "calls_dir": str(calls), "delay": 0.5}
    ds = sw.sweep(counting_solver, GRID, name="toy", client=client, cache_dir=cache, fixed=fixed)

    assert list(ds.added_mass.dims) == ["a", "b", "omega"]
    assert list(ds.sizes) == ["a", "b", "omega"]
    for key, values in GRID.items():
        np.testing.assert_array_equal(ds[key].values, values)
    # the first case finished last (delay), yet every case sits at its own grid position
    for a in GRID["a"]:
        for b in GRID["b"]:
            # the direct call leaves its call file in the parent folder, out of the count
            direct = counting_solver(a=a, b=b, omega=OMEGA, calls_dir=str(calls.parent))
            case = ds.sel(a=a, b=b).drop_vars(["a", "b"])
            for name in ("added_mass", "excitation_force"):
                # exact: the same floating-point operations and an exact netCDF round trip
                np.testing.assert_array_equal(case[name].values, direct[name].values)
    assert ds.excitation_force.dtype == complex
    assert sio.canonical_json({**fixed, **GRID}) == ds.attrs["parameters"]
    assert ds.attrs["method"] == f"{__name__}.counting_solver"
    assert ds.added_mass.attrs["units"].startswith("kg")  # finalised with the attrs table
    assert len(_calls(calls)) == 6 and len(_entries(cache)) == 6

    # rerun: every case from the cache, no solver call, no cluster, the same dataset
    again = sw.sweep(counting_solver, GRID, name="toy", cache_dir=cache, fixed=fixed)
    assert len(_calls(calls)) == 6
    xr.testing.assert_identical(again, ds)
    # a grid that adds one value computes only the 2 new cases
    bigger = sw.sweep(counting_solver, {"a": [1.0, 2.0, 3.0, 4.0], "b": [0, 10]}, name="toy",
                      client=client, cache_dir=cache, fixed=fixed)
    assert len(_calls(calls)) == 8
    xr.testing.assert_identical(bigger.added_mass.sel(a=[1.0, 2.0, 3.0]), ds.added_mass)
    assert capsys.readouterr().out == ""  # notebooks' checked outputs stay clean


def test_failure_then_restart_recomputes_only_missing(client, dirs):
    calls, cache = dirs
    fixed = {"omega": OMEGA, "calls_dir": str(calls)}
    (calls / "FAIL").write_text("3.0,10")  # the last case of the grid
    with pytest.raises(sw.SweepCaseError, match=r"'a': 3\.0, 'b': 10.*deliberate failure") as info:
        sw.sweep(counting_solver, GRID, name="toy", client=client, cache_dir=cache, fixed=fixed)
    assert info.value.case == {"a": 3.0, "b": 10}
    assert isinstance(info.value.__cause__, RuntimeError)
    # the rest was cancelled and released, although the error's traceback keeps the sweep's frame alive;
    # only the failed task stays (its future is in the traceback of the cause, for debugging)
    def states(dask_scheduler):
        return sorted(ts.state for ts in dask_scheduler.tasks.values())

    deadline = time.monotonic() + 10  # releases travel to the scheduler asynchronously
    while client.run_on_scheduler(states) not in ([], ["erred"]) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert client.run_on_scheduler(states) in ([], ["erred"])
    done = _entries(cache)
    assert 1 <= len(done) <= 5  # the failing case is never cached; the others had 0.3 s to complete
    # no temporary or partial files (the entries' hidden .lock files are empty, kept for the next run)
    assert not [p for p in cache.iterdir() if p.suffix not in (".nc", ".lock")]
    for path in done:
        sio.load_dataset(path)  # every entry is complete

    (calls / "FAIL").unlink()
    (calls / "RUN").write_text("restart")
    ds = sw.sweep(counting_solver, GRID, name="toy", client=client, cache_dir=cache, fixed=fixed)
    restarted = _calls(calls, "restart")
    assert len(restarted) == 6 - len(done)
    assert any(name.startswith("restart-a3.0-b10-") for name in restarted)
    np.testing.assert_array_equal(ds.added_mass.sel(a=3.0, b=10).values, reference(3.0, 10, OMEGA).added_mass.values)


def test_killed_sweep_leaves_only_complete_entries(client, dirs, monkeypatch):
    calls, cache = dirs
    fixed = {"omega": OMEGA, "calls_dir": str(calls)}
    # the subprocess imports this module under the name pytest gave it, so the workers (whose sys.path
    # pytest extended before the cluster started) unpickle its solver by reference
    root = Path(__file__).parents[__name__.count(".")]
    script = textwrap.dedent(f"""
        import importlib, sys
        sys.path.insert(0, {str(root)!r})
        from seaload.io.cache import code_fingerprint
        print(code_fingerprint(), flush=True)
        tests = importlib.import_module({__name__!r})
        from seaload.sweep import sweep
        sweep(tests.slow_solver, tests.GRID, name="toy", scheduler_address={client.scheduler.address!r},
              cache_dir={str(cache)!r}, fixed={fixed!r})
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        fingerprint = proc.stdout.readline().strip()
        deadline = time.monotonic() + 30  # generous: imports and the 0.4 s cases on a shared 2-core machine
        while len(_entries(cache)) < 2 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        assert proc.poll() is None, "the sweep finished or failed before it could be killed"
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.stdout.close()
    # the subprocess hashed the package source later than this process: others may have edited it since,
    # so key the restart on the subprocess's fingerprint
    assert len(fingerprint) == 64
    monkeypatch.setattr(seaload.io.cache, "code_fingerprint", lambda: fingerprint)
    _wait_until_idle(client)  # the killed client's running cases would otherwise count as restart calls
    done = _entries(cache)
    assert 2 <= len(done) < 6
    for path in done:
        sio.load_dataset(path)  # a kill never leaves a truncated entry (only, at worst, a hidden .tmp file)
    assert all(p.name.startswith(".") and p.suffix in (".tmp", ".lock") for p in cache.iterdir() if p.suffix != ".nc")

    (calls / "RUN").write_text("restart")
    ds = sw.sweep(slow_solver, GRID, name="toy", client=client, cache_dir=cache, fixed=fixed)
    assert len(_calls(calls, "restart")) == 6 - len(done)
    assert ds.sizes["a"] == 3 and ds.sizes["b"] == 2


@pytest.mark.parametrize("how", ["env", "argument"])
def test_existing_scheduler_by_address(client, dirs, monkeypatch, no_new_cluster, how):
    calls, cache = dirs
    address = client.scheduler.address
    kwargs = {}
    if how == "env":
        monkeypatch.setenv("DASK_SCHEDULER_ADDRESS", address)
    else:
        monkeypatch.delenv("DASK_SCHEDULER_ADDRESS", raising=False)
        kwargs["scheduler_address"] = address
    ds = sw.sweep(counting_solver, {"a": [1.0, 2.0], "b": [0]}, name="toy", cache_dir=cache,
                  fixed={"omega": OMEGA, "calls_dir": str(calls)}, **kwargs)
    assert ds.sizes["a"] == 2 and len(_calls(calls)) == 2
    assert client.submit(lambda: 41, pure=False).result() + 1 == 42  # the shared cluster was left running


def test_solver_returning_parameters_as_coordinates(client, tmp_path):
    grid = xr.Dataset(coords={"water_depth": [10.0, 20.0], "wave_direction": np.radians([0.0, 45.0, 90.0])})
    grid.wave_direction.attrs["note"] = "from the grid"
    ds = sw.sweep(capytaine_like_solver, grid, name="caplike", client=client, cache_dir=tmp_path, fixed={"omega": OMEGA})
    # in the grid's order, although the solver already returned wave_direction as a dimension
    assert list(ds.sizes.items()) == [("water_depth", 2), ("wave_direction", 3), ("omega", 3)]
    assert ds.excitation_force.dims == ("water_depth", "wave_direction", "omega")
    np.testing.assert_array_equal(ds.wave_direction.values, grid["wave_direction"].values)
    np.testing.assert_array_equal(ds.water_depth.values, grid["water_depth"].values)
    assert ds.water_depth.attrs["units"] == "m"
    assert ds.wave_direction.attrs["note"] == "from the grid"
    expected = capytaine_like_solver(np.pi / 4, 20.0, OMEGA).excitation_force.isel(wave_direction=0)
    np.testing.assert_array_equal(ds.excitation_force.sel(wave_direction=np.pi / 4, water_depth=20.0).values,
                                  expected.values)


def test_solver_not_returning_dataset(client, tmp_path):
    with pytest.raises(sw.SweepCaseError, match=r"'a': 1.*TypeError.*xarray.Dataset"):
        sw.sweep(not_a_dataset, {"a": [1]}, name="notds", client=client, cache_dir=tmp_path)


# ---------------------------------------------------------------------------
# own LocalCluster (default)


def test_default_local_cluster_one_thread_and_closed(tmp_path, monkeypatch):
    for name in sw.THREAD_ENV:
        monkeypatch.setenv(name, "2")  # inherited by the workers unless the sweep sets 1
    monkeypatch.delenv("DASK_SCHEDULER_ADDRESS", raising=False)
    before = set(multiprocessing.active_children())
    ds = sw.sweep(thread_solver, {"a": [1, 2]}, name="threads", n_workers=1, cache_dir=tmp_path)
    for name in sw.THREAD_ENV:
        assert set(ds[name].values) == {"1"}, name
    assert int(ds.max_pool_threads.max()) == 1
    deadline = time.monotonic() + 10  # worker processes exit asynchronously after the cluster closes
    while set(multiprocessing.active_children()) - before and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not set(multiprocessing.active_children()) - before, "the sweep's LocalCluster was not closed"


# ---------------------------------------------------------------------------
# no cluster needed


@pytest.mark.parametrize("grid, match", [
    ({}, "empty"),
    (xr.Dataset(), "empty"),
    ({"a": []}, "no values"),
    ({"a": [1.0, 2.0, 1.0]}, "duplicate"),
    ({"a": 1.0}, "1-D"),
    ({"a": [[1.0, 2.0], [3.0, 4.0]]}, "1-D"),
    (xr.Dataset(coords={"a": ("x", [1.0, 2.0]), "x": [0, 1]}), "own dimension"),
    (xr.Dataset(coords={"a": (("x", "y"), np.ones((2, 2)))}), "no coordinate"),
    (xr.Dataset({"v": ("x", [1.0, 2.0])}), "no coordinate"),
    ({"not a name": [1.0]}, "identifier"),
    ([1.0, 2.0], "xarray.Dataset or a dict"),
])
def test_bad_grid(grid, match, tmp_path, no_new_cluster):
    with pytest.raises(ValueError, match=match):
        sw.sweep(counting_solver, grid, name="toy", cache_dir=tmp_path)


def test_bad_arguments(tmp_path, no_new_cluster):
    with pytest.raises(ValueError, match="both swept"):
        sw.sweep(counting_solver, {"a": [1.0]}, name="toy", cache_dir=tmp_path, fixed={"a": 1.0})
    with pytest.raises(ValueError, match="name"):
        sw.sweep(counting_solver, {"a": [1.0]}, name="a/b", cache_dir=tmp_path)
    with pytest.raises(ValueError, match="JSON"):
        sw.sweep(counting_solver, {"a": [1.0]}, name="toy", cache_dir=tmp_path, fixed={"b": object()})
    with pytest.raises(ValueError, match="n_workers"):
        sw.sweep(counting_solver, {"a": [1.0]}, name="toy", cache_dir=tmp_path, n_workers=0)
    with pytest.raises(ValueError, match="callable"):
        sw.sweep("solver", {"a": [1.0]}, name="toy", cache_dir=tmp_path)


def test_dataset_grid_order_and_cases():
    grid = xr.Dataset(coords={"depth_over_draft": [1.5, 3.0], "wave_direction": np.radians([0.0, 45.0, 90.0])})
    values = sw.normalize_grid(grid)
    assert list(values) == ["depth_over_draft", "wave_direction"]
    cases = sw.grid_cases(values)
    assert len(cases) == 6
    assert cases[1] == {"depth_over_draft": 1.5, "wave_direction": np.radians(45.0)}  # last parameter fastest
    assert all(type(v) is float for case in cases for v in case.values())  # plain Python scalars for the solver


def test_combine_rejects_inconsistent_solver_coordinates():
    values = {"water_depth": np.array([10.0])}
    wrong = capytaine_like_solver(0.0, 11.0, OMEGA).drop_vars("wave_direction").squeeze()
    with pytest.raises(ValueError, match="water_depth=11.0 for the case water_depth=10.0"):
        sw.combine_cases([wrong], values)
    clash = xr.Dataset({"water_depth": ((), 10.0)})
    with pytest.raises(ValueError, match="data variable"):
        sw.combine_cases([clash], values)


def test_combine_ragged_cases_aligned_with_nan():
    values = {"a": np.array([1.0, 2.0])}
    short = reference(2.0, 0, OMEGA[:2])
    with pytest.warns(UserWarning, match=r"cases differ along \['omega'\]"):
        out = sw.combine_cases([reference(1.0, 0, OMEGA), short], values)
    np.testing.assert_array_equal(out.omega.values, OMEGA)
    assert np.isnan(out.added_mass.sel(a=2.0, omega=OMEGA[2]))


@pytest.mark.slow  # three interpreters to start (scheduler, two workers): 60 s on the loaded 2-core machine
def test_sweep_on_a_real_scheduler_and_two_worker_processes(dirs, tmp_path, monkeypatch, no_new_cluster):
    """Scale-out as on a cluster: `dask scheduler` and two `dask worker` processes (the CLIs), found through
    DASK_SCHEDULER_ADDRESS; the solver is imported by the workers from this module (repository on PYTHONPATH)."""
    calls, cache = dirs
    scheduler_file = tmp_path / "scheduler.json"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path(__file__).resolve().parents[1]),
                                                        os.environ.get("PYTHONPATH", "")])}
    cli = lambda module, *args: subprocess.Popen([sys.executable, "-m", f"distributed.cli.{module}", *args], env=env,
                                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    procs = [cli("dask_scheduler", "--scheduler-file", str(scheduler_file), "--host", "127.0.0.1", "--port", "0",
                 "--no-dashboard")]
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        procs += [cli("dask_worker", "--scheduler-file", str(scheduler_file), "--nthreads", "1", "--no-dashboard",
                      "--name", f"w{i}") for i in range(2)]
        import json

        address = json.loads(scheduler_file.read_text())["address"]
        with distributed.Client(address) as c:
            c.wait_for_workers(2, timeout=60)
        monkeypatch.setenv("DASK_SCHEDULER_ADDRESS", address)
        ds = sw.sweep(counting_solver, GRID, name="toy", cache_dir=cache,
                      fixed={"omega": OMEGA, "calls_dir": str(calls)})
        assert len(_calls(calls)) == 6
        for a in GRID["a"]:
            for b in GRID["b"]:
                expected = reference(a, b, OMEGA).added_mass.values
                assert np.array_equal(ds.added_mass.sel(a=a, b=b).values, expected)
    finally:
        for p in procs:
            p.terminate()
        for p in procs:
            p.wait(timeout=30)
