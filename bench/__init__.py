"""Benchmarks of specc, kept out of the compiler's production paths.

- ``harness``: the machinery of ``specc bench`` (cases, the shared suite, timed runs, table).
- ``baseline``: the plain GR(1) loop the engine is measured against.
- ``shared``: where the shared benchmark folder (``../shared/bench``) is.
- Scripts, run as ``python bench/<name>.py``: ``nav_bench`` (navigation encodings and orders),
  ``action_bench``, ``check_bench``, ``c_lookup_bench``, ``psp_bench``.
- ``NOTES.md``: what was measured, and what was measured and not kept.
"""
