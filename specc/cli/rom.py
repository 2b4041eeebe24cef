"""``specc rom``: design tools for the reduced-order locomotion model (specc.rom).

    specc rom limits (--omega W | --h-apex H) --dy2 D --v-min A --v-max B [--json]
    specc rom step --d D --v-c VC --v-n VN [--dtheta DEG] [--dz DZ] [--h-apex H] [--dy2 DY2]
                   [--stance left|right] [--v-max V] [--json]
    specc rom explain FILE

Exit status: 0 success (``step``: also when the step is not viable, which is reported), 2 bad
input or a missing stage.
"""

from __future__ import annotations

import json
import math
import sys

from specc.domain.model import Locomotion

ROBOT = Locomotion()  # the robot block's defaults (Table III) are the options' defaults
HELP = "reduced-order locomotion model: heading limits, one-step plans, spec explanations"


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="rom_cmd", metavar="SUBCOMMAND")
    lim = sub.add_parser("limits", help="maximal heading change (Theorem IV.2) and its bound")
    g = lim.add_mutually_exclusive_group(required=True)
    g.add_argument("--omega", type=float, help="asymptote slope omega (rad/s)")
    g.add_argument("--h-apex", type=float, help="apex CoM height (m); omega = sqrt(g/h)")
    lim.add_argument(
        "--dy2", type=float, default=ROBOT.dy2_d, help="lateral CoM-to-foot distance (m)"
    )
    lim.add_argument(
        "--v-min", type=float, default=ROBOT.v_apex_min, help="minimal apex velocity (m/s)"
    )
    lim.add_argument(
        "--v-max", type=float, default=ROBOT.v_apex_max, help="maximal apex velocity (m/s)"
    )
    lim.add_argument("--g", type=float, default=ROBOT.g)
    lim.add_argument(
        "--turn",
        type=float,
        action="append",
        default=None,
        metavar="DEG",
        help="heading change to check; prints steps per 90-degree turn (repeatable)",
    )
    lim.add_argument("--json", action="store_true")

    st = sub.add_parser("step", help="closed-form plan of one walking step")
    st.add_argument("--d", type=float, required=True, help="step length (m)")
    st.add_argument("--v-c", type=float, required=True, help="current apex velocity (m/s)")
    st.add_argument("--v-n", type=float, required=True, help="next apex velocity (m/s)")
    st.add_argument("--dtheta", type=float, default=0.0, help="heading change (deg, + = left)")
    st.add_argument("--dz", type=float, default=0.0, help="foot height change (m)")
    st.add_argument("--h-apex", type=float, default=ROBOT.h_apex, help="apex height (m)")
    st.add_argument("--h-apex-n", type=float, default=None, help="next apex height (m)")
    st.add_argument(
        "--dy2", type=float, default=ROBOT.dy2_d, help="lateral CoM-to-foot distance (m)"
    )
    st.add_argument("--stance", choices=("left", "right"), default="left")
    st.add_argument(
        "--v-max", type=float, default=ROBOT.v_max, help="switching-velocity limit (m/s)"
    )
    st.add_argument("--g", type=float, default=ROBOT.g)
    st.add_argument("--json", action="store_true")

    ex = sub.add_parser("explain", help="list the actions a spec's ROM constraints rule out")
    ex.add_argument("file")


def _bad(msg, help_=""):
    from specc.diagnostics import Diagnostic, SpeccError

    return SpeccError(Diagnostic(code="R0102", message=msg, help=help_))


def _finite(**kw):
    for k, v in kw.items():
        if v is not None and not math.isfinite(v):
            raise _bad(f"--{k.replace('_', '-')} must be a finite number, got {v}")


def run(args) -> int:
    from specc.diagnostics.rom import rom_errors_as_diagnostics

    cmd = getattr(args, "rom_cmd", None)
    with rom_errors_as_diagnostics():
        if cmd == "limits":
            return _limits(args)
        if cmd == "step":
            return _step(args)
        if cmd == "explain":
            return _explain(args)
    print("usage: specc rom {limits,step,explain} ...", file=sys.stderr)
    return 2


def _limits(args) -> int:
    from specc.rom import max_heading_change, steps_for_turn

    _finite(omega=args.omega, h_apex=args.h_apex, dy2=args.dy2, v_min=args.v_min, v_max=args.v_max)
    lim = max_heading_change(
        args.dy2, args.v_min, args.v_max, omega=args.omega, h_apex=args.h_apex, g=args.g
    )
    out = lim.as_dict()
    turns = args.turn if args.turn else [22.5, 18.0]
    table = []
    for t in turns:
        ok = abs(t) <= lim.degrees + 1e-9
        table.append(
            {
                "dtheta_deg": t,
                "admissible": ok,
                "steps_per_90_deg": steps_for_turn(t) if t else None,
            }
        )
    out["turns"] = table
    if args.json:
        print(json.dumps(out, sort_keys=True, indent=2))
    else:
        print(f"max heading change: {lim.degrees:.3f} deg (decided by the {lim.bound} bound)")
        print(f"  {lim.explanation()}")
        print(
            f"  sagittal limit {lim.sagittal_degrees:.3f} deg, lateral limit "
            f"{lim.lateral_degrees:.3f} deg, omega {lim.omega:.4f} rad/s"
        )
        for row in table:
            flag = "ok" if row["admissible"] else "exceeds the limit"
            print(
                f"  dtheta {row['dtheta_deg']:g} deg: {row['steps_per_90_deg']} steps per "
                f"90-degree turn ({flag})"
            )
    return 0


def _step(args) -> int:
    from specc.rom import plan_step

    _finite(
        d=args.d,
        v_c=args.v_c,
        v_n=args.v_n,
        dtheta=args.dtheta,
        dz=args.dz,
        h_apex=args.h_apex,
        h_apex_n=args.h_apex_n,
        dy2=args.dy2,
        v_max=args.v_max,
    )
    if not args.d > 0:
        raise _bad(f"--d must be positive, got {args.d}")
    if not (args.v_c > 0 and args.v_n > 0):
        raise _bad("apex velocities must be positive", "the PSP plans forward walking steps")
    if not args.h_apex > 0 or (args.h_apex_n is not None and not args.h_apex_n > 0):
        raise _bad("apex heights must be positive")
    if not args.dy2 > 0:
        raise _bad(
            f"--dy2 must be positive, got {args.dy2}",
            "dy2 is the lateral CoM-to-foot distance magnitude at the apex",
        )
    p = plan_step(
        args.d,
        args.v_c,
        args.v_n,
        dtheta_deg=args.dtheta,
        dz_foot=args.dz,
        h_apex=args.h_apex,
        h_apex_n=args.h_apex_n,
        g=args.g,
        dy2=args.dy2,
        stance=1 if args.stance == "left" else -1,
        v_max=args.v_max,
    )
    out = p.as_dict()
    out["frame"] = (
        "x from the current stance foot (current apex at x=0 when straight), "
        "next apex and foot at x_foot_n"
    )
    if args.json:
        print(json.dumps(out, sort_keys=True, indent=2))
        return 0

    def f(v, unit, nd=4):
        return "n/a" if v is None else f"{v:.{nd}f} {unit}"

    print(f"x_switch {f(out['x_switch'], 'm')}  v_switch {f(out['v_switch'], 'm/s', 3)}")
    print(
        f"t_FHWS {f(out['t_fhws'], 's', 3)}  t_SHWS {f(out['t_shws'], 's', 3)}  "
        f"step time {f(out['t_step'], 's', 3)}"
    )
    print(
        f"next foot: x {f(out['x_foot_n'], 'm')}  y {f(out['y_foot_n'], 'm')} "
        f"(step width {f(out['step_width'], 'm')}, dy2_n {f(out['dy2_n'], 'm')})"
    )
    if p.viable:
        print("viable: yes")
    else:
        print("viable: no")
        for v in p.violations:
            print(f"  fails: {v}")
    return 0


def _explain(args) -> int:
    from pathlib import Path

    from specc.locomotion import explain
    from specc.pipeline import parse_domain

    text = explain(parse_domain(args.file), Path(args.file).name)
    sys.stdout.write(text if text.endswith("\n") else text + "\n")
    return 0
