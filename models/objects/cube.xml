<?xml version="1.0" encoding="UTF-8"?>
<!-- Wooden cube, 4 cm edge, 20 g (thesis 6.5). Origin at its centre. -->
<prototype name="cube">
  <geometry type="box">
    <size>4 4 4</size>
    <mass>20</mass>
  </geometry>
  <friction>0.5</friction>
</prototype>
