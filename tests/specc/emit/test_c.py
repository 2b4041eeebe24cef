"""Generated C: strict compile, sanitizer-clean fuzzing against an embedded oracle, and
equivalence with the Python table on random traces (synthetic strategies of many shapes)."""

import os
import random
import shutil
import subprocess

import pytest

from runtime.strategy import (
    SPECC_E_ASSUMPTION,
    SPECC_E_DOMAIN,
    SPECC_E_UNINIT,
    AssumptionViolation,
    InputDomainError,
    NotInitialised,
    load,
)
from runtime.strategy.cbinding import CController
from specc.emit import emit_file, write_artifacts
from specc.emit.cdriver import SANITIZE, STRICT, build, fuzz_driver
from specc.emit.synthetic import default_variables, fake_result, random_strategy
from specc.emit.table import build_table
from specc.ir import BoolType, EnumType, ExplicitStrategy, IntType, Node, Owner, Variable

pytestmark = pytest.mark.skipif(
    shutil.which(os.environ.get("CC", "cc")) is None, reason="no C compiler"
)
SHA = "5" * 64
I32 = (-(2**31), 2**31 - 1)


def _shape(name):
    """(game name, strategy) for each interesting shape of the ABI."""
    if name == "default":
        return "corridor-2", random_strategy(400, seed=11)
    if name == "no_inputs":
        ins, outs = (), default_variables()[1]
        return "noin", random_strategy(30, seed=1, inputs=ins, outputs=outs)
    if name == "no_outputs":
        ins = default_variables()[0]
        return "noout", random_strategy(30, seed=2, inputs=ins, outputs=())
    if name == "nothing":  # a game without variables (e.g. a spec with only domain blocks)
        return "nothing", ExplicitStrategy("strategy", (), (), [Node(0, 0, (), (), (0,))], (0,))
    if name == "empty":
        ins, outs = default_variables()
        return "empty", ExplicitStrategy("strategy", ins, outs, [], ())
    if name == "wide":  # 60-bit input space: 64-bit keys
        ins = tuple(Variable(f"w{i}", IntType(-5, 2**20 - 6), Owner.ENV) for i in range(3))
        outs = (Variable("o", BoolType(), Owner.SYS),)
        return "wide", random_strategy(80, seed=3, inputs=ins, outputs=outs, branching=0.02)
    if name == "extreme":  # full int32 domains, checks elided
        ins = (Variable("a", IntType(*I32), Owner.ENV), Variable("b", BoolType(), Owner.ENV))
        outs = (Variable("z", IntType(*I32), Owner.SYS),)
        return "extreme", random_strategy(50, seed=4, inputs=ins, outputs=outs, branching=0.3)
    if name == "weird_names":
        ins = (
            Variable('in"put??=\\x', BoolType(), Owner.ENV),
            Variable("in*/put", EnumType(("a??/", "b*/", "c")), Owner.ENV),
        )
        outs = (Variable("out\u00e9", IntType(-300, -100), Owner.SYS),)
        return "9 weird-game ??", random_strategy(20, seed=5, inputs=ins, outputs=outs)
    raise KeyError(name)


SHAPES = [
    "default",
    "no_inputs",
    "no_outputs",
    "nothing",
    "empty",
    "wide",
    "extreme",
    "weird_names",
]


def _emit(tmp_path, name):
    game, s = _shape(name)
    files = emit_file([fake_result(s, game)], source_name="x.spec", source_sha256=SHA)
    write_artifacts(tmp_path, files)
    cname = [f for f in files if f.endswith(".c")][0][:-2]
    return s, cname, build_table(s, game, 2)


@pytest.mark.parametrize("shape", SHAPES)
def test_strict_compile_and_sanitized_fuzz(tmp_path, shape):
    s, cname, t = _emit(tmp_path, shape)
    c = tmp_path / f"{cname}.c"
    r = build([c], tmp_path / "x.o", STRICT + ("-O2", "-c"))
    assert r.returncode == 0 and r.stderr == "", r.stderr
    r = build([c], tmp_path / "x.o", STRICT + ("-O0", "-c", "-Wconversion", "-Wshadow"))
    assert r.returncode == 0, r.stderr
    # the header is valid C++ too (extern "C")
    if shutil.which("g++"):
        (tmp_path / "use.cc").write_text(f'#include "{cname}.h"\nint main() {{ return 0; }}\n')
        r = subprocess.run(
            [
                "g++",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-I",
                str(tmp_path),
                "-c",
                str(tmp_path / "use.cc"),
                "-o",
                str(tmp_path / "use.o"),
            ],
            capture_output=True,
            text=True,
        )
        assert r.returncode == 0, r.stderr
    (tmp_path / "fuzz.c").write_text(fuzz_driver(t, cname))
    exe = tmp_path / "fuzz"
    r = build([tmp_path / "fuzz.c", c], exe, ("-std=c99", "-O1", "-g") + SANITIZE)
    assert r.returncode == 0, r.stderr
    calls = 1_000_000 if shape == "default" else 200_000
    env = dict(
        os.environ,
        ASAN_OPTIONS="detect_leaks=1:abort_on_error=0",
        UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1",
    )
    r = subprocess.run(
        [str(exe), str(calls), "7"], capture_output=True, text=True, timeout=120, env=env
    )
    assert r.returncode == 0 and r.stderr == "", r.stdout + r.stderr
    fields = r.stdout.split()
    counts = dict(zip(fields[0::2], map(int, fields[1::2])))
    assert counts["calls"] == calls and counts["mismatches"] == 0
    assert counts["null"] > 0 and counts["uninit"] > 0
    if shape in ("default", "wide", "extreme", "weird_names"):
        assert counts["ok"] > calls // 10 and counts["domain"] > 0 and counts["assumption"] > 0


def test_sanitizer_fuzz_catches_a_broken_lookup(tmp_path):
    """The fuzz harness can fail: drop the state check from the generated code and the garbage
    states it feeds make AddressSanitizer report an out-of-bounds read."""
    s, cname, t = _emit(tmp_path, "default")
    c = tmp_path / f"{cname}.c"
    src = c.read_text()
    broken = src.replace("return state->opaque_[0] < SPECC_CORRIDOR_2_N_NODES &&", "return 1 ||")
    assert broken != src
    c.write_text(broken)
    (tmp_path / "fuzz.c").write_text(fuzz_driver(t, cname))
    r = build([tmp_path / "fuzz.c", c], tmp_path / "fuzz", ("-std=c99", "-O1", "-g") + SANITIZE)
    assert r.returncode == 0, r.stderr
    r = subprocess.run(
        [str(tmp_path / "fuzz"), "200000"], capture_output=True, text=True, timeout=120
    )
    assert r.returncode != 0
    assert "AddressSanitizer" in r.stderr or "mismatch" in r.stderr


def _random_inputs(rng, ctl, allowed, p_valid=0.8):
    if allowed and rng.random() < p_valid:
        return rng.choice(allowed)
    return tuple(rng.randint(v.lo, v.hi) if rng.random() > 0.05 else v.hi + 1 for v in ctl.inputs)


@pytest.mark.parametrize("shape", ["default", "wide", "weird_names", "no_inputs"])
def test_table_bin_and_c_agree_on_random_traces(tmp_path, shape):
    s, cname, _ = _emit(tmp_path, shape)
    ctls = [
        load(tmp_path / f"{cname}.strategy.json"),
        load(tmp_path / f"{cname}.strategy.bin"),
        load(tmp_path / f"{cname}.c", build_dir=tmp_path / "build"),
    ]
    ref = ctls[0]
    rng = random.Random(42)
    n_traces = 3000 if shape == "default" else 1000
    inits = [tuple(s.nodes[i].inputs) for i in s.initial]
    steps = errors = 0
    for _ in range(n_traces):
        x = rng.choice(inits) if rng.random() < 0.9 else _random_inputs(rng, ref, [])
        for k in range(rng.randint(1, 12)):
            res = []
            for ctl in ctls:
                before = (ctl.node, ctl.goal)
                try:
                    res.append((ctl.init(x) if k == 0 else ctl.step(x), ctl.node, ctl.goal))
                except (InputDomainError, AssumptionViolation, NotInitialised) as e:
                    assert (ctl.node, ctl.goal) == before  # unchanged on error
                    res.append((type(e).__name__, e.code))
            assert res[0] == res[1] == res[2], (x, res)
            steps += 1
            errors += isinstance(res[0][0], str)
            if k == 0 and isinstance(res[0][0], str):
                break
            x = _random_inputs(rng, ref, ref.allowed_inputs())
    assert steps > n_traces and 0 < errors < steps


def test_c_error_codes_leave_state_unchanged(tmp_path):
    s, cname, _ = _emit(tmp_path, "default")
    c = CController(tmp_path / f"{cname}.c", build_dir=tmp_path / "build")
    rc, out = c.call_raw("step", (0, 0, 0))
    assert rc == SPECC_E_UNINIT and c.state_words == (0, 0)
    with pytest.raises(NotInitialised) as e:
        c.step((0, 0, 0))
    assert e.value.code == SPECC_E_UNINIT
    x0 = s.nodes[s.initial[0]].inputs
    assert c.init(x0) == s.nodes[s.initial[0]].outputs
    words = c.state_words
    for bad in [(2, 0, 0), (0, -1, 0), (0, 0, 5), (0, 0, -4), (0, 0, 2**31 - 1), (-(2**31), 0, 0)]:
        rc, _ = c.call_raw("step", bad)
        assert rc == SPECC_E_DOMAIN and c.state_words == words
        rc, _ = c.call_raw("init", bad)
        assert rc == SPECC_E_DOMAIN and c.state_words == words
    node = s.nodes[c.node]
    allowed = {s.nodes[j].inputs for j in node.successors}
    import itertools

    missing = [x for x in itertools.product((0, 1), (0, 1), range(-3, 5)) if x not in allowed]
    assert missing
    for x in missing:
        with pytest.raises(AssumptionViolation) as e:
            c.step(x)
        assert e.value.code == SPECC_E_ASSUMPTION and c.state_words == words
    with pytest.raises(InputDomainError):
        c.step((0, 0, 99))  # rejected in Python before the call, same error type
    assert c.state_words == words
