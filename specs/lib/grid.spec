// lib/grid.spec -- helpers for robots on a grid of integer coordinates (x, y).
// A library: definitions only. Import it with `import "lib/grid.spec";`.
// Definitions are macros: arguments may be current (x) or next (x') values.

// (nx, ny) is (x, y) or one of its 4 neighbours
define step4(x, y, nx, ny) :=
    (nx == x && ny - y <= 1 && y - ny <= 1) || (ny == y && nx - x <= 1 && x - nx <= 1);

// (x, y) is the cell (cx, cy)
define at(x, y, cx, cy) := x == cx && y == cy;

// two positions are the same cell
define same(x, y, u, v) := x == u && y == v;
