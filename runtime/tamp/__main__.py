"""``python -m runtime.tamp``: see :mod:`runtime.tamp.cli`."""

from runtime.tamp.cli import main

raise SystemExit(main())
