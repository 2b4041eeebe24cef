"""Pictures of a run: the top-down map with the CoM path, footholds and obstacle paths (Fig. 14),
belief snapshots (Figs. 10 and 16), and waypoint tracking (Fig. 15). Matplotlib, Agg backend."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

META = {"Software": None}  # no version stamp: same run, same bytes


def _cells(ax, w, shade_heights=True):
    hmax = max((abs(h) for row in w.heights for h in row), default=0.0) or 1.0
    for r in range(w.rows):
        for c in range(w.cols):
            x, y = w.corner((r, c))
            if (r, c) in w.static:
                face = "#8b1a1a"
            elif (r, c) in w.forbidden:
                face = "#d9d9d9"
            else:
                h = w.height((r, c)) if shade_heights else 0.0
                g = 1.0 - 0.25 * abs(h) / hmax
                face = (g, g, 1.0) if h > 0 else (1.0, g, g) if h < 0 else "white"
            ax.add_patch(Rectangle((x, y - w.L), w.L, w.L, fc=face, ec="#888888", lw=0.6))
    for name, cells in w.goals.items():
        for r, c in cells:
            x, y = w.corner((r, c))
            ax.add_patch(Rectangle((x, y - w.L), w.L, w.L, fc="#9be39b", ec="#2a8a2a", lw=1.0))
            ax.text(x + 0.5 * w.L, y - 0.5 * w.L, name, ha="center", va="center", fontsize=9)
    arrows = {"N": (0, 1), "S": (0, -1), "E": (1, 0), "W": (-1, 0)}
    for (r, c), d in w.stairs.items():
        x, y = w.centre((r, c))
        dx, dy = arrows[d]
        ax.annotate(
            "",
            (x + 0.3 * w.L * dx, y + 0.3 * w.L * dy),
            (x - 0.3 * w.L * dx, y - 0.3 * w.L * dy),
            arrowprops={"arrowstyle": "->", "color": "#555555"},
        )
    ax.set_xlim(0, w.cols * w.L)
    ax.set_ylim(0, w.rows * w.L)
    ax.set_aspect("equal")


def draw_map(res, world, path: Path) -> None:
    tr = res.trace
    fig, ax = plt.subplots(figsize=(max(6, world.cols * 1.1), max(4, world.rows * 1.1)))
    _cells(ax, world)
    if tr.ticks:
        ax.plot([t[1] for t in tr.ticks], [t[2] for t in tr.ticks], "-", c="#1f5fbf", lw=1.0)
        n = len(tr.ticks[0][3])
        for i in range(n):
            xs = [t[3][i][0] for t in tr.ticks]
            ys = [t[3][i][1] for t in tr.ticks]
            ax.plot(xs, ys, "-", c="#e08a00", lw=0.8, alpha=0.8)
            ax.add_patch(Circle((xs[-1], ys[-1]), res.metrics["obstacle_radius_m"], fc="#e08a00"))
    for side, x, y, _z in tr.footholds:
        ax.plot(x, y, ".", ms=2.5, c="#c0392b" if side == "left" else "#2e86c1")
    m = res.metrics
    ax.set_title(
        f"{m['spec']}: {m['steps']} steps, {m['turns']} turns, {m['goals_reached']} goals, "
        f"{m['collisions']} collisions ({m['planner']} planner, {m['policy']} obstacles)",
        fontsize=9,
    )
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=META)
    plt.close(fig)


def _snapshot_turns(turns, k=6):
    hidden = [i for i, t in enumerate(turns) if any(b is not None for b in t["believed"])]
    pool = hidden if len(hidden) >= k else list(range(len(turns)))
    if len(pool) <= k:
        return pool
    return [pool[round(j * (len(pool) - 1) / (k - 1))] for j in range(k)]


def draw_belief(res, world, path: Path) -> None:
    """Fig. 16 style: visible cells white, hidden black, hidden cells the belief allows grey."""
    turns = res.trace.turns
    picks = _snapshot_turns(turns)
    if not picks:
        return
    cols = min(3, len(picks))
    rows = math.ceil(len(picks) / cols)
    fig, axes = plt.subplots(
        rows, cols, figsize=(cols * world.cols * 0.55 + 1, rows * world.rows * 0.55 + 1)
    )
    axes = [axes] if len(picks) == 1 else list(getattr(axes, "flat", axes))
    for ax, i in zip(axes, picks):
        _snapshot(ax, world, turns[i])
        ax.set_title(f"turn {i}, t = {turns[i]['t']:.1f} s", fontsize=8)
    for ax in axes[len(picks) :]:
        ax.axis("off")
    fig.suptitle(
        f"{res.metrics['spec']}: belief {world.belief} (grey: hidden cells the belief allows)",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=100, metadata=META)
    plt.close(fig)


def _snapshot(ax, world, t) -> None:
    """One navigation turn: visible cells white, hidden black, believed grey (Fig. 16)."""
    vis = set(t["visible"])
    believed = set()
    for b in t["believed"]:
        if b is not None:
            believed |= set(b)
    for j, (r, c) in enumerate(world.cells):
        x, y = world.corner((r, c))
        face = "white" if j in vis else ("#9a9a9a" if j in believed else "black")
        ax.add_patch(Rectangle((x, y - world.L), world.L, world.L, fc=face, ec="#666666"))
    for r, c in world.static:
        x, y = world.corner((r, c))
        ax.add_patch(Rectangle((x, y - world.L), world.L, world.L, fc="#b22222", ec="#666666"))
    for cells in world.goals.values():
        for r, c in cells:
            x, y = world.corner((r, c))
            ax.add_patch(
                Rectangle((x, y - world.L), world.L, world.L, fill=False, ec="#2a8a2a", lw=2)
            )
    rx, ry = world.centre(tuple(t["robot"]))
    ax.add_patch(Circle((rx, ry), 0.3 * world.L, fc="#1f5fbf"))
    for o in t["obstacles"]:
        ox, oy = world.centre(tuple(o))
        ax.add_patch(Circle((ox, oy), 0.25 * world.L, fc="#e08a00", ec="black"))
    ax.set_xlim(0, world.cols * world.L)
    ax.set_ylim(0, world.rows * world.L)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def draw_compare(results: list, names: list, path: Path) -> None:
    """Runs of the same scene side by side (Fig. 16 (a)/(b)): each at the first turn where the
    robots' cells differ, and each one's whole CoM path."""
    turns = [r.trace.turns for r in results]
    n = min(len(t) for t in turns)
    split = next((i for i in range(n) if len({tuple(t[i]["robot"]) for t in turns}) > 1), n - 1)
    fig, axes = plt.subplots(2, len(results), figsize=(5.5 * len(results), 9))
    for j, (res, name) in enumerate(zip(results, names)):
        w = res.world
        _snapshot(axes[0][j], w, res.trace.turns[split])
        axes[0][j].set_title(f"{name}: turn {split} (belief {w.belief})", fontsize=9)
        _cells(axes[1][j], w)
        tk = res.trace.ticks
        axes[1][j].plot([t[1] for t in tk], [t[2] for t in tk], "-", c="#1f5fbf", lw=1)
        m = res.metrics
        times = ", ".join(f"{g['goal']} {g['t']:.0f} s" for g in m["goal_events"][:4])
        axes[1][j].set_title(
            f"{name}: goals {times}; {m['stops']} stops, path {m['path_length_m']:.1f} m",
            fontsize=9,
        )
    fig.tight_layout()
    fig.savefig(path, dpi=100, metadata=META)
    plt.close(fig)


def draw_tracking(res, world, path: Path) -> None:
    """Fig. 15 style: the lateral waypoint-to-foot distance against b_safety per keyframe, the
    waypoint corrections, and a top-down zoom on the first correction (or tracking failure)."""
    kfs = res.trace.keyframes
    if not kfs:
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    k = list(range(len(kfs)))
    a1.plot(k, [kf.dy1 + kf.dy2 for kf in kfs], "-", lw=0.8, label="dy1 + dy2 (m)")
    a1.plot(k, [kf.v_apex_n for kf in kfs], "-", lw=0.8, label="v_apex,n (m/s)")
    a1.axhline(world.fine.b_safety, c="#5dade2", ls="--", lw=1, label="b_safety")
    cor = [i for i, kf in enumerate(kfs) if kf.corrected]
    bad = [i for i, kf in enumerate(kfs) if not kf.tracking_ok]
    a1.plot(bad, [kfs[i].dy1 + kfs[i].dy2 for i in bad], "x", c="#c0392b", label="Prop. V.1 fails")
    a1.plot(cor, [kfs[i].dy1 + kfs[i].dy2 for i in cor], "o", mfc="none", c="k", label="correction")
    a1.set_xlabel("keyframe")
    a1.set_ylim(-0.2, max(1.0, world.fine.b_safety * 1.5))
    a1.legend(fontsize=7, loc="upper right")
    focus = cor[0] if cor else (bad[0] if bad else 0)
    lo, hi = max(0, focus - 5), min(len(kfs), focus + 6)
    win = kfs[lo:hi]
    a2.plot(
        [kf.waypoint[0] for kf in win],
        [kf.waypoint[1] for kf in win],
        "s-",
        ms=4,
        c="#7d3c98",
        label="HL waypoints",
    )
    for kf in win:
        a2.add_patch(Circle(kf.waypoint, world.fine.b_safety, fill=False, ec="#aed6f1", lw=0.5))
    a2.plot(
        [kf.foothold[0] for kf in win],
        [kf.foothold[1] for kf in win],
        "o",
        ms=4,
        c="#2e86c1",
        label="footholds",
    )
    t0, t1 = (win[0].t - 1.0, win[-1].t) if win else (0, 0)
    pts = [t for t in res.trace.ticks if t0 <= t[0] <= t1]
    a2.plot([t[1] for t in pts], [t[2] for t in pts], "-", c="#1f5fbf", lw=1, label="CoM")
    for kf in win:
        if kf.corrected:
            a2.plot(*kf.waypoint, "o", ms=10, mfc="none", c="k")
    a2.set_aspect("equal")
    a2.legend(fontsize=7)
    a2.set_title(f"keyframes {lo}-{hi - 1} (circles: b_safety around the waypoint)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100, metadata=META)
    plt.close(fig)


def draw_all(res, out: Path) -> None:
    from runtime.tamp.world import World

    world: World = res.world
    out.mkdir(parents=True, exist_ok=True)
    draw_map(res, world, out / "map.png")
    draw_belief(res, world, out / "belief.png")
    draw_tracking(res, world, out / "tracking.png")
