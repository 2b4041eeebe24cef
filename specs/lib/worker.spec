// lib/worker.spec -- a worker who walks up and down an aisle (an environment model).
// Imports lib/grid.spec; a spec that imports both reads grid.spec once.

import "grid.spec";

const AISLE_Y = 2;           // the worker walks along the row y = AISLE_Y
const AISLE_W = 5;           // which has this many cells

env wx: 0..AISLE_W-1;        // the worker's column

assume initially wx == 0;
assume worker_walks: always step4(wx, AISLE_Y, wx', AISLE_Y);   // one cell per step at most
assume worker_rests: always eventually wx == 0;                 // and sometimes steps aside

// the worker is at (x, y)
define worker_at(w, x, y) := y == AISLE_Y && x == w;
