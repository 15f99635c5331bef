<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1: grasp the large block of four cylinders (4.4 x 4.4 x 8 cm, 100 g), lift it
     and hold it 10 s. World worlds/grasp-lift.xml.

     THE GRASP: the lateral pinch of grasp-lift-block-small.xml: the thumb presses the block
     against the side of a downward fist of the middle and ring fingers (J3 90, J0 180); the
     first finger stays straight over the block's top. The block (8 cm) is taller than the
     fist is deep: the fist holds its upper 4 cm, and the thumb presses at the height of its
     centre of mass (5.1 cm under the palm's plane, the centre at 5.3). Five times the cube's
     weight needs about 1 N of squeeze per side at the fingers' friction (0.5 against the
     wood); the thumb's motors give several times that.

     Arm poses: the palm placed by inverse kinematics (moveTo / moveBy), the hand horizontal, palm down, H1 22 cm out from the base's axis; heights of H1
     in the comments. -->
<scenario world="../worlds/grasp-lift.xml">
  <description>Turn to the large block, curl the middle and ring fingers into a downward fist
    beside it, lower the hand, press the block with the thumb against the side of the fist,
    lift it 10 cm and hold it 10 s. Pass: its centre of mass ends at least 5 cm higher than on
    the table (its bottom at least 5 cm above the table), and it moved at most 1.5 cm in the
    palm's frame during the hold: a third of the block's width, still between thumb and fist;
    creeping that fast it would drop within a minute. Measured: about 9.4 cm and 0.23 cm
    (quick: 9.5 cm and 0.07 cm).</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- approach (the palm in the object's frame, facing down; the arm turns S1 to it):
       the palm straight to the block, the hand down to 6 cm above the grasp height (H1 at y 88.3);
       MF and RF curl into the fist, the thumb opens beside the block (pad 1.5 cm off its face) -->
  <moveTo body="hand/palm" duration="2" frame="block-large" position="-4.5 11.3 -8.7"
      rotation="1 0 0 90">
    <target joint="THJ5" angle="-35"/>
    <target joint="THJ4" angle="25"/>
    <target joint="THJ2" angle="15"/>
    <target joint="THJ1" angle="20"/>
    <target joint="MFJ3" angle="90"/>
    <target joint="MFJ0" angle="180"/>
    <target joint="RFJ3" angle="90"/>
    <target joint="RFJ0" angle="180"/>
  </moveTo>
  <!-- down 6 cm, a straight line (H1 at y 82.3): the block 0.3 cm beside the fist, its top 0.2 cm below the
       palm's surface -->
  <moveBy body="hand/palm" duration="1.5" position="0 -6 0"/>
  <!-- close slowly: the thumb's pad comes onto the block's face (contact at about THJ5 -20,
       THJ4 30, THJ2 20, THJ1 40) and pushes the block 0.3 cm against the fist; the targets lie
       a quarter of the closing motion beyond, so the thumb squeezes -->
  <move duration="2">
    <target joint="THJ5" angle="-16"/>
    <target joint="THJ4" angle="31"/>
    <target joint="THJ2" angle="21"/>
    <target joint="THJ1" angle="45"/>
  </move>
  <!-- lift 10 cm straight up (H1 at y 92.3) -->
  <moveBy body="hand/palm" duration="2" position="0 10 0"/>
  <mark name="grasped"/>
  <wait duration="10" quick="3"/>

  <expect>
    <lifted body="block-large" min="5"/>
    <held body="block-large" by="hand/palm" since="grasped" maxMove="1.5"/>
  </expect>
</scenario>
