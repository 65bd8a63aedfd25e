<mujoco model="pipe_cell">
  <!--
  Welding cell of scenes/pipe_weld_puma560.yaml (lengths in m, world frame = scene frame).

  A horizontal 4" pipe (OD 114.3 mm, radius 0.05715 m), axis along world y, centre line
  through (0.55, 0, 0.30), made of two spools that meet at the circumferential seam y = 0
  (a 3 mm root gap). Two V-block stands on a fixture plate hold it, each with a band clamp
  and a toggle lever. A wall parallel to the y-z plane stands behind the pipe at
  x = 0.76..0.80. The robot (real-dimension PUMA 560) is attached by placement.workcell at
  the site "robot_mount", whatever the placement: the mount is only its parent frame.

  Geom classes: "visual" (drawn, group 2, no contacts) and "collision" (simple shapes,
  group 3, hidden by default), as in the robot models.
  -->
  <compiler angle="degree"/>

  <statistic center="0.3 -0.25 0.45" extent="1.4"/>

  <visual>
    <headlight diffuse="0.55 0.55 0.55" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="120" elevation="-25"/>
    <quality shadowsize="2048"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="shopfloor" builtin="checker" mark="edge" rgb1="0.32 0.33 0.34"
      rgb2="0.28 0.29 0.30" markrgb="0.5 0.5 0.5" width="300" height="300"/>
    <material name="shopfloor" texture="shopfloor" texuniform="true" texrepeat="4 4" reflectance="0.1"/>
    <material name="pipe_steel" rgba="0.62 0.64 0.66 1" specular="0.6" shininess="0.6"/>
    <material name="root_gap" rgba="0.15 0.14 0.13 1"/>
    <material name="fixture_blue" rgba="0.16 0.32 0.58 1" specular="0.3" shininess="0.3"/>
    <material name="clamp_black" rgba="0.08 0.08 0.09 1" specular="0.4"/>
    <material name="clamp_red" rgba="0.75 0.12 0.1 1" specular="0.4"/>
    <material name="plate_steel" rgba="0.42 0.43 0.45 1" specular="0.5" shininess="0.4"/>
    <material name="wall" rgba="0.78 0.76 0.70 1" specular="0.05"/>
  </asset>

  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2"/>
    </default>
    <default class="collision">
      <geom group="3" rgba="0.9 0.4 0.2 0.4"/>
    </default>
  </default>

  <worldbody>
    <light name="top" pos="0.3 -0.3 3" dir="0 0 -1" directional="true" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <light name="fill" pos="-1.5 1.5 2.0" dir="1 -1 -0.8" diffuse="0.35 0.35 0.35" castshadow="false"/>

    <!-- Floor (z = 0) and the robot mount (the shipped scene's base pose: 0.6 m beside the
         pipe, yawed 45 deg to face it). -->
    <geom name="floor" class="visual" type="plane" size="3 3 0.05" material="shopfloor"/>
    <geom name="floor_collision" class="collision" type="plane" size="3 3 0.05"/>
    <site name="robot_mount" pos="0 -0.6 0" euler="0 0 45" size="0.02" group="4"/>

    <!-- Wall behind the pipe, parallel to the y-z plane. -->
    <geom name="wall" class="visual" type="box" pos="0.78 0 0.9" size="0.02 1.6 0.9" material="wall"/>
    <geom name="wall_collision" class="collision" type="box" pos="0.78 0 0.9" size="0.02 1.6 0.9"/>

    <body name="fixture" pos="0.55 0 0">
      <!-- Fixture plate on the floor. -->
      <geom name="plate" class="visual" type="box" pos="0 0 0.01" size="0.14 0.40 0.01" material="plate_steel"/>
      <geom name="plate_collision" class="collision" type="box" pos="0 0 0.01" size="0.14 0.40 0.01"/>
      <!-- Stands: post and V-block cradle (the pipe bottom is at z = 0.24285). -->
      <geom name="post_a" class="visual" type="box" pos="0 -0.28 0.115" size="0.025 0.025 0.095" material="fixture_blue"/>
      <geom name="post_b" class="visual" type="box" pos="0 0.28 0.115" size="0.025 0.025 0.095" material="fixture_blue"/>
      <geom name="vblock_a1" class="visual" type="box" pos="-0.03 -0.28 0.232" euler="0 -40 0" size="0.045 0.02 0.008" material="fixture_blue"/>
      <geom name="vblock_a2" class="visual" type="box" pos="0.03 -0.28 0.232" euler="0 40 0" size="0.045 0.02 0.008" material="fixture_blue"/>
      <geom name="vblock_b1" class="visual" type="box" pos="-0.03 0.28 0.232" euler="0 -40 0" size="0.045 0.02 0.008" material="fixture_blue"/>
      <geom name="vblock_b2" class="visual" type="box" pos="0.03 0.28 0.232" euler="0 40 0" size="0.045 0.02 0.008" material="fixture_blue"/>
      <geom name="stand_a_collision" class="collision" type="box" pos="0 -0.28 0.12" size="0.07 0.025 0.10"/>
      <geom name="stand_b_collision" class="collision" type="box" pos="0 0.28 0.12" size="0.07 0.025 0.10"/>
      <!-- Band clamps round the pipe with their toggle levers on top. -->
      <geom name="clamp_band_a" class="visual" type="cylinder" fromto="0 -0.292 0.30 0 -0.268 0.30" size="0.0635" material="clamp_black"/>
      <geom name="clamp_band_b" class="visual" type="cylinder" fromto="0 0.268 0.30 0 0.292 0.30" size="0.0635" material="clamp_black"/>
      <geom name="clamp_body_a" class="visual" type="box" pos="0 -0.28 0.372" size="0.02 0.014 0.012" material="clamp_black"/>
      <geom name="clamp_body_b" class="visual" type="box" pos="0 0.28 0.372" size="0.02 0.014 0.012" material="clamp_black"/>
      <geom name="clamp_lever_a" class="visual" type="capsule" fromto="0.0 -0.28 0.384 0.09 -0.28 0.40" size="0.006" material="clamp_red"/>
      <geom name="clamp_lever_b" class="visual" type="capsule" fromto="0.0 0.28 0.384 0.09 0.28 0.40" size="0.006" material="clamp_red"/>
      <!-- Clamp A is a vertical toggle clamp: its handle stands up beside the seam side of
           the pipe, where a robot reaching along the pipe axis would pass. -->
      <geom name="toggle_handle_a" class="visual" type="capsule" fromto="0 -0.28 0.38 -0.03 -0.24 0.66" size="0.02" material="clamp_red"/>
      <geom name="toggle_handle_a_collision" class="collision" type="capsule" fromto="0 -0.28 0.38 -0.03 -0.24 0.66" size="0.02"/>
      <geom name="clamp_a_collision" class="collision" type="cylinder" fromto="0 -0.292 0.30 0 -0.268 0.30" size="0.0635"/>
      <geom name="clamp_b_collision" class="collision" type="cylinder" fromto="0 0.268 0.30 0 0.292 0.30" size="0.0635"/>
      <!-- The pipe: two spools meeting at the seam y = 0, root gap 3 mm. -->
      <geom name="pipe_a" class="visual" type="cylinder" fromto="0 -0.42 0.30 0 -0.0015 0.30" size="0.05715" material="pipe_steel"/>
      <geom name="pipe_b" class="visual" type="cylinder" fromto="0 0.0015 0.30 0 0.42 0.30" size="0.05715" material="pipe_steel"/>
      <geom name="root_gap" class="visual" type="cylinder" fromto="0 -0.0015 0.30 0 0.0015 0.30" size="0.0545" material="root_gap"/>
      <geom name="pipe_collision" class="collision" type="cylinder" fromto="0 -0.42 0.30 0 0.42 0.30" size="0.05715"/>
    </body>

    <!-- front: beside the robot, the seam and the torch in view; overview: the whole cell;
         seam: close-up of the weld. -->
    <camera name="front" pos="-0.75 0.85 0.95" xyaxes="-0.7071 -0.7071 0 0.2337 -0.2337 0.9438" fovy="50"/>
    <camera name="overview" pos="-1.2 -2.0 1.9" xyaxes="0.7682 -0.6402 0 0.3610 0.4332 0.8258" fovy="45"/>
    <camera name="seam" pos="0.05 0.35 0.55" xyaxes="-0.5892 -0.8080 0 0.3027 -0.2207 0.9272" fovy="40"/>
  </worldbody>
</mujoco>
