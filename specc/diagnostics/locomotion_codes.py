"""The codes of the locomotion stage (``specc.locomotion``, L01xx): code -> (title, long help).
Plain data."""

CODES = {
    "L0101": (
        "too few fine cells",
        """\
The robot block's fine_cells (fine grid cells per coarse cell side) must be at least 2.""",
    ),
    "L0102": (
        "no step lengths",
        """\
The robot block needs at least one step length (metres).""",
    ),
    "L0103": (
        "heading changes do not divide 90 degrees",
        """\
The action games rotate between the four entry sides exactly, so the granularity of the
admissible heading changes (their gcd) must divide 90 degrees, e.g. 22.5 (16 headings) or 18
(20).""",
    ),
    "L0104": (
        "step heights without flat ground",
        """\
step_heights must include 0: every coarse move on flat ground uses it.""",
    ),
    "L0105": (
        "b_safety leaves no room in a coarse cell",
        """\
No fine cell of a coarse cell is b_safety from both side neighbours, so the waypoint has nowhere
to walk. Use larger cells (the map's cell_size), or a smaller b_safety.""",
    ),
    "L0106": (
        "no common entry state",
        """\
The action games are composed: the state in which one coarse move ends must be a start of every
next one (the entry contract, a greatest fixpoint over the entry band). None survives: some move
cannot be completed safely from any entry. Use larger cells, a smaller b_safety, shorter steps,
or more fine cells (a fine cell is also the size of a perturbation).""",
    ),
    "L0107": (
        "the robot cannot turn back within a cell",
        """\
Not raised any more: when no entry state lets the robot turn back within a cell, the
navigation game is told not to ask for it (L0108).""",
    ),
    "L0108": (
        "the navigation game does not offer every move",
        """\
The navigation game is offered only the coarse moves whose action games win inside the shared
entry contract (specc.locomotion.compose.composition): when the U-turn game (leaving a cell
through the side it was entered) wins from no entry state together with the other moves, the
navigation game never reverses within a cell (it may stop, go straight, or turn left or right
into a neighbour). A map whose task needs a reversal (a goal at the end of a dead-end corridor)
is then unrealizable. Larger cells, more fine cells, a smaller b_safety or shorter steps give the
U-turn game room; `specc rom explain` shows the keyframe library it has to work with.""",
    ),
}
