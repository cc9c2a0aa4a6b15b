"""Dataset schema: exact netCDF round trip, atomic writes, provenance, cache keys."""

import hashlib
import json
import os

import numpy as np
import pytest
import xarray as xr

import seaload
from seaload import io as sio


def _example():
    rng = np.random.default_rng(1)
    dofs = ["Sway", "Heave", "Roll"]
    return xr.Dataset(
        {
            "added_mass": (("omega", "influenced_dof", "radiating_dof"), rng.random((4, 3, 3))),
            "excitation_force": (("omega", "wave_direction", "influenced_dof"), rng.random((4, 1, 3)) + 1j * rng.random((4, 1, 3))),
        },
        coords={"omega": [0.5, 1.0, 1.5, 2.0], "wave_direction": [np.pi / 2], "influenced_dof": dofs, "radiating_dof": dofs,
                "water_depth": np.inf, "rho": 1000.0, "g": 9.81},
    )


def test_round_trip_exact(tmp_path):
    ds = sio.finalize_dataset(_example(), parameters={"beam": 2.0, "depth": np.inf, "n": 3}, method="test")
    path = sio.save_dataset(ds, tmp_path / "x.nc")
    back = sio.load_dataset(path)
    # values, complex numbers, string dofs and the attrs come back bit for bit
    xr.testing.assert_identical(back, ds)
    assert back.excitation_force.dtype == complex


def test_capytaine_reads_our_layout(tmp_path):
    from capytaine.io.xarray import merge_complex_values

    ds = sio.finalize_dataset(_example(), parameters={}, method="test")
    path = sio.save_dataset(ds, tmp_path / "x.nc")
    raw = xr.open_dataset(path, engine="h5netcdf").load()
    merged = merge_complex_values(raw)  # Capytaine's own inverse of its split
    np.testing.assert_array_equal(merged.excitation_force.values, ds.excitation_force.values)


def test_same_inputs_same_bytes(tmp_path):
    ds = sio.finalize_dataset(_example(), parameters={"a": 1}, method="test")
    a = sio.save_dataset(ds, tmp_path / "a.nc")
    b = sio.save_dataset(ds, tmp_path / "b.nc")
    assert hashlib.sha256(a.read_bytes()).digest() == hashlib.sha256(b.read_bytes()).digest()


def test_attrs_from_table_and_no_wall_clock():
    ds = _example()
    ds.attrs["creation_of_dataset"] = "2026-01-01T00:00:00"  # as Capytaine adds
    out = sio.finalize_dataset(ds, parameters={"x": 1.0}, method="test")
    assert "creation_of_dataset" not in out.attrs
    assert out.omega.attrs["units"] == "rad/s"
    for name in out.variables:
        if name != "complex":
            assert "long_name" in out[name].attrs and "units" in out[name].attrs, name
    assert out.attrs["seaload_version"] == seaload.__version__
    assert out.attrs["parameters"] == '{"x":1.0}'
    assert "exp(-i omega t)" in out.attrs["conventions"]


def test_interrupted_write_leaves_no_file(tmp_path, monkeypatch):
    ds = sio.finalize_dataset(_example(), parameters={}, method="test")

    def boom(self, *args, **kwargs):
        with open(args[0], "wb") as f:
            f.write(b"half")
        raise KeyboardInterrupt

    monkeypatch.setattr(xr.Dataset, "to_netcdf", boom)
    with pytest.raises(KeyboardInterrupt):
        sio.save_dataset(ds, tmp_path / "x.nc")
    assert os.listdir(tmp_path) == []


def test_load_rejects_foreign_files(tmp_path):
    plain = tmp_path / "plain.nc"
    _example().drop_vars("excitation_force").to_netcdf(plain, engine="h5netcdf")
    with pytest.raises(ValueError, match="not a seaload dataset"):
        sio.load_dataset(plain)
    junk = tmp_path / "junk.nc"
    junk.write_text("not netcdf")
    with pytest.raises(ValueError, match="not a netCDF"):
        sio.load_dataset(junk)


def test_save_requires_finalised():
    with pytest.raises(ValueError, match="finalize_dataset"):
        sio.save_dataset(_example(), "unused.nc")


def test_save_requires_provenance_and_named_dimensions(tmp_path):
    # a dataset without its inputs or its method cannot be traced back to what produced it
    with pytest.raises(ValueError, match="parameters"):
        sio.save_dataset(sio.finalize_dataset(_example(), method="test"), tmp_path / "x.nc")
    with pytest.raises(ValueError, match="method"):
        sio.save_dataset(sio.finalize_dataset(_example(), parameters={}), tmp_path / "x.nc")
    indexed = _example().rename(omega="i")
    with pytest.raises(ValueError, match="meaningful name"):
        sio.save_dataset(sio.finalize_dataset(indexed, parameters={}, method="test"), tmp_path / "x.nc")
    assert not (tmp_path / "x.nc").exists()


def test_stacked_studies_keep_every_part_provenance():
    a = sio.finalize_dataset(_example(), parameters={"beam": 2.0}, method="2D bem")
    b = sio.finalize_dataset(_example(), parameters={"beam": 3.0, "depth": 10.0}, method="2D eigenfunction")
    c = sio.finalize_dataset(_example(), parameters={"beam": 4.0}, method="2D bem")
    out = sio.stack_cases({"a": a, "b": b, "c": c})
    assert json.loads(out.attrs["parameters"]) == {"a": {"beam": 2.0}, "b": {"beam": 3.0, "depth": 10.0},
                                                   "c": {"beam": 4.0}}
    assert out.attrs["method"] == "2D bem + 2D eigenfunction"


def test_cache_computes_once_and_keys_on_every_parameter(tmp_path):
    calls = []

    def compute():
        calls.append(1)
        return _example()

    a = sio.cached("demo", {"beam": 2.0, "omega": np.array([1.0, 2.0])}, compute, cache_dir=tmp_path)
    b = sio.cached("demo", {"omega": np.array([1.0, 2.0]), "beam": 2.0}, compute, cache_dir=tmp_path)
    assert len(calls) == 1  # key order does not matter
    xr.testing.assert_allclose(a, b)
    sio.cached("demo", {"beam": 2.0, "omega": np.array([1.0, 2.0 + 1e-15 * 2])}, compute, cache_dir=tmp_path)
    assert len(calls) == 2  # a change in the last bit of one input is a different entry
    assert sio.cache_key("demo", {"a": 1}) != sio.cache_key("demo", {"a": 1.0 + 1e-16 * 0 + 2e-16})


def test_cache_key_depends_on_version(monkeypatch):
    k1 = sio.cache_key("demo", {"a": 1})
    monkeypatch.setattr(seaload, "__version__", "999")
    assert sio.cache_key("demo", {"a": 1}) != k1


def test_canonical_json_rejects_unknown_objects():
    with pytest.raises(TypeError):
        sio.canonical_json({"f": object()})


def test_atomic_write_mode_and_interruption(tmp_path):
    import os
    import stat

    from seaload.io.atomic import atomic_write

    target = tmp_path / "f.bin"
    old = os.umask(0o022)
    try:
        atomic_write(target, lambda tmp: open(tmp, "wb").write(b"one"))
    finally:
        os.umask(old)
    assert stat.S_IMODE(target.stat().st_mode) == 0o644  # umask applied, not mkstemp's 0600

    def crash(tmp):
        open(tmp, "wb").write(b"half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic_write(target, crash)
    assert target.read_bytes() == b"one" and sorted(p.name for p in tmp_path.iterdir()) == ["f.bin"]


def test_any_damage_of_the_values_is_a_value_error(tmp_path):
    # 60 random single-bit flips of a written file: each loads with the same values or raises ValueError (the
    # payload checksum); measured on 200 flips: 147 ValueError, 53 identical (flips in padding or unused bytes)
    import random

    ds = sio.finalize_dataset(_example(), parameters={}, method="test")
    raw = sio.save_dataset(ds, tmp_path / "base.nc").read_bytes()
    rng = random.Random(1)
    for i in range(60):
        damaged = bytearray(raw)
        pos = rng.randrange(len(damaged))
        damaged[pos] ^= 1 << rng.randrange(8)
        path = tmp_path / f"flip{i}.nc"
        path.write_bytes(bytes(damaged))
        try:
            out = sio.load_dataset(path)
        except ValueError:
            continue
        for name in ds.data_vars:
            assert np.array_equal(out[name].values, ds[name].values), (i, pos, name)


def test_changed_value_fails_the_checksum(tmp_path):
    import h5py

    path = sio.save_dataset(sio.finalize_dataset(_example(), parameters={}, method="test"), tmp_path / "x.nc")
    with h5py.File(path, "r+") as f:
        name = next(k for k in f if k == "added_mass")
        f[name][(0,) * f[name].ndim] += 1e-9
    with pytest.raises(ValueError, match="damaged"):
        sio.load_dataset(path)


def test_cache_names_are_confined_and_entries_verified(tmp_path, caplog):
    from seaload.io.cache import KEY_ATTR, cached

    calls = []

    def compute():
        calls.append(1)
        return _example()

    for bad in ("../escape", "a/b", ".hidden", ""):
        with pytest.raises(ValueError, match="file-name-safe"):
            cached(bad, {"a": 1}, compute, cache_dir=tmp_path)
    first = cached("toy", {"a": 1}, compute, cache_dir=tmp_path)
    other = cached("toy", {"a": 2}, compute, cache_dir=tmp_path)
    entries = sorted(tmp_path.glob("toy-*.nc"))
    assert len(calls) == 2 and len(entries) == 2 and KEY_ATTR not in first.attrs
    # an entry swapped for another valid entry is not served
    (tmp_path / "swap.nc").write_bytes(entries[0].read_bytes())
    entries[0].write_bytes(entries[1].read_bytes())
    entries[1].write_bytes((tmp_path / "swap.nc").read_bytes())
    cached("toy", {"a": 1}, compute, cache_dir=tmp_path)
    assert len(calls) == 3  # recomputed (and logged as "holds another key"; the log is not what is tested)
    # a damaged entry is recomputed, not a crash
    entries = sorted(tmp_path.glob("toy-*.nc"))
    for e in entries:
        e.write_bytes(e.read_bytes()[:200])
    cached("toy", {"a": 2}, compute, cache_dir=tmp_path)
    assert len(calls) == 4
    assert other.attrs["parameters"] == cached("toy", {"a": 2}, compute, cache_dir=tmp_path).attrs["parameters"]


def test_cache_key_covers_python_and_dependency_versions(monkeypatch):
    from seaload.io import cache

    before = cache.cache_key("toy", {"a": 1})
    versions = dict(cache.dependency_versions())
    assert set(versions) == {"python", *cache.KEYED_DISTRIBUTIONS}
    monkeypatch.setattr(cache, "dependency_versions", lambda: {**versions, "numpy": "0.0"})
    assert cache.cache_key("toy", {"a": 1}) != before


def test_temporary_files_of_killed_writers_are_swept(tmp_path):
    # a kill -9 leaves .<target>.<pid>.<random>.tmp behind: the next write to the folder removes those of dead
    # processes and leaves those of running ones (a concurrent writer) alone
    import subprocess
    import sys

    from seaload.io.atomic import atomic_write

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True,
                          check=True).stdout.strip()
    stale = tmp_path / f".x.nc.{dead}.abc123.tmp"
    live = tmp_path / f".y.nc.{os.getppid()}.def456.tmp"
    for p in (stale, live):
        p.write_bytes(b"half")
    atomic_write(tmp_path / "z.nc", lambda tmp: open(tmp, "wb").write(b"whole"))
    assert not stale.exists() and live.exists() and (tmp_path / "z.nc").read_bytes() == b"whole"


def test_concurrent_runs_of_one_cached_solve_compute_once(tmp_path):
    # two processes ask for the same entry at once: the second waits on the entry's lock and reads the first's
    import subprocess
    import sys
    import textwrap

    code = textwrap.dedent(f"""
        import time, uuid, pathlib, numpy as np, xarray as xr
        from seaload.io import cached
        def compute():
            pathlib.Path({str(tmp_path)!r}, uuid.uuid4().hex + ".call").touch()
            time.sleep(2.0)
            return xr.Dataset({{"x": ("sample", np.arange(3.0))}})
        print(float(cached("toy", {{"a": 1}}, compute, cache_dir={str(tmp_path / "cache")!r}).x.sum()))
    """)
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=120)[0].strip() for p in procs]
    assert outs == ["3.0", "3.0"] and len(list(tmp_path.glob("*.call"))) == 1


def test_per_length_units_of_2d_datasets():
    # a section's coefficients are per metre of length: the 3D units would mislabel them by a factor of metres
    ds2d = sio.finalize_dataset(_example().assign_attrs(per_unit_length=1), parameters={}, method="test")
    ds3d = sio.finalize_dataset(_example(), parameters={}, method="test")
    assert ds2d.added_mass.attrs["units"].startswith("kg/m, kg m/m or kg m^2/m")
    assert ds2d.excitation_force.attrs["units"].startswith("N/m^2")
    assert ds3d.added_mass.attrs["units"].startswith("kg, kg m or kg m^2")
    assert ds3d.excitation_force.attrs["units"].startswith("N/m or N m/m")
