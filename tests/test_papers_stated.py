"""compare_stated: the difference arithmetic, the 5 % flag, missing values and bad input (fast, no solves)."""

import numpy as np
import pytest

from seaload.papers.stated import STATED, Stated, compact, compare_stated, stated

_S = (Stated("x", "A", "A-F0", "q", 2.0, "m", "nowhere"), Stated("y", "A", "A-F0", "r", -4.0, "1", "nowhere", "amb"))


def test_difference_is_relative_to_the_paper_value():
    t = compare_stated(_S, {"x": 2.2, "y": -3.0})
    # (2.2 - 2) / 2 = +10 %; (-3 - (-4)) / |-4| = +25 %: the sign says ours is larger, also for a negative value
    assert t["difference_%"].tolist() == pytest.approx([10.0, 25.0], rel=1e-12)
    assert t.paper.tolist() == [2.0, -4.0] and t.note.tolist() == ["", "amb"]


def test_flag_threshold_is_strict_and_symmetric():
    t = compare_stated(_S, {"x": 2.09, "y": -4.0 * 0.94})   # +4.5 %, +6 %
    assert t.flag.tolist() == ["", "> 5 %"]
    t = compare_stated(_S, {"x": 1.8, "y": -4.1})           # -10 %, -2.5 %
    assert t.flag.tolist() == ["> 5 %", ""]
    # exactly at the threshold (binary-exact: 2.5 / 2 - 1 = 0.25) is not flagged, just above it is
    assert compare_stated(_S, {"x": 2.5}, threshold=0.25).flag.iloc[0] == ""
    assert compare_stated(_S, {"x": 1.5}, threshold=0.25).flag.iloc[0] == ""
    assert compare_stated(_S, {"x": 2.5 + 1e-12}, threshold=0.25).flag.iloc[0] == "> 25 %"
    assert compare_stated(_S, {"x": 2.09}, threshold=0.01).flag.iloc[0] == "> 1 %"


def test_missing_values_are_reported_not_computed():
    t = compare_stated(_S, {"x": None})
    assert t.flag.tolist() == ["not computed", "not computed"]
    assert np.isnan(t.ours).all() and np.isnan(t["difference_%"]).all()
    assert compact(t).splitlines() == ["x: paper 2, ours not computed", "y: paper -4, ours not computed"]


def test_one_row_per_label():
    t = compare_stated(_S, {"x": {"3d": 2.0, "strip": 3.0, "other": None}})
    assert t.quantity.tolist() == ["x (3d)", "x (strip)", "x (other)", "y"]
    assert t["difference_%"].tolist()[:2] == [0.0, 50.0]
    assert t.flag.tolist() == ["", "> 5 %", "not computed", "not computed"]


def test_compact_is_rounded():
    t = compare_stated(_S, {"x": 2.123456, "y": -4.4})
    assert compact(t) == "x: paper 2, ours 2.12  +6 %  > 5 %\ny: paper -4, ours -4.4  -10 %  > 5 %"
    big = (Stated("v", "C", "C-T0", "volume", 25320.0, "m3", "nowhere"),)
    # three significant figures without an exponent; the paper's value as printed
    assert compact(compare_stated(big, {"v": 25276.2})) == "v: paper 25320, ours 25300  +0 %"
    # a round-off below the paper value prints as +0 %, as one above it (deterministic across machines)
    assert compact(compare_stated(big, {"v": 25320.0 * (1 - 1e-15)})) == compact(compare_stated(big, {"v": 25320.0}))


@pytest.mark.parametrize("bad", [{"x": np.nan}, {"x": np.inf}, {"x": "1.0"}, {"x": True}, {"z": 1.0}])
def test_bad_ours_raises(bad):
    with pytest.raises(ValueError):
        compare_stated(_S, bad)


def test_bad_stated_raises():
    with pytest.raises(ValueError, match="non-zero"):
        compare_stated((Stated("z", "A", "A-F0", "q", 0.0, "m", "w"),), {})
    with pytest.raises(ValueError, match="duplicate"):
        compare_stated(_S + _S[:1], {})
    with pytest.raises(ValueError, match="threshold"):
        compare_stated(_S, {}, threshold=0.0)
    with pytest.raises(ValueError, match="unknown refs"):
        stated("A-F99")


def test_catalogue_entries_are_cited():
    # every stated number carries its OCR location (the data's point), and the selections partition it
    assert all(e.where and e.paper in "ACD" for e in STATED)
    assert sum(len(stated(paper=p)) for p in "ACD") == len(STATED)
    assert {e.key for e in stated("A-F5")} >= {"A-F5 heave irregular frequency, appendix"}
