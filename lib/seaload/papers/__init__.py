"""The four papers of the workbook: the top layer, above the physics subpackages (see ARCHITECTURE.md).

One subpackage per paper, named like the notebooks' prefixes; each module holds a paper's tables (``PAPER_*``:
what the paper states and what the workbook assumes where it is silent) and the drivers that run the physics
subpackages on them and read the paper's figures back.  Nothing else in the library imports this package.

:mod:`seaload.papers.a`
    Wu & Price (1986): :mod:`~seaload.papers.a.irregular` (2D sections, irregular frequencies; notebook
    ``A_irregular_frequencies``), :mod:`~seaload.papers.a.shallow` (shallow-draft barges, ``A_shallow_draft_barges``),
    :mod:`~seaload.papers.a.hybrid` (hybrid 3D-strip, ``A_hybrid_3d_strip``).
:mod:`seaload.papers.b`
    Mathisen & Carlsen (1982): :mod:`~seaload.papers.b.semisub` (``B_semisub_motions_loads``).
:mod:`seaload.papers.c`
    Lindberg, Mathisen & Børresen: :mod:`~seaload.papers.c.gva4000` (``C_gva4000_opposed_motion``,
    ``C_gva4000_long_term``).
:mod:`seaload.papers.d`
    Kokkinowrachos & Bardis (1983): :mod:`~seaload.papers.d.barge` (the 3D barge, ``D_barge_*``,
    ``D_design_charts``, ``D_internal_loads_drift``), :mod:`~seaload.papers.d.rectangles` (2D rectangle,
    ``D_rectangle_sections``).
:mod:`seaload.papers.stated`
    The numbers the papers state, with where they are read from, and the paper / ours / difference tables.
"""
