// Unrealizable variant of specs/patrol.spec (for tests of `specc why`): the obstacle need not go home (it may park on B).
// patrol.spec -- a robot patrols two corners of a grid while a moving obstacle roams it.
//
//   x: 0 1 2 3          The robot visits A = (0, 0) and B = (3, 2) infinitely often.
//   y=0 A . . .         The obstacle moves at most one cell per step (4-neighbourhood),
//   y=1 . . . .         never onto the robot's current cell, and returns to its home
//   y=2 . . . B         cell H = (3, 0) infinitely often (so it cannot block a corner
//                       forever). The robot must never share a cell with it.
//
// Turn order: the obstacle moves first (ox', oy'), then the robot, seeing where it went.

spec patrol;

const W = 4;                 // columns (x)
const H = 3;                 // rows (y)

env ox: 0..W-1;              // obstacle
env oy: 0..H-1;
sys rx: 0..W-1;              // robot
sys ry: 0..H-1;
sys move: {north, east, south, west, stay};   // the robot's last move, for the log

// one step in the 4-neighbourhood, or staying put
define step4(x, y, nx, ny) :=
    (nx == x && ny - y <= 1 && y - ny <= 1) || (ny == y && nx - x <= 1 && x - nx <= 1);
define at(x, y, cx, cy) := x == cx && y == cy;

assume initially at(ox, oy, W - 1, 0);
assume obstacle_moves: always step4(ox, oy, ox', oy');
assume never_onto_robot: always !at(ox', oy', rx, ry);

guarantee initially at(rx, ry, 0, 0) && move == stay;
guarantee robot_moves: always step4(rx, ry, rx', ry');
guarantee no_collision: always !at(rx', ry', ox', oy');
guarantee log_move: always
       (move' == north <-> ry' == ry - 1)
    && (move' == south <-> ry' == ry + 1)
    && (move' == east  <-> rx' == rx + 1)
    && (move' == west  <-> rx' == rx - 1);
guarantee visit_a: always eventually at(rx, ry, 0, 0);
guarantee visit_b: always eventually at(rx, ry, W - 1, H - 1);
