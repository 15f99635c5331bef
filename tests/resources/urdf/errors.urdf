<?xml version="1.0"?>
<robot name="bad">
  <link name="a"><inertial><mass value="-1"/><inertia ixx="1" iyy="1" izz="1"/></inertial></link>
  <link name="b"/>
  <link name="a"/>
  <joint name="float" type="floating"><parent link="a"/><child link="b"/></joint>
  <joint name="j" type="revolute"><parent link="a"/><child link="c"/></joint>
  <joint name="k" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 zero 0"/></joint>
  <link name="m"><collision><geometry><mesh filename="package://nowhere/x.stl"/></geometry></collision></link>
  <joint name="mm" type="fixed"><parent link="a"/><child link="m"/></joint>
</robot>
