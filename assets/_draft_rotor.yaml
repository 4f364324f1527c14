# Draft rotor data for mjroll (to be merged by the lead into assets/apache.yaml).
# Keys carry their unit suffix; `value` is in that (SI) unit. Grades A/B/C/E as in [DOSSIER] s0.
# References: [DOSSIER] = shared/reference/apache_data.md; [PAPER] = shared/reference/
# roll_on_takeoff_paper.md; [CB55] = Cheeseman & Bennett, ARC R&M 3021 (1955);
# [JSBSIM] = JSBSim FGRotor.cpp (via [DOSSIER] s9.3); [PROUTY] = Prouty, Helicopter Performance,
# Stability and Control (fin blockage, as a style of estimate only).
# Field names under each rotor match mjroll.rotor.RotorParams after removing the unit suffix.
# Values that the lead will calibrate against the paper's performance numbers get a
# `calibrated_to:` key then; none is calibrated here.

main_rotor:
  radius_m: {value: 7.315, grade: C, source: "[DOSSIER] s2 (R = 24.0 ft; several data files agree)"}
  chord_m: {value: 0.533, grade: C, source: "[DOSSIER] s2 (21 in, constant)"}
  n_blades: {value: 4, grade: A, source: "[DOSSIER] s2 (TM 1-1520-238-T-4)"}
  hinge_offset_m: {value: 0.255, grade: C, source: "[DOSSIER] s2 and s11 gap 3 (RTD_AH64.xml, 0.035 R)"}
  twist_rad: {value: -0.15708, grade: C, source: "[DOSSIER] s2 (-9 deg, linear; tip minus shaft-axis value)"}
  lift_slope_per_rad: {value: 5.73, grade: E, source: "[DOSSIER] s2", why: "standard 2 pi x 0.91 value (GenHel UH-60); AH-64A airfoil data not found"}
  delta0: {value: 0.009, grade: E, source: "[DOSSIER] s2", why: "typical average profile-drag coefficient; not found for the AH-64A"}
  delta2: {value: 0.3, grade: A, source: "[DOSSIER] s2 / [JSBSIM] calc_torque (delta = 0.009 + 0.3 (6 C_T/(a sigma))^2); grade A for the formula, E for its use on the AH-64A"}
  tip_loss: {value: 0.97, grade: E, source: "[DOSSIER] s9.3 (JSBSim default 1.0)", why: "common tip-loss factor B for uniform-inflow models; paper does not state one"}
  root_cutout_m: {value: 1.15, grade: C, source: "[DOSSIER] s2 (Arma mod, ~0.16 R)"}
  flap_inertia_kg_m2: {value: 1152.0, grade: E, source: "[DOSSIER] s11 gap 3 (850 slug ft^2)", why: "between RTD 832 and uniform-blade 884 slug ft^2 (1128-1199 kg m^2)"}
  flap_mass_moment_kg_m: {value: 253.0, grade: E, source: "[DOSSIER] s11 gap 3 (S_beta ~ 4.94 slug x 11.6 ft = 57 slug ft)", why: "uniform 72 kg blade over R - e"}
  blade_mass_kg: {value: 72.1, grade: C, source: "[DOSSIER] s2 (Arma mod, 159 lb per blade)"}
  flap_spring_n_m_per_rad: {value: 0.0, grade: A, source: "[PAPER] s II assumption 1 (zero for the AH-64A)"}
  flap_damper_n_m_s_per_rad: {value: 0.0, grade: A, source: "[PAPER] s II assumption 1 (zero for the AH-64A)"}
  delta3_rad: {value: 0.0, grade: E, source: "[DOSSIER] s2", why: "articulated main rotor modelled without pitch-flap coupling (none documented)"}
  omega_nominal_rad_per_s: {value: 30.26, grade: C, source: "[DOSSIER] s2 (289 rpm, 100 % Nr)"}
  ground_effect_min_z_over_r: {value: 0.4, grade: E, source: "mjroll.rotor docstring; [DOSSIER] s11 gap 10 suggests >= 0.25", why: "Cheeseman-Bennett K_G -> 0 at z/R = 0.25 (unphysical); clamp keeps K_G >= 0.61. Static hub z/R = 3.87/7.315 = 0.53 is above the clamp"}
  ground_effect_model: {value: "cheeseman_bennett_1955", grade: B, source: "[CB55] abstract via [DOSSIER] s9.2; the paper's Cerbe et al. [11] formula was not found"}
  shaft_tilt_forward_rad: {value: 0.08727, grade: E, source: "[DOSSIER] s2 and s11 gap 4 (5 deg forward; test 3 deg)", why: "not found; unverified recollection, UH-60A is 3 deg"}
  rotation: {value: "counter-clockwise seen from above (shaft z_s up)", grade: E, source: "[DOSSIER] s2"}
  hub_height_static_m: {value: 3.87, grade: C, source: "[DOSSIER] s2 (top of rotor head above ground, static)"}
  hub_above_cg_m: {value: 2.07, grade: C, source: "[DOSSIER] s2 (Arma sfmplus)"}

tail_rotor:
  radius_m: {value: 1.402, grade: C, source: "[DOSSIER] s3"}
  chord_m: {value: 0.253, grade: C, source: "[DOSSIER] s3"}
  n_blades: {value: 4, grade: A, source: "[DOSSIER] s3 (two 2-blade teetering assemblies; modelled as 4 identical blades, hinge offset 0)"}
  hinge_offset_m: {value: 0.0, grade: E, source: "[DOSSIER] s3", why: "teetering assemblies have no offset"}
  twist_rad: {value: -0.13963, grade: C, source: "[DOSSIER] s3 (-8 deg)"}
  lift_slope_per_rad: {value: 5.73, grade: E, source: "[DOSSIER] s2 (same as main rotor)", why: "no tail-rotor airfoil data"}
  delta0: {value: 0.009, grade: E, source: "[DOSSIER] s2 (same as main rotor)", why: "no data"}
  delta2: {value: 0.3, grade: E, source: "[JSBSIM] form as for the main rotor", why: "no data"}
  tip_loss: {value: 0.97, grade: E, source: "as main rotor", why: "no data"}
  root_cutout_m: {value: 0.25, grade: E, source: "engineering estimate (~0.18 R)", why: "not found"}
  flap_inertia_kg_m2: {value: 3.36, grade: E, source: "uniform 5.13 kg blade over R: m R^2/3", why: "[DOSSIER] s3 gives only the blade mass"}
  flap_mass_moment_kg_m: {value: 3.60, grade: E, source: "uniform blade: m R/2", why: "derived from the blade mass"}
  blade_mass_kg: {value: 5.13, grade: C, source: "[DOSSIER] s3 (Arma mod)"}
  flap_spring_n_m_per_rad: {value: 0.0, grade: E, source: "[PAPER] s II (teetering; none)", why: "none documented"}
  flap_damper_n_m_s_per_rad: {value: 0.0, grade: E, source: "[PAPER] s II", why: "none documented"}
  delta3_rad: {value: 0.69813, grade: E, source: "[DOSSIER] s3 and s11 gap 7 (recommend 40 deg; test 26.6 deg from the game's 0.5)", why: "not found; teetering tail rotors commonly use 35-45 deg"}
  omega_nominal_rad_per_s: {value: 146.9, grade: C, source: "[DOSSIER] s3 (gear ratio 14.90 -> 1403 rpm)"}
  ground_effect_min_z_over_r: {value: 0.4, grade: E, source: "unused: the vehicle layer passes hub_height = 1e9 (no tail-rotor ground effect)", why: "tail rotor shaft is horizontal"}
  cant_rad: {value: 0.0, grade: E, source: "[DOSSIER] s3 (AH-64 TR not canted)", why: "recollection"}

tail_rotor_fin_interaction:
  configuration: {value: "pusher", grade: E, source: "[DOSSIER] s3 (TR on the left of the fin; CCW main rotor needs TR thrust to the right, so the wake is blown to the left, away from the fin)", why: "inferred from geometry and rotation sense; verify"}
  fin_area_blocked_m2: {value: 1.4, grade: E, source: "engineering estimate, ~half the 30 ft^2 fin of [DOSSIER] s11 gap 6 lies behind the disc", why: "fin/disc overlap not found"}
  k_block_pusher: {value: 0.25, grade: E, source: "mjroll.rotor.tail_rotor_fin_correction (C_D ~1, fin at ~v_i: k = C_D k_wake^2 / 4); [PROUTY]-style estimate", why: "no AH-64 data"}
  k_block_tractor: {value: 1.0, grade: E, source: "same estimate with the fin in the wake at ~2 v_i", why: "no AH-64 data"}
  k_power: {value: 0.0, grade: E, source: "mjroll.rotor.tail_rotor_fin_correction", why: "rotor absorbs the power of its gross thrust; a placeholder for calibration"}
  k_wake_pusher: {value: 1.0, grade: E, source: "fin in the inflow, velocity ~ v_i", why: "momentum-theory estimate"}
  k_wake_tractor: {value: 2.0, grade: E, source: "fin in the far wake, velocity ~ 2 v_i", why: "momentum-theory estimate"}
