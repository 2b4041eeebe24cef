"""Algorithm 1's sweep as generated C: the closed forms of :mod:`runtime.psp.sweep` as a casadi
graph, written out by casadi's code generator and built like the generated strategies.

The numpy sweep spends its time in some forty array operations on 51 samples, each a Python
call, and a keyframe decision runs several sweeps (its own and the lookahead's). Here the same
``formulas`` are evaluated once on casadi symbols (one sample, mapped serially over the
samples), with numpy's argmin of the cost row and the number of safe samples as a second
output, so no array operation follows the call; ``casadi.CodeGenerator`` writes the C,
:func:`runtime.strategy.cbinding.build_shared` compiles it (cached by content under
``$SPECC_CACHE`` or ``~/.cache/specc``), and ctypes calls it on pointer arrays filled once per
parameter set. Every variant (which cost terms and safety conditions apply) is its own
function, built on first use; the same expressions in the same order give the numpy sweep's
doubles (the tests compare every row and the argmin). Variants with the ``c3`` term (a
logarithm, whose last bit numpy and the C library may round differently) stay with numpy.
Without casadi or a compiler, or with ``SPECC_PSP_KERNEL=numpy``, :func:`kernel` is None and
the numpy sweep runs.
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import os
import shutil
import struct
import tempfile
from pathlib import Path

import numpy as np

from runtime.psp.sweep import PAR, STEP, Variant, formulas, par_values, step_values, variant

PACK = struct.Struct(f"{len(STEP)}d")  # sweep.STEP

SMALLEST = Variant(False, False, False, False, False, False, False)
_built: CSweep | None | bool = False  # False: not tried yet
_wanted = os.environ.get("SPECC_PSP_KERNEL", "c")


def _casadi_namespace():
    from types import SimpleNamespace

    import casadi as ca

    return SimpleNamespace(
        abs=ca.fabs,
        sqrt=ca.sqrt,
        log=ca.log,
        max0=lambda x: ca.if_else(x <= 0, 0, x),  # numpy.maximum(x, 0): NaN stays, -0 -> +0
        where=ca.if_else,
        and_=ca.logic_and,
    )


def argmin_fold(cost, n: int):
    """``numpy.argmin`` of the casadi column ``cost`` (n entries) as a chain of comparisons:
    the first minimum, or the first NaN (numpy's rule: ``!(c >= best)`` takes a smaller or a
    NaN entry, and a NaN best is kept; ``|best| <= inf`` is false only for NaN)."""
    import casadi as ca

    best, idx = cost[0], ca.SX(0)
    for i in range(1, n):
        c = cost[i]
        take = ca.logic_and(ca.fabs(best) <= ca.inf, ca.logic_not(c >= best))
        best = ca.if_else(take, c, best)  # costs are >= +0, inf or NaN: the sum with 0 is exact
        idx = ca.if_else(take, i, idx)
    return idx


def generate(v: Variant, n: int, name: str) -> tuple[str, str]:
    """The C source and header of one variant over ``n`` samples: ``name(arg, res, iw, w,
    mem)`` with inputs (samples 1 x n, their reciprocals 1 x n, ``STEP``, ``PAR``) and outputs
    the rows 12 x n (column-major: a sample's 12 values are adjacent) and (argmin of the cost
    row, number of safe samples). The formulas of one sample are mapped over the samples (a
    loop): straight-line code over all 51 samples runs no faster in the loop (measured) and
    takes six times longer to compile."""
    import casadi as ca

    M = _casadi_namespace()
    x, ix = ca.SX.sym("v"), ca.SX.sym("iv")
    step, par = ca.SX.sym("step", len(STEP)), ca.SX.sym("par", len(PAR))
    rows = formulas(M, x, ix, ca.vertsplit(step), ca.vertsplit(par), v)
    rows = [r if r is not None else ca.SX(0) for r in rows]
    one = ca.Function(f"{name}_one", [x, ix, step, par], [ca.vertcat(*rows)])
    many = one.map(f"{name}_many", "serial", n, [2, 3], [])
    cost, ok = ca.SX.sym("cost", 1, n), ca.SX.sym("ok", 1, n)
    best = ca.Function(
        f"{name}_argmin", [cost, ok], [ca.vertcat(argmin_fold(cost, n), ca.sum2(ok))]
    )
    X, IX = ca.MX.sym("v", 1, n), ca.MX.sym("iv", 1, n)
    S, P = ca.MX.sym("step", len(STEP)), ca.MX.sym("par", len(PAR))
    out = many(X, IX, S, P)
    f = ca.Function(name, [X, IX, S, P], [out, best(out[0, :], out[1, :])])
    cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_int": "long long int"})
    cg.add(f)
    with tempfile.TemporaryDirectory() as d:
        cg.generate(d + os.sep)
        return (Path(d) / f"{name}.c").read_text(), (Path(d) / f"{name}.h").read_text()


def _write_if_changed(path: Path, text: str) -> None:
    if path.exists() and path.read_text() == text:
        return
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


@functools.cache
def _formulas_version() -> bytes:
    """What the generated code is made from: the formulas and this module (a library built
    from them stays valid when casadi changes: it computes the same doubles, tested)."""
    from runtime.psp import sweep

    return b"\0".join([Path(sweep.__file__).read_bytes(), Path(__file__).read_bytes(), b""])


def _library(v: Variant, n: int, name: str) -> Path:
    """The shared library of one variant, generated and built once per machine and version of
    the formulas (keyed by this module's and ``sweep.py``'s text): a process that finds it
    neither imports casadi nor generates code."""
    from runtime.strategy.cbinding import build_shared, default_build_dir

    key = hashlib.sha256(_formulas_version() + name.encode()).hexdigest()[:16]
    folder = default_build_dir() / "psp"
    so = folder / f"lib{name}-{key}.so"
    if so.exists():
        return so
    folder.mkdir(parents=True, exist_ok=True)
    src, hdr = generate(v, n, name)
    c_path = folder / f"{name}.c"
    _write_if_changed(c_path.with_suffix(".h"), hdr)
    _write_if_changed(c_path, src)
    built = build_shared(c_path)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{so.name}.", suffix=".tmp")
    os.close(fd)
    shutil.copyfile(built, tmp)
    os.replace(tmp, so)
    return so


class _Function:
    """One built variant: the ctypes function and its work arrays (shared by every parameter
    set: a call's work is done before the next one starts)."""

    def __init__(self, v: Variant, n: int):
        name = "specc_psp_sweep_" + "".join("1" if f else "0" for f in v) + f"_{n}"
        lib = self._lib = ctypes.CDLL(str(_library(v, n, name)))
        sizes = [ctypes.c_longlong() for _ in range(4)]
        getattr(lib, f"{name}_work")(*[ctypes.byref(s) for s in sizes])
        self.n_arg, self.n_res, n_iw, n_w = (max(int(s.value), 1) for s in sizes)
        self._iw = (ctypes.c_longlong * n_iw)()
        self._w = (ctypes.c_double * n_w)()
        self.work = (ctypes.addressof(self._iw), ctypes.addressof(self._w))
        f = getattr(lib, name)
        f.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_int]
        f.restype = ctypes.c_int
        self.call = f


ROW = struct.Struct("12d")  # one sample's values in the rows output
HEAD = struct.Struct("2d")  # (argmin, number of safe samples)


class _Params:
    """One ``DecisionParams`` as the kernel sees it: the par buffer, the samples, and the
    output buffers every call writes (bytearrays: ``struct`` reads them cheaply)."""

    def __init__(self, p, vn, ivn, penalty):
        par = par_values(p, penalty)
        self.p = p  # kept alive: the kernel finds its _Params by the identity of ``p``
        self.par = (ctypes.c_double * len(par))(*par)
        self.vn = np.ascontiguousarray(vn, dtype=np.float64)
        self.ivn = np.ascontiguousarray(ivn, dtype=np.float64)
        self.n = len(self.vn)
        self.tracked = p.track is not None
        self.omega = p.omega
        self.rows = bytearray(ROW.size * self.n)
        self.head = bytearray(HEAD.size)
        self._rows_c = (ctypes.c_double * (12 * self.n)).from_buffer(self.rows)
        self._head_c = (ctypes.c_double * 2).from_buffer(self.head)


class _Bound:
    """A variant bound to one parameter set: argument and result pointer arrays filled once,
    so a call is one ctypes call on integers."""

    __slots__ = ("p", "q", "_call", "_args", "_keep")

    def __init__(self, f: _Function, q: _Params, step_address: int):
        arg = (ctypes.c_void_p * f.n_arg)(
            q.vn.ctypes.data, q.ivn.ctypes.data, step_address, ctypes.addressof(q.par)
        )
        res = (ctypes.c_void_p * f.n_res)(ctypes.addressof(q._rows_c), ctypes.addressof(q._head_c))
        self.p, self.q, self._call = q.p, q, f.call
        self._keep = (arg, res, f)
        self._args = (ctypes.addressof(arg), ctypes.addressof(res), *f.work, 0)

    def __call__(self) -> None:
        if self._call(*self._args):
            raise RuntimeError("the generated sweep failed")


class CSweep:
    """The kernel: :meth:`evaluate` (every sample's values and Algorithm 1's argmin) and
    :meth:`sweep` (the rows of the numpy sweep)."""

    def __init__(self):
        self._step = bytearray(PACK.size)
        self._step_c = (ctypes.c_double * len(STEP)).from_buffer(self._step)
        self._step_address = ctypes.addressof(self._step_c)
        self._params: dict = {}  # id(p) -> _Params (by identity: equal sets compare slowly)
        self._bound: dict = {}  # (id(p), turning, cross) -> _Bound
        self._functions: dict = {}  # (Variant, n) -> _Function

    def prepare(self, p, vn, ivn, penalty) -> None:
        """Build the variants a parameter set's steps use (straight and turning, with and
        without the leg-crossing relaxation) before the first decision needs them."""
        for turning, cross in ((False, False), (True, False), (True, True)):
            self._bind(p, vn, ivn, penalty, turning, cross)

    def _bind(self, p, vn, ivn, penalty, turning: bool, cross: bool) -> _Bound:
        q = self._params.get(id(p))
        if q is None or q.p is not p:
            if len(self._params) >= 64:  # parameter sets of finished runs
                self._params.clear()
                self._bound.clear()
            q = self._params[id(p)] = _Params(p, vn, ivn, penalty)
        v = variant(p, 1.0 if turning else 0.0, cross)
        f = self._functions.get((v, q.n))
        if f is None:
            f = self._functions[(v, q.n)] = _Function(v, q.n)
        b = self._bound[(id(p), turning, cross)] = _Bound(f, q, self._step_address)
        return b

    def evaluate(self, st, stance, p, cross, vn, ivn, penalty) -> tuple:
        """One step's samples: ``(rows, argmin, n_safe)``, ``rows`` the bytes of an n x 12
        array (a sample's ``formulas`` rows side by side, ok as 1.0 / 0.0, violation 0.0
        without tracking), ``argmin`` numpy's argmin of the cost row."""
        turning = st[3] != 0.0
        b = self._bound.get((id(p), turning, cross))
        if b is None or b.p is not p:
            b = self._bind(p, vn, ivn, penalty, turning, cross)
        q = b.q
        PACK.pack_into(self._step, 0, *step_values(st, stance, q.omega))
        b()
        i, n_ok = HEAD.unpack_from(q.head)
        return bytes(q.rows), int(i), int(n_ok)

    def sweep(self, st, stance, p, cross, vn, ivn, penalty):
        """The tuple of ``decision._numpy_sweep`` (the same doubles), from C."""
        rows, _, _ = self.evaluate(st, stance, p, cross, vn, ivn, penalty)
        out = np.frombuffer(rows).reshape(-1, 12)
        cost, ok, xs, vs, e1, e2, yfn, dy1n, dy2n, ys, yds, viol = out.T.copy()
        q = self._params[id(p)]
        return (
            q.vn,
            cost,
            ok != 0.0,
            xs,
            vs,
            e1,
            e2,
            yfn,
            dy1n,
            dy2n,
            ys,
            yds,
            q.omega,
            viol if q.tracked else None,
        )


def kernel() -> CSweep | None:
    """The generated-C kernel; None without casadi or a C compiler (or with
    ``SPECC_PSP_KERNEL=numpy``, or after ``use("numpy")``)."""
    global _built
    if _wanted == "numpy":
        return None
    if _built is False:
        from runtime.strategy.errors import ArtifactError

        try:
            k = CSweep()
            k._functions[(SMALLEST, 1)] = _Function(SMALLEST, 1)  # a compiler is there
            _built = k
        except (ImportError, ArtifactError, OSError):
            _built = None
    return _built


def use(name: str) -> None:
    """Select the sweep: ``"c"`` (the default; numpy where casadi or a compiler is missing) or
    ``"numpy"`` (the benchmark's baseline and the tests' oracle, side by side in one process)."""
    global _wanted
    _wanted = name
