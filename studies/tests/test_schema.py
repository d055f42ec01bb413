"""The study schema: valid files expand as documented, invalid ones fail with clear messages."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from studies.expressions import Expression, ExpressionError
from studies.sampling import cases, draw, expand
from studies.schema import StudyError, load_study, parse_study, study_profile

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def problems(text: str, model) -> str:
    with pytest.raises(StudyError) as info:
        parse_study(text, model, source="s.toml")
    return str(info.value)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.toml")), ids=lambda p: p.name)
def test_shipped_examples_are_valid(path, model, vehicle):
    model = {m.profile.name: m for m in (model, vehicle)}[study_profile(path).name]
    study = load_study(path, model)
    assert study.name == path.stem
    assert expand(study, model.mechanisms)


def test_readme_example_is_valid(model):
    readme = (EXAMPLES.parent / "README.md").read_text()
    example = readme.split("```toml\n", 1)[1].split("```", 1)[0]
    study = parse_study(example, model)
    assert study.varying == ("dr_mm", "f0_2", "wear_mm", "P2", "J2", "r2", "r3")
    assert study.auxiliary == {"dr_mm", "wear_mm"}


def test_defaults_come_from_the_fmu(model):
    study = parse_study("", model)
    assert study.stop_time == model.default_stop_time == 60.0
    assert study.mechanisms == ("rigid_axle", "differential")
    assert len(expand(study, model.mechanisms)) == 2


def test_grid_expansion_and_derived_values(model):
    study = parse_study(
        '[study]\nmechanisms = ["rigid_axle", "differential"]\n'
        "[grid]\nd = { from = 0.0, to = 0.004, n = 3 }\nf0_2 = [0.2, 0.25]\n"
        '[derived]\nr2 = "0.5 - d/2"\nr3 = "r2 + d"\n',
        model,
    )
    runs = expand(study, model.mechanisms)
    assert len(runs) == 12 and [r.run_id for r in runs] == list(range(12))
    assert [r.mechanism for r in runs] == ["rigid_axle"] * 6 + ["differential"] * 6
    assert [r.case for r in runs] == list(range(6)) * 2
    assert [(r.values["d"], r.values["f0_2"]) for r in runs[:6]] == [
        (0.0, 0.2), (0.0, 0.25), (0.002, 0.2), (0.002, 0.25), (0.004, 0.2), (0.004, 0.25)
    ]
    last = runs[5]
    assert last.values["r2"] == 0.5 - 0.004 / 2 and last.values["r3"] == last.values["r2"] + 0.004
    assert "d" not in last.settings and last.settings["f0_2"] == 0.25  # auxiliary: never sent to the FMU
    assert study.varying == ("d", "f0_2", "r2", "r3")


def test_monte_carlo_draws_are_seeded_and_per_variable(model):
    text = "[monte_carlo]\nseed = 1\nsamples = 5\nr2 = {dist = 'normal', mean = 0.5, sd = 0.001}\n"
    one = parse_study(text, model)
    two = parse_study(text + "r3 = {dist = 'uniform', low = 0.499, high = 0.501}\n", model)
    assert draw(one.monte_carlo)["r2"] == draw(two.monte_carlo)["r2"]  # adding r3 leaves r2's draws alone
    assert all(0.499 <= v <= 0.501 for v in draw(two.monte_carlo)["r3"])
    other_seed = parse_study(text.replace("seed = 1", "seed = 2"), model)
    assert draw(one.monte_carlo)["r2"] != draw(other_seed.monte_carlo)["r2"]
    # Common random numbers: every mechanism runs the same samples.
    runs = expand(one, model.mechanisms)
    assert [r.values for r in runs[:5]] == [r.values for r in runs[5:]]


def test_grid_crossed_with_monte_carlo(model):
    study = parse_study(
        "[grid]\nf0_2 = [0.2, 0.25]\n[monte_carlo]\nseed = 4\nsamples = 3\n"
        "r2 = {dist = 'triangular', low = 0.499, mode = 0.4995, high = 0.5}\n",
        model,
    )
    values = [v for v, _ in cases(study)]
    assert len(values) == 6
    assert [v["r2"] for v in values[:3]] == [v["r2"] for v in values[3:]]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("[parameters]\nr4 = 0.5\n", "[parameters] r4: unknown parameter 'r4'; the FMU's parameters: J1, J2"),
        ("[inputs]\nr2 = 0.5\n", "[inputs] r2: is a parameter of the FMU: put it in [parameters]"),
        ("[parameters]\nM12 = 1.0\n", "[parameters] M12: is an output of the FMU and cannot be set"),
        ("[parameters]\nmechanism = 2\n", "set the mechanism with [study] mechanisms"),
        ("[parameters]\nr2 = 'big'\n", "[parameters] r2: must be a finite number, got 'big'"),
        ("[parameters]\nr2 = true\n", "[parameters] r2: must be a finite number, got True"),
        ("[grid]\nr2 = {from = 0.5, to = 0.4, n = 3}\n", "[grid] r2: from must be < to"),
        ("[grid]\nr2 = {from = 0.4, to = 0.5, n = 0}\n", "[grid] r2: n must be an integer >= 1, got 0"),
        ("[grid]\nr2 = {from = 0.4, to = 0.5, n = 2.5}\n", "n must be an integer >= 1, got 2.5"),
        ("[grid]\nr2 = {from = 0.4, to = 0.5, n = 1}\n", "n = 1 needs from == to"),
        ("[grid]\nr2 = {from = 0.4, to = 0.5}\n", "[grid] r2: must be a range {from = ..., to = ..., n = ...}"),
        ("[grid]\nr2 = []\n", "[grid] r2: a list of values must be non-empty finite numbers"),
        ("[grid]\nr2 = [0.5, nan]\n", "a list of values must be non-empty finite numbers"),
        ("[grid]\nradius = [0.5]\n", "[grid] radius: unknown variable 'radius': not a parameter or input"),
        ("[monte_carlo]\nseed = 1\nsamples = 3\nr2 = {dist = 'lognormal', mean = 0.5, sd = 0.1}\n",
         "unknown distribution 'lognormal'; known: normal (mean, sd); uniform (low, high)"),
        ("[monte_carlo]\nseed = 1\nsamples = 3\nr2 = {dist = 'normal', mean = 0.5, sd = -0.1}\n", "sd must be > 0"),
        ("[monte_carlo]\nseed = 1\nsamples = 3\nr2 = {dist = 'normal', mean = 0.5}\n",
         "normal takes exactly mean, sd, got mean"),
        ("[monte_carlo]\nseed = 1\nsamples = 3\nr2 = {dist = 'uniform', low = 0.6, high = 0.5}\n", "low must be < high"),
        ("[monte_carlo]\nsamples = 3\nr2 = {dist = 'normal', mean = 0.5, sd = 0.1}\n", "[monte_carlo] seed: must be an integer"),
        ("[monte_carlo]\nseed = 1\nsamples = 0\nr2 = {dist = 'normal', mean = 0.5, sd = 0.1}\n", "samples: must be an integer >= 1"),
        ("[monte_carlo]\nseed = 1\nsamples = 3\n", "[monte_carlo]: names no variable to sample"),
        ("[derived]\nr2 = '0.5 - dr'\n", "[derived] r2: reads undefined name(s) dr"),
        ("[derived]\nr2 = \"__import__('os').getcwd()\"\n", "Call is not allowed"),
        ("[derived]\nradius = '0.5'\n", "[derived] radius: unknown variable 'radius'"),
        ("[parameters]\nr2 = 0.5\n[grid]\nr2 = [0.4]\n", "[grid] r2: is already given in [parameters]"),
        ("[study]\nmechanisms = ['rigid', 'differential']\n", "unknown mechanism 'rigid'; known: rigid_axle, differential"),
        ("[study]\nmetrics = ['peak']\n", "unknown metric 'peak'; known: M_peak"),
        ("[study]\nstop_time = -1\n", "[study] stop_time: must be > 0"),
        ("[study]\nstoptime = 10\n", "[study] stoptime: unknown key"),
        ("[sweep]\nr2 = [0.5]\n", "[sweep]: unknown table"),
        ("[run]\nstep = 0.1\nslip_time_resolution = 1.0\n", "slip_time_resolution: must not exceed step"),
        ("[plot]\nx = 'r2'\n", "[plot] x: must be a [grid] variable"),
        ("[grid]\nstatus = [1.0]\n", "'status' is a result column"),
        ("[study\n", "not valid TOML"),
    ],
)
def test_schema_errors_are_clear(model, text, expected):
    message = problems(text, model)
    assert message.startswith("s.toml: ")
    assert expected in message, message


def test_all_problems_are_reported_together(model):
    message = problems("[parameters]\nr4 = 1.0\n[grid]\nr2 = {from = 1, to = 0, n = 2}\n", model)
    assert "2 problem(s)" in message and "r4" in message and "from must be < to" in message


@pytest.mark.parametrize(
    "text, values, expected",
    [
        ("0.5 - d/2", {"d": 0.002}, 0.499),
        ("-(a + b) * 2 ** 3", {"a": 1.0, "b": 2.0}, -24.0),
        ("motor.a / 2", {"motor.a": 7200.0}, 3600.0),
    ],
)
def test_expressions_evaluate(text, values, expected):
    assert Expression(text).evaluate(values) == pytest.approx(expected)


@pytest.mark.parametrize(
    "text, message",
    [
        ("a < b", "Compare is not allowed"),
        ("x[0]", "Subscript is not allowed"),
        ("'r'", "only numbers are allowed"),
        ("abs(x)", "Call is not allowed"),
        ("0.5 +", "cannot parse"),
        ("lambda: 1", "Lambda is not allowed"),
    ],
)
def test_expressions_reject_everything_else(text, message):
    with pytest.raises(ExpressionError, match=message):
        Expression(text)


def test_expression_evaluation_errors():
    with pytest.raises(ExpressionError, match="division by zero"):
        Expression("1 / x").evaluate({"x": 0.0})
    with pytest.raises(ExpressionError, match="overflow"):
        Expression("10 ** 10 ** 10").evaluate({})
    with pytest.raises(ExpressionError, match="complex"):
        Expression("x ** 0.5").evaluate({"x": -1.0})
    assert math.isnan(Expression("x").evaluate({"x": math.nan}))


def test_study_names_its_fmu(tmp_path, model, capsys):
    """[study] fmu picks the FMU (and its profile); an unknown name is a study error."""
    from studies.cli import main
    from studies.profiles import RAILDRIVE
    from studies.schema import study_profile

    good = tmp_path / "good.toml"
    good.write_text('[study]\nfmu = "RailDrive"\nstop_time = 1.0\n')
    assert study_profile(good) is RAILDRIVE
    assert parse_study(good.read_text(), model).profile is RAILDRIVE
    bad = tmp_path / "bad.toml"
    bad.write_text('[study]\nfmu = "RailCar"\n')
    assert main(["check", str(bad)]) == 2
    assert "[study] fmu: unknown FMU 'RailCar'; known: RailDrive, RailVehicle" in capsys.readouterr().err


def test_fmu_path_from_the_environment(monkeypatch, tmp_path):
    from studies.profiles import RAILDRIVE

    monkeypatch.setenv("RAILDRIVE_FMU", str(tmp_path / "x.fmu"))
    assert RAILDRIVE.default_path() == tmp_path / "x.fmu"
    monkeypatch.delenv("RAILDRIVE_FMU")
    assert RAILDRIVE.default_path().parts[-3:] == ("target", "fmu", "RailDrive.fmu")
