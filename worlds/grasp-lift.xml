<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1, grasping and lifting the four test objects: the world of the scenarios
     scenarios/grasp-lift-*.xml (one scenario per object, all in this world). The rig of
     worlds/default.xml (PA10-6C at the origin, the Shadow Hand on its flange, the work table
     35 cm in front of it along +z), at the thesis's settings of 7.3 (1/500 s, 80 solver
     iterations). Units: cm, g, degrees, seconds; y is up.

     LAYOUT. The objects stand on the foam plate (top at y 72, x -30..30, z 35..85) on an arc
     about the arm's base, each where the hand reaches it with S1 turned to it: the small block
     at S1 = -27 degrees, the cube at -9, the large block at +9 and the long cylinder at +22.
     They are 18 to 24 cm apart, so that grasping one disturbs no other. The blocks and the cube
     are turned by their S1 angle about y, so that their faces are square to the hand. The long
     cylinder stands upright: lying on a flat box it rolls off in JBullet (see
     worlds/default.xml).

     WHERE EACH OBJECT IS. Each position is the point of the palm frame (hand/palm's prototype
     frame: origin at WRJ1, +y to the fingertips, +x to the thumb, +z out of the palm) where
     the grasp of its scenario wants the object, carried into the world by the forward
     kinematics of the arm pose that the scenario drives to (the hand horizontal, S2 + E1 + H1 =
     90, H1 22 cm out from the base's axis):
       cube          palm (4.3, 9.5, 4.5), palm down, H1 at y 79.5
       block-small   palm (4.7, 9.49, 3.8), palm down, H1 at y 79.3
       block-large   palm (4.5, 8.68, 5.3), palm down, H1 at y 82.3
       long-cylinder palm (0, 7.8, 3.0), palm turned to face it (H2 = 90, thumb up), H1 at
                     y 87, the height of its centre of mass
     so that the grasp closes without pushing the object before the fingers hold it.

     START. The arm starts with every hand joint at 0 (fingers straight, thumb in the palm's
     plane) and the hand horizontal, palm down, 26 cm above the table's middle (S1 = 0, H1 22 cm
     out from the base's axis at y 100): above every object, touching none. Each scenario
     first turns S1 to its object and lowers the hand to 6 cm above its grasp height
     (pre-grasp), as the thesis "first moved the hand into a suitable position". -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>80</iterations>
    <camera>
      <position>35 125 125</position>
      <target>0 82 50</target>
    </camera>
    <colour prototype="table">0.55 0.55 0.6</colour>
    <colour prototype="table-foam">0.92 0.92 0.88</colour>
    <colour prototype="cube">0.85 0.65 0.35</colour>
    <colour prototype="cylinder-block-small">0.8 0.55 0.3</colour>
    <colour prototype="cylinder-block-large">0.75 0.5 0.25</colour>
    <colour prototype="long-cylinder">0.9 0.7 0.45</colour>
  </config>

  <include file="../models/environment/room.xml"/>
  <include file="../models/environment/table.xml"/>
  <include file="../models/objects/library.xml"/>
  <include file="../models/pa10/pa10.xml"/>
  <include file="../models/shadowhand/shadowhand.xml"/>

  <instance name="floor" prototype="floor"/>
  <instance name="arm" prototype="pa10"/>
  <instance name="hand" prototype="shadowhand">
    <connectTo name="mount" connector="flange">arm</connectTo>
  </instance>

  <!-- table top at 72 cm; its foam plate spans x -30..30, z 35..85 -->
  <instance name="table" prototype="table">
    <position>0 72 70</position>
  </instance>
  <!-- 4.8 x 4.8 cm, 5 cm tall, 20 g: centre 2.5 cm above the table -->
  <instance name="block-small" prototype="cylinder-block-small">
    <position>-24.50 74.5 58.44</position>
    <rotationaxis>0 1 0 -27</rotationaxis>
  </instance>
  <!-- 4 cm edge, 20 g -->
  <instance name="cube" prototype="cube">
    <position>-5.64 74 63.09</position>
    <rotationaxis>0 1 0 -9</rotationaxis>
  </instance>
  <!-- 4.4 x 4.4 cm, 8 cm tall, 100 g -->
  <instance name="block-large" prototype="cylinder-block-large">
    <position>14.20 76 60.91</position>
    <rotationaxis>0 1 0 9</rotationaxis>
  </instance>
  <!-- 30 cm long, 2 cm thick, 50 g, upright: centre 15 cm above the table -->
  <instance name="long-cylinder" prototype="long-cylinder">
    <position>26.75 87 55.53</position>
  </instance>

  <!-- the start pose: hand horizontal, palm down, H1 22 cm out at y 100 -->
  <pose>
    <joint name="arm/S2" initial="-23.20"/>
    <joint name="arm/E1" initial="79.06"/>
    <joint name="arm/H1" initial="34.14"/>
  </pose>
</world>
