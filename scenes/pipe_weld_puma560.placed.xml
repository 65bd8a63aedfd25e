<mujoco model="puma560">
  <!--
  Unimation PUMA 560 with its real dimensions (robot only; scene.xml adds the world).

  Kinematics: standard DH (Corke, Robotics Toolbox mdl_puma560),
  T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
  (d, a, alpha) = (d1, 0, 90) (0, a2, 0) (d3, a3, -90) (d4, 0, 90) (0, 0, -90) (0, 0, 0) deg
  with d1 = 0.6718, a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m.
  Body link_i carries joint_i about its local z at its origin; link_(i+1) sits at
  pos = (a_i, 0, d_i), quat = Rx(alpha_i) in link_i. At q = 0 the upper arm points along +x
  of the base and the forearm points straight up (q3 = -pi/2 stretches the arm).
  d1 is Corke's shoulder height above the base plate. The flange is d6 = 0.05625 m past the
  wrist centre; the tool is a generic straight 0.15 m welding torch, so the TCP is at
  (tool_x, 0, tool_z) = (0, 0, 0.20625) m in frame 6 (z6 = approach axis).
  The analytic IK (placement/ik.py) reads the numerics "puma_dh" and "tool" below, and
  tests/test_models.py holds them to the compiled body offsets.

  Dynamics: Armstrong, Khatib and Burdick (1986) as tabulated by Corke (mdl_puma560):
  masses, centres of mass r_i and principal inertias in the DH link frame i (the frame
  after T_i). In body link_i that frame is Tz(d_i) Tx(a_i) Rx(alpha_i), so each inertial
  has pos = Rx(alpha_i) r_i + (a_i, 0, d_i) and quat = Rx(alpha_i).
  Deviations from the table (ASSUMED):
  - link1: its mass is not measured (Corke: 0); we take 13 kg at the shoulder (r1 = 0),
    frame-1 diag inertia (0.27, 0.35, 0.27), keeping Corke's 0.35 kg m^2 about joint 1
    (the frame-1 y axis) and satisfying the triangle inequality.
  - link3: Corke's (0.066, 0.086, 0.0125) violates the triangle inequality
    (0.066 + 0.0125 < 0.086), which MuJoCo rejects; Izz (about the forearm axis) is raised
    to 0.020 kg m^2. The inertia about joint 3 (frame-3 y) is unchanged.
  - the torch has no mass (no payload).
  Motor and gearbox inertia as joint armature Jm G^2 with Jm = 200e-6 (joints 1-3) and
  33e-6 kg m^2 (4-6), G = 62.61 107.8 53.71 76.04 71.92 76.69 (Corke). Modest damping.
  Torque limits: joint actuatorfrcrange = +-(97.6 186.4 89.4 24.2 20.1 21.3) N m, the
  commonly cited PUMA 560 peak joint torques.
  Joint ranges (deg): q1 +-160, q2 [-45, 225], q3 [-225, 45], q4 +-266, q5 +-100,
  q6 +-266, in the DH zeros above (q2 = 0: upper arm horizontal; q3 = 0: forearm
  perpendicular to it). q2 and q3 are Corke's real-arm limits, i.e. +-135 deg about the
  upper-arm-vertical and arm-straight poses, so the folded poses in which the wrist
  meets the shoulder are outside the range.
  -->
  <compiler angle="radian"/>

  <option integrator="implicitfast"/>

  <size nkey="1"/>

  <default>
    <default class="puma560">
      <site size="0.01 0.005 0.005" group="4" rgba="1 0.2 0.2 1"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" material="puma_cream"/>
      </default>
      <default class="collision">
        <geom group="3" rgba="0.9 0.4 0.2 0.4"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="puma_cream" specular="0.3" shininess="0.4" rgba="0.86 0.83 0.74 1"/>
    <material name="puma_grey" specular="0.3" rgba="0.35 0.36 0.38 1"/>
    <material name="puma_dark" specular="0.2" rgba="0.12 0.12 0.13 1"/>
    <material name="puma_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1"/>
    <material name="torch_copper" specular="0.7" shininess="0.7" rgba="0.78 0.5 0.25 1"/>
  </asset>

  <worldbody>
    <body name="base" pos="0.040468827726732215 -0.6317851602609242 0.0" quat="0.14916709316161927 0.0 0.0 0.9888120035263087" childclass="puma560">
      <geom name="base_plate" class="visual" size="0.2 0.015" pos="0 0 0.015" type="cylinder" material="puma_grey"/>
      <geom name="pedestal" class="visual" size="0.1 0.2109" pos="0 0 0.2409" quat="0 1 0 0" type="cylinder"/>
      <geom name="pedestal_collision" class="collision" size="0.1 0.2259" pos="0 0 0.2259" quat="0 1 0 0" type="cylinder"/>
      <body name="link1">
        <inertial pos="0 0 0.6718" quat="0.707107 0.707107 0 0" mass="13" diaginertia="0.27 0.35 0.27"/>
        <joint name="joint1" range="-2.79253 2.79253" actuatorfrcrange="-97.6 97.6" armature="0.784002" damping="2"/>
        <geom name="trunk" class="visual" size="0.09 0.085" pos="0 0 0.5368" quat="0 1 0 0" type="cylinder"/>
        <geom name="trunk_ring" class="visual" size="0.0945 0.01" pos="0 0 0.4618" quat="0 1 0 0" type="cylinder" material="puma_dark"/>
        <geom name="shoulder" class="visual" size="0.1 0.150025" pos="0 -0.050025 0.6718" quat="0.707107 -0.707107 0 0" type="cylinder"/>
        <geom name="trunk_collision" class="collision" size="0.09 0.11" pos="0 0 0.5618" quat="0 1 0 0" type="cylinder"/>
        <geom name="shoulder_collision" class="collision" size="0.1 0.150025" pos="0 -0.050025 0.6718" quat="0.707107 -0.707107 0 0" type="cylinder"/>
        <body name="link2" pos="0 0 0.6718" quat="0.707107 0.707107 0 0">
          <inertial pos="0.068 0.006 0.2275" mass="17.4" diaginertia="0.13 0.524 0.539"/>
          <joint name="joint2" range="-0.785398 3.92699" actuatorfrcrange="-186.4 186.4" armature="2.32417" damping="2"/>
          <geom name="shoulder_cap" class="visual" size="0.085 0.05" pos="0 0 0.25005" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
          <geom name="upper_arm" class="visual" size="0.2159 0.065 0.04" pos="0.2159 0 0.25005" type="box"/>
          <geom name="elbow_cap" class="visual" size="0.065 0.04" pos="0.4318 0 0.25005" quat="0 1 0 0" type="cylinder"/>
          <geom name="upper_arm_collision" class="collision" size="0.2159 0.065 0.04" pos="0.2159 0 0.25005" type="box"/>
          <geom name="shoulder_cap_collision" class="collision" size="0.085 0.04" pos="0 0 0.25005" quat="0 1 0 0" type="cylinder"/>
          <body name="link3" pos="0.4318 0 0">
            <inertial pos="0 0.07 0.16415" quat="0.707107 -0.707107 0 0" mass="4.8" diaginertia="0.066 0.086 0.02"/>
            <joint name="joint3" range="-3.92699 0.785398" actuatorfrcrange="-89.4 89.4" armature="0.576953" damping="1"/>
            <geom name="elbow" class="visual" size="0.06 0.0525" pos="0 0 0.15755" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
            <geom name="elbow_collision" class="collision" size="0.06 0.0525" pos="0 0 0.15755" quat="0 1 0 0" type="cylinder"/>
            <body name="link4" pos="0.0203 0 0.15005" quat="0.707107 -0.707107 0 0">
              <inertial pos="0 0 0.4508" quat="0.707107 0.707107 0 0" mass="0.82" diaginertia="0.0018 0.0013 0.0018"/>
              <joint name="joint4" range="-4.64258 4.64258" actuatorfrcrange="-24.2 24.2" armature="0.190809" damping="0.2"/>
              <geom name="forearm" class="visual" size="0.045 0.1709" pos="0 0 0.1709" quat="0 1 0 0" type="capsule"/>
              <geom name="forearm_collar" class="visual" size="0.048 0.01" pos="0 0 0.3118" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
              <geom name="forearm_collision" class="collision" size="0.045 0.1559" pos="0 0 0.1559" quat="0 1 0 0" type="capsule"/>
              <body name="link5" pos="0 0 0.4318" quat="0.707107 0.707107 0 0">
                <inertial pos="0 0 0" quat="0.707107 -0.707107 0 0" mass="0.34" diaginertia="0.0003 0.0004 0.0003"/>
                <joint name="joint5" range="-1.74533 1.74533" actuatorfrcrange="-20.1 20.1" armature="0.170692" damping="0.2"/>
                <geom name="wrist" class="visual" size="0.04 0.045" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
                <geom name="wrist_collision" class="collision" size="0.045"/>
                <body name="link6" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0 0 0.032" mass="0.09" diaginertia="0.00015 0.00015 4e-05"/>
                  <joint name="joint6" range="-4.64258 4.64258" actuatorfrcrange="-21.3 21.3" armature="0.194085" damping="0.2"/>
                  <geom name="wrist_roll" class="visual" size="0.028 0.014125" pos="0 0 0.034125" quat="0 1 0 0" type="cylinder"/>
                  <geom name="flange" class="visual" size="0.032 0.004" pos="0 0 0.05225" quat="0 1 0 0" type="cylinder" material="puma_metal"/>
                  <geom name="torch" class="visual" size="0.016 0.06" pos="0 0 0.11625" quat="0 1 0 0" type="cylinder" material="puma_dark"/>
                  <geom name="torch_nozzle" class="visual" size="0.0096 0.015" pos="0 0 0.19125" quat="0 1 0 0" type="cylinder" material="torch_copper"/>
                  <geom name="torch_collision" class="collision" size="0.016 0.049" pos="0 0 0.12125" quat="0 1 0 0" type="capsule"/>
                  <site name="flange" pos="0 0 0.05625"/>
                  <site name="tcp" pos="0 0 0.20625"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="act1" joint="joint1" ctrlrange="-2.79253 2.79253" input="pos" biastype="affine" gainprm="11000" biasprm="0 -11000 -310"/>
    <general name="act2" joint="joint2" ctrlrange="-0.785398 3.92699" input="pos" biastype="affine" gainprm="13000" biasprm="0 -13000 -360"/>
    <general name="act3" joint="joint3" ctrlrange="-3.92699 0.785398" input="pos" biastype="affine" gainprm="2300" biasprm="0 -2300 -66"/>
    <general name="act4" joint="joint4" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="480" biasprm="0 -480 -13"/>
    <general name="act5" joint="joint5" ctrlrange="-1.74533 1.74533" input="pos" biastype="affine" gainprm="430" biasprm="0 -430 -12"/>
    <general name="act6" joint="joint6" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="490" biasprm="0 -490 -14"/>
  </actuator>

  <custom>
    <numeric name="puma_dh" size="5" data="0.6718 0.4318 0.0203 0.15005 0.4318"/>
    <numeric name="tool" size="3" data="0.05625 0 0.20625"/>
    <numeric name="joint_speed_limits" size="6" data="1.74533 1.65806 1.74533 2.61799 2.26893 1.91986"/>
    <numeric name="joint_accel_limits" size="6" data="0.785398 0.698132 1.309 1.22173 1.5708 1.39626"/>
  </custom>

  <keyframe>
    <key name="home" qpos="0 0.6 -2 0 -1.2 0" ctrl="0 0.6 -2 0 -1.2 0"/>
  </keyframe>
</mujoco>
