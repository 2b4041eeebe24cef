"""The support-based interleaving order (specc.bitblast.order): which words it pairs, the
resulting level layout, and that lowering is order-independent."""

from specc.bdd import new_manager
from specc.bitblast import BitBlaster
from specc.bitblast.order import interleaved_words, paired_share, word_groups
from specc.ir import And, Arith, BoolType, Cmp, Const, IntType, Or, Owner, Var, Variable


def slugs_word(name, nbits, owner=Owner.ENV):
    """SLUGS' bit-level encoding of an integer: name@0.0.hi, name@1, ..."""
    hi = (1 << nbits) - 1
    return [
        Variable(f"{name}@0.0.{hi}" if k == 0 else f"{name}@{k}", BoolType(), owner)
        for k in range(nbits)
    ]


def bit_value(bits):
    # signed-free unsigned value of a SLUGS bit group as an IR sum of weighted bits
    acc = None
    for k, v in enumerate(bits):
        term = Arith("*", Const(1 << k), Cmp("==", Var(v.name), Const(True)))
        acc = term if acc is None else Arith("+", acc, term)
    return acc


def test_word_groups_merge_slugs_bits_lsb_first():
    vs = slugs_word("robx", 3)[::-1] + [Variable("flag", BoolType(), Owner.SYS)]
    g = word_groups(vs)
    assert list(g) == ["robx@", "flag"]
    assert [v.name for v in g["robx@"]] == ["robx@0.0.7", "robx@1", "robx@2"]


def test_compared_words_are_paired_and_interleaved_msb_first():
    ox, rx, mv = slugs_word("obsx", 4), slugs_word("robx", 4), slugs_word("movx", 2, Owner.SYS)
    flag = Variable("flag", BoolType(), Owner.ENV)
    vs = ox + [flag] + rx + mv
    # robx < obsx relates robx and obsx; robx + movx relates robx and movx (too narrow to pair);
    # the flag only occurs with 3+ words
    f1 = Cmp("<", bit_value(rx), bit_value(ox))
    f2 = Cmp("<=", Arith("+", bit_value(rx), bit_value(mv)), Const(9))
    f3 = Or((Var(flag.name), And((f1, f2))))
    units, paired = interleaved_words(vs, [f1, f2, f3], lambda w: len(word_groups(vs)[w]))
    assert units == [["flag"], ["obsx@", "robx@"], ["movx@"]]
    assert sorted(paired) == ["obsx@", "robx@"]
    assert paired_share(vs, [f1, f2, f3]) == 8 / 11
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, vs, "interleave", [f1, f2, f3])
    assert mgr.order()[:8] == [
        "flag#0",
        "flag#0'",
        "obsx@3#0",
        "obsx@3#0'",
        "robx@3#0",
        "robx@3#0'",
        "obsx@2#0",
        "obsx@2#0'",
    ]
    assert bb.paired_bits == 8
    # the same formulas mean the same under the declaration order
    other = BitBlaster(new_manager("cudd"), vs, "blocked")
    for f in (f1, f2, f3):
        assert mgr.count(bb.lower(f), bb.all_bits(False)) == other.mgr.count(
            other.lower(f), other.all_bits(False)
        )


def test_words_without_bits_to_pair_keep_declaration_order():
    vs = [
        Variable("a", BoolType(), Owner.ENV),
        Variable("b", BoolType(), Owner.SYS),
        Variable("n", IntType(0, 1), Owner.SYS),
    ]
    units, paired = interleaved_words(vs, [Cmp("==", Var("a"), Var("b"))], lambda w: 1)
    assert units == [["a"], ["b"], ["n"]] and paired == []


def test_word_level_words_pair_only_through_order_comparisons():
    # robx < obsx + 2 (a distance) pairs the words; an equality between words (a collision)
    # or a Boolean combination of separate constraints over both does not
    ox, rx = (
        Variable("obsx", IntType(0, 31), Owner.ENV),
        Variable("robx", IntType(0, 31), Owner.SYS),
    )
    oy, ry = (
        Variable("obsy", IntType(0, 31), Owner.ENV),
        Variable("roby", IntType(0, 31), Owner.SYS),
    )
    vs = [ox, oy, rx, ry]

    def width(w):
        return 5

    dist = Cmp("<", Var("robx"), Arith("+", Var("obsx"), Const(2)))
    units, paired = interleaved_words(vs, [dist], width)
    assert sorted(paired) == ["obsx", "robx"]
    assert ["obsx", "robx"] in units
    collide = Cmp("==", Var("obsx", primed=True), Var("robx"))
    both = Or((Cmp("==", Var("obsx"), Const(1)), Cmp("==", Var("obsy"), Const(1))))
    assert interleaved_words(vs, [collide, both, collide], width)[1] == []
    assert paired_share(vs, [dist, Cmp(">=", Var("roby"), Var("obsy"))]) == 1.0
