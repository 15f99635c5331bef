<?xml version="1.0" encoding="UTF-8"?>
<!-- Viewer test fixture: the work table with the thesis's test objects, camera on the table. -->
<world>
  <config>
    <camera><position>0 120 90</position><target>0 72 0</target></camera>
    <colour prototype="table">0.55 0.55 0.6</colour>
    <colour prototype="table-foam">0.92 0.92 0.88</colour>
    <colour prototype="cube">0.85 0.65 0.35</colour>
    <colour prototype="cylinder-block-small">0.8 0.55 0.3</colour>
    <colour prototype="cylinder-block-large">0.75 0.5 0.25</colour>
    <colour prototype="long-cylinder">0.9 0.7 0.45</colour>
    <colour prototype="plate-with-hole">0.6 0.4 0.2</colour>
  </config>
  <include file="../../../models/environment/table.xml"/>
  <include file="../../../models/objects/library.xml"/>
  <instance name="table" prototype="table"><position>0 72 0</position></instance>
  <instance name="cube" prototype="cube"><position>-25 74 20</position></instance>
  <instance name="block-small" prototype="cylinder-block-small"><position>-12 74.5 20</position></instance>
  <instance name="block-large" prototype="cylinder-block-large"><position>12 76 20</position></instance>
  <instance name="long-cylinder" prototype="long-cylinder"><position>28 87 20</position></instance>
  <instance name="plate" prototype="plate-with-hole"><position>0 82 -12</position></instance>
</world>
