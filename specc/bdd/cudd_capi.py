"""CUDD's C API behind ``dd.cudd``, through ctypes: what ``dd.cudd`` does not expose.

``dd.cudd`` links CUDD into its extension module and exports its C functions, but not the
``DdManager *`` of a ``BDD``. The counters the solver polls after every fixpoint step
(reorderings, keys minus dead nodes) and the choice of reordering heuristic need it.
"""

from __future__ import annotations

import ctypes

# CUDD's Cudd_ReorderingType values (cudd.h)
REORDER_METHODS = {
    "group-sift": 14,
    "sift": 4,
    "sift-converge": 5,
    "symmetric-sift": 6,
    "lazy-sift": 20,
}
_LIB: dict = {}


def library():
    """CUDD's C functions from the ``dd.cudd`` extension module, loaded once."""
    if "lib" not in _LIB:
        import dd.cudd

        lib = ctypes.CDLL(dd.cudd.__file__)
        lib.Cudd_ReadSize.restype = ctypes.c_int
        lib.Cudd_ReadSize.argtypes = [ctypes.c_void_p]
        lib.Cudd_AutodynEnable.restype = None
        lib.Cudd_AutodynEnable.argtypes = [ctypes.c_void_p, ctypes.c_int]
        lib.Cudd_SetNextReordering.restype = None
        lib.Cudd_SetNextReordering.argtypes = [ctypes.c_void_p, ctypes.c_uint]
        lib.Cudd_ReadReorderings.restype = ctypes.c_uint
        lib.Cudd_ReadReorderings.argtypes = [ctypes.c_void_p]
        lib.Cudd_bddExistAbstract.restype = ctypes.c_void_p
        lib.Cudd_bddExistAbstract.argtypes = [ctypes.c_void_p] * 3
        lib.Cudd_Ref.restype = None
        lib.Cudd_Ref.argtypes = [ctypes.c_void_p]
        lib.Cudd_RecursiveDeref.restype = None
        lib.Cudd_RecursiveDeref.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        for f in ("Cudd_ReadKeys", "Cudd_ReadDead"):
            getattr(lib, f).restype = ctypes.c_uint
            getattr(lib, f).argtypes = [ctypes.c_void_p]
        _LIB["lib"] = lib
    return _LIB["lib"]


def manager_pointer(bdd) -> int | None:
    """The ``DdManager *`` of a ``dd.cudd.BDD``, or None when its layout is not the expected one.

    It is the first field of the ``BDD`` object after the vtable pointer, followed by the
    ``vars`` attribute. That layout is checked (the next field must be ``bdd.vars`` itself, and
    CUDD must report as many variables as ``bdd.vars`` holds) before the pointer is returned."""
    try:
        lib = library()
        word = ctypes.sizeof(ctypes.c_void_p)
        base = id(bdd) + 2 * word + word  # PyObject_HEAD, vtable pointer
        ptr = ctypes.c_void_p.from_address(base).value
        if not ptr or ctypes.c_void_p.from_address(base + word).value != id(bdd.vars):
            return None
        if lib.Cudd_ReadSize(ptr) != len(bdd.vars):
            return None
        return ptr
    except (OSError, AttributeError, ValueError, ImportError):
        return None


def live_nodes(ptr: int) -> int:
    """Keys minus dead nodes: no side effects (``len(bdd)`` first empties the death row)."""
    lib = library()
    return int(lib.Cudd_ReadKeys(ptr)) - int(lib.Cudd_ReadDead(ptr))


def depends_on(ptr: int, nodes: list[int], cube: int) -> list[bool]:
    """Per node (``DdNode *``, referenced by the caller): whether abstracting ``cube``'s
    variables changes it. Each result is referenced while compared, then released, as CUDD's
    protocol asks of every result."""
    lib = library()
    exist, ref, deref = lib.Cudd_bddExistAbstract, lib.Cudd_Ref, lib.Cudd_RecursiveDeref
    out = []
    for u in nodes:
        r = exist(ptr, u, cube)
        if r is None:  # pragma: no cover - CUDD out of memory
            raise MemoryError("Cudd_bddExistAbstract failed")
        ref(r)
        out.append(r != u)
        deref(ptr, r)
    return out


def reorderings(ptr: int) -> int:
    return int(library().Cudd_ReadReorderings(ptr))


def set_next_reordering(ptr: int, nodes: int) -> None:
    """CUDD reorders next when the manager holds ``nodes`` nodes (its default starts at 4004)."""
    library().Cudd_SetNextReordering(ptr, nodes)


def set_reorder_method(ptr: int, method: str) -> None:
    library().Cudd_AutodynEnable(ptr, REORDER_METHODS[method])
