<?xml version="1.0" encoding="UTF-8"?>
<!-- Test world: the Shadow Hand alone, its forearm fixed upright (static) with the mounting
     plate at the origin; a static block 4 mm in front of the first finger's distal pad, for
     blocking tests. -->
<world>
  <config><timestep>0.002</timestep><iterations>80</iterations></config>
  <include file="../../../models/shadowhand/shadowhand.xml"/>
  <prototype name="stop" static="true">
    <geometry type="box"><size>1.6 1.2 1.0</size></geometry>
    <friction>0.5</friction>
  </prototype>
  <instance name="hand" prototype="shadowhand" static="true"/>
  <instance name="stop" prototype="stop">
    <position>3.3 42.5 2.4</position>
  </instance>
</world>
