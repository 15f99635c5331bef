<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.1 under perturbation: each of the four grasp-lift scenarios with the object's
     start position moved by up to 1 cm along x and z (horizontally; uniform in a 2 x 2 cm
     square), turned by up to 10 degrees about the vertical axis, and its mass changed by up to
     30 % (all uniform), 50 trials per scenario, the same 50 perturbations for each object.
     graspsim sweep sweeps/grasp-lift-robustness.xml -->
<sweep name="grasp-lift-robustness">
  <description>Each thesis 7.3.1 grasp-lift scenario under random perturbations of the
    object's start position (+-1 cm in x and z), rotation about the vertical (+-10 deg) and
    mass (+-30 %), 50 trials each. A trial passes when both of its scenario's criteria hold
    (lifted at least 5 cm, moved at most 1.5 cm in the palm's frame during the hold).</description>
  <scenario file="../scenarios/grasp-lift-cube.xml">
    <var name="object" value="cube"/><var name="prototype" value="cube"/></scenario>
  <scenario file="../scenarios/grasp-lift-block-small.xml">
    <var name="object" value="block-small"/><var name="prototype" value="cylinder-block-small"/>
  </scenario>
  <scenario file="../scenarios/grasp-lift-block-large.xml">
    <var name="object" value="block-large"/><var name="prototype" value="cylinder-block-large"/>
  </scenario>
  <scenario file="../scenarios/grasp-lift-long-cylinder.xml">
    <var name="object" value="long-cylinder"/><var name="prototype" value="long-cylinder"/>
  </scenario>
  <design type="random" samples="50" seed="2010"/>
  <parameter path="instance[${object}].position.x" op="add"><uniform min="-1" max="1"/></parameter>
  <parameter path="instance[${object}].position.z" op="add"><uniform min="-1" max="1"/></parameter>
  <parameter path="instance[${object}].rotation.y" op="add"><uniform min="-10" max="10"/></parameter>
  <parameter path="prototype[${prototype}].mass" op="scale"><uniform min="0.7" max="1.3"/></parameter>
</sweep>
