# The AH-64A Apache as a vehicle of mjroll: what vehicle.model: apache chooses.
#
# A vehicle is this folder: the manifest (this file), the force-model data (rotors,
# airframe, engines, drive), the gear data (struts, brakes, runway friction, gear limits),
# each pilot's gains for this aircraft, and its MJCF. Every number carries its source with
# the dossier's grade (A primary ... E estimate); references by key: docs/references.md.
# The Apache's MJCF stays at assets/apache.xml, where the project's layout puts it; another
# vehicle keeps its MJCF in its own folder.
name: apache
label: AH-64A                     # what titles and reports call it (mjroll power-curve)
description: >-
  AH-64A Apache (two T700-GE-701C engines) on two main trailing-arm gears and a locked tail
  wheel, as in [PAPER] and [DOSSIER].
mjcf: ../apache.xml               # fuselage, gear, tyres, named sites, cameras
scene: ../runway_scene.xml        # the runway world (it includes the MJCF)
force_data: forces.yaml           # mjroll.forces: rotors, airframe, engine deck, drive
gear_data: gear.yaml              # mjroll.gear: struts, brakes, runway friction, limits
pilot_gains:
  paper: paper_pilot.yaml         # the paper pilot's gains for this aircraft
wheels:
  # The landing gear, in the order of every per-wheel array (mjroll.vehicles). Each wheel's
  # MJCF elements are named from its name (arm_<name>, wheel_<name>, tire_<name>,
  # strut_<name>, strut_top_/strut_bottom_<name>, tire_load_<name>: mjroll.mjcf_contract);
  # strut: the gear data's section strut_<strut>; tire: the MJCF's tire_stiffness_<tire> and
  # tire_damping_<tire> and the gear data's limits.tire_load_<tire>_lbf. [DOSSIER] s6: two
  # main trailing-arm gears with brakes, a locked tail wheel without.
  - {name: left, role: main, strut: main, tire: main, braked: true}
  - {name: right, role: main, strut: main, tire: main, braked: true}
  - {name: tail, role: tail, strut: tail, tire: tail, braked: false}
limits:
  gross_weight_lb:
    min: 12000
    max: 23000
    source: "[DOSSIER] s5: empty weight ~11,400 lb (C); AH-64D listing 23,000 lb maximum takeoff (C); the paper's 21,000 lb case [PAPER] V. Outside this range the mass properties (scaled from 21,000 lb) and the data's grades do not hold"
  pitch_deg:
    max: 35.0
    source: "estimate: several times the largest attitudes of a normal takeoff (-14/+7 deg in paper_fig5); no AH-64A limit is in the public data seen. A run beyond it ends attitude_limit"
  roll_deg:
    max: 45.0
    source: "estimate: several times the largest roll of a normal takeoff (5 deg in paper_fig5); no AH-64A limit in the public data seen"
  speed_kt:
    max: 150
    source: "estimate: the fastest true airspeed mjroll trim accepts. At 150 KTAS the advance ratio is 0.35 (tip speed 30.26 rad/s x 7.315 m = 221 m/s, forces.yaml); the rotor model (mjroll.rotor: small angles, no reverse-flow treatment) and the power calibration (targets 0-85 KTAS) are not meant beyond it. Not an AH-64A never-exceed speed"
initial_controls:
  collective_deg:
    value: 2.0
    source: "estimate: flat pitch near the lower stop of the 1-19 deg collective range [DOSSIER] s2 (C); the pilot's loops take over from the first step, so this only sets where the collective starts"
  pedal_deg:
    value: 4.0
    source: "estimate: a tail-rotor pitch near its low-torque value; the pilot's heading loop takes over from the first step"
