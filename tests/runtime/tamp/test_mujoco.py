"""``--physics mujoco``: the biped walks the loop's footholds in the scene built from world.json.

Oracles: the same episode in ROM physics (the commanded footholds land exactly; the strategies'
discrete choices are the same as long as the biped lands in the same fine cells), MuJoCo's own
sole positions (the Touchdown events) against the commands, the trace's obstacle positions
against the mocap bodies the simulator holds."""

import math

import numpy as np
import pytest

from runtime.tamp import run_episode
from runtime.tamp.mujoco_physics import MujocoPhysics

STEPS = 6  # a stop and five keyframes with heading changes (the PSP's run on this seed)


@pytest.fixture(scope="module")
def runs(small_dir):
    """The PSP planner's episode in both physics, every MuJoCo step's command and touchdown."""
    record = []
    real_walk = MujocoPhysics.walk

    def walk(self, cmd, on_tick):
        rep = real_walk(self, cmd, on_tick)
        mocap = [tuple(self.walker.data.mocap_pos[i][:2]) for i in self.mocap]
        record.append((cmd, rep, mocap))
        return rep

    MujocoPhysics.walk = walk
    try:
        mj = run_episode(small_dir, steps=STEPS, seed=0, physics="mujoco", backend="bin")
    finally:
        MujocoPhysics.walk = real_walk
    rom = run_episode(small_dir, steps=STEPS, seed=0, physics="rom", backend="bin")
    return mj, rom, record


def test_the_biped_walks_the_psp_footholds(runs):
    mj, rom, record = runs
    m = mj.metrics
    assert m["physics"] == "mujoco" and m["steps"] == STEPS and m["completed"]
    assert m["falls"] == 0 and m["collisions"] == 0 and m["belief_sound"] and m["missteps"] == 0
    assert len(record) == m["keyframes"] == STEPS - m["stops"]
    for cmd, rep, _ in record:
        landed = rep.feet[cmd.swing]
        assert math.dist(landed[:2], cmd.foothold[:2]) < 0.04  # MuJoCo's sole centre
        assert abs(landed[2] - cmd.foothold[2]) < 0.01
    # the same decisions as the ROM replay, footholds within a few centimetres of it
    assert [k.action for k in mj.trace.keyframes] == [k.action for k in rom.trace.keyframes]
    assert [k.tnd for k in mj.trace.keyframes] == [k.tnd for k in rom.trace.keyframes]
    for a, b in zip(mj.trace.keyframes, rom.trace.keyframes):
        assert math.dist(a.foothold[:2], b.foothold[:2]) < 0.05


def test_control_ticks_and_obstacle_bodies(runs):
    mj, _rom, record = runs
    ts = [tk[0] for tk in mj.trace.ticks]
    dts = {round(b - a, 6) for a, b in zip(ts, ts[1:])}
    assert dts == {0.002}  # every control tick reaches the loop
    by_t = {round(tk[0], 6): tk[3] for tk in mj.trace.ticks}
    for _cmd, rep, mocap in record:  # the bodies are where the loop last put them
        want = by_t[round(rep.t, 6)]
        assert [v for xy in mocap for v in xy] == pytest.approx([v for xy in want for v in xy])
    assert mj.timing["physics"] == "mujoco" and mj.timing["real_time_factor"] > 0
    assert mj.timing["physics_setup_cpu_s"] > 0


def test_rendered_frames(runs, tmp_path):
    """Stills and a GIF replayed from the run's snapshots (skipped without a GL platform)."""
    from PIL import Image

    from runtime.tamp.render import GIF_SPEEDUP, SNAPSHOT_DT, STILLS, write_frames

    mj = runs[0]
    snaps = mj.snapshots
    t = [s[0] for s in snaps.frames]
    assert t[0] <= SNAPSHOT_DT and all(
        abs(b - a - SNAPSHOT_DT) < 0.0021 for a, b in zip(t, t[1:])
    )  # one every SNAPSHOT_DT, on the 2 ms control ticks
    msg = write_frames(snaps, tmp_path)
    if "skipped" in msg:
        pytest.skip(msg)
    stills = sorted((tmp_path / "frames").glob("frame_*.png"))
    assert len(stills) == STILLS
    first, last = (np.asarray(Image.open(p).convert("L")) for p in (stills[0], stills[-1]))
    assert first.shape == last.shape and (first != last).any()  # the robot walked
    gif = Image.open(tmp_path / "walk.gif")
    assert gif.n_frames == -(-len(snaps.frames) // GIF_SPEEDUP)


def _cmd(i, side, pos, T=0.6):
    from runtime.tamp.physics import StepCommand

    return StepCommand(i, side, pos, 0.0, 0.5 * T, 0.5 * T, T, 0.4, pos, (0.0, 0.0))


def test_a_stop_closes_the_feet_and_the_sides_still_alternate(small_dir):
    """After three 0.38 m steps a 2 s stop leaves the feet side by side (two closing steps,
    MuJoCo's soles as the oracle), and the next step, with the other foot, walks on."""
    from runtime.tamp.world import load_world

    w = load_world(small_dir / "world.json")
    x0, y0 = w.centre(tuple(w.start))
    phys = MujocoPhysics()
    phys.start(w, {"left": (x0, y0 + 0.15, 0.0), "right": (x0, y0 - 0.15, 0.0)}, 0.0, None, [])
    ticks = []

    def on_tick(tk):
        ticks.append(tk)
        return []

    for i, side in enumerate(("left", "right", "left")):
        y = y0 + (0.15 if side == "left" else -0.15)
        phys.walk(_cmd(i, side, (x0 + 0.38 * (i + 1), y, 0.0)), on_tick)
    t0 = ticks[-1].t
    rep = phys.stand(2.0, on_tick)
    assert not rep.fallen and rep.t >= t0 + 2.0 - 1e-9
    left, right = rep.feet["left"], rep.feet["right"]
    assert abs(left[0] - right[0]) < 0.03  # beside each other along the heading (east)
    assert 0.12 <= left[1] - right[1] <= 0.38
    assert len(phys.walker.touchdowns) == 5  # three steps and two closing steps
    rep = phys.walk(_cmd(3, "right", (x0 + 0.38 * 4, y0 - 0.15, 0.0)), on_tick)
    assert not rep.fallen and math.dist(rep.feet["right"][:2], (x0 + 1.52, y0 - 0.15)) < 0.04
