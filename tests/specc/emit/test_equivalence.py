"""Equivalence: random environment traces through the Python table (JSON and binary), the
generated C code (ctypes) and the engine's symbolic strategy give the same outputs and memory at
every step; rejected inputs are rejected by all, with the documented error and no state change.

Specs: our own (written here) and the shared benchmarks (``bench.shared``, skipped if absent)."""

import random
import shutil
import sys
from pathlib import Path

import pytest

from runtime.strategy import AssumptionViolation, InputDomainError, load
from runtime.strategy.cbinding import CController
from runtime.strategy.errors import BY_CODE, SPECC_E_DOMAIN, SPECC_OK
from specc.emit import emit_file, write_artifacts
from specc.ir import InitMode
from specc.pipeline import load_games
from specc.synth import SynthOptions, solve

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # tests/ (for oracles)
from oracles.bench import bench_dir  # noqa: E402

pytestmark = pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler")


def _solve(game, init=InitMode.SLUGS):
    return solve(game, SynthOptions(init=init, strategy="explicit"))


OWN_SPECS = {
    # a robot on a ring of 6 cells with an intruder it must not meet, two goals, fairness
    "ring.structuredslugs": """
[INPUT]
intruder:0...5
alarm

[OUTPUT]
pos:0...5
siren

[ENV_INIT]
intruder = 3
! alarm

[SYS_INIT]
pos = 0
! siren

[ENV_TRANS]
intruder' = intruder | intruder' = intruder + 1 | intruder' + 1 = intruder | (intruder = 5 & intruder' = 0) | (intruder = 0 & intruder' = 5)
intruder' != pos

[SYS_TRANS]
pos' = pos | pos' = pos + 1 | pos' + 1 = pos | (pos = 5 & pos' = 0) | (pos = 0 & pos' = 5)
pos' != intruder'
siren' <-> alarm'

[ENV_LIVENESS]
intruder = 3

[SYS_LIVENESS]
pos = 0
pos = 2
""",
    # a counter with a negative range and an enum-free int input; one goal with a primed term
    "counter.structuredslugs": """
[INPUT]
req:-2...2

[OUTPUT]
acc:-3...3
grant

[ENV_INIT]
req = 0

[SYS_INIT]
acc = 0

[ENV_TRANS]
req' <= req + 1
req <= req' + 1

[SYS_TRANS]
acc' <= acc + 1
acc <= acc' + 1
grant' <-> (acc' = req')

[SYS_LIVENESS]
grant
""",
}


def check_equivalence(result, tmp_path, n_traces, seed=0, max_len=10, bdd=True):
    """Table (JSON), table (binary), C (table form) and, with ``bdd``, C (BDD form) against the
    symbolic strategy."""
    files = emit_file([result], source_name="x", source_sha256="0" * 64, strategy_form="table")
    write_artifacts(tmp_path, files)
    cname = [f for f in files if f.endswith(".c")][0][:-2]
    table = load(tmp_path / f"{cname}.strategy.json")
    ctls = [
        table,
        load(tmp_path / f"{cname}.strategy.bin"),
        load(tmp_path / f"{cname}.c", build_dir=tmp_path / "build"),
    ]
    if bdd:
        bfiles = emit_file([result], source_name="x", source_sha256="0" * 64, strategy_form="bdd")
        assert b'SPECC_%s_FORM "bdd"' % cname.upper().encode() in bfiles[f"{cname}.h"]
        write_artifacts(tmp_path / "bdd", bfiles)
        ctls.append(load(tmp_path / "bdd" / f"{cname}.c", build_dir=tmp_path / "build"))
    sym = result.symbolic
    rng = random.Random(seed)
    inits = sorted({tuple(table.table.node_inputs[i].tolist()) for i in table.table.initial})

    def rand_in(domain_only=True):
        return tuple(
            rng.randint(v.lo, v.hi)
            if domain_only or rng.random() < 0.7
            else rng.choice((v.lo - 1, v.hi + 1))
            for v in table.inputs
        )

    def run(op, x):
        out = []
        for c in ctls:
            before = (c.node, c.goal)
            if isinstance(c, CController):
                # the C itself, not the binding's domain check: its own range check must reject
                rc, y = c.call_raw(op, x)
                if rc != SPECC_OK:
                    assert (c.node, c.goal) == before
                    out.append((BY_CODE[rc].__name__ if rc in BY_CODE else "code", rc))
                else:
                    out.append((y, c.goal))
                continue
            try:
                out.append(((c.init if op == "init" else c.step)(x), c.goal))
            except (InputDomainError, AssumptionViolation) as e:
                assert (c.node, c.goal) == before
                out.append((type(e).__name__, e.code))
        assert all(o == out[0] for o in out), (op, x, out)
        return out[0]

    steps = rejected = 0
    for _ in range(n_traces):
        r = rng.random()
        x = rng.choice(inits) if r < 0.85 else rand_in(r < 0.95)
        got = run("init", x)
        s = sym.initial(x)
        steps += 1
        if s is None:
            assert isinstance(got[0], str), (x, got)
            rejected += 1
            continue
        assert got == (tuple(s[0]), s[1]), (x, got, s)
        y, mem = tuple(s[0]), s[1]
        for _k in range(rng.randint(1, max_len)):
            allowed = table.allowed_inputs()
            r = rng.random()
            x2 = rng.choice(allowed) if allowed and r < 0.85 else rand_in(r < 0.95)
            got = run("step", x2)
            s = sym.step(mem, x, y, x2)
            steps += 1
            if s is None:
                assert isinstance(got[0], str), (x, y, mem, x2, got)
                rejected += 1
                continue
            assert got == (tuple(s[0]), s[1]), (x, y, mem, x2, got, s)
            x, y, mem = x2, tuple(s[0]), s[1]
    assert rejected > 0 and steps - rejected > n_traces // 2
    return steps


@pytest.mark.parametrize("name", sorted(OWN_SPECS))
@pytest.mark.parametrize("init", [InitMode.SLUGS, InitMode.ROBOTICS])
def test_own_specs(tmp_path, name, init):
    p = tmp_path / name
    p.write_text(OWN_SPECS[name])
    (game,) = load_games(str(p))
    result = _solve(game, init)
    assert result.realizable
    check_equivalence(result, tmp_path / "out", n_traces=2000, seed=1)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(OWN_SPECS))
@pytest.mark.parametrize("init", [InitMode.SLUGS, InitMode.ROBOTICS])
def test_own_specs_10k(tmp_path, name, init):
    p = tmp_path / name
    p.write_text(OWN_SPECS[name])
    (game,) = load_games(str(p))
    check_equivalence(_solve(game, init), tmp_path / "out", n_traces=10_000, seed=11)


BENCH = [
    "corridor.structuredslugs",
    "slugs_examples/firefighting.slugsin",
    "slugs_examples/water_reservoir.structuredslugs",
    "slugs_examples/specification_debugging_examples/multi_robot_scenario.structuredslugs",
    "slugs_generated/moving_obstacle_8x8_0glitches.slugsin",
]
SLOW_BENCH = [
    "slugs_examples/two_customer_waiter.txt",
    "slugs_generated/factory_assembly_5x3_1_4errors.slugsin",
    "robot_grid_gr/robot_grid_gr_1.slugsin",
    "amba_gr1/amba_gr1_2.slugsin",
    "slugs_examples/fastslow/fastslow_orig.slugsin",
    "slugs_examples/networks.slugsin",
    "slugs_generated/factory_assembly_4x3_1_1errors.slugsin",
]


def _bench_case(tmp_path, rel, n_traces):
    path = bench_dir() / "specs" / rel
    if not path.exists():
        pytest.skip(f"{rel} not in ../shared/bench")
    (game,) = load_games(str(path))
    result = _solve(game)
    assert result.realizable
    check_equivalence(result, tmp_path, n_traces=n_traces, seed=2)


@pytest.mark.parametrize("rel", BENCH)
def test_shared_benchmarks(tmp_path, rel):
    _bench_case(tmp_path, rel, 10_000 if rel.startswith("corridor") else 400)


@pytest.mark.slow
@pytest.mark.parametrize("rel", BENCH + SLOW_BENCH)
def test_shared_benchmarks_10k(tmp_path, rel):
    _bench_case(tmp_path, rel, 10_000)


INT32 = (-(2**31), 2**31 - 1)


@pytest.mark.parametrize("form", ["table", "bdd"])
@pytest.mark.parametrize("name", sorted(OWN_SPECS))
def test_the_c_range_check_at_every_bound(tmp_path, name, form):
    """Each input one past either end of its domain (and at the int32 extremes) is rejected by
    the generated C itself with SPECC_E_DOMAIN and no state change, and each value at the ends
    is not; init and step alike. The Python binding checks domains before calling the C, so the
    C is called raw here."""
    p = tmp_path / name
    p.write_text(OWN_SPECS[name])
    (game,) = load_games(str(p))
    result = _solve(game)
    files = emit_file([result], source_name="x", source_sha256="0" * 64, strategy_form=form)
    write_artifacts(tmp_path, files)
    cname = [f for f in files if f.endswith(".c")][0][:-2]
    c = load(tmp_path / f"{cname}.c", build_dir=tmp_path / "build")
    table = load(tmp_path / f"{cname}.strategy.json")
    start = tuple(table.table.node_inputs[table.table.initial[0]].tolist())
    checked = 0
    for op in ("init", "step"):
        for i, v in enumerate(table.inputs):
            for value in (v.lo - 1, v.lo, v.hi, v.hi + 1, *INT32):
                c.reset()
                if op == "step":
                    assert c.call_raw("init", start)[0] == SPECC_OK
                before = c.state_words
                x = start[:i] + (value,) + start[i + 1 :]
                rc, _ = c.call_raw(op, x)
                outside = not v.lo <= value <= v.hi
                assert (rc == SPECC_E_DOMAIN) == outside, (op, v.name, value, rc)
                if outside:
                    assert c.state_words == before, (op, v.name, value)
                    checked += 1
    assert checked >= 8 * len(table.inputs)


@pytest.mark.parametrize("form", ["table", "bdd"])
def test_sanitized_fuzz_on_a_real_strategy(tmp_path, form):
    """1,000,000 calls of the generated C (both forms) with random, out-of-range and
    assumption-violating inputs under ASan+UBSan, checked against the explicit table."""
    import os
    import subprocess

    from specc.emit.cdriver import SANITIZE, STRICT, build, fuzz_driver
    from specc.emit.table import build_table

    p = tmp_path / "ring.structuredslugs"
    p.write_text(OWN_SPECS["ring.structuredslugs"])
    (game,) = load_games(str(p))
    result = _solve(game)
    files = emit_file([result], source_name="x", source_sha256="0" * 64, strategy_form=form)
    write_artifacts(tmp_path, files)
    c = tmp_path / "ring.c"
    r = build([c], tmp_path / "x.o", STRICT + ("-O2", "-c"))
    assert r.returncode == 0 and not r.stderr, r.stderr
    t = build_table(result.strategy, game.name, max(len(game.sys_liveness), 1))
    (tmp_path / "fuzz.c").write_text(fuzz_driver(t, "ring"))
    r = build([tmp_path / "fuzz.c", c], tmp_path / "fuzz", ("-std=c99", "-O1", "-g") + SANITIZE)
    assert r.returncode == 0, r.stderr
    env = dict(os.environ, UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1")
    r = subprocess.run(
        [str(tmp_path / "fuzz"), "1000000", "3"],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )
    assert r.returncode == 0 and not r.stderr, r.stdout + r.stderr
    fields = r.stdout.split()
    counts = dict(zip(fields[0::2], map(int, fields[1::2])))
    assert counts["calls"] == 1_000_000 and counts["mismatches"] == 0
    assert min(counts["ok"], counts["domain"], counts["assumption"], counts["uninit"]) > 1000


@pytest.mark.parametrize("form", ["table", "bdd"])
def test_game_without_variables(tmp_path, form):
    from specc.emit.cdriver import STRICT, build
    from specc.ir import Game

    result = _solve(Game(name="nothing", variables=()))
    files = emit_file([result], source_name="x", source_sha256="0" * 64, strategy_form=form)
    write_artifacts(tmp_path, files)
    r = build([tmp_path / "nothing.c"], tmp_path / "x.o", STRICT + ("-c",))
    assert r.returncode == 0 and not r.stderr, r.stderr
    c = load(tmp_path / "nothing.c", build_dir=tmp_path / "build")
    assert c.init(()) == () and c.step(()) == () and c.goal == 0
