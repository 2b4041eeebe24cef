"""Must-show (1): the ROM decides the heading granularity and the turn length of the games."""

from __future__ import annotations

import sys
from collections import deque
from pathlib import Path

import pytest

from specc.diagnostics import SpeccError
from specc.domain.model import Locomotion
from specc.locomotion.game import action_game
from specc.locomotion.model import build_model

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # tests/ (for oracles)
from oracles.evaluate import evaluate, state_values  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]


def _heading_clause(game):
    (c,) = [c for c in game.env_safety if c.label == "heading changes by the executed turn"]
    return c.expr


def min_steps_for_90(game) -> int:
    """BFS over the game's own heading-update clause: fewest keyframes from heading 0 to the
    heading a quarter turn away, using the turns the game's dth domain allows."""
    H = game.meta["headings"]
    dth = game.variable("dth").domain
    clause = _heading_clause(game)
    cur = {"fx": game.meta["fine_cells"] // 2, "fy": game.meta["fine_cells"] // 2}
    seen, q = {0: 0}, deque([0])
    while q:
        h = q.popleft()
        for u in dth:
            for h2 in range(H):
                if (
                    evaluate(clause, state_values(dict(cur, h=h, dth=u), {"h": h2}))
                    and h2 not in seen
                ):
                    seen[h2] = seen[h] + 1
                    q.append(h2)
    return seen[H // 4]


def test_paper_choice_22_5_degrees_gives_16_headings_and_4_steps(paper_model_raw):
    m = paper_model_raw
    assert 24.3 < m.max_turn_deg < 24.41  # Thm IV.2 with omega = sqrt(9.81/0.985) (24.40 at 3.15)
    assert m.H == 16 and m.turn_units == (-1, 0, 1)
    assert m.steps_per_90 == 4
    g = action_game(m, "left")
    assert g.meta["steps_per_90"] == 4
    assert min_steps_for_90(g) == 4


def test_hardware_choice_18_degrees_gives_20_headings_and_5_steps():
    from specc.pipeline import parse_domain

    d = parse_domain(str(ROOT / "specs" / "action_hardware.spec"))
    m = build_model(d.locomotion)
    assert m.H == 20 and m.g_deg == 18.0
    assert m.steps_per_90 == 5
    g = action_game(m, "right")
    assert min_steps_for_90(g) == 5


def test_heading_change_beyond_theorem_iv2_is_rejected_with_the_theorem():
    loco = Locomotion(heading_changes=(-30.0, 0.0, 30.0))
    with pytest.raises(SpeccError) as e:
        build_model(loco)
    d = e.value.diagnostics[0]
    assert d.code == "R0101" and "Theorem IV.2" in d.message and "24.36" in d.message


def test_ruled_out_heading_change_is_not_an_action_when_not_strict():
    m = build_model(Locomotion(heading_changes=(-45.0, -22.5, 0.0, 22.5, 45.0)), strict=False)
    assert m.H == 16 and m.turn_units == (-1, 0, 1)  # +-45 dropped, granularity from the rest
    assert any("+45 deg" in r["action"] and "Theorem IV.2" in r["reason"] for r in m.ruled_out)


def test_keyframe_library_restricts_the_turning_step(paper_model_raw):
    """The game's keyframe rules are the lateral kernel's library (``specc.rom.kernel``): after
    a turn towards the stance foot only the shortest away turn, never 0.52 m; straight steps of
    every length only after a straight step or an away turn."""
    from specc import rom

    m = paper_model_raw
    k = rom.lateral_kernel(Locomotion())
    i52 = m.step_lengths.index(0.52)
    for r in m.turn_rules:
        sr = 1 if r.stance == "left" else -1
        for lt in r.last_turns:
            label = rom.band_target(-lt * m.g_deg, -sr)  # the keyframe before, other foot
            want = {m.step_lengths.index(d) for d in k.lengths(-r.turn * m.g_deg, sr, label)}
            assert set(r.steps) == want, r
    away = [r for r in m.turn_rules if "d_+" in r.reason]
    assert away and all(i52 not in r.steps for r in away)
    g = action_game(m, "right")
    labels = [c.label for c in g.sys_safety]
    assert sum("keyframe library" in s for s in labels) == len(m.turn_rules)
