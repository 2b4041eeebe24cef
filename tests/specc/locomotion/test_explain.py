"""Must-show (4): `specc rom explain FILE` text for the shipped specs."""

from __future__ import annotations

from pathlib import Path

from specc.locomotion import explain as explain_domain
from specc.pipeline import parse_domain

ROOT = Path(__file__).resolve().parents[3]
PAPER = ROOT / "specs" / "action_paper.spec"


def explain(path: str) -> str:
    return explain_domain(parse_domain(path), Path(path).name)


def test_explain_paper_spec():
    text = explain(str(PAPER))
    assert text == explain(str(PAPER))  # deterministic
    assert str(ROOT) not in text  # no absolute paths
    lines = text.splitlines()
    assert lines[0] == "action_paper.spec: locomotion constraints from the reduced-order model"
    assert (
        "maximal heading change: 24.36 deg, decided by the sagittal bound of Theorem IV.2" in text
    )
    assert "steps per 90-degree turn: 4" in text
    # the keyframe library of the lateral kernel (tests/specc/rom/test_rom_kernel.py checks it
    # against the scalar Algorithm 1): after a towards turn only the shortest away turn
    from specc import rom

    k = rom.lateral_kernel(parse_domain(str(PAPER)).locomotion)
    assert k.lengths(-22.5, 1, rom.SLOW) == (0.21,)
    assert (
        "  turn right 22.5 deg on the left foot after a towards turn (away from stance "
        "(Corollary IV.3, d_+)): step lengths [0.21] m"
    ) in text
    assert (
        "  - turn right 22.5 deg on the left stance foot with step length 0.52 m after a "
        "towards turn: away from stance (Corollary IV.3, d_+)"
    ) in text
    assert "straight on the left foot after a towards turn (straight (Theorem IV.1)): step " in text
    assert "16 headings of 22.5 deg" in text
    assert (
        "b_safety 0.52 m keeps the waypoint in columns 5..20 of a straight move (16 of 26)" in text
    )


def test_explain_names_theorem_for_an_excessive_heading_change(tmp_path):
    p = tmp_path / "wide.spec"
    p.write_text("spec wide;\nrobot { heading_changes [-30, 0, 30]; }\n")
    text = explain(str(p))
    assert "heading change -30 deg: exceeds the Theorem IV.2 limit 24.36 deg" in text
    assert "heading change +30 deg: exceeds the Theorem IV.2 limit 24.36 deg" in text
    assert "steps per 90-degree turn: none" in text


def test_explain_without_robot_block(tmp_path):
    p = tmp_path / "plain.spec"
    p.write_text("spec plain;\nenv a: bool;\nguarantee always eventually a || !a;\n")
    assert "no robot/locomotion block" in explain(str(p))


def test_explain_lists_the_speed_bands():
    """The bands section names both bands and, per keyframe kind and band, the sound lengths
    of ``specc.rom.speed_bands`` (checked against Algorithm 1 in tests/specc/rom)."""
    from specc import rom

    d = parse_domain(str(PAPER))
    b = rom.speed_bands(d.locomotion)
    text = explain(str(PAPER))
    assert (
        f"speed bands: slow {b.slow[0]:.2f}..{b.slow[1]:.2f} m/s, fast "
        f"{b.fast[0]:.2f}..{b.fast[1]:.2f} m/s"
    ) in text
    towards = ", ".join(f"{x:g}" for x in b.lengths(22.5, 1, rom.FAST))
    assert f"  left 22.5 on the left foot -> slow: from slow [], from fast [{towards}]" in text
