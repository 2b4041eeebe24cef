"""The flags several verbs share, spelled once (README's flag table lists them per verb).

Each ``add_*`` adds one flag with its one spelling and the old spellings as aliases; defaults
are None here and filled by ``resolve(args)`` from ``[tool.specc]`` (``specc.project``), then
from the built-in default, so that the command line beats the configuration, which beats
specc's own default.

| flag | values | verbs |
|---|---|---|
| ``FILE...`` | files, folders (searched for specs), ``-`` (standard input) | check, compile, synth, export, diff, ls |
| ``-o, --output PATH`` | where results go: a folder (compile: ``DIR/<stem>/``; synth and export: ``DIR/<game>.<ext>``), or a file when PATH has a file extension | compile, synth, export |
| ``--init slugs|robotics`` | the initial-condition reading (alias ``--robotics-init``) | compile, synth, diff |
| ``--output-format full|concise|json|github|sarif`` | what the verb prints (diff: its report; ``human`` is ``full``; alias ``--format`` on diff) | check, compile, synth, export, diff |
| ``--backend cudd|autoref`` | BDD backend | compile, synth, diff, export |
| ``--timeout S``, ``--node-limit N`` | solver limits (exit 2) | compile, synth |
| ``--non-blocking`` | only strategies that never keep the environment from its assumptions | compile, synth |
| ``--skip-foreign`` | skip named ``.spec`` files that are not specc's (RPM, PyInstaller) | check, compile, diff, ls |
| ``-j, --jobs N`` | parallel processes | compile |
"""

from __future__ import annotations

import argparse

DEFAULTS = {
    "init": "slugs",
    "backend": "cudd",
    "output_format": "full",
    "jobs": 1,
}
FORMATS = ("full", "concise", "json", "github", "sarif")


def add_files(p, *, one: bool = False, required: bool = True) -> None:
    p.add_argument(
        "file" if one else "files",
        nargs=None if one else ("+" if required else "*"),
        metavar="FILE",
        help="spec file"
        + ("" if one else "s or folders (searched for *.spec)")
        + "; - reads standard input",
    )


def add_output(p, what: str, *, required: bool = False) -> None:
    p.add_argument("-o", "--output", metavar="PATH", default=None, required=required, help=what)


def add_init(p) -> None:
    p.add_argument(
        "--init",
        choices=("slugs", "robotics"),
        default=None,
        help="initial-condition reading (default slugs: for every initial environment state "
        "there is a winning initial system state; robotics: every state both initial "
        "conditions allow is winning)",
    )
    p.add_argument(
        "--robotics-init",
        dest="init",
        action="store_const",
        const="robotics",
        help=argparse.SUPPRESS,  # the old spelling of --init robotics
    )


def add_output_format(p, choices=FORMATS, *, aliases=(), what="diagnostics format") -> None:
    p.add_argument(
        "--output-format",
        *aliases,
        dest="output_format",
        type=lambda s: "full" if s == "human" else s,
        choices=choices,
        default=None,
        help=f"{what} (default full)",
    )
    p.set_defaults(_output_formats=tuple(choices))


def add_backend(p) -> None:
    p.add_argument(
        "--backend", choices=("cudd", "autoref"), default=None, help="BDD backend (default cudd)"
    )


def add_limits(p) -> None:
    p.add_argument(
        "--timeout",
        type=float,
        default=None,
        metavar="S",
        help="stop with exit 2 after S seconds of synthesis",
    )
    p.add_argument(
        "--node-limit",
        type=int,
        default=None,
        metavar="N",
        help="stop with exit 2 when the BDD manager holds more than N nodes",
    )


def add_non_blocking(p) -> None:
    p.add_argument(
        "--non-blocking",
        action="store_true",
        help="accept only strategies that never keep the environment from meeting its "
        "assumptions (specc why warns W1620 when a spec lets the system do that)",
    )


def add_skip_foreign(p) -> None:
    p.add_argument(
        "--skip-foreign",
        action="store_true",
        help="skip named .spec files that are not specc specs (RPM, PyInstaller: decided by "
        "content), as pre-commit hooks need",
    )


def add_jobs(p) -> None:
    p.add_argument(
        "-j",
        "--jobs",
        type=_positive,
        default=None,
        metavar="N",
        help="compile independent games in N processes (default 1); same bytes as -j 1",
    )


def _positive(s: str) -> int:
    try:
        n = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{s!r} is not a number") from None
    if n < 1:
        raise argparse.ArgumentTypeError("needs at least 1")
    return n


def resolve(args, config=None) -> None:
    """Fill the shared flags the command line left unset: from ``[tool.specc]``, then from
    ``DEFAULTS`` (in place)."""
    if config is None:
        from specc.project import find_config

        config = find_config()
    allowed = getattr(args, "_output_formats", FORMATS)
    for name, default in DEFAULTS.items():
        if hasattr(args, name) and getattr(args, name) is None:
            value = config.get(name.replace("_", "-"), default)
            if name == "output_format" and value not in allowed:
                value = default  # a configured format this verb does not print
            setattr(args, name, value)
