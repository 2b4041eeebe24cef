"""The codes of the ROM library (``specc.rom``, R01xx): code -> (title, long help). Plain data.

The ROM library raises its own ``RomError`` with the code, a message and a help line, and
imports nothing else from specc (the runtime uses it too); the long help lives here, with the
compiler's diagnostics, so that looking up any code never imports the ROM (numpy).
"""

CODES = {
    "R0101": (
        "heading change exceeds the Theorem IV.2 limit",
        """\
Theorem IV.2 bounds the apex velocity of a turning step: dy2*w*tan(dth) <= v_apex <=
dy2*w/tan(dth), w = sqrt(g/h_apex). For every apex velocity in [v_apex_min, v_apex_max] to be
safe, tan(dth) <= min(v_apex_min/(dy2*w), dy2*w/v_apex_max). The message names the deciding
bound (sagittal: the CoM cannot climb over the stance foot in the new frame; lateral: the
lateral velocity cannot vanish before the CoM passes over the foot). Use a smaller heading
change, or change dy2_d, h_apex or the apex velocity range. `specc rom limits` prints the
limit.""",
    ),
    "R0102": (
        "empty apex-velocity range or non-positive parameter",
        """\
The reduced-order model needs h_apex > 0 (or omega > 0), dy2 > 0, positive step lengths and
0 < v_apex_min <= v_apex_max.""",
    ),
    "R0103": (
        "a step length admits no viable apex-velocity transition",
        """\
A straight step of length d is viable from v_c to v_n when the switch lies inside the step
(Theorem IV.1: |v_n^2 - v_c^2| <= w^2 d^2) and the switching velocity stays below v_max. Even the
slowest transition (v_apex_min to v_apex_min) switches at sqrt(v_min^2 + w^2 d^2 / 4); if that
exceeds v_max the step length can never be executed. Shorten the step or raise v_max.""",
    ),
    "R0104": (
        "a 90-degree turn cannot be composed from the heading changes",
        """\
The locomotion block needs a non-zero admissible heading change to turn; the number of steps per
90-degree turn is ceil(90 / |dtheta|).""",
    ),
    "R0105": (
        "no viable step length after a turn (Corollary IV.3/IV.4)",
        """\
After a heading change the apex state is a non-apex state in the new frame; Corollary IV.3
(turning away from the stance foot, d_+^2 = d^2 + 2 dy2 d sin(dth)) or IV.4 (towards it, d_-^2)
bounds v_n^2 - (v_c cos dth)^2. No step length of the model satisfies it, with v_switch <=
v_max, for every admissible apex velocity. Add shorter step lengths or reduce the heading
change.""",
    ),
    "R0106": (
        "no slow apex-speed band keeps a straight step and a turn each way",
        """\
Whether the phase-space planner can execute a keyframe (step length, heading change, stance
foot) depends on the apex velocity it starts from, which the action games do not track. The
compiler therefore looks for two bands of Algorithm 1's apex-velocity grid: a slow band S where
turns towards the stance foot end and a fast band F where straight steps and turns away from it
end, each keyframe sound from band to band (a safe next apex velocity in the target band from
every velocity of the source band and every dy2 of Definition V.2's band), and the action games
admit a keyframe only from the band the last executed turn left the robot in. No band S keeps a
straight step and a turn of each direction for this robot. `specc rom explain` lists, per
keyframe, where it is executable; shorter or more step lengths, a wider apex-velocity range, a
larger b_safety or smaller heading changes help.""",
    ),
}
