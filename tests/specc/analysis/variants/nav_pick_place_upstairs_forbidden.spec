// Unrealizable variant of specs/nav_pick_place.spec (for tests of `specc why`): the upper floor is forbidden to the robot.
// Sec. IX-E: pick and place. Reconstructed: a confined 6x6 room (1 m cells); the robot picks a
// package at the shelf P, walks to a flight of stairs (the paper's six stair steps span two
// coarse stair cells, (2, 3) and (1, 3), going north: entered and left only moving N or S) up
// to a platform, and drops the package at D; then back, infinitely often. One dynamic obstacle
// (a person or cart) shares the lower floor; it never uses the stairs or the platform.
spec nav_pick_place;

map pick_place {
  cell_size 1.0;
  legend {
    'S' start;
    'P' goal P;
    'D' goal D, height 0.6;
    'u' height 0.6, forbidden;
    '1' stairs N, height 0.2;    // lower stair cell (three steps)
    '2' stairs N, height 0.4;    // upper stair cell (three steps)
  }
  grid {
    "###uuD"
    "###2##"
    "...1.."
    "P....."
    "...#.."
    "S.#..."
  }
}

regions {
  legend {
    'u' upstairs; 'a' hall_north; 'b' shelf; 'c' corner; 'e' east_north; 'f' east_south;
  }
  grid {
    "###uuu"
    "###u##"
    "aaauee"
    "bbbbee"
    "bcc#ff"
    "cc#fff"
  }
}

obstacle porter {
  start (4, 5);
  moves 4;
  forbidden 'u', 'D', '1', '2';
}

sensor {
  range 2;
  metric chebyshev;
  occlusion on;
}

task {
  visit P, D;
  belief individual;
}
