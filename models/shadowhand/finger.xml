<?xml version="1.0" encoding="UTF-8"?>
<!-- One finger of the Shadow Hand (PID gains: see hand.xml, Kp 50, Tn 0.2 s, integral clamp 0.05): FF, MF, RF and LF are instances of "shadowhand-finger"
     (thesis 6.1.2). Frame as in hand.xml: +y distal, +x towards the thumb side, the palm side
     is +z; flexion is positive about +x (URDF axis (1,0,0)).

     The finger's own body is the knuckle (URDF "ffknuckle", 8 g; here 20 g, see hand.xml MASSES) between J4 and J3, which sit
     at the same point, its origin. J4 itself is made where the finger is connected (on the
     palm or, for LF, the metacarpal), whose connector gives the J4 axis and limits; its devices
     are in hand.xml. Made here: J3 (knuckle -> proximal), J2 (proximal -> middle), J1 (middle
     -> distal), with phalanges of 45, 25 and 26 mm (URDF / C6 drawing). DOC ranges: J3 -15..90,
     J2 and J1 0..90.

     J1 and J2 are linked by the loopback tendon (reference: J1 <= J2, one actuator drives
     J0 = J1 + J2). The sum coupling J0 keeps J1 <= J2 under load (J1's upper limit follows J2)
     and splits a J0 target evenly between the J1 and J2 controllers (as the CyberGlove mapping
     does). Both J1 and J2 have their own motor and PID so that the split can be followed; on
     the real hand J1 is not controlled (thesis 7.2). Set targets of a coupled finger through
     J0. Torque limits (compliant, a fraction of a N·m): J3 0.5, J2 0.35, J1 0.25 N·m, which a
     push of about 10 N at the fingertip overcomes. Known limit: a load that flexes J1 harder
     than its motor can hold breaks through the moving J1 <= J2 limit (see the report of
     issue 5 / ModelsTest), and with J2 held back J1 runs up to about 1.3 deg ahead of J2; gravity on the whole finger (67 g at
     about 5 cm) needs 0.035 N·m. -->
<library>
  <prototype name="shadowhand-finger">
    <!-- knuckle block -->
    <geometry type="box">
      <size>1.4 1.0 1.6</size><mass>20</mass>
    </geometry>
    <friction>1.0</friction>
    <!-- J4 (spread): axis and limits come from the parent's connector -->
    <baseconnector type="hinge"/>
    <!-- J3: URDF (0, 0, 0) from the knuckle, axis (1, 0, 0) -->
    <connector type="hinge" name="j3">
      <axis>1 0 0</axis><limit>-15 90</limit>
    </connector>

    <instance name="proximal" prototype="shadowhand-proximal">
      <connectTo name="J3" connector="j3"/>
    </instance>
    <instance name="middle" prototype="shadowhand-middle">
      <connectTo name="J2">proximal</connectTo>
    </instance>
    <instance name="distal" prototype="shadowhand-distal">
      <connectTo name="J1">middle</connectTo>
    </instance>

    <sensor type="jointangle" name="J3angle" joint="J3"/>
    <actuator type="dynamicmotor" name="J3motor" joint="J3">
      <maxtorque>0.5</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="J3pid" sensor="J3angle" actuator="J3motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="J2angle" joint="J2"/>
    <actuator type="dynamicmotor" name="J2motor" joint="J2">
      <maxtorque>0.35</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="J2pid" sensor="J2angle" actuator="J2motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="J1angle" joint="J1"/>
    <actuator type="dynamicmotor" name="J1motor" joint="J1">
      <maxtorque>0.25</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="J1pid" sensor="J1angle" actuator="J1motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <coupling type="sum" name="J0" first="J1" second="J2">
      <split>even</split>
    </coupling>
  </prototype>

  <!-- Proximal phalanx (URDF "ffproximal", 30 g), 45 mm from J3 to J2; origin at J3. -->
  <prototype name="shadowhand-proximal">
    <geometry type="box">
      <size>1.8 3.9 1.8</size><mass>30</mass>
      <position>0 2.25 0</position>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <!-- J2: URDF (0, 0, 0.045), axis (1, 0, 0) -->
    <connector type="hinge" name="j2">
      <position>0 4.5 0</position><axis>1 0 0</axis><limit>0 90</limit>
    </connector>
  </prototype>

  <!-- Middle phalanx (URDF "ffmiddle", 17 g), 25 mm from J2 to J1; origin at J2. -->
  <prototype name="shadowhand-middle">
    <geometry type="box">
      <size>1.7 1.9 1.7</size><mass>17</mass>
      <position>0 1.25 0</position>
    </geometry>
    <friction>1.0</friction>
    <baseconnector type="hinge"/>
    <!-- J1: URDF (0, 0, 0.025), axis (1, 0, 0) -->
    <connector type="hinge" name="j1">
      <position>0 2.5 0</position><axis>1 0 0</axis><limit>0 90</limit>
    </connector>
  </prototype>
</library>
