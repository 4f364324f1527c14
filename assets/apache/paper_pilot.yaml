# Gains and filter constants of the paper pilot (controllers/paper_pilot.py).
#
# [PAPER] = shared/reference/roll_on_takeoff_paper.md, section III (structure) and IV (gain
# schedule); the paper gives no numbers: its gains were found "by trial and error ... based on
# the best engineering judgment", and so were these (mjroll, tuned on paper_fig5 and the
# V_LO 35-70 kt / CDP 35-140 ft envelope). Units: SI, angles in rad, torque as a fraction of
# 100 % (2828 shp). "stick" means blade pitch: collective at 0.75 R, cyclic B1 (> 0 forward)
# and A1 (> 0 right), tail-rotor collective (> 0 nose left).
# Every PID gain below is multiplied by the scenario's pilot.gain_scale (Table 1 of the paper)
# and by the wheel-height schedule from liftoff to the CDP (procedure logic, mjroll.phases);
# the feedback gains outside the PIDs (rotor_speed_gain, weight_on_wheels_gain, rod_gain,
# drift_kd, ground_offset_kp, ground_drift_kd, climb_gain) by pilot.gain_scale too.

schedule:
  # gain factors at the CDP: 1 at liftoff, linear in wheel height between ([PAPER] IV gives
  # the directions, rising below TOSS and falling at or above it, but no values)
  gain_rise: 1.25         # V_LO < TOSS
  gain_fall: 0.6          # V_LO >= TOSS

biodynamic_filter:        # H_P(s) = exp(-tau_p s) (T_L s + 1) / ((T_I s + 1)(T_N s + 1))
  tau_p_s: 0.15           # effective time delay ([DOSSIER] s11 gap 10: McRuer-Krendel values)
  t_lead_s: 0.5           # T_L, lead
  t_lag_i_s: 0.5          # T_I, lag: equal to the lead (the PIDs do the equalisation)
  t_lag_n_s: 0.1          # T_N, neuromuscular lag

collective:               # PID on the torque error -> collective pitch
  kp: 0.1                 # [rad per unit torque]
  ki: 0.25                # [rad/s per unit torque]: ~0.7 s closed-loop time constant
  kd: 0.0
  min_deg: 0.0
  max_deg: 22.0
  rate_limit_deg_s: 5.0   # collective travel rate of the pilot's hand
  rotor_speed_ref: 0.995  # [-] Nr below which the pilot lowers the collective further
  rotor_speed_gain: 3.0   # [torque fraction per Nr fraction] of droop below that
  # rotor-speed management: below the AH-64A's LOW RPM warning (92 % Nr, TM 1-1520-238-10
  # 5.5.2; dossier grade A) the pilot lowers the collective at this faster hand rate, and
  # raises it again with the torque loop as Nr recovers (technique, mjroll's choice)
  rotor_speed_warning: 0.92
  droop_rate_limit_deg_s: 15.0
  # on the runway before V_LO: keep at least this fraction of the weight on the wheels
  # (technique: "light on the wheels" but rolling; a light aircraft at P_GR would lift off).
  # 0.2: with 0.15 a 12,000-lb aircraft rolling behind the V_LO-tracking stick bounced on its
  # struts and lifted off at 40 kt, 5 kt early
  weight_on_wheels_min: 0.2    # [-]
  weight_on_wheels_gain: 1.0   # [torque fraction per unit of weight fraction]

longitudinal:
  # outer loop: PI on true airspeed -> desired acceleration (added to the reference's own)
  speed_kp: 0.3           # [m/s^2 per m/s]: the speed settles with a ~3-s time constant
  speed_ki: 0.0           # [m/s^2 per m]: none, the trim-attitude estimate is the integral action
  # airborne speed reference: moves toward the target at most at these accelerations [m/s^2]
  climb_accel: 0.3        # after liftoff (V_CDP = V_LO: normally no change)
  speed_jerk: 0.2         # [m/s^3] how smoothly the acceleration is taken off before the target
  oei_accel: 1.8          # recovery acceleration to TOSS after the failure (V_CDP < TOSS)
  vy_accel: 0.15          # moderate acceleration to V_Y (V_CDP >= TOSS), climbing meanwhile
  # on the runway ([PAPER] IV-V, Fig. 5c: the reference is V_LO; the stick goes forward, rises
  # with the speed against the tip-back and eases as V_LO nears): track_v_lo flies the disc
  # tilt from a PI on the speed error V_LO - V (the integral pushes the disc on as the roll
  # goes on, the proportional part eases it near V_LO), at most ground_speed_tilt_max_deg;
  # fixed_tilt holds ground_disc_tilt_deg whatever the speed (the other technique).
  ground_technique: track_v_lo
  # The two gains are calibrated (technique) to the paper's 45-kt case: liftoff at 2100 ft
  # (mjroll 2107) after a roll of about 62 s (the paper's 80.9-s takeoff; mjroll 79.9 s);
  # Table 1's gain scaling acts on them (x0.9: +2.7 % CTO, x1.1: -2.2 %; paper +1.85/-4.12).
  ground_speed_kp: 0.0012   # [rad tilt per m/s]
  ground_speed_ki: 0.00011  # [rad tilt per m]
  # the furthest forward the pilot tilts the disc tracking V_LO (technique): calibrated to
  # the paper's Fig. 9 at TOSS (a roll to 61 kt and the climb to 35 ft in about 3500 ft,
  # mjroll 3587); the roll to 45 kt never reaches it (5.5 deg at most). The aircraft itself
  # allows far more: the shortest roll to TOSS within P_GR with every tyre on the runway is
  # mjroll.ground_roll_bound's (README, "Fig. 9 at TOSS").
  ground_speed_tilt_max_deg: 6.0
  ground_disc_tilt_deg: 4.9 # fixed_tilt: fitted to the paper's 2100-ft liftoff at 45 kt
  # a light aircraft: where the weight on the wheels holds the collective below P_GR, the
  # pilot pushes the disc further forward with the power held back (tilt x (1 + gain
  # (P_GR / torque - 1))), up to a limit of the stick (either technique); without it a lighter
  # aircraft accelerated less and lifted off later (14,000 lb 1888 ft against 17,000 lb
  # 1668 ft at 45 kt). Technique, mjroll's: 1.0, the tilt in proportion to the power held
  # back (0.667, momentum theory's thrust ~ power^(2/3) linearised, left 17,000 lb 5 ft
  # longer than 19,000 lb behind the V_LO-tracking stick).
  ground_tilt_thrust_gain: 1.0
  ground_disc_tilt_max_deg: 8.0
  ground_kp: 0.3          # [rad B1 per rad of tilt error]
  ground_ki: 2.0          # [rad B1 per rad s]: the disc follows in ~0.5 s
  # airborne: desired attitude = estimated zero-acceleration attitude - a_des/g, where the
  # estimate is theta + a/g low-passed with this time constant (disturbance compensation)
  trim_time_constant_s: 5.0
  pitch_rate_limit_deg_s: 8.0   # the fastest pitch rate the pilot commands (technique)
  pitch_min_deg: -12.0
  pitch_max_deg: 10.0
  # rate-of-descent feedback after the failure: pull up when sinking faster than the limit
  # ([PAPER] III: it keeps the one-engine recovery "within moderate rates of descent").
  # Calibrated (technique) to the paper's Fig. 9 below TOSS, with the ground roll above:
  # the shortest CTO at 38 kt with the CDP at 117 ft (paper: 38 kt, 130 ft) and 30 kt 2.6 %
  # longer; checked against Fig. 5 (lowest point 34.2 ft at CDP 74 ft, paper 34.4; peak sink
  # 834 ft/min, paper 900) and Fig. 6 (optimal CDP 75 ft at 45 kt, paper 74). A weaker
  # limit (900 ft/min, 0.02) let an early liftoff always pay: the CTO fell to 30 kt; a
  # firmer one (700 ft/min, 0.15) pulled the nose up at 9 deg/s and left a pitch oscillation
  # of 4 deg/s 6 s after the failure (tests/regression/test_paper_fig5.py: < 3 deg/s).
  rod_limit_fpm: 600.0
  rod_gain: 0.09          # [rad per m/s] above the limit
  # inner loop: the attitude error closed with this time constant as a pitch-rate command
  # (at most pitch_rate_limit), PI on the pitch-rate error -> longitudinal cyclic
  pitch_time_constant_s: 1.0
  pitch_rate_kp: 0.3      # [rad B1 per rad/s of pitch-rate error]
  pitch_rate_ki: 0.3      # [rad B1 per rad of pitch-rate error integrated]
  min_deg: -10.0
  max_deg: 12.0

lateral:
  # outer: offset from the centreline -> desired roll (roll toward the centreline)
  offset_kp: 0.02         # [rad per m]
  offset_ki: 0.002        # [rad per m s]
  drift_kd: 0.08          # [rad per m/s] of lateral speed
  roll_limit_deg: 5.0
  ground_offset_kp: 0.1   # [rad per m] on the runway (added to offset_kp)
  ground_drift_kd: 0.6    # [rad per m/s] on the runway (instead of drift_kd)
  # inner: roll attitude and rate -> lateral cyclic
  roll_kp: 0.3
  roll_ki: 0.05
  roll_kd: 0.12
  min_deg: -8.0
  max_deg: 8.0
  collective_coupling: 0.0  # [rad A1 per rad collective] anticipation

directional:
  # outer loop gain zero: constant zero-heading reference ([PAPER] III)
  offset_kp: 0.0          # [rad heading per m of offset]
  heading_kp: 0.6         # [rad pedal per rad heading]
  heading_ki: 0.5
  heading_kd: 0.4         # [rad pedal per rad/s of yaw rate]
  min_deg: -15.0
  max_deg: 30.0
  collective_coupling: 1.0  # [rad pedal per rad collective]: anticipates the torque change

reject:
  # the rejected takeoff (technique, mjroll's choices; [PAPER] leaves it to future work)
  flat_collective_deg: 1.0       # collective on the runway after a reject (near the low stop)
  brake_after_collective_deg: 1.0  # brakes on once the collective is this close to flat
  decel: 0.2                  # [m/s^2] airborne: the speed comes off gently (a roll-on
  #                             landing: below V_MIN the one engine cannot hold the height)
  max_pitch_deg: 5.0          # airborne: no flare above this attitude (the tail wheel is far aft)
  max_sink_rate_fpm: 500.0    # airborne: the sink rate flown high up
  touchdown_sink_rate_fpm: 120.0  # ... and at the runway (2 ft/s)
  flare_time_constant_s: 6.0  # sink rate = wheel height / this, between the two
  climb_gain: 0.3             # [torque fraction per m/s of climb-rate error]
  cushion_height_ft: 8.0      # below this wheel height the collective pulls against the sink
  #                             whatever the torque (the rotor's energy cushions the touchdown).
  # flare 6 s and cushion 8 ft: chosen over the failures of the category_a case at 52.5-59.5 s
  # (rejects from 0-100 ft): every one stops with touchdowns at 2-4 ft/s; without the cushion
  # (4 s, torque-limited to the touchdown) the ones just after liftoff land at 6-8 ft/s,
  # tail first, above the tail tyre's limit.
