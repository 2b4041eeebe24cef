"""One artifact folder: ``world.json`` and the strategies it lists, checked against each other.

``open_artifacts(DIR, backend)`` loads the navigation strategy and every action-planner
strategy through ``runtime.strategy`` (``c``: the generated C through ctypes, the default;
``table``: the JSON table in Python; ``bin``: the binary table) and refuses, with a
``RuntimeFault``, a folder whose files do not belong together: a strategy missing (RT0202),
compiled from another spec (RT0203: its SHA-256 differs from world.json's), or built for another
map or robot (RT0205: its variables' domains differ from the world's value tables and fine
model), or one that cannot be loaded at all (RT0206).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from runtime.errors import RuntimeFault
from runtime.strategy import ArtifactError, Controller, open_game
from runtime.tamp.world import World, load_world

BACKENDS = ("c", "table", "bin")
SUFFIX = {"c": ".c", "table": ".strategy.json", "bin": ".strategy.bin"}


@dataclass
class Artifacts:
    directory: Path
    world: World
    backend: str
    nav: Controller
    actions: dict  # game name -> Controller


def _load(directory: Path, artifact: str, game: str, backend: str, build_dir) -> Controller:
    path = directory / f"{artifact}{SUFFIX[backend]}"
    if not path.is_file():
        raise RuntimeFault(
            "RT0202",
            f"{path}: missing (world.json lists game {game!r})",
            "the folder is incomplete: recompile the spec with `specc compile SPEC -o DIR`",
        )
    kw = {"build_dir": build_dir} if backend == "c" and build_dir is not None else {}
    try:
        return open_game(directory, artifact, backend, **kw)
    except (ArtifactError, ValueError, OSError) as e:
        hint = "recompile the spec"
        if backend == "c":
            hint += ", or run with --backend table (no C compiler needed)"
        raise RuntimeFault("RT0206", f"{path}: {e}", hint) from None


def _var_signature(v) -> tuple:
    return (v.name, v.lo, v.hi, tuple(v.values) if v.values else None)


def _table_signature(entry) -> tuple:
    vals = tuple(entry["labels"]) if entry["type"] == "enum" else None
    return (entry["name"], int(entry["lo"]), int(entry["hi"]), vals)


def _check_fit(ctl: Controller, world: World, game: str, path: Path) -> None:
    """The strategy's inputs and outputs are the variables the world's value table has."""
    table = world.values.get(game)
    if table is None:
        raise RuntimeFault(
            "RT0205",
            f"{path}: world.json has no value table for game {game!r}",
            "the strategy and world.json were compiled from different specs",
        )
    want = {e["name"]: _table_signature(e) for e in table["variables"]}
    have = list(ctl.inputs) + list(ctl.outputs)
    if sorted(v.name for v in have) != sorted(want):
        raise RuntimeFault(
            "RT0205",
            f"{path}: variables {sorted(v.name for v in have)} differ from the world's "
            f"{sorted(want)}",
            "the strategy and world.json were compiled from different specs",
        )
    for v in have:
        sig = _var_signature(v)
        w = want[v.name]
        if ctl.backend == "c":  # the C ABI carries ranges, not enum names
            sig, w = sig[:3], w[:3]
        if sig != w:
            raise RuntimeFault(
                "RT0205",
                f"{path}: variable {v.name} has domain {sig[1]}..{sig[2]}, the world's "
                f"{w[1]}..{w[2]}"
                + (f" ({sig[3]} against {w[3]})" if len(sig) > 3 and sig[3] != w[3] else ""),
                "the map or the robot block the strategy was built for differs from the "
                "world's: recompile the spec",
            )


def _check_fine(ctl: Controller, world: World, game: str, path: Path) -> None:
    """An action game's waypoint and heading domains follow the fine model, and its actions
    (through its value table) are the model's step lengths, heading changes and heights."""
    from runtime.tamp.keyframes import ActionCodec

    f = world.fine
    by = {v.name: v for v in list(ctl.inputs) + list(ctl.outputs)}
    expect = {
        "h": (0, f.H - 1),
        "fx": (-f.margin, f.N - 1 + f.margin),
        "fy": (-f.margin, f.N - 1 + f.margin),
    }
    problem = None
    for name, (lo, hi) in expect.items():
        v = by.get(name)
        if v is None or (v.lo, v.hi) != (lo, hi):
            got = "missing" if v is None else f"{v.lo}..{v.hi}"
            problem = f"action variable {name} is {got}, the world's fine model needs {lo}..{hi}"
            break
    if problem is None:
        try:
            codec = ActionCodec(world, game)
        except (KeyError, ValueError) as e:
            problem = f"its actions do not match the world's fine model ({e})"
        else:
            if sorted(set(codec.turn_units.values())) != sorted(f.turn_units):
                problem = "its heading changes differ from the world's fine model"
    if problem is not None:
        raise RuntimeFault(
            "RT0205",
            f"{path}: {problem} ({f.N} fine cells, {f.H} headings, {len(f.step_lengths)} step "
            "lengths)",
            "the action games were compiled for another robot block or cell size: recompile "
            "the spec",
        )


def _check_report(directory: Path, world: World) -> None:
    """report.json (which lists the folder's strategies) and world.json name the same spec."""
    import json

    p = directory / "report.json"
    try:
        rep = json.loads(p.read_text("utf-8"))
    except (OSError, ValueError):
        return  # strategies are still checked one by one
    sha = rep.get("source_sha256") if isinstance(rep, dict) else None
    if sha and sha != world.source_sha256:
        raise RuntimeFault(
            "RT0203",
            f"{directory}: world.json was compiled from {world.source} "
            f"({world.source_sha256[:12]}...), the strategies (report.json) from "
            f"{rep.get('source')} ({sha[:12]}...)",
            "use one folder per spec, as `specc compile SPEC -o DIR` writes it",
        )


def open_artifacts(directory, backend: str = "c", build_dir=None) -> Artifacts:
    directory = Path(directory)
    if backend not in BACKENDS:
        raise RuntimeFault("RT0302", f"unknown strategy backend {backend!r}", f"use {BACKENDS}")
    if not directory.is_dir():
        raise RuntimeFault(
            "RT0201",
            f"{directory}: not a folder",
            "pass the folder `specc compile SPEC -o DIR` wrote (DIR/<spec stem>)",
        )
    world = load_world(directory / "world.json")
    _check_report(directory, world)
    games = [(world.nav_artifact, world.nav_game)] + [
        (g.artifact, g.game) for g in world.action_games
    ]
    ctls = {}
    for artifact, game in games:
        ctl = _load(directory, artifact, game, backend, build_dir)
        path = directory / f"{artifact}{SUFFIX[backend]}"
        if ctl.source_sha256 != world.source_sha256:
            raise RuntimeFault(
                "RT0203",
                f"{path} was compiled from a spec with SHA-256 {ctl.source_sha256[:12]}..., "
                f"world.json from {world.source} ({world.source_sha256[:12]}...)",
                "use one folder per spec, as `specc compile SPEC -o DIR` writes it",
            )
        _check_fit(ctl, world, game, path)
        if game != world.nav_game:
            _check_fine(ctl, world, game, path)
        ctls[game] = ctl
    nav = ctls.pop(world.nav_game)
    return Artifacts(directory, world, backend, nav, ctls)
