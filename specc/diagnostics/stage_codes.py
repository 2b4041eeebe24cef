"""The codes of the stages outside the language: code -> (title, long help). Plain data.

E0003 no input, E001x the project configuration, E015x TLSF reading, E04xx bit-blasting,
E06xx export, E07xx artifacts, E080x diff and verification, E086x-E087x navigation lowering,
E09xx synthesis and benchmarks.
"""

CODES = {
    "E0003": (
        "no input",
        "The verb was given no FILE and the project declares none. Give files or folders "
        "(folders are searched for *.spec), `-` for standard input, or declare them in "
        'pyproject.toml: `[tool.specc] specs = ["specs"]` (check) and `artifacts = [...]` '
        "(compile).",
    ),
    "E0010": (
        "configuration file unreadable",
        "specc reads `[tool.specc]` from the nearest pyproject.toml (or the top level of a "
        "specc.toml) at or above the current directory. Fix the TOML syntax the message names.",
    ),
    "E0011": (
        "bad configuration",
        "Keys of `[tool.specc]`: specs and artifacts (lists of paths or globs, relative to the "
        "file), output (a folder), init (slugs, robotics), backend (cudd, autoref), "
        "output-format (full, concise, json, github, sarif), jobs (a positive integer).",
    ),
    "E0150": (
        "TLSF syntax error",
        "specc reads basic TLSF: INFO { TITLE DESCRIPTION SEMANTICS TARGET }, an optional GLOBAL "
        "{ DEFINITIONS { name = formula; } }, and MAIN with INPUTS, OUTPUTS and formula "
        "sections; formulas use ! && || -> <-> X G F, true, false and parentheses.",
    ),
    "E0151": (
        "unknown TLSF signal",
        "A formula names a signal that INPUTS and OUTPUTS do not declare (and no definition "
        "has that name).",
    ),
    "E0152": (
        "TLSF construct outside basic TLSF",
        "Parameters, functions, buses, enumerations and Moore or finite-trace semantics are not "
        "read. Convert the file to basic TLSF first (`syfco -f basic FILE`).",
    ),
    "E0153": (
        "TLSF formula outside GR(1)",
        "GR(1) needs: INITIALLY and PRESET without temporal operators; REQUIRE and ASSERT with "
        "`X` on atoms only; in ASSUMPTIONS and GUARANTEES conjuncts `G F f`, `G f` or state "
        "formulas, with no temporal operator inside f (`X` of atoms allowed). Responses "
        "`G (a -> F b)` and `U`, `W`, `R` need auxiliary variables (see `specc explain "
        "E1405`).",
    ),
    "E0401": (
        "integer where a condition is expected",
        "An integer-valued expression (a variable of an int or enum type, arithmetic) stands "
        "where a Boolean is needed, e.g. `x && y` with `x: 0..3`.\n\nCompare it: `x != 0`.",
    ),
    "E0402": (
        "unknown variable in a game",
        "A formula names a variable the game does not declare. From a .spec this is caught "
        "earlier (E1201); from a hand-built or imported game, declare the variable.",
    ),
    "E0403": (
        "multiplication of two variables",
        "Bit-blasting supports `*` only when one side is a constant (`2 * x`). Introduce a "
        "variable for the product and constrain it with a table of cases instead.",
    ),
    "E0601": (
        "export format not available",
        "`specc export` translates games (slugsin, structuredslugs, json). A strategy is "
        "drawn with `specc compile FILE -o DIR --dot`.",
    ),
    "E0602": (
        "no such game",
        "The file has no game of that name. `specc synth FILE` lists the games it "
        "contains (a spec with a map and a robot block has a navigation game and action "
        "games `<name>_action_<k>`).",
    ),
    "E0603": (
        "game cannot be written as TLSF",
        "TLSF signals are letters, digits, `_` and `@`, and may not be TLSF's own words (X, G, "
        "F, U, W, R, true, false, section names...). Rename the variable.",
    ),
    "E0604": (
        "no strategy to write",
        "`specc export --format aiger` writes the winning strategy as a circuit; an "
        "unrealizable game has none. `specc compile` writes its counterstrategy table.",
    ),
    "E0605": (
        "specc show cannot draw this input",
        "`specc show FILE -o DIR` draws the map of a .spec file: the file needs a `map` block, "
        "`--from ROW,COL` a free cell of it, `--format` a list of png and svg.",
    ),
    "E0701": (
        "two games map to the same artifact name",
        "Artifact and C names are the game names with every character outside "
        "[A-Za-z0-9_] replaced by `_`, lower-cased. Rename one of the games (`spec NAME;`).",
    ),
    "E0702": (
        "malformed strategy",
        "The engine handed the emitter a strategy that breaks the table contract "
        "(specc/ir/strategy.py). This is a bug in specc: please report it with the spec.",
    ),
    "E0703": (
        "domain does not fit int32",
        "Generated C passes values as int32_t. Narrow the variable's range to fit "
        "-2147483648..2147483647.",
    ),
    "E0704": (
        "input space too large for the table form",
        "The table form of the C code keys successors by the whole input tuple in 64 bits. "
        "Use `--strategy-form bdd`, or split wide inputs.",
    ),
    "E0705": (
        "two input files share a stem",
        "Each FILE is written to DIR/<file stem>/. Rename one file, or compile them into "
        "different folders.",
    ),
    "E0706": (
        "BDD form unavailable",
        "The BDD form of the C code needs the engine's symbolic strategy. Compile with the "
        "table form (`--strategy-form table`) or report the message as a bug.",
    ),
    "E0801": (
        "git is not installed",
        "`specc diff FILE --rev REV` reads the old version with git. Install git, or pass "
        "both versions as files: `specc diff OLD NEW`.",
    ),
    "E0802": (
        "git failed",
        "The file must be inside a git work tree and REV must name a commit "
        "(`git rev-parse REV` checks it; in CI fetch the base branch first, e.g. "
        "`git fetch origin main`).",
    ),
    "E0803": (
        "file not at that revision",
        "The file did not exist at REV (it is new, or was moved). Compare against a "
        "revision that has it, or diff two files.",
    ),
    "E0804": (
        "unknown --fail-on criterion",
        "`--fail-on` takes a comma-separated subset of realizability, initial, winning, "
        "removed, strategy, clauses, or `none`. See `specc diff --help`.",
    ),
    "E0805": (
        "diff needs two versions",
        "Give two files (`specc diff OLD NEW`) or one file and a revision "
        "(`specc diff FILE --rev origin/main`).",
    ),
    "E0861": (
        "navigation game without a map",
        "Domain blocks (obstacle, sensor, regions, task) describe a map's world: add a "
        "`map NAME { ... }` block.",
    ),
    "E0862": (
        "obstacles need a sensor",
        "Whether an obstacle is visible depends on the robot's sensor. Add e.g. "
        "`sensor { range 2; metric chebyshev; occlusion on; }`.",
    ),
    "E0863": (
        "sensor range below 1",
        "The robot must at least see the cells next to it (collision and swap checks rely "
        "on it). Use `range 1;` or more.",
    ),
    "E0864": (
        "no cell for the robot",
        "Every cell is a static obstacle or forbidden to the robot. Free some cells in the "
        "map's grid or legend.",
    ),
    "E0865": (
        "forbidden cell is not free",
        "A cell marked forbidden is outside the map or a static obstacle. Forbidden cells "
        "are free cells the robot may not enter.",
    ),
    "E0866": (
        "unknown belief mode",
        "`task { belief ...; }` takes individual (one belief per obstacle), joint (one "
        "belief for all hidden obstacles) or none (no belief: a hidden obstacle may be in "
        "any non-visible cell).",
    ),
    "E0867": ("obstacle declared twice", "Give each `obstacle NAME { ... }` its own name."),
    "E0868": (
        "bad obstacle motion",
        "`moves` is the neighbourhood, 4 or 8; `speed` is cells per turn, at least 1.",
    ),
    "E0869": (
        "obstacle has no cell",
        "Every free cell is forbidden to this obstacle. Remove some of its `forbidden` cells.",
    ),
    "E0870": (
        "obstacle starts on a cell it may not occupy",
        "An obstacle's start must be a free cell not in its forbidden set.",
    ),
    "E0871": (
        "belief needs regions",
        "Belief modes individual and joint track obstacles per belief region: add a "
        "`regions { ... }` block, or use `belief none;`.",
    ),
    "E0872": (
        "region cell is not free",
        "Belief regions partition the free cells; a static obstacle or out-of-map cell "
        "cannot be in a region.",
    ),
    "E0873": (
        "cell in two regions",
        "Belief regions must not overlap: each free cell belongs to exactly one region.",
    ),
    "E0874": (
        "free cells outside every region",
        "Belief regions must cover every free cell. Add the listed cells to a region.",
    ),
    "E0875": (
        "task goal is not in the map",
        "`task { visit ...; }` names goals declared in the map's legend (`'A' goal A;`).",
    ),
    "E0876": (
        "goal cannot be entered",
        "All cells of this goal are forbidden to the robot or static obstacles.",
    ),
    "E0877": (
        "robot start cell not allowed",
        "The map's start cell must be free and not forbidden to the robot.",
    ),
    "E0878": (
        "obstacle starts on the robot",
        "The robot and an obstacle may not start on the same cell. Move one of the starts.",
    ),
    "E0901": (
        "synthesis timed out",
        "The run exceeded `--timeout`. Raise it, or make the game smaller (coarser map, "
        "fewer obstacles, `belief joint` instead of individual).",
    ),
    "E0902": (
        "BDD node limit exceeded",
        "The live BDD nodes exceeded `--node-limit`. Raise it, or shrink the game.",
    ),
    "E0903": (
        "internal: strategy not total",
        "The symbolic strategy has no answer on a reachable winning state. This is a bug "
        "in specc: please report it with the spec.",
    ),
    "E0904": (
        "explicit strategy too large",
        "The explicit table would exceed the node cap. `specc compile` then falls back to "
        "the BDD form of the C code; `specc synth --strategy symbolic` skips the table.",
    ),
    "E0905": ("unknown synthesis option", "See `specc synth --help` for the accepted values."),
    "E0906": (
        "malformed game",
        "The game breaks the IR's well-formedness rules (specc/ir/game.py): e.g. a "
        "system variable's next value in an environment assumption. From a .spec these "
        "are caught by `specc check`.",
    ),
    "E0907": (
        "BDD backend unavailable",
        "`dd.cudd` comes with the `dd` wheel; reinstall specc (`pip install -e .`) or use "
        "`--backend autoref`.",
    ),
    "E0908": (
        "-o needs an explicit strategy",
        "`specc synth -o OUT` writes the explicit strategy; drop `--strategy none|symbolic` "
        "or drop `-o`.",
    ),
    "E0910": (
        "shared benchmarks missing",
        "`specc bench --suite shared` reads ../shared/bench next to the project. Give spec "
        "files instead: `specc bench FILE...`.",
    ),
    "E0911": ("nothing to measure", "Give spec files or `--suite shared`."),
    "E0912": ("bad repetition count", "`specc bench --repeat N` needs N >= 1."),
}
