"""The MuJoCo scene built from world.json: its surface is the world's terrain (rays cast down
onto the compiled model, the oracle being ``World.terrain`` and the static cells), obstacles are
mocap bodies that move and do not collide, the floor lies under the lowest cell."""

import dataclasses
import random
import sys

import mujoco
import numpy as np
import pytest

from runtime.errors import RuntimeFault
from runtime.tamp.scene import BLOCK_H, Scene, obstacle_body, obstacle_mocap_ids
from runtime.tamp.world import load_world

PLANE_XML = (
    '<mujoco><worldbody><geom name="floor" type="plane" size="0 0 .05"/></worldbody></mujoco>'
)
SOLID = np.array([1, 1, 0, 0, 0, 0], np.uint8)  # terrain and blocks; not marks or obstacles


@pytest.fixture(scope="module")
def small(small_dir):
    return load_world(small_dir / "world.json")


def _variant(world, seed):
    """The small world with random heights (-0.3..0.4 m, stairs and pits) and static cells."""
    rng = random.Random(seed)
    heights = tuple(
        tuple(rng.choice((-0.3, -0.1, 0.0, 0.1, 0.2, 0.4)) for _ in range(world.cols))
        for _ in range(world.rows)
    )
    static = frozenset(c for c in world.cells if rng.random() < 0.2)
    return dataclasses.replace(world, heights=heights, static=static)


def _compile(world, xml=PLANE_XML):
    spec = mujoco.MjSpec.from_string(xml)
    Scene(world, 0.3)(spec)
    m = spec.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return m, d


def _surface(m, d, x, y, top=10.0):
    gid = np.zeros(1, np.int32)
    dist = mujoco.mj_ray(m, d, np.array([x, y, top]), np.array([0, 0, -1.0]), SOLID, 1, -1, gid)
    return top - dist


@pytest.mark.parametrize("seed", [None, 1, 2, 3])
def test_the_surface_is_the_terrain(small, seed):
    w = small if seed is None else _variant(small, seed)
    m, d = _compile(w)
    rng = random.Random(seed)
    span_x, span_y = w.cols * w.L, w.rows * w.L
    for _ in range(300):
        x, y = rng.uniform(0.01, span_x - 0.01), rng.uniform(0.01, span_y - 0.01)
        cell = w.cell_of(x, y)
        want = w.terrain(x, y) + (BLOCK_H if cell in w.static else 0.0)
        assert _surface(m, d, x, y) == pytest.approx(want, abs=1e-9), (x, y, cell)
    # the floor lies under the lowest cell, outside the map too
    low = min(0.0, min(min(r) for r in w.heights))
    assert _surface(m, d, -5.0, -5.0) == pytest.approx(low, abs=1e-9)


def test_a_model_without_a_floor_gets_one(small):
    m, d = _compile(_variant(small, 4), "<mujoco><worldbody/></mujoco>")
    assert _surface(m, d, -1.0, -1.0) == pytest.approx(-0.3, abs=1e-9)


def test_obstacles_are_mocap_bodies_that_move_and_do_not_collide(small):
    m, d = _compile(small)
    ids = obstacle_mocap_ids(m, small)
    assert m.nmocap == len(small.obstacles) == len(ids) and sorted(ids) == list(range(m.nmocap))
    for ob, i in zip(small.obstacles, ids):
        bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, obstacle_body(ob.name))
        assert d.xpos[bid][:2] == pytest.approx(small.centre(ob.start))
        geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == bid]
        assert geoms and all(m.geom_contype[g] == m.geom_conaffinity[g] == 0 for g in geoms)
        d.mocap_pos[i] = (1.0, 2.0, 0.0)
        mujoco.mj_forward(m, d)
        assert d.xpos[bid] == pytest.approx([1.0, 2.0, 0.0])
    # the solid geometry collides with the robot (MuJoCo's default bits)
    solid = [g for g in range(m.ngeom) if m.geom_group[g] == 0 and m.geom_bodyid[g] == 0]
    assert all(m.geom_contype[g] == 1 and m.geom_conaffinity[g] == 1 for g in solid)


def test_mujoco_without_the_biped_is_a_clear_fault(monkeypatch):
    from runtime.tamp.run import make_physics

    monkeypatch.setitem(sys.modules, "runtime.biped.walker", None)  # import fails
    with pytest.raises(RuntimeFault) as e:
        make_physics("mujoco")
    assert e.value.code == "RT0306" and "--physics rom" in e.value.hint
