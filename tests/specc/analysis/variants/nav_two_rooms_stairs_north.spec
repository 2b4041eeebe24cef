// Unrealizable variant of specs/nav_two_rooms.spec (for tests of `specc why`): the stairs run north-south, into the walls.
// Fig. 14 (Sec. IX-A): the 10x5 two-room map with stairs, one dynamic obstacle.
//
// Reconstructed from the paper's text (the figure is not machine-readable): a 10x5 coarse grid
// of 2.7 m cells; two rooms at different ground heights (right room 0.4 m higher) separated by
// a wall, connected by one stair cell (2, 4) that is entered and left only moving east (up) or
// west (down); vision-occluding pillars in both rooms; pick-up A and drop-off B visited in
// order, infinitely often (GT1/GT2). The dynamic obstacle is a wheeled robot: it stays in the
// right room (it cannot use the stairs). Six belief regions (64 belief states), three per room.
// Assumptions (Sec. VI-A): speed 1, 4-neighbourhood, never onto the standing robot, eventually
// out of the way (see specc/domain/navigation.py for the exact fairness formula).
spec nav_two_rooms;

map two_rooms {
  cell_size 2.7;
  legend {
    'S' start;
    'A' goal A;
    'h' height 0.4;
    'B' goal B, height 0.4;
    '>' stairs N;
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
