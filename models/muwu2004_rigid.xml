<!--
  fivelink plant: muwu2004, rigid contact.
  Mu & Wu 2004 (seed 000) Table 1: 29.81 kg, light flat feet with actuated ankles, 6 actuators.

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
  - <p>_ankle (foot child of shank, at the shank tip; 0 = foot perpendicular to the
    shank). For the stance leg, +tau on the ankle acts as -tau on theta1 (foot held by
    the ground), column 0 of jointTorqueMap().
  - Motors <joint>_motor on every actuated joint, gear 1, NO ctrlrange (no hidden clipping).
  - Sites <p>_foot_tip at the shank tip: the analytic base / swing-foot point.

  INERTIA: every body has an explicit <inertial> equal to namedParams("muwu2004")
  (src/model/params.cc); inertiafromgeom="false", so geoms carry no mass. diaginertia =
  (I, I, 1e-3 I): the y (out-of-plane) component is the planar inertia; x equals it and z
  is small and positive, which satisfies MuJoCo's triangle inequality (rod along z).
  COM offsets along the link: torso from the hip, thigh from the knee, shank from the foot.

  FEET (muwu2004 only): seed 000 needs a stance-ankle torque, so each foot is a light flat
  body (0.1 kg each, 0.2 kg = 0.67% of the 29.81 kg robot; the analytic model has
  massless feet) hinged at the shank tip. Contact: heel and toe spheres (r = 5 mm) whose
  centres are at the ankle height, 0.05 m behind and 0.10 m ahead of the ankle, so with the
  foot flat the ankle (= analytic foot point, shank tip) sits 5 mm above the ground.
  MISMATCH vs the analytic model: +0.2 kg (+0.67% total mass) at the ankles, foot inertia
  ~2e-4 kg m^2; the swing foot adds ~0.1 kg to the swing-leg end. check-dynamics removes it
  (foot mass and inertia set to 0 in a model copy, ankle armature 1 to keep M invertible,
  the massless foot is then decoupled exactly), so that check is exact; walking sees it.

  HOW MUJOCO'S CONTACT SPRING WORKS HERE (checked in tests/engine/contact_test.cc)
  A contact row with direct solref (-k, -b) and impedance d has, at rest,
      r = (1 - d) * w * f / k          (r penetration m, f normal force N)
  where w is MuJoCo's diagApprox of the row: body_invweight0 (translational) of the
  foot's body, fixed by the compiler at qpos0 and independent of the posture. So the
  normal behaves as a linear spring k_N = k / ((1 - d) w) N/m per contact, and the
  penetration depends only on the load that contact carries. Here
      dehghani: foot = shank body, w = 0.29702 1/kg, one sphere per foot;
      muwu2004: foot body (0.1 kg), w = 1.10402 1/kg, heel + toe (2 contacts).
  (The often-quoted (1-d)|a0|/k is the special case w*m_total = 1;
  docs/conventions.md "Static penetration of a soft contact".)
  Full weight m g on one flat foot: dehghani f = 147.15 N on 1 contact,
  muwu2004 f = 294.40 N / 2 = 147.20 N per contact.

  RIGID CONTACT (target: static penetration under full weight < 0.3 mm)
  - solref="-200000 -900", solimp d = 0.9 -> 0.95 over 1 mm. Predicted at full weight:
    dehghani r = 0.1*0.297*147.15/2e5 = 0.022 mm, muwu2004 r = 0.1*1.104*147.2/2e5
    = 0.081 mm (measured: 0.024 mm and 0.090 mm), far below 0.3 mm.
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
  the foot point so they never touch during normal stance; the shank capsules end 42 mm
  short of the ankle (fromto to -0.29, radius 15 mm: its lowest point is 27 mm above the
  ankle when vertical). At -0.312 a rear shank inclined ~26 deg over a pitching foot came
  within ~3 mm of the ground and a soft-plant DSP run stopped on "geom 'r_shank' touches
  the ground". Only the collision/visual extent changed; the inertial is unchanged.

  STEPS: MuJoCo 2.2 cannot add geoms at run time, so four boxes step0..step3 sit far away
  (x = 100 m) with contype = conaffinity = 0 and alpha 0; Plant::setStep() moves, resizes
  and enables them.

  SIZE: nconmax 64 (4 feet spheres + 10 link capsules x up to 2 contacts, plus steps),
  njmax 400 (elliptic condim 3 = 3 rows per contact), nstack 200000 mjtNums (1.6 MB
  instead of the ~10 MB default, enough for nv <= 9 with Newton).

  AUTOLIMITS: 2.2 defaults to autolimits="false"; no joint here has a range (no hidden
  limits) and no actuator has a ctrlrange. Adding a range needs limited="true".
  Total mass 29.81 kg + 0.2 kg feet. Standing hip height 0.639 m (keyframe "stand").
-->
<mujoco model="fivelink_muwu2004_rigid">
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
      <inertial pos="0 0 0.282" mass="14.79" diaginertia="0.033 0.033 3.3e-05"/>
      <geom name="torso" type="capsule" fromto="0 0 0.02 0 0 0.486" size="0.035" rgba="0.35 0.40 0.45 1"/>
      <site name="hip" pos="0 0 0" size="0.012" rgba="1 1 1 1"/>
      <body name="l_thigh" pos="0 0 0">
        <joint name="l_hip"/>
        <inertial pos="0 0 -0.066" mass="5.28" diaginertia="0.033 0.033 3.3e-05"/>
        <geom name="l_thigh" type="capsule" fromto="0 0 0 0 0 -0.302" size="0.025" rgba="0.15 0.45 0.85 1"/>
        <body name="l_shank" pos="0 0 -0.302">
          <joint name="l_knee"/>
          <inertial pos="0 0 -0.14300000000000002" mass="2.23" diaginertia="0.033 0.033 3.3e-05"/>
          <geom name="l_shank" type="capsule" fromto="0 0 0 0 0 -0.29" size="0.015" rgba="0.35 0.65 1 1"/>
          <site name="l_foot_tip" pos="0 0 -0.332" size="0.008" rgba="1 1 0 1"/>
          <body name="l_foot" pos="0 0 -0.332">
            <joint name="l_ankle"/>
            <inertial pos="0.025 0 0" mass="0.1" diaginertia="2e-05 0.00025 0.00024"/>
            <geom name="l_foot" type="box" pos="0.025 0 0.012" size="0.075 0.03 0.006" contype="0" conaffinity="0" rgba="0.35 0.65 1 1"/>
            <geom name="l_heel" type="sphere" pos="-0.05 0 0" size="0.005" rgba="0.1 0.1 0.1 1"/>
            <geom name="l_toe" type="sphere" pos="0.1 0 0" size="0.005" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="r_thigh" pos="0 0 0">
        <joint name="r_hip"/>
        <inertial pos="0 0 -0.066" mass="5.28" diaginertia="0.033 0.033 3.3e-05"/>
        <geom name="r_thigh" type="capsule" fromto="0 0 0 0 0 -0.302" size="0.025" rgba="0.85 0.30 0.15 1"/>
        <body name="r_shank" pos="0 0 -0.302">
          <joint name="r_knee"/>
          <inertial pos="0 0 -0.14300000000000002" mass="2.23" diaginertia="0.033 0.033 3.3e-05"/>
          <geom name="r_shank" type="capsule" fromto="0 0 0 0 0 -0.29" size="0.015" rgba="1 0.55 0.30 1"/>
          <site name="r_foot_tip" pos="0 0 -0.332" size="0.008" rgba="1 1 0 1"/>
          <body name="r_foot" pos="0 0 -0.332">
            <joint name="r_ankle"/>
            <inertial pos="0.025 0 0" mass="0.1" diaginertia="2e-05 0.00025 0.00024"/>
            <geom name="r_foot" type="box" pos="0.025 0 0.012" size="0.075 0.03 0.006" contype="0" conaffinity="0" rgba="1 0.55 0.30 1"/>
            <geom name="r_heel" type="sphere" pos="-0.05 0 0" size="0.005" rgba="0.1 0.1 0.1 1"/>
            <geom name="r_toe" type="sphere" pos="0.1 0 0" size="0.005" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="l_hip_motor" joint="l_hip"/>
    <motor name="l_knee_motor" joint="l_knee"/>
    <motor name="l_ankle_motor" joint="l_ankle"/>
    <motor name="r_hip_motor" joint="r_hip"/>
    <motor name="r_knee_motor" joint="r_knee"/>
    <motor name="r_ankle_motor" joint="r_ankle"/>
  </actuator>
  <keyframe>
    <key name="stand" qpos="0 0.639 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
