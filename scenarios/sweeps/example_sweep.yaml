# Example sweep: the paper's continued takeoff (paper_fig5) over liftoff speed and CDP height.
#
# Run it with
#     mjroll sweep scenarios/sweeps/example_sweep.yaml            # all cores
#     mjroll sweep scenarios/sweeps/example_sweep.yaml --workers 2
#     mjroll sweep scenarios/sweeps/example_sweep.yaml --scheduler tcp://host:8786   # Dask
#     mjroll sweep scenarios/sweeps/example_sweep.yaml --resume   # after an interruption
#
# Format (see mjroll/sweep.py):
#   scenario  a built-in scenario name, or a scenario file relative to this file
#   grid      scenario key (as for --set, with its unit suffix) -> a list of values, or an
#             inclusive range {start: A, stop: B, step: C}; the sweep runs the Cartesian
#             product, the last key varying fastest (here 3 x 3 = 9 points)
#   fixed     optional overrides applied to every point
#   results   optional JSON-lines file, relative to this file
#             (default: example_sweep_results.jsonl next to it)
#
# Each line of the results file is {"id", "overrides", "summary"}; "summary" holds the same
# suffixed figures as a run's summary.json (without the wall-clock time).
description: >-
  paper Fig. 5 continued takeoff (21,000 lb, sea level ISA) with the liftoff speed
  (= speed at the CDP) at 40, 45 and 50 KTAS and the CDP at 60, 74 and 90 ft.
scenario: paper_fig5
grid:
  procedure.liftoff_speed_kt: [40, 45, 50]      # paper value 45 KTAS
  procedure.cdp_height_ft: [60, 74, 90]         # paper value 74 ft
fixed:
  stop.max_time_s: 150                           # as in paper_fig5; the CTO takes about 81 s
results: example_sweep_results.jsonl
