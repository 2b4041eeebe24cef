"""The navigation game of Sec. VI-A/D/E/F: a robot on a grid map, dynamic obstacles seen through a
sensor with occlusion, and a belief abstraction of the obstacles out of sight.

Entry point (specc/CONTRACTS.md): ``navigation_game(domain, name) -> Game``. ``layout(domain)`` gives the
numbering and the precomputed sets the game is built from (for the runtime, the tests and the
simulator); ``BeliefTracker`` is the reference (Python) belief update, identical by construction to
the one the game encodes.

Encoding (chosen for BDD size; documented in the game's ``meta``)
------------------------------------------------------------------
- Cells are numbered by ``GridMap.free_cells()`` (row-major over the non-static cells), ``0..n-1``.
  ``robot`` is an int ``0..n-1`` (log2 n bits instead of row and column ints: fewer bits, and
  every relation below is a table over cells anyway, so arithmetic on rows/cols buys nothing).
- ``action`` in {N, E, S, W, stop} is the move the robot *commits to* for the next turn;
  ``heading`` in {N, E, S, W} is the last direction moved. ``next_goal`` ``0..G-1`` is the GT1/GT2
  memory of the paper (only when there are at least two goals).
- Obstacle ``o``: env int ``obs_o`` over **its own** allowed cells (numbered in the order of the
  free cells), then one more value "NV", not visible (``obstacle_codes``; ``meta.obstacles[i]``
  lists the cells and the NV value). An obstacle confined to one room needs fewer bits and no
  domain constraint for cells it can never be in (``encoding``; bench/NOTES.md has the
  measurement). In the text below, ``obs = x`` means "the code of cell x".
- Belief (``individual``): sys Booleans ``belief_o_R`` per obstacle and region R ("o may be in
  R"); ``joint``: one set ``belief_R`` for all hidden obstacles; ``none``: no belief variables.
  Only regions the obstacle (joint: some obstacle) may enter get a bit; the others' bits would
  be always false (``belief_regions``).

Turn (Mealy, the engine's semantics): in state t the robot is at ``robot`` and has committed
``action``; the environment moves every obstacle and reports ``obs'`` as seen **from the robot's
next cell** ``target(robot, action)`` (= ``robot'``, known to the environment because the action
is committed); then the system sets ``robot' = target(robot, action)`` (forced), picks
``action'`` and ``heading'``, and updates ``next_goal'`` and the belief. So in every state the
observation is relative to the robot's current cell.

Robot (guarantees): one cell per turn in the direction of ``action`` or stays (``stop``); never
into static cells, out of the map, or ``map.forbidden``; **stairs**: a stair cell (direction d) is
entered and left only by moving along its axis (d or the opposite); sideways moves onto, off or on
a stair are not allowed; stopping on a stair is allowed.

Obstacle assumptions (Sec. VI-A), per obstacle with allowed cells A = free - obstacle.forbidden:
(1) never moves onto the robot when the robot stands still (``action = stop -> obs' != robot``);
(2) at most ``speed`` steps per turn in the 4- or 8-neighbourhood, through A (staying allowed);
(3) fairness, below; (4) never into static, out-of-map or forbidden cells; (5) observation
consistency: a reported cell is visible from the robot's next cell; "NV" only if some cell the
obstacle can reach is hidden; a reappearing obstacle comes from where it could be (the belief).

Safety guarantees: no collision (``robot' != obs'``) and no swap
(``not (obs = robot' and obs' = robot)``). Both are exact: the cell the robot enters is always
visible from itself, and a swap partner is a 4-neighbour, always visible (``range >= 1``).

Belief (Sec. VI-E) is **system-owned bookkeeping**, a deterministic function
``b' = f(robot, action, obs, b, obs')`` written as guarantees. The system has no freedom in it, so
the game is exact about it; a mistake in ``f`` can only make the system lose (the environment's
moves do not depend on how the system books them), never let the system win vacuously, which an
environment-owned belief with a deterministic assumption could (an inconsistent assumption is a
dead end for the environment). ``f``, with H(b, p) = cells(b) - V(p) the hidden cells the obstacle
may be in, c = robot', V(x) the cells visible from x, N_s the speed-step neighbourhood:

- visible -> visible: obs' in N_s(obs) and V(c);
- visible -> belief: b'_R iff N_s(obs) meets R - V(c);
- belief -> belief: b'_R iff N_s(H(b, robot)) meets R - V(c);
- belief -> visible: obs' in N_s(H(b, robot)) and V(c);
- visible: b' = {} (individual). Joint: b'_R iff some obstacle hidden next could be in R by the
  rules above (from its own observation or from the joint belief).

Invariant (tested by simulation): a hidden obstacle's true cell is in H(b, robot).
``none``: H = A - V(robot), i.e. a hidden obstacle may be in any non-visible cell.

Fairness (one env liveness, ``GF out_of_way``): *all* obstacles are at the same time provably out
of the way: none can reach, in its next move, the robot's cell nor any cell the robot could move
to. Visible obstacle: exact (``N_s(obs)`` misses the robot's closed neighbourhood). Hidden: only
when no hidden allowed cell can reach that neighbourhood (a fact about the map and the robot's
cell, not about the belief, so the assumption means the same in every belief mode and implies
that the *true* obstacles are out of the way). One conjunctive liveness rather than one per
obstacle: with one per obstacle two obstacles can take turns blocking the robot forever while
each is out of the way infinitely often (the 6x6 two-obstacle map is unrealizable that
way). Not trivially satisfiable: blocking forever, or lurking hidden next to the robot
forever, violates it; not too strong: obstacles that go about their business in open space meet
it, and the tests check that the system cannot falsify it (an unreachable goal is
unrealizable). With it the robot can always wait (standing still is safe by assumption 1) and
advance one cell whenever the obstacles are out of the way.

When belief matters: with 4-neighbour obstacle moves (speed 1) and ``range >= 2`` every cell from
which an obstacle can reach the robot's next cell is a neighbour of that cell and is always
visible, so a hidden obstacle never threatens the next move; belief then only sharpens the
environment's reappearance moves (liveness). With 8-neighbour moves, speed 2 or range 1, hidden
obstacles behind corners do threaten the next move and belief makes moves safe that the
baseline must refuse (Fig. 16; ``specs/nav_occlusion.spec``).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from specc.diagnostics import Diagnostic, SpeccError
from specc.domain.model import DELTAS, DIRECTIONS, DomainSpec
from specc.domain.visibility import visibility_table
from specc.ir import (
    DEFINITION,
    FALSE,
    REQUIREMENT,
    TRUE,
    WORLD,
    And,
    BoolType,
    Clause,
    Cmp,
    Const,
    EnumType,
    Game,
    Iff,
    Implies,
    IntType,
    Not,
    Origin,
    Owner,
    Var,
    Variable,
    conj,
    disj,
)

ACTIONS = ("N", "E", "S", "W", "stop")
STOP = 4
# the navigation game's own variables (obstacles and beliefs are named per obstacle/region)
ROBOT, ACTION, HEADING, NEXT_GOAL = "robot", "action", "heading", "next_goal"
OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
BELIEF_MODES = ("individual", "joint", "none")

VISIBILITY_RULE = (
    "q visible from p iff metric(p,q) <= range and (no occlusion or the closed segment between "
    "cell centres meets no static cell's interior and passes through no grid vertex where two "
    "static cells meet diagonally on opposite sides of it)"
)


def _err(code: str, msg: str, span=None, help: str = "") -> SpeccError:
    return SpeccError(Diagnostic(code, msg, span, help), exit_code=1)


# ---------------------------------------------------------------------------------------------
# Layout: numbering and precomputed sets
# ---------------------------------------------------------------------------------------------


@dataclass
class ObstacleLayout:
    name: str
    speed: int
    neighbourhood: int
    allowed: frozenset  # of cell index
    reach: dict  # cell index -> frozenset of cell indices reachable in one move (incl. itself)
    start: int | None


@dataclass
class Layout:
    cells: list  # index -> Cell
    index: dict  # Cell -> index
    nv: int  # the "not visible" code of obstacle variables
    robot_allowed: frozenset
    vis: dict  # index -> frozenset of visible indices
    moves: dict  # index -> {action index: target index} (valid actions only, stop included)
    region_names: tuple
    region_cells: tuple  # frozenset of indices per region
    obstacles: list  # ObstacleLayout
    goals: list  # [(name, frozenset of indices)]
    belief: str
    robot_start: int | None

    def closed_nbhd(self, p: int) -> frozenset:
        return frozenset(self.moves[p].values())

    def reach_set(self, ob: ObstacleLayout, cells) -> frozenset:
        out = set()
        for x in cells:
            out |= ob.reach[x]
        return frozenset(out)

    def hidden(self, p: int) -> frozenset:
        return frozenset(range(len(self.cells))) - self.vis[p]


def _robot_moves(domain: DomainSpec, cells, index, robot_allowed) -> dict:
    g = domain.map
    stairs = dict(g.stairs)
    moves = {}
    for i, (r, c) in enumerate(cells):
        m = {STOP: i}
        if i in robot_allowed:
            for a, d in enumerate(DIRECTIONS):
                q = (r + DELTAS[d][0], c + DELTAS[d][1])
                j = index.get(q)
                if j is None or j not in robot_allowed:
                    continue
                if (r, c) in stairs and d not in (stairs[(r, c)], OPPOSITE[stairs[(r, c)]]):
                    continue
                if q in stairs and d not in (stairs[q], OPPOSITE[stairs[q]]):
                    continue
                m[a] = j
        moves[i] = m
    return moves


def _obstacle_reach(grid, index, allowed, speed, nbhd) -> dict:
    if nbhd == 4:
        steps = list(DELTAS.values())
    else:
        steps = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if (dr, dc) != (0, 0)]
    cells = {i: c for c, i in index.items()}
    reach = {}
    for i in allowed:
        seen = {i}
        frontier = deque([(i, 0)])
        while frontier:
            x, d = frontier.popleft()
            if d == speed:
                continue
            r, c = cells[x]
            for dr, dc in steps:
                j = index.get((r + dr, c + dc))
                if j is not None and j in allowed and j not in seen:
                    seen.add(j)
                    frontier.append((j, d + 1))
        reach[i] = frozenset(seen)
    return reach


def layout(domain: DomainSpec) -> Layout:
    """Validate the domain and compute the numbering and the sets the game is built from."""
    g = domain.map
    if g is None:
        raise _err("E0861", "a navigation game needs a map")
    if domain.sensor is None and domain.obstacles:
        raise _err(
            "E0862",
            "dynamic obstacles need a sensor block (range, metric, occlusion)",
            help="add e.g. `sensor { range 2 metric chebyshev occlusion on }`",
        )
    sensor = domain.sensor
    if sensor is not None and sensor.range < 1:
        raise _err(
            "E0863",
            f"sensor range {sensor.range} is below 1",
            sensor.span,
            help="the game needs the robot to see its 4-neighbours (range >= 1)",
        )
    cells = g.free_cells()
    if not cells:
        raise _err("E0864", "the map has no free cell", g.span)
    index = {c: i for i, c in enumerate(cells)}
    n = len(cells)
    for c in g.forbidden:
        if c not in index:
            raise _err("E0865", f"forbidden cell {c} is not a free cell of the map", g.span)
    robot_allowed = frozenset(index[c] for c in cells if c not in g.forbidden)
    if not robot_allowed:
        raise _err("E0864", "every free cell is forbidden to the robot", g.span)
    if sensor is not None:
        table = visibility_table(g, sensor)
        vis = {index[p]: frozenset(index[q] for q in vs) for p, vs in table.items()}
    else:
        vis = {i: frozenset(range(n)) for i in range(n)}
    moves = _robot_moves(domain, cells, index, robot_allowed)
    belief = domain.task.belief if domain.task is not None else "individual"
    if belief not in BELIEF_MODES:
        raise _err(
            "E0866",
            f"unknown belief mode {belief!r}",
            domain.task.span if domain.task else None,
            help="use individual, joint or none",
        )
    obstacles = []
    names = set()
    for ob in domain.obstacles:
        if ob.name in names:
            raise _err("E0867", f"obstacle {ob.name!r} declared twice", ob.span)
        names.add(ob.name)
        if ob.neighbourhood not in (4, 8):
            raise _err("E0868", f"obstacle {ob.name!r}: neighbourhood must be 4 or 8", ob.span)
        if ob.speed < 1:
            raise _err("E0868", f"obstacle {ob.name!r}: speed must be at least 1", ob.span)
        allowed = frozenset(index[c] for c in cells if c not in ob.forbidden)
        if not allowed:
            raise _err("E0869", f"obstacle {ob.name!r} has no allowed cell", ob.span)
        start = None
        if ob.start is not None:
            if ob.start not in index or index[ob.start] not in allowed:
                raise _err(
                    "E0870",
                    f"obstacle {ob.name!r} starts on {ob.start}, which is not a cell it may occupy",
                    ob.span,
                )
            start = index[ob.start]
        reach = _obstacle_reach(g, index, allowed, ob.speed, ob.neighbourhood)
        obstacles.append(ObstacleLayout(ob.name, ob.speed, ob.neighbourhood, allowed, reach, start))
    region_names: tuple = ()
    region_cells: tuple = ()
    if obstacles and belief != "none":
        regs = domain.regions
        if regs is None:
            raise _err(
                "E0871",
                f"belief {belief!r} needs a regions block",
                domain.task.span if domain.task else None,
                help="partition the free cells into belief regions, or use `belief none`",
            )
        seen: dict = {}
        rc = []
        for name, cs in zip(regs.names, regs.cells):
            idx = set()
            for c in cs:
                if c not in index:
                    raise _err("E0872", f"region {name!r}: cell {c} is not a free cell", regs.span)
                if c in seen:
                    raise _err(
                        "E0873",
                        f"cell {c} is in regions {seen[c]!r} and {name!r}",
                        regs.span,
                        help="belief regions must be disjoint",
                    )
                seen[c] = name
                idx.add(index[c])
            rc.append(frozenset(idx))
        every = set().union(*(o.allowed for o in obstacles))
        missing = sorted(cells[i] for i in every if cells[i] not in seen)
        if missing:
            raise _err(
                "E0874",
                f"belief regions do not cover cells {missing[:6]}"
                + (" ..." if len(missing) > 6 else ""),
                regs.span,
                help="every cell an obstacle may occupy must be in some region "
                "(otherwise a hidden obstacle could be where no belief bit says)",
            )
        region_names = tuple(regs.names)
        region_cells = tuple(rc)
    goals = []
    if domain.task is not None:
        for gname in domain.task.goals:
            try:
                gc = g.goal(gname)
            except KeyError:
                raise _err(
                    "E0875", f"task goal {gname!r} is not a goal of the map", domain.task.span
                ) from None
            idx = frozenset(index[c] for c in gc if c in index and index[c] in robot_allowed)
            if not idx:
                raise _err(
                    "E0876", f"goal {gname!r} has no cell the robot may enter", domain.task.span
                )
            goals.append((gname, idx))
    robot_start = None
    if g.start is not None:
        if g.start not in index or index[g.start] not in robot_allowed:
            raise _err("E0877", f"robot start {g.start} is not a cell the robot may occupy", g.span)
        robot_start = index[g.start]
    return Layout(
        cells,
        index,
        n,
        robot_allowed,
        vis,
        moves,
        region_names,
        region_cells,
        obstacles,
        goals,
        belief,
        robot_start,
    )


# ---------------------------------------------------------------------------------------------
# Expression helpers
# ---------------------------------------------------------------------------------------------


def _eq(name: str, value: int, primed: bool = False):
    return Cmp("==", Var(name, primed), Const(value))


def in_set(name: str, values, lo: int, hi: int, primed: bool = False):
    """``name in values`` for an int variable over lo..hi, as a union of intervals (or the
    negation of the complement's, whichever is shorter)."""
    vals = sorted(set(v for v in values if lo <= v <= hi))
    if not vals:
        return FALSE
    if len(vals) == hi - lo + 1:
        return TRUE

    def runs(vs):
        out = []
        for v in vs:
            if out and out[-1][1] == v - 1:
                out[-1][1] = v
            else:
                out.append([v, v])
        return out

    def expr(rs):
        parts = []
        x = Var(name, primed)
        for a, b in rs:
            if a == b:
                parts.append(Cmp("==", x, Const(a)))
            elif a == lo and b == hi:
                parts.append(TRUE)
            elif a == lo:
                parts.append(Cmp("<=", x, Const(b)))
            elif b == hi:
                parts.append(Cmp(">=", x, Const(a)))
            else:
                parts.append(And((Cmp(">=", x, Const(a)), Cmp("<=", x, Const(b)))))
        return disj(parts)

    pos = runs(vals)
    comp = sorted(set(range(lo, hi + 1)) - set(vals))
    neg = runs(comp)
    if len(neg) < len(pos):
        return Not(expr(neg))
    return expr(pos)


def vars_equal(a: str, ap: bool, b: str, bp: bool, values):
    """``a == b`` over the common ``values`` of two int/enum variables, value by value (small
    cubes; avoids relying on the bit-blaster's vector equality)."""
    return disj([And((_eq(a, v, ap), _eq(b, v, bp))) for v in values])


def _b(name: str, primed: bool = False):
    return Var(name, primed)


# ---------------------------------------------------------------------------------------------
# The game
# ---------------------------------------------------------------------------------------------


def obs_var(ob_name: str) -> str:
    return f"obs_{ob_name}"


def belief_regions(lay: Layout, ob_index: int | None) -> list:
    """Indices of the regions with a belief bit: those obstacle ``ob_index`` (individual) or
    some obstacle (joint) may enter. A region no obstacle can enter would have a bit that is
    always false: leaving it out keeps the game's meaning and saves a state bit."""
    if lay.belief == "none" or not lay.obstacles:
        return []
    obs = lay.obstacles if ob_index is None else [lay.obstacles[ob_index]]
    return [k for k, cs in enumerate(lay.region_cells) if any(cs & o.allowed for o in obs)]


def belief_vars(lay: Layout, ob_index: int | None) -> list:
    """Names of the belief Booleans of obstacle ``ob_index`` (individual) or the joint ones
    (``ob_index`` None), one per region of ``belief_regions``."""
    if lay.belief == "joint":
        return [f"belief_{lay.region_names[k]}" for k in belief_regions(lay, None)]
    if lay.belief == "none" or not lay.obstacles:
        return []
    ob = lay.obstacles[ob_index]
    return [f"belief_{ob.name}_{lay.region_names[k]}" for k in belief_regions(lay, ob_index)]


def obstacle_codes(lay: Layout, ob_index: int) -> dict:
    """Cell index -> value of ``obs_<name>``: the obstacle's own allowed cells numbered in the
    order of ``lay.cells``, then "not visible" (``lay.nv`` maps to ``len(allowed)``). Fewer values
    than the free cells when the obstacle is confined (fewer bits, smaller domain constraints);
    the same numbering as the robot's when it may go anywhere."""
    ob = lay.obstacles[ob_index]
    code = {c: k for k, c in enumerate(sorted(ob.allowed))}
    code[lay.nv] = len(ob.allowed)
    return code


# What each kind of generated clause is, in the spec's terms (specc.ir.origin): the block and
# the item that make it, its role, and what it says ({name}: the obstacle or goal, {cell}: the
# cell it is about). Cores and reports read these (specc.analysis).
_R, _W, _D = REQUIREMENT, WORLD, DEFINITION
ORIGINS = {
    "robot_moves": ("map", "cell", _W, "the robot moves one cell from {cell}"),
    "valid_actions": ("map", "cell", _W, "the robot commits only to moves possible from {cell}"),
    "robot_cells": ("map", "grid", _W, "the robot stays on cells it may enter"),
    "heading": ("map", "grid", _D, "the heading follows the moves"),
    "offered_moves": (
        "robot",
        "robot",
        _W,
        "the robot asks only for moves its action games execute ({name})",
    ),
    "robot_start": ("map", "start", _R, "the robot starts on the start cell"),
    "start_allowed": ("map", "grid", _W, "the robot starts on a cell it may enter"),
    "start_standing": ("map", "start", _W, "the robot starts standing"),
    "first_goal": ("task", "visit", _D, "the visits start with the first goal"),
    "goal_memory": ("task", "visit", _D, "after goal {name} the next goal in the order is due"),
    "visit": ("task", "visit", _R, "the robot visits goal {name} infinitely often"),
    "joint_belief": ("regions", "belief", _D, "the initial belief"),
    "belief_update": ("regions", "belief", _D, "the belief update"),
    "fairness": (
        "obstacle",
        "fairness",
        _R,
        "the obstacles are out of the robot's way infinitely often",
    ),
    "initial_observation": ("obstacle", "start", _D, "the initial observation"),
    "obstacle_cells": ("obstacle", "forbidden", _R, "{name} stays on its allowed cells"),
    "observation": (
        "sensor",
        "range",
        _R,
        "{name} is reported only where the sensor sees from {cell}",
    ),
    "no_run_in": ("obstacle", "moves", _R, "{name} never moves onto the standing robot"),
    "obstacle_moves": ("obstacle", "moves", _R, "{name} moves at most its speed from {cell}"),
    "can_hide": ("sensor", "range", _R, "{name} hides only where it can"),
    "reappears_hidden": ("sensor", "range", _R, "{name} reappears near where it hid"),
    "cannot_stay_hidden": ("sensor", "range", _R, "{name} cannot stay hidden"),
    "reappears_belief": ("regions", "belief", _R, "{name} reappears from its belief"),
    "stays_hidden": ("regions", "belief", _R, "{name} stays hidden only where it can"),
    "no_collision": ("obstacle", "collision", _R, "the robot never collides with {name}"),
    "no_swap": ("obstacle", "collision", _R, "the robot never swaps cells with {name}"),
    "obstacle_start": ("obstacle", "start", _R, "{name} starts where its block says"),
}


def origin(kind: str, name: str = "", cell=None) -> Origin:
    block, item, role, text = ORIGINS[kind]
    where = f"({cell[0]}, {cell[1]})" if cell is not None else ""
    return Origin(block, item, name, cell, role, text.format(name=name, cell=where), kind)


RELATIVE = ("straight", "right", "back", "left")  # exit direction - heading, quarter turns


def navigation_game(domain: DomainSpec, name: str, barred: tuple = ()) -> Game:
    """``barred``: (relative move, height change) pairs (moves named as in ``RELATIVE``) the
    robot must not ask for after moving in a direction: its action games cannot execute them
    (``specc.locomotion.compose.barred_moves`` decides)."""
    lay = layout(domain)
    return build_game(lay, name, domain, barred=barred)


def navigation_variables(domain: DomainSpec, name: str) -> tuple:
    """The variables of ``navigation_game(domain, name)``, in its order, without building its
    clauses (``specc check`` only needs the names and types in scope; on big maps the clauses
    are most of the lowering time). Raises the same diagnostics as ``layout``."""
    return encoding(layout(domain)).variables


@dataclass(frozen=True)
class Encoding:
    """How the game's state is spelled in variables: the variables in the game's order, and
    per obstacle its variable, its cell codes ({cell index: code}, the NV value included), its
    NV code and its belief bits ({region index: name}). ``order`` names the variable order (the
    game's ``meta["var_order"]``)."""

    variables: tuple
    obs_names: tuple
    codes: tuple
    nvs: tuple
    beliefs: tuple
    order: str = "robot_first"


def encoding(lay: Layout) -> Encoding:
    """The compact encoding: each obstacle numbered over its own allowed cells
    (``obstacle_codes``), belief bits only for regions it may enter (``belief_regions``);
    the goal memory, the robot, the obstacles (most cells first), the beliefs."""
    n = len(lay.cells)
    nv = lay.nv
    R, A, H, G = ROBOT, ACTION, HEADING, NEXT_GOAL
    # The goal memory first: every fixpoint iterate is split by the goal being pursued, and
    # below it each half is a function of the cells alone (bench/NOTES.md).
    variables = [
        Variable(R, IntType(0, n - 1), Owner.SYS),
        Variable(A, EnumType(ACTIONS), Owner.SYS),
        Variable(H, EnumType(DIRECTIONS), Owner.SYS),
    ]
    ngoals = len(lay.goals)
    if ngoals >= 2:
        variables = [Variable(G, IntType(0, ngoals - 1), Owner.SYS)] + variables
    obs_names = [obs_var(o.name) for o in lay.obstacles]
    codes = [obstacle_codes(lay, i) for i in range(len(lay.obstacles))]
    nvs = [codes[i][nv] for i in range(len(lay.obstacles))]

    def bnames(i):
        if lay.belief == "none":
            return {}
        ob = lay.obstacles[i]
        regions = belief_regions(lay, None if lay.belief == "joint" else i)
        if lay.belief == "joint":
            return {k: f"belief_{lay.region_names[k]}" for k in regions}
        return {k: f"belief_{ob.name}_{lay.region_names[k]}" for k in regions}

    bnames_per = [bnames(i) for i in range(len(lay.obstacles))]
    # obstacles with more cells first (bench/NOTES.md); ties keep the declaration order
    obs_order = sorted(range(len(lay.obstacles)), key=lambda i: -len(lay.obstacles[i].allowed))
    for i in obs_order:
        variables.append(Variable(obs_names[i], IntType(0, nvs[i]), Owner.ENV))
        if lay.belief == "individual":
            variables.extend(Variable(b, BoolType(), Owner.SYS) for b in bnames_per[i].values())
    if lay.belief == "joint" and lay.obstacles:
        # joint bits in the order of the first obstacle that may enter the region, as the
        # individual bits are (so the two modes differ in meaning, not in variable order)
        def first(k):
            return min(
                r for r, i in enumerate(obs_order) if lay.region_cells[k] & lay.obstacles[i].allowed
            )

        for k in sorted(bnames_per[0], key=lambda k: (first(k), k)):
            variables.append(Variable(bnames_per[0][k], BoolType(), Owner.SYS))

    def group(v):  # the robot's variables, then the obstacles, then the beliefs
        return 1 if v.name.startswith("obs_") else 2 if v.name.startswith("belief_") else 0

    variables = sorted(variables, key=group)  # stable: declaration order inside a group
    return Encoding(tuple(variables), tuple(obs_names), tuple(codes), tuple(nvs), tuple(bnames_per))


def build_game(
    lay: Layout,
    name: str,
    domain: DomainSpec | None = None,
    enc: Encoding | None = None,
    barred: tuple = (),
) -> Game:
    """The navigation game of ``lay`` in the encoding ``enc`` (default: ``encoding(lay)``; any
    encoding of the same state describes the same game). ``barred``: (relative move, height
    change) pairs never asked for after moving in direction ``heading`` (a stop keeps the
    heading, so it holds after stops too); with ``("back", 0.0)`` the robot never reverses
    within a flat cell."""
    if enc is None:
        enc = encoding(lay)
    n = len(lay.cells)
    nv = lay.nv
    R, A, H, G = ROBOT, ACTION, HEADING, NEXT_GOAL
    variables, obs_names, codes, nvs, bnames_per = (
        enc.variables,
        enc.obs_names,
        enc.codes,
        enc.nvs,
        enc.beliefs,
    )
    ngoals = len(lay.goals)

    def oin(i, cells, primed=False):
        """obs_i in cells (cell indices, ``nv`` for not visible; cells it cannot occupy are
        dropped: its domain constraint already excludes them)."""
        cd = codes[i]
        return in_set(obs_names[i], {cd[c] for c in cells if c in cd}, 0, nvs[i], primed)

    def oeq(i, cell, primed=False):
        return _eq(obs_names[i], codes[i][cell], primed)

    env_init, sys_init, env_safety, sys_safety, env_live, sys_live = [], [], [], [], [], []

    def cl(lst, expr, label, kind, name="", cell=None):
        lst.append(Clause(expr, None, label, origin(kind, name, cell)))

    rob_in = lambda s, primed=False: in_set(R, s, 0, n - 1, primed)  # noqa: E731

    # --- robot -------------------------------------------------------------------------------
    allowed_actions = {p: sorted(lay.moves[p]) for p in range(n)}
    act_in = lambda s, primed=False: in_set(A, s, 0, len(ACTIONS) - 1, primed)  # noqa: E731
    for p in sorted(lay.robot_allowed):
        m = lay.moves[p]
        parts = [Implies(_eq(A, a), _eq(R, q, True)) for a, q in sorted(m.items())]
        cl(
            sys_safety,
            Implies(_eq(R, p), conj([act_in(m)] + parts)),
            f"move from cell {lay.cells[p]}",
            "robot_moves",
            cell=lay.cells[p],
        )
    # next action valid in the next cell; robot stays in allowed cells
    cl(sys_safety, rob_in(lay.robot_allowed, True), "robot stays in allowed cells", "robot_cells")
    for p in sorted(lay.robot_allowed):
        if len(allowed_actions[p]) < len(ACTIONS):
            cl(
                sys_safety,
                Implies(_eq(R, p, True), act_in(allowed_actions[p], True)),
                f"valid actions in {lay.cells[p]}",
                "valid_actions",
                cell=lay.cells[p],
            )
    cl(
        sys_safety,
        conj(
            [Implies(_eq(A, STOP), vars_equal(H, True, H, False, range(4)))]
            + [Implies(_eq(A, a), _eq(H, a, True)) for a in range(4)]
        ),
        "heading",
        "heading",
    )
    bar = {(t, round(float(dz), 6)) for t, dz in barred}
    if bar:
        if domain is None or domain.map is None:
            raise ValueError("barred moves need the map's heights")
        mp = domain.map
        for p in sorted(lay.robot_allowed):
            here = mp.height(lay.cells[p])
            parts = []
            for h in range(4):
                no = [
                    a
                    for a, q in sorted(lay.moves[p].items())
                    if a != STOP
                    and (RELATIVE[(a - h) % 4], round(mp.height(lay.cells[q]) - here, 6)) in bar
                ]
                if no:
                    parts.append(Implies(_eq(H, h, True), Not(act_in(no, True))))
            if parts:
                cl(
                    sys_safety,
                    Implies(_eq(R, p, True), conj(parts)),
                    f"only moves the action games execute from {lay.cells[p]}",
                    "offered_moves",
                    name="no " + ", ".join(f"{t} {dz:+g} m" for t, dz in sorted(bar)),
                    cell=lay.cells[p],
                )
    # init
    if lay.robot_start is not None:
        cl(sys_init, _eq(R, lay.robot_start), "robot start", "robot_start")
    cl(sys_init, rob_in(lay.robot_allowed), "robot starts in an allowed cell", "start_allowed")
    cl(sys_init, _eq(A, STOP), "robot starts standing", "start_standing")

    # --- goals (GT1/GT2 scheme) ----------------------------------------------------------------
    if ngoals >= 2:
        cl(sys_init, _eq(G, 0), "first goal first", "first_goal")
        for k, (gname, gcells) in enumerate(lay.goals):
            at = rob_in(gcells)
            cl(
                sys_safety,
                Implies(
                    _eq(G, k),
                    conj(
                        [
                            Implies(at, _eq(G, (k + 1) % ngoals, True)),
                            Implies(Not(at), _eq(G, k, True)),
                        ]
                    ),
                ),
                f"goal memory {gname}",
                "goal_memory",
                name=gname,
            )
            cl(sys_live, And((_eq(G, k), at)), f"visit {gname}", "visit", name=gname)
    elif ngoals == 1:
        cl(
            sys_live,
            rob_in(lay.goals[0][1]),
            f"visit {lay.goals[0][0]}",
            "visit",
            name=lay.goals[0][0],
        )

    # --- obstacles -----------------------------------------------------------------------------
    # target(p, a) = robot' ; group (p, a) pairs by target cell.
    by_target: dict = {}
    for p in sorted(lay.robot_allowed):
        for a, q in sorted(lay.moves[p].items()):
            by_target.setdefault(q, []).append((p, a))

    def at_pa(p, a):
        return And((_eq(R, p), _eq(A, a)))

    def target_is(c):
        return disj([at_pa(p, a) for p, a in by_target[c]])

    hidden_of = {p: lay.hidden(p) for p in range(n)}

    for i, ob in enumerate(lay.obstacles):
        obs_in = lambda s, primed=False, i=i: oin(i, s, primed)  # noqa: E731
        NVe = lambda primed=False, i=i: oeq(i, nv, primed)  # noqa: E731
        bn = bnames_per[i]
        A_i = ob.allowed
        # (4) domain: allowed cells or NV (with the obstacle's own numbering, its domain)
        cl(
            env_safety,
            obs_in(set(A_i) | {nv}, True),
            f"{ob.name} stays in its allowed cells",
            "obstacle_cells",
            name=ob.name,
        )
        # (5) observation relative to the robot's next cell
        for c in sorted(by_target):
            vis_c = (lay.vis[c] & A_i) | {nv}
            cl(
                env_safety,
                Implies(target_is(c), obs_in(vis_c, True)),
                f"{ob.name} seen from {lay.cells[c]}",
                "observation",
                name=ob.name,
                cell=lay.cells[c],
            )
        # (1) never onto a standing robot
        cl(
            env_safety,
            Implies(
                _eq(A, STOP), Not(disj([And((oeq(i, x, True), _eq(R, x))) for x in sorted(A_i)]))
            ),
            f"{ob.name} does not run into a standing robot",
            "no_run_in",
            name=ob.name,
        )
        # (2) visible moves
        for o in sorted(A_i):
            cl(
                env_safety,
                Implies(oeq(i, o), obs_in(set(ob.reach[o]) | {nv}, True)),
                f"{ob.name} moves from {lay.cells[o]}",
                "obstacle_moves",
                name=ob.name,
                cell=lay.cells[o],
            )
        # visible -> hidden only if a reachable cell is hidden from the target
        for c in sorted(by_target):
            can_hide = {o for o in A_i if ob.reach[o] - lay.vis[c]}
            cl(
                env_safety,
                Implies(And((target_is(c), NVe(True))), obs_in(can_hide | {nv})),
                f"{ob.name} can hide from {lay.cells[c]}",
                "can_hide",
                name=ob.name,
                cell=lay.cells[c],
            )
        # hidden -> visible / hidden -> hidden, from the belief (or any hidden cell)
        if lay.belief == "none" or not bn:
            for p in sorted(lay.robot_allowed):
                H_p = hidden_of[p] & A_i
                reach = lay.reach_set(ob, H_p)
                cl(
                    env_safety,
                    Implies(And((_eq(R, p), NVe())), obs_in(set(reach) | {nv}, True)),
                    f"{ob.name} reappears near a hidden cell of {lay.cells[p]}",
                    "reappears_hidden",
                    name=ob.name,
                    cell=lay.cells[p],
                )
                for a, c in sorted(lay.moves[p].items()):
                    if not (reach - lay.vis[c]):
                        cl(
                            env_safety,
                            Implies(And((at_pa(p, a), NVe())), Not(NVe(True))),
                            f"{ob.name} cannot stay hidden ({lay.cells[p]}, {ACTIONS[a]})",
                            "cannot_stay_hidden",
                            name=ob.name,
                            cell=lay.cells[p],
                        )
        else:
            for p in sorted(lay.robot_allowed):
                Hk = {k: lay.region_cells[k] & A_i & hidden_of[p] for k in bn}
                reach_k = {k: lay.reach_set(ob, h) for k, h in Hk.items()}
                # belief -> visible
                alts = [NVe(True)]
                for k, b in bn.items():
                    if reach_k[k]:
                        alts.append(And((_b(b), obs_in(reach_k[k], True))))
                cl(
                    env_safety,
                    Implies(And((_eq(R, p), NVe())), disj(alts)),
                    f"{ob.name} reappears from its belief near {lay.cells[p]}",
                    "reappears_belief",
                    name=ob.name,
                    cell=lay.cells[p],
                )
                # belief -> belief needs an escape
                for a, c in sorted(lay.moves[p].items()):
                    esc = [_b(b) for k, b in bn.items() if reach_k[k] - lay.vis[c]]
                    cl(
                        env_safety,
                        Implies(And((at_pa(p, a), NVe(), NVe(True))), disj(esc)),
                        f"{ob.name} stays hidden only where it can ({lay.cells[p]}, {ACTIONS[a]})",
                        "stays_hidden",
                        name=ob.name,
                        cell=lay.cells[p],
                    )
        # safety guarantees
        cl(
            sys_safety,
            Not(disj([And((_eq(R, x, True), oeq(i, x, True))) for x in sorted(A_i)])),
            f"no collision with {ob.name}",
            "no_collision",
            name=ob.name,
        )
        # swap: obs = robot' and obs' = robot; robot' = target(robot, action) by the move
        # guarantee, so it is written per (robot, action) (small cubes instead of a comparison
        # of robot' with obs across the whole variable order)
        swaps = []
        for p in sorted(lay.robot_allowed & A_i):
            parts = [
                Implies(_eq(A, a), Not(And((oeq(i, c), oeq(i, p, True)))))
                for a, c in sorted(lay.moves[p].items())
                if a != STOP and c in A_i
            ]
            if parts:
                swaps.append(Implies(_eq(R, p), conj(parts)))
        cl(sys_safety, conj(swaps), f"no swap with {ob.name}", "no_swap", name=ob.name)
        # init
        _obstacle_init(lay, i, ob, obs_in, NVe, bn, env_init, sys_init, cl)

    if lay.belief == "joint" and lay.obstacles:
        _joint_init(
            lay,
            [lambda primed=False, i=i: oeq(i, nv, primed) for i in range(len(lay.obstacles))],
            bnames_per[0],
            sys_init,
            cl,
        )

    # --- fairness: all obstacles out of the way at the same time, infinitely often -------------
    if lay.obstacles:
        alts = []
        for p in sorted(lay.robot_allowed):
            cn = lay.closed_nbhd(p)
            per = []
            for i, ob in enumerate(lay.obstacles):
                far = {o for o in ob.allowed if not (ob.reach[o] & cn)}
                if not (lay.reach_set(ob, hidden_of[p] & ob.allowed) & cn):
                    far.add(nv)
                per.append(oin(i, far))
            alts.append(And((_eq(R, p), conj(per))))
        cl(env_live, disj(alts), "the obstacles eventually get out of the way", "fairness")

    # --- belief update (system bookkeeping) ---------------------------------------------------
    if lay.belief == "individual":
        for i in range(len(lay.obstacles)):
            _belief_update(lay, [i], bnames_per[i], oin, oeq, sys_safety, cl, hidden_of)
    elif lay.belief == "joint" and lay.obstacles:
        _belief_update(
            lay, list(range(len(lay.obstacles))), bnames_per[0], oin, oeq, sys_safety, cl, hidden_of
        )

    meta = {
        "generator": "specc.domain.navigation",
        "var_order": enc.order,
        "belief": lay.belief,
        "cells": [list(c) for c in lay.cells],
        "actions": list(ACTIONS),
        "regions": {
            nm: sorted(lay.cells[x] for x in cs)
            for nm, cs in zip(lay.region_names, lay.region_cells)
        },
        "obstacles": [
            {
                "name": o.name,
                "speed": o.speed,
                "neighbourhood": o.neighbourhood,
                "start": (list(lay.cells[o.start]) if o.start is not None else None),
                "variable": obs_names[i],
                "cells": [
                    list(lay.cells[x])
                    for x, _ in sorted((x, k) for x, k in codes[i].items() if x != nv)
                ],
                "not_visible": nvs[i],
            }
            for i, o in enumerate(lay.obstacles)
        ],
        "goals": [[gname, sorted(list(lay.cells[x]) for x in cs)] for gname, cs in lay.goals],
        "visibility_rule": VISIBILITY_RULE,
        "encoding": "robot: index into the row-major list of free cells (meta.cells); "
        "obs_<name>: index into that obstacle's own cells (meta.obstacles[i].cells), "
        "its not_visible value: out of sight; action: committed move of the next "
        "turn; belief bits only for regions the obstacle(s) may enter",
        "fairness": "GF out_of_way: the obstacle provably cannot reach the robot's closed "
        "neighbourhood in its next move",
    }
    if domain is not None and domain.map is not None:
        meta["map"] = {
            "name": domain.map.name,
            "rows": domain.map.rows,
            "cols": domain.map.cols,
            "cell_size": domain.map.cell_size,
        }
        if domain.sensor is not None:
            meta["sensor"] = {
                "range": domain.sensor.range,
                "metric": domain.sensor.metric,
                "occlusion": domain.sensor.occlusion,
            }
    meta["regions"] = {k: [list(c) for c in v] for k, v in meta["regions"].items()}
    if barred:  # moves the action games cannot execute (specc.locomotion.compose)
        meta["barred_moves"] = sorted([t, round(float(dz), 6)] for t, dz in barred)
    # What each value of a cell variable means, for source-level reports and for `specc diff`,
    # which compares two versions of a map cell by cell even when the numbering changes.
    meta["value_labels"] = {R: [f"({r}, {c})" for r, c in lay.cells]}
    for ob in meta["obstacles"]:
        meta["value_labels"][ob["variable"]] = [f"({r}, {c})" for r, c in ob["cells"]] + [
            "not visible"
        ]
    return Game(
        name,
        tuple(variables),
        tuple(env_init),
        tuple(sys_init),
        tuple(env_safety),
        tuple(sys_safety),
        tuple(env_live),
        tuple(sys_live),
        meta,
    )


def _obstacle_init(lay, i, ob, obs_in, NVe, bn, env_init, sys_init, cl):
    nv = lay.nv
    R = ROBOT
    starts = {ob.start} if ob.start is not None else set(ob.allowed)
    if lay.robot_start is not None:
        p0 = lay.robot_start
        init_vals = {s for s in starts if s in lay.vis[p0] and s != p0}
        if any(s not in lay.vis[p0] for s in starts):
            init_vals.add(nv)
        if not init_vals:
            raise _err("E0878", f"obstacle {ob.name!r} starts on the robot")
        cl(env_init, obs_in(init_vals), f"{ob.name} initially", "obstacle_start", name=ob.name)
    else:
        cl(env_init, obs_in(starts | {nv}), f"{ob.name} initially", "obstacle_start", name=ob.name)
    # system side: consistency of the robot's initial cell with the observation, initial belief
    for p in sorted(lay.robot_allowed):
        vis_starts = {s for s in starts if s in lay.vis[p] and s != p}
        hid_starts = {s for s in starts if s not in lay.vis[p]}
        ok = obs_in(vis_starts | ({nv} if hid_starts else set()))
        parts = [ok]
        if bn and lay.belief == "individual":
            for k, b in bn.items():
                val = bool(lay.region_cells[k] & hid_starts)
                parts.append(Implies(NVe(), _b(b) if val else Not(_b(b))))
                parts.append(Implies(Not(NVe()), Not(_b(b))))
        cl(
            sys_init,
            Implies(_eq(R, p), conj(parts)),
            f"{ob.name} initial observation at {lay.cells[p]}",
            "initial_observation",
            name=ob.name,
            cell=lay.cells[p],
        )


def _joint_init(lay, nves, bn, sys_init, cl):
    """Joint initial belief: the regions holding a possible start of some hidden obstacle."""
    for p in sorted(lay.robot_allowed):
        parts = []
        for k, b in bn.items():
            alts = []
            for j, obj in enumerate(lay.obstacles):
                st = {obj.start} if obj.start is not None else set(obj.allowed)
                if lay.region_cells[k] & {s for s in st if s not in lay.vis[p]}:
                    alts.append(nves[j]())
            parts.append(Iff(_b(b), disj(alts)))
        cl(
            sys_init,
            Implies(_eq(ROBOT, p), conj(parts)),
            f"joint initial belief at {lay.cells[p]}",
            "joint_belief",
            cell=lay.cells[p],
        )


def _belief_update(lay, obs_idx, bn, oin, oeq, sys_safety, cl, hidden_of):
    """b'_k <-> OR over obstacles i in obs_idx of (obs_i' = NV and (obs_i in O_ik(c) or
    (obs_i = NV and OR_{j in J_ik(p,c)} b_j))), for every committed (p, action) with c = target.
    ``bn``: region index -> belief bit name (regions no obstacle of ``obs_idx`` can enter have
    no bit; they would be always false)."""
    nv = lay.nv
    R, A = ROBOT, ACTION
    for p in sorted(lay.robot_allowed):
        for a, c in sorted(lay.moves[p].items()):
            hid_c = hidden_of[c]
            parts = []
            for k in bn:
                alts = []
                for i in obs_idx:
                    ob = lay.obstacles[i]
                    Rk_c = lay.region_cells[k] & ob.allowed & hid_c
                    if not Rk_c:
                        continue
                    from_vis = {o for o in ob.allowed if ob.reach[o] & Rk_c}
                    from_bel = []
                    for j in bn:
                        Hj = lay.region_cells[j] & ob.allowed & hidden_of[p]
                        if lay.reach_set(ob, Hj) & Rk_c:
                            from_bel.append(_b(bn[j]))
                    src = []
                    if from_vis:
                        src.append(oin(i, from_vis))
                    if from_bel:
                        src.append(And((oeq(i, nv), disj(from_bel))))
                    if src:
                        alts.append(And((oeq(i, nv, True), disj(src))))
                parts.append(Iff(_b(bn[k], True), disj(alts)))
            cl(
                sys_safety,
                Implies(And((_eq(R, p), _eq(A, a))), conj(parts)),
                f"belief update ({lay.cells[p]}, {ACTIONS[a]})",
                "belief_update",
                cell=lay.cells[p],
            )


# ---------------------------------------------------------------------------------------------
# Reference belief tracker (runtime / simulation)
# ---------------------------------------------------------------------------------------------


class BeliefTracker:
    """The update ``f`` of the game, in Python: ``step(p, a, obs, b, obs_next) -> b_next`` with
    ``b`` a tuple of region bits (per obstacle for individual, shared for joint)."""

    def __init__(self, lay: Layout):
        self.lay = lay

    def hidden_region_cells(self, ob: ObstacleLayout, p: int, b) -> frozenset:
        lay = self.lay
        out = set()
        for k, bit in enumerate(b):
            if bit:
                out |= lay.region_cells[k] & ob.allowed & lay.hidden(p)
        return frozenset(out)

    def step(self, p: int, a: int, obs: list, b, obs_next: list, which: list):
        lay = self.lay
        c = lay.moves[p][a]
        hid_c = lay.hidden(c)
        new = []
        for k in range(len(lay.region_names)):
            bit = False
            for i in which:
                ob = lay.obstacles[i]
                if obs_next[i] != lay.nv:
                    continue
                Rk_c = lay.region_cells[k] & ob.allowed & hid_c
                if obs[i] != lay.nv:
                    src = ob.reach[obs[i]]
                else:
                    src = lay.reach_set(ob, self.hidden_region_cells(ob, p, b))
                if src & Rk_c:
                    bit = True
            new.append(bit)
        return tuple(new)
