<mujoco model="paper_cell">
  <!--
  Open cell of scenes/paper_puma560.yaml (lengths in m): the paper-dimension PUMA 560 is
  about 3.5 times a real one and its free base (Fig. 2 of the paper) may float anywhere,
  so the cell has no floor to collide with: a skybox, lights, a ground plane 2 m below the
  world origin (visual only) and a simple fixture under the helical path (a column with a
  turntable, its top 0.1 m below the lowest point of the path, z = 1.0).
  The robot is attached by placement.workcell at the world origin (no mount frame).
  Geom classes "visual" (group 2, no contacts) and "collision" (group 3, hidden).
  -->
  <compiler angle="degree"/>

  <statistic center="-0.5 0 2.4" extent="8"/>

  <visual>
    <headlight diffuse="0.55 0.55 0.55" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="135" elevation="-20"/>
    <map znear="0.01" zfar="60"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
      rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="2 2" reflectance="0.1"/>
    <material name="column" rgba="0.45 0.47 0.5 1" specular="0.4" shininess="0.4"/>
    <material name="table" rgba="0.16 0.32 0.58 1" specular="0.3" shininess="0.3"/>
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
    <light name="top" pos="0 0 12" dir="0 0 -1" directional="true" diffuse="0.6 0.6 0.6"/>
    <light name="fill" pos="-6 -6 8" dir="0.6 0.6 -0.6" diffuse="0.35 0.35 0.35" castshadow="false"/>
    <geom name="ground" class="visual" type="plane" pos="0 0 -2" size="12 12 0.1" material="groundplane"/>
    <geom name="column" class="visual" type="cylinder" fromto="0 0 -2 0 0 0.8" size="0.25" material="column"/>
    <geom name="turntable" class="visual" type="cylinder" fromto="0 0 0.8 0 0 0.9" size="1.1" material="table"/>
    <geom name="fixture_collision" class="collision" type="cylinder" fromto="0 0 0.8 0 0 0.9" size="1.1"/>
    <camera name="front" pos="-8.0 -7.0 5.0" xyaxes="0.6823 -0.7311 0 0.1796 0.1676 0.9694" fovy="45"/>
    <camera name="overview" pos="2.0 -11.0 8.0" xyaxes="0.9751 0.2216 0 -0.1041 0.4579 0.8829" fovy="45"/>
  </worldbody>
</mujoco>
