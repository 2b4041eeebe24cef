"""``specc why FILE --play`` driven through a real terminal (tmux): a person plays the system
against the counterstrategy of an unrealizable spec, and the environment against the strategy
of a realizable one.

Without tmux (a system package, which pip cannot install) the tests skip and say so.
The test types choices with ``send-keys`` and reads the screen with ``capture-pane``; what it
expects on the screen is the game's own rules: the answers offered are those the guarantees
allow from the state shown (checked with the explicit evaluator of tests/oracles).
"""

import os
import shutil
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.evaluate import compile_conj  # noqa: E402

from specc.pipeline import load_games  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
VARIANT = ROOT / "tests" / "specc" / "analysis" / "variants" / "corridor_door_shut.spec"


def tmux() -> str:
    path = shutil.which("tmux")
    if not path:
        pytest.skip("tmux is not installed (a system package: apt-get install tmux)")
    return path


class Pane:
    def __init__(self, cmd: str):
        self.tmux = tmux()
        self.name = f"specc-{uuid.uuid4().hex[:8]}"
        env = f"PYTHONPATH={ROOT} SPECC_NO_PROGRESS=1"
        subprocess.run(
            [
                self.tmux,
                "new-session",
                "-d",
                "-s",
                self.name,
                "-x",
                "200",
                "-y",
                "50",
                f"cd {ROOT} && {env} {cmd}; sleep 30",
            ],
            check=True,
        )

    def screen(self) -> str:
        r = subprocess.run(
            [self.tmux, "capture-pane", "-p", "-S", "-200", "-t", self.name],
            capture_output=True,
            text=True,
        )
        return r.stdout

    def wait(self, text: str, timeout=120.0) -> str:
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout:
            s = self.screen()
            if text in s:
                return s
            time.sleep(0.3)
        raise AssertionError(f"{text!r} did not appear; screen:\n{self.screen()}")

    def wait_after(self, marker: str, text: str, timeout=120.0) -> str:
        """Wait until ``text`` appears after the last ``marker`` on the screen."""
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout:
            s = self.screen()
            if marker in s and text in s.split(marker)[-1]:
                return s
            time.sleep(0.3)
        raise AssertionError(f"{text!r} after {marker!r} did not appear:\n{self.screen()}")

    def send(self, keys: str):
        subprocess.run([self.tmux, "send-keys", "-t", self.name, keys, "Enter"], check=True)

    def close(self):
        subprocess.run([self.tmux, "kill-session", "-t", self.name], capture_output=True)


def offered(screen: str, head: str) -> list[str]:
    """The numbered choices listed after the last ``head`` line."""
    lines = screen.splitlines()
    k = max(i for i, line in enumerate(lines) if line.startswith(head))
    out = []
    for line in lines[k + 1 :]:
        s = line.strip()
        if not s or not s[0].isdigit():
            break
        out.append(s.split(": ", 1)[1])
    return out


def test_play_the_system_against_the_counterstrategy():
    game = load_games(str(VARIANT))[0]
    sys_safe = compile_conj(game.sys_safety)
    pane = Pane(f"{sys.executable} -m specc why {VARIANT.relative_to(ROOT)} --play")
    try:
        s = pane.wait("your answers:")
        assert "you are the system" in s
        assert offered(s, "your answers:") == ["pos=0"]  # the initial condition: pos = 0
        pane.send("0")
        for turn in range(1, 5):
            s = pane.wait_after(f"turn {turn}: ", "\n>")
            tail = s.split(f"turn {turn}: ")[-1]
            state = dict(kv.split("=") for kv in tail.split("\n")[0].split())
            env = tail.split("the environment moves: ")[1].split("\n")[0].split("=")[1]
            cur = {"door_open": int(state["door_open"] == "true"), "pos": int(state["pos"])}
            want = [
                f"pos={p}"
                for p in range(5)
                if sys_safe({**cur, "door_open'": int(env == "true"), "pos'": p})
            ]
            assert offered(tail, "your answers:") == want
            assert "keeping guarantee" in tail  # the counterstrategy names the goal it blocks
            pane.send(str(len(want) - 1))  # the last answer: right, when the rules allow it
        pane.wait_after("turn 5: ", "\n>")
        pane.send("q")
        pane.wait("stopped after 5 turns")
    finally:
        pane.close()


def test_play_the_environment_against_the_strategy():
    pane = Pane(f"{sys.executable} -m specc why specs/corridor.spec --play")
    try:
        s = pane.wait("your moves:")
        assert "you are the environment" in s
        assert offered(s, "your moves:") == ["door_open=true"]
        pane.send("0")
        s = pane.wait("the system answers:")
        moves = offered(pane.wait("your moves:"), "your moves:")
        assert sorted(moves) == ["door_open=false", "door_open=true"]
        pane.send("q")
        pane.wait("stopped after")
    finally:
        pane.close()


def test_play_reads_plain_stdin():
    """The same session without a terminal (input from a pipe), for scripts."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), SPECC_NO_PROGRESS="1")
    r = subprocess.run(
        [sys.executable, "-m", "specc", "why", str(VARIANT), "--play"],
        input="0\n0\nq\n",
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
    )
    assert r.returncode == 1
    assert "stopped after 2 turns" in r.stdout
    assert [ln.split(":")[0] for ln in r.stdout.splitlines() if ln.startswith("turn ")] == [
        "turn 1",
        "turn 2",
    ]
