// tamp_fig14.spec -- the paper's Fig. 14 scene as one spec for the TAMP loop (Secs. VI-IX, Table II):
// the navigation game and the action-planner games sized to its 2.7 m cells compile into one
// folder (specc compile specs/tamp_fig14.spec -o DIR), which python -m runtime.tamp runs.
//
// The map, regions, obstacles, sensor and task are those of nav_two_rooms_2obs.spec (read its
// notes: a reconstruction of the 10x5 two-room map, pick-up A and drop-off B, two wheeled
// obstacles confined to their rooms, six belief regions), with the rooms' heights made walkable
// by the robot's step heights: the left room at 0 m, the stair cell (2, 4) at 0.1 m, the right
// room at 0.2 m, so each crossing of the stairs is a 0.1 m rise or fall (Table III's step
// heights). The robot block is Table III's. The action games are one per (relative move,
// height change) the robot can execute inside the shared entry contract: straight, left and
// right on flat ground, straight up and down the stairs, five in all (no U-turn and no turn
// onto a height change fits the keyframe library of the lateral kernel, so the navigation game
// never asks for them: L0108). Compile: about 104 CPU s and 36 MB of tables and C, so the
// artifacts are not kept in generated/ (the runtime's tests compile them when they need them).
spec tamp_fig14;

map two_rooms {
  cell_size 2.7;
  legend {
    'S' start;
    'A' goal A;
    'h' height 0.2;
    'B' goal B, height 0.2;
    '>' stairs E, height 0.1;
  }
  grid {
    "A...#hhhhh"
    ".#..#hh##h"
    "S...>hhhhh"
    ".#..#hh#hh"
    "....#hhhhB"
  }
}

regions {
  legend {
    'a' left_north; 'b' left_mid; 'c' left_south;
    'd' right_north; 'e' right_mid; 'f' right_south;
  }
  grid {
    "aaaa#ddddd"
    "a#aa#dd##d"
    "bbbbbeeeee"
    "c#cc#ff#ff"
    "cccc#fffff"
  }
}

obstacle rover {
  start (4, 2);
  speed 1;
  moves 4;
  forbidden 'h', 'B', '>';        // the right room and the stairs
}

obstacle cart {
  start (0, 7);
  speed 1;
  moves 4;
  forbidden '.', 'S', 'A', '>';   // the left room and the stairs
}

sensor {
  range 2;
  metric chebyshev;
  occlusion on;
}

task {
  visit A, B;
  belief individual;
}

robot {
  h_apex 0.985;
  v_apex 0.2..0.7;
  v_max 1.0;
  dy1 0.10;
  dy2 0.14;
  step_lengths [0.21, 0.28, 0.31, 0.38, 0.42, 0.43, 0.47, 0.52];
  heading_changes [-22.5, 0, 22.5];
  step_heights [-0.2, -0.1, 0, 0.1, 0.2];
  b_safety 0.52;
  fine_cells 26;
}
