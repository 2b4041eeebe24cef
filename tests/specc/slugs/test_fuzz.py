"""Malformed input never yields anything but a SpeccError: random mutations of the shared SLUGS
files (and of the project's own example) through both readers and, when they still parse, the
writers; and the CLI turns them into ``file:line:col`` diagnostics with exit 2."""

import os
import random
import subprocess
import sys
from pathlib import Path

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import BENCH  # noqa: E402

from specc.diagnostics import SpeccError  # noqa: E402
from specc.slugs import (  # noqa: E402
    parse_slugsin,
    parse_structuredslugs,
    write_slugsin,
    write_structuredslugs,
)

ROOT = Path(__file__).resolve().parents[3]
JUNK = [
    "$",
    "?",
    "? 0",
    "$ 2",
    "$ 0",
    "!",
    "&",
    "|",
    "^",
    "(",
    ")",
    "[",
    "]",
    "->",
    "<->",
    "'",
    "x'",
    "1",
    "0",
    "-",
    "+",
    "*",
    "=",
    "!=",
    "<",
    ">=",
    "...",
    ":",
    "#",
    "[INPUT]",
    "[SYS_TRANS]",
    "[OUTPUT_S]",
    "X",
    "next",
    "G",
    "U",
    "TRUE",
    "99999999999999999999",
    "-5",
    "a:3...1",
    "\t",
    "é",
    "\x00",
    "@",
    "v@0.0.3",
    "? 99",
]


def _mutate(text, rng):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 4)):
        if not lines:
            lines = [""]
        k = rng.randrange(len(lines))
        toks = lines[k].split(" ")
        op = rng.random()
        if op < 0.25 and toks:
            del toks[rng.randrange(len(toks))]
        elif op < 0.5:
            toks.insert(rng.randint(0, len(toks)), rng.choice(JUNK))
        elif op < 0.6 and len(toks) > 1:
            i, j = rng.randrange(len(toks)), rng.randrange(len(toks))
            toks[i], toks[j] = toks[j], toks[i]
        elif op < 0.7:
            lines[k] = lines[k][: rng.randint(0, len(lines[k]))]
            continue
        elif op < 0.8:
            del lines[k]
            continue
        elif op < 0.9:
            lines.insert(k, rng.choice(lines))
            continue
        else:
            s = lines[k]
            if s:
                i = rng.randrange(len(s))
                lines[k] = s[:i] + rng.choice("!&|^$?()[]'-+=<>:.#@ 01xyz") + s[i + 1 :]
            continue
        lines[k] = " ".join(toks)
    return "\n".join(lines)


def _sources():
    out = [(ROOT / "specs" / "corridor.structuredslugs").read_text()]
    kinds = ["structured"]
    bench = BENCH
    if bench is not None:
        for f in sorted((bench / "specs").rglob("*")):
            if (
                f.is_file()
                and f.stat().st_size < 6000
                and f.suffix in (".slugsin", ".txt", ".structuredslugs", ".structureslugs")
            ):
                out.append(f.read_text())
                kinds.append("slugsin" if f.suffix in (".slugsin", ".txt") else "structured")
    return list(zip(kinds, out))


def test_mutated_files_raise_only_speccerror():
    rng = random.Random(2026)
    sources = _sources()
    outcomes = {"parsed": 0, "rejected": 0}
    for k in range(800):
        kind, text = sources[k % len(sources)]
        bad = _mutate(text, rng)
        for parse in (parse_slugsin, parse_structuredslugs):
            try:
                g = parse(bad, "fuzz.in")
            except SpeccError as e:
                d = e.diagnostics[0]
                assert d.code.startswith("E01") and d.message, d
                assert d.span is None or (d.span.path == "fuzz.in" and d.span.line >= 1)
                outcomes["rejected"] += 1
                continue
            outcomes["parsed"] += 1
            assert g.validate() == []
            for write in (write_slugsin, write_structuredslugs):
                try:
                    write(g)
                except SpeccError:
                    pass
    assert outcomes["parsed"] > 60 and outcomes["rejected"] > 300, outcomes


def test_cli_reports_malformed_file_with_position_and_exit_2(tmp_path):
    bad = tmp_path / "bad.slugsin"
    bad.write_text("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n& a zz\n")
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run(
        [sys.executable, "-m", "specc", "synth", str(bad)],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=120,
    )
    assert r.returncode == 2, r
    assert f"{bad}:6:5:" in r.stderr and "E0102" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr + r.stdout
    bad2 = tmp_path / "bad.structuredslugs"
    bad2.write_text("[INPUT]\nx:0...3\n[SYS_TRANS]\nx' = x +\n")
    r = subprocess.run(
        [sys.executable, "-m", "specc", "synth", str(bad2)],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=120,
    )
    assert r.returncode == 2 and f"{bad2}:4:" in r.stderr and "Traceback" not in r.stderr, r
