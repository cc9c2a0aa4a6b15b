"""Tests of the workbook runner ``seaload.workbook`` (papermill batch execution).

Throw-away notebooks are written with nbformat into ``tmp_path``; the real
``notebooks/`` folder is never touched.  Only three tests start kernels (five
kernel starts in all); the others check the request handling, which must
refuse bad requests before any kernel starts, and the pure helpers.
"""

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

from seaload import workbook
from seaload.workbook import cli, discovery, kernel, progress, storing
from seaload.workbook.runner import CellFailure, plan

KERNELSPEC = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}


def _parameters_cell(source):
    cell = new_code_cell(source)
    cell.metadata["tags"] = ["parameters"]
    return cell


def _write(folder, name, cells):
    nb = new_notebook(cells=cells, metadata={"kernelspec": dict(KERNELSPEC), "language_info": {"name": "python"}})
    path = Path(folder) / f"{name}.ipynb"
    nbformat.write(nb, path)
    return path


@pytest.fixture
def nbdir(tmp_path):
    """A notebooks folder with three small notebooks."""
    folder = tmp_path / "notebooks"
    folder.mkdir()
    _write(
        folder,
        "A_demo",
        [
            new_markdown_cell("# Demo"),
            _parameters_cell('resolution: str = "ci"  # ci or paper\nn: int = 3  # number of panels\nlabel: str = "x"'),
            new_code_cell('print(f"{resolution}|{n}|{label!r}")'),
            new_code_cell(
                "import json, os, sys\n"
                'keys = ["OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"]\n'
                'print(json.dumps({"env": {k: os.environ.get(k) for k in keys},'
                ' "executable": sys.executable, "cwd": os.getcwd()}))'
            ),
            new_code_cell("n * 2"),
        ],
    )
    _write(
        folder,
        "B_fail",
        [
            _parameters_cell('resolution: str = "ci"'),
            new_code_cell("x = 1"),
            new_code_cell("y = 1\nraise ValueError(f'boom {x}')\nprint('unreachable')"),
            new_code_cell("print('never')"),
        ],
    )
    _write(
        folder,
        "C_store",
        [
            new_markdown_cell("Stored outputs"),
            _parameters_cell('resolution: str = "ci"  # ci or paper'),
            new_code_cell('import os\nprint(f"resolution={resolution}", os.environ.get("SEALOAD_OUTPUT_DIR"))'),
            new_code_cell(""),
            new_code_cell("sum(range(4))"),
        ],
    )
    return folder


def _main(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def _stream_text(cell):
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


# --------------------------------------------------------------------------- list


def test_list_shows_parameters_with_types_defaults_and_help(nbdir, capsys):
    code, out, _ = _main(capsys, "list", "--notebooks-dir", nbdir)
    assert code == 0
    lines = out.splitlines()
    assert [line for line in lines if not line.startswith(" ")] == ["A_demo", "B_fail", "C_store"]
    demo = lines[lines.index("A_demo") + 1 : lines.index("B_fail")]
    assert demo == [
        '    resolution: str = "ci"  # ci or paper',
        "    n: int = 3  # number of panels",
        '    label: str = "x"',
    ]


def test_list_notebooks_api_and_env_override(nbdir, monkeypatch):
    monkeypatch.setenv(discovery.NOTEBOOKS_DIR_ENV, str(nbdir))
    infos = workbook.list_notebooks()
    assert [i.name for i in infos] == ["A_demo", "B_fail", "C_store"]
    assert infos[0].path == nbdir / "A_demo.ipynb"
    n = infos[0].parameters["n"]
    assert (n.type_name, n.default, n.help) == ("int", "3", "number of panels")
    assert list(infos[1].parameters) == ["resolution"]


# ------------------------------------------------------------- refused requests


def test_unknown_notebook_exits_2_listing_valid_names(nbdir, tmp_path, capsys):
    code, _, err = _main(capsys, "run", "Z_nope", "--notebooks-dir", nbdir, "--build-dir", tmp_path / "build")
    assert code == 2
    assert "unknown notebook 'Z_nope'" in err
    assert "valid names: A_demo, B_fail, C_store" in err
    assert not (tmp_path / "build").exists()


def test_ambiguous_prefix_exits_2_listing_matches(nbdir, tmp_path, capsys):
    _write(nbdir, "A_demo_long", [_parameters_cell('resolution: str = "ci"')])
    code, _, err = _main(capsys, "run", "A_d", "--notebooks-dir", nbdir, "--build-dir", tmp_path / "build")
    assert code == 2
    assert "ambiguous notebook name 'A_d': matches A_demo, A_demo_long" in err
    assert "valid names: A_demo, A_demo_long, B_fail, C_store" in err


def test_unknown_parameter_exits_2_listing_valid_parameters(nbdir, tmp_path, capsys):
    build = tmp_path / "build"
    code, _, err = _main(capsys, "run", "A", "-p", "m", "4", "--notebooks-dir", nbdir, "--build-dir", build)
    assert code == 2
    assert "notebook 'A_demo' has no parameter 'm'" in err
    assert "valid parameters: resolution, n, label" in err
    # a parameter of A_demo is unknown to B_fail: refused before anything runs
    code, _, err = _main(capsys, "run", "A", "B", "-p", "n", "4", "--notebooks-dir", nbdir, "--build-dir", build)
    assert code == 2
    assert "notebook 'B_fail' has no parameter 'n'; valid parameters: resolution" in err
    assert not build.exists()


def test_badly_typed_parameter_and_resolution_parameter_refused(nbdir, tmp_path, capsys):
    args = ["--notebooks-dir", nbdir, "--build-dir", tmp_path / "build"]
    code, _, err = _main(capsys, "run", "A", "-p", "n", "2.5", *args)
    assert code == 2 and "parameter 'n' is declared int, got '2.5'" in err
    code, _, err = _main(capsys, "run", "A", "-p", "resolution", "ci", *args)
    assert code == 2 and "--resolution" in err
    code, _, err = _main(capsys, "run", "A", "--jobs", "0", *args)
    assert code == 2 and "jobs must be an integer >= 1" in err


def test_store_outputs_refused_for_paper_and_with_parameters(nbdir, tmp_path, capsys):
    before = (nbdir / "C_store.ipynb").read_bytes()
    args = ["--notebooks-dir", nbdir, "--build-dir", tmp_path / "build"]
    code, _, err = _main(capsys, "run", "C", "--store-outputs", *args)  # default resolution: paper
    assert code == 2
    assert "only allowed with resolution 'ci', got 'paper'" in err
    code, _, err = _main(capsys, "run", "A", "--store-outputs", "--resolution", "ci", "-p", "n", "5", *args)
    assert code == 2 and "refusing parameters n" in err
    with pytest.raises(workbook.WorkbookUsageError, match="only allowed with resolution 'ci'"):
        workbook.run(["C"], resolution="paper", store_outputs=True, notebooks_dir=nbdir, build_dir=tmp_path)
    assert (nbdir / "C_store.ipynb").read_bytes() == before
    assert not (tmp_path / "build").exists()


# ----------------------------------------------------------------- pure helpers


def test_resolve_names():
    names = ["00_intro", "A_barge", "A_barge_long", "D_rectangle"]
    assert discovery.resolve_names(None, names) == sorted(names)
    assert discovery.resolve_names(["D_rect", "00"], names) == ["00_intro", "D_rectangle"]
    assert discovery.resolve_names(["A_barge", "notebooks/00_intro.ipynb"], names) == ["00_intro", "A_barge"]
    with pytest.raises(workbook.UnknownNotebookError) as info:
        discovery.resolve_names(["A"], names)
    assert info.value.matches == ["A_barge", "A_barge_long"]
    assert info.value.valid == names
    with pytest.raises(workbook.UnknownNotebookError):
        discovery.resolve_names([""], names)


@pytest.mark.parametrize(
    "text, type_name, expected",
    [
        ("7", "int", 7),
        ("7", "float", 7.0),
        ("0.5", "float", 0.5),
        ("True", "bool", True),
        ("5", "str", "5"),
        ("None", "None", None),
        ("1e3", "None", 1000.0),
        ("hello", "None", "hello"),
        ("[5.0, 10.0]", "list", [5.0, 10.0]),
        ("[0.5, Infinity]", "list", [0.5, float("inf")]),
        ("['3d', 'strip']", "list", ["3d", "strip"]),
        ("(1, 2)", "list", [1, 2]),
        ('{"a": 1}', "dict", {"a": 1}),
    ],
)
def test_coerce_value(text, type_name, expected):
    value = discovery.coerce_value("p", text, type_name)
    assert value == expected and type(value) is type(expected)


@pytest.mark.parametrize("text, type_name", [("2.5", "int"), ("True", "int"), ("x", "float"), ("1", "bool"),
                                             ("5.0", "list"), ("[5.0, ", "list"), ("[1]", "dict")])
def test_coerce_value_refuses(text, type_name):
    with pytest.raises(workbook.WorkbookUsageError, match="declared"):
        discovery.coerce_value("p", text, type_name)


def test_executed_positions():
    p, i, e = ["parameters"], [storing.INJECTED_TAG], [storing.ERROR_MARKER_TAG]
    assert storing.executed_positions([[], p, [], []]) == [0, 1, 3, 4]
    assert storing.executed_positions([[], []]) == [1, 2]  # no parameters cell: injected on top
    assert storing.executed_positions([p, i, []]) == [0, None, 2]  # old injected cell replaced
    assert storing.executed_positions([e, p, [], e, []]) == [None, 0, 2, None, 3]
    assert storing.executed_positions([[], p, []], injected=False) == [0, 1, 2]
    positions = storing.executed_positions([p, [], []])
    assert [storing.source_index(positions, k) for k in range(4)] == [0, None, 1, 2]


def test_stored_notebook_strips_volatile_metadata_and_injected_cell():
    source = new_notebook(
        cells=[
            new_markdown_cell("# t"),
            _parameters_cell('resolution: str = "ci"'),
            new_code_cell("print(1)"),
            new_code_cell(""),
            new_code_cell("2 + 2"),
        ],
        metadata={"kernelspec": dict(KERNELSPEC)},
    )
    executed = copy.deepcopy(source)
    injected = new_code_cell('# Parameters\nresolution = "ci"\n')
    injected.metadata["tags"] = [storing.INJECTED_TAG]
    executed.cells.insert(2, injected)
    executed.metadata["papermill"] = {"start_time": "2026-01-01T00:00:00", "duration": 1.0}
    for k, cell in enumerate(executed.cells):
        cell.metadata["papermill"] = {"duration": 0.1 * k, "status": "completed"}
        cell.metadata["execution"] = {"iopub.status.busy": "2026-01-01T00:00:00"}
    for count, k in enumerate([1, 2, 3, 5], start=1):
        executed.cells[k].execution_count = count
    executed.cells[3].outputs = [new_output("stream", name="stdout", text="1\n")]
    executed.cells[5].outputs = [new_output("execute_result", data={"text/plain": "4"}, execution_count=4)]

    positions = storing.executed_positions([storing.cell_tags(c) for c in source.cells])
    stored = storing.stored_notebook(source, executed, positions)

    assert [c.source for c in stored.cells] == [c.source for c in source.cells]
    assert [c.id for c in stored.cells] == [c.id for c in source.cells]
    assert "papermill" not in stored.metadata and stored.metadata["kernelspec"] == KERNELSPEC
    for cell in stored.cells:
        assert "papermill" not in cell.metadata and "execution" not in cell.metadata
    assert [c.get("execution_count") for c in stored.cells] == [None, 1, 2, None, 3]
    assert stored.cells[2].outputs[0].text == "1\n"
    assert stored.cells[4].outputs[0].execution_count == 3
    assert source.cells[2].outputs == []  # the source is not modified
    assert storing.notebook_bytes(stored).endswith(b"}\n")


def test_kernel_env_and_native_kernel_spec(tmp_path):
    build = tmp_path / "build"
    repo = tmp_path / "repo"
    assert kernel.kernel_env("paper", build, environ={}, committed_root=repo) == {
        **kernel.THREAD_ENV, "SEALOAD_PROGRESS": "0", kernel.OUTPUT_DIR_ENV: str(repo)}
    assert kernel.kernel_env("paper", build, environ={})[kernel.OUTPUT_DIR_ENV] == str(build / "paper-output")
    assert kernel.kernel_env("ci", build, environ={})[kernel.OUTPUT_DIR_ENV] == str(build / "ci-output")
    assert kernel.OUTPUT_DIR_ENV not in kernel.kernel_env("ci", build, environ={kernel.OUTPUT_DIR_ENV: "/x"})
    assert set(kernel.THREAD_ENV) == {"OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"}
    spec = kernel.native_kernel_spec({"A": "1"})
    assert spec.argv[0] == sys.executable and spec.env == {"A": "1"}


def test_only_a_regeneration_writes_the_committed_outputs(nbdir, tmp_path, monkeypatch):
    # paper resolution with the notebooks' own parameters: the repository holding notebooks/; any parameter
    # override or another resolution: below the build folder (the committed data/ and figures/ untouched)
    monkeypatch.delenv(kernel.OUTPUT_DIR_ENV, raising=False)
    build = tmp_path / "build"
    out = lambda **kw: plan(["A_demo"], notebooks_dir=nbdir, build_dir=build, **kw)[0].env[kernel.OUTPUT_DIR_ENV]
    assert out(resolution="paper") == str(nbdir.resolve().parent)
    assert out(resolution="paper", parameters={"n": 7}) == str(build.resolve() / "paper-output")
    assert out(resolution="paper", raw_parameters={"n": "7"}) == str(build.resolve() / "paper-output")
    assert out(resolution="ci") == str(build.resolve() / "ci-output")


def test_paths_default_to_the_build_folder(tmp_path):
    # a notebook opened in JupyterLab (no SEALOAD_OUTPUT_DIR) writes below build/, never data/ or figures/
    code = "from seaload import paths; print(paths.DATA); print(paths.FIGURES)"
    env = {k: v for k, v in os.environ.items() if k != kernel.OUTPUT_DIR_ENV}
    printed = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    from seaload import paths

    assert printed.split() == [str(paths.BUILD / "outputs" / "data"), str(paths.BUILD / "outputs" / "figures")]


def test_cell_failure_describe():
    failure = CellFailure("ValueError", "boom", cell_index=2, exec_count=4, first_line="raise ValueError()")
    assert failure.describe() == "cell 2 (In [4]) `raise ValueError()`: ValueError: boom"
    assert CellFailure("DeadKernelError", "died").describe() == "DeadKernelError: died"


# ------------------------------------------------------ execution (5 kernels)


def test_run_injects_parameters_into_build_copy(nbdir, tmp_path, capsys, monkeypatch):
    for var in kernel.THREAD_ENV:
        monkeypatch.setenv(var, "4")  # the kernel must get 1 regardless
    source_bytes = (nbdir / "A_demo.ipynb").read_bytes()
    build = tmp_path / "build"
    code, _, err = _main(
        capsys, "run", "A_demo", "-p", "n", "7", "-p", "label", "5", "--notebooks-dir", nbdir, "--build-dir", build
    )
    assert code == 0, err
    assert "start    A_demo" in err and "done     A_demo" in err
    cells = len(nbformat.read(nbdir / "A_demo.ipynb", as_version=4).cells) + 1  # + papermill's injected cell
    assert f"progress A_demo  cell {cells}/{cells}" in err  # every cell reported, on stderr
    assert "(last run" not in err
    executed = nbformat.read(build / "notebooks" / "A_demo.ipynb", as_version=4)
    injected = [c for c in executed.cells if storing.INJECTED_TAG in c.metadata.get("tags", [])]
    assert len(injected) == 1
    printed = [_stream_text(c) for c in executed.cells if c.cell_type == "code"]
    assert "paper|7|'5'\n" in printed  # resolution defaults to paper; label declared str stays "5"
    info = json.loads(next(t for t in printed if t.startswith("{")))
    assert info["env"] == dict(kernel.THREAD_ENV)
    assert Path(info["executable"]) == Path(sys.executable)
    assert Path(info["cwd"]).resolve() == nbdir.resolve()
    assert executed.cells[-1].outputs[0].data["text/plain"] == "14"
    assert (nbdir / "A_demo.ipynb").read_bytes() == source_bytes  # notebooks/ untouched
    code, _, err = _main(capsys, "run", "A_demo", "--notebooks-dir", nbdir, "--build-dir", build)
    assert code == 0 and "(last run" in err  # the estimate from the first run's time


def test_failure_names_notebook_and_cell(nbdir, tmp_path, capsys):
    build = tmp_path / "build"
    code, _, err = _main(capsys, "run", "B", "A", "--jobs", "2", "--notebooks-dir", nbdir, "--build-dir", build)
    assert code == 1
    assert "done     A_demo" in err  # the other notebook still ran
    failed = [line for line in err.splitlines() if line.startswith("FAILED")]
    assert len(failed) == 1
    line = failed[0]
    assert "B_fail" in line
    assert "cell 2 " in line  # 0-based index in notebooks/B_fail.ipynb, the 3rd cell
    assert "line 2 `raise ValueError(f'boom {x}')`" in line and "unreachable" not in line  # the line that raised
    assert "ValueError: boom 1" in line
    assert "error: 1 of 2 notebook(s) failed" in err
    assert (build / "notebooks" / "B_fail.ipynb").exists()


def test_store_outputs_twice_gives_identical_bytes_without_injected_cell(nbdir, tmp_path, monkeypatch):
    monkeypatch.delenv(kernel.OUTPUT_DIR_ENV, raising=False)
    path = nbdir / "C_store.ipynb"
    original = nbformat.read(path, as_version=4)
    build = tmp_path / "build"

    first = workbook.run(["C"], resolution="ci", store_outputs=True, notebooks_dir=nbdir, build_dir=build)
    first_bytes = path.read_bytes()
    second = workbook.run(["C"], resolution="ci", store_outputs=True, notebooks_dir=nbdir, build_dir=build)
    assert path.read_bytes() == first_bytes
    assert first[0].stored and not second[0].stored  # second run: same bytes, file left alone

    stored = json.loads(first_bytes)
    assert "papermill" not in stored["metadata"]
    stored_nb = nbformat.reads(first_bytes.decode(), as_version=4)
    assert [c.source for c in stored_nb.cells] == [c.source for c in original.cells]
    assert [c.id for c in stored_nb.cells] == [c.id for c in original.cells]
    for cell in stored_nb.cells:
        assert storing.INJECTED_TAG not in cell.metadata.get("tags", [])
        assert not {"papermill", "execution"} & set(cell.metadata)
    assert [c.get("execution_count") for c in stored_nb.cells] == [None, 1, 2, None, 3]
    ci_output = build.resolve() / "ci-output"
    assert _stream_text(stored_nb.cells[2]) == f"resolution=ci {ci_output}\n"  # ci runs kept out of data/
    assert stored_nb.cells[4].outputs[0].data["text/plain"] == "6"


def test_machine_dependent_cells_are_executed_but_not_stored():
    timing = new_code_cell("print('3.1 ms per frequency')")
    timing.metadata["tags"] = [storing.MACHINE_DEPENDENT_TAG]
    source = new_notebook(cells=[_parameters_cell('resolution: str = "ci"'), timing, new_code_cell("print(2)")],
                          metadata={"kernelspec": dict(KERNELSPEC)})
    executed = copy.deepcopy(source)
    for count, cell in enumerate(executed.cells, start=1):
        cell.execution_count = count
    executed.cells[1].outputs = [new_output("stream", name="stdout", text="3.1 ms per frequency\n")]
    executed.cells[2].outputs = [new_output("stream", name="stdout", text="2\n")]
    positions = storing.executed_positions([storing.cell_tags(c) for c in source.cells], injected=False)
    stored = storing.stored_notebook(source, executed, positions)
    assert stored.cells[1].outputs == [] and stored.cells[1].execution_count is None
    assert stored.cells[2].outputs[0].text == "2\n" and stored.cells[2].execution_count == 2


def test_parameters_cell_parsed_with_comments_containing_equals():
    # papermill's own regex stops at the first "=" of a comment; the ast parser keeps the whole comment
    source = ('resolution: str = "ci"  # "ci" or "paper"\n'
              'omega_min: float = 0.03  # rad/s: kd = 0.03 at d = 10 m\n'
              'depths: list = [0.5, 1.0,\n                2.0]  # d/a\n'
              'n = 3\n'
              'x: int\n')
    params = discovery.parameters_from_source(source)
    assert list(params) == ["resolution", "omega_min", "depths", "n"]
    assert params["omega_min"].help == "rad/s: kd = 0.03 at d = 10 m" and params["omega_min"].type_name == "float"
    assert params["depths"].default.replace(" ", "").replace("\n", "") == "[0.5,1.0,2.0]" and params["depths"].help == "d/a"
    assert params["n"].type_name == "None" and params["n"].default == "3"
    with pytest.raises(workbook.WorkbookUsageError, match="not valid Python"):
        discovery.parameters_from_source("x: int = (")


def test_killed_run_leaves_a_marked_incomplete_copy_replaced_by_the_next_run(nbdir, tmp_path):
    # the runner killed (kill -9) while a notebook runs: the executed copy is <name>.incomplete.ipynb, never a
    # <name>.ipynb that looks finished; the next run replaces it by the complete copy
    import signal
    import time

    _write(nbdir, "D_slow", [_parameters_cell('resolution: str = "ci"'),
                             new_code_cell("open('started', 'w').close()\nimport time\ntime.sleep(600)")])
    build = tmp_path / "build"
    cmd = [sys.executable, "-m", "seaload.workbook", "run", "D_slow", "--resolution", "ci",
           "--notebooks-dir", str(nbdir), "--build-dir", str(build)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    while not (nbdir / "started").exists() and time.monotonic() < deadline:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert (build / "notebooks" / "D_slow.incomplete.ipynb").exists()
    assert not (build / "notebooks" / "D_slow.ipynb").exists()
    _write(nbdir, "D_slow", [_parameters_cell('resolution: str = "ci"'), new_code_cell("print('quick')")])
    workbook.run(["D_slow"], resolution="ci", notebooks_dir=nbdir, build_dir=build)
    assert (build / "notebooks" / "D_slow.ipynb").exists()
    assert not (build / "notebooks" / "D_slow.incomplete.ipynb").exists()


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="reads Linux's /proc")
def test_kernel_usage_reads_the_peak_memory_of_the_kernels_children():
    # a child that holds 200 MB and names itself like a kernel: its peak resident set is at least that
    code = "import sys, time; x = bytearray(200_000_000); x[::4096] = b'1' * len(x[::4096]); print('ready', flush=True); time.sleep(30)"
    child = subprocess.Popen([sys.executable, "-c", code, "ipykernel_launcher"], stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "ready"
        peak, cpu = progress.kernel_usage()
        assert peak >= 200_000_000 and peak < 2_000_000_000 and cpu >= 0.0
    finally:
        child.kill()
        child.wait()
    assert progress.kernel_usage(parent_pid=child.pid) == (None, None)   # no kernel below that process


def test_auto_jobs_one_per_core_within_memory():
    """"auto": one notebook per core, no more than the memory holds at NOTEBOOK_MEMORY_GIB each, at least one."""
    from seaload.workbook.runner import NOTEBOOK_MEMORY_GIB, auto_jobs

    assert auto_jobs(cpus=2, memory_gib=24.0) == 2
    assert auto_jobs(cpus=8, memory_gib=3 * NOTEBOOK_MEMORY_GIB + 0.5) == 3
    assert auto_jobs(cpus=2, memory_gib=1.0) == 1
    assert auto_jobs() >= 1                                   # this machine, whatever it is


def test_parallel_runs_start_the_longest_notebook_first():
    """Longest-processing-time order from the last run's times; notebooks never run before go last, by name."""
    from seaload.workbook.runner import Job, _longest_first

    jobs = [Job(n, Path(n), Path(n), estimate=t) for n, t in (("A", 40.0), ("B", None), ("C", 2400.0), ("D", 300.0), ("0", None))]
    assert [j.name for j in _longest_first(jobs)] == ["C", "D", "A", "0", "B"]


@pytest.mark.parametrize("value", ["0", "-1", "two"])
def test_bad_jobs_value_exits_2(nbdir, tmp_path, capsys, value):
    code, _, err = _main(capsys, "run", "A", "--jobs", value, "--notebooks-dir", nbdir, "--build-dir", tmp_path)
    assert code == 2 and "jobs must be an integer >= 1 or 'auto'" in err
