"""``python -m runtime.walk`` on bad input: a clear message naming the element at fault,
exit status 2, never a traceback."""

import json
import subprocess
import sys

import pytest

from runtime.biped.robot import FIDELITY_MODEL, SIMPLE_MAP, SIMPLE_MODEL
from runtime.errors import CODES, run_cli
from runtime.walk import main


def _run(capsys, *argv):
    rc = run_cli(lambda: main(list(argv)))
    return rc, capsys.readouterr().err


@pytest.fixture()
def models(tmp_path):
    xml = SIMPLE_MODEL.read_text()
    no_base = tmp_path / "no_base.xml"
    no_base.write_text(xml.replace('<freejoint name="base"/>', ""))
    no_feet = tmp_path / "no_feet.xml"
    no_feet.write_text(
        xml.replace('name="left_foot"', 'name="left_paddle"')
        .replace('name="right_foot"', 'name="right_paddle"')
        .replace('body1="left_foot" body2="right_foot"', 'body1="left_paddle" body2="right_paddle"')
        .replace('name="left_toe_roll"', 'name="left_ankle_x"')
        .replace('joint="left_toe_roll"', 'joint="left_ankle_x"')
    )
    bad_map = tmp_path / "map.json"
    mp = json.loads(SIMPLE_MAP.read_text())
    mp["joints"]["left_knee"] = "left_kneee"
    bad_map.write_text(json.dumps(mp))
    not_json = tmp_path / "broken.json"
    not_json.write_text("{joints: ")
    garbage = tmp_path / "garbage.xml"
    garbage.write_text("<mujoco><worldbody><body></mujoco>")
    return {
        "no_base": no_base,
        "no_feet": no_feet,
        "bad_map": bad_map,
        "not_json": not_json,
        "garbage": garbage,
        "dir": tmp_path,
    }


@pytest.mark.parametrize(
    "case, code, names",
    [
        ("no_base", "RT0103", ["floating base", "free joint", "'torso'"]),
        ("no_feet", "RT0103", ["left foot", "'left-foot'"]),
        ("bad_map", "RT0102", ["'left_kneee'", "'left_knee'"]),
        ("not_json", "RT0102", ["broken.json", "not JSON"]),
        ("garbage", "RT0101", ["garbage.xml"]),
        ("missing", "RT0101", ["missing.xml", "does not exist"]),
        ("scenario", "RT0301", ["'dance'"]),
    ],
)
def test_bad_input_is_a_diagnostic(capsys, models, case, code, names):
    if case in ("bad_map", "not_json"):
        argv = ["stand", "--short", "--model", str(SIMPLE_MODEL), "--map", str(models[case])]
    elif case == "missing":
        argv = ["stand", "--model", str(models["dir"] / "missing.xml")]
    elif case == "scenario":
        argv = ["dance"]
    else:
        argv = ["stand", "--model", str(models[case])]
    rc, err = _run(capsys, *argv)
    assert rc == 2
    assert err.startswith(f"error[{code}]"), err
    for n in names:
        assert n in err, err
    assert "Traceback" not in err


@pytest.mark.parametrize(
    "case, code, names",
    [
        ("no_base", "RT0103", ["floating base", "free joint", "'base'"]),
        ("no_feet", "RT0103", ["left foot", "'left-foot'", "'left-toe-roll'"]),
        ("bad_map", "RT0102", ["'left-kneee'", "'left_knee'"]),
    ],
)
def test_bad_agility_style_model_is_a_diagnostic(capsys, tmp_path, case, code, names):
    """The same three faults on the Digit-fidelity model (feet as sites, Agility's names)."""
    xml = FIDELITY_MODEL.read_text()
    model, argv = tmp_path / f"{case}.xml", []
    if case == "no_base":
        xml = xml.replace('<freejoint name="base"/>', "")
    elif case == "no_feet":  # no site/body named for a foot, no toe-roll joint
        xml = xml.replace('name="left-foot"', 'name="left-sole"').replace(
            '<joint name="left-toe-roll"', '<joint name="left-ankle-x"'
        )
    else:
        bad = tmp_path / "map.json"
        bad.write_text(json.dumps({"joints": {"left_knee": "left-kneee"}}))
        argv = ["--map", str(bad)]
    model.write_text(xml)
    rc, err = _run(capsys, "stand", "--short", "--model", str(model), *argv)
    assert rc == 2
    assert err.startswith(f"error[{code}]"), err
    for n in names:
        assert n in err, err
    assert "Traceback" not in err


def test_every_runtime_code_raised_in_biped_is_registered():
    import re
    from pathlib import Path

    import runtime

    root = Path(runtime.__file__).parent
    used = set()
    for p in [*root.joinpath("biped").glob("*.py"), root / "walk.py"]:
        used |= set(re.findall(r'"(RT\d{4})"', p.read_text()))
    assert used and used <= set(CODES), used - set(CODES)


def test_cli_exit_status_and_warnings_in_a_real_process(models):
    p = subprocess.run(
        [sys.executable, "-m", "runtime.walk", "stand", "--model", str(models["no_base"])],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2 and "error[RT0103]" in p.stderr and "Traceback" not in p.stderr
