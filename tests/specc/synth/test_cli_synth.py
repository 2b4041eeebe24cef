"""``specc synth`` and ``specc bench``: output contract and exit codes."""

import json

import pytest

from specc.cli import main

REAL = """[INPUT]
door

[OUTPUT]
pos:0...3

[SYS_INIT]
pos = 0

[SYS_TRANS]
pos' = pos | pos' = pos + 1 | pos' + 1 = pos
door' -> !(pos' = 2)

[ENV_LIVENESS]
!door

[SYS_LIVENESS]
pos = 3
pos = 0
"""

UNREAL = REAL.replace("[ENV_LIVENESS]\n!door\n", "")


def write(tmp_path, text, name="g.structuredslugs"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def test_realizable_first_line_and_exit(tmp_path, capsys):
    f = write(tmp_path, REAL)
    assert main(["synth", f]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "REALIZABLE"
    assert any("peak BDD nodes" in line for line in out)
    assert out[-1].startswith("semantics: GR(1), Mealy")


def test_unrealizable_exit_1_and_counterstrategy(tmp_path, capsys):
    f = write(tmp_path, UNREAL)
    o = tmp_path / "cs.json"
    assert main(["synth", f, "-o", str(o), "--json-strategy"]) == 1
    assert capsys.readouterr().out.splitlines()[0] == "UNREALIZABLE"
    d = json.loads(o.read_text())
    assert d["kind"] == "counterstrategy" and d["nodes"]


def test_explicit_strategy_json_is_deterministic(tmp_path, capsys):
    f = write(tmp_path, REAL)
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert main(["synth", f, "-o", str(a), "--json-strategy", "--bias-for-action"]) == 0
    assert (
        main(
            [
                "synth",
                f,
                "-o",
                str(b),
                "--json-strategy",
                "--bias-for-action",
                "--backend",
                "autoref",
            ]
        )
        == 0
    )
    assert a.read_bytes() == b.read_bytes()
    d = json.loads(a.read_text())
    assert d["kind"] == "strategy" and len(d["nodes"]) >= 4


def test_slugs_json_output(tmp_path, capsys):
    f = write(tmp_path, REAL)
    o = tmp_path / "s.json"
    assert main(["synth", f, "-o", str(o), "--robotics-init"]) == 0
    assert json.loads(o.read_text())


def test_errors_exit_2(tmp_path, capsys):
    assert main(["synth", str(tmp_path / "missing.slugsin")]) == 2
    f = write(tmp_path, "[INPUT]\nx\n[SYS_TRANS]\n(x & \n")
    assert main(["synth", f]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "g.structuredslugs" in err
    f = write(tmp_path, REAL)
    assert main(["synth", f, "--timeout", "0"]) == 2
    assert "timed out" in capsys.readouterr().err
    assert main(["synth", f, "--node-limit", "3"]) == 2
    assert "node limit" in capsys.readouterr().err


def test_bench_on_files(tmp_path, capsys):
    f = write(tmp_path, REAL)
    assert main(["bench", f, "--json"]) == 0
    row = json.loads(capsys.readouterr().out.splitlines()[0])
    assert row["verdict"] == "realizable" and row["baseline_cpu"] is not None
    assert {"parse", "build", "fixpoint", "strategy", "peak_nodes"} <= set(row)


def test_bench_repeat_reports_median_and_minimum(tmp_path, capsys):
    f = write(tmp_path, REAL)
    assert main(["bench", f, "--json", "--repeat", "3"]) == 0
    row = json.loads(capsys.readouterr().out.splitlines()[0])
    assert row["runs"] == 3 and row["verdict"] == "realizable"
    assert 0 <= row["realizability_min"] <= row["realizability_cpu"]
    # the phase columns are one actual run's: they add up to its realizability time
    assert abs(row["parse"] + row["build"] + row["fixpoint"] - row["realizability_cpu"]) < 2e-3
    assert main(["bench", f, "--repeat", "0"]) == 2
    assert "E0912" in capsys.readouterr().err


@pytest.mark.parametrize("order", ["interleave", "blocked_msb", "split"])
def test_order_option_keeps_the_verdict(tmp_path, capsys, order):
    for text, code in ((REAL, 0), (UNREAL, 1)):
        f = write(tmp_path, text)
        assert main(["synth", f, "--order", order, "--strategy", "explicit"]) == code
        assert capsys.readouterr().out.splitlines()[0] == (
            "REALIZABLE" if code == 0 else "UNREALIZABLE"
        )


def test_synth_prints_a_specs_warnings_on_stderr(tmp_path, capsys):
    spec = tmp_path / "w.spec"
    spec.write_text("env door: bool;\nsys pos: 0..3;\nguarantee always pos' != pos;\n")
    assert main(["synth", str(spec)]) == 0
    out = capsys.readouterr()
    assert out.out.splitlines()[0] == "REALIZABLE"
    assert f"{spec}:1:5: W1201 the variable `door` is never used" in out.err


def test_cli_reorder_choices_are_the_engines():
    from specc.cli.engine import REORDER as CLI_REORDER
    from specc.synth import REORDER

    assert CLI_REORDER == REORDER
