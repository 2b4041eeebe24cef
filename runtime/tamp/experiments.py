"""The paper's experiments on the loop, as commands (Table II, randomized episodes, Fig. 16).

    python -m runtime.tamp.experiments table2 FIG14_DIR [--planner psp|waypoints]
        [--physics rom|mujoco] [--out DIR]
    python -m runtime.tamp.experiments episodes DIR [--seeds 0-19] [--steps 150] [--out DIR]
    python -m runtime.tamp.experiments fig16 BELIEF_DIR NOBELIEF_DIR --script FILE [--out DIR]

``table2`` runs 200, 260 and 500 steps on the Fig. 14 scene (``specc compile
specs/tamp_fig14.spec -o DIR``), each with its own obstacle paths (random obstacles, seeds 0, 1,
2), and prints steps, turns and waypoint corrections beside the paper's. ``episodes`` runs one
episode per seed, random obstacles for even seeds and greedy ones for odd seeds. ``fig16`` runs
the belief and the no-belief spec with the same obstacle script and compares them. Each writes
``<name>.json`` and ``<name>.md`` (and every run's outputs) under ``--out``; exit status 0 iff
every run completed without a collision or a fall.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from runtime.errors import RuntimeFault, run_cli

PAPER_TABLE_II = [(200, 9, 4), (260, 17, 12), (500, 29, 22)]
COLUMNS = (
    "steps",
    "turns",
    "waypoint_corrections",
    "goals_reached",
    "collisions",
    "falls",
    "leg_crossings",
    "min_obstacle_distance_m",
    "belief_sound",
    "completed",
)


def _run(args, artifacts, out: Path, **kw):
    """One run with the command's strategy backend, planner and infeasibility rule."""
    from runtime.tamp import run_episode
    from runtime.tamp.cli import write_outputs

    res = run_episode(
        artifacts,
        backend=args.backend,
        planner=args.planner,
        on_infeasible=args.on_infeasible,
        physics=args.physics,
        **kw,
    )
    plots = not args.no_plots
    write_outputs(res, out, plots=plots)
    return res


def _row(res) -> dict:
    m = res.metrics
    row = {k: m[k] for k in COLUMNS}
    row["stopped"] = m["stopped"]["reason"] if m["stopped"] else None
    row["sim_time_s"] = m["sim_time_s"]  # (CPU times, not deterministic, stay in timing.json)
    return row


def _doc(args, rows) -> dict:
    return {"planner": args.planner, "physics": args.physics, "rows": rows}


def _md(rows, head) -> str:
    keys = list(head)
    out = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows:
        out.append("| " + " | ".join(str(r.get(k, "")) for k in keys) + " |")
    return "\n".join(out) + "\n"


def _write(out: Path, name: str, doc, md: str) -> None:
    from runtime.tamp.cli import dumps, write_atomic

    write_atomic(out / f"{name}.json", dumps(doc))
    write_atomic(out / f"{name}.md", md.encode("utf-8"))


def table2(args) -> int:
    out = Path(args.out)
    rows = []
    ok = True
    for seed, (steps, p_turns, p_corr) in enumerate(PAPER_TABLE_II):
        res = _run(args, args.artifacts, out / f"run_{steps}", steps=steps, seed=seed)
        ok &= res.ok
        r = _row(res)
        r.update(paper_steps=steps, paper_turns=p_turns, paper_corrections=p_corr, seed=seed)
        rows.append(r)
    head = ("paper_steps", "steps", "paper_turns", "turns", "paper_corrections")
    head += ("waypoint_corrections", "goals_reached", "collisions", "falls", "leg_crossings")
    head += ("min_obstacle_distance_m", "completed", "stopped")
    _write(out, "table2", _doc(args, rows), _md(rows, head))
    print(_md(rows, head), end="")
    return 0 if ok else 1


def _seeds(text: str) -> list:
    try:
        if "-" in text:
            a, b = text.split("-")
            return list(range(int(a), int(b) + 1))
        return [int(x) for x in text.split(",")]
    except ValueError:
        raise RuntimeFault("RT0302", f"--seeds {text}: not seeds", "use A-B or A,B,C") from None


def episodes(args) -> int:
    out = Path(args.out)
    rows = []
    ok = True
    for seed in _seeds(args.seeds):
        policy = "random" if seed % 2 == 0 else "greedy"
        res = _run(
            args, args.artifacts, out / f"seed_{seed}", steps=args.steps, seed=seed, policy=policy
        )
        ok &= res.ok
        r = _row(res)
        r.update(seed=seed, policy=policy)
        rows.append(r)
    head = ("seed", "policy") + COLUMNS + ("stopped",)
    _write(out, "episodes", _doc(args, rows), _md(rows, head))
    print(_md(rows, head), end="")
    return 0 if ok else 1


def fig16(args) -> int:
    out = Path(args.out)
    rows, results = [], []
    ok = True
    for name, d in (("belief", args.belief), ("no_belief", args.nobelief)):
        res = _run(args, d, out / name, steps=args.steps, policy="script", script=args.script)
        ok &= res.ok
        results.append(res)
        m = res.metrics
        r = _row(res)
        r.update(
            spec=name,
            belief=m["belief"],
            stops=m["stops"],
            goal_times_s=[round(g["t"], 1) for g in m["goal_events"]],
            path_length_m=m["path_length_m"],
        )
        rows.append(r)
    head = ("spec", "belief", "steps", "stops", "goals_reached", "goal_times_s")
    head += ("path_length_m", "collisions", "min_obstacle_distance_m", "belief_sound", "completed")
    _write(out, "fig16", _doc(args, rows), _md(rows, head))
    if not args.no_plots:
        from runtime.tamp.plots import draw_compare

        draw_compare(results, ["with belief", "without belief"], out / "fig16.png")
    print(_md(rows, head), end="")
    return 0 if ok else 1


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m runtime.tamp.experiments", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)

    def common(p, out):
        p.add_argument("--planner", default="psp", choices=("psp", "waypoints"))
        p.add_argument("--physics", default="rom", choices=("rom", "mujoco"))
        p.add_argument("--on-infeasible", default="stop", choices=("stop", "cross"))
        p.add_argument("--backend", default="c", choices=("c", "table", "bin"))
        p.add_argument("--out", default=out)
        p.add_argument("--no-plots", action="store_true")

    p = sub.add_parser("table2")
    p.add_argument("artifacts")
    common(p, "tamp_table2")
    p = sub.add_parser("episodes")
    p.add_argument("artifacts")
    p.add_argument("--seeds", default="0-19")
    p.add_argument("--steps", type=int, default=150)
    common(p, "tamp_episodes")
    p = sub.add_parser("fig16")
    p.add_argument("belief")
    p.add_argument("nobelief")
    p.add_argument("--script", required=True)
    p.add_argument("--steps", type=int, default=200)
    common(p, "tamp_fig16")
    return ap


def main(argv=None) -> int:
    from runtime.tamp.cli import headless

    args = parser().parse_args(argv)
    headless()
    return run_cli(lambda: {"table2": table2, "episodes": episodes, "fig16": fig16}[args.cmd](args))


if __name__ == "__main__":
    raise SystemExit(main())
