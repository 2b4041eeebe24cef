"""Composition of the action games with the navigation game (Remark 1, Sec. VI-D-2).

Protocol (what the runtime does, and what the games are built to guarantee):

1. The navigation strategy runs one turn per coarse move. When the robot is in coarse cell C,
   having entered it through side ``entry`` (absolute N/E/S/W), and the navigation action asks for
   the neighbour on side ``exit``, the runtime selects the action game
   ``key = (relative_turn(entry, exit), height(exit cell) - height(C))`` (see :func:`game_keys`).
   A navigation "stop" runs no action game: the robot stands at its waypoint, which stays in the
   entry band, so a later request starts where a game may start.
2. The runtime rotates the robot's fine state (waypoint, heading) into the game's canonical
   frame (entered through the south side) with :func:`to_canonical`, plays the action strategy
   one keyframe per walking step, and maps actions back (heading changes are rotation
   invariant; fine coordinates with :func:`from_canonical`).
3. When the waypoint enters the exit cell the game is won (that state is absorbing); the runtime
   re-expresses the waypoint in the exit cell's fine frame, which is the next cell's canonical
   frame after rotation: :func:`hand_over`. By construction the image of every goal state is an
   initial state of every action game (entry band rows, safe columns, heading within
   ``cross_units`` of inward), so the next game's strategy is defined there; the executed step
   length and turn are carried over in ``last_d``/``last_turn`` so the ROM's step-to-step
   constraints hold across the switch. The tests check this inclusion state by state.
4. The navigation game treats one action game as one coarse transition (its robot moves to the
   requested neighbour within one of its turns); the action game's liveness guarantees that the
   transition completes, and its safety keeps the waypoint b_safety away from every neighbour
   other than the entry and exit cells (the obstacle may be anywhere else), so coarse-level
   collision freedom carries over to the fine level.

Moves the navigation game is offered (``composition``). The U-turn game (``back``, exit S in
the canonical frame, obstacles possible in every other neighbour) needs a 180-degree turn inside
the cell. With the keyframe library of the lateral kernel (``specc.rom.kernel``: turns come in
towards/away pairs of 45 degrees) it wins from no entry state of the shipped robots, and turns
into a cell of another height lose most entries too. So the compiler tries the game sets
largest first -- every move; no U-turn; no U-turn and no turn with a height change -- keeps the
first whose shared entry contract is not empty, and bars the moves left out in the navigation
game (``barred_moves``: after moving in direction ``heading`` it never asks for them; L0108
says so at compile time). A map whose task needs a barred move (a goal at the end of a dead
end) is then unrealizable. On a robot whose U-turn game does win, reversals stay offered.

Game naming: ``<name>_action_<k>`` with ``k`` the index of the key in :func:`game_keys` order;
each game's ``meta`` has ``turn``, ``exit``, ``dz_exit``.
"""

from __future__ import annotations

from specc.domain.model import DELTAS, DIRECTIONS, DomainSpec
from specc.locomotion.discrete import TURNS, FineModel
from specc.locomotion.model import build_model

OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}


def relative_turn(entry: str, exit: str) -> str:
    """The relative move for a robot that entered through side ``entry`` and leaves through
    side ``exit`` (absolute directions). Entering through S means heading N."""
    heading = DIRECTIONS.index(OPPOSITE[entry])
    rel = (DIRECTIONS.index(exit) - heading) % 4
    return ("straight", "right", "back", "left")[rel]


def rotations(entry: str) -> int:
    """Quarter turns (clockwise) that take the absolute frame to the canonical frame."""
    # canonical entry side is S (index 2 in N,E,S,W); rotating clockwise by q maps side i to i+q
    return (2 - DIRECTIONS.index(entry)) % 4


def _rot_cw(fx, fy, N):
    """Rotate a fine cell 90 degrees clockwise about the coarse cell centre."""
    return N - 1 - fy, fx


def to_canonical(model: FineModel, entry: str, fx: int, fy: int, h: int):
    q = rotations(entry)
    for _ in range(q):
        fx, fy = _rot_cw(fx, fy, model.N)
    return fx, fy, (h + q * model.H // 4) % model.H


def from_canonical(model: FineModel, entry: str, fx: int, fy: int, h: int):
    q = (4 - rotations(entry)) % 4
    for _ in range(q):
        fx, fy = _rot_cw(fx, fy, model.N)
    return fx, fy, (h + q * model.H // 4) % model.H


def hand_over(model: FineModel, turn: str, fx: int, fy: int, h: int):
    """Canonical state of the next game after the waypoint crossed into the exit cell of a
    ``turn`` game at canonical (fx, fy, h): shift into the exit cell's frame, then rotate so its
    entry side (the opposite of the exit) is south."""
    ex = TURNS[turn]
    dr, dc = DELTAS[ex]
    fx2, fy2 = fx - dc * model.N, fy - dr * model.N
    # in the exit cell, the robot entered through the side opposite to ``ex`` (absolute in the
    # canonical frame of the previous game)
    return to_canonical(model, OPPOSITE[ex], fx2, fy2, h)


CONTRACT_TURNS = ("straight", "left", "right")
ALL_TURNS = CONTRACT_TURNS + ("back",)


def entry_contract(
    model: FineModel, dzs=(0.0,), turns=CONTRACT_TURNS, max_rounds: int = 50, keys=None
):
    """The largest entry set E (canonical (fx, fy, h)) such that every game of ``turns`` (and
    step heights ``dzs``; or of the (turn, dz) ``keys``) wins from every initial state over E
    (all stance feet, last turns and last step lengths) when its goal is to enter the exit cell
    at a state whose image is in E. Greatest fixpoint, computed on the explicit model
    (``specc.locomotion.explicit``): start from the whole entry band with headings within
    ``cross_units`` of inward, drop the losing entries, repeat. Returns (E, rounds). Sets
    ``model.entry_set``.
    """
    from specc.locomotion.explicit import ExplicitGame

    if keys is None:
        keys = [(t, dz) for dz in dzs for t in turns]
    keys = sorted({(t, round(float(dz), 6)) for t, dz in keys})
    key = _contract_key(model, keys)
    if key in _CONTRACTS:
        model.entry_set = _CONTRACTS[key][0]
        return _CONTRACTS[key]
    model.entry_set = None
    E = set(model.entry_states())
    rounds = 0
    while True:
        rounds += 1
        model.entry_set = frozenset(E)
        bad = set()
        for t, dz in keys:
            g = ExplicitGame(model, t, dz)
            g.solve()
            bad |= g.losing_entries()
        if not bad or rounds >= max_rounds:
            break
        E -= bad
        if not E:
            break
    model.entry_set = frozenset(E)
    _CONTRACTS[key] = (model.entry_set, rounds)
    return model.entry_set, rounds


_CONTRACTS: dict = {}  # in-process memo: the contract is a pure function of the model


def _contract_key(model, keys):
    rules = tuple(
        sorted(
            (r.stance or "", r.turn, tuple(sorted(r.steps)), tuple(sorted(r.last_turns or ())))
            for r in model.turn_rules
        )
    )
    viable = tuple(sorted((i, tuple(sorted(js))) for i, js in model.viable.items()))
    return (
        model.N,
        round(model.cell_size, 9),
        model.H,
        model.step_lengths,
        model.turn_units,
        model.heights,
        round(model.b_safety, 9),
        model.cross_units,
        rules,
        viable,
        tuple(keys),
    )


def game_keys(domain: DomainSpec, model: FineModel, u_turn: bool = True) -> list:
    """The (turn, dz_exit) pairs an action game is needed for, sorted: every relative move
    (straight, left, right and, if ``u_turn``, back: leaving through the entry side) for every
    height change between adjacent free cells of the map that is a step height of the model
    (without a map: flat ground only)."""
    heights = {round(z, 6) for z in model.heights}
    dzs = {0.0}
    mp = domain.map
    if mp is not None:
        for r, c in mp.free_cells():
            for dr, dc in DELTAS.values():
                nb = (r + dr, c + dc)
                if mp.in_bounds(nb) and nb not in mp.static:
                    dz = round(mp.height(nb) - mp.height((r, c)), 6)
                    if dz in heights:
                        dzs.add(dz)
    order = ALL_TURNS if u_turn else CONTRACT_TURNS
    return [(t, dz) for dz in sorted(dzs, key=lambda z: (abs(z), z)) for t in order]


def select_game(keys: list, entry: str, exit: str, dz_exit: float = 0.0) -> int:
    """Index ``k`` of the game ``<name>_action_<k>`` that serves the navigation request to leave
    through ``exit`` after entering through ``entry`` (absolute sides), climbing ``dz_exit``.
    Raises ``KeyError`` for a request no game serves (an unsupported height, or a U-turn when
    the model cannot make one and the spec has no map)."""
    key = (relative_turn(entry, exit), round(float(dz_exit), 6))
    for k, (t, dz) in enumerate(keys):
        if (t, round(dz, 6)) == key:
            return k
    raise KeyError(f"no action game for entry {entry}, exit {exit}, height change {dz_exit:g} m")


def _key_sets(keys: list):
    """The game sets tried, largest first: every move; no U-turn; no U-turn and no turn that
    changes height (a height change then only straight on, as on stairs)."""
    yield keys
    flat_turns = [k for k in keys if k[0] != "back"]
    yield flat_turns
    yield [k for k in flat_turns if k[0] == "straight" or k[1] == 0.0]


def composition(domain: DomainSpec):
    """``(model, keys, E)`` of a spec's robot block: its fine model, the (turn, dz_exit) keys
    of the action games it gets, and their shared entry contract E. The keys are the first set
    of ``_key_sets`` whose contract is not empty: every move when the U-turn game wins inside
    the contract, else fewer; the navigation game is then offered only those moves
    (:func:`barred_moves`). Raises L0106 when even the smallest set has no contract. Memoised
    per robot block, cell size and map heights."""
    from specc.diagnostics import Diagnostic, SpeccError

    loco = domain.locomotion
    cell = domain.map.cell_size if domain.map is not None else None
    model = build_model(loco, cell)
    keys_all = game_keys(domain, model)
    memo = (repr(loco), cell, tuple(keys_all))
    hit = _COMPOSITIONS.get(memo)
    if hit is not None:
        hit[0].entry_set = hit[2]
        return hit
    E: frozenset = frozenset()
    for keys in _key_sets(keys_all):
        if any(t == "straight" for t, _ in keys):
            E, _ = entry_contract(model, keys=keys)
        if E:
            break
    if not E:
        raise SpeccError(
            Diagnostic(
                "L0106",
                "no entry state of a coarse cell lets the robot complete every move "
                "(straight, left, right) safely with this locomotion model",
                loco.span,
                help="use larger cells, a smaller b_safety, or shorter step lengths",
            ),
            exit_code=1,
        )
    _COMPOSITIONS[memo] = (model, keys, E)
    return model, keys, E


_COMPOSITIONS: dict = {}


def barred_moves(domain: DomainSpec) -> tuple:
    """The (relative move, height change) pairs the navigation game must not ask for: the
    robot has no action game that executes them inside the shared entry contract (none
    without a robot block)."""
    if domain.locomotion is None:
        return ()
    model, keys, _ = composition(domain)
    return tuple(k for k in game_keys(domain, model) if k not in keys)


def action_games(domain: DomainSpec, name: str) -> list:
    """The action-planner games of a spec (contract with ``specc.lang``)."""
    from specc.locomotion.game import action_game

    if domain.locomotion is None:
        return []
    model, keys, E = composition(domain)
    u_turn = any(t == "back" for t, _ in keys)
    games = []
    for k, (turn, dz) in enumerate(keys):
        g = action_game(model, turn, dz, name=f"{name}_action_{k}")
        g.meta["u_turn"] = u_turn
        g.meta["entry_states"] = len(E)
        games.append(g)
    return games
