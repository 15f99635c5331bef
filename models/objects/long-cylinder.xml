<?xml version="1.0" encoding="UTF-8"?>
<!-- Cylinder 30 cm long, radius 1 cm, 50 g (thesis 6.5), along its local y axis. -->
<prototype name="long-cylinder">
  <geometry type="cylinder">
    <radius>1</radius>
    <length>30</length>
    <mass>50</mass>
  </geometry>
  <friction>0.5</friction>
</prototype>
