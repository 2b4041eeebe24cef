"""``specc compile`` end to end: exit codes, byte-identical re-runs (also across processes),
``--check`` (current / stale / missing / obsolete), counterstrategies, and atomic writes
(an interrupted or killed compile leaves the previous artifacts intact)."""

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from specc.cli import main
from specc.emit import check_artifacts, write_artifacts

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "tests"))
from oracles.bench import bench_dir  # noqa: E402

CORRIDOR = """# 4-cell corridor; a door between cells 1 and 2 may be blocked (never twice in a row)
[INPUT]
blocked

[OUTPUT]
pos:0...3

[ENV_INIT]
! blocked

[SYS_INIT]
pos = 0

[ENV_TRANS]
blocked -> ! blocked'

[SYS_TRANS]
pos' <= pos + 1
pos <= pos' + 1
blocked' -> !(pos = 1 & pos' = 2) & !(pos = 2 & pos' = 1)

[SYS_LIVENESS]
pos = 0
pos = 3
"""
UNREAL = CORRIDOR.replace("blocked -> ! blocked'", "")


@pytest.fixture()
def specs(tmp_path):
    p = tmp_path / "corridor.structuredslugs"
    p.write_text(CORRIDOR)
    u = tmp_path / "blocked.structuredslugs"
    u.write_text(UNREAL)
    return p, u


def _tree(d: Path) -> dict:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_compile_writes_artifacts_and_is_deterministic(specs, tmp_path, capsys):
    spec, _ = specs
    out1, out2 = tmp_path / "o1", tmp_path / "o2"
    timings = tmp_path / "t.json"
    assert main(["compile", str(spec), "-o", str(out1), "--dot", "--timings", str(timings)]) == 0
    names = sorted(_tree(out1))
    assert names == [
        "corridor/corridor.c",
        "corridor/corridor.dot",
        "corridor/corridor.h",
        "corridor/corridor.strategy.bin",
        "corridor/corridor.strategy.json",
        "corridor/report.json",
    ]
    assert "REALIZABLE" in capsys.readouterr().out
    t = json.loads(timings.read_text())
    assert t[str(spec)]["parse"] >= 0
    # another process, same bytes (no timestamps, no paths, deterministic engine statistics)
    r = subprocess.run(
        [sys.executable, "-m", "specc", "compile", str(spec), "-o", str(out2), "--dot"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        env=dict(os.environ, PYTHONHASHSEED="12345"),
    )
    assert r.returncode == 0, r.stderr
    assert _tree(out1) == _tree(out2)
    report = json.loads((out1 / "corridor" / "report.json").read_text())
    assert report["realizable"] is True and report["source"] == "corridor.structuredslugs"
    assert "seconds" not in json.dumps(report["games"])
    g = report["games"][0]
    assert g["table_nodes"] > 0 and g["winning_states"] > 0
    assert str(tmp_path) not in json.dumps(report)
    h = (out1 / "corridor" / "corridor.h").read_text()
    assert report["source_sha256"] in h and "SPECC_CORRIDOR_GENERATOR" in h
    assert report["measured"] is None and g["measured"] is None


def test_measure_records_seconds_and_peak_nodes_and_check_ignores_them(specs, tmp_path, capsys):
    spec, _ = specs
    out = tmp_path / "o"
    c0 = os.times()
    assert main(["compile", str(spec), "-o", str(out), "--measure"]) == 0
    c1 = os.times()
    report = json.loads((out / "corridor" / "report.json").read_text())
    g = report["games"][0]
    m = g["measured"]
    assert set(m["cpu_seconds"]) == {"build", "fixpoint", "strategy"}
    # the phases are CPU time of this process: together at most what the process spent
    spent = (c1.user + c1.system) - (c0.user + c0.system)
    assert sum(m["cpu_seconds"].values()) + report["measured"]["parse_cpu_seconds"] <= spent + 0.05
    # every relation BDD was alive at once with the iterates: the peak is at least the largest
    assert m["peak_nodes"] >= max(g["relation_nodes"]) > 0
    # the deterministic part is unchanged, and --check calls a measured report current...
    assert main(["compile", str(spec), "-o", str(out), "--check"]) == 0
    capsys.readouterr()
    # ...but not one whose deterministic part was edited
    p = out / "corridor" / "report.json"
    edited = json.loads(p.read_text())
    edited["games"][0]["winning_states"] += 1
    p.write_text(json.dumps(edited))
    assert main(["compile", str(spec), "-o", str(out), "--check"]) == 1
    assert "report.json: stale" in capsys.readouterr().out


def test_check_current_stale_missing_obsolete(specs, tmp_path, capsys):
    spec, _ = specs
    out = tmp_path / "gen"
    assert main(["compile", str(spec), "-o", str(out), "--dot"]) == 0
    capsys.readouterr()
    assert main(["compile", "--check", str(spec), "-o", str(out), "--dot"]) == 0
    # without --dot the committed .dot is obsolete
    assert main(["compile", "--check", str(spec), "-o", str(out)]) == 1
    assert "corridor.dot: obsolete" in capsys.readouterr().out
    # a stale file
    c = out / "corridor" / "corridor.c"
    c.write_bytes(c.read_bytes().replace(b"Do not edit", b"Do edit"))
    (out / "corridor" / "corridor.strategy.bin").unlink()
    assert main(["compile", "--check", str(spec), "-o", str(out), "--dot"]) == 1
    text = capsys.readouterr().out
    assert "corridor.c: stale" in text and "corridor.strategy.bin: missing" in text
    # the spec changed: everything derived from it is stale
    spec.write_text(CORRIDOR.replace("pos = 3", "pos = 2"))
    assert main(["compile", "--check", str(spec), "-o", str(out), "--dot"]) == 1
    assert "report.json: stale" in capsys.readouterr().out
    # recompiling without --dot removes the obsolete .dot
    assert main(["compile", str(spec), "-o", str(out)]) == 0
    assert not (out / "corridor" / "corridor.dot").exists()
    assert main(["compile", "--check", str(spec), "-o", str(out)]) == 0
    # errors: exit 2
    assert main(["compile", "--check", str(tmp_path / "nope.structuredslugs"), "-o", str(out)]) == 2


def test_unrealizable_writes_counterstrategy(specs, tmp_path, capsys):
    _, unreal = specs
    out = tmp_path / "gen"
    assert main(["compile", str(unreal), "-o", str(out)]) == 1
    assert "UNREALIZABLE" in capsys.readouterr().out
    names = sorted(p.name for p in (out / "blocked").iterdir())
    assert names == ["blocked.strategy.bin", "blocked.strategy.json", "report.json"]
    doc = json.loads((out / "blocked" / "blocked.strategy.json").read_text())
    assert doc["kind"] == "counterstrategy" and doc["n_nodes"] > 0
    # current artifacts, but an unexpected verdict: the stale check fails all the same
    capsys.readouterr()
    assert main(["compile", "--check", str(unreal), "-o", str(out)]) == 1
    assert "unrealizable (game blocked)" in capsys.readouterr().err


def test_a_spec_may_expect_to_be_unrealizable(tmp_path, capsys):
    spec = tmp_path / "blocked.spec"
    body = "sys x: bool;\nguarantee always x;\nguarantee always !x';\n"
    spec.write_text("spec blocked;\nexpect unrealizable;\n" + body)
    out = tmp_path / "gen"
    assert main(["compile", str(spec), "-o", str(out)]) == 0
    assert main(["compile", "--check", str(spec), "-o", str(out)]) == 0
    spec.write_text("spec blocked;\nexpect unrealizable;\nsys x: bool;\nguarantee always x;\n")
    capsys.readouterr()
    assert main(["compile", str(spec), "-o", str(out)]) == 1  # realizable after all
    assert "expect unrealizable" in capsys.readouterr().err
    assert main(["compile", "--check", str(spec), "-o", str(out)]) == 1


# ---- atomic writes ------------------------------------------------------------------------


def _old_and_new():
    old = {"a.c": b"old a\n" * 100, "b.h": b"old b\n", "report.json": b'{"old": 1}\n'}
    new = {"a.c": b"new a\n" * 100, "b.h": b"new b\n", "report.json": b'{"new": 1}\n'}
    return old, new


def test_failure_while_writing_temps_leaves_old_files(tmp_path, monkeypatch):
    old, new = _old_and_new()
    write_artifacts(tmp_path, old)
    real = os.fsync
    calls = []

    def failing_fsync(fd):
        calls.append(fd)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real(fd)

    monkeypatch.setattr(os, "fsync", failing_fsync)
    with pytest.raises(OSError):
        write_artifacts(tmp_path, new)
    monkeypatch.undo()
    assert _tree(tmp_path) == old  # untouched, and no temporary files left
    assert check_artifacts(tmp_path, old) == []


def test_failure_between_renames_never_leaves_partial_files(tmp_path, monkeypatch):
    old, new = _old_and_new()
    write_artifacts(tmp_path, old)
    real = os.replace
    n = []

    def failing_replace(a, b):
        n.append(b)
        if len(n) == 2:
            raise OSError(5, "I/O error")
        return real(a, b)

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(OSError):
        write_artifacts(tmp_path, new)
    monkeypatch.undo()
    tree = _tree(tmp_path)
    assert sorted(tree) == sorted(old)  # no temporary files left
    for k, v in tree.items():
        assert v in (old[k], new[k])
    assert tree["report.json"] == old["report.json"]  # report.json is renamed last
    assert [k for k, _ in check_artifacts(tmp_path, new)] == ["b.h", "report.json"]


def test_killed_compile_leaves_previous_artifacts(tmp_path):
    """SIGKILL a writer in the middle (after some temporary files are written): every previous
    file is intact; the leftovers are hidden temporary files, ignored by --check."""
    old, new = _old_and_new()
    write_artifacts(tmp_path, old)
    script = tmp_path.parent / f"{tmp_path.name}_writer.py"
    script.write_text(f"""
import os, sys, time
sys.path.insert(0, {str(ROOT)!r})
from specc.emit import write_artifacts
real = os.fsync
def slow(fd):
    real(fd); print("temp", flush=True); time.sleep(30)
os.fsync = slow
new = {new!r}
new["a.c"] = b"x" * 5_000_000
write_artifacts({str(tmp_path)!r}, new)
""")
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "temp"
        p.send_signal(signal.SIGKILL)
        p.wait(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    tree = _tree(tmp_path)
    for k, v in old.items():
        assert tree[k] == v
    leftovers = [k for k in tree if k not in old]
    assert leftovers and all(k.startswith(".") and k.endswith(".tmp") for k in leftovers)
    assert check_artifacts(tmp_path, old) == []
    write_artifacts(tmp_path, new)
    assert all(_tree(tmp_path)[k] == v for k, v in new.items())


def test_strategy_form_bdd(specs, tmp_path, capsys):
    spec, _ = specs
    out = tmp_path / "gen"
    assert main(["compile", str(spec), "-o", str(out), "--strategy-form", "bdd"]) == 0
    h = (out / "corridor" / "corridor.h").read_text()
    assert 'SPECC_CORRIDOR_FORM "bdd"' in h
    rep = json.loads((out / "corridor" / "report.json").read_text())
    assert rep["games"][0]["strategy_form"] == "bdd" and rep["games"][0]["bdd_nodes"] > 0
    assert main(["compile", "--check", str(spec), "-o", str(out), "--strategy-form", "bdd"]) == 0
    assert main(["compile", "--check", str(spec), "-o", str(out)]) == 1  # auto: table form
    assert "corridor.c: stale" in capsys.readouterr().out


def test_artifacts_get_umask_permissions(tmp_path):
    old = os.umask(0o022)
    try:
        write_artifacts(tmp_path, {"a.c": b"x", "report.json": b"{}"})
    finally:
        os.umask(old)
    assert all((p.stat().st_mode & 0o777) == 0o644 for p in tmp_path.iterdir())


def test_check_github_annotations(specs, tmp_path, capsys):
    spec, _ = specs
    out = tmp_path / "gen"
    assert main(["compile", "--check", str(spec), "-o", str(out), "--output-format", "github"]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines and all(l.startswith("::error file=") and "missing artifact" in l for l in lines)


def test_too_large_for_a_table_falls_back_to_the_bdd_form(specs, tmp_path, monkeypatch, capsys):
    import specc.cli.compile as comp

    spec, _ = specs
    monkeypatch.setattr(comp, "MAX_EXPLICIT_NODES", 5)  # corridor has 12 nodes
    out = tmp_path / "gen"
    assert main(["compile", str(spec), "-o", str(out)]) == 0
    assert "BDD form of the C code only" in capsys.readouterr().err
    assert sorted(p.name for p in (out / "corridor").iterdir()) == [
        "corridor.c",
        "corridor.h",
        "report.json",
    ]
    assert 'SPECC_CORRIDOR_FORM "bdd"' in (out / "corridor" / "corridor.h").read_text()
    assert main(["compile", "--check", str(spec), "-o", str(out)]) == 0
    # --strategy-form table refuses instead
    assert main(["compile", str(spec), "-o", str(tmp_path / "t"), "--strategy-form", "table"]) == 2


@pytest.mark.slow
def test_deterministic_across_processes_on_shared_benchmarks(tmp_path):
    """Three processes with different hash seeds, both C forms, byte-identical trees."""
    bench = bench_dir() / "specs"
    specs = [
        str(bench / p)
        for p in (
            "slugs_examples/two_customer_waiter.txt",
            "slugs_generated/moving_obstacle_8x8_0glitches.slugsin",
            "slugs_generated/factory_assembly_3x3_1_1errors.slugsin",
        )
    ]
    trees = []
    for seed, form in (("0", "auto"), ("1", "auto"), ("2", "auto"), ("0", "bdd"), ("3", "bdd")):
        out = tmp_path / f"{seed}{form}"
        r = subprocess.run(
            [
                sys.executable,
                "-m",
                "specc",
                "compile",
                *specs,
                "-o",
                str(out),
                "--dot",
                "--strategy-form",
                form,
            ],
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=600,
            env=dict(os.environ, PYTHONHASHSEED=seed),
        )
        assert r.returncode == 1, r.stderr  # one spec is unrealizable
        trees.append(_tree(out))
    assert trees[0] == trees[1] == trees[2] and trees[3] == trees[4]


def test_compile_prints_the_specs_warnings_and_still_compiles(tmp_path, capsys):
    spec = tmp_path / "w.spec"
    spec.write_text("env door: bool;\nsys pos: 0..3;\nguarantee always pos' != pos;\n")
    assert main(["compile", str(spec), "-o", str(tmp_path / "o")]) == 0
    out = capsys.readouterr()
    assert "REALIZABLE" in out.out
    assert f"{spec}:1:5: W1201 the variable `door` is never used" in out.err
    # a warning-free spec prints none
    spec.write_text("sys pos: 0..3;\nguarantee always pos' != pos;\n")
    assert main(["compile", str(spec), "-o", str(tmp_path / "o")]) == 0
    assert "W1" not in capsys.readouterr().err
