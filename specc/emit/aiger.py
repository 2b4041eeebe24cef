"""A strategy table as an AIGER circuit (ASCII ``aag``, AIGER 1.9's combinational and latch
part), as LTL synthesis tools write controllers (ltlsynt, Strix): inputs, outputs and latches
only, so that model checkers and circuit tools read it.

- Inputs and outputs are the bits of the game's variables, in order, named as in ``specc
  export --format tlsf`` (``specc.tlsf.encoding``: a Boolean is its name, an integer ``x`` is
  ``x@0``, ``x@1``, ... offset binary from its lower bound, least significant first).
- Latches hold the strategy node: code 0 before the first step, ``i + 1`` at node ``i``. Each
  step reads the inputs, moves to the node they select (from code 0: the first initial node
  with those inputs; from node ``i``: its successor with those inputs), outputs that node's
  values and latches its code. Inputs the strategy has no node for (the environment broke its
  assumptions) reset the latches to 0 with all outputs 0.
- The next-state and output functions are one reduced ordered decision diagram over (latch
  bits, input bits), built from the table and written as multiplexers of AND gates (hash-consed,
  constant-folded). The text is a function of the table: byte-identical across runs.
"""

from __future__ import annotations

from specc.tlsf.encoding import bit_names, encode


class _Aig:
    """Hash-consed AND gates; literals are AIGER literals (2 * variable + negation)."""

    def __init__(self, n_vars: int):
        self.next_var = n_vars + 1
        self.ands: list[tuple[int, int, int]] = []
        self.table: dict[tuple[int, int], int] = {}

    def and_(self, a: int, b: int) -> int:
        if a == 0 or b == 0 or a == b ^ 1:
            return 0
        if a == 1:
            return b
        if b == 1 or a == b:
            return a
        if a < b:
            a, b = b, a
        key = (a, b)
        lit = self.table.get(key)
        if lit is None:
            lit = 2 * self.next_var
            self.next_var += 1
            self.table[key] = lit
            self.ands.append((lit, a, b))
        return lit

    def mux(self, s: int, hi: int, lo: int) -> int:
        if hi == lo:
            return hi
        return self.and_(self.and_(s, hi) ^ 1, self.and_(s ^ 1, lo) ^ 1) ^ 1


def _diagram(entries: dict[int, int], n_vars: int):
    """A reduced ordered decision diagram of ``key -> leaf`` over the key's bits (bit 0 first),
    absent keys mapping to leaf 0. Nodes are ``(bit, low, high)``; leaves are ``("leaf", k)``.
    Returns (nodes list, root), children before parents."""
    nodes: list = []
    index: dict = {}
    memo: dict = {}

    def mk(node):
        k = index.get(node)
        if k is None:
            k = index[node] = len(nodes)
            nodes.append(node)
        return k

    def build(level: int, items: tuple) -> int:
        if level == n_vars or not items:
            return mk(("leaf", items[0][1] if items else 0))
        key = (level, items)
        got = memo.get(key)
        if got is not None:
            return got
        lo = tuple((k >> 1, v) for k, v in items if not k & 1)
        hi = tuple((k >> 1, v) for k, v in items if k & 1)
        a, b = build(level + 1, lo), build(level + 1, hi)
        r = a if a == b else mk((level, a, b))
        memo[key] = r
        return r

    root = build(0, tuple(sorted(entries.items())))
    return nodes, root


def strategy_aiger(table, *, source_sha256: str = "") -> bytes:
    """The ASCII AIGER text of an explicit strategy table (``specc.emit.table.Table``)."""
    n = table.n_nodes
    ins = [b for v in table.inputs for b in bit_names(v)]
    outs = [b for v in table.outputs for b in bit_names(v)]
    n_latch = max(1, n.bit_length())
    n_in = len(ins)
    node_in = table.node_inputs.tolist()
    node_out = table.node_outputs.tolist()

    def in_bits(row) -> int:
        bits = [b for v, x in zip(table.inputs, row) for b in encode(v, x)]
        return sum(1 << i for i, b in enumerate(bits) if b)

    def out_bits(row) -> list[bool]:
        return [b for v, y in zip(table.outputs, row) for b in encode(v, y)]

    # leaf k: (next code, output bits); leaf 0 is the reset (no node for these inputs)
    leaves: list[tuple] = [(0, (False,) * len(outs))]
    leaf_of: dict[tuple, int] = {leaves[0]: 0}

    def leaf(node: int) -> int:
        t = (node + 1, tuple(out_bits(node_out[node])))
        if t not in leaf_of:
            leaf_of[t] = len(leaves)
            leaves.append(t)
        return leaf_of[t]

    # key: latch bits (code) low, then input bits
    entries: dict[int, int] = {}
    for s in table.initial.tolist():
        entries.setdefault(in_bits(node_in[s]) << n_latch, leaf(s))
    starts, succ = table.succ_start.tolist(), table.succ.tolist()
    for p in range(n):
        for s in succ[starts[p] : starts[p + 1]]:
            entries[(p + 1) | (in_bits(node_in[s]) << n_latch)] = leaf(s)
    nodes, root = _diagram(entries, n_latch + n_in)

    aig = _Aig(n_in + n_latch)
    var_lit = [2 * (n_in + 1 + j) for j in range(n_latch)] + [2 * (1 + j) for j in range(n_in)]

    def function(bit_of_leaf) -> int:
        lit = [0] * len(nodes)
        for k, node in enumerate(nodes):
            if node[0] == "leaf":
                lit[k] = 1 if bit_of_leaf(leaves[node[1]]) else 0
            else:
                level, lo, hi = node
                lit[k] = aig.mux(var_lit[level], lit[hi], lit[lo])
        return lit[root]

    latch_next = [function(lambda lf, j=j: (lf[0] >> j) & 1) for j in range(n_latch)]
    out_lits = [function(lambda lf, j=j: lf[1][j]) for j in range(len(outs))]
    m = aig.next_var - 1
    lines = [f"aag {m} {n_in} {n_latch} {len(outs)} {len(aig.ands)}"]
    lines += [str(2 * (1 + j)) for j in range(n_in)]
    lines += [f"{2 * (n_in + 1 + j)} {latch_next[j]}" for j in range(n_latch)]
    lines += [str(o) for o in out_lits]
    lines += [f"{a} {b} {c}" for a, b, c in aig.ands]
    lines += [f"i{j} {name}" for j, name in enumerate(ins)]
    lines += [f"l{j} node@{j}" for j in range(n_latch)]
    lines += [f"o{j} {name}" for j, name in enumerate(outs)]
    lines += [
        "c",
        f"strategy of game {table.game} ({n} nodes), written by specc",
        "latches node@0.. (least significant first): 0 before the first step, i+1 at node i",
        "integers are offset binary, least significant bit first: x@0 x@1 ...",
    ]
    if source_sha256:
        lines.append(f"input sha256 {source_sha256}")
    return ("\n".join(lines) + "\n").encode("utf-8")
