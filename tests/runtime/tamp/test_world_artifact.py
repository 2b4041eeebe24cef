"""world.json against the compiler's own domain code (the oracle), and the runtime's reader.

The runtime never imports the compiler; here the compiler checks what it wrote for it: the
visibility table against the brute-force line of sight, the obstacles' moves against a BFS of
their own, the fine model and entry contract against the locomotion stage, the value tables
against the games' metadata.
"""

import json
from collections import deque

import pytest
from tamp_helpers import ROOT, SPECS

from runtime.errors import RuntimeFault
from runtime.tamp.world import load_world
from specc.domain.model import DELTAS
from specc.domain.navigation import layout
from specc.domain.visibility import in_range, line_of_sight_brute
from specc.emit.values import value_table
from specc.emit.world import world_document, world_files
from specc.locomotion.compose import entry_contract, game_keys
from specc.locomotion.model import build_model
from specc.pipeline import load_games, parse_domain

SPEC = SPECS / "tamp_small.spec"


@pytest.fixture(scope="module")
def compiled():
    domain = parse_domain(str(SPEC))
    games = load_games(str(SPEC))
    doc = world_document(domain, games, source_name=SPEC.name, source_sha256="0" * 64)
    return domain, games, doc


def test_compile_writes_world_json_and_lists_it(compiled):
    """specc compile writes world.json beside the strategies and lists it in report.json, so
    the stale check covers it; generated/tamp_small is such a folder."""
    d = ROOT / "generated" / "tamp_small"
    have = (d / "world.json").read_bytes()
    assert world_files(str(SPEC), compiled[1])["world.json"] == have
    rep = json.loads((d / "report.json").read_text())
    assert rep["files"]["world.json"]["bytes"] == len(have)


def test_visibility_table_is_the_brute_force_line_of_sight(compiled):
    domain, _games, doc = compiled
    ob = doc["observation"]
    cells = [tuple(c) for c in ob["cells"]]
    s = domain.sensor
    for p, vis in zip(cells, ob["visible"]):
        want = {
            j
            for j, q in enumerate(cells)
            if in_range(p, q, s.range, s.metric)
            and (not s.occlusion or line_of_sight_brute(p, q, domain.map.static))
        }
        assert set(vis) == want, p


def test_obstacle_moves_are_one_turn_of_their_neighbourhood(compiled):
    domain, _games, doc = compiled
    cells = [tuple(c) for c in doc["observation"]["cells"]]
    index = {c: i for i, c in enumerate(cells)}
    for ob, spec in zip(doc["obstacles"], domain.obstacles):
        allowed = {index[c] for c in cells if c not in spec.forbidden}
        assert set(ob["allowed"]) == allowed
        steps = (
            list(DELTAS.values())
            if spec.neighbourhood == 4
            else [(a, b) for a in (-1, 0, 1) for b in (-1, 0, 1) if (a, b) != (0, 0)]
        )
        for x in allowed:
            seen, q = {x}, deque([(x, 0)])
            while q:
                y, d = q.popleft()
                if d < spec.speed:
                    for dr, dc in steps:
                        z = index.get((cells[y][0] + dr, cells[y][1] + dc))
                        if z in allowed and z not in seen:
                            seen.add(z)
                            q.append((z, d + 1))
            assert set(ob["reach"][str(x)]) == seen


def test_fine_model_and_entry_contract_are_the_locomotion_stage(compiled):
    domain, games, doc = compiled
    m = build_model(domain.locomotion, domain.map.cell_size)
    # the games a robot gets: every move whose game wins inside the shared contract (no U-turn
    # game wins with tamp_small's robot, so the navigation game bars reversals)
    keys = [k for k in game_keys(domain, m) if k[0] != "back"]
    E, _ = entry_contract(m, keys=keys)
    assert not entry_contract(
        build_model(domain.locomotion, domain.map.cell_size), keys=game_keys(domain, m)
    )[0]
    assert doc["navigation"]["barred_moves"] == [["back", 0.0]]
    kern = doc["fine"]["lateral_kernel"]
    assert kern["v_start"] > 0 and kern["library"]
    f = doc["fine"]
    assert (f["N"], f["headings"], f["margin"]) == (m.N, m.H, m.margin)
    assert f["cell_m"] == pytest.approx(domain.map.cell_size / m.N)
    assert {tuple(s) for s in f["entry_states"]} == set(E)
    for k in range(m.H):
        assert tuple(f["unit"][k]) == m.unit[k]
        for i in range(len(m.step_lengths)):
            assert tuple(f["nominal"][k][i]) == m.nominal[(k, i)]
    served = [(g["turn"], g["dz_exit"]) for g in doc["action_games"]]
    assert served == [(t, dz) for t, dz in keys]
    assert [g["game"] for g in doc["action_games"]] == [g.name for g in games[1:]]


def test_value_tables_decode_every_variable(compiled):
    domain, games, doc = compiled
    lay = layout(domain)
    nav = {e["name"]: e for e in doc["values"][games[0].name]["variables"]}
    assert [tuple(c) for c in nav["robot"]["values"]] == lay.cells
    ob = nav["obs_bot"]
    assert ob["values"][ob["not_visible"] - ob["lo"]] is None
    assert [tuple(c) for c in ob["values"][:-1]] == [
        lay.cells[x] for x in sorted(lay.obstacles[0].allowed)
    ]
    bits = {e["name"]: e for e in nav.values() if e["meaning"] == "belief"}
    assert bits and all(e["obstacle"] == "bot" for e in bits.values())
    assert {e["region"] for e in bits.values()} <= set(lay.region_names)
    for g in games[1:]:
        act = {e["name"]: e for e in value_table(g)["variables"]}
        assert act["d"]["values"] == list(domain.locomotion.step_lengths)
        assert act["dz"]["values"] == list(domain.locomotion.step_heights)
        assert [v / 22.5 for v in act["dth"]["values"]] == [-1, 0, 1]
        assert act["tnd"]["labels"] == ["nominal", "forward", "backward"]
    # every variable of every game has one meaning per value of its domain
    for table in doc["values"].values():
        for e in table["variables"]:
            assert len(e["values"]) == e["hi"] - e["lo"] + 1, e["name"]


def test_world_json_is_deterministic_and_names_its_spec(compiled):
    a = world_files(str(SPEC), compiled[1])["world.json"]
    b = world_files(str(SPEC), load_games(str(SPEC)))["world.json"]
    assert a == b
    doc = json.loads(a)
    assert doc["format"] == "specc-world" and doc["version"] == 1
    assert len(doc["source_sha256"]) == 64 and doc["source"] == "tamp_small.spec"
    assert b"/work/" not in a and b"/tmp/" not in a


def test_runtime_reads_what_the_compiler_wrote(small_dir):
    w = load_world(small_dir / "world.json")
    assert (w.rows, w.cols, w.L) == (4, 5, 2.7)
    assert w.fine.c * w.fine.N == pytest.approx(w.L)
    assert w.start == (2, 0) and set(w.goals) == {"A", "B"}
    # the cell geometry: corners tile the map, cell_of inverts centre
    for c in w.cells:
        assert w.cell_of(*w.centre(c)) == c


@pytest.mark.parametrize(
    "edit, code",
    [
        (lambda d: d.update(version=2), "RT0204"),
        (lambda d: d.update(format="other"), "RT0204"),
        (lambda d: d["map"].pop("cell_size"), "RT0204"),
        (lambda d: d["fine"].update(N=17), "RT0204"),  # fine cells no longer tile the map
    ],
)
def test_load_world_refuses_bad_files(small_dir, tmp_path, edit, code):
    doc = json.loads((small_dir / "world.json").read_text())
    edit(doc)
    p = tmp_path / "world.json"
    p.write_text(json.dumps(doc))
    with pytest.raises(RuntimeFault) as e:
        load_world(p)
    assert e.value.code == code


def test_load_world_missing_and_unreadable(tmp_path):
    with pytest.raises(RuntimeFault) as e:
        load_world(tmp_path / "world.json")
    assert e.value.code == "RT0201"
    (tmp_path / "world.json").write_text("{not json")
    with pytest.raises(RuntimeFault) as e:
        load_world(tmp_path / "world.json")
    assert e.value.code == "RT0204"
