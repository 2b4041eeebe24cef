"""Matplotlib plots: CoM path and foot placements; sagittal velocity tracking (as Fig. 17)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_all(out, name, pl, ctl):
    lg = ctl.log
    t = np.array(lg.t)
    com = np.array(lg.com)
    vel = np.array(lg.vel)
    cr = np.array(lg.com_ref)
    vr = np.array(lg.vel_ref)
    hd = np.array(lg.heading)
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(com[:, 0], com[:, 1], "b-", lw=1.5, label="CoM (measured)")
    ax.plot(cr[:, 0], cr[:, 1], "k--", lw=1, label="CoM (plan, LIP)")
    if pl.steps:
        pp = np.array([s.pos for s in pl.steps])
        ax.plot(pp[:, 0], pp[:, 1], "kx", ms=9, label="planned footholds")
    tds = lg.touchdowns
    if tds:
        ll = np.array([td["landed"] for td in tds])
        ax.plot(ll[:, 0], ll[:, 1], "o", mfc="none", mec="r", ms=8, label="landed")
    for _s, p in pl.feet0.items():
        ax.plot(p[0], p[1], "s", color="gray", ms=6)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{name}: CoM path and foot placements")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "com_footholds.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    # sagittal velocity in the step heading frame (Fig. 17 style)
    vs = np.cos(hd) * vel[:, 0] + np.sin(hd) * vel[:, 1]
    vsr = np.cos(hd) * vr[:, 0] + np.sin(hd) * vr[:, 1]
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axs[0].plot(t, vsr, "k--", label="plan (LIP reference)")
    axs[0].plot(t, vs, "b-", label="measured")
    for td in tds:
        axs[0].axvline(td["t"], color="0.8", lw=0.6)
    axs[0].set_ylabel("sagittal CoM velocity (m/s)")
    axs[0].legend(fontsize=8)
    axs[0].set_title(f"{name}: velocity tracking")
    vl = -np.sin(hd) * vel[:, 0] + np.cos(hd) * vel[:, 1]
    vlr = -np.sin(hd) * vr[:, 0] + np.cos(hd) * vr[:, 1]
    axs[1].plot(t, vlr, "k--", label="plan")
    axs[1].plot(t, vl, "g-", label="measured")
    axs[1].set_ylabel("lateral CoM velocity (m/s)")
    axs[1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out / "velocity_tracking.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    fig, axs = plt.subplots(2, 1, figsize=(8, 4), sharex=True)
    axs[0].plot(t, lg.torso_z)
    axs[0].set_ylabel("torso z (m)")
    axs[1].plot(t, lg.torso_rp)
    axs[1].set_ylabel("torso tilt (deg)")
    axs[1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out / "torso.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
