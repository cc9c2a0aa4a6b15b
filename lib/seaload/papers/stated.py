"""The numbers papers A, C and D state, as data, and their comparison with the workbook's (issue 12, item 5).

Every entry of :data:`STATED` is one number printed in a paper (a table cell, a peak
position or value quoted in the text, an irregular frequency, a limit), with the
paper's figure/table/section, the quantity, the unit, the OCR location it was read
from (``seeds/<file>`` line numbers of the OCR text in ``/work/shared/seeds``) and a
``note`` wherever the OCR is garbled or the reading ambiguous.  Geometry inputs the
notebooks take verbatim (lengths, draughts, depths) are not listed: they are equal
by construction and cited where they are used (``seaload.structures.data``,
``seaload.papers.d.barge.PAPER_D``, ...).  Paper B's Table 2 lives with its workflow
(:data:`seaload.papers.b.semisub.PAPER_B_T2`).

A notebook builds ``ours`` from its own results and shows
``compare_stated(stated("A-F5", "A-F6"), ours)``; :func:`compact` prints the table
rounded for the ``NBVAL_CHECK_OUTPUT`` cells.

Example::

    from seaload.papers.stated import compact, compare_stated, stated
    table = compare_stated(stated("C-F12"), {"C-F12 sway peak": {"improved strip": 0.615, "3D": 0.618}})
    print(compact(table))   # C-F12 sway peak (improved strip): paper 0.64, ours 0.615  -4 % ...
"""

from dataclasses import dataclass
from numbers import Real

import numpy as np
import pandas as pd

__all__ = ["Stated", "STATED", "stated", "compare_stated", "compact", "THRESHOLD"]

#: Relative difference (fraction of the paper's value) above which a row is flagged: the issue's 5 %.
THRESHOLD = 0.05

_A = "seeds/000_b9d07120f5752062.txt"
_C = "seeds/002_672194816d877afe.txt"
_D = "seeds/003_b109660603deee67.txt"


@dataclass(frozen=True)
class Stated:
    """One number a paper states.

    Attributes
    ----------
    key : str
        Unique name, used as the key of ``ours`` in :func:`compare_stated`.
    paper : str
        "A", "C" or "D" (CASES.md).
    ref : str
        Figure, table or section (CASES.md ids: "A-F5", "C-T1", "D §3").
    quantity : str
    value : float
        As printed (glyph-fixed per CASES.md §0.2); never 0 (the difference is relative to it).
    unit : str
        Unit or the paper's non-dimensional abscissa.
    where : str
        OCR file and line, with the OCR text quoted.
    note : str
        OCR or reading ambiguity, or how the number was read; "" if unambiguous.
    """

    key: str
    paper: str
    ref: str
    quantity: str
    value: float
    unit: str
    where: str
    note: str = ""


STATED = (
    # ---- paper A, §4 (irregular frequencies) and the appendix, Figs. 5-7
    Stated("A-F5 heave irregular frequency, appendix", "A", "A-F5", "first symmetric (heave) irregular frequency, "
           "triangle h = B/2, 'predicted analytically (see Appendix)'", 1.54, "ω√(B/2g)",
           f"{_A} l. 897: \"w1v'B/2g =1.54(1.53)\"",
           "the appendix's approximate root (A5) kh = 3π/4 gives √(3π/4) = 1.535 -> 1.54; the exact root of (A4) "
           "is 1.524"),
    Stated("A-F5 heave irregular frequency, eq. 24", "A", "A-F5", "the same by the equivalent-rectangle eq. 24",
           1.53, "ω√(B/2g)", f"{_A} l. 897: \"(1.53)\"", "eq. 24's α garbled in the OCR; α = 1/8 reproduces 1.53"),
    Stated("A-F5 sway/roll irregular frequency, appendix", "A", "A-F5", "first antisymmetric (sway, roll) irregular "
           "frequency, triangle h = B/2", 1.98, "ω√(B/2g)", f"{_A} l. 897: \"w2i/B/2g =1.98 (1.94)\"",
           "approximate root (A5) kh = 5π/4 gives 1.982"),
    Stated("A-F5 sway/roll irregular frequency, eq. 24", "A", "A-F5", "the same by eq. 24", 1.94, "ω√(B/2g)",
           f"{_A} l. 897: \"(1.94)\""),
    Stated("A-F6 gap resonance", "A", "A-F6", "sharp variation of the twin hull's coefficients (first standing "
           "wave in the inner span B_i, physical)", 1.52, "ω√(B/2g) (read)", f"{_A} l. 903, 915: \"At w2B/2g 1.52\"",
           "OCR abscissa 'w2B/2g' (ω²B/2g), but Fig. 5 uses ω√(B/2g); the hull and gap are not given, so the "
           "position depends on the assumed geometry"),
    Stated("A-F7 irregular frequency", "A", "A-F7", "first irregular frequency of the four circles (ordinary "
           "method fails)", 1.87, "ω²a/g", f"{_A} l. 921: \"failure occurs in the ordinary method at frequency "
           "w2a/g 1.87\"", "draft not stated: half-immersed assumed (eq. 24 with α = 1/8 then gives 1.873)"),
    # ---- paper A, §5 (hybrid 3D-strip), Figs. 9 and 12
    Stated("A-F9 3D panels", "A", "A-F9", "panels of the conventional 3D solution, submerged pontoon", 88, "panels",
           f"{_A} l. 1071: \"an 88 panel discretisation\"; l. 1593 \"3D, 88 PANELS TOTAL\"",
           "a mesh choice, not a result; the 88-panel mesh cannot be rebuilt from the text"),
    Stated("A-F9 hybrid end panels", "A", "A-F9", "panels in the bow and stern regions of the hybrid", 16, "panels",
           f"{_A} l. 1071: \"a 16 panel discretisation in the bow and stern regions\"", "a mesh choice"),
    Stated("A-F12 3D panels, L/B = 3", "A", "A-F12", "3D panels, 120 x 40 x 20 m box", 136, "panels",
           f"{_A} l. 1621: \"3D, 136 PAIELS TOTAL\"", "a mesh choice; figure text"),
    Stated("A-F12 3D panels, L/B = 2", "A", "A-F12", "3D panels, 80 x 40 x 20 m box", 80, "panels",
           f"{_A} l. 1621: \"3D, BO PANELS TOTAL\"", "a mesh choice; OCR 'BO' read 80 (88 possible)"),
    Stated("A-F12 3D panels, L/B = 1", "A", "A-F12", "3D panels, 40 x 40 x 20 m box", 48, "panels",
           "CASES.md A-F12 (not found in this OCR text)", "a mesh choice; the number is not in the OCR file"),
    Stated("A §5.2 order at low frequency", "A", "A §5.2", "polynomial degree N giving satisfactory coefficients "
           "in the low-frequency range", 2, "N", f"{_A} l. 1061: \"in the low frequency range satisfactory "
           "hydrodynamic coefficient data were derived ... when N=2\"", "'low frequency' is not quantified"),
    Stated("A §5.2 order at higher frequency", "A", "A §5.2", "polynomial degree N adequate at higher "
           "frequencies", 3, "N", f"{_A} l. 1061: \"and at higher frequencies N=3 may be adequate\""),
    # ---- paper C, Table 1 (calculation column), Table 3, the text on Fig. 12
    Stated("C-T1 displacement", "C", "C-T1", "displacement at operating draught, calculation", 25320.0, "m³",
           f"{_C} l. 599: \"displacement 25307 m3 25320\"", "second column = calculation (25 307 = model test)"),
    Stated("C-T1 metacentric height", "C", "C-T1", "metacentric height at operating draught, calculation", 2.76,
           "m", f"{_C} l. 579: \"metacentric height 2.1 m 2.76\"", "transverse or longitudinal not said"),
    Stated("C-T3 displacement", "C", "C-T3", "displacement at transit draught", 17200.0, "m³",
           f"{_C} l. 929: \"Lisplacement 17200 m3\""),
    Stated("C-T3 waterplane area", "C", "C-T3", "waterplane area at transit draught", 2384.0, "m²",
           f"{_C} l. 931: \"laterplane area 238 n2\"",
           "OCR '238': a digit dropped; 2384 is CASES.md's reading (V/T = 2389 m²)"),
    Stated("C-T3 transverse GM", "C", "C-T3", "transverse metacentric height at transit draught", 8.7, "m",
           f"{_C} l. 935: \"8.7 n\"", "inconsistent with the pontoon waterplane (≈ 74 m): probably digits lost "
                                     "(78.7?)"),
    Stated("C-T3 longitudinal GM", "C", "C-T3", "longitudinal metacentric height at transit draught", 186.9, "m",
           f"{_C} l. 937: \"longitudinal metacentric height 186.9 n\"", "inconsistent with the pontoon waterplane "
                                                                       "(≈ 45 m): probably a corrupted '46.9'"),
    Stated("C-F12 sway peak", "C", "C-F12", "λ/L of the transit sway RAO peak, beam seas ('corresponding to the "
           "distance between the pontoons')", 0.64, "λ/L", f"{_C} l. 893: \"(AIL = O.61s)\"",
           "OCR 'O.61s' = 0.64 (digit 4 rendered '1s', CASES.md §0.2)"),
    # ---- paper D, §3 text and the figure legends
    Stated("D §3 restricted-depth damping exponent", "D", "D §3 (Figs. 3-4)", "n of the 2D damping b ∝ ωⁿ as "
           "ω -> 0 in restricted depth", 2, "n", f"{_D} l. 403: \"in restricted water depth this quantity varies "
           "ultimately as tle second power of the frequency ( w2 )\"",
           "the paragraph is about heave ('Special attention ... heave', l. 395); the mode is not named in the "
           "sentence itself"),
    Stated("D §3 deep-water damping exponent", "D", "D §3 (Figs. 3-4)", "n of the 2D damping b ∝ ωⁿ as "
           "ω -> 0 in infinite depth", 1, "n", f"{_D} l. 403: \"In infinite water depth the damping coefficient "
           "varies ultimately as the frequency\"", "a word is probably missing ('linearly')"),
    Stated("D-F5 KG", "D", "D-F5", "centre of gravity above keel, 120 x 40 x 5 m barge", 6.20, "m",
           f"{_D} l. 715-717: \"KG = 6.20m\""),
    Stated("D-F5 i_x", "D", "D-F5", "roll radius of gyration", 15.2, "m", f"{_D} l. 723: \"Radii of gyration = "
                                                                            "15.2 m\"", "about G assumed"),
    Stated("D-F5 i_y", "D", "D-F5", "pitch radius of gyration", 36.6, "m", f"{_D} l. 723: \"iy = 36.6 m\"",
           "about G assumed"),
    Stated("D-F5 i_z", "D", "D-F5", "yaw radius of gyration", 39.1, "m", f"{_D} l. 723: \"= 39.1 n\"",
           "about G assumed"),
    Stated("D-F12 KG", "D", "D-F12", "centre of gravity above keel, 120 x 40 x 5 m barge (Figs. 12-15)", 5.0,
           "m", f"{_D} l. 1747: \"KG = 5m\""),
    Stated("D-F12 i_x", "D", "D-F12", "roll radius of gyration", 15.0, "m", f"{_D} l. 1757: \"ix iy iz 15.0\"",
           "about G assumed"),
    Stated("D-F12 i_y", "D", "D-F12", "pitch radius of gyration", 42.0, "m", f"{_D} l. 1757: \"42.0 ci\"",
           "about G assumed"),
    Stated("D-F12 i_z", "D", "D-F12", "yaw radius of gyration", 44.3, "m", f"{_D} l. 1757: \"44.3 ci\"",
           "about G assumed"),
    Stated("D-F16 KG", "D", "D-F16", "centre of gravity above keel, 120 x 40 x 2 m barge", 2.0, "m",
           f"{_D} l. 1795: \"KG = 2m\"", "draft '2m' (a/h = 10); D-T1 suggests 2.5 m is possible"),
    Stated("D-F16 i_x", "D", "D-F16", "roll radius of gyration, 2 m draft barge", 15.0, "m",
           f"{_D} l. 1809: \"Radii of gyration iX 15.0 in\"", "about G assumed"),
    Stated("D-F16 i_y", "D", "D-F16", "pitch radius of gyration, 2 m draft barge", 42.0, "m",
           f"{_D} l. 1811: \"42.0 in\"", "about G assumed"),
    Stated("D-F16 i_z", "D", "D-F16", "yaw radius of gyration, 2 m draft barge", 44.3, "m",
           f"{_D} l. 1815: \"44.3 in\"", "about G assumed"),
    Stated("D-F7 KG", "D", "D-F7", "centre of gravity above keel, 60 x 40 x 5.4 m barge (Figs. 7-8)", 5.40, "m",
           f"{_D} l. 803-805: \"KG =\" ... \"5.40m\""),
    Stated("D-F7 i_x", "D", "D-F7", "roll radius of gyration", 14.40, "m", f"{_D} l. 803: \"= 14.40 In\"",
           "about G assumed"),
    Stated("D-F7 i_y", "D", "D-F7", "pitch radius of gyration", 17.64, "m", f"{_D} l. 803: \"iy 17.64 n\"",
           "about G assumed"),
    Stated("D-F7 i_z", "D", "D-F7", "yaw radius of gyration", 21.34, "m", f"{_D} l. 803: \"21.34 in\"",
           "about G assumed"),
)


def _check_table(entries):
    keys = [e.key for e in entries]
    if len(set(keys)) != len(keys):
        raise ValueError(f"duplicate keys in the stated numbers: {sorted({k for k in keys if keys.count(k) > 1})}")
    for e in entries:
        if not isinstance(e.value, Real) or not np.isfinite(e.value) or e.value == 0:
            raise ValueError(f"stated value of {e.key!r} must be a finite non-zero number, got {e.value!r}")


_check_table(STATED)


def stated(*refs, paper=None):
    """The entries of :data:`STATED` of the given figure/table/section ids (all if none), optionally of one paper.

    Parameters
    ----------
    *refs : str
        E.g. "A-F5", "C-T1"; an id matching no entry is a ValueError.
    paper : str, optional
        "A", "C" or "D".

    Returns
    -------
    tuple of Stated
    """
    known = {e.ref for e in STATED}
    bad = [r for r in refs if r not in known]
    if bad:
        raise ValueError(f"unknown refs {bad}; known: {sorted(known)}")
    return tuple(e for e in STATED if (not refs or e.ref in refs) and (paper is None or e.paper == paper))


def _ours_value(key, v):
    if v is None:
        return np.nan
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (Real, np.number)):
        raise ValueError(f"ours[{key!r}] must be a number or None (not computed), got {v!r}")
    v = float(v)
    if not np.isfinite(v):
        raise ValueError(f"ours[{key!r}] = {v}: pass None for a value not computed, not NaN or inf")
    return v


def compare_stated(stated, ours, *, threshold=THRESHOLD):
    """Paper / ours / difference table of stated numbers.

    Parameters
    ----------
    stated : sequence of Stated
        E.g. ``stated("A-F5")``.
    ours : mapping
        ``{key: value}`` with value a number, ``None`` (not computed) or a mapping
        ``{label: number or None}`` (one row per label, e.g. per method).  A key of
        ``stated`` missing from ``ours`` gives a "not computed" row; a key of
        ``ours`` not in ``stated`` is a ValueError (a typo would otherwise drop a row).
    threshold : float, default 0.05
        Relative difference above which ``flag`` is "> 5 %" (fraction, > 0).

    Returns
    -------
    pandas.DataFrame
        One row per (key, label) in the order of ``stated``: ``ref``, ``quantity``
        (key plus label), ``unit``, ``paper``, ``ours``, ``difference_%`` =
        100 (ours - paper) / |paper| (NaN if not computed), ``flag`` ("" within
        the threshold, "> 5 %" above, "not computed"), ``note``, ``where``.
    """
    stated = tuple(stated)
    _check_table(stated)
    if not (np.isfinite(threshold) and threshold > 0):
        raise ValueError(f"threshold must be a positive fraction, got {threshold!r}")
    extra = set(ours) - {e.key for e in stated}
    if extra:
        raise ValueError(f"ours has keys that are not stated numbers: {sorted(extra)}")
    rows = []
    pct = f"> {100 * threshold:g} %"
    for e in stated:
        v = ours.get(e.key)
        items = v.items() if isinstance(v, dict) else [("", v)]
        for label, x in items:
            x = _ours_value(e.key, x)
            diff = 100.0 * (x - e.value) / abs(e.value)
            flag = "not computed" if np.isnan(x) else (pct if abs(diff) > 100.0 * threshold else "")
            rows.append({"ref": e.ref, "quantity": e.key + (f" ({label})" if label else ""), "unit": e.unit,
                         "paper": float(e.value), "ours": x, "difference_%": diff, "flag": flag, "note": e.note,
                         "where": e.where})
    return pd.DataFrame(rows, columns=["ref", "quantity", "unit", "paper", "ours", "difference_%", "flag", "note",
                                       "where"])


def compact(table, digits=3):
    """Deterministic text of a :func:`compare_stated` table (for the notebooks' NBVAL_CHECK_OUTPUT cells): the
    paper's value as stated, ours to ``digits`` significant figures (positional, 25276 -> 25300), the difference in
    whole per cent."""
    lines = []
    for r in table.to_dict("records"):
        missing = np.isnan(r["ours"])
        ours = "not computed" if missing else np.format_float_positional(r["ours"], precision=digits, unique=False,
                                                                          fractional=False, trim="-")
        diff = "" if missing else f"  {int(np.round(r['difference_%'])):+d} %"   # int: no "-0 %" from round-off
        flag = f"  {r['flag']}" if r["flag"] and not missing else ""
        lines.append(f"{r['quantity']}: paper {r['paper']:g}, ours {ours}{diff}{flag}")
    return "\n".join(lines)
