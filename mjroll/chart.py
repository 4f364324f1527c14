"""Flight-manual charts: the required runway, the liftoff speed and the decision point for
every weight, pressure altitude, temperature and wind, and the heaviest weight a runway takes.

A performance engineer's deliverable is a chart, not one takeoff ([PAPER] I cites the
trade-off between the maximum takeoff weight and the runway length). For each *condition*
(gross weight x pressure altitude x temperature x wind) of a Category A scenario
(``category_a`` by default) this module finds:

- TOSS, V_MIN and V_Y (:func:`mjroll.trim.cached_derived_speeds`, through the takeoff that
  flies them) and the ratings available (takeoff and one-engine contingency torque,
  :meth:`mjroll.engine.Engine.rating_torque_pct`);
- the liftoff speed V_LO and the decision point (CDP height) that minimise the required
  runway, with the longest rejected takeoff (RTO), the longest continued takeoff (CTO) and the
  required runway there (:mod:`mjroll.runway`);
- the liftoff speed and CDP of the lowest continued-takeoff distance ([PAPER] Fig. 9,
  :func:`mjroll.optimize.optimal_cdp`);
- a status (below).

Method
------
Liftoff speeds
    The chart's liftoff-speed grid (``search.liftoff_speeds_kt``, default 20 to 60 kt every
    5 kt) is flown below the condition's TOSS, and TOSS itself is added (``include_toss``).
    The grid starts at 20 kt because light weights need it: at 17,000 lb, sea level ISA,
    the shortest runway is at 25 kt (1160 ft; 1542 ft at TOSS 32.5 kt, 2892 ft at 30 kt),
    and with a grid from 30 kt that condition needed more runway than the same weight at
    ISA+20 (1482 ft at 30 kt); 15 kt has no safe CDP there.
    Speeds at or above TOSS are left out: above TOSS the reject starts faster and the
    all-engines climb to a given CDP is longer, and in every condition explored the runway
    grew with V_LO above TOSS (17,000 lb, sea level ISA: 1542 ft at TOSS 32.5 kt, 1848 ft
    at 35 kt, 2404 ft at 40 kt, 3738 ft at 50 kt). The required runway against V_LO is not
    smooth: below some speed the procedure becomes unsafe (at 21,000 lb, sea level ISA, no
    CDP gives a safe reject *and* continue at 35 or 40 kt; 45 kt needs 4050 ft, 50 kt
    4735 ft), so the search is a bracketing on the grid, not a gradient search:

    1. the first round flies every grid speed below TOSS and TOSS, and with a warm start
       also the previous condition's optimum speed (when it is off the grid). The runway
       against V_LO has several minima, so the whole grid is the cover: at 17,000 lb, sea
       level ISA, 2593 ft at 20 kt, 1160 ft at 25 kt, 2892 ft at 30 kt, 1542 ft at TOSS
       32.5 kt (every other grid speed missed 25 kt); at 19,000 lb, ISA+20, 4955 ft at 50 kt
       and 3926 ft at TOSS 51.1 kt, but 2606 ft at 37.5 kt;
    2. while the best speed so far (shortest required runway of its two critical failures,
       :func:`mjroll.runway.optimal_cdp_for_runway` without the grid check) has a grid
       neighbour not flown yet, that neighbour is flown; when no speed is safe, every grid
       speed is flown before the condition is called ``not_possible``;
    2b. where two neighbouring flown speeds are one usable and one not (the edge of the
       usable speeds, where the optimum often lies: 21,000 lb, sea level ISA, 40 kt has no
       safe CDP, 42.5 kt is the optimum) and grid speeds between them are not flown yet, the
       middle one is flown, until each such edge lies between neighbouring grid speeds
       (without this, at 19,000 lb, sea level ISA+20, a warm start flew 30, 35, 50 kt and
       TOSS and never the 40 and 45 kt between the unusable 35 kt and the usable 50 kt);
    3. the interval between the best speed and each flown neighbour is halved until it is at
       most ``speed_tol_kt`` (2.5 kt) wide.

    The lowest-CTO optimum runs the same search with the CTO distance of
    :func:`mjroll.optimize.optimal_cdp` as the objective (its statuses: only ``ok`` counts).
Decision point at each speed
    :func:`mjroll.runway.optimal_cdp_for_runway` (the CDP scan with the critical failures at
    each height, golden section on the CTO, bisection for the balanced point). Cold, it scans
    ``search.cdp_scan_ft`` (the runway module's 15 to 300 ft). Warm, it scans
    :data:`WARM_POINTS` heights over ``+/- warm_window_ft`` around a guess: the optimum CDP
    interpolated in V_LO between the speeds of this condition flown so far, else those of the
    previous condition of the chain, plus one guard height on each side (the nearest heights
    of the cold scan outside the window). A warm search whose optimum lies within the CDP
    tolerance of an end of its window (an end that is not an end of the full scan: also
    when a guard height does better), or that is not ``ok``, is flown again with the full
    scan (``fallback``). The warm start is a heuristic: it can still settle on another local
    minimum than the cold scan would (the runway against the CDP has several), which
    ``benchmarks/chart_cost.py --cold`` measures. The lowest-CTO search warm-starts the
    bracket of :func:`mjroll.optimize.optimal_cdp` the same way (and falls back when the
    lower end already stays above 35 ft or the upper end does not).
Check with the whole failure grid
    The best speed's optimum is flown with the engine failing at every point of the
    :func:`mjroll.runway.required_runway` grid; that grid's required runway, RTO, CTO and
    critical case are the reported ones. If the grid finds an unsafe failure point the next
    best speed is checked (at most :data:`VERIFY_TRIES` speeds).
Warm start along weight (``search.warm_start``, off by default)
    The conditions of one pressure altitude, temperature and wind form a *chain*, flown in
    the order of the weights given; each condition starts from the one before it. Measured
    on the must-show chart it does not pay: with the whole speed grid as the cover and the
    guard heights, warm flew 15,736 takeoffs (456 s CPU) and cold 14,600 (439 s), and the
    answers differed by 2 to 62 ft at three conditions (other local minima, both ways).
    Cold, every condition depends on itself alone, all run in one batch (better load
    balance), and ``max-weight`` flies exactly the chart's numbers.

Status of a condition
    ``ok`` (the optimum was found and the whole failure grid is safe there), ``no_toss`` (no
    airspeed gives a 100 ft/min one-engine climb: nothing is flown), ``not_possible`` (no
    liftoff speed of the grid has a CDP whose critical reject stops and whose critical
    continue succeeds), ``inconclusive`` (the critical failures are safe at some speed but
    the whole failure grid is not, at each speed checked). The lowest-CTO optimum has its
    own status (``ok``, ``not_possible``, ``no_toss`` or ``off``).

Running and resuming
    With the warm start the chains are flown in waves (wave k holds the k-th condition of
    every chain); without it all conditions are one wave. A wave
    with at least as many conditions as workers runs one condition per worker
    (:func:`mjroll.executor.run_jobs`: process pool or a Dask scheduler); a smaller one runs
    its conditions one after the other here and spreads each condition's liftoff speeds and
    failure points over the workers. With ``--out DIR`` each finished condition is appended
    to ``DIR/chart.jsonl`` at once (one JSON line, fsynced); ``--resume`` skips the
    conditions already there. A condition's record depends only on the scenario file, the
    overrides, the search settings, the condition and the weight it was warm-started from,
    so a process-pool, an in-process, a Dask or a resumed run write the same numbers.

Maximum weight
    :func:`max_weight` (``mjroll max-weight``): the heaviest gross weight within the
    vehicle's limits whose required runway (status ``ok``) fits a runway length, by
    bisection on the weight to a bracket step (250 lb); a weight that is not ``ok`` counts
    as not fitting; ``heaviest_fits`` and ``lightest_does_not_fit`` name the two ends.
    :func:`max_weight_table` reads the same from a chart's flown weights, interpolating
    linearly between two neighbouring ``ok`` weights (the maximum-weight figure).

Outputs
    ``--json``: :func:`chart_document` (``conditions``, ``max_weight``, ``mjroll_version``,
    ``scenario_sha256``, ``inputs``, ``provenance``, cost). ``--out DIR``: ``chart.jsonl``
    (as the conditions finish), then ``chart.csv`` (unit-suffixed columns), ``chart.json``,
    the figures of :mod:`mjroll.chart_plots` (``chart_runway.png``, ``chart_speeds.png``,
    ``chart_max_weight.png``) and ``chart.html`` (one self-contained page: the figures
    embedded, the table, the inputs, the mjroll version and the scenario hash). The
    progress line (conditions done, takeoffs flown, elapsed, ETA) goes to stderr on a
    terminal, or with ``--progress``.

Command line
    ``mjroll chart [SPEC.yaml] [--weights-lb LIST] [--altitudes-ft LIST] [--oat-c LIST|isa]
    [--isa-deviation-c LIST] [--wind-kt LIST] [--runway-lengths-ft LIST] [--set KEY=VALUE]
    [--out DIR] [--json] [--workers N | --scheduler ADDR] [--resume] [--progress|--quiet]``
    and ``mjroll max-weight [SCENARIO] --runway-ft L [--altitude-ft H] [--oat-c T|isa |
    --isa-deviation-c D] [--wind-kt W] [--step-lb S] [--min-weight-lb W] [--max-weight-lb
    W] [--set ...] [--json] [--workers N | --scheduler ADDR]``. Lists are ``A,B,C`` or
    ``START:STOP:STEP``. The spec format is in :func:`load_spec`. Bad input is one line
    ``mjroll: error: ...`` (exit status 2) before anything is flown.

Units: SI inside; the JSON, CSV, tables and figures are in lb, ft, kt, degC and % torque.
"""

from __future__ import annotations

from mjroll.chart_spec import (  # noqa: F401 - the public names of mjroll.chart
    AXIS_OPTIONS, build_spec, ChartError, ChartSpec, Condition, CSV_FILE, DEFAULT_SEARCH,
    DEFAULT_STEP_LB, FIGURES, HTML_FILE, JSON_FILE, JSONL_FILE, load_spec, MAX_CONDITIONS,
    parse_list, parse_search, Search, SEARCH_KEYS, SPEC_KEYS, STATUSES, temperature_label,
)
from mjroll.chart_search import (  # noqa: F401 - the public names of mjroll.chart
    _SpeedSearch, condition_speeds, COST_KEY, CTO_HI, CTO_LO, evaluate_condition, VERIFY_TRIES,
    WARM_POINTS,
)
from mjroll.chart_run import (  # noqa: F401 - the public names of mjroll.chart
    max_weight, run_chart, weight_limits_lb,
)
from mjroll.chart_report import (  # noqa: F401 - the public names of mjroll.chart
    chart_document, condition_for_output, CSV_COLUMNS, csv_text, default_runway_lengths,
    fingerprint, MAX_WEIGHT_STATUSES, max_weight_table, STATUS_TEXT, write_outputs,
)

__all__ = [
    "JSONL_FILE", "CSV_FILE", "JSON_FILE", "HTML_FILE", "STATUSES", "ChartError", "Search",
    "DEFAULT_SEARCH", "Condition", "temperature_label", "ChartSpec", "SPEC_KEYS",
    "SEARCH_KEYS", "AXIS_OPTIONS", "MAX_CONDITIONS", "parse_search", "load_spec", "build_spec",
    "parse_list", "DEFAULT_STEP_LB", "FIGURES", "WARM_POINTS", "COST_KEY", "VERIFY_TRIES",
    "CTO_LO", "CTO_HI", "condition_speeds", "evaluate_condition", "run_chart",
    "weight_limits_lb", "max_weight", "condition_for_output", "CSV_COLUMNS", "csv_text",
    "fingerprint", "default_runway_lengths", "max_weight_table", "MAX_WEIGHT_STATUSES",
    "chart_document", "STATUS_TEXT", "write_outputs",
]
