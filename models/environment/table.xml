<?xml version="1.0" encoding="UTF-8"?>
<!-- The work table of the thesis's lab (thesis 3.4): a static table whose top is at the height
     of its origin (place the instance at y = 72 for a 72 cm table). Sizes in cm. -->
<prototype name="table" static="true">
  <!-- table top 120 x 4 x 80 cm, its upper face at y = 0 of the prototype -->
  <geometry type="box">
    <size>120 4 80</size>
    <position>0 -2 0</position>
  </geometry>
  <!-- four legs -->
  <geometry type="box"><size>5 68 5</size><position>-55 -38 -35</position></geometry>
  <geometry type="box"><size>5 68 5</size><position>55 -38 -35</position></geometry>
  <geometry type="box"><size>5 68 5</size><position>-55 -38 35</position></geometry>
  <geometry type="box"><size>5 68 5</size><position>55 -38 35</position></geometry>
  <friction>0.6</friction>
</prototype>
