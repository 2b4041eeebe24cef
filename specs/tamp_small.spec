// tamp_small.spec -- a small, fast scene for the TAMP loop (python -m runtime.tamp): one spec
// compiles to the navigation strategy and the action planners sized to its cells, in one folder.
//
// A 5x4 map of 2.7 m cells with one static block, one dynamic obstacle that may hide behind it,
// two goals visited in order, infinitely often. The robot block is a reduced Table III robot:
// two step lengths (0.21, 0.42 m) on Table III's 26 fine cells per coarse cell and b_safety
// 0.52 m, so its action games (straight, left, right) compile fast; the paper's robot (eight
// step lengths) is in tamp_fig14.spec. Neither robot can turn back inside a cell (the U-turn
// game wins from no entry state once every keyframe keeps the phase-space planner in its lateral
// kernel), so the navigation game never reverses in a cell.
spec tamp_small;

map small {
  cell_size 2.7;
  legend {
    'S' start;
    'A' goal A;
    'B' goal B;
  }
  grid {
    "A...."
    ".##.."
    "S...."
    "....B"
  }
}

regions {
  legend { 'w' west; 'n' north; 'e' east; 's' south; }
  grid {
    "wnnne"
    "w##ee"
    "wssee"
    "sssee"
  }
}

obstacle bot {
  start (0, 4);
  speed 1;
  moves 4;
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
  step_lengths [0.21, 0.42];
  heading_changes [-22.5, 0, 22.5];
  step_heights [-0.2, -0.1, 0, 0.1, 0.2];
  b_safety 0.52;
  fine_cells 26;
}
