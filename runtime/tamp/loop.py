"""The TAMP loop (Fig. 2): navigation strategy, action strategies, phase-space planner, physics.

One navigation turn lasts from the robot's entry into a coarse cell to its entry into the
next (or, for a stop, ``stop_duration`` seconds). At the start of a turn the obstacles have
finished their moves; the robot observes them from the cell it entered (sensor range and
occlusion from the emitted observation model, the true obstacle cells), the navigation
strategy steps on that observation and commits the next action; a move selects the action
game for (entry side, exit side, height change) and walks it keyframe by keyframe
(``runtime.tamp.keyframes``); the obstacles' moves of the turn, chosen by their policy at its
start, are carried out continuously while the robot approaches its exit cell, so that they end
as the robot enters the next cell. Monitors run at every tick, keyframe and turn.

``Episode(artifacts, physics, policy, options).run()`` returns a ``Result`` with the metrics,
the timing and the trace the pictures are drawn from. Same artifacts, options and seed: the
same run, with either strategy backend.
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import dataclass, field, replace

from runtime.psp import PhaseSpacePlanner
from runtime.psp.decision import params_from_robot
from runtime.strategy import StrategyError
from runtime.tamp.frames import select_game
from runtime.tamp.keyframes import (
    STANCE,
    CoarseMove,
    StopRun,
    codec_for,
    initial_apex,
    initial_fine_state,
)
from runtime.tamp.monitors import Monitors, entry_exit_cells
from runtime.tamp.observe import BeliefTracker, Observer
from runtime.tamp.obstacles import Motion, ScriptViolation
from runtime.tamp.physics import StepCommand
from runtime.tamp.waypoints import WaypointPlanner
from runtime.tamp.world import OPPOSITE

ROUND = 6
MIN_REF = 0.1  # of a cell: how far from its exit cell a move must have been to count progress


@dataclass
class Options:
    steps: int = 200  # high-level actions (keyframes and stops), as Table II counts them
    seed: int = 0
    policy: str = "random"
    stop_duration: float = 2.0  # seconds a navigation stop lasts
    robot_radius: float = 0.25
    obstacle_radius: float = 0.3
    v_apex0: float | None = None  # initial apex velocity (default: middle of the range)
    # a commanded step the phase-space planner cannot execute safely: "stop" the run, or
    # "cross": replay the plan that only crosses the legs, counted in leg_crossings (a ROM
    # replay may do that; a biped would fall)
    on_infeasible: str = "stop"
    planner: str = "psp"  # "psp": Algorithm 1 (the paper); "waypoints": the games' motion model


@dataclass
class Trace:
    ticks: list = field(default_factory=list)  # (t, com x, y, [(ox, oy) ...])
    footholds: list = field(default_factory=list)  # (side, x, y, z)
    keyframes: list = field(default_factory=list)  # KeyframeRecord
    turns: list = field(default_factory=list)  # dict per navigation turn


@dataclass
class Result:
    metrics: dict
    timing: dict
    trace: Trace
    world: object = None
    snapshots: object = None  # the physics' frames to render (runtime.tamp.render), if any

    @property
    def ok(self) -> bool:
        m = self.metrics
        return bool(m["completed"]) and m["collisions"] == 0 and m["falls"] == 0


def _r(x):
    return None if x is None or not math.isfinite(x) else round(float(x), ROUND)


class Episode:
    def __init__(self, arts, physics, policy, options: Options | None = None):
        self.arts = arts
        self.world = arts.world
        self.physics = physics
        self.policy = policy
        self.opt = options or Options()
        self.observer = Observer(self.world)
        self.tracker = BeliefTracker(self.world)
        self.mon = Monitors(self.world, self.opt.robot_radius, self.opt.obstacle_radius)
        self.trace = Trace()
        self.nav_names = [v.name for v in arts.nav.outputs]
        self.steps = 0
        self.stops = 0
        self.turning_moves = 0
        self.coarse_moves = 0
        self.goals: list = []
        self.nav_cpu: list = []
        self.kf_cpu: list = []
        self.strategy_cpu: list = []
        self.psp_cpu: list = []
        self.stopped: dict | None = None
        self.sim_t = 0.0
        self.path = 0.0
        self._last_com = None
        self._exit_cell = None
        self._d_ref = 0.0
        self._t_turn = 0.0
        self._t_stop = self.opt.stop_duration
        self.motions: list = []
        self.progress = 0.0
        self._succ_cache: dict = {}
        self.lookahead = True
        self.setup_cpu = 0.0  # building the physics' scene and standing the robot up

    # ---- obstacles during a turn -----------------------------------------------------------
    def _begin_turn(self, robot: int, target: int, standing: bool):
        w = self.world
        t = len(self.trace.turns)
        try:
            nxt = self.policy.next(t, self.cells, robot, target, standing)
        except ScriptViolation as e:
            raise StopRun(str(e), "assumption") from None
        avoid = frozenset((robot, target))
        self.motions = [Motion(w, i, a, b, avoid) for i, (a, b) in enumerate(zip(self.cells, nxt))]
        self.next_cells = nxt
        self.progress = 0.0

    def _obstacle_xy(self):
        return [m.at(self.progress) for m in self.motions]

    def _on_tick(self, tick, move):
        """Per control tick: obstacle progress, monitors, trace; returns obstacle positions."""
        if move is not None and self._exit_cell is not None:
            # the last half cell of the way to the exit cell, measured from the farthest the
            # robot has been from it in this move: a U-turn starts next to its exit cell, and
            # its first sway towards it is no progress (the obstacles would arrive a loop early)
            d = self.world.dist_to_cell(tick.com[0], tick.com[1], self._exit_cell)
            ref = self._d_ref = min(max(self._d_ref, d), 0.5 * self.world.L)
            if ref >= MIN_REF * self.world.L:
                self.progress = max(self.progress, min(max(1.0 - d / ref, 0.0), 1.0))
        elif move is None:
            self.progress = max(self.progress, min(1.0, (tick.t - self._t_turn) / self._t_stop))
        obs = self._obstacle_xy()
        self.mon.tick(tick.t, tick.com, tick.feet, obs, move)
        if self._last_com is not None:
            self.path += math.hypot(
                tick.com[0] - self._last_com[0], tick.com[1] - self._last_com[1]
            )
        self._last_com = tick.com
        self.trace.ticks.append((tick.t, tick.com[0], tick.com[1], obs))
        self.sim_t = tick.t
        return obs

    # ---- navigation --------------------------------------------------------------------------
    def _nav_named(self, out) -> dict:
        return dict(zip(self.nav_names, out))

    def _heading(self, named: dict) -> str:
        """The navigation heading (the last direction moved) as a side name."""
        for e in self.world.values[self.world.nav_game]["variables"]:
            if e["name"] == "heading":
                return e["values"][named["heading"] - e["lo"]]
        raise StopRun("the navigation game has no heading variable", "strategy")

    def _observe_and_step(self, robot: int, first: bool):
        """Observation from ``robot``; the navigation strategy's init or step on it."""
        w = self.world
        t0 = time.process_time()
        seen = self.observer.observe(robot, self.cells)
        inputs = {v.name: seen[v.name] for v in self.arts.nav.inputs}
        try:
            out = self.arts.nav.init(inputs) if first else self.arts.nav.step(inputs)
        except StrategyError as e:
            where = w.cells[robot]
            true = {ob.name: w.cells[c] for ob, c in zip(w.obstacles, self.cells)}
            raise StopRun(
                f"the navigation strategy refuses the observation {seen} at {where} (true "
                f"obstacle cells {true}): the obstacles broke the spec's assumptions ({e})",
                "assumption",
            ) from None
        named = self._nav_named(out)
        cpu = time.process_time() - t0
        self.nav_cpu.append(cpu)
        return seen, named, cpu

    def _check_belief(self, robot: int, seen: dict, named: dict, prev):
        """Belief soundness and agreement with the independent tracker at a turn."""
        w = self.world
        allowed = self.observer.believed_cells(robot, named, seen)
        self.mon.belief(len(self.trace.turns), self.cells, allowed, [o.name for o in w.obstacles])
        hidden = [seen[v.variable] == v.not_visible for v in self.observer.vars]
        if w.belief == "none":
            return allowed, None
        if prev is None:
            mine = self.tracker.initial(robot, hidden)
        else:
            p, c, hidden0, cells0, bits0 = prev
            mine = self.tracker.step(p, c, hidden0, cells0, bits0, hidden)
        theirs = self._strategy_bits(named)
        if mine != theirs:
            self.mon.belief_mismatches += 1
        return allowed, theirs

    def _strategy_bits(self, named: dict):
        w = self.world
        names = w.region_names
        if w.belief == "joint":
            return tuple(bool(named.get(f"belief_{r}")) for r in names)
        return tuple(
            tuple(bool(named.get(f"belief_{o.name}_{r}")) for r in names) for o in w.obstacles
        )

    def _record_turn(self, robot, named, seen, allowed, cpu):
        w = self.world
        self.trace.turns.append(
            {
                "t": _r(self.sim_t),
                "robot": list(w.cells[robot]),
                "action": w.actions[named["action"]],
                "obstacles": [list(w.cells[c]) for c in self.cells],
                "observed": dict(seen),
                "visible": sorted(w.visible[robot]),
                "believed": [None if a is None else sorted(a) for a in allowed],
                "next_goal": named.get("next_goal"),
                "nav_cpu_s": cpu,
            }
        )

    # ---- the run -----------------------------------------------------------------------------
    def run(self):
        w = self.world
        if w.start is None:
            from runtime.errors import RuntimeFault

            raise RuntimeFault(
                "RT0305",
                f"{w.source}: the map has no robot start",
                "mark the start cell with a legend entry `'S' start;`",
            )
        t_cpu0 = time.process_time()
        self.cells = self.policy.start(w)
        robot = w.index[tuple(w.start)]
        try:
            self._run(robot)
        except StopRun as e:
            self.stopped = {"kind": e.kind, "reason": e.reason, "step": self.steps}
        cpu = time.process_time() - t_cpu0
        return Result(self._metrics(), self._timing(cpu), self.trace, self.world)

    def _start_robot(self, robot: int, heading: str):
        w, opt = self.world, self.opt
        straight, steering = params_from_robot(w.robot, b_safety=w.fine.b_safety)
        kernel = w.fine.kernel if opt.planner != "waypoints" else None
        if opt.v_apex0 is not None:
            v0 = opt.v_apex0
        elif kernel is not None:
            v0 = kernel.v_start  # a start state of the lateral kernel
        else:
            v0 = 0.5 * (straight.v_min + straight.v_max)
        entry = OPPOSITE[heading]
        fs = initial_fine_state(w, w.cells[robot], entry)
        apex = initial_apex(w, fs, v0)
        if opt.planner == "waypoints":
            self.lookahead = False
            apex = replace(apex, dy1=0.0)
            wx, wy = w.fine_centre(fs.cell, fs.fx, fs.fy)
            nx, ny = -math.sin(apex.heading), math.cos(apex.heading)
            f0 = (wx + apex.stance * apex.dy2 * nx, wy + apex.stance * apex.dy2 * ny)
            apex = replace(apex, foot=(f0[0], f0[1], w.terrain(*f0)))
            self.psp = WaypointPlanner(apex, w.robot["h_apex"], v0)
        else:
            self.psp = PhaseSpacePlanner(
                apex,
                straight,
                b_safety=w.fine.b_safety,
                fine_cell=w.fine.c,
                steering=steering,
                kernel=kernel,
            )
        other = "right" if apex.stance == 1 else "left"
        c, s = math.cos(apex.heading), math.sin(apex.heading)
        gap = 2 * apex.stance * apex.dy2
        of = (apex.foot[0] + s * gap, apex.foot[1] - c * gap)
        feet = {STANCE[fs.st]: apex.foot, other: (of[0], of[1], w.terrain(*of))}
        obstacles = [(*w.centre(w.cells[c]), opt.obstacle_radius) for c in self.cells]
        t0 = time.process_time()
        self.physics.start(w, feet, apex.heading, apex.com(w.robot["h_apex"]), obstacles)
        self.setup_cpu = time.process_time() - t0
        for side, f in sorted(feet.items()):
            self.trace.footholds.append((side, *f))
        return fs, entry

    def _run(self, robot: int):
        w, opt = self.world, self.opt
        seen, named, cpu = self._observe_and_step(robot, first=True)
        if w.cells[named["robot"]] != w.cells[robot]:
            raise StopRun(
                f"the navigation strategy starts the robot at {named['robot']}", "strategy"
            )
        allowed, bits = self._check_belief(robot, seen, named, None)
        self._record_turn(robot, named, seen, allowed, cpu)
        fs, entry = self._start_robot(robot, self._heading(named))
        nav_cpu_pending = cpu
        while self.steps < opt.steps:
            a = named["action"]
            direction = w.direction(a)
            target = robot if direction is None else w.target(robot, a)
            if target is None:
                raise StopRun(
                    f"the navigation strategy moves {w.actions[a]} off {w.cells[robot]}", "strategy"
                )
            hidden0 = [seen[v.variable] == v.not_visible for v in self.observer.vars]
            cells0 = [None if h else c for h, c in zip(hidden0, self.cells)]
            self._begin_turn(robot, target, standing=direction is None)
            self._t_turn = self.sim_t
            if direction is None:
                self._stop()
            else:
                fs, entry = self._move(robot, target, fs, entry, direction, nav_cpu_pending)
                if fs is None:
                    break  # the step budget ran out inside the coarse move
            self.progress = 1.0
            self.cells = self.next_cells
            prev_goal = named.get("next_goal")
            seen, named, cpu = self._observe_and_step(target, first=False)
            nav_cpu_pending = cpu
            if named["robot"] != target:
                raise StopRun(
                    f"the navigation strategy puts the robot at {w.cells[named['robot']]}, it "
                    f"entered {w.cells[target]}",
                    "strategy",
                )
            allowed, bits = self._check_belief(
                target, seen, named, (robot, target, hidden0, cells0, bits)
            )
            self._record_turn(target, named, seen, allowed, cpu)
            if prev_goal is not None and named.get("next_goal") != prev_goal:
                self.goals.append(
                    {"goal": w.visit[prev_goal], "t": _r(self.sim_t), "step": self.steps}
                )
            elif (
                prev_goal is None
                and w.visit
                and w.cells[target] in w.goals[w.visit[0]]
                and target != robot
            ):
                self.goals.append({"goal": w.visit[0], "t": _r(self.sim_t), "step": self.steps})
            robot = target

    def _successors(self, cell, entry: str) -> list:
        """(controller, codec) of every action game the navigation strategy may start next in
        ``cell`` entered through ``entry`` (one per move it allows there)."""
        key = (cell, entry)
        out = self._succ_cache.get(key)
        if out is None:
            w = self.world
            out = []
            p = w.index[cell]
            for a, q in sorted(w.moves[p].items()):
                side = w.direction(a)
                if side is None:
                    continue
                dz = round(w.height(w.cells[q]) - w.height(cell), 6)
                try:
                    g = select_game(w, entry, side, dz)
                except KeyError:
                    continue
                out.append((self.arts.actions[g.game], codec_for(w, g.game)))
            self._succ_cache[key] = out
        return out

    def _stop(self):
        self._exit_cell = None
        self._t_stop = self.opt.stop_duration
        rep = self.physics.stand(self.opt.stop_duration, lambda tk: self._on_tick(tk, None))
        self._check_fall(rep)
        self.steps += 1
        self.stops += 1

    def _check_fall(self, rep):
        if rep.fallen or self.physics.fallen():
            self.mon.falls += 1
            raise StopRun(f"the robot fell at t = {rep.t:.2f} s", "fall")

    def _move(self, robot, target, fs, entry, direction, nav_cpu):
        w = self.world
        cell, nxt = w.cells[robot], w.cells[target]
        dz = round(w.height(nxt) - w.height(cell), 6)
        try:
            game = select_game(w, entry, direction, dz)
        except KeyError as e:
            raise StopRun(
                f"the navigation strategy asks for a move no action game serves: {e}", "strategy"
            ) from None
        ctl = self.arts.actions[game.game]
        succ = self._successors if self.lookahead else None
        move = CoarseMove(
            w, ctl, game, entry, direction, fs, self.psp, succ, self.opt.on_infeasible == "cross"
        )
        entry_cell, exit_cell = entry_exit_cells(cell, entry, direction)
        self._exit_cell = exit_cell
        com = self.psp.state.com(w.robot["h_apex"])
        self._d_ref = min(0.5 * w.L, w.dist_to_cell(com[0], com[1], exit_cell))  # grows
        guard = (cell, entry_cell, exit_cell)
        self.coarse_moves += 1
        if game.turn != "straight":
            self.turning_moves += 1
        pending = nav_cpu + move.first()
        while not move.crossed:
            if self.steps >= self.opt.steps:
                return None, None  # the run ends inside the move
            st = self.psp.state
            t0 = time.process_time()
            res, lat = move.plan()
            t_psp = time.process_time() - t0
            swing = "right" if st.stance == 1 else "left"
            cmd = StepCommand(
                index=self.steps,
                swing=swing,
                foothold=res.foot_n,
                heading=res.next_state.heading,
                t_fhws=res.t_fhws,
                t_shws=res.t_shws,
                t_alip=res.t_alip,
                v_apex_next=res.v_apex_n,
                com_switch=res.com_switch,
                vel_switch=res.vel_switch,
                plan=res.geometry,
            )
            rep = self.physics.walk(cmd, lambda tk: self._on_tick(tk, guard))
            self._check_fall(rep)
            landed = rep.feet[swing]
            self.mon.landing(landed)
            self.trace.footholds.append((swing, *landed))
            kf = move.advance(landed)
            t_adv = move.decision_cpu
            kf.index = self.steps
            kf.psp_cpu_s = t_psp
            kf.decision_cpu_s = pending + t_psp
            pending = t_adv
            kf.clearance = self.mon.keyframe(kf.waypoint, guard)
            self.kf_cpu.append(kf.decision_cpu_s)
            self.strategy_cpu.append(kf.strategy_cpu_s)
            self.psp_cpu.append(t_psp)
            self.trace.keyframes.append(kf)
            self.steps += 1
        cell2, entry2, fs2 = move.hand_over()
        can = fs2.canonical(w, entry2)
        if can not in w.fine.entry_states:
            self.mon.contract_violations += 1
        return fs2, entry2

    # ---- outputs -------------------------------------------------------------------------------
    def _metrics(self) -> dict:
        w, m = self.world, self.mon
        kfs = self.trace.keyframes
        visits = {g: 0 for g in w.visit}
        for g in self.goals:
            visits[g["goal"]] = visits.get(g["goal"], 0) + 1
        completed = self.stopped is None and self.steps >= self.opt.steps
        return {
            "spec": w.source,
            "spec_sha256": w.source_sha256,
            "physics": self.physics.name,
            "planner": self.opt.planner,
            "policy": self.policy.name,
            "seed": self.opt.seed,
            "steps_requested": self.opt.steps,
            "steps": self.steps,
            "keyframes": len(kfs),
            "stops": self.stops,
            "coarse_moves": self.coarse_moves,
            "turns": self.turning_moves,
            "heading_change_steps": sum(1 for k in kfs if k.dtheta_deg != 0),
            "waypoint_corrections": sum(1 for k in kfs if k.corrected),
            "lateral_transitions": sum(1 for k in kfs if k.lat != "none"),
            "tracking_failures": sum(1 for k in kfs if not k.tracking_ok),
            "tracking_failures_uncorrected": sum(
                1 for k in kfs if not k.tracking_ok and not k.corrected
            ),
            "tnd_forward": sum(1 for k in kfs if k.tnd == "forward"),
            "tnd_backward": sum(1 for k in kfs if k.tnd == "backward"),
            "goals_reached": len(self.goals),
            "goal_visits": visits,
            "goal_events": self.goals,
            "time_to_first_goal_s": self.goals[0]["t"] if self.goals else None,
            "collisions": m.collisions.count + m.static.count,
            "obstacle_collisions": m.collisions.count,
            "static_intrusions": m.static.count,
            "first_collision": m.collisions.first or m.static.first,
            "neighbour_intrusions": m.neighbour.count,
            "falls": m.falls,
            "leg_crossings": sum(1 for k in kfs if k.leg_crossing),
            "missteps": m.missteps,
            "min_obstacle_distance_m": _r(m.min_clearance),
            "min_obstacle_centre_distance_m": _r(m.min_centre_distance),
            "min_waypoint_clearance_m": _r(m.min_waypoint_clearance),
            "b_safety_m": w.fine.b_safety,
            "clearance_violations": m.clearance_violations,
            "entry_contract_violations": m.contract_violations,
            "belief": w.belief,
            "belief_checks": m.belief_checks,
            "belief_sound": not m.belief_violations,
            "belief_violations": m.belief_violations[:10],
            "belief_consistent": m.belief_mismatches == 0,
            "sim_time_s": _r(self.sim_t),
            "path_length_m": _r(self.path),
            "completed": completed,
            "stopped": self.stopped,
            "robot_radius_m": self.opt.robot_radius,
            "obstacle_radius_m": self.opt.obstacle_radius,
        }

    def _timing(self, cpu: float) -> dict:
        def stats(xs):
            if not xs:
                return None
            s = sorted(xs)
            return {
                "n": len(s),
                "median_us": round(statistics.median(s) * 1e6, 2),
                "p90_us": round(s[int(0.9 * (len(s) - 1))] * 1e6, 2),
                "max_us": round(s[-1] * 1e6, 2),
            }

        run = cpu - self.setup_cpu
        phys = self.physics.cpu_s
        return {
            "backend": self.arts.backend,
            "physics": self.physics.name,
            "loop_cpu_s": round(cpu, 4),
            "physics_setup_cpu_s": round(self.setup_cpu, 4),
            "sim_time_s": round(self.sim_t, 4),
            "real_time_factor": round(self.sim_t / run, 2) if run > 0 else None,
            "physics_cpu_s": round(phys, 4),
            "physics_real_time_factor": round(self.sim_t / phys, 2) if phys > 0 else None,
            "keyframe_decision": stats(self.kf_cpu),
            "action_strategy_step": stats(self.strategy_cpu),
            "psp_step": stats(self.psp_cpu),
            "navigation_decision": stats(self.nav_cpu),
            "note": "CPU time (process_time); the real-time factor is the simulated time over "
            "the loop's CPU time without the physics' setup (scene compilation, standing "
            "pose), the physics' one its time over the simulator's and controller's CPU time "
            "alone (MuJoCo: Walker.tick); a keyframe decision is the action strategy's step "
            "on the last realised state, the phase-space planner (Algorithm 1, the plan, "
            "Proposition V.1) and the tnd/lat choice, plus, on the first keyframe of a coarse "
            "move, the observation, the navigation step and the action game's start",
        }
