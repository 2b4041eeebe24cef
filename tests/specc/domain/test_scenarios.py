"""The paper's scenarios, solved by the engine: realizability, the belief against the no-belief
baseline (Fig. 16), non-vacuity of the fairness assumption, and closed-loop soundness against
true obstacles (random and greedy), 1,000 plays per scenario in the slow suite."""

import random
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from specc.domain.navigation import STOP, build_game, layout, navigation_game
from specc.domain.scenarios import SCENARIOS
from specc.domain.simulate import Simulator
from specc.synth import SynthOptions, solve

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # tests/ (for oracles)
from oracles.nav_full import full_encoding  # noqa: E402

_cache = {}


def solved(name, strategy="symbolic", domain=None):
    key = (name, strategy)
    if key not in _cache:
        dom = domain if domain is not None else SCENARIOS[name]()
        game = navigation_game(dom, name)
        _cache[key] = (dom, game, solve(game, SynthOptions(strategy=strategy, progress=False)))
    return _cache[key]


# ---- Fig. 16: belief tracking wins from more configurations than no belief ---------------------


def _config_state(lay, game, robot, action, obs, bits):
    st = {"robot": lay.index[robot], "action": action, "heading": 0, "next_goal": 0, "obs_bob": obs}
    for k, r in enumerate(lay.region_names):
        name = f"belief_bob_{r}"
        if any(v.name == name for v in game.variables):
            st[name] = int(bits[k])
    return st


@pytest.mark.slow
def test_belief_is_less_conservative_than_no_belief():
    dom_b, game_b, res_b = solved("nav_occlusion", "none")
    dom_n, game_n, res_n = solved("nav_occlusion_nobelief", "none")
    assert res_b.realizable and res_n.realizable
    lay = layout(dom_b)
    nv = lay.nv
    nreg = len(lay.region_names)
    only_belief = []
    n_none = n_bel = 0
    for robot in [lay.cells[p] for p in sorted(lay.robot_allowed)]:
        p = lay.index[robot]
        hidden_regions = [
            k for k in range(nreg) if lay.region_cells[k] & lay.obstacles[0].allowed - lay.vis[p]
        ]
        for action in sorted(lay.moves[p]):
            for obs in sorted(set(lay.obstacles[0].allowed) | {nv}):
                if obs == p:
                    continue
                st_n = _config_state(lay, game_n, robot, action, obs, ())
                none_wins = res_n.is_winning(st_n)
                if obs != nv:
                    beliefs = [tuple([0] * nreg)]
                else:
                    beliefs = [
                        tuple((m >> k) & 1 for k in range(nreg)) for m in range(1, 1 << nreg)
                    ]
                    beliefs = [
                        b
                        for b in beliefs
                        if all(not b[k] or k in hidden_regions for k in range(nreg))
                    ]
                wins = {
                    b: res_b.is_winning(_config_state(lay, game_b, robot, action, obs, b))
                    for b in beliefs
                }
                # monotone: whatever the baseline wins, the belief game wins with any belief
                # at most as wide as "anywhere hidden" (the baseline's own knowledge)
                if none_wins:
                    assert all(wins.values()), (robot, action, obs)
                n_none += none_wins
                n_bel += any(wins.values())
                if any(wins.values()) and not none_wins and action != STOP:
                    only_belief.append((robot, action, obs, [b for b, w in wins.items() if w]))
    assert n_bel > n_none, (n_bel, n_none)
    assert only_belief
    # A named state (cf. Fig. 16): the robot at (2, 2), beside the block's north-west corner,
    # has committed to moving south to (3, 2) while the obstacle is out of sight. An obstacle
    # hidden at (4, 3), behind the block's south-west corner, could step diagonally into (3, 2):
    # the baseline must assume it may be there and loses; with the belief "the obstacle is in
    # the north region" the move is safe and the state is winning.
    robot, action = (2, 2), 2  # action index 2 = S
    north = tuple(int(r == "north") for r in lay.region_names)
    assert (robot, action, nv, [north]) in [
        (r, a, o, [b for b in bs if b == north]) for r, a, o, bs in only_belief
    ]
    assert res_b.is_winning(_config_state(lay, game_b, robot, action, nv, north))
    assert not res_n.is_winning(_config_state(lay, game_n, robot, action, nv, ()))
    south = tuple(int(r == "south") for r in lay.region_names)
    assert not res_b.is_winning(_config_state(lay, game_b, robot, action, nv, south))


# ---- fairness is not vacuous: the system cannot falsify it --------------------------------------


@pytest.mark.parametrize("name", ["nav_pick_place"])
def test_unreachable_goal_is_unrealizable(name):
    dom = SCENARIOS[name]()
    g = dom.map
    # a goal on a cell the robot may not enter is rejected; instead, a goal surrounded by
    # forbidden cells: reachable by no path, so the system could only win by falsifying fairness
    goal_cell = (5, 5)
    walls = {(4, 5), (5, 4)}
    g2 = replace(
        g,
        forbidden=g.forbidden | walls,
        goals=tuple((n, (frozenset({goal_cell}) if n == "D" else cs)) for n, cs in g.goals),
    )
    dom2 = replace(dom, map=g2)
    game = navigation_game(dom2, name + "_unreachable")
    res = solve(game, SynthOptions(strategy="none", progress=False))
    assert not res.realizable


# ---- closed-loop soundness ----------------------------------------------------------------------


def _run_plays(name, n_plays, steps, seed=0):
    """Plays against true obstacles, a third each random, greedy toward the robot and mixed;
    asserts no violation (collision, swap, obstacle outside the belief, refused legal move).
    Returns the goal visits of every random play (random obstacles meet the fairness
    assumption, greedy ones need not: they may block the robot for good)."""
    dom, game, res = solved(name, "symbolic")
    assert res.realizable
    sim = Simulator(dom, game, res.symbolic)
    rnd = random.Random(seed)
    visits = []
    for k in range(n_plays):
        policy = ("random", "greedy", "mixed")[k % 3]
        r = sim.play(rnd, steps, policy)
        assert not r.violations, (name, k, policy, r.violations[:3])
        assert r.steps == steps
        if policy == "random":
            visits.append(r.goal_visits)
    return visits


def _keeps_visiting(visits):
    # every random play reaches a goal; four in five complete a round trip (both goals) in the
    # play's length (measured over 1,000 plays: 89.5 % for the cautious no-belief baseline of
    # the occlusion map, 93 % with belief, 100 % elsewhere)
    assert min(visits) >= 1, visits
    assert sum(v >= 2 for v in visits) >= 0.8 * len(visits), sorted(visits)[:20]


@pytest.mark.parametrize("name", ["nav_pick_place", "nav_two_rooms"])
def test_plays_are_safe_and_visit_goals(name):
    _keeps_visiting(_run_plays(name, 60, 50))


@pytest.mark.slow
@pytest.mark.parametrize(
    "name",
    [
        "nav_two_rooms",
        "nav_occlusion",
        "nav_occlusion_nobelief",
        "nav_pick_place",
        "nav_hardware",
        "nav_two_rooms_2obs_joint",
        "nav_two_rooms_2obs",
    ],
)
def test_thousand_plays(name):
    try:
        _keeps_visiting(_run_plays(name, 1000, 100, seed=1))
    finally:
        # free its BDD manager: several big managers alive in one process slow CUDD down
        # (measured: the two-obstacle solves took minutes after the hardware map's, 16 s alone)
        _cache.pop((name, "symbolic"), None)


# ---- the compact encoding (own numbering per obstacle, no constant belief bits) ---------------


def test_compact_encoding_is_the_same_game():
    """Each obstacle numbered over its own cells, without belief bits for regions it cannot
    enter, wins exactly where the full encoding (all free cells, a bit per region) wins."""
    name = "nav_pick_place"  # its obstacle may not go upstairs: 22 values instead of 27, 5 bits
    dom = SCENARIOS[name]()
    lay = layout(dom)
    new = build_game(lay, name, dom)
    old = build_game(lay, name, dom, full_encoding(lay))
    assert len(new.variables) < len(old.variables)
    rn = solve(new, SynthOptions(strategy="none", progress=False))
    ro = solve(old, SynthOptions(strategy="none", progress=False))
    assert rn.realizable and ro.realizable
    ob = new.meta["obstacles"][0]
    cells = [tuple(c) for c in ob["cells"]]
    rnd = random.Random(5)
    names_old = {v.name for v in old.variables}
    wins = 0
    for _ in range(400):
        st = {v.name: rnd.choice(list(v.domain)) for v in new.variables}
        o = st["obs_porter"]
        so = {k: v for k, v in st.items()}
        so["obs_porter"] = lay.nv if o == ob["not_visible"] else lay.index[cells[o]]
        for nm in names_old - set(so):  # the dropped bits: always false in the old game
            so[nm] = 0
        w = rn.is_winning(st)
        assert w == ro.is_winning(so), st
        wins += w
    assert 0 < wins < 400
