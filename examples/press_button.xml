<?xml version="1.0" encoding="UTF-8"?>
<!-- "Press the button": a non-prehensile grasp chosen automatically (the
     panel is mounted; the button is small: button-press). Alice reaches with
     her index finger extended, presses the button, and draws the hand back. -->
<plan version="1" name="press the button" scene="../assets/scenes/control_room.xml" human="alice" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
