"""peek/peek_init answer what step/init would, and leave the controller where it was."""

import shutil

import pytest

from runtime.strategy import NotInitialised, StrategyError, open_game
from specc.emit import emit_file, write_artifacts
from specc.emit.synthetic import fake_result, random_strategy

BACKENDS = ["table", "bin"] + (["c"] if shutil.which("cc") else [])


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("peek")
    strat = random_strategy(40, seed=11)
    write_artifacts(
        d,
        emit_file(
            [fake_result(strat, "g", n_goals=1)], source_name="g.spec", source_sha256="e" * 64
        ),
    )
    return d


@pytest.mark.parametrize("backend", BACKENDS)
def test_peek_equals_step_and_moves_nothing(folder, backend):
    kw = {"build_dir": folder / "build"} if backend == "c" else {}
    a = open_game(folder, "g", backend, **kw)
    b = open_game(folder, "g", backend, **kw)
    ref = open_game(folder, "g", "table")
    with pytest.raises(NotInitialised):
        a.peek([0] * len(a.inputs))
    first = ref.table.node_inputs[ref.table.initial[0]].tolist()
    assert a.peek_init(first) == b.init(first) == a.init(first) == ref.init(first)
    for _ in range(60):
        node = ref.node
        succ = ref.allowed_inputs()
        x = list(succ[(node * 7) % len(succ)])
        before = a.node
        assert a.peek(x) == b.step(x)
        assert a.node == before
        assert a.step(x) == ref.step(x)
        assert a.node == b.node
    bad = [v.hi + 1 for v in a.inputs]
    with pytest.raises(StrategyError):
        a.peek(bad)
    assert a.node == b.node
