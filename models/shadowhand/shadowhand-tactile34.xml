<?xml version="1.0" encoding="UTF-8"?>
<!-- The Shadow Hand with the planned fingertip sensors of 34 taxels each (thesis 3.1, [Sha08]):
     the same prototypes as shadowhand.xml, but the distal phalanges from
     fingertips-tactile34.xml (same prototype names, sensor "touch" of type tactilearray). -->
<library>
  <include file="hand.xml"/>
  <include file="finger.xml"/>
  <include file="thumb.xml"/>
  <include file="fingertips-tactile34.xml"/>
</library>
