# All-engines roll-on takeoff of the paper's case: no engine failure, the takeoff ends when all
# wheels clear 50 ft ([PAPER] IV: X_TO, distance to a 50-ft wheel height; Fig. 4a).
# Sources ([PAPER] = /work/shared/reference/roll_on_takeoff_paper.md): as paper_fig5.yaml.
name: paper_aeo
description: >-
  AH-64A all-engines roll-on takeoff, 21,000 lb, sea level ISA: ground roll at 50 % torque to
  45 KTAS, then 100 % torque at 45 KTAS until all wheels clear 50 ft.
vehicle:
  model: apache
  gross_weight_lb: 21000          # [PAPER] V
environment:
  pressure_altitude_ft: 0
  isa_deviation_c: 0
pilot:
  controller: controllers.paper_pilot:PaperPilot
procedure:
  kind: all_engines_takeoff
  ground_roll_torque_pct: 50      # P_GR, [PAPER] V
  takeoff_torque_pct: 100         # P_TO, [PAPER] V
  liftoff_speed_kt: 45            # V_LO, [PAPER] V
  toss_kt: 61                     # [PAPER] V (sets the gain schedule direction)
  end_height_ft: 50               # [PAPER] IV
stop:
  max_time_s: 150
