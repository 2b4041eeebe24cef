"""Simulation loop: MuJoCo at 1 kHz, the controller every ``ctrl_every`` physics steps."""

from __future__ import annotations

import math
import time

import mujoco


def fallen(robot, ground_z: float = 0.0, min_height: float = 0.55, max_tilt_deg: float = 35.0):
    d = robot.d
    z = d.xpos[robot.torso][2] - ground_z
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, d.xmat[robot.torso][8]))))
    return bool(z < min_height or tilt > max_tilt_deg)


def run(robot, ctrl, duration: float, ctrl_every: int = 2, on_tick=None, ground_fn=None):
    """Run for ``duration`` seconds. Returns dict with wall time, steps, fell flag/time."""
    m, d = robot.m, robot.d
    n = int(round(duration / m.opt.timestep))
    t0 = time.perf_counter()
    c0 = time.process_time()
    fell_t = None
    for i in range(n):
        if i % ctrl_every == 0:
            mujoco.mj_step1(m, d)
            ctrl.t = d.time
            if ctrl.push is not None:
                tp, dur, f = ctrl.push
                d.xfrc_applied[robot.torso, :3] = f if tp <= d.time < tp + dur else 0.0
            ctrl.step()
            if on_tick is not None:
                on_tick(d.time)
            mujoco.mj_step2(m, d)
        else:
            mujoco.mj_step(m, d)
        if i % 50 == 0:
            gz = ground_fn(d.xpos[robot.torso][:2]) if ground_fn else 0.0
            if fallen(robot, gz):
                fell_t = float(d.time)
                break
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    return {
        "wall": wall,
        "cpu": cpu,
        "sim_time": float(d.time),
        "duration": float(duration),
        "fell": fell_t is not None,
        "fell_t": fell_t,
    }
