"""The syntax reference's examples (specc/lang/REFERENCE.md) are real: together they form a spec
that checks without errors, and each block parses into the model."""

import re
from pathlib import Path

from specc.pipeline import check_files, parse_domain

REF = Path(__file__).resolve().parents[3] / "specc" / "lang" / "REFERENCE.md"


def snippets():
    return re.findall(r"```\n(.*?)```", REF.read_text(), re.S)


def test_reference_examples_check_clean(tmp_path):
    parts = snippets()
    assert len(parts) >= 8  # items, clauses, map, regions, obstacle, sensor, task, robot
    (tmp_path / "lib").mkdir()  # the reference imports "lib/grid.spec": use the shipped one
    (tmp_path / "lib" / "grid.spec").write_text(
        (REF.parents[2] / "specs" / "lib" / "grid.spec").read_text()
    )
    p = tmp_path / "reference.spec"
    p.write_text("\n".join(parts))
    errors = [d for d in check_files([str(p)]) if d.code.startswith("E")]
    assert errors == [], errors
    dom = parse_domain(str(p))
    assert dom.map.rows == 3 and dom.regions.names == ("left", "right")
    assert dom.obstacles[0].name == "bob" and dom.sensor.range == 2
    assert dom.task.goals == ("A", "B") and dom.locomotion.h_apex == 0.985
