"""Paper A: Wu & Price (1986), irregular frequencies, shallow-draft barges, hybrid 3D-strip (see :mod:`seaload.papers`)."""
