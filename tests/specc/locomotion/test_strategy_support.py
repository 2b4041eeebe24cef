"""The action game's symbolic strategy reads the current state only through the goal test.

Its transition guarantees and the fixpoint targets mention next-state bits only (the waypoint,
heading and flags after the step, the next action), and the goal ``reach the exit cell`` the
current waypoint. A strategy relation restricted to the winning region Z(x, y) would depend on
every current bit as well; on the 26x26 games that product (bits interleaved with their primed
copies) was 100x larger than the strategy itself (1.37M against 10.9k nodes) and took minutes.
"""

from __future__ import annotations

from specc import synth
from specc.locomotion.game import action_game


def test_strategy_depends_on_the_current_state_only_through_the_goal(small_model):
    g = action_game(small_model, "left")
    res = synth.solve(g, synth.SynthOptions(strategy="symbolic", progress=False))
    assert res.realizable
    sym = res.symbolic
    rel = sym.rel
    mgr = rel.mgr
    current = set(rel.X) | set(rel.Y)
    goal_bits = mgr.support(rel.sys_live[0])
    assert goal_bits and goal_bits <= set(rel.bb.bits["fx"]) | set(rel.bb.bits["fy"])
    for s in sym.strategies:
        assert mgr.support(s) & current <= goal_bits
