<?xml version="1.0" encoding="UTF-8"?>
<!-- The PA10-6C mounted on a wall (thesis 1.3: wall and ceiling mounting are being considered),
     with the Shadow Hand on its flange; every joint at 0 and held. Same models as
     default.xml; only the arm's base pose differs. Units: cm, g, degrees, s; y is up. -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>200</iterations>
    <camera><position>200 160 160</position><target>120 120 0</target></camera>
  </config>
  <include file="../models/environment/room.xml"/>
  <include file="../models/pa10/pa10.xml"/>
  <include file="../models/shadowhand/shadowhand.xml"/>

  <instance name="floor" prototype="floor"/>
  <!-- the wall face at x = 0 facing +x; the arm base on it 120 cm above the floor, its +y turned onto +x (-90 deg about z) -->
  <instance name="wall" prototype="wall"><position>0 150 0</position></instance>
  <instance name="arm" prototype="pa10">
    <position>0 120 0</position>
    <rotationaxis>0 0 1 -90</rotationaxis>
  </instance>
  <instance name="hand" prototype="shadowhand">
    <connectTo name="mount" connector="flange">arm</connectTo>
  </instance>
</world>
