"""The machinery of ``specc bench``: cases, the shared suite, timed runs, the table.

For each spec: CPU seconds per phase (parse, build, fixpoint, strategy), peak BDD nodes,
strategy size, and two ratios: to the plain baseline (``bench.baseline``) measured in the same
run, and to SLUGS' CPU seconds recorded in the shared folder's ``expected.json``
(``bench.shared``). The grid games are generated on the fly with the shared ``gridgame.py``
into a temporary directory; nothing is copied into the project.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

# imported here, not by the first case's solve: dd.cudd pulls in networkx (about 0.1 CPU s), which
# would be charged to that case's build time
import dd.cudd  # noqa: F401

from bench.baseline import solve_plain
from bench.shared import expected, shared_bench_dir
from specc.diagnostics import Diagnostic, SpeccError
from specc.pipeline import load_games
from specc.synth import SynthOptions, solve

SHARED_FILES = [
    "amba_gr1/amba_gr1_2.slugsin",
    "amba_gr1/amba_gr1_3.slugsin",
    "amba_gr1/amba_gr1_4.slugsin",
    "amba_gr1/amba_gr1_5.slugsin",
    "robot_grid_gr/robot_grid_gr_1.slugsin",
    "robot_grid_gr/robot_grid_gr_2.slugsin",
    "robot_grid_gr/robot_grid_gr_3.slugsin",
    "slugs_generated/moving_obstacle_8x8_0glitches.slugsin",
    "slugs_generated/moving_obstacle_16x16_3glitches.slugsin",
    "slugs_generated/moving_obstacle_16x16_4glitches.slugsin",
    "slugs_generated/moving_obstacle_24x24_7glitches.slugsin",
    "slugs_generated/moving_obstacle_24x24_8glitches.slugsin",
    "slugs_generated/moving_obstacle_32x32_11glitches.slugsin",
    "slugs_generated/moving_obstacle_32x32_12glitches.slugsin",
    "slugs_generated/factory_assembly_5x5_2_0errors.slugsin",
]
GRIDGAME_SIZES = (8, 16, 24, 32, 48, 64)
# SLUGS' CPU seconds for gridgame N=24 and N=32, measured beside specc on the same machine
GRIDGAME_SLUGS = {24: 67.0, 32: 113.0}


@dataclass
class Case:
    name: str
    path: str
    expected: str | None = None  # "realizable" | "unrealizable"
    slugs_cpu: float | None = None
    options: dict = field(default_factory=dict)


def shared_suite(tmpdir: str, sizes=GRIDGAME_SIZES, files=SHARED_FILES) -> list[Case]:
    root = shared_bench_dir()
    if root is None:
        raise SpeccError(
            Diagnostic(
                "E0910",
                "the shared benchmark folder ../shared/bench is not present",
                help="set SPECC_BENCH_DIR, or pass spec files",
            )
        )
    by_file = {e["file"]: e for e in expected(root)}
    cases = []
    for f in files:
        e = by_file.get(f, {})
        cases.append(
            Case(
                Path(f).stem,
                str(root / "specs" / f),
                e.get("verdict"),
                e.get("slugs_cpu_s_loaded_machine"),
            )
        )
    gen = root / "gridgame.py"
    for n in sizes:
        out = Path(tmpdir) / f"gridgame_{n}.structuredslugs"
        text = subprocess.run(
            [sys.executable, str(gen), "--format", "slugs", "--size", str(n)],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        out.write_text(text)
        cases.append(Case(f"gridgame_{n}", str(out), "realizable", GRIDGAME_SLUGS.get(n)))
    return cases


def file_cases(paths) -> list[Case]:
    root = shared_bench_dir()
    by_path = {}
    if root is not None:
        for e in expected(root):
            by_path[str((root / "specs" / e["file"]).resolve())] = e
    cases = []
    for p in paths:
        e = by_path.get(str(Path(p).resolve()), {})
        cases.append(Case(Path(p).stem, p, e.get("verdict"), e.get("slugs_cpu_s_loaded_machine")))
    return cases


def run_case(
    case: Case,
    strategy: str = "none",
    timeout: float | None = 600.0,
    baseline: bool = True,
    repeat: int = 1,
    **opts,
) -> dict:
    """One benchmark row. With ``repeat`` > 1 the engine (and the baseline, alternating with
    it, so both see the same machine) runs that many times: realizability CPU is the median,
    ``realizability_min`` the fastest run; the development VM's CPU time varies by up to 2x
    between runs of identical work (bench/NOTES.md)."""
    row: dict = {"spec": case.name, "expected": case.expected, "slugs_cpu": case.slugs_cpu}
    c = time.process_time()
    games = load_games(case.path)
    parse = time.process_time() - c
    row["parse"] = round(parse, 3)

    def one(baseline=False, **kw):
        tot = {"build": 0.0, "fixpoint": 0.0, "strategy": 0.0}
        peak = 0
        size = None
        verdict = True
        for g in games:
            if baseline:
                stats = solve_plain(g, timeout)
                ok = stats["realizable"]
            else:
                r = solve(g, SynthOptions(progress=False, timeout=timeout, **kw))
                stats, ok = r.stats, r.realizable
            for k in tot:
                tot[k] += stats["seconds"].get(k, 0.0)
            peak = max(peak, stats["peak_nodes"])
            if stats.get("explicit_nodes") is not None:
                size = (size or 0) + stats["explicit_nodes"]
            elif stats.get("strategy_nodes") is not None:
                size = (size or 0) + stats["strategy_nodes"]
            verdict = verdict and ok
        return tot, peak, size, verdict, stats.get("cpre_steps")

    runs, bruns = [], []
    try:
        for _ in range(max(1, repeat)):
            runs.append(one(strategy=strategy, **opts))
            if baseline and not row.get("baseline_error"):
                try:
                    bruns.append(one(baseline=True))
                except SpeccError as e:
                    row["baseline_error"] = e.diagnostics[0].message
    except SpeccError as e:
        row["error"] = e.diagnostics[0].message
        return row

    def real(run):  # realizability: parse + build + fixpoint, compared like for like
        return parse + run[0]["build"] + run[0]["fixpoint"]

    # the phase columns come from the median run (by realizability time; the lower middle one
    # for an even count, so that they add up to the median); the minimum beside it
    order = sorted(range(len(runs)), key=lambda k: real(runs[k]))
    mid = runs[order[(len(runs) - 1) // 2]]
    tot, peak, size, verdict, steps = mid
    row.update({k: round(v, 3) for k, v in tot.items()})
    row["cpu"] = round(parse + sum(tot.values()), 3)
    row["peak_nodes"] = peak
    row["strategy_size"] = size
    row["verdict"] = "realizable" if verdict else "unrealizable"
    row["cpre_steps"] = steps
    row["runs"] = len(runs)
    times = sorted(real(r) for r in runs)
    med = real(mid)
    row["realizability_cpu"] = round(med, 3)
    row["realizability_min"] = round(times[0], 3)
    if any(r[3] != verdict for r in runs):
        row["error"] = "runs disagree on the verdict"
    if bruns:
        bmed = _median([real(r) for r in bruns])
        row["baseline_cpu"] = round(bmed, 3)
        row["baseline_cpre_steps"] = bruns[0][4]
        row["ratio_baseline"] = round(med / bmed, 3) if bmed else None
        if any(r[3] != verdict for r in bruns):
            row["error"] = "baseline disagrees on the verdict"
    elif baseline:
        row["baseline_cpu"] = None
    if case.slugs_cpu:
        row["ratio_slugs"] = round(med / case.slugs_cpu, 3)
        row["ratio_slugs_min"] = round(times[0] / case.slugs_cpu, 3)
    return row


def _median(xs: list) -> float:
    """The median, the lower middle value for an even count (as the engine's row)."""
    return sorted(xs)[(len(xs) - 1) // 2]


COLUMNS = [
    ("spec", "spec", "{}"),
    ("verdict", "verdict", "{}"),
    ("ok", "ok", "{}"),
    ("parse", "parse", "{:.2f}"),
    ("build", "build", "{:.2f}"),
    ("fixpoint", "fixpt", "{:.2f}"),
    ("strategy", "strat", "{:.2f}"),
    ("peak_nodes", "peak nodes", "{}"),
    ("strategy_size", "strat size", "{}"),
    ("runs", "runs", "{}"),
    ("realizability_cpu", "real s", "{:.2f}"),
    ("realizability_min", "min s", "{:.2f}"),
    ("baseline_cpu", "plain s", "{:.2f}"),
    ("ratio_baseline", "/plain", "{:.3f}"),
    ("slugs_cpu", "slugs s", "{:.2f}"),
    ("ratio_slugs", "/slugs", "{:.3f}"),
    ("ratio_slugs_min", "min/slugs", "{:.3f}"),
]


def format_table(rows: list[dict]) -> str:
    head = [h for _, h, _ in COLUMNS]
    body = []
    for r in rows:
        r = dict(r)
        if r.get("expected") and r.get("verdict"):
            r["ok"] = "yes" if r["expected"] == r["verdict"] else "NO"
        line = []
        for key, _, fmt in COLUMNS:
            v = r.get(key)
            line.append("-" if v is None else fmt.format(v))
        if r.get("error"):
            line[1] = "error: " + r["error"][:60]
        body.append(line)
    widths = [max(len(x) for x in col) for col in zip(head, *body)]
    out = ["  ".join(h.ljust(w) for h, w in zip(head, widths))]
    for line in body:
        out.append("  ".join(x.ljust(w) for x, w in zip(line, widths)))
    return "\n".join(out)


def run(cases: list[Case], stream=None, **kw) -> list[dict]:
    rows = []
    for c in cases:
        row = run_case(c, **kw)
        rows.append(row)
        if stream is not None:
            stream.write(json.dumps(row, sort_keys=True) + "\n")
            stream.flush()
    return rows


def tempdir():
    return tempfile.TemporaryDirectory(prefix="specc-bench-")
