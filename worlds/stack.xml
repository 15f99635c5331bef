<?xml version="1.0" encoding="UTF-8"?>
<!-- Stacking (thesis 7.3.2, fig. 7.15), run by scenarios/stack.xml: the rig of default.xml with
     only the cube and the small cylinder block on the table. The arm starts bent over the table
     (S2 -38.92, E1 102.59, H1 26.33 degrees: S2 + E1 + H1 = 90, so the hand is horizontal,
     pointing away from the arm along +z, its palm facing down; the palm frame's origin at WRJ1 is
     at (0, 87, 46.45) cm). The hand is pre-shaped for a three-finger pinch from above: the thumb
     stands out of the palm (THJ4 60, THJ2 30) so that, lowered by 5 cm, it comes down behind the
     cube's rear face; the first and middle fingers are half bent (J3 40) and close onto its front
     face. The small block stands where the held cube arrives when S1 turns the arm by -20 degrees
     about the vertical. Units: cm, g, degrees, seconds; y is up. -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>80</iterations>
    <camera>
      <position>60 110 100</position>
      <target>0 78 55</target>
    </camera>
    <colour prototype="table">0.55 0.55 0.6</colour>
    <colour prototype="table-foam">0.92 0.92 0.88</colour>
    <colour prototype="cube">0.85 0.65 0.35</colour>
    <colour prototype="cylinder-block-small">0.8 0.55 0.3</colour>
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
  <!-- the start pose: the hand 5 cm above the grasp height, pre-shaped for the pinch -->
  <pose>
    <joint name="arm/S2" initial="-38.92"/>
    <joint name="arm/E1" initial="102.59"/>
    <joint name="arm/H1" initial="26.33"/>
    <joint name="hand/th/J4" initial="60"/>
    <joint name="hand/th/J2" initial="30"/>
    <joint name="hand/ff/J3" initial="40"/>
    <joint name="hand/mf/J3" initial="40"/>
  </pose>

  <!-- table top at 72; its foam plate spans x -30..30, z 35..85 -->
  <instance name="table" prototype="table">
    <position>0 72 70</position>
  </instance>
  <instance name="cube" prototype="cube">
    <position>2.5 74 57.3</position>
  </instance>
  <!-- under the held cube after the S1 turn (its top at 77 cm) -->
  <instance name="block-small" prototype="cylinder-block-small">
    <position>-16.8 74.5 52.7</position>
  </instance>
</world>
