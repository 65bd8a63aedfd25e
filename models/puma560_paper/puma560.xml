<mujoco model="puma560_paper">
  <!--
  PUMA 560-type arm with the dimensions of the paper (robot only; scene.xml adds the world).

  Kinematics: standard DH (Corke's puma560 table), T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
  (d, a, alpha) = (d1, 0, 90) (0, a2, 0) (d3, a3, -90) (d4, 0, 90) (0, 0, -90) (0, 0, 0) deg.
  Body link_i carries joint_i about its local z at its origin; link_(i+1) sits at
  pos = (a_i, 0, d_i), quat = Rx(alpha_i) in link_i. At q = 0 the upper arm points along +x
  of the base and the forearm points straight up (q3 = -pi/2 stretches the arm).
  The analytic IK (placement/ik.py) reads the numerics "puma_dh" and "tool" below, and
  tests/test_models.py holds them to the compiled body offsets.

  Paper dimensions (Fig. 5 of the paper is missing: the roles below are an INTERPRETATION,
  a 3.5x-scaled PUMA 560; a user holding the figure corrects them here, in this one file):

    symbol  value [m]  role                                          used as
    la      1.3        shoulder height above the base plate          d1     (link2 pos z)
    lb      1.5        upper arm, shoulder to elbow                  a2     (link3 pos x)
    lc      1.5        forearm, elbow to wrist centre                d4     (link5 pos z)
    ld      0.5        shoulder lateral offset                       d3     (link4 pos z)
    le      0.2        wrist centre to flange                        d6     (site flange z)
    lf      1.2        flange to TCP along the approach axis (z6)    tool_z = le + lf (site tcp z)
    lg      0          lateral tool offset (along x6)                tool_x (site tcp x)
    (none)  0          elbow offset a3                               a3     (link4 pos x)

  To change a dimension, edit its "used as" entry (body pos / site pos), the numerics
  "paper_dimensions", "puma_dh" and "tool", and the geom sizes that span it (pedestal,
  upper arm, forearm, torch); tests/test_models.py checks that they agree.

  Dynamics (the paper gives none; ASSUMED): the real PUMA 560 (models/puma560) scaled by
  s = 3.5 with equal density: masses x s^3 = 42.875, inertias and motor armature x s^5,
  centres of mass x s (in the DH link frames), joint damping x s^5, joint torque limits
  x s^4 = 150.0625 (mass ~ s^3 times lever ~ s). Speed limits are the PUMA 560 values
  (see the custom numerics).
  Joint ranges (deg): q1 +-160, q2 [-45, 225], q3 [-225, 45], q4 +-266, q5 +-100,
  q6 +-266, in the DH zeros above (q2 = 0: upper arm horizontal; q3 = 0: forearm
  perpendicular to it). q2 and q3 are Corke's real-arm limits, i.e. +-135 deg about the
  upper-arm-vertical and arm-straight poses, so the folded poses in which the wrist
  meets the shoulder are outside the range.
  -->
  <compiler angle="radian" autolimits="true"/>

  <option integrator="implicitfast"/>

  <custom>
    <!-- la lb lc ld le lf lg [m], as printed in the paper (see the table above). -->
    <numeric name="paper_dimensions" data="1.3 1.5 1.5 0.5 0.2 1.2 0"/>
    <!-- Standard DH lengths d1 a2 a3 d3 d4 [m] (Corke's table, alphas 90 0 -90 90 -90 0 deg). -->
    <numeric name="puma_dh" data="1.3 1.5 0 0.5 1.5"/>
    <!-- d6 (wrist centre to flange), tool_x, tool_z (TCP in frame 6) [m]. -->
    <numeric name="tool" data="0.2 0 1.4"/>
    <!-- Joint-speed limits [rad/s] = (100 95 100 150 130 110) deg/s: benchmark values often
         used for the PUMA 560 in the literature, not a manufacturer datasheet. -->
    <numeric name="joint_speed_limits" data="1.7453292519943295 1.6580627893946132 1.7453292519943295 2.6179938779914944 2.2689280275926285 1.9198621771937625"/>
    <!-- Joint-acceleration limits [rad/s^2] = (45 40 75 70 90 80) deg/s^2: ASSUMED benchmark
         values (Lin, Chang and Luh 1983, quoted with the speed limits above for the PUMA),
         not a manufacturer datasheet; only `placement validate` reads them. -->
    <numeric name="joint_accel_limits" data="0.7853981633974483 0.6981317007977318 1.3089969389957472 1.2217304763960306 1.5707963267948966 1.3962634015954636"/>
  </custom>

  <asset>
    <material name="puma_cream" rgba="0.86 0.83 0.74 1" specular="0.3" shininess="0.4"/>
    <material name="puma_grey" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.5"/>
    <material name="puma_dark" rgba="0.12 0.12 0.13 1" specular="0.2"/>
    <material name="puma_metal" rgba="0.7 0.7 0.72 1" specular="0.8" shininess="0.8"/>
    <material name="torch_copper" rgba="0.78 0.5 0.25 1" specular="0.7" shininess="0.7"/>
  </asset>

  <default>
    <default class="puma560">
      <joint axis="0 0 1"/>
      <site size="0.035" group="4" rgba="1 0.2 0.2 1"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" material="puma_cream"/>
      </default>
      <default class="collision">
        <geom group="3" rgba="0.9 0.4 0.2 0.4"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- The pose of body "base" is the robot base pose (placement code edits it). -->
    <body name="base" pos="0 0 0" quat="1 0 0 0" childclass="puma560">
      <geom name="base_plate" class="visual" type="cylinder" pos="0 0 0.0525" size="0.7 0.0525" material="puma_grey"/>
      <geom name="pedestal" class="visual" type="cylinder" fromto="0 0 0.105 0 0 0.53" size="0.325"/>
      <geom name="pedestal_collision" class="collision" type="cylinder" fromto="0 0 0 0 0 0.53" size="0.325"/>
      <body name="link1" pos="0 0 0">
        <inertial pos="0 0 1.3" quat="0.7071067811865476 0.7071067811865476 0 0" mass="557.375" diaginertia="141.8090625 183.8265625 141.8090625"/>
        <joint name="joint1" range="-2.792526803190927 2.792526803190927" armature="411.772771029" damping="1050.4375" actuatorfrcrange="-14646.1 14646.1"/>
        <geom name="trunk" class="visual" type="cylinder" fromto="0 0 0.53 0 0 1.125" size="0.315"/>
        <geom name="trunk_ring" class="visual" type="cylinder" fromto="0 0 0.53 0 0 0.6" size="0.33075" material="puma_dark"/>
        <geom name="shoulder" class="visual" type="cylinder" fromto="0 0.35 1.3 0 -0.675 1.3" size="0.35"/>
        <geom name="trunk_collision" class="collision" type="cylinder" fromto="0 0 0.53 0 0 1.3" size="0.315"/>
        <geom name="shoulder_collision" class="collision" type="cylinder" fromto="0 0.35 1.3 0 -0.675 1.3" size="0.35"/>
        <body name="link2" pos="0 0 1.3" quat="0.7071067811865476 0.7071067811865476 0 0">
          <inertial pos="0.2267 0.021 0.79625" mass="746.025" diaginertia="68.2784375 275.214625 283.09290625"/>
          <joint name="joint2" range="-0.7853981633974483 3.9269908169872414" armature="1220.69661175" damping="1050.4375" actuatorfrcrange="-27971.65 27971.65"/>
          <geom name="shoulder_cap" class="visual" type="cylinder" fromto="0 0 0.675 0 0 1.025" size="0.2975" material="puma_grey"/>
          <geom name="upper_arm" class="visual" type="box" pos="0.75 0 0.85" size="0.75 0.2275 0.14"/>
          <geom name="elbow_cap" class="visual" type="cylinder" fromto="1.5 0 0.71 1.5 0 0.99" size="0.2275"/>
          <geom name="upper_arm_collision" class="collision" type="box" pos="0.75 0 0.85" size="0.75 0.2275 0.14"/>
          <geom name="shoulder_cap_collision" class="collision" type="cylinder" fromto="0 0 0.71 0 0 0.99" size="0.2975"/>
          <body name="link3" pos="1.5 0 0">
            <inertial pos="-0.07105 0.245 0.54935" quat="0.7071067811865476 -0.7071067811865476 0 0" mass="205.8" diaginertia="34.6644375 45.1688125 10.504375"/>
            <joint name="joint3" range="-3.9269908169872414 0.7853981633974483" armature="303.026438929" damping="525.21875" actuatorfrcrange="-13415.5875 13415.5875"/>
            <geom name="elbow" class="visual" type="cylinder" fromto="0 0 0.3425 0 0 0.71" size="0.21" material="puma_grey"/>
            <geom name="elbow_collision" class="collision" type="cylinder" fromto="0 0 0.3425 0 0 0.71" size="0.21"/>
            <body name="link4" pos="0 0 0.5" quat="0.7071067811865476 -0.7071067811865476 0 0">
              <inertial pos="0 4.07195060716e-18 1.5665" quat="0.7071067811865476 0.7071067811865476 0 0" mass="35.1575" diaginertia="0.94539375 0.682784375 0.94539375"/>
              <joint name="joint4" range="-4.642575810304916 4.642575810304916" armature="100.216303122" damping="105.04375" actuatorfrcrange="-3631.5125 3631.5125"/>
              <geom name="forearm" class="visual" type="capsule" fromto="0 0 0 0 0 1.185" size="0.1575"/>
              <geom name="forearm_collar" class="visual" type="cylinder" fromto="0 0 1.045 0 0 1.115" size="0.168" material="puma_grey"/>
              <geom name="forearm_collision" class="collision" type="capsule" fromto="0 0 0 0 0 1.08" size="0.1575"/>
              <body name="link5" pos="0 0 1.5" quat="0.7071067811865476 0.7071067811865476 0 0">
                <inertial pos="0 0 0" quat="0.7071067811865476 -0.7071067811865476 0 0" mass="14.5775" diaginertia="0.157565625 0.2100875 0.157565625"/>
                <joint name="joint5" range="-1.7453292519943295 1.7453292519943295" armature="89.6506657662" damping="105.04375" actuatorfrcrange="-3016.25625 3016.25625"/>
                <geom name="wrist" class="visual" type="cylinder" fromto="0 0 -0.1575 0 0 0.1575" size="0.14" material="puma_grey"/>
                <geom name="wrist_collision" class="collision" type="sphere" size="0.1575"/>
                <body name="link6" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
                  <inertial pos="0 0 0.112" mass="3.85875" diaginertia="0.0787828125 0.0787828125 0.02100875"/>
                  <joint name="joint6" range="-4.642575810304916 4.642575810304916" armature="101.936950472" damping="105.04375" actuatorfrcrange="-3196.33125 3196.33125"/>
                  <geom name="wrist_roll" class="visual" type="cylinder" fromto="0 0 0.07 0 0 0.172" size="0.098"/>
                  <geom name="flange" class="visual" type="cylinder" fromto="0 0 0.172 0 0 0.2" size="0.112" material="puma_metal"/>
                  <geom name="torch" class="visual" type="cylinder" fromto="0 0 0.2 0 0 1.295" size="0.056" material="puma_dark"/>
                  <geom name="torch_nozzle" class="visual" type="cylinder" fromto="0 0 1.295 0 0 1.4" size="0.0336" material="torch_copper"/>
                  <geom name="torch_collision" class="collision" type="capsule" fromto="0 0 0.256 0 0 1.274" size="0.056"/>
                  <site name="flange" pos="0 0 0.2"/>
                  <site name="tcp" pos="0 0 1.4"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Position servos, ctrlrange = joint range: kp = w^2 M_ii and kv = 2 zeta w M_ii
         (2 significant digits) with w = 50 rad/s, zeta = 0.7, M_ii the joint-space inertia
         (armature included) at home. Forces are clipped by the joint actuatorfrcrange. -->
    <position name="act1" joint="joint1" kp="5700000" kv="160000" ctrlrange="-2.792526803190927 2.792526803190927"/>
    <position name="act2" joint="joint2" kp="6700000" kv="190000" ctrlrange="-0.7853981633974483 3.9269908169872414"/>
    <position name="act3" joint="joint3" kp="1200000" kv="34000" ctrlrange="-3.9269908169872414 0.7853981633974483"/>
    <position name="act4" joint="joint4" kp="250000" kv="7100" ctrlrange="-4.642575810304916 4.642575810304916"/>
    <position name="act5" joint="joint5" kp="220000" kv="6300" ctrlrange="-1.7453292519943295 1.7453292519943295"/>
    <position name="act6" joint="joint6" kp="250000" kv="7100" ctrlrange="-4.642575810304916 4.642575810304916"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="0 0.6 -2.0 0 -1.2 0" ctrl="0 0.6 -2.0 0 -1.2 0"/>
  </keyframe>
</mujoco>
