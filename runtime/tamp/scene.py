"""The MuJoCo scene of a world: floor, terrain, static blocks, goal marks, obstacle bodies.

``Scene(world, obstacle_radius)`` is the ``scene(spec)`` callback of the biped's online walker
(``runtime.biped.walker.Walker``): it adds the map's geometry to the robot model's ``MjSpec``
before compilation. Everything comes from ``world.json``:

* the floor (the model's plane, or a new one) lies at the lowest terrain height of the map;
* every coarse cell above the floor is a box whose top is the cell's height, so stairs are
  steps at the coarse edges with the map's rises (0.1 m in ``tamp_fig14``) and the scene's
  surface is exactly ``World.terrain`` (the walker's ``ground``);
* every static cell is a block ``BLOCK_H`` above its terrain (it collides with the robot);
* goals are flat coloured marks (visual only);
* each dynamic obstacle is a mocap body ``obstacle_<name>``: a wheeled robot (a cylinder
  chassis of the loop's obstacle radius on four wheels). Mocap bodies are moved by the loop
  between control ticks along their policy's continuous motion; they do not collide (contype
  0): the loop's monitors measure the distance to them, and a touch would be a collision
  whether or not the simulator pushes back.
"""

from __future__ import annotations

import mujoco

BLOCK_H = 1.2  # m above the cell's terrain
OBSTACLE_H = 0.5  # chassis height (m)
WHEEL_R = 0.08
GREY = (0.55, 0.55, 0.58, 1.0)
TERRAIN = (0.78, 0.72, 0.6, 1.0)
GOAL = (0.2, 0.7, 0.3, 0.6)
OBSTACLE = (0.85, 0.3, 0.2, 1.0)
VISUAL, MOVING = 2, 3  # geom groups of the marks and the obstacle bodies (terrain: 0)
BOX = mujoco.mjtGeom.mjGEOM_BOX
PLANE = mujoco.mjtGeom.mjGEOM_PLANE
CYLINDER = mujoco.mjtGeom.mjGEOM_CYLINDER


def obstacle_body(name: str) -> str:
    return f"obstacle_{name}"


class Scene:
    """``scene(spec)``: the world's geometry added to a robot's ``MjSpec`` (see the module)."""

    def __init__(self, world, obstacle_radius: float = 0.3):
        self.world = world
        self.radius = float(obstacle_radius)
        hs = [h for row in world.heights for h in row]
        self.floor = min(0.0, min(hs)) if hs else 0.0

    def __call__(self, spec) -> None:
        w, body = self.world, spec.worldbody
        self._floor(spec)
        half = 0.5 * w.L
        for r in range(w.rows):
            for c in range(w.cols):
                cell = (r, c)
                x, y = w.centre(cell)
                top = w.height(cell)
                if top > self.floor + 1e-9:
                    dz = top - self.floor
                    body.add_geom(
                        name=f"terrain_{r}_{c}",
                        type=BOX,
                        size=[half, half, 0.5 * dz],
                        pos=[x, y, self.floor + 0.5 * dz],
                        rgba=TERRAIN,
                    )
                if cell in w.static:
                    body.add_geom(
                        name=f"block_{r}_{c}",
                        type=BOX,
                        size=[half, half, 0.5 * BLOCK_H],
                        pos=[x, y, top + 0.5 * BLOCK_H],
                        rgba=GREY,
                    )
        for g, cells in sorted(w.goals.items()):
            for r, c in sorted(cells):
                x, y = w.centre((r, c))
                body.add_geom(
                    name=f"goal_{g}_{r}_{c}",
                    type=BOX,
                    size=[0.3 * w.L, 0.3 * w.L, 0.002],
                    pos=[x, y, w.height((r, c)) + 0.002],
                    rgba=GOAL,
                    group=VISUAL,
                    contype=0,
                    conaffinity=0,
                )
        for ob in w.obstacles:
            self._obstacle(body, ob)

    def _floor(self, spec) -> None:
        planes = [g for g in spec.worldbody.geoms if g.type == PLANE]
        for g in planes:
            g.pos = [g.pos[0], g.pos[1], self.floor]
        if not planes:
            spec.worldbody.add_geom(
                name="floor", type=PLANE, size=[0, 0, 0.05], pos=[0, 0, self.floor]
            )

    def _obstacle(self, parent, ob) -> None:
        """A wheeled robot; its body frame is on the ground at the chassis' centre."""
        w = self.world
        start = w.centre(tuple(ob.start)) if ob.start is not None else (0.0, 0.0)
        b = parent.add_body(name=obstacle_body(ob.name), mocap=True, pos=[*start, 0.0])
        rad = self.radius
        b.add_geom(
            name=f"{obstacle_body(ob.name)}_chassis",
            type=CYLINDER,
            size=[rad, 0.5 * (OBSTACLE_H - WHEEL_R), 0],
            pos=[0, 0, WHEEL_R + 0.5 * (OBSTACLE_H - WHEEL_R)],
            rgba=OBSTACLE,
            group=MOVING,
            contype=0,
            conaffinity=0,
        )
        for i, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
            b.add_geom(
                name=f"{obstacle_body(ob.name)}_wheel{i}",
                type=CYLINDER,
                size=[WHEEL_R, 0.025, 0],
                pos=[0.6 * rad * sx, 0.8 * rad * sy, WHEEL_R],
                quat=[0.70710678, 0.70710678, 0, 0],  # axle along y
                rgba=(0.1, 0.1, 0.1, 1.0),
                group=MOVING,
                contype=0,
                conaffinity=0,
            )


def obstacle_mocap_ids(model, world) -> list[int]:
    """The mocap index of each obstacle's body in a compiled model, in the world's order."""
    out = []
    for ob in world.obstacles:
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, obstacle_body(ob.name))
        out.append(int(model.body_mocapid[bid]))
    return out
