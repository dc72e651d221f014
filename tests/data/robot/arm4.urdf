<?xml version="1.0"?>
<!-- A 4-DoF test arm (waist, lift, two pitch joints) unlike the PUMA: a prismatic joint, a fixed joint
     in the middle of the chain, rotated joint frames and inertial frames, a skew joint axis.
     Written for rpd's tests (forward kinematics vs Simbody, numeric IK, moves). -->
<robot name="arm4">
  <link name="base"/>
  <joint name="waist" type="revolute">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" velocity="2.0" effort="20"/>
    <dynamics damping="0.02"/>
  </joint>
  <link name="column">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="column_top" type="fixed">
    <parent link="column"/>
    <child link="column_head"/>
    <origin xyz="0.02 0 0.15" rpy="0.1 -0.2 0.3"/>
  </joint>
  <link name="column_head">
    <inertial>
      <origin xyz="0.01 0.0 0.02" rpy="0.2 0.1 0.0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0.00001" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="lift" type="prismatic">
    <parent link="column_head"/>
    <child link="carriage"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.15" velocity="0.3" effort="100"/>
    <dynamics damping="1.0"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0.3 0.2 0.1"/>
      <mass value="1.2"/>
      <inertia ixx="0.0008" ixy="0.00005" ixz="-0.00002" iyy="0.006" iyz="0.00001" izz="0.006"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="carriage"/>
    <child link="upper"/>
    <origin xyz="0.25 0 0" rpy="1.5707963267948966 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" velocity="2.0" effort="10"/>
    <dynamics damping="0.01"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0021" iyz="0" izz="0.0021"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="upper"/>
    <child link="hand"/>
    <origin xyz="0.2 0 0" rpy="0.3 0.4 -0.5"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" velocity="3.0" effort="5"/>
    <dynamics damping="0.005"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.03 0 0.01" rpy="0 0.5 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00008" iyz="0" izz="0.00008"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="hand"/>
    <child link="tool0"/>
    <origin xyz="0.05 0.01 0.02" rpy="0.2 0.1 0"/>
  </joint>
  <link name="tool0"/>
  <!-- home: the lift at mid-stroke, the other joints at zero -->
  <rpd:home q="0 0.075 0 0"/>
</robot>
