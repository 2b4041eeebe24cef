"""``Jdot qd`` of body-fixed points (the acceleration a point has when ``qdd = 0``), every
point in one call of casadi-generated C.

Every control tick the whole-body QP needs the velocity-product term of the stance soles, the
swing sole, the torso and both anchors of every closed-chain rod (16 points on the
Digit-fidelity model). ``mj_jacDot`` builds a 3 x nv matrix per point only for it to be
multiplied by ``qd``, and the Python around 16 such calls costs more than the calls. Summed
over the dof chain its columns collapse to (``c``: the tree's CoM, the origin of MuJoCo's
com-based motion vectors)

    ang = sum_i qd_i cdot_i^ang
    lin = sum_i qd_i cdot_i^lin + ang x (p - c) + w_q x (v + w x (p - c))

with ``cdot_i`` MuJoCo's ``cdof_dot`` over the dofs that move the point (``mj_jacDot``'s
chain), ``(w, v)`` the body's ``cvel`` and ``w_q = sum_i qd_i cdof_i^ang`` (equal to ``w``
after ``mj_step1``; kept apart as ``mj_jacDot`` does, so that the two agree on any state). (``mj_jacDot`` replaces the ``cdof_dot`` of a ball
joint's dofs by the body's own ``cvel x cdof``; MuJoCo stores them with the velocity before
that joint's rotation ``u``; summed with ``qd`` the two differ by ``u x u = 0``.) These closed
forms over the model's structure are a casadi graph, ``casadi.CodeGenerator`` writes the C,
:func:`runtime.strategy.cbinding.build_shared` compiles it (cached by content under
``$SPECC_CACHE`` or ``~/.cache/specc``, in ``biped/``), and ctypes calls it on MjData's own
arrays. Without casadi or a C compiler, or with ``SPECC_BIPED_KERNEL=numpy``, the same
numbers come from ``mj_jacDot`` point by point (the tests compare the two).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import tempfile
from pathlib import Path

import mujoco
import numpy as np

_INPUTS = ("cdof_dot", "qvel", "cvel", "xpos", "xmat", "subtree_com", "cdof")


def _chain(m: mujoco.MjModel, body: int) -> list[int]:
    """The dofs whose motion moves a point of ``body`` (``mj_jacDot``'s backward pass)."""
    while body and not m.body_dofnum[body]:
        body = int(m.body_parentid[body])
    if not body:
        return []
    i, out = int(m.body_dofadr[body] + m.body_dofnum[body] - 1), []
    while i >= 0:
        out.append(i)
        i = int(m.dof_parentid[i])
    return out


class PointBias:
    """``Jdot qd`` of points ``xpos[b] + xmat[b] @ offset`` fixed to bodies ``b``: ``out`` (n x
    6: linear then angular, world frame, as ``mj_jacDot``'s jacp/jacr rows times ``qd``),
    ``rows = combine @ [lin_0; lin_1; ...]`` (e.g. a closed chain's anchor differences) and
    ``pose`` (n x 12: the point and, row-major, its frame ``xmat[b] @ frame``, e.g. a sole's),
    ``vel`` (n x 6: the point's velocity ``J qd``, linear then angular) and ``rows_vel =
    combine @ [v_0; v_1; ...]`` (the combined rows' ``J qd``).
    Needs the kinematics, ``mj_comPos`` and ``mj_comVel`` of the state (after ``mj_step1``)."""

    def __init__(
        self, m: mujoco.MjModel, bodies, offsets, combine=None, frames=None, compiled=True
    ):
        self.m = m
        self.bodies = [int(b) for b in bodies]
        n = len(self.bodies)
        self.offsets = np.asarray(offsets, float).reshape(n, 3)
        self.frames = np.tile(np.eye(3), (n, 1, 1)) if frames is None else np.asarray(frames)
        self.frames = self.frames.reshape(n, 3, 3).astype(float)
        self.combine = np.zeros((0, 3 * n)) if combine is None else np.asarray(combine, float)
        self.out = np.zeros((n, 6))
        self.pose = np.zeros((n, 12))
        self.vel = np.zeros((n, 6))
        self.rows = np.zeros(len(self.combine))
        self.rows_vel = np.zeros(len(self.combine))
        self._chains = [_chain(m, b) for b in self.bodies]
        self._jac = np.zeros((6, m.nv))
        use = compiled and os.environ.get("SPECC_BIPED_KERNEL", "c") != "numpy"
        self._fn = _kernel(self) if use else None
        self._d = None

    @property
    def compiled(self) -> bool:
        return self._fn is not None

    def __call__(self, d: mujoco.MjData):
        """(out, rows) at the state of ``d`` (arrays reused by the next call)."""
        if self._fn is None:
            return self.reference(d)
        if d is not self._d:  # MjData's arrays stay where they are: bind them once
            self._d = d
            for k, name in enumerate(_INPUTS):
                self._fn.arg[k] = getattr(d, name).ctypes.data
        self._fn()
        return self.out, self.rows

    def reference(self, d: mujoco.MjData):
        """The same numbers from ``mj_jacDot``, point by point."""
        m, J = self.m, self._jac
        for k, (b, o) in enumerate(zip(self.bodies, self.offsets, strict=True)):
            Rb = d.xmat[b].reshape(3, 3)
            p = d.xpos[b] + Rb @ o
            mujoco.mj_jac(m, d, J[:3], J[3:], p, b)
            self.vel[k] = J @ d.qvel
            mujoco.mj_jacDot(m, d, J[:3], J[3:], p, b)
            self.out[k] = J @ d.qvel
            self.pose[k, :3] = p
            self.pose[k, 3:] = (Rb @ self.frames[k]).reshape(-1)
        if len(self.rows):
            self.rows[:] = self.combine @ self.out[:, :3].reshape(-1)
            self.rows_vel[:] = self.combine @ self.vel[:, :3].reshape(-1)
        return self.out, self.rows

    # ------------------------------------------------------------------ generated code
    def structure(self) -> bytes:
        """What the generated code depends on (its cache key)."""
        m = self.m
        parts = [
            repr(self._extent()),
            repr(self.bodies),
            repr(self.offsets.tolist()),
            repr(self.frames.tolist()),
            repr(self._chains),
            repr([int(m.body_rootid[b]) for b in self.bodies]),
            repr(self.combine.tolist()),
        ]
        return "\n".join(parts).encode()

    def _extent(self) -> tuple[int, int]:
        """(dofs, bodies) the kernel reads: up to the last one the points use, so that bodies
        and dofs a scene adds after the robot's (mocap obstacles, props) need no new kernel."""
        m = self.m
        dofs = [i for c in self._chains for i in c]
        bodies = self.bodies + [int(m.body_rootid[b]) for b in self.bodies]
        return max(dofs, default=0) + 1, max(bodies, default=0) + 1

    def expressions(self, name: str = "bias"):
        """The casadi function: inputs MjData's arrays (flat), outputs ``out`` and ``rows``."""
        import casadi as ca

        m = self.m
        nv, nb = self._extent()
        sizes = (6 * nv, nv, 6 * nb, 3 * nb, 9 * nb, 3 * nb, 6 * nv)
        cdd, qd, cvel, xpos, xmat, com, cdof = (
            ca.SX.sym(n, s) for n, s in zip(_INPUTS, sizes, strict=True)
        )

        def cross(a, b):
            return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

        out, lins, pose, vel, lvel = [], [], [], [], []
        for b, o, F, chain in zip(
            self.bodies, self.offsets, self.frames, self._chains, strict=True
        ):
            ba = [sum((qd[i] * cdd[6 * i + j] for i in chain), ca.SX(0)) for j in range(3)]
            bl = [sum((qd[i] * cdd[6 * i + 3 + j] for i in chain), ca.SX(0)) for j in range(3)]
            root = int(m.body_rootid[b])
            p = [
                xpos[3 * b + j] + sum(xmat[9 * b + 3 * j + c] * float(o[c]) for c in range(3))
                for j in range(3)
            ]
            r = [p[j] - com[3 * root + j] for j in range(3)]
            # as mj_jacDot: the point's velocity from the body's cvel, crossed with J_rot qd
            w, v = [cvel[6 * b + j] for j in range(3)], [cvel[6 * b + 3 + j] for j in range(3)]
            wr = cross(w, r)
            pv = [v[j] + wr[j] for j in range(3)]
            wq = [sum((qd[i] * cdof[6 * i + j] for i in chain), ca.SX(0)) for j in range(3)]
            vq = [sum((qd[i] * cdof[6 * i + 3 + j] for i in chain), ca.SX(0)) for j in range(3)]
            c1, c2, c3 = cross(ba, r), cross(wq, pv), cross(wq, r)
            lin = [bl[j] + c1[j] + c2[j] for j in range(3)]
            vp = [vq[j] + c3[j] for j in range(3)]  # J qd, as mj_jac's rows times qd
            vel += vp + wq
            lvel += vp
            lins += lin
            out += lin + ba
            R = [[xmat[9 * b + 3 * i + c] for c in range(3)] for i in range(3)]
            pose += p + [
                sum(R[i][c] * float(F[c, j]) for c in range(3)) for i in range(3) for j in range(3)
            ]

        def combined(x):
            return [
                sum((float(c) * x[i] for i, c in enumerate(row) if c != 0.0), ca.SX(0))
                for row in self.combine
            ]

        rows, rows_vel = combined(lins), combined(lvel)
        spare = ca.SX(1, 1)
        return ca.Function(
            name,
            [cdd, qd, cvel, xpos, xmat, com, cdof],
            [
                ca.vertcat(*out),
                ca.vertcat(*rows) if rows else spare,
                ca.vertcat(*pose),
                ca.vertcat(*vel),
                ca.vertcat(*rows_vel) if rows else spare,
            ],
        )


class _Compiled:
    """A built kernel: a ctypes call with fixed argument, result and work arrays."""

    def __init__(self, so: Path, name: str, pb: PointBias):
        lib = self._lib = ctypes.CDLL(str(so))
        sizes = [ctypes.c_longlong() for _ in range(4)]
        getattr(lib, f"{name}_work")(*[ctypes.byref(s) for s in sizes])
        n_arg, n_res, n_iw, n_w = (max(int(s.value), 1) for s in sizes)
        self.arg = (ctypes.c_void_p * n_arg)()
        self.res = (ctypes.c_void_p * n_res)()
        self._iw = (ctypes.c_longlong * n_iw)()
        self._w = (ctypes.c_double * n_w)()
        self._spare = np.zeros(1)  # the rows outputs when there are none
        self.res[0] = pb.out.ctypes.data
        self.res[1] = (pb.rows if len(pb.rows) else self._spare).ctypes.data
        self.res[2] = pb.pose.ctypes.data
        self.res[3] = pb.vel.ctypes.data
        self.res[4] = (pb.rows_vel if len(pb.rows) else self._spare).ctypes.data
        f = getattr(lib, name)
        f.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_int]
        f.restype = ctypes.c_int
        self._call = f
        self._args = (self.arg, self.res, self._iw, self._w, 0)

    def __call__(self) -> None:
        if self._call(*self._args):
            raise RuntimeError("the generated point-bias kernel failed")


def _kernel(pb: PointBias) -> _Compiled | None:
    """The built kernel of ``pb``'s structure (generated and compiled once per machine and
    structure), or None without casadi or a working C compiler."""
    try:
        from runtime.strategy.cbinding import build_shared, default_build_dir
        from runtime.strategy.errors import ArtifactError
    except ImportError:
        return None
    key = hashlib.sha256(Path(__file__).read_bytes() + b"\0" + pb.structure()).hexdigest()[:16]
    name = f"specc_biped_bias_{key}"
    folder = default_build_dir() / "biped"
    so = folder / f"lib{name}.so"
    if not so.exists():
        try:
            import casadi as ca
        except ImportError:
            return None
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory() as tmp:
            cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_int": "long long int"})
            cg.add(pb.expressions(name))
            cg.generate(tmp + os.sep)
            try:
                built = build_shared(Path(tmp) / f"{name}.c", build_dir=tmp)
            except (ArtifactError, OSError):
                return None
            fd, part = tempfile.mkstemp(dir=folder, prefix=f".{so.name}.", suffix=".tmp")
            os.close(fd)
            shutil.copyfile(built, part)
            os.replace(part, so)
    return _Compiled(so, name, pb)
