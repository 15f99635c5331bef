<?xml version="1.0" encoding="UTF-8"?>
<!-- Upright plate, 20 x 20 x 1 cm, with a square hole of 5 cm edge at its centre (thesis 7.3.4),
     built from four boxes. It stands in the x-y plane; the hole runs along z. Origin at the
     hole's centre; static (fixed to the table). -->
<prototype name="plate-with-hole" static="true">
  <geometry type="box"><size>20 7.5 1</size><position>0 6.25 0</position></geometry>
  <geometry type="box"><size>20 7.5 1</size><position>0 -6.25 0</position></geometry>
  <geometry type="box"><size>7.5 5 1</size><position>-6.25 0 0</position></geometry>
  <geometry type="box"><size>7.5 5 1</size><position>6.25 0 0</position></geometry>
  <friction>0.5</friction>
</prototype>
