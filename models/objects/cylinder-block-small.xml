<?xml version="1.0" encoding="UTF-8"?>
<!-- Block of four joined cylinders, radius 1.2 cm, length 5 cm, 20 g in total (thesis 6.5),
     standing upright in a 2 x 2 square. Origin at the block's centre. -->
<prototype name="cylinder-block-small">
  <geometry type="cylinder"><radius>1.2</radius><length>5</length><mass>5</mass><position>-1.2 0 -1.2</position></geometry>
  <geometry type="cylinder"><radius>1.2</radius><length>5</length><mass>5</mass><position>1.2 0 -1.2</position></geometry>
  <geometry type="cylinder"><radius>1.2</radius><length>5</length><mass>5</mass><position>-1.2 0 1.2</position></geometry>
  <geometry type="cylinder"><radius>1.2</radius><length>5</length><mass>5</mass><position>1.2 0 1.2</position></geometry>
  <friction>0.5</friction>
</prototype>
