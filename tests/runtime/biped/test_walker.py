"""The online walking API (runtime.biped.walker), as the task-and-motion-planning loop uses it:
footsteps streamed while walking, world geometry added before compilation, touchdown events.

Oracles: the simulator's own state (sole positions from MuJoCo, torso pose) against the
footsteps handed in; the scene's geometry read back from the compiled model."""

import math

import mujoco
import numpy as np
import pytest

from runtime.biped.walker import Footstep, Walker
from runtime.errors import RuntimeFault

STEP_X = (1.05, 1.65)  # a 0.1 m high box the walk crosses


def _scene(spec):
    x0, x1 = STEP_X
    spec.worldbody.add_geom(
        name="box_step",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[(x1 - x0) / 2, 0.5, 0.05],
        pos=[(x0 + x1) / 2, 0.0, 0.05],
    )
    body = spec.worldbody.add_body(name="cart", mocap=True, pos=[3.0, 2.0, 0.3])
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.3, 0.3, 0.0])


def _ground(x, y):
    return 0.1 if STEP_X[0] <= x <= STEP_X[1] and abs(y) <= 0.5 else 0.0


def _stream(n, x0=0.0, y0=0.0, yaw=0.0, width=0.22, length=0.3, T=0.4, ground=_ground):
    c, s = math.cos(yaw), math.sin(yaw)
    out = []
    for i in range(n):
        side = "left" if i % 2 == 0 else "right"
        lx, ly = length * (i + 1), width / 2 * (1 if side == "left" else -1)
        x, y = x0 + c * lx - s * ly, y0 + s * lx + c * ly
        out.append(Footstep(side, np.array([x, y, ground(x, y)]), yaw, T))
    return out


def test_streamed_footsteps_over_a_box_with_a_moving_obstacle():
    w = Walker(ground=_ground, scene=_scene)
    assert (
        w.model.nmocap == 1
        and mujoco.mj_name2id(w.model, mujoco.mjtObj.mjOBJ_GEOM, "box_step") >= 0
    )
    plan = _stream(7)
    queue = list(plan)
    for _ in range(3):  # the current step and two beyond it
        w.append(queue.pop(0))
    seen = []
    while w.data.time < 4.8 and not w.fallen:
        for td in w.tick():
            seen.append(td)
            if queue:
                w.append(queue.pop(0))
        w.data.mocap_pos[0, 1] -= 0.0005  # the caller moves its obstacle between ticks
    st = w.state
    assert not st.fallen and st.steps_done == 7 and st.pending == 0 and not st.walking
    assert [td.index for td in seen] == list(range(7))
    for td, fs in zip(seen, plan):
        assert td.side == fs.side
        assert np.linalg.norm(td.pos[:2] - fs.pos[:2]) < 0.03  # realised foothold (MuJoCo)
        assert abs(td.pos[2] - fs.pos[2]) < 0.01  # on top of the box where planned
    assert w.data.mocap_pos[0, 1] < 2.0
    assert abs(st.torso_yaw) < math.radians(3) and st.support == "double"


def test_start_pose_and_stop_restart():
    w = Walker(start=(1.0, -0.5, math.radians(30)))
    st = w.state
    assert st.com[:2] == pytest.approx([1.0, -0.5], abs=0.01)
    assert st.torso_yaw == pytest.approx(math.radians(30), abs=1e-3)
    steps = _stream(4, 1.0, -0.5, math.radians(30), ground=lambda x, y: 0.0)
    for fs in steps[:2]:
        w.append(fs)
    while w.data.time < 2.8:
        w.tick()
    assert w.state.steps_done == 2 and not w.state.walking  # ran dry: stopped and standing
    for fs in steps[2:]:
        w.append(fs)
    while w.data.time < 4.8:
        w.tick()
    st = w.state
    assert st.steps_done == 4 and not st.fallen
    assert np.linalg.norm(w.touchdowns[-1].pos[:2] - steps[-1].pos[:2]) < 0.03


@pytest.mark.parametrize(
    "bad",
    [
        Footstep("middle", np.zeros(3), 0.0, 0.4),
        Footstep("left", np.zeros(3), 0.0, 0.0),
        Footstep("left", np.array([np.nan, 0, 0]), 0.0, 0.4),
    ],
)
def test_bad_footsteps_are_refused(bad):
    w = Walker()
    with pytest.raises(RuntimeFault) as e:
        w.append(bad)
    assert e.value.code == "RT0107"


@pytest.mark.slow
def test_keepout_is_respected_after_a_push_toward_it():
    """A wall at y = 0.28 m and a 0.25 m/s push toward it mid-step: with the wall set as a
    keep-out half-plane no foothold comes within b_safety of it and the robot recovers, while
    the same push without the keep-out steps past that margin (so the constraint is what held
    the foot back). Measured on the simple model: it recovers up to 0.28 m/s with the keep-out
    and falls at 0.3 m/s (without it, 0.3 m/s steps 8 cm past the margin and recovers)."""

    def pushed(keepout):
        w = Walker()
        w.keepout = keepout
        for fs in _stream(10, ground=lambda x, y: 0.0):
            w.append(fs)
        t_mid = w.gait.timing.settle + w.gait.timing.shift + 2 * 0.4 + 0.2
        w.ctl.push = (t_mid - 0.05, 0.1, np.array([0, 1.0, 0]) * w.robot.mass * 0.25 / 0.1)
        while w.data.time < 6.5 and not w.fallen:
            w.tick()
        return w

    w = pushed([(0.0, 1.0, 0.28)])
    margin = 0.28 - w.robot.params.b_safety
    assert not w.fallen and len(w.touchdowns) == 10
    assert max(td.pos[1] for td in w.touchdowns) <= margin + 0.005
    free = pushed([])
    assert max(td.pos[1] for td in free.touchdowns) > margin + 0.01


def test_bench_steps_every_lever_in_one_process():
    """The bench's levers walk side by side (tick by tick in turn) and report per lever."""
    from runtime.biped import bench

    out = bench.main(
        ["--seconds", "0.1", "--repeat", "1", "--levers", "sparse-M,gram", "--models", "simple"]
    )
    assert set(out) == {"simple/sparse-M", "simple/gram"}
    for v in out.values():
        assert not v["fell"] and v["tick_ms_median"] > 0 and v["qp_size"] == "20 var / 56 rows"
