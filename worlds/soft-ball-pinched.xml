<world>
  <!-- issue 19: a soft ball (radius 3 cm, 642 nodes) pinched between two fixed walls 4.4 cm apart,
     no gravity: the walls push its nodes out in the first steps, it bulges along y and z. For the
     viewer: graspsim screenshot with time=2 s draws
     the deformed membrane. -->
  <config><gravity>0 0 0</gravity><timestep>0.004</timestep><engine>bullet3</engine>
    <camera><position>0 14 18</position><target>0 0 0</target></camera>
  </config>
  <prototype name="wall" static="true">
    <geometry type="box"><size>2 8 8</size></geometry>
  </prototype>
  <prototype name="ball">
    <geometry type="softbody"><radius>3</radius><mass>20</mass>
      <soft pressure="0.2" stiffness="1" damping="0.05" iterations="10" subdivisions="3"/>
    </geometry>
    <friction>1</friction>
  </prototype>
  <instance name="left" prototype="wall"><position>-3.6 0 0</position></instance>
  <instance name="right" prototype="wall"><position>3.6 0 0</position></instance>
  <instance name="ball" prototype="ball"/>
</world>
