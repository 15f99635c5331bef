<?xml version="1.0" encoding="UTF-8"?>
<!-- The contact world of the speed measurement (thesis 7.1.1, fig. 7.2): the default world
     (worlds/default.xml: the PA10 upright, the Shadow Hand on its flange, the table with the
     test objects) with an object held fixed in front of the hand that all five fingertips
     touch, each with about four contact points (20 in all). The object is static ("held
     fixed"; the thesis draws it invisible): five plates, each lying 0.1 mm inside one
     fingertip's pad (the straight FF, MF, RF and LF pads face +z; the thumb's, at THJ5 = 0,
     faces the fingers). Every joint is at 0 and held, so the fingers
     press the object with their controllers. The hand's position: the flange at 131.7 cm.
     `graspsim bench` uses this world (its contact-world option). Units: cm, g, degrees, s; y is up. -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>80</iterations>
    <camera>
      <position>60 175 95</position>
      <target>0 155 5</target>
    </camera>
    <colour prototype="table">0.55 0.55 0.6</colour>
    <colour prototype="table-foam">0.92 0.92 0.88</colour>
    <colour prototype="cube">0.85 0.65 0.35</colour>
    <colour prototype="cylinder-block-small">0.8 0.55 0.3</colour>
    <colour prototype="cylinder-block-large">0.75 0.5 0.25</colour>
    <colour prototype="long-cylinder">0.9 0.7 0.45</colour>
    <colour prototype="plate-with-hole">0.6 0.4 0.2</colour>
    <colour prototype="contact-object">0.5 0.7 0.9</colour>
  </config>

  <include file="../models/environment/room.xml"/>
  <include file="../models/environment/table.xml"/>
  <include file="../models/objects/library.xml"/>
  <include file="../models/pa10/pa10.xml"/>
  <include file="../models/shadowhand/shadowhand.xml"/>

  <!-- the object the fingers touch, in the hand's frame (the instance sits at the mounting
       plate); the thumb face was computed from the thumb distal's pose at THJ5..THJ1 = 0 -->
  <!-- the object the fingers touch, in the hand's frame (the instance sits at the mounting
       plate). The fingertip meshes are polygonal: the pad's first facet beside its ridge (x 0
       to 0.22, y 0.1 to 1.75 in the distal frame; the thumb's x 0 to 0.246, y 0.1 to 1.8) is
       flat and tilted 6.63 deg (thumb 6.72 deg) about the finger's axis, and so is its mirror
       image. Two 1 cm plates per finger lie on these two facets, 0.1 mm inside them, like a
       roof over the ridge, so that each finger touches at about four points (one plate on the
       ridge touches along a line, at two points, which is what JBullet keeps).
       Plate centres: the facet's plane through (0, y, 0.8) (thumb 0.9) moved 0.49 cm along
       its normal (sin, 0, cos of the tilt), in the distal frame at all joints 0, then in the
       hand frame; the thumb's pose was computed from the thumb distal's pose. -->
  <prototype name="contact-object" static="true">
    <!-- FF (two plates): J1 at x 3.3, y 41.2 -->
    <geometry type="box"><size>1.6 1.2 1.0</size><position>3.35654 42.100 2.28673</position>
      <rotationaxis>0 1 0 6.626</rotationaxis></geometry>
    <geometry type="box"><size>1.6 1.2 1.0</size><position>3.24346 42.100 2.28673</position>
      <rotationaxis>0 1 0 -6.626</rotationaxis></geometry>
    <!-- MF: J1 at x 1.1, y 41.6 -->
    <geometry type="box"><size>1.6 1.2 1.0</size><position>1.15654 42.500 2.28673</position>
      <rotationaxis>0 1 0 6.626</rotationaxis></geometry>
    <geometry type="box"><size>1.6 1.2 1.0</size><position>1.04346 42.500 2.28673</position>
      <rotationaxis>0 1 0 -6.626</rotationaxis></geometry>
    <!-- RF: J1 at x -1.1, y 41.2 -->
    <geometry type="box"><size>1.6 1.2 1.0</size><position>-1.04346 42.100 2.28673</position>
      <rotationaxis>0 1 0 6.626</rotationaxis></geometry>
    <geometry type="box"><size>1.6 1.2 1.0</size><position>-1.15654 42.100 2.28673</position>
      <rotationaxis>0 1 0 -6.626</rotationaxis></geometry>
    <!-- LF: J1 at x -3.3, y 40.35 -->
    <geometry type="box"><size>1.6 1.2 1.0</size><position>-3.24346 41.250 2.28673</position>
      <rotationaxis>0 1 0 6.626</rotationaxis></geometry>
    <geometry type="box"><size>1.6 1.2 1.0</size><position>-3.35654 41.250 2.28673</position>
      <rotationaxis>0 1 0 -6.626</rotationaxis></geometry>
    <!-- TH: distal frame (+-0.05732, 1.1, 1.38663) turned +-6.718 deg about its y -->
    <geometry type="box"><size>1.6 1.8 1.0</size><position>8.1471 34.3081 1.9073</position>
      <rotationaxis>-0.351508 -0.848615 -0.395342 92.6707</rotationaxis></geometry>
    <geometry type="box"><size>1.6 1.8 1.0</size><position>8.1471 34.3081 1.7927</position>
      <rotationaxis>-0.362286 -0.874637 -0.322117 104.2585</rotationaxis></geometry>
    <friction>0.5</friction>
  </prototype>

  <instance name="floor" prototype="floor"/>
  <instance name="object" prototype="contact-object">
    <position>0 131.7 0</position>
  </instance>
  <instance name="arm" prototype="pa10"/>
  <instance name="hand" prototype="shadowhand">
    <connectTo name="mount" connector="flange">arm</connectTo>
  </instance>

  <!-- table top at 72 cm; its foam plate spans x -30..30, z 35..85 -->
  <instance name="table" prototype="table">
    <position>0 72 70</position>
  </instance>
  <instance name="cube" prototype="cube">
    <position>-16 74 45</position>
  </instance>
  <instance name="block-small" prototype="cylinder-block-small">
    <position>-6 74.5 45</position>
  </instance>
  <instance name="block-large" prototype="cylinder-block-large">
    <position>5 76 45</position>
  </instance>
  <!-- standing upright: a cylinder lying on a flat box rolls off in JBullet (its line contact
       gives uneven contact points) -->
  <instance name="long-cylinder" prototype="long-cylinder">
    <position>18 87 45</position>
  </instance>
  <instance name="plate" prototype="plate-with-hole">
    <position>0 82 72</position>
  </instance>
</world>
