"""Bounded LIP CoM reference for a piecewise-linear ZMP path, in closed form.

The low level walks a stream of footsteps that grows while the robot walks, so the CoM
reference is rebuilt whenever the footstep queue or the phase changes. For a ZMP ``z(t)`` that
is linear on each segment the linear inverted pendulum ``c'' = w^2 (c - z)`` has an exact
solution; the bounded one is found backward through the divergent component of motion
``xi = c + c'/w`` (``xi' = w (xi - z)``, ``xi`` at rest on the last ZMP point) and forward from
the CoM at the start. On a segment starting at ``ta`` with slope ``s`` (tau = t - ta)::

    xi(tau) = z(tau) + s/w + K e^{w tau},       K = (xi_b - z_b - s/w) e^{-w D}
    c(tau)  = z(tau) + (K/2) e^{w tau} + E e^{-w tau},   E = c_a - z_a - K/2

so evaluating the reference costs O(1) per tick and a rebuild O(number of segments).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Segment:
    """ZMP moving linearly from ``z0`` to ``z1`` (horizontal, 2-D) during [t0, t1]."""

    t0: float
    t1: float
    z0: np.ndarray
    z1: np.ndarray


class LIPReference:
    """CoM position/velocity/acceleration (horizontal) for a ZMP path, from ``c0`` at the first
    segment's start; after the last segment the ZMP rests at its end point. Segments are
    contiguous (each starts where the previous one ends)."""

    def __init__(self, segments: list[Segment], c0, omega: float):
        if not segments:
            raise ValueError("a LIP reference needs at least one ZMP segment")
        last = segments[-1]
        if not np.array_equal(np.asarray(last.z0, float), np.asarray(last.z1, float)):
            segments = [*segments, Segment(last.t1, last.t1 + 1.0, last.z1, last.z1)]
        self.w = float(omega)
        self.segs = segments
        self.t0s = [s.t0 for s in segments]
        n = len(segments)
        self.K = [np.zeros(2)] * n
        self.E = [np.zeros(2)] * n
        self.slope = [np.zeros(2)] * n
        w = self.w
        xi_b = np.asarray(segments[-1].z1, float)  # at rest at the end
        for i in range(n - 1, -1, -1):
            s = segments[i]
            D = s.t1 - s.t0
            z0, z1 = np.asarray(s.z0, float), np.asarray(s.z1, float)
            sl = (z1 - z0) / D if D > 0 else np.zeros(2)
            self.slope[i] = sl
            self.K[i] = (xi_b - z1 - sl / w) * math.exp(-w * D)
            xi_b = z0 + sl / w + self.K[i]  # xi at the start of this segment
        self._z0 = [tuple(float(x) for x in np.asarray(s.z0, float)) for s in segments]
        self._sl = [tuple(float(x) for x in sl) for sl in self.slope]
        self._K = [tuple(float(x) for x in K) for K in self.K]
        self._E = [(0.0, 0.0)] * n
        c = np.asarray(c0, float)[:2]
        for i, s in enumerate(segments):
            D = s.t1 - s.t0
            z0 = np.asarray(s.z0, float)
            self.E[i] = c - z0 - 0.5 * self.K[i]
            self._E[i] = (float(self.E[i][0]), float(self.E[i][1]))
            c = self._eval(i, D)[0]

    def _floats(self, i: int, tau: float):
        # per axis in plain floats: this runs every control tick
        w = self.w
        z0 = self._z0[i]
        sl = self._sl[i]
        K, E = self._K[i], self._E[i]
        ep, em = math.exp(w * tau), math.exp(-w * tau)
        c, v, a, z = [], [], [], []
        for k in (0, 1):
            zk = z0[k] + sl[k] * tau
            ek = 0.5 * K[k] * ep + E[k] * em
            c.append(zk + ek)
            v.append(sl[k] + w * (0.5 * K[k] * ep - E[k] * em))
            a.append(w * w * ek)
            z.append(zk)
        return c, v, a, z

    def _eval(self, i: int, tau: float):
        c, v, a, z = self._floats(i, tau)
        return np.array(c), np.array(v), np.array(a), np.array(z)

    def _locate(self, t: float):
        i = max(bisect.bisect_right(self.t0s, t) - 1, 0)
        s = self.segs[i]
        tau = min(max(t - s.t0, 0.0), s.t1 - s.t0) if i < len(self.segs) - 1 else t - s.t0
        return i, max(tau, 0.0)

    def at(self, t: float):
        """(c, v, a, zmp) at absolute time t (2-D each); before the first segment: its start."""
        return self._eval(*self._locate(t))

    def at_floats(self, t: float):
        """``at`` as lists of floats (the per-tick path: no arrays built)."""
        return self._floats(*self._locate(t))

    @property
    def t_end(self) -> float:
        return self.segs[-1].t1
