<?xml version="1.0" encoding="UTF-8"?>
<!-- The distal phalanges of the Shadow Hand with one tactile sensor each (thesis 3.1: the C5M
     has one tactile sensor per fingertip). Frames as in hand.xml: origin at J1, +y to the
     fingertip (26 mm for FF/MF/RF/LF, 27.5 mm for the thumb, URDF *tip), +z the pad side.
     Shapes: the fingertip meshes of meshes/ (convex, so the collision shape is their hull);
     masses from the URDF (12 g, thumb 16 g).

     Tactile sensor "touch": contact forces on a sphere around the pad, counted along
     direction (0, 0, -1), the direction in which a touch on the pad pushes the finger
     (thesis 4.4.2, 6.3: force x cos(angle to the direction), positive parts only, smoothed
     with f = 0.9, fig. 6.1). The value is in N (smoothed: a steady force F reads 10 F).
     For the planned 34-taxel sensors use fingertips-tactile34.xml instead of this file. -->
<library>
  <prototype name="shadowhand-distal">
    <geometry type="mesh">
      <file>meshes/distal.obj</file><mass>12</mass>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <sensor type="tactile" name="touch">
      <direction>0 0 -1</direction>
      <sphere><center>0 1.6 0.8</center><radius>1.0</radius></sphere>
      <smoothing>0.9</smoothing>
    </sensor>
  </prototype>

  <prototype name="shadowhand-thdistal">
    <geometry type="mesh">
      <file>meshes/thdistal.obj</file><mass>16</mass>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <sensor type="tactile" name="touch">
      <direction>0 0 -1</direction>
      <sphere><center>0 1.7 0.9</center><radius>1.1</radius></sphere>
      <smoothing>0.9</smoothing>
    </sensor>
  </prototype>
</library>
