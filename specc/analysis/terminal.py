"""Play a game in the terminal (``specc why FILE --play``).

Unrealizable: you are the system, the counterstrategy is the environment: each turn shows the
state and the environment's move, and you pick one of the answers the guarantees allow. The
counterstrategy wins every play; the point is to see how.

Realizable: you are the environment, the strategy is the system: you pick one of the moves the
assumptions allow, the strategy answers.

A map game is drawn as text each turn: ``#`` static, ``R`` the robot, a letter per visible
obstacle (its first letter), ``?`` cells where a hidden obstacle may be, goal letters in lower
case. Type a number to choose, ``q`` to stop.
"""

from __future__ import annotations

import sys

from specc.analysis.names import hidden_cells, state_text

MAX_LISTED = 60


def _state(strat, node) -> dict:
    d = {v.name: x for v, x in zip(strat.inputs, node.inputs)}
    d.update({v.name: x for v, x in zip(strat.outputs, node.outputs)})
    return d


def ascii_map(game, ctx, state) -> str:
    g = ctx.domain.map
    lay = ctx.lay
    grid = [["#" if (r, c) in g.static else "." for c in range(g.cols)] for r in range(g.rows)]
    for name, cells in g.goals:
        for r, c in cells:
            grid[r][c] = name[0].lower()
    if "robot" in state:
        for i, o in enumerate(game.meta.get("obstacles", [])):
            code = state.get(o["variable"])
            if code is None:
                continue
            if code == o["not_visible"]:
                for r, c in hidden_cells(game, state, lay, i):
                    if grid[r][c] == ".":
                        grid[r][c] = "?"
            else:
                r, c = o["cells"][code]
                grid[r][c] = o["name"][0].upper()
        r, c = lay.cells[state["robot"]]
        grid[r][c] = "R"
    return "\n".join("    " + "".join(row) for row in grid)


def _ask(prompt: str, n: int, inp, out) -> int | None:
    while True:
        out.write(prompt)
        out.flush()
        line = inp.readline()
        if not line:
            return None
        if not getattr(inp, "isatty", lambda: False)():
            out.write(line if line.endswith("\n") else line + "\n")  # a transcript reads well
        line = line.strip().lower()
        if line in ("q", "quit", "exit"):
            return None
        if line.isdigit() and 0 <= int(line) < n:
            return int(line)
        out.write(f"  type a number from 0 to {n - 1}, or q\n")


def play_session(analysis, inp=None, out=None) -> int:
    """Run the interactive play; returns the number of turns played."""
    inp = inp or sys.stdin
    out = out or sys.stdout
    res = analysis.result
    strat = res.strategy
    game = analysis.game
    if strat is None:
        out.write("no explicit strategy to play against\n")
        return 0
    you_sys = strat.kind == "counterstrategy"
    out.write(
        f"playing {game.name}: you are the "
        + (
            "system against the environment's counterstrategy"
            if you_sys
            else "environment against the strategy"
        )
        + " (q to stop)\n"
    )
    outs = [v.name for v in strat.outputs]
    ins = [v.name for v in strat.inputs]
    goals = [c.label for c in game.sys_liveness]
    nodes = strat.nodes
    choices = [nodes[i] for i in strat.initial]
    turn = 0
    while True:
        if not choices:
            out.write(
                "no legal move left for "
                + (
                    "you (the system): the environment wins\n"
                    if you_sys
                    else "the environment: the system wins\n"
                )
            )
            return turn
        mine = outs if you_sys else ins
        head = "your answers" if you_sys else "your moves"
        if you_sys and turn > 0:
            out.write(
                "the environment moves: " + state_text(game, _state(strat, choices[0]), ins) + "\n"
            )
        out.write(f"{head}:\n")
        for k, n in enumerate(choices[:MAX_LISTED]):
            out.write(f"  {k}: {state_text(game, _state(strat, n), mine)}\n")
        if len(choices) > MAX_LISTED:
            out.write(
                f"  ... {len(choices) - MAX_LISTED} more (numbers up to {len(choices) - 1})\n"
            )
        k = _ask("> ", len(choices), inp, out)
        if k is None:
            out.write(f"stopped after {turn} turns\n")
            return turn
        node = choices[k]
        turn += 1
        st = _state(strat, node)
        if not you_sys:
            out.write("the system answers: " + state_text(game, st, outs) + "\n")
        out.write(f"turn {turn}: " + state_text(game, st) + "\n")
        if analysis.ctx is not None:
            out.write(ascii_map(game, analysis.ctx, st) + "\n")
        if you_sys and 0 <= node.goal < len(goals):
            out.write(f"  (the environment is keeping {goals[node.goal]} from holding)\n")
        choices = [nodes[i] for i in node.successors]
