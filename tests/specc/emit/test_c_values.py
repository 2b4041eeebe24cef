"""The C header's value #defines, used by a compiled C program on the committed artifacts of
specs/nav_two_rooms.spec: the program starts the strategy with the obstacle seen at its start
cell (or not visible) by name, and checks by name that the robot starts on the map's start cell
and commits to a move. The expected names and numbers come from the spec's own grid rows."""

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from specc.emit.cdriver import STRICT, build

ROOT = Path(__file__).resolve().parents[3]
GEN = ROOT / "generated" / "nav_two_rooms"
SPEC = ROOT / "specs" / "nav_two_rooms.spec"

pytestmark = pytest.mark.skipif(
    shutil.which(os.environ.get("CC", "cc")) is None, reason="no C compiler"
)

PROGRAM = r"""
#include <stdio.h>
#include "nav_two_rooms.h"

int main(void) {
    specc_nav_two_rooms_state s = {{0}};
    int32_t in[SPECC_NAV_TWO_ROOMS_N_INPUTS], out[SPECC_NAV_TWO_ROOMS_N_OUTPUTS];
    in[SPECC_NAV_TWO_ROOMS_IN_OBS_CART] = SPECC_NAV_TWO_ROOMS_OBS_CART_@OBS@;
    if (specc_nav_two_rooms_init(&s, in, out) != SPECC_OK) {
        in[SPECC_NAV_TWO_ROOMS_IN_OBS_CART] = SPECC_NAV_TWO_ROOMS_OBS_CART_NOT_VISIBLE;
        if (specc_nav_two_rooms_init(&s, in, out) != SPECC_OK) return 3;
    }
    printf("robot %d start %d stop %d action %d\n", (int)out[SPECC_NAV_TWO_ROOMS_OUT_ROBOT],
           (int)SPECC_NAV_TWO_ROOMS_ROBOT_@START@, (int)SPECC_NAV_TWO_ROOMS_ACTION_STOP,
           (int)out[SPECC_NAV_TWO_ROOMS_OUT_ACTION]);
    return out[SPECC_NAV_TWO_ROOMS_OUT_ROBOT] == SPECC_NAV_TWO_ROOMS_ROBOT_@START@ ? 0 : 4;
}
"""


def _grid():
    rows = re.findall(r'"([^"]*)"', re.search(r"grid\s*\{(.*?)\}", SPEC.read_text(), re.S).group(1))
    free = [(r, c) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != "#"]
    start = next((r, c) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch == "S")
    return free, start


def test_value_defines_in_a_compiled_program(tmp_path):
    free, (sr, sc) = _grid()
    header = (GEN / "nav_two_rooms.h").read_text()
    # every free cell has its #define, with its row-major index
    for k, (r, c) in enumerate(free):
        assert f"#define SPECC_NAV_TWO_ROOMS_ROBOT_R{r}C{c} {k}\n" in header
    orow, ocol = map(int, re.search(r"start \((\d+), (\d+)\)", SPEC.read_text()).groups())
    src = tmp_path / "main.c"
    src.write_text(PROGRAM.replace("@OBS@", f"R{orow}C{ocol}").replace("@START@", f"R{sr}C{sc}"))
    exe = tmp_path / "main"
    proc = build([src, GEN / "nav_two_rooms.c"], exe, STRICT, include=[GEN])
    assert proc.returncode == 0, proc.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    robot, start, stop, action = map(int, re.findall(r"-?\d+", run.stdout))
    assert robot == start == free.index((sr, sc)) and stop == 4 and 0 <= action <= 4
