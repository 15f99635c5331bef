<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's test objects (thesis 6.5, 7.3), one prototype file each. -->
<library>
  <prototype file="cube.xml"/>
  <prototype file="cylinder-block-small.xml"/>
  <prototype file="cylinder-block-large.xml"/>
  <prototype file="long-cylinder.xml"/>
  <prototype file="plate-with-hole.xml"/>
</library>
