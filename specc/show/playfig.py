"""A play on the map as frames (the paper's Figs. 10 and 16): the robot with its heading and
the move it committed to, each visible obstacle, and for an obstacle out of sight the cells its
belief allows, shaded; the sensor's view lightly tinted.

``frames(play, domain, lay)`` draws up to ``max_frames`` steps of a ``specc.analysis.plays.Play``
of a navigation game on one figure, a panel per step (a lasso's loop marked in the titles).
"""

from __future__ import annotations

from specc.analysis.names import hidden_cells
from specc.show.mapfig import (
    OBSTACLE,
    REGION_COLOURS,
    VIEW,
    draw_map,
    draw_robot,
    panel_grid,
    shade_cells,
)


def draw_step(ax, play, k, domain, lay, title=""):
    game = play.game
    st = play.states[k]
    draw_map(ax, domain, title, heights=False)
    p = st["robot"]
    shade_cells(ax, [lay.cells[i] for i in lay.vis[p]], VIEW, alpha=0.18)
    actions = game.variable("action").type.values
    headings = game.variable("heading").type.values
    for i, o in enumerate(game.meta.get("obstacles", [])):
        v = o["variable"]
        code = st.get(v)
        if code is None:
            continue
        if code == o["not_visible"]:
            colour = REGION_COLOURS[(i + 5) % len(REGION_COLOURS)]
            shade_cells(ax, hidden_cells(game, st, lay, i), colour, alpha=0.55, hatch="xx")
        else:
            r, c = o["cells"][code]
            ax.plot([c], [r], marker="s", ms=11, color=OBSTACLE, zorder=5)
            ax.text(
                c, r, o["name"][0], ha="center", va="center", fontsize=6, color="white", zorder=6
            )
    draw_robot(ax, lay.cells[p], headings[st["heading"]], actions[st["action"]])


def frames(play, domain, lay, max_frames: int = 12, cols: int = 4):
    """The play's first steps, one panel each (a long play: its first ``max_frames``)."""

    g = domain.map
    n = min(len(play.states), max_frames)
    w = max(2.2, 0.32 * g.cols + 0.5)
    h = max(1.8, 0.32 * g.rows + 0.8)
    fig, axes = panel_grid(n, cols, w, h)
    goals = [name for name, _ in g.goals]
    for k, ax in zip(range(n), axes.flat):
        st = play.states[k]
        t = f"step {k}"
        if play.loop is not None and k >= play.loop:
            t += " (loop)"
        if "next_goal" in st and goals:
            t += f", next goal {goals[st['next_goal']]}"
        draw_step(ax, play, k, domain, lay, t)
    fig.tight_layout()
    return fig
