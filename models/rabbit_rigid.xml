<!--
  fivelink plant: rabbit, rigid contact.
  RABBIT, Chevallereau et al., IEEE Control Systems Magazine 23(6), 2003, Table 1 (the
  values of namedParams("rabbit"), src/model/params.cc): 32 kg, point feet (5 mm sphere,
  as the dehghani plant), 4 actuators (hips and knees), no armature (the gears' reflected
  rotor inertia is not modelled).
  Contact: the dehghani values unchanged (RABBIT is 2.1x heavier, but its shank body has a 3.8x smaller
  invweight0 w, so the rigid static penetration stays negligible; the soft plant retunes k for 3 mm).

  CONVENTIONS (must match src/model/chain_model.h jointTorqueMap() and src/engine/plant.h)
  - Planar in the world x-z plane: x forward, z up (= the analytic y). Every hinge is
    about +y, which turns +z toward +x: the same sense as the absolute angle theta.
  - Root joints on the torso body, whose frame is at the hip: root_x, root_z (slide, qpos =
    world hip position, the body sits at the world origin so qpos0 = 0), root_pitch (hinge,
    qpos = theta_torso, 0 = upright, torso along +z).
  - Per leg (prefix l_ = leg 0, r_ = leg 1): <p>_hip (thigh child of torso; 0 = thigh
    straight down), <p>_knee (shank child of thigh; 0 = straight). Angle = child - parent.
    For stance leg s, swing leg w:  theta3 = root_pitch, theta2 = theta3 + s_hip,
    theta1 = theta2 + s_knee, theta4 = theta3 + w_hip + pi, theta5 = theta4 + w_knee.
  - Motors <joint>_motor on every actuated joint, gear 1, NO ctrlrange (no hidden clipping).
  - Sites <p>_foot_tip at the shank tip: the analytic base / swing-foot point.

  INERTIA: every body has an explicit <inertial> equal to namedParams("rabbit")
  (src/model/params.cc); inertiafromgeom="false", so geoms carry no mass. diaginertia =
  (I, I, 1e-3 I): the y (out-of-plane) component is the planar inertia; x equals it and z
  is small and positive, which satisfies MuJoCo's triangle inequality (rod along z).
  COM offsets along the link: torso from the hip, thigh from the knee, shank from the foot.

  FEET (rabbit, as dehghani): a sphere of radius 5 mm centred at the shank tip. The shank
  length is unchanged (centre = tip), the tip stands r = 5 mm above flat ground, and the
  contact point lies r below the tip. Rolling the sphere moves the tip by r*dtheta1
  (~2.5 mm per step): the pinned-point-foot mismatch of a 5 mm foot.
  COM positions in the body frames below: torso 0.24 m above the hip, thigh 0.11 m
  below the hip (0.29 m from the knee), shank 0.24 m below the knee (0.16 m from the foot).

  HOW MUJOCO'S CONTACT SPRING WORKS HERE (checked in tests/engine/contact_test.cc)
  A contact row with direct solref (-k, -b) and impedance d has, at rest,
      r = (1 - d) * w * f / k          (r penetration m, f normal force N)
  where w is MuJoCo's diagApprox of the row: body_invweight0 (translational) of the
  foot's body, fixed by the compiler at qpos0 and independent of the posture. So the
  normal behaves as a linear spring k_N = k / ((1 - d) w) N/m per contact, and the
  penetration depends only on the load that contact carries. Here
      dehghani: foot = shank body, w = 0.29702 1/kg, one sphere per foot;
      rabbit:   foot = shank body, w = 0.07845 1/kg, one sphere per foot;
      muwu2004: foot body (0.1 kg), w = 1.10402 1/kg, heel + toe (2 contacts).
  (The often-quoted (1-d)|a0|/k is the special case w*m_total = 1;
  docs/conventions.md "Static penetration of a soft contact".)
  Full weight m g on one flat foot: dehghani f = 147.15 N on 1 contact, rabbit
  f = 313.92 N on 1 contact,
  muwu2004 f = 294.40 N / 2 = 147.20 N per contact.

  RIGID CONTACT (target: static penetration under full weight < 0.3 mm)
  - solref="-200000 -900", solimp d = 0.9 -> 0.95 over 1 mm. Predicted at full weight:
    dehghani r = 0.1*0.297*147.15/2e5 = 0.022 mm, muwu2004 r = 0.1*1.104*147.2/2e5
    = 0.081 mm (measured: 0.024 mm and 0.090 mm), far below 0.3 mm; rabbit
    r = 0.1*0.07845*313.92/2e5 = 0.012 mm.
  - Constraint-space frequency sqrt(k) = 447 rad/s, damping ratio b/(2 sqrt k) = 1.0
    (critically damped: touchdown is close to the plastic impact of seed 002 H1-H3).
  - Direct-format solref is not protected by refsafe, so the timestep must resolve it:
    dt = 0.25 ms gives sqrt(k)*dt = 0.11 and b*dt = 0.23 (both << 1).
  - Friction: see FRICTION CREEP below.

  GROUND: the plane and the step boxes carry the same solref/solimp/friction as the feet
  (equal priority mixes parameters: solimp averaged, direct solref element-wise min), and
  the <default> below gives every geom the same values, so nothing is mixed silently.
  Friction mu = 1 (seeds: no slip for mu > 0.4 / 0.5), condim 3.
  FRICTION CREEP: MuJoCo friction is soft too (velocity-level, damping b), so a foot
  under a steady tangential load creeps. Measured with a 0.2 m g push on a locked
  robot (tests/engine): pyramidal cone 2 mm/s (rigid) and 4-8 cm/s (soft); elliptic
  cone with impratio = 100 (friction impedance 100x the normal one, normal untouched)
  0.01 mm/s (rigid) and 0.2-0.4 mm/s (soft). Hence cone="elliptic" impratio="100".
  SOLVER: Newton, 50 iterations, tolerance 1e-10; integrator Euler (semi-implicit).
  Tests switch a model copy to RK4 for passive-swing comparisons.

  COLLISION FILTER: links/feet contype=1 conaffinity=2, ground/steps contype=2
  conaffinity=1: link-link (self) collisions are impossible, every link geom can touch the
  ground (feet for contact, others for fall detection). Link capsules end 20 mm short of
  the foot point so they never touch during normal stance.

  STEPS: MuJoCo 2.2 cannot add geoms at run time, so four boxes step0..step3 sit far away
  (x = 100 m) with contype = conaffinity = 0 and alpha 0; Plant::setStep() moves, resizes
  and enables them.

  SIZE: nconmax 64 (4 feet spheres + 10 link capsules x up to 2 contacts, plus steps),
  njmax 400 (elliptic condim 3 = 3 rows per contact), nstack 200000 mjtNums (1.6 MB
  instead of the ~10 MB default, enough for nv <= 9 with Newton).

  AUTOLIMITS: 2.2 defaults to autolimits="false"; no joint here has a range (no hidden
  limits) and no actuator has a ctrlrange. Adding a range needs limited="true".
  Total mass 32 kg. Standing hip height 0.805 m (keyframe "stand").
-->
<mujoco model="fivelink_rabbit_rigid">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>
  <option timestep="0.00025" gravity="0 0 -9.81" integrator="Euler" solver="Newton"
          iterations="50" tolerance="1e-10" cone="elliptic" impratio="100"/>
  <size nconmax="64" njmax="400" nstack="200000"/>
  <visual>
    <global offwidth="960" offheight="540"/>
    <quality shadowsize="2048"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.70 0.72 0.75" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="40 4" reflectance="0.05"/>
  </asset>
  <default>
    <geom contype="1" conaffinity="2" condim="3" friction="1 0.005 0.0001" solref="-200000 -900" solimp="0.9 0.95 0.001 0.5 2"/>
    <joint type="hinge" axis="0 1 0" damping="0" armature="0"/>
    <motor gear="1" ctrllimited="false"/>
    <default class="ground">
      <geom contype="2" conaffinity="1"/>
    </default>
  </default>
  <worldbody>
    <light name="sun" pos="0 -2 4" dir="0 0.5 -1" directional="true"/>
    <geom name="ground" class="ground" type="plane" size="60 2 0.1" material="grid"/>
    <geom name="step0" class="ground" type="box" pos="100 0 -1" size="0.5 1 0.01" contype="0" conaffinity="0" rgba="0.55 0.45 0.35 0"/>
    <geom name="step1" class="ground" type="box" pos="100 0 -1" size="0.5 1 0.01" contype="0" conaffinity="0" rgba="0.55 0.45 0.35 0"/>
    <geom name="step2" class="ground" type="box" pos="100 0 -1" size="0.5 1 0.01" contype="0" conaffinity="0" rgba="0.55 0.45 0.35 0"/>
    <geom name="step3" class="ground" type="box" pos="100 0 -1" size="0.5 1 0.01" contype="0" conaffinity="0" rgba="0.55 0.45 0.35 0"/>
    <body name="torso" pos="0 0 0">
      <camera name="side" mode="track" pos="0 -3.2 0" xyaxes="1 0 0 0 0 1" fovy="45"/>
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide" axis="0 0 1"/>
      <joint name="root_pitch" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.24" mass="12.0" diaginertia="1.33 1.33 0.00133"/>
      <geom name="torso" type="capsule" fromto="0 0 0.02 0 0 0.625" size="0.035" rgba="0.35 0.40 0.45 1"/>
      <site name="hip" pos="0 0 0" size="0.012" rgba="1 1 1 1"/>
      <body name="l_thigh" pos="0 0 0">
        <joint name="l_hip"/>
        <inertial pos="0 0 -0.11" mass="6.8" diaginertia="0.47 0.47 0.00047"/>
        <geom name="l_thigh" type="capsule" fromto="0 0 0 0 0 -0.4" size="0.025" rgba="0.15 0.45 0.85 1"/>
        <body name="l_shank" pos="0 0 -0.4">
          <joint name="l_knee"/>
          <inertial pos="0 0 -0.24" mass="3.2" diaginertia="0.2 0.2 0.0002"/>
          <geom name="l_shank" type="capsule" fromto="0 0 0 0 0 -0.38" size="0.015" rgba="0.35 0.65 1 1"/>
          <site name="l_foot_tip" pos="0 0 -0.4" size="0.008" rgba="1 1 0 1"/>
          <geom name="l_foot" type="sphere" pos="0 0 -0.4" size="0.005" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
      <body name="r_thigh" pos="0 0 0">
        <joint name="r_hip"/>
        <inertial pos="0 0 -0.11" mass="6.8" diaginertia="0.47 0.47 0.00047"/>
        <geom name="r_thigh" type="capsule" fromto="0 0 0 0 0 -0.4" size="0.025" rgba="0.85 0.30 0.15 1"/>
        <body name="r_shank" pos="0 0 -0.4">
          <joint name="r_knee"/>
          <inertial pos="0 0 -0.24" mass="3.2" diaginertia="0.2 0.2 0.0002"/>
          <geom name="r_shank" type="capsule" fromto="0 0 0 0 0 -0.38" size="0.015" rgba="1 0.55 0.30 1"/>
          <site name="r_foot_tip" pos="0 0 -0.4" size="0.008" rgba="1 1 0 1"/>
          <geom name="r_foot" type="sphere" pos="0 0 -0.4" size="0.005" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="l_hip_motor" joint="l_hip"/>
    <motor name="l_knee_motor" joint="l_knee"/>
    <motor name="r_hip_motor" joint="r_hip"/>
    <motor name="r_knee_motor" joint="r_knee"/>
  </actuator>
  <keyframe>
    <key name="stand" qpos="0 0.805 0 0 0 0 0"/>
  </keyframe>
</mujoco>
