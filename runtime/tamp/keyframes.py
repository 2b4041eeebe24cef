"""One coarse move, keyframe by keyframe: the action strategy, the phase-space planner, and the
fine state between them (Secs. V, VI-B, Fig. 15).

The fine state is the action game's environment ``e_HL``: the waypoint's fine cell, the fine
heading, the stance foot, the last executed step length and turn. The loop keeps it in absolute
terms (``FineState``); for the game in charge it is rotated into the canonical frame
(``runtime.tamp.frames``). At each keyframe:

1. the strategy's action ``(d, dtheta, dz)`` (its output for the current state) goes to the
   PSP, which plans the step with Algorithm 1 and checks lateral tracking (Proposition V.1);
2. when tracking fails on a step where the game allows a lateral waypoint transition (the
   first straight step after a turn), the waypoint shift goes to the game as that
   nondeterministic transition (``lat``): a waypoint correction;
3. the physics walks the step; the realised foothold moves the waypoint estimate, and the
   forward/backward transition (``tnd``) is the one whose fine cell is nearest to it;
4. the strategy steps on the new state (a refused input stops the run: it is an assumption
   violation). The PSP keeps its own waypoint line (``dy1`` is propagated by its plan, not
   re-anchored at the new fine cell's centre: ``PhaseSpacePlanner.set_waypoint`` exists for
   that but the loop does not call it), so the lateral offset the game sees through the fine
   cell and the one Proposition V.1 checks can drift apart over straight steps.
"""

from __future__ import annotations

import math
import operator
import time
from dataclasses import dataclass, replace
from itertools import islice
from typing import NamedTuple

from runtime.psp import ApexState, PhaseSpacePlanner
from runtime.strategy import StrategyError
from runtime.tamp.frames import canonical_maps, from_canonical, to_canonical
from runtime.tamp.world import DELTAS, OPPOSITE, World

INPUTS = ("h", "fx", "fy", "tnd", "lat", "st", "last_d", "last_turn")  # an action game's inputs
TND = ("nominal", "forward", "backward")
TND_SIGN = (0, 1, -1)
LAT = ("none", "left", "right")
LAT_SIGN = (0, -1, 1)
STANCE = ("left", "right")
CANONICAL_EXIT = {"straight": "N", "right": "E", "left": "W", "back": "S"}
LOOKAHEAD = 8  # Algorithm 1 samples, cheapest first, the lookahead tries before it settles


class ActionCodec:
    """An action game's integer values and what they mean, from its value table in world.json
    (step lengths in metres, heading changes in degrees, enum names), so the loop never
    assumes an encoding: the fine model's step-length index and turn units on one side, the
    strategy's values on the other."""

    def __init__(self, world: World, game: str):
        f = world.fine
        t = {e["name"]: e for e in world.values[game]["variables"]}

        def by_value(name):
            e = t[name]
            return {e["lo"] + k: v for k, v in enumerate(e["values"])}

        def index_of(x, xs, what):
            for i, y in enumerate(xs):
                if abs(x - y) < 1e-9:
                    return i
            raise ValueError(f"{game}: {what} {x} is not in the world's fine model")

        self.d_index = {v: index_of(m, f.step_lengths, "step") for v, m in by_value("d").items()}
        self.dz_m = by_value("dz")
        self.turn_units = {v: int(round(deg / f.g_deg)) for v, deg in by_value("dth").items()}
        self.last_d_value = {
            index_of(m, f.step_lengths, "step"): v for v, m in by_value("last_d").items()
        }
        self.last_turn_value = {
            int(round(deg / f.g_deg)): v for v, deg in by_value("last_turn").items()
        }
        self.enum = {
            n: {lab: t[n]["lo"] + k for k, lab in enumerate(t[n]["labels"])}
            for n in ("tnd", "lat", "st")
        }
        self._actions: dict = {}  # output names -> {output tuple: action} (the outputs recur)

    def inputs(self, fx, fy, h, tnd, lat, st, last_d, last_turn) -> dict:
        e = self.enum
        return {
            "h": h,
            "fx": fx,
            "fy": fy,
            "tnd": e["tnd"][TND[tnd]],
            "lat": e["lat"][LAT[lat]],
            "st": e["st"][STANCE[st]],
            "last_d": self.last_d_value[last_d],
            "last_turn": self.last_turn_value[last_turn],
        }

    def packer(self, order: tuple):
        """``inputs`` as a tuple in the strategy's input ``order``, by value-indexed tables:
        ``(fx, fy, h, tnd, lat, st, last_d, last_turn) -> tuple`` (canonical frame)."""
        e, ld, lt = self.enum, self.last_d_value, self.last_turn_value
        tnd = tuple(e["tnd"][x] for x in TND)
        lat = tuple(e["lat"][x] for x in LAT)
        st = tuple(e["st"][x] for x in STANCE)
        pick = operator.itemgetter(*(INPUTS.index(n) for n in order))

        def pack(fx, fy, h, t, la, s, d, u):
            return pick((h, fx, fy, tnd[t], lat[la], st[s], ld[d], lt[u]))

        return pack

    def action(self, named: dict) -> tuple:
        """(step-length index, turn units + clockwise, step height m) of an output."""
        return self.d_index[named["d"]], self.turn_units[named["dth"]], self.dz_m[named["dz"]]

    def decoded(self, names: tuple) -> dict:
        """The memo {output tuple: ``action``} of a strategy whose outputs are ``names``."""
        return self._actions.setdefault(names, {})

    def decode(self, names: tuple, out: tuple) -> tuple:
        """``action`` of the output tuple ``out`` of the variables ``names`` (memoised)."""
        memo = self.decoded(names)
        a = memo.get(out)
        if a is None:
            a = memo[out] = self.action(dict(zip(names, out)))
        return a


class FineState(NamedTuple):
    """The action game's state in absolute terms: fine cell ``(fx, fy)`` of coarse ``cell``
    (fx east, fy south), heading ``h`` (compass units), stance (0 left, 1 right), last step
    length index and last turn (units, + clockwise). A named tuple: one is built per keyframe."""

    cell: tuple
    fx: int
    fy: int
    h: int
    st: int
    last_d: int
    last_turn: int

    def canonical(self, world: World, entry: str):
        f = world.fine
        return to_canonical(f.N, f.H, entry, self.fx, self.fy, self.h)


class StopRun(Exception):
    """The run cannot go on; ``reason`` says why (an assumption violation, an action the ROM
    cannot execute, an input the strategy refuses)."""

    def __init__(self, reason: str, kind: str):
        super().__init__(reason)
        self.reason = reason
        self.kind = kind


def initial_fine_state(world: World, cell, entry: str, last_d: int = 0) -> FineState:
    """An entry state of ``cell`` entered through ``entry``: heading straight in, the entry
    contract's state nearest the middle of the entry edge."""
    f = world.fine
    cands = [s for s in f.entry_states if s[2] == 0] or sorted(f.entry_states)
    mid = (f.N - 1) / 2
    fx, fy, h = min(cands, key=lambda s: (abs(s[0] - mid), -s[1], s[0]))
    ax, ay, ah = from_canonical(f.N, f.H, entry, fx, fy, h)
    return FineState(tuple(cell), ax, ay, ah, 0, last_d, 0)


def initial_apex(world: World, fs: FineState, v_apex: float) -> ApexState:
    """The PSP's apex state whose waypoint is the centre of ``fs``'s fine cell."""
    r = world.robot
    heading = world.heading_rad(fs.h)
    stance = 1 if fs.st == 0 else -1
    wx, wy = world.fine_centre(fs.cell, fs.fx, fs.fy)
    off = stance * (r["dy1"] + r["dy2"])
    nx, ny = -math.sin(heading), math.cos(heading)
    fx, fy = wx + off * nx, wy + off * ny
    return ApexState(
        foot=(fx, fy, world.terrain(fx, fy)),
        heading=heading,
        stance=stance,
        v_apex=v_apex,
        dy1=r["dy1"],
        dy2=r["dy2"],
    )


@dataclass
class KeyframeRecord:
    """What one keyframe did (for metrics, pictures and tests)."""

    index: int
    game: str
    t: float
    action: tuple  # (step-length index, turn units + clockwise, step height m)
    d: float
    dtheta_deg: float
    dz: float
    v_apex_n: float
    dy1: float
    dy2: float
    tracking_ok: bool
    tracking_reasons: tuple
    lat: str  # the lateral transition fed to the game
    corrected: bool  # the planner shifted its waypoint (a waypoint correction, Fig. 15)
    tnd: str
    waypoint: tuple  # centre of the new fine cell (world x, y)
    waypoint_estimate: tuple  # where the realised step puts the waypoint
    foothold: tuple
    crossed: bool
    leg_crossing: bool = False  # only a step across the stance leg executes it (ROM replay)
    decision_cpu_s: float = 0.0
    strategy_cpu_s: float = 0.0
    psp_cpu_s: float = 0.0
    sagittal_offset: float = 0.0
    clearance: float = math.nan


class Outcome(NamedTuple):
    """The fine state a step leads to: the game's transition flags and the new cell."""

    tnd: int
    lat: int
    state: FineState
    centre: tuple  # world (x, y) of the new fine cell's centre
    estimate: tuple  # where the step put the waypoint
    canonical: tuple  # (fx, fy) in the game's frame
    crossed: bool


class CoarseMove:
    """Drives one action game from the entry state of a cell to the crossing into the next.

    ``first()`` starts the game; then ``plan()`` (the decision for the current state) and
    ``advance(foothold)`` (the new state from what the physics measured) alternate until
    ``crossed``. With ``successors`` the decision takes, among Algorithm 1's samples in cost
    order (the first ``LOOKAHEAD``), the first from which the phase-space planner can execute
    the action the strategy will ask for next (peeked on the predicted outcome; after a crossing,
    the first action of every game the navigation strategy may start): Corollary IV.6, the
    target set of this step inside the controllable region of the next, for the keyframe the
    action planner is about to command. None qualifies: the cheapest that keeps the next step
    executable, else the cheapest."""

    def __init__(
        self,
        world: World,
        ctl,
        game,
        entry: str,
        exit_: str,
        state,
        psp,
        successors=None,
        cross: bool = False,
    ):
        self.world = world
        self.ctl = ctl
        self.game = game
        self.entry = entry  # absolute side entered through
        self.exit = exit_  # absolute side to leave through
        self.state: FineState = state
        self.psp: PhaseSpacePlanner = psp
        # (cell, entry side) -> [(controller, codec)] of every move the navigation strategy may
        # ask for next; None: no lookahead (the plain Algorithm 1 choice)
        self.successors = successors
        self.cross = cross  # replay steps only a leg crossing can execute instead of stopping
        self.crossed = False
        self.codec = codec_for(world, game.game)
        self._order = tuple(v.name for v in ctl.inputs)
        self._out_names = tuple(v.name for v in ctl.outputs)
        self.exit_offset = DELTAS[CANONICAL_EXIT[game.turn]]
        self._action = None
        self._pending = None
        self._corner = world.corner(state.cell)  # the move stays in this coarse cell
        self._decoded = self.codec.decoded(self._out_names)
        self._pack = self.codec.packer(self._order)
        self._to_c, self._from_c = canonical_maps(world.fine.N, world.fine.H, entry)
        # per world, game and entry side: the displacements of a step's candidate cells
        caches = world.__dict__.setdefault("_move_caches", {})
        self._moves_cache = caches.setdefault((game.game, entry), {})
        self.decision_cpu = 0.0  # of the last advance(): outcome and strategy step

    # -- strategy I/O ------------------------------------------------------------------------
    def _inputs(self, fs: FineState, tnd: int, lat: int) -> tuple:
        """The strategy's input tuple."""
        _, fx, fy, h, st, last_d, last_turn = fs
        fx, fy, h = self._to_c(fx, fy, h)
        return self._pack(fx, fy, h, tnd, lat, st, last_d, last_turn)

    def _decode(self, out) -> tuple:
        a = self._decoded.get(out)
        return a if a is not None else self.codec.decode(self._out_names, out)

    def first(self) -> float:
        """Initialise the game at the entry state; returns the CPU seconds it took."""
        t0 = time.process_time()
        inputs = self._inputs(self.state, 0, 0)
        try:
            out = self.ctl.init(inputs)
        except StrategyError as e:
            raise StopRun(
                f"action game {self.game.game} refuses its entry state {inputs}: {e}", "strategy"
            ) from None
        self._action = self._decode(out)
        return time.process_time() - t0

    # -- outcomes ----------------------------------------------------------------------------
    def _lat(self, res, u: int) -> int:
        """The lateral waypoint transition the planner asks for: one fine cell towards its
        re-centred waypoint when Proposition V.1 fails on the first straight step after a turn
        (the only step where the game has that transition), else none."""
        after_turn = u == 0 and self.state.last_turn != 0
        if not res.tracking.ok and after_turn and res.tracking.shift_cells:
            return LAT.index(res.tracking.direction)
        return 0

    def _shifted(self, apex: ApexState, lat: int) -> ApexState:
        if not lat:
            return apex
        shift = self.world.fine.c * (1 if LAT[lat] == "left" else -1)
        return replace(apex, dy1=apex.dy1 - apex.stance * shift)

    def _outcome(self, di: int, u: int, lat: int, apex: ApexState, foot_error=(0.0, 0.0)):
        """The outcome nearest to where the step put the waypoint (the planner's next waypoint,
        moved by the foothold's error): the nominal cell of the game's motion table, one cell
        forward or backward (tnd), and, after a turn, the lateral shift (lat) the planner asked
        for, or the one the realised waypoint is nearest to."""
        cell, fx, fy, h, st, _, last_turn = self.state
        wp = apex.waypoint()
        ex, ey = est = (wp[0] + foot_error[0], wp[1] + foot_error[1])
        x0, y0 = self._corner
        c = self.world.fine.c
        lats = (lat,) if lat else ((0, 1, 2) if u == 0 and last_turn != 0 else (0,))
        best = bd = centre = None
        for m in self._moves(h, di, u, lats, False):
            p = (x0 + (fx + m[4] + 0.5) * c, y0 - (fy + m[5] + 0.5) * c)
            dist = math.hypot(p[0] - ex, p[1] - ey)
            if best is None or dist < bd - 1e-12:
                best, bd, centre = m, dist, p
        tnd, li, dcx, dcy, dax, day, ah = best
        cx, cy, _ = self._to_c(fx, fy, h)
        cx, cy, N = cx + dcx, cy + dcy, self.world.fine.N
        new = FineState(cell, fx + dax, fy + day, ah, 1 - st, di, u)
        return Outcome(tnd, li, new, centre, est, (cx, cy), (cy // N, cx // N) == self.exit_offset)

    def _nominal_centre(self, di: int, u: int) -> tuple:
        """World (x, y) of the nominal cell of the game's motion table for action (di, u)."""
        _, fx, fy, h, _, _, _ = self.state
        m = self._moves(h, di, u, (0,), True)[0]
        c = self.world.fine.c
        return (self._corner[0] + (fx + m[4] + 0.5) * c, self._corner[1] - (fy + m[5] + 0.5) * c)

    def _moves(self, h: int, di: int, u: int, lats: tuple, nominal: bool) -> tuple:
        """The cells a step from absolute heading ``h`` may lead to, in preference order, as
        displacements (rotations are affine, so they hold from every fine cell): (tnd, lat,
        canonical dx, dy, absolute dx, dy, new absolute heading). Memoised per game and entry."""
        key = (h, di, u, lats, nominal)
        out = self._moves_cache.get(key)
        if out is not None:
            return out
        f = self.world.fine
        h2 = (self._to_c(0, 0, h)[2] + u) % f.H
        nx, ny = f.nominal[h2][di]
        ux, uy = f.unit[h2]
        x0, y0, _ = self._from_c(0, 0, h2)
        out = []
        for li in lats:
            lx, ly = f.unit[(h2 + LAT_SIGN[li] * f.H // 4) % f.H] if li else (0, 0)
            for ti, sgn in enumerate(TND_SIGN[:1] if nominal else TND_SIGN):
                dx, dy = nx + sgn * ux + lx, ny + sgn * uy + ly
                ax, ay, ah = self._from_c(dx, dy, h2)
                out.append((ti, li, dx, dy, ax - x0, ay - y0, ah))
        out = self._moves_cache[key] = tuple(out)
        return out

    def _next_actions(self, oc: Outcome):
        """The actions the next keyframe may carry out: the strategy's next output on the
        predicted outcome, or, after a crossing, the first action of every action game the
        navigation strategy may select next."""
        if not oc.crossed:
            try:
                yield self._decode(self.ctl.peek(self._inputs(oc.state, oc.tnd, oc.lat)))
            except StrategyError:
                pass  # the step itself will be refused, and reported, in advance()
            return
        cell, entry, fs = hand_over(self.world, oc.state, self.exit)
        f = self.world.fine
        x, y, h = to_canonical(f.N, f.H, entry, fs.fx, fs.fy, fs.h)
        for ctl, codec in self.successors(cell, entry):
            try:
                out = ctl.peek_init(codec.inputs(x, y, h, 0, 0, fs.st, fs.last_d, fs.last_turn))
            except StrategyError:
                continue  # outside the entry contract: the loop's monitor counts it
            yield codec.decode(tuple(v.name for v in ctl.outputs), out)

    def _next_feasible(self, res, di: int, u: int, lat: int) -> tuple:
        """(executable, tracking-viable) for every keyframe that may follow ``res``, planned
        from its next apex (Algorithm 1 on each)."""
        from runtime.psp.decision import decide

        apex = self._shifted(res.next_state, lat)
        oc = self._outcome(di, u, lat, apex)
        f = self.world.fine
        ok = viable = True
        for d2i, u2, _ in self._next_actions(oc):
            dth2 = -u2 * f.g_deg
            p = self.psp._params(dth2)
            dec = decide(f.step_lengths[d2i], apex.v_apex, apex.dy1, apex.dy2, apex.stance, dth2, p)
            if dec is None:
                return False, False
            viable = viable and dec.violation == 0.0
        return ok, viable

    # -- one keyframe ------------------------------------------------------------------------
    def plan(self):
        """Decide the step of the current action; returns (PSP result, lat index)."""
        f = self.world.fine
        di, u, dz = self._action
        d = f.step_lengths[di]
        dtheta = -u * f.g_deg  # the game turns clockwise for u > 0, the PSP counter-clockwise
        chosen = fallback = first = None
        if hasattr(self.psp, "target"):  # the waypoint planner walks to the nominal cell
            self.psp.target = self._nominal_centre(di, u)
        for res in islice(self.psp.candidates(d, dtheta, dz), LOOKAHEAD):  # no plan beyond
            lat = self._lat(res, u)
            if first is None:
                first = (res, lat)
                if self.successors is None:
                    break
            ok, viable = self._next_feasible(res, di, u, lat)
            if ok and viable:
                chosen = (res, lat)
                break
            if ok and fallback is None:
                fallback = (res, lat)
        if first is None and self.cross:
            for res in self.psp.candidates(d, dtheta, dz, cross=True):
                first = (res, self._lat(res, u))
                break
        if first is None:
            raise StopRun(
                f"the action planner's step (d {d:g} m, turn {dtheta:+g} deg, dz {dz:+g} m) "
                "cannot be executed by the phase-space planner: "
                f"{self.psp._infeasible(d, dtheta)}",
                "rom",
            )
        res, lat = chosen or fallback or first
        self.psp.commit(res)
        if lat:
            self.psp.state = self._shifted(self.psp.state, lat)
        self._pending = (di, u, dz, res, lat)
        return res, lat

    def advance(self, foothold) -> KeyframeRecord:
        """The new fine state after the physics landed the swing foot at ``foothold``."""
        f = self.world.fine
        t_dec = time.process_time()
        di, u, dz, res, lat = self._pending
        err = (foothold[0] - res.foot_n[0], foothold[1] - res.foot_n[1])
        oc = self._outcome(di, u, lat, self.psp.state, err)
        t0 = time.process_time()
        try:
            out = self.ctl.step(self._inputs(oc.state, oc.tnd, oc.lat))
        except StrategyError as e:
            raise StopRun(
                f"action game {self.game.game} refuses the realised step (tnd {TND[oc.tnd]}, "
                f"lat {LAT[oc.lat]}, waypoint {oc.canonical} canonical): {e}",
                "strategy",
            ) from None
        self._action = self._decode(out)
        t1 = time.process_time()
        t_strategy = t1 - t0
        self.decision_cpu = t1 - t_dec  # the record below is the trace's, not the decision's
        self.state = oc.state
        self.crossed = oc.crossed
        return KeyframeRecord(
            index=0,
            game=self.game.game,
            t=res.next_state.t,
            action=(di, u, dz),
            d=f.step_lengths[di],
            dtheta_deg=-u * f.g_deg,
            dz=dz,
            v_apex_n=res.v_apex_n,
            dy1=res.dy1_n,
            dy2=res.dy2_n,
            tracking_ok=res.tracking.ok,
            tracking_reasons=res.tracking.reasons,
            lat=LAT[oc.lat],
            corrected=bool(lat),
            tnd=TND[oc.tnd],
            waypoint=oc.centre,
            waypoint_estimate=oc.estimate,
            foothold=tuple(foothold),
            crossed=self.crossed,
            leg_crossing=res.leg_crossing,
            strategy_cpu_s=t_strategy,
            sagittal_offset=_sagittal(self.psp.state, oc.centre),
        )

    def hand_over(self) -> tuple:
        """(next cell, entry side, fine state in the next cell's coordinates) after crossing."""
        return hand_over(self.world, self.state, self.exit)


def hand_over(world: World, s: FineState, exit_: str) -> tuple:
    """(next cell, entry side, fine state in the next cell's coordinates) of a state whose
    waypoint crossed through side ``exit_``."""
    dr, dc = DELTAS[exit_]
    N = world.fine.N
    cell = (s.cell[0] + dr, s.cell[1] + dc)
    return cell, OPPOSITE[exit_], s._replace(cell=cell, fx=s.fx - dc * N, fy=s.fy - dr * N)


def codec_for(world: World, game: str) -> ActionCodec:
    """The codec of an action game of ``world`` (built once per world)."""
    cache = world.__dict__.setdefault("_codecs", {})
    if game not in cache:
        cache[game] = ActionCodec(world, game)
    return cache[game]


def _sagittal(st, point) -> float:
    """Offset (m, + ahead) of ``point`` from the apex along the heading."""
    c, s = math.cos(st.heading), math.sin(st.heading)
    return c * (point[0] - st.foot[0]) + s * (point[1] - st.foot[1])
