<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.3.4 under perturbation: scenarios/through-hole.xml (the thesis's task: pick, carry,
     turn in the hand, set down on the block, push through the hole) with the plate and the block
     each moved by up to 0.5 cm along x and z (horizontally, independently; uniform) and the
     cube's mass changed by up to 20 % (uniform), 8 trials with a fixed seed. A trial passes when
     all four of the scenario's criteria hold (picked >= 5 cm, carried <= 1 cm in the palm frame,
     turned >= 30 deg in the palm frame, through the hole and 2.5 cm beyond it).
     graspsim sweep sweeps/through-hole-robustness.xml -->
<sweep name="through-hole-robustness">
  <description>The thesis's through-hole task with the plate and the block moved by up to 0.5 cm
    in x and z and the cube's mass changed by up to 20 %, 8 random trials (seed 2010).</description>
  <scenario file="../scenarios/through-hole.xml"/>
  <design type="random" samples="8" seed="2010"/>
  <parameter path="instance[plate].position.x" op="add"><uniform min="-0.5" max="0.5"/></parameter>
  <parameter path="instance[plate].position.z" op="add"><uniform min="-0.5" max="0.5"/></parameter>
  <parameter path="instance[block-large].position.x" op="add"><uniform min="-0.5" max="0.5"/></parameter>
  <parameter path="instance[block-large].position.z" op="add"><uniform min="-0.5" max="0.5"/></parameter>
  <parameter path="prototype[cube].mass" op="scale"><uniform min="0.8" max="1.2"/></parameter>
</sweep>
