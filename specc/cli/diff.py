"""`specc diff OLD NEW` / `specc diff FILE --rev REV`: what a spec change does to the games."""

from __future__ import annotations

import json
import sys
from contextlib import ExitStack

from specc.cli import flags

HELP = (
    "semantic diff of two versions of a spec: realizability, winning states gained and "
    "lost, clauses added/removed, whether the old strategy still holds"
)


def add_arguments(p) -> None:
    p.add_argument("old", metavar="OLD", help="old version (or the file, with --rev)")
    p.add_argument("new", metavar="NEW", nargs="?", help="new version")
    p.add_argument("--rev", help="compare FILE in the working tree with FILE at this git revision")
    # one spelling with check and compile; --format (its first name) and `human` kept
    flags.add_output_format(
        p, ("full", "json", "github"), aliases=("--format",), what="report format (full: text)"
    )
    p.add_argument(
        "--fail-on",
        default=None,
        metavar="LIST",
        help="what counts as worse (exit 1): comma-separated subset of "
        "realizability, initial, winning, removed, strategy, clauses; or 'none' "
        "(default: realizability,initial,winning)",
    )
    flags.add_init(p)
    p.add_argument(
        "--no-strategy-check",
        action="store_true",
        help="skip checking the old strategy against the new spec",
    )
    flags.add_backend(p)


def run(args) -> int:
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.ir import InitMode
    from specc.verify.diff import DEFAULT_FAIL_ON, diff_files, parse_fail_on
    from specc.verify.revision import file_at_revision

    flags.resolve(args)
    fail_on = parse_fail_on(args.fail_on) if args.fail_on is not None else DEFAULT_FAIL_ON
    if (args.rev is None) == (args.new is None):
        raise SpeccError(
            Diagnostic(
                "E0805",
                "give two files, or one file and --rev REV",
                help="specc diff OLD NEW  |  specc diff FILE --rev origin/main",
            ),
            exit_code=2,
        )
    init = InitMode(args.init)
    with ExitStack() as stack:
        if args.rev is not None:
            old_path = stack.enter_context(file_at_revision(args.old, args.rev))
            new_path = args.old
            old_name = f"{args.old}@{args.rev}"
        else:
            old_path, new_path, old_name = args.old, args.new, args.old
        try:
            d = diff_files(
                old_path, new_path, init, args.backend, check_strategy=not args.no_strategy_check
            )
        except SpeccError as e:
            if e.exit_code == 1:
                e.exit_code = 2  # diff: a spec with errors is an error, not "worse"
            raise
    d.old = old_name
    worse = d.worse(fail_on)
    out = sys.stdout
    if args.output_format == "json":
        doc = {
            "old": d.old,
            "new": d.new,
            "games": [g.to_json(fail_on) for g in d.games],
            "games_only_old": d.only_old,
            "games_only_new": d.only_new,
            "fail_on": list(fail_on),
            "worse": worse,
        }
        out.write(json.dumps(doc, indent=2, sort_keys=True) + "\n")
    else:
        out.write(_human(d, fail_on))
        if args.output_format == "github":
            for w in worse:
                out.write(f"::error file={new_path},title=specc diff::{w}\n")
    return 1 if worse else 0


SHOW = 8  # clauses listed per kind in human output


def _fmt_state(row: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in row.items())


def _human(d, fail_on) -> str:
    lines = [f"specc diff {d.old} -> {d.new}"]
    for n in d.only_old:
        lines.append(f"  game {n}: removed")
    for n in d.only_new:
        lines.append(f"  game {n}: added")
    for g in d.games:
        ro, rn = ("realizable" if r else "UNREALIZABLE" for r in g.realizable)
        lines.append(f"game {g.name}: {ro} -> {rn}")
        v = g.variables
        for k in ("added", "removed"):
            if v.get(k):
                lines.append(f"  variables {k}: {', '.join(v[k])}")
        for c in v.get("changed", []):
            lines.append(f"  variable {c['name']}: {c['old']} -> {c['new']}")
        for tag, rows in (("+", g.added), ("-", g.removed)):
            for r in rows[:SHOW]:
                label = f" [{r['label']}]" if r["label"] else ""
                where = f"  ({r['where']})" if r["where"] else ""
                lines.append(f"  {tag} {r['section']}{label}: {r['text']}{where}")
            if len(rows) > SHOW:
                lines.append(f"  {tag} ... and {len(rows) - SHOW} more (--format json lists all)")
        for r in g.changed[:SHOW]:
            lines.append(f"  ~ {r['section']} [{r['label']}]: changed")
        if len(g.changed) > SHOW:
            lines.append(f"  ~ ... and {len(g.changed) - SHOW} more changed clauses")
        lines.append(
            f"  winning states: {g.winning[0]} -> {g.winning[1]} "
            f"(+{g.gained} gained, -{g.lost} lost, {g.removed_states} no longer exist)"
        )
        if g.lost_initial:
            lines.append(f"  initial states no longer winning: {g.lost_initial}")
        for key, title in (
            ("gained", "gained"),
            ("lost", "lost"),
            ("initial_lost", "initial, lost"),
            ("removed", "no longer exist"),
        ):
            for row in g.examples.get(key, []):
                lines.append(f"    {title}: {_fmt_state(row)}")
        s = g.strategy
        if s.get("checked"):
            verdict = "still satisfies" if s["ok"] else "does NOT satisfy"
            lines.append(
                f"  old strategy ({s['nodes']} nodes) {verdict} the new spec: {s['reason']}"
            )
        else:
            lines.append(f"  old strategy not checked: {s.get('reason', '')}")
        worse = g.worse(fail_on)
        lines.append(
            "  verdict: " + ("WORSE (" + ", ".join(worse) + ")" if worse else "nothing got worse")
        )
    return "\n".join(lines) + "\n"
