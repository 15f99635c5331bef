<?xml version="1.0"?>
<!-- Every URDF element graspsim reads, with known values (tests/org/graspsim/urdf/UrdfReaderTest):
     base (2 kg box, inertial origin 0.1 0 0 rotated by yaw pi/2), a revolute arm link on a
     joint at (0, 0, 1) with rpy (pi/2, 0, pi/2), a continuous wheel, a prismatic slider with a
     mimic of the arm joint, a fixed massless flange merged into the slider, and an STL and a
     Collada mesh through package:// and a relative path. -->
<robot name="every">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <visual><geometry><box size="0.2 0.05 0.05"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.05 0.05"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.02" length="0.5"/></geometry></collision>
    <collision><geometry><mesh filename="package://every_pkg/meshes/box123.stl" scale="0.01 0.01 0.01"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 1" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1.5" effort="40" velocity="2"/>
    <dynamics damping="0.7" friction="0.1"/>
  </joint>
  <link name="wheel">
    <inertial><mass value="0.3"/><inertia ixx="0.0002" iyy="0.0002" izz="0.0003"/></inertial>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="spin" type="continuous">
    <parent link="arm"/><child link="wheel"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
  </joint>
  <link name="slide">
    <inertial><mass value="0.2"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001"/></inertial>
    <collision><geometry><mesh filename="meshes/box_nested.dae"/></geometry></collision>
  </link>
  <joint name="rail" type="prismatic">
    <parent link="arm"/><child link="slide"/><origin xyz="0.1 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
  </joint>
  <link name="twin">
    <inertial><mass value="0.2"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001"/></inertial>
  </link>
  <joint name="twin_joint" type="revolute">
    <parent link="base"/><child link="twin"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="5" velocity="1"/>
    <mimic joint="shoulder" multiplier="-0.5" offset="0.1"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="slide"/><child link="flange"/><origin xyz="0 0 0.05" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="tool">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001"/></inertial>
  </link>
  <joint name="tool_joint" type="revolute">
    <parent link="flange"/><child link="tool"/><origin xyz="0 0 0.02"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <transmission name="t1"><joint name="shoulder"/></transmission>
  <gazebo reference="base"/>
</robot>
