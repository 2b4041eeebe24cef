"""One spelling per flag across verbs: each verb that takes a shared flag accepts its one
spelling and its old aliases, parsed to the same value (the table is README's flag table)."""

import pytest

from specc.cli import build_parser
from specc.cli.flags import resolve
from specc.project import Config

FILE = ["x.spec"]
# verb -> the positional arguments it needs
POSITIONAL = {
    "check": FILE,
    "compile": FILE,
    "synth": FILE,
    "export": FILE + ["--format", "tlsf"],
    "diff": ["a.spec", "b.spec"],
    "ls": [],
}
# flag spellings -> (attribute, value, verbs that take it)
SHARED = [
    (["--init", "robotics"], "init", "robotics", ["compile", "synth", "diff", "export"]),
    (["--robotics-init"], "init", "robotics", ["compile", "synth", "diff", "export"]),
    (["--init", "slugs"], "init", "slugs", ["compile", "synth", "diff", "export"]),
    (
        ["--output-format", "json"],
        "output_format",
        "json",
        ["check", "compile", "synth", "export", "diff"],
    ),
    (
        ["--output-format", "github"],
        "output_format",
        "github",
        ["check", "compile", "synth", "export", "diff"],
    ),
    (
        ["--output-format", "full"],
        "output_format",
        "full",
        ["check", "compile", "synth", "export", "diff"],
    ),
    (["--backend", "autoref"], "backend", "autoref", ["compile", "synth", "diff", "export"]),
    (["--timeout", "5"], "timeout", 5.0, ["compile", "synth"]),
    (["--node-limit", "100"], "node_limit", 100, ["compile", "synth"]),
    (["--skip-foreign"], "skip_foreign", True, ["check", "compile"]),
    (["-o", "out"], "output", "out", ["compile", "synth", "export"]),
    (["--output", "out"], "output", "out", ["compile", "synth", "export"]),
    (["-j", "2"], "jobs", 2, ["compile"]),
    (["--jobs", "3"], "jobs", 3, ["compile"]),
]
DIFF_ONLY = [
    (["--output-format", "human"], "output_format", "full"),  # diff's old value
    (["--format", "json"], "output_format", "json"),  # diff's first spelling
]


def _parse(verb, extra):
    return build_parser([verb]).parse_args([verb, *POSITIONAL[verb], *extra])


CASES = [(verb, spell, attr, val) for spell, attr, val, verbs in SHARED for verb in verbs]


@pytest.mark.parametrize(
    "verb,spell,attr,val", CASES, ids=[f"{c[0]} {' '.join(c[1])}" for c in CASES]
)
def test_each_verb_accepts_the_shared_spelling(verb, spell, attr, val):
    assert getattr(_parse(verb, spell), attr) == val


@pytest.mark.parametrize("spell,attr,val", DIFF_ONLY)
def test_diff_keeps_its_old_spellings(spell, attr, val):
    assert getattr(_parse("diff", spell), attr) == val


def test_diff_refuses_a_format_it_does_not_print():
    with pytest.raises(SystemExit):
        _parse("diff", ["--output-format", "sarif"])


@pytest.mark.parametrize("verb", ["check", "compile", "synth", "export", "diff"])
def test_defaults_come_from_the_configuration_then_specc(verb):
    args = _parse(verb, [])
    resolve(
        args, Config(None, {"init": "robotics", "backend": "autoref", "output-format": "sarif"})
    )
    if hasattr(args, "init"):
        assert args.init == "robotics"
    if hasattr(args, "backend"):
        assert args.backend == "autoref"
    # sarif where the verb prints it, else specc's default
    assert args.output_format == ("full" if verb == "diff" else "sarif")
    args = _parse(verb, ["--output-format", "json"])
    resolve(args, Config(None, {"output-format": "sarif"}))
    assert args.output_format == "json"  # the command line wins


def test_file_arguments_take_stdin_and_folders():
    for verb in ("check", "compile", "synth", "export", "ls"):
        args = build_parser([verb]).parse_args([verb, "-", *POSITIONAL[verb][1:]])
        assert (args.files if hasattr(args, "files") else [args.file]) == ["-"]
