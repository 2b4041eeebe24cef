"""CPU cost of one control tick on both models: ``python -m runtime.biped.bench``.

Each variant walks the same 8-step plan for ``--seconds`` of simulated time (2 physics steps
at 1 kHz per 500 Hz control tick) and records the process CPU time of every controller tick
and of every whole loop tick (physics + control); the variants' walkers live in one process
and are stepped tick by tick in turn, ``--repeat`` times, so that machine load affects them
alike. Printed per model and variant: QP size, median and
95th-percentile tick (ms), median QP (ms), the share of ticks that needed Clarabel, and the
CPU real-time factor (simulated time / CPU time of the whole loop).

Levers (each adds to the one before; the last is the production controller):
  full       qdd, tau, corner-pyramid coefficients and chain forces as variables
  reduced    closed chains eliminated (reduced coordinates), contacts/torques still variables
  tau-only   joint accelerations and contact wrenches eliminated: a QP over the torques
             (reduced coordinates, dense Cholesky of G'MG: ``wbc_reduced.py``)
  no-refine  Clarabel without iterative refinement
  shortcut   the unconstrained optimum is used when it satisfies every row (exact)
  active-set a few working-set steps from it, used when they certify the KKT conditions (exact)
  sparse-M   the same QP assembled through MuJoCo's sparse factor of M (``wbc.py``): every
             constraint force eliminated in one Schur complement, no reduced coordinates
  gram       the same QP from MuJoCo's half solve: every product a block of one Gram matrix
             of [K; B'; -h'; task rows]
  rebuild    (shown apart) the production QP but a new Clarabel solver every tick

The controller around the QP (references, tasks) is this version's in every variant, and so
are the per-point kinematics (``Jdot qd``, poses, velocities of the soles, the torso and the
chain anchors) from one generated kernel (``bias.py``; ``SPECC_BIPED_KERNEL=numpy``: from
``mj_jacDot`` point by point).
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from . import plan as P
from .robot import FIDELITY_MODEL, SIMPLE_MODEL
from .walker import Walker
from .wbc import WBC
from .wbc_full import FullWBC
from .wbc_reduced import ReducedWBC

LEVERS = {
    "full": lambda r: FullWBC(r, iterative_refinement_enable=True),
    "reduced": lambda r: FullWBC(r, reduced=True, iterative_refinement_enable=True),
    "tau-only": lambda r: ReducedWBC(r, fast=False, iterative_refinement_enable=True),
    "no-refine": lambda r: ReducedWBC(r, fast=False),
    "shortcut": lambda r: ReducedWBC(r, max_steps=0),
    "active-set": lambda r: ReducedWBC(r),
    "sparse-M": lambda r: WBC(r, gram=False),
    "gram": lambda r: WBC(r),
    "rebuild": lambda r: WBC(r, rebuild=True),
}
MODELS = {"simple": SIMPLE_MODEL, "fidelity": FIDELITY_MODEL}


class _Timed:
    """One lever's walker with its per-tick CPU times (controller, QP call, whole loop)."""

    def __init__(self, model, lever):
        self.w = w = Walker(model)
        w.ctl.wbc = LEVERS[lever](w.robot)
        for st in P.straight(8, 0.3, w.robot.params.step_width, 0.4).steps:
            w.append(st)
        self.ctl, self.loop, self.qp = [], [], []
        step, solve = w.ctl.step, w.ctl.wbc.solve

        def timed_solve(*a):
            t = time.process_time()
            out = solve(*a)
            self.qp.append(time.process_time() - t)
            return out

        def timed_step(t):
            c = time.process_time()
            step(t)
            self.ctl.append(time.process_time() - c)

        w.ctl.step = timed_step
        w.ctl.wbc.solve = timed_solve
        self.sim0 = w.data.time

    def tick(self):
        c = time.process_time()
        self.w.tick()
        self.loop.append(time.process_time() - c)

    def result(self):
        w = self.w
        wb = w.ctl.wbc
        calls = sum(q.calls for q in wb.qps.values()) if hasattr(wb, "qps") else len(self.qp)
        return {
            "ctl": self.ctl,
            "loop": self.loop,
            "qp": self.qp,
            "clarabel_share": calls / max(len(self.qp), 1),
            "sim": w.data.time - self.sim0,
            "fell": w.fallen,
            "size": _size(wb, w),
        }


def _run_together(model, levers, seconds):
    """Every lever's walker in one process, stepped tick by tick in turn (the first one moving
    round each tick), so that machine load falls on all of them alike."""
    runs = [_Timed(model, lv) for lv in levers]
    k = 0
    while any(r.w.data.time - r.sim0 < seconds and not r.w.fallen for r in runs):
        for r in runs[k:] + runs[:k]:
            if r.w.data.time - r.sim0 < seconds and not r.w.fallen:
                r.tick()
        k = (k + 1) % len(runs)
    return {lv: r.result() for lv, r in zip(levers, runs, strict=True)}


def _size(wb, w):
    if isinstance(wb, FullWBC):
        return f"{wb.last['n_var']} var / {wb.last['n_con']} rows"
    qp = wb.qps["left"]
    return f"{len(qp.q)} var / {qp.nrow} rows"


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(
        prog="python -m runtime.biped.bench", description=__doc__.split("\n")[0]
    )
    ap.add_argument("--seconds", type=float, default=2.5)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--levers", default=",".join(LEVERS))
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    a = ap.parse_args(argv)
    levers = a.levers.split(",")
    models = a.models.split(",")
    acc = {(m, lv): [] for m in models for lv in levers}
    for _ in range(a.repeat):
        for m in models:
            for lv, res in _run_together(MODELS[m], levers, a.seconds).items():
                acc[(m, lv)].append(res)
    out = {}
    for (m, lv), runs in acc.items():
        ctl = np.concatenate([r["ctl"] for r in runs]) * 1e3
        loop = np.concatenate([r["loop"] for r in runs])
        qp = np.concatenate([r["qp"] for r in runs]) * 1e3
        sim = sum(r["sim"] for r in runs)
        out[f"{m}/{lv}"] = {
            "qp_size": runs[0]["size"],
            "tick_ms_median": round(float(np.median(ctl)), 3),
            "tick_ms_p95": round(float(np.percentile(ctl, 95)), 3),
            "qp_ms_median": round(float(np.median(qp)), 3),
            "clarabel_share": round(float(np.mean([r["clarabel_share"] for r in runs])), 3),
            "real_time_factor_cpu": round(sim / float(np.sum(loop)), 3),
            "fell": any(r["fell"] for r in runs),
        }
    if a.json:
        print(json.dumps(out, indent=1, sort_keys=True))
    else:
        cols = (
            "qp_size",
            "tick_ms_median",
            "tick_ms_p95",
            "qp_ms_median",
            "clarabel_share",
            "real_time_factor_cpu",
            "fell",
        )
        print("model/lever".ljust(20) + "".join(c.rjust(22) for c in cols))
        for k, v in out.items():
            print(k.ljust(20) + "".join(str(v[c]).rjust(22) for c in cols))
    return out


if __name__ == "__main__":
    main()
