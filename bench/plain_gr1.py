"""A plain GR(1) solver for ``.slugsin`` on dd.cudd: the baseline that issue 16's ratios mean.

What a person writes in an afternoon, with nothing of specc's engine: each line of the file is
parsed straight into a BDD, variables in file order with each primed copy below its variable,
dd.cudd's default dynamic reordering switched on before the first clause is built; each side's
clauses conjoined one by one into a monolithic relation; the textbook fixpoint (Bloem et al.,
JCSS 2012)

    W = nu Z. AND_j mu Y. OR_i nu X. CPre(G_j & Z' | Y' | ~A_i & X')
    CPre(T) = forall x'. ENV -> exists y'. SYS & T   (two and_exists)

with every X iteration started from TRUE and Z updated once per round. Realizable iff every
initial environment state has an initial system state in W (SLUGS' default semantics).

    python bench/plain_gr1.py FILE.slugsin      # first line REALIZABLE / UNREALIZABLE

Prints the CPU seconds of parse+build and fixpoint, CPre steps and peak nodes on stderr.
"""

from __future__ import annotations

import sys
import time
import warnings

import dd.cudd as _bdd

SECTIONS = {
    "[INPUT]",
    "[OUTPUT]",
    "[ENV_INIT]",
    "[SYS_INIT]",
    "[ENV_TRANS]",
    "[SYS_TRANS]",
    "[ENV_LIVENESS]",
    "[SYS_LIVENESS]",
}


def parse_formula(bdd, toks: list[str]):
    """A prefix formula (``! & | ^ 1 0``, variables, ``$ N`` buffers and ``? i`` recalls)."""
    pos = 0
    bufs: list[list] = []

    def rec():
        nonlocal pos
        t = toks[pos]
        pos += 1
        if t == "&":
            a = rec()
            return a & rec()
        if t == "|":
            a = rec()
            return a | rec()
        if t == "^":
            a = rec()
            return bdd.apply("xor", a, rec())
        if t == "!":
            return ~rec()
        if t == "1":
            return bdd.true
        if t == "0":
            return bdd.false
        if t == "$":
            n = int(toks[pos])
            pos += 1
            bufs.append([])
            for _ in range(n):
                bufs[-1].append(rec())
            return bufs.pop()[-1]
        if t == "?":
            k = int(toks[pos])
            pos += 1
            return bufs[-1][k]
        return bdd.var(t)

    return rec()


def read(path: str):
    bdd = _bdd.BDD()
    sec = {s: [] for s in SECTIONS}
    cur = None
    names: dict[str, list[str]] = {"[INPUT]": [], "[OUTPUT]": []}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if line in SECTIONS:
                cur = line
                if cur not in names and not bdd.vars:  # variables known: declare, reorder on
                    for n in names["[INPUT]"] + names["[OUTPUT]"]:
                        bdd.declare(n, n + "'")
                    bdd.configure(reordering=True)
                continue
            if cur in names:
                names[cur].append(line)
                continue
            u = parse_formula(bdd, line.split("#", 1)[0].split())
            if cur in ("[ENV_TRANS]", "[SYS_TRANS]", "[ENV_INIT]", "[SYS_INIT]"):
                sec[cur] = [u & sec[cur][0]] if sec[cur] else [u]  # one by one, in file order
            else:
                sec[cur].append(u)

    def one(s):
        return sec[s][0] if sec[s] else bdd.true

    return bdd, names["[INPUT]"], names["[OUTPUT]"], one, sec


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    sys.setrecursionlimit(100_000)
    c0 = time.process_time()
    bdd, xs, ys, one, sec = read(argv[0])
    env, sys_ = one("[ENV_TRANS]"), one("[SYS_TRANS]")
    env_live = sec["[ENV_LIVENESS]"] or [bdd.true]
    sys_live = sec["[SYS_LIVENESS]"] or [bdd.true]
    xp = {n + "'" for n in xs}
    yp = {n + "'" for n in ys}
    prime = {n: n + "'" for n in xs + ys}
    c1 = time.process_time()
    steps = 0

    def cpre(t):
        nonlocal steps
        steps += 1
        e = _bdd.and_exists(sys_, t, yp)
        return ~_bdd.and_exists(env, ~e, xp)

    Z = bdd.true
    while True:
        Zp = bdd.let(prime, Z)
        Znew = bdd.true
        for g in sys_live:
            GZ = g & Zp
            Y = bdd.false
            while True:
                Yp = bdd.let(prime, Y)
                Ynew = bdd.false
                for a in env_live:
                    X = bdd.true
                    while True:
                        Xn = cpre(GZ | Yp | (~a & bdd.let(prime, X)))
                        if Xn == X:
                            break
                        X = Xn
                    Ynew = Ynew | X
                if Ynew == Y:
                    break
                Y = Ynew
            Znew = Znew & Y
        if Znew == Z:
            break
        Z = Znew
    good = _bdd.and_exists(one("[SYS_INIT]"), Z, set(ys))
    ok = (one("[ENV_INIT]") & ~good) == bdd.false
    c2 = time.process_time()
    print("REALIZABLE" if ok else "UNREALIZABLE")
    with warnings.catch_warnings():  # dd warns about a changed unit of another key
        warnings.simplefilter("ignore")
        peak = bdd.statistics().get("peak_live_nodes")
    sys.stderr.write(
        f"plain: parse+build {c1 - c0:.2f} s, fixpoint {c2 - c1:.2f} s, "
        f"{steps} CPre steps, peak {peak} nodes\n"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
