<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the bottle with the left hand, move it 10 cm further left, place it, retract (4 steps):
     feasible. -->
<plan version="1" name="sequence bottle move place retract" scene="../scenes/seq_kitchen.xml" time_limit="20s">
  <take object="bottle" part="body" hand="left" height="5cm"/>
  <move offset="10cm 0 0"/>
  <place/>
  <retract/>
</plan>
