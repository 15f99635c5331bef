<?xml version="1.0" encoding="UTF-8"?>
<!-- The Shadow Hand's thumb (its own prototype: five joints, each driven on its own, no
     coupling; reference DOC md_thumb). Frames as in hand.xml (prototype = URDF (x, z, -y)),
     each link in the frame of its URDF link: +y runs along the thumb.

     The thumb's own body is the base (URDF "thbase", 10 g) at THJ5 = THJ4; THJ5 is made where
     the thumb is connected to the palm, whose connector is turned 45 deg and gives the THJ5
     axis (along the thumb) and limits; its devices are in hand.xml. Made here: J4 (base ->
     proximal), J3 (proximal -> hub, 38 mm), J2 (hub -> middle, same point), J1 (middle ->
     distal, 32 mm, its frame turned -90 deg about the thumb's axis as in the URDF); the
     thumb tip is 27.5 mm beyond J1. DOC ranges: J4 0..70, J3 -12..12, J2 -40..40, J1 -15..90.
     PID gains as in hand.xml (Kp 50, Tn 0.2 s, integral clamp 0.05). Torque limits: J4 0.8, J3 0.5, J2 0.5, J1 0.3 N·m; speeds 229 deg/s (4 rad/s) except J2
     115 deg/s (URDF).

     BASE AND HUB SHAPES. The base (between THJ5 and THJ4) and the hub (between THJ3 and THJ2)
     each sit between two hinges at one point. JBullet's iterative solver passes a load across
     such a body only slowly when its inertia is small against the links beyond it, so the
     hinge rows beyond it stay short and the thumb tips over without its joint angles changing
     (with a 1.2 cm cube base and a 1.0 x 0.8 x 1.0 cm hub, THJ4's and THJ3's axes tilted by
     0.05 and 0.04 deg against their parents and the thumb tip of the default world sagged
     0.17 mm at 200 iterations, 0.58 mm at 80). The same masses spread over larger boxes
     (inertia ~ mass x size^2) fix most of it: the base a 2.4 x 2.4 cm plate, 1.2 cm thick
     like the old cube so that it stands no further out of the palm, lying in the palm plane
     (mostly inside the palm, to which it is joined); the hub a 1.6 cm cube inside the 1.8 cm
     section of the proximal and middle phalanges, which it joins. Thumb tip 0.08 mm at 200
     iterations (0.04 mm once the integral terms have taken the load), 0.27 mm at 80
     (ModelsTest.defaultWorldStandsStillFor10Seconds).

     PROXIMAL SHAPE. The proximal box starts 1.5 cm beyond THJ4 (it spanned 0.3..3.4 cm): THJ4
     lies 2.5 mm behind the palm's face and 8 mm beside its edge, so the first centimetre of a
     1.8 cm box turned about the thumb's axis (THJ5) dug into the palm as soon as the thumb
     swung across it, and the thumb could not oppose the fingers (started at THJ5 50, THJ4 64,
     the palm pushed it back to THJ4 39 with 170 N). The base plate covers most of the gap. -->
<library>
  <prototype name="shadowhand-thumb">
    <!-- the base: a plate in the palm plane (thumb frame x, y), see BASE AND HUB SHAPES -->
    <geometry type="box">
      <size>2.4 2.4 1.2</size><mass>25</mass>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <!-- J4: URDF (0, 0, 0), axis (1, 0, 0) -->
    <connector type="hinge" name="j4">
      <axis>1 0 0</axis><limit>0 70</limit>
    </connector>

    <instance name="proximal" prototype="shadowhand-thproximal">
      <connectTo name="J4" connector="j4"/>
    </instance>
    <instance name="hub" prototype="shadowhand-thhub">
      <connectTo name="J3">proximal</connectTo>
    </instance>
    <instance name="middle" prototype="shadowhand-thmiddle">
      <connectTo name="J2">hub</connectTo>
    </instance>
    <instance name="distal" prototype="shadowhand-thdistal">
      <connectTo name="J1">middle</connectTo>
    </instance>

    <sensor type="jointangle" name="J4angle" joint="J4"/>
    <actuator type="dynamicmotor" name="J4motor" joint="J4">
      <maxtorque>0.8</maxtorque><maxvelocity>229</maxvelocity>
    </actuator>
    <controller type="pid" name="J4pid" sensor="J4angle" actuator="J4motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>229</outputlimit>
    </controller>
    <sensor type="jointangle" name="J3angle" joint="J3"/>
    <actuator type="dynamicmotor" name="J3motor" joint="J3">
      <maxtorque>0.5</maxtorque><maxvelocity>229</maxvelocity>
    </actuator>
    <controller type="pid" name="J3pid" sensor="J3angle" actuator="J3motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>229</outputlimit>
    </controller>
    <sensor type="jointangle" name="J2angle" joint="J2"/>
    <actuator type="dynamicmotor" name="J2motor" joint="J2">
      <maxtorque>0.5</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="J2pid" sensor="J2angle" actuator="J2motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="J1angle" joint="J1"/>
    <actuator type="dynamicmotor" name="J1motor" joint="J1">
      <maxtorque>0.3</maxtorque><maxvelocity>229</maxvelocity>
    </actuator>
    <controller type="pid" name="J1pid" sensor="J1angle" actuator="J1motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>229</outputlimit>
    </controller>
  </prototype>

  <!-- Thumb proximal phalanx (URDF "thproximal", 40 g), 38 mm from J4 to J3; its box from
       1.5 cm to 3.4 cm (see PROXIMAL SHAPE above). -->
  <prototype name="shadowhand-thproximal">
    <geometry type="box">
      <size>1.8 1.9 1.8</size><mass>40</mass>
      <position>0 2.45 0</position>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <!-- J3: URDF (0, 0, 0.038), axis (1, 0, 0) -->
    <connector type="hinge" name="j3">
      <position>0 3.8 0</position><axis>1 0 0</axis><limit>-12 12</limit>
    </connector>
  </prototype>

  <!-- Thumb hub (URDF "thhub", 5 g) between J3 and J2, which sit at the same point; a 1.6 cm
       cube (see BASE AND HUB SHAPES above). -->
  <prototype name="shadowhand-thhub">
    <geometry type="box">
      <size>1.6 1.6 1.6</size><mass>20</mass>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <!-- J2: URDF (0, 0, 0), axis (0, -1, 0) -> (0, 0, 1) -->
    <connector type="hinge" name="j2">
      <axis>0 0 1</axis><limit>-40 40</limit>
    </connector>
  </prototype>

  <!-- Thumb middle phalanx (URDF "thmiddle", 20 g), 32 mm from J2 to J1. -->
  <prototype name="shadowhand-thmiddle">
    <geometry type="box">
      <size>1.8 2.6 1.8</size><mass>25</mass>
      <position>0 1.6 0</position>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <!-- J1: URDF (0, 0, 0.032) turned rpy (0, 0, -pi/2) (about URDF z = +y here), axis
         (1, 0, 0) in the turned frame -->
    <connector type="hinge" name="j1">
      <position>0 3.2 0</position>
      <rotationaxis>0 1 0 -90</rotationaxis>
      <axis>1 0 0</axis><limit>-15 90</limit>
    </connector>
  </prototype>
</library>
