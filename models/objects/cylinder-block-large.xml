<?xml version="1.0" encoding="UTF-8"?>
<!-- Larger block of four cylinders, diameter 2.2 cm, length 8 cm, 100 g in total (thesis 6.5),
     standing upright in a 2 x 2 square. Origin at the block's centre. -->
<prototype name="cylinder-block-large">
  <geometry type="cylinder"><radius>1.1</radius><length>8</length><mass>25</mass><position>-1.1 0 -1.1</position></geometry>
  <geometry type="cylinder"><radius>1.1</radius><length>8</length><mass>25</mass><position>1.1 0 -1.1</position></geometry>
  <geometry type="cylinder"><radius>1.1</radius><length>8</length><mass>25</mass><position>-1.1 0 1.1</position></geometry>
  <geometry type="cylinder"><radius>1.1</radius><length>8</length><mass>25</mass><position>1.1 0 1.1</position></geometry>
  <friction>0.5</friction>
</prototype>
