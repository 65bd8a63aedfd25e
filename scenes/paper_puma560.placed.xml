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
  <compiler angle="radian"/>

  <option integrator="implicitfast"/>

  <size nkey="1"/>

  <default>
    <default class="puma560">
      <site size="0.035 0.005 0.005" group="4" rgba="1 0.2 0.2 1"/>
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
    <body name="base" pos="-0.8256718349993011 0.20830516405869304 5.4412959021908485" quat="0.4270119176030593 0.7929707933487314 0.4208806690776559 0.1082478892061481" childclass="puma560">
      <geom name="base_plate" class="visual" size="0.7 0.0525" pos="0 0 0.0525" type="cylinder" material="puma_grey"/>
      <geom name="pedestal" class="visual" size="0.325 0.2125" pos="0 0 0.3175" quat="0 1 0 0" type="cylinder"/>
      <geom name="pedestal_collision" class="collision" size="0.325 0.265" pos="0 0 0.265" quat="0 1 0 0" type="cylinder"/>
      <body name="link1">
        <inertial pos="0 0 1.3" quat="0.707107 0.707107 0 0" mass="557.375" diaginertia="141.809 183.827 141.809"/>
        <joint name="joint1" range="-2.79253 2.79253" actuatorfrcrange="-14646.1 14646.1" armature="411.773" damping="1050.44"/>
        <geom name="trunk" class="visual" size="0.315 0.2975" pos="0 0 0.8275" quat="0 1 0 0" type="cylinder"/>
        <geom name="trunk_ring" class="visual" size="0.33075 0.035" pos="0 0 0.565" quat="0 1 0 0" type="cylinder" material="puma_dark"/>
        <geom name="shoulder" class="visual" size="0.35 0.5125" pos="0 -0.1625 1.3" quat="0.707107 -0.707107 0 0" type="cylinder"/>
        <geom name="trunk_collision" class="collision" size="0.315 0.385" pos="0 0 0.915" quat="0 1 0 0" type="cylinder"/>
        <geom name="shoulder_collision" class="collision" size="0.35 0.5125" pos="0 -0.1625 1.3" quat="0.707107 -0.707107 0 0" type="cylinder"/>
        <body name="link2" pos="0 0 1.3" quat="0.707107 0.707107 0 0">
          <inertial pos="0.2267 0.021 0.79625" mass="746.025" diaginertia="68.2784 275.215 283.093"/>
          <joint name="joint2" range="-0.785398 3.92699" actuatorfrcrange="-27971.7 27971.7" armature="1220.7" damping="1050.44"/>
          <geom name="shoulder_cap" class="visual" size="0.2975 0.175" pos="0 0 0.85" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
          <geom name="upper_arm" class="visual" size="0.75 0.2275 0.14" pos="0.75 0 0.85" type="box"/>
          <geom name="elbow_cap" class="visual" size="0.2275 0.14" pos="1.5 0 0.85" quat="0 1 0 0" type="cylinder"/>
          <geom name="upper_arm_collision" class="collision" size="0.75 0.2275 0.14" pos="0.75 0 0.85" type="box"/>
          <geom name="shoulder_cap_collision" class="collision" size="0.2975 0.14" pos="0 0 0.85" quat="0 1 0 0" type="cylinder"/>
          <body name="link3" pos="1.5 0 0">
            <inertial pos="-0.07105 0.245 0.54935" quat="0.707107 -0.707107 0 0" mass="205.8" diaginertia="34.6644 45.1688 10.5044"/>
            <joint name="joint3" range="-3.92699 0.785398" actuatorfrcrange="-13415.6 13415.6" armature="303.026" damping="525.219"/>
            <geom name="elbow" class="visual" size="0.21 0.18375" pos="0 0 0.52625" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
            <geom name="elbow_collision" class="collision" size="0.21 0.18375" pos="0 0 0.52625" quat="0 1 0 0" type="cylinder"/>
            <body name="link4" pos="0 0 0.5" quat="0.707107 -0.707107 0 0">
              <inertial pos="0 0 1.5665" quat="0.707107 0.707107 0 0" mass="35.1575" diaginertia="0.945394 0.682784 0.945394"/>
              <joint name="joint4" range="-4.64258 4.64258" actuatorfrcrange="-3631.51 3631.51" armature="100.216" damping="105.044"/>
              <geom name="forearm" class="visual" size="0.1575 0.5925" pos="0 0 0.5925" quat="0 1 0 0" type="capsule"/>
              <geom name="forearm_collar" class="visual" size="0.168 0.035" pos="0 0 1.08" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
              <geom name="forearm_collision" class="collision" size="0.1575 0.54" pos="0 0 0.54" quat="0 1 0 0" type="capsule"/>
              <body name="link5" pos="0 0 1.5" quat="0.707107 0.707107 0 0">
                <inertial pos="0 0 0" quat="0.707107 -0.707107 0 0" mass="14.5775" diaginertia="0.157566 0.210088 0.157566"/>
                <joint name="joint5" range="-1.74533 1.74533" actuatorfrcrange="-3016.26 3016.26" armature="89.6507" damping="105.044"/>
                <geom name="wrist" class="visual" size="0.14 0.1575" quat="0 1 0 0" type="cylinder" material="puma_grey"/>
                <geom name="wrist_collision" class="collision" size="0.1575"/>
                <body name="link6" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0 0 0.112" mass="3.85875" diaginertia="0.0787828 0.0787828 0.0210087"/>
                  <joint name="joint6" range="-4.64258 4.64258" actuatorfrcrange="-3196.33 3196.33" armature="101.937" damping="105.044"/>
                  <geom name="wrist_roll" class="visual" size="0.098 0.051" pos="0 0 0.121" quat="0 1 0 0" type="cylinder"/>
                  <geom name="flange" class="visual" size="0.112 0.014" pos="0 0 0.186" quat="0 1 0 0" type="cylinder" material="puma_metal"/>
                  <geom name="torch" class="visual" size="0.056 0.5475" pos="0 0 0.7475" quat="0 1 0 0" type="cylinder" material="puma_dark"/>
                  <geom name="torch_nozzle" class="visual" size="0.0336 0.0525" pos="0 0 1.3475" quat="0 1 0 0" type="cylinder" material="torch_copper"/>
                  <geom name="torch_collision" class="collision" size="0.056 0.509" pos="0 0 0.765" quat="0 1 0 0" type="capsule"/>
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
    <general name="act1" joint="joint1" ctrlrange="-2.79253 2.79253" input="pos" biastype="affine" gainprm="5700000" biasprm="0 -5700000 -160000"/>
    <general name="act2" joint="joint2" ctrlrange="-0.785398 3.92699" input="pos" biastype="affine" gainprm="6700000" biasprm="0 -6700000 -190000"/>
    <general name="act3" joint="joint3" ctrlrange="-3.92699 0.785398" input="pos" biastype="affine" gainprm="1200000" biasprm="0 -1200000 -34000"/>
    <general name="act4" joint="joint4" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="250000" biasprm="0 -250000 -7100"/>
    <general name="act5" joint="joint5" ctrlrange="-1.74533 1.74533" input="pos" biastype="affine" gainprm="220000" biasprm="0 -220000 -6300"/>
    <general name="act6" joint="joint6" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="250000" biasprm="0 -250000 -7100"/>
  </actuator>

  <custom>
    <numeric name="paper_dimensions" size="7" data="1.3 1.5 1.5 0.5 0.2 1.2 0"/>
    <numeric name="puma_dh" size="5" data="1.3 1.5 0 0.5 1.5"/>
    <numeric name="tool" size="3" data="0.2 0 1.4"/>
    <numeric name="joint_speed_limits" size="6" data="1.74533 1.65806 1.74533 2.61799 2.26893 1.91986"/>
    <numeric name="joint_accel_limits" size="6" data="0.785398 0.698132 1.309 1.22173 1.5708 1.39626"/>
  </custom>

  <keyframe>
    <key name="home" qpos="0 0.6 -2 0 -1.2 0" ctrl="0 0.6 -2 0 -1.2 0"/>
  </keyframe>
</mujoco>
