"""Progress bars of the library's long loops (seaload.progress)."""

import io

import pytest

from seaload import progress as pg


class _Tty(io.StringIO):
    def isatty(self):
        return True


@pytest.fixture
def watched(monkeypatch):
    # the test suite turns bars off for the kernels it starts (SEALOAD_PROGRESS=0); a person at a terminal has them
    monkeypatch.setenv(pg.PROGRESS_ENV, "1")


def test_bar_only_on_a_tty(watched):
    tty, pipe = _Tty(), io.StringIO()
    for stream in (tty, pipe):
        with pg.ProgressBar("sweep toy", 2, unit="cases", stream=stream) as bar:
            bar.update()
            bar.update()
    assert "2/2 cases" in tty.getvalue() and "1/2 cases" in tty.getvalue() and "left" in tty.getvalue()
    assert pipe.getvalue() == ""
    quiet = _Tty()
    pg.ProgressBar("sweep toy", 2, stream=quiet, enabled=False).update()
    assert quiet.getvalue() == ""


def test_batch_runs_turn_every_bar_off(monkeypatch):
    monkeypatch.setenv(pg.PROGRESS_ENV, "0")
    tty = _Tty()
    bar = pg.ProgressBar("converge", 3, stream=tty)
    bar.update()
    bar.close()
    assert tty.getvalue() == "" and not bar.active


def test_progress_wraps_an_iterable(watched, monkeypatch):
    tty = _Tty()
    monkeypatch.setattr(pg.sys, "stderr", tty)
    assert list(pg.progress(range(3), "depths", unit="depths")) == [0, 1, 2]
    assert "3/3 depths" in tty.getvalue() and tty.getvalue().endswith("\n")


def test_runner_kernels_run_without_bars():
    from seaload.workbook.kernel import kernel_env

    import pathlib

    assert kernel_env("ci", pathlib.Path("build"), environ={})[pg.PROGRESS_ENV] == "0"
