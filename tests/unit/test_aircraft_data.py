"""No aircraft number lives in code: the parameter classes of the force models have no
defaults, and a data file that lacks a key is an error naming it, never a silent default.

The data files here are modified copies of the bundled assets/apache/forces.yaml written to tmp_path;
the expected messages are written out by hand.
"""

import dataclasses
import math

import pytest
import yaml

from mjroll import aero, aircraft_data, engine, params, rotor
from mjroll.aircraft_data import AircraftDataError, load_aircraft_data

CLASSES = [rotor.RotorParams, rotor.TailFinParams, aero.FuselageParams, aero.DownloadParams,
           aero.SurfaceParams, aero.StabilatorScheduleParams, aero.WakeParams,
           engine.EngineParams, aircraft_data.DriveParams]
# the section of the bundled data that fills each class (one of them where several do)
SECTION_OF = {rotor.RotorParams: "main_rotor", rotor.TailFinParams: "tail_fin",
              aero.FuselageParams: "fuselage", aero.DownloadParams: "download",
              aero.SurfaceParams: "surfaces.fin.params",
              aero.StabilatorScheduleParams: "surfaces.stabilator.schedule",
              aero.WakeParams: "wake", engine.EngineParams: "engine",
              aircraft_data.DriveParams: "drive"}


def _part(data, dotted):
    """``data.surfaces["fin"].params`` for ``"surfaces.fin.params"`` (attributes and keys)."""
    for name in dotted.split("."):
        data = data[name] if isinstance(data, dict) else getattr(data, name)
    return data


@pytest.fixture(scope="module")
def bundled():
    return load_aircraft_data()


def _write_without(tmp_path, dotted):
    """A copy of the bundled data file without the entry ``section[.sub].key``."""
    raw = yaml.safe_load(aircraft_data.default_aircraft_path().read_text())
    *where, key = dotted.split(".")
    sec = raw
    for name in where:
        sec = sec[name]
    assert key in sec, dotted
    del sec[key]
    path = tmp_path / "missing.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def _write_edited(tmp_path, dotted, value=None, rename=None):
    """A copy with the entry's value replaced, or its key renamed."""
    raw = yaml.safe_load(aircraft_data.default_aircraft_path().read_text())
    *where, key = dotted.split(".")
    sec = raw
    for name in where:
        sec = sec[name]
    if rename is not None:
        sec[rename] = sec.pop(key)
    else:
        sec[key] = dict(sec[key], value=value)
    path = tmp_path / "edited.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def _error(path):
    with pytest.raises(AircraftDataError) as err:
        load_aircraft_data(path)
    msg = str(err.value)
    assert str(path) in msg and "\n" not in msg, msg
    return msg


# ------------------------------------------------------------------ the classes
@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_no_field_has_a_default_and_each_says_its_unit_and_meaning(cls):
    for f in dataclasses.fields(cls):
        assert f.default is dataclasses.MISSING, (cls.__name__, f.name)
        assert f.default_factory is dataclasses.MISSING, (cls.__name__, f.name)
        assert f.metadata.get("unit") in params.UNIT_SUFFIXES, (cls.__name__, f.name)
        assert f.metadata.get("kind") in params.KINDS, (cls.__name__, f.name)
        assert len(f.metadata.get("doc", "")) > 10, (cls.__name__, f.name)


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_a_class_cannot_be_built_without_its_fields(cls, bundled):
    with pytest.raises(TypeError):
        cls()
    # all fields but one: Python names the one that is missing
    full = dataclasses.asdict(_part(bundled, SECTION_OF[cls]))
    assert cls(**full) == _part(bundled, SECTION_OF[cls])
    for name in list(full)[:: max(1, len(full) // 4)]:
        kw = {k: v for k, v in full.items() if k != name}
        with pytest.raises(TypeError, match=name):
            cls(**kw)


def test_helpers_take_their_aircraft_data_explicitly(bundled):
    with pytest.raises(TypeError):
        engine.Engine()
    with pytest.raises(TypeError):
        engine.power_to_torque_pct(1.0e6)
    with pytest.raises(TypeError):
        engine.lapse_factor(101325.0, 288.15)
    with pytest.raises(TypeError):
        aero.wake_velocity_shaft([0.0, 0.0, -1.0], 0.0, 10.0, 7.0)
    with pytest.raises(TypeError):
        aero.stabilator_incidence_deg(40.0)
    for gone in ("default_wing", "default_stabilator", "default_fin"):
        assert not hasattr(aero, gone)
    assert not hasattr(engine, "POWER_100PCT_SHP") and not hasattr(engine, "POWER_100PCT")
    # with the data given they work: the schedule of the bundled file, 40 KIAS on the first
    # ramp of its three points (30 kt 35 deg, 80 kt 0 deg): 35 (1 - 10/50) = 28 deg
    schedule = bundled.surfaces["stabilator"].schedule
    assert aero.stabilator_incidence_deg(40.0, schedule) == pytest.approx(28.0)


# ------------------------------------------------------------------ the data file
@pytest.mark.parametrize("dotted, key, meaning", [
    ("main_rotor.flap_inertia_kg_m2", "main_rotor.flap_inertia_kg_m2", "blade flap inertia"),
    ("tail_rotor.induced_power_factor", "tail_rotor.induced_power_factor", "induced-power factor"),
    ("tail_rotor.ground_effect_model", "tail_rotor.ground_effect_model",
     "allowed: cheeseman_bennett_1955, hayden_1976, none"),
    ("fuselage.flat_plate_area_ft2", "fuselage.flat_plate_area_m2", "flat_plate_area_ft2 is accepted"),
    ("download.drag_coefficient", "download.drag_coefficient", "vertical drag coefficient"),
    ("surfaces.wing.vertical", "surfaces.wing.vertical", "vertical surface"),
    ("surfaces.fin.stall_angle_positive_deg", "surfaces.fin.stall_angle_positive_rad",
     "stall_angle_positive_deg is accepted"),
    ("surfaces.stabilator.schedule.speed_2_kt", "surfaces.stabilator.schedule.speed_2_m_per_s",
     "speed_2_kt is accepted"),
    ("surfaces.fin.site", "surfaces.fin.site", "the MJCF site"),
    ("surfaces.wing.in_main_rotor_wake", "surfaces.wing.in_main_rotor_wake", "in the download"),
    ("wake.far_wake_ratio", "wake.far_wake_ratio", "far-wake velocity"),
    ("tail_rotor_fin_interaction.k_power", "tail_rotor_fin_interaction.k_power", "power increment"),
    ("engine.power_100pct_shp", "engine.power_100pct_w", "power_100pct_shp is accepted"),
    ("engine.oei_contingency_pct", "engine.oei_contingency_pct", "contingency (2.5-min) rating"),
    ("drive.governor_time_constant_s", "drive.governor_time_constant_s", "Nr recovery"),
])
def test_a_missing_key_is_an_error_naming_it(tmp_path, dotted, key, meaning):
    msg = _error(_write_without(tmp_path, dotted))
    assert f"{key} is missing" in msg and meaning in msg, msg
    assert "no default" in msg, msg


def test_the_bundled_file_loads_whole(bundled):
    """Every field of every class is in the file (the fin's vertical flag among them), and
    the surfaces in the file's order with their sites, wake flags and schedule."""
    s = bundled.surfaces
    assert list(s) == ["wing", "stabilator", "fin"]
    assert s["fin"].params.vertical is True
    assert s["wing"].params.vertical is False and s["stabilator"].params.vertical is False
    assert [x.site for x in s.values()] == ["wing_ac", "stabilator_ac", "fin_ac"]
    assert [x.in_main_rotor_wake for x in s.values()] == [False, True, True]
    assert s["wing"].schedule is None and s["fin"].schedule is None
    assert s["stabilator"].schedule.incidence_1 == pytest.approx(math.radians(35.0))
    assert bundled.tail_fin.pusher and bundled.tail_fin.fin_area_blocked == 1.4
    assert bundled.tail_rotor.induced_power_factor == 1.0


@pytest.mark.parametrize("dotted, value, needle", [
    ("surfaces.fin.ground_effect", 1, "surfaces.fin.ground_effect: value 1; allowed: true or false"),
    ("surfaces.fin.in_main_rotor_wake", "yes",
     "surfaces.fin.in_main_rotor_wake = 'yes': true or false"),
    ("surfaces.fin.site", 3, "surfaces.fin.site = 3: the name of an MJCF site"),
    ("main_rotor.n_blades", 4.5, "main_rotor.n_blades: value 4.5; allowed: a whole number"),
    ("engine.ground_roll_pct", "half", "engine.ground_roll_pct: value 'half'; allowed: a finite number"),
    ("download.area_m2", math.inf, "download.area_m2: value inf; allowed: a finite number"),
    ("tail_rotor_fin_interaction.configuration", "sideways", "allowed: pusher, tractor"),
    ("ground_effect_surfaces.model", "datcom", "ground_effect_surfaces.model: value 'datcom'; allowed: wieselsberger_helmbold"),
    ("surfaces.stabilator.schedule.speed_2_kt", 20.0,
     "section 'surfaces.stabilator.schedule': schedule speeds must increase"),
    ("surfaces.fin.stall_angle_positive_deg", 6.0,
     "section 'surfaces.fin': need stall_negative + rounding < zero_lift_angle"),
    ("main_rotor.tip_loss", 1.2, "section 'main_rotor': tip_loss must be in (0.5, 1]"),
])
def test_a_bad_value_is_an_error_naming_it(tmp_path, dotted, value, needle):
    msg = _error(_write_edited(tmp_path, dotted, value=value))
    assert needle in msg, msg


@pytest.mark.parametrize("dotted, rename, needle", [
    ("main_rotor.radius_m", "radius_ft2", "main_rotor.radius_ft2 is not a known parameter"),
    ("main_rotor.flap_inertia_kg_m2", "flap_inertia_kg", "main_rotor.flap_inertia_kg is not a known parameter"),
    ("tail_rotor_fin_interaction.k_power", "k_powr", "tail_rotor_fin_interaction.k_powr is not a known parameter"),
    ("wake.far_wake_ratio", "far_wake_ratio_m", "wake.far_wake_ratio_m is not a known parameter"),
    ("surfaces.wing.site", "sight", "surfaces.wing.sight is not a known parameter; did you mean "
     "'site'?"),
    ("ground_effect_surfaces.model", "applies_to",
     "ground_effect_surfaces.applies_to is not a known key; allowed: model"),
])
def test_an_unknown_key_or_a_wrong_unit_is_an_error(tmp_path, dotted, rename, needle):
    msg = _error(_write_edited(tmp_path, dotted, rename=rename))
    assert needle in msg and "allowed:" in msg, msg


def test_a_key_given_twice_in_two_units_is_an_error(tmp_path):
    raw = yaml.safe_load(aircraft_data.default_aircraft_path().read_text())
    wing = raw["surfaces"]["wing"]
    wing["area_ft2"] = dict(wing["area_m2"], value=64.6)
    path = tmp_path / "twice.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    assert "surfaces.wing.area_ft2: area is given twice" in _error(path)


def test_a_unit_suffix_converts_to_si(tmp_path, bundled):
    """The same quantity in another accepted unit gives the same SI value: 30 ft^2 of fin
    (0.3048^2 m^2/ft^2) written as m^2, and the 150-s contingency stays 150 s."""
    raw = yaml.safe_load(aircraft_data.default_aircraft_path().read_text())
    fin = raw["surfaces"]["fin"]
    fin["area_m2"] = dict(fin.pop("area_ft2"), value=30.0 * 0.3048 ** 2)
    path = tmp_path / "si.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    data = load_aircraft_data(path)
    bundled_fin = bundled.surfaces["fin"].params
    assert data.surfaces["fin"].params.area == pytest.approx(bundled_fin.area, rel=1e-15)
    assert bundled_fin.area == pytest.approx(2.787091, rel=1e-6)
    assert data.engine.oei_contingency_duration == 150.0
