<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass 1.10 m to the right (two steps), put it back down, withdraw the hand and
     step back to where the plan started (feasible). -->
<plan version="1" name="sequence step take place retract" scene="../scenes/long_counter_step.xml" time_limit="20s">
  <take object="glass"/>
  <place/>
  <retract/>
</plan>
