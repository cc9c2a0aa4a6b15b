"""Paper D: Kokkinowrachos & Bardis (1983), rectangular barges in restricted depth (see :mod:`seaload.papers`)."""
