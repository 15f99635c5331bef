<?xml version="1.0" encoding="UTF-8"?>
<!-- The world of the in-hand rotation (thesis 7.3.3; scenarios/rotate-in-hand.xml): the default
     rig (worlds/default.xml: the PA10-6C on the floor, the Shadow Hand on its flange) with the
     arm's elbow E1 at -90 deg, so that the forearm is horizontal, the fingers point to -z and the
     palm faces up (+y): gravity keeps the object in the hand. The 4 cm wooden cube (20 g) rests
     on the proximal phalanges of FF, MF and RF just beyond the knuckles, and the thumb is poised
     above the palm behind it (THJ5 15, THJ4 62, THJ2 40, THJ1 60 deg; its tip about 1 cm behind
     the cube's rear face), ready to grasp it with the middle finger. Every other joint starts at
     0 deg; all targets hold the start pose until the scenario moves them.

     Palm frame (the palm prototype's: origin at WRJ1, +x to the thumb, +y along the fingers,
     +z out of the palm) in this pose: world = (x, 77.7 + z, -79.7 - y). The palm's face is at
     palm z = 1.1, the proximal phalanges' at z = 0.9, the knuckles at palm y = 9.5 (MF 9.9).
     The cube's centre is at palm (0.6, 11.6, 2.92): 0.02 cm above the phalanges, its rear face
     at y = 9.6, spanning x -1.4 .. 2.6 (over RF's, MF's and the edge of FF's phalanx).
     No table: a dropped cube falls to the floor, 80 cm below. Units: cm, g, degrees, s; y is up. -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>80</iterations>
    <camera>
      <position>14 96 -78</position>
      <target>0.5 81 -91</target>
    </camera>
    <colour prototype="cube">0.85 0.65 0.35</colour>
  </config>

  <include file="../models/environment/room.xml"/>
  <include file="../models/objects/library.xml"/>
  <include file="../models/pa10/pa10.xml"/>
  <include file="../models/shadowhand/shadowhand.xml"/>

  <instance name="floor" prototype="floor"/>
  <instance name="arm" prototype="pa10"/>
  <instance name="hand" prototype="shadowhand">
    <connectTo name="mount" connector="flange">arm</connectTo>
  </instance>

  <!-- palm (0.6, 11.6, 2.92), see above -->
  <instance name="cube" prototype="cube">
    <position>0.6 80.62 -91.3</position>
  </instance>

  <pose>
    <!-- the forearm horizontal, the palm up -->
    <joint name="arm/E1" initial="-90"/>
    <!-- the thumb above the palm, its tip behind the cube -->
    <joint name="hand/THJ5" initial="15"/>
    <joint name="hand/th/J4" initial="62"/>
    <joint name="hand/th/J2" initial="40"/>
    <joint name="hand/th/J1" initial="60"/>
  </pose>
</world>
