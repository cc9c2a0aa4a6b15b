"""Shallow-draft (flat-plate) theories of Wu & Price (1986), paper A §3.

* :func:`shallow_draft_3d` -- 3D theory (eqs. 13-19): radiation and
  diffraction on the flat plate S_0 (z = 0), Froude-Krylov forces on the true
  wall-sided wetted surface;
* :func:`shallow_draft_2d` -- 2D flat-strip sectional coefficients (eqs. 20-22);
* :func:`shallow_draft_strip` -- their strip integration to a 6-dof dataset;
* :func:`shallow_draft_rao` -- the decoupled motion equations (18)-(19);
* plan forms: :func:`plan_rectangle`, :func:`plan_triangle`, :func:`twin_pontoons`, :func:`polygon`.
"""

from .plan import PlanForm, Polygon, plan_rectangle, plan_triangle, polygon, twin_pontoons
from .froude_krylov import prism_froude_krylov
from .plate3d import shallow_draft_3d, shallow_draft_rao, plate_influence
from .strip2d import shallow_draft_2d, shallow_draft_strip

__all__ = [
    "PlanForm", "Polygon", "polygon", "plan_rectangle", "plan_triangle", "twin_pontoons",
    "prism_froude_krylov", "shallow_draft_3d", "shallow_draft_rao", "plate_influence",
    "shallow_draft_2d", "shallow_draft_strip",
]
