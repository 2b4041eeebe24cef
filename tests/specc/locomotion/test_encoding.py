"""The GR(1) clauses say what the step tables and the geometry say (independent oracles)."""

from __future__ import annotations

import math
import random
import sys
from pathlib import Path

import pytest
from loco_oracles import EXIT, clearance, coarse_of

from specc.locomotion.discrete import LAT, TND
from specc.locomotion.game import action_game

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # tests/ (for oracles)
from oracles.evaluate import clauses_hold, evaluate, state_values  # noqa: E402


def holds(clauses, cur, nxt=None) -> bool:
    return clauses_hold(clauses, state_values(cur, nxt))


def test_step_table_rounds_the_true_displacement(paper_model_raw):
    """|table - d (sin, -cos) / c| <= 1/2 per axis: the table is the rounded motion."""
    m = paper_model_raw
    for k in range(m.H):
        th = math.radians(k * m.g_deg)
        for i, d in enumerate(m.step_lengths):
            dx, dy = m.nominal[(k, i)]
            assert abs(dx - d * math.sin(th) / m.c) <= 0.5 + 1e-9
            assert abs(dy + d * math.cos(th) / m.c) <= 0.5 + 1e-9
    # mirror symmetry (round half away from zero)
    for k in range(1, m.H):
        for i in range(len(m.step_lengths)):
            a, b = m.nominal[(k, i)], m.nominal[(m.H - k, i)]
            assert a == (-b[0], b[1])


def _state(game, rng, m, ex):
    while True:
        fx, fy = rng.randrange(0, m.N), rng.randrange(0, m.N)
        if clearance(fx, fy, m.N, m.cell_size, ex) >= m.b_safety:
            break
    cur = {v.name: rng.choice(list(v.domain)) for v in game.variables}
    cur.update(fx=fx, fy=fy)
    return cur


@pytest.mark.parametrize("turn", ["left"])
def test_env_clauses_allow_exactly_the_modelled_outcomes(small_model, turn):
    m = small_model
    g = action_game(m, turn)
    ex = EXIT[turn]
    rng = random.Random(7)
    units = list(m.turn_units)
    for _ in range(6):
        cur = _state(g, rng, m, ex)
        u = cur["dth"]
        after_turn = u == 0 and cur["last_turn"] != 0
        h2 = (cur["h"] + u) % m.H
        for t in TND:
            for l in LAT:
                dx, dy = m.displacement(h2, cur["d"], t, l)
                nxt = dict(
                    tnd=TND.index(t),
                    lat=LAT.index(l),
                    st=1 - cur["st"],
                    last_d=cur["d"],
                    last_turn=u,
                    h=h2,
                    fx=cur["fx"] + dx,
                    fy=cur["fy"] + dy,
                )
                ok = holds(g.env_safety, cur, nxt)
                assert ok == (l == "none" or after_turn), (cur, nxt)
                if ok:  # any other landing cell or heading is not an allowed outcome
                    for bad in (
                        dict(nxt, fx=nxt["fx"] + 1),
                        dict(nxt, fy=nxt["fy"] - 1),
                        dict(nxt, h=(h2 + 1) % m.H),
                        dict(nxt, st=cur["st"]),
                        dict(nxt, last_turn=units[(units.index(u) + 1) % len(units)]),
                    ):
                        assert not holds(g.env_safety, cur, bad)


@pytest.mark.parametrize("turn", ["straight", "right"])
def test_safety_guarantee_is_the_b_safety_geometry(small_model, turn):
    """Every waypoint the guarantee admits keeps b_safety from every neighbour that may hold an
    obstacle and is in the cell or the exit cell; every safe cell of the cell is admitted."""
    m = small_model
    g = action_game(m, turn)
    ex = EXIT[turn]
    (c,) = [c for c in g.sys_safety if c.label.startswith("waypoint keeps b_safety")]
    exit_cell = {"N": (-1, 0), "E": (0, 1), "W": (0, -1)}[ex]
    n_ok = 0
    for fy in range(m.lo, m.hi + 1):
        for fx in range(m.lo, m.hi + 1):
            cell = coarse_of(fx, fy, m.N)
            for h in range(0, m.H, 2) if cell != (0, 0) else (0,):
                # after a straight step (the band every game starts in, where crossing is allowed)
                nxt = {"fx": fx, "fy": fy, "h": h, "st": 0, "last_turn": 0}
                ok = evaluate(c.expr, state_values({}, nxt))
                safe = clearance(fx, fy, m.N, m.cell_size, ex) >= m.b_safety
                if ok:
                    n_ok += 1
                    assert safe and cell in ((0, 0), exit_cell)
                if cell == (0, 0):
                    assert ok == safe
    assert n_ok > 0


def test_initial_states_are_the_entry_contract(small_model):
    m = small_model
    g = action_game(m, "straight")
    E = m.entry_states()
    for fy in range(m.N - m.margin - 1, m.N):
        for fx in range(m.N):
            for h in range(m.H):
                cur = dict(fx=fx, fy=fy, h=h, tnd=0, lat=0, st=0, last_d=0, last_turn=0)
                assert holds(g.env_init, cur) == ((fx, fy, h) in E)


def test_step_height_follows_the_terrain_of_the_landing_cell(paper_model_raw):
    """Exit cell 0.1 m higher: dz = up10 exactly when the nominal landing is in the exit cell,
    flat otherwise, and no step whose perturbed landings disagree about the height change."""
    m = paper_model_raw
    g = action_game(m, "straight", 0.1)
    (rule,) = [c for c in g.sys_init if c.label.startswith("step height from the terrain")]
    up, flat = m.height_names.index("up10"), m.height_names.index("flat")
    rng = random.Random(11)
    seen = set()
    for _ in range(30):
        fx, fy = rng.randrange(5, 21), rng.randrange(0, 8)
        h, u, d = rng.choice([0, 1, 15]), rng.choice(m.turn_units), rng.randrange(8)
        k2 = (h + u) % m.H
        lands = [fy + m.displacement(k2, d, t, l)[1] for t in TND for l in LAT]
        nominal = fy + m.nominal[(k2, d)][1]
        ambiguous = min(lands) < 0 <= max(lands)
        for z in (up, flat):
            cur = dict(fx=fx, fy=fy, h=h, dth=u, d=d, dz=z)
            ok = evaluate(rule.expr, cur)
            want = (not ambiguous) and (z == (up if nominal < 0 else flat))
            assert ok == want, (cur, lands)
            seen.add((ok, ambiguous))
    assert (True, False) in seen and (False, True) in seen
