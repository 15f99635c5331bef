<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis 7.1.1-7.1.3 as one sweep: the steps per second (at 80 iterations) and the solver
     iterations (at 1/500 s) varied one at a time for the speed, arm-swing and grasp-slip
     measurements. Its plots:
       real_time_factor_*-vs-stepsPerSecond.png   fig. 7.1     ...-vs-iterations.png  fig. 7.3
       ffj3_max_error-vs-stepsPerSecond.png       fig. 7.4     ...-vs-iterations.png  fig. 7.5
       slide_down_*-vs-stepsPerSecond.png          fig. 7.8     ...-vs-iterations.png  fig. 7.9
     The speed points measure wall time: run them with one worker (option workers 1) on an
     otherwise idle machine for figs. 7.1 and 7.3; the other points do not depend on the
     workers.
     graspsim sweep sweeps/chapter7.xml -->
<sweep name="chapter7">
  <description>The thesis's timestep and iteration sweeps (7.1.1-7.1.3, figs. 7.1, 7.3-7.5,
    7.8-7.9): real-time factor (hand free, five fingers in contact), the largest FFJ3 error while
    the arm swings, and the slide of a grasped object, against the steps per second (80
    iterations) and the solver iterations (500 steps/s). Each point passes its experiment's
    criterion or not (real-time factor in contact at least 0.7; FFJ3 error at most 0.2 deg;
    slide under 1 cm, object still held).</description>
  <experiment name="speed"/>
  <experiment name="arm-swing"/>
  <experiment name="grasp-slip"/>
  <design type="oneAtATime"/>
  <parameter path="stepsPerSecond" base="500">
    <values>100 200 300 400 500 600 700 800 900 1000</values></parameter>
  <parameter path="iterations" base="80">
    <values>10 20 40 60 80 100 120 140 160</values></parameter>
</sweep>
