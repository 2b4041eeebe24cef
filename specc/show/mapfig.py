"""Drawing a spec's map with matplotlib: the static cells, goals, stairs, heights, the start,
belief regions, each obstacle's allowed cells and the sensor's view from one cell.

``draw_map(ax, domain, ...)`` draws on one axes; ``overview(domain, view_from)`` makes the
figure of ``specc show``: the map, the belief regions, one panel per obstacle and the sensor's
view. Cells are squares with row 0 at the top (as the grid is written), labelled by column and
row so a reader can find ``(row, col)``.
"""

from __future__ import annotations

from specc.domain.model import DomainSpec

# colours (colour-blind-safe palette by Okabe and Ito), reused by the play frames
WALL = "#3a3a3a"
FREE = "#ffffff"
GRIDLINE = "#b0b0b0"
GOAL = "#009e73"
START = "#0072b2"
STAIRS = "#e69f00"
FORBIDDEN = "#cc79a7"
OBSTACLE = "#d55e00"
VIEW = "#56b4e9"
REGION_COLOURS = ["#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00", "#cc79a7"]
_ARROW = {"N": (0, -0.32), "S": (0, 0.32), "E": (0.32, 0), "W": (-0.32, 0)}


def _square(ax, r, c, **kw):
    from matplotlib.patches import Rectangle

    ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, **kw))


def draw_map(ax, domain: DomainSpec, title: str = "", heights: bool = True, labels: bool = True):
    """The map: free and static cells, heights (grey shading with the value), stairs (arrow
    towards their up direction), forbidden cells, goals and the start."""
    g = domain.map
    hmax = max((abs(h) for _, h in g.heights), default=0.0) or 1.0
    hts = dict(g.heights)
    for r in range(g.rows):
        for c in range(g.cols):
            if (r, c) in g.static:
                _square(ax, r, c, facecolor=WALL, edgecolor=WALL)
                continue
            h = hts.get((r, c), 0.0)
            shade = 1.0 - 0.22 * abs(h) / hmax if heights else 1.0
            _square(ax, r, c, facecolor=(shade, shade, shade), edgecolor=GRIDLINE, lw=0.5)
            if heights and h:
                ax.text(
                    c + 0.42,
                    r + 0.42,
                    f"{h:g}",
                    ha="right",
                    va="bottom",
                    fontsize=5.5,
                    color="#555555",
                )
    for r, c in sorted(g.forbidden):
        _square(ax, r, c, facecolor="none", edgecolor=FORBIDDEN, hatch="////", lw=0)
    for (r, c), d in sorted(g.stairs):
        dx, dy = _ARROW[d]
        _square(ax, r, c, facecolor="none", edgecolor=STAIRS, lw=1.5)
        ax.annotate(
            "",
            xy=(c + dx, r + dy),
            xytext=(c - dx, r - dy),
            arrowprops=dict(arrowstyle="-|>", color=STAIRS, lw=1.2),
        )
    if labels:
        for name, cells in g.goals:
            for r, c in sorted(cells):
                ax.text(
                    c, r, name, ha="center", va="center", fontsize=9, fontweight="bold", color=GOAL
                )
        if g.start is not None:
            r, c = g.start
            ax.text(c, r, "S", ha="center", va="center", fontsize=9, fontweight="bold", color=START)
    _frame(ax, g, title)


def _frame(ax, g, title):
    ax.set_xlim(-0.5, g.cols - 0.5)
    ax.set_ylim(g.rows - 0.5, -0.5)
    ax.set_aspect("equal")
    ax.set_xticks(range(g.cols))
    ax.set_yticks(range(g.rows))
    ax.tick_params(labelsize=6, length=0, pad=1)
    ax.xaxis.tick_top()
    for s in ax.spines.values():
        s.set_visible(False)
    if title:
        ax.set_title(title, fontsize=8, pad=10)


def shade_cells(ax, cells, colour, alpha=0.35, hatch=None):
    for r, c in sorted(cells):
        if hatch:
            _square(ax, r, c, facecolor="none", edgecolor=colour, hatch=hatch, lw=0, alpha=alpha)
        else:
            _square(ax, r, c, facecolor=colour, edgecolor="none", alpha=alpha)


def draw_regions(ax, domain: DomainSpec):
    """Belief regions as tinted cells with their names (Sec. VI-E)."""
    draw_map(ax, domain, "belief regions", heights=False, labels=False)
    regs = domain.regions
    if regs is None:
        return
    for k, (name, cells) in enumerate(zip(regs.names, regs.cells)):
        colour = REGION_COLOURS[k % len(REGION_COLOURS)]
        shade_cells(ax, cells, colour, alpha=0.45)
        if cells:
            r = sum(c[0] for c in cells) / len(cells)
            c = sum(c[1] for c in cells) / len(cells)
            ax.text(
                c,
                r,
                name,
                ha="center",
                va="center",
                fontsize=6,
                color="black",
                bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8),
            )


def draw_obstacle(ax, domain: DomainSpec, ob):
    """One obstacle's allowed cells (tinted), its forbidden ones left white, its start."""
    g = domain.map
    draw_map(
        ax,
        domain,
        f"obstacle {ob.name}: allowed cells (speed {ob.speed}, moves {ob.neighbourhood})",
        heights=False,
        labels=False,
    )
    allowed = [c for c in g.free_cells() if c not in ob.forbidden]
    shade_cells(ax, allowed, OBSTACLE, alpha=0.3)
    if ob.start is not None:
        r, c = ob.start
        ax.plot([c], [r], marker="s", ms=9, color=OBSTACLE)


def draw_view(ax, domain: DomainSpec, cell):
    """The cells the sensor sees from ``cell`` (with occlusion by static cells)."""
    from specc.domain.visibility import visible_set

    s = domain.sensor
    draw_map(
        ax,
        domain,
        f"sensor view from {cell} (range {s.range}, {s.metric}, occlusion {'on' if s.occlusion else 'off'})",
        heights=False,
        labels=False,
    )
    shade_cells(ax, visible_set(cell, domain.map, s), VIEW, alpha=0.45)
    draw_robot(ax, cell, None)


def legend(fig):
    """What the map's colours mean, along the bottom of the figure."""
    from matplotlib.patches import Patch

    items = [
        Patch(facecolor=WALL, label="static obstacle"),
        Patch(facecolor=(0.8, 0.8, 0.8), edgecolor=GRIDLINE, label="height (m)"),
        Patch(facecolor="none", edgecolor=STAIRS, lw=1.5, label="stairs (arrow: up)"),
        Patch(facecolor="none", edgecolor=FORBIDDEN, hatch="////", label="forbidden to the robot"),
    ]
    fig.legend(handles=items, loc="lower center", ncol=len(items), fontsize=7, frameon=False)


def draw_robot(ax, cell, heading, action=None):
    r, c = cell
    ax.plot([c], [r], marker="o", ms=10, color=START, zorder=5)
    if heading in _ARROW:
        dx, dy = _ARROW[heading]
        ax.annotate(
            "",
            xy=(c + dx, r + dy),
            xytext=(c, r),
            arrowprops=dict(arrowstyle="-|>", color="white", lw=1.2),
            zorder=6,
        )
    if action in _ARROW:
        dx, dy = _ARROW[action]
        ax.annotate(
            "",
            xy=(c + 2.4 * dx, r + 2.4 * dy),
            xytext=(c + 1.1 * dx, r + 1.1 * dy),
            arrowprops=dict(arrowstyle="-|>", color=START, lw=1.5, ls="--"),
            zorder=6,
        )


def panel_grid(n: int, cols: int, w: float, h: float):
    """A figure of ``n`` panels of ``w`` x ``h`` inches, ``cols`` to a row; the spare ones off."""
    import matplotlib.pyplot as plt

    cols = min(cols, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(w * cols, h * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.axis("off")
    return fig, axes


def overview(domain: DomainSpec, view_from=None):
    """The figure of ``specc show``: map, regions, each obstacle, the sensor's view."""

    g = domain.map
    panels = ["map"]
    if domain.regions is not None:
        panels.append("regions")
    panels += [("obstacle", ob) for ob in domain.obstacles]
    if domain.sensor is not None:
        panels.append("view")
    n = len(panels)
    w = max(3.0, 0.42 * g.cols + 0.8)
    h = max(2.4, 0.42 * g.rows + 0.9)
    fig, axes = panel_grid(n, 2, w, h)
    cell = view_from or g.start or g.free_cells()[0]
    for ax, p in zip(axes.flat, panels):
        if p == "map":
            draw_map(ax, domain, f"map {g.name} ({g.rows} x {g.cols} cells of {g.cell_size:g} m)")
        elif p == "regions":
            draw_regions(ax, domain)
        elif p == "view":
            draw_view(ax, domain, tuple(cell))
        else:
            draw_obstacle(ax, domain, p[1])
    legend(fig)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    return fig
