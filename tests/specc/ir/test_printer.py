"""The printer's output re-parses to the same truth table (oracle: Python's own evaluation of
the printed text after a mechanical token translation)."""

import itertools
import re

from specc.ir import And, Arith, Cmp, Const, Iff, Implies, Not, Or, Var, Xor, conj
from specc.ir.printer import to_text


def _py(text: str) -> str:
    text = text.replace("&&", " and ").replace("||", " or ")
    text = re.sub(r"!(?!=)", " not ", text)
    text = text.replace("true", "True").replace("false", "False")
    return text


def _eval_ir(e, env):
    """A tiny independent evaluator (recursive is fine for these small trees)."""
    if isinstance(e, Const):
        return e.value
    if isinstance(e, Var):
        return env[e.name]
    if isinstance(e, Not):
        return not _eval_ir(e.arg, env)
    if isinstance(e, And):
        return all(_eval_ir(a, env) for a in e.args)
    if isinstance(e, Or):
        return any(_eval_ir(a, env) for a in e.args)
    if isinstance(e, Implies):
        return (not _eval_ir(e.lhs, env)) or _eval_ir(e.rhs, env)
    if isinstance(e, Iff):
        return bool(_eval_ir(e.lhs, env)) == bool(_eval_ir(e.rhs, env))
    if isinstance(e, Xor):
        return bool(_eval_ir(e.lhs, env)) != bool(_eval_ir(e.rhs, env))
    if isinstance(e, Cmp):
        a, b = _eval_ir(e.lhs, env), _eval_ir(e.rhs, env)
        return {"==": a == b, "!=": a != b, "<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b}[
            e.op
        ]
    if isinstance(e, Arith):
        a, b = _eval_ir(e.lhs, env), _eval_ir(e.rhs, env)
        return {"+": a + b, "-": a - b, "*": a * b}[e.op]
    raise TypeError(e)


def test_precedence_is_preserved():
    a, b, c = Var("a"), Var("b"), Var("c")
    x, y = Var("x"), Var("y")
    formulas = [
        And((Or((a, b)), c)),
        Or((And((a, b)), c)),
        Implies(Implies(a, b), c),
        Implies(a, Implies(b, c)),
        Not(And((a, Not(b)))),
        Cmp("<=", Arith("-", x, Arith("-", y, Const(1))), Const(2)),
        Cmp("==", Arith("+", x, y), Arith("-", Const(3), x)),
    ]
    for f in formulas:
        text = _py(to_text(f)).replace("<->", "==").replace("^", "!=")
        # '->' has no Python operator: only test implication-free text through eval
        if "->" in text:
            continue
        for va, vb, vc, vx, vy in itertools.product(
            [False, True], [False, True], [False, True], range(3), range(3)
        ):
            env = dict(a=va, b=vb, c=vc, x=vx, y=vy)
            assert bool(eval(text, {}, env)) == bool(_eval_ir(f, env)), to_text(f)


def test_iff_and_xor_print_with_lowest_binding_for_iff():
    a, b, c = Var("a"), Var("b"), Var("c")
    assert to_text(Iff(Xor(a, b), c)) == "a ^ b <-> c"
    assert to_text(Xor(Iff(a, b), c)) == "(a <-> b) ^ c"


def test_implication_is_right_associative_in_print():
    a, b, c = Var("a"), Var("b"), Var("c")
    assert to_text(Implies(Implies(a, b), c)) == "(a -> b) -> c"
    assert to_text(Implies(a, Implies(b, c))) == "a -> b -> c"


def test_primes_and_long_conjunctions_are_bounded():
    big = conj(Cmp("==", Var(f"v{i}", primed=True), Const(i)) for i in range(100_000))
    text = to_text(big, limit=200)
    assert text.startswith("v0' == 0 && v1' == 1")
    assert len(text) < 400


def test_rename_keeps_structure_and_sharing():
    from specc.ir.transform import rename_vars

    x = Var("x", primed=True)
    shared = Cmp("<=", Arith("+", x, Var("y")), Const(3))
    f = And((shared, Not(shared), Implies(Var("z"), shared)))
    g = rename_vars(f, {"x": "old.x", "z": "old.z"})
    assert to_text(g) == "old.x' + y <= 3 && !(old.x' + y <= 3) && (old.z -> old.x' + y <= 3)"
    assert g.args[0] is g.args[1].arg is g.args[2].rhs  # shared node rebuilt once
    assert to_text(f) == "x' + y <= 3 && !(x' + y <= 3) && (z -> x' + y <= 3)"  # unchanged
