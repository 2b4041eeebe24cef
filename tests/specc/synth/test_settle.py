"""The settling reordering policy (specc.synth.limits.Settle) against a scripted manager: it
freezes exactly when a reordering moves the order by less than the threshold, and thaws when
the live nodes grow past ``regrow`` times their number at freezing."""

import sys
from pathlib import Path

from specc.pipeline import load_games
from specc.synth import SynthOptions, solve
from specc.synth.limits import Settle

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from oracles.bench import bench_dir  # noqa: E402


class Scripted:
    """What Settle reads from a manager, set by the test."""

    def __init__(self, order):
        self.order, self.count, self.live, self.on = list(order), 0, 100, True

    def reorderings(self):
        return self.count

    def level_of(self, name):
        return self.order.index(name)

    def live_nodes(self):
        return self.live

    def set_reordering(self, on, method="group-sift"):
        self.on = on
        return True


NAMES = [f"v{k}" for k in range(10)]


def test_freezes_only_when_the_order_stops_moving():
    m = Scripted(NAMES)
    s = Settle(m, NAMES, "sift", 0.05, 8.0)
    s.poll()
    assert m.on  # no reordering yet
    m.order = NAMES[::-1]  # a reversal moves every variable: footrule 50 of max 50
    m.count += 1
    s.poll()
    assert m.on and s.freezes == 0
    m.order = NAMES[::-1]  # the next reordering keeps the order: settled
    m.order[0], m.order[1] = m.order[1], m.order[0]  # one swap: footrule 2 / 50 = 0.04
    m.count += 1
    s.poll()
    assert not m.on and s.freezes == 1 and s.frozen_nodes == 100


def test_thaws_on_growth_and_can_settle_again():
    m = Scripted(NAMES)
    s = Settle(m, NAMES, "sift", 0.05, 8.0)
    m.count += 1
    s.poll()  # unchanged order: freeze
    assert not m.on
    m.live = 800
    s.poll()
    assert not m.on  # 8x exactly is not past 8x
    m.live = 801
    s.poll()
    assert m.on and s.thaws == 1
    m.count += 1
    m.order = NAMES[1:] + NAMES[:1]  # v0 moves 9 levels, the rest 1: 18 / 50 = 0.36
    s.poll()
    assert m.on and s.freezes == 1


def test_settled_and_sifting_runs_agree_on_amba():
    """Freezing the order changes only the time: the same winning region and the same number of
    fixpoint steps as sifting throughout. ``reorder_settle=1`` freezes at the first reordering
    of the fixpoint (when CUDD reorders depends on when Python frees nodes, so whether the 5%
    rule fires on a given run is not asserted; the scripted tests above pin the rule)."""
    bench = bench_dir()
    (g,) = load_games(str(bench / "specs" / "amba_gr1" / "amba_gr1_3.slugsin"))
    frozen = solve(g, SynthOptions(strategy="none", progress=False, reorder_settle=1.0))
    sifting = solve(g, SynthOptions(strategy="none", progress=False, reorder_settle=0))
    assert frozen.stats["reorder_freezes"][0] >= 1 and sifting.stats["reorder_freezes"] is None
    assert frozen.realizable and sifting.realizable
    assert frozen.stats["cpre_steps"] == sifting.stats["cpre_steps"]
    assert frozen.stats["winning_states"] == sifting.stats["winning_states"] > 0
