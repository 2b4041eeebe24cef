"""Monitors on synthetic ticks, against geometry computed here (the oracle)."""

import math

import pytest

from runtime.tamp.monitors import Monitors, entry_exit_cells
from runtime.tamp.physics import RomPhysics, StepCommand
from runtime.tamp.world import load_world


@pytest.fixture(scope="module")
def world(small_dir):
    return load_world(small_dir / "world.json")


def test_collisions_count_contact_episodes(world):
    m = Monitors(world, robot_radius=0.25, obstacle_radius=0.3)
    com = (5.0, 5.0, 1.0)
    feet = {"left": (5.0, 5.2, 0.0), "right": (5.0, 4.8, 0.0)}
    for d in (3.0, 1.0, 0.5, 0.52, 3.0, 0.4, 3.0):  # two contacts (< 0.55 m centre distance)
        m.tick(0.0, com, feet, [(5.0 + d, 5.0)], None)
    assert m.collisions.count == 2
    assert m.min_centre_distance == pytest.approx(0.4)
    assert m.min_clearance == pytest.approx(0.4 - 0.55)


def test_feet_count_against_the_obstacle_too(world):
    m = Monitors(world, robot_radius=0.25, obstacle_radius=0.3)
    m.tick(0.0, (5.0, 5.0, 1.0), {"left": (5.0, 5.6, 0.0)}, [(5.0, 5.85)], None)
    assert m.collisions.count == 1  # the foot is 0.25 m from the obstacle's centre


def test_static_cells_and_the_map_edge(world):
    m = Monitors(world)
    inside = world.centre((1, 1))  # a static cell of the small map
    m.tick(0.0, (*inside, 1.0), {}, [], None)
    m.tick(0.1, (-0.1, 1.0, 1.0), {}, [], None)  # off the map, still in contact: one episode
    m.tick(0.2, (*world.centre((2, 0)), 1.0), {}, [], None)
    m.tick(0.3, (-0.1, 1.0, 1.0), {}, [], None)
    assert m.static.count == 2


def test_waypoint_clearance_is_the_distance_to_the_guarded_neighbours(world):
    m = Monitors(world)
    cell = (2, 3)
    entry, exit_ = entry_exit_cells(cell, "S", "N")
    assert (entry, exit_) == ((3, 3), (1, 3))
    x0, y1 = world.corner(cell)
    L = world.L
    bad = 0
    for fx, fy in ((0.45, 1.0), (1.35, 1.35), (2.2, 0.3), (0.2, 2.6), (2.5, 1.0)):
        p = (x0 + fx, y1 - fy)
        got = m.keyframe(p, (cell, entry, exit_))
        # brute force: distance to the squares of the six guarded neighbours
        want = math.inf
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                nb = (cell[0] + dr, cell[1] + dc)
                if nb in (cell, entry, exit_):
                    continue
                cx0, cy1 = world.corner(nb)
                ddx = max(cx0 - p[0], 0, p[0] - (cx0 + L))
                ddy = max((cy1 - L) - p[1], 0, p[1] - cy1)
                want = min(want, math.hypot(ddx, ddy))
        assert got == pytest.approx(want)
        bad += want < world.fine.b_safety
    assert 0 < bad < 5 and m.clearance_violations == bad  # both kinds of point were tried


def test_rom_physics_replays_the_plan_and_ticks(world):
    from runtime.psp import ApexState, PhaseSpacePlanner

    pl = PhaseSpacePlanner(ApexState(foot=(1.0, 1.0, 0.0), stance=1))
    res = pl.step(0.42, 22.5, 0.1)
    ph = RomPhysics(tick=0.01)
    feet = {"left": (1.0, 1.0, 0.0), "right": (1.0, 0.72, 0.0)}
    ph.start(world, feet, 0.0, pl.history[0].geometry.com(0.0)[0], [])
    ticks = []
    cmd = StepCommand(
        0,
        "right",
        res.foot_n,
        res.next_state.heading,
        res.t_fhws,
        res.t_shws,
        res.t_alip,
        res.v_apex_n,
        res.com_switch,
        res.vel_switch,
        res.geometry,
    )
    rep = ph.walk(cmd, lambda tk: ticks.append(tk) or [])
    assert rep.feet["right"] == res.foot_n and rep.feet["left"] == feet["left"]
    assert rep.t == pytest.approx(res.t_fhws + res.t_shws)
    assert rep.com[:2] == pytest.approx(res.next_state.com()[:2])
    # the swing foot is in the air until the switch, then stands on the new foothold
    for tk in ticks:
        on = tk.t >= res.t_fhws
        assert (tk.feet["right"] == res.foot_n) == on
        assert tk.support == ("right" if on else "left")
    gaps = [math.dist(a.com[:2], b.com[:2]) for a, b in zip(ticks, ticks[1:])]
    assert max(gaps) < 0.02  # continuous at 0.01 s ticks
    assert not ph.fallen()
