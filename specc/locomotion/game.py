"""The action-planner GR(1) game of one coarse move (Sec. VI-B, VI-C), in the canonical frame.

State (environment, the paper's e_HL): waypoint ``fx, fy`` (fine cell, binary ints), heading
``h`` (0..H-1), stance foot ``st``, the nondeterministic flags of the last step ``tnd`` (nominal /
forward / backward) and ``lat`` (none / left / right), and copies of the last executed action
``last_d``, ``last_turn`` (they carry the ROM's step-to-step constraints across a game switch).
Action (system, a_HL): step length ``d``, heading change ``dth`` (units of the heading
granularity, + is right/clockwise), step height ``dz``.

Turn order (Mealy): the action chosen at keyframe t is executed by the environment's move to
keyframe t+1: ``h' = h + dth (mod H)``, ``st' != st``, and the waypoint moves by the lookup table
of ``specc.locomotion.discrete`` for (h', d, tnd', lat'). The system then picks the next action
seeing the new state. Once the waypoint is in the exit cell the state is absorbing and the
system's choices are free: the runtime switches to the next game there.

Initial states: the entry contract ``model.entry_states()`` (waypoint in the entry band, heading
into the cell), with any stance foot, last step length and last turn.

Guarantees: the waypoint stays in safe cells (b_safety from every neighbour that may hold an
obstacle) or crosses into the exit cell at a state whose image in the next cell is in the entry
contract (heading within ``cross_units`` of the exit direction); step-length transitions and
heading changes only as the ROM allows; the keyframe library (the step length of a keyframe
must be sound for its stance foot, direction and the apex-speed band the last executed turn
left the robot in, ``specc.rom.band``: the paper's eqs. (8)-(9) pick one such length, the game
allows every sound one); the step height equals the terrain change of the
nominal landing cell, and a step whose perturbed landings would disagree about crossing a height
change is not taken. Liveness: reach the exit cell. There is no environment liveness: the
environment may perturb every step; where an outcome makes no progress (a backward-perturbed
short diagonal step) the strategy has to choose other actions, and the solver decides whether it
can.

Encoding: fine ``fx``/``fy`` are bounded ints (binary in the BDD), the heading an int, the
waypoint update one clause per heading and axis, grouping the (step length, tnd, lat) selectors
by the table's displacement: ``h' = k -> AND_a (selectors with displacement a -> fx' = fx + a)``.
Regions (safe cells, exit crossings, entry band) are per-row interval tests.
"""

from __future__ import annotations

from specc.ir import (
    And,
    Arith,
    Clause,
    Cmp,
    Const,
    EnumType,
    Game,
    Implies,
    IntType,
    Not,
    Or,
    Owner,
    Var,
    Variable,
    conj,
    disj,
)
from specc.locomotion.discrete import LAT, SIDES, TND, TURNS, FineModel, intervals

STANCE = ("left", "right")


def _eq(name, value, primed=False):
    return Cmp("==", Var(name, primed), Const(int(value)))


def _in(name, values, primed=False):
    values = sorted(set(int(v) for v in values))
    return disj(_eq(name, v, primed) for v in values)


def _region(model: FineModel, rows: dict, primed: bool):
    """Membership of (fx, fy) in a set given as {fy: [fx...]}: per-row interval tests."""
    terms = []
    for fy, xs in sorted(rows.items()):
        spans = []
        for lo, hi in intervals(xs):
            if lo == hi:
                spans.append(_eq("fx", lo, primed))
            else:
                spans.append(
                    And(
                        (
                            Cmp(">=", Var("fx", primed), Const(lo)),
                            Cmp("<=", Var("fx", primed), Const(hi)),
                        )
                    )
                )
        terms.append(And((_eq("fy", fy, primed), disj(spans))))
    return disj(terms)


def _states(model, triples, primed):
    """Membership of (fx, fy, h) in a set of triples: per heading, a region."""
    byh: dict = {}
    for x, y, k in triples:
        byh.setdefault(k, {}).setdefault(y, []).append(x)
    return disj(
        And(
            (_eq("h", k, primed), _region(model, {y: sorted(xs) for y, xs in rows.items()}, primed))
        )
        for k, rows in sorted(byh.items())
    )


def _entry_band(model: FineModel, primed: bool):
    """The robot is in the speed band every game starts in (``model.entry_turns``)."""
    return disj(
        And((_eq("st", i, primed), _in("last_turn", model.entry_turns[i], primed))) for i in (0, 1)
    )


def _c(expr, label):
    return Clause(expr, label=label)


def action_game(model: FineModel, turn: str, dz_exit: float = 0.0, name: str = "action") -> Game:
    """The action game for the relative move ``turn`` (straight/left/right/back) whose exit cell
    lies ``dz_exit`` metres above (+) or below (-) the current cell."""
    ex = TURNS[turn]
    H = model.H
    units = model.turn_units
    umin, umax = min(units), max(units)
    nd = len(model.step_lengths)
    hnames = model.height_names
    zi = {round(z, 6): i for i, z in enumerate(model.heights)}
    flat = zi.get(0.0)
    zex = zi.get(round(dz_exit, 6))
    if flat is None or zex is None:
        raise ValueError("step heights must contain 0 and the exit height change")

    # Declared (= BDD) order: heading and waypoint on top, then the action, then the flags
    # (faster than flags first, bench/NOTES.md). The relative order of the outputs (d, dth,
    # dz), which decides the lexicographic choice, is the declaration order of the action.
    V = [
        Variable("h", IntType(0, H - 1), Owner.ENV),
        Variable("fx", IntType(model.lo, model.hi), Owner.ENV),
        Variable("fy", IntType(model.lo, model.hi), Owner.ENV),
        Variable("d", EnumType(model.step_names), Owner.SYS),
        Variable("dth", IntType(umin, umax), Owner.SYS),
        Variable("dz", EnumType(hnames), Owner.SYS),
        Variable("tnd", EnumType(TND), Owner.ENV),
        Variable("lat", EnumType(LAT), Owner.ENV),
        Variable("st", EnumType(STANCE), Owner.ENV),
        Variable("last_d", EnumType(model.step_names), Owner.ENV),
        Variable("last_turn", IntType(umin, umax), Owner.ENV),
    ]

    goal_rows = model.rows_allowed(ex, lambda x, y: model.in_goal_region(x, y, ex))
    inside_rows = model.rows_allowed(
        ex, lambda x, y: model.region(x, y) == (0, 0) and model.safe(x, y, ex)
    )
    entry = model.entry_states()
    cross = {
        (x, y, k)
        for y, xs in goal_rows.items()
        for x in xs
        for k in range(H)
        if model.crossing_ok(x, y, k, ex)
    }

    def goal(p):
        return _region(model, goal_rows, p)

    # ---- environment -------------------------------------------------------------------
    env_init = [
        _c(_eq("tnd", 0), "start: nominal"),
        _c(_eq("lat", 0), "start: no lateral shift"),
        _c(
            _states(model, entry, False),
            "start: waypoint in the entry band, heading into the cell (the entry contract)",
        ),
    ]
    if model.entry_turns is not None:
        env_init.append(
            _c(_entry_band(model, False), "start: in the speed band a straight step leaves")
        )
    elif len(units) < umax - umin + 1:
        env_init.append(_c(_in("last_turn", units), "start: last turn is an allowed one"))

    g0 = goal(False)
    env = [
        _c(Cmp("!=", Var("st", True), Var("st")), "stance foot alternates"),
        _c(Cmp("==", Var("last_d", True), Var("d")), "last_d records the executed step"),
        _c(Cmp("==", Var("last_turn", True), Var("dth")), "last_turn records the executed turn"),
        _c(
            Implies(
                g0,
                conj(
                    (
                        Cmp("==", Var("fx", True), Var("fx")),
                        Cmp("==", Var("fy", True), Var("fy")),
                        Cmp("==", Var("h", True), Var("h")),
                        _eq("tnd", 0, True),
                        _eq("lat", 0, True),
                    )
                ),
            ),
            "exit cell reached: the game is over (absorbing)",
        ),
        _c(
            Implies(
                Not(And((_eq("dth", 0), Cmp("!=", Var("last_turn"), Const(0))))),
                _eq("lat", 0, True),
            ),
            "lateral waypoint shift only on the first straight step after a turn",
        ),
    ]
    heading_terms = []
    for k in range(H):
        for u in units:
            heading_terms.append(
                Implies(And((_eq("h", k), _eq("dth", u))), _eq("h", (k + u) % H, True))
            )
    env.append(_c(Implies(Not(g0), conj(heading_terms)), "heading changes by the executed turn"))

    for axis, comp in (("fx", 0), ("fy", 1)):
        per_k = []
        for k in range(H):
            byval: dict = {}
            for di in range(nd):
                for t in TND:
                    for l in LAT:
                        a = model.displacement(k, di, t, l)[comp]
                        byval.setdefault(a, []).append((di, t, l))
            cases = []
            for a, combos in sorted(byval.items()):
                sel = disj(
                    And(
                        (
                            _eq("d", di),
                            _eq("tnd", TND.index(t), True),
                            _eq("lat", LAT.index(l), True),
                        )
                    )
                    for di, t, l in combos
                )
                rhs = (
                    Cmp("==", Var(axis, True), Var(axis))
                    if a == 0
                    else Cmp("==", Var(axis, True), Arith("+", Var(axis), Const(a)))
                )
                cases.append(Implies(sel, rhs))
            per_k.append(Implies(_eq("h", k, True), conj(cases)))
        env.append(
            _c(
                Implies(Not(g0), conj(per_k)),
                f"waypoint {axis} moves by the step table (heading, length, tnd, lat)",
            )
        )

    # ---- system --------------------------------------------------------------------------
    def action_rules(p):
        """Guarantees on the action (d, dth, dz) chosen in state (primed if p) from the
        previous executed action (last_d, last_turn) of that state."""
        rules = []
        for di in range(nd):
            nxt = model.viable[di]
            if len(nxt) < nd:
                rules.append(
                    _c(
                        Implies(_eq("last_d", di, p), _in("d", nxt, p)),
                        f"ROM: step-length transition from {model.step_names[di]}",
                    )
                )
        if len(units) < umax - umin + 1:
            rules.append(_c(_in("dth", units, p), "ROM: heading change within the maximum"))
        for r in model.turn_rules:
            cond = [_eq("dth", r.turn, p)]
            if r.stance is not None:
                cond.append(_eq("st", STANCE.index(r.stance), p))
            if r.last_turns is not None:
                cond.append(_in("last_turn", r.last_turns, p))
            rules.append(
                _c(Implies(conj(cond), _in("d", r.steps, p)), f"keyframe library: {r.reason}")
            )
        # step height from the terrain of the nominal landing cell
        if zex == flat:
            rules.append(_c(_eq("dz", flat, p), "step height: flat terrain"))
        else:
            terms = []
            side = SIDES[ex]
            for k in range(H):
                for u in units:
                    k2 = (k + u) % H
                    for di in range(nd):
                        dx, dy = model.nominal[(k2, di)]
                        outs = [model.displacement(k2, di, t, l) for t in TND for l in LAT]
                        sel = conj((_eq("h", k, p), _eq("dth", u, p), _eq("d", di, p)))
                        cross, amb = _crossing(model, side, dx, dy, outs, p)
                        terms.append(
                            Implies(
                                sel,
                                conj(
                                    (
                                        Implies(cross, _eq("dz", zex, p)),
                                        Implies(Not(cross), _eq("dz", flat, p)),
                                        Not(amb),
                                    )
                                ),
                            )
                        )
            rules.append(
                _c(
                    conj(terms),
                    "step height from the terrain of the landing cell; "
                    "no step whose outcomes disagree about the height change",
                )
            )
        return rules

    crossing = _states(model, cross, True)
    if model.entry_turns is not None:  # the next game starts in the band it assumes
        crossing = And((crossing, _entry_band(model, True)))
    allowed_next = Or((_region(model, inside_rows, True), crossing))
    sys = [
        _c(
            allowed_next,
            f"waypoint keeps b_safety = {model.b_safety:g} m from neighbours that "
            f"may hold obstacles; crosses only into the exit cell ({ex}), heading "
            f"within {model.cross_units * model.g_deg:g} deg of it",
        )
    ]
    g1 = goal(True)
    for cl in action_rules(True):
        sys.append(_c(Implies(Not(g1), cl.expr), cl.label))
    sys_init = action_rules(False)

    meta = {
        "kind": "action",
        "turn": turn,
        "entry": "S",
        "exit": ex,
        "dz_exit": dz_exit,
        "frame": "canonical: entered through the south side; fx east, fy south; heading 0 = "
        f"north, clockwise, units of {model.g_deg:g} deg",
        "fine_cells": model.N,
        "fine_cell_m": model.c,
        "headings": H,
        "steps_per_90": model.steps_per_90,
        "max_turn_deg": model.max_turn_deg,
        "step_lengths": list(model.step_lengths),
        "heights": list(model.heights),
        "b_safety": model.b_safety,
        "margin": model.margin,
    }
    return Game(
        name=name,
        variables=tuple(V),
        env_init=tuple(env_init),
        sys_init=tuple(sys_init),
        env_safety=tuple(env),
        sys_safety=tuple(sys),
        env_liveness=(),
        sys_liveness=(_c(goal(False), f"reach the exit cell ({ex})"),),
        meta=meta,
    )


def _crossing(model, side, dx, dy, outs, p):
    """(nominal landing crosses the exit edge, outcomes disagree about crossing) as formulas."""
    N = model.N
    dr, dc = side
    if dr == -1:
        comp, test = 1, lambda a: Cmp("<", Var("fy", p), Const(-a))  # fy + a < 0
    elif dr == 1:
        comp, test = 1, lambda a: Cmp(">=", Var("fy", p), Const(N - a))  # fy + a >= N
    elif dc == 1:
        comp, test = 0, lambda a: Cmp(">=", Var("fx", p), Const(N - a))
    else:
        comp, test = 0, lambda a: Cmp("<", Var("fx", p), Const(-a))
    nominal = (dx, dy)[comp]
    vals = sorted({o[comp] for o in outs})
    cross = test(nominal)
    some = disj(test(a) for a in vals)
    every = conj(test(a) for a in vals)
    return cross, And((some, Not(every)))
