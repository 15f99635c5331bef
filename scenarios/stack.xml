<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.2 (fig. 7.15): put the cube onto the small block of four cylinders. The palm is
     moved on straight lines by inverse kinematics (moveBy): it stays horizontal, facing down,
     its frame's origin (WRJ1) at z = 46.45 cm until it moves over the block, at the height
     given in each comment. -->
<scenario world="../worlds/stack.xml">
  <description>Pinch the cube from above between the thumb and the first and middle fingers, lift
    it 9 cm, turn the arm over the small cylinder block, set the cube down on it, open the hand
    and take it away.</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- down 5 cm to the grasp height (palm origin at y 82): the thumb behind the cube -->
  <moveBy body="hand/palm" duration="1.0" position="0 -5 0"/>
  <!-- close the first and middle fingers onto the cube's front face: they push it against the
       thumb (the cube slides about 1.5 cm on the foam) -->
  <move duration="1.0">
    <target joint="FFJ3" angle="75"/>
    <target joint="MFJ3" angle="75"/>
    <target joint="FFJ0" angle="30"/>
    <target joint="MFJ0" angle="30"/>
  </move>
  <wait duration="0.5"/>
  <!-- lift 10 cm: palm origin to y 92 -->
  <moveBy body="hand/palm" duration="1.5" position="0 10 0"/>
  <!-- move over the block: the palm on a straight line 15.9 cm towards -x and 2.8 cm towards
       the arm, turning 20 degrees about the vertical (where S1 at -20 degrees puts it) -->
  <moveBy body="hand/palm" duration="1.5" position="-15.89 0 -2.80" rotation="0 1 0 -20"/>
  <!-- set it down 4 cm: palm origin to y 88, the cube's lower edge presses on the block -->
  <moveBy body="hand/palm" duration="1.0" position="0 -4 0"/>
  <!-- relax the grip: targets to where the joints are held (the squeeze pushes THJ4 to about
       72, the fingers' J0 stop at about 17 and 21), so that nothing springs back when the hand
       opens and pushes the cube off the block -->
  <move duration="0.3">
    <target joint="THJ4" angle="70"/>
    <target joint="FFJ0" angle="17"/>
    <target joint="MFJ0" angle="21"/>
  </move>
  <!-- open: the fingers lift off the front face, the thumb turns away from the rear face -->
  <move duration="0.8">
    <target joint="FFJ3" angle="30"/>
    <target joint="MFJ3" angle="30"/>
    <target joint="FFJ0" angle="0"/>
    <target joint="MFJ0" angle="0"/>
    <target joint="THJ5" angle="-30"/>
  </move>
  <!-- take the hand away: 7 cm up, palm origin to y 95 -->
  <moveBy body="hand/palm" duration="1.0" position="0 7 0"/>
  <wait duration="3" quick="1"/>

  <expect>
    <restsOn body="cube" on="block-small" maxSpeed="1"/>
  </expect>
</scenario>
