// Unrealizable variant of examples/04_two_rooms.spec (for tests of `specc why`): the door between the rooms is walled up.
// 04_two_rooms.spec -- a map with goals, one moving obstacle, a sensor and belief regions.
//
// The map blocks are lowered by the navigation stage (specc.domain.navigation) into a GR(1)
// game with the robot's cell, heading and action, the obstacle's cell (or "not visible"),
// and belief bits per region. `specc check` checks the blocks; `specc synth` solves the game.
// Cells are (row, col), row 0 at the top.

spec two_rooms;
map rooms {
  cell_size 1.0;
  legend {
    'A' goal A;          // pick up here ...
    'B' goal B;          // ... drop off here
  }
  grid {
    "A..#..."
    "...#..."
    "...#..B"
  }
}

// belief regions: where a hidden obstacle may be (left room, doorway, right room)
regions {
  legend { 'l' left; 'r' right; }
  grid {
    "lll#rrr"
    "lll#rrr"
    "lll#rrr"
  }
}

obstacle visitor {
  start (1, 6);          // starts in the right room
  speed 1;               // at most one cell per step
  moves 4;               // N, E, S, W
}

sensor {
  range 2;               // cells
  metric chebyshev;
  occlusion on;          // the wall blocks the view
}

task {
  visit A, B;            // A, then B, then A, ... forever
  belief individual;
}
