"""Rendered frames of a MuJoCo run: stills and an animated GIF from the recorded snapshots.

``--physics mujoco`` records the robot's joint positions and the obstacle bodies every
``SNAPSHOT_DT`` seconds of simulated time (``Snapshots``); after the run, ``write_frames``
replays them into a fresh ``MjData`` of the same model and renders them headless (MuJoCo's
renderer on the GL platform of ``MUJOCO_GL``, which the commands set to ``egl``): ``frames/frame_NN.png`` (``STILLS`` evenly spaced stills) and
``walk.gif`` (Pillow, which matplotlib already needs: no video encoder package), 10 frames a
second, at least ``GIF_SPEEDUP`` times real time (more for long runs: at most
``GIF_MAX_FRAMES`` frames). Rendering happens after the loop, outside its CPU timing; without
a GL backend it is skipped with a message.
"""

from __future__ import annotations

from dataclasses import dataclass, field

SNAPSHOT_DT = 0.1  # s of simulated time between snapshots
STILLS = 8
GIF_SPEEDUP = 4  # the GIF shows every GIF_SPEEDUP-th snapshot at least
GIF_FRAME_MS = 100
GIF_MAX_FRAMES = 400
SIZE = (320, 240)  # width, height of the GIF; stills are twice as large


@dataclass
class Snapshots:
    """What replaying a run needs: the compiled model, the body the camera follows, and
    ``(t, qpos, mocap_pos)`` every ``SNAPSHOT_DT``."""

    model: object
    follow: int
    frames: list = field(default_factory=list)


def _renderer(model, width: int, height: int):
    import mujoco  # its GL platform is MUJOCO_GL at its first import (the commands set egl)

    return mujoco.Renderer(model, height, width)


def _images(snaps: Snapshots, picks, width: int, height: int):
    import mujoco

    m = snaps.model
    d = mujoco.MjData(m)
    ren = _renderer(m, width, height)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance, cam.elevation, cam.azimuth = 6.0, -35.0, 120.0
    try:
        for i in picks:
            _t, q, mocap = snaps.frames[i]
            d.qpos[:] = q
            if len(mocap):
                d.mocap_pos[:] = mocap
            mujoco.mj_forward(m, d)
            cam.lookat[:] = d.xpos[snaps.follow]
            ren.update_scene(d, camera=cam)
            yield ren.render()
    finally:
        ren.close()


def _spread(n: int, k: int) -> list:
    if n <= k:
        return list(range(n))
    return sorted({round(i * (n - 1) / (k - 1)) for i in range(k)})


def write_frames(snaps: Snapshots | None, out) -> str:
    """Stills and ``walk.gif`` under ``out``; returns what was written or why not."""
    from pathlib import Path

    from PIL import Image

    if snaps is None or not snaps.frames:
        return "no snapshots"
    out = Path(out)
    n = len(snaps.frames)
    try:
        stills = list(_images(snaps, _spread(n, STILLS), 2 * SIZE[0], 2 * SIZE[1]))
    except Exception as e:  # no GL platform on this machine
        return f"frames skipped: headless rendering unavailable ({type(e).__name__}: {e})"
    (out / "frames").mkdir(parents=True, exist_ok=True)
    for k, img in enumerate(stills):
        Image.fromarray(img).save(out / "frames" / f"frame_{k:02d}.png")
    step = max(GIF_SPEEDUP, -(-n // GIF_MAX_FRAMES))
    gif = [Image.fromarray(img) for img in _images(snaps, range(0, n, step), *SIZE)]
    gif[0].save(
        out / "walk.gif", save_all=True, append_images=gif[1:], duration=GIF_FRAME_MS, loop=0
    )
    speed = step * SNAPSHOT_DT * 1000 / GIF_FRAME_MS
    return f"{len(stills)} stills and walk.gif ({len(gif)} frames, {speed:g}x real time)"
