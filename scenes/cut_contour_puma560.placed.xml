<mujoco model="cut_contour_puma560 placed">
  <compiler angle="radian" />
  <option integrator="implicitfast" />
  <size nkey="2" />
  <statistic extent="0.988342" center="-0.311114 0.0876226 0.2" />
  <visual>
    <global azimuth="135" elevation="-25" />
    <headlight ambient="0.3 0.3 0.3" diffuse="0.6 0.6 0.6" specular="0 0 0" />
    <rgba haze="0.15 0.25 0.35 1" />
  </visual>
  <default>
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
    <texture type="2d" colorspace="auto" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300" />
    <material name="groundplane" texture="groundplane" texrepeat="5 5" texuniform="true" reflectance="0.2" />
    <material name="robot/puma_cream" specular="0.3" shininess="0.4" rgba="0.86 0.83 0.74 1" />
    <material name="robot/puma_grey" specular="0.3" rgba="0.35 0.36 0.38 1" />
    <material name="robot/puma_dark" specular="0.2" rgba="0.12 0.12 0.13 1" />
    <material name="robot/puma_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1" />
    <material name="robot/torch_copper" specular="0.7" shininess="0.7" rgba="0.78 0.5 0.25 1" />
  </asset>
  <worldbody>
    <geom name="floor" size="0 0 0.05" type="plane" material="groundplane" />
    <light pos="0 0 2.4" type="directional" />
    <light pos="1 -1 2.4" dir="-0.276172 0.276172 -0.920575" diffuse="0.4 0.4 0.4" />
    <frame name="placement_base" pos="-0.7222273842585758 0.2752140483375384 0.0" quat="0.40904654326434514 0.0 0.0 0.9125135206907843">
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
      <geom name="path_seg0" size="0.00247086 0.00131554" pos="0.0999827 0.00131542 0.4" quat="0.707107 0.707046 0.00930225 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg1" size="0.00247086 0.00131554" pos="0.0999135 0.00394536 0.4" quat="0.707107 0.706556 0.0279003 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg2" size="0.00247086 0.00131554" pos="0.0997751 0.00657256 0.4" quat="0.707107 0.705578 0.0464791 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg3" size="0.00247086 0.00131554" pos="0.0995677 0.00919522 0.4" quat="0.707107 0.704111 0.0650256 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg4" size="0.00247086 0.00131554" pos="0.0992913 0.0118115 0.4" quat="0.707107 0.702156 0.0835272 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg5" size="0.00247086 0.00131554" pos="0.0989462 0.0144196 0.4" quat="0.707107 0.699716 0.101971 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg6" size="0.00247086 0.00131554" pos="0.0985326 0.0170177 0.4" quat="0.707107 0.696791 0.120344 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg7" size="0.00247086 0.00131554" pos="0.0980507 0.0196041 0.4" quat="0.707107 0.693383 0.138634 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg8" size="0.00247086 0.00131554" pos="0.0975011 0.0221769 0.4" quat="0.707107 0.689496 0.156828 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg9" size="0.00247086 0.00131554" pos="0.0968839 0.0247343 0.4" quat="0.707107 0.685132 0.174913 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg10" size="0.00247086 0.00131554" pos="0.0961996 0.0272746 0.4" quat="0.707107 0.680293 0.192877 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg11" size="0.00247086 0.00131554" pos="0.0954488 0.029796 0.4" quat="0.707107 0.674983 0.210708 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg12" size="0.00247086 0.00131554" pos="0.0946318 0.0322968 0.4" quat="0.707107 0.669206 0.228393 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg13" size="0.00247086 0.00131554" pos="0.0937494 0.0347753 0.4" quat="0.707107 0.662966 0.24592 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg14" size="0.00247086 0.00131554" pos="0.0928021 0.0372296 0.4" quat="0.707107 0.656267 0.263276 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg15" size="0.00247086 0.00131554" pos="0.0917905 0.0396582 0.4" quat="0.707107 0.649113 0.28045 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg16" size="0.00247086 0.00131554" pos="0.0907154 0.0420594 0.4" quat="0.707107 0.64151 0.29743 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg17" size="0.00247086 0.00131554" pos="0.0895775 0.0444314 0.4" quat="0.707107 0.633463 0.314205 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg18" size="0.00247086 0.00131554" pos="0.0883775 0.0467727 0.4" quat="0.707107 0.624978 0.330761 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg19" size="0.00247086 0.00131554" pos="0.0871164 0.0490815 0.4" quat="0.707107 0.616059 0.347089 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg20" size="0.00247086 0.00131554" pos="0.085795 0.0513565 0.4" quat="0.707107 0.606715 0.363176 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg21" size="0.00247086 0.00131554" pos="0.0844142 0.0535958 0.4" quat="0.707107 0.59695 0.379012 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg22" size="0.00247086 0.00131554" pos="0.082975 0.0557981 0.4" quat="0.707107 0.586772 0.394586 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg23" size="0.00247086 0.00131554" pos="0.0814783 0.0579617 0.4" quat="0.707107 0.576188 0.409887 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg24" size="0.00247086 0.00131554" pos="0.0799252 0.0600852 0.4" quat="0.707107 0.565205 0.424903 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg25" size="0.00247086 0.00131554" pos="0.0783168 0.0621671 0.4" quat="0.707107 0.553831 0.439626 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg26" size="0.00247086 0.00131554" pos="0.0766542 0.064206 0.4" quat="0.707107 0.542074 0.454044 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg27" size="0.00247086 0.00131554" pos="0.0749385 0.0662004 0.4" quat="0.707107 0.529941 0.468148 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg28" size="0.00247086 0.00131554" pos="0.0731709 0.068149 0.4" quat="0.707107 0.517441 0.481928 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg29" size="0.00247086 0.00131554" pos="0.0713527 0.0700505 0.4" quat="0.707107 0.504583 0.495374 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg30" size="0.00247086 0.00131554" pos="0.0694851 0.0719034 0.4" quat="0.707107 0.491376 0.508478 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg31" size="0.00247086 0.00131554" pos="0.0675693 0.0737065 0.4" quat="0.707107 0.477829 0.521229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg32" size="0.00247086 0.00131554" pos="0.0656068 0.0754587 0.4" quat="0.707107 0.463951 0.53362 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg33" size="0.00247086 0.00131554" pos="0.0635989 0.0771586 0.4" quat="0.707107 0.449751 0.545641 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg34" size="0.00247086 0.00131554" pos="0.061547 0.0788051 0.4" quat="0.707107 0.435241 0.557284 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg35" size="0.00247086 0.00131554" pos="0.0594525 0.080397 0.4" quat="0.707107 0.420429 0.568542 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg36" size="0.00247086 0.00131554" pos="0.0573168 0.0819333 0.4" quat="0.707107 0.405326 0.579406 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg37" size="0.00247086 0.00131554" pos="0.0551414 0.0834128 0.4" quat="0.707107 0.389942 0.589869 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg38" size="0.00247086 0.00131554" pos="0.0529278 0.0848346 0.4" quat="0.707107 0.374289 0.599923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg39" size="0.00247086 0.00131554" pos="0.0506776 0.0861977 0.4" quat="0.707107 0.358376 0.609563 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg40" size="0.00247086 0.00131554" pos="0.0483924 0.0875011 0.4" quat="0.707107 0.342215 0.61878 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg41" size="0.00247086 0.00131554" pos="0.0460736 0.088744 0.4" quat="0.707107 0.325818 0.627569 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg42" size="0.00247086 0.00131554" pos="0.0437229 0.0899254 0.4" quat="0.707107 0.309195 0.635923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg43" size="0.00247086 0.00131554" pos="0.041342 0.0910445 0.4" quat="0.707107 0.292357 0.643838 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg44" size="0.00247086 0.00131554" pos="0.0389325 0.0921007 0.4" quat="0.707107 0.275318 0.651306 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg45" size="0.00247086 0.00131554" pos="0.036496 0.093093 0.4" quat="0.707107 0.258088 0.658324 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg46" size="0.00247086 0.00131554" pos="0.0340342 0.094021 0.4" quat="0.707107 0.240679 0.664886 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg47" size="0.00247086 0.00131554" pos="0.0315489 0.0948838 0.4" quat="0.707107 0.223103 0.670988 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg48" size="0.00247086 0.00131554" pos="0.0290417 0.095681 0.4" quat="0.707107 0.205374 0.676625 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg49" size="0.00247086 0.00131554" pos="0.0265144 0.0964119 0.4" quat="0.707107 0.187501 0.681794 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg50" size="0.00247086 0.00131554" pos="0.0239688 0.0970761 0.4" quat="0.707107 0.1695 0.686491 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg51" size="0.00247086 0.00131554" pos="0.0214066 0.0976731 0.4" quat="0.707107 0.15138 0.690713 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg52" size="0.00247086 0.00131554" pos="0.0188295 0.0982024 0.4" quat="0.707107 0.133156 0.694456 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg53" size="0.00247086 0.00131554" pos="0.0162395 0.0986638 0.4" quat="0.707107 0.11484 0.697719 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg54" size="0.00247086 0.00131554" pos="0.0136382 0.0990569 0.4" quat="0.707107 0.0964446 0.700499 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg55" size="0.00247086 0.00131554" pos="0.0110274 0.0993814 0.4" quat="0.707107 0.0779822 0.702794 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg56" size="0.00247086 0.00131554" pos="0.00840901 0.0996371 0.4" quat="0.707107 0.0594658 0.704602 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg57" size="0.00247086 0.00131554" pos="0.0057848 0.0998239 0.4" quat="0.707107 0.0409082 0.705922 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg58" size="0.00247086 0.00131554" pos="0.00315658 0.0999415 0.4" quat="0.707107 0.0223223 0.706754 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg59" size="0.00247086 0.00131554" pos="0.000526182 0.09999 0.4" quat="0.707107 0.00372099 0.707097 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg60" size="0.00247086 0.00131554" pos="-0.00210458 0.0999692 0.4" quat="0.707107 -0.0148829 0.70695 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg61" size="0.00247086 0.00131554" pos="-0.00473389 0.0998792 0.4" quat="0.707107 -0.0334765 0.706314 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg62" size="0.00247086 0.00131554" pos="-0.00735992 0.0997201 0.4" quat="0.707107 -0.052047 0.705189 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg63" size="0.00247086 0.00131554" pos="-0.00998085 0.099492 0.4" quat="0.707107 -0.0705814 0.703575 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg64" size="0.00247086 0.00131554" pos="-0.0125949 0.099195 0.4" quat="0.707107 -0.089067 0.701475 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg65" size="0.00247086 0.00131554" pos="-0.0152002 0.0988293 0.4" quat="0.707107 -0.107491 0.698889 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg66" size="0.00247086 0.00131554" pos="-0.017795 0.0983952 0.4" quat="0.707107 -0.12584 0.695819 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg67" size="0.00247086 0.00131554" pos="-0.0203774 0.0978929 0.4" quat="0.707107 -0.144103 0.692268 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg68" size="0.00247086 0.00131554" pos="-0.0229458 0.097323 0.4" quat="0.707107 -0.162265 0.688237 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg69" size="0.00247086 0.00131554" pos="-0.0254983 0.0966856 0.4" quat="0.707107 -0.180316 0.68373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg70" size="0.00247086 0.00131554" pos="-0.0280331 0.0959813 0.4" quat="0.707107 -0.198241 0.678749 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg71" size="0.00247086 0.00131554" pos="-0.0305485 0.0952106 0.4" quat="0.707107 -0.216029 0.673299 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg72" size="0.00247086 0.00131554" pos="-0.0330428 0.094374 0.4" quat="0.707107 -0.233668 0.667382 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg73" size="0.00247086 0.00131554" pos="-0.0355142 0.093472 0.4" quat="0.707107 -0.251145 0.661004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg74" size="0.00247086 0.00131554" pos="-0.037961 0.0925053 0.4" quat="0.707107 -0.268448 0.654168 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg75" size="0.00247086 0.00131554" pos="-0.0403815 0.0914746 0.4" quat="0.707107 -0.285565 0.646879 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg76" size="0.00247086 0.00131554" pos="-0.0427741 0.0903806 0.4" quat="0.707107 -0.302485 0.639142 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg77" size="0.00247086 0.00131554" pos="-0.0451371 0.089224 0.4" quat="0.707107 -0.319195 0.630963 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg78" size="0.00247086 0.00131554" pos="-0.0474688 0.0880056 0.4" quat="0.707107 -0.335684 0.622347 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg79" size="0.00247086 0.00131554" pos="-0.0497677 0.0867263 0.4" quat="0.707107 -0.351941 0.613301 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg80" size="0.00247086 0.00131554" pos="-0.0520321 0.085387 0.4" quat="0.707107 -0.367954 0.603829 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg81" size="0.00247086 0.00131554" pos="-0.0542605 0.0839885 0.4" quat="0.707107 -0.383713 0.59394 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg82" size="0.00247086 0.00131554" pos="-0.0564513 0.0825319 0.4" quat="0.707107 -0.399205 0.583639 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg83" size="0.00247086 0.00131554" pos="-0.058603 0.0810182 0.4" quat="0.707107 -0.414422 0.572935 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg84" size="0.00247086 0.00131554" pos="-0.0607142 0.0794484 0.4" quat="0.707107 -0.429351 0.561834 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg85" size="0.00247086 0.00131554" pos="-0.0627834 0.0778236 0.4" quat="0.707107 -0.443984 0.550344 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg86" size="0.00247086 0.00131554" pos="-0.0648091 0.076145 0.4" quat="0.707107 -0.458309 0.538473 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg87" size="0.00247086 0.00131554" pos="-0.0667899 0.0744136 0.4" quat="0.707107 -0.472317 0.526229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg88" size="0.00247086 0.00131554" pos="-0.0687245 0.0726307 0.4" quat="0.707107 -0.485997 0.513621 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg89" size="0.00247086 0.00131554" pos="-0.0706115 0.0707975 0.4" quat="0.707107 -0.499342 0.500657 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg90" size="0.00247086 0.00131554" pos="-0.0724496 0.0689153 0.4" quat="0.707107 -0.51234 0.487347 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg91" size="0.00247086 0.00131554" pos="-0.0742376 0.0669854 0.4" quat="0.707107 -0.524984 0.4737 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg92" size="0.00247086 0.00131554" pos="-0.0759742 0.0650092 0.4" quat="0.707107 -0.537265 0.459724 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg93" size="0.00247086 0.00131554" pos="-0.0776582 0.0629879 0.4" quat="0.707107 -0.549174 0.44543 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg94" size="0.00247086 0.00131554" pos="-0.0792884 0.060923 0.4" quat="0.707107 -0.560702 0.430828 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg95" size="0.00247086 0.00131554" pos="-0.0808638 0.058816 0.4" quat="0.707107 -0.571843 0.415928 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg96" size="0.00247086 0.00131554" pos="-0.0823831 0.0566682 0.4" quat="0.707107 -0.582587 0.40074 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg97" size="0.00247086 0.00131554" pos="-0.0838455 0.0544813 0.4" quat="0.707107 -0.592928 0.385274 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg98" size="0.00247086 0.00131554" pos="-0.0852498 0.0522566 0.4" quat="0.707107 -0.602859 0.369542 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg99" size="0.00247086 0.00131554" pos="-0.086595 0.0499957 0.4" quat="0.707107 -0.612372 0.353553 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg100" size="0.00247086 0.00131554" pos="-0.0878804 0.0477002 0.4" quat="0.707107 -0.621462 0.33732 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg101" size="0.00247086 0.00131554" pos="-0.0891049 0.0453717 0.4" quat="0.707107 -0.630121 0.320854 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg102" size="0.00247086 0.00131554" pos="-0.0902677 0.0430118 0.4" quat="0.707107 -0.638344 0.304165 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg103" size="0.00247086 0.00131554" pos="-0.091368 0.0406221 0.4" quat="0.707107 -0.646125 0.287266 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg104" size="0.00247086 0.00131554" pos="-0.0924051 0.0382043 0.4" quat="0.707107 -0.653459 0.270168 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg105" size="0.00247086 0.00131554" pos="-0.0933782 0.03576 0.4" quat="0.707107 -0.660341 0.252883 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg106" size="0.00247086 0.00131554" pos="-0.0942867 0.033291 0.4" quat="0.707107 -0.666765 0.235423 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg107" size="0.00247086 0.00131554" pos="-0.0951299 0.0307989 0.4" quat="0.707107 -0.672728 0.2178 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg108" size="0.00247086 0.00131554" pos="-0.0959072 0.0282855 0.4" quat="0.707107 -0.678225 0.200026 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg109" size="0.00247086 0.00131554" pos="-0.0966182 0.0257526 0.4" quat="0.707107 -0.683253 0.182114 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg110" size="0.00247086 0.00131554" pos="-0.0972623 0.0232018 0.4" quat="0.707107 -0.687808 0.164076 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg111" size="0.00247086 0.00131554" pos="-0.097839 0.0206349 0.4" quat="0.707107 -0.691886 0.145924 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg112" size="0.00247086 0.00131554" pos="-0.098348 0.0180538 0.4" quat="0.707107 -0.695486 0.127671 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg113" size="0.00247086 0.00131554" pos="-0.0987889 0.0154602 0.4" quat="0.707107 -0.698604 0.109329 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg114" size="0.00247086 0.00131554" pos="-0.0991615 0.0128558 0.4" quat="0.707107 -0.701238 0.0909123 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg115" size="0.00247086 0.00131554" pos="-0.0994654 0.0102426 0.4" quat="0.707107 -0.703387 0.0724324 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg116" size="0.00247086 0.00131554" pos="-0.0997004 0.00762227 0.4" quat="0.707107 -0.705049 0.0539023 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg117" size="0.00247086 0.00131554" pos="-0.0998664 0.00499667 0.4" quat="0.707107 -0.706223 0.0353348 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg118" size="0.00247086 0.00131554" pos="-0.0999633 0.00236761 0.4" quat="0.707107 -0.706909 0.016743 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg119" size="0.00247086 0.00131554" pos="-0.099991 -0.000263092 0.4" quat="0.707107 -0.707104 -0.0018605 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg120" size="0.00247086 0.00131554" pos="-0.0999495 -0.00289361 0.4" quat="0.707107 -0.706811 -0.0204627 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg121" size="0.00247086 0.00131554" pos="-0.0998387 -0.00552213 0.4" quat="0.707107 -0.706028 -0.0390507 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg122" size="0.00247086 0.00131554" pos="-0.0996589 -0.00814682 0.4" quat="0.707107 -0.704756 -0.0576117 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg123" size="0.00247086 0.00131554" pos="-0.0994101 -0.0107659 0.4" quat="0.707107 -0.702996 -0.0761328 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg124" size="0.00247086 0.00131554" pos="-0.0990924 -0.0133775 0.4" quat="0.707107 -0.70075 -0.0946012 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg125" size="0.00247086 0.00131554" pos="-0.0987062 -0.0159798 0.4" quat="0.707107 -0.698019 -0.113004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg126" size="0.00247086 0.00131554" pos="-0.0982516 -0.0185711 0.4" quat="0.707107 -0.694804 -0.131329 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg127" size="0.00247086 0.00131554" pos="-0.0977291 -0.0211495 0.4" quat="0.707107 -0.691109 -0.149563 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg128" size="0.00247086 0.00131554" pos="-0.0971388 -0.0237133 0.4" quat="0.707107 -0.686935 -0.167693 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg129" size="0.00247086 0.00131554" pos="-0.0964813 -0.0262607 0.4" quat="0.707107 -0.682285 -0.185707 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg130" size="0.00247086 0.00131554" pos="-0.0957571 -0.0287898 0.4" quat="0.707107 -0.677163 -0.203593 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg131" size="0.00247086 0.00131554" pos="-0.0949665 -0.0312991 0.4" quat="0.707107 -0.671573 -0.221337 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg132" size="0.00247086 0.00131554" pos="-0.0941102 -0.0337867 0.4" quat="0.707107 -0.665517 -0.238929 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg133" size="0.00247086 0.00131554" pos="-0.0931887 -0.0362509 0.4" quat="0.707107 -0.659001 -0.256355 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg134" size="0.00247086 0.00131554" pos="-0.0922028 -0.03869 0.4" quat="0.707107 -0.652029 -0.273603 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg135" size="0.00247086 0.00131554" pos="-0.091153 -0.0411023 0.4" quat="0.707107 -0.644605 -0.290662 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg136" size="0.00247086 0.00131554" pos="-0.0900401 -0.0434862 0.4" quat="0.707107 -0.636735 -0.30752 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg137" size="0.00247086 0.00131554" pos="-0.0888649 -0.0458399 0.4" quat="0.707107 -0.628424 -0.324165 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg138" size="0.00247086 0.00131554" pos="-0.0876282 -0.048162 0.4" quat="0.707107 -0.619678 -0.340586 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg139" size="0.00247086 0.00131554" pos="-0.0863308 -0.0504507 0.4" quat="0.707107 -0.610503 -0.356771 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg140" size="0.00247086 0.00131554" pos="-0.0849736 -0.0527044 0.4" quat="0.707107 -0.600906 -0.372709 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg141" size="0.00247086 0.00131554" pos="-0.0835576 -0.0549217 0.4" quat="0.707107 -0.590893 -0.388389 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg142" size="0.00247086 0.00131554" pos="-0.0820838 -0.057101 0.4" quat="0.707107 -0.58047 -0.4038 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg143" size="0.00247086 0.00131554" pos="-0.0805531 -0.0592407 0.4" quat="0.707107 -0.569646 -0.418931 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg144" size="0.00247086 0.00131554" pos="-0.0789667 -0.0613394 0.4" quat="0.707107 -0.558427 -0.433773 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg145" size="0.00247086 0.00131554" pos="-0.0773256 -0.0633957 0.4" quat="0.707107 -0.546822 -0.448314 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg146" size="0.00247086 0.00131554" pos="-0.075631 -0.0654081 0.4" quat="0.707107 -0.534838 -0.462545 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg147" size="0.00247086 0.00131554" pos="-0.0738841 -0.0673752 0.4" quat="0.707107 -0.522484 -0.476456 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg148" size="0.00247086 0.00131554" pos="-0.072086 -0.0692956 0.4" quat="0.707107 -0.509769 -0.490036 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg149" size="0.00247086 0.00131554" pos="-0.0702379 -0.0711681 0.4" quat="0.707107 -0.4967 -0.503278 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg150" size="0.00247086 0.00131554" pos="-0.0683413 -0.0729913 0.4" quat="0.707107 -0.483288 -0.516171 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg151" size="0.00247086 0.00131554" pos="-0.0663974 -0.074764 0.4" quat="0.707107 -0.469541 -0.528707 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg152" size="0.00247086 0.00131554" pos="-0.0644075 -0.076485 0.4" quat="0.707107 -0.455469 -0.540877 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg153" size="0.00247086 0.00131554" pos="-0.062373 -0.0781529 0.4" quat="0.707107 -0.441082 -0.552673 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg154" size="0.00247086 0.00131554" pos="-0.0602953 -0.0797668 0.4" quat="0.707107 -0.426389 -0.564085 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg155" size="0.00247086 0.00131554" pos="-0.0581759 -0.0813255 0.4" quat="0.707107 -0.411401 -0.575108 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg156" size="0.00247086 0.00131554" pos="-0.0560162 -0.0828279 0.4" quat="0.707107 -0.396129 -0.585732 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg157" size="0.00247086 0.00131554" pos="-0.0538177 -0.0842729 0.4" quat="0.707107 -0.380582 -0.595951 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg158" size="0.00247086 0.00131554" pos="-0.051582 -0.0856596 0.4" quat="0.707107 -0.364771 -0.605757 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg159" size="0.00247086 0.00131554" pos="-0.0493106 -0.086987 0.4" quat="0.707107 -0.348709 -0.615144 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg160" size="0.00247086 0.00131554" pos="-0.047005 -0.0882542 0.4" quat="0.707107 -0.332405 -0.624105 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg161" size="0.00247086 0.00131554" pos="-0.0446669 -0.0894602 0.4" quat="0.707107 -0.31587 -0.632634 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg162" size="0.00247086 0.00131554" pos="-0.0422979 -0.0906044 0.4" quat="0.707107 -0.299117 -0.640725 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg163" size="0.00247086 0.00131554" pos="-0.0398996 -0.0916858 0.4" quat="0.707107 -0.282157 -0.648373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg164" size="0.00247086 0.00131554" pos="-0.0374737 -0.0927038 0.4" quat="0.707107 -0.265002 -0.655572 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg165" size="0.00247086 0.00131554" pos="-0.0350218 -0.0936576 0.4" quat="0.707107 -0.247663 -0.662316 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg166" size="0.00247086 0.00131554" pos="-0.0325457 -0.0945465 0.4" quat="0.707107 -0.230153 -0.668603 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg167" size="0.00247086 0.00131554" pos="-0.0300471 -0.09537 0.4" quat="0.707107 -0.212483 -0.674426 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg168" size="0.00247086 0.00131554" pos="-0.0275276 -0.0961275 0.4" quat="0.707107 -0.194667 -0.679783 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg169" size="0.00247086 0.00131554" pos="-0.0249891 -0.0968185 0.4" quat="0.707107 -0.176715 -0.684669 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg170" size="0.00247086 0.00131554" pos="-0.0224333 -0.0974424 0.4" quat="0.707107 -0.158641 -0.689081 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg171" size="0.00247086 0.00131554" pos="-0.019862 -0.0979988 0.4" quat="0.707107 -0.140458 -0.693016 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg172" size="0.00247086 0.00131554" pos="-0.0172769 -0.0984874 0.4" quat="0.707107 -0.122177 -0.696472 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg173" size="0.00247086 0.00131554" pos="-0.0146799 -0.0989079 0.4" quat="0.707107 -0.103812 -0.699445 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg174" size="0.00247086 0.00131554" pos="-0.0120727 -0.0992599 0.4" quat="0.707107 -0.0853744 -0.701934 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg175" size="0.00247086 0.00131554" pos="-0.00945716 -0.0995431 0.4" quat="0.707107 -0.066878 -0.703937 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg176" size="0.00247086 0.00131554" pos="-0.00683506 -0.0997575 0.4" quat="0.707107 -0.0483354 -0.705453 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg177" size="0.00247086 0.00131554" pos="-0.00420823 -0.0999028 0.4" quat="0.707107 -0.0297593 -0.70648 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg178" size="0.00247086 0.00131554" pos="-0.00157849 -0.0999789 0.4" quat="0.707107 -0.0111626 -0.707019 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg179" size="0.00247086 0.00131554" pos="0.00105235 -0.0999858 0.4" quat="0.707107 0.00744188 -0.707068 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg180" size="0.00247086 0.00131554" pos="0.00368246 -0.0999235 0.4" quat="0.707107 0.0260412 -0.706627 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg181" size="0.00247086 0.00131554" pos="0.00631002 -0.099792 0.4" quat="0.707107 0.0446224 -0.705697 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg182" size="0.00247086 0.00131554" pos="0.00893321 -0.0995915 0.4" quat="0.707107 0.0631728 -0.704279 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg183" size="0.00247086 0.00131554" pos="0.0115502 -0.099322 0.4" quat="0.707107 0.0816794 -0.702373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg184" size="0.00247086 0.00131554" pos="0.0141592 -0.0989838 0.4" quat="0.707107 0.10013 -0.699981 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg185" size="0.00247086 0.00131554" pos="0.0167584 -0.098577 0.4" quat="0.707107 0.11851 -0.697105 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg186" size="0.00247086 0.00131554" pos="0.019346 -0.098102 0.4" quat="0.707107 0.136809 -0.693746 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg187" size="0.00247086 0.00131554" pos="0.0219203 -0.0975591 0.4" quat="0.707107 0.155013 -0.689906 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg188" size="0.00247086 0.00131554" pos="0.0244793 -0.0969486 0.4" quat="0.707107 0.17311 -0.68559 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg189" size="0.00247086 0.00131554" pos="0.0270214 -0.096271 0.4" quat="0.707107 0.191087 -0.680798 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg190" size="0.00247086 0.00131554" pos="0.0295448 -0.0955268 0.4" quat="0.707107 0.208931 -0.675535 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg191" size="0.00247086 0.00131554" pos="0.0320477 -0.0947165 0.4" quat="0.707107 0.226631 -0.669805 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg192" size="0.00247086 0.00131554" pos="0.0345285 -0.0938406 0.4" quat="0.707107 0.244174 -0.66361 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg193" size="0.00247086 0.00131554" pos="0.0369853 -0.0928997 0.4" quat="0.707107 0.261548 -0.656957 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg194" size="0.00247086 0.00131554" pos="0.0394166 -0.0918945 0.4" quat="0.707107 0.278741 -0.649849 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg195" size="0.00247086 0.00131554" pos="0.0418205 -0.0908257 0.4" quat="0.707107 0.295741 -0.64229 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg196" size="0.00247086 0.00131554" pos="0.0441955 -0.0896941 0.4" quat="0.707107 0.312537 -0.634288 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg197" size="0.00247086 0.00131554" pos="0.04654 -0.0885003 0.4" quat="0.707107 0.329116 -0.625846 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg198" size="0.00247086 0.00131554" pos="0.0488522 -0.0872453 0.4" quat="0.707107 0.345467 -0.616971 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="node0" size="0.00642422" pos="0.1 0 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node0_axis" size="0.00148251 0.0148251" pos="0.1 -0.0012921 0.414769" quat="0.0436194 -0.999048 0 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node1" size="0.00642422" pos="0.0258819 0.0965926 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node1_axis" size="0.00148251 0.0148251" pos="0.02713 0.0962582 0.414769" quat="0.0436194 -0.258573 -0.965006 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node2" size="0.00642422" pos="-0.0382683 0.092388 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node2_axis" size="0.00148251 0.0148251" pos="-0.0370746 0.0928824 0.414769" quat="0.0436194 0.382319 -0.923 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node3" size="0.00642422" pos="-0.0866025 0.05 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node3_axis" size="0.00148251 0.0148251" pos="-0.0859565 0.051119 0.414769" quat="0.0436194 0.865201 -0.499524 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node4" size="0.00642422" pos="-0.0991445 -0.0130526 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node4_axis" size="0.00148251 0.0148251" pos="-0.0993131 -0.0117716 0.414769" quat="0.0436194 0.990501 0.130402 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node5" size="0.00642422" pos="-0.0707107 -0.0707107 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node5_axis" size="0.00148251 0.0148251" pos="-0.0716243 -0.069797 0.414769" quat="0.0436194 0.706434 0.706434 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node6" size="0.00642422" pos="-0.0130526 -0.0991445 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node6_axis" size="0.00148251 0.0148251" pos="-0.0143337 -0.0989758 0.414769" quat="0.0436194 0.130402 0.990501 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node7" size="0.00642422" pos="0.05 -0.0866025 0.4" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node7_axis" size="0.00148251 0.0148251" pos="0.048881 -0.0872486 0.414769" quat="0.0436194 -0.499524 0.865201 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <site name="path_start" size="0.00370628" pos="0.1 0.0 0.4" quat="0.030843564597231896 -0.7064337722128922 -0.7064337722128922 -0.030843564597231896" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="path_end" size="0.00370628" pos="0.05000000000000002 -0.08660254037844387 0.4" quat="0.011289528185853223 -0.9650064789340801 -0.2585727067211881 -0.042133092783085115" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node0_pose" size="0.00370628" pos="0.1 0.0 0.4" quat="0.030843564597231896 -0.7064337722128922 -0.7064337722128922 -0.030843564597231896" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node1_pose" size="0.00370628" pos="0.025881904510252074 0.09659258262890684 0.4" quat="0.04324621745963609 -0.13040196020729422 -0.9905012255519767 -0.0056934725397687356" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node2_pose" size="0.00370628" pos="-0.03826834323650899 0.09238795325112868 0.4" quat="0.042781253068128196 0.19490463925804496 -0.979851790140511 0.008509720327249639" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node3_pose" size="0.00370628" pos="-0.08660254037844388 0.049999999999999996 0.4" quat="0.03777549755589495 0.49952411079092907 -0.8652011394955538 0.021809693682668004" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node4_pose" size="0.00370628" pos="-0.09914448613738104 -0.013052619222005221 0.4" quat="0.028760260516563097 0.7511242225763188 -0.6587182639831639 0.03279479179910516" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node5_pose" size="0.00370628" pos="-0.07071067811865474 -0.07071067811865477 0.4" quat="0.016692416874629204 0.9230002039112791 -0.382319202533184 0.04029905920751535" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node6_pose" size="0.00370628" pos="-0.013052619222005164 -0.09914448613738104 0.4" quat="0.002852844428794741 0.9969091826511143 -0.06534087994326288 0.04352599490870172" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node7_pose" size="0.00370628" pos="0.05000000000000002 -0.08660254037844387 0.4" quat="0.011289528185853223 -0.9650064789340801 -0.2585727067211881 -0.042133092783085115" group="5" rgba="0.1 0.75 0.95 1" />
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
    <key name="start" qpos="0.3275441493818638 3.158091022449871 -1.4029097025410673 -3.064919316532418 -1.4299063637807574 1.0430986580988777" ctrl="0.3275441493818638 3.158091022449871 -1.4029097025410673 -3.064919316532418 -1.4299063637807574 1.0430986580988777" />
    <key name="robot/home" qpos="0 0.6 -2 0 -1.2 0" ctrl="0 0.6 -2 0 -1.2 0" />
  </keyframe>
</mujoco>
