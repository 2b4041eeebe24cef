"""Writing figures as PNG and SVG, byte-identical for the same input: no date or software
version in the metadata, SVG element ids from a fixed salt, files written atomically."""

from __future__ import annotations

import io
from pathlib import Path

FORMATS = ("png", "svg")


def save(fig, stem: Path, formats=FORMATS, dpi: int = 150) -> list[Path]:
    """Write ``fig`` to ``stem.png`` / ``stem.svg``; returns the paths written."""
    import matplotlib

    from specc.atomic import write_atomic

    out = []
    for fmt in formats:
        buf = io.BytesIO()
        meta = {"Software": None} if fmt == "png" else {"Date": None, "Creator": None}
        with matplotlib.rc_context({"svg.hashsalt": "specc", "svg.fonttype": "path"}):
            fig.savefig(buf, format=fmt, dpi=dpi, metadata=meta)
        path = Path(f"{stem}.{fmt}")
        write_atomic(path, buf.getvalue())
        out.append(path)
    return out
