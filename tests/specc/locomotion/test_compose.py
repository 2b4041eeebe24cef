"""Composition with the navigation game: frames, hand-over, game keys, and game names."""

from __future__ import annotations

import pytest
from loco_oracles import EXIT, SIDE

from specc.domain.model import DomainSpec, GridMap, Locomotion
from specc.locomotion.compose import (
    from_canonical,
    game_keys,
    relative_turn,
    select_game,
    to_canonical,
)


def test_relative_turns():
    # entered through S = heading N
    assert relative_turn("S", "N") == "straight"
    assert relative_turn("S", "E") == "right"
    assert relative_turn("S", "W") == "left"
    assert relative_turn("S", "S") == "back"
    # entered through W = heading E
    assert relative_turn("W", "E") == "straight"
    assert relative_turn("W", "S") == "right"
    assert relative_turn("W", "N") == "left"


@pytest.mark.parametrize("entry", "NESW")
def test_canonical_frame_round_trip_and_geometry(paper_model_raw, entry):
    m = paper_model_raw
    N = m.N
    # clockwise quarter turns that bring the entry side to S (heading into the cell to N)
    q = {"S": 0, "W": 3, "N": 2, "E": 1}[entry]
    for fx, fy, h in [(0, 0, 0), (3, 17, 5), (25, 9, 13), (12, 25, 8)]:
        cf = to_canonical(m, entry, fx, fy, h)
        assert from_canonical(m, entry, *cf) == (fx, fy, h)
        # oracle: rotate the cell centre about the coarse cell centre by q * 90 deg clockwise
        # (x east, y south: clockwise on screen is (x, y) -> (-y, x) about the centre)
        x, y = fx + 0.5 - N / 2, fy + 0.5 - N / 2
        for _ in range(q):
            x, y = -y, x
        assert (cf[0], cf[1]) == (round(x + N / 2 - 0.5), round(y + N / 2 - 0.5))
        assert cf[2] == (h + q * m.H // 4) % m.H
    # the entry side itself maps to the canonical south edge
    mid = {"N": (12, 0), "S": (12, N - 1), "E": (N - 1, 12), "W": (0, 12)}[entry]
    assert to_canonical(m, entry, *mid, 0)[1] == N - 1


@pytest.mark.parametrize("turn", ["straight", "left", "right"])
def test_every_admissible_crossing_hands_over_into_the_entry_contract(small_model, turn):
    """Geometric oracle: the crossing point, seen from the exit cell's own frame, lies within
    `margin` cells of the side the robot came through, and the heading points into the cell."""
    m = small_model
    ex = EXIT[turn]
    dr, dc = SIDE[ex]
    n = 0
    for fy in range(m.lo, m.hi + 1):
        for fx in range(m.lo, m.hi + 1):
            for h in range(m.H):
                if not m.crossing_ok(fx, fy, h, ex):
                    continue
                n += 1
                nfx, nfy, nh = m.hand_over(ex, fx, fy, h)
                assert (nfx, nfy, nh) in m.entry_states()
                # heading relative to the direction of travel is unchanged by the hand-over
                travel = {"N": 0, "E": m.H // 4, "W": 3 * m.H // 4}[ex]
                assert (nh - 0) % m.H == (h - travel) % m.H
                # depth into the new cell equals depth past the crossed edge
                depth = {"N": -fy, "E": fx - (m.N - 1), "W": -fx}[ex]
                assert m.N - nfy == depth
    assert n > 0


def test_game_keys_follow_the_map_heights():
    loco = Locomotion()
    from specc.locomotion.model import build_model

    m = build_model(loco, 2.7)
    flat = DomainSpec(locomotion=loco)
    assert game_keys(flat, m) == [("straight", 0.0), ("left", 0.0), ("right", 0.0), ("back", 0.0)]
    assert game_keys(flat, m, u_turn=False) == [("straight", 0.0), ("left", 0.0), ("right", 0.0)]
    mp = GridMap("m", 1, 3, cell_size=2.7, heights=(((0, 1), 0.1), ((0, 2), 0.5)))
    keys = game_keys(DomainSpec(map=mp, locomotion=loco), m)
    dzs = sorted({dz for _, dz in keys})
    assert dzs == [-0.1, 0.0, 0.1]  # 0.4 m (cells 1 -> 2) is not a step height: no game


def test_select_game_serves_every_request():
    keys = [("straight", 0.0), ("left", 0.0), ("right", 0.0), ("back", 0.0), ("straight", 0.1)]
    assert select_game(keys, "W", "E") == 0
    assert select_game(keys, "N", "E") == 1  # entered from the north = heading south; E is left
    assert select_game(keys, "E", "N") == 2
    assert select_game(keys, "S", "S") == 3  # U-turn: leave through the entry side
    assert select_game(keys, "E", "E") == 3
    assert select_game(keys, "S", "N", 0.1) == 4
    with pytest.raises(KeyError):
        select_game(keys[:3], "S", "S")  # a spec whose model cannot turn back
    with pytest.raises(KeyError):
        select_game(keys, "S", "E", 0.1)


def _reversals(path):
    """Nodes of a navigation strategy table, entered by a move, whose committed action leaves
    through the side the robot came in (action opposite to heading): U-turn requests."""
    import json

    d = json.loads(path.read_text())
    outs = [v["name"] for v in d["outputs"]]
    ai, hi = outs.index("action"), outs.index("heading")
    nodes = d["nodes"]
    opposite = {0: 2, 1: 3, 2: 0, 3: 1}  # N E S W
    stop = 4
    entered = set()
    for nd in nodes:
        if nd[2][ai] != stop:
            entered.update(nd[3])
    grow = True
    while grow:  # standing still keeps the entry side
        grow = False
        for k in list(entered):
            if nodes[k][2][ai] == stop:
                new = set(nodes[k][3]) - entered
                entered |= new
                grow = grow or bool(new)
    return [
        k
        for k in entered
        if nodes[k][2][ai] != stop and nodes[k][2][ai] == opposite[nodes[k][2][hi]]
    ]


def test_navigation_strategies_do_request_u_turns():
    """Why there is a U-turn game: the shipped navigation strategy asks for them."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[3] / "generated"
    table = root / "nav_two_rooms" / "nav_two_rooms.strategy.json"
    if not table.exists():
        pytest.skip("generated/nav_two_rooms is not there")
    assert len(_reversals(table)) > 0


def test_tamp_small_navigation_never_reverses():
    """The committed tamp_small robot cannot turn back inside a cell, so its navigation game
    bars reversals: its strategy (checked node by node) never asks for one."""
    import json
    from pathlib import Path

    root = Path(__file__).resolve().parents[3] / "generated" / "tamp_small"
    if not (root / "tamp_small.strategy.json").exists():
        pytest.skip("generated/tamp_small is not there")
    world = json.loads((root / "world.json").read_text())
    assert world["navigation"]["barred_moves"] == [["back", 0.0]]
    assert [g["turn"] for g in world["action_games"]] == ["straight", "left", "right"]
    assert _reversals(root / "tamp_small.strategy.json") == []


DEAD_END = """spec dead_end;
map corridor {
  cell_size 2.7;
  legend { 'S' start; 'A' goal A; 'B' goal B; }
  grid {
    "BS.A"
  }
}
task { visit A, B; belief none; }
"""


@pytest.mark.parametrize("barred", [(), (("back", 0.0),)])
def test_a_dead_end_needs_a_reversal(tmp_path, barred):
    """Oracle: in a one-row corridor every way from A back to B starts with a reversal, so the
    navigation game is realizable iff reversals are offered."""
    from specc import synth
    from specc.domain.navigation import navigation_game
    from specc.pipeline import parse_domain

    p = tmp_path / "dead_end.spec"
    p.write_text(DEAD_END)
    game = navigation_game(parse_domain(str(p)), "dead_end", barred)
    res = synth.solve(game, synth.SynthOptions(strategy="none", progress=False))
    assert res.realizable == (not barred)
