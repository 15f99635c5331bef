<?xml version="1.0" encoding="UTF-8"?>
<!-- Test stand-in for worlds/grasp-fig7.7.xml, to test the grasp-slip measurement: the Shadow
     Hand alone and static (no arm, so the arm-moving series is not run), and the "object" at
     rest on a static shelf 15 cm in front of the palm, touching nothing else: it must not
     move. -->
<world>
  <config><timestep>0.002</timestep><iterations>80</iterations></config>
  <include file="../../../../models/shadowhand/shadowhand.xml"/>
  <prototype name="shelf" static="true">
    <geometry type="box"><size>10 1 10</size></geometry>
    <friction>0.8</friction>
  </prototype>
  <prototype name="block">
    <geometry type="box"><size>2 2 2</size><mass>20</mass></geometry>
    <friction>0.8</friction>
  </prototype>
  <instance name="hand" prototype="shadowhand" static="true"/>
  <instance name="shelf" prototype="shelf"><position>0 20 15</position></instance>
  <instance name="object" prototype="block"><position>0 21.5 15</position></instance>
</world>
