"""Visibility: the traversal implementation against an independent brute force on random maps.

The property tests draw their maps deterministically (hypothesis ``derandomize``, no example
database): every run checks the same maps, so a failure is reproduced by running again."""

from hypothesis import given, settings
from hypothesis import strategies as st

from specc.domain.model import GridMap, Sensor
from specc.domain.visibility import (
    in_range,
    line_of_sight,
    line_of_sight_brute,
    visible,
    visible_set,
)


@st.composite
def maps(draw):
    rows = draw(st.integers(2, 7))
    cols = draw(st.integers(2, 7))
    cells = [(r, c) for r in range(rows) for c in range(cols)]
    static = draw(st.sets(st.sampled_from(cells), max_size=len(cells) // 2))
    return rows, cols, frozenset(static)


@settings(max_examples=40, deadline=None, derandomize=True, database=None)
@given(maps())
def test_traversal_matches_brute_force(m):
    rows, cols, static = m
    free = [(r, c) for r in range(rows) for c in range(cols) if (r, c) not in static]
    for p in free:
        for q in free:
            assert line_of_sight(p, q, static) == line_of_sight_brute(p, q, static), (p, q)


def _sampled_blocked(p, q, static, n=4001):
    """Dense sampling: does some sample point lie strictly inside a static square?"""
    a = (p[0] + 0.5, p[1] + 0.5)
    b = (q[0] + 0.5, q[1] + 0.5)
    for i in range(n):
        t = i / (n - 1)
        x = a[0] + t * (b[0] - a[0])
        y = a[1] + t * (b[1] - a[1])
        cell = (int(x), int(y))
        if cell in static and cell not in (p, q) and x != int(x) and y != int(y):
            return True
    return False


@settings(max_examples=20, deadline=None, derandomize=True, database=None)
@given(maps())
def test_sampling_agrees_away_from_corner_cases(m):
    # Sampling can miss thin intersections and cannot see cracks, so it only implies blocking:
    # a sample inside a static interior means the exact rule blocks too.
    rows, cols, static = m
    free = [(r, c) for r in range(rows) for c in range(cols) if (r, c) not in static]
    for p in free[:6]:
        for q in free:
            if _sampled_blocked(p, q, static, n=401):
                assert not line_of_sight(p, q, static)


def test_known_cases():
    # A wall between (0,0) and (0,2) blocks; grazing a single corner does not; a diagonal crack does.
    assert not line_of_sight((0, 0), (0, 2), {(0, 1)})
    assert line_of_sight((0, 0), (1, 1), {(0, 1)})  # touches (0,1) only at a corner
    assert not line_of_sight((0, 0), (1, 1), {(0, 1), (1, 0)})  # crack between diagonal cells
    assert line_of_sight((0, 0), (2, 2), {(0, 1), (2, 1)})  # corners on different vertices
    assert not line_of_sight((0, 0), (2, 2), {(1, 1)})
    # Segment (0,0)->(1,2) passes through the interior of (0,1) and (1,1).
    assert not line_of_sight((0, 0), (1, 2), {(0, 1)})
    assert not line_of_sight((0, 0), (1, 2), {(1, 1)})
    assert line_of_sight((0, 0), (1, 2), {(1, 0)})


@settings(max_examples=80, deadline=None, derandomize=True, database=None)
@given(maps(), st.integers(1, 4), st.sampled_from(["chebyshev", "manhattan", "euclidean"]))
def test_self_and_neighbours_visible(m, rng, metric):
    rows, cols, static = m
    g = GridMap("m", rows, cols, static=static)
    s = Sensor(rng, metric)
    for p in g.free_cells():
        vs = visible_set(p, g, s)
        assert p in vs
        for d in ((0, 1), (1, 0), (0, -1), (-1, 0)):
            q = (p[0] + d[0], p[1] + d[1])
            if g.in_bounds(q) and q not in static:
                assert q in vs


def test_metrics():
    assert in_range((0, 0), (2, 2), 2, "chebyshev")
    assert not in_range((0, 0), (2, 2), 2, "manhattan")
    assert not in_range((0, 0), (2, 2), 2, "euclidean")
    assert in_range((0, 0), (1, 1), 2, "euclidean")
    g = GridMap("m", 3, 3)
    assert visible((0, 0), (2, 2), g, Sensor(2, "chebyshev"))
    assert not visible((0, 0), (2, 2), g, Sensor(3, "manhattan", occlusion=False))
    assert visible((0, 0), (1, 2), g, Sensor(3, "manhattan", occlusion=False))


def test_symmetric():
    import random

    rnd = random.Random(4)
    for _ in range(30):
        static = {(rnd.randrange(7), rnd.randrange(7)) for _ in range(12)}
        free = [(r, c) for r in range(7) for c in range(7) if (r, c) not in static]
        for p in free:
            for q in free:
                assert line_of_sight(p, q, static) == line_of_sight(q, p, static)
