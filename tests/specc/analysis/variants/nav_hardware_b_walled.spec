// Unrealizable variant of specs/nav_hardware.spec (for tests of `specc why`): goal B is walled in.
// Sec. IX-D: the 6x6 hardware map (1 m cells) with two dynamic obstacles (Unitree A1
// quadrupeds doing their own tasks), static obstacles, and two target cells A and B visited in
// sequence, infinitely often. Reconstructed: the layout of Fig. 18 is not given in the text;
// we place four 1-cell static obstacles. Joint belief (Sec. VI-F) over six 2x3 regions.
// The obstacles move one cell per turn in the 4-neighbourhood.
spec nav_hardware;

map hardware {
  cell_size 1.0;
  legend {
    'S' start;
    'A' goal A;
    'B' goal B;
  }
  grid {
    "S....."
    ".#..A."
    "....#."
    ".#...."
    "#..#.."
    "B#...."
  }
}

regions {
  legend { 'a' nw; 'b' n; 'c' ne; 'd' sw; 'e' s; 'f' se; }
  grid {
    "aabbcc"
    "a#bbcc"
    "aabb#c"
    "d#eeff"
    "#dd#ff"
    "d#eeff"
  }
}

obstacle a1_left {
  start (5, 3);
  moves 4;
}

obstacle a1_right {
  start (0, 5);
  moves 4;
}

sensor {
  range 2;
  metric chebyshev;
  occlusion on;
}

task {
  visit A, B;
  belief joint;
}
