// Unrealizable variant of specs/corridor.spec (for tests of `specc why`): the robot also promises never to stand in the doorway.
// corridor.spec -- a robot patrols both ends of a corridor with a door in it.
//
// The environment opens and closes the door; it promises to open it infinitely often.
// The robot moves at most one cell per step, never stands in the doorway while the door is
// closed, and visits both ends of the corridor infinitely often.
//
//   cell:   0   1   2   3   4
//           [ ] [ ] [D] [ ] [ ]
//
// Check it with `specc check specs/corridor.spec`, solve it with `specc synth specs/corridor.spec`.

spec corridor;

const N = 5;                 // number of cells
const DOOR = 2;              // the cell with the door

env door_open: bool;         // chosen by the environment each step
sys pos: 0..N-1;             // the robot's cell, chosen by the system

define adjacent(a, b) := a - b <= 1 && b - a <= 1;

assume initially door_open;
assume fair_door: always eventually door_open;   // the door does not stay shut forever

guarantee initially pos == 0;
guarantee step: always adjacent(pos, pos');                // one cell per step at most
guarantee doorway: always !door_open' -> pos' != DOOR;      // the system sees door_open' first
guarantee avoid_door: always pos' != DOOR;
guarantee left_end: always eventually pos == 0;
guarantee right_end: always eventually pos == N - 1;
