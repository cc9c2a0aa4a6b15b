"""Wall time, kernel CPU time and kernel peak resident memory of every notebook, at ci and paper resolution.

Usage (from the repository root)::

    python benchmarks/workbook.py                   # print the table from build/timings.json
    python benchmarks/workbook.py --run ci          # run every notebook at ci resolution, cold solve cache, then print
    python benchmarks/workbook.py --run paper --jobs 2

The runner records, for each notebook it runs, the wall time and its kernel's peak resident set (Linux
``VmHWM``) and CPU time (``seaload.workbook.progress.kernel_usage``) in ``build/timings.json``; a regeneration
(``python -m seaload.workbook run --resolution paper``) therefore fills the paper column as a side effect.
``--run`` uses a fresh temporary solve cache (a cold start, as a fresh clone).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TIMINGS = ROOT / "build" / "timings.json"


def table(timings):
    """Rows ``(notebook, {resolution: (wall s, kernel CPU s, peak GiB)})`` of the timings file."""
    rows = []
    for name in sorted(timings):
        entry = timings[name]
        rows.append((name, {res: (entry.get(res), entry.get(f"{res}_kernel_cpu_s"), entry.get(f"{res}_peak_rss_gib"))
                            for res in ("ci", "paper")}))
    return rows


def _cell(value, fmt):
    return format(value, fmt) if isinstance(value, (int, float)) else "—"


def print_table(timings):
    print("| notebook | ci wall s | ci CPU s | ci peak GiB | paper wall s | paper CPU s | paper peak GiB |")
    print("|---|---|---|---|---|---|---|")
    totals = {"ci": [0.0, 0.0], "paper": [0.0, 0.0]}
    for name, by_res in table(timings):
        cells = []
        for res in ("ci", "paper"):
            wall, cpu, peak = by_res[res]
            cells += [_cell(wall, ".0f"), _cell(cpu, ".0f"), _cell(peak, ".2f")]
            totals[res][0] += wall or 0.0
            totals[res][1] += cpu or 0.0
        print(f"| {name} | " + " | ".join(cells) + " |")
    print(f"| total | {totals['ci'][0]:.0f} | {totals['ci'][1]:.0f} | | {totals['paper'][0]:.0f} | "
          f"{totals['paper'][1]:.0f} | |")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", choices=("ci", "paper"), help="run every notebook at this resolution first")
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args(argv)
    if args.run:
        env = dict(os.environ, SEALOAD_CACHE_DIR=tempfile.mkdtemp(prefix="seaload-bench-cache-"))
        subprocess.run([sys.executable, "-m", "seaload.workbook", "run", "--resolution", args.run,
                        "--jobs", str(args.jobs)], cwd=ROOT, env=env, check=True)
    timings = json.loads(TIMINGS.read_text()) if TIMINGS.exists() else {}
    print(f"machine: {os.cpu_count()} cores; wall and CPU in s, peak = the kernel's peak resident set")
    print_table(timings)


if __name__ == "__main__":
    main()
