<?xml version="1.0" encoding="UTF-8"?>
<!-- Press a button on the left at 1.10 m: the left index; feasible. -->
<plan version="1" name="button left hand" scene="../scenes/button_left.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
