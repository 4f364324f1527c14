<mujoco model="apache">
  <!--
  AH-64A Apache for roll-on takeoff simulation (mjroll).

  References (grades A/B/C/E as in the dossier: A primary, B secondary or arithmetic on A,
  C hobby/game data, E estimate):
    [PAPER]   shared/reference/roll_on_takeoff_paper.md (the source paper)
    [DOSSIER] shared/reference/apache_data.md (section numbers given as s5, s6, s11 ...)
    [NOTES]   shared/reference/mujoco_notes.md (measured MuJoCo costs and traps)
    [GEAR]    assets/apache_gear.yaml (strut, brake and runway-friction data with sources)

  Frames: the fuselage body frame has x forward, y left, z up, origin at the centre of
  gravity of the whole aircraft at 21,000 lb (fuselage station FS 202 [DOSSIER s11 gap 2, E]).
  The world frame has x down the runway, y left, z up, runway surface at z = 0.
  All coordinates in metres (1 in = 0.0254 m). The model is defined in its parked pose at
  21,000 lb: every gear joint is at its static deflection when qpos = 0 (apart from the
  fuselage free joint), so the keyframe `parked` differs from qpos0 only by the tyre
  deflections the contact solver settles to.

  Physics lives in: the fuselage inertial, the gear arms, wheels, strut tendons and the tyre
  spheres (class `collision`). Everything of class `visual` is drawn only (contype 0,
  conaffinity 0, no mass: inertiafromgeom is false).

  The shock-strut law (gas spring, orifice, seal friction), the brakes and the runway
  friction are NOT in this file: mjroll/vehicle.py sets them each step from [GEAR] (the
  struts as the arm hinges' stiffness, damping polynomial and friction loss; the brakes as a
  force at the main tyres' contact points; see its docstring). The strut tendons here carry
  only the strut geometry and the stroke limits.

  Forces from the rotors, airframe and engine are computed in Python (mjroll/rotor.py,
  mjroll/aero.py) and applied at the named sites through mjroll/vehicle.py.
  -->
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>

  <default>
    <default class="apache">
      <default class="visual">
        <geom contype="0" conaffinity="0" group="1" density="0" rgba="0.29 0.33 0.24 1"/>
        <default class="visual_dark">
          <geom rgba="0.12 0.13 0.11 1"/>
        </default>
        <default class="visual_glass">
          <geom rgba="0.35 0.45 0.55 0.55"/>
        </default>
        <default class="visual_blade">
          <geom rgba="0.10 0.10 0.10 1"/>
        </default>
        <default class="visual_disc">
          <geom rgba="0.5 0.5 0.5 0.12"/>
        </default>
        <default class="visual_metal">
          <geom rgba="0.62 0.64 0.67 1"/>
        </default>
      </default>
      <default class="collision">
        <!-- Airframe parts that can strike the runway: only for detecting a crash. -->
        <geom contype="1" conaffinity="0" group="3" density="0" condim="3" friction="0.5 0.005 0.0001"
              rgba="0.8 0.2 0.2 0.3"/>
        <default class="wheel">
          <!--
          Tyres: a sphere of the tyre radius on a wheel that can only spin about its axle, so
          the single contact point acts like a tyre footprint. Elliptic friction cone
          [NOTES: pyramidal cones let the light tail tyre creep]. Sliding friction: the
          runway friction, dry 0.75 [GEAR runway.friction_dry; DOSSIER s6, C/B], which
          mjroll/vehicle.py writes into the first friction entry (Vehicle(runway_friction=...));
          the small torsional/rolling entries only keep the solver regular: rolling resistance
          (mu_roll 0.02 [GEAR]) is applied in Python as a torque on the wheel axle
          proportional to the tyre normal load.
          Impedance d = 0.05 (solimp), constant: with a low impedance MuJoCo's soft contact
          acts as a penalty spring-damper of the stated tyre stiffness and damping in a fast
          impact as well as at rest. (At d = 0.95 the penetration followed MuJoCo's
          reference dynamics, a 2.3-Hz oscillator independent of the wheel mass: a 10-ft/s
          drop sank the main tyres by 86-95 % and the tail tyre by 115-123 % of their radius
          for every orifice coefficient tried; with d = 0.05, 47-52 % and 57-58 %; measured.) The tangential friction is unchanged by this: MuJoCo regularises it as a
          damper of the tyre damping (1800 / 1000 N s/m) below the friction cone, which the
          takeoff's lateral behaviour rests on; it is far too soft to transmit a brake torque,
          so the brakes act at the contact by their own law (mjroll/vehicle.py).
          solref (direct form, -stiffness -damping) per tyre below: derived from the stated
          tyre vertical stiffness and damping, the impedance and the contact-space inverse
          inertia by tools/tire_solref.py; tests/model/test_gear.py checks that the settled
          load/deflection ratio equals the stated stiffness.
          -->
          <geom type="sphere" condim="3" friction="0.75 0.005 0.0001" solimp="0.05 0.05 0.001 0.5 2"
                priority="1" group="3" rgba="0.1 0.1 0.1 0.4"/>
        </default>
      </default>
      <default class="arm_hinge">
        <joint type="hinge" axis="0 1 0" damping="5" armature="0.5"/>
      </default>
      <!-- Wheel bearings: no damping here; bearing and tyre losses are all in the rolling
           friction coefficient applied by mjroll/vehicle.py. -->
      <default class="wheel_spin">
        <joint type="hinge" axis="0 1 0" damping="0" armature="0.05"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="fuselage" childclass="apache" pos="0 0 1.6">
      <freejoint name="root"/>
      <!--
      Whole-aircraft mass 21,000 lb = 9525.44 kg [PAPER s V, A] minus the unsprung gear parts
      modelled below (2 x (40 + 30) + 20 + 10 = 170 kg, E): 9355.44 kg.
      Inertias [DOSSIER s5 recommended AH-64A at 21,000 lb, E]: Ixx 6,500, Iyy 30,000,
      Izz 27,000, Ixz 2,000 slug ft^2 (x 1.35582 kg m^2). In this z-up body frame the
      product entry of the inertia matrix equals +Ixz of the usual z-down convention.
      -->
      <inertial pos="0 0 0" mass="9355.44" fullinertia="8812.8 40674.5 36607.1 0 2711.6 0"/>

      <!-- Named points: the single source of geometry for the Python force models. -->
      <site name="cg" pos="0 0 0" size="0.05" group="4"/>
      <!--
      Main rotor hub: above the CG by 2.07 m [DOSSIER s2 "hub above CG" C, Arma sfmplus] and at
      the CG station (hub FS ~200-205 [DOSSIER s2, E]). Shaft tilted 5 deg forward
      [DOSSIER s11 gap 4, E]: the site z axis is the shaft (positive thrust direction) and
      its x axis points forward in the hub plane, which is the rotor's shaft frame.
      -->
      <site name="main_rotor_hub" pos="0 0 2.07" euler="0 0.0872665 0" size="0.1" group="4"/>
      <!--
      Tail rotor hub: 9.0 m aft of the main rotor shaft [DOSSIER s3, B from C], 3.26 m above
      the ground static -> 1.66 m above the CG [DOSSIER s3, B], 0.6 m left of the centreline
      [DOSSIER s3 lateral 0.3-0.9 m, C/E]. Site frame = tail-rotor shaft frame: z along the
      positive thrust, to the right (-y body), which balances the torque of a main rotor
      turning counter-clockwise seen from above; x forward; y = z cross x = up.
      -->
      <site name="tail_rotor_hub" pos="-9.0 0.6 1.66" euler="1.5707963 0 0" size="0.08" group="4"/>
      <!-- Stub wings: near the CG, below the disc [DOSSIER s4, E]. -->
      <site name="wing_ac" pos="0.3 0 0.15" size="0.05" group="4"/>
      <!-- Stabilator: at the tail below the tail rotor [DOSSIER s4/s11 gap 6, E]. -->
      <site name="stabilator_ac" pos="-8.4 0 0.05" size="0.05" group="4"/>
      <!-- Vertical fin aerodynamic centre [DOSSIER s4/s11 gap 6, E]. -->
      <site name="fin_ac" pos="-8.8 0 1.2" size="0.05" group="4"/>
      <!-- Fuselage aerodynamic reference point (ADS-10 coefficients refer to it): the CG. -->
      <site name="fuselage_ref" pos="0 0 0" size="0.05" group="4"/>

      <!-- Strut tops on the fuselage (the strut tendons run from here to the arms). -->
      <site name="strut_top_left" pos="2.12902 1.015 -0.5515" size="0.03" group="4"/>
      <site name="strut_top_right" pos="2.12902 -1.015 -0.5515" size="0.03" group="4"/>
      <site name="strut_top_tail" pos="-8.53592 0 -0.8699" size="0.03" group="4"/>

      <!-- Crash detection only: belly and tail boom. -->
      <geom name="belly" class="collision" type="capsule" fromto="4.3 0 -0.75 -2.8 0 -0.75" size="0.25"/>
      <geom name="boom" class="collision" type="capsule" fromto="-2.8 0 -0.45 -9.6 0 0.0" size="0.2"/>

      <!-- Visual shape (reads as an Apache; no physics). Nose at FS 0 = 5.13 m ahead of the CG. -->
      <geom name="vis_fuselage" class="visual" type="ellipsoid" pos="0.9 0 -0.25" size="4.3 0.85 0.8"/>
      <geom name="vis_nose_sensor" class="visual_dark" type="sphere" pos="5.0 0 -0.55" size="0.35"/>
      <geom name="vis_canopy_front" class="visual_glass" type="ellipsoid" pos="3.1 0 0.45" size="1.0 0.5 0.45"/>
      <geom name="vis_canopy_rear" class="visual_glass" type="ellipsoid" pos="1.8 0 0.75" size="0.9 0.5 0.45"/>
      <geom name="vis_mast_fairing" class="visual" type="box" pos="-0.2 0 0.95" size="1.6 0.55 0.4"/>
      <geom name="vis_mast" class="visual_dark" type="cylinder" pos="0 0 1.6" size="0.14 0.45" euler="0 0.0872665 0"/>
      <geom name="vis_engine_left" class="visual" type="capsule" fromto="0.6 0.95 0.75 -2.0 0.95 0.75" size="0.35"/>
      <geom name="vis_engine_right" class="visual" type="capsule" fromto="0.6 -0.95 0.75 -2.0 -0.95 0.75" size="0.35"/>
      <geom name="vis_tail_boom" class="visual" type="capsule" fromto="-2.6 0 -0.05 -9.4 0 0.35" size="0.38"/>
      <!-- Stub wings: span 5.23 m tip to tip [DOSSIER s4, C]. -->
      <geom name="vis_wing" class="visual" type="box" pos="0.3 0 0.15" size="0.7 2.615 0.06"/>
      <geom name="vis_pylon_l1" class="visual_dark" type="box" pos="0.3 1.5 -0.25" size="0.9 0.1 0.35"/>
      <geom name="vis_pylon_l2" class="visual_dark" type="box" pos="0.3 2.35 -0.25" size="0.9 0.1 0.35"/>
      <geom name="vis_pylon_r1" class="visual_dark" type="box" pos="0.3 -1.5 -0.25" size="0.9 0.1 0.35"/>
      <geom name="vis_pylon_r2" class="visual_dark" type="box" pos="0.3 -2.35 -0.25" size="0.9 0.1 0.35"/>
      <!-- Stabilator 3.40 m x 1.07 m [DOSSIER s4, C/E] and fin. -->
      <geom name="vis_stabilator" class="visual" type="box" pos="-8.4 0 0.05" size="0.535 1.7 0.04"/>
      <geom name="vis_fin" class="visual" type="box" pos="-8.9 0 1.2" size="0.55 0.06 1.05" euler="0 -0.3 0"/>
      <geom name="vis_gun" class="visual_dark" type="cylinder" fromto="3.4 0 -1.0 4.8 0 -1.0" size="0.05"/>

      <!-- Rotors: drawn only. Jointless bodies, so the renderer can turn them by rewriting
           body_quat between frames without adding degrees of freedom to the dynamics. -->
      <body name="main_rotor" pos="0 0 2.07" euler="0 0.0872665 0">
        <geom name="vis_main_hub" class="visual_dark" type="cylinder" size="0.35 0.12"/>
        <geom name="vis_main_disc" class="visual_disc" type="cylinder" size="7.315 0.01"/>
        <!-- Radius 7.315 m, chord 0.533 m [DOSSIER s2, C]. -->
        <geom name="vis_blade_1" class="visual_blade" type="box" pos="3.8 0 0" size="3.5 0.2665 0.03"/>
        <geom name="vis_blade_2" class="visual_blade" type="box" pos="-3.8 0 0" size="3.5 0.2665 0.03"/>
        <geom name="vis_blade_3" class="visual_blade" type="box" pos="0 3.8 0" size="0.2665 3.5 0.03"/>
        <geom name="vis_blade_4" class="visual_blade" type="box" pos="0 -3.8 0" size="0.2665 3.5 0.03"/>
      </body>
      <body name="tail_rotor" pos="-9.0 0.6 1.66" euler="1.5707963 0 0">
        <geom name="vis_tail_hub" class="visual_dark" type="cylinder" size="0.12 0.08"/>
        <geom name="vis_tail_disc" class="visual_disc" type="cylinder" size="1.402 0.01"/>
        <!-- Radius 1.402 m, chord 0.253 m [DOSSIER s3, C]; scissor layout drawn as a cross. -->
        <geom name="vis_tblade_1" class="visual_blade" type="box" pos="0.72 0 0" size="0.68 0.1265 0.02"/>
        <geom name="vis_tblade_2" class="visual_blade" type="box" pos="-0.72 0 0" size="0.68 0.1265 0.02"/>
        <geom name="vis_tblade_3" class="visual_blade" type="box" pos="0 0.72 0" size="0.1265 0.68 0.02"/>
        <geom name="vis_tblade_4" class="visual_blade" type="box" pos="0 -0.72 0" size="0.1265 0.68 0.02"/>
      </body>

      <!-- Cameras: chase (behind, left and above; keeps a world-fixed orientation while following),
           side (abeam on the right), cockpit (pilot's eye, fixed to the fuselage). -->
      <camera name="chase" mode="trackcom" pos="-28 10 7" xyaxes="-0.336 -0.942 0 0.2 -0.07 0.977" fovy="45"/>
      <camera name="side" mode="trackcom" pos="0 -45 3" xyaxes="1 0 0 0 0.07 1" fovy="40"/>
      <camera name="cockpit" pos="2.0 0 0.85" xyaxes="0 -1 0 0.05 0 1" fovy="75"/>

      <!--
      Gear structure as built, drawn only (class visual: no mass, no contact; the physics is
      the bodies, joints, tendons and tyres): the main-gear cross tube under the fuselage
      carrying both trailing-arm pivots [DOSSIER s6: arms on the cross-tube], brackets from
      the fuselage side to the main strut tops, the strut cylinders (their pistons are on the
      arms below), and the tail-gear leg and strut mount from the tail boom down to the tail
      arm pivot and strut top, joined by a fairing plate (the tail-wheel pylon under the
      boom). The arms sit inboard of the wheels on stub axles, clear of the tyre sidewalls.
      The radii are drawing sizes (estimates, no source), thick enough to be seen in a 360p
      video (the side view is ~7 cm per pixel at the aircraft; thinner parts vanish and the
      tail wheel then seems to float below the boom). The strut tendons (physics) are not
      drawn by mjroll render: these cylinders and rods are the struts as built.
      -->
      <geom name="vis_gear_cross_tube" class="visual_dark" type="capsule" fromto="2.82182 -0.805 -0.8515 2.82182 0.805 -0.8515" size="0.06"/>
      <geom name="vis_strut_bracket_left" class="visual_dark" type="capsule" fromto="2.12902 0.55 -0.5515 2.12902 0.805 -0.5515" size="0.05"/>
      <geom name="vis_strut_bracket_right" class="visual_dark" type="capsule" fromto="2.12902 -0.55 -0.5515 2.12902 -0.805 -0.5515" size="0.05"/>
      <geom name="vis_strut_cylinder_left" class="visual_metal" type="cylinder" fromto="2.12902 0.805 -0.5515 2.12902 0.805 -1.04" size="0.08"/>
      <geom name="vis_strut_cylinder_right" class="visual_metal" type="cylinder" fromto="2.12902 -0.805 -0.5515 2.12902 -0.805 -1.04" size="0.08"/>
      <geom name="vis_tail_gear_leg" class="visual_dark" type="capsule" fromto="-8.14271 0 -0.05 -8.14271 0 -1.11985" size="0.09"/>
      <geom name="vis_tail_pivot_pin" class="visual_dark" type="capsule" fromto="-8.14271 -0.15 -1.11985 -8.14271 0.15 -1.11985" size="0.05"/>
      <geom name="vis_tail_strut_mount" class="visual_dark" type="capsule" fromto="-8.53592 0 -0.05 -8.53592 0 -0.8699" size="0.07"/>
      <geom name="vis_tail_gear_fairing" class="visual" type="box" pos="-8.339315 0 -0.45" size="0.19661 0.045 0.4"/>
      <geom name="vis_tail_strut_cylinder" class="visual_metal" type="cylinder" fromto="-8.53592 0 -0.8699 -8.53592 0 -1.25" size="0.065"/>

      <!--
      Main gears (left +y, right -y). Track 2.03 m [DOSSIER s6, C]; axle at FS 125
      [DOSSIER s6 / s11 gap 8, E] = 1.9558 m ahead of the CG. Trailing arm 1.0 m pivot to axle
      [DOSSIER s11 gap 8, E], 30 deg below horizontal at static deflection: pivot at the
      cross-tube 0.866 m ahead of and 0.5 m above the axle. Wheel centre 1.3515 m below the
      CG at static: CG 1.58 m above the runway, tyre radius 0.301 m [DOSSIER s6, C], static tyre
      deflection 38.08 kN / 525 kN/m = 0.0725 m.
      Strut: a spatial tendon from the fuselage to a point 0.8 of the way along the arm,
      vertical at static, so the strut force is 1.25 x the wheel load. Full stroke 0.305 m
      (12 in) [DOSSIER s11 gap 8, E]; static stroke 40 % of it [DOSSIER s11 gap 8, E] =
      0.122 m, so the strut is 0.70 m long at static and 0.822 m fully extended. The gas
      spring, orifice and seal friction are [GEAR] strut_main (preload set so that the static
      strut load, 46.93 kN, sits at this 40 % stroke). The tendon range stops the strut at
      full extension (stroke 0) and full compression (stroke 0.305 m).
      -->
      <body name="arm_left" pos="2.82182 1.015 -0.8515">
        <inertial pos="-0.45 0 -0.26" mass="40" diaginertia="0.5 4.0 4.0"/>
        <joint name="arm_left" class="arm_hinge"/>
        <site name="strut_bottom_left" pos="-0.69282 0 -0.4" size="0.03" group="4"/>
        <geom name="vis_arm_left" class="visual_dark" type="capsule" fromto="0 -0.21 0 -0.866025 -0.21 -0.5" size="0.09"/>
        <geom name="vis_axle_left" class="visual_dark" type="capsule" fromto="-0.866025 -0.21 -0.5 -0.866025 0 -0.5" size="0.06"/>
        <geom name="vis_strut_rod_left" class="visual_metal" type="cylinder" fromto="-0.69282 -0.21 -0.4 -0.69282 -0.21 0.05" size="0.05"/>
        <body name="wheel_left" pos="-0.866025 0 -0.5">
          <inertial pos="0 0 0" mass="30" diaginertia="0.8 1.36 0.8"/>
          <joint name="wheel_left" class="wheel_spin"/>
          <site name="touch_left" type="sphere" size="0.346" group="4"/>
          <geom name="tire_left" class="wheel" size="0.301" solref="-3770.99 -12.9291"/>
          <geom name="vis_wheel_left" class="visual_dark" type="cylinder" size="0.301 0.11" euler="1.5707963 0 0"/>
          <geom name="vis_hubcap_left" class="visual" type="cylinder" size="0.12 0.115" euler="1.5707963 0 0"/>
        </body>
        <site name="wheel_left" pos="-0.866025 0 -0.5" size="0.04" group="4"/>
      </body>
      <body name="arm_right" pos="2.82182 -1.015 -0.8515">
        <inertial pos="-0.45 0 -0.26" mass="40" diaginertia="0.5 4.0 4.0"/>
        <joint name="arm_right" class="arm_hinge"/>
        <site name="strut_bottom_right" pos="-0.69282 0 -0.4" size="0.03" group="4"/>
        <geom name="vis_arm_right" class="visual_dark" type="capsule" fromto="0 0.21 0 -0.866025 0.21 -0.5" size="0.09"/>
        <geom name="vis_axle_right" class="visual_dark" type="capsule" fromto="-0.866025 0.21 -0.5 -0.866025 0 -0.5" size="0.06"/>
        <geom name="vis_strut_rod_right" class="visual_metal" type="cylinder" fromto="-0.69282 0.21 -0.4 -0.69282 0.21 0.05" size="0.05"/>
        <body name="wheel_right" pos="-0.866025 0 -0.5">
          <inertial pos="0 0 0" mass="30" diaginertia="0.8 1.36 0.8"/>
          <joint name="wheel_right" class="wheel_spin"/>
          <site name="touch_right" type="sphere" size="0.346" group="4"/>
          <geom name="tire_right" class="wheel" size="0.301" solref="-3770.99 -12.9291"/>
          <geom name="vis_wheel_right" class="visual_dark" type="cylinder" size="0.301 0.11" euler="1.5707963 0 0"/>
          <geom name="vis_hubcap_right" class="visual" type="cylinder" size="0.12 0.115" euler="1.5707963 0 0"/>
        </body>
        <site name="wheel_right" pos="-0.866025 0 -0.5" size="0.04" group="4"/>
      </body>

      <!--
      Tail gear: wheel 10.59 m behind the main axles (wheelbase [DOSSIER s6, C]) = 8.6342 m
      aft of the CG, on the centreline; tyre radius 0.159 m [DOSSIER s6, C]; tyre stiffness
      400 kN/m (E: the dossier's 250 kN/m would deflect the small tyre 43 % of its radius under
      the 17.25 kN static load), static deflection 0.0431 m. The tail wheel is LOCKED against
      swivel, as in the paper [PAPER s II]: it has no swivel joint. Trailing arm 0.6 m at
      35 deg (E); strut vertical at 0.8 of the arm (force 1.25 x load); full stroke 0.20 m
      (E), static 40 % = 0.08 m: 0.5253 m long at static, 0.6053 m fully extended; gas
      spring, orifice and seal friction [GEAR] strut_tail (static strut load 21.23 kN).
      -->
      <body name="arm_tail" pos="-8.14271 0 -1.11985">
        <inertial pos="-0.25 0 -0.17" mass="20" diaginertia="0.2 0.8 0.8"/>
        <joint name="arm_tail" class="arm_hinge"/>
        <site name="strut_bottom_tail" pos="-0.39321 0 -0.27533" size="0.03" group="4"/>
        <geom name="vis_tail_arm_left" class="visual_dark" type="capsule" fromto="0 0.13 0 -0.491491 0.13 -0.344146" size="0.05"/>
        <geom name="vis_tail_arm_right" class="visual_dark" type="capsule" fromto="0 -0.13 0 -0.491491 -0.13 -0.344146" size="0.05"/>
        <geom name="vis_tail_arm_bridge" class="visual_dark" type="capsule" fromto="-0.39321 -0.13 -0.27533 -0.39321 0.13 -0.27533" size="0.04"/>
        <geom name="vis_tail_axle" class="visual_dark" type="capsule" fromto="-0.491491 -0.13 -0.344146 -0.491491 0.13 -0.344146" size="0.035"/>
        <geom name="vis_tail_strut_rod" class="visual_metal" type="cylinder" fromto="-0.39321 0 -0.27533 -0.39321 0 0.12" size="0.045"/>
        <body name="wheel_tail" pos="-0.491491 0 -0.344146">
          <inertial pos="0 0 0" mass="10" diaginertia="0.08 0.13 0.08"/>
          <joint name="wheel_tail" class="wheel_spin"/>
          <site name="touch_tail" type="sphere" size="0.183" group="4"/>
          <geom name="tire_tail" class="wheel" size="0.159" solref="-7108.67 -17.7717"/>
          <geom name="vis_wheel_tail" class="visual_dark" type="cylinder" size="0.159 0.07" euler="1.5707963 0 0"/>
          <geom name="vis_hubcap_tail" class="visual" type="cylinder" size="0.065 0.075" euler="1.5707963 0 0"/>
        </body>
        <site name="wheel_tail" pos="-0.491491 0 -0.344146" size="0.03" group="4"/>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="strut_left" range="0.517 0.822" width="0.06" rgba="0.75 0.75 0.78 1">
      <site site="strut_top_left"/>
      <site site="strut_bottom_left"/>
    </spatial>
    <spatial name="strut_right" range="0.517 0.822" width="0.06" rgba="0.75 0.75 0.78 1">
      <site site="strut_top_right"/>
      <site site="strut_bottom_right"/>
    </spatial>
    <spatial name="strut_tail" range="0.4053 0.6053" width="0.045" rgba="0.75 0.75 0.78 1">
      <site site="strut_top_tail"/>
      <site site="strut_bottom_tail"/>
    </spatial>
  </tendon>

  <sensor>
    <!-- Tyre normal loads: touch sensors sum the normal contact force inside each wheel's
         site sphere (slightly larger than the tyre). -->
    <touch name="tire_load_left" site="touch_left"/>
    <touch name="tire_load_right" site="touch_right"/>
    <touch name="tire_load_tail" site="touch_tail"/>
  </sensor>

  <!--
  Stated tyre properties (read by mjroll/vehicle.py, tools/tire_solref.py and the tests; SI
  units): vertical stiffness [N/m] and damping [N s/m]; grades in the comments above.
  unsprung_mass [kg]: the gear bodies' mass. Strut, brake and friction data: [GEAR].
  -->
  <custom>
    <numeric name="tire_stiffness_main" data="525000"/>
    <numeric name="tire_damping_main" data="1800"/>
    <numeric name="tire_stiffness_tail" data="400000"/>
    <numeric name="tire_damping_tail" data="1000"/>
    <numeric name="unsprung_mass" data="170"/>
  </custom>
  <keyframe>
    <!-- Parked at 21,000 lb, static deflection; written by tools/make_keyframe.py. -->
    <key name="parked" qpos="0 0 1.57951026 1 1.61787415e-19 1.68594407e-05 -7.41797549e-20 0.00054541655 0 0.00054541655 0 0.000394920687 0"/>
  </keyframe>
</mujoco>
