<?xml version="1.0" encoding="UTF-8"?>
<!-- The grasp of thesis fig. 7.7 (7.1.3): a four-finger precision grasp of an object that could
     slide down out of the fingers. The world starts with the fingers OPEN and the block resting
     on a stand below the palm; the fingers close onto it under their controllers, as the
     thesis made its grasps (nothing overlaps at load: `graspsim check` prints the deepest
     initial overlap). The `grasp-slip` experiment then lifts the hand off the stand with the
     arm (S2 -10, H1 +10 deg), waits until the grasp has settled and measures how far the body
     `object` creeps along gravity in the frame of `hand/palm` in 6 s, with the arm still and
     with S2 swinging (GraspSlip.java documents the phases). The thesis shows its grasp only in
     the figure (a precision grasp with four fingers); this one is built on the hand of
     models/shadowhand. Units: cm, g, degrees, seconds; y is up.

     ARM. The PA10 stands on the floor at the origin with E1 at 90 deg, every other joint at 0:
     the upper arm points up, the forearm and the hand forwards (+z), the palm faces down. The
     hand's frame (x to the thumb side, y along the fingers, z out of the palm; hand.xml) is
     then: hand (x, y, z) = world (x, 76.7 - z, 55 + y), so gravity points along the hand's +z,
     out of the palm and along the fingers' pads.

     GRASP. The thumb and the first, middle and ring fingers (FF, MF, RF) hold a wooden block
     (7 x 3.5 x 3.6 cm, 40 g, friction 0.5) below the palm: FF, MF and RF bent at J3 and J0 so
     that their distal pads face the thumb and press on one of the block's faces, the thumb
     (THJ5 50, THJ4 towards its upper limit 70) presses on the opposite face. Gravity runs along
     both faces, so only friction holds the block (fingertips 1.0 x wood 0.5). The little finger
     stays straight, clear of the block.

     START. Each finger starts 6 deg (J3) and 4 deg (J1, J2) more open than where its pad
     touches the block, the thumb's J4 at 62 deg (contact near 69.4); the targets lie 3 deg
     (J3, J1, J2) beyond contact and at THJ4's limit, so the controllers close the fingers and
     then press. The block rests on the stand "stand" (2.5 cm wide, so the fingertips, which
     touch the block about 1.3 cm below its top, stay clear of it), its lower face exactly on
     the stand's top (y = 65.6). -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>80</iterations>
    <camera>
      <position>30 55 120</position>
      <target>1 70 88</target>
    </camera>
    <colour prototype="grasp-block">0.85 0.65 0.35</colour>
  </config>

  <include file="../models/environment/room.xml"/>
  <include file="../models/pa10/pa10.xml"/>
  <include file="../models/shadowhand/shadowhand.xml"/>

  <!-- a wooden block (about 0.45 g/cm^3): 7 cm across the fingers, 3.5 cm between the thumb
       and the fingers, 3.6 cm along gravity -->
  <prototype name="grasp-block">
    <geometry type="box"><size>7 3.5 3.6</size><mass>40</mass></geometry>
    <friction>0.5</friction>
  </prototype>

  <!-- the stand the block rests on until the hand lifts it: 3 x 65.6 x 2.5 cm on the floor -->
  <prototype name="grasp-stand" static="true">
    <geometry type="box"><size>3 65.6 2.5</size></geometry>
    <friction>0.5</friction>
  </prototype>

  <instance name="floor" prototype="floor"/>
  <instance name="stand" prototype="grasp-stand">
    <position>1.1 32.8 89.75</position>
  </instance>
  <instance name="arm" prototype="pa10"/>
  <instance name="hand" prototype="shadowhand">
    <connectTo name="mount" connector="flange">arm</connectTo>
  </instance>
  <!-- in the hand's frame at (1.1, 34.75, 9.3): its 3.5 cm between the thumb's contact plane
       (hand y 33.0) and the fingers' (36.5), its 3.6 cm from 7.5 to 11.1 cm out of the palm
       (the fingertips touch it about 1.3 cm from its edge nearer the palm) -->
  <instance name="object" prototype="grasp-block">
    <position>1.1 67.4 89.95</position>
    <rotationaxis>1 0 0 90</rotationaxis>
  </instance>

  <pose>
    <joint name="arm/E1" initial="90"/>
    <joint name="hand/ff/J3" initial="50.6" target="59.6"/>
    <joint name="hand/ff/J2" initial="14.64" target="21.64"/>
    <joint name="hand/ff/J1" initial="14.64" target="21.64"/>
    <joint name="hand/mf/J3" initial="50.51" target="59.51"/>
    <joint name="hand/mf/J2" initial="19.1" target="26.1"/>
    <joint name="hand/mf/J1" initial="19.1" target="26.1"/>
    <joint name="hand/rf/J3" initial="50.6" target="59.6"/>
    <joint name="hand/rf/J2" initial="14.63" target="21.63"/>
    <joint name="hand/rf/J1" initial="14.63" target="21.63"/>
    <joint name="hand/THJ5" initial="50"/>
    <joint name="hand/th/J4" initial="70" target="70"/>
    <joint name="hand/th/J3" initial="-0.71"/>
    <joint name="hand/th/J2" initial="-30"/>
    <joint name="hand/th/J1" initial="-15"/>
  </pose>
</world>
