"""Observation and belief against the navigation stage's own reference (the oracle): the
runtime's BeliefTracker (written from world.json) equals specc.domain.navigation.BeliefTracker
on random plays, the observation codes equal the visibility function and the game's
numbering, and the belief the strategy books always contains the hidden obstacle."""

import random

import pytest
from tamp_helpers import SPECS

from runtime.tamp.observe import BeliefTracker, Observer
from runtime.tamp.world import load_world
from specc.domain.navigation import BeliefTracker as RefTracker
from specc.domain.navigation import layout
from specc.domain.visibility import visible
from specc.emit.world import world_files
from specc.pipeline import parse_domain

TWO = SPECS / "tamp_small.spec"


def _world(spec_text_or_path, tmp_path):
    p = spec_text_or_path
    if isinstance(p, str):
        p = tmp_path / "scene.spec"
        p.write_text(spec_text_or_path)
    (tmp_path / "world.json").write_bytes(world_files(str(p))["world.json"])
    return parse_domain(str(p)), load_world(tmp_path / "world.json")


def _joint_text(belief):
    s = TWO.read_text().replace("spec tamp_small;", "spec joint_scene;")
    s = s.replace("belief individual;", f"belief {belief};")
    return s.replace(
        "sensor {", "obstacle cart {\n  start (3, 0);\n  speed 1;\n  moves 8;\n}\n\nsensor {"
    )


@pytest.fixture(
    scope="module",
    params=["small", "occlusion", "joint", "individual2"],
)
def scene(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp(request.param)
    if request.param == "small":
        return _world(SPECS / "tamp_small.spec", tmp)
    if request.param == "occlusion":
        return _world(SPECS / "tamp_occlusion.spec", tmp)
    return _world(_joint_text("joint" if request.param == "joint" else "individual"), tmp)


def test_observation_is_the_visibility_function(scene):
    domain, w = scene
    obs = Observer(w)
    lay = layout(domain)
    rng = random.Random(1)
    for _ in range(200):
        p = rng.choice(sorted(w.robot_cells))
        true = [rng.choice(sorted(o.allowed)) for o in w.obstacles]
        seen = obs.observe(p, true)
        for v in obs.vars:
            c = true[v.obstacle]
            if visible(lay.cells[p], lay.cells[c], domain.map, domain.sensor):
                assert v.cell_of[seen[v.variable]] == c
            else:
                assert seen[v.variable] == v.not_visible


def test_belief_tracker_equals_the_navigation_stage(scene):
    domain, w = scene
    if w.belief == "none":
        pytest.skip("no belief to track")
    lay = layout(domain)
    ref = RefTracker(lay)
    mine = BeliefTracker(w)
    obs = Observer(w)
    rng = random.Random(7)
    for play in range(30):
        p = w.index[tuple(w.start)]
        cells = [w.index[tuple(o.start)] for o in w.obstacles]
        hidden = [not obs.sees(p, c) for c in cells]
        bits = mine.initial(p, hidden)
        for _ in range(40):
            a, c = rng.choice(sorted(w.moves[p].items()))
            standing = a == 4
            nxt = [
                rng.choice(
                    sorted(x for x in w.obstacles[i].reach[cells[i]] if not (standing and x == p))
                )
                for i in range(len(cells))
            ]
            if any(x == c for x in nxt):
                continue  # the strategy never lets that happen; the trackers need not agree on it
            hid_next = [not obs.sees(c, x) for x in nxt]
            now = [None if h else x for h, x in zip(hidden, cells)]
            new = mine.step(p, c, hidden, now, bits, hid_next)
            o_ref = [lay.nv if h else x for h, x in zip(hidden, cells)]
            o_ref2 = [lay.nv if h else x for h, x in zip(hid_next, nxt)]
            if w.belief == "joint":
                want = ref.step(p, a, o_ref, bits, o_ref2, list(range(len(cells))))
                assert new == want
            else:
                for i in range(len(cells)):
                    want = ref.step(p, a, o_ref, bits[i], o_ref2, [i])
                    assert new[i] == want, (play, i)
            # soundness: a hidden obstacle's true cell is in a believed region
            for i, x in enumerate(nxt):
                if hid_next[i]:
                    b = new if w.belief == "joint" else new[i]
                    regions = [r for r, bit in zip(w.region_names, b) if bit]
                    assert any(x in w.regions[r] for r in regions)
            p, cells, hidden, bits = c, nxt, hid_next, new


def test_believed_cells_decode_the_strategys_bits(scene):
    domain, w = scene
    obs = Observer(w)
    p = w.index[tuple(w.start)]
    cells = [w.index[tuple(o.start)] for o in w.obstacles]
    seen = obs.observe(p, cells)
    # every bit on: the believed cells of a hidden obstacle are all its hidden cells in regions
    outputs = {name: True for name in obs.bits}
    got = obs.believed_cells(p, outputs, seen)
    for v, cellset in zip(obs.vars, got):
        if seen[v.variable] == v.not_visible:
            hid = w.obstacles[v.obstacle].allowed - w.visible[p]
            assert cellset == hid  # the regions cover every cell an obstacle may be in
        else:
            assert cellset is None
