"""Scenario loading: shipped files validate, bad files give the documented one-line error,
overrides go through the same checks, SI conversion, fuzzing, and the dict round trip."""

from __future__ import annotations

import dataclasses
import json
import math
import pickle
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mjroll import atmosphere, config, units
from mjroll.config import ScenarioError

ROOT = Path(__file__).resolve().parents[2]
SCENARIO_DIR = ROOT / "scenarios"
SHIPPED = sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))
FIG5 = SCENARIO_DIR / "paper_fig5.yaml"


def fig5_text() -> str:
    return FIG5.read_text()


def write(tmp_path, text, name="x.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def load_error(path, overrides=()) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        config.load_scenario(path, overrides)
    err = info.value
    assert "\n" not in str(err) and "\r" not in str(err)
    return err


# ---------------------------------------------------------------------------- shipped files


def test_expected_scenarios_are_shipped():
    assert {"parked", "towed", "drop", "paper_fig5"} <= set(SHIPPED)
    assert set(SHIPPED) <= set(config.list_builtin_scenarios())


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_scenario_validates(name):
    path = config.builtin_scenario_path(name)
    scenario = config.load_scenario(path)
    assert scenario.name == name
    assert Path(scenario.source) == path
    assert scenario.vehicle.gross_weight == pytest.approx(21000 * units.LB)
    assert scenario.environment.temperature == pytest.approx(288.15)
    assert scenario.environment.density_altitude == pytest.approx(0.0, abs=1e-6)
    assert path.read_text().lstrip().startswith("#"), "each scenario starts with a source header"


def test_shipped_scenarios_contents():
    parked = config.load_scenario(config.builtin_scenario_path("parked"))
    assert parked.procedure.kind == "parked"
    assert parked.stop.max_time == 5.0 and parked.simulation.settle_time == 3.0
    towed = config.load_scenario(config.builtin_scenario_path("towed"))
    assert towed.procedure.kind == "tow"
    assert towed.procedure.tow_speed == pytest.approx(10 * units.KT)
    assert towed.procedure.tow_force is None
    assert towed.stop.max_distance == pytest.approx(500.0, rel=0.05)
    assert towed.initial.speed == 0.0
    drop = config.load_scenario(config.builtin_scenario_path("drop"))
    assert drop.procedure.kind == "parked"
    assert drop.initial.drop_height == pytest.approx(0.3)
    assert drop.simulation.settle_time == 0.0


def test_paper_fig5_values_in_si():
    s = config.load_scenario(FIG5)
    p = s.procedure
    assert p.kind == "continued_takeoff"
    assert s.vehicle.gross_weight == pytest.approx(9525.44, abs=0.005)   # 21000 lb
    assert p.liftoff_speed == pytest.approx(23.15, abs=0.005)             # 45 kt
    assert p.cdp_height == pytest.approx(22.555, abs=0.0005)              # 74 ft
    assert p.oei_torque is None and p.takeoff_torque is None   # the engine deck's ratings
    assert p.ground_roll_torque == pytest.approx(0.5)
    assert p.toss is None                                                 # computed
    assert p.end_height == pytest.approx(35 * units.FT)
    assert s.pilot.controller == "paper"
    assert s.engine_failure.at == "cdp" and s.engine_failure.recognition_time == 0.0
    assert s.stop.max_time == 150.0
    assert s.environment.pressure_altitude == 0.0
    # fields of other kinds are None
    assert p.tow_speed is None and p.collective is None


def test_builtin_scenario_path_and_errors():
    assert config.builtin_scenario_path("parked.yaml") == config.builtin_scenario_path("parked")
    with pytest.raises(ScenarioError) as info:
        config.builtin_scenario_path("parkd")
    text = str(info.value)
    assert "parkd" in text and "parked" in text and "paper_fig5" in text and "\n" not in text
    with pytest.raises(ScenarioError):
        config.builtin_scenario_path("../scenarios/parked")


def test_builtin_prefers_installed_copy(tmp_path, monkeypatch):
    import mjroll

    pkg = tmp_path / "mjroll"
    (pkg / "_scenarios").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "_scenarios" / "parked.yaml").write_text("name: installed\n")
    (tmp_path / "scenarios").mkdir()
    (tmp_path / "scenarios" / "extra.yaml").write_text("name: extra\n")
    monkeypatch.setattr(mjroll, "__file__", str(pkg / "__init__.py"))
    assert config.builtin_scenario_path("parked") == pkg / "_scenarios" / "parked.yaml"
    assert config.builtin_scenario_path("extra") == tmp_path / "scenarios" / "extra.yaml"
    assert config.list_builtin_scenarios() == ["extra", "parked"]


# ---------------------------------------------------------------------------- bad files

BAD_FILES = [
    # (id, text transform, dotted key or None, text that must appear)
    ("unknown key", lambda t: t.replace("cdp_height_ft", "cdp_hieght_ft"),
     "procedure.cdp_hieght_ft", "unknown key; did you mean 'cdp_height_ft'?"),
    ("unknown section", lambda t: t.replace("stop:", "stp:"),
     "stp", "did you mean 'stop'?"),
    ("missing unit suffix", lambda t: t.replace("gross_weight_lb", "gross_weight"),
     "vehicle.gross_weight", "missing unit suffix; write gross_weight_lb or gross_weight_kg"),
    ("wrong unit suffix", lambda t: t.replace("gross_weight_lb", "gross_weight_ft"),
     "vehicle.gross_weight_ft", "write gross_weight_lb or gross_weight_kg"),
    ("negative weight", lambda t: t.replace("gross_weight_lb: 21000", "gross_weight_lb: -5"),
     "vehicle.gross_weight_lb", "= -5: must be between 12000 and 23000 lb"),
    ("weight in kg out of range", lambda t: t.replace("gross_weight_lb: 21000", "gross_weight_kg: 99"),
     "vehicle.gross_weight_kg", "must be between 5443.11 and 10432.6 kg (12000 to 23000 lb)"),
    ("wrong type string", lambda t: t.replace("liftoff_speed_kt: 45", "liftoff_speed_kt: fast"),
     "procedure.liftoff_speed_kt", "must be a number between 10 and 100 kt, not a string"),
    ("wrong type quoted number", lambda t: t.replace("liftoff_speed_kt: 45", "liftoff_speed_kt: '45'"),
     "procedure.liftoff_speed_kt", "not a string"),
    ("wrong type bool", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: true"),
     "procedure.cdp_height_ft", "not a boolean"),
    # YAML 1.1's yes/no/on/off are text for the strict reader (YAML 1.2), so a number key
    # refuses them as a string rather than reading a boolean
    ("yes is text", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: yes"),
     "procedure.cdp_height_ft", "not a string"),
    ("wrong type list", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: [74]"),
     "procedure.cdp_height_ft", "not a list"),
    ("NaN", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: .nan"),
     "procedure.cdp_height_ft", "= .nan: must be a finite number between 0 and 400 ft"),
    ("inf", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: -.inf"),
     "procedure.cdp_height_ft", "must be a finite number"),
    ("null not allowed", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: null"),
     "procedure.cdp_height_ft", "must be a number between 0 and 400 ft"),
    ("key of another kind", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: 74\n  tow_speed_kt: 5"),
     "procedure.tow_speed_kt", "not used by procedure kind 'continued_takeoff' (it belongs to kind tow)"),
    ("takeoff key in parked", lambda t: t.replace("kind: continued_takeoff", "kind: parked"),
     "procedure.ground_roll_torque_pct", "not used by procedure kind 'parked'"),
    ("both spellings", lambda t: t.replace("gross_weight_lb: 21000", "gross_weight_lb: 21000\n  gross_weight_kg: 9525"),
     "vehicle.gross_weight_kg", "gross_weight is given twice (gross_weight_lb and gross_weight_kg)"),
    ("oat and isa deviation", lambda t: t.replace("isa_deviation_c: 0", "isa_deviation_c: 0\n  oat_c: 15"),
     "environment.isa_deviation_c", "give only one of oat"),
    ("required missing", lambda t: t.replace("  cdp_height_ft: 74", ""),
     "procedure.cdp_height", "required key missing for procedure kind 'continued_takeoff'; write cdp_height_ft or cdp_height_m"),
    ("required weight missing", lambda t: t.replace("  gross_weight_lb: 21000", ""),
     "vehicle.gross_weight", "required key missing; write gross_weight_lb or gross_weight_kg"),
    ("kind missing", lambda t: t.replace("  kind: continued_takeoff", ""),
     "procedure.kind", "required key missing; one of parked, tow"),
    ("bad kind", lambda t: t.replace("kind: continued_takeoff", "kind: continued"),
     "procedure.kind", "must be one of parked, tow, fixed_controls, continued_takeoff, all_engines_takeoff"),
    ("section not a mapping", lambda t: t.replace("stop:\n  max_time_s: 150", "stop: 150"),
     "stop", "must be a mapping of keys (max_time_s, max_distance_ft), not an integer"),
    ("torque order", lambda t: t.replace("  ground_roll_torque_pct: 50", "  ground_roll_torque_pct: 50\n  takeoff_torque_pct: 45"),
     "procedure.takeoff_torque_pct", "= 45: must be at least ground_roll_torque (50 %)"),
    ("oei above takeoff", lambda t: t.replace("  ground_roll_torque_pct: 50", "  ground_roll_torque_pct: 50\n  takeoff_torque_pct: 100\n  oei_torque_pct: 110"),
     "procedure.oei_torque_pct", "= 110: must not exceed takeoff_torque (100 %)"),
    ("cdp on the runway", lambda t: t.replace("cdp_height_ft: 74", "cdp_height_ft: 0"),
     "procedure.cdp_height_ft", "= 0: must be above the liftoff height (1 ft)"),
    ("failure value missing", lambda t: t.replace("  at: cdp", "  at: time"),
     "engine_failure.time", "required with at: time; write time_s"),
    ("failure value of another point", lambda t: t.replace("  at: cdp", "  at: cdp\n  height_ft: 50"),
     "engine_failure.height_ft", "= 50: not used with at: cdp (it goes with at: height)"),
    ("failure point unknown", lambda t: t.replace("  at: cdp", "  at: tdp"),
     "engine_failure.at", "must be one of cdp, time, distance, height, airspeed, none"),
    ("liftoff below the headwind", lambda t: t.replace("isa_deviation_c: 0", "isa_deviation_c: 0\n  wind_speed_kt: 40").replace("liftoff_speed_kt: 45", "liftoff_speed_kt: 44"),
     "procedure.liftoff_speed_kt", "= 44: must exceed the headwind component (40.0 kt) by at least 5 kt"),
    ("liftoff 100 kt", lambda t: t.replace("liftoff_speed_kt: 45", "liftoff_speed_kt: 100"),
     "procedure.liftoff_speed_kt", "must be below 100 kt"),
    ("controller syntax", lambda t: t.replace("controller: paper ", "controller: paper_pilot.PaperPilot "),
     "pilot.controller", "must be 'none', a registered pilot name such as 'paper', or 'module.path:ClassName'"),
    ("gains file missing", lambda t: t.replace("gain_scale: 1.0", "gains_file: no_such_gains.yaml"),
     "pilot.gains_file", "file not found"),
    ("integrator", lambda t: t + "simulation:\n  integrator: RK45\n",
     "simulation.integrator", "must be one of RK4, implicitfast, Euler, implicit"),
    ("name with newline", lambda t: t.replace("name: paper_fig5", 'name: "a\\nb"'),
     "name", "must be one line"),
]


@pytest.mark.parametrize("case", BAD_FILES, ids=[c[0] for c in BAD_FILES])
def test_bad_file_gives_one_line_error(tmp_path, case):
    _, transform, key, allowed = case
    text = transform(fig5_text())
    assert text != fig5_text()
    path = write(tmp_path, text)
    err = load_error(path)
    message = str(err)
    assert message.startswith(f"{path}: ")
    assert err.file == str(path)
    assert err.key == key
    assert f": {key}" in message
    assert allowed in message
    assert isinstance(err, ValueError)


def test_error_example_from_the_brief(tmp_path):
    path = write(tmp_path, fig5_text().replace("gross_weight_lb: 21000", "gross_weight_lb: -5"))
    err = load_error(path)
    assert str(err) == f"{path}: vehicle.gross_weight_lb = -5: must be between 12000 and 23000 lb"
    assert err.value == -5 and err.key == "vehicle.gross_weight_lb"
    assert err.allowed == "must be between 12000 and 23000 lb"


@pytest.mark.parametrize(
    "text,allowed",
    [
        ("", "file is empty"),
        ("   \n\n", "file is empty"),
        ("# only a comment\n", "file is empty"),
        ("name: x\nvehicle: [1, 2\n", "not valid YAML: line 3"),
        ("name: x\n  vehicle: 1\n", "not valid YAML: line 2"),
        ("name: a\nname: b\n", "not valid YAML: line 2, column 1: duplicate key 'name'"),
        ("- 1\n- 2\n", "the top level must be a mapping"),
        ("just text\n", "the top level must be a mapping"),
        ("name: x\n---\nname: y\n", "not valid YAML"),
        ("[" * 3000, "not valid YAML"),
        ("x: !!python/object:os.system ls\n", "not valid YAML"),
    ],
)
def test_file_level_errors(tmp_path, text, allowed):
    path = write(tmp_path, text)
    err = load_error(path)
    assert err.key is None
    assert str(err).startswith(f"{path}: ")
    assert allowed in str(err)


def test_missing_file(tmp_path):
    path = tmp_path / "nope.yaml"
    err = load_error(path)
    assert str(err) == f"{path}: cannot read file: No such file or directory"
    assert err.file == str(path) and err.key is None


def test_directory_and_binary_file(tmp_path):
    assert "cannot read file" in str(load_error(tmp_path))
    binary = tmp_path / "b.yaml"
    binary.write_bytes(b"\xff\xfe\x00name")
    assert "cannot read file" in str(load_error(binary))


def test_error_is_picklable():
    try:
        config.load_scenario_text(fig5_text().replace("toss_kt: 61", "toss_kt: 7"), "f.yaml")
    except ScenarioError as err:
        copy = pickle.loads(pickle.dumps(err))
        assert str(copy) == str(err) and copy.key == err.key and copy.value == 7


def test_sections_may_be_omitted_or_null():
    s = config.load_scenario_text(
        "name: minimal\nvehicle: {gross_weight_kg: 9000}\nprocedure: {kind: parked}\nstop:\n"
    )
    assert s.stop == config.StopConfig() and s.simulation == config.SimulationConfig()
    assert s.environment == config.EnvironmentConfig()
    assert s.source == "<string>" and s.description == ""


def test_kind_specific_defaults_and_fields():
    base = "name: t\nvehicle: {gross_weight_lb: 20000}\nprocedure: "
    aeo = config.load_scenario_text(base + "{kind: all_engines_takeoff, liftoff_speed_kt: 40}")
    assert aeo.procedure.end_height == pytest.approx(50 * units.FT)
    assert aeo.procedure.cdp_height is None and aeo.procedure.toss is None
    with pytest.raises(ScenarioError, match="not used by procedure kind 'all_engines_takeoff'"):
        config.load_scenario_text(
            base + "{kind: all_engines_takeoff, liftoff_speed_kt: 40, cdp_height_ft: 50}")
    fixed = config.load_scenario_text(base + "{kind: fixed_controls, collective_deg: 10}")
    assert fixed.procedure.collective == pytest.approx(10 * units.DEG)
    assert fixed.procedure.pedal is None  # held at 0 on the ground, the trim value airborne
    with pytest.raises(ScenarioError, match="collective_deg: must be given unless initial.airspeed"):
        config.load_scenario_text(base + "{kind: fixed_controls}")
    trimmed = config.load_scenario_text(
        base + "{kind: fixed_controls}\ninitial: {airspeed_kt: 61, wheel_height_ft: 200}")
    assert trimmed.initial.airspeed == pytest.approx(61 * units.KT)
    assert trimmed.procedure.collective is None
    with pytest.raises(ScenarioError, match="needs exactly one of tow_speed"):
        config.load_scenario_text(base + "{kind: tow}")
    with pytest.raises(ScenarioError, match="give only one of tow_speed"):
        config.load_scenario_text(base + "{kind: tow, tow_speed_kt: 5, tow_force_n: 10}")
    towf = config.load_scenario_text(base + "{kind: tow, tow_force_lbf: 1000}")
    assert towf.procedure.tow_force == pytest.approx(1000 * units.LBF)
    assert towf.procedure.tow_speed is None


def test_exponent_notation_is_a_number_and_safe_loader_untouched():
    s = config.load_scenario(FIG5, ["simulation.timestep_s=1e-3"])
    assert s.simulation.timestep == 0.001
    s = config.load_scenario_text(fig5_text() + "simulation: {timestep_s: 5E-4}\n")
    assert s.simulation.timestep == 0.0005
    assert yaml.safe_load("a: 1e-3") == {"a": "1e-3"}, "yaml.SafeLoader itself is not modified"
    with pytest.raises(ScenarioError, match="must be a finite number"):
        config.load_scenario_text(fig5_text().replace("cdp_height_ft: 74", "cdp_height_ft: 1e400"))


@pytest.mark.parametrize("altitude_ft", [-1000, 0, 15000])
@pytest.mark.parametrize("oat_c", [-50, -2, 55])
def test_every_documented_altitude_and_temperature_is_accepted(altitude_ft, oat_c):
    """The documented ranges (pressure altitude -1000..15000 ft, OAT -50..55 degC) are
    accepted in every combination: there is no hidden density-altitude floor or ceiling."""
    s = config.load_scenario(FIG5, [f"environment.pressure_altitude_ft={altitude_ft}",
                                    f"environment.oat_c={oat_c}"])
    assert s.environment.temperature == pytest.approx(oat_c + 273.15)


def test_alias_bomb_is_refused_quickly(tmp_path):
    """A 'billion laughs' file is small to load but explodes when walked; it is refused."""
    lines = ['a: &a ["x","x","x","x","x","x","x","x","x"]']
    for prev, name in zip("abcdefgh", "bcdefghi"):
        lines.append(f"{name}: &{name} [" + ",".join([f"*{prev}"] * 9) + "]")
    path = write(tmp_path, "\n".join(lines) + "\n")
    err = load_error(path)
    assert "alias" in str(err) and len(str(err).splitlines()) == 1 and len(str(err)) < 300


def test_objects_are_frozen():
    s = config.load_scenario(FIG5)
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.vehicle.gross_weight = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.name = "x"


# ---------------------------------------------------------------------------- SI conversion


def test_si_conversion():
    text = """
name: conv
vehicle: {gross_weight_lb: 21000}
environment:
  pressure_altitude_ft: 4000
  oat_c: 35
  wind_speed_kt: 10
  wind_from_deg: 90
  runway_slope_pct: 2
initial: {distance_m: 12.5, drop_height_m: 0.3, speed_kt: 5}
pilot: {gain_scale: 1.1}
procedure:
  kind: continued_takeoff
  liftoff_speed_kt: 45
  cdp_height_ft: 74
  oei_torque_pct: 61
  toss_m_s: 30
  end_height_m: 10
stop: {max_time_s: 60, max_distance_ft: 5000}
outputs: {history_rate_hz: 100}
simulation: {timestep_s: 0.002, integrator: rk4, settle_time_s: 1}
"""
    s = config.load_scenario_text(text)
    assert s.vehicle.gross_weight == pytest.approx(9525.44, abs=0.005)
    assert s.environment.pressure_altitude == pytest.approx(1219.2)
    assert s.environment.temperature == pytest.approx(308.15)
    assert s.environment.isa_deviation == pytest.approx(35 - (15 - 0.0065 * 1219.2))
    assert s.environment.wind_speed == pytest.approx(5.144, abs=0.001)
    assert s.environment.wind_from == pytest.approx(math.pi / 2)
    assert s.environment.runway_slope == pytest.approx(0.02)
    assert s.initial.distance == 12.5 and s.initial.speed == pytest.approx(5 * units.KT)
    assert s.pilot.gain_scale == 1.1
    p = s.procedure
    assert p.liftoff_speed == pytest.approx(23.15, abs=0.005)
    assert p.cdp_height == pytest.approx(22.555, abs=0.0005)
    assert p.oei_torque == pytest.approx(0.61)
    assert p.toss == 30.0 and p.end_height == 10.0
    assert s.stop.max_distance == pytest.approx(1524.0)
    assert s.outputs.history_rate == 100.0
    assert s.simulation == config.SimulationConfig(0.002, "RK4", 1.0)


def test_isa_deviation_resolved_with_the_atmosphere():
    s = config.load_scenario_text(
        "name: hot\nvehicle: {gross_weight_lb: 20000}\nprocedure: {kind: parked}\n"
        "environment: {pressure_altitude_m: 1000, isa_deviation_k: 20}\n")
    assert s.environment.temperature == pytest.approx(atmosphere.isa_temperature(1000.0) + 20)
    air = s.environment.atmosphere()
    assert air.pressure == pytest.approx(atmosphere.isa_pressure(1000.0))
    assert air.density_altitude > 1000.0


def test_range_bounds_inclusive_in_any_unit():
    base = "name: b\nprocedure: {kind: parked}\nvehicle: "
    for w in ("{gross_weight_lb: 12000}", "{gross_weight_lb: 23000}",
              f"{{gross_weight_kg: {23000 * units.LB!r}}}"):
        config.load_scenario_text(base + w)
    with pytest.raises(ScenarioError):
        config.load_scenario_text(base + "{gross_weight_lb: 23000.001}")


# ---------------------------------------------------------------------------- overrides


def test_override_changes_value():
    s = config.load_scenario(FIG5, ["procedure.cdp_height_ft=80"])
    assert s.procedure.cdp_height == pytest.approx(80 * units.FT)


def test_override_other_spelling_replaces():
    raw = yaml.safe_load(fig5_text())
    new = config.apply_overrides(raw, ["procedure.cdp_height_m=20"], str(FIG5))
    assert "cdp_height_ft" not in new["procedure"] and new["procedure"]["cdp_height_m"] == 20
    assert raw["procedure"]["cdp_height_ft"] == 74, "the input mapping is not modified"
    s = config.load_scenario(FIG5, ["procedure.cdp_height_m=20"])
    assert s.procedure.cdp_height == 20.0


def test_override_either_or_partner_replaced():
    s = config.load_scenario(FIG5, ["environment.oat_c=30", "vehicle.gross_weight_kg=9000"])
    assert s.environment.temperature == pytest.approx(303.15)
    assert s.vehicle.gross_weight == 9000.0


def test_override_bad_value_same_error_type():
    err = load_error(FIG5, ["procedure.cdp_height_ft=-3"])
    assert err.key == "procedure.cdp_height_ft" and err.value == -3
    assert "must be between 0 and 400 ft" in str(err) and "(from --set)" in str(err)
    assert err.file == str(FIG5)
    err = load_error(FIG5, ["procedure.cdp_height_ft=abc"])
    assert "must be a number" in str(err)
    err = load_error(FIG5, ["procedure.cdp_height_ft=[1"])
    assert "not a valid YAML value" in str(err)


def test_override_unknown_key_suggests_nearest():
    err = load_error(FIG5, ["procedure.cdp_hieght_ft=80"])
    assert err.key == "procedure.cdp_hieght_ft"
    assert "did you mean 'cdp_height_ft'?" in str(err)


@pytest.mark.parametrize("item", ["procedure.cdp_height_ft", "=5", "a.b.c=1", "procedure..x=1", 5])
def test_malformed_override(item):
    err = load_error(FIG5, [item])
    assert err.key == "--set"
    assert "expected section.key=VALUE" in str(err)


def test_override_top_level_and_null():
    s = config.load_scenario(FIG5, ["name=renamed", "procedure.toss_kt=null",
                                    "simulation.integrator=implicitfast"])
    assert s.name == "renamed" and s.procedure.toss is None
    assert s.simulation.integrator == "implicitfast"
    s2 = config.load_scenario_text(fig5_text(), "t.yaml", overrides=["stop.max_time_s=20"])
    assert s2.stop.max_time == 20.0


# ---------------------------------------------------------------------------- round trip


def roundtrip(s: config.Scenario) -> config.Scenario:
    d = config.scenario_to_dict(s)
    d = json.loads(json.dumps(d))  # JSON-serialisable
    return config.scenario_from_dict(d, s.source)


@pytest.mark.parametrize("name", SHIPPED)
def test_to_dict_round_trip_shipped(name):
    s = config.load_scenario(config.builtin_scenario_path(name))
    assert roundtrip(s) == s


def test_to_dict_uses_display_units():
    d = config.scenario_to_dict(config.load_scenario(FIG5))
    assert d["vehicle"]["gross_weight_lb"] == 21000
    assert d["procedure"]["cdp_height_ft"] == 74
    assert d["procedure"]["liftoff_speed_kt"] == 45
    assert d["procedure"]["ground_roll_torque_pct"] == 50
    assert d["procedure"]["oei_torque_pct"] is None
    assert d["engine_failure"] == {"at": "cdp", "time_s": None, "distance_ft": None,
                                   "height_ft": None, "airspeed_kt": None,
                                   "recognition_time_s": 0}
    assert d["environment"]["isa_deviation_c"] == 0


def test_to_dict_round_trip_other_kinds(tmp_path):
    gains = write(tmp_path, "kp: 1\n", "gains.yaml")
    path = write(tmp_path, f"""
name: rt
vehicle: {{gross_weight_kg: 9000.123}}
environment: {{pressure_altitude_m: 3000, oat_c: 40, wind_from_deg: -37.3, runway_slope_pct: -1.7}}
pilot: {{gains_file: gains.yaml, controller: a.b:C}}
procedure: {{kind: fixed_controls, collective_deg: 7.77, pedal_deg: -3.1}}
simulation: {{timestep_s: 0.0005, integrator: Euler}}
""")
    s = config.load_scenario(path)
    assert s.pilot.gains_file == str(gains.resolve())
    assert roundtrip(s) == s
    for kind in ("{kind: tow, tow_force_n: 1234.5}",
                 "{kind: all_engines_takeoff, liftoff_speed_m_s: 20.3, toss_kt: 55.5}"):
        s = config.load_scenario_text(
            f"name: r\nvehicle: {{gross_weight_lb: 15555.5}}\nprocedure: {kind}\n")
        assert roundtrip(s) == s


finite = dict(allow_nan=False, allow_infinity=False)


@settings(max_examples=150, deadline=None)
@given(
    weight=st.floats(12000, 23000, **finite),
    weight_in_kg=st.booleans(),
    altitude_ft=st.floats(-1000, 8000, **finite),
    deviation=st.floats(-30, 30, **finite),
    as_oat=st.booleans(),
    wind_kt=st.floats(0, 40, **finite),
    wind_from=st.floats(-180, 360, **finite),
    slope=st.floats(-5, 5, **finite),
    liftoff_kt=st.floats(10, 99, **finite),
    cdp_ft=st.floats(0, 400, **finite),
    gr=st.floats(10, 60, **finite),
    to=st.floats(60, 130, **finite),
    oei=st.floats(10, 60, **finite),
    in_si=st.booleans(),
)
def test_to_dict_round_trip_random(weight, weight_in_kg, altitude_ft, deviation, as_oat, wind_kt,
                                   wind_from, slope, liftoff_kt, cdp_ft, gr, to, oei, in_si):
    temp = ({"oat_k": atmosphere.isa_temperature(altitude_ft * units.FT) + deviation} if as_oat
            else {"isa_deviation_c": deviation})
    raw = {
        "name": "random",
        "vehicle": {"gross_weight_kg": weight * units.LB} if weight_in_kg
        else {"gross_weight_lb": weight},
        "environment": {"pressure_altitude_ft": altitude_ft, "wind_speed_kt": wind_kt,
                        "wind_from_deg": wind_from, "runway_slope_pct": slope, **temp},
        "procedure": {"kind": "continued_takeoff",
                      ("liftoff_speed_m_s" if in_si else "liftoff_speed_kt"):
                          liftoff_kt * (units.KT if in_si else 1.0),
                      ("cdp_height_m" if in_si else "cdp_height_ft"):
                          cdp_ft * (units.FT if in_si else 1.0),
                      "ground_roll_torque_pct": gr, "takeoff_torque_pct": to,
                      "oei_torque_pct": oei},
    }
    try:
        s = config.scenario_from_dict(raw, "random.yaml")
    except ScenarioError:
        return  # e.g. a converted value rounding just past a bound
    assert roundtrip(s) == s


# ---------------------------------------------------------------------------- fuzzing

scalars = (st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.floats()
           | st.text(max_size=12) | st.sampled_from(["", "parked", "tow", "1e5", "~", "NaN"]))
keys = st.text(max_size=12) | st.integers(-5, 5) | st.booleans() | st.none()
structures = st.recursive(
    scalars,
    lambda children: st.lists(children, max_size=4) | st.dictionaries(keys, children, max_size=4),
    max_leaves=16,
)

ALL_SPELLINGS = [(spec.section, k) for spec in config.SCHEMA for k in spec.spellings]
PLAUSIBLE = (st.integers(-50, 25000) | st.floats(-1e3, 1e5, **finite)
             | st.sampled_from([0, 1, 3, 35, 45, 61, 74, 100, 21000, 0.3, None, "RK4", "none",
                                "parked", "tow", "continued_takeoff", "fixed_controls"]))
SHIPPED_RAW = {name: yaml.safe_load((SCENARIO_DIR / f"{name}.yaml").read_text())
               for name in SHIPPED}


def assert_loader_contract(call):
    try:
        result = call()
    except ScenarioError as err:
        message = str(err)
        assert "\n" not in message and message
        return "error"
    assert isinstance(result, config.Scenario)
    return "ok"


FUZZ = settings(max_examples=200, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@FUZZ
@given(doc=structures)
def test_fuzz_random_documents(doc):
    text = yaml.safe_dump(doc)
    assert_loader_contract(lambda: config.load_scenario_text(text, "fuzz.yaml"))
    assert_loader_contract(lambda: config.scenario_from_dict(doc, "fuzz.yaml"))
    sections = {"name": "n", "vehicle": doc, "procedure": doc, "environment": doc}
    assert_loader_contract(lambda: config.scenario_from_dict(sections, "fuzz.yaml"))


@FUZZ
@given(text=st.text(max_size=200)
       | st.text(alphabet=":-[]{}&*!|>'\"%@`#,?~ \n\t\\abkt_01.", max_size=120))
def test_fuzz_random_text(text):
    assert_loader_contract(lambda: config.load_scenario_text(text, "fuzz.yaml"))


def test_fuzz_mutated_valid_scenarios():
    outcomes = {"ok": 0, "error": 0}

    @FUZZ
    @given(data=st.data())
    def run(data):
        raw = dict(SHIPPED_RAW[data.draw(st.sampled_from(SHIPPED))])
        raw = {k: dict(v) if isinstance(v, dict) else v for k, v in raw.items()}
        for _ in range(data.draw(st.integers(1, 3))):
            op = data.draw(st.sampled_from(["set", "set", "rename", "delete", "junk", "section"]))
            if op == "set":  # a valid spelling with a plausible value
                section, key = data.draw(st.sampled_from(ALL_SPELLINGS))
                value = data.draw(PLAUSIBLE)
                if section:
                    raw.setdefault(section, {})
                    if isinstance(raw[section], dict):
                        raw[section][key] = value
                else:
                    raw[key] = value
            elif op == "rename":
                section = data.draw(st.sampled_from([s for s in raw if isinstance(raw[s], dict)]
                                                    or ["name"]))
                if isinstance(raw.get(section), dict) and raw[section]:
                    old = data.draw(st.sampled_from(sorted(raw[section], key=str)))
                    raw[section][data.draw(keys)] = raw[section].pop(old)
            elif op == "delete":
                victim = data.draw(st.sampled_from(sorted(raw, key=str)))
                raw.pop(victim)
            elif op == "junk":
                section = data.draw(st.sampled_from(list(config.TOP_LEVEL_KEYS)))
                target = raw.get(section)
                if isinstance(target, dict) and target:
                    key = data.draw(st.sampled_from(sorted(target, key=str)))
                    target[key] = data.draw(structures)
                else:
                    raw[section] = data.draw(structures)
            else:
                raw[data.draw(keys)] = data.draw(structures)
        outcomes[assert_loader_contract(lambda: config.scenario_from_dict(raw, "mut.yaml"))] += 1
        try:
            text = yaml.safe_dump(raw)
        except yaml.YAMLError:
            return
        assert_loader_contract(lambda: config.load_scenario_text(text, "mut.yaml"))
        overrides = data.draw(st.lists(st.text(max_size=30) | st.sampled_from(
            [f"{s}.{k}=5" if s else f"{k}=5" for s, k in ALL_SPELLINGS]), max_size=3))
        assert_loader_contract(lambda: config.load_scenario_text(text, "mut.yaml", overrides))

    run()
    assert outcomes["ok"] > 0 and outcomes["error"] > 0, outcomes


# ---------------------------------------------------------------------------- docs


def test_reference_doc_is_generated_from_the_schema():
    doc = (ROOT / "docs" / "scenario_reference.md").read_text()
    assert doc == config.reference_markdown(), (
        "regenerate: python -m mjroll.config > docs/scenario_reference.md")
    for spec in config.SCHEMA:
        for key in spec.spellings:
            assert f"`{key}`" in doc
