"""SLUGS, specc and a plain dd.cudd solver side by side, as whole processes (issue 16).

Each tool runs as its own process on the same ``.slugsin`` file; its CPU time is the user+sys
time of that child (``resource.getrusage(RUSAGE_CHILDREN)`` before and after), start-up and
parsing included. The tools alternate within every repeat (the order rotates), so that the
machine's load falls on all of them alike; the table shows the median of the repeats and the
ratios of the medians. Modes, like for like:

- ``real``: ``slugs FILE`` / ``specc synth --strategy none FILE`` / ``python -m bench.baseline
  FILE`` (the plain textbook fixpoint, ``bench/baseline.py``)
- ``symbolic``: ``slugs --symbolicStrategy FILE OUT`` / ``specc synth --strategy symbolic FILE``
- ``explicit``: ``slugs --explicitStrategy --jsonOutput FILE`` (stdout to a file) /
  ``specc synth -o OUT.json FILE`` (SLUGS' JSON; a counterstrategy when unrealizable)

The plain solver runs in ``real`` mode only (it decides realizability, nothing more).

Suites (files are made in ``--workdir``; nothing is copied into the project):

- ``nav``: every ``specs/nav_*.spec`` exported with ``specc export --format slugsin``;
- ``gen``: ``bench/navgen.py`` games (``--gen 10x12:2,8x8:1b``: rows x cols, obstacles, ``b`` for
  the belief-collision variant);
- ``shared``: the ``.slugsin`` files of ``../shared/bench`` (read in place, skipped if absent).

    python bench/side_by_side.py --suite nav --modes real,symbolic --repeat 3
    python bench/side_by_side.py --suite shared --min-slugs 5 --modes real,symbolic,explicit
    python bench/side_by_side.py --gen 10x12:1,10x12:1b some.slugsin
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

from bench import navgen
from bench.harness import SHARED_FILES
from bench.shared import expected, shared_bench_dir

ROOT = Path(__file__).resolve().parents[1]
SLUGS = os.environ.get("SLUGS_BIN", str(Path.home() / ".cache/specc-slugs/src/slugs"))
NAV_SPECS = ("nav_two_rooms", "nav_occlusion", "nav_two_rooms_2obs", "nav_hardware")
GEN_DEFAULT = "5x5:1,8x8:1,10x12:1,6x8:2,8x10:2,10x12:2,8x8:1b,10x12:1b,8x10:2b"


def env() -> dict:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e["SPECC_NO_PROGRESS"] = "1"
    return e


def commands(tool: str, mode: str, path: Path, out: Path) -> list[str] | None:
    py = [sys.executable]
    if tool == "slugs":
        return {
            "real": [SLUGS, str(path)],
            "symbolic": [SLUGS, "--symbolicStrategy", str(path), str(out) + ".bdd"],
            "explicit": [SLUGS, "--explicitStrategy", "--jsonOutput", str(path)],
        }[mode]
    if tool == "specc":
        return (
            py
            + {
                "real": ["-m", "specc", "synth", "--strategy", "none", str(path)],
                "symbolic": ["-m", "specc", "synth", "--strategy", "symbolic", str(path)],
                "explicit": ["-m", "specc", "synth", "-o", str(out) + ".json", str(path)],
            }[mode]
        )
    if tool == "plain":
        return py + ["-m", "bench.baseline", str(path)] if mode == "real" else None
    raise ValueError(tool)


def verdict(tool: str, stdout: str, stderr: str) -> str | None:
    if tool == "slugs":
        m = re.search(r"RESULT: Specification is (realizable|unrealizable)", stderr)
        return m.group(1) if m else None
    first = stdout.splitlines()[0] if stdout else ""
    return {"REALIZABLE": "realizable", "UNREALIZABLE": "unrealizable"}.get(first)


def run_one(cmd: list[str], stdout_file: Path | None, timeout: float) -> tuple[float, str, str]:
    """CPU seconds (user+sys of the child), stdout, stderr; a timed-out run counts as inf."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = open(stdout_file, "w") if stdout_file else subprocess.PIPE  # noqa: SIM115
    try:
        p = subprocess.run(
            cmd, stdout=out, stderr=subprocess.PIPE, text=True, timeout=timeout, env=env()
        )
        so, se = (p.stdout or ""), p.stderr
    except subprocess.TimeoutExpired:
        so, se = "", "timeout"
    finally:
        if stdout_file:
            out.close()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if se == "timeout":
        cpu = float("inf")
    return cpu, so, se


def median(xs: list[float]) -> float:
    xs = sorted(xs)
    return xs[(len(xs) - 1) // 2]


def measure(path: Path, mode: str, repeat: int, tools: list[str], timeout: float, work: Path):
    times = {t: [] for t in tools}
    verdicts = {t: set() for t in tools}
    for rep in range(repeat):
        order = tools[rep % len(tools) :] + tools[: rep % len(tools)]
        for tool in order:
            out = work / f"{path.stem}.{tool}.{mode}"
            cmd = commands(tool, mode, path, out)
            if cmd is None:
                continue
            so_file = Path(str(out) + ".json") if (tool, mode) == ("slugs", "explicit") else None
            cpu, so, se = run_one(cmd, so_file, timeout)
            if so_file:
                so = ""
            times[tool].append(cpu)
            v = verdict(tool, so, se) if not so_file else _slugs_file_verdict(se)
            verdicts[tool].add(v if cpu != float("inf") else "timeout")
    row = {"spec": path.stem, "mode": mode}
    for t in tools:
        if times[t]:
            row[t] = median(times[t])
            row[t + "_runs"] = [round(x, 3) for x in times[t]]
            row[t + "_verdict"] = "/".join(sorted(str(v) for v in verdicts[t]))
    if "specc" in row and "slugs" in row and row["slugs"]:
        row["specc/slugs"] = row["specc"] / row["slugs"]
    if "specc" in row and "plain" in row and row["plain"]:
        row["specc/plain"] = row["specc"] / row["plain"]
    return row


def _slugs_file_verdict(stderr: str) -> str | None:
    return verdict("slugs", "", stderr)


def export_nav(work: Path, names=NAV_SPECS) -> list[Path]:
    out = []
    for name in names:
        dst = work / f"{name}.slugsin"
        if not dst.exists():
            cmd = [sys.executable, "-m", "specc", "export", "--format", "slugsin"]
            text = subprocess.run(
                cmd + [str(ROOT / "specs" / f"{name}.spec")],
                check=True,
                capture_output=True,
                text=True,
                env=env(),
            ).stdout
            dst.write_text(text)
        out.append(dst)
    return out


def generate(spec: str, work: Path) -> list[Path]:
    out = []
    for item in spec.split(","):
        m = re.fullmatch(r"(\d+)x(\d+):([12])(b?)", item.strip())
        if not m:
            raise SystemExit(f"bad --gen item {item!r} (want ROWSxCOLS:OBSTACLES[b])")
        p = navgen.Params(int(m[1]), int(m[2]), int(m[3]), collide_belief=bool(m[4]))
        dst = work / f"{p.name}.slugsin"
        if not dst.exists():
            with open(dst, "w") as f:
                navgen.write(p, f)
        out.append(dst)
    return out


def shared(min_slugs: float = 0.0) -> list[Path]:
    """The shared suite's files whose SLUGS time in ``expected.json`` is at least
    ``min_slugs`` CPU seconds (the issue's ratios are asked where SLUGS needs >= 5 s)."""
    root = shared_bench_dir()
    if root is None:
        sys.stderr.write("side_by_side: ../shared/bench is absent, shared suite skipped\n")
        return []
    secs = {e["file"]: e.get("slugs_cpu_s_loaded_machine") or 0.0 for e in expected(root)}
    return [root / "specs" / f for f in SHARED_FILES if secs.get(f, 0.0) >= min_slugs]


def fmt(x, spec="{:.2f}") -> str:
    if x is None:
        return "-"
    if x == float("inf"):
        return "timeout"
    return spec.format(x)


def table(rows: list[dict]) -> str:
    head = [
        "spec",
        "mode",
        "slugs s",
        "specc s",
        "specc/slugs",
        "plain s",
        "specc/plain",
        "verdict",
    ]
    body = []
    for r in rows:
        vs = {r.get(t + "_verdict") for t in ("slugs", "specc", "plain") if r.get(t + "_verdict")}
        v = (
            vs.pop()
            if len(vs) == 1
            else "DISAGREE "
            + " ".join(
                f"{t}={r[t + '_verdict']}"
                for t in ("slugs", "specc", "plain")
                if t + "_verdict" in r
            )
        )
        body.append(
            [
                r["spec"],
                r["mode"],
                fmt(r.get("slugs")),
                fmt(r.get("specc")),
                fmt(r.get("specc/slugs"), "{:.3f}"),
                fmt(r.get("plain")),
                fmt(r.get("specc/plain"), "{:.3f}"),
                v,
            ]
        )
    widths = [max(len(x) for x in col) for col in zip(head, *body)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(head, widths))]
    lines += ["  ".join(x.ljust(w) for x, w in zip(line, widths)) for line in body]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*", type=Path)
    ap.add_argument("--suite", action="append", default=[], choices=("nav", "gen", "shared"))
    ap.add_argument("--gen", default=None, help=f"generator sizes (default {GEN_DEFAULT})")
    ap.add_argument("--nav", default=",".join(NAV_SPECS), help="specs/ stems for --suite nav")
    ap.add_argument("--modes", default="real", help="comma separated: real,symbolic,explicit")
    ap.add_argument(
        "--min-slugs",
        type=float,
        default=0.0,
        help="--suite shared: only files SLUGS needs at least this many CPU s for",
    )
    ap.add_argument("--tools", default="slugs,specc,plain")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=1800.0, help="per process, seconds")
    ap.add_argument("--workdir", type=Path, default=Path("/tmp/specc-side-by-side"))
    ap.add_argument("--json", type=Path, help="append one JSON line per row to this file")
    a = ap.parse_args(argv)
    a.workdir.mkdir(parents=True, exist_ok=True)
    files = list(a.files)
    if "nav" in a.suite:
        files += export_nav(a.workdir, a.nav.split(","))
    if "gen" in a.suite or a.gen:
        files += generate(a.gen or GEN_DEFAULT, a.workdir)
    if "shared" in a.suite:
        files += shared(a.min_slugs)
    tools = a.tools.split(",")
    rows = []
    t0 = time.time()
    for f in files:
        for mode in a.modes.split(","):
            row = measure(f, mode, a.repeat, tools, a.timeout, a.workdir)
            rows.append(row)
            sys.stderr.write(f"[{time.time() - t0:7.0f} s] {json.dumps(row)}\n")
            if a.json:
                with open(a.json, "a") as fh:
                    fh.write(json.dumps(row) + "\n")
    print(table(rows))
    print(
        f"CPU s (user+sys of each process), median of {a.repeat} runs, tools alternating; "
        f"load average at the end: {os.getloadavg()[0]:.2f}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
