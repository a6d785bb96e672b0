<?xml version="1.0" encoding="UTF-8"?>
<!-- Press a button facing up on a desk, pressing downwards: feasible. -->
<plan version="1" name="button face up on desk" scene="../scenes/button_desk_face_up.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
