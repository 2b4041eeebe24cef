"""Domain blocks (``map``, ``regions``, ``obstacle``, ``sensor``, ``task``, ``robot``) to
``specc.domain.model`` types, with their checks (ragged rows, unknown symbols, regions that
overlap or leave free cells uncovered, unknown settings, bad values, cells off the map)."""

from __future__ import annotations

import difflib
import math

from specc.domain import model as M
from specc.lang import ast as A

MAP_ATTRS = ("free", "obstacle", "goal", "stairs", "height", "forbidden", "start")
DIRS = M.DIRECTIONS
ALIASES = {
    "dy1_d": "dy1",
    "dy2_d": "dy2",
    "neighbourhood": "moves",
    "neighborhood": "moves",
    "cellsize": "cell_size",
}

SCHEMA = {
    "map": {"cell_size": "pos_float"},
    "regions": {"rect": "rect", "cells": "cells"},
    "obstacle": {"start": "start", "speed": "pos_int", "moves": "nbhd", "forbidden": "forbidden"},
    "sensor": {
        "range": "nonneg_int",
        "metric": ("chebyshev", "manhattan", "euclidean"),
        "occlusion": "onoff",
    },
    "task": {"visit": "names", "belief": ("individual", "joint", "none")},
    "robot": {
        "h_apex": "pos_float",
        "g": "pos_float",
        "v_apex": "range",
        "v_max": "pos_float",
        "dy1": "nonneg_float",
        "dy2": "nonneg_float",
        "step_lengths": "floats",
        "heading_changes": "floats",
        "step_heights": "floats",
        "b_safety": "nonneg_float",
        "fine_cells": "pos_int",
    },
}
HELP_VALUE = {
    "pos_float": "a positive number, e.g. `2.7`",
    "nonneg_float": "a number >= 0, e.g. `0.14`",
    "pos_int": "a positive integer",
    "nonneg_int": "an integer >= 0",
    "nbhd": "4 (N, E, S, W) or 8 (with diagonals)",
    "onoff": "`on` or `off`",
    "range": "a range `lo..hi`, e.g. `0.2..0.7`",
    "floats": "a list of numbers, e.g. `[0.21, 0.28]` or `0.21, 0.28`",
    "names": "goal names from the map legend, e.g. `visit A, B;`",
    "start": "a cell `(row, col)` or `anywhere`",
    "forbidden": "cells `(row, col), ...` or map symbols `'x'`",
    "rect": "a region name and a rectangle, e.g. `rect left (0, 0)..(2, 3);`",
    "cells": "a region name and cells, e.g. `cells left (0, 0), (0, 1);`",
}


class _Bad(Exception):
    def __init__(self, sp, msg):
        self.sp = sp
        self.msg = msg


def _flat(setting: A.Setting) -> list:
    out = []
    for g in setting.groups:
        for v in g:
            if v.kind == "list":
                out.extend(v.v)
            else:
                out.append(v)
    return out


class _Values:
    def __init__(self, ck):
        self.ck = ck

    def num(self, v: A.Value) -> float:
        if v.kind in ("int", "float"):
            return float(v.v)
        if v.kind == "name":
            c = self.ck.consts.get(v.v)
            if c is not None and c[0].t == "int":
                return float(c[0].c)
        raise _Bad(v.sp, "a number")

    def int_(self, v: A.Value) -> int:
        if v.kind == "int":
            return int(v.v)
        if v.kind == "name":
            c = self.ck.consts.get(v.v)
            if c is not None and c[0].t == "int":
                return int(c[0].c)
        raise _Bad(v.sp, "an integer")

    def cell(self, v: A.Value) -> tuple:
        if v.kind != "cell":
            raise _Bad(v.sp, "a cell `(row, col)`")
        return (self.int_(v.v[0]), self.int_(v.v[1]))

    def name(self, v: A.Value) -> str:
        if v.kind != "name":
            raise _Bad(v.sp, "a name")
        return v.v


def _one(setting: A.Setting):
    vals = _flat(setting)
    if len(vals) != 1 or len(setting.groups) != 1:
        raise _Bad(setting.sp, "exactly one value")
    return vals[0]


def build_domain(ck, blocks) -> M.DomainSpec:
    vals = _Values(ck)
    by_kind: dict = {}
    for b, f in blocks:
        kind = "robot" if b.kind == "locomotion" else b.kind
        by_kind.setdefault(kind, []).append((b, f))
    for kind, lst in by_kind.items():
        if kind != "obstacle" and len(lst) > 1:
            b, f = lst[1]
            p, pf = lst[0]
            ck.err(
                "E1512",
                f"a second `{b.kind}` block (the first is at {pf.path}:{p.kind_sp[0]})",
                b.kind_sp,
                file=f,
                help=f"a spec has at most one `{b.kind}` block; merge them",
            )
    gmap = None
    grid_chars = None  # the map's rows, for regions and symbol lookups
    if "map" in by_kind:
        gmap, grid_chars = _map(ck, vals, *by_kind["map"][0])
    regions = None
    if "regions" in by_kind:
        b, f = by_kind["regions"][0]
        if gmap is None:
            if "map" not in by_kind:
                ck.err(
                    "E1512",
                    "`regions` needs a `map` block",
                    b.kind_sp,
                    file=f,
                    help="belief regions are an overlay of the map; add a `map` block",
                )
        else:
            regions = _regions(ck, vals, b, f, gmap)
    obstacles = []
    names = set()
    for i, (b, f) in enumerate(by_kind.get("obstacle", [])):
        if gmap is None and "map" not in by_kind:
            ck.err(
                "E1512",
                "`obstacle` needs a `map` block",
                b.kind_sp,
                file=f,
                help="obstacles move on the map's cells; add a `map` block",
            )
            continue
        name = b.name or f"obstacle{i}"
        if name in names:
            ck.err(
                "E1202",
                f"two obstacles are called `{name}`",
                b.name_sp or b.kind_sp,
                file=f,
                help="give each obstacle its own name",
            )
        names.add(name)
        ob = _obstacle(ck, vals, b, f, name, gmap, grid_chars)
        if ob is not None:
            obstacles.append(ob)
    sensor = None
    if "sensor" in by_kind:
        sensor = _sensor(ck, vals, *by_kind["sensor"][0])
    task = None
    if "task" in by_kind:
        task = _task(ck, vals, *by_kind["task"][0], gmap)
    loco = None
    if "robot" in by_kind:
        loco = _robot(ck, vals, *by_kind["robot"][0])
    return M.DomainSpec(
        map=gmap,
        regions=regions,
        obstacles=tuple(obstacles),
        sensor=sensor,
        task=task,
        locomotion=loco,
    )


def _settings(ck, vals, b: A.Block, f, kind) -> dict:
    """Validate the settings of a block against SCHEMA; returns key -> Setting."""
    schema = SCHEMA[kind]
    out = {}
    for s in b.settings:
        key = ALIASES.get(s.key, s.key)
        if key not in schema:
            m = difflib.get_close_matches(key, list(schema), n=1, cutoff=0.5)
            art = "an" if b.kind[0] in "aeiou" else "a"
            ck.err(
                "E1505",
                f"unknown setting `{s.key}` in {art} `{b.kind}` block",
                s.key_sp,
                file=f,
                help=(f"did you mean `{m[0]}`? " if m else "")
                + f"`{b.kind}` takes: "
                + ", ".join(sorted(schema)),
            )
            continue
        if key in out and key not in ("rect", "cells", "forbidden"):
            ck.err(
                "E1518",
                f"`{s.key}` is set twice",
                s.key_sp,
                file=f,
                help="keep one of the two settings",
            )
            continue
        out.setdefault(key, []).append(s)
    return out


def _bad_value(ck, f, s: A.Setting, kind, e: _Bad, key):
    spec = SCHEMA[kind][key]
    want = (
        HELP_VALUE.get(spec)
        if isinstance(spec, str)
        else "one of " + ", ".join(f"`{x}`" for x in spec)
    )
    ck.err(
        "E1506",
        f"bad value for `{s.key}`: expected {e.msg}",
        e.sp,
        file=f,
        help=f"`{s.key}` takes {want}",
    )


def _check_cell(ck, f, c, sp, gmap, what) -> bool:
    if gmap is not None and not gmap.in_bounds(c):
        ck.err(
            "E1510",
            f"{what} {c} is outside the map ({gmap.rows} rows x {gmap.cols} columns)",
            sp,
            file=f,
            help="cells are (row, col), counted from 0 at the top-left corner",
        )
        return False
    return True


# ----------------------------------------------------------------------------- map


def _map(ck, vals, b: A.Block, f):
    st = _settings(ck, vals, b, f, "map")
    cell_size = M.CELL_SIZE
    if "cell_size" in st:
        s = st["cell_size"][0]
        try:
            cell_size = vals.num(_one(s))
            if not cell_size > 0:
                raise _Bad(s.sp, "a positive number")
        except _Bad as e:
            _bad_value(ck, f, s, "map", e, "cell_size")
            cell_size = M.CELL_SIZE
    # legend
    legend = {".": ("free", None, []), "#": ("obstacle", None, [])}
    builtin = set(legend)
    for entries in b.legends:
        for en in entries:
            if en.char in legend and en.char not in builtin:
                ck.err(
                    "E1503",
                    f"the symbol '{en.char}' is defined twice in the legend",
                    en.char_sp,
                    file=f,
                    help="each symbol has one meaning; merge the entries",
                )
                continue
            builtin.discard(en.char)
            attrs = []
            for at in en.attrs:
                name = at.name
                if name not in MAP_ATTRS:
                    m = difflib.get_close_matches(name, MAP_ATTRS, n=1, cutoff=0.5)
                    ck.err(
                        "E1504",
                        f"unknown legend attribute `{name}`",
                        at.name_sp,
                        file=f,
                        help=(f"did you mean `{m[0]}`? " if m else "")
                        + "map symbols can be: "
                        + ", ".join(MAP_ATTRS),
                    )
                    continue
                try:
                    attrs.append(_map_attr(vals, at))
                except _Bad as e:
                    ck.err(
                        "E1506",
                        f"bad value for `{name}`: expected {e.msg}",
                        e.sp,
                        file=f,
                        help="legend forms: `free`, `obstacle`, `goal NAME`, `stairs N|E|S|W`, "
                        "`height METRES`, `forbidden`, `start`",
                    )
            legend[en.char] = ("entry", en, attrs)
    # grid
    if not b.grids:
        ck.err(
            "E1516",
            "the map has no `grid`",
            b.kind_sp,
            file=f,
            help='add `grid { "...." "...." }` with one quoted string per row',
        )
        return None, None
    if len(b.grids) > 1:
        ck.err(
            "E1512",
            "the map has two `grid` blocks",
            b.grids[1].sp,
            file=f,
            help="put all rows into one `grid { ... }`",
        )
    rows = b.grids[0].rows
    if not rows or not rows[0][0]:
        ck.err(
            "E1515",
            "the map grid is empty",
            b.grids[0].sp,
            file=f,
            help='write one quoted string per row, e.g. "..#.."',
        )
        return None, None
    width = len(rows[0][0])
    ok = True
    for i, (text, sp) in enumerate(rows):
        if len(text) != width:
            ck.err(
                "E1501",
                f"row {i} of the map has {len(text)} cells, row 0 has {width}",
                sp,
                file=f,
                help="all rows of a grid have the same length; pad with '.' or '#'",
            )
            ok = False
    unknown = {}
    for text, sp in rows:
        for j, ch in enumerate(text):
            if ch not in legend and ch not in unknown:
                unknown[ch] = (sp[0], sp[1] + j, sp[0], sp[1] + j + 1)
    for ch, sp in unknown.items():
        ck.err(
            "E1502",
            f"the symbol '{ch}' is not in the legend",
            sp,
            file=f,
            help=f"add it to the legend, e.g. `legend {{ '{ch}' free; }}`; the built-in "
            "symbols are '.' (free) and '#' (obstacle)",
        )
        ok = False
    if not ok:
        return None, None
    static, forbidden = set(), set()
    goals: dict = {}
    heights, stairs = [], []
    starts = []
    for r, (text, sp) in enumerate(rows):
        for c, ch in enumerate(text):
            kind, en, attrs = legend[ch]
            if kind == "obstacle":
                static.add((r, c))
                continue
            if kind == "free":
                continue
            for a, val in attrs:
                if a == "obstacle":
                    static.add((r, c))
                elif a == "goal":
                    goals.setdefault(val, set()).add((r, c))
                elif a == "height":
                    if val != 0.0:
                        heights.append(((r, c), val))
                elif a == "stairs":
                    stairs.append(((r, c), val))
                elif a == "forbidden":
                    forbidden.add((r, c))
                elif a == "start":
                    starts.append(((r, c), (sp[0], sp[1] + c, sp[0], sp[1] + c + 1)))
    start = None
    if len(starts) > 1:
        ck.err(
            "E1517",
            f"the start symbol is used {len(starts)} times; the robot has one start",
            starts[1][1],
            file=f,
            help="mark one start cell, or none",
        )
    elif starts:
        start = starts[0][0]
        if start in static:
            ck.err(
                "E1514",
                f"the start cell {start} is a static obstacle",
                starts[0][1],
                file=f,
                help="a cell cannot be both `start` and `obstacle`",
            )
    if len(static) == len(rows) * width:
        ck.err(
            "E1515",
            "the map has no free cell",
            b.grids[0].sp,
            file=f,
            help="mark free cells with '.'",
        )
    gmap = M.GridMap(
        name=b.name or "map",
        rows=len(rows),
        cols=width,
        cell_size=cell_size,
        static=frozenset(static),
        goals=tuple((g, frozenset(cs)) for g, cs in goals.items()),
        heights=tuple(heights),
        stairs=tuple(stairs),
        forbidden=frozenset(forbidden),
        start=start,
        span=ck.span(b.sp, f),
    )
    return gmap, [t for t, _ in rows]


def _map_attr(vals, at: A.LegendAttr):
    n = at.name
    v = at.values
    if n in ("free", "obstacle", "forbidden", "start"):
        if v:
            raise _Bad(v[0].sp, f"nothing after `{n}`")
        return (n, None)
    if len(v) != 1:
        raise _Bad(
            at.sp,
            {
                "goal": "a goal name",
                "stairs": "a direction N, E, S or W",
                "height": "a height in metres",
            }[n],
        )
    if n == "goal":
        return (n, vals.name(v[0]))
    if n == "stairs":
        d = v[0].v if v[0].kind == "name" else None
        if d not in DIRS:
            raise _Bad(v[0].sp, "a direction N, E, S or W")
        return (n, d)
    return (n, vals.num(v[0]))


# ----------------------------------------------------------------------------- regions


def _regions(ck, vals, b: A.Block, f, gmap: M.GridMap):
    st = _settings(ck, vals, b, f, "regions")
    names: list = []
    cells: dict = {}  # name -> set
    owner: dict = {}  # cell -> (name, span)
    overlaps = []
    reported = set()  # cells with an error of their own (not also "uncovered")
    cell_sp = {}  # cell -> span of its character in the overlay

    def add(name, cell, sp):
        if name not in cells:
            names.append(name)
            cells[name] = set()
        if cell in owner and owner[cell][0] != name:
            overlaps.append((cell, owner[cell][0], name, sp))
            return
        owner.setdefault(cell, (name, sp))
        cells[name].add(cell)

    legend = {}
    for entries in b.legends:
        for en in entries:
            if en.char in legend:
                ck.err(
                    "E1503",
                    f"the symbol '{en.char}' is defined twice in the legend",
                    en.char_sp,
                    file=f,
                    help="each symbol names one region",
                )
                continue
            rnames = []
            for at in en.attrs:
                if at.name == "region" and len(at.values) == 1 and at.values[0].kind == "name":
                    rnames.append(at.values[0].v)
                elif at.name in ("none", "free") and not at.values:
                    pass
                elif at.name == "obstacle" and not at.values:
                    rnames.append("#")
                elif not at.values:
                    rnames.append(at.name)
                else:
                    ck.err(
                        "E1504",
                        "a region legend entry is `'a' NAME;` (or `'a' region NAME;`)",
                        at.sp,
                        file=f,
                        help="e.g. `legend { 'a' left; 'b' right; }`",
                    )
            legend[en.char] = rnames
    legend.setdefault("#", ["#"])
    legend.setdefault(".", [])
    if b.grids:
        rows = b.grids[0].rows
        if len(rows) != gmap.rows or any(len(t) != gmap.cols for t, _ in rows):
            bad = next(((t, sp) for t, sp in rows if len(t) != gmap.cols), None)
            ck.err(
                "E1509",
                f"the regions grid is {len(rows)} x "
                f"{len(rows[0][0]) if rows else 0}, the map is "
                f"{gmap.rows} x {gmap.cols}",
                bad[1] if bad else b.grids[0].sp,
                file=f,
                help="the overlay must have the map's rows and columns exactly",
            )
            return None
        unknown = {}
        for r, (text, sp) in enumerate(rows):
            for c, ch in enumerate(text):
                csp = (sp[0], sp[1] + c, sp[0], sp[1] + c + 1)
                cell_sp[(r, c)] = csp
                if ch not in legend:
                    reported.add((r, c))
                    unknown.setdefault(ch, csp)
                    continue
                for nm in legend[ch]:
                    if nm == "#":
                        if (r, c) not in gmap.static:
                            reported.add((r, c))
                            ck.err(
                                "E1513",
                                f"cell {(r, c)} is '#' in the regions overlay but free in the map",
                                csp,
                                file=f,
                                help="'#' in the overlay marks the map's static obstacles",
                            )
                        continue
                    if (r, c) in gmap.static:
                        reported.add((r, c))
                        ck.err(
                            "E1513",
                            f"cell {(r, c)} is a static obstacle in the map but in "
                            f"region `{nm}` in the regions overlay",
                            csp,
                            file=f,
                            help="regions cover free cells only: write '#' there in the "
                            "overlay, or free the cell in the map",
                        )
                        continue
                    add(nm, (r, c), csp)
        for ch, sp in unknown.items():
            ck.err(
                "E1502",
                f"the symbol '{ch}' is not in the regions legend",
                sp,
                file=f,
                help=f"add `'{ch}' NAME;` to the regions legend ('.' = no region, '#' = obstacle)",
            )
    for s in st.get("rect", []):
        try:
            fl = _flat(s)
            if len(fl) != 2 or fl[1].kind != "rect":
                raise _Bad(s.sp, "a region name and a rectangle `(r0, c0)..(r1, c1)`")
            name = vals.name(fl[0])
            (r0, c0), (r1, c1) = vals.cell(fl[1].v[0]), vals.cell(fl[1].v[1])
        except _Bad as e:
            _bad_value(ck, f, s, "regions", e, "rect")
            continue
        for cell in ((r0, c0), (r1, c1)):
            if not _check_cell(ck, f, cell, s.sp, gmap, "the corner"):
                break
        else:
            for r in range(min(r0, r1), max(r0, r1) + 1):
                for c in range(min(c0, c1), max(c0, c1) + 1):
                    if (r, c) not in gmap.static:
                        add(name, (r, c), s.sp)
    for s in st.get("cells", []):
        try:
            fl = _flat(s)
            name = vals.name(fl[0]) if fl else None
            cs = [vals.cell(v) for v in fl[1:]]
            if name is None or not cs:
                raise _Bad(s.sp, "a region name and cells")
        except _Bad as e:
            _bad_value(ck, f, s, "regions", e, "cells")
            continue
        for cell in cs:
            if _check_cell(ck, f, cell, s.sp, gmap, "the cell"):
                if cell in gmap.static:
                    ck.err(
                        "E1513",
                        f"cell {cell} of region `{name}` is a static obstacle",
                        s.sp,
                        file=f,
                        help="regions cover free cells only",
                    )
                else:
                    add(name, cell, s.sp)
    for cell, a, bname, sp in overlaps[:5]:
        ck.err(
            "E1507",
            f"belief regions `{a}` and `{bname}` overlap at cell {cell}",
            sp,
            file=f,
            help="belief regions partition the free cells: each cell belongs to exactly one region",
        )
    free = [c for c in gmap.free_cells() if c not in owner]
    todo = [c for c in free if c not in reported]
    if todo and not overlaps:
        shown = ", ".join(str(c) for c in todo[:5]) + (", ..." if len(todo) > 5 else "")
        ck.err(
            "E1508",
            f"{len(todo)} free cell(s) are in no belief region: {shown}",
            cell_sp.get(todo[0], b.grids[0].sp if b.grids else b.kind_sp),
            file=f,
            help="every free cell of the map must belong to one region; give those cells a "
            "region symbol",
        )
    if overlaps or free:
        return None
    return M.Regions(tuple(names), tuple(frozenset(cells[n]) for n in names), ck.span(b.sp, f))


# ----------------------------------------------------------------------------- obstacle, sensor, task, robot


def _obstacle(ck, vals, b, f, name, gmap, grid_chars):
    st = _settings(ck, vals, b, f, "obstacle")
    kw = {}
    for key, ss in st.items():
        s = ss[0]
        try:
            if key == "start":
                v = _one(s)
                if v.kind == "name" and v.v == "anywhere":
                    kw["start"] = None
                else:
                    c = vals.cell(v)
                    if _check_cell(ck, f, c, v.sp, gmap, "the start cell"):
                        if gmap is not None and c in gmap.static:
                            ck.err(
                                "E1514",
                                f"obstacle `{name}` starts on a static obstacle {c}",
                                v.sp,
                                file=f,
                                help="choose a free cell",
                            )
                        kw["start"] = c
            elif key == "speed":
                k = vals.int_(_one(s))
                if k < 1:
                    raise _Bad(s.sp, "a positive integer")
                kw["speed"] = k
            elif key == "moves":
                k = vals.int_(_one(s))
                if k not in (4, 8):
                    raise _Bad(s.sp, "4 or 8")
                kw["neighbourhood"] = k
            elif key == "forbidden":
                cs = set()
                for s2 in ss:
                    for v in _flat(s2):
                        if v.kind == "char":
                            if grid_chars is not None:
                                hits = {
                                    (r, c)
                                    for r, t in enumerate(grid_chars)
                                    for c, ch in enumerate(t)
                                    if ch == v.v
                                }
                                if not hits:
                                    ck.err(
                                        "E1502",
                                        f"the symbol '{v.v}' does not occur in the map",
                                        v.sp,
                                        file=f,
                                        help="`forbidden 'x';` names the map cells drawn "
                                        "with that symbol",
                                    )
                                cs |= hits
                        else:
                            c = vals.cell(v)
                            if _check_cell(ck, f, c, v.sp, gmap, "the cell"):
                                cs.add(c)
                kw["forbidden"] = frozenset(cs)
        except _Bad as e:
            _bad_value(ck, f, s, "obstacle", e, key)
    return M.Obstacle(name=name, span=ck.span(b.sp, f), **kw)


def _sensor(ck, vals, b, f):
    st = _settings(ck, vals, b, f, "sensor")
    kw = {}
    for key, ss in st.items():
        s = ss[0]
        try:
            v = _one(s)
            if key == "range":
                k = vals.int_(v)
                if k < 0:
                    raise _Bad(v.sp, "an integer >= 0")
                kw["range"] = k
            elif key == "metric":
                if v.kind != "name" or v.v not in SCHEMA["sensor"]["metric"]:
                    raise _Bad(v.sp, "chebyshev, manhattan or euclidean")
                kw["metric"] = v.v
            elif key == "occlusion":
                if v.kind != "name" or v.v not in ("on", "off", "true", "false"):
                    raise _Bad(v.sp, "`on` or `off`")
                kw["occlusion"] = v.v in ("on", "true")
        except _Bad as e:
            _bad_value(ck, f, s, "sensor", e, key)
    if "range" not in kw:
        if "range" not in st:
            ck.err(
                "E1516",
                "the sensor has no `range`",
                b.kind_sp,
                file=f,
                help="add e.g. `range 2;` (in cells)",
            )
        return None
    return M.Sensor(span=ck.span(b.sp, f), **kw)


def _task(ck, vals, b, f, gmap):
    st = _settings(ck, vals, b, f, "task")
    kw = {}
    for key, ss in st.items():
        s = ss[0]
        try:
            if key == "visit":
                goals = []
                for v in _flat(s):
                    g = vals.name(v)
                    if gmap is not None and g not in dict(gmap.goals):
                        known = [n for n, _ in gmap.goals]
                        m = difflib.get_close_matches(g, known, n=1, cutoff=0.5)
                        ck.err(
                            "E1511",
                            f"the goal `{g}` is not in the map",
                            v.sp,
                            file=f,
                            help=(f"did you mean `{m[0]}`? " if m else "")
                            + (
                                "the map's goals are " + ", ".join(known)
                                if known
                                else "mark goal cells in the map legend, e.g. `'A' goal A;`"
                            ),
                        )
                    goals.append(g)
                kw["goals"] = tuple(goals)
            elif key == "belief":
                v = _one(s)
                if v.kind != "name" or v.v not in SCHEMA["task"]["belief"]:
                    raise _Bad(v.sp, "individual, joint or none")
                kw["belief"] = v.v
        except _Bad as e:
            _bad_value(ck, f, s, "task", e, key)
    return M.Task(span=ck.span(b.sp, f), **kw)


def _robot(ck, vals, b, f):
    st = _settings(ck, vals, b, f, "robot")
    kw = {}
    field = {"dy1": "dy1_d", "dy2": "dy2_d"}
    for key, ss in st.items():
        s = ss[0]
        spec = SCHEMA["robot"][key]
        try:
            if spec in ("pos_float", "nonneg_float"):
                x = vals.num(_one(s))
                if not math.isfinite(x) or x < 0 or (spec == "pos_float" and x == 0):
                    raise _Bad(s.sp, HELP_VALUE[spec])
                kw[field.get(key, key)] = x
            elif spec == "pos_int":
                k = vals.int_(_one(s))
                if k < 1:
                    raise _Bad(s.sp, "a positive integer")
                kw[key] = k
            elif spec == "range":
                v = _one(s)
                if v.kind != "range":
                    raise _Bad(v.sp, "a range `lo..hi`")
                lo, hi = vals.num(v.v[0]), vals.num(v.v[1])
                if not 0 <= lo <= hi:
                    raise _Bad(v.sp, "a range `lo..hi` with 0 <= lo <= hi")
                kw["v_apex_min"], kw["v_apex_max"] = lo, hi
            elif spec == "floats":
                xs = tuple(vals.num(v) for v in _flat(s))
                if not xs:
                    raise _Bad(s.sp, "at least one number")
                kw[key] = xs
        except _Bad as e:
            _bad_value(ck, f, s, "robot", e, key)
    return M.Locomotion(span=ck.span(b.sp, f), **kw)
