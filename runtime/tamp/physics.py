"""The physics of the loop: one pluggable piece behind one interface.

The loop plans a walking step at every CoM apex (a keyframe) and hands it to the physics, which
walks it and reports where the foot landed and where the CoM is at the next apex; in between
it calls the loop back at every control tick with the robot's CoM and feet, so the loop can move
the obstacles and run its monitors. A stop of the navigation strategy is ``stand``.

``Physics`` is that contract; ``RomPhysics`` (``--physics rom``) replays the phase-space
planner's own plan (the CoM of the PIPM in closed form, feet exactly on the planned footholds):
the paper's Drake playback. ``runtime.tamp.mujoco_physics.MujocoPhysics`` (``--physics
mujoco``) implements the same methods on the online walking API of ``runtime.biped``.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class StepCommand:
    """One walking step, from the apex over the current stance foot to the next apex.

    ``swing`` lands at ``foothold`` (world x, y, z) at the switch, ``t_fhws`` after the current
    apex; the next apex follows ``t_shws`` later over it, with velocity ``v_apex_next`` along
    ``heading`` (radians, counter-clockwise from east). ``t_alip`` is the ALIP step time
    (t_SHWS,p + t_FHWS,c), ``com_switch``/``vel_switch`` the CoM at the switch (the ALIP
    target); ``plan`` the phase-space plan (``runtime.psp.StepGeometry``) the ROM replays."""

    index: int
    swing: str  # "left" | "right"
    foothold: tuple
    heading: float
    t_fhws: float
    t_shws: float
    t_alip: float
    v_apex_next: float
    com_switch: tuple
    vel_switch: tuple
    plan: object = None


@dataclass(frozen=True)
class Tick:
    """The robot at one control tick (world frame)."""

    t: float
    com: tuple  # (x, y, z)
    feet: dict  # side -> (x, y, z) of the foot (the swing foot where it is, or its target)
    support: str  # "left" | "right" | "double"


@dataclass(frozen=True)
class StepReport:
    """What the physics measured at the end of a step (or a stand)."""

    t: float
    com: tuple  # CoM (x, y, z) at the next apex
    com_vel: tuple  # (vx, vy)
    feet: dict  # side -> (x, y, z): the realised footholds
    fallen: bool = False
    info: dict = field(default_factory=dict)


class Physics:
    """The interface the loop drives (see the module docstring)."""

    name = ""
    cpu_s = 0.0  # CPU seconds spent simulating (the robot's own cost inside the loop's)

    def start(self, world, feet: dict, heading: float, com: tuple, obstacles: list) -> None:
        """Place the robot (feet: side -> (x, y, z); heading in radians; CoM) in the world's
        scene, and one moving body per obstacle (``obstacles``: (x, y, radius) each)."""
        raise NotImplementedError

    def walk(self, cmd: StepCommand, on_tick) -> StepReport:
        """Walk one step; call ``on_tick(Tick) -> [(x, y) per obstacle]`` at every control
        tick (the returned positions are where the obstacle bodies are to be)."""
        raise NotImplementedError

    def stand(self, duration: float, on_tick) -> StepReport:
        """Stand still for ``duration`` seconds (a navigation stop), ticking as ``walk``."""
        raise NotImplementedError

    def fallen(self) -> bool:
        return False

    def snapshots(self):
        """What ``runtime.tamp.render`` replays into frames (None: nothing to render)."""
        return None

    def close(self) -> None:
        pass


class RomPhysics(Physics):
    """The phase-space planner's plan as the robot's motion: the CoM follows the PIPM in closed
    form, each foot lands exactly where it is sent. It cannot fall (the hook stays: ``fallen``
    is False by construction, and the loop still checks it)."""

    name = "rom"

    def __init__(self, tick: float = 0.02):
        self.dt = tick
        self.t = 0.0
        self.feet: dict = {}
        self.com = (0.0, 0.0, 0.0)

    def start(self, world, feet, heading, com, obstacles) -> None:
        self.feet = dict(feet)
        self.com = tuple(com)
        self.t = 0.0

    def _ticks(self, duration: float):
        n = max(1, int(duration / self.dt + 0.5))
        return [duration * (k + 1) / n for k in range(n)]

    def walk(self, cmd: StepCommand, on_tick) -> StepReport:
        geo = cmd.plan
        t0 = self.t
        stance = "left" if cmd.swing == "right" else "right"
        for u in self._ticks(geo.duration):
            com, _vel = geo.com(u)
            feet = dict(self.feet)
            feet[cmd.swing] = tuple(cmd.foothold) if u >= geo.t_fhws else self.feet[cmd.swing]
            support = stance if u < geo.t_fhws else cmd.swing
            on_tick(Tick(t0 + u, com, feet, support))
        self.feet[cmd.swing] = tuple(cmd.foothold)
        com, vel = geo.com(geo.duration)
        self.com, self.t = com, t0 + geo.duration
        return StepReport(self.t, com, vel, dict(self.feet))

    def stand(self, duration: float, on_tick) -> StepReport:
        t0 = self.t
        for u in self._ticks(duration):
            on_tick(Tick(t0 + u, self.com, dict(self.feet), "double"))
        self.t = t0 + duration
        return StepReport(self.t, self.com, (0.0, 0.0), dict(self.feet))
