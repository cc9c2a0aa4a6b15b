"""Paper C: Lindberg, Mathisen & Børresen, the GVA 4000 by improved strip theory (see :mod:`seaload.papers`)."""
