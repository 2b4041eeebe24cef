"""The closed-form LIP reference and the online gait built on it.

Oracles: numerical integration of the LIP from the reference's own initial state (an exact
solution must be reproduced), the LIP equation itself, and the footstep geometry."""

import math

import numpy as np
import pytest

from runtime.biped.gait import Gait, GaitTiming
from runtime.biped.plan import Footstep
from runtime.biped.reference import LIPReference, Segment

W = math.sqrt(9.81 / 0.98)


def _segments():
    z = [np.array(p, float) for p in ([0, 0], [0, -0.1], [0.3, 0.1], [0.3, 0.0])]
    return [
        Segment(0.0, 0.5, z[0], z[0]),
        Segment(0.5, 1.0, z[0], z[1]),
        Segment(1.0, 1.4, z[1], z[1]),
        Segment(1.4, 1.8, z[2], z[2]),
        Segment(1.8, 2.2, z[2], z[3]),
    ]


def test_reference_solves_the_lip_and_comes_to_rest():
    ref = LIPReference(_segments(), np.zeros(2), W)
    for t in np.linspace(0.01, 3.0, 37):
        c, v, a, z = ref.at(t)
        assert a == pytest.approx(W * W * (c - z), abs=1e-9)
    c_end, v_end, _, _ = ref.at(8.0)
    assert c_end == pytest.approx([0.3, 0.0], abs=1e-4) and np.abs(v_end).max() < 1e-3
    # RK4 integration of c'' = w^2 (c - z(t)) from the reference's state at t = 0.3
    c, v, _, _ = ref.at(0.3)
    t, dt = 0.3, 1e-4

    def f(t, y):
        return np.concatenate([y[2:], W * W * (y[:2] - ref.at(t)[3])])

    y = np.concatenate([c, v])
    while t < 1.3 - 1e-12:
        k1 = f(t, y)
        k2 = f(t + dt / 2, y + dt / 2 * k1)
        k3 = f(t + dt / 2, y + dt / 2 * k2)
        k4 = f(t + dt, y + dt * k3)
        y, t = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4), t + dt
    assert y[:2] == pytest.approx(ref.at(1.3)[0], abs=2e-5)
    assert y[2:] == pytest.approx(ref.at(1.3)[1], abs=2e-4)


def _walk_gait(n, length=0.3, width=0.22, T=0.4):
    feet = {"left": np.array([0, width / 2, 0.0]), "right": np.array([0, -width / 2, 0.0])}
    g = Gait(feet, 0.0, 0.98, np.zeros(3), GaitTiming(settle=0.3))
    steps = [
        Footstep(
            "left" if i % 2 == 0 else "right",
            np.array([length * (i + 1), (width / 2) * (1 if i % 2 == 0 else -1), 0.0]),
            0.0,
            T,
        )
        for i in range(n)
    ]
    return g, steps


def _run_ideal(g, dt=0.004, t_end=10.0, feed=None):
    """Advance the gait with ideal touchdowns at the planned times and footholds."""
    t, log = 0.0, []
    while t < t_end:
        g.update(t)
        if g.phase == "single" and g.t_step(t) >= g.current.T - 1e-9:
            g.touchdown(t, g.planned(g.current))
            if feed:
                feed(g, t)
        log.append((t, g.phase, *g.com_ref(t)))
        t += dt
    return log


def test_online_queue_gives_the_same_reference_as_the_whole_plan():
    g_all, steps = _walk_gait(8)
    for s in steps:
        g_all.append(s, 0.0)
    log_all = _run_ideal(g_all, t_end=6.0)
    g_on, _ = _walk_gait(8)
    queue = list(steps)
    for _ in range(8):  # everything known in advance, appended one by one at t = 0
        g_on.append(queue.pop(0), 0.0)
    log_on = _run_ideal(g_on, t_end=6.0)
    for a, b in zip(log_all, log_on):
        assert a[1] == b[1] and np.allclose(a[2], b[2], atol=1e-12)
    # the walk ends at rest between the last two footholds
    c_end = log_all[-1][2]
    assert c_end[:2] == pytest.approx([0.5 * (steps[-1].pos[0] + steps[-2].pos[0]), 0.0], abs=2e-3)


@pytest.mark.parametrize("preview", [2, 3])
def test_short_preview_walks_and_stops(preview):
    """Footsteps fed while walking (one appended at each touchdown, ``preview`` queued at the
    start, so preview - 1 beyond the current step): no stop until the last footstep, the
    reference stays within the footholds' span and ends at rest."""
    g, steps = _walk_gait(10)
    queue = list(steps)
    for _ in range(preview):
        g.append(queue.pop(0), 0.0)

    def feed(gait, t):
        if queue:
            gait.append(queue.pop(0), t)

    log = _run_ideal(g, t_end=7.0, feed=feed)
    xs = np.array([row[2][0] for row in log])
    assert xs.min() > -0.05 and xs.max() < steps[-1].pos[0] + 0.05
    assert g.started == 10 and log[-1][1] == "stand"
    assert abs(log[-1][3][0]) < 5e-3  # at rest
    first_stop = next(i for i, row in enumerate(log) if row[1] == "stop")
    assert all(row[1] != "single" for row in log[first_stop:])  # stopped only at the end


def test_stop_and_restart_when_the_queue_runs_dry():
    g, steps = _walk_gait(6)
    for s in steps[:2]:
        g.append(s, 0.0)
    log = _run_ideal(g, t_end=4.0)
    assert log[-1][1] == "stand" and g.started == 2
    for s in steps[2:]:
        g.append(s, 4.0)
    t = 4.0
    phases = set()
    while t < 9.0:
        g.update(t)
        phases.add(g.phase)
        if g.phase == "single" and g.t_step(t) >= g.current.T - 1e-9:
            g.touchdown(t, g.planned(g.current))
        t += 0.002
    assert g.started == 6 and g.phase == "stand" and {"shift", "single", "stop"} <= phases
