"""Strategy table formats: JSON and binary carry the same table, canonically and reproducibly."""

import json
import random

import numpy as np
import pytest

from runtime.strategy import ArtifactError
from runtime.strategy.table import load_json, parse_bin
from specc.diagnostics import SpeccError
from specc.emit import emit_file
from specc.emit.synthetic import default_variables, fake_result, random_strategy
from specc.emit.table import build_table, table_bin, table_json
from specc.ir import ExplicitStrategy, Node

SHA = "0123456789abcdef" * 4
KW = dict(source_sha256=SHA, semantics="sem", init_mode="slugs")


def _tables(strategy, name="g"):
    t = build_table(strategy, name, 2)
    return t, table_json(t, **KW), table_bin(t, **KW)


def test_json_header_and_nodes_roundtrip(tmp_path):
    s = random_strategy(40, seed=5)
    t, js, _ = _tables(s)
    doc = json.loads(js)
    assert doc["format"] == "specc-strategy" and doc["version"] == 1
    assert doc["compiler"].startswith("specc ")
    assert doc["source_sha256"] == SHA and doc["semantics"] == "sem"
    assert doc["inputs"] == [v.to_json() for v in s.inputs]
    assert doc["outputs"] == [v.to_json() for v in s.outputs]
    assert doc["initial"] == list(s.initial)
    assert list(doc) == sorted(doc)  # sorted keys
    for nd, row in zip(s.nodes, doc["nodes"]):
        goal, ins, outs, succ, rank = row
        assert (goal, tuple(ins), tuple(outs), rank) == (nd.goal, nd.inputs, nd.outputs, nd.rank)
        assert sorted(succ) == sorted(set(nd.successors))
        # successors sorted by the successor's input tuple
        keys = [s.nodes[j].inputs for j in succ]
        assert keys == sorted(keys)
    p = tmp_path / "g.strategy.json"
    p.write_bytes(js)
    back = load_json(p)
    assert back.n_nodes == len(s)
    assert np.array_equal(back.node_outputs, t.node_outputs)


def test_binary_equals_json():
    s = random_strategy(200, seed=9)
    t, js, bn = _tables(s)
    import pathlib
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        p = pathlib.Path(d) / "g.strategy.json"
        p.write_bytes(js)
        a = load_json(p)
    b = parse_bin(bn)
    assert (a.game, a.kind, a.source_sha256, a.semantics, a.init_mode, a.n_goals) == (
        b.game,
        b.kind,
        b.source_sha256,
        b.semantics,
        b.init_mode,
        b.n_goals,
    )
    assert a.inputs == b.inputs and a.outputs == b.outputs
    for f in ("goal", "rank", "node_inputs", "node_outputs", "succ_start", "succ", "initial"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    assert len(bn) % 8 == 0


def test_canonical_and_deterministic():
    s = random_strategy(60, seed=2)
    rng = random.Random(0)
    shuffled = ExplicitStrategy(
        s.kind,
        s.inputs,
        s.outputs,
        [
            Node(
                n.id,
                n.goal,
                n.inputs,
                n.outputs,
                tuple(rng.sample(n.successors, len(n.successors))),
            )
            for n in s.nodes
        ],
        s.initial,
    )
    a = emit_file([fake_result(s, "g")], source_name="g.spec", source_sha256=SHA, dot=True)
    b = emit_file([fake_result(shuffled, "g")], source_name="g.spec", source_sha256=SHA, dot=True)
    c = emit_file([fake_result(s, "g")], source_name="g.spec", source_sha256=SHA, dot=True)
    assert a == b == c
    assert sorted(a) == ["g.c", "g.dot", "g.h", "g.strategy.bin", "g.strategy.json", "report.json"]
    report = json.loads(a["report.json"])
    assert "seconds" not in json.dumps(report["games"])
    assert report["games"][0]["files"]["g.c"]["bytes"] == len(a["g.c"])


def test_different_hash_changes_artifacts():
    s = random_strategy(10, seed=2)
    a = emit_file([fake_result(s, "g")], source_name="g.spec", source_sha256=SHA)
    b = emit_file([fake_result(s, "g")], source_name="g.spec", source_sha256="f" * 64)
    assert all(a[k] != b[k] for k in a)


@pytest.mark.parametrize("bad", ["id", "succ", "dup", "domain"])
def test_malformed_strategy_is_a_diagnostic(bad):
    ins, outs = default_variables()
    nodes = [
        Node(0, 0, (0, 0, 0), (0, 0, 0), (1,)),
        Node(1, 0, (0, 0, 1), (0, 0, 0), (0,)),
        Node(2, 0, (0, 0, 1), (1, 0, 0), ()),
    ]
    if bad == "id":
        nodes[1] = Node(7, 0, (0, 0, 1), (0, 0, 0), (0,))
    elif bad == "succ":
        nodes[0] = Node(0, 0, (0, 0, 0), (0, 0, 0), (5,))
    elif bad == "dup":
        nodes[0] = Node(0, 0, (0, 0, 0), (0, 0, 0), (1, 2))  # same inputs twice
    else:
        nodes[0] = Node(0, 0, (0, 0, 9), (0, 0, 0), (1,))
    with pytest.raises(SpeccError) as e:
        build_table(ExplicitStrategy("strategy", ins, outs, nodes, (0,)), "g", 1)
    assert e.value.diagnostics[0].code == "E0702"


def test_counterstrategy_has_no_c_code():
    s = random_strategy(12, seed=1)
    cs = ExplicitStrategy("counterstrategy", s.inputs, s.outputs, s.nodes, s.initial)
    r = fake_result(cs, "g")
    files = emit_file([r], source_name="g.spec", source_sha256=SHA)
    assert sorted(files) == ["g.strategy.bin", "g.strategy.json", "report.json"]
    doc = json.loads(files["g.strategy.json"])
    assert doc["kind"] == "counterstrategy"
    rep = json.loads(files["report.json"])
    assert rep["realizable"] is False and rep["games"][0]["strategy_form"] is None


def test_bad_binary_is_rejected():
    s = random_strategy(10, seed=3)
    _, _, bn = _tables(s)
    with pytest.raises(ArtifactError):
        parse_bin(b"NOTSPECC" + bn[8:])
    with pytest.raises(ArtifactError):
        parse_bin(bn[:100])
    wrong_version = bn[:8] + (2).to_bytes(4, "little") + bn[12:]
    with pytest.raises(ArtifactError, match="version"):
        parse_bin(wrong_version)


def test_json_matches_its_schema():
    jsonschema = pytest.importorskip("jsonschema")
    from importlib import resources

    schema = json.loads(
        resources.files("specc.emit").joinpath("strategy.schema.json").read_text("utf-8")
    )
    jsonschema.Draft202012Validator.check_schema(schema)
    s = random_strategy(30, seed=4)
    cs = ExplicitStrategy("counterstrategy", s.inputs, s.outputs, s.nodes, s.initial)
    for strat in (s, cs):
        _, js, _ = _tables(strat)
        jsonschema.validate(json.loads(js), schema)
    bad = json.loads(_tables(s)[1])
    bad["nodes"][0] = bad["nodes"][0][:4]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, schema)
