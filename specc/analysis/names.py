"""Values and states in the names of the spec: cells as (row, col), enum values by name, the
navigation game's belief bits as the regions an obstacle may be in, the goal memory as the goal
that is due.

Every report of this package (cores, counterplays, well-separation examples, the terminal
play) renders values here, so that a change of the artifacts' value tables touches one module.
"""

from __future__ import annotations

from specc.ir import BoolType, EnumType, Game, Variable


def value_text(game: Game, v: Variable, x: int) -> str:
    """One value as the spec writes it: true/false, an enum name, a cell "(r, c)", a number."""
    if isinstance(v.type, BoolType):
        return "true" if x else "false"
    labels = game.meta.get("value_labels", {}).get(v.name)
    if labels is not None:
        i = x - v.domain.start
        if 0 <= i < len(labels):
            return str(labels[i])
    if isinstance(v.type, EnumType) and 0 <= x < len(v.type.values):
        return v.type.values[x]
    if v.name == "next_goal" and game.meta.get("goals"):
        goals = game.meta["goals"]
        if 0 <= x < len(goals):
            return str(goals[x][0])
    return str(x)


def belief_of(game: Game) -> dict:
    """Belief bit name -> (obstacle name or "", region name), for navigation games."""
    out = {}
    regions = list(game.meta.get("regions", {}))
    obstacles = [o["name"] for o in game.meta.get("obstacles", [])]
    for v in game.variables:
        if not v.name.startswith("belief_"):
            continue
        rest = v.name[len("belief_") :]
        for ob in obstacles:
            if rest.startswith(ob + "_") and rest[len(ob) + 1 :] in regions:
                out[v.name] = (ob, rest[len(ob) + 1 :])
                break
        else:
            if rest in regions:
                out[v.name] = ("", rest)
    return out


def hidden_cells(game: Game, state: dict, lay, ob_index: int) -> set:
    """Cells where a hidden obstacle may be: its belief regions (individual or joint) minus
    what the robot sees; all of its hidden cells without belief."""
    ob = lay.obstacles[ob_index]
    p = state["robot"]
    hidden = ob.allowed - lay.vis[p]
    bits = belief_of(game)
    regions = [
        reg for name, (owner, reg) in bits.items() if state.get(name) and owner in ("", ob.name)
    ]
    if not bits:
        return {lay.cells[i] for i in hidden}
    idx = {n: k for k, n in enumerate(lay.region_names)}
    cells = set()
    for reg in regions:
        cells |= lay.region_cells[idx[reg]] & hidden
    return {lay.cells[i] for i in cells}


def state_fields(game: Game, values: dict, names=None) -> list[tuple[str, str]]:
    """``[(name, text)]`` for a state (source-level integers by variable name), in the game's
    order, with the belief bits of a navigation game gathered into one field per obstacle
    ("belief cart" -> "right_north, right_mid", or "-" when empty)."""
    bits = belief_of(game)
    out: list[tuple[str, str]] = []
    beliefs: dict = {}
    for v in game.variables:
        if names is not None and v.name not in names:
            continue
        if v.name not in values:
            continue
        if v.name in bits:
            ob, reg = bits[v.name]
            key = f"belief {ob}".rstrip()
            if key not in beliefs:
                beliefs[key] = []
                out.append((key, ""))
            if values[v.name]:
                beliefs[key].append(reg)
            continue
        name = v.name[4:] if v.name.startswith("obs_") else v.name
        out.append((name, value_text(game, v, values[v.name])))
    return [(k, ", ".join(beliefs[k]) or "-") if k in beliefs else (k, t) for k, t in out]


def state_text(game: Game, values: dict, names=None) -> str:
    return "  ".join(
        f"{k} {t}" if k.startswith("belief") else f"{k}={t}"
        for k, t in state_fields(game, values, names)
    )
