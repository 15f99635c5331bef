<?xml version="1.0" encoding="UTF-8"?>
<!-- The Shadow Dexterous Hand C5M (right hand) with one tactile sensor per fingertip. Include
     this library and make an instance of "shadowhand" named "hand" (the Robot layer expects
     that name); connect it to a fixed connector such as the PA10's flange, or place it with
     <position>/<rotationaxis> and static="true" for a hand on its own.
     shadowhand-tactile34.xml is the same hand with 34-taxel fingertip arrays. -->
<library>
  <include file="hand.xml"/>
  <include file="finger.xml"/>
  <include file="thumb.xml"/>
  <include file="fingertips.xml"/>
</library>
