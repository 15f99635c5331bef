<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.2 (fig. 7.15): put the cube onto the small block of four cylinders. The arm
     poses keep S2 + E1 + H1 = 90 degrees (hand horizontal, palm down); each one puts the palm
     frame's origin (WRJ1) at z = 46.45 cm and the height given in its comment. -->
<scenario world="../worlds/stack.xml">
  <description>Pinch the cube from above between the thumb and the first and middle fingers, lift
    it 9 cm, turn the arm over the small cylinder block, set the cube down on it, open the hand
    and take it away.</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- down 5 cm to the grasp height (palm origin at y 82): the thumb behind the cube -->
  <move duration="1.0">
    <target joint="S2" angle="-41.60"/>
    <target joint="E1" angle="110.00"/>
    <target joint="H1" angle="21.60"/>
  </move>
  <!-- close the first and middle fingers onto the cube's front face: they push it against the
       thumb (the cube slides about 1.5 cm on the foam) -->
  <move duration="1.0">
    <target joint="FFJ3" angle="75"/>
    <target joint="MFJ3" angle="75"/>
    <target joint="FFJ0" angle="30"/>
    <target joint="MFJ0" angle="30"/>
  </move>
  <wait duration="0.5"/>
  <!-- lift: palm origin to y 92 -->
  <move duration="1.5">
    <target joint="S2" angle="-35.82"/>
    <target joint="E1" angle="94.70"/>
    <target joint="H1" angle="31.13"/>
  </move>
  <!-- turn the arm about the vertical: the cube swings over the block -->
  <move duration="1.5">
    <target joint="S1" angle="-20"/>
  </move>
  <!-- set it down: palm origin to y 88, the cube's lower edge presses on the block -->
  <move duration="1.0">
    <target joint="S2" angle="-38.33"/>
    <target joint="E1" angle="101.05"/>
    <target joint="H1" angle="27.28"/>
  </move>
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
  <!-- take the hand away: palm origin to y 95 -->
  <move duration="1.0">
    <target joint="S2" angle="-33.77"/>
    <target joint="E1" angle="89.69"/>
    <target joint="H1" angle="34.07"/>
  </move>
  <wait duration="3" quick="1"/>

  <expect>
    <restsOn body="cube" on="block-small" maxSpeed="1"/>
  </expect>
</scenario>
