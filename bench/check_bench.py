"""Benchmark: `specc check` on a generated 5,000-line spec, as a user runs it (fresh process,
interpreter start-up included). Goal (issue 3): under 2 s.

Prints wall and CPU seconds (best of N) and, as the same-run baseline, the cost of starting the
interpreter and importing specc's CLI alone, so the ratio shows what checking itself costs.

    python bench/check_bench.py [--lines 5000] [--runs 3]
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "specc" / "lang"))
from gen import big_spec  # noqa: E402


def _run(argv) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    r = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        raise SystemExit(f"failed: {' '.join(argv)}\n{r.stdout}{r.stderr}")
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return wall, cpu


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lines", type=int, default=5000)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "big.spec"
        p.write_text(big_spec(a.lines))
        base = [_run([sys.executable, "-c", "import specc.cli, specc.lang"]) for _ in range(a.runs)]
        check = [_run([sys.executable, "-m", "specc", "check", str(p)]) for _ in range(a.runs)]
    bw, bc = min(x[0] for x in base), min(x[1] for x in base)
    cw, cc = min(x[0] for x in check), min(x[1] for x in check)
    print(f"specc check, {a.lines} lines: wall {cw:.2f} s, CPU {cc:.2f} s (goal < 2 s)")
    print(
        f"baseline (start-up + imports): wall {bw:.2f} s, CPU {bc:.2f} s; "
        f"check/baseline CPU ratio {cc / bc:.1f}x"
    )
    print(f"load average {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
