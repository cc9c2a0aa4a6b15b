"""Heading and sign conventions of papers B and C, converted once to Capytaine's.

Both papers (DnV, programme NV407) put beta = 0 at head seas.  Paper C
states its axes: u1 (surge) aft, u2 (sway) to starboard, u3 up, and the
incident potential exp{k(j u1 cos beta + j u2 sin beta + u3)} with
e^{-j omega t}, i.e. waves travelling along (cos beta, sin beta) in (u1, u2).
Paper B's OCR is ambiguous on the time factor and on the x2 side (CASES.md
B-E1, B-E8); it is read with paper C's axes (same authors and programme).
In Capytaine's axes (x forward, y to port, z up) the paper axes are rotated
by 180 deg about z, so

    wave_direction = pi + beta   (direction of propagation, rad),
    paper dof = sign * Capytaine dof, sign = -1 for surge, sway, roll, pitch and +1 for heave, yaw

(the same signs apply to the sectional loads F1..F6 = Fx..Mz).
"""

import numpy as np

from ..constants import RIGID_BODY_DOFS

__all__ = ["PAPERS", "heading_to_wave_direction", "wave_direction_to_heading", "motion_sign"]

PAPERS = ("B", "C")

#: paper axes = R_z(pi) Capytaine axes: the sign of each dof (and load component) in the paper's axes.
_SIGNS = {"Surge": -1.0, "Sway": -1.0, "Heave": 1.0, "Roll": -1.0, "Pitch": -1.0, "Yaw": 1.0}
_LOAD_DOFS = {"Fx": "Surge", "Fy": "Sway", "Fz": "Heave", "Mx": "Roll", "My": "Pitch", "Mz": "Yaw"}


def _check_paper(paper):
    if paper not in PAPERS:
        raise ValueError(f"paper must be one of {PAPERS}, got {paper!r}")


def heading_to_wave_direction(beta_deg, paper):
    """Capytaine ``wave_direction`` (rad, in [0, 2 pi)) of a paper heading beta (deg, 0 = head seas)."""
    _check_paper(paper)
    beta = np.asarray(beta_deg, float)
    if not np.all(np.isfinite(beta)):
        raise ValueError(f"heading must be finite degrees, got {beta_deg!r}")
    return np.mod(np.pi + np.radians(beta), 2 * np.pi)


def wave_direction_to_heading(wave_direction, paper):
    """Paper heading beta (deg, in [0, 360)) of a Capytaine ``wave_direction`` (rad)."""
    _check_paper(paper)
    return np.mod(np.degrees(np.asarray(wave_direction, float) - np.pi), 360.0)


def motion_sign(dof, paper):
    """+1 or -1: the paper's motion (or load) component = sign x Capytaine's.

    ``dof`` is a Capytaine dof name (Surge..Yaw) or a load component (Fx..Mz).
    """
    _check_paper(paper)
    name = _LOAD_DOFS.get(dof, dof)
    if name not in RIGID_BODY_DOFS:
        raise ValueError(f"unknown dof or load {dof!r}: expected one of {list(RIGID_BODY_DOFS)} or Fx..Mz")
    return _SIGNS[name]
