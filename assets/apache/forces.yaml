# AH-64A force-model data for mjroll: main and tail rotor, airframe, engines.
#
# Every entry is {value, grade, source}; grade-E (estimate) entries say `why`, and entries
# calibrated against the paper's performance numbers say `calibrated_to` (what target, at which
# condition, and the value before calibration). Keys carry their unit suffix (the loader,
# mjroll.forces.load_aircraft_data, converts to SI); keys without a suffix are dimensionless.
# Grades as in the dossier: A primary source, B secondary or arithmetic, C game/hobby data,
# E estimate.
#
# References: [DOSSIER] = shared/reference/apache_data.md; [PAPER] = shared/reference/
# roll_on_takeoff_paper.md; [CB55] = Cheeseman & Bennett, ARC R&M 3021 (1955); [HAY76] = Hayden,
# "The effect of the ground on helicopter hovering power required", AHS 32nd Forum (1976);
# [JSBSIM] = JSBSim FGRotor.cpp (via [DOSSIER] s9.3); [PROUTY] = Prouty, Helicopter Performance,
# Stability and Control (1986); [TM84281] NASA TM-84281 p.33 (via marek-cel/mscsim Fuselage.cpp);
# [VITERNA] Viterna & Corrigan 1982; [HELMBOLD] Helmbold 1942; [McCORMICK] McCormick 1979
# (Wieselsberger); [DATCOM] USAF DATCOM s4.9; [ADS10] ADS-10C-SP; [MENAKER-ROSEN] seed ref [16].
#
# Geometry (hub, surface and gear positions, shaft tilt) is NOT here: it is the MJCF's named
# sites (assets/apache.xml); shaft_tilt_forward_rad below is checked against the site by a test.
# Sign conventions: fuselage coefficients use conventional aircraft signs (Y right, R right wing
# down, M nose up, N nose right); surface incidence is leading edge up (horizontal) / left (fin).

main_rotor:
  radius_m: {value: 7.315, grade: C, source: "[DOSSIER] s2 (R = 24.0 ft; several data files agree)"}
  chord_m: {value: 0.533, grade: C, source: "[DOSSIER] s2 (21 in, constant)"}
  n_blades: {value: 4, grade: A, source: "[DOSSIER] s2 (TM 1-1520-238-T-4)"}
  hinge_offset_m: {value: 0.255, grade: C, source: "[DOSSIER] s2 and s11 gap 3 (RTD_AH64.xml, 0.035 R)"}
  twist_rad: {value: -0.15708, grade: C, source: "[DOSSIER] s2 (-9 deg, linear; tip minus shaft-axis value)"}
  lift_slope_per_rad: {value: 5.73, grade: E, source: "[DOSSIER] s2", why: "standard 2 pi x 0.91 value (GenHel UH-60); AH-64A airfoil data not found"}
  delta0: {value: 0.0094, grade: E, source: "[DOSSIER] s2 (Cd0 ~0.009); bounds 0.008-0.011 (mean section profile drag at zero lift)", why: "typical average profile-drag coefficient; not found for the AH-64A", calibrated_to: "tools/calibrate_power.py, joint least-squares fit (bounds, 1/sigma weights, weak priors on the drafted values) of kappa_0, kappa_mu, f_e, download C_D and delta_0 to, at 21,000 lb SL ISA OGE: [PAPER] s V TOSS 61 KTAS (sigma 1; mjroll 61.1, before 60.9), V_MIN ~56 KTAS (sigma 2; 55.4, before 56.0), 45-kt climb on 100 % 1200 ft/min (sigma 100; 1231, before 1172); [DOSSIER] s11 hover OGE 3000 shp (sigma 150; 3051, before 3258) and 2650 shp at 19,000 lb (2665, before 2839), V_Y ~70 KTAS (sigma 5; 80.8, before 85.1: not reached), hover download 6 % (sigma 1.5; 5.9, before 7.7); value before calibration 0.009"}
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
  ground_effect_min_z_over_r: {value: 0.4, grade: E, source: "mjroll.rotor docstring; [DOSSIER] s11 gap 10 suggests >= 0.25", why: "keeps both models away from Cheeseman-Bennett K_G -> 0 at z/R = 0.25 (unphysical); at the clamp K_G >= 0.61 (Cheeseman-Bennett) or 0.52 (Hayden). Static hub z/R = 3.87/7.315 = 0.53 is above the clamp, so for the AH-64A it only guards bad inputs"}
  induced_power_factor: {value: 1.074, grade: E, source: "Johnson, Helicopter Theory (kappa ~1.15 for real rotors); [DOSSIER] s8 uses 1.15; bounds 1.05-1.30", why: "uniform Glauert inflow under-predicts the induced power of a real rotor (this rotor also has tip loss B = 0.97, which adds ~3 %)", calibrated_to: "tools/calibrate_power.py, joint least-squares fit (bounds, 1/sigma weights, weak priors on the drafted values) of kappa_0, kappa_mu, f_e, download C_D and delta_0 to, at 21,000 lb SL ISA OGE: [PAPER] s V TOSS 61 KTAS (sigma 1; mjroll 61.1, before 60.9), V_MIN ~56 KTAS (sigma 2; 55.4, before 56.0), 45-kt climb on 100 % 1200 ft/min (sigma 100; 1231, before 1172); [DOSSIER] s11 hover OGE 3000 shp (sigma 150; 3051, before 3258) and 2650 shp at 19,000 lb (2665, before 2839), V_Y ~70 KTAS (sigma 5; 80.8, before 85.1: not reached), hover download 6 % (sigma 1.5; 5.9, before 7.7); value before calibration 1.13 (itself fitted alone to the three [PAPER] targets; kappa = 1 gave TOSS 51.6, V_MIN 47.7, climb 1421)"}
  induced_power_factor_mu: {value: 0.168, grade: E, source: "kappa = kappa_0 + kappa_mu mu (the linear term of the NDARC energy-method polynomial in mu, Johnson; recalled); bounds 0-1", why: "uniform inflow under-predicts the induced power of an edgewise rotor more than in hover", calibrated_to: "tools/calibrate_power.py, joint least-squares fit (bounds, 1/sigma weights, weak priors on the drafted values) of kappa_0, kappa_mu, f_e, download C_D and delta_0 to, at 21,000 lb SL ISA OGE: [PAPER] s V TOSS 61 KTAS (sigma 1; mjroll 61.1, before 60.9), V_MIN ~56 KTAS (sigma 2; 55.4, before 56.0), 45-kt climb on 100 % 1200 ft/min (sigma 100; 1231, before 1172); [DOSSIER] s11 hover OGE 3000 shp (sigma 150; 3051, before 3258) and 2650 shp at 19,000 lb (2665, before 2839), V_Y ~70 KTAS (sigma 5; 80.8, before 85.1: not reached), hover download 6 % (sigma 1.5; 5.9, before 7.7); value before calibration 0 (kappa constant)"}
  ground_effect_model: {value: "cheeseman_bennett_1955", grade: B, source: "[CB55] (the constant-power statement T_IGE/T_OGE = 1/K_G, K_G = 1 - (R/4z)^2/(1 + (V/v_i)^2)); allowed: cheeseman_bennett_1955, hayden_1976 ([HAY76] flight-test fit, hover, faded with speed as [CB55]), none; the paper's Cerbe et al. [11] formula was not found", why: "default because its forward-speed term is part of the published, flight-tested model (a roll-on takeoff lifts off at 45 KTAS), while Hayden's forward-speed form is mjroll's estimate; in hover the two agree within 5 % (P_i ratio 0.69 vs 0.65 at the static hub z/R 0.53)"}
  shaft_tilt_forward_rad: {value: 0.08727, grade: E, source: "[DOSSIER] s2 and s11 gap 4 (5 deg forward; test 3 deg)", why: "not found; unverified recollection, UH-60A is 3 deg"}
  rotation: {value: "counter-clockwise seen from above (shaft z_s up)", grade: E, source: "[DOSSIER] s2", why: "US single-rotor convention; the AH-64A tail rotor thrust to starboard agrees"}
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
  induced_power_factor: {value: 1.0, grade: E, source: "none: the former default of mjroll.rotor.RotorParams (ideal Glauert inflow), written here when the code stopped supplying defaults", why: "no tail-rotor figure found, and the power calibration (tools/calibrate_power.py) fitted the main rotor only; real rotors need ~1.15 (Johnson), so the tail-rotor induced power is probably under-predicted by ~10 %. Kept at 1 so that results do not move"}
  induced_power_factor_mu: {value: 0.0, grade: E, source: "none: the former default of mjroll.rotor.RotorParams (kappa constant with the advance ratio)", why: "no data; kept at 0 so that results do not move"}
  ground_effect_model: {value: "cheeseman_bennett_1955", grade: E, source: "none: the former default of mjroll.rotor.RotorParams", why: "unused: the vehicle layer passes hub_height = 1e9, so the tail rotor has no ground effect whatever the model (its shaft is horizontal)"}
  cant_rad: {value: 0.0, grade: E, source: "[DOSSIER] s3 (AH-64 TR not canted)", why: "recollection"}

tail_rotor_fin_interaction:
  configuration: {value: "pusher", grade: E, source: "[DOSSIER] s3 (TR on the left of the fin; CCW main rotor needs TR thrust to the right, so the wake is blown to the left, away from the fin)", why: "inferred from geometry and rotation sense; verify"}
  fin_area_blocked_m2: {value: 1.4, grade: E, source: "engineering estimate, ~half the 30 ft^2 fin of [DOSSIER] s11 gap 6 lies behind the disc", why: "fin/disc overlap not found"}
  k_block_pusher: {value: 0.25, grade: E, source: "mjroll.rotor.tail_rotor_fin_correction (C_D ~1, fin at ~v_i: k = C_D k_wake^2 / 4); [PROUTY]-style estimate", why: "no AH-64 data"}
  k_block_tractor: {value: 1.0, grade: E, source: "same estimate with the fin in the wake at ~2 v_i", why: "no AH-64 data"}
  k_power: {value: 0.0, grade: E, source: "mjroll.rotor.tail_rotor_fin_correction", why: "rotor absorbs the power of its gross thrust; a placeholder for calibration"}
  k_wake_pusher: {value: 1.0, grade: E, source: "fin in the inflow, velocity ~ v_i", why: "momentum-theory estimate"}
  k_wake_tractor: {value: 2.0, grade: E, source: "fin in the far wake, velocity ~ 2 v_i", why: "momentum-theory estimate"}

fuselage:
  flat_plate_area_ft2: {value: 39.5, grade: E, source: "[DOSSIER] s4, s11 gap 5; bounds 25-40 ft^2", why: "30-35 ft^2 clean with 4 pylons (UH-60 23.6 ft^2 +30-40 % for fixed gear, gun, turret, pylons), +3-6 ft^2 with stores (a 21,000-lb aircraft is loaded)", calibrated_to: "tools/calibrate_power.py, joint least-squares fit (bounds, 1/sigma weights, weak priors on the drafted values) of kappa_0, kappa_mu, f_e, download C_D and delta_0 to, at 21,000 lb SL ISA OGE: [PAPER] s V TOSS 61 KTAS (sigma 1; mjroll 61.1, before 60.9), V_MIN ~56 KTAS (sigma 2; 55.4, before 56.0), 45-kt climb on 100 % 1200 ft/min (sigma 100; 1231, before 1172); [DOSSIER] s11 hover OGE 3000 shp (sigma 150; 3051, before 3258) and 2650 shp at 19,000 lb (2665, before 2839), V_Y ~70 KTAS (sigma 5; 80.8, before 85.1: not reached), hover download 6 % (sigma 1.5; 5.9, before 7.7); value before calibration 32.0"}
  side_drag_area_m2: {value: 16.0, grade: E, source: "estimate", why: "side projected area ~20 m^2 (15 m x ~1.4 m mean height, fin excluded) x C_D ~0.8"}
  vertical_drag_area_m2: {value: 12.0, grade: E, source: "estimate", why: "plan area of the narrow fuselage ~14 m^2 (wings excluded) x C_D ~0.85; free-stream vertical flow only, the rotor wake is the download"}
  lift_q0_m2: {value: 0.0, grade: E, source: "estimate", why: "no AH-64 data; ADS-10 form (L/q)_0"}
  lift_q_alpha_m2_per_rad: {value: 2.5, grade: E, source: "estimate", why: "order of UH-60-class fuselage lift slopes (~0.45 ft^2/deg)"}
  side_q_beta_m2_per_rad: {value: -8.0, grade: E, source: "estimate", why: "force opposing sideslip, about half the side drag area per radian"}
  roll_q_beta_m3_per_rad: {value: -2.0, grade: E, source: "estimate", why: "small fuselage dihedral effect"}
  pitch_q0_m3: {value: 0.0, grade: E, source: "estimate", why: "no data"}
  pitch_q_alpha_m3_per_rad: {value: 30.0, grade: E, source: "estimate", why: "Munk moment 2(k2-k1)Vol with Vol ~22 m^3, reduced ~25 % for viscous effects"}
  yaw_q_beta_m3_per_rad: {value: -40.0, grade: E, source: "estimate", why: "Munk yaw moment, larger side area than plan area; fin adds the stability"}

download:
  area_m2: {value: 18.5, grade: E, source: "[DOSSIER] s4, s11 gap 5", why: "fuselage under the disc ~12 m^2 + stub wings and stores ~6.5 m^2"}
  drag_coefficient: {value: 1.093, grade: E, source: "[DOSSIER] s11 gap 5; bounds: hover OGE download 4-8 % of thrust (C_D 0.67-1.35 with this area)", why: "bluff bodies in vertical flow; the model's hover OGE download (wake velocity k kappa v_h on C_D A) is 5.9 % of thrust (dossier 5-7 %)", calibrated_to: "tools/calibrate_power.py, joint least-squares fit (bounds, 1/sigma weights, weak priors on the drafted values) of kappa_0, kappa_mu, f_e, download C_D and delta_0 to, at 21,000 lb SL ISA OGE: [PAPER] s V TOSS 61 KTAS (sigma 1; mjroll 61.1, before 60.9), V_MIN ~56 KTAS (sigma 2; 55.4, before 56.0), 45-kt climb on 100 % 1200 ft/min (sigma 100; 1231, before 1172); [DOSSIER] s11 hover OGE 3000 shp (sigma 150; 3051, before 3258) and 2650 shp at 19,000 lb (2665, before 2839), V_Y ~70 KTAS (sigma 5; 80.8, before 85.1: not reached), hover download 6 % (sigma 1.5; 5.9, before 7.7); value before calibration 1.3 (7.7 % download)"}
  depth_m: {value: 2.0, grade: E, source: "[DOSSIER] s2 (hub 2.07 m above CG)", why: "centroid of fuselage and wings near CG height"}
  half_length_m: {value: 4.0, grade: E, source: "estimate", why: "fore-aft half-length of the area under the disc; with depth 2 m the download starts to fade at chi ~59 deg and is zero at ~80 deg"}

surfaces:
  # The lifting surfaces, any number (none: a helicopter without any), each at the MJCF site it
  # names (on the fuselage body; the site is required only by the surface that names it).
  # in_main_rotor_wake: the skewed-cylinder wake adds to its relative wind; schedule (optional):
  # an airspeed schedule of its incidence. mjroll.surfaces.LiftingSurface; mjroll.forces.
  wing:
    site: {value: wing_ac, grade: B, source: "assets/apache.xml (stub-wing aerodynamic centre)"}
    in_main_rotor_wake: {value: false, grade: B, source: "mjroll.forces: the wake load on the stub wings is in the download (download.area_m2 includes them)"}
    area_m2: {value: 6.0, grade: E, source: "[DOSSIER] s4", why: "geometric estimate 2 x (2.1 m x 1.4-1.6 m); game gives 6.8 m^2 (C)"}
    span_m: {value: 5.23, grade: C, source: "[DOSSIER] s4 public dimension data"}
    section_lift_slope_per_rad: {value: 5.655, grade: E, source: "[DOSSIER] s2", why: "0.9 x 2 pi thin-aerofoil value"}
    span_efficiency: {value: 0.85, grade: E, source: "estimate", why: "stub wing with pylons and fuselage junction"}
    zero_lift_angle_deg: {value: 0.0, grade: E, source: "estimate", why: "section unknown; taken symmetric"}
    stall_angle_positive_deg: {value: 15.0, grade: E, source: "[DOSSIER] s9.6 (mscsim UH-60 stabilizer peak at 15 deg)", why: "moderate-AR surface"}
    stall_angle_negative_deg: {value: -15.0, grade: E, source: "as above", why: "symmetric section"}
    stall_rounding_deg: {value: 3.0, grade: E, source: "estimate", why: "round-off below the peak"}
    post_stall_blend_deg: {value: 10.0, grade: E, source: "[PROUTY] form", why: "blend width to the flat plate"}
    cd0: {value: 0.015, grade: E, source: "estimate", why: "thick stub wing; pylon and store drag are in f_e"}
    cd90: {value: 1.2, grade: E, source: "[DOSSIER] s9.6; [VITERNA] 1.11 + 0.018 AR = 1.19", why: "flat-plate normal force"}
    incidence_deg: {value: 5.0, grade: E, source: "[DOSSIER] s4, s11 gap 6", why: "not found; dossier recommends +5 deg (game shows ~5 deg, meaning unclear)"}
    vertical: {value: false, grade: B, source: "[DOSSIER] s4 (stub wings: a horizontal surface, section plane x-z; dihedral not modelled)"}
    ground_effect: {value: true, grade: B, source: "[PAPER] s II (DATCOM ground influence on wing and stabilator)"}

  stabilator:
    site: {value: stabilator_ac, grade: B, source: "assets/apache.xml"}
    in_main_rotor_wake: {value: true, grade: B, source: "[PAPER] s II (main-rotor wake at the tail, after [MENAKER-ROSEN])"}
    area_m2: {value: 3.45, grade: C, source: "[DOSSIER] s4 (game 3.22 m x 1.07 m)"}
    span_m: {value: 3.40, grade: E, source: "[DOSSIER] s4 (Jane's-type span recalled)", why: "recalled 11 ft 2 in, not seen in a source; game 3.22 m"}
    section_lift_slope_per_rad: {value: 5.655, grade: E, source: "0.9 x 2 pi", why: "thin-aerofoil 2 pi reduced 10 % for thickness and viscosity"}
    span_efficiency: {value: 0.9, grade: E, source: "estimate", why: "typical planar tail surface"}
    zero_lift_angle_deg: {value: 0.0, grade: E, source: "estimate", why: "symmetric section"}
    stall_angle_positive_deg: {value: 15.0, grade: C, source: "[DOSSIER] s9.6 mscsim UH-60 stabilizer C_L peak at 15 deg"}
    stall_angle_negative_deg: {value: -15.0, grade: C, source: "as above (symmetric)"}
    stall_rounding_deg: {value: 3.0, grade: E, source: "estimate", why: "smooth peak, width chosen so the peak stays at the stated stall angle"}
    post_stall_blend_deg: {value: 10.0, grade: E, source: "[PROUTY] form", why: "blend width to the flat plate, no data"}
    cd0: {value: 0.012, grade: E, source: "estimate", why: "thin symmetric section at low Reynolds number"}
    cd90: {value: 1.2, grade: C, source: "[DOSSIER] s9.6 mscsim UH-60 stabilizer C_D 1.2 at 90 deg"}
    incidence_deg: {value: 0.0, grade: E, source: "estimate", why: "schedule below gives the incidence"}
    vertical: {value: false, grade: B, source: "[DOSSIER] s4 (all-moving stabilator: a horizontal surface, section plane x-z)"}
    ground_effect: {value: true, grade: B, source: "[PAPER] s II"}
    schedule:
      speed_1_kt: {value: 30.0, grade: E, source: "[DOSSIER] s4, s11 gap 6 (flashcards, likely AH-64D)", why: "mode logic described for the AH-64D; the A schedule is not public"}
      incidence_1_deg: {value: 35.0, grade: A, source: "[DOSSIER] s4 TM 1-1520-238-23-7-2 rig 34-36 deg", why: "trailing edge down, full travel"}
      speed_2_kt: {value: 80.0, grade: E, source: "[DOSSIER] s11 gap 6", why: "dossier recommendation, no source"}
      incidence_2_deg: {value: 0.0, grade: E, source: "[DOSSIER] s11 gap 6", why: "streamlined in cruise"}
      speed_3_kt: {value: 120.0, grade: E, source: "[DOSSIER] s11 gap 6", why: "dossier recommendation, no source"}
      incidence_3_deg: {value: -2.0, grade: E, source: "[DOSSIER] s11 gap 6", why: "constant above speed_3"}

  fin:
    site: {value: fin_ac, grade: B, source: "assets/apache.xml"}
    in_main_rotor_wake: {value: true, grade: B, source: "[PAPER] s II (main-rotor wake at the tail, after [MENAKER-ROSEN])"}
    area_ft2: {value: 30.0, grade: E, source: "[DOSSIER] s4, s11 gap 6", why: "25-35 ft^2; game 6.1 m^2 likely overstated"}
    span_m: {value: 2.3, grade: E, source: "estimate", why: "fin height from the boom to the TR hub region; AR ~1.9"}
    section_lift_slope_per_rad: {value: 5.655, grade: E, source: "0.9 x 2 pi", why: "thin-aerofoil 2 pi reduced 10 %"}
    span_efficiency: {value: 0.9, grade: E, source: "estimate", why: "typical; end plate by the boom ignored"}
    zero_lift_angle_deg: {value: 5.0, grade: E, source: "[DOSSIER] s11 gap 6", why: "camber for a force to the right (-y) at zero sideslip: C_L = -0.2, ~1.3 kN at 120 kt SL, ~25 % of the antitorque (MR CCW from above, E)"}
    stall_angle_positive_deg: {value: 25.0, grade: E, source: "estimate", why: "low-aspect-ratio fins stall late"}
    stall_angle_negative_deg: {value: -25.0, grade: E, source: "estimate", why: "symmetric about the chord"}
    stall_rounding_deg: {value: 3.0, grade: E, source: "estimate", why: "smooth peak at the stated stall angle"}
    post_stall_blend_deg: {value: 10.0, grade: E, source: "[PROUTY] form", why: "blend width to the flat plate, no data"}
    cd0: {value: 0.012, grade: E, source: "estimate", why: "thin section"}
    cd90: {value: 1.2, grade: E, source: "[VITERNA] 1.11 + 0.018 AR = 1.14; 1.2 kept for all surfaces", why: "flat-plate value as for the other surfaces"}
    incidence_deg: {value: 0.0, grade: E, source: "estimate", why: "the camber carries the offset"}
    vertical: {value: true, grade: B, source: "[DOSSIER] s4 (vertical fin: section plane x-y, lift along y)"}
    ground_effect: {value: false, grade: B, source: "vertical surface"}

wake:
  far_wake_ratio: {value: 2.0, grade: B, source: "momentum theory; [PAPER] s II, [MENAKER-ROSEN] growth from v_i to 2 v_i"}
  growth_length_ratio: {value: 1.0, grade: B, source: "axial velocity of a semi-infinite vortex cylinder v_i (1 + s / sqrt(s^2 + R^2))", why: "Menaker-Rosen calibration not available"}
  edge_width_ratio: {value: 0.1, grade: E, source: "estimate", why: "smooth wake edge, width 0.1 R (0.73 m), avoids force jumps at the tail"}
  max_skew_angle_deg: {value: 88.0, grade: E, source: "numerical clamp", why: "keeps s = -z / cos(chi) finite"}

ground_effect_surfaces:
  # which surfaces feel the ground: each surface's ground_effect ([PAPER] s II: wing, stabilator)
  model: {value: "wieselsberger_helmbold", grade: B, source: "[McCORMICK] phi = (16h/b)^2 / (1 + (16h/b)^2); [HELMBOLD] slope with AR/phi; [DATCOM] s4.9 same effect by charts"}

engine:
  # Each rating is per engine; count engines share the load (mjroll.engine: all engines
  # min(count x aeo_engine_limit, transmission); one inoperative min(failed + (count - 1) x oei
  # rating, transmission)).
  count: {value: 2, grade: A, source: "[DOSSIER] s7 (2 x GE T700-GE-701 or -701C; seed l.162)"}
  power_100pct_shp: {value: 2828.0, grade: A, source: "[PAPER] l.197, [DOSSIER] s7 (transmission dual-engine limit = 100 % torque at 100 % Nr)"}
  transmission_limit_pct: {value: 100.0, grade: A, source: "[PAPER] l.197 (takeoff torque P_TO = 100 %)"}
  aeo_engine_limit_pct: {value: 57.0, grade: E, source: "[DOSSIER] s11 gap 9", why: "per-engine intermediate (30-min) rating; 2 x 57 % > 100 %, so the transmission limits AEO at SL ISA"}
  oei_contingency_pct: {value: 61.0, grade: A, source: "[PAPER] l.197 (P_OEI = 61 % = 1725 shp at SL ISA)"}
  oei_contingency_duration_s: {value: 150.0, grade: A, source: "[PAPER] l.163 (2.5 min)"}
  oei_30min_pct: {value: 57.0, grade: E, source: "[DOSSIER] s11 gap 9", why: "~1600 shp, 30-min/2.5-min ratio ~0.92 typical of T700-class ratings"}
  ground_roll_pct: {value: 50.0, grade: A, source: "[PAPER] l.197 (P_GR = 50 %)", why: "a commanded level, not a rating"}
  failure_time_constant_s: {value: 0.5, grade: E, source: "[DOSSIER] s7, s11 gap 9", why: "typical turboshaft run-down"}
  oei_rise_time_constant_s: {value: 0.7, grade: E, source: "[DOSSIER] s11 gap 9", why: "typical surviving-engine response"}
  accessory_power_shp: {value: 35.0, grade: E, source: "[DOSSIER] s8", why: "dossier hover-power arithmetic uses +35 hp accessories; no AH-64 figure seen"}
  transmission_efficiency: {value: 0.97, grade: E, source: "estimate", why: "main, intermediate and TR gearboxes"}
  lapse_temperature_exponent: {value: 0.5, grade: E, source: "estimate", why: "P_avail = P_SL delta theta^-m; m = 0.5 is the corrected-flow form; TM 1-1520-238-10 ch.7 charts not digitised"}
  over_torque_tolerance_pct: {value: 0.1, grade: E, source: "numerical", why: "margin by which a commanded torque may exceed the available torque before it counts as over-torque (rounding, not a physical allowance)"}

drive:
  # The rotating inertia is computed from the blade data above (mjroll.forces.drive_inertias):
  # 4 main blades about the shaft, I_b + 2 e S_beta + M_b e^2 = 1286 kg m^2 each (5143), plus
  # 4 tail blades (3.36 kg m^2 each) referred by (146.9/30.26)^2 = 23.6 (317), plus the two
  # entries below: 5490 kg m^2 in all.
  main_hub_inertia_kg_m2: {value: 30.0, grade: E, source: "estimate", why: "hub inboard of the hinges, ~250 kg at a 0.35-m radius of gyration; the AH-64A hub mass is not in the public data seen. Small beside the blades (0.6 %)"}
  drive_inertia_kg_m2: {value: 0.0, grade: E, source: "estimate", why: "shafts, gears and the engines' power turbines referred to the main-rotor shaft: no public figure found, so none is added (the blades dominate; [DOSSIER] s2 quotes RTD's 3556 kg m^2 for the whole rotor, below the blades alone)"}
  governor_time_constant_s: {value: 1.0, grade: E, source: "[DOSSIER] s7 (Np governor, ISO-PI)", why: "the governor restores 100 % Nr with this time constant when the engines have power in hand; T700 values not found"}
  min_rotor_speed_pct: {value: 90.0, grade: E, source: "estimate, 2 % below the LOW RPM warning of 92 % Nr (TM 1-1520-238-10 5.5.2, dossier grade A)", why: "a run whose rotor speed droops below this ends with the outcome low_rotor_speed, and says whether the aircraft (Nr below it already at recognition, the controls held) or the technique limits; the AH-64A's power-on transient Nr limit is not in the public data seen. The paper pilot lowers the collective briskly below the 92 % warning (its rotor_speed_warning)"}
