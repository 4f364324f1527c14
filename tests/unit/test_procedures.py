"""The procedure registry (mjroll.procedures): one class per ``procedure.kind``.

References independent of the registry: the scenario schema's own lists of kinds
(``PROCEDURE_KINDS``, ``TAKEOFF_KINDS``, ``FAILURE_KINDS``, declared for the input layer), the
compiled phase logic's kind codes (``KIND_CODES``), and the FAR 29 meaning of each kind
written again here.
"""

from types import SimpleNamespace

import pytest

from mjroll import procedures
from mjroll.phases import KIND_CODES
from mjroll.scenario_schema import FAILURE_KINDS, PROCEDURE_KINDS, TAKEOFF_KINDS

FT = 0.3048


def test_registry_holds_every_kind_the_schema_accepts():
    assert set(procedures.available_procedures()) == set(PROCEDURE_KINDS)
    for kind, cls in procedures.PROCEDURES.items():
        assert cls.kind == kind
        assert procedures.procedure_class(kind) is cls


def test_one_class_per_kind():
    classes = list(procedures.PROCEDURES.values())
    assert len(set(classes)) == len(classes) == 6


@pytest.mark.parametrize("kind", PROCEDURE_KINDS)
def test_kind_attributes_match_the_schema(kind):
    cls = procedures.procedure_class(kind)
    assert cls.is_takeoff == (kind in TAKEOFF_KINDS)
    assert cls.has_engine_failure == (kind in FAILURE_KINDS)
    assert cls.needs_flight == (kind in TAKEOFF_KINDS or kind == "fixed_controls")
    if cls.is_takeoff:
        assert issubclass(cls, procedures.Takeoff)
        # the compiled phase logic's code for the kind
        assert KIND_CODES[cls.kind_code] == kind


def test_only_a_takeoff_of_category_a_keeps_its_distances_when_stopped():
    # a rejected takeoff that stops is a complete Category A takeoff (FAR 29.62); no other
    # kind can stop short and keep its distances
    for kind in PROCEDURE_KINDS:
        cls = procedures.procedure_class(kind)
        kept = getattr(cls, "complete_outcomes", ())
        assert kept == (("stopped",) if kind == "category_a_takeoff" else ())


def test_the_all_engines_takeoff_ends_at_its_takeoff_point():
    assert procedures.AllEnginesTakeoff.time_key == "takeoff_time"
    assert procedures.AllEnginesTakeoff.metrics_kind == "all_engines_takeoff"
    assert not procedures.AllEnginesTakeoff.needs_toss
    for cls in (procedures.ContinuedTakeoff, procedures.CategoryATakeoff):
        assert cls.time_key == "cto_time" and cls.needs_toss
        assert cls.metrics_kind == "continued_takeoff"


def test_unknown_kind_is_refused_in_one_line():
    with pytest.raises(procedures.NotAvailableError) as err:
        procedures.procedure_class("hover_taxi")
    text = str(err.value)
    assert "\n" not in text and "'hover_taxi'" in text and "continued_takeoff" in text


def test_a_kind_registers_once():
    class Again(procedures.Procedure):
        kind = "parked"

    with pytest.raises(ValueError):
        procedures.register(Again)
    assert procedures.PROCEDURES["parked"] is procedures.Parked

    class Nameless(procedures.Procedure):
        pass

    with pytest.raises(ValueError):
        procedures.register(Nameless)
    assert None not in procedures.PROCEDURES


def test_the_end_height_above_the_cdp_warns_a_continued_takeoff_only():
    proc = SimpleNamespace(cdp_height=35 * FT, end_height=50 * FT)
    (warning,) = procedures.ContinuedTakeoff.cdp_warnings(None, proc)
    assert "50 ft" in warning and "35 ft" in warning
    assert procedures.ContinuedTakeoff.cdp_warnings(
        None, SimpleNamespace(cdp_height=35 * FT, end_height=35 * FT)) == []
    assert procedures.ContinuedTakeoff.cdp_warnings(
        None, SimpleNamespace(cdp_height=None, end_height=35 * FT)) == []
    for cls in (procedures.CategoryATakeoff, procedures.AllEnginesTakeoff):
        assert cls.cdp_warnings(None, proc) == []
