"""The ``specc`` command line (``specc.cli.app``: the entry point; one module per verb)."""

from specc.cli.app import VERBS, build_parser, main

__all__ = ["VERBS", "build_parser", "main"]
