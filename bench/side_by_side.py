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
- ``counter`` (unrealizable specs): ``slugs --counterStrategy FILE`` (stdout to a file) /
  ``specc synth -o OUT.json FILE``. On an unrealizable spec SLUGS' ``symbolic`` and ``explicit``
  modes stop at the verdict while specc's build the counterstrategy: such rows are marked, not
  flagged.

The plain solver runs in ``real`` mode only (it decides realizability, nothing more).

Suites (files are made in ``--workdir``; nothing is copied into the project):

- ``nav``: every ``specs/nav_*.spec`` exported with ``specc export --format slugsin``;
- ``gen``: ``bench/navgen.py`` games (``--gen 10x12:2,8x8:1b``: rows x cols, obstacles, ``b`` for
  the belief-collision variant);
- ``shared``: the ``.slugsin`` files of ``../shared/bench`` (read in place, skipped if absent);
- ``grid``: that folder's ``gridgame.py`` at ``--grid 16,24`` (exported to ``.slugsin``).

Options for a reproducible table: ``--repeat N`` (median of N), ``--cpu-limit S`` (RLIMIT_CPU on
every tool alike; a run stopped by it shows as "> S" and bounds the ratio), ``--only REGEX``
(files by stem), ``--specc-root DIR`` (another checkout's specc, e.g. main, its commit printed
per row), ``--out FILE.md`` (the markdown table, rewritten after every row), ``--json FILE`` (one
line per row). Each row carries the 1-min load average before and after it, the sizes of the
explicit tables (nodes/moves) and a flag where specc needs more than 1/10 of SLUGS or more than
the plain loop (the rows issue 16 asks to fix).

    python bench/side_by_side.py --suite nav --modes real,symbolic --repeat 3
    python bench/side_by_side.py --suite shared --min-slugs 5 --modes real,symbolic,explicit
    python bench/side_by_side.py --gen 10x12:1,10x12:1b some.slugsin
    python bench/side_by_side.py --suite shared --only 'robot_grid_gr_1' --modes explicit \\
        --cpu-limit 300 --repeat 1 --out explicit.md
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import signal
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


CODE_ROOT = ROOT  # the checkout whose specc (and baseline) the children run: --specc-root


def env() -> dict:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(CODE_ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e["SPECC_NO_PROGRESS"] = "1"
    return e


def commands(tool: str, mode: str, path: Path, out: Path) -> list[str] | None:
    py = [sys.executable]
    if tool == "slugs":
        return {
            "real": [SLUGS, str(path)],
            "symbolic": [SLUGS, "--symbolicStrategy", str(path), str(out) + ".bdd"],
            "explicit": [SLUGS, "--explicitStrategy", "--jsonOutput", str(path)],
            "counter": [SLUGS, "--counterStrategy", str(path)],
        }[mode]
    if tool == "specc":
        return (
            py
            + {
                "real": ["-m", "specc", "synth", "--strategy", "none", str(path)],
                "symbolic": ["-m", "specc", "synth", "--strategy", "symbolic", str(path)],
                "explicit": ["-m", "specc", "synth", "-o", str(out) + ".json", str(path)],
                "counter": ["-m", "specc", "synth", "-o", str(out) + ".json", str(path)],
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


def _limits(cpu_limit: float | None):
    """For the child: RLIMIT_CPU, so a tool past the limit is stopped by the kernel (SIGXCPU,
    then SIGKILL at the hard limit) after using exactly that much CPU time, whatever the load."""
    if cpu_limit is None:
        return None
    soft = max(1, int(cpu_limit))

    def set_limit():
        resource.setrlimit(resource.RLIMIT_CPU, (soft, soft + 5))

    return set_limit


def run_one(
    cmd: list[str], stdout_file: Path | None, timeout: float, cpu_limit: float | None = None
) -> tuple[float, str, str]:
    """CPU seconds (user+sys of the child), stdout, stderr. A run stopped by the CPU limit or
    the wall-clock timeout counts as inf (shown as "> limit")."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = open(stdout_file, "w") if stdout_file else subprocess.PIPE  # noqa: SIM115
    stopped = False
    try:
        p = subprocess.run(
            cmd,
            stdout=out,
            stderr=subprocess.PIPE,
            text=True,
            timeout=timeout,
            env=env(),
            preexec_fn=_limits(cpu_limit),
        )
        so, se = (p.stdout or ""), p.stderr
        stopped = p.returncode in (-signal.SIGXCPU, -signal.SIGKILL)
    except subprocess.TimeoutExpired:
        so, se, stopped = "", "timeout", True
    finally:
        if stdout_file:
            out.close()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return (float("inf") if stopped else cpu), so, se


def median(xs: list[float]) -> float:
    xs = sorted(xs)
    return xs[(len(xs) - 1) // 2]


# SLUGS' --symbolicStrategy and --explicitStrategy stop at the verdict on an unrealizable spec,
# while specc's strategy modes go on to the environment's counterstrategy: not like for like
# (mode ``counter`` compares the counterstrategies: ``slugs --counterStrategy``).
UNLIKE_WHEN_UNREALIZABLE = ("symbolic", "explicit")


def table_size(path: Path, max_bytes: float = 3e8) -> str | None:
    """``nodes/moves`` of an explicit strategy, SLUGS' JSON or its ``--counterStrategy`` text
    (``State N ...`` lines, ``With successors : a, b``), to compare the tools' cost per move;
    None when absent or unreadable, ``>N MB`` when larger than ``max_bytes``."""
    try:
        if path.stat().st_size > max_bytes:
            return f">{max_bytes / 1e6:.0f} MB"
        text = path.read_text()
    except OSError:
        return None
    if text.lstrip().startswith("{"):
        try:
            nodes = json.loads(text)["nodes"]
        except (ValueError, KeyError):
            return None
        return f"{len(nodes)}/{sum(len(n.get('trans', ())) for n in nodes.values())}"
    states = text.count("\nState ") + text.startswith("State ")
    succ = re.findall(r"With successors : *([^\n]*)", text)
    if not states:
        return None
    return f"{states}/{sum(len([x for x in line.split(',') if x.strip()]) for line in succ)}"


def measure(
    path: Path,
    mode: str,
    repeat: int,
    tools: list[str],
    timeout: float,
    work: Path,
    cpu_limit: float | None = None,
):
    times = {t: [] for t in tools}
    verdicts = {t: set() for t in tools}
    sizes = {t: set() for t in tools}
    load0 = os.getloadavg()[0]
    for rep in range(repeat):
        order = tools[rep % len(tools) :] + tools[: rep % len(tools)]
        for tool in order:
            out = work / f"{path.stem}.{tool}.{mode}"
            cmd = commands(tool, mode, path, out)
            if cmd is None:
                continue
            table = Path(str(out) + ".json")
            table.unlink(missing_ok=True)
            so_file = table if tool == "slugs" and mode in ("explicit", "counter") else None
            cpu, so, se = run_one(cmd, so_file, timeout, cpu_limit)
            times[tool].append(cpu)
            v = verdict(tool, so, se) if not so_file else _slugs_file_verdict(se)
            if cpu == float("inf"):
                v = "stopped"
            elif v is None:  # e.g. specc's explicit-table node limit (E0904): no time to compare
                last = [ln for ln in se.splitlines() if ln.strip()][-1:] or ["no verdict"]
                v = "error: " + last[0].strip()[:70].replace("|", " ").replace("/", " ")
            verdicts[tool].add(v)
            if mode in ("explicit", "counter") and cpu != float("inf"):
                sizes[tool].add(table_size(table))
    row = {"spec": path.stem, "mode": mode, "commit": commit(CODE_ROOT)}
    row["load"] = [round(load0, 2), round(os.getloadavg()[0], 2)]
    if cpu_limit is not None:
        row["cpu_limit"] = cpu_limit
    for t in tools:
        if times[t]:
            row[t] = median(times[t])
            row[t + "_runs"] = [round(x, 3) for x in times[t]]
            row[t + "_verdict"] = "/".join(sorted(str(v) for v in verdicts[t]))
            if sizes[t]:
                row[t + "_table"] = "|".join(sorted(str(x) for x in sizes[t]))
    if mode in UNLIKE_WHEN_UNREALIZABLE and "unrealizable" in row.get("slugs_verdict", ""):
        row["unlike"] = True
    for a, b in (("specc", "slugs"), ("specc", "plain")):
        if any("error" in row.get(t + "_verdict", "") for t in (a, b)):
            continue
        if a in row and b in row and row[b] and row[a] != float("inf"):
            row[f"{a}/{b}"] = row[a] / row[b]  # 0 when only the other side hit the limit
    return row


def commit(root: Path) -> str:
    """The last commit that changed the checkout's ``specc/`` (``+`` when ``specc/`` has
    uncommitted changes): which engine a row used, whatever else the checkout's HEAD moved."""
    git = ["git", "-C", str(root)]
    try:
        h = subprocess.run(
            git + ["log", "-1", "--format=%h", "--", "specc"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            git + ["status", "--porcelain", "--untracked-files=no", "--", "specc"],
            capture_output=True,
            text=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"
    return (h or "?") + ("+" if dirty else "")


def _slugs_file_verdict(stderr: str) -> str | None:
    return verdict("slugs", "", stderr)


def export_nav(work: Path, names=NAV_SPECS) -> list[Path]:
    return [export(ROOT / "specs" / f"{n}.spec", work / f"{n}.slugsin") for n in names]


def export(src: Path, dst: Path) -> Path:
    """``specc export --format slugsin`` of ``src`` into ``dst`` (made once per workdir)."""
    if not dst.exists():
        cmd = [sys.executable, "-m", "specc", "export", "--format", "slugsin", str(src)]
        text = subprocess.run(cmd, check=True, capture_output=True, text=True, env=env()).stdout
        dst.write_text(text)
    return dst


def gridgames(sizes: str, work: Path) -> list[Path]:
    """The shared suite's parametric grid game (``gridgame.py``, run in place) at each size,
    exported to ``.slugsin`` so that SLUGS reads the same bits as specc."""
    root = shared_bench_dir()
    if root is None:
        sys.stderr.write("side_by_side: ../shared/bench is absent, grid suite skipped\n")
        return []
    out = []
    for n in sizes.split(","):
        src = work / f"gridgame_{int(n)}.structuredslugs"
        if not src.exists():
            cmd = [sys.executable, str(root / "gridgame.py"), "--format", "slugs", "--size", n]
            src.write_text(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        out.append(export(src, src.with_suffix(".slugsin")))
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


def fmt(x, limit=None, spec="{:.2f}") -> str:
    if x is None:
        return "-"
    if x == float("inf"):
        return f"> {limit:g}" if limit else "stopped"
    return spec.format(x)


def ratio(r: dict, a: str, b: str) -> str:
    if f"{a}/{b}" not in r:
        return "-"
    if r[b] == float("inf"):  # only the other side hit the limit: an upper bound
        return f"< {r[a] / r['cpu_limit']:.3f}" if r.get("cpu_limit") else "-"
    return f"{r[f'{a}/{b}']:.3f}"


def target(r: dict) -> str:
    """The rows issue 16 asks to fix: specc above 1/10 of SLUGS, or slower than the plain loop."""
    why = []
    if r.get("unlike"):
        return ""
    if r.get("specc/slugs", 0.0) > 0.1 or (r.get("specc") == float("inf") != r.get("slugs")):
        why.append("> 0.1 of SLUGS" + (" (SLUGS < 5 s)" if r.get("slugs", 0.0) < 5 else ""))
    if r.get("specc/plain", 0.0) > 1.0:
        why.append("slower than plain")
    return "TARGET: " + ", ".join(why) if why else ""


HEAD = ("spec", "mode", "SLUGS s", "specc s", "plain s", "specc/SLUGS", "specc/plain")
HEAD += ("runs (SLUGS; specc; plain)", "verdict", "load", "engine", "table nodes/moves", "flag")


def cells(r: dict) -> list[str]:
    tools = [t for t in ("slugs", "specc", "plain") if t + "_verdict" in r]
    each = {t: r[t + "_verdict"].split("/") for t in tools}
    errors = [f"{t} {v}" for t in tools for v in each[t] if v.startswith("error")]
    vs = {v for t in tools for v in each[t] if v != "stopped" and not v.startswith("error")}
    if len(vs) > 1:
        v = "DISAGREE " + " ".join(f"{t}={r[t + '_verdict']}" for t in tools)
    else:
        v = "; ".join(list(vs) + errors) or "stopped"
    if r.get("unlike"):
        v += " (SLUGS stops at the verdict, specc builds the counterstrategy: see mode counter)"
    lim = r.get("cpu_limit")
    runs = "; ".join(
        " ".join(fmt(x, lim, "{:.1f}") for x in r.get(t + "_runs", [])) or "-"
        for t in ("slugs", "specc", "plain")
    )
    sizes = ", ".join(f"{t} {r[t + '_table']}" for t in tools if r.get(t + "_table"))
    return [
        r["spec"],
        r["mode"],
        fmt(r.get("slugs"), lim),
        fmt(r.get("specc"), lim),
        fmt(r.get("plain"), lim),
        ratio(r, "specc", "slugs"),
        ratio(r, "specc", "plain"),
        runs,
        v,
        "-".join(f"{x:.1f}" for x in r.get("load", [])),
        r.get("commit", "?"),
        sizes or "-",
        target(r),
    ]


def table(rows: list[dict], markdown: bool = False) -> str:
    body = [cells(r) for r in rows]
    if markdown:
        lines = ["| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
        return "\n".join(lines + ["| " + " | ".join(line) + " |" for line in body])
    widths = [max(len(x) for x in col) for col in zip(HEAD, *body)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(HEAD, widths))]
    lines += ["  ".join(x.ljust(w) for x, w in zip(line, widths)) for line in body]
    return "\n".join(line.rstrip() for line in lines)


def footer(a) -> str:
    lim = f"; CPU limit {a.cpu_limit:g} s per process" if a.cpu_limit else ""
    return (
        f"CPU s (user+sys of each whole process), median of {a.repeat} runs, tools alternating "
        f"(the order rotates each repeat){lim}; load: 1-min load average before-after each row "
        f"on {os.cpu_count()} cores; engine: the last commit that changed the specc/ that ran."
    )


def write_markdown(path: Path, rows: list[dict], a) -> None:
    """The table so far, rewritten after every row (atomically), so a long run can be read."""
    text = f"`{' '.join(['python', 'bench/side_by_side.py', *a.argv])}`\n\n"
    text += table(rows, markdown=True) + "\n\n" + footer(a) + "\n"
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def main(argv=None) -> int:
    global CODE_ROOT
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*", type=Path)
    ap.add_argument(
        "--suite", action="append", default=[], choices=("nav", "gen", "shared", "grid")
    )
    ap.add_argument("--gen", default=None, help=f"generator sizes (default {GEN_DEFAULT})")
    ap.add_argument("--nav", default=",".join(NAV_SPECS), help="specs/ stems for --suite nav")
    ap.add_argument("--grid", default="16,24", help="gridgame sizes for --suite grid")
    ap.add_argument(
        "--modes", default="real", help="comma separated: real,symbolic,explicit,counter"
    )
    ap.add_argument(
        "--min-slugs",
        type=float,
        default=0.0,
        help="--suite shared: only files SLUGS needs at least this many CPU s for",
    )
    ap.add_argument("--only", help="regular expression: keep the files whose stem matches")
    ap.add_argument("--tools", default="slugs,specc,plain")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=1800.0, help="per process, wall seconds")
    ap.add_argument(
        "--cpu-limit",
        type=float,
        default=None,
        help="per process, CPU seconds (RLIMIT_CPU, the same for every tool); a run stopped "
        "by it shows as '> LIMIT'",
    )
    ap.add_argument(
        "--specc-root",
        type=Path,
        default=ROOT,
        help="the checkout whose specc and baseline run (default this one); its commit is "
        "printed per row",
    )
    ap.add_argument("--workdir", type=Path, default=Path("/tmp/specc-side-by-side"))
    ap.add_argument("--json", type=Path, help="append one JSON line per row to this file")
    ap.add_argument("--out", type=Path, help="write the table as markdown to this file")
    a = ap.parse_args(argv)
    a.argv = list(sys.argv[1:] if argv is None else argv)
    CODE_ROOT = a.specc_root.resolve()
    a.workdir.mkdir(parents=True, exist_ok=True)
    files = list(a.files)
    if "nav" in a.suite:
        files += export_nav(a.workdir, a.nav.split(","))
    if "gen" in a.suite or a.gen:
        files += generate(a.gen or GEN_DEFAULT, a.workdir)
    if "shared" in a.suite:
        files += shared(a.min_slugs)
    if "grid" in a.suite:
        files += gridgames(a.grid, a.workdir)
    if a.only:
        files = [f for f in files if re.search(a.only, f.stem)]
    tools = a.tools.split(",")
    rows = []
    t0 = time.time()
    for f in files:
        for mode in a.modes.split(","):
            row = measure(f, mode, a.repeat, tools, a.timeout, a.workdir, a.cpu_limit)
            rows.append(row)
            sys.stderr.write(f"[{time.time() - t0:7.0f} s] {json.dumps(row)}\n")
            if a.json:
                with open(a.json, "a") as fh:
                    fh.write(json.dumps(row) + "\n")
            if a.out:
                write_markdown(a.out, rows, a)
    print(table(rows))
    print(footer(a))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
