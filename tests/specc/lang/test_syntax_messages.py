"""Syntax errors in words: what users of other tools type, and what specc answers."""

import pytest

from specc.lang.parser import parse_text

CASES = [
    ("sys x: bool;\nguarantee always x & x;\n", "E1102", "`and` is written `&&`"),
    ("sys x: bool;\nguarantee always x and x;\n", "E1101", "write `&&` for and"),
    ("sys x: bool;\nguarantee G F x;\n", "E1101", "`always` (G)"),
    ("sys x: bool;\nguarantee always x => x;\n", "E1101", "implication is `->`"),
    ("sys x: bool;\nguarantee []<> x;\n", "E1101", "`always` for `[]`"),
    ("# a comment\n", "E1102", "comments start with `//`"),
    ("guarante always x;\n", "E1101", "did you mean `guarantee`"),
    ("sys x: bool;\nguarantee alway x;\n", "E1101", "did you mean `always`"),
    ("sys x: bool\nguarantee always x;\n", "E1105", "ends with `;`"),
    ('map m {\n  grid { ".." }\n', "E1103", "add `}`"),
    ('map m {\n  grid { "..\n  }\n}\n', "E1104", "before the end of the line"),
    ("sys x: bool;\nguarantee always x -> ;\n", "E1101", "an operand is missing"),
]


@pytest.mark.parametrize("text,code,help_part", CASES)
def test_messages(text, code, help_part):
    _src, diags = parse_text(text, "t.spec")
    assert diags, text
    d = diags[0]
    assert d.code == code, d
    assert help_part in d.help, d.help
    for x in ("__ANON", "$END", "SEMI", "LPAR", "RBRACE", "Token("):
        assert x not in d.message and x not in d.help


def test_every_error_is_reported_not_only_the_first():
    text = "sys x: bool\nsys y: bool;\nguarantee always x y;\nguarantee always @;\nmap m {\n"
    _src, diags = parse_text(text, "t.spec")
    assert [(d.code, d.span.line) for d in diags] == [
        ("E1105", 1),
        ("E1101", 3),
        ("E1102", 4),
        ("E1103", 5),
    ]
