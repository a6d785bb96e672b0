<?xml version="1.0" encoding="UTF-8"?>
<!-- The same button press with the part axis written out of the wall: feasible, same as the
     other sign. -->
<plan version="1" name="button wall axis out of wall" scene="../scenes/button_wall_axis_minus.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
