<mujoco model="ur5e_dispense placed">
  <compiler angle="radian" />
  <option integrator="implicitfast" />
  <size nkey="2" />
  <statistic extent="1.3" center="0.1 0 0.9" />
  <visual>
    <global azimuth="150" elevation="-25" />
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
      <default class="robot/ur5e">
        <joint range="-6.28319 6.28319" />
        <site size="0.01 0.005 0.005" group="4" rgba="1 0.2 0.2 1" />
        <default class="robot/size3">
          <joint actuatorfrcrange="-150 150" armature="0.1" damping="2" />
          <default class="robot/size3_elbow">
            <joint range="-3.14159 3.14159" />
          </default>
        </default>
        <default class="robot/size1">
          <joint actuatorfrcrange="-28 28" armature="0.1" damping="0.5" />
        </default>
        <default class="robot/visual">
          <geom contype="0" conaffinity="0" group="2" material="ur_linkgray" />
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
    <material name="table_top" specular="0.4" shininess="0.3" rgba="0.45 0.47 0.5 1" />
    <material name="alu" specular="0.6" rgba="0.72 0.73 0.75 1" />
    <material name="fixture_blue" specular="0.3" shininess="0.3" rgba="0.16 0.32 0.58 1" />
    <material name="part_grey" specular="0.2" shininess="0.2" rgba="0.78 0.79 0.8 1" />
    <material name="part_top" specular="0.2" shininess="0.2" rgba="0.7 0.71 0.72 1" />
    <material name="clamp_black" specular="0.4" rgba="0.08 0.08 0.09 1" />
    <material name="clamp_red" specular="0.4" rgba="0.75 0.12 0.1 1" />
    <material name="controller" specular="0.2" rgba="0.85 0.85 0.82 1" />
    <material name="hose" specular="0.3" rgba="0.9 0.9 0.85 0.9" />
    <material name="fence" specular="0.2" rgba="0.95 0.75 0.1 1" />
    <material name="mesh_panel" rgba="0.2 0.2 0.22 0.55" />
    <material name="robot/ur_black" shininess="0.25" rgba="0.033 0.033 0.033 1" />
    <material name="robot/ur_jointgray" shininess="0.25" rgba="0.278 0.278 0.278 1" />
    <material name="robot/ur_linkgray" shininess="0.25" rgba="0.82 0.82 0.82 1" />
    <material name="robot/ur_blue" shininess="0.25" rgba="0.49 0.678 0.8 1" />
    <material name="robot/ur_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1" />
    <material name="robot/valve_body" rgba="0.25 0.27 0.3 1" />
    <material name="robot/nozzle_green" specular="0.3" rgba="0.2 0.6 0.3 1" />
  </asset>
  <worldbody>
    <geom name="floor" class="visual" size="3 3 0.05" type="plane" material="shopfloor" />
    <geom name="table_plate" class="visual" size="0.6 0.4 0.01" pos="0 0 0.74" type="box" material="table_top" />
    <geom name="table_frame_x1" class="visual" size="0.6 0.02 0.02" pos="0 -0.38 0.71" type="box" material="alu" />
    <geom name="table_frame_x2" class="visual" size="0.6 0.02 0.02" pos="0 0.38 0.71" type="box" material="alu" />
    <geom name="table_frame_y1" class="visual" size="0.02 0.36 0.02" pos="-0.58 0 0.71" type="box" material="alu" />
    <geom name="table_frame_y2" class="visual" size="0.02 0.36 0.02" pos="0.58 0 0.71" type="box" material="alu" />
    <geom name="table_leg1" class="visual" size="0.02 0.02 0.345" pos="-0.58 -0.38 0.345" type="box" material="alu" />
    <geom name="table_leg2" class="visual" size="0.02 0.02 0.345" pos="0.58 -0.38 0.345" type="box" material="alu" />
    <geom name="table_leg3" class="visual" size="0.02 0.02 0.345" pos="-0.58 0.38 0.345" type="box" material="alu" />
    <geom name="table_leg4" class="visual" size="0.02 0.02 0.345" pos="0.58 0.38 0.345" type="box" material="alu" />
    <geom name="table_top_collision" class="collision" size="0.6 0.4 0.01" pos="0 0 0.75" type="plane" />
    <geom name="controller" class="visual" size="0.06 0.06 0.175" pos="0.3 -0.3 0.925" type="box" material="controller" />
    <geom name="controller_panel" class="visual" size="0.04 0.001 0.05" pos="0.3 -0.239 1" type="box" material="clamp_black" />
    <geom name="hose" class="visual" size="0.008 0.175" pos="0.3 -0.3 1.275" quat="0 1 0 0" type="capsule" material="hose" />
    <geom name="controller_collision" class="collision" size="0.06 0.06 0.175" pos="0.3 -0.3 0.925" type="box" />
    <geom name="hose_collision" class="collision" size="0.008 0.175" pos="0.3 -0.3 1.275" quat="0 1 0 0" type="capsule" />
    <geom name="fence_post_1" class="visual" size="0.02 0.02 0.875" pos="0.62 -0.4 0.875" type="box" material="fence" />
    <geom name="fence_post_2" class="visual" size="0.02 0.02 0.875" pos="0.62 0.4 0.875" type="box" material="fence" />
    <geom name="fence_panel" class="visual" size="0.005 0.38 0.6" pos="0.62 0 1.15" type="box" material="mesh_panel" />
    <geom name="fence_collision" class="collision" size="0.02 0.42 0.875" pos="0.62 0 0.875" type="box" />
    <site name="robot_mount" size="0.02" pos="0.02 0.0 0.75" group="4" />
    <camera name="front" quat="0.821436 0.540873 -0.0994462 -0.151031" pos="-0.35 -1.05 1.5" />
    <camera name="overview" quat="0.801434 0.476634 -0.184672 -0.310516" pos="-1.5 -1.7 2.1" />
    <camera name="part" quat="0.836359 0.44317 -0.151069 -0.285101" pos="0.05 -0.35 1.15" />
    <light name="top" pos="0.2 -0.2 3" diffuse="0.6 0.6 0.6" type="directional" />
    <light name="fill" castshadow="false" pos="-1.5 1.5 2.2" dir="0.615457 -0.615457 -0.492366" diffuse="0.35 0.35 0.35" />
    <body name="fixture" pos="0.32 0.0 0.75">
      <geom name="nest_plate" class="visual" size="0.18 0.14 0.0075" pos="0 0 0.0075" type="box" material="alu" />
      <geom name="nest_plate_collision" class="collision" size="0.18 0.14 0.0075" pos="0 0 0.0075" type="box" />
      <geom name="locator_1" class="visual" size="0.012 0.012 0.015" pos="0.13 0.09 0.03" type="box" material="fixture_blue" />
      <geom name="locator_2" class="visual" size="0.012 0.012 0.015" pos="-0.13 0.09 0.03" type="box" material="fixture_blue" />
      <geom name="locator_3" class="visual" size="0.012 0.012 0.015" pos="-0.13 -0.09 0.03" type="box" material="fixture_blue" />
      <geom name="locator_4" class="visual" size="0.012 0.012 0.015" pos="0.13 -0.09 0.03" type="box" material="fixture_blue" />
      <geom name="locators_collision" class="collision" size="0.142 0.102 0.015" pos="0 0 0.03" type="box" />
      <geom name="housing_x" class="visual" size="0.09 0.08 0.04" pos="0 0 0.055" type="box" material="part_grey" />
      <geom name="housing_y" class="visual" size="0.12 0.05 0.04" pos="0 0 0.055" type="box" material="part_grey" />
      <geom name="housing_c1" class="visual" size="0.03 0.04" pos="0.09 0.05 0.055" type="cylinder" material="part_grey" />
      <geom name="housing_c2" class="visual" size="0.03 0.04" pos="-0.09 0.05 0.055" type="cylinder" material="part_grey" />
      <geom name="housing_c3" class="visual" size="0.03 0.04" pos="-0.09 -0.05 0.055" type="cylinder" material="part_grey" />
      <geom name="housing_c4" class="visual" size="0.03 0.04" pos="0.09 -0.05 0.055" type="cylinder" material="part_grey" />
      <geom name="housing_top" class="visual" size="0.085 0.045 0.0001" pos="0 0 0.0951" type="box" material="part_top" />
      <geom name="housing_collision" class="collision" size="0.12 0.08 0.04" pos="0 0 0.055" type="box" />
      <geom name="clamp_base_a" class="visual" size="0.02 0.012 0.02" pos="0 -0.125 0.035" type="box" material="clamp_black" />
      <geom name="clamp_base_b" class="visual" size="0.02 0.012 0.02" pos="0 0.125 0.035" type="box" material="clamp_black" />
      <geom name="clamp_rod_a" class="visual" size="0.006 0.0165" pos="0 -0.0965 0.045" quat="0.707107 0.707107 0 0" type="cylinder" material="alu" />
      <geom name="clamp_rod_b" class="visual" size="0.006 0.0165" pos="0 0.0965 0.045" quat="0.707107 -0.707107 0 0" type="cylinder" material="alu" />
      <geom name="clamp_handle_a" class="visual" size="0.012 0.0800391" pos="0 -0.15 0.1325" quat="0.125942 -0.992038 0 0" type="capsule" material="clamp_red" />
      <geom name="clamp_handle_b" class="visual" size="0.012 0.0800391" pos="0 0.15 0.1325" quat="0.125942 0.992038 0 0" type="capsule" material="clamp_red" />
      <geom name="clamp_a_collision" class="collision" size="0.02 0.02 0.02" pos="0 -0.12 0.035" type="box" />
      <geom name="clamp_b_collision" class="collision" size="0.02 0.02 0.02" pos="0 0.12 0.035" type="box" />
      <geom name="clamp_handle_a_collision" class="collision" size="0.012 0.0800391" pos="0 -0.15 0.1325" quat="0.125942 -0.992038 0 0" type="capsule" />
      <geom name="clamp_handle_b_collision" class="collision" size="0.012 0.0800391" pos="0 0.15 0.1325" quat="0.125942 0.992038 0 0" type="capsule" />
    </body>
    <frame name="placement_base" pos="-0.17846218361650196 0.16252389811785756 0.75" quat="0.5674500904964668 0.0 0.0 0.8234077937422937">
      <body name="robot/base" childclass="robot/ur5e">
        <geom name="robot/base_flange" class="robot/visual" size="0.075 0.006" pos="0 0 0.006" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
        <geom name="robot/base_housing" class="robot/visual" size="0.065 0.034" pos="0 0 0.046" quat="0 1 0 0" type="cylinder" material="robot/ur_jointgray" />
        <geom name="robot/base_collision" class="robot/collision" size="0.075 0.04" pos="0 0 0.04" quat="0 1 0 0" type="cylinder" />
        <body name="robot/shoulder_link">
          <inertial pos="0 -0.00193 0.13689" quat="0.73527 -0.287588 0.218944 0.573354" mass="3.761" diaginertia="0.00703079 0.0070003 0.00602478" />
          <joint name="robot/shoulder_pan_joint" class="robot/size3" />
          <geom name="robot/shoulder_pan_housing" class="robot/visual" size="0.06 0.04125" pos="0 0 0.12125" quat="0 1 0 0" type="cylinder" material="robot/ur_blue" />
          <geom name="robot/shoulder_lift_housing" class="robot/visual" size="0.06 0.0675" pos="0 -0.0075 0.1625" quat="0.707107 -0.707107 0 0" type="cylinder" material="robot/ur_blue" />
          <geom name="robot/shoulder_lift_cap" class="robot/visual" size="0.055 0.0025" pos="0 0.0625 0.1625" quat="0.707107 0.707107 0 0" type="cylinder" material="robot/ur_black" />
          <geom name="robot/shoulder_pan_collision" class="robot/collision" size="0.06 0.04125" pos="0 0 0.12125" quat="0 1 0 0" type="cylinder" />
          <geom name="robot/shoulder_lift_collision" class="robot/collision" size="0.06 0.07" pos="0 -0.005 0.1625" quat="0.707107 -0.707107 0 0" type="cylinder" />
          <body name="robot/upper_arm_link" pos="0.0 0.0 0.1625" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
            <inertial pos="-0.2125 0 0.11336" quat="0.500275 0.499641 0.500368 0.499716" mass="8.058" diaginertia="0.333881 0.332472 0.0150588" />
            <joint name="robot/shoulder_lift_joint" class="robot/size3" />
            <geom name="robot/shoulder_flange" class="robot/visual" size="0.06 0.0575" pos="0 0 0.1325" quat="0 1 0 0" type="cylinder" material="robot/ur_jointgray" />
            <geom name="robot/shoulder_flange_cap" class="robot/visual" size="0.055 0.0025" pos="0 0 0.1925" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
            <geom name="robot/upper_arm" class="robot/visual" size="0.05 0.2125" pos="-0.2125 0 0.138" quat="0.707107 0 0.707107 0" type="cylinder" material="robot/ur_linkgray" />
            <geom name="robot/elbow_flange" class="robot/visual" size="0.06 0.0575" pos="-0.425 0 0.1325" quat="0 1 0 0" type="cylinder" material="robot/ur_jointgray" />
            <geom name="robot/elbow_flange_cap" class="robot/visual" size="0.055 0.0025" pos="-0.425 0 0.1925" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
            <geom name="robot/shoulder_flange_collision" class="robot/collision" size="0.06 0.06" pos="0 0 0.135" quat="0 1 0 0" type="cylinder" />
            <geom name="robot/upper_arm_collision" class="robot/collision" size="0.05 0.2125" pos="-0.2125 0 0.138" quat="0.707107 0 0.707107 0" type="capsule" />
            <geom name="robot/elbow_flange_collision" class="robot/collision" size="0.06 0.06" pos="-0.425 0 0.135" quat="0 1 0 0" type="cylinder" />
            <body name="robot/forearm_link" pos="-0.425 0.0 0.0">
              <inertial pos="-0.2422 0 0.0265" quat="0.501301 0.498381 0.510711 0.489375" mass="2.846" diaginertia="0.0787927 0.0785102 0.00397103" />
              <joint name="robot/elbow_joint" class="robot/size3_elbow" />
              <geom name="robot/elbow_housing" class="robot/visual" size="0.06 0.0575" pos="0 0 0.0175" quat="0 1 0 0" type="cylinder" material="robot/ur_blue" />
              <geom name="robot/elbow_cap" class="robot/visual" size="0.055 0.0025" pos="0 0 -0.0425" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
              <geom name="robot/forearm" class="robot/visual" size="0.04 0.1961" pos="-0.1961 0 0.007" quat="0.707107 0 0.707107 0" type="cylinder" material="robot/ur_linkgray" />
              <geom name="robot/elbow_collision" class="robot/collision" size="0.06 0.06" pos="0 0 0.015" quat="0 1 0 0" type="cylinder" />
              <geom name="robot/forearm_collision" class="robot/collision" size="0.04 0.1961" pos="-0.1961 0 0.007" quat="0.707107 0 0.707107 0" type="capsule" />
              <body name="robot/wrist_1_link" pos="-0.3922 0.0 0.0">
                <inertial pos="0 -0.01634 0.1315" quat="0.482884 0.875621 0.0101018 -0.00281819" mass="1.37" diaginertia="0.00165502 0.00142363 0.00119868" />
                <joint name="robot/wrist_1_joint" class="robot/size1" />
                <geom name="robot/wrist_1_housing" class="robot/visual" size="0.045 0.08915" pos="0 0 0.04415" quat="0 1 0 0" type="cylinder" material="robot/ur_blue" />
                <geom name="robot/wrist_1_cap" class="robot/visual" size="0.04 0.0025" pos="0 0 -0.0475" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
                <geom name="robot/wrist_1_collision" class="robot/collision" size="0.045 0.06665" pos="0 0 0.06665" quat="0 1 0 0" type="capsule" />
                <body name="robot/wrist_2_link" pos="0.0 0.0 0.1333" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
                  <inertial pos="0 0.01634 0.0979" quat="0.759847 0.649632 -0.0119443 0.0216264" mass="1.3" diaginertia="0.00135637 0.00128607 0.00095814" />
                  <joint name="robot/wrist_2_joint" class="robot/size1" />
                  <geom name="robot/wrist_2_housing" class="robot/visual" size="0.045 0.05" pos="0 0 0.005" quat="0 1 0 0" type="cylinder" material="robot/ur_blue" />
                  <geom name="robot/wrist_2_cap" class="robot/visual" size="0.04 0.0025" pos="0 0 -0.0475" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
                  <geom name="robot/wrist_2_collision" class="robot/collision" size="0.045 0.05" pos="0 0 0.005" quat="0 1 0 0" type="cylinder" />
                  <body name="robot/wrist_3_link" pos="0.0 0.0 0.0997" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
                    <inertial pos="0 0 0.098441" quat="0.0048234 0.706235 -0.0143444 0.707816" mass="0.365" diaginertia="0.000257573 0.000189069 0.000186938" />
                    <joint name="robot/wrist_3_joint" class="robot/size1" />
                    <geom name="robot/wrist_3_housing" class="robot/visual" size="0.045 0.065" pos="0 0 0.02" quat="0 1 0 0" type="cylinder" material="robot/ur_blue" />
                    <geom name="robot/wrist_3_cap" class="robot/visual" size="0.04 0.0025" pos="0 0 -0.0475" quat="0 1 0 0" type="cylinder" material="robot/ur_black" />
                    <geom name="robot/flange" class="robot/visual" size="0.0315 0.0073" pos="0 0 0.0923" quat="0 1 0 0" type="cylinder" material="robot/ur_metal" />
                    <geom name="robot/wrist_3_collision" class="robot/collision" size="0.045 0.0723" pos="0 0 0.0273" quat="0 1 0 0" type="cylinder" />
                    <geom name="robot/valve" class="robot/visual" size="0.02 0.0375" pos="0 0 0.1371" quat="0 1 0 0" type="cylinder" material="robot/valve_body" />
                    <geom name="robot/nozzle" class="robot/visual" size="0.006 0.015" pos="0 0 0.1896" quat="0 1 0 0" type="cylinder" material="robot/nozzle_green" />
                    <geom name="robot/needle" class="robot/visual" size="0.0008 0.0075" pos="0 0 0.2121" quat="0 1 0 0" type="cylinder" material="robot/ur_metal" />
                    <geom name="robot/valve_collision" class="robot/collision" size="0.02 0.0175" pos="0 0 0.1371" quat="0 1 0 0" type="capsule" />
                    <geom name="robot/nozzle_collision" class="robot/collision" size="0.006 0.007" pos="0 0 0.1876" quat="0 1 0 0" type="capsule" />
                    <site name="robot/attachment_site" pos="0.0 0.0 0.0996" />
                    <site name="robot/tcp" pos="0.0 0.0 0.2196" />
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </frame>
    <body name="path">
      <geom name="path_seg0" size="0.001659 0.00181105" pos="0.321811 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg1" size="0.001659 0.00181105" pos="0.325433 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg2" size="0.001659 0.00181105" pos="0.329055 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg3" size="0.001659 0.00181105" pos="0.332677 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg4" size="0.001659 0.00181105" pos="0.336299 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg5" size="0.001659 0.00181105" pos="0.339922 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg6" size="0.001659 0.00181105" pos="0.343544 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg7" size="0.001659 0.00181105" pos="0.347166 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg8" size="0.001659 0.00181105" pos="0.350788 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg9" size="0.001659 0.00181105" pos="0.35441 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg10" size="0.001659 0.00181105" pos="0.358032 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg11" size="0.001659 0.00181105" pos="0.361654 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg12" size="0.001659 0.00181105" pos="0.365276 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg13" size="0.001659 0.00181105" pos="0.368898 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg14" size="0.001659 0.00181105" pos="0.37252 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg15" size="0.001659 0.00181105" pos="0.376142 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg16" size="0.001659 0.00181105" pos="0.379765 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg17" size="0.001659 0.00181105" pos="0.383387 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg18" size="0.001659 0.00181105" pos="0.387009 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg19" size="0.001659 0.00181105" pos="0.390631 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg20" size="0.001659 0.00181105" pos="0.394253 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg21" size="0.001659 0.00181105" pos="0.397875 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg22" size="0.001659 0.00181105" pos="0.401497 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg23" size="0.001659 0.00181105" pos="0.405119 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg24" size="0.001659 0.00181102" pos="0.408741 -0.0739968 0.8465" quat="0.707107 0.00124065 -0.707106 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg25" size="0.001659 0.00180933" pos="0.412353 -0.0738158 0.8465" quat="0.707107 0.0695188 -0.703681 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg26" size="0.001659 0.00180933" pos="0.415907 -0.0731913 0.8465" quat="0.707107 0.174526 -0.68523 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg27" size="0.001659 0.00180933" pos="0.419326 -0.0720396 0.8465" quat="0.707107 0.275565 -0.651202 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg28" size="0.001659 0.00180933" pos="0.422534 -0.0703869 0.8465" quat="0.707107 0.37034 -0.602369 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg29" size="0.001659 0.00180933" pos="0.425457 -0.0682707 0.8465" quat="0.707107 0.456695 -0.539842 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg30" size="0.001659 0.00180933" pos="0.428028 -0.0657391 0.8465" quat="0.707107 0.532669 -0.465042 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg31" size="0.001659 0.00180933" pos="0.430189 -0.0628498 0.8465" quat="0.707107 0.596532 -0.37967 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg32" size="0.001659 0.00180933" pos="0.431892 -0.0596683 0.8465" quat="0.707107 0.646834 -0.285667 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg33" size="0.001659 0.00180933" pos="0.433097 -0.056267 0.8465" quat="0.707107 0.682431 -0.18517 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg34" size="0.001659 0.00180933" pos="0.433776 -0.0527232 0.8465" quat="0.707107 0.702514 -0.0804624 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg35" size="0.001659 0.00181095" pos="0.433991 -0.0491147 0.8465" quat="0.707107 0.707098 -0.00348618 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg36" size="0.001659 0.00181105" pos="0.434 -0.0454927 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg37" size="0.001659 0.00181105" pos="0.434 -0.0418706 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg38" size="0.001659 0.00181105" pos="0.434 -0.0382485 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg39" size="0.001659 0.00181105" pos="0.434 -0.0346265 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg40" size="0.001659 0.00181105" pos="0.434 -0.0310044 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg41" size="0.001659 0.00181105" pos="0.434 -0.0273823 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg42" size="0.001659 0.00181105" pos="0.434 -0.0237602 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg43" size="0.001659 0.00181105" pos="0.434 -0.0201381 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg44" size="0.001659 0.00181105" pos="0.434 -0.016516 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg45" size="0.001659 0.00181105" pos="0.434 -0.0128939 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg46" size="0.001659 0.00181105" pos="0.434 -0.0092718 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg47" size="0.001659 0.00181105" pos="0.434 -0.00564971 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg48" size="0.001659 0.00181105" pos="0.434 -0.00202762 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg49" size="0.001659 0.00181105" pos="0.434 0.00159448 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg50" size="0.001659 0.00181105" pos="0.434 0.00521657 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg51" size="0.001659 0.00181105" pos="0.434 0.00883866 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg52" size="0.001659 0.00181105" pos="0.434 0.0124608 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg53" size="0.001659 0.00181105" pos="0.434 0.0160828 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg54" size="0.001659 0.00181105" pos="0.434 0.0197049 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg55" size="0.001659 0.00181105" pos="0.434 0.023327 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg56" size="0.001659 0.00181105" pos="0.434 0.0269491 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg57" size="0.001659 0.00181105" pos="0.434 0.0305712 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg58" size="0.001659 0.00181105" pos="0.434 0.0341933 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg59" size="0.001659 0.00181105" pos="0.434 0.0378154 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg60" size="0.001659 0.00181105" pos="0.434 0.0414375 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg61" size="0.001659 0.00181105" pos="0.434 0.0450596 0.8465" quat="0.707107 0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg62" size="0.001659 0.00181103" pos="0.433997 0.0486817 0.8465" quat="0.707107 0.707106 0.000987388 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg63" size="0.001659 0.00180933" pos="0.433822 0.0522937 0.8465" quat="0.707107 0.703852 0.0677714 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg64" size="0.001659 0.00180933" pos="0.433206 0.0558491 0.8465" quat="0.707107 0.685662 0.172824 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg65" size="0.001659 0.00180933" pos="0.432063 0.0592716 0.8465" quat="0.707107 0.651884 0.273947 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg66" size="0.001659 0.00180933" pos="0.430418 0.0624833 0.8465" quat="0.707107 0.603287 0.368843 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg67" size="0.001659 0.00180933" pos="0.428309 0.0654112 0.8465" quat="0.707107 0.540974 0.455354 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg68" size="0.001659 0.00180933" pos="0.425784 0.0679888 0.8465" quat="0.707107 0.466363 0.531512 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg69" size="0.001659 0.00180933" pos="0.4229 0.0701574 0.8465" quat="0.707107 0.38115 0.595588 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg70" size="0.001659 0.00180933" pos="0.419723 0.0718677 0.8465" quat="0.707107 0.287272 0.646123 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg71" size="0.001659 0.00180933" pos="0.416324 0.0730809 0.8465" quat="0.707107 0.186863 0.681969 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg72" size="0.001659 0.00180933" pos="0.412782 0.0737694 0.8465" quat="0.707107 0.0822064 0.702312 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg73" size="0.001659 0.00181094" pos="0.409174 0.0739899 0.8465" quat="0.707107 0.00394934 0.707096 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg74" size="0.001659 0.00181105" pos="0.405552 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg75" size="0.001659 0.00181105" pos="0.40193 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg76" size="0.001659 0.00181105" pos="0.398308 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg77" size="0.001659 0.00181105" pos="0.394686 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg78" size="0.001659 0.00181105" pos="0.391064 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg79" size="0.001659 0.00181105" pos="0.387442 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg80" size="0.001659 0.00181105" pos="0.38382 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg81" size="0.001659 0.00181105" pos="0.380198 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg82" size="0.001659 0.00181105" pos="0.376576 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg83" size="0.001659 0.00181105" pos="0.372953 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg84" size="0.001659 0.00181105" pos="0.369331 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg85" size="0.001659 0.00181105" pos="0.365709 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg86" size="0.001659 0.00181105" pos="0.362087 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg87" size="0.001659 0.00181105" pos="0.358465 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg88" size="0.001659 0.00181105" pos="0.354843 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg89" size="0.001659 0.00181105" pos="0.351221 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg90" size="0.001659 0.00181105" pos="0.347599 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg91" size="0.001659 0.00181105" pos="0.343977 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg92" size="0.001659 0.00181105" pos="0.340355 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg93" size="0.001659 0.00181105" pos="0.336733 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg94" size="0.001659 0.00181105" pos="0.33311 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg95" size="0.001659 0.00181105" pos="0.329488 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg96" size="0.001659 0.00181105" pos="0.325866 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg97" size="0.001659 0.00181105" pos="0.322244 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg98" size="0.001659 0.00181105" pos="0.318622 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg99" size="0.001659 0.00181105" pos="0.315 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg100" size="0.001659 0.00181105" pos="0.311378 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg101" size="0.001659 0.00181105" pos="0.307756 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg102" size="0.001659 0.00181105" pos="0.304134 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg103" size="0.001659 0.00181105" pos="0.300512 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg104" size="0.001659 0.00181105" pos="0.29689 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg105" size="0.001659 0.00181105" pos="0.293267 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg106" size="0.001659 0.00181105" pos="0.289645 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg107" size="0.001659 0.00181105" pos="0.286023 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg108" size="0.001659 0.00181105" pos="0.282401 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg109" size="0.001659 0.00181105" pos="0.278779 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg110" size="0.001659 0.00181105" pos="0.275157 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg111" size="0.001659 0.00181105" pos="0.271535 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg112" size="0.001659 0.00181105" pos="0.267913 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg113" size="0.001659 0.00181105" pos="0.264291 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg114" size="0.001659 0.00181105" pos="0.260669 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg115" size="0.001659 0.00181105" pos="0.257047 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg116" size="0.001659 0.00181105" pos="0.253424 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg117" size="0.001659 0.00181105" pos="0.249802 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg118" size="0.001659 0.00181105" pos="0.24618 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg119" size="0.001659 0.00181105" pos="0.242558 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg120" size="0.001659 0.00181105" pos="0.238936 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg121" size="0.001659 0.00181105" pos="0.235314 0.074 0.8465" quat="0.707107 0 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg122" size="0.001659 0.00181105" pos="0.231692 0.0739999 0.8465" quat="0.707107 -5.77669e-05 0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg123" size="0.001659 0.00180933" pos="0.228077 0.0738543 0.8465" quat="0.707107 -0.0568085 0.704821 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg124" size="0.001659 0.00180933" pos="0.224513 0.0732941 0.8465" quat="0.707107 -0.162131 0.688268 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg125" size="0.001659 0.00180933" pos="0.221073 0.0722043 0.8465" quat="0.707107 -0.263768 0.656069 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg126" size="0.001659 0.00180933" pos="0.217836 0.0706098 0.8465" quat="0.707107 -0.359409 0.608954 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg127" size="0.001659 0.00180933" pos="0.214876 0.0685467 0.8465" quat="0.707107 -0.446879 0.547996 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg128" size="0.001659 0.00180933" pos="0.212259 0.0660619 0.8465" quat="0.707107 -0.524189 0.474579 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg129" size="0.001659 0.00180933" pos="0.210046 0.063212 0.8465" quat="0.707107 -0.589583 0.390374 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg130" size="0.001659 0.00180933" pos="0.208286 0.0600618 0.8465" quat="0.707107 -0.641573 0.297294 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg131" size="0.001659 0.00180933" pos="0.20702 0.0566828 0.8465" quat="0.707107 -0.678978 0.197455 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg132" size="0.001659 0.00180933" pos="0.206277 0.0531518 0.8465" quat="0.707107 -0.700947 0.0931272 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg133" size="0.001659 0.00181079" pos="0.206019 0.0495476 0.8465" quat="0.707107 -0.707067 0.00751058 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg134" size="0.001659 0.00181105" pos="0.206 0.0459259 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg135" size="0.001659 0.00181105" pos="0.206 0.0423038 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg136" size="0.001659 0.00181105" pos="0.206 0.0386817 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg137" size="0.001659 0.00181105" pos="0.206 0.0350596 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg138" size="0.001659 0.00181105" pos="0.206 0.0314375 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg139" size="0.001659 0.00181105" pos="0.206 0.0278154 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg140" size="0.001659 0.00181105" pos="0.206 0.0241933 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg141" size="0.001659 0.00181105" pos="0.206 0.0205712 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg142" size="0.001659 0.00181105" pos="0.206 0.0169491 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg143" size="0.001659 0.00181105" pos="0.206 0.013327 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg144" size="0.001659 0.00181105" pos="0.206 0.00970494 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg145" size="0.001659 0.00181105" pos="0.206 0.00608285 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg146" size="0.001659 0.00181105" pos="0.206 0.00246075 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg147" size="0.001659 0.00181105" pos="0.206 -0.00116134 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg148" size="0.001659 0.00181105" pos="0.206 -0.00478343 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg149" size="0.001659 0.00181105" pos="0.206 -0.00840552 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg150" size="0.001659 0.00181105" pos="0.206 -0.0120276 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg151" size="0.001659 0.00181105" pos="0.206 -0.0156497 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg152" size="0.001659 0.00181105" pos="0.206 -0.0192718 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg153" size="0.001659 0.00181105" pos="0.206 -0.0228939 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg154" size="0.001659 0.00181105" pos="0.206 -0.026516 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg155" size="0.001659 0.00181105" pos="0.206 -0.0301381 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg156" size="0.001659 0.00181105" pos="0.206 -0.0337602 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg157" size="0.001659 0.00181105" pos="0.206 -0.0373823 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg158" size="0.001659 0.00181105" pos="0.206 -0.0410044 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg159" size="0.001659 0.00181105" pos="0.206 -0.0446265 0.8465" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg160" size="0.001659 0.00181105" pos="0.206 -0.0482485 0.8465" quat="0.707107 -0.707107 -1.44417e-05 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg161" size="0.001659 0.00180933" pos="0.206141 -0.0518634 0.8465" quat="0.707107 -0.70496 -0.0550583 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg162" size="0.001659 0.00180933" pos="0.206692 -0.0554294 0.8465" quat="0.707107 -0.688669 -0.160422 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg163" size="0.001659 0.00180933" pos="0.207774 -0.058872 0.8465" quat="0.707107 -0.656722 -0.262139 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg164" size="0.001659 0.00180933" pos="0.20936 -0.0621128 0.8465" quat="0.707107 -0.609845 -0.357896 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg165" size="0.001659 0.00180933" pos="0.211416 -0.0650783 0.8465" quat="0.707107 -0.549104 -0.445517 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg166" size="0.001659 0.00180933" pos="0.213894 -0.067701 0.8465" quat="0.707107 -0.475879 -0.523009 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg167" size="0.001659 0.00180933" pos="0.216738 -0.0699213 0.8465" quat="0.707107 -0.391836 -0.588612 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg168" size="0.001659 0.00180933" pos="0.219884 -0.0716887 0.8465" quat="0.707107 -0.298886 -0.640833 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg169" size="0.001659 0.00180933" pos="0.22326 -0.072963 0.8465" quat="0.707107 -0.19914 -0.678486 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg170" size="0.001659 0.00180933" pos="0.226789 -0.0737153 0.8465" quat="0.707107 -0.0948673 -0.700714 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg171" size="0.001659 0.00181075" pos="0.230393 -0.073979 0.8465" quat="0.707107 -0.00818361 -0.707059 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg172" size="0.001659 0.00181105" pos="0.234015 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg173" size="0.001659 0.00181105" pos="0.237637 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg174" size="0.001659 0.00181105" pos="0.241259 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg175" size="0.001659 0.00181105" pos="0.244881 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg176" size="0.001659 0.00181105" pos="0.248503 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg177" size="0.001659 0.00181105" pos="0.252125 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg178" size="0.001659 0.00181105" pos="0.255747 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg179" size="0.001659 0.00181105" pos="0.259369 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg180" size="0.001659 0.00181105" pos="0.262991 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg181" size="0.001659 0.00181105" pos="0.266613 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg182" size="0.001659 0.00181105" pos="0.270235 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg183" size="0.001659 0.00181105" pos="0.273858 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg184" size="0.001659 0.00181105" pos="0.27748 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg185" size="0.001659 0.00181105" pos="0.281102 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg186" size="0.001659 0.00181105" pos="0.284724 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg187" size="0.001659 0.00181105" pos="0.288346 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg188" size="0.001659 0.00181105" pos="0.291968 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg189" size="0.001659 0.00181105" pos="0.29559 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg190" size="0.001659 0.00181105" pos="0.299212 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg191" size="0.001659 0.00181105" pos="0.302834 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg192" size="0.001659 0.00181105" pos="0.306456 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg193" size="0.001659 0.00181105" pos="0.310078 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg194" size="0.001659 0.00181105" pos="0.313701 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg195" size="0.001659 0.00181105" pos="0.317323 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg196" size="0.001659 0.00181105" pos="0.320945 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg197" size="0.001659 0.00181105" pos="0.324567 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg198" size="0.001659 0.00181105" pos="0.328189 -0.074 0.8465" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="node0" size="0.0043134" pos="0.32 -0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node0_axis" size="0.000995401 0.00995401" pos="0.32 -0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node1" size="0.0043134" pos="0.41 -0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node1_axis" size="0.000995401 0.00995401" pos="0.41 -0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node2" size="0.0043134" pos="0.426971 -0.0669706 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node2_axis" size="0.000995401 0.00995401" pos="0.426971 -0.0669706 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node3" size="0.0043134" pos="0.434 -0.05 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node3_axis" size="0.000995401 0.00995401" pos="0.434 -0.05 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node4" size="0.0043134" pos="0.434 0.05 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node4_axis" size="0.000995401 0.00995401" pos="0.434 0.05 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node5" size="0.0043134" pos="0.426971 0.0669706 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node5_axis" size="0.000995401 0.00995401" pos="0.426971 0.0669706 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node6" size="0.0043134" pos="0.419184 0.0721731 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node6_axis" size="0.000995401 0.00995401" pos="0.419184 0.0721731 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node7" size="0.0043134" pos="0.41 0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node7_axis" size="0.000995401 0.00995401" pos="0.41 0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node8" size="0.0043134" pos="0.32 0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node8_axis" size="0.000995401 0.00995401" pos="0.32 0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node9" size="0.0043134" pos="0.23 0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node9_axis" size="0.000995401 0.00995401" pos="0.23 0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node10" size="0.0043134" pos="0.213029 0.0669706 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node10_axis" size="0.000995401 0.00995401" pos="0.213029 0.0669706 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node11" size="0.0043134" pos="0.206 0.05 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node11_axis" size="0.000995401 0.00995401" pos="0.206 0.05 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node12" size="0.0043134" pos="0.206 -0.05 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node12_axis" size="0.000995401 0.00995401" pos="0.206 -0.05 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node13" size="0.0043134" pos="0.207827 -0.0591844 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node13_axis" size="0.000995401 0.00995401" pos="0.207827 -0.0591844 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node14" size="0.0043134" pos="0.213029 -0.0669706 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node14_axis" size="0.000995401 0.00995401" pos="0.213029 -0.0669706 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node15" size="0.0043134" pos="0.23 -0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node15_axis" size="0.000995401 0.00995401" pos="0.23 -0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node16" size="0.0043134" pos="0.33 -0.074 0.8465" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node16_axis" size="0.000995401 0.00995401" pos="0.33 -0.074 0.856454" quat="0 1 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <site name="path_start" size="0.0024885" pos="0.32 -0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="path_end" size="0.0024885" pos="0.32999999999999996 -0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node0_pose" size="0.0024885" pos="0.32 -0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node1_pose" size="0.0024885" pos="0.41 -0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node2_pose" size="0.0024885" pos="0.4269705627484771 -0.06697056274847714 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node3_pose" size="0.0024885" pos="0.434 -0.05 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node4_pose" size="0.0024885" pos="0.434 0.05 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node5_pose" size="0.0024885" pos="0.4269705627484771 0.06697056274847717 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node6_pose" size="0.0024885" pos="0.4191844023767622 0.07217310878027089 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node7_pose" size="0.0024885" pos="0.41 0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node8_pose" size="0.0024885" pos="0.31999999999999995 0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node9_pose" size="0.0024885" pos="0.23 0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node10_pose" size="0.0024885" pos="0.21302943725152287 0.06697056274847714 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node11_pose" size="0.0024885" pos="0.206 0.05 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node12_pose" size="0.0024885" pos="0.206 -0.05 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node13_pose" size="0.0024885" pos="0.20782689121972908 -0.05918440237676213 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node14_pose" size="0.0024885" pos="0.21302943725152287 -0.06697056274847718 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node15_pose" size="0.0024885" pos="0.23 -0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node16_pose" size="0.0024885" pos="0.32999999999999996 -0.074 0.8465" quat="0.0 1.0 0.0 0.0" group="5" rgba="0.1 0.75 0.95 1" />
    </body>
  </worldbody>
  <actuator>
    <general name="robot/shoulder_pan" joint="robot/shoulder_pan_joint" ctrlrange="-6.28319 6.28319" input="pos" biastype="affine" gainprm="2900" biasprm="0 -2900 -81" />
    <general name="robot/shoulder_lift" joint="robot/shoulder_lift_joint" ctrlrange="-6.28319 6.28319" input="pos" biastype="affine" gainprm="6700" biasprm="0 -6700 -190" />
    <general name="robot/elbow" joint="robot/elbow_joint" ctrlrange="-3.14159 3.14159" input="pos" biastype="affine" gainprm="2500" biasprm="0 -2500 -69" />
    <general name="robot/wrist_1" joint="robot/wrist_1_joint" ctrlrange="-6.28319 6.28319" input="pos" biastype="affine" gainprm="310" biasprm="0 -310 -8.6" />
    <general name="robot/wrist_2" joint="robot/wrist_2_joint" ctrlrange="-6.28319 6.28319" input="pos" biastype="affine" gainprm="260" biasprm="0 -260 -7.4" />
    <general name="robot/wrist_3" joint="robot/wrist_3_joint" ctrlrange="-6.28319 6.28319" input="pos" biastype="affine" gainprm="250" biasprm="0 -250 -7" />
  </actuator>
  <custom>
    <numeric name="robot/ur_dh" size="6" data="0.1625 -0.425 -0.3922 0.1333 0.0997 0.0996" />
    <numeric name="robot/joint_speed_limits" size="6" data="3.14159 3.14159 3.14159 3.14159 3.14159 3.14159" />
    <numeric name="robot/joint_accel_limits" size="6" data="3.14159 3.14159 3.14159 3.14159 3.14159 3.14159" />
  </custom>
  <keyframe>
    <key name="start" qpos="-2.133810020797501 -1.8901310871828656 -1.9423347143995953 -0.8799231788022288 1.5707963267948966 -1.769825219368772" ctrl="-2.133810020797501 -1.8901310871828656 -1.9423347143995953 -0.8799231788022288 1.5707963267948966 -1.769825219368772" />
    <key name="robot/home" qpos="0 -1.5708 1.5708 -1.5708 -1.5708 0" ctrl="0 -1.5708 1.5708 -1.5708 -1.5708 0" />
  </keyframe>
</mujoco>
