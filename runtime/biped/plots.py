"""Matplotlib plots: CoM path and foot placements; sagittal velocity tracking (as Fig. 17)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_all(out, name, pl, log, w):
    t = np.array(log.t)
    com, vel = np.array(log.com), np.array(log.vel)
    cr, vr = np.array(log.com_ref), np.array(log.vel_ref)
    hd = np.array(log.heading)
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(com[:, 0], com[:, 1], "b-", lw=1.5, label="CoM (measured)")
    ax.plot(cr[:, 0], cr[:, 1], "k--", lw=1, label="CoM (reference, LIP)")
    if pl.steps:
        pp = np.array([s.pos for s in pl.steps])
        ax.plot(pp[:, 0], pp[:, 1], "kx", ms=9, label="planned footholds")
    if w.touchdowns:
        ll = np.array([td.pos for td in w.touchdowns])
        ax.plot(ll[:, 0], ll[:, 1], "o", mfc="none", mec="r", ms=8, label="landed")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{name}: CoM path and foot placements")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "com_footholds.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    vs = np.cos(hd) * vel[:, 0] + np.sin(hd) * vel[:, 1]
    vsr = np.cos(hd) * vr[:, 0] + np.sin(hd) * vr[:, 1]
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axs[0].plot(t, vsr, "k--", label="reference (LIP)")
    axs[0].plot(t, vs, "b-", label="measured")
    for td in w.touchdowns:
        axs[0].axvline(td.t, color="0.8", lw=0.6)
    axs[0].set_ylabel("sagittal CoM velocity (m/s)")
    axs[0].legend(fontsize=8)
    axs[0].set_title(f"{name}: velocity tracking")
    vl = -np.sin(hd) * vel[:, 0] + np.cos(hd) * vel[:, 1]
    vlr = -np.sin(hd) * vr[:, 0] + np.cos(hd) * vr[:, 1]
    axs[1].plot(t, vlr, "k--", label="reference")
    axs[1].plot(t, vl, "g-", label="measured")
    axs[1].set_ylabel("lateral CoM velocity (m/s)")
    axs[1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out / "velocity_tracking.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    fig, axs = plt.subplots(2, 1, figsize=(8, 4), sharex=True)
    axs[0].plot(t, log.torso_z)
    axs[0].set_ylabel("torso z (m)")
    axs[1].plot(t, log.tilt)
    axs[1].set_ylabel("torso tilt (deg)")
    axs[1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out / "torso.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
