<?xml version="1.0" encoding="UTF-8"?>
<!-- The PA10-6C mounted hanging from the ceiling (thesis 1.3: wall and ceiling mounting are being considered),
     with the Shadow Hand on its flange; every joint at 0 and held. Same models as
     default.xml; only the arm's base pose differs. Units: cm, g, degrees, s; y is up. -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>200</iterations>
    <camera><position>100 80 160</position><target>0 100 0</target></camera>
  </config>
  <include file="../models/environment/room.xml"/>
  <include file="../models/pa10/pa10.xml"/>
  <include file="../models/shadowhand/shadowhand.xml"/>

  <instance name="floor" prototype="floor"/>
  <!-- the ceiling 250 cm above the floor; the arm hangs from it, its +y turned onto -y (180 deg about x, so its forward +z becomes -z) -->
  <instance name="ceiling" prototype="ceiling"><position>0 250 0</position></instance>
  <instance name="arm" prototype="pa10">
    <position>0 250 0</position>
    <rotationaxis>1 0 0 180</rotationaxis>
  </instance>
  <instance name="hand" prototype="shadowhand">
    <connectTo name="mount" connector="flange">arm</connectTo>
  </instance>
</world>
