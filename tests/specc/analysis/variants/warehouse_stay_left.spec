// Unrealizable variant of specs/warehouse.spec (for tests of `specc why`): the robot must stay left of the dock's column.
// warehouse.spec -- pick-up and drop-off, written with imports and definitions.
//
//   x: 0 1 2 3 4
//   y=0 S . . . .      S: shelf (pick up), D: dock (drop off), #: racks (never entered).
//   y=1 . # # # .      Orders arrive from the environment; an order is served by carrying an
//   y=2 . . . . D      item from the shelf to the dock. A worker walks in the aisle y = 2
//                      (lib/worker.spec) and never steps onto the robot.

spec warehouse;

import "../../../../specs/lib/grid.spec";      // step4, at, same
import "../../../../specs/lib/worker.spec";    // env wx and the worker's assumptions (imports grid.spec again: read once)

const W = AISLE_W;           // the warehouse is as wide as the aisle
const H = 3;

env order: bool;             // a new order this step

sys rx: 0..W-1;              // the robot's cell
sys ry: 0..H-1;
sys carrying: bool;          // holding an item
sys pending: bool;           // an order waits to be served

define shelf(x, y) := at(x, y, 0, 0);
define dock(x, y) := at(x, y, W - 1, H - 1);
define rack(x, y) := y == 1 && x >= 1 && x <= 3;
define dropped := carrying && !carrying';

assume initially !order;
assume worker_avoids_robot: always !worker_at(wx', rx, ry);

guarantee initially shelf(rx, ry) && !carrying && !pending;
guarantee robot_moves: always step4(rx, ry, rx', ry');
guarantee no_racks: always !rack(rx', ry');
guarantee no_collision: always !worker_at(wx', rx', ry');
guarantee pick: always !carrying && carrying' -> shelf(rx', ry');   // pick up at the shelf only
guarantee drop: always dropped -> dock(rx', ry');                   // drop off at the dock only
// an order stays pending until an item is dropped at the dock
guarantee book: always pending' <-> ((pending || order') && !dropped);
guarantee stay_left: always rx' < W - 1;
guarantee serve: always eventually !pending;
