// Unrealizable variant of specs/nav_occlusion.spec (for tests of `specc why`): a guarantee the user adds forbids moving east.
// Figs. 10 and 16 (Sec. VI-E, IX-C): occlusion by a static block, six belief regions.
//
// Reconstructed: a 7x6 grid with a 2x2 static block in the middle; the robot goes between the
// goals A and B (in order, infinitely often) around the block while one dynamic obstacle may
// hide behind it. Belief regions are smaller next to the block ("smaller partitions around
// static obstacles that may block the robot's view", Sec. VI-E): two 1-column strips beside it,
// plus the north, south, west and east parts (6 regions, 64 belief states).
// The obstacle moves one cell per turn in the 8-neighbourhood: with 4-neighbour moves and a
// sensor range >= 2 every cell from which an obstacle could reach the robot's next cell is
// visible, so a hidden obstacle could never threaten the next move and belief could not matter;
// diagonal moves let an obstacle hidden behind a corner of the block reach the cell the robot
// enters, which is the situation of Fig. 16. Compare nav_occlusion_nobelief.spec (same map,
// `belief none`: a hidden obstacle may be in any non-visible cell).
spec nav_occlusion;

map occlusion {
  cell_size 1.0;
  legend {
    'S' start;
    'A' goal A;
    'B' goal B;
  }
  grid {
    "A......"
    "......."
    "S..##.."
    "...##.."
    "......."
    "......B"
  }
}

regions {
  legend {
    'n' north; 's' south; 'w' west; 'a' west_near; 'b' east_near; 'e' east;
  }
  grid {
    "nnnnnnn"
    "nnnnnnn"
    "wwa##be"
    "wwa##be"
    "sssssss"
    "sssssss"
  }
}

obstacle bob {
  start (5, 3);
  speed 1;
  moves 8;
}

sensor {
  range 2;
  metric chebyshev;
  occlusion on;
}

guarantee keep_west: always action != E;

task {
  visit A, B;
  belief individual;
}
