// A room with a closet behind a one-cell doorway (2, 3). The obstacle starts in the closet. Its
// fairness (out of the robot's way infinitely often) can never hold while the robot stands in
// the doorway: every closet cell reaches the doorway's neighbourhood in one move. So the robot
// may "win" by parking there instead of visiting A and B: the spec is not well-separated.
spec closet_doorway;

map room {
  legend {
    'S' start;
    'A' goal A;
    'B' goal B;
  }
  grid {
    "A.....B"
    "S......"
    "###.###"
    "###.###"
    "###.###"
  }
}

regions {
  legend { 'r' room; 'c' closet; }
  grid {
    "rrrrrrr"
    "rrrrrrr"
    "###c###"
    "###c###"
    "###c###"
  }
}

obstacle mop {
  start (4, 3);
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
