"""Example plays in source names: the environment's winning moves of an unrealizable spec (a
counterplay), and plays of a strategy.

A play is a finite sequence of states, either ending in a state where the system has no legal
move (the environment wins by safety) or a lasso: its last state moves back to an earlier one
and the play repeats that loop forever.

``counterplay(result, ...)`` follows the engine's explicit counterstrategy. The environment's
moves are the counterstrategy's; the system's answers (the counterstrategy keeps them all) are
chosen to show the system *trying*: on a map, the robot commits to the move towards the goal
that is due (shortest path on the map's moves, or, where no path exists, the cell nearest to the
goal), never to one after which it would have no move left; elsewhere it prefers states it has
not been in. Ties go to the smallest values, so the play is deterministic.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from specc.analysis.names import state_fields
from specc.ir import ExplicitStrategy, Game

MAX_STEPS = 400


@dataclass
class Play:
    game: Game
    kind: str  # "counterplay" | "play" | "blocking"
    states: list  # dict variable name -> source-level integer, one per step
    loop: int | None  # the step the last one moves back to; None: the play ends (dead end)
    notes: dict = field(default_factory=dict)  # step -> remark
    goal: int | None = None  # the system liveness the environment keeps from holding

    def fields(self, k: int) -> list[tuple[str, str]]:
        return state_fields(self.game, self.states[k])

    def text(self, changes_only: bool = True) -> str:
        """One line per step, ``name=value`` for the values that changed since the previous
        step (all of them at step 0)."""
        lines = []
        prev: dict = {}
        for k in range(len(self.states)):
            cur = dict(self.fields(k))
            shown = [
                (n, t) for n, t in cur.items() if not changes_only or k == 0 or prev.get(n) != t
            ]
            body = "  ".join(
                f"{n}={t}" if not n.startswith("belief") else f"{n}: {t}" for n, t in shown
            )
            mark = "->" if self.loop is not None and k == self.loop else "  "
            line = f"{mark}{k:4d}  {body or '(no change)'}"
            if k in self.notes:
                line += f"   <- {self.notes[k]}"
            lines.append(line)
            prev = cur
        if self.loop is not None:
            lines.append(f"        then back to step {self.loop} (marked ->), forever")
        else:
            lines.append("        the play ends here")
        return "\n".join(lines) + "\n"

    def to_json(self) -> dict:
        return {
            "kind": self.kind,
            "loop": self.loop,
            "goal": self.goal,
            "steps": [
                {
                    "step": k,
                    "values": dict(self.fields(k)),
                    **({"note": self.notes[k]} if k in self.notes else {}),
                }
                for k in range(len(self.states))
            ],
        }


def _state(strat: ExplicitStrategy, node) -> dict:
    d = {v.name: x for v, x in zip(strat.inputs, node.inputs)}
    d.update({v.name: x for v, x in zip(strat.outputs, node.outputs)})
    return d


class MapDistance:
    """Robot-move distance on a navigation map, towards the cells of one goal."""

    def __init__(self, game: Game, lay):
        self.lay = lay
        self.goals = [set(cs) for _, cs in lay.goals]
        self._dist: dict = {}

    def dist(self, goal: int, cell: int) -> tuple:
        if goal is None or not 0 <= goal < len(self.goals):
            return (0, 0)
        if goal not in self._dist:
            self._dist[goal] = self._bfs(self.goals[goal])
        d = self._dist[goal].get(cell)
        if d is not None:
            return (0, d)
        r, c = self.lay.cells[cell]
        near = min(
            abs(r - self.lay.cells[g][0]) + abs(c - self.lay.cells[g][1]) for g in self.goals[goal]
        )
        return (1, near)

    def _bfs(self, targets) -> dict:
        back: dict = {}
        for p, m in self.lay.moves.items():
            for q in m.values():
                back.setdefault(q, set()).add(p)
        dist = {t: 0 for t in targets}
        todo = deque(targets)
        while todo:
            q = todo.popleft()
            for p in back.get(q, ()):
                if p not in dist:
                    dist[p] = dist[q] + 1
                    todo.append(p)
        return dist


def counterplay(strat: ExplicitStrategy, game: Game, lay=None) -> Play:
    """A play of the counterstrategy ``strat`` (module docstring); ``lay``: the navigation
    layout (``specc.domain.navigation.layout``) of a map spec, for the robot's heuristic."""
    md = MapDistance(game, lay) if lay is not None else None
    n_nav_goals = len(lay.goals) if lay is not None else 0

    def key(node, seen):
        st = _state(strat, node)
        d = (0, 0)
        if md is not None and "robot" in st:
            # the robot's cell is forced by the move it committed to; what the system picks is
            # the next move, so the heuristic looks at the cell that move leads to
            goal = st.get("next_goal", node.goal if n_nav_goals == 1 else None)
            cell = lay.moves[st["robot"]].get(st.get("action"), st["robot"])
            d = md.dist(goal, cell)
        # a move after which the system has none left loses at once: shown only if all do
        return (not node.successors, d, node.id in seen, node.outputs, node.id)

    nodes = strat.nodes
    seen: dict = {}
    path: list = []
    cur = min((nodes[i] for i in strat.initial), key=lambda n: key(n, seen))
    loop = None
    while True:
        seen[cur.id] = len(path)
        path.append(cur)
        if not cur.successors or len(path) >= MAX_STEPS:
            break
        nxt = min((nodes[i] for i in cur.successors), key=lambda n: key(n, seen))
        if nxt.id in seen:
            loop = seen[nxt.id]
            break
        cur = nxt
    play = Play(game, "counterplay", [_state(strat, n) for n in path], loop, goal=path[-1].goal)
    if loop is None and not path[-1].successors:
        play.notes[len(path) - 1] = "the system has no move its guarantees allow"
    elif loop is None:
        play.notes[len(path) - 1] = f"(cut after {MAX_STEPS} steps)"
    return play


def strategy_play(strat: ExplicitStrategy, game: Game) -> Play:
    """A play of the strategy ``strat``: the environment takes, at each step, the first of its
    moves (in the table's order) that leads to a node not visited yet, else the first move; the
    play ends when it returns to a node (a lasso)."""
    nodes = strat.nodes
    seen: dict = {}
    path: list = []
    cur = nodes[strat.initial[0]]
    loop = None
    while len(path) < MAX_STEPS:
        seen[cur.id] = len(path)
        path.append(cur)
        if not cur.successors:
            break
        nxt = next((nodes[i] for i in cur.successors if i not in seen), nodes[cur.successors[0]])
        if nxt.id in seen:
            loop = seen[nxt.id]
            break
        cur = nxt
    return Play(game, "play", [_state(strat, n) for n in path], loop)
