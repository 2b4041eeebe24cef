"""runtime.strategy: one controller interface over the table and the C code."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import runtime.strategy as rs
from runtime.strategy import (
    ArtifactError,
    AssumptionViolation,
    InputDomainError,
    NotInitialised,
    load,
    open_game,
)
from runtime.strategy.cbinding import _json_head
from specc.emit import emit_file, write_artifacts
from specc.emit.synthetic import fake_result, random_strategy
from specc.ir import BoolType, EnumType, ExplicitStrategy, IntType, Node, Owner, Variable

ROOT = Path(__file__).resolve().parents[3]
HAVE_CC = shutil.which("cc") is not None


def _door_strategy():
    """Two nodes by hand: a door sensor (enum) and a bool; the robot's mode (enum) and speed."""
    door = Variable("door", EnumType(("open", "closed", "unknown")), Owner.ENV)
    bump = Variable("bump", BoolType(), Owner.ENV)
    mode = Variable("mode", EnumType(("wait", "go")), Owner.SYS)
    speed = Variable("speed", IntType(-2, 2), Owner.SYS)
    nodes = [
        Node(0, 0, (0, 0), (1, 2), (0, 1)),  # open, no bump -> go fast
        Node(1, 1, (1, 0), (0, 0), (0, 2)),  # closed -> wait
        Node(2, 0, (1, 1), (0, -2), (1,)),  # closed + bump -> back off
    ]
    return ExplicitStrategy("strategy", (door, bump), (mode, speed), nodes, (0, 1))


@pytest.fixture()
def door_dir(tmp_path):
    files = emit_file(
        [fake_result(_door_strategy(), "door", n_goals=2)],
        source_name="door.spec",
        source_sha256="d" * 64,
    )
    write_artifacts(tmp_path, files)
    return tmp_path


BACKENDS = ["table", "bin"] + (["c"] if HAVE_CC else [])


@pytest.mark.parametrize("backend", BACKENDS)
def test_interface(door_dir, backend):
    kw = {"build_dir": door_dir / "build"} if backend == "c" else {}
    ctl = open_game(door_dir, "door", backend, **kw)
    assert [v.name for v in ctl.inputs] == ["door", "bump"]
    assert ctl.inputs[0].values == ("open", "closed", "unknown")
    assert ctl.outputs[1].lo == -2 and ctl.outputs[1].hi == 2
    assert ctl.source_sha256 == "d" * 64
    assert ctl.node is None and ctl.goal is None
    with pytest.raises(NotInitialised) as e:
        ctl.step((0, 0))
    assert e.value.code == rs.SPECC_E_UNINIT
    with pytest.raises(AssumptionViolation):
        ctl.init({"door": "unknown", "bump": False})  # no initial node has these inputs
    assert ctl.init({"door": "open", "bump": False}) == (1, 2)
    assert ctl.named((1, 2)) == {"mode": "go", "speed": 2}
    assert (ctl.node, ctl.goal) == (0, 0)
    with pytest.raises(AssumptionViolation):
        ctl.step(("closed", True))  # node 0 has no (closed, bump) successor
    assert (ctl.node, ctl.goal) == (0, 0)
    ctl.reset()
    assert ctl.node is None
    assert ctl.init(("closed", 0)) == (0, 0) and (ctl.node, ctl.goal) == (1, 1)
    assert ctl.step(("closed", True)) == (0, -2) and ctl.node == 2
    for bad, exc in [
        (("open", 0), AssumptionViolation),  # node 2 allows only (closed, 0)
        (("ajar", 0), InputDomainError),
        ((3, 0), InputDomainError),
        ((0, 2), InputDomainError),
        ((0, -1), InputDomainError),
    ]:
        with pytest.raises(exc) as e:
            ctl.step(bad)
        assert e.value.code in (rs.SPECC_E_ASSUMPTION, rs.SPECC_E_DOMAIN)
        assert ctl.node == 2 and ctl.goal == 0  # unchanged
    with pytest.raises(ValueError):
        ctl.step((0,))
    with pytest.raises(ValueError):
        ctl.step({"door": 0, "bump": 0, "extra": 1})
    with pytest.raises(TypeError):
        ctl.step((0.5, 0))
    assert ctl.step({"door": 1, "bump": 0}) == (0, 0) and ctl.node == 1


@pytest.mark.parametrize("backend", BACKENDS)
def test_domain_errors_name_the_variable(door_dir, backend):
    """The C binding passes integer tuples straight to the C code, which checks the domains;
    a refused value is still reported by name, as the table reports it."""
    kw = {"build_dir": door_dir / "build"} if backend == "c" else {}
    ctl = open_game(door_dir, "door", backend, **kw)
    ctl.init(("closed", 0))
    for bad, msg in [((0, 2), "input bump = 2 outside"), ((-1, 0), "input door = -1 outside")]:
        with pytest.raises(InputDomainError, match=msg):
            ctl.step(bad)
        with pytest.raises(InputDomainError, match=msg):
            ctl.peek(bad)
    assert ctl.node == 1
    with pytest.raises(InputDomainError):
        ctl.step((2**40, 0))  # beyond int32: never truncated into the domain


def test_node_zero_step_semantics(door_dir):
    ctl = load(door_dir / "door.strategy.json")
    ctl.init(("open", 0))
    assert sorted(ctl.allowed_inputs()) == [(0, 0), (1, 0)]
    with pytest.raises(AssumptionViolation):
        ctl.step(("closed", 1))


def test_bad_artifacts(tmp_path, door_dir):
    with pytest.raises(ArtifactError):
        load(tmp_path / "missing.strategy.json")
    with pytest.raises(ArtifactError):
        load(door_dir / "report.txt")
    doc = json.loads((door_dir / "door.strategy.json").read_text())
    for change in (
        {"version": 99},
        {"format": "other"},
        {"nodes": [[0, [0], [1, 2], [], 0]]},
        {"initial": [7]},
    ):
        bad = dict(doc, **change)
        p = tmp_path / "bad.strategy.json"
        p.write_text(json.dumps(bad))
        with pytest.raises(ArtifactError):
            load(p)
    (tmp_path / "junk.strategy.json").write_text("{not json")
    with pytest.raises(ArtifactError):
        load(tmp_path / "junk.strategy.json")


def test_counterstrategy_cannot_drive(tmp_path):
    s = random_strategy(8, seed=1)
    cs = ExplicitStrategy("counterstrategy", s.inputs, s.outputs, s.nodes, s.initial)
    write_artifacts(
        tmp_path, emit_file([fake_result(cs, "g")], source_name="g", source_sha256="0" * 64)
    )
    t = rs.load_table(tmp_path / "g.strategy.json")
    assert t.kind == "counterstrategy"
    with pytest.raises(ValueError):
        load(tmp_path / "g.strategy.json")


def test_json_head_matches_full_parse(door_dir):
    full = json.loads((door_dir / "door.strategy.json").read_text())
    head = _json_head(door_dir / "door.strategy.json")
    assert head == dict(full, nodes=[])


@pytest.mark.skipif(not HAVE_CC, reason="no C compiler")
def test_c_without_matching_json_has_integer_metadata(door_dir, tmp_path):
    d = tmp_path / "only_c"
    d.mkdir()
    for f in ("door.c", "door.h"):
        shutil.copy(door_dir / f, d / f)
    ctl = load(d / "door.c", build_dir=tmp_path / "build")
    assert [v.type for v in ctl.inputs] == ["int", "int"]
    assert (ctl.inputs[0].lo, ctl.inputs[0].hi) == (0, 2)
    assert ctl.init((0, 0)) == (1, 2)


def test_runtime_imports_nothing_from_the_compiler():
    code = (
        "import sys, runtime.strategy, runtime.strategy.cbinding; "
        "print(sorted(m for m in sys.modules if m == 'specc' or m.startswith('specc.')))"
    )
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


@pytest.mark.skipif(not HAVE_CC, reason="no C compiler")
def test_c_with_wrong_name_is_an_artifact_error(door_dir, tmp_path):
    d = tmp_path / "renamed"
    d.mkdir()
    shutil.copy(door_dir / "door.c", d / "other.c")
    shutil.copy(door_dir / "door.h", d / "other.h")
    (d / "other.c").write_text(
        (d / "other.c").read_text().replace('#include "door.h"', '#include "other.h"')
    )
    with pytest.raises(ArtifactError, match="no specc_other_"):
        load(d / "other.c", build_dir=tmp_path / "build")
    (d / "broken.c").write_text("this is not C\n")
    (d / "broken.h").write_text("\n")
    with pytest.raises(ArtifactError, match="C compiler failed"):
        load(d / "broken.c", build_dir=tmp_path / "build")
