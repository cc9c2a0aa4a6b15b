"""``python -m seaload.workbook compare``: two folders of datasets compared value by value."""

import numpy as np
import pytest
import xarray as xr

from seaload.workbook import cli


def _write(folder, name, ds):
    folder.mkdir(exist_ok=True)
    ds.to_netcdf(folder / name, engine="h5netcdf")


def _example(scale=1.0, **attrs):
    omega = np.linspace(0.1, 2.0, 5)
    return xr.Dataset({"added_mass": ("omega", scale * omega**2, {"units": "kg"}),
                       "label": ("method", np.array(["3D", "strip"]))},
                      coords={"omega": omega, "method": ["3D", "strip"]},
                      attrs={"parameters": "{}", "git_commit": "abc", "seaload_version": "0.1.0", **attrs})


def _compare(capsys, a, b, *extra):
    code = cli.main(["compare", str(a), str(b), *extra])
    return code, capsys.readouterr().out


def test_identical_folders_pass_and_provenance_attrs_are_ignored(tmp_path, capsys):
    _write(tmp_path / "a", "x.nc", _example())
    _write(tmp_path / "b", "x.nc", _example(git_commit="def", seaload_version="0.2.0"))
    code, out = _compare(capsys, tmp_path / "a", tmp_path / "b")
    assert code == 0 and "x.nc: identical" in out and "1 of 1 file(s) identical" in out


def test_a_value_one_ulp_away_fails_with_its_largest_difference(tmp_path, capsys):
    a = _example()
    b = a.copy(deep=True)
    b["added_mass"].values[2] = np.nextafter(b["added_mass"].values[2], np.inf)   # one unit in the last place
    _write(tmp_path / "a", "x.nc", a)
    _write(tmp_path / "b", "x.nc", b)
    code, out = _compare(capsys, tmp_path / "a", tmp_path / "b")
    dabs = np.spacing(a["added_mass"].values[2])
    assert code == 1 and f"largest |A - B| = {dabs:.3g}" in out


def test_attrs_variables_and_files_of_one_side_only_are_differences(tmp_path, capsys):
    _write(tmp_path / "a", "x.nc", _example(method="3D"))
    _write(tmp_path / "b", "x.nc", _example(method="strip").drop_vars("label"))
    _write(tmp_path / "b", "y.nc", _example())
    code, out = _compare(capsys, tmp_path / "a", tmp_path / "b")
    assert code == 1
    assert "attr 'method' differs" in out and "variable 'label' only in A" in out and "y.nc: 1 difference" in out
    code, out = _compare(capsys, tmp_path / "a", tmp_path / "b", "--ignore-attr", "method")
    assert code == 1 and "attr 'method'" not in out


def test_a_missing_folder_is_a_usage_error(tmp_path, capsys):
    code = cli.main(["compare", str(tmp_path / "nope"), str(tmp_path)])
    assert code == 2 and "is not a folder" in capsys.readouterr().err
