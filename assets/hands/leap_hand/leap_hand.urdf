<?xml version="1.0"?>
<!--
  griplab: LEAP Hand (right), simulation-grade URDF. Data only; see SOURCE.md beside this file.

  Where each part comes from
  - Kinematics and inertia: leap-hand/LEAP_Hand_Sim, commit 150bc3d4b61fd6619193ba5a8ef209f3609ced89,
    assets/leap_hand/robot.urdf. Copied unchanged (the same number strings): link names, joint
    names "0".."15", parent/child chain, joint <origin>, <axis>, position limits, effort 0.95 N*m,
    velocity 8.48 rad/s, and every link's <inertial> (origin, mass, ixx..izz).
  - Collision geometry: google-deepmind/mujoco_menagerie, leap_hand/right_hand.xml (stored versions
    4035abd3637b5a3cdf038bc1b128852d96a1d19f and c6d97214de06b7a76db6f6fcd24af063b076b0fb, identical
    geometry): its 67 collision boxes, one Menagerie body per URDF link (body name given on each
    link). MuJoCo box size is half-extents: doubled here. MuJoCo quat (w x y z) converted to URDF
    rpy (R = Rz(yaw) Ry(pitch) Rx(roll)), checked by a quaternion round trip. Menagerie body
    frames equal these link frames to within 0.114 mm and 8.5e-6 rad (rounding of the Menagerie
    export), so the boxes are used in the link frames as given, with no frame correction.
  - Fingertip collision meshes: tip.obj and thumb_tip.obj from mujoco_menagerie
    leap_hand/assets (commit 286cfe3563c963084df8dea781f39735d59c532e), metres, placed at the
    distal link origin as in Menagerie (no pos/quat). thumb_tip.obj: one duplicated triangle
    replaced by the missing one so the mesh is closed (SOURCE.md). Menagerie gives the tips
    friction 0.5 (a material property: not in this file).
  - <dynamics damping="0.03" friction="0.001"/>: Menagerie joint defaults (damping 0.03 N*m*s/rad,
    frictionloss 0.001 N*m).
  - Dropped from robot.urdf: every <visual> and mesh <collision> (palm_lower.stl is not available,
    the dense finger STLs are not used) and the non-standard <joint_properties friction="0.0"/>.
  - Known limitation kept from robot.urdf: every <inertial> origin is at the link frame (on the
    joint axis), not at the part's centre of mass.

  Licence: MIT, Copyright 2023 Ananye Agarwal (both sources); full text in LICENSE.
-->
<robot name="leap_hand_right">
  <link name="palm_lower">  <!-- Menagerie body "palm" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.237"/>
      <inertia ixx="0.000354094" ixy="-0.000001193" ixz="-0.000002445" iyy="0.000260915" iyz="-0.000002905" izz="0.000529257"/>
    </inertial>
    <collision name="palm_collision_1">  <!-- half-extents 0.011 0.013 0.017 -->
      <origin xyz="-0.009 0.008 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.022 0.026 0.034"/></geometry>
    </collision>
    <collision name="palm_collision_2">  <!-- half-extents 0.011 0.013 0.017 -->
      <origin xyz="-0.009 -0.037 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.022 0.026 0.034"/></geometry>
    </collision>
    <collision name="palm_collision_3">  <!-- half-extents 0.011 0.013 0.017 -->
      <origin xyz="-0.009 -0.082 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.022 0.026 0.034"/></geometry>
    </collision>
    <collision name="palm_collision_4">  <!-- half-extents 0.029 0.01 0.023, quat 0.989016 0 0 -0.147806 -->
      <origin xyz="-0.066 -0.078 -0.0115" rpy="0 0 -0.296699185"/>
      <geometry><box size="0.058 0.02 0.046"/></geometry>
    </collision>
    <collision name="palm_collision_5">  <!-- half-extents 0.01 0.06 0.015 -->
      <origin xyz="-0.03 -0.035 -0.003" rpy="0 0 0"/>
      <geometry><box size="0.02 0.12 0.03"/></geometry>
    </collision>
    <collision name="palm_collision_6">  <!-- half-extents 0.005 0.06 0.01, quat 0.923956 0 0.382499 0 -->
      <origin xyz="-0.032 -0.035 -0.024" rpy="0 0.784998851 0"/>
      <geometry><box size="0.01 0.12 0.02"/></geometry>
    </collision>
    <collision name="palm_collision_7">  <!-- half-extents 0.012 0.058 0.023 -->
      <origin xyz="-0.048 -0.033 -0.0115" rpy="0 0 0"/>
      <geometry><box size="0.024 0.116 0.046"/></geometry>
    </collision>
    <collision name="palm_collision_8">  <!-- half-extents 0.022 0.026 0.023 -->
      <origin xyz="-0.078 -0.053 -0.0115" rpy="0 0 0"/>
      <geometry><box size="0.044 0.052 0.046"/></geometry>
    </collision>
    <collision name="palm_collision_9">  <!-- half-extents 0.002 0.018 0.017 -->
      <origin xyz="-0.098 -0.009 -0.006" rpy="0 0 0"/>
      <geometry><box size="0.004 0.036 0.034"/></geometry>
    </collision>
    <collision name="palm_collision_10">  <!-- half-extents 0.022 0.028 0.002 -->
      <origin xyz="-0.078 -0.003 0.01" rpy="0 0 0"/>
      <geometry><box size="0.044 0.056 0.004"/></geometry>
    </collision>
  </link>
  <link name="mcp_joint">  <!-- Menagerie body "if_bs" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.044"/>
      <inertia ixx="0.000011499" ixy="0.000003049" ixz="0.000000121" iyy="0.000007796" iyz="0.000000112" izz="0.000014759"/>
    </inertial>
    <collision name="if_bs_collision_1">  <!-- half-extents 0.01 0.003 0.017 -->
      <origin xyz="0 0.018 0.0147" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.034"/></geometry>
    </collision>
    <collision name="if_bs_collision_2">  <!-- half-extents 0.014 0.02 0.01 -->
      <origin xyz="-0.027 0.042 0.015" rpy="0 0 0"/>
      <geometry><box size="0.028 0.04 0.02"/></geometry>
    </collision>
    <collision name="if_bs_collision_3">  <!-- half-extents 0.017 0.003 0.01 -->
      <origin xyz="-0.0262 0.02 0.0146" rpy="0 0 0"/>
      <geometry><box size="0.034 0.006 0.02"/></geometry>
    </collision>
    <collision name="if_bs_collision_4">  <!-- half-extents 0.01 0.012 0.004 -->
      <origin xyz="-0.0295 0.035 0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.008"/></geometry>
    </collision>
    <collision name="if_bs_collision_5">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="if_bs_collision_6">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.005 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
  </link>
  <link name="pip">  <!-- Menagerie body "if_px" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.032"/>
      <inertia ixx="0.000004798" ixy="0.000000012" ixz="0.000000004" iyy="0.000002862" iyz="0.000000011" izz="0.000004234"/>
    </inertial>
    <collision name="if_px_collision">  <!-- half-extents 0.017 0.013 0.011 -->
      <origin xyz="0.0075 -0.0002 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.034 0.026 0.022"/></geometry>
    </collision>
  </link>
  <link name="dip">  <!-- Menagerie body "if_md" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.037"/>
      <inertia ixx="0.000005542" ixy="-0.000000607" ixz="-0.000000017" iyy="0.000005727" iyz="-0.000000023" izz="0.000006682"/>
    </inertial>
    <collision name="if_md_collision_1">  <!-- half-extents 0.008 0.003 0.013 -->
      <origin xyz="0 -0.02 0.015" rpy="0 0 0"/>
      <geometry><box size="0.016 0.006 0.026"/></geometry>
    </collision>
    <collision name="if_md_collision_2">  <!-- half-extents 0.01 0.002 0.017 -->
      <origin xyz="0 -0.016 0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.004 0.034"/></geometry>
    </collision>
    <collision name="if_md_collision_3">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 -0.0045 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="if_md_collision_4">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 -0.0045 0" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="if_md_collision_5">  <!-- half-extents 0.017 0.011 0.013 -->
      <origin xyz="0.0075 -0.035 0.015" rpy="0 0 0"/>
      <geometry><box size="0.034 0.022 0.026"/></geometry>
    </collision>
  </link>
  <link name="fingertip">  <!-- Menagerie body "if_ds" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.016"/>
      <inertia ixx="0.000003368" ixy="0.000000115" ixz="0" iyy="0.000001556" iyz="0" izz="0.000002863"/>
    </inertial>
    <collision name="if_ds_collision_1">  <!-- half-extents 0.01 0.003 0.015 -->
      <origin xyz="0 -0.017 0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.03"/></geometry>
    </collision>
    <collision name="if_ds_collision_2">  <!-- half-extents 0.007 0.011 0.002 -->
      <origin xyz="0 -0.006 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.022 0.004"/></geometry>
    </collision>
    <collision name="if_ds_collision_3">  <!-- half-extents 0.007 0.011 0.002 -->
      <origin xyz="0 -0.006 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.022 0.004"/></geometry>
    </collision>
    <collision name="if_tip">  <!-- Menagerie class "tip": no pos/quat = identity; friction 0.5 in Menagerie -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="tip.obj"/></geometry>
    </collision>
  </link>
  <link name="mcp_joint_2">  <!-- Menagerie body "mf_bs" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.044"/>
      <inertia ixx="0.000011499" ixy="0.000003049" ixz="0.000000121" iyy="0.000007796" iyz="0.000000112" izz="0.000014759"/>
    </inertial>
    <collision name="mf_bs_collision_1">  <!-- half-extents 0.01 0.003 0.017 -->
      <origin xyz="0 0.018 0.0147" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.034"/></geometry>
    </collision>
    <collision name="mf_bs_collision_2">  <!-- half-extents 0.014 0.02 0.01 -->
      <origin xyz="-0.027 0.042 0.015" rpy="0 0 0"/>
      <geometry><box size="0.028 0.04 0.02"/></geometry>
    </collision>
    <collision name="mf_bs_collision_3">  <!-- half-extents 0.017 0.003 0.01 -->
      <origin xyz="-0.0262 0.02 0.0146" rpy="0 0 0"/>
      <geometry><box size="0.034 0.006 0.02"/></geometry>
    </collision>
    <collision name="mf_bs_collision_4">  <!-- half-extents 0.01 0.012 0.004 -->
      <origin xyz="-0.0295 0.035 0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.008"/></geometry>
    </collision>
    <collision name="mf_bs_collision_5">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="mf_bs_collision_6">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.005 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
  </link>
  <link name="pip_2">  <!-- Menagerie body "mf_px" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.032"/>
      <inertia ixx="0.000004798" ixy="0.000000012" ixz="0.000000004" iyy="0.000002862" iyz="0.000000011" izz="0.000004234"/>
    </inertial>
    <collision name="mf_px_collision">  <!-- half-extents 0.017 0.013 0.011 -->
      <origin xyz="0.0075 -0.0002 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.034 0.026 0.022"/></geometry>
    </collision>
  </link>
  <link name="dip_2">  <!-- Menagerie body "mf_md" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.037"/>
      <inertia ixx="0.000005542" ixy="-0.000000607" ixz="-0.000000017" iyy="0.000005727" iyz="-0.000000023" izz="0.000006682"/>
    </inertial>
    <collision name="mf_md_collision_1">  <!-- half-extents 0.008 0.003 0.013 -->
      <origin xyz="0 -0.02 0.015" rpy="0 0 0"/>
      <geometry><box size="0.016 0.006 0.026"/></geometry>
    </collision>
    <collision name="mf_md_collision_2">  <!-- half-extents 0.01 0.002 0.017 -->
      <origin xyz="0 -0.016 0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.004 0.034"/></geometry>
    </collision>
    <collision name="mf_md_collision_3">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 -0.0045 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="mf_md_collision_4">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 -0.0045 0" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="mf_md_collision_5">  <!-- half-extents 0.017 0.011 0.013 -->
      <origin xyz="0.0075 -0.035 0.015" rpy="0 0 0"/>
      <geometry><box size="0.034 0.022 0.026"/></geometry>
    </collision>
  </link>
  <link name="fingertip_2">  <!-- Menagerie body "mf_ds" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.016"/>
      <inertia ixx="0.000003368" ixy="0.000000115" ixz="0" iyy="0.000001556" iyz="0" izz="0.000002863"/>
    </inertial>
    <collision name="mf_ds_collision_1">  <!-- half-extents 0.01 0.003 0.015 -->
      <origin xyz="0 -0.017 0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.03"/></geometry>
    </collision>
    <collision name="mf_ds_collision_2">  <!-- half-extents 0.007 0.011 0.002 -->
      <origin xyz="0 -0.006 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.022 0.004"/></geometry>
    </collision>
    <collision name="mf_ds_collision_3">  <!-- half-extents 0.007 0.011 0.002 -->
      <origin xyz="0 -0.006 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.022 0.004"/></geometry>
    </collision>
    <collision name="mf_tip">  <!-- Menagerie class "tip": no pos/quat = identity; friction 0.5 in Menagerie -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="tip.obj"/></geometry>
    </collision>
  </link>
  <link name="mcp_joint_3">  <!-- Menagerie body "rf_bs" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.044"/>
      <inertia ixx="0.000011499" ixy="0.000003049" ixz="0.000000121" iyy="0.000007796" iyz="0.000000112" izz="0.000014759"/>
    </inertial>
    <collision name="rf_bs_collision_1">  <!-- half-extents 0.01 0.003 0.017 -->
      <origin xyz="0 0.018 0.0147" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.034"/></geometry>
    </collision>
    <collision name="rf_bs_collision_2">  <!-- half-extents 0.014 0.02 0.01 -->
      <origin xyz="-0.027 0.042 0.015" rpy="0 0 0"/>
      <geometry><box size="0.028 0.04 0.02"/></geometry>
    </collision>
    <collision name="rf_bs_collision_3">  <!-- half-extents 0.017 0.003 0.01 -->
      <origin xyz="-0.0262 0.02 0.0146" rpy="0 0 0"/>
      <geometry><box size="0.034 0.006 0.02"/></geometry>
    </collision>
    <collision name="rf_bs_collision_4">  <!-- half-extents 0.01 0.012 0.004 -->
      <origin xyz="-0.0295 0.035 0.029" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.008"/></geometry>
    </collision>
    <collision name="rf_bs_collision_5">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="rf_bs_collision_6">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.005 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
  </link>
  <link name="pip_3">  <!-- Menagerie body "rf_px" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.032"/>
      <inertia ixx="0.000004798" ixy="0.000000012" ixz="0.000000004" iyy="0.000002862" iyz="0.000000011" izz="0.000004234"/>
    </inertial>
    <collision name="rf_px_collision">  <!-- half-extents 0.017 0.013 0.011 -->
      <origin xyz="0.0075 -0.0002 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.034 0.026 0.022"/></geometry>
    </collision>
  </link>
  <link name="dip_3">  <!-- Menagerie body "rf_md" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.037"/>
      <inertia ixx="0.000005542" ixy="-0.000000607" ixz="-0.000000017" iyy="0.000005727" iyz="-0.000000023" izz="0.000006682"/>
    </inertial>
    <collision name="rf_md_collision_1">  <!-- half-extents 0.008 0.003 0.013 -->
      <origin xyz="0 -0.02 0.015" rpy="0 0 0"/>
      <geometry><box size="0.016 0.006 0.026"/></geometry>
    </collision>
    <collision name="rf_md_collision_2">  <!-- half-extents 0.01 0.002 0.017 -->
      <origin xyz="0 -0.016 0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.004 0.034"/></geometry>
    </collision>
    <collision name="rf_md_collision_3">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 -0.0045 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="rf_md_collision_4">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 -0.0045 0" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="rf_md_collision_5">  <!-- half-extents 0.017 0.011 0.013 -->
      <origin xyz="0.0075 -0.035 0.015" rpy="0 0 0"/>
      <geometry><box size="0.034 0.022 0.026"/></geometry>
    </collision>
  </link>
  <link name="fingertip_3">  <!-- Menagerie body "rf_ds" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.016"/>
      <inertia ixx="0.000003368" ixy="0.000000115" ixz="0" iyy="0.000001556" iyz="0" izz="0.000002863"/>
    </inertial>
    <collision name="rf_ds_collision_1">  <!-- half-extents 0.01 0.003 0.015 -->
      <origin xyz="0 -0.017 0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.03"/></geometry>
    </collision>
    <collision name="rf_ds_collision_2">  <!-- half-extents 0.007 0.011 0.002 -->
      <origin xyz="0 -0.006 0.03" rpy="0 0 0"/>
      <geometry><box size="0.014 0.022 0.004"/></geometry>
    </collision>
    <collision name="rf_ds_collision_3">  <!-- half-extents 0.007 0.011 0.002 -->
      <origin xyz="0 -0.006 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.022 0.004"/></geometry>
    </collision>
    <collision name="rf_tip">  <!-- Menagerie class "tip": no pos/quat = identity; friction 0.5 in Menagerie -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="tip.obj"/></geometry>
    </collision>
  </link>
  <link name="pip_4">  <!-- Menagerie body "th_mp" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.032"/>
      <inertia ixx="0.000004798" ixy="0.000000012" ixz="0.000000004" iyy="0.000002862" iyz="0.000000011" izz="0.000004234"/>
    </inertial>
    <collision name="th_mp_collision">  <!-- half-extents 0.017 0.013 0.011 -->
      <origin xyz="-0.0075 -0.0002 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.034 0.026 0.022"/></geometry>
    </collision>
  </link>
  <link name="thumb_pip">  <!-- Menagerie body "th_bs" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="0.000000593" ixy="0" ixz="0" iyy="0.000000549" iyz="0" izz="0.000000224"/>
    </inertial>
    <collision name="th_bs_collision_1">  <!-- half-extents 0.009 0.0165 0.002 -->
      <origin xyz="0 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.018 0.033 0.004"/></geometry>
    </collision>
    <collision name="th_bs_collision_2">  <!-- half-extents 0.007 0.002 0.01 -->
      <origin xyz="0 -0.015 -0.013" rpy="0 0 0"/>
      <geometry><box size="0.014 0.004 0.02"/></geometry>
    </collision>
    <collision name="th_bs_collision_3">  <!-- half-extents 0.007 0.002 0.01 -->
      <origin xyz="0 0.015 -0.013" rpy="0 0 0"/>
      <geometry><box size="0.014 0.004 0.02"/></geometry>
    </collision>
  </link>
  <link name="thumb_dip">  <!-- Menagerie body "th_px" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.038"/>
      <inertia ixx="0.000008474" ixy="0.000000241" ixz="0.000000026" iyy="0.000003841" iyz="0.000000025" izz="0.000007679"/>
    </inertial>
    <collision name="th_px_collision_1">  <!-- half-extents 0.01 0.02 0.012 -->
      <origin xyz="0 0.0105 -0.014" rpy="0 0 0"/>
      <geometry><box size="0.02 0.04 0.024"/></geometry>
    </collision>
    <collision name="th_px_collision_2">  <!-- half-extents 0.01 0.002 0.016 -->
      <origin xyz="0 0.031 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.004 0.032"/></geometry>
    </collision>
    <collision name="th_px_collision_3">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.042 0.001" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="th_px_collision_4">  <!-- half-extents 0.007 0.01 0.002 -->
      <origin xyz="0 0.042 -0.029" rpy="0 0 0"/>
      <geometry><box size="0.014 0.02 0.004"/></geometry>
    </collision>
    <collision name="th_px_collision_5">  <!-- half-extents 0.005 0.012 0.009 -->
      <origin xyz="-0.0135 0.0175 -0.011656" rpy="0 0 0"/>
      <geometry><box size="0.01 0.024 0.018"/></geometry>
    </collision>
  </link>
  <link name="thumb_fingertip">  <!-- Menagerie body "th_ds" -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.049"/>
      <inertia ixx="0.000020372" ixy="-0.000000489" ixz="-0.00000003" iyy="0.000004336" iyz="-0.000000097" izz="0.000019845"/>
    </inertial>
    <collision name="th_ds_collision_1">  <!-- half-extents 0.01 0.018 0.012 -->
      <origin xyz="0 -0.0085 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.036 0.024"/></geometry>
    </collision>
    <collision name="th_ds_collision_2">  <!-- half-extents 0.01 0.002 0.015 -->
      <origin xyz="0 -0.029 -0.014" rpy="0 0 0"/>
      <geometry><box size="0.02 0.004 0.03"/></geometry>
    </collision>
    <collision name="th_ds_collision_3">  <!-- half-extents 0.004 0.012 0.009 -->
      <origin xyz="0.015 -0.0175 -0.0115" rpy="0 0 0"/>
      <geometry><box size="0.008 0.024 0.018"/></geometry>
    </collision>
    <collision name="th_tip">  <!-- Menagerie class "thumb_tip": no pos/quat = identity; friction 0.5 in Menagerie -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="thumb_tip.obj"/></geometry>
    </collision>
  </link>
  <joint name="0" type="revolute">  <!-- Menagerie "if_rot" -->
    <parent link="mcp_joint"/>
    <child link="pip"/>
    <origin xyz="-0.012200000000000007713 0.038099999999999994982 0.014500000000000000736" rpy="-1.570796326794896558 -1.0065212660796336576e-15 1.5707963267948943376"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-1.047" upper="1.047"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="1" type="revolute">  <!-- Menagerie "if_mcp" -->
    <parent link="palm_lower"/>
    <child link="mcp_joint"/>
    <origin xyz="-0.0070952496528625457958 0.023057756134899472233 -0.01872240357846021927" rpy="1.5707963267948950037 1.5707963267948945596 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.314" upper="2.23"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="2" type="revolute">  <!-- Menagerie "if_pip" -->
    <parent link="pip"/>
    <child link="dip"/>
    <origin xyz="0.01499999999999996822 0.014299999999999904801 -0.012999999999999824196" rpy="1.5707963267948958919 -1.570796326794896336 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.506" upper="1.885"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="3" type="revolute">  <!-- Menagerie "if_dip" -->
    <parent link="dip"/>
    <child link="fingertip"/>
    <origin xyz="-4.0880582495572692636e-09 -0.036100004210367367397 0.00020000000000007858714" rpy="4.5935029425113685044e-17 -2.8730071914463794583e-16 4.4395481053923607589e-32"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.366" upper="2.042"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="4" type="revolute">  <!-- Menagerie "mf_rot" -->
    <parent link="mcp_joint_2"/>
    <child link="pip_2"/>
    <origin xyz="-0.012200000000000019856 0.038099999999999981104 0.01450000000000000594" rpy="-1.570796326794896558 -1.0065212760057939085e-15 1.5707963267948943376"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-1.047" upper="1.047"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="5" type="revolute">  <!-- Menagerie "mf_mcp" -->
    <parent link="palm_lower"/>
    <child link="mcp_joint_2"/>
    <origin xyz="-0.0070952496528625388569 -0.022392243865100525113 -0.018722403578460229678" rpy="1.570796326794896558 1.570796326794896558 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.314" upper="2.23"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="6" type="revolute">  <!-- Menagerie "mf_pip" -->
    <parent link="pip_2"/>
    <child link="dip_2"/>
    <origin xyz="0.014999999999999975159 0.014300000000000000211 -0.013000000000000018485" rpy="1.5707963267948958919 -1.570796326794896336 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.506" upper="1.885"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="7" type="revolute">  <!-- Menagerie "mf_dip" -->
    <parent link="dip_2"/>
    <child link="fingertip_2"/>
    <origin xyz="1.0061396160665481148e-16 -0.036099999999999854428 0.00020000000000007858714" rpy="4.5935029425113654229e-17 -2.8730071914463794583e-16 1.4408183216511868558e-31"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.366" upper="2.042"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="8" type="revolute">  <!-- Menagerie "rf_rot" -->
    <parent link="mcp_joint_3"/>
    <child link="pip_3"/>
    <origin xyz="-0.012200000000000004244 0.038100000000000001921 0.014499999999999999001" rpy="-1.570796326794896558 -1.0065212660796360242e-15 1.5707963267948943376"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-1.047" upper="1.047"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="9" type="revolute">  <!-- Menagerie "rf_mcp" -->
    <parent link="palm_lower"/>
    <child link="mcp_joint_3"/>
    <origin xyz="-0.0070952454426398371343 -0.067842243865100515521 -0.018722407666402932774" rpy="1.5707963267948950037 1.5707963267948945596 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.314" upper="2.23"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="10" type="revolute">  <!-- Menagerie "rf_pip" -->
    <parent link="pip_3"/>
    <child link="dip_3"/>
    <origin xyz="0.014999999999999971689 0.014299999999999951639 -0.012999999999999959505" rpy="1.5707963267948958919 -1.570796326794896336 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.506" upper="1.885"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="11" type="revolute">  <!-- Menagerie "rf_dip" -->
    <parent link="dip_3"/>
    <child link="fingertip_3"/>
    <origin xyz="9.7144514654701197287e-17 -0.036099999999999868305 0.00020000000000007511769" rpy="4.5935029425113685044e-17 -2.8730071914463799514e-16 1.5565411607615035382e-32"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.366" upper="2.042"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="12" type="revolute">  <!-- Menagerie "th_cmc" -->
    <parent link="palm_lower"/>
    <child link="pip_4"/>
    <origin xyz="-0.069395249652862533996 -0.0012422438651005258004 -0.021622403578460215601" rpy="-8.2381766464939424156e-17 1.5707963267948956698 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.349" upper="2.094"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="13" type="revolute">  <!-- Menagerie "th_axl" -->
    <parent link="pip_4"/>
    <child link="thumb_pip"/>
    <origin xyz="-2.7755575615628913511e-17 0.014300000000000005415 -0.013000000000000011546" rpy="1.5707963267948958919 -1.570796326794896336 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-0.47" upper="2.443"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="14" type="revolute">  <!-- Menagerie "th_mcp" -->
    <parent link="thumb_pip"/>
    <child link="thumb_dip"/>
    <origin xyz="0 0.014499999999999966041 -0.017000000000000053263" rpy="-1.570796326794896558 1.6050198443300131245e-46 -1.9721522630516624601e-31"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-1.20" upper="1.90"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
  <joint name="15" type="revolute">  <!-- Menagerie "th_ipl" -->
    <parent link="thumb_dip"/>
    <child link="thumb_fingertip"/>
    <origin xyz="-1.249000902703301108e-16 0.046599999999999863753 0.00019999999999997710581" rpy="1.5063958491491781023e-44 5.4234187233935260503e-31 3.141592653589793116"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0.95" velocity="8.48" lower="-1.34" upper="1.88"/>
    <dynamics damping="0.03" friction="0.001"/>
  </joint>
</robot>
