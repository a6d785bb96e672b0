<?xml version="1.0" encoding="UTF-8"?>
<!-- Press a wall button at chest height, 45 cm ahead; part axis given pointing into the wall:
     feasible. -->
<plan version="1" name="button wall axis into wall" scene="../scenes/button_wall_axis_plus.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
