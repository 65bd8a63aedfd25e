<mujoco model="irb2400_frame_weld placed">
  <compiler angle="radian" />
  <option integrator="implicitfast" />
  <size nkey="2" />
  <statistic extent="2" center="1 -0.6 0.8" />
  <visual>
    <global azimuth="120" elevation="-25" />
    <quality shadowsize="2048" />
    <headlight ambient="0.3 0.3 0.3" diffuse="0.55 0.55 0.55" specular="0 0 0" />
    <rgba haze="0.15 0.25 0.35 1" />
  </visual>
  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2" />
    </default>
    <default class="collision">
      <geom group="3" rgba="0.9 0.4 0.2 0.4" />
    </default>
    <default class="robot/main">
      <default class="robot/irb2400">
        <joint damping="5" axis="0 1 0" />
        <site size="0.01 0.005 0.005" group="4" rgba="1 0.2 0.2 1" />
        <default class="robot/visual">
          <geom contype="0" conaffinity="0" group="2" material="abb_orange" />
        </default>
        <default class="robot/collision">
          <geom group="3" rgba="0.9 0.4 0.2 0.4" />
        </default>
      </default>
    </default>
  </default>
  <asset>
    <texture type="skybox" colorspace="auto" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072" />
    <texture type="2d" colorspace="auto" name="shopfloor" builtin="checker" mark="edge" rgb1="0.32 0.33 0.34" rgb2="0.28 0.29 0.3" markrgb="0.5 0.5 0.5" width="300" height="300" />
    <material name="shopfloor" texture="shopfloor" texrepeat="4 4" texuniform="true" reflectance="0.1" />
    <material name="tube_steel" rgba="0.46 0.48 0.5 1" />
    <material name="strip_steel" specular="0.6" shininess="0.6" rgba="0.58 0.6 0.62 1" />
    <material name="tube_bore" rgba="0.12 0.12 0.13 1" />
    <material name="weld_bead" specular="0.6" rgba="0.25 0.22 0.2 1" />
    <material name="positioner_blue" specular="0.3" shininess="0.3" rgba="0.16 0.32 0.58 1" />
    <material name="table_steel" specular="0.4" shininess="0.4" rgba="0.36 0.37 0.39 1" />
    <material name="clamp_black" specular="0.4" rgba="0.08 0.08 0.09 1" />
    <material name="clamp_red" specular="0.4" rgba="0.75 0.12 0.1 1" />
    <material name="column_grey" specular="0.2" rgba="0.55 0.56 0.52 1" />
    <material name="fence_yellow" specular="0.3" rgba="0.95 0.78 0.1 1" />
    <material name="fence_mesh" rgba="0.3 0.3 0.32 0.35" />
    <material name="robot/abb_orange" specular="0.3" shininess="0.4" rgba="0.93 0.42 0.05 1" />
    <material name="robot/abb_grey" specular="0.3" rgba="0.33 0.34 0.36 1" />
    <material name="robot/abb_dark" specular="0.2" rgba="0.1 0.1 0.11 1" />
    <material name="robot/abb_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1" />
    <material name="robot/torch_copper" specular="0.7" shininess="0.7" rgba="0.78 0.5 0.25 1" />
  </asset>
  <worldbody>
    <geom name="floor" class="visual" size="4 4 0.05" type="plane" material="shopfloor" />
    <geom name="floor_collision" class="collision" size="4 4 0.05" type="plane" />
    <geom name="column" class="visual" size="0.15 0.15 1.6" pos="0.2 -1.35 1.6" type="box" material="column_grey" />
    <geom name="column_collision" class="collision" size="0.15 0.15 1.6" pos="0.2 -1.35 1.6" type="box" />
    <geom name="fence_mesh" class="visual" size="1.6 0.005 0.95" pos="1.1 -2.1 1.05" type="box" material="fence_mesh" />
    <geom name="fence_post_a" class="visual" size="0.02 0.02 1" pos="-0.5 -2.1 1" type="box" material="fence_yellow" />
    <geom name="fence_post_b" class="visual" size="0.02 0.02 1" pos="1.1 -2.1 1" type="box" material="fence_yellow" />
    <geom name="fence_post_c" class="visual" size="0.02 0.02 1" pos="2.7 -2.1 1" type="box" material="fence_yellow" />
    <geom name="fence_rail_top" class="visual" size="1.6 0.02 0.02" pos="1.1 -2.1 2" type="box" material="fence_yellow" />
    <geom name="fence_rail_low" class="visual" size="1.6 0.02 0.02" pos="1.1 -2.1 0.12" type="box" material="fence_yellow" />
    <geom name="fence_collision" class="collision" size="1.6 0.02 1" pos="1.1 -2.1 1" type="box" />
    <site name="robot_mount" size="0.02" pos="1.1 -1.25 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475" group="4" />
    <camera name="front" quat="0.742846 0.420207 0.256596 0.453613" pos="3 -1.9 2" fovy="50" />
    <camera name="overview" quat="0.804971 0.453405 0.187806 0.33343" pos="3.8 -3.6 3" />
    <camera name="seam" quat="0.761819 0.50564 0.223922 0.337371" pos="1.75 -0.95 1.25" fovy="40" />
    <light name="top" pos="1 -0.8 3.5" diffuse="0.6 0.6 0.6" type="directional" />
    <light name="fill" castshadow="false" pos="-1.5 -2 2.5" dir="0.662266 0.529813 -0.529813" diffuse="0.35 0.35 0.35" />
    <body name="positioner" pos="1.1 0.0 0.0">
      <geom name="pedestal" class="visual" size="0.35 0.3 0.3" pos="0 0 0.3" type="box" material="positioner_blue" />
      <geom name="yoke" class="visual" size="0.25 0.25 0.06" pos="0 0 0.66" type="box" material="positioner_blue" />
      <geom name="tilt_axis" class="visual" size="0.07 0.32" pos="0 0 0.66" quat="0.707107 0.707107 0 0" type="cylinder" material="clamp_black" />
      <geom name="table" class="visual" size="0.75 0.5 0.02" pos="0 0 0.76" type="box" material="table_steel" />
      <geom name="pedestal_collision" class="collision" size="0.35 0.32 0.36" pos="0 0 0.36" type="box" />
      <geom name="table_collision" class="collision" size="0.75 0.5 0.02" pos="0 0 0.76" type="box" />
    </body>
    <body name="frame" pos="1.1 0.0 0.78">
      <geom name="rail_a" class="visual" size="0.65 0.05 0.05" pos="0 -0.35 0.05" type="box" material="tube_steel" />
      <geom name="rail_b" class="visual" size="0.65 0.05 0.05" pos="0 0.35 0.05" type="box" material="tube_steel" />
      <geom name="rail_a_bore_w" class="visual" size="0.0005 0.045 0.045" pos="-0.6505 -0.35 0.05" type="box" material="tube_bore" />
      <geom name="rail_a_bore_e" class="visual" size="0.0005 0.045 0.045" pos="0.6505 -0.35 0.05" type="box" material="tube_bore" />
      <geom name="rail_b_bore_w" class="visual" size="0.0005 0.045 0.045" pos="-0.6505 0.35 0.05" type="box" material="tube_bore" />
      <geom name="rail_b_bore_e" class="visual" size="0.0005 0.045 0.045" pos="0.6505 0.35 0.05" type="box" material="tube_bore" />
      <geom name="cross_w" class="visual" size="0.04 0.3 0.04" pos="-0.61 0 0.04" type="box" material="tube_steel" />
      <geom name="cross_m" class="visual" size="0.04 0.3 0.04" pos="0 0 0.04" type="box" material="tube_steel" />
      <geom name="cross_e" class="visual" size="0.04 0.3 0.04" pos="0.61 0 0.04" type="box" material="tube_steel" />
      <geom name="strip" class="visual" size="0.3 0.005 0.03" pos="0 -0.35 0.13" type="box" material="strip_steel" />
      <geom name="tack_w" class="visual" size="0.003 0.01" pos="-0.28 -0.356 0.101" quat="0.707107 0 -0.707107 0" type="capsule" material="weld_bead" />
      <geom name="tack_e" class="visual" size="0.003 0.01" pos="0.28 -0.356 0.101" quat="0.707107 0 -0.707107 0" type="capsule" material="weld_bead" />
      <geom name="seam_mark" class="visual" size="0.0008 0.25" pos="0 -0.3555 0.1005" quat="0.707107 0 -0.707107 0" type="capsule" material="tube_bore" />
      <geom name="rail_a_collision" class="collision" size="0.65 0.05 0.049" pos="0 -0.35 0.049" type="box" />
      <geom name="rail_b_collision" class="collision" size="0.65 0.05 0.05" pos="0 0.35 0.05" type="box" />
      <geom name="cross_collision" class="collision" size="0.65 0.3 0.04" pos="0 0 0.04" type="box" />
      <geom name="strip_collision" class="collision" size="0.3 0.004 0.029" pos="0 -0.349 0.131" type="box" />
      <geom name="clamp_a1" class="visual" size="0.03 0.04 0.02" pos="-0.48 -0.45 0.02" type="box" material="clamp_black" />
      <geom name="clamp_a2" class="visual" size="0.03 0.04 0.02" pos="0.48 -0.45 0.02" type="box" material="clamp_black" />
      <geom name="clamp_b1" class="visual" size="0.03 0.04 0.02" pos="-0.48 0.45 0.02" type="box" material="clamp_black" />
      <geom name="clamp_b2" class="visual" size="0.03 0.04 0.02" pos="0.48 0.45 0.02" type="box" material="clamp_black" />
      <geom name="clamp_arm_a1" class="visual" size="0.008 0.0531507" pos="-0.48 -0.41 0.075" quat="0.413216 0.910633 0 0" type="capsule" material="clamp_black" />
      <geom name="clamp_arm_a2" class="visual" size="0.008 0.0531507" pos="0.48 -0.41 0.075" quat="0.413216 0.910633 0 0" type="capsule" material="clamp_black" />
      <geom name="clamp_arm_b1" class="visual" size="0.008 0.0531507" pos="-0.48 0.41 0.075" quat="0.413216 -0.910633 0 0" type="capsule" material="clamp_black" />
      <geom name="clamp_arm_b2" class="visual" size="0.008 0.0531507" pos="0.48 0.41 0.075" quat="0.413216 -0.910633 0 0" type="capsule" material="clamp_black" />
      <geom name="clamp_handle_a1" class="visual" size="0.014 0.122577" pos="-0.48 -0.475 0.16" quat="0.102517 -0.994731 0 0" type="capsule" material="clamp_red" />
      <geom name="clamp_handle_a2" class="visual" size="0.014 0.122577" pos="0.48 -0.475 0.16" quat="0.102517 -0.994731 0 0" type="capsule" material="clamp_red" />
      <geom name="clamp_handle_b1" class="visual" size="0.014 0.122577" pos="-0.48 0.475 0.16" quat="0.102517 0.994731 0 0" type="capsule" material="clamp_red" />
      <geom name="clamp_handle_b2" class="visual" size="0.014 0.122577" pos="0.48 0.475 0.16" quat="0.102517 0.994731 0 0" type="capsule" material="clamp_red" />
      <geom name="clamp_a1_collision" class="collision" size="0.02 0.122577" pos="-0.48 -0.475 0.16" quat="0.102517 -0.994731 0 0" type="capsule" />
      <geom name="clamp_a2_collision" class="collision" size="0.02 0.122577" pos="0.48 -0.475 0.16" quat="0.102517 -0.994731 0 0" type="capsule" />
      <geom name="clamp_b1_collision" class="collision" size="0.02 0.122577" pos="-0.48 0.475 0.16" quat="0.102517 0.994731 0 0" type="capsule" />
      <geom name="clamp_b2_collision" class="collision" size="0.02 0.122577" pos="0.48 0.475 0.16" quat="0.102517 0.994731 0 0" type="capsule" />
    </body>
    <frame name="placement_base" pos="1.1435913557598987 -1.699821345818877 0.0" quat="0.059288621653089915 0.0 0.0 0.9982408824239151">
      <body name="robot/base" childclass="robot/irb2400">
        <inertial pos="-0.03 0 0.12" mass="100" diaginertia="2.5 3.2 4.2" />
        <geom name="robot/base_foot" class="robot/visual" size="0.3 0.26 0.04" pos="-0.05 0 0.04" type="box" material="robot/abb_grey" />
        <geom name="robot/base_column" class="robot/visual" size="0.22 0.11" pos="0 0 0.19" quat="0 1 0 0" type="cylinder" material="robot/abb_orange" />
        <geom name="robot/base_collision" class="robot/collision" size="0.3 0.26 0.04" pos="-0.05 0 0.04" type="box" />
        <geom name="robot/base_column_collision" class="robot/collision" size="0.22 0.11" pos="0 0 0.19" quat="0 1 0 0" type="cylinder" />
        <body name="robot/link1">
          <inertial pos="0.02 0 0.45" mass="125" diaginertia="2.94 3.11 3.5" />
          <joint name="robot/joint1" range="-3.14159 3.14159" actuatorfrcrange="-1000 1000" armature="4.32" damping="10" axis="0.0 0.0 1.0" />
          <geom name="robot/turntable" class="robot/visual" size="0.21 0.06" pos="0 0 0.36" quat="0 1 0 0" type="cylinder" material="robot/abb_grey" />
          <geom name="robot/shoulder_housing" class="robot/visual" size="0.19 0.17 0.1" pos="0.02 0 0.5" type="box" material="robot/abb_orange" />
          <geom name="robot/shoulder_hub" class="robot/visual" size="0.12 0.2" pos="0.1 0 0.615" quat="0.707107 0.707107 0 0" type="cylinder" material="robot/abb_orange" />
          <geom name="robot/axis2_motor" class="robot/visual" size="0.07 0.065" pos="0.1 0.265 0.615" quat="0.707107 0.707107 0 0" type="cylinder" material="robot/abb_dark" />
          <geom name="robot/axis1_motor" class="robot/visual" size="0.06 0.09" pos="-0.14 -0.06 0.51" quat="0 1 0 0" type="cylinder" material="robot/abb_dark" />
          <geom name="robot/turntable_collision" class="robot/collision" size="0.21 0.06" pos="0 0 0.36" quat="0 1 0 0" type="cylinder" />
          <geom name="robot/shoulder_collision" class="robot/collision" size="0.19 0.17 0.1" pos="0.02 0 0.5" type="box" />
          <geom name="robot/shoulder_hub_collision" class="robot/collision" size="0.12 0.265" pos="0.1 0.065 0.615" quat="0.707107 0.707107 0 0" type="cylinder" />
          <body name="robot/link2" pos="0.1 0.0 0.615">
            <inertial pos="0 0 0.3525" mass="52" diaginertia="3.27 3.24 0.251" />
            <joint name="robot/joint2" range="-1.74533 1.91986" actuatorfrcrange="-2600 2600" armature="4.32" />
            <geom name="robot/lower_arm" class="robot/visual" size="0.065 0.075 0.3525" pos="0 0 0.3525" type="box" material="robot/abb_orange" />
            <geom name="robot/elbow_hub" class="robot/visual" size="0.1 0.13" pos="0 0 0.705" quat="0.707107 0.707107 0 0" type="cylinder" material="robot/abb_grey" />
            <geom name="robot/lower_arm_collision" class="robot/collision" size="0.085 0.24" pos="0 0 0.36" quat="0 1 0 0" type="capsule" />
            <body name="robot/link3" pos="0.0 0.0 0.705">
              <inertial pos="-0.03 0 0.13" mass="65" diaginertia="0.732 2.005 2.005" />
              <joint name="robot/joint3" range="-1.0472 1.13446" actuatorfrcrange="-700 700" armature="4.32" />
              <geom name="robot/elbow_housing" class="robot/visual" size="0.2 0.12 0.1" pos="-0.02 0 0.135" type="box" material="robot/abb_orange" />
              <geom name="robot/wrist_motors" class="robot/visual" size="0.07 0.1 0.085" pos="-0.27 0 0.135" type="box" material="robot/abb_dark" />
              <geom name="robot/elbow_collision" class="robot/collision" size="0.27 0.12 0.1" pos="-0.07 0 0.135" type="box" />
              <body name="robot/link4" pos="0.258 0.0 0.135">
                <inertial pos="0.22 0 0" mass="28" diaginertia="0.0896 0.628 0.628" />
                <joint name="robot/joint4" range="-3.49066 3.49066" actuatorfrcrange="-60 60" armature="0.32" damping="2" axis="1.0 0.0 0.0" />
                <geom name="robot/forearm" class="robot/visual" size="0.075 0.254" pos="0.176 0 0" quat="0.707107 0 -0.707107 0" type="cylinder" material="robot/abb_orange" />
                <geom name="robot/forearm_collar" class="robot/visual" size="0.08 0.01" pos="-0.068 0 0" quat="0.707107 0 -0.707107 0" type="cylinder" material="robot/abb_grey" />
                <geom name="robot/wrist_fork_l" class="robot/visual" size="0.06 0.013 0.06" pos="0.46 0.062 0" type="box" material="robot/abb_orange" />
                <geom name="robot/wrist_fork_r" class="robot/visual" size="0.06 0.013 0.06" pos="0.46 -0.062 0" type="box" material="robot/abb_orange" />
                <geom name="robot/forearm_collision" class="robot/collision" size="0.078 0.175" pos="0.235 0 0" quat="0.707107 0 -0.707107 0" type="capsule" />
                <body name="robot/link5" pos="0.497 0.0 0.0">
                  <inertial pos="0.01 0 0" mass="8" diaginertia="0.02 0.025 0.02" />
                  <joint name="robot/joint5" range="-2.0944 2.0944" actuatorfrcrange="-60 60" armature="0.32" damping="2" />
                  <geom name="robot/wrist" class="robot/visual" size="0.058 0.049" quat="0.707107 0.707107 0 0" type="cylinder" material="robot/abb_grey" />
                  <geom name="robot/wrist_nose" class="robot/visual" size="0.045 0.035" pos="0.035 0 0" quat="0.707107 0 -0.707107 0" type="cylinder" material="robot/abb_orange" />
                  <geom name="robot/wrist_collision" class="robot/collision" size="0.06" />
                  <body name="robot/link6" pos="0.085 0.0 0.0">
                    <inertial pos="0.1 0 -0.01" mass="2" diaginertia="0.002 0.015 0.015" />
                    <joint name="robot/joint6" range="-6.98132 6.98132" actuatorfrcrange="-30 30" armature="0.32" damping="1" axis="1.0 0.0 0.0" />
                    <geom name="robot/flange" class="robot/visual" size="0.04 0.0075" pos="-0.0075 0 0" quat="0.707107 0 -0.707107 0" type="cylinder" material="robot/abb_metal" />
                    <geom name="robot/torch_mount" class="robot/visual" size="0.03 0.025" pos="0.025 0 0" quat="0.707107 0 -0.707107 0" type="cylinder" material="robot/abb_dark" />
                    <geom name="robot/torch_neck" class="robot/visual" size="0.017 0.1" pos="0.15 0 0" quat="0.707107 0 -0.707107 0" type="cylinder" material="robot/abb_dark" />
                    <geom name="robot/torch_bend" class="robot/visual" size="0.017" pos="0.25 0 0" material="robot/abb_dark" />
                    <geom name="robot/torch_tip" class="robot/visual" size="0.015 0.0275" pos="0.275498 0 -0.0103017" quat="0.829038 0 -0.559193 0" type="cylinder" material="robot/abb_dark" />
                    <geom name="robot/torch_nozzle" class="robot/visual" size="0.011 0.015" pos="0.314903 0 -0.0262225" quat="0.829038 0 -0.559193 0" type="cylinder" material="robot/torch_copper" />
                    <geom name="robot/torch_collision" class="robot/collision" size="0.03 0.11" pos="0.13 0 0" quat="0.707107 0 -0.707107 0" type="capsule" />
                    <site name="robot/attachment_site" quat="0.7071067811865476 0.0 0.7071067811865476 0.0" />
                    <site name="robot/tcp" pos="0.342718 0.0 -0.0374607" quat="0.559193 0.0 0.829038 0.0" />
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </frame>
    <body name="path">
      <geom name="path_seg0" size="0.00420784 0.00125628" pos="0.851256 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg1" size="0.00420784 0.00125628" pos="0.853769 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg2" size="0.00420784 0.00125628" pos="0.856281 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg3" size="0.00420784 0.00125628" pos="0.858794 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg4" size="0.00420784 0.00125628" pos="0.861307 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg5" size="0.00420784 0.00125628" pos="0.863819 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg6" size="0.00420784 0.00125628" pos="0.866332 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg7" size="0.00420784 0.00125628" pos="0.868844 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg8" size="0.00420784 0.00125628" pos="0.871357 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg9" size="0.00420784 0.00125628" pos="0.873869 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg10" size="0.00420784 0.00125628" pos="0.876382 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg11" size="0.00420784 0.00125628" pos="0.878894 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg12" size="0.00420784 0.00125628" pos="0.881407 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg13" size="0.00420784 0.00125628" pos="0.88392 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg14" size="0.00420784 0.00125628" pos="0.886432 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg15" size="0.00420784 0.00125628" pos="0.888945 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg16" size="0.00420784 0.00125628" pos="0.891457 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg17" size="0.00420784 0.00125628" pos="0.89397 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg18" size="0.00420784 0.00125628" pos="0.896482 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg19" size="0.00420784 0.00125628" pos="0.898995 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg20" size="0.00420784 0.00125628" pos="0.901508 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg21" size="0.00420784 0.00125628" pos="0.90402 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg22" size="0.00420784 0.00125628" pos="0.906533 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg23" size="0.00420784 0.00125628" pos="0.909045 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg24" size="0.00420784 0.00125628" pos="0.911558 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg25" size="0.00420784 0.00125628" pos="0.91407 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg26" size="0.00420784 0.00125628" pos="0.916583 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg27" size="0.00420784 0.00125628" pos="0.919095 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg28" size="0.00420784 0.00125628" pos="0.921608 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg29" size="0.00420784 0.00125628" pos="0.924121 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg30" size="0.00420784 0.00125628" pos="0.926633 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg31" size="0.00420784 0.00125628" pos="0.929146 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg32" size="0.00420784 0.00125628" pos="0.931658 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg33" size="0.00420784 0.00125628" pos="0.934171 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg34" size="0.00420784 0.00125628" pos="0.936683 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg35" size="0.00420784 0.00125628" pos="0.939196 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg36" size="0.00420784 0.00125628" pos="0.941709 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg37" size="0.00420784 0.00125628" pos="0.944221 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg38" size="0.00420784 0.00125628" pos="0.946734 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg39" size="0.00420784 0.00125628" pos="0.949246 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg40" size="0.00420784 0.00125628" pos="0.951759 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg41" size="0.00420784 0.00125628" pos="0.954271 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg42" size="0.00420784 0.00125628" pos="0.956784 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg43" size="0.00420784 0.00125628" pos="0.959296 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg44" size="0.00420784 0.00125628" pos="0.961809 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg45" size="0.00420784 0.00125628" pos="0.964322 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg46" size="0.00420784 0.00125628" pos="0.966834 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg47" size="0.00420784 0.00125628" pos="0.969347 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg48" size="0.00420784 0.00125628" pos="0.971859 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg49" size="0.00420784 0.00125628" pos="0.974372 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg50" size="0.00420784 0.00125628" pos="0.976884 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg51" size="0.00420784 0.00125628" pos="0.979397 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg52" size="0.00420784 0.00125628" pos="0.98191 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg53" size="0.00420784 0.00125628" pos="0.984422 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg54" size="0.00420784 0.00125628" pos="0.986935 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg55" size="0.00420784 0.00125628" pos="0.989447 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg56" size="0.00420784 0.00125628" pos="0.99196 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg57" size="0.00420784 0.00125628" pos="0.994472 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg58" size="0.00420784 0.00125628" pos="0.996985 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg59" size="0.00420784 0.00125628" pos="0.999497 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg60" size="0.00420784 0.00125628" pos="1.00201 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg61" size="0.00420784 0.00125628" pos="1.00452 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg62" size="0.00420784 0.00125628" pos="1.00704 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg63" size="0.00420784 0.00125628" pos="1.00955 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg64" size="0.00420784 0.00125628" pos="1.01206 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg65" size="0.00420784 0.00125628" pos="1.01457 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg66" size="0.00420784 0.00125628" pos="1.01709 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg67" size="0.00420784 0.00125628" pos="1.0196 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg68" size="0.00420784 0.00125628" pos="1.02211 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg69" size="0.00420784 0.00125628" pos="1.02462 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg70" size="0.00420784 0.00125628" pos="1.02714 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg71" size="0.00420784 0.00125628" pos="1.02965 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg72" size="0.00420784 0.00125628" pos="1.03216 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg73" size="0.00420784 0.00125628" pos="1.03467 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg74" size="0.00420784 0.00125628" pos="1.03719 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg75" size="0.00420784 0.00125628" pos="1.0397 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg76" size="0.00420784 0.00125628" pos="1.04221 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg77" size="0.00420784 0.00125628" pos="1.04472 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg78" size="0.00420784 0.00125628" pos="1.04724 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg79" size="0.00420784 0.00125628" pos="1.04975 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg80" size="0.00420784 0.00125628" pos="1.05226 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg81" size="0.00420784 0.00125628" pos="1.05477 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg82" size="0.00420784 0.00125628" pos="1.05729 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg83" size="0.00420784 0.00125628" pos="1.0598 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg84" size="0.00420784 0.00125628" pos="1.06231 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg85" size="0.00420784 0.00125628" pos="1.06482 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg86" size="0.00420784 0.00125628" pos="1.06734 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg87" size="0.00420784 0.00125628" pos="1.06985 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg88" size="0.00420784 0.00125628" pos="1.07236 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg89" size="0.00420784 0.00125628" pos="1.07487 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg90" size="0.00420784 0.00125628" pos="1.07739 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg91" size="0.00420784 0.00125628" pos="1.0799 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg92" size="0.00420784 0.00125628" pos="1.08241 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg93" size="0.00420784 0.00125628" pos="1.08492 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg94" size="0.00420784 0.00125628" pos="1.08744 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg95" size="0.00420784 0.00125628" pos="1.08995 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg96" size="0.00420784 0.00125628" pos="1.09246 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg97" size="0.00420784 0.00125628" pos="1.09497 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg98" size="0.00420784 0.00125628" pos="1.09749 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg99" size="0.00420784 0.00125628" pos="1.1 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg100" size="0.00420784 0.00125628" pos="1.10251 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg101" size="0.00420784 0.00125628" pos="1.10503 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg102" size="0.00420784 0.00125628" pos="1.10754 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg103" size="0.00420784 0.00125628" pos="1.11005 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg104" size="0.00420784 0.00125628" pos="1.11256 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg105" size="0.00420784 0.00125628" pos="1.11508 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg106" size="0.00420784 0.00125628" pos="1.11759 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg107" size="0.00420784 0.00125628" pos="1.1201 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg108" size="0.00420784 0.00125628" pos="1.12261 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg109" size="0.00420784 0.00125628" pos="1.12513 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg110" size="0.00420784 0.00125628" pos="1.12764 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg111" size="0.00420784 0.00125628" pos="1.13015 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg112" size="0.00420784 0.00125628" pos="1.13266 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg113" size="0.00420784 0.00125628" pos="1.13518 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg114" size="0.00420784 0.00125628" pos="1.13769 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg115" size="0.00420784 0.00125628" pos="1.1402 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg116" size="0.00420784 0.00125628" pos="1.14271 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg117" size="0.00420784 0.00125628" pos="1.14523 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg118" size="0.00420784 0.00125628" pos="1.14774 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg119" size="0.00420784 0.00125628" pos="1.15025 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg120" size="0.00420784 0.00125628" pos="1.15276 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg121" size="0.00420784 0.00125628" pos="1.15528 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg122" size="0.00420784 0.00125628" pos="1.15779 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg123" size="0.00420784 0.00125628" pos="1.1603 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg124" size="0.00420784 0.00125628" pos="1.16281 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg125" size="0.00420784 0.00125628" pos="1.16533 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg126" size="0.00420784 0.00125628" pos="1.16784 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg127" size="0.00420784 0.00125628" pos="1.17035 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg128" size="0.00420784 0.00125628" pos="1.17286 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg129" size="0.00420784 0.00125628" pos="1.17538 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg130" size="0.00420784 0.00125628" pos="1.17789 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg131" size="0.00420784 0.00125628" pos="1.1804 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg132" size="0.00420784 0.00125628" pos="1.18291 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg133" size="0.00420784 0.00125628" pos="1.18543 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg134" size="0.00420784 0.00125628" pos="1.18794 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg135" size="0.00420784 0.00125628" pos="1.19045 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg136" size="0.00420784 0.00125628" pos="1.19296 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg137" size="0.00420784 0.00125628" pos="1.19548 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg138" size="0.00420784 0.00125628" pos="1.19799 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg139" size="0.00420784 0.00125628" pos="1.2005 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg140" size="0.00420784 0.00125628" pos="1.20302 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg141" size="0.00420784 0.00125628" pos="1.20553 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg142" size="0.00420784 0.00125628" pos="1.20804 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg143" size="0.00420784 0.00125628" pos="1.21055 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg144" size="0.00420784 0.00125628" pos="1.21307 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg145" size="0.00420784 0.00125628" pos="1.21558 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg146" size="0.00420784 0.00125628" pos="1.21809 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg147" size="0.00420784 0.00125628" pos="1.2206 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg148" size="0.00420784 0.00125628" pos="1.22312 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg149" size="0.00420784 0.00125628" pos="1.22563 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg150" size="0.00420784 0.00125628" pos="1.22814 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg151" size="0.00420784 0.00125628" pos="1.23065 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg152" size="0.00420784 0.00125628" pos="1.23317 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg153" size="0.00420784 0.00125628" pos="1.23568 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg154" size="0.00420784 0.00125628" pos="1.23819 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg155" size="0.00420784 0.00125628" pos="1.2407 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg156" size="0.00420784 0.00125628" pos="1.24322 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg157" size="0.00420784 0.00125628" pos="1.24573 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg158" size="0.00420784 0.00125628" pos="1.24824 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg159" size="0.00420784 0.00125628" pos="1.25075 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg160" size="0.00420784 0.00125628" pos="1.25327 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg161" size="0.00420784 0.00125628" pos="1.25578 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg162" size="0.00420784 0.00125628" pos="1.25829 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg163" size="0.00420784 0.00125628" pos="1.2608 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg164" size="0.00420784 0.00125628" pos="1.26332 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg165" size="0.00420784 0.00125628" pos="1.26583 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg166" size="0.00420784 0.00125628" pos="1.26834 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg167" size="0.00420784 0.00125628" pos="1.27085 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg168" size="0.00420784 0.00125628" pos="1.27337 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg169" size="0.00420784 0.00125628" pos="1.27588 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg170" size="0.00420784 0.00125628" pos="1.27839 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg171" size="0.00420784 0.00125628" pos="1.2809 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg172" size="0.00420784 0.00125628" pos="1.28342 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg173" size="0.00420784 0.00125628" pos="1.28593 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg174" size="0.00420784 0.00125628" pos="1.28844 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg175" size="0.00420784 0.00125628" pos="1.29095 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg176" size="0.00420784 0.00125628" pos="1.29347 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg177" size="0.00420784 0.00125628" pos="1.29598 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg178" size="0.00420784 0.00125628" pos="1.29849 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg179" size="0.00420784 0.00125628" pos="1.30101 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg180" size="0.00420784 0.00125628" pos="1.30352 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg181" size="0.00420784 0.00125628" pos="1.30603 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg182" size="0.00420784 0.00125628" pos="1.30854 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg183" size="0.00420784 0.00125628" pos="1.31106 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg184" size="0.00420784 0.00125628" pos="1.31357 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg185" size="0.00420784 0.00125628" pos="1.31608 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg186" size="0.00420784 0.00125628" pos="1.31859 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg187" size="0.00420784 0.00125628" pos="1.32111 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg188" size="0.00420784 0.00125628" pos="1.32362 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg189" size="0.00420784 0.00125628" pos="1.32613 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg190" size="0.00420784 0.00125628" pos="1.32864 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg191" size="0.00420784 0.00125628" pos="1.33116 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg192" size="0.00420784 0.00125628" pos="1.33367 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg193" size="0.00420784 0.00125628" pos="1.33618 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg194" size="0.00420784 0.00125628" pos="1.33869 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg195" size="0.00420784 0.00125628" pos="1.34121 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg196" size="0.00420784 0.00125628" pos="1.34372 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg197" size="0.00420784 0.00125628" pos="1.34623 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg198" size="0.00420784 0.00125628" pos="1.34874 -0.355 0.88" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="node0" size="0.0109404" pos="0.85 -0.355 0.88" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node0_axis" size="0.0025247 0.025247" pos="0.845616 -0.372581 0.897581" quat="0.389638 -0.893604 0.222833 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node1" size="0.0109404" pos="1.1 -0.355 0.88" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node1_axis" size="0.0025247 0.025247" pos="1.09562 -0.372581 0.897581" quat="0.389638 -0.893604 0.222833 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node2" size="0.0109404" pos="1.35 -0.355 0.88" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node2_axis" size="0.0025247 0.025247" pos="1.34562 -0.372581 0.897581" quat="0.389638 -0.893604 0.222833 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <site name="path_start" size="0.00631176" pos="0.85 -0.355 0.88" quat="0.3812272063696535 -0.9203638919632243 0.0333530587850026 -0.0805214068653804" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="path_end" size="0.00631176" pos="1.35 -0.355 0.88" quat="0.3812272063696535 -0.9203638919632243 0.0333530587850026 -0.0805214068653804" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node0_pose" size="0.00631176" pos="0.85 -0.355 0.88" quat="0.3812272063696535 -0.9203638919632243 0.0333530587850026 -0.0805214068653804" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node1_pose" size="0.00631176" pos="1.1 -0.355 0.88" quat="0.3812272063696535 -0.9203638919632243 0.0333530587850026 -0.0805214068653804" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node2_pose" size="0.00631176" pos="1.35 -0.355 0.88" quat="0.3812272063696535 -0.9203638919632243 0.0333530587850026 -0.0805214068653804" group="5" rgba="0.1 0.75 0.95 1" />
    </body>
  </worldbody>
  <actuator>
    <general name="robot/act1" joint="robot/joint1" ctrlrange="-3.14159 3.14159" input="pos" biastype="affine" gainprm="72000" biasprm="0 -72000 -2000" />
    <general name="robot/act2" joint="robot/joint2" ctrlrange="-1.74533 1.91986" input="pos" biastype="affine" gainprm="250000" biasprm="0 -250000 -7100" />
    <general name="robot/act3" joint="robot/joint3" ctrlrange="-1.0472 1.13446" input="pos" biastype="affine" gainprm="54000" biasprm="0 -54000 -1500" />
    <general name="robot/act4" joint="robot/joint4" ctrlrange="-3.49066 3.49066" input="pos" biastype="affine" gainprm="1100" biasprm="0 -1100 -32" />
    <general name="robot/act5" joint="robot/joint5" ctrlrange="-2.0944 2.0944" input="pos" biastype="affine" gainprm="1100" biasprm="0 -1100 -30" />
    <general name="robot/act6" joint="robot/joint6" ctrlrange="-6.98132 6.98132" input="pos" biastype="affine" gainprm="810" biasprm="0 -810 -23" />
  </actuator>
  <custom>
    <numeric name="robot/opw_parameters" size="7" data="0.1 -0.135 0 0.615 0.705 0.755 0.085" />
    <numeric name="robot/opw_offsets" size="6" data="0 0 -1.5708 0 0 0" />
    <numeric name="robot/opw_signs" size="6" data="1 1 1 1 1 1" />
    <numeric name="robot/joint_speed_limits" size="6" data="2.61799 2.61799 2.61799 6.28319 6.28319 7.85398" />
    <numeric name="robot/joint_accel_limits" size="6" data="5.23599 5.23599 5.23599 12.5664 12.5664 15.708" />
  </custom>
  <keyframe>
    <key name="start" qpos="1.9166991362723609 -1.6302161069871026 -0.418729463285922 -3.0928565993716965 1.8571507376528504 -1.3968475584409967" ctrl="1.9166991362723609 -1.6302161069871026 -0.418729463285922 -3.0928565993716965 1.8571507376528504 -1.3968475584409967" />
    <key name="robot/home" qpos="0 0 0 0 0.523599 0" ctrl="0 0 0 0 0.523599 0" />
  </keyframe>
</mujoco>
