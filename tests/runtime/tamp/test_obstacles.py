"""Obstacle policies, scripts and continuous motion against the spec's assumptions."""

import json
import math
import random

import pytest

from runtime.errors import RuntimeFault
from runtime.tamp.obstacles import (
    GreedyPolicy,
    Motion,
    RandomPolicy,
    ScriptPolicy,
    ScriptViolation,
    in_the_way,
    load_script,
    make_policy,
)
from runtime.tamp.world import load_world


@pytest.fixture(scope="module")
def world(small_dir):
    return load_world(small_dir / "world.json")


def _walk(world, policy, turns, seed):
    rng = random.Random(seed)
    cells = policy.start(world)
    p = world.index[tuple(world.start)]
    for t in range(1, turns):
        a, c = rng.choice(sorted(world.moves[p].items()))
        standing = c == p
        nxt = policy.next(t, cells, p, c, standing)
        for i, (x, y) in enumerate(zip(cells, nxt)):
            assert y in world.obstacles[i].reach[x]  # speed and neighbourhood
            assert y in world.obstacles[i].allowed
            assert not (standing and y == p)  # never onto a robot that stands still
        yield p, c, cells, nxt
        cells, p = nxt, c


@pytest.mark.parametrize("cls", [RandomPolicy, GreedyPolicy])
def test_policies_keep_the_assumptions(world, cls):
    for seed in range(5):
        for _ in _walk(world, cls(world, seed), 200, seed):
            pass


def test_random_is_uniform_over_the_allowed_moves(world):
    pol = RandomPolicy(world, 0)
    x = world.index[(1, 3)]
    counts = {}
    for _ in range(6000):
        (y,) = pol.next(1, [x], world.index[(3, 0)], world.index[(3, 0)], False)
        counts[y] = counts.get(y, 0) + 1
    assert set(counts) == set(world.obstacles[0].reach[x])
    assert max(counts.values()) / min(counts.values()) < 1.25


def test_greedy_chases_then_backs_off(world):
    pol = GreedyPolicy(world, 0, patience=3)
    robot = world.index[(3, 0)]
    cells = [world.index[(0, 4)]]
    d = []
    for t in range(1, 30):
        cells = pol.next(t, cells, robot, robot, True)
        r, c = world.cells[cells[0]]
        d.append(abs(r - 3) + abs(c - 0))
    assert min(d) == 1  # it comes next to the robot
    # and does not stay in the way for ever: out of the way at some turn after reaching it
    first = d.index(1)
    assert any(not in_the_way(world, 0, world.index[(3, 0)], robot) or x > 2 for x in d[first:])
    assert max(d[first:]) >= 3


def _script(tmp_path, cells, name="bot", **extra):
    p = tmp_path / "s.json"
    doc = {"format": "tamp-obstacle-script", "obstacles": {name: cells}}
    doc.update(extra)
    p.write_text(json.dumps(doc))
    return p


def test_script_is_read_and_followed(world, tmp_path):
    cells = [[0, 4], [0, 3], [0, 3], [1, 3]]
    s = load_script(_script(tmp_path, cells), world)
    pol = ScriptPolicy(world, s)
    assert pol.start(world) == [world.index[(0, 4)]]
    robot = world.index[(3, 0)]
    got = [pol.next(t, None, robot, robot, False)[0] for t in range(1, 6)]
    assert [world.cells[x] for x in got] == [(0, 3), (0, 3), (1, 3), (1, 3), (1, 3)]


@pytest.mark.parametrize(
    "cells, code, words",
    [
        ([[0, 4], [2, 4]], "RT0304", "beyond its speed"),
        ([[0, 4], [1, 3]], "RT0304", "beyond its speed"),  # diagonal, 4-neighbourhood
        ([[0, 4], [1, 1]], "RT0304", "not a cell it may occupy"),  # static
        ([[0, 4], [0, 5]], "RT0304", "not a cell it may occupy"),  # off the map
        ([[0, 3]], "RT0304", "the spec says"),  # not its start
        ([[0, 4], "x"], "RT0303", "is not [row, col]"),
        ([], "RT0303", "expected a list"),
    ],
)
def test_script_that_breaks_the_assumptions_is_refused(world, tmp_path, cells, code, words):
    with pytest.raises(RuntimeFault) as e:
        load_script(_script(tmp_path, cells), world)
    assert e.value.code == code and words in e.value.message


def test_script_format_and_names(world, tmp_path):
    with pytest.raises(RuntimeFault) as e:
        load_script(_script(tmp_path, [[0, 4]], name="other"), world)
    assert e.value.code == "RT0304"
    p = tmp_path / "bad.json"
    p.write_text("[1, 2")
    with pytest.raises(RuntimeFault) as e:
        load_script(p, world)
    assert e.value.code == "RT0303"
    p.write_text(json.dumps({"obstacles": {}}))
    with pytest.raises(RuntimeFault) as e:
        load_script(p, world)
    assert e.value.code == "RT0303"


def test_script_onto_a_standing_robot_stops(world, tmp_path):
    s = load_script(_script(tmp_path, [[0, 4], [0, 3]]), world)
    pol = ScriptPolicy(world, s)
    robot = world.index[(0, 3)]
    with pytest.raises(ScriptViolation, match="standing robot"):
        pol.next(1, None, robot, robot, True)


def test_motion_is_continuous_and_goes_round_the_robot(world):
    # a diagonal move is not possible for this 4-neighbour obstacle; the path helper still
    # takes minimal 4-connected paths through allowed cells and avoids the robot's cells
    a, b = world.index[(2, 2)], world.index[(3, 3)]
    robot = world.index[(2, 3)]
    m = Motion(world, 0, a, b, avoid=frozenset({robot}))
    assert m.points[0] == world.centre((2, 2)) and m.points[-1] == world.centre((3, 3))
    assert world.centre((2, 3)) not in m.points  # through (3, 2) instead
    prev = m.at(0.0)
    for k in range(1, 101):
        p = m.at(k / 100)
        assert math.dist(p, prev) <= m.total / 100 + 1e-9
        prev = p
    assert m.at(1.0) == world.centre((3, 3))
    assert Motion(world, 0, a, a).at(0.7) == world.centre((2, 2))


def test_unknown_policy(world):
    with pytest.raises(RuntimeFault) as e:
        make_policy("chase", world, 0)
    assert e.value.code == "RT0302"
