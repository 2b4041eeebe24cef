"""One small input per diagnostic code, for the golden tests (test_golden.py).

Each case: code -> {file name: source}; the first file is the one checked. Keep every case
minimal, so its golden output shows the one diagnostic it is about.
"""

MAP = """map m {
  legend { 'A' goal A; }
  grid {
    "A..."
    "..#."
  }
}
"""

CASES = {
    "E0001": {},  # the checked file does not exist
    "E0002": {"notes.yaml": "a: 1\n"},
    # --- syntax
    "E1101": {"case.spec": "sys x: bool;\nsys y: bool;\nguarantee always x y;\n"},
    "E1102": {"case.spec": "sys x: bool;\nguarantee always x @ x;\n"},
    "E1103": {"case.spec": "map m {\n  cell_size 1.0;\n"},
    "E1104": {"case.spec": 'map m {\n  grid {\n    "..#\n  }\n}\n'},
    "E1105": {"case.spec": "sys x: bool\nguarantee always x;\n"},
    # --- names and declarations
    "E1201": {"case.spec": "env door: bool;\nguarantee always eventually dor;\n"},
    "E1202": {"case.spec": "sys x: bool;\nenv x: bool;\nguarantee always x;\n"},
    "E1203": {"case.spec": "sys x: 5..3;\n"},
    "E1204": {"case.spec": "sys mode: {walk, stop, walk};\nguarantee always mode == walk;\n"},
    "E1205": {
        "case.spec": "sys x: 0..3;\ndefine near(a, b) := a - b <= 1;\nguarantee always near(x);\n"
    },
    "E1206": {"case.spec": "sys x: bool;\ndefine p := q;\ndefine q := !p;\nguarantee always p;\n"},
    "E1207": {"case.spec": 'import "lib/missing.spec";\n'},
    "E1208": {"a.spec": 'import "b.spec";\n', "b.spec": 'import "a.spec";\n'},
    "E1209": {
        "case.spec": "sys x: 0..3;\ndefine near(a, b) := a - b <= 1;\nguarantee always near;\n"
    },
    "E1210": {
        "case.spec": "sys mode: {walk, stop};\nguarantee always mode == walk;\n"
        "guarantee always eventually walk;\n"
    },
    "E1211": {"case.spec": "env n: 0..3;\nsys x: 0..n;\n"},
    "E1212": {
        "case.spec": "sys x: bool;\nguarantee g: always x;\nguarantee g: always eventually x;\n"
    },
    "E1213": {
        "case.spec": "sys x: 0..3;\nguarantee always forall i in 0..999: "
        "forall j in 0..1000: x != i - j;\n"
    },
    "E1214": {"case.spec": "expect maybe;\nsys x: bool;\nguarantee always x;\n"},
    "E1307": {"case.spec": MAP + "guarantee always robot' != (1, 2);\n"},
    "W1201": {"case.spec": "env door: bool;\nsys pos: 0..3;\nguarantee always pos' != pos;\n"},
    "W1202": {
        "case.spec": "sys i: 0..3;\nguarantee always forall i in 0..2: i >= 0;\n"
        "guarantee always i' == i;\n"
    },
    # --- what the spec means
    "E1601": {"case.spec": "// only a comment\n"},
    "W1602": {"case.spec": "env door: bool;\nassume always eventually door;\n"},
    # --- types
    "E1301": {"case.spec": "sys x: bool;\nguarantee always x && 3;\n"},
    "E1302": {"case.spec": "sys mode: {walk, stop};\nguarantee always mode == 3;\n"},
    "E1303": {
        "case.spec": "sys a: {red, green};\nsys b: {left, right};\n"
        "guarantee always a == left && b == right;\n"
    },
    "E1304": {"case.spec": "sys pos: 0..9;\nguarantee always eventually pos == 10;\n"},
    "E1305": {"case.spec": "sys x: 0..3;\nsys y: 0..3;\nguarantee always x * y == 2;\n"},
    "E1306": {"case.spec": "sys x: 0..3;\nguarantee always x + 1;\n"},
    "W1301": {"case.spec": "sys x: 0..3;\nguarantee always x' != x || x < 0;\n"},
    # --- GR(1)
    "E1401": {"case.spec": "sys x: bool;\nguarantee initially x';\n"},
    "E1402": {
        "case.spec": "env e: bool;\nsys x: bool;\nassume always e' -> x';\n"
        "guarantee always x' == e';\n"
    },
    "E1403": {"case.spec": "sys x: 0..3;\nguarantee always next(x') == x;\n"},
    "E1404": {"case.spec": "sys x: 0..3;\nguarantee reach: eventually x == 3;\n"},
    "E1405": {
        "case.spec": "env req: bool;\nsys grant: bool;\n"
        "guarantee always (req -> eventually grant);\n"
    },
    "E1406": {"case.spec": "sys x: bool;\nguarantee x;\n"},
    "E1407": {"case.spec": "env e: bool;\nsys x: bool;\nassume initially e && !x;\n"},
    "E1408": {"case.spec": "sys x: bool;\nguarantee eventually always x;\n"},
    # --- domain blocks
    "E1501": {"case.spec": 'map m {\n  grid {\n    "...."\n    "..."\n  }\n}\n'},
    "E1502": {"case.spec": 'map m {\n  grid {\n    "..A."\n    "...."\n  }\n}\n'},
    "E1503": {
        "case.spec": "map m {\n  legend { 'A' goal A; 'A' goal B; }\n"
        '  grid {\n    "A..."\n  }\n}\n'
    },
    "E1504": {"case.spec": "map m {\n  legend { 'A' gaol A; }\n  grid {\n    \"A...\"\n  }\n}\n"},
    "E1505": {"case.spec": MAP + "obstacle bob {\n  start (0, 3);\n  sped 1;\n}\n"},
    "E1506": {"case.spec": MAP + "obstacle bob {\n  start (0, 3);\n  moves 6;\n}\n"},
    "E1507": {
        "case.spec": MAP + "regions {\n  legend { 'a' left; 'b' right; }\n"
        '  grid {\n    "aabb"\n    "aa#b"\n  }\n'
        "  cells right (0, 1);\n}\n"
    },
    "E1508": {
        "case.spec": MAP + "regions {\n  legend { 'a' left; 'b' right; }\n"
        '  grid {\n    "aab."\n    "aa#b"\n  }\n}\n'
    },
    "E1509": {
        "case.spec": MAP + "regions {\n  legend { 'a' left; }\n"
        '  grid {\n    "aaa"\n    "aa#"\n  }\n}\n'
    },
    "E1510": {"case.spec": MAP + "obstacle bob {\n  start (5, 1);\n}\n"},
    "E1511": {"case.spec": MAP + "task {\n  visit A, B;\n}\n"},
    "E1512": {"case.spec": "obstacle bob {\n  start (0, 0);\n}\n"},
    "E1513": {
        "case.spec": MAP + "regions {\n  legend { 'a' left; }\n"
        '  grid {\n    "aaaa"\n    "a#a#"\n  }\n}\n'
    },
    "E1514": {"case.spec": MAP + "obstacle bob {\n  start (1, 2);\n}\n"},
    "E1515": {"case.spec": 'map m {\n  grid {\n    "##"\n    "##"\n  }\n}\n'},
    "E1516": {"case.spec": "sensor {\n  metric chebyshev;\n}\n"},
    "E1517": {"case.spec": "map m {\n  legend { 'R' start; }\n  grid {\n    \"R..R\"\n  }\n}\n"},
    "E1518": {"case.spec": "sensor {\n  range 2;\n  range 3;\n}\n"},
}
