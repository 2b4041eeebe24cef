"""Source to games: the one place that runs the stages in order.

For a ``.spec`` file: the language parses and checks it (``specc.lang.Unit``), giving the user's
declarations and the checked domain description (``DomainSpec``); with a map, the navigation
stage (``specc.domain.navigation``) adds its variables to the scope of the user's clauses and
its game, into which the user's clauses are merged; with a robot block, the locomotion stage
(``specc.locomotion``) adds the action-planner games. A spec without a map is one plain GR(1)
game from the user's sections. ``.structuredslugs`` and ``.slugsin`` (and SLUGS' ``.txt``
examples) are read by ``specc.slugs``, ``.tlsf`` (its GR(1) fragment) by ``specc.tlsf``. Game names: the spec's name (file stem by default) for the
core/navigation game, ``<name>_action_<k>`` for the action games.

Public interface (specc/CONTRACTS.md)::

    load_games(path, warnings=None) -> list[Game]   # SpeccError(diagnostics) on errors;
                                                    # a .spec's warnings appended to warnings
    check_files(paths) -> list[Diagnostic]          # every diagnostic of .spec files
    parse_domain(path) -> DomainSpec                # the domain blocks of a .spec file
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING

from specc.diagnostics import Diagnostic, Severity, Span, SpeccError
from specc.ir import SECTIONS, Game

if TYPE_CHECKING:
    from specc.domain import model as M
    from specc.lang import Unit

# The stages are imported where they are used: reading a SLUGS file does not pay for the
# language, `specc check` of a spec without a map or a robot block not for the navigation
# stage (and the locomotion stage pulls in numpy).

SUFFIXES = (".spec", ".structuredslugs", ".structureslugs", ".slugsin", ".txt", ".tlsf")

__all__ = ["SUFFIXES", "check_files", "load_games", "parse_domain"]


def load_games(path: str, warnings: list | None = None) -> list[Game]:
    """The games of ``path``; a ``.spec``'s warnings are appended to ``warnings`` when given
    (the SLUGS formats have none)."""
    p = Path(path)
    if not p.is_file():
        raise SpeccError(
            Diagnostic(
                "E0001",
                f"cannot read {path}: no such file",
                help="check the path; specc reads .spec, .structuredslugs and .slugsin files",
            )
        )
    suffix = p.suffix.lower()
    if suffix == ".spec":
        return _spec_games(str(path), warnings)
    if suffix in (".structuredslugs", ".structureslugs"):  # the latter: SLUGS' examples' typo
        from specc.slugs import read_structuredslugs

        return [read_structuredslugs(path)]
    if suffix in (".slugsin", ".txt"):
        from specc.slugs import read_slugsin

        return [read_slugsin(path)]
    if suffix == ".tlsf":
        from specc.tlsf import read_tlsf

        return [read_tlsf(path)]
    raise SpeccError(
        Diagnostic(
            "E0002",
            f"{path}: unknown input format {suffix or '(none)'}",
            help="use a .spec, .structuredslugs, .slugsin or .tlsf file",
        )
    )


def check_files(paths) -> list:
    """All diagnostics (errors and warnings) of each ``.spec`` file, in file order."""
    out = []
    for p in paths:
        unit, _game = _analyse(str(p), with_games=False)
        out.extend(unit.diagnostics())
    return out


def parse_domain(path: str) -> M.DomainSpec:
    """The domain blocks of ``path`` (and its imports) as a ``DomainSpec``."""
    from specc.domain import model as M
    from specc.lang import Unit

    unit = Unit(str(path))
    errors = unit.errors()
    if errors:
        raise SpeccError(errors, exit_code=1)
    return unit.domain if unit.domain is not None else M.DomainSpec()


def _spec_games(path: str, warnings: list | None) -> list[Game]:
    unit, game = _analyse(path, with_games=True)
    diags = unit.diagnostics()
    errors = [d for d in diags if d.severity is Severity.ERROR]
    if warnings is not None:
        warnings.extend(d for d in diags if d.severity is not Severity.ERROR)
    if errors or game is None:
        raise SpeccError(errors or diags, exit_code=1)
    games = [game]
    barred = game.meta.get("barred_moves") if isinstance(game.meta, dict) else None
    if barred and warnings is not None:
        loco = unit.domain.locomotion if unit.domain is not None else None
        warnings.append(
            Diagnostic(
                "L0108",
                "the navigation game never asks for "
                + ", ".join(_move_name(t, dz) for t, dz in barred)
                + ": no entry state of a cell lets the robot's action games execute it (every "
                "keyframe keeping the phase-space planner in its lateral kernel)",
                loco.span if loco is not None else None,
                help="a map that needs it (a goal in a dead end) is unrealizable; "
                "`specc rom explain` shows the keyframe library",
                severity=Severity.WARNING,
            )
        )
    if unit.domain is not None and unit.domain.locomotion is not None:
        from specc.locomotion import action_games

        games.extend(action_games(unit.domain, game.name))
    if len(games) == 1 and not game.variables and not any(getattr(game, s) for s in SECTIONS):
        # definitions only (a library): there is nothing to synthesize
        raise SpeccError(
            Diagnostic(
                "E1601",
                "the spec declares nothing to synthesize: no variables and no clauses",
                Span(str(path), 1, 1, 1, 2),
                help="synthesize a spec that imports this one, or add variables and clauses",
            ),
            exit_code=1,
        )
    return games


def _analyse(path: str, with_games: bool) -> tuple[Unit, Game | None]:
    """Every check of one root file; its core (navigation) game when ``with_games`` and the
    file has no errors."""
    from specc.lang import Unit

    unit = Unit(path)
    if not unit.loaded:
        return unit, None
    domain = unit.domain
    nav_game = None
    if domain is not None and domain.map is not None:
        if not unit.has_errors():
            nav_game = _navigation(unit, domain, with_games)
        else:  # the map's variables exist, only unlowered: their uses are not errors too
            unit.silence(_navigation_names(domain))
    sections = unit.clauses()
    if not with_games or unit.has_errors():
        return unit, None
    if nav_game is None:
        return unit, unit.user_game()
    g = nav_game
    game = Game(
        g.name,
        tuple(g.variables) + unit.user_variables(),
        **{s: tuple(getattr(g, s)) + tuple(sections[s]) for s in SECTIONS},
        meta=dict(g.meta, source=Path(path).name, expect=unit.expect),
    )
    return unit, game


_NAV_VARS: dict = {}  # (repr(domain), name) -> navigation variables, for repeated checks


def _navigation(unit: Unit, domain: M.DomainSpec, with_games: bool) -> Game | None:
    """Put the navigation stage's variables in the unit's scope; its game when lowering."""
    from specc.domain import navigation

    name = unit.name
    key = (repr(domain), name)
    try:
        if with_games:
            game = navigation.navigation_game(domain, name, _barred_moves(domain))
            variables = game.variables
        else:
            game = None
            variables = _NAV_VARS.get(key) or navigation.navigation_variables(domain, name)
    except SpeccError as e:
        unit.add_diagnostics(_located(e.diagnostics, domain))
        return None
    except Exception as e:  # noqa: BLE001 - a bug in the domain stage, see below
        if with_games:
            raise  # compile/synth: an internal error (exit 2), as the CLI contract says
        # check: say so, and go on checking the rest of the spec without the map's variables
        m = domain.map.span if domain.map is not None else None
        unit.add_diagnostics(
            [
                Diagnostic(
                    "W1501",
                    f"the navigation stage failed on this map ({type(e).__name__}: {e}); "
                    "its variables are not in scope",
                    Span(m.path, m.line, m.col, m.line, m.col + 3) if m is not None else None,
                    help="this is a bug in specc (specc.domain.navigation); please report it "
                    "with this spec",
                    severity=Severity.WARNING,
                )
            ]
        )
        return None
    _NAV_VARS[key] = tuple(variables)
    while len(_NAV_VARS) > 16:
        _NAV_VARS.pop(next(iter(_NAV_VARS)))
    unit.add_variables(variables, "navigation", _cell_tables(domain, key))
    return game


def _move_name(turn: str, dz: float) -> str:
    what = "a reversal within a cell" if turn == "back" else f"a move {turn}"
    return what + (f" with a {dz:+g} m height change" if dz else " on flat ground")


def _barred_moves(domain: M.DomainSpec) -> tuple:
    """The (relative move, height change) pairs the navigation game must not ask for: with a
    robot block, those no action game executes inside the shared entry contract."""
    if domain.locomotion is None:
        return ()
    from specc.locomotion.compose import barred_moves

    return barred_moves(domain)


def _navigation_names(domain: M.DomainSpec) -> set[str]:
    """The names of the navigation variables a map would add (without lowering it)."""
    from specc.domain import navigation as N

    names = {N.ROBOT, N.ACTION, N.HEADING, N.NEXT_GOAL}
    regions = domain.regions.names if domain.regions is not None else ()
    for ob in domain.obstacles:
        names.add(N.obs_var(ob.name))
        names.update(f"belief_{ob.name}_{r}" for r in regions)
    names.update(f"belief_{r}" for r in regions)
    return names


_CELLS: dict = {}  # (repr(domain), name) -> cell tables, for repeated checks


def _cell_tables(domain: M.DomainSpec, key) -> dict:
    """``{variable: {(row, col): value}}`` of the navigation variables whose values are cells:
    the robot's (the free cells) and each obstacle's (its own cells; "not visible" has none)."""
    from specc.domain import navigation as N

    if key not in _CELLS:
        lay = N.layout(domain)
        tables = {N.ROBOT: {tuple(c): k for k, c in enumerate(lay.cells)}}
        for i, ob in enumerate(lay.obstacles):
            codes = N.obstacle_codes(lay, i)
            tables[N.obs_var(ob.name)] = {
                tuple(lay.cells[x]): k for x, k in codes.items() if x != lay.nv
            }
        _CELLS[key] = tables
        while len(_CELLS) > 16:
            _CELLS.pop(next(iter(_CELLS)))
    return _CELLS[key]


def _located(diags, domain: M.DomainSpec) -> list:
    """Give a domain stage's diagnostics without a location the map's (its `map` keyword):
    every diagnostic line of `specc check` starts with path:line:col."""
    sp = domain.map.span if domain.map is not None else None
    out = []
    for d in diags:
        if d.span is None and sp is not None:
            d = dataclasses.replace(d, span=Span(sp.path, sp.line, sp.col, sp.line, sp.col + 3))
        out.append(d)
    return out
