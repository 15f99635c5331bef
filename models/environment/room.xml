<?xml version="1.0" encoding="UTF-8"?>
<!-- The lab around the rig: a floor, a wall and a ceiling to mount the PA10 on (thesis 1.3:
     wall and ceiling mounting are being considered). All static; sizes in cm.
       floor:   400 x 2 x 400, its top face at the origin (y = 0)
       wall:    2 x 300 x 400 (a wall in the y-z plane), its face at the origin, facing +x
       ceiling: 400 x 2 x 400, its lower face at the origin, facing -y -->
<library>
  <prototype name="floor" static="true">
    <geometry type="box"><size>400 2 400</size><position>0 -1 0</position></geometry>
    <friction>0.6</friction>
  </prototype>
  <prototype name="wall" static="true">
    <geometry type="box"><size>2 300 400</size><position>-1 0 0</position></geometry>
    <friction>0.6</friction>
  </prototype>
  <prototype name="ceiling" static="true">
    <geometry type="box"><size>400 2 400</size><position>0 1 0</position></geometry>
    <friction>0.6</friction>
  </prototype>
</library>
