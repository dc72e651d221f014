<?xml version="1.0"?>
<!-- PUMA 260 with a parallel-jaw gripper, for rpd. Every number, its unit and its source or
     estimation rule: README.md beside this file. Kinematics: standard DH table of the UPenn MEAM 520
     course model (P1), joint i+1's origin in link i = Tz(d_i) Tx(a_i) Rx(alpha_i). Inertials:
     estimates scaled from the PUMA 560 (masses x (203.2/431.8)^3, inertias x (203.2/431.8)^5). -->
<robot name="puma260">
  <link name="base_link"/>

  <!-- joint 1: waist -->
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926536" upper="1.9198621772" velocity="2.0" effort="3.0"/>
    <dynamics damping="0.01"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00807743" ixy="0" ixz="0" iyy="0.00807743" iyz="0" izz="0.00807743"/>
    </inertial>
  </link>

  <!-- joint 2: shoulder (d1 = 330.2 mm, alpha1 = +90 deg) -->
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.3302" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3089969390" upper="4.1887902048" velocity="2.0" effort="5.0"/>
    <dynamics damping="0.01"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.1016 0 -0.03175" rpy="0 0 0"/>
      <mass value="1.8133"/>
      <inertia ixx="0.00300019" ixy="0" ixz="0" iyy="0.0120931" iyz="0" izz="0.0124392"/>
    </inertial>
  </link>

  <!-- joint 3: elbow (a2 = 203.2 mm, d2 = -63.5 mm) -->
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.2032 0 -0.0635" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.1015237422" upper="1.0471975512" velocity="2.0" effort="3.0"/>
    <dynamics damping="0.005"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0.1016 -0.0635" rpy="0 0 0"/>
      <mass value="0.50022"/>
      <inertia ixx="0.00152317" ixy="0" ixz="0" iyy="0.00057696" iyz="0" izz="0.00198474"/>
    </inertial>
  </link>

  <!-- joint 4: wrist roll (d3 = -63.5 mm, alpha3 = -90 deg) -->
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 -0.0635" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10.1229096616" upper="0.6981317008" velocity="4.0" effort="0.5"/>
    <dynamics damping="0.0005"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.19426" rpy="0 0 0"/>
      <mass value="0.085455"/>
      <inertia ixx="4.15411e-05" ixy="0" ixz="0" iyy="3.00019e-05" iyz="0" izz="4.15411e-05"/>
    </inertial>
  </link>

  <!-- joint 5: wrist bend (d4 = 203.2 mm, alpha4 = +90 deg) -->
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.2032" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5235987756" upper="3.4906585040" velocity="4.0" effort="0.5"/>
    <dynamics damping="0.0005"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.035433"/>
      <inertia ixx="6.92351e-06" ixy="0" ixz="0" iyy="9.23135e-06" iyz="0" izz="6.92351e-06"/>
    </inertial>
  </link>

  <!-- joint 6: flange roll (alpha5 = -90 deg) -->
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.7524578918" upper="5.1487212934" velocity="4.0" effort="0.5"/>
    <dynamics damping="0.0005"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.015059" rpy="0 0 0"/>
      <mass value="0.0093792"/>
      <inertia ixx="3.46176e-06" ixy="0" ixz="0" iyy="3.46176e-06" iyz="0" izz="9.23135e-07"/>
    </inertial>
  </link>

  <!-- flange face: d6 = 63.5 mm from the wrist centre -->
  <joint name="flange_joint" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0.0635" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>

  <!-- gripper housing: a 90 x 40 x 10 mm plate on the flange -->
  <joint name="gripper_mount" type="fixed">
    <parent link="flange"/>
    <child link="gripper_body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_body">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1.025e-04" ixy="0" ixz="0" iyy="2.125e-05" iyz="0" izz="1.2125e-04"/>
    </inertial>
  </link>

  <!-- the jaws: prismatic along the tool y axis, each 0..40 mm from the centre (kinematic in rpd) -->
  <joint name="jaw_left" type="prismatic">
    <parent link="gripper_body"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.05" effort="20"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.0833e-06" ixy="0" ixz="0" iyy="7.7083e-07" iyz="0" izz="3.5417e-07"/>
    </inertial>
  </link>
  <joint name="jaw_right" type="prismatic">
    <parent link="gripper_body"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.05" effort="20"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.0833e-06" ixy="0" ixz="0" iyy="7.7083e-07" iyz="0" izz="3.5417e-07"/>
    </inertial>
  </link>

  <!-- tool centre point: between the jaw pads, 15 mm below the flange face -->
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_body"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>

  <rpd:tool link="tcp"/>
  <rpd:gripper jaw_joints="jaw_left jaw_right" max_width="0.08" min_width="0" speed="0.1"
               counts_offset="445" counts_per_metre="56175" closing_axis="0 1 0"
               finger_length="0.03" finger_depth="0.02"/>
  <rpd:ik solver="closed_form"/>
  <!-- home: shoulder right, elbow up, wrist bent so that the tool points down over the work area
       in front of the robot (tool at about (0.25, 0.19, 0.55) m); IK searches from rest start here,
       so execution's solutions stay on this branch -->
  <rpd:home q="0.8 0.5 -1.8 0 1.3 0"/>
</robot>
