"""Fine frames: from the robot's absolute fine state to an action game's canonical frame and back.

Every action game is built for a robot that entered its coarse cell through the south side
(``world.json`` ``frames.canonical``). The loop keeps the fine state in absolute terms (fine
cell ``(fx, fy)`` of the current coarse cell, ``fx`` east, ``fy`` south; heading ``k`` in
compass units, clockwise from north) and rotates it by quarter turns for the game in charge:
clockwise ``q`` times with ``q = (2 - index(entry)) mod 4`` over ``N, E, S, W``, a quarter turn
being ``(fx, fy) -> (N - 1 - fy, fx)`` and ``k -> k + H/4``. Rotations of a square grid are
exact, so no state is lost.
"""

from __future__ import annotations

from runtime.tamp.world import DIRECTIONS, OPPOSITE, ActionGameInfo, World

RELATIVE = ("straight", "right", "back", "left")


def relative_turn(entry: str, exit: str) -> str:
    """The relative move of a robot that entered through side ``entry`` and leaves through
    ``exit`` (absolute sides; entering through S means heading N)."""
    heading = DIRECTIONS.index(OPPOSITE[entry])
    return RELATIVE[(DIRECTIONS.index(exit) - heading) % 4]


def rotations(entry: str) -> int:
    """Clockwise quarter turns from the absolute frame to the canonical one."""
    return (2 - DIRECTIONS.index(entry)) % 4


def _rot(fx, fy, N, q):
    for _ in range(q % 4):
        fx, fy = N - 1 - fy, fx
    return fx, fy


def to_canonical(N: int, H: int, entry: str, fx: int, fy: int, h: int):
    q = rotations(entry)
    fx, fy = _rot(fx, fy, N, q)
    return fx, fy, (h + q * H // 4) % H


def from_canonical(N: int, H: int, entry: str, fx: int, fy: int, h: int):
    q = (4 - rotations(entry)) % 4
    fx, fy = _rot(fx, fy, N, q)
    return fx, fy, (h + q * H // 4) % H


def quarter_turns(N: int, H: int, q: int):
    """The map turning ``(fx, fy, h)`` clockwise by ``q`` quarter turns, in closed form (the
    loop rotates at every keyframe; ``to_canonical`` iterates the turns and is its oracle)."""
    n, dh, q = N - 1, (q % 4) * H // 4, q % 4
    if q == 0:
        return lambda fx, fy, h: (fx, fy, (h + dh) % H)
    if q == 1:
        return lambda fx, fy, h: (n - fy, fx, (h + dh) % H)
    if q == 2:
        return lambda fx, fy, h: (n - fx, n - fy, (h + dh) % H)
    return lambda fx, fy, h: (fy, n - fx, (h + dh) % H)


def canonical_maps(N: int, H: int, entry: str):
    """(``to_canonical``, ``from_canonical``) for ``entry`` as closed-form maps of (fx, fy, h)."""
    q = rotations(entry)
    return quarter_turns(N, H, q), quarter_turns(N, H, 4 - q)


def region(N: int, fx: int, fy: int):
    """The coarse offset (drow, dcol) of an absolute fine cell relative to its cell."""
    return (fy // N, fx // N)


def select_game(world: World, entry: str, exit: str, dz: float) -> ActionGameInfo:
    """The action game serving the request to leave through ``exit`` after entering through
    ``entry``, the exit cell ``dz`` metres higher; ``KeyError`` if the world has none."""
    turn = relative_turn(entry, exit)
    for g in world.action_games:
        if g.turn == turn and abs(g.dz_exit - dz) < 1e-6:
            return g
    raise KeyError(f"no action game for a {turn} move with a {dz:+g} m height change")
