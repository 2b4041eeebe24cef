"""The navigation game's full encoding, an oracle for the compact one: every obstacle numbered
over all free cells (the cell's own index, NV = ``lay.nv``) and a belief bit for every region.
The game built over it (``build_game(lay, name, dom, full_encoding(lay))``) describes the same
game as the compact encoding, in more bits."""

from __future__ import annotations

from specc.domain import navigation as nav
from specc.ir import BoolType, EnumType, IntType, Owner, Variable


def full_encoding(lay: nav.Layout) -> nav.Encoding:
    n = len(lay.cells)
    variables = [
        Variable(nav.ROBOT, IntType(0, n - 1), Owner.SYS),
        Variable(nav.ACTION, EnumType(nav.ACTIONS), Owner.SYS),
        Variable(nav.HEADING, EnumType(nav.DIRECTIONS), Owner.SYS),
    ]
    if len(lay.goals) >= 2:
        variables.append(Variable(nav.NEXT_GOAL, IntType(0, len(lay.goals) - 1), Owner.SYS))
    obs_names = [nav.obs_var(o.name) for o in lay.obstacles]
    codes = [{c: c for c in range(n + 1)} for _ in lay.obstacles]
    regions = range(len(lay.region_names)) if lay.belief != "none" else ()
    if lay.belief == "joint":
        beliefs = [{k: f"belief_{lay.region_names[k]}" for k in regions} for _ in lay.obstacles]
    else:
        beliefs = [
            {k: f"belief_{o.name}_{lay.region_names[k]}" for k in regions} for o in lay.obstacles
        ]
    for i, name in enumerate(obs_names):
        variables.append(Variable(name, IntType(0, lay.nv), Owner.ENV))
        if lay.belief == "individual":
            variables.extend(Variable(b, BoolType(), Owner.SYS) for b in beliefs[i].values())
    if lay.belief == "joint" and lay.obstacles:
        variables.extend(Variable(b, BoolType(), Owner.SYS) for b in beliefs[0].values())
    return nav.Encoding(
        tuple(variables),
        tuple(obs_names),
        tuple(codes),
        tuple(lay.nv for _ in lay.obstacles),
        tuple(beliefs),
        order="full",
    )
