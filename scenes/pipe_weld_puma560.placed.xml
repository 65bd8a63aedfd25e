<mujoco model="pipe_weld_puma560 placed">
  <compiler angle="radian" />
  <option integrator="implicitfast" />
  <size nkey="2" />
  <statistic extent="1.4" center="0.3 -0.25 0.45" />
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
      <default class="robot/puma560">
        <site size="0.01 0.005 0.005" group="4" rgba="1 0.2 0.2 1" />
        <default class="robot/visual">
          <geom contype="0" conaffinity="0" group="2" material="puma_cream" />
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
    <material name="pipe_steel" specular="0.6" shininess="0.6" rgba="0.62 0.64 0.66 1" />
    <material name="root_gap" rgba="0.15 0.14 0.13 1" />
    <material name="fixture_blue" specular="0.3" shininess="0.3" rgba="0.16 0.32 0.58 1" />
    <material name="clamp_black" specular="0.4" rgba="0.08 0.08 0.09 1" />
    <material name="clamp_red" specular="0.4" rgba="0.75 0.12 0.1 1" />
    <material name="plate_steel" shininess="0.4" rgba="0.42 0.43 0.45 1" />
    <material name="wall" specular="0.05" rgba="0.78 0.76 0.7 1" />
    <material name="robot/puma_cream" specular="0.3" shininess="0.4" rgba="0.86 0.83 0.74 1" />
    <material name="robot/puma_grey" specular="0.3" rgba="0.35 0.36 0.38 1" />
    <material name="robot/puma_dark" specular="0.2" rgba="0.12 0.12 0.13 1" />
    <material name="robot/puma_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1" />
    <material name="robot/torch_copper" specular="0.7" shininess="0.7" rgba="0.78 0.5 0.25 1" />
  </asset>
  <worldbody>
    <geom name="floor" class="visual" size="3 3 0.05" type="plane" material="shopfloor" />
    <geom name="floor_collision" class="collision" size="3 3 0.05" type="plane" />
    <geom name="wall" class="visual" size="0.02 1.6 0.9" pos="0.78 0 0.9" type="box" material="wall" />
    <geom name="wall_collision" class="collision" size="0.02 1.6 0.9" pos="0.78 0 0.9" type="box" />
    <site name="robot_mount" size="0.02" pos="0.0 -0.6 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898" group="4" />
    <camera name="front" quat="-0.312128 -0.221411 0.534533 0.753544" pos="-0.75 0.85 0.95" fovy="50" />
    <camera name="overview" quat="0.831464 0.439055 -0.158966 -0.301044" pos="-1.2 -2 1.9" />
    <camera name="seam" quat="-0.375732 -0.253434 0.498465 0.739006" pos="0.05 0.35 0.55" fovy="40" />
    <light name="top" pos="0.3 -0.3 3" diffuse="0.6 0.6 0.6" type="directional" />
    <light name="fill" castshadow="false" pos="-1.5 1.5 2" dir="0.615457 -0.615457 -0.492366" diffuse="0.35 0.35 0.35" />
    <body name="fixture" pos="0.55 0.0 0.0">
      <geom name="plate" class="visual" size="0.14 0.4 0.01" pos="0 0 0.01" type="box" material="plate_steel" />
      <geom name="plate_collision" class="collision" size="0.14 0.4 0.01" pos="0 0 0.01" type="box" />
      <geom name="post_a" class="visual" size="0.025 0.025 0.095" pos="0 -0.28 0.115" type="box" material="fixture_blue" />
      <geom name="post_b" class="visual" size="0.025 0.025 0.095" pos="0 0.28 0.115" type="box" material="fixture_blue" />
      <geom name="vblock_a1" class="visual" size="0.045 0.02 0.008" pos="-0.03 -0.28 0.232" quat="0.939693 0 -0.34202 0" type="box" material="fixture_blue" />
      <geom name="vblock_a2" class="visual" size="0.045 0.02 0.008" pos="0.03 -0.28 0.232" quat="0.939693 0 0.34202 0" type="box" material="fixture_blue" />
      <geom name="vblock_b1" class="visual" size="0.045 0.02 0.008" pos="-0.03 0.28 0.232" quat="0.939693 0 -0.34202 0" type="box" material="fixture_blue" />
      <geom name="vblock_b2" class="visual" size="0.045 0.02 0.008" pos="0.03 0.28 0.232" quat="0.939693 0 0.34202 0" type="box" material="fixture_blue" />
      <geom name="stand_a_collision" class="collision" size="0.07 0.025 0.1" pos="0 -0.28 0.12" type="box" />
      <geom name="stand_b_collision" class="collision" size="0.07 0.025 0.1" pos="0 0.28 0.12" type="box" />
      <geom name="clamp_band_a" class="visual" size="0.0635 0.012" pos="0 -0.28 0.3" quat="0.707107 0.707107 0 0" type="cylinder" material="clamp_black" />
      <geom name="clamp_band_b" class="visual" size="0.0635 0.012" pos="0 0.28 0.3" quat="0.707107 0.707107 0 0" type="cylinder" material="clamp_black" />
      <geom name="clamp_body_a" class="visual" size="0.02 0.014 0.012" pos="0 -0.28 0.372" type="box" material="clamp_black" />
      <geom name="clamp_body_b" class="visual" size="0.02 0.014 0.012" pos="0 0.28 0.372" type="box" material="clamp_black" />
      <geom name="clamp_lever_a" class="visual" size="0.006 0.0457056" pos="0.045 -0.28 0.392" quat="0.642249 0 -0.766496 0" type="capsule" material="clamp_red" />
      <geom name="clamp_lever_b" class="visual" size="0.006 0.0457056" pos="0.045 0.28 0.392" quat="0.642249 0 -0.766496 0" type="capsule" material="clamp_red" />
      <geom name="toggle_handle_a" class="visual" size="0.02 0.142215" pos="-0.015 -0.26 0.52" quat="0.0882395 0.796879 0.59766 0" type="capsule" material="clamp_red" />
      <geom name="toggle_handle_a_collision" class="collision" size="0.02 0.142215" pos="-0.015 -0.26 0.52" quat="0.0882395 0.796879 0.59766 0" type="capsule" />
      <geom name="clamp_a_collision" class="collision" size="0.0635 0.012" pos="0 -0.28 0.3" quat="0.707107 0.707107 0 0" type="cylinder" />
      <geom name="clamp_b_collision" class="collision" size="0.0635 0.012" pos="0 0.28 0.3" quat="0.707107 0.707107 0 0" type="cylinder" />
      <geom name="pipe_a" class="visual" size="0.05715 0.20925" pos="0 -0.21075 0.3" quat="0.707107 0.707107 0 0" type="cylinder" material="pipe_steel" />
      <geom name="pipe_b" class="visual" size="0.05715 0.20925" pos="0 0.21075 0.3" quat="0.707107 0.707107 0 0" type="cylinder" material="pipe_steel" />
      <geom name="root_gap" class="visual" size="0.0545 0.0015" pos="0 0 0.3" quat="0.707107 0.707107 0 0" type="cylinder" material="root_gap" />
      <geom name="pipe_collision" class="collision" size="0.05715 0.42" pos="0 0 0.3" quat="0.707107 0.707107 0 0" type="cylinder" />
    </body>
    <frame name="placement_base" pos="0.040468827726732215 -0.6317851602609242 0.0" quat="0.14916709316161927 0.0 0.0 0.9888120035263087">
      <body name="robot/base" childclass="robot/puma560">
        <geom name="robot/base_plate" class="robot/visual" size="0.2 0.015" pos="0 0 0.015" type="cylinder" material="robot/puma_grey" />
        <geom name="robot/pedestal" class="robot/visual" size="0.1 0.2109" pos="0 0 0.2409" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
        <geom name="robot/pedestal_collision" class="robot/collision" size="0.1 0.2259" pos="0 0 0.2259" quat="0 1 0 0" type="cylinder" />
        <body name="robot/link1">
          <inertial pos="0 0 0.6718" quat="0.707107 0.707107 0 0" mass="13" diaginertia="0.27 0.35 0.27" />
          <joint name="robot/joint1" range="-2.79253 2.79253" actuatorfrcrange="-97.6 97.6" armature="0.784002" damping="2" />
          <geom name="robot/trunk" class="robot/visual" size="0.09 0.085" pos="0 0 0.5368" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
          <geom name="robot/trunk_ring" class="robot/visual" size="0.0945 0.01" pos="0 0 0.4618" quat="0 1 0 0" type="cylinder" material="robot/puma_dark" />
          <geom name="robot/shoulder" class="robot/visual" size="0.1 0.150025" pos="0 -0.050025 0.6718" quat="0.707107 -0.707107 0 0" type="cylinder" material="robot/puma_cream" />
          <geom name="robot/trunk_collision" class="robot/collision" size="0.09 0.11" pos="0 0 0.5618" quat="0 1 0 0" type="cylinder" />
          <geom name="robot/shoulder_collision" class="robot/collision" size="0.1 0.150025" pos="0 -0.050025 0.6718" quat="0.707107 -0.707107 0 0" type="cylinder" />
          <body name="robot/link2" pos="0.0 0.0 0.6718" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
            <inertial pos="0.068 0.006 0.2275" mass="17.4" diaginertia="0.13 0.524 0.539" />
            <joint name="robot/joint2" range="-0.785398 3.92699" actuatorfrcrange="-186.4 186.4" armature="2.32417" damping="2" />
            <geom name="robot/shoulder_cap" class="robot/visual" size="0.085 0.05" pos="0 0 0.25005" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
            <geom name="robot/upper_arm" class="robot/visual" size="0.2159 0.065 0.04" pos="0.2159 0 0.25005" type="box" material="robot/puma_cream" />
            <geom name="robot/elbow_cap" class="robot/visual" size="0.065 0.04" pos="0.4318 0 0.25005" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
            <geom name="robot/upper_arm_collision" class="robot/collision" size="0.2159 0.065 0.04" pos="0.2159 0 0.25005" type="box" />
            <geom name="robot/shoulder_cap_collision" class="robot/collision" size="0.085 0.04" pos="0 0 0.25005" quat="0 1 0 0" type="cylinder" />
            <body name="robot/link3" pos="0.4318 0.0 0.0">
              <inertial pos="0 0.07 0.16415" quat="0.707107 -0.707107 0 0" mass="4.8" diaginertia="0.066 0.086 0.02" />
              <joint name="robot/joint3" range="-3.92699 0.785398" actuatorfrcrange="-89.4 89.4" armature="0.576953" damping="1" />
              <geom name="robot/elbow" class="robot/visual" size="0.06 0.0525" pos="0 0 0.15755" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
              <geom name="robot/elbow_collision" class="robot/collision" size="0.06 0.0525" pos="0 0 0.15755" quat="0 1 0 0" type="cylinder" />
              <body name="robot/link4" pos="0.0203 0.0 0.15005" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
                <inertial pos="0 0 0.4508" quat="0.707107 0.707107 0 0" mass="0.82" diaginertia="0.0018 0.0013 0.0018" />
                <joint name="robot/joint4" range="-4.64258 4.64258" actuatorfrcrange="-24.2 24.2" armature="0.190809" damping="0.2" />
                <geom name="robot/forearm" class="robot/visual" size="0.045 0.1709" pos="0 0 0.1709" quat="0 1 0 0" type="capsule" material="robot/puma_cream" />
                <geom name="robot/forearm_collar" class="robot/visual" size="0.048 0.01" pos="0 0 0.3118" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
                <geom name="robot/forearm_collision" class="robot/collision" size="0.045 0.1559" pos="0 0 0.1559" quat="0 1 0 0" type="capsule" />
                <body name="robot/link5" pos="0.0 0.0 0.4318" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
                  <inertial pos="0 0 0" quat="0.707107 -0.707107 0 0" mass="0.34" diaginertia="0.0003 0.0004 0.0003" />
                  <joint name="robot/joint5" range="-1.74533 1.74533" actuatorfrcrange="-20.1 20.1" armature="0.170692" damping="0.2" />
                  <geom name="robot/wrist" class="robot/visual" size="0.04 0.045" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
                  <geom name="robot/wrist_collision" class="robot/collision" size="0.045" />
                  <body name="robot/link6" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
                    <inertial pos="0 0 0.032" mass="0.09" diaginertia="0.00015 0.00015 4e-05" />
                    <joint name="robot/joint6" range="-4.64258 4.64258" actuatorfrcrange="-21.3 21.3" armature="0.194085" damping="0.2" />
                    <geom name="robot/wrist_roll" class="robot/visual" size="0.028 0.014125" pos="0 0 0.034125" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
                    <geom name="robot/flange" class="robot/visual" size="0.032 0.004" pos="0 0 0.05225" quat="0 1 0 0" type="cylinder" material="robot/puma_metal" />
                    <geom name="robot/torch" class="robot/visual" size="0.016 0.06" pos="0 0 0.11625" quat="0 1 0 0" type="cylinder" material="robot/puma_dark" />
                    <geom name="robot/torch_nozzle" class="robot/visual" size="0.0096 0.015" pos="0 0 0.19125" quat="0 1 0 0" type="cylinder" material="robot/torch_copper" />
                    <geom name="robot/torch_collision" class="robot/collision" size="0.016 0.049" pos="0 0 0.12125" quat="0 1 0 0" type="capsule" />
                    <site name="robot/flange" pos="0.0 0.0 0.05625" />
                    <site name="robot/tcp" pos="0.0 0.0 0.20625" />
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </frame>
    <body name="path">
      <geom name="path_seg0" size="0.00221688 0.000300739" pos="0.549699 0 0.357148" quat="0.708965 0 0.705244 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg1" size="0.00221688 0.000300739" pos="0.549098 0 0.357142" quat="0.712666 0 0.701503 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg2" size="0.00221688 0.000300739" pos="0.548496 0 0.357129" quat="0.716348 0 0.697743 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg3" size="0.00221688 0.000300739" pos="0.547895 0 0.35711" quat="0.72001 0 0.693964 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg4" size="0.00221688 0.000300739" pos="0.547294 0 0.357085" quat="0.723652 0 0.690166 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg5" size="0.00221688 0.000300739" pos="0.546694 0 0.357053" quat="0.727273 0 0.686348 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg6" size="0.00221688 0.000300739" pos="0.546093 0 0.357016" quat="0.730875 0 0.682511 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg7" size="0.00221688 0.000300739" pos="0.545494 0 0.356971" quat="0.734456 0 0.678656 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg8" size="0.00221688 0.000300739" pos="0.544894 0 0.356921" quat="0.738018 0 0.674782 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg9" size="0.00221688 0.000300739" pos="0.544296 0 0.356864" quat="0.741558 0 0.670889 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg10" size="0.00221688 0.000300739" pos="0.543697 0 0.356801" quat="0.745078 0 0.666977 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg11" size="0.00221688 0.000300739" pos="0.5431 0 0.356731" quat="0.748578 0 0.663047 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg12" size="0.00221688 0.000300739" pos="0.542503 0 0.356655" quat="0.752057 0 0.659099 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg13" size="0.00221688 0.000300739" pos="0.541907 0 0.356573" quat="0.755515 0 0.655132 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg14" size="0.00221688 0.000300739" pos="0.541312 0 0.356485" quat="0.758952 0 0.651147 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg15" size="0.00221688 0.000300739" pos="0.540718 0 0.35639" quat="0.762368 0 0.647144 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg16" size="0.00221688 0.000300739" pos="0.540126 0 0.35629" quat="0.765762 0 0.643123 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg17" size="0.00221688 0.000300739" pos="0.539534 0 0.356183" quat="0.769136 0 0.639085 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg18" size="0.00221688 0.000300739" pos="0.538943 0 0.356069" quat="0.772489 0 0.635029 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg19" size="0.00221688 0.000300739" pos="0.538353 0 0.35595" quat="0.77582 0 0.630955 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg20" size="0.00221688 0.000300739" pos="0.537765 0 0.355824" quat="0.779129 0 0.626864 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg21" size="0.00221688 0.000300739" pos="0.537178 0 0.355692" quat="0.782417 0 0.622755 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg22" size="0.00221688 0.000300739" pos="0.536593 0 0.355554" quat="0.785683 0 0.618629 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg23" size="0.00221688 0.000300739" pos="0.536009 0 0.35541" quat="0.788928 0 0.614486 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg24" size="0.00221688 0.000300739" pos="0.535427 0 0.35526" quat="0.79215 0 0.610326 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg25" size="0.00221688 0.000300739" pos="0.534846 0 0.355103" quat="0.795351 0 0.606149 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg26" size="0.00221688 0.000300739" pos="0.534267 0 0.354941" quat="0.79853 0 0.601955 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg27" size="0.00221688 0.000300739" pos="0.533689 0 0.354772" quat="0.801687 0 0.597745 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg28" size="0.00221688 0.000300739" pos="0.533114 0 0.354598" quat="0.804821 0 0.593518 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg29" size="0.00221688 0.000300739" pos="0.53254 0 0.354417" quat="0.807933 0 0.589274 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg30" size="0.00221688 0.000300739" pos="0.531969 0 0.35423" quat="0.811023 0 0.585015 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg31" size="0.00221688 0.000300739" pos="0.531399 0 0.354037" quat="0.81409 0 0.580739 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg32" size="0.00221688 0.000300739" pos="0.530831 0 0.353839" quat="0.817135 0 0.576447 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg33" size="0.00221688 0.000300739" pos="0.530266 0 0.353634" quat="0.820157 0 0.572139 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg34" size="0.00221688 0.000300739" pos="0.529702 0 0.353423" quat="0.823156 0 0.567815 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg35" size="0.00221688 0.000300739" pos="0.529141 0 0.353207" quat="0.826133 0 0.563475 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg36" size="0.00221688 0.000300739" pos="0.528582 0 0.352984" quat="0.829087 0 0.55912 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg37" size="0.00221688 0.000300739" pos="0.528026 0 0.352756" quat="0.832017 0 0.55475 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg38" size="0.00221688 0.000300739" pos="0.527472 0 0.352522" quat="0.834925 0 0.550364 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg39" size="0.00221688 0.000300739" pos="0.52692 0 0.352282" quat="0.83781 0 0.545962 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg40" size="0.00221688 0.000300739" pos="0.526371 0 0.352036" quat="0.840671 0 0.541546 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg41" size="0.00221688 0.000300739" pos="0.525825 0 0.351784" quat="0.843509 0 0.537115 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg42" size="0.00221688 0.000300739" pos="0.525281 0 0.351527" quat="0.846324 0 0.532668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg43" size="0.00221688 0.000300739" pos="0.52474 0 0.351264" quat="0.849115 0 0.528207 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg44" size="0.00221688 0.000300739" pos="0.524202 0 0.350995" quat="0.851883 0 0.523732 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg45" size="0.00221688 0.000300739" pos="0.523667 0 0.350721" quat="0.854627 0 0.519242 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg46" size="0.00221688 0.000300739" pos="0.523135 0 0.350441" quat="0.857348 0 0.514737 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg47" size="0.00221688 0.000300739" pos="0.522605 0 0.350155" quat="0.860045 0 0.510219 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg48" size="0.00221688 0.000300739" pos="0.522079 0 0.349864" quat="0.862718 0 0.505686 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg49" size="0.00221688 0.000300739" pos="0.521556 0 0.349568" quat="0.865367 0 0.501139 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg50" size="0.00221688 0.000300739" pos="0.521036 0 0.349266" quat="0.867992 0 0.496578 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg51" size="0.00221688 0.000300739" pos="0.520519 0 0.348958" quat="0.870593 0 0.492004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg52" size="0.00221688 0.000300739" pos="0.520005 0 0.348645" quat="0.87317 0 0.487416 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg53" size="0.00221688 0.000300739" pos="0.519495 0 0.348327" quat="0.875723 0 0.482814 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg54" size="0.00221688 0.000300739" pos="0.518988 0 0.348003" quat="0.878252 0 0.478199 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg55" size="0.00221688 0.000300739" pos="0.518484 0 0.347674" quat="0.880756 0 0.473571 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg56" size="0.00221688 0.000300739" pos="0.517984 0 0.34734" quat="0.883236 0 0.468929 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg57" size="0.00221688 0.000300739" pos="0.517488 0 0.347" quat="0.885691 0 0.464275 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg58" size="0.00221688 0.000300739" pos="0.516995 0 0.346655" quat="0.888122 0 0.459608 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg59" size="0.00221688 0.000300739" pos="0.516506 0 0.346305" quat="0.890528 0 0.454928 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg60" size="0.00221688 0.000300739" pos="0.51602 0 0.34595" quat="0.89291 0 0.450235 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg61" size="0.00221688 0.000300739" pos="0.515539 0 0.34559" quat="0.895267 0 0.445531 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg62" size="0.00221688 0.000300739" pos="0.515061 0 0.345225" quat="0.897599 0 0.440813 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg63" size="0.00221688 0.000300739" pos="0.514587 0 0.344855" quat="0.899906 0 0.436084 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg64" size="0.00221688 0.000300739" pos="0.514117 0 0.344479" quat="0.902188 0 0.431342 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg65" size="0.00221688 0.000300739" pos="0.513651 0 0.344099" quat="0.904446 0 0.426589 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg66" size="0.00221688 0.000300739" pos="0.513188 0 0.343714" quat="0.906678 0 0.421823 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg67" size="0.00221688 0.000300739" pos="0.51273 0 0.343324" quat="0.908885 0 0.417046 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg68" size="0.00221688 0.000300739" pos="0.512277 0 0.34293" quat="0.911067 0 0.412258 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg69" size="0.00221688 0.000300739" pos="0.511827 0 0.34253" quat="0.913224 0 0.407458 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg70" size="0.00221688 0.000300739" pos="0.511381 0 0.342126" quat="0.915356 0 0.402646 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg71" size="0.00221688 0.000300739" pos="0.51094 0 0.341718" quat="0.917462 0 0.397824 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg72" size="0.00221688 0.000300739" pos="0.510503 0 0.341304" quat="0.919543 0 0.39299 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg73" size="0.00221688 0.000300739" pos="0.510071 0 0.340886" quat="0.921598 0 0.388146 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg74" size="0.00221688 0.000300739" pos="0.509643 0 0.340464" quat="0.923628 0 0.383291 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg75" size="0.00221688 0.000300739" pos="0.509219 0 0.340037" quat="0.925632 0 0.378425 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg76" size="0.00221688 0.000300739" pos="0.5088 0 0.339605" quat="0.92761 0 0.373549 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg77" size="0.00221688 0.000300739" pos="0.508385 0 0.33917" quat="0.929563 0 0.368663 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg78" size="0.00221688 0.000300739" pos="0.507975 0 0.338729" quat="0.93149 0 0.363766 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg79" size="0.00221688 0.000300739" pos="0.50757 0 0.338285" quat="0.933392 0 0.358859 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg80" size="0.00221688 0.000300739" pos="0.50717 0 0.337836" quat="0.935267 0 0.353942 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg81" size="0.00221688 0.000300739" pos="0.506774 0 0.337383" quat="0.937117 0 0.349016 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg82" size="0.00221688 0.000300739" pos="0.506383 0 0.336926" quat="0.93894 0 0.34408 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg83" size="0.00221688 0.000300739" pos="0.505996 0 0.336465" quat="0.940738 0 0.339134 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg84" size="0.00221688 0.000300739" pos="0.505615 0 0.336" quat="0.94251 0 0.334179 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg85" size="0.00221688 0.000300739" pos="0.505239 0 0.335531" quat="0.944255 0 0.329214 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg86" size="0.00221688 0.000300739" pos="0.504867 0 0.335058" quat="0.945975 0 0.324241 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg87" size="0.00221688 0.000300739" pos="0.504501 0 0.334581" quat="0.947668 0 0.319259 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg88" size="0.00221688 0.000300739" pos="0.504139 0 0.3341" quat="0.949335 0 0.314267 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg89" size="0.00221688 0.000300739" pos="0.503783 0 0.333616" quat="0.950975 0 0.309267 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg90" size="0.00221688 0.000300739" pos="0.503432 0 0.333128" quat="0.952589 0 0.304259 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg91" size="0.00221688 0.000300739" pos="0.503086 0 0.332636" quat="0.954177 0 0.299242 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg92" size="0.00221688 0.000300739" pos="0.502745 0 0.33214" quat="0.955739 0 0.294216 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg93" size="0.00221688 0.000300739" pos="0.502409 0 0.331641" quat="0.957274 0 0.289183 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg94" size="0.00221688 0.000300739" pos="0.502079 0 0.331138" quat="0.958782 0 0.284141 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg95" size="0.00221688 0.000300739" pos="0.501754 0 0.330632" quat="0.960264 0 0.279092 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg96" size="0.00221688 0.000300739" pos="0.501434 0 0.330123" quat="0.96172 0 0.274035 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg97" size="0.00221688 0.000300739" pos="0.50112 0 0.32961" quat="0.963148 0 0.268971 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg98" size="0.00221688 0.000300739" pos="0.500811 0 0.329094" quat="0.96455 0 0.263898 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg99" size="0.00221688 0.000300739" pos="0.500507 0 0.328575" quat="0.965926 0 0.258819 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg100" size="0.00221688 0.000300739" pos="0.500209 0 0.328052" quat="0.967274 0 0.253732 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg101" size="0.00221688 0.000300739" pos="0.499917 0 0.327527" quat="0.968596 0 0.248639 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg102" size="0.00221688 0.000300739" pos="0.49963 0 0.326998" quat="0.969891 0 0.243538 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg103" size="0.00221688 0.000300739" pos="0.499349 0 0.326466" quat="0.971159 0 0.238431 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg104" size="0.00221688 0.000300739" pos="0.499073 0 0.325932" quat="0.972401 0 0.233317 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg105" size="0.00221688 0.000300739" pos="0.498803 0 0.325394" quat="0.973615 0 0.228197 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg106" size="0.00221688 0.000300739" pos="0.498538 0 0.324854" quat="0.974802 0 0.223071 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg107" size="0.00221688 0.000300739" pos="0.49828 0 0.324311" quat="0.975963 0 0.217938 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg108" size="0.00221688 0.000300739" pos="0.498027 0 0.323766" quat="0.977096 0 0.212799 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg109" size="0.00221688 0.000300739" pos="0.497779 0 0.323217" quat="0.978202 0 0.207654 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg110" size="0.00221688 0.000300739" pos="0.497538 0 0.322666" quat="0.979281 0 0.202504 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg111" size="0.00221688 0.000300739" pos="0.497302 0 0.322113" quat="0.980334 0 0.197348 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg112" size="0.00221688 0.000300739" pos="0.497072 0 0.321557" quat="0.981358 0 0.192186 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg113" size="0.00221688 0.000300739" pos="0.496849 0 0.320999" quat="0.982356 0 0.187019 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg114" size="0.00221688 0.000300739" pos="0.49663 0 0.320438" quat="0.983327 0 0.181847 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg115" size="0.00221688 0.000300739" pos="0.496418 0 0.319876" quat="0.98427 0 0.17667 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg116" size="0.00221688 0.000300739" pos="0.496212 0 0.31931" quat="0.985186 0 0.171488 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg117" size="0.00221688 0.000300739" pos="0.496012 0 0.318743" quat="0.986075 0 0.166302 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg118" size="0.00221688 0.000300739" pos="0.495818 0 0.318174" quat="0.986936 0 0.16111 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg119" size="0.00221688 0.000300739" pos="0.495629 0 0.317603" quat="0.987771 0 0.155915 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg120" size="0.00221688 0.000300739" pos="0.495447 0 0.31703" quat="0.988577 0 0.150715 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg121" size="0.00221688 0.000300739" pos="0.495271 0 0.316455" quat="0.989357 0 0.14551 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg122" size="0.00221688 0.000300739" pos="0.495101 0 0.315878" quat="0.990109 0 0.140302 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg123" size="0.00221688 0.000300739" pos="0.494937 0 0.315299" quat="0.990833 0 0.13509 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg124" size="0.00221688 0.000300739" pos="0.494779 0 0.314719" quat="0.991531 0 0.129874 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg125" size="0.00221688 0.000300739" pos="0.494627 0 0.314137" quat="0.9922 0 0.124654 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg126" size="0.00221688 0.000300739" pos="0.494481 0 0.313553" quat="0.992842 0 0.119432 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg127" size="0.00221688 0.000300739" pos="0.494342 0 0.312968" quat="0.993457 0 0.114205 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg128" size="0.00221688 0.000300739" pos="0.494208 0 0.312382" quat="0.994044 0 0.108976 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg129" size="0.00221688 0.000300739" pos="0.494081 0 0.311794" quat="0.994604 0 0.103743 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg130" size="0.00221688 0.000300739" pos="0.49396 0 0.311205" quat="0.995136 0 0.0985081 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg131" size="0.00221688 0.000300739" pos="0.493845 0 0.310614" quat="0.995641 0 0.09327 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg132" size="0.00221688 0.000300739" pos="0.493737 0 0.310023" quat="0.996118 0 0.0880294 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg133" size="0.00221688 0.000300739" pos="0.493634 0 0.30943" quat="0.996567 0 0.0827864 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg134" size="0.00221688 0.000300739" pos="0.493538 0 0.308836" quat="0.996989 0 0.077541 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg135" size="0.00221688 0.000300739" pos="0.493448 0 0.308241" quat="0.997383 0 0.0722935 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg136" size="0.00221688 0.000300739" pos="0.493365 0 0.307646" quat="0.99775 0 0.067044 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg137" size="0.00221688 0.000300739" pos="0.493287 0 0.307049" quat="0.998089 0 0.0617926 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg138" size="0.00221688 0.000300739" pos="0.493216 0 0.306452" quat="0.9984 0 0.0565396 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg139" size="0.00221688 0.000300739" pos="0.493151 0 0.305854" quat="0.998684 0 0.0512849 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg140" size="0.00221688 0.000300739" pos="0.493093 0 0.305255" quat="0.99894 0 0.0460288 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg141" size="0.00221688 0.000300739" pos="0.493041 0 0.304656" quat="0.999168 0 0.0407715 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg142" size="0.00221688 0.000300739" pos="0.492995 0 0.304057" quat="0.999369 0 0.0355131 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg143" size="0.00221688 0.000300739" pos="0.492955 0 0.303456" quat="0.999542 0 0.0302536 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg144" size="0.00221688 0.000300739" pos="0.492922 0 0.302856" quat="0.999688 0 0.0249933 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg145" size="0.00221688 0.000300739" pos="0.492895 0 0.302255" quat="0.999805 0 0.0197323 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg146" size="0.00221688 0.000300739" pos="0.492875 0 0.301654" quat="0.999895 0 0.0144708 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg147" size="0.00221688 0.000300739" pos="0.49286 0 0.301053" quat="0.999958 0 0.00920889 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg148" size="0.00221688 0.000300739" pos="0.492853 0 0.300451" quat="0.999992 0 0.00394671 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg149" size="0.00221688 0.000300739" pos="0.492851 0 0.29985" quat="0.999999 0 -0.00131557 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg150" size="0.00221688 0.000300739" pos="0.492856 0 0.299248" quat="0.999978 0 -0.00657783 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg151" size="0.00221688 0.000300739" pos="0.492867 0 0.298647" quat="0.99993 0 -0.0118399 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg152" size="0.00221688 0.000300739" pos="0.492884 0 0.298046" quat="0.999854 0 -0.0171016 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg153" size="0.00221688 0.000300739" pos="0.492908 0 0.297445" quat="0.99975 0 -0.0223629 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg154" size="0.00221688 0.000300739" pos="0.492938 0 0.296844" quat="0.999618 0 -0.0276236 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg155" size="0.00221688 0.000300739" pos="0.492974 0 0.296244" quat="0.999459 0 -0.0328834 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg156" size="0.00221688 0.000300739" pos="0.493017 0 0.295644" quat="0.999272 0 -0.0381424 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg157" size="0.00221688 0.000300739" pos="0.493066 0 0.295044" quat="0.999058 0 -0.0434003 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg158" size="0.00221688 0.000300739" pos="0.493121 0 0.294445" quat="0.998816 0 -0.048657 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg159" size="0.00221688 0.000300739" pos="0.493183 0 0.293847" quat="0.998546 0 -0.0539124 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg160" size="0.00221688 0.000300739" pos="0.493251 0 0.293249" quat="0.998248 0 -0.0591663 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg161" size="0.00221688 0.000300739" pos="0.493325 0 0.292652" quat="0.997923 0 -0.0644185 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg162" size="0.00221688 0.000300739" pos="0.493406 0 0.292056" quat="0.99757 0 -0.069669 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg163" size="0.00221688 0.000300739" pos="0.493492 0 0.291461" quat="0.99719 0 -0.0749175 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg164" size="0.00221688 0.000300739" pos="0.493585 0 0.290867" quat="0.996782 0 -0.080164 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg165" size="0.00221688 0.000300739" pos="0.493685 0 0.290274" quat="0.996346 0 -0.0854082 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg166" size="0.00221688 0.000300739" pos="0.49379 0 0.289682" quat="0.995883 0 -0.09065 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg167" size="0.00221688 0.000300739" pos="0.493902 0 0.28909" quat="0.995392 0 -0.0958894 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg168" size="0.00221688 0.000300739" pos="0.49402 0 0.288501" quat="0.994874 0 -0.101126 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg169" size="0.00221688 0.000300739" pos="0.494144 0 0.287912" quat="0.994328 0 -0.10636 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg170" size="0.00221688 0.000300739" pos="0.494274 0 0.287325" quat="0.993754 0 -0.111591 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg171" size="0.00221688 0.000300739" pos="0.494411 0 0.286739" quat="0.993153 0 -0.116819 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg172" size="0.00221688 0.000300739" pos="0.494553 0 0.286155" quat="0.992525 0 -0.122043 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg173" size="0.00221688 0.000300739" pos="0.494702 0 0.285572" quat="0.991869 0 -0.127265 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg174" size="0.00221688 0.000300739" pos="0.494857 0 0.284991" quat="0.991185 0 -0.132482 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg175" size="0.00221688 0.000300739" pos="0.495018 0 0.284411" quat="0.990474 0 -0.137696 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg176" size="0.00221688 0.000300739" pos="0.495185 0 0.283834" quat="0.989736 0 -0.142907 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg177" size="0.00221688 0.000300739" pos="0.495358 0 0.283258" quat="0.98897 0 -0.148113 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg178" size="0.00221688 0.000300739" pos="0.495537 0 0.282683" quat="0.988177 0 -0.153315 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg179" size="0.00221688 0.000300739" pos="0.495723 0 0.282111" quat="0.987357 0 -0.158513 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg180" size="0.00221688 0.000300739" pos="0.495914 0 0.281541" quat="0.986509 0 -0.163707 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg181" size="0.00221688 0.000300739" pos="0.496111 0 0.280973" quat="0.985634 0 -0.168896 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg182" size="0.00221688 0.000300739" pos="0.496314 0 0.280407" quat="0.984732 0 -0.17408 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg183" size="0.00221688 0.000300739" pos="0.496524 0 0.279843" quat="0.983802 0 -0.17926 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg184" size="0.00221688 0.000300739" pos="0.496739 0 0.279281" quat="0.982845 0 -0.184434 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg185" size="0.00221688 0.000300739" pos="0.49696 0 0.278722" quat="0.981861 0 -0.189604 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg186" size="0.00221688 0.000300739" pos="0.497187 0 0.278165" quat="0.980849 0 -0.194768 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg187" size="0.00221688 0.000300739" pos="0.497419 0 0.27761" quat="0.979811 0 -0.199927 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg188" size="0.00221688 0.000300739" pos="0.497658 0 0.277058" quat="0.978745 0 -0.20508 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg189" size="0.00221688 0.000300739" pos="0.497902 0 0.276508" quat="0.977653 0 -0.210227 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg190" size="0.00221688 0.000300739" pos="0.498152 0 0.275961" quat="0.976533 0 -0.215369 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg191" size="0.00221688 0.000300739" pos="0.498408 0 0.275417" quat="0.975386 0 -0.220505 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg192" size="0.00221688 0.000300739" pos="0.49867 0 0.274875" quat="0.974212 0 -0.225635 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg193" size="0.00221688 0.000300739" pos="0.498937 0 0.274337" quat="0.973011 0 -0.230758 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg194" size="0.00221688 0.000300739" pos="0.49921 0 0.273801" quat="0.971783 0 -0.235875 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg195" size="0.00221688 0.000300739" pos="0.499489 0 0.273267" quat="0.970529 0 -0.240986 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg196" size="0.00221688 0.000300739" pos="0.499773 0 0.272737" quat="0.969247 0 -0.24609 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg197" size="0.00221688 0.000300739" pos="0.500062 0 0.27221" quat="0.967939 0 -0.251187 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg198" size="0.00221688 0.000300739" pos="0.500358 0 0.271686" quat="0.966603 0 -0.256277 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="node0" size="0.00576389" pos="0.55 0 0.35715" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node0_axis" size="0.00133013 0.0133013" pos="0.55231 0 0.370249" quat="0.0871557 0 -0.996195 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node1" size="0.00576389" pos="0.54254 0 0.356661" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node1_axis" size="0.00133013 0.0133013" pos="0.543121 0 0.36995" quat="0.0218149 0 -0.999762 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node2" size="0.00576389" pos="0.535208 0 0.355203" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node2_axis" size="0.00133013 0.0133013" pos="0.534049 0 0.368453" quat="0.0436194 0 0.999048 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node3" size="0.00576389" pos="0.521425 0 0.349493" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node3_axis" size="0.00133013 0.0133013" pos="0.516876 0 0.361992" quat="0.173648 0 0.984808 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node4" size="0.00576389" pos="0.515209 0 0.34534" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node4_axis" size="0.00133013 0.0133013" pos="0.509067 0 0.357139" quat="0.237686 0 0.971342 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node5" size="0.00576389" pos="0.509589 0 0.340411" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node5_axis" size="0.00133013 0.0133013" pos="0.50196 0 0.351307" quat="0.300706 0 0.953717 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node6" size="0.00576389" pos="0.500507 0 0.328575" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node6_axis" size="0.00133013 0.0133013" pos="0.490317 0 0.337125" quat="0.422618 0 0.906308 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node7" size="0.00576389" pos="0.494797 0 0.314792" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node7_axis" size="0.00133013 0.0133013" pos="0.482742 0 0.320413" quat="0.5373 0 0.843391 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node8" size="0.00576389" pos="0.49285 0 0.3" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node8_axis" size="0.00133013 0.0133013" pos="0.479751 0 0.30231" quat="0.642788 0 0.766044 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node9" size="0.00576389" pos="0.494797 0 0.285208" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node9_axis" size="0.00133013 0.0133013" pos="0.481547 0 0.284049" quat="0.737277 0 0.67559 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node10" size="0.00576389" pos="0.4972 0 0.27813" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node10_axis" size="0.00133013 0.0133013" pos="0.484214 0 0.275251" quat="0.779884 0 0.625923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node11" size="0.00576389" pos="0.500507 0 0.271425" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node11_axis" size="0.00133013 0.0133013" pos="0.488008 0 0.266876" quat="0.819152 0 0.573576 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <site name="path_start" size="0.00332532" pos="0.55 0.0 0.35715" quat="0.08715574274765815 5.336750069161485e-18 -0.9961946980917454 -6.0999332417281e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="path_end" size="0.00332532" pos="0.5005066481737194 0.0 0.27142499999999997" quat="0.8191520442889917 -5.5495346521837704e-17 0.5735764363510462 2.58779050750983e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node0_pose" size="0.00332532" pos="0.55 0.0 0.35715" quat="0.08715574274765815 5.336750069161485e-18 -0.9961946980917454 -6.0999332417281e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node1_pose" size="0.00332532" pos="0.5425404281146241 0.0 0.3566610738275133" quat="0.021814885034561117 9.314870898646906e-18 -0.9997620270799091 -6.051968800973931e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node2_pose" size="0.00332532" pos="0.5352084915723909 0.0 0.35520266097242026" quat="0.043619387365336 -1.3253104020899328e-17 0.9990482215818577 5.97808890069884e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node3_pose" size="0.00332532" pos="0.521425 0.0 0.3494933518262807" quat="0.17364817766693033 -2.094269368838496e-17 0.9848077530122081 5.753957801139251e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node4_pose" size="0.00332532" pos="0.5152092843321516 0.0 0.34534014339764413" quat="0.23768589232617301 -2.4661122230134716e-17 0.9713420698132614 5.604666365632302e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node5_pose" size="0.00332532" pos="0.5095888474551888 0.0 0.3404111525448112" quat="0.3007057995042731 -2.8273948060450667e-17 0.9537169507482269 5.43137488830368e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node6_pose" size="0.00332532" pos="0.5005066481737194 0.0 0.328575" quat="0.4226182617406994 -3.5121427342182706e-17 0.9063077870366499 5.015859645267624e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node7_pose" size="0.00332532" pos="0.4947973390275798 0.0 0.31479150842760906" quat="0.5372996083468238 -4.1367969264590704e-17 0.8433914458128858 4.514521653042017e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node8_pose" size="0.00332532" pos="0.49285 0.0 0.3" quat="0.6427876096865394 -4.690669376351366e-17 0.766044443118978 3.9359389436709925e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node9_pose" size="0.00332532" pos="0.4947973390275798 0.0 0.2852084915723909" quat="0.737277336810124 -5.164283172715042e-17 0.6755902076156601 3.2900112277253217e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node10_pose" size="0.00332532" pos="0.49720028471697997 0.0 0.2781296418403351" quat="0.7798844830928817 -5.3684030755202127e-17 0.625923472184059 2.9452067814147696e-17" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node11_pose" size="0.00332532" pos="0.5005066481737194 0.0 0.27142499999999997" quat="0.8191520442889917 -5.5495346521837704e-17 0.5735764363510462 2.58779050750983e-17" group="5" rgba="0.1 0.75 0.95 1" />
    </body>
  </worldbody>
  <actuator>
    <general name="robot/act1" joint="robot/joint1" ctrlrange="-2.79253 2.79253" input="pos" biastype="affine" gainprm="11000" biasprm="0 -11000 -310" />
    <general name="robot/act2" joint="robot/joint2" ctrlrange="-0.785398 3.92699" input="pos" biastype="affine" gainprm="13000" biasprm="0 -13000 -360" />
    <general name="robot/act3" joint="robot/joint3" ctrlrange="-3.92699 0.785398" input="pos" biastype="affine" gainprm="2300" biasprm="0 -2300 -66" />
    <general name="robot/act4" joint="robot/joint4" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="480" biasprm="0 -480 -13" />
    <general name="robot/act5" joint="robot/joint5" ctrlrange="-1.74533 1.74533" input="pos" biastype="affine" gainprm="430" biasprm="0 -430 -12" />
    <general name="robot/act6" joint="robot/joint6" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="490" biasprm="0 -490 -14" />
  </actuator>
  <custom>
    <numeric name="robot/puma_dh" size="5" data="0.6718 0.4318 0.0203 0.15005 0.4318" />
    <numeric name="robot/tool" size="3" data="0.05625 0 0.20625" />
    <numeric name="robot/joint_speed_limits" size="6" data="1.74533 1.65806 1.74533 2.61799 2.26893 1.91986" />
    <numeric name="robot/joint_accel_limits" size="6" data="0.785398 0.698132 1.309 1.22173 1.5708 1.39626" />
  </custom>
  <keyframe>
    <key name="start" qpos="-1.8026723810664667 0.15292850456604423 -2.099397048921567 0.15656001548604692 -1.2875479836108337 0.988669228126942" ctrl="-1.8026723810664667 0.15292850456604423 -2.099397048921567 0.15656001548604692 -1.2875479836108337 0.988669228126942" />
    <key name="robot/home" qpos="0 0.6 -2 0 -1.2 0" ctrl="0 0.6 -2 0 -1.2 0" />
  </keyframe>
</mujoco>
