"""Rigid-body motions: the mass of a body and its equations of motion (RAOs) from any method's hydrodynamic dataset.

* :mod:`~seaload.motions.rigid_body` -- :class:`MassModel` (mass, centre of gravity, radii of gyration), the
  inertia and hydrostatic matrices, :func:`rao` (the 6-dof equation of motion), reference-point transfers,
  damping and natural frequencies;
* :mod:`~seaload.motions.mass_distribution` -- :class:`MassDistribution`: the mass as point and segment masses
  along the body, whose part on one side of a cut the sectional loads need (:mod:`seaload.loads`); its
  :meth:`~MassDistribution.mass_model` is the body's :class:`MassModel`;
* :mod:`~seaload.motions.faces` -- exact integrals over plane polygonal panel faces (the inertia of shells) and
  the cross-product matrix ``skew``.
"""

from .mass_distribution import MassDistribution, PointMass, SegmentMass, inertia_matrix_6x6
from .rigid_body import (MassModel, critical_damping_fraction, hydrostatic_stiffness, inertia_matrix,
                         linearised_quadratic_damping, natural_frequency, rao, transfer_reference_point,
                         translation_matrix)

__all__ = ["MassModel", "inertia_matrix", "hydrostatic_stiffness", "rao", "translation_matrix",
           "transfer_reference_point", "critical_damping_fraction", "linearised_quadratic_damping",
           "natural_frequency", "MassDistribution", "PointMass", "SegmentMass", "inertia_matrix_6x6"]
