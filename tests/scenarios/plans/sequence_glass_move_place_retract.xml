<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass, carry it 12 cm to the right, put it down, draw the hand back (4 steps):
     feasible. -->
<plan version="1" name="sequence glass move place retract" scene="../scenes/seq_kitchen.xml" time_limit="20s">
  <take object="glass" hand="right" height="5cm"/>
  <move offset="-12cm 0 0" duration="1.2s"/>
  <place/>
  <retract/>
</plan>
