<sweep name="grasp-lift-engines">
  <description>The grasp-lift cube on both engines, the cube's start x moved by -0.5, 0, +0.5 cm.</description>
  <scenario file="../scenarios/grasp-lift-cube.xml"/>
  <parameter path="engine"><values>jbullet bullet3</values></parameter>
  <parameter path="instance[cube].position.x" op="add"><values>-0.5 0 0.5</values></parameter>
</sweep>
