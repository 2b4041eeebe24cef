"""The codes of the SLUGS readers and writers (``specc.slugs``, E01xx): code -> (title, long
help). Plain data; the readers attach the long help to a diagnostic raised without its own."""

CODES = {
    "E0101": (
        "syntax error in a formula (premature end, stray tokens, unexpected token)",
        (
            "A formula line could not be parsed. In .slugsin files formulas are in prefix "
            "(Polish) notation: `& a b`, `| a b`, `^ a b`, `! a`, `1`, `0`, buffers `$ N f1 .. "
            "fN` and references `? i`; every line holds exactly one formula."
        ),
    ),
    "E0102": (
        "unknown variable",
        "A formula mentions a name that no [INPUT] or [OUTPUT] line declares.",
    ),
    "E0103": (
        "a variable that this section may not mention (e.g. a primed output in ENV_TRANS)",
        (
            "ENV_INIT may mention current inputs only; SYS_INIT current inputs and outputs; "
            "ENV_TRANS anything but next outputs; SYS_TRANS and liveness sections anything."
        ),
    ),
    "E0104": (
        "unknown or unsupported section header",
        (
            "Only [INPUT] [OUTPUT] [ENV_INIT] [SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] "
            "[SYS_LIVENESS] are supported; other SLUGS sections belong to options specc does not "
            "offer."
        ),
    ),
    "E0105": (
        "a line outside of any section",
        "Every declaration and formula must follow a section header such as [INPUT].",
    ),
    "E0106": (
        "bad variable declaration (invalid or duplicate name, bad integer range)",
        (
            "Declare a Boolean as `name`, an integer as `name:lo...hi` (lo <= hi, negative bounds"
            " allowed in .structuredslugs); names must be unique and contain no `'`."
        ),
    ),
    "E0107": (
        "bad memory buffer (``$ N`` / ``? i``) in SLUGS' internal format",
        (
            "`$ N f1 .. fN` stores N formulas and stands for the last one; inside it, `? i` (0 <="
            " i < the number stored so far) recalls formula i of the innermost buffer."
        ),
    ),
    "E0108": (
        "the file cannot be read (missing, not UTF-8)",
        "The file must exist and be UTF-8 text.",
    ),
    "E0109": (
        "type error (a number where a truth value is needed, or vice versa)",
        (
            "Comparisons (=, !=, <, <=, >, >=) take integer expressions (integer variables, "
            "numerals, + - *); Boolean operators take Booleans or comparisons."
        ),
    ),
    "E0110": (
        "a temporal operator that GR(1) sections cannot hold (F, G, U, W, nested next)",
        (
            "GR(1) sections hold state or transition formulas: use primes (x') or next(...) once;"
            " F, G, U and W are not allowed."
        ),
    ),
    "E0120": (
        "the game cannot be written in the requested SLUGS format",
        "The game uses a construct that the target SLUGS format cannot represent.",
    ),
    "E0121": (
        "a strategy that does not fit the game it is written for",
        "The strategy's variables must be the game's inputs and outputs.",
    ),
}
