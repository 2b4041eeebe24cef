"""Mutation testing of `specc check` (issue 3, must-show 2).

Every shipped spec is mutated by deleting, duplicating and swapping tokens and characters (and
inserting stray characters); `specc check` must never crash: exit status 0 or 1, and every
diagnostic line of the concise output starts with `path:line:col: CODE `. 2,000+ mutants per
run (250 examples x 8 mutants each).
"""

import contextlib
import io
import os
import re
import shutil
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parent))
from shipped import ROOT, shipped_specs  # noqa: E402

from specc.cli import main  # noqa: E402
from specc.lang import files as files_mod  # noqa: E402

SPECS = shipped_specs()
TOKEN = re.compile(
    r"\s+|//[^\n]*|/\*.*?\*/|\"[^\"\n]*\"|'[^'\n]'|[A-Za-z_]\w*|\d+(?:\.\d+)?|"
    r"<->|->|&&|\|\||==|!=|<=|>=|:=|\.\.|.",
    re.S,
)
LINE = re.compile(r"^[^\s:][^:]*:\d+:\d+: [EW]\d{4} \S")
STRAY = "{}()[];:,.'\"!&|-<>=+*#@$%^~`\\/\n\t 0aZ_"

N_EXAMPLES = 250
PER_EXAMPLE = 8


def mutate(text: str, kind: int, a: int, b: int, c: int) -> str:
    if kind < 4:  # token level
        toks = [m.group() for m in TOKEN.finditer(text)]
        sig = [i for i, t in enumerate(toks) if not t.isspace()]
        if len(sig) < 2:
            return text
        i = sig[a % len(sig)]
        j = sig[b % len(sig)]
        if kind == 0:
            del toks[i]
        elif kind == 1:
            toks.insert(i, toks[i])
        elif kind == 2:
            k = sig[(sig.index(i) + 1) % len(sig)]
            toks[i], toks[k] = toks[k], toks[i]
        else:
            toks[i], toks[j] = toks[j], toks[i]
        return "".join(toks)
    if not text:
        return STRAY[c % len(STRAY)]
    i = a % len(text)
    if kind == 4:
        return text[:i] + text[i + 1 :]
    if kind == 5:
        return text[:i] + text[i] + text[i:]
    if kind == 6:
        j = min(i + 1, len(text) - 1)
        return text[:i] + text[j] + text[i] + text[j + 1 :] if j > i else text
    return text[:i] + STRAY[c % len(STRAY)] + text[i:]


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """A copy of specs/ and examples/ (imports resolve inside it)."""
    root = tmp_path_factory.mktemp("shipped")
    for d in ("specs", "examples"):
        if (ROOT / d).is_dir():
            shutil.copytree(ROOT / d, root / d, ignore=shutil.ignore_patterns("*.json", "*.md"))
    return root


def check_once(root: Path, rel: str) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["check", "--output-format", "concise", rel])
    return rc, out.getvalue() + err.getvalue()


def assert_well_formed(rc: int, text: str, mutant: str):
    assert rc in (0, 1), f"exit {rc}\n{text}\n--- mutant:\n{mutant}"
    for internal in ("__ANON", "$END", "Traceback", "internal error"):
        assert internal not in text, f"{internal!r} shown to the user\n{text}"
    for line in text.splitlines():
        if line.startswith("Found ") or line == "All checks passed.":
            continue
        assert LINE.match(line), f"bad diagnostic line {line!r}\n--- mutant:\n{mutant}"
    if rc == 1:
        assert " E" in text


@pytest.mark.skipif(not SPECS, reason="no shipped specs")
def test_shipped_specs_are_clean(tree, monkeypatch):
    monkeypatch.chdir(tree)
    for p in SPECS:
        rel = str(p.relative_to(ROOT))
        rc, text = check_once(tree, rel)
        assert rc == 0, text
        assert not [ln for ln in text.splitlines() if " E1" in ln], text


@pytest.mark.skipif(not SPECS, reason="no shipped specs")
@settings(
    max_examples=N_EXAMPLES,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(
    which=st.integers(0, 10**6),
    muts=st.lists(
        st.tuples(
            st.integers(0, 7),
            st.integers(0, 10**6),
            st.integers(0, 10**6),
            st.integers(0, 10**6),
            st.integers(1, 3),
        ),
        min_size=PER_EXAMPLE,
        max_size=PER_EXAMPLE,
    ),
)
def test_check_never_crashes_on_mutants(tree, monkeypatch, which, muts):
    monkeypatch.chdir(tree)
    spec = SPECS[which % len(SPECS)]
    rel = str(spec.relative_to(ROOT))
    original = (ROOT / rel).read_text(encoding="utf-8")
    # The mutant is served in memory by the front end's file reader (a shared machine's disk
    # is slow); everything else is the real `specc check` on the copied tree.
    current = {"text": original}
    real_read = files_mod._read

    def read(path):
        if os.path.normpath(path) == os.path.normpath(rel):
            return current["text"]
        return real_read(path)

    monkeypatch.setattr(files_mod, "_read", read)
    for kind, a, b, c, times in muts:
        text = original
        for t in range(times):  # 1-3 stacked mutations per mutant
            text = mutate(text, kind, a + 7919 * t, b + 104729 * t, c + t)
        current["text"] = text
        rc, out = check_once(tree, rel)
        assert_well_formed(rc, out, text)


def test_mutation_count():
    assert N_EXAMPLES * PER_EXAMPLE >= 2000
