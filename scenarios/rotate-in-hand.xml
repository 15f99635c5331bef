<?xml version="1.0" encoding="UTF-8"?>
<!-- Turning an object in the hand (thesis 7.3.3, figs. 7.16 and 7.17), in the thesis's order:
     the object is first held by the middle finger and the thumb near the palm; the index finger
     then pushes it from one side so that it turns a little, and the ring finger lifts it
     further, into a stable grasp in which it is turned and farther from the palm. Only FF, MF
     and RF move after the grasp, as in fig. 7.17.

     World (worlds/rotate-in-hand.xml): palm up, the 4 cm cube resting on the proximal
     phalanges of FF, MF and RF beyond the knuckles, the thumb poised behind it. Directions
     below are in the palm frame: +x to the thumb, +y along the fingers, +z out of the palm.

     Measured with these settings (1/500 s, 80 iterations): after the grasp the cube is pinched
     between MF's fingertip (on its front face) and the thumb's (on its rear face); FF's J3
     lifts its +x edge and turns it by about 11 deg; RF's J3 lifts its -x side and rolls it
     about the pinch axis (nearly the palm's y axis) to 60 deg, raising it 2.2 cm off the
     fingers. It ends held by FF's middle phalanx, MF's and the thumb's fingertips and RF's
     proximal and middle phalanges, settles to 68 deg within a second and stays there (0.6 deg
     and 0.03 cm of drift over the last 4 s). Its centre moves 2.3 cm in the palm frame, almost
     all of it the lift; a dropped cube falls 80 cm. The quick run: 67 deg, 2.3 cm.
     Neighbouring choices end between 49 and 89 deg, within 2.5 cm: FF J3 20..40 (73..49 deg),
     RF J3 30..50 (56..89 deg), also at 40 and 120 iterations and in the quick run (FF J3 25..35
     and RF J3 35..45: 59..89 deg). The result depends most on the thumb's J4 target (where
     its tip holds the cube's rear face): 44..48 deg end at 62..75 deg, 50 at 54 deg, and 52
     (this scenario's value before the thumb's proximal box was shortened to clear the palm)
     at only 32 deg. -->
<scenario world="../worlds/rotate-in-hand.xml">
  <description>Turn the 4 cm cube in the palm-up hand (thesis 7.3.3): MF and the thumb grasp it,
    FF lifts one side so that it turns a little, RF lifts the other side so that it rolls
    further, away from the palm, into a stable grasp; hold it there.</description>
  <robot root="hand"/>
  <robot root="arm"/>
  <settings timestep="0.002" iterations="80"/>

  <!-- the cube settles on the fingers -->
  <wait duration="0.3"/>
  <!-- grasp: MF curls over the cube's front face (J0 = J1 + J2), the thumb closes on its rear
       face (THJ4 lower swings the thumb tip towards the fingers) -->
  <move duration="0.5">
    <target joint="MFJ0" angle="135"/>
    <target joint="THJ4" angle="46"/>
  </move>
  <wait duration="0.2"/>
  <mark name="grasped"/>
  <!-- FF pushes the cube's +x edge up: it turns a little -->
  <move duration="1">
    <target joint="FFJ3" angle="30"/>
  </move>
  <!-- RF lifts its -x side: it rolls further and away from the palm -->
  <move duration="1">
    <target joint="RFJ3" angle="40"/>
  </move>
  <!-- hold the new grasp -->
  <wait duration="5" quick="1"/>

  <expect>
    <turned body="cube" relativeTo="hand/palm" since="grasped" min="30"/>
    <!-- held: the lift itself moves the centre about 2 cm; a dropped cube leaves the hand -->
    <held body="cube" by="hand/palm" since="grasped" maxMove="3"/>
  </expect>
</scenario>
