<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1: grasp the cube (4 cm, 20 g), lift it and hold it 10 s. World
     worlds/grasp-lift.xml; its comment gives the palm-frame point each object is placed at.

     THE GRASP: a lateral pinch. The middle and ring fingers curl into a fist pointing straight
     down (J3 90, J0 180); the sides of their proximal and middle phalanges make a flat, upright
     wall under the palm. The thumb presses the cube from the other side against that wall. A
     finger pointing along the palm's normal takes a sideways push in its joints, not in its
     weak spread motor (J4, 0.3 N m), so the wall does not give way. (A pinch between the
     fingertip pads and the thumb's pad, tried first with the earlier thumb model whose
     proximal box kept the thumb from swinging across the palm, let the thumb drag the cube
     sideways against the first finger's spread motor; the cube slid 1.4 cm in the hand.) The first
     finger is held 0.2 cm over the cube's top (FFJ3 33), a lid that the cube meets if it
     creeps towards the palm.

     Arm poses: the hand horizontal (S2 + E1 + H1 = 90), palm down, H1 22 cm out from the
     base's axis; heights of H1 in the comments. At the grasp height the hand's forearm
     (6.75 cm radius) passes 0.75 cm above the table. -->
<scenario world="../worlds/grasp-lift.xml">
  <description>Turn to the cube, curl the middle and ring fingers into a downward fist beside
    it, lower the hand, press the cube with the thumb against the side of the fist, lift it
    10 cm and hold it 10 s. Pass: its centre of mass ends at least 5 cm higher than on the table
    (it started resting there, so its bottom is at least 5 cm above the table), and it moved at
    most 1.5 cm in the palm's frame during the hold. 1.5 cm is under half the cube's edge, still
    between the thumb and the fist; a grasp creeping that fast would drop the cube within a
    minute (the thesis saw objects creep out over minutes). Measured: about 10.2 cm and 0.5 cm
    (quick: 10.0 cm and 0.13 cm).</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- approach (the palm in the object's frame, facing down; the arm turns S1 to it):
       the palm straight to the cube, the hand down to 6 cm above the grasp height (H1 at y 85.5);
       MF and RF curl into the fist, the thumb opens beside the cube: its pad 1.5 cm off the
       cube's face, its middle phalanx clear of the cube as the hand comes down -->
  <moveTo body="hand/palm" duration="2" frame="cube" position="-4.3 10.5 -9.5"
      rotation="1 0 0 90">
    <target joint="THJ5" angle="-20"/>
    <target joint="THJ4" angle="20"/>
    <target joint="THJ2" angle="10"/>
    <target joint="THJ1" angle="20"/>
    <target joint="MFJ3" angle="90"/>
    <target joint="MFJ0" angle="180"/>
    <target joint="RFJ3" angle="90"/>
    <target joint="RFJ0" angle="180"/>
  </moveTo>
  <!-- down 6 cm, a straight line (H1 at y 79.5): the cube stands 0.3 cm beside the fist, its top 1.4 cm under
       the straight first finger -->
  <moveBy body="hand/palm" duration="1.5" position="0 -6 0"/>
  <!-- close slowly: THJ2 and THJ1 turn the thumb's pad onto the cube's face; it pushes the cube
       0.3 cm over the foam against the fist. The pad touches at about THJ2 30, THJ1 30; the
       targets lie a quarter of the closing motion beyond, so the thumb squeezes. The first
       finger comes down to 0.2 cm over the cube's top -->
  <move duration="2">
    <target joint="FFJ3" angle="33"/>
    <target joint="THJ2" angle="35"/>
    <target joint="THJ1" angle="32.5"/>
  </move>
  <!-- lift 10 cm straight up (H1 at y 89.5) -->
  <moveBy body="hand/palm" duration="2" position="0 10 0"/>
  <mark name="grasped"/>
  <wait duration="10" quick="3"/>

  <expect>
    <lifted body="cube" min="5"/>
    <held body="cube" by="hand/palm" since="grasped" maxMove="1.5"/>
  </expect>
</scenario>
