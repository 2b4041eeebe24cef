// Fig. 14 (Sec. IX-A): the 10x5 two-room map with stairs, two dynamic obstacles, one per room (joint belief, Sec. VI-F: one 6-bit set of regions where some hidden obstacle may be).
//
// Reconstructed from the paper's text (the figure is not machine-readable): a 10x5 coarse grid
// of 2.7 m cells; two rooms at different ground heights (right room 0.4 m higher) separated by
// a wall, connected by one stair cell (2, 4) that is entered and left only moving east (up) or
// west (down); vision-occluding pillars in both rooms; pick-up A and drop-off B visited in
// order, infinitely often (GT1/GT2). The dynamic obstacles are wheeled robots: each stays in
// its room (they cannot use the stairs). Six belief regions (64 belief states), three per room.
// Assumptions (Sec. VI-A): speed 1, 4-neighbourhood, never onto the standing robot, eventually
// out of the way (see specc/domain/navigation.py for the exact fairness formula).
//
// Joint against individual belief (Sec. VI-F, IX-C: 34 min joint, 85 min individual). The paper
// does not say whether its two mobile robots may change rooms; the rooms meet only at the stairs,
// which wheeled robots cannot climb, so here each stays in its own room. Then the individual
// beliefs range over disjoint regions (three each), the joint belief determines both, and the
// two games are the same up to renaming: 28 state bits each (each obstacle numbered over its own
// cells, belief bits only for the regions it may enter), 29,154,560 winning states, the same
// 1,519-node strategy, the same time. The paper's gap needs obstacles that share regions (one
// six-region belief per obstacle against one that forgets which obstacle is where):
// `python bench/nav_bench.py --roaming` measures that variant (both obstacles anywhere, 36
// against 30 state bits): 150 against 149 CPU s, so even then not the paper's 0.4 here.
spec nav_two_rooms_2obs_joint;

map two_rooms {
  cell_size 2.7;
  legend {
    'S' start;
    'A' goal A;
    'h' height 0.4;
    'B' goal B, height 0.4;
    '>' stairs E;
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
  belief joint;
}
