<?xml version="1.0" encoding="UTF-8"?>
<!-- Move the glass 15 cm to the left on the counter and put it down. -->
<plan version="1" name="move the glass" scene="../assets/scenes/kitchen.xml" human="alice" time_limit="15s">
  <take object="glass" part="body" hand="right" height="5cm"/>
  <move offset="15cm 0 0" duration="1.2s"/>
  <place/>
  <retract/>
</plan>
