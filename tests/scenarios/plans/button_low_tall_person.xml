<?xml version="1.0" encoding="UTF-8"?>
<!-- A 2.05 m man presses a button at 0.95 m (below his waist): bend; feasible. -->
<plan version="1" name="button low tall person" scene="../scenes/button_low_tall.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
