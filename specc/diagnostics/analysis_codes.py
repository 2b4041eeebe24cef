"""The codes of the analyses of what a spec means (``specc.analysis``, E16xx/W16xx):
unrealizable cores, vacuity, well-separation: code -> (title, long help). Plain data."""

CODES = {
    "E1610": (
        "guarantee in an unrealizable core",
        """\
The spec is unrealizable, and this guarantee belongs to a minimal unrealizable core: with all
the assumptions and only the core's guarantees the spec is still unrealizable, and dropping any
one of the core's guarantees makes it realizable. Every guarantee outside the core is innocent of
this conflict (there may be other cores).

A guarantee that the domain blocks generated is shown at the item that made it: a cell of the
map (the robot's moves from it), the map's start symbol, a goal of `task { visit ... }`, an
obstacle whose collision rule takes part. Bookkeeping the system has no freedom in (belief
update, goal order, heading) is never dropped and never part of a core.

To repair: weaken or remove one of the core's guarantees, or strengthen the assumptions (the
environment's freedom) so that the core's guarantees can be met together. `specc why FILE`
prints the core, the assumptions it needs, an explanation on the map and a play of the
environment's winning moves (`--play` lets you try to beat them yourself).""",
    ),
    "W1611": (
        "assumption the unrealizable core needs",
        """\
Shown with an unrealizable core (E1610): the core stays minimal with only these assumptions
(every smaller set of its guarantees is realizable), and the other assumptions play no part in
the conflict. Strengthening one of these assumptions is one way to repair the spec; weakening
one cannot help.""",
    ),
    "W1612": (
        "map cells that confine the robot in an unrealizable core",
        """\
Shown with an unrealizable core (E1610) of a map spec: in the core's game the robot can move
back and forth only among some cells, and these cells of the grid (walls, cells the robot may not
enter, stair cells it cannot pass sideways) close that region. The goal the core names lies
outside it, or the next goal of the visiting order does. `specc why` prints the region and the
goal after the diagnostics; `specc show FILE -o DIR` draws the map.

To repair: open a way (a free cell instead of a wall, stairs along the way the robot must go),
allow the robot onto the cells, or move the goal.""",
    ),
    "W1620": (
        "not well-separated: the system can force the environment to break its assumptions",
        """\
From a reachable state, the system can play so that the environment cannot meet its assumptions
(its safety, when it is left without a legal move, or a liveness `assume always eventually`,
when it is kept from ever holding again), while the system keeps to its own safety guarantees.

A strategy may then win by doing exactly that instead of reaching its goals: on a map, a robot
parks in the only cell next to an obstacle's home, so the obstacle's fairness can never hold and
the robot never has to visit its goals (Maoz and Ringert, "On well-separation of GR(1)
specifications", FSE 2016). The warning shows a play in which the system does so.

Remedies: make the assumption independent of what the system can do (e.g. let the obstacle
reach its home another way), or synthesize with `--non-blocking`, which accepts only strategies
that never take from the environment the possibility to meet its assumptions.""",
    ),
    "W1630": (
        "the environment's initial condition is unsatisfiable",
        """\
No initial state of the environment satisfies the `assume initially` clauses (with the
variables' ranges). The environment loses before the first move, so every such spec is
realizable, vacuously.""",
    ),
    "W1631": (
        "no environment move satisfies the assumptions from the initial states",
        """\
From an initial state, the `assume always` clauses leave the environment no legal first move.
A player with no legal move loses, so the system wins there without doing anything: the spec is
realizable for the wrong reason. Check the assumptions for a contradiction.""",
    ),
    "W1632": (
        "the assumptions cannot be met, even with the system's help",
        """\
No play that starts in an initial state satisfies all the assumptions, whatever both players do:
the environment must break its safety or one of its `assume always eventually` goals. The system
then wins every play without meeting its goals (every strategy is winning). Check the
assumptions: one of them is too strong, or two contradict each other.""",
    ),
    "W1633": (
        "guarantee implied by the others",
        """\
This guarantee follows from the other guarantees (and the assumptions' safety and the
variables' ranges): removing it changes nothing. It may be a leftover, or a sign that another
guarantee says more than you meant.""",
    ),
    "W1634": (
        "guarantee never constrains the system",
        """\
This guarantee holds for every value of the variables allowed by their ranges and the
environment's safety: it never removes a move of the system. A formula that is always true is
often a typo (`->` instead of `&&`, a condition on the wrong variable, a primed variable
missing).""",
    ),
}
