"""``python -m specc``: the command line, left without the interpreter's teardown.

Why: after a large game the teardown (freeing the BDD manager, the relations and an IR of tens
of thousands of nodes) was 0.3 of 3.3 CPU s of ``specc synth`` (navgen 10x12, two obstacles).
Every artifact is written and closed (atomically) before ``main`` returns and specc registers
no exit handlers, so after flushing the standard streams nothing is lost by leaving directly.
"""

import os
import sys

from specc.cli import main

code = main()
for stream in (sys.stdout, sys.stderr):
    try:
        stream.flush()
    except (OSError, ValueError):  # a closed pipe or stream: nothing left to deliver
        pass
os._exit(code)
