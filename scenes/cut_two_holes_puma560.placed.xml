<mujoco model="cut_two_holes_puma560 placed">
  <compiler angle="radian" />
  <option integrator="implicitfast" />
  <size nkey="2" />
  <statistic extent="1.6" center="0 0.1 0.4" />
  <visual>
    <global azimuth="150" elevation="-30" />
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
    <material name="sheet" specular="0.7" shininess="0.7" rgba="0.7 0.72 0.74 1" />
    <material name="table" specular="0.3" rgba="0.2 0.22 0.25 1" />
    <material name="slats" specular="0.2" rgba="0.45 0.4 0.35 1" />
    <material name="robot/puma_cream" specular="0.3" shininess="0.4" rgba="0.86 0.83 0.74 1" />
    <material name="robot/puma_grey" specular="0.3" rgba="0.35 0.36 0.38 1" />
    <material name="robot/puma_dark" specular="0.2" rgba="0.12 0.12 0.13 1" />
    <material name="robot/puma_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1" />
    <material name="robot/torch_copper" specular="0.7" shininess="0.7" rgba="0.78 0.5 0.25 1" />
  </asset>
  <worldbody>
    <geom name="floor" class="visual" size="3 3 0.05" type="plane" material="shopfloor" />
    <geom name="floor_collision" class="collision" size="3 3 0.05" type="plane" />
    <camera name="front" quat="0.757886 0.474982 -0.237491 -0.378943" pos="-1.6 -1.2 1.3" fovy="50" />
    <camera name="overview" quat="0.817998 0.429456 -0.177887 -0.338826" pos="-1.8 -1.8 2" />
    <light name="key" pos="-1 -1 2.5" dir="0.348155 0.348155 -0.870388" diffuse="0.6 0.6 0.6" />
    <light name="fill" castshadow="false" pos="1.2 1.5 2" dir="-0.394055 -0.472866 -0.78811" diffuse="0.3 0.3 0.3" />
    <body name="table" pos="0.2 0.15 0.0">
      <geom name="bed" class="visual" size="0.4 0.55 0.03" pos="0 0 0.368" type="box" material="table" />
      <geom name="bed_collision" class="collision" size="0.4 0.55 0.03" pos="0 0 0.368" type="box" />
      <geom name="sheet" class="visual" size="0.38 0.53 0.001" pos="0 0 0.399" type="box" material="sheet" />
      <geom name="sheet_collision" class="collision" size="0.38 0.53 0.001" pos="0 0 0.399" type="box" />
      <geom name="leg_1" class="visual" size="0.025 0.025 0.17" pos="-0.37 -0.52 0.17" type="box" material="table" />
      <geom name="leg_2" class="visual" size="0.025 0.025 0.17" pos="0.37 -0.52 0.17" type="box" material="table" />
      <geom name="leg_3" class="visual" size="0.025 0.025 0.17" pos="-0.37 0.52 0.17" type="box" material="table" />
      <geom name="leg_4" class="visual" size="0.025 0.025 0.17" pos="0.37 0.52 0.17" type="box" material="table" />
      <geom name="legs_front_collision" class="collision" size="0.025 0.545 0.17" pos="-0.37 0 0.17" type="box" />
      <geom name="legs_back_collision" class="collision" size="0.025 0.545 0.17" pos="0.37 0 0.17" type="box" />
    </body>
    <frame name="placement_base" pos="-0.722171894808473 0.27518513859706306 0.0" quat="0.02853655453832797 0.0 0.0 0.9995927496010968">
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
      <geom name="path_seg0" size="0.00247071 0.00131554" pos="0.0999827 0.00131542 0.4" quat="0.707107 0.707046 0.00930225 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg1" size="0.00247071 0.00131554" pos="0.0999135 0.00394536 0.4" quat="0.707107 0.706556 0.0279003 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg2" size="0.00247071 0.00131554" pos="0.0997751 0.00657256 0.4" quat="0.707107 0.705578 0.0464791 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg3" size="0.00247071 0.00131554" pos="0.0995677 0.00919522 0.4" quat="0.707107 0.704111 0.0650256 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg4" size="0.00247071 0.00131554" pos="0.0992913 0.0118115 0.4" quat="0.707107 0.702156 0.0835272 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg5" size="0.00247071 0.00131554" pos="0.0989462 0.0144196 0.4" quat="0.707107 0.699716 0.101971 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg6" size="0.00247071 0.00131554" pos="0.0985326 0.0170177 0.4" quat="0.707107 0.696791 0.120344 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg7" size="0.00247071 0.00131554" pos="0.0980507 0.0196041 0.4" quat="0.707107 0.693383 0.138634 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg8" size="0.00247071 0.00131554" pos="0.0975011 0.0221769 0.4" quat="0.707107 0.689496 0.156828 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg9" size="0.00247071 0.00131554" pos="0.0968839 0.0247343 0.4" quat="0.707107 0.685132 0.174913 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg10" size="0.00247071 0.00131554" pos="0.0961996 0.0272746 0.4" quat="0.707107 0.680293 0.192877 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg11" size="0.00247071 0.00131554" pos="0.0954488 0.029796 0.4" quat="0.707107 0.674983 0.210708 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg12" size="0.00247071 0.00131554" pos="0.0946318 0.0322968 0.4" quat="0.707107 0.669206 0.228393 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg13" size="0.00247071 0.00131554" pos="0.0937494 0.0347753 0.4" quat="0.707107 0.662966 0.24592 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg14" size="0.00247071 0.00131554" pos="0.0928021 0.0372296 0.4" quat="0.707107 0.656267 0.263276 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg15" size="0.00247071 0.00131554" pos="0.0917905 0.0396582 0.4" quat="0.707107 0.649113 0.28045 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg16" size="0.00247071 0.00131554" pos="0.0907154 0.0420594 0.4" quat="0.707107 0.64151 0.29743 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg17" size="0.00247071 0.00131554" pos="0.0895775 0.0444314 0.4" quat="0.707107 0.633463 0.314205 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg18" size="0.00247071 0.00131554" pos="0.0883775 0.0467727 0.4" quat="0.707107 0.624978 0.330761 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg19" size="0.00247071 0.00131554" pos="0.0871164 0.0490815 0.4" quat="0.707107 0.616059 0.347089 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg20" size="0.00247071 0.00131554" pos="0.085795 0.0513565 0.4" quat="0.707107 0.606715 0.363176 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg21" size="0.00247071 0.00131554" pos="0.0844142 0.0535958 0.4" quat="0.707107 0.59695 0.379012 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg22" size="0.00247071 0.00131554" pos="0.082975 0.0557981 0.4" quat="0.707107 0.586772 0.394586 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg23" size="0.00247071 0.00131554" pos="0.0814783 0.0579617 0.4" quat="0.707107 0.576188 0.409887 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg24" size="0.00247071 0.00131554" pos="0.0799252 0.0600852 0.4" quat="0.707107 0.565205 0.424903 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg25" size="0.00247071 0.00131554" pos="0.0783168 0.0621671 0.4" quat="0.707107 0.553831 0.439626 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg26" size="0.00247071 0.00131554" pos="0.0766542 0.064206 0.4" quat="0.707107 0.542074 0.454044 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg27" size="0.00247071 0.00131554" pos="0.0749385 0.0662004 0.4" quat="0.707107 0.529941 0.468148 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg28" size="0.00247071 0.00131554" pos="0.0731709 0.068149 0.4" quat="0.707107 0.517441 0.481928 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg29" size="0.00247071 0.00131554" pos="0.0713527 0.0700505 0.4" quat="0.707107 0.504583 0.495374 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg30" size="0.00247071 0.00131554" pos="0.0694851 0.0719034 0.4" quat="0.707107 0.491376 0.508478 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg31" size="0.00247071 0.00131554" pos="0.0675693 0.0737065 0.4" quat="0.707107 0.477829 0.521229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg32" size="0.00247071 0.00131554" pos="0.0656068 0.0754587 0.4" quat="0.707107 0.463951 0.53362 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg33" size="0.00247071 0.00131554" pos="0.0635989 0.0771586 0.4" quat="0.707107 0.449751 0.545641 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg34" size="0.00247071 0.00131554" pos="0.061547 0.0788051 0.4" quat="0.707107 0.435241 0.557284 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg35" size="0.00247071 0.00131554" pos="0.0594525 0.080397 0.4" quat="0.707107 0.420429 0.568542 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg36" size="0.00247071 0.00131554" pos="0.0573168 0.0819333 0.4" quat="0.707107 0.405326 0.579406 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg37" size="0.00247071 0.00131554" pos="0.0551414 0.0834128 0.4" quat="0.707107 0.389942 0.589869 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg38" size="0.00247071 0.00131554" pos="0.0529278 0.0848346 0.4" quat="0.707107 0.374289 0.599923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg39" size="0.00247071 0.00131554" pos="0.0506776 0.0861977 0.4" quat="0.707107 0.358376 0.609563 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg40" size="0.00247071 0.00131554" pos="0.0483924 0.0875011 0.4" quat="0.707107 0.342215 0.61878 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg41" size="0.00247071 0.00131554" pos="0.0460736 0.088744 0.4" quat="0.707107 0.325818 0.627569 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg42" size="0.00247071 0.00131554" pos="0.0437229 0.0899254 0.4" quat="0.707107 0.309195 0.635923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg43" size="0.00247071 0.00131554" pos="0.041342 0.0910445 0.4" quat="0.707107 0.292357 0.643838 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg44" size="0.00247071 0.00131554" pos="0.0389325 0.0921007 0.4" quat="0.707107 0.275318 0.651306 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg45" size="0.00247071 0.00131554" pos="0.036496 0.093093 0.4" quat="0.707107 0.258088 0.658324 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg46" size="0.00247071 0.00131554" pos="0.0340342 0.094021 0.4" quat="0.707107 0.240679 0.664886 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg47" size="0.00247071 0.00131554" pos="0.0315489 0.0948838 0.4" quat="0.707107 0.223103 0.670988 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg48" size="0.00247071 0.00131554" pos="0.0290417 0.095681 0.4" quat="0.707107 0.205374 0.676625 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg49" size="0.00247071 0.00131554" pos="0.0265144 0.0964119 0.4" quat="0.707107 0.187501 0.681794 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg50" size="0.00247071 0.00131554" pos="0.0239688 0.0970761 0.4" quat="0.707107 0.1695 0.686491 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg51" size="0.00247071 0.00131554" pos="0.0214066 0.0976731 0.4" quat="0.707107 0.15138 0.690713 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg52" size="0.00247071 0.00131554" pos="0.0188295 0.0982024 0.4" quat="0.707107 0.133156 0.694456 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg53" size="0.00247071 0.00131554" pos="0.0162395 0.0986638 0.4" quat="0.707107 0.11484 0.697719 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg54" size="0.00247071 0.00131554" pos="0.0136382 0.0990569 0.4" quat="0.707107 0.0964446 0.700499 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg55" size="0.00247071 0.00131554" pos="0.0110274 0.0993814 0.4" quat="0.707107 0.0779822 0.702794 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg56" size="0.00247071 0.00131554" pos="0.00840901 0.0996371 0.4" quat="0.707107 0.0594658 0.704602 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg57" size="0.00247071 0.00131554" pos="0.0057848 0.0998239 0.4" quat="0.707107 0.0409082 0.705922 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg58" size="0.00247071 0.00131554" pos="0.00315658 0.0999415 0.4" quat="0.707107 0.0223223 0.706754 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg59" size="0.00247071 0.00131554" pos="0.000526182 0.09999 0.4" quat="0.707107 0.00372099 0.707097 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg60" size="0.00247071 0.00131554" pos="-0.00210458 0.0999692 0.4" quat="0.707107 -0.0148829 0.70695 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg61" size="0.00247071 0.00131554" pos="-0.00473389 0.0998792 0.4" quat="0.707107 -0.0334765 0.706314 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg62" size="0.00247071 0.00131554" pos="-0.00735992 0.0997201 0.4" quat="0.707107 -0.052047 0.705189 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg63" size="0.00247071 0.00131554" pos="-0.00998085 0.099492 0.4" quat="0.707107 -0.0705814 0.703575 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg64" size="0.00247071 0.00131554" pos="-0.0125949 0.099195 0.4" quat="0.707107 -0.089067 0.701475 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg65" size="0.00247071 0.00131554" pos="-0.0152002 0.0988293 0.4" quat="0.707107 -0.107491 0.698889 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg66" size="0.00247071 0.00131554" pos="-0.017795 0.0983952 0.4" quat="0.707107 -0.12584 0.695819 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg67" size="0.00247071 0.00131554" pos="-0.0203774 0.0978929 0.4" quat="0.707107 -0.144103 0.692268 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg68" size="0.00247071 0.00131554" pos="-0.0229458 0.097323 0.4" quat="0.707107 -0.162265 0.688237 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg69" size="0.00247071 0.00131554" pos="-0.0254983 0.0966856 0.4" quat="0.707107 -0.180316 0.68373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg70" size="0.00247071 0.00131554" pos="-0.0280331 0.0959813 0.4" quat="0.707107 -0.198241 0.678749 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg71" size="0.00247071 0.00131554" pos="-0.0305485 0.0952106 0.4" quat="0.707107 -0.216029 0.673299 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg72" size="0.00247071 0.00131554" pos="-0.0330428 0.094374 0.4" quat="0.707107 -0.233668 0.667382 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg73" size="0.00247071 0.00131554" pos="-0.0355142 0.093472 0.4" quat="0.707107 -0.251145 0.661004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg74" size="0.00247071 0.00131554" pos="-0.037961 0.0925053 0.4" quat="0.707107 -0.268448 0.654168 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg75" size="0.00247071 0.00131554" pos="-0.0403815 0.0914746 0.4" quat="0.707107 -0.285565 0.646879 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg76" size="0.00247071 0.00131554" pos="-0.0427741 0.0903806 0.4" quat="0.707107 -0.302485 0.639142 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg77" size="0.00247071 0.00131554" pos="-0.0451371 0.089224 0.4" quat="0.707107 -0.319195 0.630963 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg78" size="0.00247071 0.00131554" pos="-0.0474688 0.0880056 0.4" quat="0.707107 -0.335684 0.622347 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg79" size="0.00247071 0.00131554" pos="-0.0497677 0.0867263 0.4" quat="0.707107 -0.351941 0.613301 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg80" size="0.00247071 0.00131554" pos="-0.0520321 0.085387 0.4" quat="0.707107 -0.367954 0.603829 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg81" size="0.00247071 0.00131554" pos="-0.0542605 0.0839885 0.4" quat="0.707107 -0.383713 0.59394 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg82" size="0.00247071 0.00131554" pos="-0.0564513 0.0825319 0.4" quat="0.707107 -0.399205 0.583639 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg83" size="0.00247071 0.00131554" pos="-0.058603 0.0810182 0.4" quat="0.707107 -0.414422 0.572935 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg84" size="0.00247071 0.00131554" pos="-0.0607142 0.0794484 0.4" quat="0.707107 -0.429351 0.561834 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg85" size="0.00247071 0.00131554" pos="-0.0627834 0.0778236 0.4" quat="0.707107 -0.443984 0.550344 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg86" size="0.00247071 0.00131554" pos="-0.0648091 0.076145 0.4" quat="0.707107 -0.458309 0.538473 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg87" size="0.00247071 0.00131554" pos="-0.0667899 0.0744136 0.4" quat="0.707107 -0.472317 0.526229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg88" size="0.00247071 0.00131554" pos="-0.0687245 0.0726307 0.4" quat="0.707107 -0.485997 0.513621 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg89" size="0.00247071 0.00131554" pos="-0.0706115 0.0707975 0.4" quat="0.707107 -0.499342 0.500657 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg90" size="0.00247071 0.00131554" pos="-0.0724496 0.0689153 0.4" quat="0.707107 -0.51234 0.487347 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg91" size="0.00247071 0.00131554" pos="-0.0742376 0.0669854 0.4" quat="0.707107 -0.524984 0.4737 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg92" size="0.00247071 0.00131554" pos="-0.0759742 0.0650092 0.4" quat="0.707107 -0.537265 0.459724 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg93" size="0.00247071 0.00131554" pos="-0.0776582 0.0629879 0.4" quat="0.707107 -0.549174 0.44543 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg94" size="0.00247071 0.00131554" pos="-0.0792884 0.060923 0.4" quat="0.707107 -0.560702 0.430828 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg95" size="0.00247071 0.00131554" pos="-0.0808638 0.058816 0.4" quat="0.707107 -0.571843 0.415928 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg96" size="0.00247071 0.00131554" pos="-0.0823831 0.0566682 0.4" quat="0.707107 -0.582587 0.40074 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg97" size="0.00247071 0.00131554" pos="-0.0838455 0.0544813 0.4" quat="0.707107 -0.592928 0.385274 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg98" size="0.00247071 0.00131554" pos="-0.0852498 0.0522566 0.4" quat="0.707107 -0.602859 0.369542 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg99" size="0.00247071 0.00131554" pos="-0.086595 0.0499957 0.4" quat="0.707107 -0.612372 0.353553 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg100" size="0.00247071 0.00131554" pos="-0.0878804 0.0477002 0.4" quat="0.707107 -0.621462 0.33732 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg101" size="0.00247071 0.00131554" pos="-0.0891049 0.0453717 0.4" quat="0.707107 -0.630121 0.320854 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg102" size="0.00247071 0.00131554" pos="-0.0902677 0.0430118 0.4" quat="0.707107 -0.638344 0.304165 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg103" size="0.00247071 0.00131554" pos="-0.091368 0.0406221 0.4" quat="0.707107 -0.646125 0.287266 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg104" size="0.00247071 0.00131554" pos="-0.0924051 0.0382043 0.4" quat="0.707107 -0.653459 0.270168 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg105" size="0.00247071 0.00131554" pos="-0.0933782 0.03576 0.4" quat="0.707107 -0.660341 0.252883 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg106" size="0.00247071 0.00131554" pos="-0.0942867 0.033291 0.4" quat="0.707107 -0.666765 0.235423 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg107" size="0.00247071 0.00131554" pos="-0.0951299 0.0307989 0.4" quat="0.707107 -0.672728 0.2178 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg108" size="0.00247071 0.00131554" pos="-0.0959072 0.0282855 0.4" quat="0.707107 -0.678225 0.200026 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg109" size="0.00247071 0.00131554" pos="-0.0966182 0.0257526 0.4" quat="0.707107 -0.683253 0.182114 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg110" size="0.00247071 0.00131554" pos="-0.0972623 0.0232018 0.4" quat="0.707107 -0.687808 0.164076 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg111" size="0.00247071 0.00131554" pos="-0.097839 0.0206349 0.4" quat="0.707107 -0.691886 0.145924 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg112" size="0.00247071 0.00131554" pos="-0.098348 0.0180538 0.4" quat="0.707107 -0.695486 0.127671 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg113" size="0.00247071 0.00131554" pos="-0.0987889 0.0154602 0.4" quat="0.707107 -0.698604 0.109329 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg114" size="0.00247071 0.00131554" pos="-0.0991615 0.0128558 0.4" quat="0.707107 -0.701238 0.0909123 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg115" size="0.00247071 0.00131554" pos="-0.0994654 0.0102426 0.4" quat="0.707107 -0.703387 0.0724324 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg116" size="0.00247071 0.00131554" pos="-0.0997004 0.00762227 0.4" quat="0.707107 -0.705049 0.0539023 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg117" size="0.00247071 0.00131554" pos="-0.0998664 0.00499667 0.4" quat="0.707107 -0.706223 0.0353348 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg118" size="0.00247071 0.00131554" pos="-0.0999633 0.00236761 0.4" quat="0.707107 -0.706909 0.016743 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg119" size="0.00247071 0.00131554" pos="-0.099991 -0.000263092 0.4" quat="0.707107 -0.707104 -0.0018605 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg120" size="0.00247071 0.00131554" pos="-0.0999495 -0.00289361 0.4" quat="0.707107 -0.706811 -0.0204627 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg121" size="0.00247071 0.00131554" pos="-0.0998387 -0.00552213 0.4" quat="0.707107 -0.706028 -0.0390507 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg122" size="0.00247071 0.00131554" pos="-0.0996589 -0.00814682 0.4" quat="0.707107 -0.704756 -0.0576117 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg123" size="0.00247071 0.00131554" pos="-0.0994101 -0.0107659 0.4" quat="0.707107 -0.702996 -0.0761328 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg124" size="0.00247071 0.00131554" pos="-0.0990924 -0.0133775 0.4" quat="0.707107 -0.70075 -0.0946012 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg125" size="0.00247071 0.00131554" pos="-0.0987062 -0.0159798 0.4" quat="0.707107 -0.698019 -0.113004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg126" size="0.00247071 0.00131554" pos="-0.0982516 -0.0185711 0.4" quat="0.707107 -0.694804 -0.131329 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg127" size="0.00247071 0.00131554" pos="-0.0977291 -0.0211495 0.4" quat="0.707107 -0.691109 -0.149563 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg128" size="0.00247071 0.00131554" pos="-0.0971388 -0.0237133 0.4" quat="0.707107 -0.686935 -0.167693 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg129" size="0.00247071 0.00131554" pos="-0.0964813 -0.0262607 0.4" quat="0.707107 -0.682285 -0.185707 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg130" size="0.00247071 0.00131554" pos="-0.0957571 -0.0287898 0.4" quat="0.707107 -0.677163 -0.203593 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg131" size="0.00247071 0.00131554" pos="-0.0949665 -0.0312991 0.4" quat="0.707107 -0.671573 -0.221337 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg132" size="0.00247071 0.00131554" pos="-0.0941102 -0.0337867 0.4" quat="0.707107 -0.665517 -0.238929 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg133" size="0.00247071 0.00131554" pos="-0.0931887 -0.0362509 0.4" quat="0.707107 -0.659001 -0.256355 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg134" size="0.00247071 0.00131554" pos="-0.0922028 -0.03869 0.4" quat="0.707107 -0.652029 -0.273603 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg135" size="0.00247071 0.00131554" pos="-0.091153 -0.0411023 0.4" quat="0.707107 -0.644605 -0.290662 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg136" size="0.00247071 0.00131554" pos="-0.0900401 -0.0434862 0.4" quat="0.707107 -0.636735 -0.30752 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg137" size="0.00247071 0.00131554" pos="-0.0888649 -0.0458399 0.4" quat="0.707107 -0.628424 -0.324165 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg138" size="0.00247071 0.00131554" pos="-0.0876282 -0.048162 0.4" quat="0.707107 -0.619678 -0.340586 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg139" size="0.00247071 0.00131554" pos="-0.0863308 -0.0504507 0.4" quat="0.707107 -0.610503 -0.356771 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg140" size="0.00247071 0.00131554" pos="-0.0849736 -0.0527044 0.4" quat="0.707107 -0.600906 -0.372709 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg141" size="0.00247071 0.00131554" pos="-0.0835576 -0.0549217 0.4" quat="0.707107 -0.590893 -0.388389 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg142" size="0.00247071 0.00131554" pos="-0.0820838 -0.057101 0.4" quat="0.707107 -0.58047 -0.4038 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg143" size="0.00247071 0.00131554" pos="-0.0805531 -0.0592407 0.4" quat="0.707107 -0.569646 -0.418931 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg144" size="0.00247071 0.00131554" pos="-0.0789667 -0.0613394 0.4" quat="0.707107 -0.558427 -0.433773 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg145" size="0.00247071 0.00131554" pos="-0.0773256 -0.0633957 0.4" quat="0.707107 -0.546822 -0.448314 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg146" size="0.00247071 0.00131554" pos="-0.075631 -0.0654081 0.4" quat="0.707107 -0.534838 -0.462545 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg147" size="0.00247071 0.00131554" pos="-0.0738841 -0.0673752 0.4" quat="0.707107 -0.522484 -0.476456 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg148" size="0.00247071 0.00131554" pos="-0.072086 -0.0692956 0.4" quat="0.707107 -0.509769 -0.490036 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg149" size="0.00247071 0.00131554" pos="-0.0702379 -0.0711681 0.4" quat="0.707107 -0.4967 -0.503278 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg150" size="0.00247071 0.00131554" pos="-0.0683413 -0.0729913 0.4" quat="0.707107 -0.483288 -0.516171 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg151" size="0.00247071 0.00131554" pos="-0.0663974 -0.074764 0.4" quat="0.707107 -0.469541 -0.528707 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg152" size="0.00247071 0.00131554" pos="-0.0644075 -0.076485 0.4" quat="0.707107 -0.455469 -0.540877 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg153" size="0.00247071 0.00131554" pos="-0.062373 -0.0781529 0.4" quat="0.707107 -0.441082 -0.552673 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg154" size="0.00247071 0.00131554" pos="-0.0602953 -0.0797668 0.4" quat="0.707107 -0.426389 -0.564085 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg155" size="0.00247071 0.00131554" pos="-0.0581759 -0.0813255 0.4" quat="0.707107 -0.411401 -0.575108 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg156" size="0.00247071 0.00131554" pos="-0.0560162 -0.0828279 0.4" quat="0.707107 -0.396129 -0.585732 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg157" size="0.00247071 0.00131554" pos="-0.0538177 -0.0842729 0.4" quat="0.707107 -0.380582 -0.595951 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg158" size="0.00247071 0.00131554" pos="-0.051582 -0.0856596 0.4" quat="0.707107 -0.364771 -0.605757 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg159" size="0.00247071 0.00131554" pos="-0.0493106 -0.086987 0.4" quat="0.707107 -0.348709 -0.615144 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg160" size="0.00247071 0.00131554" pos="-0.047005 -0.0882542 0.4" quat="0.707107 -0.332405 -0.624105 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg161" size="0.00247071 0.00131554" pos="-0.0446669 -0.0894602 0.4" quat="0.707107 -0.31587 -0.632634 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg162" size="0.00247071 0.00131554" pos="-0.0422979 -0.0906044 0.4" quat="0.707107 -0.299117 -0.640725 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg163" size="0.00247071 0.00131554" pos="-0.0398996 -0.0916858 0.4" quat="0.707107 -0.282157 -0.648373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg164" size="0.00247071 0.00131554" pos="-0.0374737 -0.0927038 0.4" quat="0.707107 -0.265002 -0.655572 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg165" size="0.00247071 0.00131554" pos="-0.0350218 -0.0936576 0.4" quat="0.707107 -0.247663 -0.662316 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg166" size="0.00247071 0.00131554" pos="-0.0325457 -0.0945465 0.4" quat="0.707107 -0.230153 -0.668603 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg167" size="0.00247071 0.00131554" pos="-0.0300471 -0.09537 0.4" quat="0.707107 -0.212483 -0.674426 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg168" size="0.00247071 0.00131554" pos="-0.0275276 -0.0961275 0.4" quat="0.707107 -0.194667 -0.679783 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg169" size="0.00247071 0.00131554" pos="-0.0249891 -0.0968185 0.4" quat="0.707107 -0.176715 -0.684669 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg170" size="0.00247071 0.00131554" pos="-0.0224333 -0.0974424 0.4" quat="0.707107 -0.158641 -0.689081 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg171" size="0.00247071 0.00131554" pos="-0.019862 -0.0979988 0.4" quat="0.707107 -0.140458 -0.693016 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg172" size="0.00247071 0.00131554" pos="-0.0172769 -0.0984874 0.4" quat="0.707107 -0.122177 -0.696472 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg173" size="0.00247071 0.00131554" pos="-0.0146799 -0.0989079 0.4" quat="0.707107 -0.103812 -0.699445 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg174" size="0.00247071 0.00131554" pos="-0.0120727 -0.0992599 0.4" quat="0.707107 -0.0853744 -0.701934 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg175" size="0.00247071 0.00131554" pos="-0.00945716 -0.0995431 0.4" quat="0.707107 -0.066878 -0.703937 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg176" size="0.00247071 0.00131554" pos="-0.00683506 -0.0997575 0.4" quat="0.707107 -0.0483354 -0.705453 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg177" size="0.00247071 0.00131554" pos="-0.00420823 -0.0999028 0.4" quat="0.707107 -0.0297593 -0.70648 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg178" size="0.00247071 0.00131554" pos="-0.00157849 -0.0999789 0.4" quat="0.707107 -0.0111626 -0.707019 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg179" size="0.00247071 0.00131554" pos="0.00105235 -0.0999858 0.4" quat="0.707107 0.00744188 -0.707068 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg180" size="0.00247071 0.00131554" pos="0.00368246 -0.0999235 0.4" quat="0.707107 0.0260412 -0.706627 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg181" size="0.00247071 0.00131554" pos="0.00631002 -0.099792 0.4" quat="0.707107 0.0446224 -0.705697 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg182" size="0.00247071 0.00131554" pos="0.00893321 -0.0995915 0.4" quat="0.707107 0.0631728 -0.704279 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg183" size="0.00247071 0.00131554" pos="0.0115502 -0.099322 0.4" quat="0.707107 0.0816794 -0.702373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg184" size="0.00247071 0.00131554" pos="0.0141592 -0.0989838 0.4" quat="0.707107 0.10013 -0.699981 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg185" size="0.00247071 0.00131554" pos="0.0167584 -0.098577 0.4" quat="0.707107 0.11851 -0.697105 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg186" size="0.00247071 0.00131554" pos="0.019346 -0.098102 0.4" quat="0.707107 0.136809 -0.693746 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg187" size="0.00247071 0.00131554" pos="0.0219203 -0.0975591 0.4" quat="0.707107 0.155013 -0.689906 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg188" size="0.00247071 0.00131554" pos="0.0244793 -0.0969486 0.4" quat="0.707107 0.17311 -0.68559 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg189" size="0.00247071 0.00131554" pos="0.0270214 -0.096271 0.4" quat="0.707107 0.191087 -0.680798 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg190" size="0.00247071 0.00131554" pos="0.0295448 -0.0955268 0.4" quat="0.707107 0.208931 -0.675535 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg191" size="0.00247071 0.00131554" pos="0.0320477 -0.0947165 0.4" quat="0.707107 0.226631 -0.669805 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg192" size="0.00247071 0.00131554" pos="0.0345285 -0.0938406 0.4" quat="0.707107 0.244174 -0.66361 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg193" size="0.00247071 0.00131554" pos="0.0369853 -0.0928997 0.4" quat="0.707107 0.261548 -0.656957 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg194" size="0.00247071 0.00131554" pos="0.0394166 -0.0918945 0.4" quat="0.707107 0.278741 -0.649849 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg195" size="0.00247071 0.00131554" pos="0.0418205 -0.0908257 0.4" quat="0.707107 0.295741 -0.64229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg196" size="0.00247071 0.00131554" pos="0.0441955 -0.0896941 0.4" quat="0.707107 0.312537 -0.634288 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg197" size="0.00247071 0.00131554" pos="0.04654 -0.0885003 0.4" quat="0.707107 0.329116 -0.625846 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg198" size="0.00247071 0.00131554" pos="0.0488522 -0.0872453 0.4" quat="0.707107 0.345467 -0.616971 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg0" size="0.00247071 0.000710394" pos="0.109992 0.30071 0.4" quat="0.707107 0.707057 0.00837207 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg1" size="0.00247071 0.000710394" pos="0.109958 0.302131 0.4" quat="0.707107 0.706661 0.0251115 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg2" size="0.00247071 0.000710394" pos="0.109891 0.30355 0.4" quat="0.707107 0.705868 0.0418369 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg3" size="0.00247071 0.000710394" pos="0.10979 0.304967 0.4" quat="0.707107 0.70468 0.0585388 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg4" size="0.00247071 0.000710394" pos="0.109655 0.306381 0.4" quat="0.707107 0.703096 0.0752079 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg5" size="0.00247071 0.000710394" pos="0.109488 0.307792 0.4" quat="0.707107 0.701118 0.0918348 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg6" size="0.00247071 0.000710394" pos="0.109286 0.309198 0.4" quat="0.707107 0.698747 0.10841 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg7" size="0.00247071 0.000710394" pos="0.109052 0.310599 0.4" quat="0.707107 0.695984 0.124925 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg8" size="0.00247071 0.000710394" pos="0.108785 0.311995 0.4" quat="0.707107 0.692831 0.141369 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg9" size="0.00247071 0.000710394" pos="0.108484 0.313383 0.4" quat="0.707107 0.689289 0.157735 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg10" size="0.00247071 0.000710394" pos="0.108151 0.314764 0.4" quat="0.707107 0.685361 0.174012 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg11" size="0.00247071 0.000710394" pos="0.107785 0.316137 0.4" quat="0.707107 0.681049 0.190191 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg12" size="0.00247071 0.000710394" pos="0.107387 0.317501 0.4" quat="0.707107 0.676354 0.206264 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg13" size="0.00247071 0.000710394" pos="0.106956 0.318855 0.4" quat="0.707107 0.671281 0.22222 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg14" size="0.00247071 0.000710394" pos="0.106494 0.320198 0.4" quat="0.707107 0.665831 0.238053 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg15" size="0.00247071 0.000710394" pos="0.106 0.32153 0.4" quat="0.707107 0.660008 0.253752 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg16" size="0.00247071 0.000710394" pos="0.105474 0.32285 0.4" quat="0.707107 0.653814 0.269308 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg17" size="0.00247071 0.000710394" pos="0.104917 0.324157 0.4" quat="0.707107 0.647254 0.284714 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg18" size="0.00247071 0.000710394" pos="0.10433 0.325451 0.4" quat="0.707107 0.640331 0.29996 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg19" size="0.00247071 0.000710394" pos="0.103712 0.32673 0.4" quat="0.707107 0.633049 0.315038 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg20" size="0.00247071 0.000710394" pos="0.103064 0.327994 0.4" quat="0.707107 0.625412 0.329939 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg21" size="0.00247071 0.000710394" pos="0.102387 0.329243 0.4" quat="0.707107 0.617425 0.344655 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg22" size="0.00247071 0.000710394" pos="0.101679 0.330475 0.4" quat="0.707107 0.609091 0.359178 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg23" size="0.00247071 0.000710394" pos="0.100943 0.33169 0.4" quat="0.707107 0.600415 0.373499 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg24" size="0.00247071 0.000710394" pos="0.100179 0.332888 0.4" quat="0.707107 0.591403 0.387611 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg25" size="0.00247071 0.000710394" pos="0.0993859 0.334067 0.4" quat="0.707107 0.582059 0.401506 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg26" size="0.00247071 0.000710394" pos="0.0985654 0.335226 0.4" quat="0.707107 0.572389 0.415175 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg27" size="0.00247071 0.000710394" pos="0.0977177 0.336366 0.4" quat="0.707107 0.562398 0.428612 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg28" size="0.00247071 0.000710394" pos="0.0968433 0.337486 0.4" quat="0.707107 0.552092 0.441808 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg29" size="0.00247071 0.000710394" pos="0.0959425 0.338585 0.4" quat="0.707107 0.541476 0.454757 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg30" size="0.00247071 0.000710394" pos="0.095016 0.339662 0.4" quat="0.707107 0.530556 0.467451 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg31" size="0.00247071 0.000710394" pos="0.0940643 0.340716 0.4" quat="0.707107 0.519339 0.479882 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg32" size="0.00247071 0.000710394" pos="0.0930879 0.341748 0.4" quat="0.707107 0.507831 0.492045 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg33" size="0.00247071 0.000710394" pos="0.0920872 0.342757 0.4" quat="0.707107 0.496038 0.503931 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg34" size="0.00247071 0.000710394" pos="0.091063 0.343742 0.4" quat="0.707107 0.483967 0.515535 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg35" size="0.00247071 0.000710394" pos="0.0900158 0.344702 0.4" quat="0.707107 0.471624 0.52685 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg36" size="0.00247071 0.000710394" pos="0.0889461 0.345637 0.4" quat="0.707107 0.459017 0.537869 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg37" size="0.00247071 0.000710394" pos="0.0878546 0.346546 0.4" quat="0.707107 0.446152 0.548587 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg38" size="0.00247071 0.000710394" pos="0.0867419 0.347429 0.4" quat="0.707107 0.433038 0.558998 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg39" size="0.00247071 0.000710394" pos="0.0856086 0.348286 0.4" quat="0.707107 0.41968 0.569094 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg40" size="0.00247071 0.000710394" pos="0.0844553 0.349115 0.4" quat="0.707107 0.406088 0.578872 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg41" size="0.00247071 0.000710394" pos="0.0832826 0.349918 0.4" quat="0.707107 0.392267 0.588325 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg42" size="0.00247071 0.000710394" pos="0.0820914 0.350692 0.4" quat="0.707107 0.378227 0.597448 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg43" size="0.00247071 0.000710394" pos="0.0808821 0.351437 0.4" quat="0.707107 0.363974 0.606237 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg44" size="0.00247071 0.000710394" pos="0.0796555 0.352154 0.4" quat="0.707107 0.349518 0.614685 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg45" size="0.00247071 0.000710394" pos="0.0784123 0.352842 0.4" quat="0.707107 0.334865 0.622788 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg46" size="0.00247071 0.000710394" pos="0.0771531 0.3535 0.4" quat="0.707107 0.320025 0.630543 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg47" size="0.00247071 0.000710394" pos="0.0758787 0.354128 0.4" quat="0.707107 0.305005 0.637944 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg48" size="0.00247071 0.000710394" pos="0.0745898 0.354725 0.4" quat="0.707107 0.289814 0.644987 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg49" size="0.00247071 0.000710394" pos="0.0732871 0.355292 0.4" quat="0.707107 0.274461 0.651668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg50" size="0.00247071 0.000710394" pos="0.0719714 0.355828 0.4" quat="0.707107 0.258954 0.657984 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg51" size="0.00247071 0.000710394" pos="0.0706433 0.356332 0.4" quat="0.707107 0.243301 0.663931 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg52" size="0.00247071 0.000710394" pos="0.0693037 0.356805 0.4" quat="0.707107 0.227512 0.669506 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg53" size="0.00247071 0.000710394" pos="0.0679532 0.357247 0.4" quat="0.707107 0.211596 0.674705 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg54" size="0.00247071 0.000710394" pos="0.0665927 0.357656 0.4" quat="0.707107 0.195561 0.679526 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg55" size="0.00247071 0.000710394" pos="0.0652229 0.358032 0.4" quat="0.707107 0.179416 0.683966 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg56" size="0.00247071 0.000710394" pos="0.0638445 0.358377 0.4" quat="0.707107 0.163171 0.688023 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg57" size="0.00247071 0.000710394" pos="0.0624584 0.358688 0.4" quat="0.707107 0.146834 0.691693 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg58" size="0.00247071 0.000710394" pos="0.0610653 0.358967 0.4" quat="0.707107 0.130415 0.694976 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg59" size="0.00247071 0.000710394" pos="0.0596659 0.359212 0.4" quat="0.707107 0.113922 0.697869 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg60" size="0.00247071 0.000710394" pos="0.0582612 0.359424 0.4" quat="0.707107 0.0973661 0.700371 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg61" size="0.00247071 0.000710394" pos="0.0568518 0.359603 0.4" quat="0.707107 0.0807553 0.70248 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg62" size="0.00247071 0.000710394" pos="0.0554386 0.359749 0.4" quat="0.707107 0.0640993 0.704195 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg63" size="0.00247071 0.000710394" pos="0.0540224 0.359861 0.4" quat="0.707107 0.0474073 0.705516 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg64" size="0.00247071 0.000710394" pos="0.0526038 0.359939 0.4" quat="0.707107 0.0306887 0.706441 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg65" size="0.00247071 0.000710394" pos="0.0511839 0.359984 0.4" quat="0.707107 0.0139529 0.706969 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg66" size="0.00247071 0.000710394" pos="0.0497632 0.359995 0.4" quat="0.707107 -0.00279075 0.707101 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg67" size="0.00247071 0.000710394" pos="0.0483427 0.359973 0.4" quat="0.707107 -0.0195328 0.706837 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg68" size="0.00247071 0.000710394" pos="0.0469231 0.359917 0.4" quat="0.707107 -0.0362639 0.706176 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg69" size="0.00247071 0.000710394" pos="0.0455053 0.359827 0.4" quat="0.707107 -0.0529747 0.70512 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg70" size="0.00247071 0.000710394" pos="0.0440899 0.359704 0.4" quat="0.707107 -0.0696557 0.703668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg71" size="0.00247071 0.000710394" pos="0.0426779 0.359547 0.4" quat="0.707107 -0.0862977 0.701821 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg72" size="0.00247071 0.000710394" pos="0.04127 0.359357 0.4" quat="0.707107 -0.102891 0.699581 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg73" size="0.00247071 0.000710394" pos="0.039867 0.359134 0.4" quat="0.707107 -0.119427 0.696948 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg74" size="0.00247071 0.000710394" pos="0.0384696 0.358877 0.4" quat="0.707107 -0.135896 0.693925 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg75" size="0.00247071 0.000710394" pos="0.0370788 0.358588 0.4" quat="0.707107 -0.152289 0.690513 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg76" size="0.00247071 0.000710394" pos="0.0356951 0.358265 0.4" quat="0.707107 -0.168596 0.686713 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg77" size="0.00247071 0.000710394" pos="0.0343195 0.35791 0.4" quat="0.707107 -0.184809 0.682529 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg78" size="0.00247071 0.000710394" pos="0.0329527 0.357523 0.4" quat="0.707107 -0.200918 0.677962 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg79" size="0.00247071 0.000710394" pos="0.0315955 0.357103 0.4" quat="0.707107 -0.216915 0.673014 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg80" size="0.00247071 0.000710394" pos="0.0302485 0.356651 0.4" quat="0.707107 -0.23279 0.667689 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg81" size="0.00247071 0.000710394" pos="0.0289127 0.356168 0.4" quat="0.707107 -0.248534 0.66199 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg82" size="0.00247071 0.000710394" pos="0.0275886 0.355653 0.4" quat="0.707107 -0.264139 0.65592 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg83" size="0.00247071 0.000710394" pos="0.0262771 0.355106 0.4" quat="0.707107 -0.279596 0.649481 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg84" size="0.00247071 0.000710394" pos="0.024979 0.354529 0.4" quat="0.707107 -0.294896 0.642679 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg85" size="0.00247071 0.000710394" pos="0.0236948 0.353922 0.4" quat="0.707107 -0.310031 0.635516 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg86" size="0.00247071 0.000710394" pos="0.0224255 0.353284 0.4" quat="0.707107 -0.324992 0.627997 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg87" size="0.00247071 0.000710394" pos="0.0211715 0.352616 0.4" quat="0.707107 -0.339771 0.620126 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg88" size="0.00247071 0.000710394" pos="0.0199338 0.351918 0.4" quat="0.707107 -0.354359 0.611907 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg89" size="0.00247071 0.000710394" pos="0.0187129 0.351192 0.4" quat="0.707107 -0.368748 0.603345 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg90" size="0.00247071 0.000710394" pos="0.0175095 0.350437 0.4" quat="0.707107 -0.382931 0.594444 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg91" size="0.00247071 0.000710394" pos="0.0163244 0.349653 0.4" quat="0.707107 -0.396899 0.58521 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg92" size="0.00247071 0.000710394" pos="0.0151581 0.348842 0.4" quat="0.707107 -0.410644 0.575649 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg93" size="0.00247071 0.000710394" pos="0.0140114 0.348003 0.4" quat="0.707107 -0.424159 0.565764 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg94" size="0.00247071 0.000710394" pos="0.0128849 0.347138 0.4" quat="0.707107 -0.437437 0.555562 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg95" size="0.00247071 0.000710394" pos="0.0117791 0.346246 0.4" quat="0.707107 -0.450469 0.545049 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg96" size="0.00247071 0.000710394" pos="0.0106948 0.345328 0.4" quat="0.707107 -0.463248 0.534229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg97" size="0.00247071 0.000710394" pos="0.00963259 0.344384 0.4" quat="0.707107 -0.475768 0.523111 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg98" size="0.00247071 0.000710394" pos="0.00859297 0.343416 0.4" quat="0.707107 -0.488021 0.511699 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg99" size="0.00247071 0.000710394" pos="0.00757657 0.342423 0.4" quat="0.707107 -0.5 0.5 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg100" size="0.00247071 0.000710394" pos="0.00658395 0.341407 0.4" quat="0.707107 -0.511699 0.488021 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg101" size="0.00247071 0.000710394" pos="0.00561568 0.340367 0.4" quat="0.707107 -0.523111 0.475768 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg102" size="0.00247071 0.000710394" pos="0.0046723 0.339305 0.4" quat="0.707107 -0.534229 0.463248 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg103" size="0.00247071 0.000710394" pos="0.00375434 0.338221 0.4" quat="0.707107 -0.545049 0.450469 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg104" size="0.00247071 0.000710394" pos="0.00286231 0.337115 0.4" quat="0.707107 -0.555562 0.437437 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg105" size="0.00247071 0.000710394" pos="0.0019967 0.335989 0.4" quat="0.707107 -0.565764 0.424159 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg106" size="0.00247071 0.000710394" pos="0.00115802 0.334842 0.4" quat="0.707107 -0.575649 0.410644 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg107" size="0.00247071 0.000710394" pos="0.000346724 0.333676 0.4" quat="0.707107 -0.58521 0.396899 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg108" size="0.00247071 0.000710394" pos="-0.000436731 0.33249 0.4" quat="0.707107 -0.594444 0.382931 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg109" size="0.00247071 0.000710394" pos="-0.0011919 0.331287 0.4" quat="0.707107 -0.603345 0.368748 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg110" size="0.00247071 0.000710394" pos="-0.00191837 0.330066 0.4" quat="0.707107 -0.611907 0.354359 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg111" size="0.00247071 0.000710394" pos="-0.00261573 0.328828 0.4" quat="0.707107 -0.620126 0.339771 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg112" size="0.00247071 0.000710394" pos="-0.00328358 0.327575 0.4" quat="0.707107 -0.627997 0.324992 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg113" size="0.00247071 0.000710394" pos="-0.00392156 0.326305 0.4" quat="0.707107 -0.635516 0.310031 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg114" size="0.00247071 0.000710394" pos="-0.0045293 0.325021 0.4" quat="0.707107 -0.642679 0.294896 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg115" size="0.00247071 0.000710394" pos="-0.00510646 0.323723 0.4" quat="0.707107 -0.649481 0.279596 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg116" size="0.00247071 0.000710394" pos="-0.00565272 0.322411 0.4" quat="0.707107 -0.65592 0.264139 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg117" size="0.00247071 0.000710394" pos="-0.00616778 0.321087 0.4" quat="0.707107 -0.66199 0.248534 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg118" size="0.00247071 0.000710394" pos="-0.00665134 0.319751 0.4" quat="0.707107 -0.667689 0.23279 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg119" size="0.00247071 0.000710394" pos="-0.00710313 0.318405 0.4" quat="0.707107 -0.673014 0.216915 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg120" size="0.00247071 0.000710394" pos="-0.00752291 0.317047 0.4" quat="0.707107 -0.677962 0.200918 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg121" size="0.00247071 0.000710394" pos="-0.00791043 0.31568 0.4" quat="0.707107 -0.682529 0.184809 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg122" size="0.00247071 0.000710394" pos="-0.00826548 0.314305 0.4" quat="0.707107 -0.686713 0.168596 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg123" size="0.00247071 0.000710394" pos="-0.00858786 0.312921 0.4" quat="0.707107 -0.690513 0.152289 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg124" size="0.00247071 0.000710394" pos="-0.00887738 0.31153 0.4" quat="0.707107 -0.693925 0.135896 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg125" size="0.00247071 0.000710394" pos="-0.00913389 0.310133 0.4" quat="0.707107 -0.696948 0.119427 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg126" size="0.00247071 0.000710394" pos="-0.00935724 0.30873 0.4" quat="0.707107 -0.699581 0.102891 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg127" size="0.00247071 0.000710394" pos="-0.00954731 0.307322 0.4" quat="0.707107 -0.701821 0.0862977 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg128" size="0.00247071 0.000710394" pos="-0.00970399 0.30591 0.4" quat="0.707107 -0.703668 0.0696557 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg129" size="0.00247071 0.000710394" pos="-0.00982719 0.304495 0.4" quat="0.707107 -0.70512 0.0529747 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg130" size="0.00247071 0.000710394" pos="-0.00991684 0.303077 0.4" quat="0.707107 -0.706176 0.0362639 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg131" size="0.00247071 0.000710394" pos="-0.0099729 0.301657 0.4" quat="0.707107 -0.706837 0.0195328 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg132" size="0.00247071 0.000710394" pos="-0.00999533 0.300237 0.4" quat="0.707107 -0.707101 0.00279075 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg133" size="0.00247071 0.000710394" pos="-0.00998411 0.298816 0.4" quat="0.707107 -0.706969 -0.0139529 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg134" size="0.00247071 0.000710394" pos="-0.00993926 0.297396 0.4" quat="0.707107 -0.706441 -0.0306887 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg135" size="0.00247071 0.000710394" pos="-0.00986081 0.295978 0.4" quat="0.707107 -0.705516 -0.0474073 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg136" size="0.00247071 0.000710394" pos="-0.00974878 0.294561 0.4" quat="0.707107 -0.704195 -0.0640993 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg137" size="0.00247071 0.000710394" pos="-0.00960325 0.293148 0.4" quat="0.707107 -0.70248 -0.0807553 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg138" size="0.00247071 0.000710394" pos="-0.0094243 0.291739 0.4" quat="0.707107 -0.700371 -0.0973661 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg139" size="0.00247071 0.000710394" pos="-0.00921203 0.290334 0.4" quat="0.707107 -0.697869 -0.113922 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg140" size="0.00247071 0.000710394" pos="-0.00896656 0.288935 0.4" quat="0.707107 -0.694976 -0.130415 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg141" size="0.00247071 0.000710394" pos="-0.00868802 0.287542 0.4" quat="0.707107 -0.691693 -0.146834 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg142" size="0.00247071 0.000710394" pos="-0.00837658 0.286155 0.4" quat="0.707107 -0.688023 -0.163171 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg143" size="0.00247071 0.000710394" pos="-0.0080324 0.284777 0.4" quat="0.707107 -0.683966 -0.179416 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg144" size="0.00247071 0.000710394" pos="-0.00765568 0.283407 0.4" quat="0.707107 -0.679526 -0.195561 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg145" size="0.00247071 0.000710394" pos="-0.00724663 0.282047 0.4" quat="0.707107 -0.674705 -0.211596 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg146" size="0.00247071 0.000710394" pos="-0.00680548 0.280696 0.4" quat="0.707107 -0.669506 -0.227512 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg147" size="0.00247071 0.000710394" pos="-0.00633248 0.279357 0.4" quat="0.707107 -0.663931 -0.243301 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg148" size="0.00247071 0.000710394" pos="-0.00582789 0.278029 0.4" quat="0.707107 -0.657984 -0.258954 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg149" size="0.00247071 0.000710394" pos="-0.00529199 0.276713 0.4" quat="0.707107 -0.651668 -0.274461 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg150" size="0.00247071 0.000710394" pos="-0.0047251 0.27541 0.4" quat="0.707107 -0.644987 -0.289814 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg151" size="0.00247071 0.000710394" pos="-0.00412751 0.274121 0.4" quat="0.707107 -0.637944 -0.305005 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg152" size="0.00247071 0.000710394" pos="-0.00349958 0.272847 0.4" quat="0.707107 -0.630543 -0.320025 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg153" size="0.00247071 0.000710394" pos="-0.00284164 0.271588 0.4" quat="0.707107 -0.622788 -0.334865 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg154" size="0.00247071 0.000710394" pos="-0.00215408 0.270345 0.4" quat="0.707107 -0.614685 -0.349518 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg155" size="0.00247071 0.000710394" pos="-0.00143727 0.269118 0.4" quat="0.707107 -0.606237 -0.363974 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg156" size="0.00247071 0.000710394" pos="-0.000691619 0.267909 0.4" quat="0.707107 -0.597448 -0.378227 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg157" size="0.00247071 0.000710394" pos="8.24565e-05 0.266717 0.4" quat="0.707107 -0.588325 -0.392267 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg158" size="0.00247071 0.000710394" pos="0.000884522 0.265545 0.4" quat="0.707107 -0.578872 -0.406088 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg159" size="0.00247071 0.000710394" pos="0.00171413 0.264391 0.4" quat="0.707107 -0.569094 -0.41968 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg160" size="0.00247071 0.000710394" pos="0.00257081 0.263258 0.4" quat="0.707107 -0.558998 -0.433038 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg161" size="0.00247071 0.000710394" pos="0.00345409 0.262145 0.4" quat="0.707107 -0.548587 -0.446152 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg162" size="0.00247071 0.000710394" pos="0.00436347 0.261054 0.4" quat="0.707107 -0.537869 -0.459017 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg163" size="0.00247071 0.000710394" pos="0.00529843 0.259984 0.4" quat="0.707107 -0.52685 -0.471624 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg164" size="0.00247071 0.000710394" pos="0.00625847 0.258937 0.4" quat="0.707107 -0.515535 -0.483967 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg165" size="0.00247071 0.000710394" pos="0.00724302 0.257913 0.4" quat="0.707107 -0.503931 -0.496038 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg166" size="0.00247071 0.000710394" pos="0.00825156 0.256912 0.4" quat="0.707107 -0.492045 -0.507831 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg167" size="0.00247071 0.000710394" pos="0.0092835 0.255936 0.4" quat="0.707107 -0.479882 -0.519339 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg168" size="0.00247071 0.000710394" pos="0.0103383 0.254984 0.4" quat="0.707107 -0.467451 -0.530556 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg169" size="0.00247071 0.000710394" pos="0.0114153 0.254057 0.4" quat="0.707107 -0.454757 -0.541476 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg170" size="0.00247071 0.000710394" pos="0.0125139 0.253157 0.4" quat="0.707107 -0.441808 -0.552092 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg171" size="0.00247071 0.000710394" pos="0.0136336 0.252282 0.4" quat="0.707107 -0.428612 -0.562398 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg172" size="0.00247071 0.000710394" pos="0.0147737 0.251435 0.4" quat="0.707107 -0.415175 -0.572389 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg173" size="0.00247071 0.000710394" pos="0.0159335 0.250614 0.4" quat="0.707107 -0.401506 -0.582059 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg174" size="0.00247071 0.000710394" pos="0.0171124 0.249821 0.4" quat="0.707107 -0.387611 -0.591403 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg175" size="0.00247071 0.000710394" pos="0.0183098 0.249057 0.4" quat="0.707107 -0.373499 -0.600415 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg176" size="0.00247071 0.000710394" pos="0.0195249 0.248321 0.4" quat="0.707107 -0.359178 -0.609091 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg177" size="0.00247071 0.000710394" pos="0.0207571 0.247613 0.4" quat="0.707107 -0.344655 -0.617425 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg178" size="0.00247071 0.000710394" pos="0.0220057 0.246936 0.4" quat="0.707107 -0.329939 -0.625412 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg179" size="0.00247071 0.000710394" pos="0.02327 0.246288 0.4" quat="0.707107 -0.315038 -0.633049 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg180" size="0.00247071 0.000710394" pos="0.0245493 0.24567 0.4" quat="0.707107 -0.29996 -0.640331 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg181" size="0.00247071 0.000710394" pos="0.0258429 0.245083 0.4" quat="0.707107 -0.284714 -0.647254 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg182" size="0.00247071 0.000710394" pos="0.02715 0.244526 0.4" quat="0.707107 -0.269308 -0.653814 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg183" size="0.00247071 0.000710394" pos="0.02847 0.244 0.4" quat="0.707107 -0.253752 -0.660008 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg184" size="0.00247071 0.000710394" pos="0.029802 0.243506 0.4" quat="0.707107 -0.238053 -0.665831 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg185" size="0.00247071 0.000710394" pos="0.0311453 0.243044 0.4" quat="0.707107 -0.22222 -0.671281 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg186" size="0.00247071 0.000710394" pos="0.0324992 0.242613 0.4" quat="0.707107 -0.206264 -0.676354 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg187" size="0.00247071 0.000710394" pos="0.0338629 0.242215 0.4" quat="0.707107 -0.190191 -0.681049 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg188" size="0.00247071 0.000710394" pos="0.0352357 0.241849 0.4" quat="0.707107 -0.174012 -0.685361 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg189" size="0.00247071 0.000710394" pos="0.0366167 0.241516 0.4" quat="0.707107 -0.157735 -0.689289 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg190" size="0.00247071 0.000710394" pos="0.0380052 0.241215 0.4" quat="0.707107 -0.141369 -0.692831 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg191" size="0.00247071 0.000710394" pos="0.0394005 0.240948 0.4" quat="0.707107 -0.124925 -0.695984 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg192" size="0.00247071 0.000710394" pos="0.0408017 0.240714 0.4" quat="0.707107 -0.10841 -0.698747 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg193" size="0.00247071 0.000710394" pos="0.0422081 0.240512 0.4" quat="0.707107 -0.0918348 -0.701118 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg194" size="0.00247071 0.000710394" pos="0.0436188 0.240345 0.4" quat="0.707107 -0.0752079 -0.703096 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg195" size="0.00247071 0.000710394" pos="0.0450332 0.24021 0.4" quat="0.707107 -0.0585388 -0.70468 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg196" size="0.00247071 0.000710394" pos="0.0464503 0.240109 0.4" quat="0.707107 -0.0418369 -0.705868 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg197" size="0.00247071 0.000710394" pos="0.0478694 0.240042 0.4" quat="0.707107 -0.0251115 -0.706661 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path2_seg198" size="0.00247071 0.000710394" pos="0.0492897 0.240008 0.4" quat="0.707107 -0.00837207 -0.707057 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="node0" size="0.00642385" pos="0.1 0 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node0_axis" size="0.00148243 0.0148243" pos="0.1 -0.00129202 0.414768" quat="0.0436194 -0.999048 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node1" size="0.00642385" pos="0.0793353 0.0608761 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node1_axis" size="0.00148243 0.0148243" pos="0.0801219 0.0598511 0.414768" quat="0.0436194 -0.792598 -0.608182 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node2" size="0.00642385" pos="0.0258819 0.0965926 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node2_axis" size="0.00148243 0.0148243" pos="0.0271299 0.0962582 0.414768" quat="0.0436194 -0.258573 -0.965006 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node3" size="0.00642385" pos="-0.0382683 0.092388 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node3_axis" size="0.00148243 0.0148243" pos="-0.0370747 0.0928824 0.414768" quat="0.0436194 0.382319 -0.923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node4" size="0.00642385" pos="-0.0866025 0.05 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node4_axis" size="0.00148243 0.0148243" pos="-0.0859565 0.0511189 0.414768" quat="0.0436194 0.865201 -0.499524 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node5" size="0.00642385" pos="-0.0991445 -0.0130526 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node5_axis" size="0.00148243 0.0148243" pos="-0.0993131 -0.0117717 0.414768" quat="0.0436194 0.990501 0.130402 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node6" size="0.00642385" pos="-0.0707107 -0.0707107 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node6_axis" size="0.00148243 0.0148243" pos="-0.0716243 -0.0697971 0.414768" quat="0.0436194 0.706434 0.706434 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node7" size="0.00642385" pos="-0.0130526 -0.0991445 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node7_axis" size="0.00148243 0.0148243" pos="-0.0143336 -0.0989758 0.414768" quat="0.0436194 0.130402 0.990501 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node8" size="0.00642385" pos="0.05 -0.0866025 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node8_axis" size="0.00148243 0.0148243" pos="0.0488811 -0.0872486 0.414768" quat="0.0436194 -0.499524 0.865201 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <site name="path_start" size="0.00370607" pos="0.1 0.0 0.4" quat="0.030843564597231896 -0.7064337722128922 -0.7064337722128922 -0.030843564597231896" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="path_end" size="0.00370607" pos="0.05000000000000002 -0.08660254037844387 0.4" quat="0.011289528185853223 -0.9650064789340801 -0.2585727067211881 -0.042133092783085115" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node0_pose" size="0.00370607" pos="0.1 0.0 0.4" quat="0.030843564597231896 -0.7064337722128922 -0.7064337722128922 -0.030843564597231896" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node1_pose" size="0.00370607" pos="0.07933533402912352 0.060876142900872066 0.4" quat="0.039121039530325204 -0.4418677293890625 -0.8960191174134774 -0.019292361705969714" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node2_pose" size="0.00370607" pos="0.025881904510252074 0.09659258262890684 0.4" quat="0.04324621745963609 -0.13040196020729422 -0.9905012255519767 -0.0056934725397687356" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node3_pose" size="0.00370607" pos="-0.03826834323650899 0.09238795325112868 0.4" quat="0.042781253068128196 0.19490463925804496 -0.979851790140511 0.008509720327249639" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node4_pose" size="0.00370607" pos="-0.08660254037844388 0.049999999999999996 0.4" quat="0.03777549755589495 0.49952411079092907 -0.8652011394955538 0.021809693682668004" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node5_pose" size="0.00370607" pos="-0.09914448613738104 -0.013052619222005221 0.4" quat="0.028760260516563097 0.7511242225763188 -0.6587182639831639 0.03279479179910516" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node6_pose" size="0.00370607" pos="-0.07071067811865474 -0.07071067811865477 0.4" quat="0.016692416874629204 0.9230002039112791 -0.382319202533184 0.04029905920751535" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node7_pose" size="0.00370607" pos="-0.013052619222005164 -0.09914448613738104 0.4" quat="0.002852844428794741 0.9969091826511143 -0.06534087994326288 0.04352599490870172" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node8_pose" size="0.00370607" pos="0.05000000000000002 -0.08660254037844387 0.4" quat="0.011289528185853223 -0.9650064789340801 -0.2585727067211881 -0.042133092783085115" group="5" rgba="0.1 0.75 0.95 1" />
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
    <key name="start" qpos="-0.4581954338979779 3.1569061459339434 -1.400530047075856 -3.06490639266241 -1.4287152872044757 1.0430036900908144" ctrl="-0.4581954338979779 3.1569061459339434 -1.400530047075856 -3.06490639266241 -1.4287152872044757 1.0430036900908144" />
    <key name="robot/home" qpos="0 0.6 -2 0 -1.2 0" ctrl="0 0.6 -2 0 -1.2 0" />
  </keyframe>
</mujoco>
