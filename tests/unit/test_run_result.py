"""The typed run result (mjroll.sim.RunResult): frozen, its trajectory's SI units.

The reference for the units is the output column's unit suffix (the house's suffix
convention, read again here): a column written in feet is a length, kept in metres inside.
"""

import dataclasses

import numpy as np
import pytest

from mjroll.history import history_channels
from mjroll.sim import RunResult, trajectory_units

WHEELS = ("left", "right", "tail", "nose")   # any wheel names

SUFFIX_SI = {"s": "s", "ft": "m", "in": "m", "kt": "m/s", "fpm": "m/s", "ft_s": "m/s",
             "deg": "rad", "deg_s": "rad/s", "lbf": "N", "shp": "W", "pct": "1"}


def _si_of(column):
    for suffix in sorted(SUFFIX_SI, key=len, reverse=True):
        if column.endswith("_" + suffix):
            return SUFFIX_SI[suffix]
    return "1"  # no suffix: a plain number (the ground-effect factor)


@pytest.mark.parametrize("name,column", [(c[0], c[1]) for c in history_channels(WHEELS)])
def test_every_trajectory_column_has_the_si_unit_of_its_output_suffix(name, column):
    assert trajectory_units(WHEELS)[name] == _si_of(column)


def test_run_result_is_frozen_and_keeps_history():
    traj = {"time": np.array([0.0, 0.1])}
    r = RunResult(scenario=None, outcome="success", reason="done",
                  summary={"outcome": "success", "reason": "done"}, trajectory=traj)
    assert r.history is traj and r.outcome == "success" and r.reason == "done"
    assert r.units["time"] == "s" and r.units["phase"] is None
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.outcome = "diverged"
