"""Table I reproduction: success rate of perturbed one-walking-step (OWS) transitions.

    python -m runtime.psp.table1 [--runs 1000] [--seed 0] [--json]

For each step length ``d in {0.312, 0.416, 0.52}`` m and each next-apex velocity margin
``[0.2, 0.45]``, ``[0.45, 0.7]`` m/s, the controllable regions are synthesised
(:mod:`runtime.psp.regions`, Sec. VII parameters) and ``runs`` perturbed transitions are
simulated with the synthesised controller (omega per cell, sampled every ``tau``, target/switch
events checked every ``tau / substeps``), the exact pendulum flow between samples, a bounded
disturbance inside the synthesis bounds at every sub-sample, and one instantaneous state jump at
a uniformly random instant of the nominal step, uniform in the execution bounds. When a jump
leaves ``C_FHWS``, the eq. (7) capture-point relocation of the next foot is the fallback.

Choices (the paper does not state them; printed with the table):
* ``Xi_c = [-0.01, 0.01] m x margin`` (the previous step's target, Corollary IV.6), sampled
  uniformly inside its cells that lie in ``C_FHWS`` (coverage reported);
* execution jump bounds ``+-0.02 m``, ``+-0.05 m/s``: the paper prints ``[-2, 2] m`` and
  ``[-5, 5] m/s``, larger than the whole state space of a step; we read them as cm and cm/s;
* the nominal next apex velocity (for eq. 7 and the jump instant) is the middle of the margin.

Outcomes: ``controller`` (reached ``T_OWS`` inside the regions), ``recovered`` (left ``C_FHWS``,
eq. 7 placed the foot so that the apex velocity stays in the margin), ``failed``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np

from runtime.psp.recovery import recover
from runtime.psp.regions import RegionParams, StepRegions, synthesize_step
from specc.rom import plan_sagittal

D_VALUES = (0.312, 0.416, 0.52)
MARGINS = ((0.2, 0.45), (0.45, 0.7))
PAPER = {
    ((0.2, 0.45), 0.312): 90.2,
    ((0.2, 0.45), 0.416): 91.6,
    ((0.2, 0.45), 0.52): 92.5,
    ((0.45, 0.7), 0.312): 91.8,
    ((0.45, 0.7), 0.416): 92.2,
    ((0.45, 0.7), 0.52): 93.6,
}


def _propagate(x, v, xf, w, t, xt, vt):
    """Exact flow of ``xdot = v + vt, vdot = w^2 (x + xt - xf)`` over ``t`` (constant
    disturbance ``(xt, vt)``)."""
    c, s = math.cosh(w * t), math.sinh(w * t)
    u = x - xf + xt
    un = c * u + s / w * (v + vt)
    vn = w * s * u + c * v + (c - 1.0) * vt
    return un - xt + xf, vn


def simulate(reg: StepRegions, x0, v0, t_jump, jump, rng, noise=True, t_max=3.0):
    """One perturbed transition. Returns ``(outcome, info)``."""
    p: RegionParams = reg.params
    d = reg.d
    v_lo, v_hi = reg.v_target
    v_nom = 0.5 * (v_lo + v_hi)
    w0 = p.omega0
    nominal = plan_sagittal(d, v0, v_nom, w0)
    x_sw = float(nominal["x_switch"])
    dt = p.tau / p.substeps
    x, v, t = x0, v0, 0.0
    phase, xf = 1, 0.0
    jumped = False
    half = reg.fhws
    w = half.omega_at(x, v)
    if w is None:
        return "failed", {"why": "start outside C_FHWS"}
    k = 0
    while t < t_max:
        if k % p.substeps == 0:  # control sample
            w = half.omega_at(x, v)
            if w is None:
                if half.in_target(x, v):
                    pass  # handled below by the event check
                elif phase == 1:
                    r = recover(x, v, x_sw, d, v_nom, w0)
                    if r.feasible and v_lo <= r.v_apex_n <= v_hi:
                        return "recovered", {"shift": r.shift}
                    return "failed", {"why": "left C_FHWS, eq. (7) infeasible"}
                else:
                    return "failed", {"why": "left C_SHWS"}
        tn = t + dt
        xt, vt = (
            (rng.uniform(-p.dist_x, p.dist_x), rng.uniform(-p.dist_v, p.dist_v))
            if noise
            else (0.0, 0.0)
        )
        if not jumped and t <= t_jump < tn:
            x, v = _propagate(x, v, xf, w, t_jump - t, xt, vt)
            x, v = x + jump[0], v + jump[1]
            x, v = _propagate(x, v, xf, w, tn - t_jump, xt, vt)
            jumped = True
        else:
            x, v = _propagate(x, v, xf, w, dt, xt, vt)
        t, k = tn, k + 1
        if phase == 1 and half.in_target(x, v):  # event: foot switch inside T_switch
            phase, xf, half = 2, d, reg.shws
            k = 0
        elif phase == 2 and half.in_target(x, v):
            return "controller", {"t": t}
    return "failed", {"why": "timeout"}


def run_table(
    runs=1000,
    seed=0,
    jump_x=0.02,
    jump_v=0.05,
    p: RegionParams | None = None,
    noise=True,
    d_values=D_VALUES,
    margins=MARGINS,
    jump_phase="step",
):
    p = p if p is not None else RegionParams()
    rows = []
    for margin in margins:
        for d in d_values:
            reg = synthesize_step(d, margin, p)
            rng = np.random.default_rng([seed, int(round(d * 1000)), int(round(margin[0] * 100))])
            xi = reg.fhws.grid.box_mask(-0.01, 0.01, margin[0], margin[1])
            ok_cells = np.argwhere(xi & reg.fhws.region & ~reg.fhws.target)
            coverage = reg.coverage((-0.01, 0.01), margin)
            counts = {"controller": 0, "recovered": 0, "failed": 0}
            g = reg.fhws.grid
            for _ in range(runs):
                i, j = ok_cells[rng.integers(len(ok_cells))]
                x0 = g.x_lo + (i + rng.random()) * g.hx
                v0 = g.v_lo + (j + rng.random()) * g.hv
                nom = plan_sagittal(d, v0, 0.5 * sum(margin), p.omega0)
                t_end = float(nom["t_fhws"] + (nom["t_shws"] if jump_phase == "step" else 0.0))
                t_jump = rng.uniform(0.0, t_end)
                jump = (rng.uniform(-jump_x, jump_x), rng.uniform(-jump_v, jump_v))
                out, _ = simulate(reg, x0, v0, t_jump, jump, rng, noise)
                counts[out] += 1
            rows.append(
                {
                    "d": d,
                    "margin": list(margin),
                    "runs": runs,
                    "controller_pct": round(100.0 * counts["controller"] / runs, 1),
                    "with_recovery_pct": round(
                        100.0 * (counts["controller"] + counts["recovered"]) / runs, 1
                    ),
                    "paper_pct": PAPER.get((tuple(margin), d)),
                    "xi_c_coverage_pct": round(100.0 * coverage, 1),
                    "synthesis_s": round(reg.seconds, 3),
                    "composable": reg.composable,
                    **counts,
                }
            )
    return rows


def format_table(rows) -> str:
    lines = [
        "TABLE I (reproduction): success rate of perturbed OWS transitions",
        f"{'v_apex,n margin':<16} {'d':>6} {'controller':>10} {'+eq.(7)':>8} "
        f"{'paper':>6} {'Xi_c in C':>9} {'synth s':>8}",
    ]
    for r in rows:
        lines.append(
            f"[{r['margin'][0]:.2f}, {r['margin'][1]:.2f}] m/s {r['d']:>6.3f} "
            f"{r['controller_pct']:>9.1f}% {r['with_recovery_pct']:>7.1f}% "
            f"{r['paper_pct']:>5.1f}% {r['xi_c_coverage_pct']:>8.1f}% "
            f"{r['synthesis_s']:>8.3f}"
        )
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m runtime.psp.table1", description=__doc__.split("\n")[0]
    )
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jump-x", type=float, default=0.02, help="execution jump bound, m")
    ap.add_argument("--jump-v", type=float, default=0.05, help="execution jump bound, m/s")
    ap.add_argument("--tau", type=float, default=RegionParams.tau)
    ap.add_argument("--no-noise", action="store_true", help="no disturbance besides the jump")
    ap.add_argument(
        "--jump-phase",
        choices=("step", "fhws"),
        default="step",
        help="jump instant uniform over the whole nominal step or its first half",
    )
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if a.runs <= 0 or a.tau <= 0:
        print("runs and tau must be positive", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    rows = run_table(
        a.runs,
        a.seed,
        a.jump_x,
        a.jump_v,
        RegionParams(tau=a.tau),
        noise=not a.no_noise,
        jump_phase=a.jump_phase,
    )
    if a.json:  # deterministic: no timings
        rows = [{k: v for k, v in r.items() if k != "synthesis_s"} for r in rows]
        print(
            json.dumps(
                {
                    "rows": rows,
                    "jump_bounds": [a.jump_x, a.jump_v],
                    "seed": a.seed,
                    "tau": a.tau,
                    "jump_phase": a.jump_phase,
                },
                sort_keys=True,
                indent=2,
            )
        )
    else:
        print(format_table(rows))
        print(
            f"jump bounds +-{a.jump_x} m, +-{a.jump_v} m/s; synthesis disturbance "
            f"+-{RegionParams.dist_x} m, +-{RegionParams.dist_v} m/s; tau {a.tau} s; "
            f"jump instant over the {'whole step' if a.jump_phase == 'step' else 'FHWS'}; "
            f"seed {a.seed}; total {time.perf_counter() - t0:.1f} s",
            file=sys.stderr,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
