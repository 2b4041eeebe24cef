"""Pictures of maps and plays: written as PNG and SVG, byte-identical from run to run, and
showing what the map says (checked on the pixels: static cells dark, the sensor's view tinted
exactly on the visible cells)."""

import matplotlib

matplotlib.use("Agg")

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from specc.domain.navigation import layout  # noqa: E402
from specc.domain.visibility import visible_set  # noqa: E402
from specc.pipeline import parse_domain  # noqa: E402
from specc.show.mapfig import WALL, draw_view, overview  # noqa: E402
from specc.show.save import save  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
SPEC = ROOT / "specs" / "nav_two_rooms.spec"


def test_overview_is_deterministic_png_and_svg(tmp_path):
    domain = parse_domain(str(ROOT / "examples" / "04_two_rooms.spec"))
    a = save(overview(domain), tmp_path / "a")
    b = save(overview(domain), tmp_path / "b")
    assert [p.suffix for p in a] == [".png", ".svg"]
    for x, y in zip(a, b):
        assert x.read_bytes() == y.read_bytes()
    svg = a[1].read_text()
    assert "<dc:date>" not in svg and "matplotlib" not in svg.split("<svg", 1)[0].lower()
    assert a[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _cell_colours(fig, ax, g):
    """The RGB colour at the centre of each cell, read from the rendered canvas."""
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].astype(int)
    h = img.shape[0]
    out = {}
    for r in range(g.rows):
        for c in range(g.cols):
            x, y = ax.transData.transform((c + 0.3, r + 0.3))
            out[(r, c)] = img[int(round(h - y)), int(round(x))]
    return out


def _rgb(hex_):
    return np.array([int(hex_[k : k + 2], 16) for k in (1, 3, 5)])


def test_view_panel_tints_exactly_the_visible_cells():
    import matplotlib.pyplot as plt

    domain = parse_domain(str(SPEC))
    g = domain.map
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    cell = (2, 3)
    draw_view(ax, domain, cell)
    cols = _cell_colours(fig, ax, g)
    seen = visible_set(cell, g, domain.sensor)
    wall = _rgb(WALL)
    for rc, rgb in cols.items():
        if rc in g.static:
            assert np.abs(rgb - wall).max() < 40, rc
        elif rc in seen:
            assert rgb[2] > rgb[0] + 20, rc  # tinted blue
        else:
            assert rgb.min() > 230, rc  # white
    assert (2, 4) in seen and (0, 0) not in seen
    plt.close(fig)


def test_play_frames_shade_the_hidden_obstacles_belief(tmp_path):
    from specc.analysis.names import hidden_cells
    from specc.analysis.plays import Play
    from specc.pipeline import load_games
    from specc.show.playfig import frames

    domain = parse_domain(str(SPEC))
    lay = layout(domain)
    game = load_games(str(SPEC))[0]
    names = [v.name for v in game.variables]
    start = lay.robot_start
    state = {n: 0 for n in names}
    state.update(robot=start, action=4, obs_cart=game.meta["obstacles"][0]["not_visible"])
    state["belief_cart_right_north"] = 1
    play = Play(game, "play", [state], None)
    hidden = hidden_cells(game, state, lay, 0)
    north = {tuple(c) for c in game.meta["regions"]["right_north"]}
    assert hidden == north - {lay.cells[i] for i in lay.vis[start]}
    paths = save(frames(play, domain, lay), tmp_path / "f", formats=("png",))
    assert paths[0].stat().st_size > 1000
