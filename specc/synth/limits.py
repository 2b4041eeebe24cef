"""What the solver checks between fixpoint steps: limits, progress, and settling reordering."""

from __future__ import annotations

import os
import sys
import time

from specc.bdd import Manager
from specc.diagnostics import Diagnostic, SpeccError
from specc.synth.options import SynthOptions

# Settle thaws a frozen order when the live nodes grow past this many times their number at
# freezing
SETTLE_REGROW = 8.0


class Limits:
    """The run's budget (timeout, node limit), its progress line and its peak live nodes,
    checked after every fixpoint step; and the settling reordering policy, polled there."""

    def __init__(self, opts: SynthOptions, mgr: Manager, t0: float):
        self.opts = opts
        self.mgr = mgr
        self.t0 = t0
        self.deadline = None if opts.timeout is None else t0 + opts.timeout
        prog = opts.progress
        if prog is None:
            prog = sys.stderr.isatty() and not os.environ.get("SPECC_NO_PROGRESS")
        self.progress = bool(prog)
        self._last = 0.0
        self.peak = 0
        self._counter = 0

    settle: Settle | None = None  # while dynamic reordering may freeze (reorder_settle)

    def check(self, what: str) -> None:
        self._counter += 1
        if self.settle is not None:
            self.settle.poll()
        now = time.perf_counter()
        if self.deadline is not None and now > self.deadline:
            self._clear()
            raise SpeccError(
                Diagnostic(
                    "E0901",
                    f"synthesis timed out after {self.opts.timeout:g} s ({what})",
                    help="raise --timeout, or simplify the specification",
                )
            )
        if self.opts.node_limit is not None or self.progress or self._counter % 64 == 0:
            n = self.mgr.live_nodes()
            if n > self.peak:
                self.peak = n
            if self.opts.node_limit is not None and n > self.opts.node_limit:
                self._clear()
                raise SpeccError(
                    Diagnostic(
                        "E0902",
                        f"BDD node limit of {self.opts.node_limit} exceeded ({n} nodes, {what})",
                        help="raise --node-limit, or simplify the specification",
                    )
                )
            if self.progress and now - self._last > 0.25:
                self._last = now
                sys.stderr.write(f"\r\x1b[Kspecc: {what}  nodes {n}  {now - self.t0:.1f} s")
                sys.stderr.flush()

    def _clear(self):
        if self.progress:
            sys.stderr.write("\r\x1b[K")
            sys.stderr.flush()

    def done(self):
        self._clear()


class Settle:
    """Dynamic reordering that freezes once the order has settled, and thaws on growth.

    Polled after every fixpoint step: when CUDD has reordered since the last poll, the new
    order of ``names`` is compared with the order after the previous reordering (Spearman's
    footrule, normalised by its maximum n^2/2); below ``threshold`` the order is frozen. While
    frozen, live nodes above ``regrow`` x their number at freezing turn reordering back on."""

    def __init__(self, mgr: Manager, names: list, method: str, threshold: float, regrow: float):
        self.mgr, self.names, self.method = mgr, names, method
        self.threshold, self.regrow = threshold, regrow
        self.count = mgr.reorderings()
        self.prev = self._levels()
        self.frozen_nodes = None
        self.freezes = 0
        self.thaws = 0

    def _levels(self) -> list:
        order = sorted(self.names, key=self.mgr.level_of)
        pos = {n: k for k, n in enumerate(order)}
        return [pos[n] for n in self.names]

    def poll(self) -> None:
        mgr = self.mgr
        if self.frozen_nodes is not None:
            if mgr.live_nodes() > self.regrow * self.frozen_nodes:
                mgr.set_reordering(True, self.method)
                self.frozen_nodes = None
                self.thaws += 1
                self.count = mgr.reorderings()
            return
        n = mgr.reorderings()
        if n == self.count:
            return
        self.count = n
        cur = self._levels()
        k = len(cur)
        moved = sum(abs(a - b) for a, b in zip(cur, self.prev)) / max(1.0, k * k / 2)
        self.prev = cur
        if moved < self.threshold:
            mgr.set_reordering(False)
            self.frozen_nodes = max(1, mgr.live_nodes())
            self.freezes += 1
