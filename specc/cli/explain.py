"""``specc explain CODE``: print the long help of a diagnostic code (exit 0), or say that the code
is unknown (exit 2). ``specc explain --list`` lists every registered code with its title."""

from __future__ import annotations

import difflib
import sys

HELP = "print the long help of a diagnostic code (e.g. specc explain E1201)"


def add_arguments(parser) -> None:
    parser.add_argument("code", nargs="?", metavar="CODE", help="a code such as E1201")
    parser.add_argument("--list", action="store_true", help="list the codes and their titles")


def run(args) -> int:
    from specc.diagnostics.registry import REGISTRY, lookup

    if args.list:
        for info in REGISTRY.values():
            print(f"{info.code}  {info.title}")
        return 0
    if not args.code:
        print("specc explain: give a code, e.g. `specc explain E1201`, or --list", file=sys.stderr)
        return 2
    info = lookup(args.code)
    if info is None:
        near = difflib.get_close_matches(args.code.strip().upper(), list(REGISTRY), n=3, cutoff=0.6)
        print(
            f"specc explain: unknown code {args.code!r}"
            + (f"; did you mean {', '.join(near)}?" if near else "")
            + " (`specc explain --list` lists the codes)",
            file=sys.stderr,
        )
        return 2
    print(f"{info.code}: {info.title}\n\n{info.help.rstrip()}")
    return 0
