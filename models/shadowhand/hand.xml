<?xml version="1.0" encoding="UTF-8"?>
<!-- Shadow Dexterous Hand C5M, right hand (thesis 3.1, 6.5): the forearm, wrist, palm and the
     little finger's metacarpal, and the composite "shadowhand" that joins them with the five
     fingers (finger.xml, thumb.xml, fingertips.xml). Units: cm, g, degrees, s.

     FRAME. Every prototype here is built in the frame of the Shadow URDF link it models
     (reference/shadow-hand.md: z distal, x towards the thumb / first finger side, the palm
     facing -y), turned so that the hand is upright in the world format:
         prototype (x, y, z) = URDF (x, z, -y)        (a rotation of -90 deg about x)
     so +y runs along the forearm towards the fingertips, +x points to the thumb / FF side and
     the palm faces +z. Finger flexion (URDF axis +x) is positive about +x and curls the
     fingers towards +z. URDF offsets (m) become cm with this mapping; e.g. WRJ2 at URDF
     (0, -0.010, 0.213) is at (0, 21.3, 1.0) here.
     The hand's base connector is the forearm mounting plate: the origin of "shadowhand",
     with +y along the forearm. It is a fixed connector, so the hand snaps onto a flange.

     JOINTS made here (scope "hand" when the instance is called hand): WRJ2, WRJ1, FFJ4,
     MFJ4, RFJ4, LFJ4, LFJ5, THJ5; the fingers make J1..J3 (and the thumb J1..J4) inside
     their own prototypes, so an instance "hand" has hand/WRJ1, hand/FFJ4, hand/ff/J3, ...
     Ranges: the DOC ranges with URDF geometry, as the reference recommends.

     DEVICES per actuated joint J: J+"angle" (joint angle, degrees), J+"motor" (dynamic
     motor) and J+"pid" (PID whose output is the motor's target velocity, deg/s). The C5M's
     muscle torques are not published (thesis 6.5); the torque limits are chosen so that the
     hand is compliant (a finger yields to a push of a few newtons) but can hold itself against
     gravity in every orientation: wrist 5 / 3 N·m (the hand below the wrist is about 0.8 kg
     at 7 cm, 0.55 N·m), finger base joints 0.3 N·m. Speeds are the URDF velocity limits
     (2 rad/s = 115 deg/s; 4 rad/s = 229 deg/s for THJ1, THJ3, THJ4, THJ5). PID: kp = 50 1/s
     (a 20 deg step reaches 90 % in about 0.2 s, limited by the speed; Shadow's specification says 0.2 s, thesis
     7.2), no derivative, and an integral term Tn = 0.2 s: the velocity motor alone does not
     hold a joint against a steady load, because JBullet's iterative solver leaves a velocity
     error each step (so the P term alone sags: 0.04 deg at WRJ2 upright, 1.6 deg at the J4
     spread joints with the arm on the wall, at 80 iterations). The integral takes that load
     up within about 1 s (the slow closed-loop pole of the velocity loop with Kp and Tn is at
     about 5.6 1/s). Its sum is clamped (integratorlimit, deg*s) so that its command stays
     small: 0.05 (at most 12.5 deg/s) for the finger and thumb joints, so that a 20 deg step
     overshoots by less than 1 deg; 0.5 (125 deg/s) for the wrist and the J4 spread joints,
     which carry the large loads of a horizontal hand (they overshoot more after a step).

     MASSES. The thesis's hand weighs about 4.2 kg with its centre of mass about 12 cm from
     the mounting plate (thesis 3.1); the part masses are estimates (thesis 6.5). The links
     below the wrist carry the URDF masses (reference: palm 300 g, proximal 30, middle 17,
     distal 12, LF metacarpal 30, thumb proximal 40, thumb distal 16 g) except where a light
     link sits between heavier ones, which JBullet's iterative solver handles badly (the chain
     sags and drifts): wrist 300 g (URDF 100), knuckles 20 g (8), thumb base 25 g (10), thumb
     hub 20 g (5), thumb middle 25 g (20). Those 1072 g below the forearm have their centre of
     mass 29.9 cm from the plate; the forearm takes the rest, 3128 g, most of it (2852 g) in
     its wide base next to the plate (valves and the muscles' ends), so that the whole hand
     weighs 4200 g with its centre of mass 12.0 cm from the plate. Link shapes are boxes and cylinders of the real links' size; only the
     distal phalanges are meshes (thesis 6.5). -->
<library>
  <prototype name="shadowhand">
    <!-- forearm: 13.5 cm diameter at its widest (thesis 3.1), narrowing towards the wrist -->
    <geometry type="cylinder">
      <radius>6.75</radius><length>10</length><mass>2852</mass>
      <position>0 5 0</position>
    </geometry>
    <geometry type="cylinder">
      <radius>4</radius><length>9.5</length><mass>276</mass>
      <position>0 14.75 0</position>
    </geometry>
    <friction>0.5</friction>
    <!-- the forearm mounting plate -->
    <baseconnector type="fixed"><position>0 0 0</position></baseconnector>
    <!-- WRJ2: URDF (0, -0.010, 0.213), axis (0, 1, 0) -> here (0, 0, -1); DOC -28..10 -->
    <connector type="hinge" name="wrj2">
      <position>0 21.3 1.0</position>
      <axis>0 0 -1</axis>
      <limit>-28 10</limit>
    </connector>

    <instance name="wrist" prototype="shadowhand-wrist">
      <connectTo name="WRJ2" connector="wrj2"/>
    </instance>
    <instance name="palm" prototype="shadowhand-palm">
      <connectTo name="WRJ1">wrist</connectTo>
    </instance>
    <instance name="ff" prototype="shadowhand-finger">
      <connectTo name="FFJ4" connector="ff">palm</connectTo>
    </instance>
    <instance name="mf" prototype="shadowhand-finger">
      <connectTo name="MFJ4" connector="mf">palm</connectTo>
    </instance>
    <instance name="rf" prototype="shadowhand-finger">
      <connectTo name="RFJ4" connector="rf">palm</connectTo>
    </instance>
    <instance name="lfmetacarpal" prototype="shadowhand-lfmetacarpal">
      <connectTo name="LFJ5" connector="lf">palm</connectTo>
    </instance>
    <instance name="lf" prototype="shadowhand-finger">
      <connectTo name="LFJ4">lfmetacarpal</connectTo>
    </instance>
    <instance name="th" prototype="shadowhand-thumb">
      <connectTo name="THJ5" connector="th">palm</connectTo>
    </instance>

    <!-- wrist -->
    <sensor type="jointangle" name="WRJ2angle" joint="WRJ2"/>
    <actuator type="dynamicmotor" name="WRJ2motor" joint="WRJ2">
      <maxtorque>5</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="WRJ2pid" sensor="WRJ2angle" actuator="WRJ2motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.5</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="WRJ1angle" joint="WRJ1"/>
    <actuator type="dynamicmotor" name="WRJ1motor" joint="WRJ1">
      <maxtorque>3</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="WRJ1pid" sensor="WRJ1angle" actuator="WRJ1motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.5</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <!-- finger spread (J4) of FF, MF, RF, LF and the little finger's palm joint LFJ5 -->
    <sensor type="jointangle" name="FFJ4angle" joint="FFJ4"/>
    <actuator type="dynamicmotor" name="FFJ4motor" joint="FFJ4">
      <maxtorque>0.3</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="FFJ4pid" sensor="FFJ4angle" actuator="FFJ4motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.5</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="MFJ4angle" joint="MFJ4"/>
    <actuator type="dynamicmotor" name="MFJ4motor" joint="MFJ4">
      <maxtorque>0.3</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="MFJ4pid" sensor="MFJ4angle" actuator="MFJ4motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.5</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="RFJ4angle" joint="RFJ4"/>
    <actuator type="dynamicmotor" name="RFJ4motor" joint="RFJ4">
      <maxtorque>0.3</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="RFJ4pid" sensor="RFJ4angle" actuator="RFJ4motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.5</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="LFJ4angle" joint="LFJ4"/>
    <actuator type="dynamicmotor" name="LFJ4motor" joint="LFJ4">
      <maxtorque>0.3</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="LFJ4pid" sensor="LFJ4angle" actuator="LFJ4motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.5</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <sensor type="jointangle" name="LFJ5angle" joint="LFJ5"/>
    <actuator type="dynamicmotor" name="LFJ5motor" joint="LFJ5">
      <maxtorque>0.5</maxtorque><maxvelocity>115</maxvelocity>
    </actuator>
    <controller type="pid" name="LFJ5pid" sensor="LFJ5angle" actuator="LFJ5motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>115</outputlimit>
    </controller>
    <!-- thumb base rotation THJ5 -->
    <sensor type="jointangle" name="THJ5angle" joint="THJ5"/>
    <actuator type="dynamicmotor" name="THJ5motor" joint="THJ5">
      <maxtorque>0.8</maxtorque><maxvelocity>229</maxvelocity>
    </actuator>
    <controller type="pid" name="THJ5pid" sensor="THJ5angle" actuator="THJ5motor">
      <kp>50</kp><tn>0.2</tn><integratorlimit>0.05</integratorlimit><outputlimit>229</outputlimit>
    </controller>
  </prototype>

  <!-- Wrist link between WRJ2 and WRJ1 (URDF "wrist", 100 g; here 300 g, see MASSES); origin at WRJ2. -->
  <prototype name="shadowhand-wrist">
    <geometry type="box">
      <size>3.2 3.0 2.6</size><mass>300</mass>
      <position>0 1.2 0</position>
    </geometry>
    <friction>0.5</friction>
    <baseconnector type="hinge"/>
    <!-- WRJ1: URDF (0, 0, 0.034), axis (1, 0, 0); DOC -40..28 -->
    <connector type="hinge" name="wrj1">
      <position>0 3.4 0</position>
      <axis>1 0 0</axis>
      <limit>-40 28</limit>
    </connector>
  </prototype>

  <!-- Palm (URDF "palm", 300 g); origin at WRJ1. Knuckles 22 mm apart, FF and RF 95 mm and MF
       99 mm above WRJ1 (C6 drawing). Two boxes, 22 mm thick: the lower part leaves room for the
       thumb base (x > 2.6) and the little finger's metacarpal (x < -2.2), which are links of
       their own; the upper part carries the knuckles of FF, MF and RF. -->
  <prototype name="shadowhand-palm">
    <geometry type="box">
      <size>4.8 5.0 2.2</size><mass>164</mass>
      <position>0.2 3.0 0</position>
    </geometry>
    <geometry type="box">
      <size>6.6 3.0 2.2</size><mass>136</mass>
      <position>1.1 7.0 0</position>
    </geometry>
    <friction>0.8</friction>
    <baseconnector type="hinge"/>
    <!-- J4 (finger spread): URDF axis (0,-1,0) for FF, MF -> (0,0,1); (0,1,0) for RF, LF ->
         (0,0,-1); so spreading is negative for every finger (DOC). DOC -20..20 -->
    <connector type="hinge" name="ff">
      <position>3.3 9.5 0</position><axis>0 0 1</axis><limit>-20 20</limit>
    </connector>
    <connector type="hinge" name="mf">
      <position>1.1 9.9 0</position><axis>0 0 1</axis><limit>-20 20</limit>
    </connector>
    <connector type="hinge" name="rf">
      <position>-1.1 9.5 0</position><axis>0 0 -1</axis><limit>-20 20</limit>
    </connector>
    <!-- LFJ5: URDF (-0.033, 0, 0.02071), axis (0.573576, 0, 0.819152) (55 deg from the palm's
         x axis in the palm plane); DOC 0..45 -->
    <connector type="hinge" name="lf">
      <position>-3.3 2.071 0</position><axis>0.573576 0.819152 0</axis><limit>0 45</limit>
    </connector>
    <!-- THJ5: URDF (0.034, -0.0085, 0.029) turned rpy (0, pi/4, 0), i.e. 45 deg about URDF y =
         about -z here; axis (0,0,-1) in that frame -> (0,-1,0); DOC -60..60 -->
    <connector type="hinge" name="th">
      <position>3.4 2.9 0.85</position>
      <rotationaxis>0 0 -1 45</rotationaxis>
      <axis>0 -1 0</axis>
      <limit>-60 60</limit>
    </connector>
  </prototype>

  <!-- Little finger metacarpal (URDF "lfmetacarpal", 30 g) between LFJ5 and LFJ4; origin at
       LFJ5, frame as the palm's. -->
  <prototype name="shadowhand-lfmetacarpal">
    <geometry type="box">
      <size>2.4 2.4 2.4</size><mass>30</mass>
      <position>0 3.2 0</position>
    </geometry>
    <friction>0.8</friction>
    <baseconnector type="hinge"/>
    <!-- LFJ4: URDF (0, 0, 0.06579), axis (0, 1, 0) -> (0, 0, -1); DOC -20..20 -->
    <connector type="hinge" name="lfj4">
      <position>0 6.579 0</position><axis>0 0 -1</axis><limit>-20 20</limit>
    </connector>
  </prototype>
</library>
