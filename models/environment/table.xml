<?xml version="1.0" encoding="UTF-8"?>
<!-- The work table of the thesis's lab (thesis 3.4): a rigid wooden table, 120 x 80 cm, whose
     working area in reach of the hand is a polystyrene foam plate instead of wood, so that the
     hand is not damaged when it hits the table. Static; the table top is at the height of the
     prototype origin (place the instance at y = 72 for a 72 cm table). Sizes in cm.

     Include this library. The frame (top boards around the foam, legs) is "table"'s own body; the foam plate is the
     nested static instance "foam" (prototype table-foam), 60 x 4 x 50 cm, its top flush with
     the boards, centred 10 cm towards -z from the table's centre (the side facing the arm when
     the table stands in front of it along +z).

     What is modelled of the foam and what is not: JBullet 1.0.3 has no per-body contact
     stiffness or damping, so the foam cannot be made to give way; objects and fingers meet it
     as a rigid surface. It differs from the wood only by its material: friction 0.9 against
     the wood's 0.5 (foam is grippy), restitution 0 (it does not bounce). Deformation, and the
     energy a soft plate absorbs in an impact, are not modelled. -->
<library>
<prototype name="table" static="true">
  <!-- top boards, 4 cm thick, around the 60 x 50 cm opening (x -30..30, z -35..15) -->
  <geometry type="box"><size>120 4 25</size><position>0 -2 27.5</position></geometry>
  <geometry type="box"><size>120 4 5</size><position>0 -2 -37.5</position></geometry>
  <geometry type="box"><size>30 4 50</size><position>-45 -2 -10</position></geometry>
  <geometry type="box"><size>30 4 50</size><position>45 -2 -10</position></geometry>
  <!-- four legs -->
  <geometry type="box"><size>5 68 5</size><position>-55 -38 -35</position></geometry>
  <geometry type="box"><size>5 68 5</size><position>55 -38 -35</position></geometry>
  <geometry type="box"><size>5 68 5</size><position>-55 -38 35</position></geometry>
  <geometry type="box"><size>5 68 5</size><position>55 -38 35</position></geometry>
  <friction>0.5</friction>
  <restitution>0</restitution>
  <instance name="foam" prototype="table-foam">
    <position>0 0 -10</position>
  </instance>
</prototype>

<!-- The polystyrene foam plate of the working area, 60 x 4 x 50 cm; its top at y = 0. -->
<prototype name="table-foam" static="true">
  <geometry type="box"><size>60 4 50</size><position>0 -2 0</position></geometry>
  <friction>0.9</friction>
  <restitution>0</restitution>
</prototype>
</library>
