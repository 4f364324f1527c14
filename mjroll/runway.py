"""The required runway of a Category A roll-on takeoff: an engine failure at every point.

FAR 29.53: if one engine fails at any time after the start of the takeoff, the rotorcraft must
either stop on the takeoff area (rejected takeoff, FAR 29.62) or continue the takeoff and
climb out (FAR 29.59, 29.61). The decision is taken when the pilot recognises the failure:
before the decision point (CDP) the takeoff is rejected, at or after it continued (FAR 29.55;
:mod:`mjroll.phases`). The runway a procedure needs is the largest distance over every
failure point.

Method
------
1. The all-engines path of the scenario is flown once (``all_engines_takeoff`` to above the
   CDP) to find when the aircraft reaches the CDP (``t_cdp``).
2. The decision boundary (:func:`decision_boundary`): with a recognition time the last
   rejected failure and the first continued one lie between the engine failure point (the
   CDP less the recognition time, on the all-engines path) and the CDP; they are found to
   0.02 s by flying failures only to their recognition. These two are the critical cases:
   the highest, fastest reject (the longest RTO) and the continue whose failure was
   recognised at the CDP (the critical CTO, FAR 29.55, 29.59-29.61).
3. A ``category_a_takeoff`` is flown with the engine failing at each of a grid of times after
   brake release: every ``spacing`` seconds (1 s) from 0 to ``t_cdp + after_cdp``, plus a
   dense set just before and at the CDP (every ``dense_spacing``, 0.25 s, over the last
   ``dense_window`` seconds before ``t_cdp`` and the first after it), plus the two
   critical failures and the failure at the CDP itself (``engine_failure.at: cdp``).
4. Each failure point gives its decision (``reject`` or ``continue``), its outcome and the
   distance it needs: the rejected-takeoff distance (start to full stop, FAR 29.62) of a
   ``stopped`` reject, the continued-takeoff distance (FAR 29.61) of a successful continue.
5. ``required_runway`` is the largest distance needed; ``critical_case`` says whether a
   reject (``rto``) or a continue (``cto``) sets it, and ``critical_failure`` which point.
   A failure point whose outcome is neither ``stopped`` nor ``success`` makes the procedure
   unsafe: ``safe`` is False and ``unsafe_points`` lists them; the required runway is then
   not a number anyone should use, and is reported as None (the distances flown stay in the
   points).

Optimisation for the runway
---------------------------
:func:`optimal_cdp_for_runway` finds, at one liftoff speed, the CDP height with the shortest
required runway (the balanced CDP where the longest reject and the critical continue need
the same distance, or the one the longer of them sets; its docstring has the search), and
checks it with the whole failure grid above. :func:`optimize_runway` does it for several
liftoff speeds and picks the speed with the shortest runway; ``mjroll optimize --objective
runway`` (:mod:`mjroll.optimize`) is its command line.

Units: SI inside; :func:`result_for_output` writes ft, kt and s.
"""

from __future__ import annotations

from mjroll.runway_required import (  # noqa: F401 - the public names of mjroll.runway
    _load, AFTER_CDP, all_engines_path, BOUNDARY_TOL, category_a_scenario, decision_boundary,
    DENSE_SPACING, DENSE_WINDOW, failure_times, FIGURE_FILE, fly_failure, fly_failures,
    fly_failures_with, point_from_result, required_runway, RESULT_FILE, result_for_output,
    RunwayError, SPACING, SUCCESS_OUTCOMES,
)
from mjroll.runway_cdp import (  # noqa: F401 - the public names of mjroll.runway
    _needed, _serial_map, BALANCE_TOL, CDP_SCAN, critical_pair, MIN_CDP,
    optimal_cdp_for_runway, optimize_runway, scenario_toss,
)

__all__ = [
    "RunwayError", "category_a_scenario", "failure_times", "fly_failure", "required_runway",
    "result_for_output", "optimal_cdp_for_runway", "optimize_runway", "scenario_toss",
]
