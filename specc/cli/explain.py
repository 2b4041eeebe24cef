"""``specc explain CODE``: print the long help of a diagnostic code (exit 0), or say that the code
is unknown (exit 2). ``specc explain --list`` lists the language's codes."""

from __future__ import annotations

import sys

HELP = "print the long help of a diagnostic code (e.g. specc explain E1201)"


def add_arguments(parser) -> None:
    parser.add_argument("code", nargs="?", metavar="CODE", help="a code such as E1201")
    parser.add_argument("--list", action="store_true", help="list the codes and their titles")


def run(args) -> int:
    from specc.diagnostics.codes import CODES, lookup

    if args.list:
        for code in sorted(CODES):
            print(f"{code}  {CODES[code][0]}")
        return 0
    if not args.code:
        print("specc explain: give a code, e.g. `specc explain E1201`, or --list", file=sys.stderr)
        return 2
    info = lookup(args.code)
    if info is None:
        import difflib

        near = difflib.get_close_matches(args.code.upper(), sorted(CODES), n=3, cutoff=0.6)
        print(
            f"specc explain: unknown code {args.code!r}"
            + (f"; did you mean {', '.join(near)}?" if near else "")
            + " (`specc explain --list` lists the codes)",
            file=sys.stderr,
        )
        return 2
    title, text = info
    print(f"{args.code.upper()}: {title}\n\n{text.rstrip()}")
    return 0
