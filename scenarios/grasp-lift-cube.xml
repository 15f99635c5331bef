<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1: grasp the cube (4 cm, 20 g), lift it and hold it 10 s. World
     worlds/grasp-lift.xml; its comment gives the palm-frame point each object is placed at.

     THE GRASP: a lateral pinch. The first and middle fingers curl into a fist pointing straight
     down (J3 90, J0 180); the sides of their proximal and middle phalanges make a flat, upright
     wall under the palm. The thumb presses the cube from the other side against that wall. A
     finger pointing along the palm's normal takes a sideways push in its joints, not in its
     weak spread motor (FFJ4, 0.3 N m), so the wall does not give way. (Why not the fingertip
     pads against the thumb's pad: in this model the thumb's proximal box runs into the palm
     box once THJ5 exceeds about 15 degrees, so the thumb's pad cannot face the fingertips
     across the palm; tried, the cube was dragged sideways by the thumb and slid 1.4 cm.)

     Arm poses: the hand horizontal (S2 + E1 + H1 = 90), palm down, H1 22 cm out from the
     base's axis; heights of H1 in the comments. -->
<scenario world="../worlds/grasp-lift.xml">
  <description>Turn to the cube, curl the first and middle fingers into a downward fist beside
    it, lower the hand, press the cube with the thumb against the side of the fist, lift it
    10 cm and hold it 10 s. Pass: its centre of mass ends at least 5 cm higher than on the table
    (it started resting there, so its bottom is at least 5 cm above the table), and it moved at
    most 1.5 cm in the palm's frame during the hold. 1.5 cm is under half the cube's edge, still
    between the thumb and the fist; a grasp creeping that fast would drop the cube within a
    minute (the thesis saw objects creep out over minutes). Measured: about 9.4 cm and 0.4 cm
    (quick: 9.7 cm and 0.1 cm).</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- approach: S1 to the cube, the hand down to 6 cm above the grasp height (H1 at y 86);
       FF and MF curl into the fist, the thumb opens beside the cube: its pad 1.5 cm off the
       cube's face, its middle phalanx clear of the cube as the hand comes down -->
  <move duration="2">
    <target joint="S1" angle="-9"/>
    <target joint="S2" angle="-31.21"/>
    <target joint="E1" angle="101.98"/>
    <target joint="H1" angle="19.24"/>
    <target joint="THJ5" angle="-5"/>
    <target joint="THJ4" angle="20"/>
    <target joint="THJ2" angle="-20"/>
    <target joint="THJ1" angle="0"/>
    <target joint="FFJ3" angle="90"/>
    <target joint="FFJ0" angle="180"/>
    <target joint="MFJ3" angle="90"/>
    <target joint="MFJ0" angle="180"/>
  </move>
  <!-- down 6 cm (H1 at y 80): the cube stands 0.3 cm beside the fist, the palm 2 cm above it -->
  <move duration="1.5">
    <target joint="S2" angle="-33.42"/>
    <target joint="E1" angle="110.49"/>
    <target joint="H1" angle="12.93"/>
  </move>
  <!-- close slowly: mainly THJ1 turns the thumb's pad onto the cube's face; it pushes the cube
       0.3 cm over the foam against the fist. The pad touches at about THJ5 -10, THJ2 -5, THJ1
       40; the targets lie a quarter of the closing motion beyond, so the thumb squeezes -->
  <move duration="2">
    <target joint="THJ5" angle="-11"/>
    <target joint="THJ2" angle="-1"/>
    <target joint="THJ1" angle="50"/>
  </move>
  <!-- lift 10 cm (H1 at y 90) -->
  <move duration="2">
    <target joint="S2" angle="-29.34"/>
    <target joint="E1" angle="95.93"/>
    <target joint="H1" angle="23.41"/>
  </move>
  <mark name="grasped"/>
  <wait duration="10" quick="3"/>

  <expect>
    <lifted body="cube" min="5"/>
    <held body="cube" by="hand/palm" since="grasped" maxMove="1.5"/>
  </expect>
</scenario>
