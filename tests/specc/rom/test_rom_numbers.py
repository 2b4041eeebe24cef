"""Paper numbers and CLI contract of specc.rom (independent hand derivations as oracles)."""

import json
import math

import numpy as np
import pytest

from specc import rom
from specc.cli import main
from specc.domain.model import Locomotion


def test_issue_step_numbers(capsys):
    assert main(["rom", "step", "--d", "0.416", "--v-c", "0.45", "--v-n", "0.6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert round(out["x_switch"], 4) == 0.2270
    assert round(out["v_switch"], 3) == 0.846
    assert round(out["t_fhws"], 3) == 0.394
    assert round(out["t_shws"], 3) == 0.278
    assert out["viable"] is True


def test_step_numbers_hand_derivation():
    # x from the current foot, apex c at 0, apex n at d: equal orbital energies at the switch
    w = math.sqrt(9.81 / 0.985)
    d, vc, vn = 0.416, 0.45, 0.6
    xs = d / 2 + (vn**2 - vc**2) / (2 * w * w * d)
    p = rom.plan_step(d, vc, vn)
    assert p.x_switch == pytest.approx(xs, abs=1e-12)
    assert p.v_switch == pytest.approx(math.sqrt(vc**2 + w * w * xs * xs), abs=1e-12)
    assert p.t_fhws == pytest.approx(math.asinh(w * xs / vc) / w, abs=1e-12)
    assert p.t_shws == pytest.approx(math.asinh(w * (d - xs) / vn) / w, abs=1e-12)


def test_limits_paper(capsys):
    argv = [
        "rom",
        "limits",
        "--omega",
        "3.15",
        "--dy2",
        "0.14",
        "--v-min",
        "0.2",
        "--v-max",
        "0.7",
        "--json",
    ]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert abs(out["max_heading_change_deg"] - 24.40) < 0.006  # paper: 24.40 (24.395 exactly)
    assert out["bound"] == "sagittal"
    steps = {t["dtheta_deg"]: t["steps_per_90_deg"] for t in out["turns"]}
    assert steps == {22.5: 4, 18.0: 5}


def test_steps_for_turn_and_limit():
    lim = rom.max_heading_change(0.14, 0.2, 0.7, omega=3.15)
    assert rom.steps_for_turn(22.5, limit=lim) == 4
    assert rom.steps_for_turn(18.0, limit=lim) == 5
    assert rom.steps_for_turn(30.0) == 3
    with pytest.raises(rom.RomError) as e:
        rom.steps_for_turn(25.0, limit=lim)
    assert e.value.code == "R0101"
    assert "Theorem IV.2" in e.value.message


def test_lateral_bound_decides_when_vmax_large():
    lim = rom.max_heading_change(0.14, 0.4, 1.2, omega=3.15)
    assert lim.bound == "lateral"
    assert lim.degrees == pytest.approx(math.degrees(math.atan(0.14 * 3.15 / 1.2)))


def test_def_v2_consistent_with_heading_limit():
    lim = rom.max_heading_change(0.14, 0.2, 0.7, omega=3.15)
    for deg, inside in ((lim.degrees - 0.01, True), (lim.degrees + 0.01, False)):
        lo, hi = rom.dy2_viable_range(3.15, math.radians(deg), 0.2, 0.7)
        assert (lo <= 0.14 <= hi) == inside


def test_model_analysis_default():
    a = rom.analyze(Locomotion())
    assert a["steps_per_90_deg_turn"] == 4
    assert a["heading_limit"]["bound"] == "sagittal"
    lib = a["turning_library"]
    assert len(lib) == 4
    assert all(r["step_lengths"] for r in lib)


def test_infeasible_model_heading():
    with pytest.raises(rom.RomError) as e:
        rom.check_model(Locomotion(heading_changes=(-30.0, 0.0, 30.0)))
    d = e.value
    assert d.code == "R0101" and "Theorem IV.2" in d.message and "30" in d.message


def test_infeasible_model_step_length():
    with pytest.raises(rom.RomError) as e:
        rom.check_model(Locomotion(step_lengths=(0.3, 0.9), v_max=1.0))
    d = e.value
    assert d.code == "R0103" and "0.9" in d.message and "v_switch" in d.message


def test_step_transitions_restricted_by_vswitch():
    m = Locomotion(v_max=0.9, step_lengths=(0.21, 0.52))
    tr = rom.viable_step_transitions(m)
    # brute force oracle on the same grid
    w = math.sqrt(9.81 / 0.985)
    grid = np.round(np.arange(0.2, 0.7001, 0.01), 10)

    def ok(d, a, b):
        xs = d / 2 + (b * b - a * a) / (2 * w * w * d)
        return 0 <= xs <= d and math.sqrt(a * a + w * w * xs * xs) <= 0.9

    for dc in m.step_lengths:
        for dn in m.step_lengths:
            arrive = [b for b in grid if any(ok(dc, a, b) for a in grid)]
            expect = bool(arrive) and all(any(ok(dn, a, b) for b in grid) for a in arrive)
            assert tr[(dc, dn)] == expect


def test_cli_bad_input_is_diagnostic(capsys):
    assert main(["rom", "limits", "--omega", "-1"]) == 2
    assert "R0102" in capsys.readouterr().err
    assert main(["rom", "step", "--d", "-0.1", "--v-c", "0.4", "--v-n", "0.4"]) == 2


def test_explain_verb(capsys, tmp_path):
    """`specc rom explain FILE` prints the locomotion stage's explanation of the spec's robot
    block; a spec that does not check is a diagnostic and exit 1, never a traceback."""
    p = tmp_path / "wide.spec"
    p.write_text("spec wide;\nrobot { heading_changes [-30, 0, 30]; }\n")
    assert main(["rom", "explain", str(p)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("wide.spec: locomotion constraints from the reduced-order model\n")
    assert "heading change +30 deg: exceeds the Theorem IV.2 limit 24.36 deg" in out
    p.write_text("spec bad;\nrobot { heading_changes; }\n")
    assert main(["rom", "explain", str(p)]) == 1
    assert "error" in capsys.readouterr().err


def test_turning_library_against_step_violations():
    """Oracle: the scalar step_violations (directional Thm IV.2, Corollary IV.3/IV.4,
    v_switch) on the same velocity grid, one transition at a time."""
    import types

    model = types.SimpleNamespace(**{**Locomotion().__dict__, "v_inc": 0.05, "v_max": 0.95})
    w = rom.omega_from_h(model.h_apex)
    grid = rom.velocity_grid(model.v_apex_min, model.v_apex_max, 0.05)
    rules = rom.turning_library(model)
    assert len(rules) == 4
    some_excluded = False
    for r in rules:
        st = 1 if r.stance == "left" else -1
        dth = math.radians(r.dtheta_deg)
        for d in model.step_lengths:
            starts = [
                vc
                for vc in grid
                if not any(
                    "Theorem IV.2" in v
                    for v in rom.step_violations(d, vc, vc, w, None, dth, model.dy2_d, st)
                )
            ]
            ok = bool(starts) and all(
                any(
                    not rom.step_violations(d, vc, vn, w, model.v_max, dth, model.dy2_d, st)
                    for vn in grid
                )
                for vc in starts
            )
            assert (float(d) in r.step_lengths) == ok, (r, d)
            some_excluded |= not ok
    assert some_excluded
