"""A diagnostic raised without advice still says what to do: the full format falls back to the
first sentence of its code's long help (``specc explain CODE``), and leaves own help alone."""

from specc.diagnostics import Diagnostic
from specc.diagnostics.emit import render
from specc.diagnostics.registry import lookup


def test_fallback_is_the_codes_first_sentence():
    text = render([Diagnostic("E0872", "region x: cell (1, 2) is not a free cell")], "full")
    first = " ".join(lookup("E0872").help.split()).split(". ")[0].rstrip(".")
    assert f"= help: {first} (`specc explain E0872`)" in text


def test_own_help_wins_and_unknown_codes_get_none():
    text = render([Diagnostic("E0872", "m", help="do this")], "full")
    assert "= help: do this" in text and "specc explain" not in text
    assert "help" not in render([Diagnostic("E9999", "m")], "full")
