<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1: grasp the long cylinder (30 cm, 2 cm thick, 50 g), lift it and hold it 10 s.
     World worlds/grasp-lift.xml, where the cylinder stands upright (lying on the table it
     would roll away in JBullet).

     THE GRASP: a power grasp around its middle, as one takes hold of a broomstick. The hand
     comes from the side, horizontal, turned about its axis (H2 = 90) so that the palm faces the
     cylinder and the thumb points up; the cylinder then lies across the palm, and all four
     fingers curl round it (J3 90, J0 180, stopped by the cylinder) and press it into the palm:
     proximal, middle and distal phalanges of every finger and the palm touch it. The thumb
     stays low and out of the way (THJ2 -40), beside the cylinder.
     The thesis found two- or three-finger grasps of this cylinder unstable (it slid out after
     a few seconds) and held it with a finger under it. Here the same held: a pinch of the
     cylinder's top between the thumb and the side of the first finger, tried first, let it
     creep down and drop after 9 s; wrapping four fingers round it holds it, the part of the
     fingers under and round the cylinder doing what the thesis's finger under it did.

     Arm poses: the hand horizontal, H1 22 cm out from the base's axis at the height of the
     cylinder's centre of mass (y 87), 10 cm higher after the lift. The approach and the
     sideways swing about the arm's vertical axis (S1) stay joint motions: the swing is meant
     to be an arc; the lift is a straight line of the palm (moveBy). -->
<scenario world="../worlds/grasp-lift.xml">
  <description>Turn the hand so that the palm faces the upright cylinder, the thumb up; bring it
    beside the cylinder at the height of its middle, swing it sideways (S1) until the cylinder
    lies across the palm, curl all four fingers round it, lift it 10 cm and hold it 10 s.
    Pass: its centre of mass ends at least 5 cm higher than on the table (its bottom at least
    5 cm above the table), and it moved at most 1.5 cm in the palm's frame during the hold:
    along its axis that leaves it in the 8 cm wide fist; creeping that fast it would drop
    within a minute. Measured: about 10.1 cm and 0.05 cm (quick: 10.1 cm and
    0.05 cm).</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- approach: the hand down to the cylinder's middle (H1 at y 87) and turned palm to it
       (H2 90), S1 6 degrees short of it: the cylinder 6.5 cm further out from the palm than
       in the grasp, beside the straight fingers; the thumb turned down to the palm's lower
       edge (THJ2 -40), where the cylinder passes it -->
  <move duration="2.5">
    <target joint="S1" angle="16"/>
    <target joint="S2" angle="-30.77"/>
    <target joint="E1" angle="100.50"/>
    <target joint="H1" angle="20.28"/>
    <target joint="H2" angle="90"/>
    <target joint="THJ2" angle="-40"/>
  </move>
  <!-- swing the hand sideways onto the cylinder: it comes to lie across the palm, 0.9 cm off
       its surface, just short of the knuckles -->
  <move duration="1.5">
    <target joint="S1" angle="22"/>
  </move>
  <!-- close the four fingers slowly round it; the cylinder stops them before their targets,
       so they squeeze -->
  <move duration="2">
    <target joint="FFJ3" angle="90"/>
    <target joint="FFJ0" angle="180"/>
    <target joint="MFJ3" angle="90"/>
    <target joint="MFJ0" angle="180"/>
    <target joint="RFJ3" angle="90"/>
    <target joint="RFJ0" angle="180"/>
    <target joint="LFJ3" angle="90"/>
    <target joint="LFJ0" angle="180"/>
  </move>
  <!-- lift 10 cm straight up (H1 at y 97) -->
  <moveBy body="hand/palm" duration="2" position="0 10 0"/>
  <mark name="grasped"/>
  <wait duration="10" quick="3"/>

  <expect>
    <lifted body="long-cylinder" min="5"/>
    <held body="long-cylinder" by="hand/palm" since="grasped" maxMove="1.5"/>
  </expect>
</scenario>
