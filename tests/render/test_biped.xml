<!-- Small planar five-link biped used only by the render tests (the plant
     models live in models/). Torso green, left leg (l_*) blue, right leg (r_*)
     red, a yellow step box at x = 1.5 m. x forward, z up, planar in x-z. -->
<mujoco model="render_test_biped">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>
  <asset>
    <material name="torso" rgba="0.1 0.75 0.1 1"/>
    <material name="left" rgba="0.1 0.2 0.9 1"/>
    <material name="right" rgba="0.9 0.1 0.1 1"/>
    <material name="floor" rgba="0.55 0.55 0.55 1"/>
    <material name="step" rgba="0.9 0.8 0.1 1"/>
  </asset>
  <worldbody>
    <light pos="0 -3 4" dir="0 0.6 -0.8" directional="true"/>
    <geom name="floor" type="plane" size="30 2 0.1" material="floor"/>
    <geom name="step" type="box" pos="1.5 0 0.02" size="0.3 0.4 0.02" material="step"/>
    <body name="torso" pos="0 0 0.85">
      <joint name="rootx" type="slide" axis="1 0 0"/>
      <joint name="rootz" type="slide" axis="0 0 1"/>
      <joint name="rooty" type="hinge" axis="0 1 0"/>
      <geom name="torso" type="capsule" fromto="0 0 0 0 0 0.55" size="0.04" material="torso" mass="10"/>
      <body name="l_thigh" pos="0 0.06 0">
        <joint name="l_hip" type="hinge" axis="0 1 0"/>
        <geom name="l_thigh" type="capsule" fromto="0 0 0 0 0 -0.4" size="0.035" material="left" mass="2"/>
        <body name="l_shank" pos="0 0 -0.4">
          <joint name="l_knee" type="hinge" axis="0 1 0"/>
          <geom name="l_shank" type="capsule" fromto="0 0 0 0 0 -0.42" size="0.03" material="left" mass="1"/>
          <geom name="l_foot" type="sphere" pos="0 0 -0.42" size="0.03" material="left" mass="0.1"/>
        </body>
      </body>
      <body name="r_thigh" pos="0 -0.06 0">
        <joint name="r_hip" type="hinge" axis="0 1 0"/>
        <geom name="r_thigh" type="capsule" fromto="0 0 0 0 0 -0.4" size="0.035" material="right" mass="2"/>
        <body name="r_shank" pos="0 0 -0.4">
          <joint name="r_knee" type="hinge" axis="0 1 0"/>
          <geom name="r_shank" type="capsule" fromto="0 0 0 0 0 -0.42" size="0.03" material="right" mass="1"/>
          <geom name="r_foot" type="sphere" pos="0 0 -0.42" size="0.03" material="right" mass="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
