"""The language's diagnostic codes: code -> (title, long help).

``E0001``-``E0002`` reading input files; the .spec language: ``E11xx`` syntax, ``E12xx`` names
and declarations, ``E13xx`` types, ``E14xx`` the GR(1) fragment, ``E15xx`` domain blocks,
``W1xxx`` its warnings. Plain data.
"""

from __future__ import annotations

# code -> (title, long help)
CODES: dict[str, tuple[str, str]] = {
    "E0001": (
        "cannot read the input file",
        """\
specc could not open the file named on the command line (or it is not UTF-8 text).

Check the path. `specc` reads `.spec` files (this language), `.structuredslugs` and `.slugsin`
(SLUGS formats). Paths are taken relative to the current directory.""",
    ),
    "E0002": (
        "unknown input format",
        """\
The file's extension does not name a format specc reads. Use `.spec`, `.structuredslugs` or
`.slugsin` (SLUGS' own examples may also end in `.txt`).""",
    ),
    # ------------------------------------------------------------------ E11xx syntax
    "E1101": (
        "syntax error",
        """\
The parser met a token that cannot continue the item it is reading. The message names what it
expected (in words: "a name", "an expression", "`;`") and what it found.

Common causes:
  - a missing operator between two operands: `x y`  (write `x && y`)
  - words instead of operators: `and`, `or`, `not`, `implies`  (write `&&`, `||`, `!`, `->`)
  - a missing operand: `guarantee always x -> ;`
  - a declaration without a type: `sys pos;`  (write `sys pos: 0..9;`)

Every item is parsed on its own, so one error does not hide the errors in later items. The
whole syntax is in specc/lang/REFERENCE.md.""",
    ),
    "E1102": (
        "unexpected character",
        """\
This character is not part of the .spec language at this place.

Operators: `! && || -> <-> == = != < <= > >= + - * '` and `next(...)`; punctuation `; : , ( ) { }
[ ] ..`; comments `// ...` and `/* ... */`. Legend symbols are one character in single quotes
('#'); map rows are double-quoted strings ("..#..").""",
    ),
    "E1103": (
        "unexpected end of file",
        """\
The file ends in the middle of an item: a block whose `}` is missing, or a clause without its
final `;`. Every `{` needs a matching `}`; every declaration and clause ends with `;`.""",
    ),
    "E1104": (
        "unterminated string or comment",
        """\
A quoted map row ("...") must end on the line where it starts, and a block comment `/*` needs a
closing `*/`. Write one quoted string per map row:

    grid {
      "....#..."
      "..A.#..."
    }""",
    ),
    "E1105": (
        "missing semicolon",
        """\
Every declaration and every clause ends with `;`. A new line does not end a statement (so long
formulas may span several lines):

    sys pos: 0..9;
    guarantee always pos' <= pos + 1;

The caret points at the end of the statement where the `;` is missing.""",
    ),
    "E1106": (
        "item nested too deeply",
        """\
The item nests parentheses or operators deeper than the parser can handle. Split the formula into
named parts with `define part := ...;` and combine the parts.""",
    ),
    # ------------------------------------------------------------------ E12xx names and declarations
    "E1201": (
        "undeclared name",
        """\
The name is not a variable, constant, definition, quantifier variable or enum value in scope.
The help suggests the closest declared name ("did you mean").

Declare names before you use them:

    env door: bool;
    sys pos: 0..9;
    const N = 4;
    define at_goal := pos == N;

Names from imported files (`import "lib/grid.spec";`) are in scope after the import. With a
`map`, the navigation stage adds its own variables (see REFERENCE.md).""",
    ),
    "E1202": (
        "duplicate declaration",
        """\
Two declarations use the same name. Variables, constants, definitions and enum values share one
namespace (two enum types may share value names, e.g. `{N, E, S, W}`). Rename one of them.
Imported files count too: a name declared in a library cannot be declared again.""",
    ),
    "E1203": (
        "empty range",
        """\
An integer type `lo..hi` needs lo <= hi (both ends are included). Write `sys pos: 0..9;`, or
`-3..3` for negative values.""",
    ),
    "E1204": (
        "duplicate enum value",
        """\
An enum type lists each value once: `sys mode: {walk, stop};`.""",
    ),
    "E1205": (
        "wrong number of arguments",
        """\
A definition is called with as many arguments as it has parameters:

    define adjacent(a, b) := a - b <= 1 && b - a <= 1;
    guarantee always adjacent(pos, pos');""",
    ),
    "E1206": (
        "recursive definition",
        """\
Definitions are macros expanded in place; a definition that refers to itself (directly or through
others) would expand forever. The message shows the chain. Unroll the recursion, or use a
quantifier (`forall i in 0..N: ...`).""",
    ),
    "E1207": (
        "import not found",
        """\
`import "PATH";` reads PATH relative to the importing file's directory. Check the spelling and
the location (e.g. `import "lib/grid.spec";` from specs/warehouse.spec reads
specs/lib/grid.spec).""",
    ),
    "E1208": (
        "import cycle",
        """\
A file imports itself, directly or through other files; the message prints the chain. Move the
items that both files need into a third file that both import. A file imported twice along
different paths (a diamond) is fine: it is read once.""",
    ),
    "E1209": (
        "wrong use of a definition",
        """\
A definition with parameters is used without arguments, or something that is not a definition
(a variable, a constant) is called with arguments. Write `f(a, b)` for `define f(x, y) := ...;`
and a plain name for `define g := ...;`.""",
    ),
    "E1210": (
        "enum value without a type",
        """\
An enum value is used where specc cannot tell which enum it belongs to, e.g. on its own as a
formula (`always walk`) or compared with another bare value. Compare it with a variable of its
type: `mode == walk`.""",
    ),
    "E1211": (
        "constant required",
        """\
Constants (`const N = ...;`), the bounds of integer types, quantifier ranges and sets, and one side
of every `*` must be fixed at compile time: numbers, `const` names, and + - * on them. Variables
and `next` are not allowed there.""",
    ),
    "E1212": (
        "duplicate label",
        """\
Clause labels (`guarantee no_collision: always ...;`) name clauses in reports, strategies and
unrealizability cores, so each label is used once.""",
    ),
    "E1213": (
        "expansion too large",
        """\
Quantifiers and definitions are expanded in place, so `forall i in 0..999: forall j in 0..999: F`
makes a million copies of F, and a definition that uses a parameter twice, nested twenty deep,
makes a million copies of its argument. specc stops at a million quantifier copies (or 50 million
evaluation steps per formula). Use smaller ranges, or introduce variables for shared parts.""",
    ),
    "E1214": (
        "bad expectation",
        """\
`expect unrealizable;` says that the spec is meant to be unrealizable (a counterexample kept on
purpose, a regression test): `specc compile` and its `--check` then pass when it is
unrealizable and fail when it becomes realizable. `expect realizable;` is the default. Only the
root file's expectation counts (an imported file's is ignored).""",
    ),
    "W1201": (
        "unused variable",
        """\
The variable is declared but no assumption or guarantee mentions it. It still adds to the state
space (each Boolean doubles it). Remove it, or constrain it.""",
    ),
    "W1202": (
        "quantifier variable hides a variable",
        """\
Inside `forall i in ...: F`, the name `i` means the bound value, not the state variable of the same
name. Rename the quantifier variable to keep both visible.""",
    ),
    # ------------------------------------------------------------------ E13xx types
    "E1301": (
        "type mismatch",
        """\
An operator got an operand of the wrong type. `! && || -> <->`, `if` conditions and clause bodies
take Booleans; `+ - *` take integers. Compare integers and enums to get Booleans:

    guarantee always pos != 3 && mode == walk;""",
    ),
    "E1302": (
        "incompatible comparison",
        """\
Both sides of a comparison need the same type: Booleans with Booleans (`==`, `!=` only), integers
with integers (all six), values of one enum type (`==`, `!=` only). `if` branches must have the
same type too.""",
    ),
    "E1303": (
        "not a value of the enum",
        """\
The enum value is not one of the values declared for the variable on the other side. The help
lists the declared values and the closest match.""",
    ),
    "E1304": (
        "constant out of range",
        """\
A variable is compared with a constant outside its declared range, so the comparison is always
false (`==`) or always true (`!=`) — almost always a typo or a stale range:

    sys pos: 0..9;
    guarantee always eventually pos == 10;   // never true: the goal cannot be met

Widen the declared range, or fix the constant. (Other tools silently accept this.)""",
    ),
    "E1305": (
        "product of variables",
        """\
`*` multiplies by constants only (`2 * x`, `x * N`). GR(1) games are bit-blasted to BDDs, and
products of two variables make them explode; rewrite with a case split if you need one.""",
    ),
    "E1306": (
        "clause is not a formula",
        """\
The body of an assumption or guarantee must be Boolean. An integer or enum expression on its own
(`always pos + 1`) means nothing; compare it: `always pos + 1 <= 9`.""",
    ),
    "E1307": (
        "not a cell of this variable",
        """\
A cell literal `(row, col)` compared with a map variable must be one of its cells: for `robot`
a free cell of the map (not outside it, not a static obstacle `#`); for `obs_<name>` a free
cell the obstacle may enter. Rows count from 0 at the top line of the grid, columns from 0 at
its first character.""",
    ),
    "W1301": (
        "comparison always true or always false",
        """\
Given the declared range of the variable, this ordering comparison has the same value in every
state (e.g. `pos < 0` for `pos: 0..9`), so it constrains nothing. Check the constant or the
range.""",
    ),
    # ------------------------------------------------------------------ E14xx GR(1) fragment
    "E1401": (
        "next in an initial condition",
        """\
`initially F` is about the first state only; `x'` (or `next(x)`) has no meaning there. Remove the
prime, or move the formula to an `always` clause.""",
    ),
    "E1402": (
        "assumption on the system's next move",
        """\
Turn order: the environment picks its next inputs x' first, then the system picks y' seeing x'.
An `assume always` formula therefore may mention x, y and x', but not the system's next values y'.
Use the current value y, or turn the formula into a guarantee.""",
    ),
    "E1403": (
        "next of next",
        """\
GR(1) transitions relate a state to the next one only: `x''` or `next(x')` (two steps ahead) is
not expressible. Add a system variable that stores the value one step ahead, e.g.
`sys prev: 0..9; guarantee always prev' = pos;`.""",
    ),
    "E1404": (
        "reachability (eventually) outside GR(1)",
        """\
GR(1) has no plain `eventually F`. Options:
  - `always eventually F`: F holds infinitely often (implies eventually F);
  - reach F once with a flag:
        sys done: bool;
        guarantee initially !done;
        guarantee always done' <-> (done || F');
        guarantee always eventually done;""",
    ),
    "E1405": (
        "temporal operator inside a formula",
        """\
GR(1) clauses have exactly three shapes: `initially F`, `always F`, `always eventually F`, with no
temporal operator inside F. `always (a -> eventually b)` (response) is the common case; encode it
with a flag that remembers a pending request:

    sys wait: bool;
    guarantee initially !wait;
    guarantee always wait' <-> ((a || wait) && !b');
    guarantee always eventually !wait;

Split other combinations into several clauses (`always (a && b)` is `always a` and
`always b`).""",
    ),
    "E1406": (
        "clause without a temporal keyword",
        """\
Every assumption and guarantee says when it holds:

    guarantee initially F;           // in the first state
    guarantee always F;              // in every step (F may use x' and next)
    guarantee always eventually F;   // infinitely often""",
    ),
    "E1407": (
        "initial assumption on a system variable",
        """\
`assume initially` constrains the environment's initial values only (the environment picks its
initial state first). Constrain system variables with `guarantee initially`.""",
    ),
    "E1408": (
        "persistence outside GR(1)",
        """\
`eventually always F` (from some point on, F forever) is not a GR(1) formula. Use
`always eventually F` (infinitely often) or `always F` (from the start).""",
    ),
    "W1501": (
        "the navigation stage failed",
        """\
`specc check` asks the navigation stage (specc.domain.navigation) for the variables a map adds
(robot cell, action, obstacles, belief). It failed with an internal error on this map, so those
variables are not in scope and clauses that use them may report undeclared names. This is a bug
in specc: please report it with the spec. `specc compile` and `specc synth` stop with exit 2.""",
    ),
    # ------------------------------------------------------------------ E15xx domain blocks
    "E1501": (
        "ragged map rows",
        """\
All rows of a `grid` have the same number of cells. Pad the short rows with '.' (free) or '#'
(obstacle).""",
    ),
    "E1502": (
        "unknown map symbol",
        """\
A grid uses a character that its legend does not define. Add it to the legend:

    legend { 'A' goal A; '~' height -0.1; }

'.' (free) and '#' (static obstacle) are built in. In a `regions` overlay, '.' means no region and
'#' a static obstacle.""",
    ),
    "E1503": (
        "symbol defined twice",
        """\
A legend defines each symbol once; give one entry several attributes with commas:
`'B' goal B, height 0.1;`.""",
    ),
    "E1504": (
        "unknown legend attribute",
        """\
Map legend entries are `free`, `obstacle`, `goal NAME`, `stairs N|E|S|W`, `height METRES`,
`forbidden` and `start`, separated by commas. Regions legend entries are `'a' NAME;`.""",
    ),
    "E1505": (
        "unknown setting",
        """\
The block does not take this setting. Settings per block:
  map: cell_size;  regions: rect, cells;  obstacle: start, speed, moves, forbidden;
  sensor: range, metric, occlusion;  task: visit, belief;
  robot/locomotion: h_apex, g, v_apex, v_max, dy1, dy2, step_lengths, heading_changes,
  step_heights, b_safety, fine_cells.""",
    ),
    "E1506": (
        "bad setting value",
        """\
The value has the wrong form or is out of its range (e.g. `speed 0`, `moves 6`, `metric taxi`,
`v_apex 0.7..0.2`). The help says what the setting takes; REFERENCE.md has an example of every
block.""",
    ),
    "E1507": (
        "belief regions overlap",
        """\
Belief regions partition the free cells (Sec. VI-E): each free cell belongs to exactly one region.
A cell got two regions (a legend symbol with two names, or a `rect`/`cells` setting that repeats
cells of another region).""",
    ),
    "E1508": (
        "free cells outside every belief region",
        """\
Every free cell of the map must belong to a belief region, otherwise the belief cannot
over-approximate where a hidden obstacle may be. The message lists the first uncovered cells; give
them a region symbol in the overlay.""",
    ),
    "E1509": (
        "regions overlay has the wrong size",
        """\
The `regions` grid is an overlay of the map: same number of rows, same row length.""",
    ),
    "E1510": (
        "cell outside the map",
        """\
Cells are `(row, col)`, counted from 0 at the top-left corner; row < rows and col < columns.""",
    ),
    "E1511": (
        "unknown goal",
        """\
`task { visit A, B; }` names goals from the map legend (`'A' goal A;`).""",
    ),
    "E1512": (
        "misplaced or repeated block",
        """\
A spec has at most one `map`, `regions`, `sensor`, `task` and `robot` block (any number of
`obstacle` blocks, each with its own name); `regions` and `obstacle` need a `map`; a map has one
`grid`.""",
    ),
    "E1513": (
        "region on a static obstacle",
        """\
Belief regions cover free cells only. '#' in the overlay must match '#' (static obstacles) in the
map, and `cells`/`rect` settings skip or must avoid static cells.""",
    ),
    "E1514": (
        "start on a static obstacle",
        """\
The robot's or an obstacle's start cell must be a free cell of the map.""",
    ),
    "E1515": (
        "empty map",
        """\
The map grid has no rows, or no free cell.""",
    ),
    "E1516": (
        "missing part of a block",
        """\
A required part is absent: a `map` needs a `grid`, a `sensor` needs a `range`.""",
    ),
    "E1517": (
        "several start cells",
        """\
The legend's `start` attribute marks the robot's one start cell; use it once in the grid (or not
at all: then any free cell may be initial).""",
    ),
    "E1518": (
        "setting given twice",
        """\
Each setting appears once per block (except `forbidden`, `rect` and `cells`, which add up).""",
    ),
    # ------------------------------------------------------------------ E16xx meaning
    "E1601": (
        "the spec declares nothing",
        """\
The file has no variables, no clauses and no domain blocks (or only comments), so there is no
game to solve: without this error `specc synth` would call it realizable and `specc compile`
would write C code that does nothing.

Check that you passed the right file. A library of definitions and constants that other specs
import is fine on its own for `specc check`; it needs variables or a map before it can be
synthesised.""",
    ),
    "W1602": (
        "the spec has no guarantees",
        """\
No `guarantee` clause and no domain block that adds guarantees (a `map` does: the robot's moves,
the task's goals): the system may do anything, so every such spec is realizable and its strategy
is arbitrary.

Add what the system must do: `guarantee always ...;` (safety) or
`guarantee always eventually ...;` (a goal).""",
    ),
}
