"""Headless PNG frames (MuJoCo renderer; MUJOCO_GL=egl, else osmesa; skipped with a message)."""

from __future__ import annotations

import os


def render_frames(robot, snaps, out, name, width=480, height=360):
    if not snaps:
        return "no frames requested"
    os.environ.setdefault("MUJOCO_GL", "egl")
    try:
        import matplotlib.pyplot as plt
        import mujoco

        m, d = robot.m, robot.d
        ren = mujoco.Renderer(m, height, width)
    except Exception as e:  # no GL backend
        return f"frames skipped: headless rendering unavailable ({type(e).__name__}: {e})"
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance = 3.0
    cam.elevation = -15.0
    cam.azimuth = 135.0
    files = []
    for i, (_t, q) in enumerate(snaps):
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        cam.lookat[:] = d.xpos[robot.torso]
        cam.lookat[2] = 0.7
        ren.update_scene(d, camera=cam)
        img = ren.render()
        fn = f"frame_{i}.png"
        plt.imsave(out / fn, img, metadata={"Software": None})
        files.append(fn)
    ren.close()
    return "rendered " + ", ".join(files)
