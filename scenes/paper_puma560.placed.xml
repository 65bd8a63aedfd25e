<mujoco model="paper_puma560 placed">
  <compiler angle="radian" />
  <option integrator="implicitfast" />
  <size nkey="2" />
  <statistic extent="8" center="-0.5 0 2.4" />
  <visual>
    <global azimuth="135" elevation="-20" />
    <headlight ambient="0.3 0.3 0.3" diffuse="0.55 0.55 0.55" specular="0 0 0" />
    <map zfar="60" />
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
        <site size="0.035 0.005 0.005" group="4" rgba="1 0.2 0.2 1" />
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
    <material name="groundplane" texture="groundplane" texrepeat="2 2" texuniform="true" reflectance="0.1" />
    <material name="column" specular="0.4" shininess="0.4" rgba="0.45 0.47 0.5 1" />
    <material name="table" specular="0.3" shininess="0.3" rgba="0.16 0.32 0.58 1" />
    <material name="robot/puma_cream" specular="0.3" shininess="0.4" rgba="0.86 0.83 0.74 1" />
    <material name="robot/puma_grey" specular="0.3" rgba="0.35 0.36 0.38 1" />
    <material name="robot/puma_dark" specular="0.2" rgba="0.12 0.12 0.13 1" />
    <material name="robot/puma_metal" specular="0.8" shininess="0.8" rgba="0.7 0.7 0.72 1" />
    <material name="robot/torch_copper" specular="0.7" shininess="0.7" rgba="0.78 0.5 0.25 1" />
  </asset>
  <worldbody>
    <geom name="ground" class="visual" size="12 12 0.1" pos="0 0 -2" type="plane" material="groundplane" />
    <geom name="column" class="visual" size="0.25 1.4" pos="0 0 -0.6" quat="0 1 0 0" type="cylinder" material="column" />
    <geom name="turntable" class="visual" size="1.1 0.05" pos="0 0 0.85" quat="0 1 0 0" type="cylinder" material="table" />
    <geom name="fixture_collision" class="collision" size="1.1 0.05" pos="0 0 0.85" quat="0 1 0 0" type="cylinder" />
    <camera name="front" quat="0.723797 0.563259 -0.24478 -0.314547" pos="-8 -7 5" />
    <camera name="overview" quat="0.851854 0.511775 0.0574206 0.0955771" pos="2 -11 8" />
    <light name="top" pos="0 0 12" diffuse="0.6 0.6 0.6" type="directional" />
    <light name="fill" castshadow="false" pos="-6 -6 8" dir="0.57735 0.57735 -0.57735" diffuse="0.35 0.35 0.35" />
    <frame name="placement_base" pos="-0.8256718349993011 0.20830516405869304 5.4412959021908485" quat="0.42701191760305923 0.7929707933487313 0.42088066907765587 0.10824788920614807">
      <body name="robot/base" childclass="robot/puma560">
        <geom name="robot/base_plate" class="robot/visual" size="0.7 0.0525" pos="0 0 0.0525" type="cylinder" material="robot/puma_grey" />
        <geom name="robot/pedestal" class="robot/visual" size="0.325 0.2125" pos="0 0 0.3175" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
        <geom name="robot/pedestal_collision" class="robot/collision" size="0.325 0.265" pos="0 0 0.265" quat="0 1 0 0" type="cylinder" />
        <body name="robot/link1">
          <inertial pos="0 0 1.3" quat="0.707107 0.707107 0 0" mass="557.375" diaginertia="141.809 183.827 141.809" />
          <joint name="robot/joint1" range="-2.79253 2.79253" actuatorfrcrange="-14646.1 14646.1" armature="411.773" damping="1050.44" />
          <geom name="robot/trunk" class="robot/visual" size="0.315 0.2975" pos="0 0 0.8275" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
          <geom name="robot/trunk_ring" class="robot/visual" size="0.33075 0.035" pos="0 0 0.565" quat="0 1 0 0" type="cylinder" material="robot/puma_dark" />
          <geom name="robot/shoulder" class="robot/visual" size="0.35 0.5125" pos="0 -0.1625 1.3" quat="0.707107 -0.707107 0 0" type="cylinder" material="robot/puma_cream" />
          <geom name="robot/trunk_collision" class="robot/collision" size="0.315 0.385" pos="0 0 0.915" quat="0 1 0 0" type="cylinder" />
          <geom name="robot/shoulder_collision" class="robot/collision" size="0.35 0.5125" pos="0 -0.1625 1.3" quat="0.707107 -0.707107 0 0" type="cylinder" />
          <body name="robot/link2" pos="0.0 0.0 1.3" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
            <inertial pos="0.2267 0.021 0.79625" mass="746.025" diaginertia="68.2784 275.215 283.093" />
            <joint name="robot/joint2" range="-0.785398 3.92699" actuatorfrcrange="-27971.7 27971.7" armature="1220.7" damping="1050.44" />
            <geom name="robot/shoulder_cap" class="robot/visual" size="0.2975 0.175" pos="0 0 0.85" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
            <geom name="robot/upper_arm" class="robot/visual" size="0.75 0.2275 0.14" pos="0.75 0 0.85" type="box" material="robot/puma_cream" />
            <geom name="robot/elbow_cap" class="robot/visual" size="0.2275 0.14" pos="1.5 0 0.85" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
            <geom name="robot/upper_arm_collision" class="robot/collision" size="0.75 0.2275 0.14" pos="0.75 0 0.85" type="box" />
            <geom name="robot/shoulder_cap_collision" class="robot/collision" size="0.2975 0.14" pos="0 0 0.85" quat="0 1 0 0" type="cylinder" />
            <body name="robot/link3" pos="1.5 0.0 0.0">
              <inertial pos="-0.07105 0.245 0.54935" quat="0.707107 -0.707107 0 0" mass="205.8" diaginertia="34.6644 45.1688 10.5044" />
              <joint name="robot/joint3" range="-3.92699 0.785398" actuatorfrcrange="-13415.6 13415.6" armature="303.026" damping="525.219" />
              <geom name="robot/elbow" class="robot/visual" size="0.21 0.18375" pos="0 0 0.52625" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
              <geom name="robot/elbow_collision" class="robot/collision" size="0.21 0.18375" pos="0 0 0.52625" quat="0 1 0 0" type="cylinder" />
              <body name="robot/link4" pos="0.0 0.0 0.5" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
                <inertial pos="0 0 1.5665" quat="0.707107 0.707107 0 0" mass="35.1575" diaginertia="0.945394 0.682784 0.945394" />
                <joint name="robot/joint4" range="-4.64258 4.64258" actuatorfrcrange="-3631.51 3631.51" armature="100.216" damping="105.044" />
                <geom name="robot/forearm" class="robot/visual" size="0.1575 0.5925" pos="0 0 0.5925" quat="0 1 0 0" type="capsule" material="robot/puma_cream" />
                <geom name="robot/forearm_collar" class="robot/visual" size="0.168 0.035" pos="0 0 1.08" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
                <geom name="robot/forearm_collision" class="robot/collision" size="0.1575 0.54" pos="0 0 0.54" quat="0 1 0 0" type="capsule" />
                <body name="robot/link5" pos="0.0 0.0 1.5" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
                  <inertial pos="0 0 0" quat="0.707107 -0.707107 0 0" mass="14.5775" diaginertia="0.157566 0.210088 0.157566" />
                  <joint name="robot/joint5" range="-1.74533 1.74533" actuatorfrcrange="-3016.26 3016.26" armature="89.6507" damping="105.044" />
                  <geom name="robot/wrist" class="robot/visual" size="0.14 0.1575" quat="0 1 0 0" type="cylinder" material="robot/puma_grey" />
                  <geom name="robot/wrist_collision" class="robot/collision" size="0.1575" />
                  <body name="robot/link6" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
                    <inertial pos="0 0 0.112" mass="3.85875" diaginertia="0.0787828 0.0787828 0.0210087" />
                    <joint name="robot/joint6" range="-4.64258 4.64258" actuatorfrcrange="-3196.33 3196.33" armature="101.937" damping="105.044" />
                    <geom name="robot/wrist_roll" class="robot/visual" size="0.098 0.051" pos="0 0 0.121" quat="0 1 0 0" type="cylinder" material="robot/puma_cream" />
                    <geom name="robot/flange" class="robot/visual" size="0.112 0.014" pos="0 0 0.186" quat="0 1 0 0" type="cylinder" material="robot/puma_metal" />
                    <geom name="robot/torch" class="robot/visual" size="0.056 0.5475" pos="0 0 0.7475" quat="0 1 0 0" type="cylinder" material="robot/puma_dark" />
                    <geom name="robot/torch_nozzle" class="robot/visual" size="0.0336 0.0525" pos="0 0 1.3475" quat="0 1 0 0" type="cylinder" material="robot/torch_copper" />
                    <geom name="robot/torch_collision" class="robot/collision" size="0.056 0.509" pos="0 0 0.765" quat="0 1 0 0" type="capsule" />
                    <site name="robot/flange" pos="0.0 0.0 0.2" />
                    <site name="robot/tcp" pos="0.0 0.0 1.4" />
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </frame>
    <body name="path">
      <geom name="path_seg0" size="0.0140975 0.0125494" pos="1.4999 0.012479 1.00132" quat="0.668763 0.74345 0.00618542 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg1" size="0.0140975 0.0125494" pos="1.49948 0.0374334 1.00397" quat="0.668763 0.743244 0.0185545 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg2" size="0.0140975 0.0125494" pos="1.49865 0.0623776 1.00662" quat="0.668763 0.742833 0.0309185 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg3" size="0.0140975 0.0125494" pos="1.49741 0.0873044 1.00927" quat="0.668763 0.742215 0.043274 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg4" size="0.0140975 0.0125494" pos="1.49575 0.112207 1.01192" quat="0.668763 0.741392 0.0556174 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg5" size="0.0140975 0.0125494" pos="1.49367 0.137079 1.01457" quat="0.668763 0.740364 0.0679455 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg6" size="0.0140975 0.0125494" pos="1.49118 0.161912 1.01721" quat="0.668763 0.739131 0.0802547 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg7" size="0.0140975 0.0125494" pos="1.48828 0.186701 1.01986" quat="0.668763 0.737694 0.0925417 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg8" size="0.0140975 0.0125494" pos="1.48497 0.211438 1.02251" quat="0.668763 0.736052 0.104803 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg9" size="0.0140975 0.0125494" pos="1.48125 0.236117 1.02516" quat="0.668763 0.734206 0.117036 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg10" size="0.0140975 0.0125494" pos="1.47711 0.26073 1.02781" quat="0.668763 0.732157 0.129235 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg11" size="0.0140975 0.0125494" pos="1.47257 0.285271 1.03045" quat="0.668763 0.729906 0.1414 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg12" size="0.0140975 0.0125494" pos="1.46762 0.309733 1.0331" quat="0.668763 0.727452 0.153525 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg13" size="0.0140975 0.0125494" pos="1.46226 0.33411 1.03575" quat="0.668763 0.724797 0.165607 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg14" size="0.0140975 0.0125494" pos="1.4565 0.358393 1.0384" quat="0.668763 0.721941 0.177644 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg15" size="0.0140975 0.0125494" pos="1.45034 0.382578 1.04105" quat="0.668763 0.718885 0.189631 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg16" size="0.0140975 0.0125494" pos="1.44377 0.406657 1.0437" quat="0.668763 0.715631 0.201566 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg17" size="0.0140975 0.0125494" pos="1.4368 0.430623 1.04634" quat="0.668763 0.712178 0.213446 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg18" size="0.0140975 0.0125494" pos="1.42944 0.454469 1.04899" quat="0.668763 0.708528 0.225266 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg19" size="0.0140975 0.0125494" pos="1.42168 0.47819 1.05164" quat="0.668763 0.704681 0.237024 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg20" size="0.0140975 0.0125494" pos="1.41353 0.501779 1.05429" quat="0.668763 0.70064 0.248716 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg21" size="0.0140975 0.0125494" pos="1.40498 0.525229 1.05694" quat="0.668763 0.696405 0.260339 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg22" size="0.0140975 0.0125494" pos="1.39605 0.548533 1.05959" quat="0.668763 0.691977 0.27189 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg23" size="0.0140975 0.0125494" pos="1.38673 0.571686 1.06223" quat="0.668763 0.687357 0.283366 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg24" size="0.0140975 0.0125494" pos="1.37703 0.59468 1.06488" quat="0.668763 0.682547 0.294763 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg25" size="0.0140975 0.0125494" pos="1.36694 0.617509 1.06753" quat="0.668763 0.677548 0.306079 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg26" size="0.0140975 0.0125494" pos="1.35648 0.640168 1.07018" quat="0.668763 0.672362 0.31731 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg27" size="0.0140975 0.0125494" pos="1.34564 0.662649 1.07283" quat="0.668763 0.666989 0.328454 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg28" size="0.0140975 0.0125494" pos="1.33443 0.684947 1.07547" quat="0.668763 0.661432 0.339506 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg29" size="0.0140975 0.0125494" pos="1.32284 0.707055 1.07812" quat="0.668763 0.655691 0.350464 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg30" size="0.0140975 0.0125494" pos="1.3109 0.728967 1.08077" quat="0.668763 0.649769 0.361326 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg31" size="0.0140975 0.0125494" pos="1.29859 0.750678 1.08342" quat="0.668763 0.643667 0.372087 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg32" size="0.0140975 0.0125494" pos="1.28592 0.772181 1.08607" quat="0.668763 0.637387 0.382745 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg33" size="0.0140975 0.0125494" pos="1.27289 0.79347 1.08872" quat="0.668763 0.630931 0.393297 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg34" size="0.0140975 0.0125494" pos="1.25951 0.814539 1.09136" quat="0.668763 0.624299 0.403741 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg35" size="0.0140975 0.0125494" pos="1.24578 0.835383 1.09401" quat="0.668763 0.617495 0.414072 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg36" size="0.0140975 0.0125494" pos="1.23171 0.855995 1.09666" quat="0.668763 0.61052 0.424289 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg37" size="0.0140975 0.0125494" pos="1.2173 0.876371 1.09931" quat="0.668763 0.603376 0.434389 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg38" size="0.0140975 0.0125494" pos="1.20255 0.896504 1.10196" quat="0.668763 0.596065 0.444368 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg39" size="0.0140975 0.0125494" pos="1.18747 0.916388 1.10461" quat="0.668763 0.588589 0.454224 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg40" size="0.0140975 0.0125494" pos="1.17205 0.936019 1.10725" quat="0.668763 0.58095 0.463954 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg41" size="0.0140975 0.0125494" pos="1.15632 0.955391 1.1099" quat="0.668763 0.57315 0.473556 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg42" size="0.0140975 0.0125494" pos="1.14026 0.974498 1.11255" quat="0.668763 0.565191 0.483027 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg43" size="0.0140975 0.0125494" pos="1.12389 0.993336 1.1152" quat="0.668763 0.557076 0.492364 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg44" size="0.0140975 0.0125494" pos="1.10721 1.0119 1.11785" quat="0.668763 0.548806 0.501565 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg45" size="0.0140975 0.0125494" pos="1.09022 1.03018 1.12049" quat="0.668763 0.540385 0.510627 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg46" size="0.0140975 0.0125494" pos="1.07292 1.04818 1.12314" quat="0.668763 0.531814 0.519548 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg47" size="0.0140975 0.0125494" pos="1.05534 1.06588 1.12579" quat="0.668763 0.523096 0.528325 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg48" size="0.0140975 0.0125494" pos="1.03746 1.0833 1.12844" quat="0.668763 0.514233 0.536955 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg49" size="0.0140975 0.0125494" pos="1.01929 1.10041 1.13109" quat="0.668763 0.505228 0.545437 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg50" size="0.0140975 0.0125494" pos="1.00084 1.11722 1.13374" quat="0.668763 0.496082 0.553768 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg51" size="0.0140975 0.0125494" pos="0.982109 1.13371 1.13638" quat="0.668763 0.4868 0.561945 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg52" size="0.0140975 0.0125494" pos="0.96311 1.1499 1.13903" quat="0.668763 0.477382 0.569967 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg53" size="0.0140975 0.0125494" pos="0.943844 1.16576 1.14168" quat="0.668763 0.467833 0.577831 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg54" size="0.0140975 0.0125494" pos="0.924316 1.18131 1.14433" quat="0.668763 0.458154 0.585535 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg55" size="0.0140975 0.0125494" pos="0.904533 1.19652 1.14698" quat="0.668763 0.448348 0.593077 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg56" size="0.0140975 0.0125494" pos="0.884499 1.21141 1.14963" quat="0.668763 0.438418 0.600455 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg57" size="0.0140975 0.0125494" pos="0.864221 1.22596 1.15227" quat="0.668763 0.428366 0.607666 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg58" size="0.0140975 0.0125494" pos="0.843703 1.24017 1.15492" quat="0.668763 0.418196 0.61471 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg59" size="0.0140975 0.0125494" pos="0.822951 1.25403 1.15757" quat="0.668763 0.40791 0.621583 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg60" size="0.0140975 0.0125494" pos="0.801972 1.26755 1.16022" quat="0.668763 0.397512 0.628284 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg61" size="0.0140975 0.0125494" pos="0.780771 1.28072 1.16287" quat="0.668763 0.387003 0.634811 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg62" size="0.0140975 0.0125494" pos="0.759353 1.29353 1.16552" quat="0.668763 0.376387 0.641162 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg63" size="0.0140975 0.0125494" pos="0.737726 1.30599 1.16816" quat="0.668763 0.365667 0.647336 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg64" size="0.0140975 0.0125494" pos="0.715894 1.31808 1.17081" quat="0.668763 0.354845 0.653331 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg65" size="0.0140975 0.0125494" pos="0.693864 1.32981 1.17346" quat="0.668763 0.343926 0.659144 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg66" size="0.0140975 0.0125494" pos="0.671641 1.34117 1.17611" quat="0.668763 0.332911 0.664776 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg67" size="0.0140975 0.0125494" pos="0.649233 1.35216 1.17876" quat="0.668763 0.321804 0.670223 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg68" size="0.0140975 0.0125494" pos="0.626645 1.36278 1.1814" quat="0.668763 0.310608 0.675484 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg69" size="0.0140975 0.0125494" pos="0.603884 1.37301 1.18405" quat="0.668763 0.299326 0.680559 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg70" size="0.0140975 0.0125494" pos="0.580955 1.38287 1.1867" quat="0.668763 0.287961 0.685445 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg71" size="0.0140975 0.0125494" pos="0.557865 1.39235 1.18935" quat="0.668763 0.276516 0.690141 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg72" size="0.0140975 0.0125494" pos="0.534621 1.40144 1.192" quat="0.668763 0.264995 0.694647 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg73" size="0.0140975 0.0125494" pos="0.511229 1.41014 1.19465" quat="0.668763 0.2534 0.69896 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg74" size="0.0140975 0.0125494" pos="0.487696 1.41845 1.19729" quat="0.668763 0.241735 0.703079 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg75" size="0.0140975 0.0125494" pos="0.464027 1.42637 1.19994" quat="0.668763 0.230003 0.707004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg76" size="0.0140975 0.0125494" pos="0.44023 1.43389 1.20259" quat="0.668763 0.218208 0.710733 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg77" size="0.0140975 0.0125494" pos="0.416311 1.44102 1.20524" quat="0.668763 0.206352 0.714265 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg78" size="0.0140975 0.0125494" pos="0.392277 1.44774 1.20789" quat="0.668763 0.194439 0.7176 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg79" size="0.0140975 0.0125494" pos="0.368135 1.45407 1.21054" quat="0.668763 0.182472 0.720736 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg80" size="0.0140975 0.0125494" pos="0.34389 1.45999 1.21318" quat="0.668763 0.170455 0.723672 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg81" size="0.0140975 0.0125494" pos="0.31955 1.46551 1.21583" quat="0.668763 0.158391 0.726408 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg82" size="0.0140975 0.0125494" pos="0.295122 1.47063 1.21848" quat="0.668763 0.146282 0.728943 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg83" size="0.0140975 0.0125494" pos="0.270611 1.47534 1.22113" quat="0.668763 0.134133 0.731276 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg84" size="0.0140975 0.0125494" pos="0.246026 1.47963 1.22378" quat="0.668763 0.121947 0.733406 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg85" size="0.0140975 0.0125494" pos="0.221373 1.48352 1.22642" quat="0.668763 0.109728 0.735334 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg86" size="0.0140975 0.0125494" pos="0.196659 1.487 1.22907" quat="0.668763 0.0974775 0.737058 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg87" size="0.0140975 0.0125494" pos="0.17189 1.49007 1.23172" quat="0.668763 0.0852004 0.738578 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg88" size="0.0140975 0.0125494" pos="0.147074 1.49272 1.23437" quat="0.668763 0.0728996 0.739893 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg89" size="0.0140975 0.0125494" pos="0.122216 1.49496 1.23702" quat="0.668763 0.0605788 0.741004 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg90" size="0.0140975 0.0125494" pos="0.0973255 1.49679 1.23967" quat="0.668763 0.0482411 0.741909 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg91" size="0.0140975 0.0125494" pos="0.0724075 1.4982 1.24231" quat="0.668763 0.0358901 0.742609 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg92" size="0.0140975 0.0125494" pos="0.0474695 1.4992 1.24496" quat="0.668763 0.0235291 0.743103 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg93" size="0.0140975 0.0125494" pos="0.0225184 1.49978 1.24761" quat="0.668763 0.0111616 0.743392 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg94" size="0.0140975 0.0125494" pos="-0.00243899 1.49995 1.25026" quat="0.668763 -0.00120893 0.743475 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg95" size="0.0140975 0.0125494" pos="-0.0273957 1.4997 1.25291" quat="0.668763 -0.0135792 0.743352 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg96" size="0.0140975 0.0125494" pos="-0.0523448 1.49903 1.25556" quat="0.668763 -0.0259456 0.743023 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg97" size="0.0140975 0.0125494" pos="-0.0772794 1.49796 1.2582" quat="0.668763 -0.0383049 0.742488 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg98" size="0.0140975 0.0125494" pos="-0.102193 1.49646 1.26085" quat="0.668763 -0.0506536 0.741748 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg99" size="0.0140975 0.0125494" pos="-0.127078 1.49456 1.2635" quat="0.668763 -0.0629882 0.740803 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg100" size="0.0140975 0.0125494" pos="-0.151927 1.49223 1.26615" quat="0.668763 -0.0753055 0.739652 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg101" size="0.0140975 0.0125494" pos="-0.176735 1.4895 1.2688" quat="0.668763 -0.0876018 0.738297 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg102" size="0.0140975 0.0125494" pos="-0.201494 1.48635 1.27144" quat="0.668763 -0.0998739 0.736737 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg103" size="0.0140975 0.0125494" pos="-0.226197 1.48279 1.27409" quat="0.668763 -0.112118 0.734973 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg104" size="0.0140975 0.0125494" pos="-0.250837 1.47883 1.27674" quat="0.668763 -0.124332 0.733006 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg105" size="0.0140975 0.0125494" pos="-0.275408 1.47445 1.27939" quat="0.668763 -0.136511 0.730836 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg106" size="0.0140975 0.0125494" pos="-0.299903 1.46966 1.28204" quat="0.668763 -0.148652 0.728463 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg107" size="0.0140975 0.0125494" pos="-0.324314 1.46447 1.28469" quat="0.668763 -0.160752 0.725889 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg108" size="0.0140975 0.0125494" pos="-0.348636 1.45887 1.28733" quat="0.668763 -0.172808 0.723114 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg109" size="0.0140975 0.0125494" pos="-0.372861 1.45287 1.28998" quat="0.668763 -0.184815 0.720138 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg110" size="0.0140975 0.0125494" pos="-0.396983 1.44646 1.29263" quat="0.668763 -0.196772 0.716964 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg111" size="0.0140975 0.0125494" pos="-0.420996 1.43966 1.29528" quat="0.668763 -0.208674 0.71359 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg112" size="0.0140975 0.0125494" pos="-0.444891 1.43245 1.29793" quat="0.668763 -0.220518 0.71002 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg113" size="0.0140975 0.0125494" pos="-0.468664 1.42485 1.30058" quat="0.668763 -0.232301 0.706252 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg114" size="0.0140975 0.0125494" pos="-0.492306 1.41686 1.30322" quat="0.668763 -0.24402 0.702289 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg115" size="0.0140975 0.0125494" pos="-0.515813 1.40847 1.30587" quat="0.668763 -0.255672 0.698132 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg116" size="0.0140975 0.0125494" pos="-0.539176 1.39969 1.30852" quat="0.668763 -0.267252 0.693781 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg117" size="0.0140975 0.0125494" pos="-0.56239 1.39053 1.31117" quat="0.668763 -0.278759 0.689238 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg118" size="0.0140975 0.0125494" pos="-0.585449 1.38098 1.31382" quat="0.668763 -0.290188 0.684505 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg119" size="0.0140975 0.0125494" pos="-0.608346 1.37104 1.31646" quat="0.668763 -0.301537 0.679582 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg120" size="0.0140975 0.0125494" pos="-0.631074 1.36073 1.31911" quat="0.668763 -0.312803 0.674471 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg121" size="0.0140975 0.0125494" pos="-0.653627 1.35004 1.32176" quat="0.668763 -0.323982 0.669173 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg122" size="0.0140975 0.0125494" pos="-0.675999 1.33898 1.32441" quat="0.668763 -0.335071 0.663689 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg123" size="0.0140975 0.0125494" pos="-0.698185 1.32755 1.32706" quat="0.668763 -0.346067 0.658022 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg124" size="0.0140975 0.0125494" pos="-0.720176 1.31575 1.32971" quat="0.668763 -0.356968 0.652173 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg125" size="0.0140975 0.0125494" pos="-0.741969 1.30358 1.33235" quat="0.668763 -0.36777 0.646143 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg126" size="0.0140975 0.0125494" pos="-0.763556 1.29106 1.335" quat="0.668763 -0.37847 0.639935 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg127" size="0.0140975 0.0125494" pos="-0.784932 1.27817 1.33765" quat="0.668763 -0.389065 0.633549 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg128" size="0.0140975 0.0125494" pos="-0.80609 1.26494 1.3403" quat="0.668763 -0.399553 0.626988 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg129" size="0.0140975 0.0125494" pos="-0.827025 1.25135 1.34295" quat="0.668763 -0.40993 0.620253 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg130" size="0.0140975 0.0125494" pos="-0.847732 1.23741 1.3456" quat="0.668763 -0.420193 0.613346 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg131" size="0.0140975 0.0125494" pos="-0.868203 1.22314 1.34824" quat="0.668763 -0.43034 0.60627 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg132" size="0.0140975 0.0125494" pos="-0.888434 1.20852 1.35089" quat="0.668763 -0.440368 0.599026 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg133" size="0.0140975 0.0125494" pos="-0.908419 1.19357 1.35354" quat="0.668763 -0.450274 0.591616 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg134" size="0.0140975 0.0125494" pos="-0.928153 1.17829 1.35619" quat="0.668763 -0.460055 0.584042 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg135" size="0.0140975 0.0125494" pos="-0.94763 1.16269 1.35884" quat="0.668763 -0.469709 0.576307 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg136" size="0.0140975 0.0125494" pos="-0.966844 1.14676 1.36148" quat="0.668763 -0.479233 0.568411 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg137" size="0.0140975 0.0125494" pos="-0.985791 1.13051 1.36413" quat="0.668763 -0.488625 0.560359 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg138" size="0.0140975 0.0125494" pos="-1.00446 1.11395 1.36678" quat="0.668763 -0.497881 0.552151 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg139" size="0.0140975 0.0125494" pos="-1.02286 1.09709 1.36943" quat="0.668763 -0.506999 0.543791 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg140" size="0.0140975 0.0125494" pos="-1.04097 1.07992 1.37208" quat="0.668763 -0.515976 0.53528 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg141" size="0.0140975 0.0125494" pos="-1.0588 1.06245 1.37473" quat="0.668763 -0.524811 0.526621 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg142" size="0.0140975 0.0125494" pos="-1.07633 1.04468 1.37737" quat="0.668763 -0.533501 0.517816 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg143" size="0.0140975 0.0125494" pos="-1.09356 1.02663 1.38002" quat="0.668763 -0.542043 0.508867 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg144" size="0.0140975 0.0125494" pos="-1.11049 1.00829 1.38267" quat="0.668763 -0.550435 0.499778 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg145" size="0.0140975 0.0125494" pos="-1.12711 0.989676 1.38532" quat="0.668763 -0.558674 0.49055 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg146" size="0.0140975 0.0125494" pos="-1.14342 0.970785 1.38797" quat="0.668763 -0.566759 0.481187 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg147" size="0.0140975 0.0125494" pos="-1.15942 0.951626 1.39062" quat="0.668763 -0.574687 0.47169 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg148" size="0.0140975 0.0125494" pos="-1.17509 0.932203 1.39326" quat="0.668763 -0.582455 0.462063 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg149" size="0.0140975 0.0125494" pos="-1.19044 0.912522 1.39591" quat="0.668763 -0.590063 0.452308 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg150" size="0.0140975 0.0125494" pos="-1.20546 0.892588 1.39856" quat="0.668763 -0.597507 0.442427 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg151" size="0.0140975 0.0125494" pos="-1.22014 0.872407 1.40121" quat="0.668763 -0.604785 0.432424 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg152" size="0.0140975 0.0125494" pos="-1.23449 0.851985 1.40386" quat="0.668763 -0.611897 0.422301 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg153" size="0.0140975 0.0125494" pos="-1.24849 0.831327 1.40651" quat="0.668763 -0.618839 0.412062 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg154" size="0.0140975 0.0125494" pos="-1.26215 0.810439 1.40915" quat="0.668763 -0.625609 0.401708 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg155" size="0.0140975 0.0125494" pos="-1.27546 0.789326 1.4118" quat="0.668763 -0.632206 0.391243 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg156" size="0.0140975 0.0125494" pos="-1.28842 0.767995 1.41445" quat="0.668763 -0.638629 0.38067 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg157" size="0.0140975 0.0125494" pos="-1.30102 0.746451 1.4171" quat="0.668763 -0.644874 0.369992 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg158" size="0.0140975 0.0125494" pos="-1.31326 0.7247 1.41975" quat="0.668763 -0.650941 0.359211 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg159" size="0.0140975 0.0125494" pos="-1.32514 0.702749 1.42239" quat="0.668763 -0.656827 0.34833 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg160" size="0.0140975 0.0125494" pos="-1.33665 0.680603 1.42504" quat="0.668763 -0.662532 0.337353 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg161" size="0.0140975 0.0125494" pos="-1.34779 0.658269 1.42769" quat="0.668763 -0.668054 0.326283 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg162" size="0.0140975 0.0125494" pos="-1.35855 0.635753 1.43034" quat="0.668763 -0.67339 0.315122 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg163" size="0.0140975 0.0125494" pos="-1.36894 0.61306 1.43299" quat="0.668763 -0.67854 0.303874 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg164" size="0.0140975 0.0125494" pos="-1.37895 0.590198 1.43564" quat="0.668763 -0.683502 0.292542 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg165" size="0.0140975 0.0125494" pos="-1.38858 0.567173 1.43828" quat="0.668763 -0.688275 0.281129 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg166" size="0.0140975 0.0125494" pos="-1.39783 0.54399 1.44093" quat="0.668763 -0.692857 0.269638 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg167" size="0.0140975 0.0125494" pos="-1.40668 0.520657 1.44358" quat="0.668763 -0.697248 0.258073 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg168" size="0.0140975 0.0125494" pos="-1.41515 0.49718 1.44623" quat="0.668763 -0.701445 0.246436 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg169" size="0.0140975 0.0125494" pos="-1.42323 0.473565 1.44888" quat="0.668763 -0.705449 0.234731 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg170" size="0.0140975 0.0125494" pos="-1.43091 0.449818 1.45153" quat="0.668763 -0.709256 0.22296 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg171" size="0.0140975 0.0125494" pos="-1.4382 0.425948 1.45417" quat="0.668763 -0.712868 0.211128 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg172" size="0.0140975 0.0125494" pos="-1.44509 0.401959 1.45682" quat="0.668763 -0.716282 0.199238 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg173" size="0.0140975 0.0125494" pos="-1.45157 0.377859 1.45947" quat="0.668763 -0.719498 0.187293 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg174" size="0.0140975 0.0125494" pos="-1.45766 0.353655 1.46212" quat="0.668763 -0.722515 0.175295 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg175" size="0.0140975 0.0125494" pos="-1.46334 0.329352 1.46477" quat="0.668763 -0.725332 0.163249 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg176" size="0.0140975 0.0125494" pos="-1.46862 0.304959 1.46741" quat="0.668763 -0.727947 0.151158 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg177" size="0.0140975 0.0125494" pos="-1.47349 0.280481 1.47006" quat="0.668763 -0.730362 0.139025 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg178" size="0.0140975 0.0125494" pos="-1.47795 0.255925 1.47271" quat="0.668763 -0.732574 0.126854 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg179" size="0.0140975 0.0125494" pos="-1.48201 0.231298 1.47536" quat="0.668763 -0.734583 0.114647 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg180" size="0.0140975 0.0125494" pos="-1.48565 0.206608 1.47801" quat="0.668763 -0.736389 0.102409 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg181" size="0.0140975 0.0125494" pos="-1.48888 0.18186 1.48066" quat="0.668763 -0.737991 0.0901422 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg182" size="0.0140975 0.0125494" pos="-1.4917 0.157062 1.4833" quat="0.668763 -0.739389 0.0778506 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg183" size="0.0140975 0.0125494" pos="-1.49411 0.13222 1.48595" quat="0.668763 -0.740582 0.0655374 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg184" size="0.0140975 0.0125494" pos="-1.4961 0.107342 1.4886" quat="0.668763 -0.741569 0.053206 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg185" size="0.0140975 0.0125494" pos="-1.49768 0.0824342 1.49125" quat="0.668763 -0.742352 0.04086 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg186" size="0.0140975 0.0125494" pos="-1.49885 0.0575035 1.4939" quat="0.668763 -0.742929 0.0285026 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg187" size="0.0140975 0.0125494" pos="-1.49959 0.0325568 1.49655" quat="0.668763 -0.743301 0.0161373 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg188" size="0.0140975 0.0125494" pos="-1.49993 0.0076011 1.49919" quat="0.668763 -0.743466 0.00376762 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg189" size="0.0140975 0.0125494" pos="-1.49985 -0.0173567 1.50184" quat="0.668763 -0.743426 -0.00860316 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg190" size="0.0140975 0.0125494" pos="-1.49935 -0.0423097 1.50449" quat="0.668763 -0.74318 -0.0209715 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg191" size="0.0140975 0.0125494" pos="-1.49844 -0.067251 1.50714" quat="0.668763 -0.742728 -0.0333341 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg192" size="0.0140975 0.0125494" pos="-1.49711 -0.0921736 1.50979" quat="0.668763 -0.742071 -0.0456875 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg193" size="0.0140975 0.0125494" pos="-1.49537 -0.117071 1.51243" quat="0.668763 -0.741208 -0.0580282 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg194" size="0.0140975 0.0125494" pos="-1.49322 -0.141936 1.51508" quat="0.668763 -0.74014 -0.0703528 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg195" size="0.0140975 0.0125494" pos="-1.49065 -0.166761 1.51773" quat="0.668763 -0.738867 -0.082658 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg196" size="0.0140975 0.0125494" pos="-1.48767 -0.19154 1.52038" quat="0.668763 -0.737389 -0.0949403 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg197" size="0.0140975 0.0125494" pos="-1.48428 -0.216266 1.52303" quat="0.668763 -0.735707 -0.107196 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="path_seg198" size="0.0140975 0.0125494" pos="-1.48047 -0.240933 1.52568" quat="0.668763 -0.733822 -0.119423 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.1 0.75 0.95 1" />
      <geom name="node0" size="0.0366535" pos="1.5 0 1" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node0_axis" size="0.00845849 0.0845849" pos="1.45771 0 1.07325" quat="0.258819 0 0.965926 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node1" size="0.0366535" pos="1.37334 0.603281 1.06587" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node1_axis" size="0.00845849 0.0845849" pos="1.32828 0.597349 1.13721" quat="0.279829 -0.125312 0.951836 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node2" size="0.0366535" pos="1.01474 1.10468 1.13175" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node2_axis" size="0.00845849 0.0845849" pos="0.967873 1.09212 1.20104" quat="0.300706 -0.24684 0.92122 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node3" size="0.0366535" pos="-0.127082 1.49461 1.2635" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node3_axis" size="0.00845849 0.0845849" pos="-0.174168 1.46742 1.3283" quat="0.34202 -0.469846 0.813798 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node4" size="0.0366535" pos="-0.717463 1.31729 1.32937" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node4_axis" size="0.00845849 0.0845849" pos="-0.762799 1.2825 1.39174" quat="0.362438 -0.56737 0.739412 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node5" size="0.0366535" pos="-1.18668 0.917498 1.39525" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node5_axis" size="0.00845849 0.0845849" pos="-1.22897 0.875205 1.45506" quat="0.382683 -0.653281 0.653281 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node6" size="0.0366535" pos="-1.45548 0.362756 1.46113" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node6_axis" size="0.00845849 0.0845849" pos="-1.49344 0.31328 1.51827" quat="0.402747 -0.726165 0.557206 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <geom name="node7" size="0.0366535" pos="-1.47847 -0.25325 1.527" contype="0" conaffinity="0" group="1" rgba="0.1 0.1 0.1 1" />
      <geom name="node7_axis" size="0.00845849 0.0845849" pos="-1.51086 -0.309365 1.58137" quat="0.422618 -0.784886 0.453154 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.95 0.25 0.6 1" />
      <site name="path_start" size="0.0211462" pos="1.5 0.0 1.0" quat="0.2588190451025207 0.0 0.9659258262890682 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="path_end" size="0.0211462" pos="-1.478466892723497 -0.25325016706910075 1.5270000000000001" quat="0.29883623873011983 -0.23456971600980453 0.875426098065593 0.2988362387301198" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node0_pose" size="0.0211462" pos="1.5 0.0 1.0" quat="0.2588190451025207 0.0 0.9659258262890682 0.0" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node1_pose" size="0.0211462" pos="1.3733359984194677 0.6032812241775835 1.065875" quat="0.27848156084338316 -0.031411950698687324 0.9595358316705771 0.02742803973655833" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node2_pose" size="0.0211462" pos="1.0147356860730619 1.1046770964448536 1.13175" quat="0.294927821885676 -0.06237607297876427 0.95167496954803 0.05866479125740593" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node3_pose" size="0.0211462" pos="-0.12708198321311015 1.4946070284668886 1.2635" quat="0.31598541012516224 -0.12265449964846549 0.9316534201490774 0.13088544238586686" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node4_pose" size="0.0211462" pos="-0.7174630800633511 1.317287640853739 1.329375" quat="0.3196418129710997 -0.15181986307430337 0.9195593496785086 0.1708521085485529" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node5_pose" size="0.0211462" pos="-1.1866751839707694 0.9174976881431041 1.3952499999999999" quat="0.3181896451432085 -0.18023995550173694 0.9061274463528878 0.21260752369181413" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node6_pose" size="0.0211462" pos="-1.4554752513741178 0.3627558306043458 1.461125" quat="0.3113274013180441 -0.2078455101909088 0.8914007783827155 0.25549979526552147" group="5" rgba="0.1 0.75 0.95 1" />
      <site name="node7_pose" size="0.0211462" pos="-1.478466892723497 -0.25325016706910075 1.5270000000000001" quat="0.29883623873011983 -0.23456971600980453 0.875426098065593 0.2988362387301198" group="5" rgba="0.1 0.75 0.95 1" />
    </body>
  </worldbody>
  <actuator>
    <general name="robot/act1" joint="robot/joint1" ctrlrange="-2.79253 2.79253" input="pos" biastype="affine" gainprm="5700000" biasprm="0 -5700000 -160000" />
    <general name="robot/act2" joint="robot/joint2" ctrlrange="-0.785398 3.92699" input="pos" biastype="affine" gainprm="6700000" biasprm="0 -6700000 -190000" />
    <general name="robot/act3" joint="robot/joint3" ctrlrange="-3.92699 0.785398" input="pos" biastype="affine" gainprm="1200000" biasprm="0 -1200000 -34000" />
    <general name="robot/act4" joint="robot/joint4" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="250000" biasprm="0 -250000 -7100" />
    <general name="robot/act5" joint="robot/joint5" ctrlrange="-1.74533 1.74533" input="pos" biastype="affine" gainprm="220000" biasprm="0 -220000 -6300" />
    <general name="robot/act6" joint="robot/joint6" ctrlrange="-4.64258 4.64258" input="pos" biastype="affine" gainprm="250000" biasprm="0 -250000 -7100" />
  </actuator>
  <custom>
    <numeric name="robot/paper_dimensions" size="7" data="1.3 1.5 1.5 0.5 0.2 1.2 0" />
    <numeric name="robot/puma_dh" size="5" data="1.3 1.5 0 0.5 1.5" />
    <numeric name="robot/tool" size="3" data="0.2 0 1.4" />
    <numeric name="robot/joint_speed_limits" size="6" data="1.74533 1.65806 1.74533 2.61799 2.26893 1.91986" />
    <numeric name="robot/joint_accel_limits" size="6" data="0.785398 0.698132 1.309 1.22173 1.5708 1.39626" />
  </custom>
  <keyframe>
    <key name="start" qpos="2.104451949569572 1.9437797490523332 -0.5501340245358026 2.8358369040680547 0.798695916513062 -0.8029332558939828" ctrl="2.104451949569572 1.9437797490523332 -0.5501340245358026 2.8358369040680547 0.798695916513062 -0.8029332558939828" />
    <key name="robot/home" qpos="0 0.6 -2 0 -1.2 0" ctrl="0 0.6 -2 0 -1.2 0" />
  </keyframe>
</mujoco>
