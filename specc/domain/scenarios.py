"""The paper's navigation scenarios as Python ``DomainSpec`` objects, mirroring ``specs/nav_*.spec``
(the tests check that the two agree when the .spec front end is available).

The paper shows its maps only as figures; these are reconstructions (documented per scenario in
the .spec files): sizes, belief-region counts, stairs and obstacle counts follow the text, cell
layouts are ours.
"""

from __future__ import annotations

from specc.domain.model import CELL_SIZE, DomainSpec, GridMap, Obstacle, Regions, Sensor, Task


def grid_map(
    name: str,
    rows: list,
    cell_size: float = CELL_SIZE,
    stairs: dict | None = None,
    heights: dict | None = None,
    obstacle_chars: str = "#",
) -> GridMap:
    """ASCII map: ``#`` static, ``.`` free, uppercase letters goals (``S`` start), ``x`` forbidden
    to the robot, ``^ > v <`` stairs (N, E, S, W)."""
    static, forbidden, goals, stair_cells, start = set(), set(), {}, [], None
    sdir = {"^": "N", ">": "E", "v": "S", "<": "W"}
    for r, line in enumerate(rows):
        for c, ch in enumerate(line):
            if ch in obstacle_chars:
                static.add((r, c))
            elif ch == "x":
                forbidden.add((r, c))
            elif ch in sdir:
                stair_cells.append(((r, c), sdir[ch]))
            elif ch == "S":
                start = (r, c)
            elif ch.isupper():
                goals.setdefault(ch, set()).add((r, c))
    hs = tuple(sorted((c, h) for c, h in (heights or {}).items() if c not in static))
    return GridMap(
        name,
        len(rows),
        len(rows[0]),
        cell_size,
        frozenset(static),
        tuple((g, frozenset(cs)) for g, cs in sorted(goals.items())),
        hs,
        tuple(sorted(stair_cells)),
        frozenset(forbidden),
        start,
    )


def regions_from(rows: list, legend: dict) -> Regions:
    cells: dict = {name: set() for name in legend.values()}
    for r, line in enumerate(rows):
        for c, ch in enumerate(line):
            if ch in legend:
                cells[legend[ch]].add((r, c))
    names = tuple(legend.values())
    return Regions(names, tuple(frozenset(cells[n]) for n in names))


# --- Fig. 14: 10x5 two-room map with stairs ------------------------------------------------------
TWO_ROOMS = [
    "A...#.....",
    ".#..#..##.",
    "S...>.....",
    ".#..#..#..",
    "....#....B",
]
TWO_ROOMS_REGIONS = [
    "aaaa#ddddd",
    "a#aa#dd##d",
    "bbbbbeeeee",
    "c#cc#ff#ff",
    "cccc#fffff",
]
TWO_ROOMS_LEGEND = {
    "a": "left_north",
    "b": "left_mid",
    "c": "left_south",
    "d": "right_north",
    "e": "right_mid",
    "f": "right_south",
}


def two_rooms(n_obstacles: int = 1, belief: str = "individual") -> DomainSpec:
    rows = TWO_ROOMS
    heights = {(r, c): 0.4 for r in range(5) for c in range(5, 10)}
    g = grid_map("two_rooms", rows, 2.7, heights=heights)
    regs = regions_from(TWO_ROOMS_REGIONS, TWO_ROOMS_LEGEND)
    stairs = {(2, 4)}
    left = frozenset((r, c) for r in range(5) for c in range(0, 5))
    right = frozenset((r, c) for r in range(5) for c in range(4, 10))
    obs = [Obstacle("cart", start=(0, 7), forbidden=left | stairs)]
    if n_obstacles >= 2:
        obs.insert(0, Obstacle("rover", start=(4, 2), forbidden=right | stairs))
    return DomainSpec(g, regs, tuple(obs), Sensor(2, "chebyshev", True), Task(("A", "B"), belief))


# --- Figs. 10 and 16: occlusion around a static block, 6 belief regions ---------------------------
OCCLUSION = [
    "A......",
    ".......",
    "S..##..",
    "...##..",
    ".......",
    "......B",
]
OCCLUSION_REGIONS = [
    "nnnnnnn",
    "nnnnnnn",
    "wwa##be",
    "wwa##be",
    "sssssss",
    "sssssss",
]
OCCLUSION_LEGEND = {
    "n": "north",
    "s": "south",
    "w": "west",
    "a": "west_near",
    "b": "east_near",
    "e": "east",
}


def occlusion(belief: str = "individual", neighbourhood: int = 8) -> DomainSpec:
    """The obstacle moves in the 8-neighbourhood: a hidden obstacle behind a corner of the block
    can then reach the cell the robot moves into (with 4-neighbour moves and range >= 2, every
    cell that can reach the robot's next cell in one move is always visible, so belief could not
    matter for the next step)."""
    g = grid_map("occlusion", OCCLUSION, 1.0)
    regs = regions_from(OCCLUSION_REGIONS, OCCLUSION_LEGEND)
    return DomainSpec(
        g,
        regs,
        (Obstacle("bob", start=(5, 3), neighbourhood=neighbourhood),),
        Sensor(2, "chebyshev", True),
        Task(("A", "B"), belief),
    )


# --- Sec. IX-D: 6x6 hardware map, two obstacles ---------------------------------------------------
HARDWARE = [
    "S.....",
    ".#..A.",
    "....#.",
    ".#....",
    "...#..",
    "B.....",
]
HARDWARE_REGIONS = [
    "aabbcc",
    "a#bbcc",
    "aabb#c",
    "d#eeff",
    "ddd#ff",
    "ddeeff",
]
HARDWARE_LEGEND = {"a": "nw", "b": "n", "c": "ne", "d": "sw", "e": "s", "f": "se"}


def hardware(belief: str = "joint") -> DomainSpec:
    g = grid_map("hardware", HARDWARE, 1.0)
    regs = regions_from(HARDWARE_REGIONS, HARDWARE_LEGEND)
    obs = (Obstacle("a1_left", start=(5, 3)), Obstacle("a1_right", start=(0, 5)))
    return DomainSpec(g, regs, obs, Sensor(2, "chebyshev", True), Task(("A", "B"), belief))


# --- Sec. IX-E: pick and place, stairs up to a platform -------------------------------------------
PICK_PLACE = [
    "###..D",
    "###^##",
    "...^..",
    "P.....",
    "...#..",
    "S.#...",
]
PICK_PLACE_REGIONS = [
    "###uuu",
    "###u##",
    "aaauee",
    "bbbbee",
    "bcc#ff",
    "cc#fff",
]
PICK_PLACE_LEGEND = {
    "u": "upstairs",
    "a": "hall_north",
    "b": "shelf",
    "c": "corner",
    "e": "east_north",
    "f": "east_south",
}


def pick_place(belief: str = "individual") -> DomainSpec:
    heights = {(0, 3): 0.6, (0, 4): 0.6, (0, 5): 0.6, (1, 3): 0.4, (2, 3): 0.2}
    g = grid_map("pick_place", PICK_PLACE, 1.0, heights=heights)
    regs = regions_from(PICK_PLACE_REGIONS, PICK_PLACE_LEGEND)
    up = frozenset({(0, 3), (0, 4), (0, 5), (1, 3), (2, 3)})
    obs = (Obstacle("porter", start=(4, 5), forbidden=up),)
    return DomainSpec(g, regs, obs, Sensor(2, "chebyshev", True), Task(("P", "D"), belief))


SCENARIOS = {
    "nav_two_rooms": lambda: two_rooms(1),
    "nav_two_rooms_2obs": lambda: two_rooms(2, "individual"),
    "nav_two_rooms_2obs_joint": lambda: two_rooms(2, "joint"),
    "nav_occlusion": lambda: occlusion("individual"),
    "nav_occlusion_nobelief": lambda: occlusion("none"),
    "nav_hardware": lambda: hardware("joint"),
    "nav_pick_place": lambda: pick_place("individual"),
}
