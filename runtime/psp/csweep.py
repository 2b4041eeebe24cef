"""Algorithm 1's sweep as generated C: the closed forms of :mod:`runtime.psp.sweep` as a casadi
graph, written out by casadi's code generator and built like the generated strategies.

The numpy sweep spends its time in some forty array operations on 51 samples, each a Python
call, and a keyframe decision runs several sweeps (its own and the lookahead's). Here the same
``formulas`` are evaluated once on casadi symbols (one sample, mapped serially over the
samples), ``casadi.CodeGenerator`` writes the C, :func:`runtime.strategy.cbinding.build_shared`
compiles it (cached by content under ``$SPECC_CACHE`` or ``~/.cache/specc``), and ctypes calls
it with preallocated buffers. Every variant (which cost terms and safety conditions apply) is its
own function, built on first use; the same expressions in the same order give the numpy sweep's
doubles (the tests compare every row). Variants with the ``c3`` term (a logarithm, whose last bit
numpy and the C library may round differently) stay with numpy. Without casadi or a compiler,
or with ``SPECC_PSP_KERNEL=numpy``, :func:`kernel` is None and the numpy sweep runs.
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


def generate(v: Variant, n: int, name: str) -> tuple[str, str]:
    """The C source and header of one variant over ``n`` samples: ``name(arg, res, iw, w,
    mem)`` with inputs (samples 1 x n, their reciprocals 1 x n, ``STEP``, ``PAR``), output
    12 x n (column-major: a sample's 12 values are adjacent)."""
    import casadi as ca

    M = _casadi_namespace()
    x, ix = ca.SX.sym("v"), ca.SX.sym("iv")
    step, par = ca.SX.sym("step", len(STEP)), ca.SX.sym("par", len(PAR))
    rows = formulas(M, x, ix, ca.vertsplit(step), ca.vertsplit(par), v)
    rows = [r if r is not None else ca.SX(0) for r in rows]
    one = ca.Function(f"{name}_one", [x, ix, step, par], [ca.vertcat(*rows)])
    many = one.map(name, "serial", n, [2, 3], [])
    cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_int": "long long int"})
    cg.add(many)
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
    """One built variant: a ctypes call with fixed argument and work arrays."""

    def __init__(self, v: Variant, n: int):
        name = "specc_psp_sweep_" + "".join("1" if f else "0" for f in v) + f"_{n}"
        lib = self._lib = ctypes.CDLL(str(_library(v, n, name)))
        sizes = [ctypes.c_longlong() for _ in range(4)]
        getattr(lib, f"{name}_work")(*[ctypes.byref(s) for s in sizes])
        n_arg, n_res, n_iw, n_w = (max(int(s.value), 1) for s in sizes)
        self.arg = (ctypes.c_void_p * n_arg)()
        self.res = (ctypes.c_void_p * n_res)()
        self._iw = (ctypes.c_longlong * n_iw)()
        self._w = (ctypes.c_double * n_w)()
        f = getattr(lib, name)
        f.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_int]
        f.restype = ctypes.c_int
        self._call = f
        self._args = (self.arg, self.res, self._iw, self._w, 0)

    def __call__(self) -> None:
        if self._call(*self._args):
            raise RuntimeError("the generated sweep failed")


class _Params:
    """One ``DecisionParams`` as the kernel sees it: the par buffer, the samples."""

    def __init__(self, p, vn, ivn, penalty):
        par = par_values(p, penalty)
        self.par = (ctypes.c_double * len(par))(*par)
        self.par_address = ctypes.addressof(self.par)
        self.vn = np.ascontiguousarray(vn, dtype=np.float64)
        self.vn_address = self.vn.ctypes.data
        self.ivn = np.ascontiguousarray(ivn, dtype=np.float64)
        self.ivn_address = self.ivn.ctypes.data
        self.values = self.vn.tolist()
        self.n = len(self.values)
        self.tracked = p.track is not None
        self.omega = p.omega
        self.w_inv = 1.0 / p.omega
        self.out = np.empty((self.n, 12))  # best()'s: read before the next call
        self.out_address = self.out.ctypes.data
        self.functions: dict = {}  # (turning, cross) -> _Function


class CSweep:
    """The kernel: :meth:`sweep` (every sample: the rows of the numpy sweep) and :meth:`best`
    (Algorithm 1's argmin only, read straight from the output)."""

    def __init__(self):
        self._step = bytearray(PACK.size)
        self._step_c = (ctypes.c_double * len(STEP)).from_buffer(self._step)
        self._step_address = ctypes.addressof(self._step_c)
        self._params: dict = {}
        self._functions: dict = {}

    def prepare(self, p, vn, ivn, penalty) -> None:
        """Build the variants a parameter set's steps use (straight and turning, with and
        without the leg-crossing relaxation) before the first decision needs them."""
        for yd0, cross in ((0.0, False), (1.0, False), (1.0, True)):
            self._function(p, vn, ivn, penalty, yd0, cross)

    def _function(self, p, vn, ivn, penalty, yd0, cross):
        q = self._params.get(p)
        if q is None:
            q = self._params[p] = _Params(p, vn, ivn, penalty)
        f = q.functions.get((yd0 != 0.0, cross))
        if f is None:
            v = variant(p, yd0, cross)
            f = self._functions.get((v, q.n))
            if f is None:
                f = self._functions[(v, q.n)] = _Function(v, q.n)
            q.functions[(yd0 != 0.0, cross)] = f
        return q, f

    def _run(self, st, stance, p, cross, vn, ivn, penalty, out=None):
        """Evaluate one step's samples into ``out`` (default: the parameter set's buffer)."""
        q, f = self._function(p, vn, ivn, penalty, st[3], cross)
        PACK.pack_into(self._step, 0, *step_values(st, stance, q.omega))
        a = f.arg
        a[0], a[1], a[2], a[3] = q.vn_address, q.ivn_address, self._step_address, q.par_address
        f.res[0] = q.out_address if out is None else out.ctypes.data
        f()
        return q

    def sweep(self, st, stance, p, cross, vn, ivn, penalty):
        """The tuple of ``decision._numpy_sweep`` (the same doubles), from C."""
        out = np.empty((len(vn), 12))
        q = self._run(st, stance, p, cross, vn, ivn, penalty, out)
        cost, ok, xs, vs, e1, e2, yfn, dy1n, dy2n, ys, yds, viol = out.T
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

    def best(self, st, stance, p, cross, vn, ivn, penalty):
        """(index, the sample's 12 values, number of safe samples, its _Params) of the argmin
        (numpy.argmin's choice on the cost row), or None if that sample is unsafe."""
        q = self._run(st, stance, p, cross, vn, ivn, penalty)
        rows = q.out.T
        i = int(rows[0].argmin())
        r = q.out[i].tolist()
        if not r[1]:
            return None
        return i, r, int(np.count_nonzero(rows[1])), q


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
