"""The 2D panelling check (issue 14, item 2): explicit panellings too coarse for the geometry, the keel clearance or
the shortest wavelength warn (ResolutionWarning, shared with bem3d), touching hulls are refused, the automatic
panelling never warns, and a panelling that warns is measurably worse than the default that does not.

Every coarse case below violates exactly one criterion (the others are met), so each test shows that criterion
alone fires; the thresholds are ``geometry.WARN_PANELS_PER_*`` and the errors they stand for were measured against
matched eigenfunctions and Ursell's multipoles (``geometry.PANELLING_ERRORS``).
"""

import warnings

import numpy as np
import pytest

from seaload import sections
from seaload.bem3d import ResolutionWarning as ResolutionWarning3D
from seaload.resolution import ResolutionWarning
from seaload.sections import bem, geometry
from seaload.sections.split import diffraction_split
from seaload.strip import prismatic, strip_theory
from tests.test_sections_defaults import _worst_error

G = 9.81
#: omega at which a wavelength is 0.1 m in deep water (below 2.5 panels of the 0.0625 m panels of 64 on a 2 x 1 m box)
OMEGA_SHORT = float(np.sqrt(2 * np.pi * G / 0.1))

# (criterion, section, omega, water_depth, phrase of the message): each violates one criterion only
COARSE = [
    ("gap", sections.rectangle(2.0, 1.0, n_panels=64), 1.0, 1.01, "keel clearance"),  # 0.0625 m panels, 0.01 m
    ("gap", sections.multi_hull(sections.rectangle(1.0, 1.0, n_panels=40), [-0.51, 0.51]), 1.0, np.inf,
     "gap between hulls 0 and 1"),  # 0.075 m panels across a 0.02 m gap
    ("gap", sections.submerged_rectangle(2.0, 1.0, 0.01, n_panels=40), 1.0, np.inf, "top depth of submerged hull 0"),
    ("hull", sections.semicircle(1.0, n_panels=16), 1.0, np.inf, "largest wetted contour"),  # 16 < 25.6 panels
    ("feature", sections.rectangle(100.0, 1.0, panel_size=1.0), 0.5, np.inf, "smaller wetted dimension"),  # 1 < 1.2
    ("wavelength", sections.rectangle(2.0, 1.0, n_panels=64), OMEGA_SHORT, np.inf, "shortest wavelength"),
]


def _fired(call):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        call()
    return [w for w in caught if issubclass(w.category, ResolutionWarning)]


@pytest.mark.parametrize("criterion, section, omega, depth, phrase", COARSE, ids=[c[0] + ":" + c[4] for c in COARSE])
def test_each_criterion_warns_alone_for_a_coarse_panelling(criterion, section, omega, depth, phrase):
    fired = _fired(lambda: sections.solve_section(section, [omega], water_depth=depth))
    assert len(fired) == 1, [str(w.message) for w in fired]
    message = str(fired[0].message)
    assert f"{criterion} criterion" in message and phrase in message
    # the message gives the measured error level, the panel size found and the automatic one
    assert geometry.PANELLING_ERRORS[criterion] in message and "panels of" in message and "automatic panelling" in message
    assert fired[0].filename == __file__  # points at the caller's line, not into the library


@pytest.mark.parametrize("criterion, section, omega, depth, phrase", COARSE, ids=[c[0] + ":" + c[4] for c in COARSE])
def test_the_automatic_panelling_of_the_same_cases_does_not_warn(criterion, section, omega, depth, phrase):
    # the automatic contours of the same geometry, depth and omega meet every criterion (solve_section does not even
    # check them; its default path is shown not to warn in test_a_panelling_that_warns_is_measurably_worse...)
    auto = sections.semicircle(1.0) if criterion == "hull" else section.with_resolution()
    assert auto.auto_panelled
    assert geometry.check_panelling(auto.contours(omega, depth), omega, depth) == []


def test_a_circle_built_with_n_panels_keeps_its_polygon_and_is_checked():
    kept = sections.semicircle(1.0, n_panels=16).with_resolution()  # automatic, but one panel per polygon edge
    assert kept.automatic and not kept.auto_panelled
    with pytest.warns(ResolutionWarning, match="hull criterion"):
        sections.solve_section(kept, [1.0])


def test_threshold_sits_where_documented():
    """Semicircle: 26 panels (>= 25.6) pass, 24 warn; the wavelength criterion switches at 2.5 panels per wavelength."""
    for n, expected in ((26, 0), (24, 1)):
        contours = sections.semicircle(1.0, n_panels=n - 1 if n == 26 else n).contours()  # (25 gives 26 panels)
        assert len(contours[0]) - 1 == n
        assert len(_fired(lambda: bem.radiation_and_diffraction(contours, 1.0))) == expected, n
    box = sections.rectangle(2.0, 1.0, n_panels=64)  # 0.0625 m panels
    w_limit = np.sqrt(2 * np.pi * G / (geometry.WARN_PANELS_PER_WAVELENGTH * 0.0625))  # wavelength = 2.5 panels
    assert geometry.check_panelling(box.contours(), 0.999 * w_limit) == []
    with pytest.warns(ResolutionWarning, match="wavelength criterion"):
        assert [c.name for c in geometry.check_panelling(box.contours(), 1.001 * w_limit)] == ["wavelength"]


def test_every_public_2d_entry_point_warns():
    coarse = sections.rectangle(2.0, 1.0, n_panels=16)  # 16 < 25.6 panels: the hull criterion
    contours = coarse.contours()
    ps = bem.PanelSection(contours)
    twin = sections.multi_hull(coarse, [-3.0, 3.0])
    calls = {
        "radiation_and_diffraction": lambda: bem.radiation_and_diffraction(contours, 1.0),
        "solve": lambda: bem.solve(ps, 1.0, np.ones(ps.n_body)),
        "infinite_frequency_added_mass": lambda: bem.infinite_frequency_added_mass(contours),
        "diffraction_split": lambda: diffraction_split(twin, 1.0),
        "strip_theory": lambda: strip_theory(prismatic(coarse, 10.0, 2), [1.0], [np.pi / 2]),
    }
    for name, call in calls.items():
        fired = _fired(call)
        assert len(fired) == 1 and "hull criterion" in str(fired[0].message), name
        if name != "strip_theory":  # strip_theory -> sectional_coefficients: the warning points at strip_theory
            assert fired[0].filename == __file__, name


def test_one_warning_class_for_2d_and_3d():
    assert ResolutionWarning is ResolutionWarning3D is sections.ResolutionWarning


def test_touching_hulls_and_a_keel_on_the_sea_bed_are_errors():
    corner = np.array([[1.0, 0.0], [1.0, -1.0], [0.0, -1.0], [0.0, 0.0]])
    below = np.array([[0.0, -1.0], [0.0, -2.0], [-1.0, -2.0], [-1.0, -1.0], [0.0, -1.0]])  # touches corner's keel
    with pytest.raises(ValueError, match="hulls 0 and 1 touch"):
        bem.radiation_and_diffraction([corner, below], 1.0)  # was solved before (gap 0 between the two)
    # already refused before this check (kept so): keel on the sea bed, in both entry points
    with pytest.raises(ValueError, match="not deeper than the section's draft"):
        sections.solve_section(sections.rectangle(2.0, 1.0, n_panels=64), [1.0], water_depth=1.0)
    with pytest.raises(ValueError, match="sea bed"):
        bem.radiation_and_diffraction(sections.rectangle(2.0, 1.0, n_panels=64).contours(), 1.0, water_depth=1.0)


def test_a_panelling_that_warns_is_measurably_worse_than_the_default():
    """2 x 1 m rectangle 0.05 m above the sea bed (d/h = 1.05) against matched eigenfunctions, 3 frequencies.

    26 panels (0.15 m: 0.33 panels per keel clearance, below the 0.4 of the gap criterion, every other criterion met)
    warn and are measured 5.1 % of the peak off (sway-roll added mass); the default (160 panels of 0.025 m, no
    warning) 0.52 %.  Bounds: the warned case worse than 3 % and five times the default, the default within the
    1 % of the defaults' tests.  The reference's own error is 4e-4 of the peaks (100 vs 300 modes).
    """
    omega = np.sqrt(np.array([0.5, 1.5, 3.0]) * G / 2.0)
    depth = 1.05
    ref = sections.solve_section(sections.rectangle(2.0, 1.0), omega, water_depth=depth, method="eigenfunction",
                                 n_modes=100)
    with pytest.warns(ResolutionWarning, match="gap criterion"):
        coarse = sections.solve_section(sections.rectangle(2.0, 1.0, n_panels=26), omega, water_depth=depth)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ResolutionWarning)
        default = sections.solve_section(sections.rectangle(2.0, 1.0), omega, water_depth=depth)
    err_coarse, err_default = _worst_error(coarse, ref)[0], _worst_error(default, ref)[0]
    assert err_default < 0.01, err_default
    assert err_coarse > 0.03 and err_coarse > 5 * err_default, (err_coarse, err_default)
