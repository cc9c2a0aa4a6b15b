"""Command line of the workbook runner: ``python -m seaload.workbook``.

::

    python -m seaload.workbook list
    python -m seaload.workbook run [NAMES...] [--resolution ci|paper] [--jobs N]
                                   [-p NAME VALUE ...] [--store-outputs]
    python -m seaload.workbook compare DIR_A DIR_B [--ignore-attr NAME ...]

Exit codes: 0 success (``compare``: every file identical), 1 a notebook failed (``compare``: a difference),
2 invalid request (unknown or
ambiguous notebook, unknown parameter, ``--store-outputs`` without
``--resolution ci``...), 130 interrupted.
"""

import argparse
import logging
import sys

from .discovery import NOTEBOOKS_DIR_ENV, RESOLUTIONS, list_notebooks
from .errors import NotebookFailedError, WorkbookUsageError
from .runner import check_jobs, plan, run_jobs, stderr_handler

__all__ = ["build_parser", "main", "format_listing"]

LOG = logging.getLogger("seaload.workbook")


def build_parser():
    """Return the :class:`argparse.ArgumentParser` of the command line."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument(
        "--notebooks-dir",
        metavar="DIR",
        help=f"folder of the notebooks (default: ${NOTEBOOKS_DIR_ENV}, else <repo>/notebooks)",
    )
    common.add_argument("-v", "--verbose", action="store_true", help="also show papermill's log messages")

    parser = argparse.ArgumentParser(
        prog="python -m seaload.workbook",
        description="Run the seaload workbook's notebooks with papermill.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="{run,list,compare}")

    sub.add_parser("list", parents=[common], help="list the notebooks and their parameters")

    run = sub.add_parser(
        "run",
        parents=[common],
        help="execute notebooks into <build>/notebooks/",
        description="Execute notebooks (all, sorted, if no NAMES) into <build>/notebooks/<name>.ipynb.",
    )
    run.add_argument("names", nargs="*", metavar="NAMES", help="notebook names or unique prefixes (e.g. 00 D_rect)")
    run.add_argument("--resolution", choices=RESOLUTIONS, default="paper", help="resolution parameter (default: paper)")
    run.add_argument("--jobs", "-j", type=_jobs, default="auto", metavar="N",
                     help="notebooks run in parallel, longest first (default: auto = one per core, as many as the "
                          "available memory holds at 4 GiB each)")
    run.add_argument(
        "-p",
        "--parameter",
        nargs=2,
        action="append",
        default=[],
        metavar=("NAME", "VALUE"),
        dest="parameters",
        help="set a parameter of the notebooks' parameters cell (value parsed as by papermill -p)",
    )
    run.add_argument(
        "--store-outputs",
        action="store_true",
        help="write the outputs back into notebooks/ (with --resolution ci only): refreshes what nbval compares",
    )
    run.add_argument("--build-dir", metavar="DIR", help="build folder (default: <repo>/build)")

    compare = sub.add_parser(
        "compare",
        help="compare the datasets of two folders value by value",
        description="For every .nc in DIR_A or DIR_B: same variables, coordinates, dimensions, attrs and values "
                    "bit for bit (largest difference per variable otherwise). Exit code 1 on any difference.",
    )
    compare.add_argument("dir_a", metavar="DIR_A")
    compare.add_argument("dir_b", metavar="DIR_B")
    compare.add_argument("--ignore-attr", action="append", default=[], metavar="NAME",
                         help="attr not compared (repeatable), besides the provenance attrs of "
                              "seaload.workbook.compare.IGNORED_ATTRS")
    compare.add_argument("-v", "--verbose", action="store_true", help=argparse.SUPPRESS)
    return parser


def format_listing(notebooks):
    """Return the text of ``list``: each notebook, then its parameters indented.

    Parameters
    ----------
    notebooks : list of NotebookInfo

    Returns
    -------
    str
    """
    lines = []
    for info in notebooks:
        lines.append(info.name)
        if not info.parameters:
            lines.append("    (no parameters cell)")
        lines += [f"    {p.describe()}" for p in info.parameters.values()]
    return "\n".join(lines)


def _configure_logging(verbose):
    """Send progress lines (INFO of ``seaload.workbook``) to stderr as bare messages.

    Returns
    -------
    callable
        Restores the previous logging configuration.
    """
    handler = stderr_handler()
    papermill_log = logging.getLogger("papermill")
    saved = (LOG.level, LOG.propagate, papermill_log.level)
    LOG.addHandler(handler)
    LOG.setLevel(logging.DEBUG if verbose else logging.INFO)
    LOG.propagate = False
    papermill_log.setLevel(logging.INFO if verbose else logging.WARNING)
    if verbose:
        papermill_log.addHandler(handler)

    def restore():
        LOG.removeHandler(handler)
        papermill_log.removeHandler(handler)
        LOG.level, LOG.propagate, papermill_log.level = saved[0], saved[1], saved[2]

    return restore


def _parameters(pairs):
    parameters = {}
    for name, value in pairs:
        if name in parameters:
            raise WorkbookUsageError(f"parameter {name!r} given twice")
        parameters[name] = value
    return parameters


def _jobs(text):
    """--jobs value: an integer or "auto" (checked by check_jobs)."""
    if text == "auto":
        return text
    try:
        return int(text)
    except ValueError:
        return text


def _run(args):
    check_jobs(args.jobs)
    todo = plan(
        args.names,
        resolution=args.resolution,
        store_outputs=args.store_outputs,
        notebooks_dir=args.notebooks_dir,
        build_dir=args.build_dir,
        raw_parameters=_parameters(args.parameters),
    )
    results = run_jobs(todo, args.jobs)
    LOG.info("%d notebook(s) done; executed copies in %s", len(results), todo[0].output.parent)


def main(argv=None):
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name (default ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit code.
    """
    args = build_parser().parse_args(argv)
    restore_logging = _configure_logging(args.verbose)
    try:
        if args.command == "list":
            notebooks = list_notebooks(args.notebooks_dir)
            if not notebooks:
                raise WorkbookUsageError(f"no notebooks in {args.notebooks_dir or 'the notebooks folder'}")
            print(format_listing(notebooks))
        elif args.command == "compare":
            from .compare import IGNORED_ATTRS, compare_folders, format_report   # numpy, xarray: only here

            ignored = IGNORED_ATTRS + tuple(args.ignore_attr)
            try:
                results = compare_folders(args.dir_a, args.dir_b, ignored_attrs=ignored)
            except ValueError as exc:
                raise WorkbookUsageError(str(exc)) from exc
            print(format_report(results, ignored))
            return 0 if all(r.identical for r in results) else 1
        else:
            _run(args)
    except WorkbookUsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except NotebookFailedError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    finally:
        restore_logging()
    return 0
