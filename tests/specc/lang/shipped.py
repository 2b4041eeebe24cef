"""The shipped specs (specs/ and examples/), for tests that run over all of them."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def shipped_specs() -> list[Path]:
    out = sorted((ROOT / "specs").rglob("*.spec")) + sorted((ROOT / "examples").rglob("*.spec"))
    return [p for p in out if p.is_file()]
