"""Paper B: Mathisen & Carlsen (1982), three methods on three semi-submersibles (see :mod:`seaload.papers`)."""
