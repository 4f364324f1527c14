"""The one input layer: the strict YAML reader, the error base, the suffix table, the sign
table of the force data, the MJCF name contract and the validated speeds cache.

The expected values are written out by hand here (the YAML 1.2 reading of each scalar, the
conversion factors from their definitions), never taken from the code under test.
"""

from __future__ import annotations

import dataclasses
import json
import math
import pickle
import re
from pathlib import Path

import pytest
import yaml

from mjroll import errors, suffixes, yamlio

ROOT = Path(__file__).resolve().parents[2]


# ------------------------------------------------------------------ the strict YAML reader
@pytest.mark.parametrize("text, expected", [
    ("1e6", 1000000.0),            # YAML 1.1 (plain PyYAML) reads the text '1e6'
    ("-2.5E-3", -0.0025),
    ("+1e+2", 100.0),
    (".5", 0.5),
    ("7.", 7.0),
    ("42", 42),
    ("-0", 0),
    ("yes", "yes"),                # YAML 1.1: True
    ("No", "No"),                  # YAML 1.1: False
    ("on", "on"),
    ("off", "off"),
    ("true", True),
    ("False", False),
    ("TRUE", True),
    ("~", None),
    ("null", None),
    ("2024-05-01", "2024-05-01"),  # YAML 1.1: a date
    ("'010'", "010"),              # quoted: text, as asked
    ("'1:30'", "1:30"),
    ("a: {b: [1, 2.5, x]}", {"a": {"b": [1, 2.5, "x"]}}),
    ("controller: controllers.paper_pilot:PaperPilot",
     {"controller": "controllers.paper_pilot:PaperPilot"}),
])
def test_strict_reader_reads_yaml_1_2_scalars(text, expected):
    got = yamlio.load(text)
    assert got == expected and type(got) is type(expected)


def test_strict_reader_reads_infinity_and_nan_as_floats():
    assert yamlio.load(".inf") == math.inf
    assert yamlio.load("-.inf") == -math.inf
    assert math.isnan(yamlio.load(".nan"))


@pytest.mark.parametrize("text, problem", [
    ("010", "leading zero"),                    # YAML 1.1: octal 8
    ("-07", "leading zero"),
    ("0x1F", "hexadecimal"),
    ("0o17", "hexadecimal, octal or binary"),
    ("1:30", "sexagesimal"),                    # YAML 1.1: 90
    ("1_000", "underscores"),                   # YAML 1.1: 1000
    ("a: 1\nb: 2\na: 3", "duplicate key 'a' (first given on line 1)"),
    ("top:\n  inner:\n    k: 1\n    k: 2", "duplicate key 'k'"),
    ("[{x: 1, x: 1}]", "duplicate key 'x'"),
    ("1: a\n1.0: b", "duplicate key"),          # equal keys of two spellings
    ("a: &x [1, 2]\nb: *x", "alias"),
    ("a: &x {k: 1}\n<<: *x", "alias"),
    ("!!python/object/apply:os.system ['true']", "could not determine a constructor"),
    ("a: [1, 2", "did not find expected"),
    ("- 1\n---\n- 2", "another document"),
    ("[" * 3000 + "]" * 3000, "nest"),
    ("{[1]: 2}", "unhashable"),
])
def test_strict_reader_refuses(text, problem):
    with pytest.raises(yaml.YAMLError) as info:
        yamlio.load(text)
    assert problem in yamlio._yaml_problem(info.value)


def test_alias_bomb_is_refused_at_once():
    levels = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    levels += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 10)]
    with pytest.raises(yaml.YAMLError, match="alias"):
        yamlio.load("\n".join(levels))  # 9**10 strings if expanded


def test_read_yaml_errors_name_the_file_and_are_input_errors(tmp_path):
    class MyError(errors.InputDataError):
        pass

    dup = tmp_path / "dup.yaml"
    dup.write_text("radius_m: 1\nradius_m: 2\n")
    with pytest.raises(MyError) as info:
        yamlio.read_yaml(dup, error=MyError)
    assert str(info.value) == (f"{dup}: not valid YAML: line 2, column 1: duplicate key "
                               "'radius_m' (first given on line 1); give each key once")
    assert info.value.file == str(dup)
    big = tmp_path / "big.yaml"
    big.write_text("x: 1\n" * (yamlio.MAX_FILE_BYTES // 5 + 1))
    with pytest.raises(MyError, match="larger than"):
        yamlio.read_yaml(big, error=MyError)
    latin = tmp_path / "latin.yaml"
    latin.write_bytes(b"name: caf\xe9\n")
    with pytest.raises(MyError, match="not UTF-8"):
        yamlio.read_yaml(latin, error=MyError)
    with pytest.raises(MyError, match="No such file"):
        yamlio.read_yaml(tmp_path / "none.yaml", error=MyError)


# ------------------------------------------------------------------ the error base
def _error_classes():
    from mjroll.controllers.gains import PilotGainsError
    from mjroll import chart, cli, executor, optimize, pilots, runway, sweep, vehicles
    from mjroll.config import ScenarioError, YamlTooLargeError
    from mjroll.aircraft_data import AircraftDataError
    from mjroll.gear_data import GearDataError
    from mjroll.mjcf_contract import MjcfNameError

    return [ScenarioError, YamlTooLargeError, AircraftDataError, GearDataError,
            PilotGainsError, pilots.PilotError, vehicles.VehicleError, cli.InputError,
            executor.ExecutorError, executor.ResultsFileError, optimize.OptimizeError,
            runway.RunwayError, chart.ChartError, sweep.SweepError, MjcfNameError]


def test_every_loader_error_derives_from_the_one_base():
    for cls in _error_classes():
        assert issubclass(cls, errors.InputDataError), cls
        assert issubclass(cls, ValueError), cls  # callers that catch ValueError still do


def test_error_parts_message_and_pickling():
    err = errors.InputDataError(file="f.yaml", key="wing.area_m2", value=0,
                                allowed="must be > 0")
    assert str(err) == "f.yaml: wing.area_m2 = 0: must be > 0"
    err2 = pickle.loads(pickle.dumps(err))
    assert (str(err2), err2.file, err2.key, err2.value) == (str(err), "f.yaml", "wing.area_m2", 0)
    from mjroll.config import ScenarioError

    s = ScenarioError("x.yaml", "procedure.cdp_height_ft", "must be between 0 and 400 ft",
                      float("nan"), "--set")
    assert str(s) == ("x.yaml: procedure.cdp_height_ft = .nan (from --set): must be between "
                      "0 and 400 ft")
    s2 = pickle.loads(pickle.dumps(s))
    assert (str(s2), s2.origin, s2.has_value) == (str(s), "--set", True)
    newline = errors.InputDataError("a\nb")
    assert "\n" not in str(newline)


# ------------------------------------------------------------------ the suffix table
def test_suffix_factors_from_their_definitions():
    # international foot, knot = 1852 m/h, avoirdupois pound, g0, 550 ft lbf/s
    assert suffixes.factor("_ft") == 0.3048
    assert suffixes.factor("_kt") == pytest.approx(1852 / 3600, rel=1e-15)
    assert suffixes.factor("_lb") == 0.45359237
    assert suffixes.factor("_lbf") == pytest.approx(0.45359237 * 9.80665, rel=1e-15)
    assert suffixes.factor("_shp") == pytest.approx(550 * 0.3048 * 0.45359237 * 9.80665,
                                                    rel=1e-12)
    assert suffixes.factor("_deg") == pytest.approx(math.pi / 180, rel=1e-15)
    assert suffixes.factor("_fpm") == pytest.approx(0.3048 / 60, rel=1e-15)
    assert suffixes.factor("_ft2") == pytest.approx(0.3048 ** 2, rel=1e-15)
    assert suffixes.factor("_pct") == 0.01
    assert suffixes.to_si(15.0, "_c") == pytest.approx(288.15, abs=1e-12)
    with pytest.raises(KeyError):
        suffixes.factor("_c")  # a temperature has an offset
    assert suffixes.split_suffix("rate_limit_deg_s") == ("rate_limit", "_deg_s")
    assert suffixes.split_suffix("tau_p_s") == ("tau_p", "_s")
    assert suffixes.split_suffix("gain_rise") == ("gain_rise", "")


# ------------------------------------------------------------------ force-data signs
def test_every_force_parameter_has_a_sign_rule():
    from mjroll import aircraft_data, params

    data = aircraft_data.load_aircraft_data()
    checked = 0
    classes = [type(getattr(data, f.name)) for f in dataclasses.fields(aircraft_data.AircraftData)
               if f.name not in ("source", "provenance", "surfaces")]
    for surface in data.surfaces.values():  # the lifting surfaces and their schedules
        classes += [type(surface.params), type(surface.schedule or surface.params)]
    for cls in classes:
        for field in dataclasses.fields(cls):
            if field.metadata.get("kind") in ("number", "integer"):
                assert field.name in params.SIGN, (cls.__name__, field.name)
                checked += 1
    assert checked > 100


# ------------------------------------------------------------------ the MJCF contract
def test_mjcf_contract_lists_every_name_the_vehicle_looks_up():
    # Every name mjroll/vehicle.py looks up in the model (a literal, or an f-string over a
    # wheel name {w} or a tyre type {t}) must be in the contract: the fixed names, or the
    # contract's per-wheel and per-tyre patterns themselves.
    from mjroll import vehicle
    from mjroll.mjcf_contract import FIXED_NAMES, TIRE_NAMES, WHEEL_NAMES

    source = (ROOT / "mjroll" / "vehicle.py").read_text()
    found = set()
    for kind, name in re.findall(
            r"\bm\.(site|body|joint|geom|tendon|sensor|key)\(f?\"([^\"]+)\"\)", source):
        found.add((kind, name))
    found.update(("numeric", n) for n in re.findall(r"numeric\(f?\"([^\"]+)\"\)", source))
    found.update(("site", n) for n in vehicle.FUSELAGE_SITES)
    found.update(("geom", n) for n in eval(
        re.search(r"m\.geom\(g\)\.id for g in (\([^)]*\))", source).group(1)))
    assert len(found) > 20
    assert any("{w}" in n for _, n in found) and any("{t}" in n for _, n in found)

    def listed(kind, name):
        if "{w}" in name:
            return name in WHEEL_NAMES.get(kind, ())
        if "{t}" in name:
            return name in TIRE_NAMES.get(kind, ())
        return name in FIXED_NAMES[kind]

    missing = sorted((k, n) for k, n in found if not listed(k, n))
    assert not missing


def test_mjcf_contract_reads_the_bundled_scene_and_refuses_a_rename(tmp_path):
    from mjroll.mjcf_contract import MjcfNameError, check_mjcf_names
    from mjroll.vehicles import vehicle_spec

    wheels = vehicle_spec("apache").wheels
    check_mjcf_names(ROOT / "assets" / "runway_scene.xml", wheels)
    for name in ("apache.xml", "runway_scene.xml"):
        (tmp_path / name).write_text((ROOT / "assets" / name).read_text())
    xml = tmp_path / "apache.xml"
    xml.write_text(xml.read_text().replace('<tendon>\n', '<tendon>\n', 1)
                   .replace('name="strut_left"', 'name="strut_l"'))
    with pytest.raises(MjcfNameError, match=r"<tendon name='strut_left'>: missing from the MJCF "
                                            r"\(apache.xml, runway_scene.xml\)"):
        check_mjcf_names(tmp_path / "runway_scene.xml", wheels)


# ------------------------------------------------------------------ the speeds cache
class _FakeTrimmer:
    calls = 0

    def __init__(self, *args, **kwargs):
        pass

    def derived_speeds(self, power_curve_speeds=()):
        type(self).calls += 1
        return {"v_min": 28.0, "toss": 31.0, "v_y": 38.0, "minimum_power_speed": 36.0,
                "oei_torque_pct": 61.0, "power_curve": []}


@pytest.mark.parametrize("content", [
    '{"v_min": NaN, "toss": 31.0, "v_y": 38.0, "minimum_power_speed": 36.0, "oei_torque_pct": 61.0}',
    '{"v_min": "fast", "toss": 31.0, "v_y": 38.0, "minimum_power_speed": 36.0, "oei_torque_pct": 61.0}',
    '{"v_min": 1e999, "toss": 31.0, "v_y": 38.0, "minimum_power_speed": 36.0, "oei_torque_pct": 61.0}',
    '{"v_min": true, "toss": 31.0, "v_y": 38.0, "minimum_power_speed": 36.0, "oei_torque_pct": 61.0}',
    '{"vmin": 1.0, "toss": 31.0, "v_y": 38.0, "minimum_power_speed": 36.0, "oei_torque_pct": 61.0}',
    '[1, 2, 3]',
    'not json at all',
    '{"v_min": 1.0',
])
def test_bad_speeds_cache_is_ignored_and_rewritten(content, tmp_path, monkeypatch):
    from types import SimpleNamespace

    from mjroll import trim

    monkeypatch.setenv("MJROLL_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("MJROLL_NO_CACHE", raising=False)
    monkeypatch.setattr(trim, "Trimmer", _FakeTrimmer)
    monkeypatch.setattr(trim, "_MEMO", {})
    vehicle = SimpleNamespace(gear_data="gear", model_key="model")
    args = (vehicle, "data", 9525.0, 0.0, 288.15)
    first = trim.cached_derived_speeds(*args)  # computes and writes the file
    files = list(tmp_path.glob("speeds-*.json"))
    assert len(files) == 1
    files[0].write_text(content)
    monkeypatch.setattr(trim, "_MEMO", {})
    _FakeTrimmer.calls = 0
    again = trim.cached_derived_speeds(*args)
    assert _FakeTrimmer.calls == 1  # the bad file was not used
    assert again == first == {"v_min": 28.0, "toss": 31.0, "v_y": 38.0,
                              "minimum_power_speed": 36.0, "oei_torque_pct": 61.0}
    assert json.loads(files[0].read_text()) == first  # and it was rewritten
    monkeypatch.setattr(trim, "_MEMO", {})
    _FakeTrimmer.calls = 0
    assert trim.cached_derived_speeds(*args) == first
    assert _FakeTrimmer.calls == 0  # a good file is used
