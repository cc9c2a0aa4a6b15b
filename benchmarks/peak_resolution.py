"""Issue 12's check over the committed datasets: how many peaked curves have a neighbour below 75 % of a peak.

For every ``data/*.nc`` (read with :func:`seaload.io.load_dataset`, so complex values are whole again: a
peak of a complex response is a peak of its modulus) and every abscissa dimension it has (omega, ka,
lambda_over_L, wavelength_over_L, t1), :func:`seaload.grids.peak_resolution` over every numeric variable:
prints, per file and dimension, the curves with an interior maximum, those failing the 0.75 neighbour
ratio, and the variables they belong to.  Datasets stacked on a ``frequency_index`` (cases on different
grids: A_irregular_frequencies, D_rectangle_sections) have no common abscissa and are listed as skipped.
Run ``python benchmarks/peak_resolution.py [data_dir]``.
"""

import collections
import sys
from pathlib import Path

from seaload.grids import peak_resolution
from seaload.io import load_dataset

ABSCISSAE = ("omega", "ka", "lambda_over_L", "wavelength_over_L", "t1", "omega_2d")


def main(folder):
    total_bad = total = 0
    for path in sorted(Path(folder).glob("*.nc")):
        ds = load_dataset(path)
        dims = [d for d in ABSCISSAE if d in ds.dims]
        if not dims:
            print(f"{path.name:44s} skipped (dims {', '.join(ds.dims)})")
            continue
        for dim in dims:
            rows = peak_resolution(ds, dim=dim)
            bad = [r for r in rows if r["worst_ratio"] < 0.75]
            total, total_bad = total + len(rows), total_bad + len(bad)
            by_var = collections.Counter(r["curve"].split("[")[0] for r in bad)
            print(f"{path.name:44s} {dim:18s} {ds.sizes[dim]:5d} points  {len(bad):4d} of {len(rows):4d} peaked curves "
                  f"below 0.75  {dict(by_var)}")
    print(f"total: {total_bad} of {total} peaked curves below 0.75")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "data")
