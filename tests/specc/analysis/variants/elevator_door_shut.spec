// Unrealizable variant of examples/03_elevator.spec (for tests of `specc why`): the door must stay closed.
// 03_elevator.spec -- integers, enums, constants, definitions and quantifiers.
//
// An elevator serves FLOORS floors; a call button can be pressed on any floor. The
// elevator moves one floor per step, keeps its door closed while moving, and visits the
// called floor infinitely often while calls keep coming.

spec elevator;
const FLOORS = 4;

env call: 0..FLOORS-1;                 // the floor whose button is pressed (one at a time)
sys floor: 0..FLOORS-1;
sys door: {open, closed};

define moving := floor' != floor;
define one_step(a, b) := a - b <= 1 && b - a <= 1;

assume initially call == 0;
assume steady_calls: always call' == call || (floor == call && door == open);  // a call waits until served

guarantee initially floor == 0 && door == closed;
guarantee keep_closed: always door' == closed;
guarantee step: always one_step(floor, floor');
guarantee safe_door: always moving -> door' == closed && door == closed;
// every floor: if it is called, the elevator eventually stands there with the door open
guarantee serve: always eventually exists f in 0..FLOORS-1: call == f && floor == f && door == open;
