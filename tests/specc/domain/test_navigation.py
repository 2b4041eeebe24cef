"""The navigation game's clauses, checked on concrete states without the engine.

An independent evaluator of IR expressions evaluates the game's clauses on concrete states built
from a brute-force world model (true obstacle cells, exact sets of possible cells), so the tests
check the *meaning* of the encoding: every physically possible obstacle move is allowed by the
assumptions (soundness), the belief guarantee holds for exactly one belief (determinism) and that
belief contains every cell the obstacle can truly be in (over-approximation).
"""

import random

import pytest

from specc.diagnostics import SpeccError
from specc.domain.model import DELTAS, DIRECTIONS, DomainSpec, Obstacle, Regions, Sensor, Task
from specc.domain.navigation import (
    STOP,
    BeliefTracker,
    in_set,
    layout,
    navigation_game,
)
from specc.domain.scenarios import SCENARIOS, grid_map, occlusion, two_rooms
from specc.domain.visibility import visible
from specc.ir import And, Cmp, Const, Iff, Implies, Ite, Not, Or, Var, Xor, postorder


def evaluate(expr, env: dict) -> int:
    """Evaluate an IR expression; ``env`` maps (name, primed) to an integer."""
    val = {}
    for n in postorder(expr):
        if isinstance(n, Const):
            val[id(n)] = int(n.value)
        elif isinstance(n, Var):
            val[id(n)] = env[(n.name, n.primed)]
        elif isinstance(n, Not):
            val[id(n)] = int(not val[id(n.arg)])
        elif isinstance(n, And):
            val[id(n)] = int(all(val[id(a)] for a in n.args))
        elif isinstance(n, Or):
            val[id(n)] = int(any(val[id(a)] for a in n.args))
        elif isinstance(n, Implies):
            val[id(n)] = int((not val[id(n.lhs)]) or val[id(n.rhs)])
        elif isinstance(n, Iff):
            val[id(n)] = int(bool(val[id(n.lhs)]) == bool(val[id(n.rhs)]))
        elif isinstance(n, Xor):
            val[id(n)] = int(bool(val[id(n.lhs)]) != bool(val[id(n.rhs)]))
        elif isinstance(n, Ite):
            val[id(n)] = val[id(n.then)] if val[id(n.cond)] else val[id(n.other)]
        elif isinstance(n, Cmp):
            a, b = val[id(n.lhs)], val[id(n.rhs)]
            val[id(n)] = int(
                {"==": a == b, "!=": a != b, "<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b}[
                    n.op
                ]
            )
        else:
            raise TypeError(type(n))
    return val[id(expr)]


def to_python(expr) -> str:
    """Translate an IR expression to Python source over a dict ``e`` keyed (name, primed)."""
    src = {}
    for n in postorder(expr):
        if isinstance(n, Const):
            s = str(int(n.value))
        elif isinstance(n, Var):
            s = f"e[{(n.name, n.primed)!r}]"
        elif isinstance(n, Not):
            s = f"(not {src[id(n.arg)]})"
        elif isinstance(n, And):
            s = "(" + " and ".join(src[id(a)] for a in n.args) + ")"
        elif isinstance(n, Or):
            s = "(" + " or ".join(src[id(a)] for a in n.args) + ")"
        elif isinstance(n, Implies):
            s = f"((not {src[id(n.lhs)]}) or {src[id(n.rhs)]})"
        elif isinstance(n, Iff):
            s = f"(bool({src[id(n.lhs)]}) == bool({src[id(n.rhs)]}))"
        elif isinstance(n, Cmp):
            op = n.op
            s = f"({src[id(n.lhs)]} {op} {src[id(n.rhs)]})"
        else:
            raise TypeError(type(n))
        src[id(n)] = s
    return src[id(expr)]


_compiled = {}


def _fns(clauses):
    key = id(clauses)
    if key not in _compiled:
        _compiled[key] = (
            clauses,
            [(c.label, eval("lambda e: " + to_python(c.expr))) for c in clauses],
        )
    return _compiled[key][1]


def holds(clauses, env) -> bool:
    return all(f(env) for _, f in _fns(clauses))


def failing(clauses, env):
    return [lab for lab, f in _fns(clauses) if not f(env)]


def test_compiled_evaluator_agrees_with_interpreter():
    dom = occlusion("individual")
    game = navigation_game(dom, "t")
    rnd = random.Random(3)
    for _ in range(8):
        env = {
            (v.name, pr): rnd.choice(list(v.domain)) for v in game.variables for pr in (False, True)
        }
        for c in game.env_safety[:40] + game.sys_safety[:40]:
            assert bool(evaluate(c.expr, env)) == bool(eval("lambda e: " + to_python(c.expr))(env))


def test_in_set_is_membership():
    rnd = random.Random(1)
    for _ in range(200):
        lo, hi = 0, rnd.randrange(1, 40)
        s = {v for v in range(lo, hi + 1) if rnd.random() < 0.5}
        e = in_set("x", s, lo, hi)
        for v in range(lo, hi + 1):
            assert evaluate(e, {("x", False): v}) == int(v in s)


def test_layout_moves_respect_map():
    dom = two_rooms(2)
    lay = layout(dom)
    g = dom.map
    stairs = dict(g.stairs)
    for i, p in enumerate(lay.cells):
        assert p not in g.static
        for a, d in enumerate(DIRECTIONS):
            q = (p[0] + DELTAS[d][0], p[1] + DELTAS[d][1])
            ok = (
                g.in_bounds(q)
                and q not in g.static
                and q not in g.forbidden
                and p not in g.forbidden
            )
            for s in (p, q):
                if s in stairs and d not in (
                    stairs[s],
                    {"N": "S", "S": "N", "E": "W", "W": "E"}[stairs[s]],
                ):
                    ok = False
            assert (a in lay.moves[i]) == ok, (p, d)
            if ok:
                assert lay.cells[lay.moves[i][a]] == q
        assert lay.moves[i][STOP] == i
    # the stair (2, 4) goes east: reachable from (2, 3) and (2, 5) only
    st = lay.index[(2, 4)]
    assert sorted(lay.cells[q] for a, q in lay.moves[st].items() if a != STOP) == [(2, 3), (2, 5)]


def _region(dom, cell):
    for n, cs in zip(dom.regions.names, dom.regions.cells):
        if cell in cs:
            return n


def _moves(dom, ob, cell):
    free = set(dom.map.free_cells()) - set(ob.forbidden)
    out = {cell}
    for d in DELTAS.values():
        q = (cell[0] + d[0], cell[1] + d[1])
        if q in free:
            out.add(q)
    return out


@pytest.mark.parametrize(
    "make",
    [
        lambda: occlusion("individual"),
        lambda: occlusion("none"),
        lambda: two_rooms(2, "joint"),
        pytest.param(lambda: two_rooms(2, "individual"), marks=pytest.mark.slow),
    ],
    ids=["occlusion-individual", "occlusion-none", "two-rooms-joint", "two-rooms-individual"],
)
def test_true_plays_satisfy_assumptions_and_belief_guarantee(make):
    """Random true plays: each step's concrete (x, y, x', y') must satisfy every env safety
    clause (soundness of the assumptions); the belief guarantees hold for the BeliefTracker's
    belief and fail when any bit is flipped (determinism); and the belief holds every cell each
    obstacle may truly be in (brute-force tracking of the exact possible sets)."""
    dom = make()
    lay = layout(dom)
    game = navigation_game(dom, "t")
    tracker = BeliefTracker(lay)
    nv = lay.nv
    g = dom.map
    sensor = dom.sensor
    obs_names = [f"obs_{o.name}" for o in dom.obstacles]
    m = len(obs_names)
    nreg = len(lay.region_names)
    if lay.belief == "individual":
        bnames = [[f"belief_{o.name}_{r}" for r in lay.region_names] for o in dom.obstacles]
    elif lay.belief == "joint":
        bnames = [[f"belief_{r}" for r in lay.region_names]]
    else:
        bnames = []
    # a region an obstacle can never enter has no bit: the tracker must keep it false
    present = {v.name for v in game.variables}
    codes = [{tuple(c): k for k, c in enumerate(o["cells"])} for o in game.meta["obstacles"]]
    nvs = [o["not_visible"] for o in game.meta["obstacles"]]

    def enc(i, x):  # global cell index (or nv) -> value of obs_i in the game
        return nvs[i] if x == nv else codes[i][lay.cells[x]]

    def put(st, bel):
        for bn, b in zip(bnames, bel):
            for k, nme in enumerate(bn):
                if nme in present:
                    st[nme] = int(b[k])
                else:
                    assert not b[k], (nme, b)

    rnd = random.Random(7)
    n_checked = 0
    for _play in range(8):
        robot = g.start
        os_ = [o.start for o in dom.obstacles]
        obs = [lay.index[o] if visible(robot, o, g, sensor) else nv for o in os_]
        poss = [{o} for o in os_]
        if lay.belief == "individual":
            bel = [
                tuple(
                    int(obs[i] == nv and lay.index[os_[i]] in lay.region_cells[k])
                    for k in range(nreg)
                )
                for i in range(m)
            ]
        elif lay.belief == "joint":
            bel = [
                tuple(
                    int(
                        any(
                            obs[i] == nv and lay.index[os_[i]] in lay.region_cells[k]
                            for i in range(m)
                        )
                    )
                    for k in range(nreg)
                )
            ]
        else:
            bel = []
        state = {"robot": lay.index[robot], "action": STOP, "heading": 0, "next_goal": 0}
        state.update({obs_names[i]: enc(i, obs[i]) for i in range(m)})
        put(state, bel)
        gobs = list(obs)  # global cell indices (the tracker's), state holds the game's values
        env0 = {(k, False): v for k, v in state.items()}
        assert holds(game.env_init, env0), failing(game.env_init, env0)
        assert holds(game.sys_init, env0), failing(game.sys_init, env0)
        for t in range(30):
            p, a = state["robot"], state["action"]
            c = lay.moves[p][a]
            target = lay.cells[c]
            cur = {(k, False): v for k, v in state.items()}
            new, new_obs = [], []
            for i, ob in enumerate(dom.obstacles):
                cand = sorted(q for q in _moves(dom, ob, os_[i]) if not (a == STOP and q == robot))
                rnd.shuffle(cand)
                ok = [q for q in cand if q != target and not (q == robot and os_[i] == target)]
                new.append(ok[0] if ok else None)
                new_obs.append(cand)
            if None in new:
                break
            nobs = [lay.index[q] if visible(target, q, g, sensor) else nv for q in new]
            # every physically possible move of each obstacle (others fixed) is allowed
            for i in range(m):
                for q in new_obs[i]:
                    env = dict(cur)
                    for j in range(m):
                        env[(obs_names[j], True)] = enc(j, nobs[j])
                    env[(obs_names[i], True)] = enc(
                        i, lay.index[q] if visible(target, q, g, sensor) else nv
                    )
                    assert holds(game.env_safety, env), (t, i, q, failing(game.env_safety, env))
            for i, ob in enumerate(dom.obstacles):
                nxt = set()
                for x in poss[i]:
                    nxt |= {q for q in _moves(dom, ob, x) if not (a == STOP and q == robot)}
                poss[i] = (
                    {new[i]}
                    if nobs[i] != nv
                    else {q for q in nxt if not visible(target, q, g, sensor)}
                )
                assert new[i] in poss[i]
            if lay.belief == "individual":
                bel2 = [tracker.step(p, a, gobs, bel[i], nobs, [i]) for i in range(m)]
            elif lay.belief == "joint":
                bel2 = [tracker.step(p, a, gobs, bel[0], nobs, list(range(m)))]
            else:
                bel2 = []
            gcells = lay.goals[state["next_goal"]][1]
            nstate = {
                "robot": c,
                "action": rnd.choice(sorted(lay.moves[c])),
                "heading": a if a != STOP else state["heading"],
                "next_goal": (state["next_goal"] + (p in gcells)) % 2,
            }
            nstate.update({obs_names[i]: enc(i, nobs[i]) for i in range(m)})
            put(nstate, bel2)
            env = dict(cur)
            env.update({(k, True): v for k, v in nstate.items()})
            assert holds(game.env_safety, env)
            assert holds(game.sys_safety, env), (t, failing(game.sys_safety, env))
            # over-approximation: every possible hidden cell's region is believed
            for i in range(m):
                if nobs[i] == nv and bel2:
                    b = bel2[i] if lay.belief == "individual" else bel2[0]
                    for q in poss[i]:
                        assert b[lay.region_names.index(_region(dom, q))], (t, i, q, b)
            if lay.belief == "individual":
                for i in range(m):
                    if nobs[i] != nv:
                        assert not any(bel2[i])
            for bn in bnames:
                for n in (x for x in bn if x in present):
                    env2 = dict(env)
                    env2[(n, True)] = 1 - env[(n, True)]
                    assert not holds(game.sys_safety, env2)
            n_checked += 1
            state, robot, os_, bel, gobs = nstate, target, new, bel2, nobs
    assert n_checked > 100


def test_collision_and_swap_are_forbidden():
    dom = occlusion("none")
    lay = layout(dom)
    game = navigation_game(dom, "t")
    p = lay.index[(1, 1)]
    east = lay.moves[p][1]
    base = {
        ("robot", False): p,
        ("action", False): 1,
        ("heading", False): 0,
        ("next_goal", False): 0,
        ("robot", True): east,
        ("action", True): STOP,
        ("heading", True): 1,
        ("next_goal", True): 0,
    }
    # obstacle ends in the robot's next cell: collision
    env = dict(base)
    env[("obs_bob", False)] = lay.index[(1, 3)]
    env[("obs_bob", True)] = east
    assert "no collision with bob" in failing(game.sys_safety, env)
    # swap: obstacle in the robot's next cell moves into the robot's cell
    env = dict(base)
    env[("obs_bob", False)] = east
    env[("obs_bob", True)] = p
    assert "no swap with bob" in failing(game.sys_safety, env)
    # moving away from a visible obstacle: fine
    env = dict(base)
    env[("obs_bob", False)] = lay.index[(3, 1)]
    env[("obs_bob", True)] = lay.index[(3, 1)]
    assert holds(game.sys_safety, env)


def test_obstacle_never_enters_standing_robot_cell():
    dom = occlusion("none")
    lay = layout(dom)
    game = navigation_game(dom, "t")
    p = lay.index[(1, 1)]
    env = {
        ("robot", False): p,
        ("action", False): STOP,
        ("heading", False): 0,
        ("next_goal", False): 0,
        ("obs_bob", False): lay.index[(1, 2)],
        ("obs_bob", True): p,
    }
    assert not holds(game.env_safety, env)
    env[("obs_bob", True)] = lay.index[(0, 2)]
    assert holds(game.env_safety, env)
    # jumping two cells is not allowed
    env[("obs_bob", True)] = lay.index[(1, 4)] if (1, 4) in lay.index else lay.index[(0, 0)]
    assert not holds(game.env_safety, env)


def test_bad_domains_are_diagnosed():
    g = grid_map("m", ["S..", ".#.", "..A"])
    regs = Regions(("a",), (frozenset({(0, 0), (0, 1)}),))
    dom = DomainSpec(g, regs, (Obstacle("o"),), Sensor(2), Task(("A",), "individual"))
    with pytest.raises(SpeccError) as e:
        navigation_game(dom, "m")
    assert e.value.diagnostics[0].code == "E0874"  # regions do not cover
    dom = DomainSpec(g, None, (Obstacle("o"),), Sensor(0), Task(("A",), "none"))
    with pytest.raises(SpeccError) as e:
        navigation_game(dom, "m")
    assert e.value.diagnostics[0].code == "E0863"
    dom = DomainSpec(g, None, (Obstacle("o"),), Sensor(1), Task(("Z",), "none"))
    with pytest.raises(SpeccError) as e:
        navigation_game(dom, "m")
    assert e.value.diagnostics[0].code == "E0875"
    dom = DomainSpec(g, None, (Obstacle("o"),), Sensor(1), Task(("A",), "individual"))
    with pytest.raises(SpeccError) as e:
        navigation_game(dom, "m")
    assert e.value.diagnostics[0].code == "E0871"


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_scenarios_build_well_formed_games(name):
    game = navigation_game(SCENARIOS[name](), name)
    assert game.validate() == []
    meta = game.meta
    lay = layout(SCENARIOS[name]())
    for i, ob in enumerate(meta["obstacles"]):
        # own numbering: exactly the obstacle's allowed cells, then "not visible"
        assert [tuple(c) for c in ob["cells"]] == [
            lay.cells[x] for x in sorted(lay.obstacles[i].allowed)
        ]
        v = next(v for v in game.variables if v.name == ob["variable"])
        assert list(v.domain) == list(range(ob["not_visible"] + 1))
        assert meta["value_labels"][v.name][-1] == "not visible"
    import json

    json.dumps(meta, sort_keys=True)  # serialisable provenance


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_navigation_variables_are_the_games(name):
    """``specc check`` scopes the variables from ``navigation_variables`` without building the
    clauses: they must be the game's, in its order."""
    from specc.domain.navigation import navigation_variables

    dom = SCENARIOS[name]()
    assert navigation_variables(dom, name) == navigation_game(dom, name).variables


def test_navigation_variables_diagnose_like_the_game():
    from specc.domain.navigation import navigation_variables

    g = grid_map("m", ["S..", ".#.", "..A"])
    dom = DomainSpec(g, None, (Obstacle("o"),), Sensor(1), Task(("Z",), "none"))
    with pytest.raises(SpeccError) as e:
        navigation_variables(dom, "m")
    assert e.value.diagnostics[0].code == "E0875"
