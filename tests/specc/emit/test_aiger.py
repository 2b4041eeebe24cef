"""The strategy as an AIGER circuit, simulated by an independent library (py-aiger parses the
text and simulates the circuit) against the table on random walks: 10,000 steps per game, the
circuit's outputs equal the table node's at every step. Also: the header's counts, and the
reset on inputs the strategy has no node for."""

import random
from pathlib import Path

import aiger
import numpy as np
import pytest

from specc.emit.aiger import strategy_aiger
from specc.emit.table import build_table
from specc.pipeline import load_games
from specc.synth import SynthOptions, solve

ROOT = Path(__file__).resolve().parents[3]


def _bits(var, value):
    """Offset binary, least significant first, named as TLSF signals (written out here)."""
    t = var.type
    if not hasattr(t, "lo") and not hasattr(t, "values"):
        return {var.name: bool(value)}
    lo, hi = (t.lo, t.hi) if hasattr(t, "lo") else (0, len(t.values) - 1)
    return {f"{var.name}@{i}": bool(((value - lo) >> i) & 1) for i in range((hi - lo).bit_length())}


def _named(vars_, row):
    out = {}
    for v, x in zip(vars_, row):
        out.update(_bits(v, x))
    return out


def _table(spec, k=0):
    g = load_games(str(ROOT / "specs" / spec))[k]
    r = solve(g, SynthOptions(strategy="explicit"))
    assert r.realizable
    return build_table(r.strategy, g.name, max(1, len(g.sys_liveness)))


LANES, STEPS = 250, 40  # 10,000 steps per game: 250 random walks of 40 steps each


@pytest.mark.parametrize(
    "spec",
    [
        "corridor.spec",
        "patrol.spec",
        "warehouse.spec",
        pytest.param("nav_two_rooms.spec", marks=pytest.mark.slow),
    ],
)
def test_circuit_equals_table_on_random_walks(spec):
    """py-aiger evaluates the circuit once per time step for all walks at once: its ``lift``
    reads every wire as a numpy Boolean vector with one lane per walk."""
    t = _table(spec)
    circ = aiger.parse(strategy_aiger(t).decode())
    assert circ.inputs == set(_named(t.inputs, t.node_inputs[0]))
    assert circ.outputs == set(_named(t.outputs, t.node_outputs[0]))
    rng = random.Random(spec)
    ins, outs = t.node_inputs.tolist(), t.node_outputs.tolist()
    initial = t.initial.tolist()
    nodes = [None] * LANES
    latches = None
    checked = 0
    for step in range(STEPS):
        for k in range(LANES):
            if nodes[k] is None:  # the first step: the first initial node with those inputs
                x = ins[rng.choice(initial)]
                nodes[k] = next(s for s in initial if ins[s] == x)
            else:
                nodes[k] = rng.choice(t.successors(nodes[k]).tolist())
        rows = [_named(t.inputs, ins[n]) for n in nodes]
        lanes = {name: np.array([r[name] for r in rows]) for name in circ.inputs}
        got, latches = circ(lanes, latches=latches, lift=lambda v: _lane(v))
        for name in circ.outputs:
            want = np.array([_named(t.outputs, outs[n])[name] for n in nodes])
            assert np.array_equal(np.asarray(got[name]), want), (spec, step, name)
        checked += LANES
    assert checked == 10_000


def _lane(v):
    return v if isinstance(v, np.ndarray) else np.full(LANES, bool(v))


def test_inputs_without_a_node_reset_the_circuit():
    t = _table("patrol.spec")
    circ = aiger.parse(strategy_aiger(t).decode())
    ins = t.node_inputs.tolist()
    first = ins[int(t.initial[0])]
    seen = {tuple(ins[s]) for s in t.initial.tolist()}
    lo = [v.domain.start for v in t.inputs]
    hi = [v.domain.stop - 1 for v in t.inputs]
    bad = next(
        (a, b)
        for a in range(lo[0], hi[0] + 1)
        for b in range(lo[1], hi[1] + 1)
        if (a, b) not in seen
    )
    sim = circ.simulator()
    next(sim)
    out, latches = sim.send(_named(t.inputs, bad))
    assert not any(out.values()) and not any(latches.values())
    out, _ = sim.send(_named(t.inputs, first))  # and starts again from the initial nodes
    assert out == _named(t.outputs, t.node_outputs[int(t.initial[0])])


def test_header_and_determinism():
    t = _table("warehouse.spec")
    a, b = strategy_aiger(t), strategy_aiger(t)
    assert a == b
    m, i, l, o, n_and = map(int, a.decode().split("\n")[0].split()[1:])
    assert m == i + l + n_and
    assert 2**l > t.n_nodes
    assert i == sum(len(_bits(v, v.domain.start)) for v in t.inputs)
    assert o == sum(len(_bits(v, v.domain.start)) for v in t.outputs)
