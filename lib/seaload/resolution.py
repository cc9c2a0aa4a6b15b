"""The workbook's one warning class for discretisations that do not resolve the problem (2D and 3D).

Kept in a module of its own, without numerical dependencies, so that the 2D
panel method (:mod:`seaload.sections`) and the Capytaine layer
(:mod:`seaload.bem3d`) raise the same class without importing each other:
``warnings.simplefilter("error", ResolutionWarning)`` turns every resolution
warning of the workbook into an error.
"""

__all__ = ["ResolutionWarning"]


class ResolutionWarning(UserWarning):
    """A mesh that does not resolve the problem.

    3D (:mod:`seaload.bem3d`): frequencies beyond it (wavelength < 5 panel
    edges), panels larger than the under-keel clearance, or an
    irregular-frequency lid closer to the hull bottom than its panels are
    wide.  2D (:mod:`seaload.sections`): an explicit panelling coarser than
    the automatic panelling's criteria allow at about 5 % of a coefficient
    curve's peak (:func:`seaload.sections.geometry.check_panelling`).
    """
