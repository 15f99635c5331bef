<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1: grasp the small block of four cylinders (4.8 x 4.8 x 5 cm, 20 g), lift it
     and hold it 10 s. World worlds/grasp-lift.xml.

     THE GRASP: the lateral pinch of grasp-lift-cube.xml: the thumb presses the block against
     the side of a downward fist of the middle and ring fingers (J3 90, J0 180); the first
     finger stays straight, 0.4 cm over the block's top. Against a fist of the first and middle
     fingers (tried first) the thumb has to reach 9 cm across the palm for this block, where it
     only touches the flank of the block's corner cylinder and pushes the block out towards the
     fingertips: it dropped during the lift. One finger further from the thumb, the thumb's pad
     presses the middle of the block's face.

     Arm poses: the palm placed by inverse kinematics (moveTo / moveBy), the hand horizontal, palm down, H1 22 cm out from the base's axis; heights of H1
     in the comments. At the grasp height the hand's forearm (6.75 cm radius) passes 0.55 cm
     above the table. -->
<scenario world="../worlds/grasp-lift.xml">
  <description>Turn to the small block, curl the middle and ring fingers into a downward fist
    beside it, lower the hand, press the block with the thumb against the side of the fist,
    lift it 10 cm and hold it 10 s. Pass: its centre of mass ends at least 5 cm higher than on
    the table (its bottom at least 5 cm above the table), and it moved at most 1.5 cm in the
    palm's frame during the hold: under a third of the block's width, still between thumb and
    fist; creeping that fast it would drop within a minute. Measured: about 10.0 cm and
    0.06 cm (quick: 10.1 cm and 0.05 cm).</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- approach (the palm in the object's frame, facing down; the arm turns S1 to it):
       the palm straight to the block, the hand down to 6 cm above the grasp height (H1 at y 85.3);
       MF and RF curl into the fist, the thumb opens beside the block (pad 1.5 cm off its face) -->
  <moveTo body="hand/palm" duration="2" frame="block-small" position="-4.7 9.8 -9.5"
      rotation="1 0 0 90">
    <target joint="THJ5" angle="-25"/>
    <target joint="THJ4" angle="15"/>
    <target joint="THJ2" angle="-5"/>
    <target joint="THJ1" angle="35"/>
    <target joint="MFJ3" angle="90"/>
    <target joint="MFJ0" angle="180"/>
    <target joint="RFJ3" angle="90"/>
    <target joint="RFJ0" angle="180"/>
  </moveTo>
  <!-- down 6 cm, a straight line (H1 at y 79.3): the block 0.3 cm beside the fist, its top 0.2 cm below the
       palm's surface -->
  <moveBy body="hand/palm" duration="1.5" position="0 -6 0"/>
  <!-- close slowly: the thumb's pad comes onto the block's face (contact at about THJ5 -5,
       THJ4 20, THJ2 5, THJ1 50) and pushes the block 0.3 cm against the fist; the targets lie a
       quarter of the closing motion beyond, so the thumb squeezes -->
  <move duration="2">
    <target joint="THJ5" angle="0"/>
    <target joint="THJ4" angle="21"/>
    <target joint="THJ2" angle="7.5"/>
    <target joint="THJ1" angle="54"/>
  </move>
  <!-- lift 10 cm straight up (H1 at y 89.3) -->
  <moveBy body="hand/palm" duration="2" position="0 10 0"/>
  <mark name="grasped"/>
  <wait duration="10" quick="3"/>

  <expect>
    <lifted body="block-small" min="5"/>
    <held body="block-small" by="hand/palm" since="grasped" maxMove="1.5"/>
  </expect>
</scenario>
