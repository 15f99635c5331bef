<?xml version="1.0" encoding="UTF-8"?>
<!-- The default world: the work table with the thesis's wooden test objects.
     Units: cm, g, degrees, seconds; y is up. -->
<world>
  <config>
    <gravity>0 -981 0</gravity>
    <timestep>0.002</timestep>
    <iterations>80</iterations>
    <camera>
      <position>0 120 90</position>
      <target>0 72 0</target>
    </camera>
    <colour prototype="table">0.55 0.55 0.6</colour>
    <colour prototype="cube">0.85 0.65 0.35</colour>
    <colour prototype="cylinder-block-small">0.8 0.55 0.3</colour>
    <colour prototype="cylinder-block-large">0.75 0.5 0.25</colour>
    <colour prototype="long-cylinder">0.9 0.7 0.45</colour>
    <colour prototype="plate-with-hole">0.6 0.4 0.2</colour>
  </config>

  <prototype file="../models/environment/table.xml"/>
  <include file="../models/objects/library.xml"/>

  <instance name="table" prototype="table">
    <position>0 72 0</position>
  </instance>
  <instance name="cube" prototype="cube">
    <position>-20 74 10</position>
  </instance>
  <instance name="block-small" prototype="cylinder-block-small">
    <position>-8 74.5 10</position>
  </instance>
  <instance name="block-large" prototype="cylinder-block-large">
    <position>4 76 10</position>
  </instance>
  <!-- lying on the table along x: rotate the cylinder's y axis onto x -->
  <instance name="long-cylinder" prototype="long-cylinder">
    <position>0 73 -15</position>
    <rotationaxis>0 0 1 90</rotationaxis>
  </instance>
  <instance name="plate" prototype="plate-with-hole">
    <position>25 82 0</position>
  </instance>
</world>
