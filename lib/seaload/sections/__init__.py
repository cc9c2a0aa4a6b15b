"""2D section hydrodynamics: geometry, panel method, eigenfunction matching, irregular frequencies.

``solve_section`` is the entry point; the other names are the building blocks
strip theory and the paper notebooks use.
"""

from .geometry import (
    DEFAULT_TOLERANCE,
    Hull,
    Section,
    circle,
    from_contour,
    from_offsets,
    multi_hull,
    rectangle,
    semicircle,
    submerged_circle,
    submerged_rectangle,
    triangle,
    auto_panel_size,
    check_panelling,
)
from .irregular import equivalent_rectangle_estimate, interior_eigenfrequencies, irregular_frequencies as _irregular_frequencies
from .solve import BEAM_SEAS, DOFS_2D, IrregularFrequencyWarning, ResolutionWarning, rectangle_dimensions, solve_section
from .split import SPLITS, diffraction_split


def irregular_frequencies(section, n=3, g=9.81, **kwargs):
    """First ``n`` irregular frequencies (rad/s, sorted) of each surface-piercing hull of ``section``, merged.

    Accepts a :class:`Section` (or a list of raw hull contours); see
    :func:`seaload.sections.irregular.irregular_frequencies` for the returned
    record (``omega``, ``nu``, ``hull_index``, ``parity``, ``complete_below``).
    """
    hulls = section.contours() if isinstance(section, Section) else section
    return _irregular_frequencies(hulls, n=n, g=g, **kwargs)
