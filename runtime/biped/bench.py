"""CPU cost of one control tick: ``python -m runtime.biped.bench``.

Walks into single support, then times (process CPU time, repeated on the frozen state) the
pieces of the loop: MuJoCo step, the whole-body QP (update + Clarabel solve) and a full
controller tick; prints the implied real-time factor (2 physics steps per 500 Hz tick).
"""

from __future__ import annotations

import json
import time

import mujoco


def main(n: int = 300) -> dict:
    from .controller import Controller
    from .scenarios import _setup, make_plan
    from .sim import run

    r, c, feet = _setup("walk")
    pl = make_plan("walk", feet, float(c[2]), True, {"no_psp": True})
    ctl = Controller(r, pl)
    run(r, ctl, pl.t_pre + 0.2)
    qp = ctl.wbc.qps[ctl.mode]

    def cpu(f):
        t0 = time.process_time()
        for _ in range(n):
            f()
        return (time.process_time() - t0) / n * 1e3

    d2 = mujoco.MjData(r.m)
    d2.qpos[:] = r.d.qpos
    d2.qvel[:] = r.d.qvel
    out = {
        "mode": ctl.mode,
        "qp_variables": qp.n,
        "qp_constraints": qp.m_rows,
        "mj_step_ms": cpu(lambda: mujoco.mj_step(r.m, d2)),
        "qp_ms": cpu(qp.solve),
        "tick_ms": cpu(ctl._step),
    }
    out["loop_ms_per_tick"] = out["tick_ms"] + 2 * out["mj_step_ms"]
    out["real_time_factor_cpu"] = 2.0 / out["loop_ms_per_tick"]
    out = {k: (round(v, 4) if isinstance(v, float) else v) for k, v in out.items()}
    print(json.dumps(out, sort_keys=True))
    return out


if __name__ == "__main__":
    main()
