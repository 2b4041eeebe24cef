"""Writer of SYNTCOMP's TLSF (Jacobs, Klein, Schirmer: "A High-Level LTL Synthesis Format:
TLSF v1.1", SYNT 2016), so that LTL synthesis tools (Strix, ltlsynt through syfco) can
cross-check a spec.

A GR(1) game is written as LTL under the ``Mealy,Strict`` semantics, whose formula is

    INITIALLY -> (PRESET && (ASSERT W !REQUIRE) && ((G REQUIRE && ASSUMPTIONS) -> GUARANTEES))

with the sections:

- INITIALLY: the environment's initial condition (and its inputs' domain constraints);
- PRESET: the system's initial condition (and its outputs' domain constraints); the system
  chooses its first outputs seeing the first inputs, which is SLUGS' reading of the initial
  condition (``InitMode.SLUGS``);
- REQUIRE / ASSERT: the environment's / system's safety, a next value ``x'`` written ``X x``;
  ``ASSERT W !REQUIRE`` is the game's "the environment's safety violation first wins";
- ASSUMPTIONS / GUARANTEES: ``G F`` of each liveness formula.

Signals are bits (``specc.tlsf.encoding``). Sub-formulas shared by several formulas become
``GLOBAL { DEFINITIONS { @g<k> = ...; } }`` entries, so the file is linear in the size of the
bit-level circuit. One comment line per variable (``// specc-variable: {json}``) says which
bits make it, so that ``specc.tlsf.read_tlsf`` can give the game back with its integers and
enums; other tools ignore it.
"""

from __future__ import annotations

import json

from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import Cmp, Const, Var
from specc.ir.types import BoolType, Owner
from specc.slugs.writer_slugsin import _Blaster, slugs_bit_names
from specc.tlsf.encoding import bit_names, int_range, n_bits

VARIABLE_TAG = "// specc-variable: "

# words TLSF (syfco) reserves: no signal may be named so
RESERVED = frozenset(
    "NOT AND OR IMPLIES EQUIV true false F PLUS MINUS MUL DIV MOD SIZE MIN MAX _ SETMINUS CAP "
    "CUP otherwise W U R X G SUM PROD IN SIZEOF Y H O S T FORALL EXISTS ELEM EQ NEQ LE GE LEQ "
    "GEQ INFO TITLE DESCRIPTION SEMANTICS TAGS Strict Mealy Moore TARGET Finite MAIN INPUTS "
    "OUTPUTS INITIALLY PRESET ASSUME ASSUMPTIONS REQUIRE REQUIREMENTS ASSERT INVARIANTS "
    "GUARANTEE GUARANTEES GLOBAL PARAMETERS DEFINITIONS enum".split()
)

# TLSF section -> (game section, domain constraints of this owner, primed)
_SECTIONS = (
    ("INITIALLY", "env_init", Owner.ENV, False),
    ("PRESET", "sys_init", Owner.SYS, False),
    ("REQUIRE", "env_safety", Owner.ENV, True),
    ("ASSERT", "sys_safety", Owner.SYS, True),
    ("ASSUMPTIONS", "env_liveness", None, None),
    ("GUARANTEES", "sys_liveness", None, None),
)


def _error(msg: str, span=None, help: str = "") -> SpeccError:
    return SpeccError(Diagnostic("E0603", msg, span, help), exit_code=2)


def _is_identifier(s: str) -> bool:
    return (
        bool(s)
        and (s[0].isascii() and (s[0].isalpha() or s[0] in "_@"))
        and all(c.isascii() and (c.isalnum() or c in "_@'") for c in s)
    )


def write_tlsf(game) -> str:
    """The game as TLSF text (SpeccError E0603 if a name cannot be written)."""
    problems = game.validate()
    if problems:
        raise _error("the game is not well formed: " + "; ".join(problems[:3]))
    used: dict[str, str] = {}
    rename: dict[str, str] = {}  # the circuit's (SLUGS) bit name -> the TLSF signal
    for v in game.variables:
        for slugs_name, name in zip(slugs_bit_names(v), bit_names(v)):
            if not _is_identifier(name) or name in RESERVED:
                raise _error(
                    f"the name {v.name!r} cannot be a TLSF signal",
                    v.span,
                    "rename the variable: TLSF names are letters, digits, `_` and `@`, and "
                    "not one of TLSF's words (X, G, F, U, W, R, true, false, ...)",
                )
            if name in used:
                raise _error(f"the signal {name!r} of {v.name!r} is also {used[name]!r}'s", v.span)
            used[name] = v.name
            rename[slugs_name] = name
    bl = _Blaster(game)
    roots: dict[str, list] = {}
    for section, attr, owner, primed in _SECTIONS:
        lits = [(bl.blast(c.expr), c.label) for c in getattr(game, attr)]
        if owner is not None:
            for v in game.variables:
                lo, hi = int_range(v)
                if v.owner is owner and not isinstance(v.type, BoolType):
                    if hi - lo + 1 != 1 << n_bits(v):
                        lit = bl.blast(Cmp("<=", Var(v.name, primed), Const(hi)))
                        lits.append((lit, f"domain of {v.name}: {lo}..{hi}"))
        roots[section] = lits
    em = _Emitter(bl.c.gates, rename, [lit for lits in roots.values() for lit, _ in lits])
    out = [
        f"// {game.name}: written by specc (specc.tlsf.write_tlsf), GR(1) as LTL",
        "// integers are offset binary, least significant bit first: x@0 x@1 ...",
    ]
    for v in game.variables:
        d = dict(v.to_json(), bits=bit_names(v) if n_bits(v) else [])
        out.append(VARIABLE_TAG + json.dumps(d, sort_keys=True, separators=(",", ":")))
    out += [
        "INFO {",
        f'  TITLE:       "{_quote(game.name)}"',
        '  DESCRIPTION: "GR(1) game written by specc; the system wins if the environment '
        "violates its safety first, or if all assumptions hold infinitely often implies all "
        'guarantees do"',
        "  SEMANTICS:   Mealy,Strict",
        "  TARGET:      Mealy",
        "}",
    ]
    if em.defs:
        out += ["GLOBAL {", "  DEFINITIONS {"]
        for g in em.defs:
            out.append(f"    {em.def_name(g)} = {em.text(g, top=True)};")
        out += ["  }", "}"]
    out.append("MAIN {")
    for section, owner in (("INPUTS", Owner.ENV), ("OUTPUTS", Owner.SYS)):
        out.append(f"  {section} {{")
        for v in game.variables:
            if v.owner is owner:
                out += [f"    {b};" for b in bit_names(v)]
        out.append("  }")
    for section, _attr, owner, _primed in _SECTIONS:
        lits = roots[section]
        if not lits:
            continue
        out.append(f"  {section} {{")
        for lit, label in lits:
            if label:
                out.append("    // " + label.replace("\n", " ").replace("*/", "* /"))
            body = em.text(lit)
            out.append(f"    {'G F ' + _paren(body) if owner is None else body};")
        out.append("  }")
    out.append("}")
    return "\n".join(out) + "\n"


def _quote(s: str) -> str:
    return s.replace("\\", "/").replace('"', "'")


def _paren(s: str) -> str:
    return s if s.startswith("(") and s.endswith(")") else f"({s})"


class _Emitter:
    """Infix text of the blaster's gates (``("v", name)``, ``("!", a)``, ``("&", a, b)``,
    ``("|", a, b)``, ``("^", a, b)``; literals True/False or gate ids). Gates reachable from
    several places are definitions; chains of one operator are written flat. Iterative."""

    def __init__(self, gates, rename, roots):
        self.gates = gates
        self.rename = rename
        refs: dict[int, int] = {}
        seen: set[int] = set()
        stack = [r for r in roots if not isinstance(r, bool)]
        for r in stack:
            refs[r] = refs.get(r, 0) + 1
        while stack:
            g = stack.pop()
            if g in seen:
                continue
            seen.add(g)
            for ch in gates[g][1:] if gates[g][0] != "v" else ():
                if isinstance(ch, bool):
                    continue
                refs[ch] = refs.get(ch, 0) + 1
                stack.append(ch)
        self.defs = sorted(g for g, n in refs.items() if n > 1 and not self._atomic(g))
        self.slot = {g: k for k, g in enumerate(self.defs)}

    def _atomic(self, g) -> bool:
        gt = self.gates[g]
        return gt[0] == "v" or (gt[0] == "!" and self.gates[gt[1]][0] == "v")

    def def_name(self, g) -> str:
        return f"@g{self.slot[g]}"

    def _atom(self, name: str) -> str:
        if name.endswith("'"):
            return f"(X {self.rename[name[:-1]]})"
        return self.rename[name]

    def _operands(self, g) -> list:
        """The operands of the chain of ``g``'s operator that starts at ``g``."""
        op = self.gates[g][0]
        out = []
        stack = list(reversed(self.gates[g][1:]))
        while stack:
            c = stack.pop()
            if not isinstance(c, bool) and c not in self.slot and self.gates[c][0] == op:
                stack.extend(reversed(self.gates[c][1:]))
            else:
                out.append(c)
        return out

    def text(self, root, top: bool = False) -> str:
        out: list[str] = []
        stack: list = [("lit", root, top)]
        while stack:
            item = stack.pop()
            if isinstance(item, str):
                out.append(item)
                continue
            _, g, is_top = item
            if g is True or g is False:
                out.append("true" if g else "false")
                continue
            if g in self.slot and not is_top:
                out.append(self.def_name(g))
                continue
            gt = self.gates[g]
            kind = gt[0]
            if kind == "v":
                out.append(self._atom(gt[1]))
            elif kind == "!":
                out.append("!")
                stack.append(("lit", gt[1], False))
            elif kind in ("&", "|"):
                sep = " && " if kind == "&" else " || "
                ops = self._operands(g)
                out.append("(")
                stack.append(")")
                for i, c in enumerate(reversed(ops)):
                    stack.append(("lit", c, False))
                    if i < len(ops) - 1:
                        stack.append(sep)
            else:  # "^": exclusive or
                out.append("!(")
                stack += [")", ("lit", gt[2], False), " <-> ", ("lit", gt[1], False)]
        return "".join(out)
