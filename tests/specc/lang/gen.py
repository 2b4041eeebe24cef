"""Generators of large .spec files for the scaling tests and the benchmark."""

from __future__ import annotations


def big_spec(lines: int = 5000) -> str:
    """A realistic spec of about ``lines`` lines: many variables, definitions, quantified and
    plain clauses, comments."""
    out = ["// generated benchmark spec", "spec big;", "const N = 7;", "env e0: bool;"]
    n_vars = max(10, lines // 10)
    for i in range(n_vars):
        out.append(f"sys x{i}: 0..N;   // variable {i}")
        out.append(f"env b{i}: bool;")
    out.append("sys mode: {idle, run, stop};")
    out.append("define near(a, b) := a - b <= 1 && b - a <= 1;")
    out.append("define inside(a) := a >= 0 && a <= N;")
    i = 0
    while len(out) < lines - 2:
        k = i % n_vars
        j = (i * 7 + 3) % n_vars
        r = i % 6
        if r == 0:
            out.append(f"guarantee g{i}: always near(x{k}, x{k}') && (b{k}' -> x{k}' != x{j});")
        elif r == 1:
            out.append(f"assume a{i}: always b{k} -> !b{k}' || b{j}';")
        elif r == 2:
            out.append(f"guarantee q{i}: always forall v in 0..3: x{k} == v -> x{k}' >= v - 1;")
        elif r == 3:
            out.append(f"guarantee l{i}: always eventually x{k} == {i % 7} || mode == run;")
        elif r == 4:
            out.append(
                f"guarantee m{i}: always (if b{j}' then x{j}' = x{j} else near(x{j}, x{j}'))"
                f" && inside(x{j}' + 0);"
            )
        else:
            out.append("// a comment line")
        i += 1
    out.append("guarantee initially mode == idle;")
    out.append("assume always eventually e0;")
    return "\n".join(out) + "\n"


def wide_conjunction(n: int = 100_000) -> str:
    """One clause with ``n`` conjuncts over 16 variables."""
    head = "spec wide;\n" + "".join(f"sys v{i}: 0..15;\n" for i in range(16))
    conj = " && ".join(f"v{i % 16} != {i % 13}" for i in range(n))
    return head + f"guarantee always {conj};\n"


def deep_nesting(depth: int = 20_000) -> str:
    """Right-nested implications and a long chain of additions."""
    head = "spec deep;\nsys a: bool;\nsys x: 0..3;\n"
    impl = " -> ".join(["a"] * depth)
    arith = " + ".join(["x"] * (depth // 4))
    return head + f"guarantee always {impl};\nguarantee always {arith} >= 0;\n"
